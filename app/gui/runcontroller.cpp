// SPDX-License-Identifier: GPL-3.0-or-later
#include "runcontroller.h"

#include <optional>
#ifdef __linux__
#include <sys/resource.h>
#include <unistd.h>
#endif
#include <thread>

#include "simulator.h"

namespace starcal::gui {

void SimWorker::run(const Scenario& sc, quint64 seed, double historyInterval) {
#ifdef __linux__
  // The engine runs flat out at full speed; the GUI thread must win the CPU when both want it.
  // (QThread priorities are no-ops under SCHED_OTHER; a per-thread nice value is not.)
  static thread_local bool niced = [] { return setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), 5) == 0; }();
  (void)niced;
#endif
  try {
    auto res = std::make_shared<RunResult>();
    res->scenario = sc;
    res->seed = seed;
    Simulator sim(sc, seed);
    res->spans = sim.trajectory().spans();
    const EngineConfig ecfg = sim.engineConfig();
    CalibrationEngine engine(ecfg);
    const RunTruth& tr = sim.truth();
    std::optional<Mechanization> freeIns;
    InstallationLsq lsq;
    if (sc.lsqBaseline) freeIns.emplace(sc.site, ecfg.C_n_m0, Vec3::Zero());
    DecimatedHistory<HistoryRow> hist(historyInterval > 0 ? historyInterval : 1.0);
    const double duration = sim.trajectory().duration();
    auto snapshot = [&](int segment) {
      HistoryRow row;
      const Estimate e = engine.estimate();
      row.t = e.t;
      row.est = e.x;
      row.sigma = e.sigma;
      row.truth = truthVector(engine.attitude(), sim.trueAttitude(), engine.velocity(), tr.gyroBias, tr.accelBias,
                              tr.installation);
      row.segment = segment;
      return row;
    };
    auto pending = std::make_shared<RunBatch>();
    QElapsedTimer flushTimer, pace;
    flushTimer.start();
    pace.start();
    double paceSim = 0.0, paceSpeed = speed.load();
    auto flush = [&](double t) {
      pending->simTime = t;
      pending->fraction = duration > 0 ? t / duration : 1.0;
      emit batch(pending);
      pending = std::make_shared<RunBatch>();
      flushTimer.restart();
    };
    {
      HistoryRow r0 = snapshot(0);
      r0.t = 0.0;
      hist.push(r0);
      pending->rows.push_back(r0);
    }
    ImuSample s;
    std::int64_t k = 0;
    while (sim.next(s)) {
      ++k;
      engine.addImu(s);
      if (freeIns) freeIns->update(s.dtheta, s.dvel, s.dt);
      if (sim.starFrameDue()) {
        StarFrame f = sim.starFrame();
        if (sc.filter.starNoise)
          for (auto& m : f.stars) m.sigmaX = m.sigmaY = *sc.filter.starNoise;
        const auto& infos = engine.addStars(f);
        for (std::size_t i = 0; i < infos.size(); ++i) {
          InnovationRow ir;
          ir.t = f.t;
          ir.star = f.stars[i].id;
          ir.nis = infos[i].nis;
          ir.dof = infos[i].dof;
          ir.accepted = infos[i].accepted;
          ir.innovX = infos[i].innovation[0];
          ir.innovY = infos[i].innovation[1];
          ir.r_s = f.stars[i].r_s;
          res->innovations.push_back(ir);
          pending->innovations.push_back(ir);
        }
        if (freeIns) {
          const Mat3 C_m_n = freeIns->C_n_m().transpose();
          for (const auto& m : f.stars) lsq.add(m.r_s, C_m_n * m.r_n);
        }
      }
      if (sim.velocityDue()) engine.addVelocityReference(sim.velocityReference(), sc.zeroVelocitySigma);
      if (hist.due(s.t)) {
        const HistoryRow row = snapshot(sim.trajectory().segmentAt(s.t - 0.5 * s.dt));
        hist.push(row);
        pending->rows.push_back(row);
      }
      if ((k & 15) != 0) continue;
      // Every 16 samples: cancel, pause, pacing and the batch clock.
      if (cancel.load(std::memory_order_relaxed)) {
        res->cancelled = true;
        break;
      }
      if (paused.load()) {
        flush(s.t);
        while (paused.load() && !cancel.load()) std::this_thread::sleep_for(std::chrono::milliseconds(10));
        pace.restart();
        paceSim = s.t;
      }
      const double sp = speed.load(std::memory_order_relaxed);
      if (sp != paceSpeed) {
        paceSpeed = sp;
        pace.restart();
        paceSim = s.t;
      }
      if (sp > 0) {
        for (;;) {
          const double ahead = (s.t - paceSim) / sp - pace.nsecsElapsed() * 1e-9;  // wall seconds
          if (ahead <= 0 || cancel.load() || paused.load() || speed.load() != sp) break;
          if (flushTimer.elapsed() >= batchIntervalMs) flush(s.t);
          std::this_thread::sleep_for(std::chrono::microseconds(static_cast<long>(std::min(ahead, 0.01) * 1e6)));
        }
      }
      if (flushTimer.elapsed() >= batchIntervalMs) flush(s.t);
    }
    const HistoryRow last = snapshot(sim.trajectory().segmentAt(std::max(0.0, sim.time() - 1e-9)));
    res->endTime = sim.time();
    res->finalEst = last.est;
    res->finalTruth = last.truth;
    res->finalSigma = last.sigma;
    res->history = hist.rows();
    res->counters = engine.counters();
    if (freeIns && lsq.ready()) res->lsq = lsq.solve();
    flush(sim.time());
    emit finished(res);
  } catch (const std::exception& e) {
    emit failed(QString::fromStdString(e.what()));
  }
}

RunController::RunController(QObject* parent) : QObject(parent), worker_(new SimWorker) {
  qRegisterMetaType<RunBatchPtr>();
  qRegisterMetaType<RunResultPtr>();
  qRegisterMetaType<Scenario>();
  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
  connect(worker_, &SimWorker::batch, this, [this](RunBatchPtr b) {
    if (state_ == State::Idle) return;
    const qint64 ms = wall_.elapsed();
    if (ms > lastWallMs_ && b->simTime > lastSim_) {
      const double r = (b->simTime - lastSim_) / ((ms - lastWallMs_) * 1e-3);
      rateEstimate_ = rateEstimate_ > 0 ? 0.8 * rateEstimate_ + 0.2 * r : r;
    }
    lastSim_ = b->simTime;
    lastWallMs_ = ms;
    emit batchReady(b);
    const double left = rateEstimate_ > 0 ? std::max(0.0, duration_ - b->simTime) / rateEstimate_ : -1.0;
    emit progress(b->fraction, b->simTime, state_ == State::Paused ? -1.0 : left);
  });
  connect(worker_, &SimWorker::finished, this, [this](RunResultPtr r) {
    last_ = r;
    setState(State::Idle);
    emit finished(r);
  });
  connect(worker_, &SimWorker::failed, this, [this](const QString& m) {
    setState(State::Idle);
    emit failed(m);
  });
  thread_.setObjectName(QStringLiteral("starcal-run"));
  thread_.start();
}

RunController::~RunController() {
  worker_->cancel = true;
  worker_->paused = false;
  thread_.quit();
  thread_.wait();
}

void RunController::setState(State s) {
  if (s == state_) return;
  state_ = s;
  emit stateChanged(s);
}

void RunController::start(const Scenario& sc, quint64 seed) {
  if (state_ != State::Idle) return;
  try {
    sc.validate();
    duration_ = Trajectory(sc.plan).duration();
  } catch (const std::exception& e) {
    emit failed(QString::fromStdString(e.what()));
    return;
  }
  worker_->cancel = false;
  worker_->paused = false;
  lastSim_ = 0.0;
  lastWallMs_ = 0;
  rateEstimate_ = 0.0;
  wall_.start();
  setState(State::Running);
  emit started(duration_);
  SimWorker* w = worker_;
  QMetaObject::invokeMethod(w, [w, sc, seed] { w->run(sc, seed, 1.0); }, Qt::QueuedConnection);
}

void RunController::pause() {
  if (state_ != State::Running) return;
  worker_->paused = true;
  setState(State::Paused);
}

void RunController::resume() {
  if (state_ != State::Paused) return;
  worker_->paused = false;
  rateEstimate_ = 0.0;
  lastWallMs_ = wall_.elapsed();
  setState(State::Running);
}

void RunController::stop() {
  if (state_ == State::Idle) return;
  worker_->cancel = true;
  worker_->paused = false;
}

void RunController::setSpeed(double x) { worker_->speed = x < 0 ? 0.0 : x; }

}  // namespace starcal::gui
