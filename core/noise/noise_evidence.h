// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file noise_evidence.h
/// What a run's data show of its noise (NoiseMonitor's evidence, RunResult::noise), on its own so
/// that run_result.h needs neither the monitor nor the verdict (no include cycle: noise_check.cpp
/// builds the verdict's reasons, and verdict.h includes run_result.h).
#include <cstdint>
#include <string>
#include <vector>

#include "attitude.h"

namespace starcal::noise {

/// One noise term: what the scenario states and what the data show.
struct NoiseTermCheck {
  std::string term;            ///< "arw", "vrw", "star_noise"
  std::string key;             ///< the scenario key the filter took it from, e.g. "imu.arw_deg_sqrt_h"
  std::string unit;            ///< the key's unit ("deg/sqrt(h)", "ug/sqrt(Hz)", "arcsec (3 sigma)")
  std::string source;          ///< what the data value comes from (one phrase)
  int axes = 3;                ///< 3: x y z of m; 1: one value (the star noise, in x)
  Vec3 stated = Vec3::Zero();  ///< in unit
  Vec3 data = Vec3::Zero();    ///< in unit
  double relSigma = 0.0;       ///< relative 1-sigma of data (each axis about the same)
  std::uint64_t count = 0;     ///< differences or residuals used
  std::uint64_t outliers = 0;  ///< left out
  bool measured = false;       ///< enough data to judge (count >= 30, relSigma <= 0.15)
};

struct NoiseEvidence {
  double staticSeconds = 0.0;  ///< IMU data in static segments
  std::vector<NoiseTermCheck> terms;
};

}  // namespace starcal::noise
