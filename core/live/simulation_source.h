// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file simulation_source.h
/// A simulation as a DataSource: the same events runSimulation feeds the engine (IMU samples,
/// star frames, velocity references), plus the truth at every star frame and at the end.
#include <deque>

#include "live_events.h"
#include "simulator.h"

namespace starcal::live {

class SimulationSource : public DataSource {
 public:
  SimulationSource(const Scenario& sc, std::uint64_t seed);
  bool next(Event& out) override;
  bool ended() const override { return done_ && q_.empty(); }
  Simulator& simulator() { return sim_; }

 private:
  TruthEvent truthNow() const;
  Simulator sim_;
  std::deque<Event> q_;
  bool done_ = false;
};

}  // namespace starcal::live
