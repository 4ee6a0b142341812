// SPDX-License-Identifier: GPL-3.0-or-later
#include "noise/allan.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "chi2.h"
#include "error.h"

namespace starcal::noise {

std::vector<std::int64_t> tauGrid(std::int64_t maxM, int perDecade) {
  std::vector<std::int64_t> out;
  if (maxM < 1 || perDecade < 1) return out;
  for (int j = 0;; ++j) {
    const double v = std::pow(10.0, static_cast<double>(j) / perDecade);
    if (v > static_cast<double>(maxM) + 0.5) break;
    const std::int64_t m = std::llround(v);
    if (m > maxM) break;
    if (out.empty() || m > out.back()) out.push_back(m);
  }
  return out;
}

double overlappingEdf(NoiseType type, double K, double m) {
  // NIST SP 1065 (Riley 2008), section 5.3, "simple, approximate formulas for the overlapping
  // ADEV EDF" from Howe, Allan and Barnes (1981); K is the number of phase points (x), m the
  // averaging factor.
  if (!(K > 2 * m) || !(m >= 1)) return 0.0;
  const double N = K;
  double edf = 0.0;
  switch (type) {
    case NoiseType::Quantization:  // white PM
      edf = (N + 1) * (N - 2 * m) / (2 * (N - m));
      break;
    case NoiseType::White:  // white FM
      edf = (3 * (N - 1) / (2 * m) - 2 * (N - 2) / N) * 4 * m * m / (4 * m * m + 5);
      break;
    case NoiseType::Flicker:  // flicker FM
      edf = m == 1 ? 2 * (N - 2) / (2.3 * N - 4.9) : 5 * N * N / (4 * m * (N + 3 * m));
      break;
    case NoiseType::RandomWalk:  // random-walk FM
    case NoiseType::Ramp:
      edf = (N - 2) / m * ((N - 1) * (N - 1) - 3 * m * (N - 1) + 4 * m * m) / ((N - 3) * (N - 3));
      break;
  }
  // The formulas are approximations: never more than the number of terms, never below 1.
  return std::clamp(edf, 1.0, N - 2 * m);
}

double ieee952Edf(double samples, double m) {
  const double K = std::floor(samples / m);
  return K > 1 ? K - 1 : 0.0;
}

namespace {
/// Chi-square quantile: Wilson-Hilferty, refined by bisection on the exact CDF below 2000 dof
/// (where the approximation is off by more than 1e-5 relative and the incomplete gamma function
/// converges fast).
double chi2QuantileExact(double p, double dof) {
  double q = chi2Quantile(p, dof);
  if (dof > 2000) return q;
  double lo = 0.0, hi = std::max(4.0 * q, dof + 20.0 * std::sqrt(2.0 * dof) + 20.0);
  while (chi2Cdf(hi, dof) < p) hi *= 2.0;
  for (int it = 0; it < 200 && hi - lo > 1e-12 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (chi2Cdf(mid, dof) < p)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}
}  // namespace

std::array<double, 2> varianceInterval(double s2, double edf, double p) {
  if (!(edf > 0) || !std::isfinite(s2)) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan};
  }
  const double a = 0.5 * (1.0 - p);
  return {edf * s2 / chi2QuantileExact(1.0 - a, edf), edf * s2 / chi2QuantileExact(a, edf)};
}

AllanAccumulator::AllanAccumulator(int channels, std::vector<std::int64_t> ms, const std::vector<double>& offset)
    : channels_(channels), ms_(std::move(ms)) {
  if (channels_ < 1 || channels_ > kMaxChannels) throw InputError("AllanAccumulator: expected 1 to 8 channels");
  for (std::size_t j = 0; j < ms_.size(); ++j)
    if (ms_[j] < 1 || (j > 0 && ms_[j] <= ms_[j - 1]))
      throw InputError("AllanAccumulator: expected ascending averaging factors >= 1");
  maxM_ = ms_.empty() ? 0 : ms_.back();
  for (int c = 0; c < channels_ && c < static_cast<int>(offset.size()); ++c) offset_[c] = offset[c];
  cap_ = 2 * maxM_ + kChunk + 1;
  ring_.assign(static_cast<std::size_t>(cap_) * static_cast<std::size_t>(channels_), 0.0);
  sum_.assign(ms_.size() * kMaxChannels, 0.0);
  terms_.assign(ms_.size(), 0);
}

void AllanAccumulator::add(const double* v) {
  auto write = [this] {
    const std::size_t p = static_cast<std::size_t>(points_ % cap_);
    for (int c = 0; c < channels_; ++c) ring_[static_cast<std::size_t>(c) * static_cast<std::size_t>(cap_) + p] = x_[c];
    ++points_;
  };
  if (pieceEmpty_) {
    // The piece's first point: the sum before its first sample.
    pieceStart_ = points_;
    pieceStarts_.push_back(pieceStart_);
    write();
    done_ = points_;  // a lone point ends no window
    pieceEmpty_ = false;
  }
  for (int c = 0; c < channels_; ++c) x_[c] += v[c] - offset_[c];
  write();
  ++samples_;
  if (points_ - done_ >= kChunk) process();
}

void AllanAccumulator::breakSeries() {
  if (pieceEmpty_) return;
  process();
  pieceEmpty_ = true;
}

void AllanAccumulator::flush() { process(); }

void AllanAccumulator::process() {
  if (points_ <= done_) return;
  using Arr = Eigen::Map<const Eigen::ArrayXd>;
  for (std::size_t j = 0; j < ms_.size(); ++j) {
    const std::int64_t m = ms_[j];
    std::int64_t k = std::max(done_, pieceStart_ + 2 * m);
    if (k >= points_) continue;
    terms_[j] += static_cast<std::uint64_t>(points_ - k);
    while (k < points_) {
      // One stretch where none of k, k - m, k - 2m wraps around the ring.
      const std::int64_t p0 = k % cap_, p1 = (k - m) % cap_, p2 = (k - 2 * m) % cap_;
      const std::int64_t n = std::min({points_ - k, cap_ - p0, cap_ - p1, cap_ - p2});
      for (int c = 0; c < channels_; ++c) {
        const double* r = ring_.data() + static_cast<std::size_t>(c) * static_cast<std::size_t>(cap_);
        const Arr a(r + p0, n), b(r + p1, n), e(r + p2, n);
        sum_[j * kMaxChannels + static_cast<std::size_t>(c)] += (a - 2.0 * b + e).square().sum();
      }
      k += n;
    }
  }
  done_ = points_;
}

std::vector<std::uint64_t> AllanAccumulator::pieceLengths() const {
  std::vector<std::uint64_t> out;
  for (std::size_t i = 0; i < pieceStarts_.size(); ++i) {
    const std::int64_t end = i + 1 < pieceStarts_.size() ? pieceStarts_[i + 1] : points_;
    out.push_back(static_cast<std::uint64_t>(end - pieceStarts_[i] - 1));
  }
  return out;
}

double AllanAccumulator::avar(std::size_t j, int c, double tau0) const {
  if (terms_[j] == 0) return std::numeric_limits<double>::quiet_NaN();
  const double tau = static_cast<double>(ms_[j]) * tau0;
  return sumSq(j, c) / (2.0 * tau * tau * static_cast<double>(terms_[j]));
}

std::vector<double> directAvar(const std::vector<double>& v, const std::vector<std::int64_t>& ms, double tau0) {
  std::vector<double> out;
  const std::int64_t N = static_cast<std::int64_t>(v.size());
  for (std::int64_t m : ms) {
    long double acc = 0;
    std::int64_t count = 0;
    for (std::int64_t k = 0; k + 2 * m <= N; ++k) {
      long double s1 = 0, s2 = 0;
      for (std::int64_t i = 0; i < m; ++i) {
        s1 += v[static_cast<std::size_t>(k + i)];
        s2 += v[static_cast<std::size_t>(k + m + i)];
      }
      const long double tau = static_cast<long double>(m) * tau0;
      const long double d = (s2 - s1) / tau;  // ybar2 - ybar1
      acc += d * d;
      ++count;
    }
    out.push_back(count ? static_cast<double>(acc / (2.0L * count)) : std::numeric_limits<double>::quiet_NaN());
  }
  return out;
}

}  // namespace starcal::noise
