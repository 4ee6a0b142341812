// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file noise_observer.h
/// The verdict's noise check as an observer of the event stream (pipeline/pipeline.h): every IMU
/// sample, every star update the engine took and every velocity update go to a NoiseMonitor
/// (noise_check.h), whose evidence the run's owner puts in RunResult::noise (SimulationRun,
/// LivePipeline). It only reads the feeder: the estimates are the same with it and without it,
/// and it does not ask for single samples (the pipeline's grouping, hence its numbers, stay).
#include <cstddef>

#include "noise/noise_check.h"
#include "pipeline/pipeline.h"

namespace starcal::noise {

class NoiseObserver : public live::EventObserver {
 public:
  /// sc: the resolved scenario (its plan's holds, the noise it states; NoiseMonitor).
  explicit NoiseObserver(const Scenario& sc) : monitor_(sc) {}
  void onEvent(const live::Event& e, const live::EngineFeeder& f) override;
  void onSamples(const ImuSample* s, std::size_t n, const live::EngineFeeder& f) override;
  NoiseEvidence evidence() const { return monitor_.evidence(); }

 private:
  NoiseMonitor monitor_;
  /// The engine's velocity (n) after the last event it took: a velocity update's "before" (the
  /// observer is called after the feeder, and nothing moves the velocity between two events). The
  /// first update's "before" is never used (a velocity innovation needs the update before it).
  Vec3 v_ = Vec3::Zero();
};

}  // namespace starcal::noise
