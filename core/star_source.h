// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file star_source.h
/// Where a simulation's star directions come from: the interface the simulator asks at each star
/// frame (core/simulator.h), implemented by the paper's synthetic stars (SyntheticStarSource,
/// simulator.h) and by the catalogue (sky::CatalogStarSource, sky/catalog_source.h). On its own so
/// that the sky module does not depend on the simulator.
#include <cstdint>
#include <vector>

#include "attitude.h"
#include "random.h"

namespace starcal {

/// A star as the sky presents it: its true direction in n at time t (the sky model's).
struct SkyStar {
  std::int64_t id = 0;
  Vec3 r_n = Vec3::UnitZ();
};

/// Where star directions come from. The simulator asks at each star frame which stars the
/// sensor (true attitude C_n_s) sees; C_n_i is the inertial-to-navigation rotation at t.
class StarSource {
 public:
  virtual ~StarSource() = default;
  virtual void observe(double t, const Mat3& C_n_s, const Mat3& C_n_i, Rng& rng, std::vector<SkyStar>& out) = 0;
};

}  // namespace starcal
