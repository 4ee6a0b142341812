// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file pipeline.h
/// The one loop of every session, whatever its source (docs/README.md, "One star observation, hop by
/// hop"): events pulled from a DataSource go to the EngineFeeder (alignment, gap bridging, the
/// engine), then to the observers (operator guidance, observability messages, a simulation's
/// least-squares baseline), and the history rows and star innovations go to the RunRecorder.
/// SimulationRun (a simulation) and LivePipeline (a live link, a recording, device logs) are this
/// loop with their source. Plain C++20; one thread drives it.
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <vector>

#include "pipeline/engine_feeder.h"
#include "pipeline/events.h"
#include "pipeline/run_recorder.h"
#include "plan.h"

namespace starcal::live {

/// Something that watches the event stream after the feeder has taken each event: it reads the
/// feeder (the engine, the alignment) and writes to the session's MessageLog, and never feeds
/// anything back.
class EventObserver {
 public:
  virtual ~EventObserver() = default;
  /// After the feeder took e.
  virtual void onEvent(const Event& e, const EngineFeeder& f) = 0;
  /// After the feeder took n consecutive unflagged samples at once (a simulation's block or pair);
  /// only called when no observer needsSingleSamples().
  virtual void onSamples(const ImuSample* s, std::size_t n, const EngineFeeder& f) {
    for (std::size_t i = 0; i < n; ++i) onEvent(Event(ImuEvent{s[i], 0}), f);
  }
  /// True when it must see every sample on its own with the engine's state after it (guidance):
  /// the pipeline then feeds samples one at a time.
  virtual bool needsSingleSamples() const { return false; }
};

struct PipelineRows {
  double historyInterval = 1.0;        ///< s of engine time between history rows; 0 = none
  std::size_t maxHistoryRows = 20000;  ///< decimated beyond (DecimatedHistory)
  bool keepInnovations = true;
  /// Handed every history row / innovation as it is produced (live plots); may be empty.
  std::function<void(const HistoryRow&)> onRow;
  std::function<void(const InnovationRow&)> onInnovation;
};

class Pipeline {
 public:
  /// feeder: the engine's driver (owned by the caller, outlives the pipeline); plan: the plan the
  /// rows' segment numbers refer to; truth: a source that knows the truth at its latest event (a
  /// simulation), else null (the truth comes as TruthEvents, or not at all).
  Pipeline(EngineFeeder& feeder, const Plan& plan, const PipelineRows& rows, const TruthSource* truth = nullptr);
  /// Observers are called in the order they were added; they must outlive the pipeline.
  void addObserver(EventObserver& o);

  /// The loop: pulls batches from src and feeds them until src has nothing now, or until at least
  /// maxSamples IMU samples were fed. Returns the samples fed.
  std::int64_t pump(DataSource& src, std::int64_t maxSamples = std::numeric_limits<std::int64_t>::max());
  /// One event, as pump() feeds it.
  void feed(const Event& e);
  /// The end of the data: the history row still due is taken.
  void finish();
  /// Takes a history row now, stamped t (a simulation's row at t = 0, before the first sample).
  void takeRow(double t);

  /// The estimate now, with the truth when it is known for this time (else NaN).
  HistoryRow row() const;
  const RunRecorder& recorder() const { return rec_; }
  const Trajectory& trajectory() const { return traj_; }
  const EngineFeeder& feeder() const { return feeder_; }
  /// The last truth seen (TruthEvent, or the truth source's at the last row), none without truth.
  const std::optional<TruthEvent>& truth() const { return truth_; }
  /// The result so far: the feeder's estimate, the truth (NaN when the source sent none), the
  /// history, innovations and segment spans.
  RunResult result(bool cancelled) const;

 private:
  void feedBatch(const EventBatch& b);
  void afterImu(double t, double dt);
  void pushRow();
  bool singles() const;
  EngineFeeder& feeder_;
  Trajectory traj_;
  RunRecorder rec_;
  const TruthSource* truthSrc_;
  std::vector<EventObserver*> observers_;
  std::optional<TruthEvent> truth_;
  EventBatch batch_;
  bool pending_ = false;
  double lastTruthT_ = 0.0, lastDt_ = 0.01, lastT_ = 0.0;
};

}  // namespace starcal::live
