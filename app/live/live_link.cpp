// SPDX-License-Identifier: GPL-3.0-or-later
#include "live_link.h"

#include <QTimer>

#include "transports.h"

namespace starcal::app {

LiveLinkRun::LiveLinkRun(live::LivePipeline& pipe, const link::LinkUrl& url, Options opt)
    : pipe_(pipe), url_(url), opt_(opt) {}

LiveLinkRun::~LiveLinkRun() { *alive_ = false; }  // dying_ (a closed receiver not yet deleted) goes with us

QString LiveLinkRun::open() {
  rx_ = std::make_unique<LinkReceiver>(
      url_,
      [this, alive = alive_](live::RecordKind kind, const QByteArray& b, qint64 t) {
        if (!*alive || ended_) return;
        pipe_.apply(kind, t, reinterpret_cast<const std::uint8_t*>(b.constData()), static_cast<std::size_t>(b.size()));
        latency_.add(static_cast<double>(monotonicNs() - t) * 1e-6);
        lastData_ = t;
        gotData_ = true;
        if (onProcessed) onProcessed();
        if (pipe_.session().stopped()) end("session stopped");
        if (pipe_.recordingStopped()) end("recording failed");
      },
      [this, alive = alive_](const QString& why) {
        if (*alive && !ended_) end(why.toStdString());
      });
  // A connection counts as activity: the idle time of a client that connects and stays silent
  // runs from its connection (it holds the one device slot).
  rx_->onConnected = [this, alive = alive_] {
    if (*alive && !ended_) lastData_ = monotonicNs();
  };
  const QString err = rx_->open();
  if (!err.isEmpty()) {
    rx_.reset();
    return err;
  }
  t0_ = monotonicNs();
  lastData_ = t0_;
  tick_ = std::make_unique<QTimer>();
  tick_->setInterval(opt_.tickMs);
  QObject::connect(tick_.get(), &QTimer::timeout, [this] {
    if (ended_) return;
    const qint64 now = monotonicNs();
    if (pipe_.tick(now) && onProcessed) onProcessed();
    if (pipe_.recordingStopped()) return end("recording failed");
    if (stopRequested) {
      const std::string why = stopRequested();
      if (!why.empty()) return end(why);
    }
    if (opt_.duration > 0 && static_cast<double>(now - t0_) * 1e-9 >= opt_.duration) return end("duration reached");
    // Counted from the start of listening, the last connection or the last data: a link that
    // never sends anything ends too.
    if (opt_.idle > 0 && static_cast<double>(now - lastData_) * 1e-9 >= opt_.idle)
      return end("no data for the idle time");
  });
  tick_->start();
  flush_ = std::make_unique<QTimer>();
  flush_->setInterval(opt_.recordFlushMs);
  QObject::connect(flush_.get(), &QTimer::timeout, [this] {
    pipe_.flushRecording();
    if (!ended_ && pipe_.recordingStopped()) end("recording failed");
  });
  flush_->start();
  return {};
}

QString LiveLinkRun::where() const { return rx_ ? rx_->where() : QString(); }

void LiveLinkRun::end(const std::string& reason) {
  if (ended_) return;
  ended_ = true;
  reason_ = reason;
  if (tick_) tick_->stop();
  if (flush_) flush_->stop();
  pipe_.flushRecording();
  // The receiver may be inside one of its own callbacks: close it once control is back in the loop.
  // If the loop quits first (the CLI quits in onEnd), the destructor deletes it: no leak.
  if (rx_) {
    dying_ = std::move(rx_);
    QTimer::singleShot(0, [this, alive = alive_] {
      if (*alive) dying_.reset();
    });
  }
  if (onEnd) onEnd(reason);
}

}  // namespace starcal::app
