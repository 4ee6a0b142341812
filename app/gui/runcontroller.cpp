// SPDX-License-Identifier: GPL-3.0-or-later
#include "runcontroller.h"

#include <optional>
#ifdef __linux__
#include <sys/resource.h>
#include <unistd.h>
#endif
#include <thread>

#include "session.h"

namespace starcal::gui {

void SimWorker::run(const Scenario& sc, quint64 seed, double historyInterval) {
#ifdef __linux__
  // The engine runs flat out at full speed; the GUI thread must win the CPU when both want it.
  // (QThread priorities are no-ops under SCHED_OTHER; a per-thread nice value is not.)
  static thread_local bool niced = [] { return setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), 5) == 0; }();
  (void)niced;
#endif
  try {
    // The same loop as runSimulation (core/session.cpp), stepped 16 samples at a time so that
    // the worker can pace, pause and cancel it; rows and innovations reach the GUI in batches.
    auto pending = std::make_shared<RunBatch>();
    RunOptions opt;
    opt.historyInterval = historyInterval > 0 ? historyInterval : 1.0;
    opt.onRow = [&](const HistoryRow& row) { pending->rows.push_back(row); };
    opt.onInnovation = [&](const InnovationRow& ir) { pending->innovations.push_back(ir); };
    SimulationRun run(sc, seed, opt);
    const double duration = run.duration();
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
    bool cancelled = false;
    while (run.step(16)) {
      const double t = run.time();
      if (cancel.load(std::memory_order_relaxed)) {
        cancelled = true;
        break;
      }
      if (paused.load()) {
        flush(t);
        while (paused.load() && !cancel.load()) std::this_thread::sleep_for(std::chrono::milliseconds(10));
        pace.restart();
        paceSim = t;
      }
      const double sp = speed.load(std::memory_order_relaxed);
      if (sp != paceSpeed) {
        paceSpeed = sp;
        pace.restart();
        paceSim = t;
      }
      if (sp > 0) {
        for (;;) {
          const double ahead = (t - paceSim) / sp - pace.nsecsElapsed() * 1e-9;  // wall seconds
          if (ahead <= 0 || cancel.load() || paused.load() || speed.load() != sp) break;
          if (flushTimer.elapsed() >= batchIntervalMs) flush(t);
          std::this_thread::sleep_for(std::chrono::microseconds(static_cast<long>(std::min(ahead, 0.01) * 1e6)));
        }
      }
      if (flushTimer.elapsed() >= batchIntervalMs) flush(t);
    }
    auto res = std::make_shared<RunResult>(run.finish(cancelled));
    flush(run.time());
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
