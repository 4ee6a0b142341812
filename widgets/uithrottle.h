// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file uithrottle.h
/// UiThrottle: the one rate limit for widget updates that are not free (table cells, progress
/// texts, labels). Plots have ReplotCoalescer (plotstyle.h), which draws through the same idea.
#include <functional>

#include <QElapsedTimer>
#include <QTimer>

namespace starcal::gui {

/// Runs an update at most once per interval. An update asked for inside the interval is not
/// lost: the latest one is kept (replacing an older kept one) and runs when the interval is over,
/// so what is shown never stays behind the data. now() runs at once (the end of a run, a forced
/// refresh) and drops what was kept. The kept update runs on owner's thread and never after
/// owner is destroyed.
class UiThrottle {
 public:
  UiThrottle(int intervalMs, QObject* owner);
  ~UiThrottle();
  UiThrottle(const UiThrottle&) = delete;
  UiThrottle& operator=(const UiThrottle&) = delete;

  /// Runs f now when the interval since the last run is over (or nothing ran yet), else keeps it.
  void call(std::function<void()> f);
  /// Runs f now, restarts the interval and drops a kept update.
  void now(const std::function<void()>& f);
  /// Drops a kept update; the next call() runs at once.
  void reset();
  bool pending() const { return static_cast<bool>(kept_); }
  int intervalMs() const { return intervalMs_; }

 private:
  int intervalMs_;
  QElapsedTimer clock_;
  QTimer* later_;  // child of owner
  std::function<void()> kept_;
};

}  // namespace starcal::gui
