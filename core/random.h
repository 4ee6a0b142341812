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
  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }
  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Uniform in [a, b).
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  /// Standard normal N(0, 1). The rectangle test (about 98.8 % of draws) is inline; the
  /// wedges and the tail are in normalSlow, which repeats the same draw's tests.
  double normal() {
    const std::uint64_t bits = next();
    const int i = static_cast<int>(bits & 0x7f);
    const double xx = static_cast<double>(bits >> 11) * 0x1.0p-53 * zx_[i];
    if (xx < zx_[i + 1]) return (bits & 0x80) ? -xx : xx;
    return normalSlow(bits);
  }
  /// Derives an independent seed for sub-stream k (SplitMix64 of seed and k).
  static std::uint64_t deriveSeed(std::uint64_t seed, std::uint64_t k);

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  /// The rest of the ziggurat for a draw whose bits failed the rectangle test.
  double normalSlow(std::uint64_t bits);
  std::uint64_t s_[4];
  /// Ziggurat layer edges x[0..128] (x[0] = V/f(R), x[1] = R, x[128] = 0), shared and built on
  /// first use (taken in reseed, so normal() needs no initialisation check).
  const double* zx_ = nullptr;
};

}  // namespace starcal
