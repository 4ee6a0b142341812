// SPDX-License-Identifier: GPL-3.0-or-later
#include "noise/noise_observer.h"

namespace starcal::noise {

void NoiseObserver::onEvent(const live::Event& e, const live::EngineFeeder& f) {
  if (const auto* im = std::get_if<live::ImuEvent>(&e)) {
    // Aligning or not: the data's noise does not wait for the engine.
    monitor_.addImu(im->sample, (im->flags & live::imu_flag::kBridged) != 0);
  } else if (const auto* st = std::get_if<live::StarEvent>(&e)) {
    // The frame as the engine took it (spots identified on the source side); none while aligning.
    if (f.tookStarUpdate()) monitor_.addStars(st->frame, f.lastStarUpdate());
  } else if (std::holds_alternative<live::VelocityEvent>(e) && f.aligned()) {
    // Aligned after a velocity reference: the engine took it (the aligner consumes them otherwise,
    // and a velocity reference never completes an alignment).
    const CalibrationEngine& eng = f.engine();
    monitor_.addVelocityUpdate(eng.time(), v_, eng.velocity(), eng.attitude());
  }
  if (f.aligned()) v_ = f.engine().velocity();
}

void NoiseObserver::onSamples(const ImuSample* s, std::size_t n, const live::EngineFeeder& f) {
  monitor_.addImuBlock(s, n);
  if (f.aligned()) v_ = f.engine().velocity();
}

}  // namespace starcal::noise
