// SPDX-License-Identifier: GPL-3.0-or-later
#include "sessioncontroller.h"

#ifdef __linux__
#include <sys/resource.h>
#include <unistd.h>
#endif
#include <cmath>
#include <thread>

#include <QDir>
#include <QFileInfo>
#include <QTimer>

#include <nlohmann/json.hpp>

#include "error.h"
#include "link/link_url.h"
#include "live/live_link.h"
#include "live/transports.h"
#include "receiver/live_pipeline.h"
#include "receiver/recording.h"
#include "simulator.h"

namespace starcal::gui {

namespace {
constexpr std::size_t kMaxMessagesPerSnapshot = 200;

void lowerThreadPriority() {
#ifdef __linux__
  // Simulations and replays run flat out at full speed; the GUI thread must win the CPU when both
  // want it. (QThread priorities are no-ops under SCHED_OTHER; a per-thread nice value is not.)
  static thread_local bool niced = [] { return setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), 5) == 0; }();
  (void)niced;
#endif
}
}  // namespace

struct SessionWorker::Session {
  SessionRequest::Mode mode = SessionRequest::Mode::Simulation;
  QString where;
  std::unique_ptr<live::LivePipeline> pipe;  ///< replay, live
  std::unique_ptr<app::LiveLinkRun> link;    ///< live
  std::unique_ptr<QTimer> publishTimer;      ///< live
  std::shared_ptr<RunBatch> pending = std::make_shared<RunBatch>();
  std::vector<live::StatusEvent> messages;
  QElapsedTimer wall, sincePublish;
  bool dirty = true, truncated = false;
  // The next best maneuver, recomputed at most every kNextBestInterval s of session time.
  std::shared_ptr<const ManeuverSuggestion> nextBest;
  double nextBestTime = 0.0;  ///< the first one after kNextBestInterval s
  QElapsedTimer nextBestWall;
  /// Recomputes the suggestion from the engine at session time t when it is due (or forced);
  /// true when a new one was made. started: the engine runs (aligned).
  bool refreshNextBest(const Scenario& sc, const CalibrationEngine& e, double t, bool started, bool force) {
    if (!started || t <= 0.0) return false;
    if (!force &&
        (t - nextBestTime < kNextBestInterval || (nextBestWall.isValid() && nextBestWall.elapsed() < kNextBestWallMs)))
      return false;
    if (force && nextBest && std::abs(t - nextBestTime) < 1e-9) return false;  // nothing new
    nextBestWall.start();
    nextBestTime = t;
    try {
      nextBest = std::make_shared<const ManeuverSuggestion>(nextBestManeuver(
          sc, t, e.attitude(), e.covariance(), StateVec::Zero(), defaultTable(TableKind::TwoAxis), &sc.plan));
    } catch (const std::exception&) {
      nextBest.reset();  // e.g. a plan the prediction cannot take; the panel says none
    }
    return true;
  }
};

SessionWorker::SessionWorker() = default;
SessionWorker::~SessionWorker() = default;

void SessionWorker::run(const SessionRequest& req) {
  s_.reset();  // a session that ended inside a link callback is deleted here at the latest
  lowerThreadPriority();
  try {
    switch (req.mode) {
      case SessionRequest::Mode::Simulation: runSimulation(req); break;
      case SessionRequest::Mode::Replay: runReplay(req); break;
      case SessionRequest::Mode::Live: startLive(req); break;
    }
  } catch (const std::exception& e) {
    s_.reset();
    emit failed(QString::fromStdString(e.what()));
  }
}

template <class Step, class Now, class Publish>
bool SessionWorker::paced(Step step, Now now, Publish publish) {
  QElapsedTimer pace;
  pace.start();
  double paceT = -1.0;
  double paceSpeed = speed.load();
  for (;;) {
    if (cancel.load(std::memory_order_relaxed)) return true;
    if (paused.load()) {
      publish(true);
      while (paused.load() && !cancel.load()) std::this_thread::sleep_for(std::chrono::milliseconds(10));
      paceT = -1.0;
    }
    const double sp = speed.load(std::memory_order_relaxed);
    const double t = now();
    if (sp != paceSpeed || paceT < 0) {
      paceSpeed = sp;
      paceT = t;
      pace.restart();
    }
    if (sp > 0) {
      for (;;) {
        const double ahead = (t - paceT) / sp - static_cast<double>(pace.nsecsElapsed()) * 1e-9;  // wall seconds
        if (ahead <= 0 || cancel.load() || paused.load() || speed.load() != sp) break;
        publish(false);
        std::this_thread::sleep_for(std::chrono::microseconds(static_cast<long>(std::min(ahead, 0.01) * 1e6)));
      }
    }
    if (!step()) return false;
    publish(false);
  }
}

void SessionWorker::runSimulation(const SessionRequest& req) {
  s_ = std::make_unique<Session>();
  Session& s = *s_;
  s.mode = req.mode;
  s.where = tr("simulation (seed %1)").arg(req.seed);
  RunOptions opt;
  opt.historyInterval = 1.0;
  opt.onRow = [&s](const HistoryRow& row) { s.pending->rows.push_back(row); };
  opt.onInnovation = [&s](const InnovationRow& ir) { s.pending->innovations.push_back(ir); };
  SimulationRun run(req.scenario, req.seed, opt);
  const double duration = run.duration();
  emit prepared(std::make_shared<const Scenario>(req.scenario), s.where);
  s.sincePublish.start();
  const Scenario& simSc = run.simulator().scenario();
  auto flush = [&](bool force) {
    if (!force && s.sincePublish.elapsed() < batchIntervalMs) return;
    s.sincePublish.restart();
    s.pending->simTime = run.time();
    s.pending->fraction = duration > 0 ? run.time() / duration : 1.0;
    emit batch(s.pending);
    s.pending = std::make_shared<RunBatch>();
    // The procedure panel's next best maneuver: a snapshot only when a new one is ready.
    if (s.refreshNextBest(simSc, run.engine(), run.time(), run.engine().time() > 0.0, force)) {
      auto sn = std::make_shared<LiveSnapshot>();
      sn->simulationOnly = true;
      sn->engineTime = run.time();
      sn->duration = duration;
      sn->nextBest = s.nextBest;
      sn->nextBestTime = s.nextBestTime;
      emit snapshot(sn);
    }
  };
  // The loop of runSimulation (core/session.cpp), 16 samples a step so that it can pace, pause
  // and cancel.
  const bool cancelled = paced([&] { return run.step(16); }, [&] { return run.time(); }, flush);
  auto e = std::make_shared<SessionEnd>();
  e->mode = req.mode;
  e->reason = cancelled ? tr("stopped by the operator") : tr("end of the plan");
  auto res = std::make_shared<RunResult>(run.finish(cancelled));
  e->result = res;
  flush(true);
  e->nextBest = s.nextBest;
  nlohmann::json summary = runSummaryJson(*res);
  summary["traceability"] = traceabilityJson(res->scenario, nullptr, std::nullopt);
  addBudget(*e, BudgetInputs{}, summary, cancelled);
  // Judged as `starcal-cli run` judges it: the initial sigma from the first history row, the
  // scenario's targets, the filter at the end for the next best maneuver.
  starcal::SessionEnd end;
  end.result = *res;
  end.summary = std::move(summary);
  if (cancelled) end.operatorStopReason = "stopped by the operator";
  if (run.engine().time() > 0.0)
    end.filter = starcal::SessionEnd::FilterState{res->endTime, run.engine().attitude(), run.engine().covariance()};
  end.budget = e->budget.get();
  judge(*e, std::move(end));
  s_.reset();
  emit ended(e);
}

void SessionWorker::judge(SessionEnd& e, starcal::SessionEnd end) {
  auto j = std::make_shared<const SessionJudgement>(judgeSession(std::move(end)));
  e.summaryJson = QString::fromStdString(j->summary.dump(2, ' ', false, nlohmann::json::error_handler_t::replace));
  if (j->nextBest) e.nextBest = std::make_shared<const ManeuverSuggestion>(*j->nextBest);
  e.judgement = std::move(j);
}

void SessionWorker::addBudget(SessionEnd& e, const BudgetInputs& in, nlohmann::json& summary, bool cancelled) {
  if (cancelled || cancel.load()) {
    summary["uncertainty_budget"] = {{"computed", false}, {"error", "the session was stopped by the operator"}};
    return;
  }
  emit budgetStarted();
  BudgetOptions bo;
  bo.cancel = &cancel;
  auto b = std::make_shared<UncertaintyBudget>(computeUncertaintyBudget(*e.result, in, bo));
  summary["uncertainty_budget"] = uncertaintyBudgetJson(*b);
  if (!cancel.load()) e.budget = b;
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

void SessionWorker::runReplay(const SessionRequest& req) {
  live::RecordingReader rd(req.replayPath.toStdString());
  s_ = std::make_unique<Session>();
  Session& s = *s_;
  s.mode = req.mode;
  s.where = req.replayPath;
  s.pipe = std::make_unique<live::LivePipeline>(rd.header(), pipelineOptions(&s.pending));
  s.wall.start();
  s.sincePublish.start();
  emit prepared(std::make_shared<const Scenario>(s.pipe->scenario()), s.where);
  // Paced by engine time, like a simulation: x1 replays the session as long as it lasted
  // (a recording made at full link speed has no usable receipt times to pace by).
  live::Record r;
  const bool cancelled = paced(
      [&] {
        if (!rd.next(r)) return false;
        s.pipe->apply(r);  // the same call as `starcal-cli replay`
        s.dirty = true;
        return true;
      },
      [&] { return s.pipe->session().imuTime(); }, [&](bool force) { publish(s, force); });
  s.truncated = rd.truncated();
  QString reason = cancelled     ? tr("stopped by the operator")
                   : s.truncated ? tr("end of the recording (it ends in a partial record)")
                                 : tr("end of the recording");
  if (!cancelled && s.pipe->session().stopped())
    reason = tr("session stopped: %1").arg(QString::fromStdString(s.pipe->session().stopReason()));
  endSession(reason, cancelled);
  s_.reset();
}

void SessionWorker::startLive(const SessionRequest& req) {
  const link::LinkUrl url = link::parseLinkUrl(req.url.toStdString());
  Scenario sc = req.scenario;
  sc.validate();
  live::LiveOptions lo = live::LivePipeline::optionsFor(sc);
  lo.maxBridgeSamples = req.maxBridgeSamples;
  s_ = std::make_unique<Session>();
  Session& s = *s_;
  s.mode = req.mode;
  s.pipe = std::make_unique<live::LivePipeline>(live::LivePipeline::header(sc, lo, url.toString()),
                                                pipelineOptions(&s.pending));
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
    QString reason = operatorStop                         ? tr("stopped by the operator")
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

void SessionWorker::publish(Session& s, bool force) {
  for (live::StatusEvent& m : s.pipe->takeMessages()) {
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
  sn->replay = s.mode == SessionRequest::Mode::Replay;
  sn->where = s.where;
  sn->engineTime = ses.imuTime();
  sn->duration = p.duration();
  sn->wallSeconds = static_cast<double>(s.wall.nsecsElapsed()) * 1e-9;
  if (s.link && s.link->gotData())
    sn->lastDataAge = static_cast<double>(app::monotonicNs() - s.link->lastDataNs()) * 1e-9;
  sn->device = ses.deviceName();
  sn->firmware = ses.deviceFirmware();
  sn->simulated = ses.simulated();
  sn->hasTruth = p.hasTruth();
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
  if (const live::Guidance* g = p.guidance()) {
    sn->hasGuidance = true;
    sn->guidance = g->state(sn->engineTime);
    sn->steps = g->steps();
    sn->checks = g->checks();
  }
  sn->stepWarnings = p.stepWarnings();
  s.refreshNextBest(p.scenario(), p.feeder().engine(), sn->engineTime, p.feeder().aligned(), force);
  sn->nextBest = s.nextBest;
  sn->nextBestTime = s.nextBestTime;
  sn->observability = observabilityStatus(p.sigma0(), p.feeder().engine().estimate().sigma);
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

void SessionWorker::endSession(const QString& reason, bool cancelled) {
  if (!s_) return;
  Session& s = *s_;
  if (s.publishTimer) s.publishTimer->stop();
  s.pipe->finish();
  publish(s, true);
  auto e = std::make_shared<SessionEnd>();
  e->mode = s.mode;
  e->reason = reason;
  e->sessionStopped = s.pipe->session().stopped();
  e->truncated = s.truncated;
  e->result = std::make_shared<RunResult>(s.pipe->result(cancelled || e->sessionStopped));
  // Judged as `starcal-cli live` and `replay` judge it (LivePipeline::end: the initial sigma after
  // the alignment, the plan's length, the session's own stop, the filter at the end), with every
  // star update the session kept and an operator's stop.
  starcal::SessionEnd end = s.pipe->end();
  nlohmann::json& j = end.summary;
  j["end_reason"] = reason.toStdString();
  if (s.link) j["chunk_latency_ms"] = s.link->latency().toJson();
  if (const auto* rec = s.pipe->recording()) j["recording"] = {{"records", rec->records()}, {"bytes", rec->bytes()}};
  e->nextBest = s.nextBest;
  const BudgetInputs in = receiverBudgetInputs(*s.pipe);
  j["traceability"] = traceabilityJson(s.pipe->scenario(), j["link"], in.catalogueStars);
  addBudget(*e, in, j, cancelled);
  end.stars = StarUpdateStats::of(e->result->innovations, s.pipe->scenario().filter.gateChi2);
  if (cancelled) end.operatorStopReason = reason.toStdString();
  end.budget = e->budget.get();
  judge(*e, std::move(end));
  emit ended(e);
}

SessionController::SessionController(QObject* parent) : QObject(parent), worker_(new SessionWorker) {
  qRegisterMetaType<RunBatchPtr>();
  qRegisterMetaType<RunResultPtr>();
  qRegisterMetaType<SessionRequest>();
  qRegisterMetaType<LiveSnapshotPtr>();
  qRegisterMetaType<SessionEndPtr>();
  qRegisterMetaType<Scenario>();
  qRegisterMetaType<std::shared_ptr<const Scenario>>();
  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
  connect(worker_, &SessionWorker::prepared, this,
          [this](const std::shared_ptr<const Scenario>& sc, const QString& where) {
            where_ = where;
            duration_ = Trajectory(sc->plan).duration();
            emit started(sc, where);
          });
  connect(worker_, &SessionWorker::batch, this, [this](const RunBatchPtr& b) {
    if (state_ == State::Idle) return;
    const qint64 ms = wall_.elapsed();
    if (ms > lastWallMs_ && b->simTime > lastT_) {
      const double r = (b->simTime - lastT_) / (static_cast<double>(ms - lastWallMs_) * 1e-3);
      rateEstimate_ = rateEstimate_ > 0 ? 0.8 * rateEstimate_ + 0.2 * r : r;
    }
    lastT_ = b->simTime;
    lastWallMs_ = ms;
    emit batchReady(b);
    // Time left: a live session runs at the device's pace (1 s of engine time a second); a paced
    // run at its speed; an unpaced one at the rate measured so far.
    const double left = std::max(0.0, duration_ - b->simTime);
    const double sp = worker_->speed.load();
    const double secondsLeft = state_ == State::Paused ? -1.0
                               : isLive()              ? left
                               : sp > 0                ? left / sp
                               : rateEstimate_ > 0     ? left / rateEstimate_
                                                       : -1.0;
    emit progress(b->fraction, b->simTime, secondsLeft);
  });
  connect(worker_, &SessionWorker::snapshot, this, [this](const LiveSnapshotPtr& s) {
    snap_ = s;
    emit snapshotReady(s);
  });
  connect(worker_, &SessionWorker::ended, this, [this](const SessionEndPtr& e) {
    last_ = e;
    setState(State::Idle);
    emit finished(e);
  });
  connect(worker_, &SessionWorker::budgetStarted, this, &SessionController::budgetStarted);
  connect(worker_, &SessionWorker::failed, this, [this](const QString& m) {
    setState(State::Idle);
    emit failed(m);
  });
  thread_.setObjectName(QStringLiteral("starcal-session"));
  thread_.start();
}

SessionController::~SessionController() {
  worker_->cancel = true;
  worker_->paused = false;
  // A live session ends at the worker's next tick; its last signals are dropped with us.
  thread_.quit();
  thread_.wait();
}

void SessionController::setState(State s) {
  if (s == state_) return;
  state_ = s;
  emit stateChanged(s);
}

QString SessionController::validate(const SessionRequest& req) {
  if (req.mode == Mode::Replay) {
    if (req.replayPath.trimmed().isEmpty()) return tr("choose a recording (.scr) to replay");
    const QFileInfo fi(req.replayPath);
    if (!fi.exists()) return tr("the recording %1 does not exist").arg(req.replayPath);
    if (!fi.isFile() || !fi.isReadable()) return tr("the recording %1 cannot be read").arg(req.replayPath);
    return {};
  }
  if (req.mode == Mode::Live) {
    QString err = validateLink(req.url, req.idleTimeout, req.recordPath);
    if (!err.isEmpty()) return err;
  }
  try {
    req.scenario.validate();
    (void)Trajectory(req.scenario.plan);
  } catch (const std::exception& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

QString SessionController::validateLink(const QString& url, double idleTimeout, const QString& recordPath) {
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

void SessionController::start(const SessionRequest& req) {
  if (state_ != State::Idle) return;
  const QString err = validate(req);
  if (!err.isEmpty()) {
    emit failed(err);
    return;
  }
  mode_ = req.mode;
  worker_->cancel = false;
  worker_->paused = false;
  if (req.mode != Mode::Live && req.speed >= 0) worker_->speed = req.speed;
  where_.clear();
  snap_.reset();
  duration_ = 0.0;
  lastT_ = 0.0;
  lastWallMs_ = 0;
  rateEstimate_ = 0.0;
  wall_.start();
  setState(State::Running);
  SessionWorker* w = worker_;
  QMetaObject::invokeMethod(
      w, [w, req] { w->run(req); }, Qt::QueuedConnection);
}

void SessionController::pause() {
  if (state_ != State::Running || isLive()) return;
  worker_->paused = true;
  setState(State::Paused);
}

void SessionController::resume() {
  if (state_ != State::Paused) return;
  worker_->paused = false;
  rateEstimate_ = 0.0;
  lastWallMs_ = wall_.elapsed();
  setState(State::Running);
}

void SessionController::stop() {
  if (state_ == State::Idle) return;
  worker_->cancel = true;
  worker_->paused = false;
}

void SessionController::setSpeed(double x) { worker_->speed = x < 0 ? 0.0 : x; }

}  // namespace starcal::gui
