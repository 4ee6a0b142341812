// SPDX-License-Identifier: GPL-3.0-or-later
#include "uithrottle.h"

#include <algorithm>

namespace starcal::gui {

UiThrottle::UiThrottle(int intervalMs, QObject* owner)
    : intervalMs_(std::max(0, intervalMs)), later_(new QTimer(owner)) {
  later_->setObjectName(QStringLiteral("ui-throttle"));
  later_->setSingleShot(true);
  QObject::connect(later_, &QTimer::timeout, owner, [this] {
    if (!kept_) return;
    const std::function<void()> f = std::move(kept_);
    kept_ = nullptr;
    clock_.start();
    f();
  });
}

UiThrottle::~UiThrottle() { delete later_; }

void UiThrottle::call(std::function<void()> f) {
  if (!clock_.isValid() || clock_.elapsed() >= intervalMs_) {
    now(f);
    return;
  }
  kept_ = std::move(f);
  if (!later_->isActive()) later_->start(static_cast<int>(std::max<qint64>(1, intervalMs_ - clock_.elapsed())));
}

void UiThrottle::now(const std::function<void()>& f) {
  later_->stop();
  kept_ = nullptr;
  clock_.start();
  f();
}

void UiThrottle::reset() {
  later_->stop();
  kept_ = nullptr;
  clock_.invalidate();
}

}  // namespace starcal::gui
