// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file runcontroller.h
/// Runs a simulated calibration on a worker QThread (worker-object pattern). The worker drives
/// the simulator and the engine sample by sample (as core/session.cpp does) so it can pause,
/// pace the run at x1 ... x1000 or run as fast as possible, and cancel through atomics. Results
/// reach the GUI thread in batches, at most one every 40 ms.
#include <atomic>
#include <memory>
#include <vector>

#include <QElapsedTimer>
#include <QObject>
#include <QThread>

#include "session.h"

namespace starcal::gui {

struct RunBatch {
  std::vector<HistoryRow> rows;
  std::vector<InnovationRow> innovations;
  double simTime = 0.0;   ///< s
  double fraction = 0.0;  ///< of the plan
};
using RunBatchPtr = std::shared_ptr<const RunBatch>;
using RunResultPtr = std::shared_ptr<const RunResult>;

class SimWorker : public QObject {
  Q_OBJECT
 public:
  std::atomic<bool> cancel{false};
  std::atomic<bool> paused{false};
  std::atomic<double> speed{0.0};  ///< x real time; 0 = as fast as possible
  int batchIntervalMs = 40;

 public slots:
  void run(const starcal::Scenario& sc, quint64 seed, double historyInterval);

 signals:
  void batch(starcal::gui::RunBatchPtr b);
  void finished(starcal::gui::RunResultPtr r);
  void failed(const QString& message);
};

class RunController : public QObject {
  Q_OBJECT
 public:
  enum class State { Idle, Running, Paused };
  Q_ENUM(State)

  explicit RunController(QObject* parent = nullptr);
  ~RunController() override;  ///< stops the run and waits for the thread

  State state() const { return state_; }
  double speed() const { return worker_->speed.load(); }
  /// Last finished run (null before the first).
  RunResultPtr lastResult() const { return last_; }
  double planDuration() const { return duration_; }

 public slots:
  /// Starts a run of sc (validated first; failed() names the field). Ignored while running.
  void start(const starcal::Scenario& sc, quint64 seed);
  void pause();
  void resume();
  void stop();
  /// x real time; 0 = as fast as possible.
  void setSpeed(double x);

 signals:
  void started(double duration);
  void batchReady(starcal::gui::RunBatchPtr b);
  /// fraction of the plan done, simulated time (s), wall seconds left (-1 unknown).
  void progress(double fraction, double simTime, double secondsLeft);
  void finished(starcal::gui::RunResultPtr r);
  void failed(const QString& message);
  void stateChanged(starcal::gui::RunController::State s);

 private:
  void setState(State s);
  QThread thread_;
  SimWorker* worker_;
  State state_ = State::Idle;
  RunResultPtr last_;
  double duration_ = 0.0;
  QElapsedTimer wall_;
  double lastSim_ = 0.0, rateEstimate_ = 0.0;
  qint64 lastWallMs_ = 0;
};

}  // namespace starcal::gui

Q_DECLARE_METATYPE(starcal::gui::RunBatchPtr)
Q_DECLARE_METATYPE(starcal::gui::RunResultPtr)
Q_DECLARE_METATYPE(starcal::Scenario)
