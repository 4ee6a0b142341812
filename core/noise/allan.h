// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file allan.h
/// The overlapping Allan variance of IMU channels, streamed (docs/algorithm.md, "IMU noise from
/// its own data").
///
/// A channel is a series of increments v_i (rad for a gyro, m/s for an accelerometer) over equal
/// sample intervals tau0. Its cumulative sum x_k = sum_{i<k} (v_i - c) (the angle or velocity; c
/// a constant offset taken out for precision, which no second difference sees) gives, for
/// tau = m tau0,
///   AVAR(tau) = 1 / (2 tau^2 (K - 2m)) * sum_{k=0}^{K-2m-1} (x_{k+2m} - 2 x_{k+m} + x_k)^2,
/// K = the number of x points (samples + 1), the overlapping estimator of IEEE Std 952-1997,
/// Annex C. Each tau costs O(N). Only the last 2 m_max + 1 points are held (a ring buffer per
/// channel), so an 8 h log at 200 Hz needs m_max = N/10 and 1.2 M points per channel, not the
/// 5.8 M samples. A break (a gap, a clock jump) ends a piece: no difference spans it.
///
/// Confidence intervals: equivalent degrees of freedom (edf) per noise type, chi-square
/// intervals (docs/algorithm.md gives the formulas and why). Plain C++20, no I/O.
#include <array>
#include <cstdint>
#include <vector>

namespace starcal::noise {

/// The averaging factors m of an analysis: about perDecade per decade (m = round(10^(j/perDecade)),
/// duplicates dropped), from 1 to maxM inclusive. Empty when maxM < 1.
std::vector<std::int64_t> tauGrid(std::int64_t maxM, int perDecade = 10);

/// The power-law noise types of an Allan variance, by the slope of AVAR(tau) (IEEE Std 952
/// names; the frequency-standard names in brackets).
enum class NoiseType : std::uint8_t {
  Quantization,  ///< tau^-2 (white phase)
  White,         ///< tau^-1: angle / velocity random walk (white frequency)
  Flicker,       ///< tau^0: bias instability (flicker frequency)
  RandomWalk,    ///< tau^+1: rate random walk (random-walk frequency)
  Ramp,          ///< tau^+2: rate ramp (drift; no edf formula: the random-walk one is used)
};

/// Equivalent degrees of freedom of the overlapping AVAR at averaging factor m from one
/// contiguous series of K x points (K - 1 samples), for the dominant noise type: the formulas
/// of Howe, Allan and Barnes (1981), as tabulated in NIST SP 1065 (Riley 2008, section 5.3).
/// 0 when K <= 2m.
double overlappingEdf(NoiseType type, double K, double m);

/// The non-overlapping count of IEEE Std 952-1997, Annex C: K = N/m clusters give the Allan
/// deviation a relative error of 1 / sqrt(2 (K - 1)), that is K - 1 degrees of freedom. For
/// comparison (tests, docs/results.md): the overlapping estimator has more.
double ieee952Edf(double samples, double m);

/// Central interval [lo, hi] of a variance estimated as s2 with edf degrees of freedom, holding
/// probability p (chi-square: edf s2 / chi2_{(1+p)/2}(edf) .. edf s2 / chi2_{(1-p)/2}(edf)).
std::array<double, 2> varianceInterval(double s2, double edf, double p);

/// Streaming overlapping Allan variance of up to 8 channels at the averaging factors ms.
class AllanAccumulator {
 public:
  static constexpr int kMaxChannels = 8;
  /// channels: number of series; ms: averaging factors (ascending, >= 1); offset: the constant c
  /// per channel taken out of every increment (e.g. the mean of the first samples; any constant
  /// gives the same AVAR in exact arithmetic).
  AllanAccumulator(int channels, std::vector<std::int64_t> ms, const std::vector<double>& offset);

  /// Appends one sample: channels() increments.
  void add(const double* v);
  /// Ends the current piece (a gap or a clock jump): the next sample starts a new one, and no
  /// difference spans the break. Without effect before the first sample of a piece.
  void breakSeries();
  /// Flushes the buffered samples (results are complete after it; add may continue).
  void flush();

  int channels() const { return channels_; }
  const std::vector<std::int64_t>& ms() const { return ms_; }
  std::uint64_t samples() const { return samples_; }
  std::uint64_t pieces() const { return pieceLengths().size(); }
  /// Sample counts of the pieces so far (the open one included).
  std::vector<std::uint64_t> pieceLengths() const;
  /// Number of second differences summed at ms()[j] (over all pieces).
  std::uint64_t terms(std::size_t j) const { return terms_[j]; }
  /// Sum of squared second differences at ms()[j] for channel c (units of v squared).
  double sumSq(std::size_t j, int c) const { return sum_[j * kMaxChannels + static_cast<std::size_t>(c)]; }
  /// AVAR at ms()[j] for channel c with sample interval tau0 (s): sumSq / (2 (m tau0)^2 terms);
  /// NaN without terms.
  double avar(std::size_t j, int c, double tau0) const;

 private:
  void process();
  int channels_;
  std::vector<std::int64_t> ms_;
  std::int64_t maxM_ = 0;
  std::array<double, kMaxChannels> offset_{};
  std::array<double, kMaxChannels> x_{};  // cumulative sum of the last point
  // Ring buffers of x, one per channel, capacity cap_: point index k is at k % cap_.
  std::vector<double> ring_;
  std::int64_t cap_ = 0;
  std::int64_t points_ = 0;      // x points written so far (all pieces)
  std::int64_t done_ = 0;        // points whose differences are summed (as window ends)
  std::int64_t pieceStart_ = 0;  // point index of the open piece's first point
  std::vector<std::int64_t> pieceStarts_;
  std::uint64_t samples_ = 0;
  bool pieceEmpty_ = true;
  std::vector<double> sum_;
  std::vector<std::uint64_t> terms_;
  static constexpr std::int64_t kChunk = 4096;
};

/// The direct computation (for tests): for each m, the averages of the two adjacent windows of
/// m samples summed sample by sample, in long double; AVAR = mean of (ybar2 - ybar1)^2 / 2 over
/// every start k. O(N m) per m.
std::vector<double> directAvar(const std::vector<double>& v, const std::vector<std::int64_t>& ms, double tau0);

}  // namespace starcal::noise
