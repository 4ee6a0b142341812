// SPDX-License-Identifier: GPL-3.0-or-later
#include "time_offset_search.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

#include "earth.h"

namespace starcal {

namespace {
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
}  // namespace

TimeOffsetSearch::TimeOffsetSearch(const EngineConfig& cfg, TimeOffsetSearchOptions opt) : cfg_(cfg), opt_(opt) {}

void TimeOffsetSearch::addStars(const StarFrame& f) {
  for (const StarMeasurement& m : f.stars) {
    if (!m.r_s.allFinite() || !m.r_n.allFinite()) continue;
    const double s = std::max(1e-7, std::hypot(m.sigmaX, m.sigmaY) / std::sqrt(2.0));
    pairs_.push_back({f.t, m.r_s.normalized(), m.r_n.normalized(), 1.0 / (s * s)});
  }
  if (f.attitude && f.attitude->C_n_s.allFinite() && f.attitude->cov.allFinite()) {
    // The three pseudo-stars of the coarse alignment (core/alignment.cpp): along the principal
    // axes v_k of the covariance, weights w_k = (sum_j 1/lambda_j) / 2 - 1/lambda_k, so that the
    // information about axis j is 1 / lambda_j.
    const Eigen::SelfAdjointEigenSolver<Mat3> es(0.5 * (f.attitude->cov + f.attitude->cov.transpose()));
    const Vec3 inv = es.eigenvalues().cwiseMax(1e-18).cwiseInverse();
    const double half = 0.5 * inv.sum();
    for (int k = 0; k < 3; ++k) {
      const Vec3 v = es.eigenvectors().col(k).normalized();
      pairs_.push_back({f.t, v, (f.attitude->C_n_s * v).normalized(), std::max(half - inv[k], 1e-3 * inv.maxCoeff())});
    }
  }
  while (pairs_.size() > 200000) pairs_.pop_front();
}

void TimeOffsetSearch::prune(double t) {
  const double keepSamples = 2.0 * opt_.maxOffset + opt_.margin + 0.5;
  const double keepPairs = opt_.maxOffset + opt_.margin + 0.5;
  while (!samples_.empty() && samples_.front().t < t - keepSamples) samples_.pop_front();
  while (!pairs_.empty() && pairs_.front().t < t - keepPairs) pairs_.pop_front();
}

std::optional<TimeOffsetFinding> TimeOffsetSearch::addImu(const ImuSample& s, const CalibrationEngine& e,
                                                          bool bridged) {
  if (!(s.dt > 0)) return std::nullopt;
  const Vec3 dth = s.dtheta - e.gyroBias() * s.dt;
  samples_.push_back({s.t, s.dt, dth, bridged});
  if (samples_.size() > 2000000) samples_.pop_front();
  const Vec3 rel = dth / s.dt - e.attitude().transpose() * earthRateN(cfg_.site);
  // A turn: faster than turnRate and than 10 times the per-sample gyro noise, ARW / sqrt(dt).
  const bool turning = rel.norm() > std::max(opt_.turnRate, 10.0 * cfg_.filter.arw.maxCoeff() / std::sqrt(s.dt));
  if (turning) {
    if (!inTurn_) {
      inTurn_ = true;
      searched_ = false;
      turnStart_ = s.t - s.dt;
    }
    lastTurning_ = s.t;
  }
  std::optional<TimeOffsetFinding> out;
  const double lag = 2.0 * opt_.maxOffset + opt_.margin;
  if (inTurn_ && !searched_) {
    const double end = std::min(lastTurning_, turnStart_ + opt_.maxTurn);
    if (s.t >= end + lag) {
      out = search(turnStart_, end, e);
      searched_ = true;
    }
  }
  if (inTurn_ && !turning && s.t - lastTurning_ > lag) inTurn_ = false;
  if (!inTurn_ || searched_) prune(s.t);
  return out;
}

/// One search's window: the attitude at the end of every kept sample, which samples turn, the star
/// pairs around the turn, and the fit of the offset to them.
class TimeOffsetSearch::Window {
 public:
  Window(TimeOffsetSearch& s, double t0, double t1, const CalibrationEngine& e) : s_(s) {
    reconstructAttitudes(e);
    markTurns();
    selectPairs(t0, t1);
    C_s_m_ = installationDcm(e.installation()).transpose();
    lam0_ = 1.0 / (s_.opt_.priorAngle * s_.opt_.priorAngle);
  }
  int frames() const { return frames_; }
  int pairs() const { return static_cast<int>(win_.size()); }

  /// J(d), and the fitted (a, phi) at d.
  double cost(double d, Vec6* xOut, bool stillOnly = false) const {
    Mat6 N = Mat6::Identity() * lam0_;
    Vec6 g = Vec6::Zero();
    double c = 0.0;
    const Mat3 turnBack = rotvecToDcm(w_in_ * d);  // r_n(t - d) = Exp([w_in x] d) r_n(t)
    for (const Pair* p : win_) {
      if (!p->use || (stillOnly && !p->still)) continue;
      const Mat3 C_s_n = C_s_m_ * attitudeAt(p->t - d).transpose();
      const Vec3 rn = turnBack * p->r_n;
      const Vec3 rhat = C_s_n * rn;
      const Eigen::Matrix<double, 2, 3> E = tangentBasis(rhat);
      Eigen::Matrix<double, 2, 6> J;
      J.leftCols<3>() = -E * skew(rhat);
      J.rightCols<3>() = E * C_s_n * skew(rn);
      const Eigen::Vector2d y = E * (p->u - rhat);
      N += p->w * J.transpose() * J;
      g += p->w * J.transpose() * y;
      c += p->w * y.squaredNorm();
    }
    const Eigen::LDLT<Mat6> ldlt(N);
    const Vec6 x = ldlt.solve(g);
    if (xOut) *xOut = x;
    return c - g.dot(x);
  }

  /// The offset of least J: the grid over the range (J on it kept as the search's curve), then a
  /// golden section within one grid step on each side.
  void minimise(double& best, double& jBest) {
    std::vector<std::pair<double, double>>& curve = s_.curve_;
    const TimeOffsetSearchOptions& opt = s_.opt_;
    curve.clear();
    best = 0.0;
    jBest = std::numeric_limits<double>::infinity();
    const int m = static_cast<int>(std::lround(opt.maxOffset / opt.step));
    for (int i = -m; i <= m; ++i) {
      const double d = i * opt.step;
      const double j = cost(d, nullptr);
      curve.emplace_back(d, j);
      if (j < jBest) {
        jBest = j;
        best = d;
      }
    }
    // Golden section within one grid step on each side.
    double lo = best - opt.step, hi = best + opt.step;
    const double r = 0.5 * (std::sqrt(5.0) - 1.0);
    double x1 = hi - r * (hi - lo), x2 = lo + r * (hi - lo);
    double j1 = cost(x1, nullptr), j2 = cost(x2, nullptr);
    while (hi - lo > 1e-6) {
      if (j1 < j2) {
        hi = x2;
        x2 = x1;
        j2 = j1;
        x1 = hi - r * (hi - lo);
        j1 = cost(x1, nullptr);
      } else {
        lo = x1;
        x1 = x2;
        j1 = j2;
        x2 = lo + r * (hi - lo);
        j2 = cost(x2, nullptr);
      }
    }
    const double xm = 0.5 * (lo + hi), jm = cost(xm, nullptr);
    if (jm < jBest) {
      best = xm;
      jBest = jm;
    }
  }

  /// Outliers (a misidentified star), one at a time, the largest beyond 6 sigma first, refitting
  /// after each (as the coarse alignment drops them), at offset d (stillOnly: among the pairs no
  /// offset can move). outliers: those left out so far, counted on. Returns how many it dropped.
  int dropOutliers(double d, bool stillOnly, int& outliers) {
    int dropped = 0;
    while (2 * (outliers + 1) < static_cast<int>(win_.size())) {
      Vec6 x;
      cost(d, &x, stillOnly);
      Pair* worst = nullptr;
      double wn = 36.0;
      for (Pair* p : win_)
        if (p->use && (!stillOnly || p->still)) {
          const double e = normalised(p, d, x);
          if (e > wn) {
            wn = e;
            worst = p;
          }
        }
      if (!worst) break;
      worst->use = false;
      ++outliers;
      ++dropped;
    }
    return dropped;
  }

 private:
  /// The attitude at the end of every kept sample, backwards from the engine's present one:
  /// C_k = Rot(-w_in dt) C_{k-1} Exp(dtheta_k), so C_{k-1} = Rot(w_in dt) C_k Exp(-dtheta_k).
  void reconstructAttitudes(const CalibrationEngine& e) {
    const std::deque<Sample>& samples = s_.samples_;
    w_in_ = earthRateN(s_.cfg_.site);
    n_ = samples.size();
    C_.resize(n_);
    C_[n_ - 1] = e.attitude();
    for (std::size_t k = n_ - 1; k > 0; --k)
      C_[k - 1] = rotvecToDcm(w_in_ * samples[k].dt) * C_[k] * rotvecToDcm(-samples[k].dtheta);
  }

  Mat3 attitudeAt(double t) const {
    const std::deque<Sample>& samples = s_.samples_;
    auto it = std::lower_bound(samples.begin(), samples.end(), t, [](const Sample& a, double v) { return a.t < v; });
    if (it == samples.end()) {  // after the newest: its rate onwards
      const Sample& b = samples.back();
      const double tau = t - b.t;
      return rotvecToDcm(-w_in_ * tau) * C_[n_ - 1] * rotvecToDcm(b.dtheta * (tau / b.dt));
    }
    const std::size_t k = static_cast<std::size_t>(it - samples.begin());
    const double tau = it->t - t;  // back from the end of sample k (beyond the oldest: its rate)
    return rotvecToDcm(w_in_ * tau) * C_[k] * rotvecToDcm(-it->dtheta * (tau / it->dt));
  }

  /// Which samples turn, for the pairs whose exposure no offset in the range can move into a turn
  /// (their prediction does not depend on the offset: outliers among them are found first).
  void markTurns() {
    const std::deque<Sample>& samples = s_.samples_;
    const TimeOffsetSearchOptions& opt = s_.opt_;
    turned_.assign(n_ + 1, 0);  // turning samples among the first k
    for (std::size_t k = 0; k < n_; ++k) {
      const Vec3 rel = samples[k].dtheta / samples[k].dt - C_[k].transpose() * w_in_;
      const bool turning =
          rel.norm() > std::max(opt.turnRate, 10.0 * s_.cfg_.filter.arw.maxCoeff() / std::sqrt(samples[k].dt));
      turned_[k + 1] = turned_[k] + (turning ? 1 : 0);
    }
  }

  bool turnsWithin(double ta, double tb) const {
    const std::deque<Sample>& samples = s_.samples_;
    auto at = [&](double t) {
      return static_cast<std::size_t>(
          std::lower_bound(samples.begin(), samples.end(), t, [](const Sample& s, double v) { return s.t < v; }) -
          samples.begin());
    };
    return turned_[std::min(n_, at(tb) + 1)] - turned_[at(ta)] > 0;
  }

  /// The window's pairs: the frames of the turn, widened by the range and the margin.
  void selectPairs(double t0, double t1) {
    const TimeOffsetSearchOptions& opt = s_.opt_;
    const double a = t0 - opt.maxOffset - opt.margin, b = t1 + opt.maxOffset + opt.margin;
    double lastT = -1e300;
    for (Pair& p : s_.pairs_)
      if (p.t >= a && p.t <= b) {
        p.use = true;
        p.still = !turnsWithin(p.t - opt.maxOffset - 0.05, p.t + opt.maxOffset + 0.05);
        win_.push_back(&p);
        if (p.t != lastT) ++frames_;
        lastT = p.t;
      }
  }

  /// A pair's squared residual in its sigma at offset d, with the fitted (a, phi) x.
  double normalised(const Pair* p, double d, const Vec6& x) const {
    const Vec3 rn = rotvecToDcm(w_in_ * d) * p->r_n;
    const Vec3 rhat =
        rotvecToDcm(x.head<3>()) * C_s_m_ * attitudeAt(p->t - d).transpose() * rotvecToDcm(-x.tail<3>()) * rn;
    return p->w * (tangentBasis(rhat) * (p->u - rhat)).squaredNorm();
  }

  TimeOffsetSearch& s_;
  Vec3 w_in_ = Vec3::Zero();
  std::size_t n_ = 0;
  std::vector<Mat3> C_;
  std::vector<int> turned_;
  std::vector<Pair*> win_;
  int frames_ = 0;
  Mat3 C_s_m_ = Mat3::Identity();
  double lam0_ = 0.0;
};

TimeOffsetFinding TimeOffsetSearch::search(double t0, double t1, const CalibrationEngine& e) {
  TimeOffsetFinding f;
  f.t = samples_.back().t;
  f.turnStart = t0;
  f.turnEnd = t1;
  const Estimate est = e.estimate();
  f.held = est.timeOffset;
  f.heldSigma = est.timeOffsetSigma;
  curve_.clear();
  Window w(*this, t0, t1, e);
  f.frames = w.frames();

  // Outliers: first among the pairs no offset can move (their fit does not depend on it), then,
  // after the search, among all at the best offset, and the search repeated. (Dropped all at once
  // from a fit with the loose prior, one bad star spread over every pair and took the turn's stars
  // with it.)
  double best = 0.0, jBest = 0.0;
  w.dropOutliers(0.0, true, f.outliers);
  w.minimise(best, jBest);
  for (int round = 0; round < 2; ++round)
    if (w.dropOutliers(best, false, f.outliers) > 0) w.minimise(best, jBest);
  f.pairs = w.pairs() - f.outliers;
  f.chi2Best = jBest;
  // What the data allow: the offsets with J within 1 of its minimum, [lo, hi] (a quadratic
  // minimum gives best +- sigma; stars seen only before and after a turn give a one-sided, flat
  // range: any offset that keeps every exposure out of the turn fits), and the curvature's sigma.
  const double h = std::max(1e-5, 0.1 * opt_.step);
  const double curv = (w.cost(best + h, nullptr) - 2.0 * jBest + w.cost(best - h, nullptr)) / (h * h);
  const double sigmaCurv = curv > 0 ? std::sqrt(2.0 / curv) : std::numeric_limits<double>::infinity();
  double lo = best, hi = best;
  for (const auto& [d, j] : curve_)
    if (j <= jBest + 1.0) {
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
  // The held offset is excluded when no offset within 3 sigma of it fits: the smallest J there
  // against the smallest anywhere.
  const double pa = f.held - 3.0 * f.heldSigma, pb = f.held + 3.0 * f.heldSigma;
  auto at = [&](double d) { return w.cost(std::clamp(d, -2.0 * opt_.maxOffset, 2.0 * opt_.maxOffset), nullptr); };
  double jPrior = std::min(at(f.held), std::min(at(pa), at(pb)));
  if (best >= pa && best <= pb) jPrior = jBest;
  for (const auto& [d, j] : curve_)
    if (d >= pa && d <= pb) jPrior = std::min(jPrior, j);
  f.chi2 = jPrior - jBest;
  // A gap bridged by made-up rates within the turn (or as far around it as an offset reaches)
  // shifts the reconstructed attitude like an offset does: not judged (measured: a gap in a 3 s
  // turn of a link dropping 2 % of its frames read as -39 ms with 6 of 14 pairs left out).
  for (const Sample& sm : samples_)
    if (sm.bridged && sm.t >= t0 - opt_.maxOffset && sm.t <= t1 + opt_.maxOffset) ++f.bridgedSamples;
  f.unreliable = f.bridgedSamples > 0;
  f.excluded = !f.unreliable && f.chi2 > opt_.rejectChi2;
  // Where the data put it: the middle of the range that fits, with half its width (or the
  // curvature's sigma of a sharp minimum) as sigma.
  f.best = f.excluded ? 0.5 * (lo + hi) : best;
  f.sigma = std::max(0.5 * (hi - lo), sigmaCurv);
  f.atEdge = std::max(std::abs(lo), std::abs(hi)) > opt_.maxOffset - 1.5 * opt_.step;
  return f;
}

}  // namespace starcal
