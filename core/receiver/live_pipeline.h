// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file live_pipeline.h
/// LivePipeline: the receiver side of a live session or a replay, wired once for every front
/// end (`starcal-cli live|replay`, the workbench's SessionController):
///   received chunk -> [RecordingWriter] -> LiveSession -> Pipeline (EngineFeeder, observers, recorder)
/// built from the recording header (docs/live.md, section 4), so that a live session and the
/// replay of its recording compute the same estimates bit for bit. On top of the feeder it
/// keeps what a plot needs, in the layout of SimulationRun: history rows (estimate, sigma and,
/// when the source sends truth, the truth; NaN otherwise) and one innovation row per star.
/// Plain C++20, no Qt, no clock: the caller passes receipt times (ns of a monotonic clock).
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "guidance/guidance_observer.h"
#include "judge.h"
#include "noise/noise_observer.h"
#include "pipeline/engine_feeder.h"
#include "pipeline/pipeline.h"
#include "receiver/live_session.h"
#include "receiver/recording.h"
#include "run_result.h"
#include "stars/star_reference.h"
#include "uncertainty_budget.h"

namespace starcal::live {

struct PipelineOptions {
  double historyInterval = 1.0;        ///< s of engine time between history rows; 0 = none
  std::size_t maxHistoryRows = 20000;  ///< decimated beyond (DecimatedHistory)
  bool keepInnovations = true;
  /// Called for every history row / innovation as it is produced; may be empty.
  std::function<void(const HistoryRow&)> onRow;
  std::function<void(const InnovationRow&)> onInnovation;
  FeederOptions feeder;                 ///< its alignFromData is forced (EngineFeeder::receiver)
  bool guidance = true;                 ///< follow the plan and say what to do (guidance/guidance_observer.h)
  double observabilityInterval = 60.0;  ///< s of engine time between observability messages (0 = never)
  std::size_t maxMessages = 10000;      ///< messages kept for takeMessages()
  /// Unidentified spots are identified against the scenario's catalogue (stars/star_identifier.h):
  /// tracking from the current attitude and installation once aligned, lost in space before and after
  /// a loss.
  IdentifierOptions identifier{};
  /// When a write of the recording fails (a full disk): false (the default) stops the session
  /// there (recordingStopped(), nothing more is applied); true goes on calibrating without the
  /// recording (the operator asked for it: `live --continue-without-recording`).
  bool continueWithoutRecording = false;
};

/// Chunk latency (arrival to the end of its processing) in 0.01 ms bins up to 100 ms.
class LatencyHistogram {
 public:
  void add(double ms);
  double quantile(double q) const;  ///< ms (upper edge of the bin), 0 before the first chunk
  double max() const { return max_; }
  std::uint64_t count() const { return n_; }
  /// {"chunks", "p50", "p99", "p999", "max"} in ms.
  nlohmann::json toJson() const;

 private:
  std::vector<std::uint64_t> hist_ = std::vector<std::uint64_t>(10001, 0);  // last = overflow
  std::uint64_t n_ = 0;
  double max_ = 0.0;
};

class LivePipeline {
 public:
  /// The live options a scenario implies: zero-velocity interval and sigma, star-noise override.
  static LiveOptions optionsFor(const Scenario& sc, LiveOptions base = {});
  /// The recording header of a session of sc (its seed) received at listen: what the
  /// pipeline is built from, written first into a recording.
  static nlohmann::json header(const Scenario& sc, const LiveOptions& lo, const std::string& listen);

  /// Builds session and feeder from a header (InputError/json errors for a bad one).
  explicit LivePipeline(const nlohmann::json& header, PipelineOptions opt = {});
  ~LivePipeline();
  LivePipeline(const LivePipeline&) = delete;
  LivePipeline& operator=(const LivePipeline&) = delete;

  /// Records every chunk applied from now on into a new file (InputError when it exists).
  void record(const std::string& path);
  /// The recording's failure ("FILE: recording write failed (...) after K bytes were kept"), ""
  /// while it is well or when there is none.
  std::string recordingError() const;
  /// The recording failed and the session stopped there (continueWithoutRecording false).
  bool recordingStopped() const { return recordingStopped_; }
  /// Removes the recording file it created (a derived file whose writing failed: `calibrate
  /// --out`, whose logs remain); nothing more is recorded.
  void discardRecording();
  /// A chunk as received (or as read back from a recording): recorded when recording, handed
  /// to the session (applyRecord), and the events drained into the feeder.
  void apply(RecordKind kind, std::int64_t rx_ns, const std::uint8_t* p, std::size_t n);
  void apply(const Record& r);
  /// Time passes without data. When the session holds frames for reordering, records a Tick
  /// and applies it; returns whether it did.
  bool tick(std::int64_t now_ns);
  /// End of the session: releases what is held, drains, closes the recording (its end record).
  void finish();
  void flushRecording();

  LiveSession& session() { return *session_; }
  const LiveSession& session() const { return *session_; }
  EngineFeeder& feeder() { return *feeder_; }
  const EngineFeeder& feeder() const { return *feeder_; }
  /// Operator messages since the last call (the session's status events, the alignment, step
  /// checks, observability), oldest first.
  std::vector<StatusEvent> takeMessages();
  /// Whether the source sent its truth (a simulated device).
  bool hasTruth() const { return pipe_->truth().has_value(); }
  /// The plan's guidance (null when off or the plan cannot be followed).
  const Guidance* guidance() const;
  std::uint64_t stepWarnings() const;
  /// The spot identifier, once a frame with spots came (nullptr before).
  const StarIdentifier* identifier() const;
  /// The summary of the session in the core layout (runSummaryJson) with "truth" and "error" null
  /// when the source sent no truth, plus "link", "guidance" (step checks), "observability" (per
  /// state degree), the alignment, the time offset, attitude updates and identification.
  nlohmann::json summaryJson() const;
  const Scenario& scenario() const { return sc_; }  ///< resolved (Simulator::scenario())
  std::uint64_t seed() const { return seed_; }
  const nlohmann::json& headerJson() const { return header_; }
  const RecordingWriter* recording() const { return rec_.get(); }
  /// Sigma of every state at the start (for observabilityStatus); after the alignment, its own.
  const StateVec& sigma0() const { return feeder_->sigma0(); }
  /// Plan duration, s.
  double duration() const;

  /// The estimate now, with the truth when the latest truth is for this time (else NaN).
  HistoryRow current() const;
  /// The end of the session for judgeSession (core/judge.h): the feeder's result and summary (with the
  /// link), the initial sigma, the plan's length, the session's own stop reason and, once aligned, the
  /// filter at the end. The caller adds the star statistics, its targets and an operator's stop.
  SessionEnd end() const;
  /// The session so far in the layout of SimulationRun::finish: final estimate and sigma, the
  /// truth (NaN when the source sent none), history, innovations, counters, spans, the noise
  /// evidence.
  RunResult result(bool cancelled) const;

 private:
  /// The feeder's result with the truth of the last TruthEvent (zero when none) and the noise
  /// evidence.
  RunResult finalResult() const;
  nlohmann::json header_;
  Scenario sc_;
  std::uint64_t seed_ = 0;
  PipelineOptions opt_;
  std::unique_ptr<MessageLog> log_;
  std::unique_ptr<LiveSession> session_;
  std::unique_ptr<EngineFeeder> feeder_;
  std::unique_ptr<Pipeline> pipe_;
  std::unique_ptr<GuidanceObserver> guidance_;
  std::unique_ptr<ObservabilityMessenger> obsMessages_;
  std::unique_ptr<noise::NoiseObserver> noise_;  // the verdict's noise check (RunResult::noise)
  std::unique_ptr<RecordingWriter> rec_;
  bool recordingStopped_ = false;
  /// After a write of the recording: on a failure, stops the session unless told to go on.
  void checkRecording();
};

}  // namespace starcal::live

namespace starcal {
/// The inputs of a receiver (live session, replay, device logs) at its end for its uncertainty
/// budget (core/uncertainty_budget.h): receiver, its sigma0, the time-offset state's estimate,
/// where its star references came from (STAR_DEFINE: exact; catalogue ids or attitudes: a
/// catalogue) and its clock fits.
BudgetInputs receiverBudgetInputs(const live::LivePipeline& p);
}  // namespace starcal
