// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file simulation_source.h
/// A simulation as a DataSource: the same events runSimulation feeds the engine (IMU samples,
/// star frames, velocity references), plus the truth at every star frame and at the end.
#include <deque>
#include <vector>

#include "pipeline/events.h"
#include "simulator.h"

namespace starcal::live {

class SimulationSource : public DataSource {
 public:
  SimulationSource(const Scenario& sc, std::uint64_t seed);
  bool next(Event& out) override;
  bool ended() const override { return done_ && q_.empty(); }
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
  TruthEvent truthNow() const;
  /// The events that follow sample s (its star frame and truth, its velocity reference).
  void eventsAfter(const ImuSample& s, std::vector<Event>& out);
  Simulator sim_;
  std::deque<Event> q_;
  bool done_ = false;
};

}  // namespace starcal::live
