// SPDX-License-Identifier: GPL-3.0-or-later
#include "livecontroller.h"

#include <thread>

#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QTimer>

#include <nlohmann/json.hpp>

#include "error.h"
#include "link_url.h"
#include "live_link.h"
#include "live_pipeline.h"
#include "recording.h"
#include "transports.h"

namespace starcal::gui {

namespace {
constexpr std::size_t kMaxMessagesPerSnapshot = 200;
}

struct LiveWorker::Session {
  bool replay = false;
  QString where;
  std::unique_ptr<live::LivePipeline> pipe;
  std::unique_ptr<app::LiveLinkRun> link;
  std::unique_ptr<QTimer> publishTimer;
  std::shared_ptr<RunBatch> pending = std::make_shared<RunBatch>();
  std::vector<live::StatusEvent> messages;
  QElapsedTimer wall, sincePublish;
  bool dirty = true, truncated = false;
};

LiveWorker::LiveWorker() = default;
LiveWorker::~LiveWorker() = default;

void LiveWorker::run(const LiveRequest& req) {
  s_.reset();  // a session that ended inside a link callback is deleted here at the latest
  try {
    if (req.mode == LiveRequest::Mode::Replay) runReplay(req);
    else startLive(req);
  } catch (const std::exception& e) {
    s_.reset();
    emit failed(QString::fromStdString(e.what()));
  }
}

namespace {
live::PipelineOptions pipelineOptions(std::shared_ptr<RunBatch>* pending) {
  live::PipelineOptions po;
  po.historyInterval = 1.0;
  po.onRow = [pending](const HistoryRow& r) { (*pending)->rows.push_back(r); };
  po.onInnovation = [pending](const InnovationRow& r) { (*pending)->innovations.push_back(r); };
  return po;
}
}  // namespace

void LiveWorker::runReplay(const LiveRequest& req) {
  live::RecordingReader rd(req.replayPath.toStdString());
  s_ = std::make_unique<Session>();
  Session& s = *s_;
  s.replay = true;
  s.where = req.replayPath;
  s.pipe = std::make_unique<live::LivePipeline>(rd.header(), pipelineOptions(&s.pending));
  s.wall.start();
  s.sincePublish.start();
  emit prepared(std::make_shared<const Scenario>(s.pipe->scenario()), s.where);
  // Paced by engine time, like a simulation: x1 replays the session as long as it lasted
  // (a recording made at full link speed has no usable receipt times to pace by).
  QElapsedTimer pace;
  pace.start();
  double paceT = -1.0;
  double paceSpeed = speed.load();
  live::Record r;
  bool cancelled = false;
  while (rd.next(r)) {
    if (cancel.load()) {
      cancelled = true;
      break;
    }
    if (paused.load()) {
      publish(s, true);
      while (paused.load() && !cancel.load()) std::this_thread::sleep_for(std::chrono::milliseconds(10));
      paceT = -1.0;
    }
    const double sp = speed.load();
    const double t = s.pipe->session().imuTime();
    if (sp != paceSpeed || paceT < 0) {
      paceSpeed = sp;
      paceT = t;
      pace.restart();
    }
    if (sp > 0) {
      for (;;) {
        const double ahead = (t - paceT) / sp - static_cast<double>(pace.nsecsElapsed()) * 1e-9;  // wall seconds
        if (ahead <= 0 || cancel.load() || paused.load() || speed.load() != sp) break;
        publish(s, false);
        std::this_thread::sleep_for(std::chrono::microseconds(static_cast<long>(std::min(ahead, 0.01) * 1e6)));
      }
    }
    s.pipe->apply(r);  // the same call as `starcal-cli replay`
    s.dirty = true;
    publish(s, false);
  }
  s.truncated = rd.truncated();
  QString reason = cancelled ? tr("stopped by the operator")
                   : s.truncated ? tr("end of the recording (it ends in a partial record)") : tr("end of the recording");
  if (!cancelled && s.pipe->session().stopped())
    reason = tr("session stopped: %1").arg(QString::fromStdString(s.pipe->session().stopReason()));
  endSession(reason, cancelled);
  s_.reset();
}

void LiveWorker::startLive(const LiveRequest& req) {
  const link::LinkUrl url = link::parseLinkUrl(req.url.toStdString());
  Scenario sc = req.scenario;
  sc.validate();
  live::LiveOptions lo = live::LivePipeline::optionsFor(sc);
  lo.maxBridgeSamples = req.maxBridgeSamples;
  s_ = std::make_unique<Session>();
  Session& s = *s_;
  s.pipe = std::make_unique<live::LivePipeline>(live::LivePipeline::header(sc, lo, url.toString()), pipelineOptions(&s.pending));
  if (!req.recordPath.isEmpty()) {
    QDir().mkpath(QFileInfo(req.recordPath).absolutePath());
    s.pipe->record(req.recordPath.toStdString());
  }
  s.link = std::make_unique<app::LiveLinkRun>(*s.pipe, url, app::LiveLinkRun::Options{0.0, req.idleTimeout});
  s.link->onProcessed = [this] {
    if (!s_) return;
    s_->dirty = true;
    publish(*s_, false);
  };
  s.link->stopRequested = [this] { return cancel.load() ? std::string("stopped by the operator") : std::string(); };
  s.link->onEnd = [this](const std::string& why) {
    const bool operatorStop = cancel.load();
    QString reason = operatorStop ? tr("stopped by the operator")
                     : why == "no data for the idle time" ? tr("no data for the idle time")
                                                          : QString::fromStdString(why);
    if (s_ && s_->pipe->session().stopped())
      reason = tr("session stopped: %1").arg(QString::fromStdString(s_->pipe->session().stopReason()));
    endSession(reason, operatorStop);
    // We are inside a callback of the link: delete the session once control is back in the loop.
    QTimer::singleShot(0, this, [this, ended = s_.get()] {
      if (s_.get() == ended) s_.reset();
    });
  };
  const QString err = s.link->open();
  if (!err.isEmpty()) {
    s_.reset();
    emit failed(err);
    return;
  }
  s.where = s.link->where();
  s.wall.start();
  s.sincePublish.start();
  emit prepared(std::make_shared<const Scenario>(s.pipe->scenario()), s.where);
  s.publishTimer = std::make_unique<QTimer>();
  s.publishTimer->setInterval(batchIntervalMs);
  connect(s.publishTimer.get(), &QTimer::timeout, this, [this] {
    if (s_ && !s_->link->ended()) publish(*s_, false);
  });
  s.publishTimer->start();
  publish(s, true);
}

void LiveWorker::publish(Session& s, bool force) {
  for (live::StatusEvent& m : s.pipe->feeder().takeMessages()) {
    s.messages.push_back(std::move(m));
    s.dirty = true;
  }
  if (!force && s.sincePublish.elapsed() < batchIntervalMs) return;
  // Nothing new: a snapshot every half second keeps the ages and the wall time moving.
  if (!force && !s.dirty && s.sincePublish.elapsed() < 500) return;
  s.sincePublish.restart();
  s.dirty = false;
  const live::LivePipeline& p = *s.pipe;
  const live::LiveSession& ses = p.session();
  auto sn = std::make_shared<LiveSnapshot>();
  sn->replay = s.replay;
  sn->where = s.where;
  sn->engineTime = ses.imuTime();
  sn->duration = p.duration();
  sn->wallSeconds = static_cast<double>(s.wall.nsecsElapsed()) * 1e-9;
  if (s.link && s.link->gotData()) sn->lastDataAge = static_cast<double>(app::monotonicNs() - s.link->lastDataNs()) * 1e-9;
  sn->device = ses.deviceName();
  sn->firmware = ses.deviceFirmware();
  sn->simulated = ses.simulated();
  sn->hasTruth = p.feeder().hasTruth();
  sn->decoder = ses.decoderCounters();
  sn->session = ses.counters();
  sn->engine = p.feeder().engine().counters();
  sn->streams = ses.health().streams();
  if (const auto* rec = p.recording()) {
    sn->recordedBytes = rec->bytes();
    sn->recordedRecords = rec->records();
  }
  if (s.link) {
    const auto& l = s.link->latency();
    sn->chunks = l.count();
    sn->latencyP50Ms = l.quantile(0.5);
    sn->latencyP99Ms = l.quantile(0.99);
    sn->latencyMaxMs = l.max();
  }
  if (const live::Guidance* g = p.feeder().guidance()) {
    sn->hasGuidance = true;
    sn->guidance = g->state(sn->engineTime);
    sn->steps = g->steps();
    sn->checks = g->checks();
  }
  sn->stepWarnings = p.feeder().stepWarnings();
  sn->observability = live::observabilityStatus(p.sigma0(), p.feeder().engine().estimate().sigma);
  if (s.messages.size() > kMaxMessagesPerSnapshot)
    s.messages.erase(s.messages.begin(), s.messages.end() - static_cast<std::ptrdiff_t>(kMaxMessagesPerSnapshot));
  sn->messages = std::move(s.messages);
  s.messages.clear();
  s.pending->simTime = sn->engineTime;
  s.pending->fraction = sn->duration > 0 ? sn->engineTime / sn->duration : 0.0;
  emit batch(s.pending);
  s.pending = std::make_shared<RunBatch>();
  emit snapshot(sn);
}

void LiveWorker::endSession(const QString& reason, bool cancelled) {
  if (!s_) return;
  Session& s = *s_;
  if (s.publishTimer) s.publishTimer->stop();
  s.pipe->finish();
  publish(s, true);
  auto e = std::make_shared<LiveEnd>();
  e->reason = reason;
  e->sessionStopped = s.pipe->session().stopped();
  e->truncated = s.truncated;
  e->result = std::make_shared<RunResult>(s.pipe->result(cancelled || e->sessionStopped));
  nlohmann::json j = s.pipe->feeder().summaryJson(s.pipe->session().linkJson());
  j["end_reason"] = reason.toStdString();
  if (s.link) j["chunk_latency_ms"] = s.link->latency().toJson();
  if (const auto* rec = s.pipe->recording())
    j["recording"] = {{"records", rec->records()}, {"bytes", rec->bytes()}};
  e->summaryJson = QString::fromStdString(j.dump(2));
  emit ended(e);
}

LiveController::LiveController(QObject* parent) : QObject(parent), worker_(new LiveWorker) {
  qRegisterMetaType<RunBatchPtr>();
  qRegisterMetaType<RunResultPtr>();
  qRegisterMetaType<LiveRequest>();
  qRegisterMetaType<LiveSnapshotPtr>();
  qRegisterMetaType<LiveEndPtr>();
  qRegisterMetaType<std::shared_ptr<const Scenario>>();
  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
  connect(worker_, &LiveWorker::prepared, this, [this](std::shared_ptr<const Scenario> sc, const QString& where) {
    where_ = where;
    duration_ = Trajectory(sc->plan).duration();
    emit started(sc, where);
  });
  connect(worker_, &LiveWorker::batch, this, [this](RunBatchPtr b) {
    if (state_ == State::Idle) return;
    emit batchReady(b);
    const double sp = worker_->speed.load();
    const double left = std::max(0.0, duration_ - b->simTime);
    emit progress(b->fraction, b->simTime, !isReplay() ? left : sp > 0 ? left / sp : -1.0);
  });
  connect(worker_, &LiveWorker::snapshot, this, [this](LiveSnapshotPtr s) {
    snap_ = s;
    emit snapshotReady(s);
  });
  connect(worker_, &LiveWorker::ended, this, [this](LiveEndPtr e) {
    last_ = e;
    setState(State::Idle);
    emit finished(e);
  });
  connect(worker_, &LiveWorker::failed, this, [this](const QString& m) {
    setState(State::Idle);
    emit failed(m);
  });
  thread_.setObjectName(QStringLiteral("starcal-live"));
  thread_.start();
}

LiveController::~LiveController() {
  worker_->cancel = true;
  worker_->paused = false;
  // A live session ends at the worker's next tick; its last signals are dropped with us.
  thread_.quit();
  thread_.wait();
}

void LiveController::setState(State s) {
  if (s == state_) return;
  state_ = s;
  emit stateChanged(s);
}

QString LiveController::validate(const LiveRequest& req) {
  if (req.mode == LiveRequest::Mode::Replay) {
    if (req.replayPath.trimmed().isEmpty()) return tr("choose a recording (.scr) to replay");
    const QFileInfo fi(req.replayPath);
    if (!fi.exists()) return tr("the recording %1 does not exist").arg(req.replayPath);
    if (!fi.isFile() || !fi.isReadable()) return tr("the recording %1 cannot be read").arg(req.replayPath);
    return {};
  }
  const QString err = validateLink(req.url, req.idleTimeout, req.recordPath);
  if (!err.isEmpty()) return err;
  try {
    req.scenario.validate();
  } catch (const std::exception& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

QString LiveController::validateLink(const QString& url, double idleTimeout, const QString& recordPath) {
  link::LinkUrl u;
  try {
    u = link::parseLinkUrl(url.toStdString());
  } catch (const std::exception& e) {
    return QString::fromStdString(e.what());
  }
  if (u.scheme == link::LinkUrl::Scheme::Tcp && !u.listen && u.port == 0)
    return tr("a TCP client needs the device's port (1..65535); port 0 only makes sense for a listener");
  if (idleTimeout < 0) return tr("the idle timeout must be 0 (never) or a positive number of seconds");
  if (!recordPath.isEmpty() && QFileInfo::exists(recordPath))
    return tr("the recording file %1 exists already (a recording never overwrites a file)").arg(recordPath);
  return {};
}

void LiveController::start(const LiveRequest& req) {
  if (state_ != State::Idle) return;
  const QString err = validate(req);
  if (!err.isEmpty()) {
    emit failed(err);
    return;
  }
  mode_ = req.mode;
  worker_->cancel = false;
  worker_->paused = false;
  if (req.mode == LiveRequest::Mode::Replay && req.replaySpeed >= 0) worker_->speed = req.replaySpeed;
  where_.clear();
  snap_.reset();
  duration_ = 0.0;
  setState(State::Running);
  LiveWorker* w = worker_;
  QMetaObject::invokeMethod(w, [w, req] { w->run(req); }, Qt::QueuedConnection);
}

void LiveController::pause() {
  if (state_ != State::Running || !isReplay()) return;
  worker_->paused = true;
  setState(State::Paused);
}

void LiveController::resume() {
  if (state_ != State::Paused) return;
  worker_->paused = false;
  setState(State::Running);
}

void LiveController::stop() {
  if (state_ == State::Idle) return;
  worker_->cancel = true;
  worker_->paused = false;
}

void LiveController::setSpeed(double x) { worker_->speed = x < 0 ? 0.0 : x; }

}  // namespace starcal::gui
