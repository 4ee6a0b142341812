// SPDX-License-Identifier: GPL-3.0-or-later
#include "noise/noise_fit.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <limits>

#include <Eigen/Dense>

namespace starcal::noise {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kFlicker = 2.0 * 0.69314718055994530942 / kPi;  // AVAR of unit bias instability: 0.664^2
constexpr double kPoint68 = 0.682689492137086;                   // 1 sigma of a normal
}  // namespace

const char* termKey(Term t) {
  switch (t) {
    case Term::Quantization: return "quantization";
    case Term::White: return "white";
    case Term::BiasInstability: return "bias_instability";
    case Term::RateRandomWalk: return "rate_random_walk";
    case Term::RateRamp: return "rate_ramp";
  }
  return "?";
}

double termBasis(Term t, double tau) {
  switch (t) {
    case Term::Quantization: return 3.0 / (tau * tau);
    case Term::White: return 1.0 / tau;
    case Term::BiasInstability: return kFlicker;
    case Term::RateRandomWalk: return tau / 3.0;
    case Term::RateRamp: return 0.5 * tau * tau;
  }
  return 0.0;
}

NoiseType termNoiseType(Term t) {
  switch (t) {
    case Term::Quantization: return NoiseType::Quantization;
    case Term::White: return NoiseType::White;
    case Term::BiasInstability: return NoiseType::Flicker;
    case Term::RateRandomWalk: return NoiseType::RandomWalk;
    case Term::RateRamp: return NoiseType::Ramp;
  }
  return NoiseType::White;
}

namespace {

struct Solution {
  unsigned mask = 0;
  std::array<double, kTerms> c{};
  Eigen::MatrixXd cov;  // over the terms in mask, in order
  double chi2 = std::numeric_limits<double>::infinity();
};

/// Weighted non-negative least squares of y = sum_j c_j g_j(tau): every non-empty subset of the
/// terms solved by column-scaled QR; the feasible one (all c > 0) with the least chi-square.
Solution nnls(const std::vector<double>& tau, const std::vector<double>& y, const std::vector<double>& sigma) {
  const int n = static_cast<int>(tau.size());
  Solution best;
  for (unsigned mask = 1; mask < (1u << kTerms); ++mask) {
    std::vector<int> cols;
    for (int j = 0; j < kTerms; ++j)
      if (mask & (1u << j)) cols.push_back(j);
    const int p = static_cast<int>(cols.size());
    if (p > n) continue;
    Eigen::MatrixXd X(n, p);
    Eigen::VectorXd b(n);
    for (int i = 0; i < n; ++i) {
      b[i] = y[i] / sigma[i];
      for (int k = 0; k < p; ++k) X(i, k) = termBasis(static_cast<Term>(cols[k]), tau[i]) / sigma[i];
    }
    Eigen::VectorXd s(p);
    for (int k = 0; k < p; ++k) {
      s[k] = X.col(k).norm();
      if (!(s[k] > 0)) s[k] = 1.0;
      X.col(k) /= s[k];
    }
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(X);
    if (qr.rank() < p) continue;
    const Eigen::VectorXd beta = qr.solve(b);
    bool feasible = true;
    for (int k = 0; k < p; ++k) feasible &= beta[k] > 0 && std::isfinite(beta[k]);
    if (!feasible) continue;
    const double chi2 = (b - X * beta).squaredNorm();
    if (chi2 < best.chi2) {
      best.mask = mask;
      best.chi2 = chi2;
      best.c.fill(0.0);
      const Eigen::MatrixXd XtX = X.transpose() * X;
      Eigen::MatrixXd cov = XtX.inverse();
      for (int a = 0; a < p; ++a) {
        best.c[cols[a]] = beta[a] / s[a];
        for (int k = 0; k < p; ++k) cov(a, k) /= s[a] * s[k];
      }
      best.cov = cov;
    }
  }
  return best;
}

double edfOf(NoiseType type, const std::vector<std::uint64_t>& pieces, std::int64_t m) {
  double e = 0.0;
  for (std::uint64_t len : pieces) e += overlappingEdf(type, static_cast<double>(len) + 1.0, static_cast<double>(m));
  return e;
}

}  // namespace

ChannelCurve fitCurve(const std::vector<std::int64_t>& ms, const std::vector<double>& avar,
                      const std::vector<std::uint64_t>& terms, const std::vector<std::uint64_t>& pieces, double tau0,
                      const FitOptions& opt) {
  ChannelCurve out;
  std::vector<double> tau, y;
  for (std::size_t j = 0; j < ms.size() && j < avar.size() && j < terms.size(); ++j) {
    if (terms[j] == 0 || !std::isfinite(avar[j]) || avar[j] < 0) continue;
    AllanPoint p;
    p.m = ms[j];
    p.tau = static_cast<double>(ms[j]) * tau0;
    p.adev = std::sqrt(avar[j]);
    p.terms = terms[j];
    p.edf = edfOf(NoiseType::White, pieces, ms[j]);
    out.points.push_back(p);
    tau.push_back(p.tau);
    y.push_back(avar[j]);
  }
  const std::size_t n = out.points.size();
  CurveFit& fit = out.fit;
  for (int j = 0; j < kTerms; ++j) fit.terms[j].term = static_cast<Term>(j);
  // Points with a zero variance (noise-free data) cannot be weighted: no fit then.
  bool fittable = n >= 2;
  for (double v : y) fittable &= v > 0;
  Solution sol;
  std::vector<double> model = y;
  if (fittable) {
    std::array<double, kTerms> prev{};
    for (int it = 0; it < 8; ++it) {
      std::vector<double> sigma(n);
      for (std::size_t i = 0; i < n; ++i) sigma[i] = std::sqrt(2.0 / out.points[i].edf) * model[i];
      sol = nnls(tau, y, sigma);
      if (!sol.mask) break;
      for (std::size_t i = 0; i < n; ++i) {
        double mdl = 0.0, top = -1.0;
        for (int j = 0; j < kTerms; ++j) {
          const double v = sol.c[j] * termBasis(static_cast<Term>(j), tau[i]);
          mdl += v;
          if (v > top) {
            top = v;
            out.points[i].dominant = static_cast<Term>(j);
          }
        }
        model[i] = mdl;
        out.points[i].edf = edfOf(termNoiseType(out.points[i].dominant), pieces, out.points[i].m);
      }
      double change = 0.0;
      for (int j = 0; j < kTerms; ++j)
        change = std::max(change, std::abs(sol.c[j] - prev[j]) / std::max(sol.c[j], 1e-300));
      prev = sol.c;
      if (it > 0 && change < 1e-9) break;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    AllanPoint& p = out.points[i];
    const std::array<double, 2> iv = varianceInterval(y[i], p.edf, kPoint68);
    p.lo = std::sqrt(iv[0]);
    p.hi = std::sqrt(iv[1]);
  }
  if (!sol.mask) {
    for (TermFit& t : fit.terms) t.why = fittable ? "no fit with non-negative terms" : "too few points to fit";
    return out;
  }
  fit.model = model;
  const int p = std::popcount(sol.mask);
  fit.chi2 = sol.chi2;
  fit.dof = static_cast<int>(n) - p;
  const double reduced = fit.dof > 0 ? sol.chi2 / fit.dof : 1.0;
  fit.inflation = std::max(1.0, 2.0 * opt.perDecade * std::log10(2.0)) * std::max(1.0, reduced);
  int a = 0;
  for (int j = 0; j < kTerms; ++j) {
    TermFit& t = fit.terms[j];
    const Term term = static_cast<Term>(j);
    int dominantPoints = 0;
    double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
    for (std::size_t i = 0; i < n; ++i)
      if (out.points[i].dominant == term && sol.c[j] > 0) {
        ++dominantPoints;
        lo = std::min(lo, tau[i]);
        hi = std::max(hi, tau[i]);
      }
    double sigC = 0.0;
    if (sol.mask & (1u << j)) {
      sigC = std::sqrt(std::max(0.0, sol.cov(a, a)) * fit.inflation);
      ++a;
    }
    const double c = sol.c[j];
    if (c > 0 && c >= opt.minSignificance * sigC && dominantPoints >= opt.minDominantPoints) {
      t.seen = true;
      t.value = std::sqrt(c);
      t.sigma = sigC / (2.0 * t.value);
      t.tauLo = lo;
      t.tauHi = hi;
      continue;
    }
    if (!(c > 0))
      t.why = "not in the fit (its best value is 0)";
    else if (dominantPoints < opt.minDominantPoints)
      t.why = dominantPoints == 0 ? "never the largest term" : "the largest term at one tau only";
    else {
      char b[64];
      std::snprintf(b, sizeof b, "only %.1f sigma above 0", c / sigC);
      t.why = b;
    }
    // The largest value the curve allows: the term alone stays within every point's 95 % interval.
    double bound = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
      const double up = varianceInterval(y[i], out.points[i].edf, 0.95)[1];
      if (std::isfinite(up)) bound = std::min(bound, std::sqrt(up / termBasis(term, tau[i])));
    }
    t.bound = std::isfinite(bound) ? bound : 0.0;
  }
  return out;
}

}  // namespace starcal::noise
