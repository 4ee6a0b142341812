// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file noise_fit.h
/// The five noise terms of an Allan variance curve (IEEE Std 952-1997, Annex C), fitted together
/// (docs/algorithm.md, "The five-term fit"):
///   AVAR(tau) = 3 Q^2 / tau^2 + N^2 / tau + (2 ln 2 / pi) B^2 + K^2 tau / 3 + R^2 tau^2 / 2
/// Q quantization, N white noise (angle / velocity random walk: the -1/2 line read at tau = 1 s),
/// B bias instability (the flat floor / 0.664), K rate random walk (the +1/2 line read at
/// tau = 3 s), R rate ramp. Weighted least squares in AVAR with c_j = term^2 >= 0 (every subset
/// of the five tried: exact non-negative least squares), weights edf / (2 model^2), iterated;
/// each point's edf follows the term that dominates it. A term the data cannot show is "not
/// seen" (the rule is in fitCurve), with the largest value the curve allows instead.
/// SI throughout: gyro rad and s, accelerometer m/s and s. Plain C++20, no I/O.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "noise/allan.h"

namespace starcal::noise {

enum class Term : std::uint8_t { Quantization = 0, White, BiasInstability, RateRandomWalk, RateRamp };
inline constexpr int kTerms = 5;
/// "quantization", "white", "bias_instability", "rate_random_walk", "rate_ramp".
const char* termKey(Term t);
/// AVAR of a unit term at tau (s): 3/tau^2, 1/tau, 2 ln2 / pi, tau/3, tau^2/2.
double termBasis(Term t, double tau);
/// The noise type a term is (for its edf).
NoiseType termNoiseType(Term t);

/// One point of an Allan deviation curve.
struct AllanPoint {
  std::int64_t m = 0;           ///< averaging factor (samples)
  double tau = 0.0;             ///< s
  double adev = 0.0;            ///< Allan deviation: rad/s (gyro), m/s^2 (accelerometer)
  double lo = 0.0, hi = 0.0;    ///< its 68.3 % interval (chi-square with edf)
  double edf = 0.0;             ///< equivalent degrees of freedom
  std::uint64_t terms = 0;      ///< second differences summed
  Term dominant = Term::White;  ///< the fitted term that dominates here (it chose the edf)
};

struct TermFit {
  Term term = Term::White;
  bool seen = false;
  double value = 0.0;  ///< SI: Q rad or m/s; N rad/sqrt(s) or m/s/sqrt(s); B rad/s or m/s^2; K rad/s/sqrt(s) or
                       ///< m/s^2/sqrt(s); R rad/s^2 or m/s^3
  double sigma = 0.0;  ///< its 1-sigma (seen terms)
  double tauLo = 0.0, tauHi = 0.0;  ///< s: the taus where it is the largest term (seen terms)
  /// Not seen: the largest value the curve allows, SI: the term alone would leave the 95 %
  /// interval of the curve above some tau. 0 when none is computed.
  double bound = 0.0;
  std::string why;  ///< not seen: why, e.g. "never the largest term"
};

struct CurveFit {
  std::array<TermFit, kTerms> terms;
  double chi2 = 0.0;  ///< of the final weighted fit
  int dof = 0;        ///< points - fitted terms
  /// The fit's covariance was multiplied by this: points per octave (adjacent taus are
  /// correlated) times the reduced chi-square when above 1.
  double inflation = 1.0;
  /// The model AVAR at each point.
  std::vector<double> model;
};

/// Options of the fit.
struct FitOptions {
  /// The averaging factors per decade the curve has: adjacent points are correlated, about one
  /// independent point per octave (Schlossberger and Howe), so the covariance is multiplied by
  /// twice the points per octave, 2 perDecade log10(2) (6 at 10 per decade: the factor that makes
  /// the pulls of the fitted terms about 1 in a Monte Carlo, docs/results.md).
  int perDecade = 10;
  /// A term is seen when c = value^2 is at least this many sigma above 0 ...
  double minSignificance = 3.0;
  /// ... and it is the largest term at this many points at least.
  int minDominantPoints = 2;
};

/// The curve and fit of one channel from its accumulated AVAR: avar[j] at ms[j] (tau0 the sample
/// interval, s), terms[j] the differences summed, pieces the sample counts of the contiguous
/// pieces (for the edf). Points without terms are dropped. Sets each point's edf, interval and
/// dominant term from the fit.
struct ChannelCurve {
  std::vector<AllanPoint> points;
  CurveFit fit;
};
ChannelCurve fitCurve(const std::vector<std::int64_t>& ms, const std::vector<double>& avar,
                      const std::vector<std::uint64_t>& terms, const std::vector<std::uint64_t>& pieces, double tau0,
                      const FitOptions& opt = {});

}  // namespace starcal::noise
