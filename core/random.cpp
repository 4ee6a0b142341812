// SPDX-License-Identifier: GPL-3.0-or-later
#include "random.h"

#include <array>
#include <cmath>

namespace starcal {
namespace {

std::uint64_t splitmix(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Ziggurat tables for the normal density f(x) = exp(-x^2/2), 128 layers.
struct Ziggurat {
  static constexpr int kN = 128;
  static constexpr double kR = 3.442619855899;       // start of the tail
  static constexpr double kV = 9.91256303526217e-3;  // area of each layer
  std::array<double, kN + 1> x{};                    // layer edges, x[0] = V/f(R) (base), x[kN] = 0
  std::array<double, kN + 1> f{};                    // f(x[i])
  Ziggurat() {
    const double fr = std::exp(-0.5 * kR * kR);
    x[0] = kV / fr;
    x[1] = kR;
    for (int i = 2; i < kN; ++i) {
      x[i] = std::sqrt(-2.0 * std::log(kV / x[i - 1] + std::exp(-0.5 * x[i - 1] * x[i - 1])));
    }
    x[kN] = 0.0;
    for (int i = 0; i <= kN; ++i) f[i] = std::exp(-0.5 * x[i] * x[i]);
  }
};

const Ziggurat& zig() {
  static const Ziggurat z;
  return z;
}

}  // namespace

void Rng::reseed(std::uint64_t seed) {
  std::uint64_t x = seed;
  for (auto& s : s_) s = splitmix(x);
  zx_ = zig().x.data();
}

double Rng::normalSlow(std::uint64_t first) {
  const Ziggurat& z = zig();
  for (bool again = false;; again = true) {
    const std::uint64_t bits = again ? next() : first;
    const int i = static_cast<int>(bits & 0x7f);  // layer
    const double sign = (bits & 0x80) ? -1.0 : 1.0;
    const double u = static_cast<double>(bits >> 11) * 0x1.0p-53;  // [0,1)
    const double xx = u * z.x[i];
    if (xx < z.x[i + 1]) return sign * xx;  // inside the rectangle core
    if (i == 0) {
      // Tail beyond R (Marsaglia 1964).
      double a, b;
      do {
        a = -std::log(1.0 - uniform()) / Ziggurat::kR;
        b = -std::log(1.0 - uniform());
      } while (2.0 * b < a * a);
      return sign * (Ziggurat::kR + a);
    }
    // Wedge: accept under the density.
    const double y = z.f[i] + uniform() * (z.f[i + 1] - z.f[i]);
    if (y < std::exp(-0.5 * xx * xx)) return sign * xx;
  }
}

std::uint64_t Rng::deriveSeed(std::uint64_t seed, std::uint64_t k) {
  std::uint64_t x = seed ^ (0xd1b54a32d192ed03ULL * (k + 1));
  splitmix(x);
  return splitmix(x);
}

}  // namespace starcal
