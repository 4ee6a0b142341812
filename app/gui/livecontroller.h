// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file livecontroller.h
/// Runs a live calibration session (a device on a UDP / TCP / serial link) or the replay of a
/// recording (.scr) on a worker QThread, through the same pipeline as `starcal-cli live` and
/// `replay` (core LivePipeline, app LiveLinkRun). The worker thread runs an event loop (the
/// transports need one). Results reach the GUI thread at most every 40 ms: the RunBatch the
/// plots already consume, and a LiveSnapshot (link health, guidance, observability, operator
/// messages). A session ends on an operator stop, the link closing, the idle timeout, or the
/// session stopping itself; finished() gives the result and the reason.
#include <atomic>
#include <memory>
#include <vector>

#include <QObject>
#include <QString>
#include <QThread>

#include "guidance.h"
#include "link_health.h"
#include "live_events.h"
#include "live_session.h"
#include "runcontroller.h"
#include "scenario.h"

namespace starcal::gui {

/// What to run.
struct LiveRequest {
  enum class Mode { Live, Replay };
  Mode mode = Mode::Live;
  QString url;              ///< live: link address (docs/protocol.md, "Link addresses")
  Scenario scenario;        ///< live: the scenario the device runs (plan, star references); its seed
  QString recordPath;       ///< live: .scr file to create; empty = no recording
  QString replayPath;       ///< replay: the recording
  double idleTimeout = 5.0; ///< live: s without data (after the first) that end the session; 0 = never
  double replaySpeed = -1.0; ///< replay: x real time of the session (engine time); 0 = as fast as possible; < 0 = setSpeed()'s
  int maxBridgeSamples = 50;
};

/// Link health, guidance and observability at one moment of a session.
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
  std::vector<live::ObservabilityStatus> observability;
  /// Operator messages since the previous snapshot (status events, step checks, observability).
  std::vector<live::StatusEvent> messages;
};
using LiveSnapshotPtr = std::shared_ptr<const LiveSnapshot>;

/// How a session ended.
struct LiveEnd {
  RunResultPtr result;
  QString reason;            ///< "no data for the idle time", "stopped by the operator", ...
  bool sessionStopped = false;  ///< the session stopped itself (e.g. a gap beyond the bridge limit)
  bool truncated = false;    ///< replay: the recording ends in a partial record
  QString summaryJson;       ///< EngineFeeder::summaryJson with the link section, as the CLI writes it
};
using LiveEndPtr = std::shared_ptr<const LiveEnd>;

class LiveWorker : public QObject {
  Q_OBJECT
 public:
  LiveWorker();
  ~LiveWorker() override;
  std::atomic<bool> cancel{false};
  std::atomic<bool> paused{false};
  std::atomic<double> speed{0.0};
  int batchIntervalMs = 40;  ///< at most one batch and snapshot per interval (25 Hz)

 public slots:
  void run(const starcal::gui::LiveRequest& req);

 signals:
  void prepared(std::shared_ptr<const starcal::Scenario> sc, QString where);
  void batch(starcal::gui::RunBatchPtr b);
  void snapshot(starcal::gui::LiveSnapshotPtr s);
  void ended(starcal::gui::LiveEndPtr e);
  void failed(const QString& message);

 private:
  struct Session;
  void runReplay(const LiveRequest& req);
  void startLive(const LiveRequest& req);
  void publish(Session& s, bool force);
  void endSession(const QString& reason, bool cancelled);
  std::unique_ptr<Session> s_;
};

class LiveController : public QObject {
  Q_OBJECT
 public:
  enum class State { Idle, Running, Paused };
  Q_ENUM(State)
  explicit LiveController(QObject* parent = nullptr);
  ~LiveController() override;  ///< stops the session and waits for the thread

  State state() const { return state_; }
  bool isReplay() const { return mode_ == LiveRequest::Mode::Replay; }
  LiveEndPtr lastEnd() const { return last_; }
  LiveSnapshotPtr lastSnapshot() const { return snap_; }
  /// The address in use while a live session runs (with the port actually bound).
  QString where() const { return where_; }
  /// Plan duration of the running session, s (0 before it started).
  double planDuration() const { return duration_; }
  /// Checks a request without starting it: the link address (core LinkUrl parser, plus what a
  /// TCP client needs), the recording path and the replay file. Empty = fine.
  static QString validate(const LiveRequest& req);
  /// The link part of validate(): address, idle timeout, recording path.
  static QString validateLink(const QString& url, double idleTimeout, const QString& recordPath);

 public slots:
  /// Starts the request (validated first; failed() gives the reason). Ignored unless idle.
  void start(const starcal::gui::LiveRequest& req);
  /// Replay only (a device does not wait): pause, resume.
  void pause();
  void resume();
  void stop();
  /// Replay pace in x real time of the session (engine time); 0 = as fast as possible.
  void setSpeed(double x);

 signals:
  void started(std::shared_ptr<const starcal::Scenario> sc, QString where);
  void batchReady(starcal::gui::RunBatchPtr b);
  void snapshotReady(starcal::gui::LiveSnapshotPtr s);
  void progress(double fraction, double engineTime, double secondsLeft);
  void finished(starcal::gui::LiveEndPtr e);
  void failed(const QString& message);
  void stateChanged(starcal::gui::LiveController::State s);

 private:
  void setState(State s);
  QThread thread_;
  LiveWorker* worker_;
  State state_ = State::Idle;
  LiveRequest::Mode mode_ = LiveRequest::Mode::Live;
  LiveEndPtr last_;
  LiveSnapshotPtr snap_;
  QString where_;
  double duration_ = 0.0;
};

}  // namespace starcal::gui

Q_DECLARE_METATYPE(starcal::gui::LiveRequest)
Q_DECLARE_METATYPE(starcal::gui::LiveSnapshotPtr)
Q_DECLARE_METATYPE(starcal::gui::LiveEndPtr)
Q_DECLARE_METATYPE(std::shared_ptr<const starcal::Scenario>)
