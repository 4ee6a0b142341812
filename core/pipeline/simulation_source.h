// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file simulation_source.h
/// A simulation as a DataSource: the same events runSimulation feeds the engine (IMU samples,
/// star frames, velocity references), plus the truth at every star frame and at the end.
#include <deque>
#include <memory>
#include <vector>

#include "pipeline/events.h"
#include "simulator.h"

namespace starcal::live {

class SimulationSource : public DataSource, public TruthSource {
 public:
  /// grouping: how nextBatch may group samples when the consumer allows it (docs/algorithm.md,
  /// "Sample pairs", "Sample blocks"); source: where the simulator's stars come from (null: the
  /// scenario's, makeStarSource).
  SimulationSource(const Scenario& sc, std::uint64_t seed, SampleGrouping grouping = SampleGrouping::Single,
                   std::unique_ptr<StarSource> source = nullptr);
  bool next(Event& out) override;
  bool ended() const override { return done_ && q_.empty(); }
  /// Groups of samples when hints.group (Pair: two when the first is an odd one with nothing after
  /// it and no row due on it; Block: the samples up to the next star frame, velocity reference or
  /// row, at most kMaxBlock), else one sample's events (nextSample). sampleEnd: every batch that
  /// holds a sample.
  bool nextBatch(EventBatch& out, const BatchHints& hints) override;
  static constexpr std::size_t kMaxBlock = 1000;
  /// The truth at the time of the last sample (the simulator's).
  TruthEvent truthNow() const override;
  /// Every event of the next sample (the sample first, then its star frame, truth and velocity
  /// reference), or the final truth alone; false when nothing is left.
  bool nextSample(std::vector<Event>& out);
  /// The next IMU sample alone, with the events that follow it (its star frame, truth and
  /// velocity reference, as nextSample orders them) appended to `after`; at the end, false and the
  /// final truth appended once. Not to be mixed with next() while next() holds queued events.
  bool nextImu(ImuSample& s, std::vector<Event>& after);
  Simulator& simulator() { return sim_; }
  const Simulator& simulator() const { return sim_; }

 private:
  /// The events that follow sample s (its star frame and truth, its velocity reference).
  void eventsAfter(const ImuSample& s, std::vector<Event>& out);
  Simulator sim_;
  std::shared_ptr<const ImuErrors> imuTruth_;  ///< the truth's IMU model, shared by every TruthEvent
  SampleGrouping grouping_;
  std::deque<Event> q_;
  std::vector<Event> second_;
  std::int64_t emitted_ = 0;  // IMU samples handed out
  bool done_ = false;
};

}  // namespace starcal::live
