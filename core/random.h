// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file random.h
/// A fast, seeded, platform-independent generator: xoshiro256** for bits and a
/// 128-layer Marsaglia-Tsang ziggurat for standard normals. The simulation draws
/// several normals per IMU sample; std::normal_distribution is too slow for the
/// 20 ms budget of a 1000 s run and its output is library-specific.
#include <cstdint>

namespace starcal {

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 1) { reseed(seed); }
  void reseed(std::uint64_t seed);
  /// 64 uniformly distributed bits.
  std::uint64_t next();
  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Uniform in [a, b).
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  /// Standard normal N(0, 1).
  double normal();
  /// Derives an independent seed for sub-stream k (SplitMix64 of seed and k).
  static std::uint64_t deriveSeed(std::uint64_t seed, std::uint64_t k);

 private:
  std::uint64_t s_[4];
};

}  // namespace starcal
