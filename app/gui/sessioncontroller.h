// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file sessioncontroller.h
/// One controller over a source: a simulation of the scenario, the replay of a recording (.scr)
/// or a live session with a device on a UDP / TCP / serial link. Every source runs on the same
/// worker QThread (worker-object pattern; the thread runs an event loop, which the transports
/// need) through the core pipeline that `starcal-cli run`, `replay` and `live` use:
/// SimulationRun (SimulationSource -> EngineFeeder -> RunRecorder) or LivePipeline
/// (LiveSession -> EngineFeeder -> RunRecorder). Simulation and replay are paced by engine time
/// (x1 ... x1000, or as fast as possible), can pause and are cancelled through atomics; a live
/// session runs at the device's pace. Results reach the GUI thread at most every 40 ms: the
/// RunBatch the plots consume and, for replays and live sessions, a LiveSnapshot (link health,
/// guidance, observability, operator messages). A session ends at the end of the plan or of the
/// recording, on an operator stop, the link closing, the idle timeout, or the session stopping
/// itself; finished() gives the result, the reason and the summary JSON (with its verdict).
#include <atomic>
#include <memory>
#include <vector>

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QThread>

#include <nlohmann/json.hpp>

#include "design.h"
#include "guidance/guidance.h"
#include "judge.h"
#include "link/link_health.h"
#include "live/live_link.h"
#include "pipeline/events.h"
#include "pipeline/run_recorder.h"
#include "pipeline/simulation_run.h"
#include "receiver/live_session.h"
#include "run_result.h"
#include "scenario.h"
#include "uncertainty_budget.h"

namespace starcal::gui {

/// Rows and innovations since the previous batch.
struct RunBatch {
  std::vector<HistoryRow> rows;
  std::vector<InnovationRow> innovations;
  double simTime = 0.0;   ///< s, engine time
  double fraction = 0.0;  ///< of the plan
};
using RunBatchPtr = std::shared_ptr<const RunBatch>;
using RunResultPtr = std::shared_ptr<const RunResult>;

/// What to run.
struct SessionRequest {
  enum class Mode { Simulation, Replay, Live };
  Mode mode = Mode::Simulation;
  Scenario scenario;   ///< simulation: what to simulate; live: the plan and star references of the session
  quint64 seed = 1;    ///< simulation only (a replay or live session has no seed)
  QString url;         ///< live: link address (docs/protocol.md, "Link addresses")
  QString recordPath;  ///< live: .scr file to create; empty = no recording
  QString replayPath;  ///< replay: the recording
  double idleTimeout = app::kDefaultIdleTimeoutS;  ///< live: s without data that end the session; 0 = never
  double speed = -1.0;  ///< simulation, replay: x real time (engine time); 0 = as fast as possible; < 0 = setSpeed()'s
  int maxBridgeSamples = 50;
};

/// Link health, guidance and observability at one moment of a replay or live session.
struct LiveSnapshot {
  bool replay = false;
  QString where;            ///< the address in use (bound port) or the recording
  double engineTime = 0.0;  ///< s, last IMU sample
  double duration = 0.0;    ///< s, of the plan
  double wallSeconds = 0.0;
  double lastDataAge = -1.0;  ///< s since the last chunk (live), -1 before the first
  std::string device, firmware;
  bool simulated = false, hasTruth = false;
  link::DecoderCounters decoder;
  live::LiveCounters session;
  EngineCounters engine;
  std::vector<std::pair<link::StreamKey, link::StreamStats>> streams;
  std::uint64_t recordedBytes = 0, recordedRecords = 0;
  std::uint64_t chunks = 0;
  double latencyP50Ms = 0.0, latencyP99Ms = 0.0, latencyMaxMs = 0.0;
  // guidance
  bool hasGuidance = false;
  live::GuidanceState guidance;
  std::vector<live::GuidanceStep> steps;
  std::vector<live::StepCheck> checks;
  std::uint64_t stepWarnings = 0;
  std::vector<ObservabilityStatus> observability;
  /// Operator messages since the previous snapshot (status events, step checks, observability).
  std::vector<live::StatusEvent> messages;
  /// The next best maneuver (core/design.h, on the default two-axis table, checked against the
  /// session's plan) from the engine's covariance at session time nextBestTime, computed on the
  /// worker at most every kNextBestInterval s of session time (and at the end); null before the
  /// engine has started (aligned).
  std::shared_ptr<const ManeuverSuggestion> nextBest;
  double nextBestTime = -1.0;
  /// A simulation's snapshot: only engineTime, duration and nextBest are filled (a simulation has
  /// no link and no guidance; its snapshots are sent when a new suggestion is ready).
  bool simulationOnly = false;
};
/// s of session time between two next-best-maneuver computations (each is about 20 short
/// covariance predictions, a few ms of the worker's time), and at least this many ms of wall time.
inline constexpr double kNextBestInterval = 10.0;
inline constexpr int kNextBestWallMs = 500;
using LiveSnapshotPtr = std::shared_ptr<const LiveSnapshot>;

/// How a session ended.
struct SessionEnd {
  SessionRequest::Mode mode = SessionRequest::Mode::Simulation;
  RunResultPtr result;
  QString reason;               ///< "end of the plan", "no data for the idle time", "stopped by the operator", ...
  bool sessionStopped = false;  ///< the session stopped itself (e.g. a gap beyond the bridge limit)
  bool truncated = false;       ///< replay: the recording ends in a partial record
  QString summaryJson;  ///< the summary as the CLI writes it (run: runSummaryJson; replay/live: with the link section)
  /// The run's uncertainty budget (core/uncertainty_budget.h), computed on the worker after the
  /// data ended; null when the session was stopped by the operator.
  std::shared_ptr<const UncertaintyBudget> budget;
  /// The next best maneuver from the final covariance (null when the engine never started).
  std::shared_ptr<const ManeuverSuggestion> nextBest;
  /// The session judged as starcal-cli judges it (core/judge.h): the verdict, the summary with
  /// "verdict", "result" and "next_best_maneuver" (summaryJson is its text), the targets and the
  /// tolerance applied. Set on every end the worker sends.
  std::shared_ptr<const SessionJudgement> judgement;
};
using SessionEndPtr = std::shared_ptr<const SessionEnd>;

class SessionWorker : public QObject {
  Q_OBJECT
 public:
  SessionWorker();
  ~SessionWorker() override;
  std::atomic<bool> cancel{false};
  std::atomic<bool> paused{false};
  std::atomic<double> speed{0.0};  ///< x real time; 0 = as fast as possible
  int batchIntervalMs = 40;        ///< at most one batch and snapshot per interval (25 Hz)

 public slots:
  void run(const starcal::gui::SessionRequest& req);

 signals:
  void prepared(std::shared_ptr<const starcal::Scenario> sc, QString where);
  void batch(starcal::gui::RunBatchPtr b);
  void snapshot(starcal::gui::LiveSnapshotPtr s);
  void ended(starcal::gui::SessionEndPtr e);
  void failed(const QString& message);
  /// The data ended; the uncertainty budget's twin runs and Monte Carlo check follow.
  void budgetStarted();

 private:
  struct Session;
  /// The budget of a finished session into e (and its JSON into the summary); not when cancelled.
  void addBudget(SessionEnd& e, const BudgetInputs& in, nlohmann::json& summary, bool cancelled);
  /// Judges the session's end (core/judge.h) into e: its judgement, summaryJson and, when the judge
  /// computed one, the final next best maneuver.
  static void judge(SessionEnd& e, starcal::SessionEnd end);
  void runSimulation(const SessionRequest& req);
  void runReplay(const SessionRequest& req);
  void startLive(const SessionRequest& req);
  /// The paced loop of simulations and replays: step() until it returns false, holding engine
  /// time to x speed of the wall clock, pausing and cancelling; publish(force) while waiting.
  /// Returns true when cancelled.
  template <class Step, class Now, class Publish>
  bool paced(Step step, Now now, Publish publish);
  void publish(Session& s, bool force);
  void endSession(const QString& reason, bool cancelled);
  std::unique_ptr<Session> s_;
};

class SessionController : public QObject {
  Q_OBJECT
 public:
  enum class State { Idle, Running, Paused };
  Q_ENUM(State)
  using Mode = SessionRequest::Mode;
  explicit SessionController(QObject* parent = nullptr);
  ~SessionController() override;  ///< stops the session and waits for the thread

  State state() const { return state_; }
  /// The source of the running session, or of the last one.
  Mode mode() const { return mode_; }
  bool isReplay() const { return mode_ == Mode::Replay; }
  bool isLive() const { return mode_ == Mode::Live; }
  SessionEndPtr lastEnd() const { return last_; }
  /// Result of the last finished session (null before the first).
  RunResultPtr lastResult() const { return last_ ? last_->result : nullptr; }
  LiveSnapshotPtr lastSnapshot() const { return snap_; }
  /// The address in use while a live session runs (with the port actually bound), or the recording.
  QString where() const { return where_; }
  /// Plan duration of the running session, s (0 before it started).
  double planDuration() const { return duration_; }
  double speed() const { return worker_->speed.load(); }
  /// Checks a request without starting it: the scenario (simulation, live), the link address (core
  /// LinkUrl parser, plus what a TCP client needs), the recording path and the replay file. Empty = fine.
  static QString validate(const SessionRequest& req);
  /// The link part of validate(): address, idle timeout, recording path.
  static QString validateLink(const QString& url, double idleTimeout, const QString& recordPath);

 public slots:
  /// Starts the request (validated first; failed() gives the reason). Ignored unless idle.
  void start(const starcal::gui::SessionRequest& req);
  /// Simulation and replay only (a device does not wait): pause, resume.
  void pause();
  void resume();
  void stop();
  /// Pace of simulations and replays in x real time (engine time); 0 = as fast as possible.
  void setSpeed(double x);

 signals:
  void started(std::shared_ptr<const starcal::Scenario> sc, QString where);
  void batchReady(starcal::gui::RunBatchPtr b);
  void snapshotReady(starcal::gui::LiveSnapshotPtr s);
  /// fraction of the plan done, engine time (s), wall seconds left (-1 unknown).
  void progress(double fraction, double engineTime, double secondsLeft);
  void finished(starcal::gui::SessionEndPtr e);
  void failed(const QString& message);
  void stateChanged(starcal::gui::SessionController::State s);
  /// The data ended and the uncertainty budget is being computed (finished() follows).
  void budgetStarted();

 private:
  void setState(State s);
  QThread thread_;
  SessionWorker* worker_;
  State state_ = State::Idle;
  Mode mode_ = Mode::Simulation;
  SessionEndPtr last_;
  LiveSnapshotPtr snap_;
  QString where_;
  double duration_ = 0.0;
  // engine seconds per wall second, for the time left of an unpaced run
  QElapsedTimer wall_;
  double lastT_ = 0.0, rateEstimate_ = 0.0;
  qint64 lastWallMs_ = 0;
};

}  // namespace starcal::gui

Q_DECLARE_METATYPE(starcal::gui::RunBatchPtr)
Q_DECLARE_METATYPE(starcal::gui::RunResultPtr)
Q_DECLARE_METATYPE(starcal::gui::SessionRequest)
Q_DECLARE_METATYPE(starcal::gui::LiveSnapshotPtr)
Q_DECLARE_METATYPE(starcal::gui::SessionEndPtr)
Q_DECLARE_METATYPE(std::shared_ptr<const starcal::Scenario>)
Q_DECLARE_METATYPE(starcal::Scenario)
