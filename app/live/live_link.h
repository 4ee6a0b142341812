// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file live_link.h
/// LiveLinkRun: a LinkReceiver feeding a core LivePipeline, with the end conditions of a live
/// session (docs/live.md, section 5): the link closing, the session stopping, its recording
/// failing (LivePipeline::recordingStopped), no data for the idle time, a wall-clock duration, or
/// a stop request polled every tick. It also ticks the
/// session's reorder window (10 ms), flushes the recording (500 ms) and measures the chunk
/// latency. `starcal-cli live` and the workbench's SessionController both run sessions through it.
/// Must live on a thread with a Qt event loop (the transports need one).
#include <functional>
#include <memory>
#include <string>

#include <QString>

#include "link/link_url.h"
#include "receiver/live_pipeline.h"

class QTimer;

namespace starcal::app {

class LinkReceiver;

/// The one default idle timeout of a live session, s without data (counted from opening the
/// link, a TCP connection or the last data) that end it: `starcal-cli live --idle`, `starcal
/// --listen --idle`, the Link dock and LiveLinkRun::Options. 0 means no limit.
inline constexpr double kDefaultIdleTimeoutS = 10.0;

class LiveLinkRun {
 public:
  struct Options {
    double duration = 0.0;  ///< s of wall time; 0 = no limit
    double idle =
        kDefaultIdleTimeoutS;  ///< s without data (counted from open, a connection or the last data); 0 = no limit
    int tickMs = 10;
    int recordFlushMs = 500;
  };
  /// pipe must outlive this object.
  LiveLinkRun(live::LivePipeline& pipe, const link::LinkUrl& url, Options opt);
  ~LiveLinkRun();
  LiveLinkRun(const LiveLinkRun&) = delete;
  LiveLinkRun& operator=(const LiveLinkRun&) = delete;

  /// Opens the link and starts the timers; an error text (nothing started) or empty.
  QString open();
  /// The address in use, with the port actually bound.
  QString where() const;
  bool ended() const { return ended_; }
  const std::string& endReason() const { return reason_; }
  const live::LatencyHistogram& latency() const { return latency_; }
  qint64 lastDataNs() const { return lastData_; }
  bool gotData() const { return gotData_; }

  /// After every chunk or tick that was processed (print or publish messages); may be empty.
  std::function<void()> onProcessed;
  /// Once, when the session ends, with the reason; the link is closed by then. May be empty.
  std::function<void(const std::string& reason)> onEnd;
  /// Polled every tick: a non-empty reason ends the session (operator stop, SIGINT). May be empty.
  std::function<std::string()> stopRequested;

 private:
  void end(const std::string& reason);
  live::LivePipeline& pipe_;
  link::LinkUrl url_;
  Options opt_;
  std::unique_ptr<LinkReceiver> rx_, dying_;
  std::unique_ptr<QTimer> tick_, flush_;
  live::LatencyHistogram latency_;
  qint64 t0_ = 0, lastData_ = 0;
  bool gotData_ = false, ended_ = false;
  std::shared_ptr<bool> alive_ = std::make_shared<bool>(true);  // the receiver's callbacks may outlive us
  std::string reason_;
};

}  // namespace starcal::app
