// SPDX-License-Identifier: GPL-3.0-or-later
#include "observability.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include <Eigen/Eigenvalues>
#include <nlohmann/json.hpp>

#include "observability_prediction.h"
#include "simulator.h"
#include "sky/pointing.h"
#include "units.h"

namespace starcal {

using nlohmann::json;
using obs_detail::StarNoiseScale;

namespace {

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string name(const StateLayout& L, int i) { return std::string(L.name(i)); }

/// Weak directions from the predicted posterior covariance.
/// (1) Couplings: eigenvectors of the posterior correlation matrix (velocity errors left out)
///     with a small eigenvalue mu. For such a vector v the combination sum_i v_i x_i / sigma_i is
///     known with variance mu while each x_i alone is not: with two states, "only their sum (or
///     difference) is seen". mu < couplingThreshold (0.1, i.e. |correlation| > 0.9 for a pair).
/// (2) States the plan barely improves: degree sqrt(P0/P) below 1.5.
/// K: the number of states without the velocity errors, 12 for the paper's layout (fixed size, its
/// numbers as before the layouts), Dynamic for the others.
template <int K, class PM>
std::vector<WeakDirection> weakDirectionsOf(const StateLayout& L, const PM& P, const Eigen::VectorXd& sigma0,
                                            double couplingThreshold) {
  std::vector<WeakDirection> out;
  std::vector<int> idx;
  for (int i = 0; i < L.size(); ++i)
    if (i < kDv || i >= kEps) idx.push_back(i);
  const int kN = static_cast<int>(idx.size());
  using MatK = Eigen::Matrix<double, K, K>;
  using VecK = Eigen::Matrix<double, K, 1>;
  MatK Corr(kN, kN);
  VecK sig(kN);
  for (int a = 0; a < kN; ++a) sig[a] = std::sqrt(std::max(P(idx[a], idx[a]), 1e-300));
  for (int a = 0; a < kN; ++a)
    for (int b = 0; b < kN; ++b) Corr(a, b) = P(idx[a], idx[b]) / (sig[a] * sig[b]);
  Eigen::SelfAdjointEigenSolver<MatK> es(Corr);
  for (int k = 0; k < kN; ++k) {
    const double mu = es.eigenvalues()[k];
    if (mu >= couplingThreshold) break;
    const VecK v = es.eigenvectors().col(k);
    const double vmax = v.cwiseAbs().maxCoeff();
    WeakDirection w;
    w.information = std::max(0.0, mu);
    w.vector = Eigen::VectorXd::Zero(L.size());
    std::vector<std::pair<int, double>> comp;
    for (int a = 0; a < kN; ++a) {
      w.vector[idx[a]] = v[a];
      if (std::abs(v[a]) > 0.3 * vmax) comp.push_back({idx[a], v[a]});
    }
    std::sort(comp.begin(), comp.end(), [](auto& x, auto& y) { return std::abs(x.second) > std::abs(y.second); });
    for (auto& c : comp) w.states.push_back(c.first);
    if (comp.size() == 2) {
      const bool same = comp[0].second * comp[1].second > 0;
      w.text = name(L, comp[0].first) + " and " + name(L, comp[1].first) + " move together: only their " +
               (same ? "sum" : "difference") + " is seen";
      w.args = {same ? "sum" : "difference"};
    } else {
      std::string list;
      for (std::size_t i = 0; i < comp.size(); ++i)
        list += (i == 0 ? "" : i + 1 == comp.size() ? " and " : ", ") + name(L, comp[i].first);
      w.text = list + " move together: only a combination of them is seen";
      w.args = {"combination"};
    }
    w.args.push_back(fmt("%.3g", mu));
    w.text += " (correlation eigenvalue " + fmt("%.3g", mu) + ")";
    out.push_back(w);
  }
  for (int i = 0; i < L.size(); ++i) {
    if (i >= kDv && i < kEps) continue;
    const double degree = sigma0[i] / std::sqrt(std::max(P(i, i), 1e-300));
    if (degree >= 1.5) continue;
    WeakDirection w;
    w.information = degree;
    w.vector = Eigen::VectorXd::Zero(L.size());
    w.vector[i] = 1.0;
    w.states = {i};
    w.text = name(L, i) + " is weakly observable: its uncertainty falls only by a factor " + fmt("%.2f", degree);
    w.args = {"weak", fmt("%.2f", degree)};
    out.push_back(w);
  }
  return out;
}

/// sum_k B(J:N, k) B(J, k): column J of the lower triangle of B B^T, as one expression.
template <int L, int J, typename BM, std::size_t... Ks>
inline auto gramColumn(const BM& B, std::index_sequence<Ks...>) {
  return ((B.col(Ks).template tail<L>() * B(J, Ks)) + ...);
}

/// X <- X + Sign * B B^T on the lower triangle of X's leading N x N block, column by column, with
/// each column's length known at compile time so that the segment is fully unrolled and
/// vectorised (a runtime length of 1 to 15 is not).
template <int N, int M, int Sign, int J = 0, typename Mat>
inline void addGramColumns(Mat& X, const Eigen::Matrix<double, N, M>& B) {
  if constexpr (J < N) {
    constexpr int L = N - J;
    auto x = X.col(J).template segment<L>(J);
    if constexpr (Sign > 0)
      x += gramColumn<L, J>(B, std::make_index_sequence<M>{});
    else
      x -= gramColumn<L, J>(B, std::make_index_sequence<M>{});
    addGramColumns<N, M, Sign, J + 1>(X, B);
  }
}

/// The upper triangle of P from its lower one.
template <int J = 0>
inline void mirrorLower(StateMat& P) {
  if constexpr (J < kNumStates - 1) {
    constexpr int L = kNumStates - 1 - J;
    P.row(J).template segment<L>(J + 1) = P.col(J).template segment<L>(J + 1).transpose();
    mirrorLower<J + 1>(P);
  }
}

/// J <- J + A^T A on the lower triangle of J's leading N x N block, from At = A^T (the
/// eigen-analysis reads only the lower triangle, segmentReport mirrors it).
template <int M, int N>
inline void addGramLower(StateMat& J, const Eigen::Matrix<double, N, M>& At) {
  addGramColumns<N, M, 1>(J, At);
}

/// Rows R0 to R0+2 of the symmetric P from its lower triangle (the upper one may be stale).
template <int R0>
inline Eigen::Matrix<double, 3, kNumStates> rowsFromLower(const StateMat& P) {
  Eigen::Matrix<double, 3, kNumStates> R;
  if constexpr (R0 > 0) R.leftCols<R0>() = P.block<3, R0>(R0, 0);
  R.middleCols<3>(R0) = P.block<3, 3>(R0, R0).selfadjointView<Eigen::Lower>();
  constexpr int Rest = kNumStates - R0 - 3;
  if constexpr (Rest > 0) R.rightCols<Rest>() = P.block<Rest, 3>(R0 + 3, R0).transpose();
  return R;
}

/// Columns C0 to C0+2 of the symmetric P from its lower triangle.
template <int C0>
inline Eigen::Matrix<double, kNumStates, 3> colsFromLower(const StateMat& P) {
  Eigen::Matrix<double, kNumStates, 3> R;
  if constexpr (C0 > 0) R.topRows<C0>() = P.block<3, C0>(C0, 0).transpose();
  R.middleRows<3>(C0) = P.block<3, 3>(C0, C0).selfadjointView<Eigen::Lower>();
  constexpr int Rest = kNumStates - C0 - 3;
  if constexpr (Rest > 0) R.bottomRows<Rest>() = P.block<Rest, 3>(C0 + 3, C0);
  return R;
}

/// Covariance-only measurement updates for the prediction: the filter's updates (updateStar,
/// Relinearized, and updateVelocity) at a zero error state, where the measurement equals its
/// prediction, the Gauss-Newton loop stops after its first pass and x stays zero. What is left
/// is P+ = P - (HP)^T S^-1 (HP) with the filter's R (star noise plus the second-order term);
/// the filter's Joseph form gives the same P up to rounding (tst_observability checks 1e-9).
/// The downdate is kept factored, (HP)^T S^-1 (HP) = U^T U with U = L^-1 HP and S = L L^T, as
/// Ut = U^T (15 x rows). The updates read and write only P's lower triangle (the step mirrors it
/// before the propagation). A star's factor is kept pending until the next update of the step: the
/// velocity update then reads its rows of P - U^T U from the pending factor and both downdates
/// go into P in one pass (the same P as one after the other, up to rounding).
struct StepUpdates {
  Eigen::Matrix<double, kNumStates, 2> starUt;
  bool starPending = false;

  /// H is non-zero only in its phi and alpha columns (Hphi, Ha), and the products use that.
  void star(StateMat& P, const Eigen::Matrix<double, 2, 3>& Hphi, const Eigen::Matrix<double, 2, 3>& Ha, double sx,
            double sy) {
    flush(P);
    // R as CalibrationFilter::updateStar builds it, second-order term included.
    const double trTheta = P.block<3, 3>(kAlpha, kAlpha).trace() + P.block<3, 3>(kPhi, kPhi).trace();
    const double var2 = 0.25 * trTheta * trTheta;
    Eigen::Matrix<double, 2, kNumStates> HP = Hphi.lazyProduct(rowsFromLower<kPhi>(P));
    HP.noalias() += Ha.lazyProduct(rowsFromLower<kAlpha>(P));
    Eigen::Matrix2d S = HP.middleCols<3>(kPhi).lazyProduct(Hphi.transpose());
    S.noalias() += HP.middleCols<3>(kAlpha).lazyProduct(Ha.transpose());
    S(0, 0) += sx * sx + var2;
    S(1, 1) += sy * sy + var2;
    if (!(S(0, 0) > 0.0)) return;
    const double l00 = std::sqrt(S(0, 0));
    const double l10 = S(1, 0) / l00;
    const double d1 = S(1, 1) - l10 * l10;
    if (!(d1 > 0.0)) return;  // S not positive definite: no update, like the filter's
    const double l11 = std::sqrt(d1);
    Eigen::Matrix2d Li;  // L^-1
    Li << 1.0 / l00, 0.0, -l10 / (l00 * l11), 1.0 / l11;
    starUt = Li.lazyProduct(HP).transpose();
    starPending = true;
  }

  void velocity(StateMat& P, double sigma) {
    // H = [0 I 0 0 0]: H P is P's dV rows, here as columns (P - U^T U with a pending star).
    Eigen::Matrix<double, kNumStates, 3> HPt = colsFromLower<kDv>(P);
    if (starPending)
      for (int c = 0; c < 3; ++c) HPt.col(c) -= starUt.col(0) * starUt(kDv + c, 0) + starUt.col(1) * starUt(kDv + c, 1);
    const double q = sigma * sigma;
    const auto S = HPt.middleRows<3>(kDv);  // lower triangle used
    const double s00 = S(0, 0) + q;
    if (!(s00 > 0.0)) return flush(P);
    const double l00 = std::sqrt(s00), l10 = S(1, 0) / l00, l20 = S(2, 0) / l00;
    const double d1 = S(1, 1) + q - l10 * l10;
    if (!(d1 > 0.0)) return flush(P);
    const double l11 = std::sqrt(d1), l21 = (S(2, 1) - l20 * l10) / l11;
    const double d2 = S(2, 2) + q - l20 * l20 - l21 * l21;
    if (!(d2 > 0.0)) return flush(P);
    const double l22 = std::sqrt(d2);
    // U^T = (HP)^T L^-T, column by column (forward substitution).
    Eigen::Matrix<double, kNumStates, 5> Ut;
    auto u = Ut.rightCols<3>();
    u.col(0) = HPt.col(0) / l00;
    u.col(1) = (HPt.col(1) - l10 * u.col(0)) / l11;
    u.col(2) = (HPt.col(2) - l20 * u.col(0) - l21 * u.col(1)) / l22;
    if (starPending) {
      Ut.leftCols<2>() = starUt;
      addGramColumns<kNumStates, 5, -1>(P, Ut);
      starPending = false;
    } else {
      const Eigen::Matrix<double, kNumStates, 3> U3 = u;
      addGramColumns<kNumStates, 3, -1>(P, U3);
    }
  }

  /// Applies a pending star downdate.
  void flush(StateMat& P) {
    if (!starPending) return;
    addGramColumns<kNumStates, 2, -1>(P, starUt);
    starPending = false;
  }
};

int rankOf(const Eigen::SelfAdjointEigenSolver<StateMat>& es, double tol) {
  const double mx = es.eigenvalues().maxCoeff();
  int r = 0;
  for (int k = 0; k < kNumStates; ++k) r += es.eigenvalues()[k] > tol * mx;
  return r;
}

/// The covariance of the paper's 15 states in the prediction: P and the information J as lower
/// triangles of fixed-size 15 x 15 matrices, the updates factored (StepUpdates), Phi(t, 0) kept as
/// its phi and dV rows.
struct CovPaper {
  static constexpr bool kModel = false;
  CovPaper(const CalibrationFilter& f, const Eigen::VectorXd& sigma0, const StarNoiseScale& sc,
           const ObservabilityOptions& o)
      : P(f.P()), sigma0(sigma0), noise(sc), opt(o) {
    symmetrize(P);
    // Phi(t, 0) = [A 0; 0 I]: Phi is the identity outside its phi and dV rows, whose alpha columns
    // are zero, so only A (those rows, columns phi to nabla) changes. Kept with J only when the
    // segment details ask for it. A is kept transposed (At = A^T, 12 x 6): its products then run
    // down 12-long columns.
    At.topRows<6>().setIdentity();
  }
  void step(CalibrationFilter&, const Mat3&, double, const Vec3&, const Vec3&) {}
  bool cached(const Mat3& C, double dt) const { return haveCached && dt == cachedDt && C == cachedC; }
  bool transition(CalibrationFilter& filter, bool cachedStep, bool single, const Mat3& C1, double dt1) {
    if (!cachedStep && !(filter.pending() > 0.0)) return false;
    if (!cachedStep) {
      filter.transition(phiTop, Qd);
      haveCached = single;
      if (single) {
        cachedC = C1;
        cachedDt = dt1;
      }
    }
    return true;
  }
  void propagate(bool details) {
    // P <- Phi P Phi^T + Qd as CalibrationFilter::propagate does it, on P's lower triangle
    // (the step ends by mirroring it). With Pt = Phi's top rows, phi to nabla columns (the
    // alpha ones are zero): M = Pt P[0:12, :] gives the new rows 0-5 right of the first 6
    // columns, and the new top-left block is Qd + M[:, 0:12] Pt^T (its lower triangle is kept).
    const Eigen::Matrix<double, 6, 12> Pt = phiTop.leftCols<12>();
    const Eigen::Matrix<double, 6, kNumStates> M = Pt.lazyProduct(P.topRows<12>());
    const Eigen::Matrix<double, 6, 6> Ptl = M.leftCols<12>().lazyProduct(Pt.transpose());
    P.topLeftCorner<6, 6>() = Ptl + Qd;
    P.bottomLeftCorner<9, 6>() = M.rightCols<9>().transpose();
    if (details) {
      // [A 0] <- Phi_top [A 0; 0 I]: A <- Phi_top[:, 0:6] A + [0, Phi_top[:, 6:12]], i.e.
      // At <- At Phi_top[:, 0:6]^T + [0; Phi_top[:, 6:12]^T].
      Eigen::Matrix<double, 12, 6> An = At.lazyProduct(phiTop.leftCols<6>().transpose());
      An.bottomRows<6>() += phiTop.middleCols<6>(6).transpose();
      At = An;
    }
  }
  void star(const Eigen::Matrix<double, 2, 3>& Hup, const Eigen::Matrix<double, 2, 3>& Hua, const Eigen::Vector2d&,
            double sx, double sy, bool details) {
    if (details) {
      // H Phi(t, 0) = [Hphi A[0:3, :], Halpha]: H has only phi and alpha columns.
      Eigen::Matrix<double, 2, 3> Hp = Hup, Ha = Hua;
      Hp.row(0) *= noise.invX;  // R^-1/2 H
      Hp.row(1) *= noise.invY;
      Ha.row(0) *= noise.invX;
      Ha.row(1) *= noise.invY;
      Eigen::Matrix<double, kNumStates, 2> HPsiT;  // (H Phi(t, 0))^T
      HPsiT.topRows<12>() = At.leftCols<3>().lazyProduct(Hp.transpose());
      HPsiT.bottomRows<3>() = Ha.transpose();
      addGramLower<2, kNumStates>(J, HPsiT);
    }
    updates.star(P, Hup, Hua, sx, sy);
  }
  void velocity(double sigma, bool details) {
    if (details) {
      const Eigen::Matrix<double, 12, 3> HPsiT = At.middleCols<3>(kDv) * noise.invVel;
      addGramLower<3, 12>(J, HPsiT);
    }
    updates.velocity(P, sigma);
  }
  void endStep() {
    updates.flush(P);
    // The updates leave only P's lower triangle current: mirror it (P is then exactly symmetric).
    mirrorLower(P);
  }
  Eigen::VectorXd sigma() const { return P.diagonal().cwiseMax(0.0).cwiseSqrt(); }
  SegmentObservability details(SegmentObservability s) const {
    const StateMat Js = J.selfadjointView<Eigen::Lower>();  // J is kept as its lower triangle
    const StateVec s0 = sigma0;
    const auto D = s0.asDiagonal();
    const StateMat Jn = D * Js * D;
    // Only the eigenvalues are reported (and ranked): no eigenvectors to accumulate.
    Eigen::SelfAdjointEigenSolver<StateMat> es(0.5 * (Jn + Jn.transpose()), Eigen::EigenvaluesOnly);
    s.eigenvalues = es.eigenvalues();
    s.rank = rankOf(es, opt.rankTolerance);
    s.weak = weakDirectionsOf<12>(StateLayout(), P, sigma0, opt.couplingThreshold);
    return s;
  }

  StateMat P;
  StateMat J = StateMat::Zero();  // information about x(0)
  Eigen::Matrix<double, 12, 6> At = Eigen::Matrix<double, 12, 6>::Zero();
  Eigen::Matrix<double, 6, kNumStates> phiTop;
  Eigen::Matrix<double, 6, 6> Qd;
  StepUpdates updates;
  // The last transition, when its step was one accumulate call at attitude cachedC.
  bool haveCached = false;
  Mat3 cachedC = Mat3::Zero();
  double cachedDt = 0.0;
  Eigen::VectorXd sigma0;
  StarNoiseScale noise;
  const ObservabilityOptions& opt;
};

}  // namespace

namespace obs_detail {
std::vector<WeakDirection> weakDirections(const StateLayout& L, const StateMatX& P, const Eigen::VectorXd& sigma0,
                                          double couplingThreshold) {
  return weakDirectionsOf<Eigen::Dynamic>(L, P, sigma0, couplingThreshold);
}
}  // namespace obs_detail

ObservabilityReport analyzeObservability(const Scenario& sc, const ObservabilityOptions& opt) {
  ObservabilityReport rep;
  Simulator sim(sc, sc.seed);
  const Trajectory& traj = sim.trajectory();
  EngineConfig ecfg = sim.engineConfig();
  ecfg.timeOffset.enabled = opt.timeOffset;
  FilterConfig fcfg = CalibrationEngine::filterConfigOf(ecfg);
  fcfg.model = MeasurementModel::Relinearized;
  fcfg.gateChi2 = 0.0;
  const StateLayout& L = fcfg.layout;
  rep.layout = L;
  if (opt.initialP) {
    if (opt.initialP->rows() != L.size() || opt.initialP->cols() != L.size())
      throw InputError("analyzeObservability: the initial covariance is " + std::to_string(opt.initialP->rows()) +
                       " x " + std::to_string(opt.initialP->cols()) + ", the scenario's layout has " +
                       std::to_string(L.size()) + " states");
    fcfg.p0 = opt.initialP->topLeftCorner<kNumStates, kNumStates>();
    fcfg.p0Sigma = fcfg.p0->diagonal().cwiseMax(0.0).cwiseSqrt();
    if (L.extras() > 0) fcfg.p0SigmaExtra = opt.initialP->diagonal().tail(L.extras()).cwiseMax(0.0).cwiseSqrt();
  }
  CalibrationFilter filter(sc.site, fcfg);
  if (opt.initialP && L.extras() > 0) filter.setFull(StateVecX::Zero(L.size()), StateMatX(*opt.initialP));
  // Linearised at the truth: the IMU model's inverses of the true errors.
  const ImuCompensation truthModel(sim.truth().imu);
  filter.setImuInverses(truthModel.gyroInverse(), truthModel.accelInverse());
  Eigen::VectorXd sigma0(L.size());
  sigma0.head<kNumStates>() = fcfg.p0Sigma;
  if (L.extras() > 0) sigma0.tail(L.extras()) = fcfg.p0SigmaExtra;
  if (opt.sigma0) sigma0 = *opt.sigma0;
  const RunTruth truth = sim.truth();
  const Mat3 C_m_s = installationDcm(truth.installation);
  const double starPeriod = 1.0 / sc.star.rateHz;
  const auto& spans = traj.spans();
  const double T = traj.duration();
  obs_detail::PredictionTrace tr;
  if (L.extras() == 0) {
    CovPaper cov(filter, sigma0, StarNoiseScale::of(sc), opt);
    tr = obs_detail::runPrediction(sc, opt, sim, filter, cov, sigma0, rep);
  } else {
    tr = obs_detail::predictModel(sc, opt, sim, filter, sigma0, rep);
  }
  const std::vector<std::int64_t>& starIds = tr.starIds;
  const int sightings = tr.sightings;
  const std::vector<Vec3>& sightedRs = tr.sightedRs;
  const SegmentObservability& last = rep.segments.back();
  rep.finalSigma = last.sigma;
  rep.finalDegree = last.degree;
  rep.finalWeak = last.weak;
  rep.finalRank = last.rank;
  if (!opt.runChecks) return rep;

  // ---- Plan checks, derived from what the analysis found. ----
  auto check = [&](std::string code, std::string sev, std::string msg, std::string fix, std::vector<int> states,
                   int seg = -1, std::vector<std::string> args = {}) {
    rep.checks.push_back(
        {std::move(code), std::move(sev), std::move(msg), std::move(fix), std::move(states), seg, std::move(args)});
  };
  auto withWeak = [](std::vector<std::string> a, const WeakDirection& w) {
    a.insert(a.end(), w.args.begin(), w.args.end());
    return a;
  };
  // Rotation axes in n (the geometry behind a phi-alpha coupling).
  std::vector<Vec3> axesN;
  for (const auto& sp : spans) {
    if (std::abs(sp.angle) < 1e-9) continue;
    const Vec3 e = eulerToDcm(sp.startAttitude) * sp.axis;
    bool dup = false;
    for (const Vec3& a2 : axesN) dup = dup || a2.cross(e).norm() < std::sin(5 * units::kDeg);
    if (!dup) axesN.push_back(e);
  }
  const double field = std::min(sc.star.fieldX, sc.star.fieldY);
  // alpha_z against the cross-boresight installation angles: a star on the boresight gives no
  // lever arm for a turn about it.
  {
    const double ratio = rep.finalSigma[kAlpha + 2] / std::max(rep.finalSigma[kAlpha], rep.finalSigma[kAlpha + 1]);
    if (ratio > 20.0 && sightings > 0) {
      double offBoresightSum = 0.0;
      for (const Vec3& r_s : sightedRs) offBoresightSum += std::atan2(std::hypot(r_s.x(), r_s.y()), r_s.z());
      const double meanOffBoresight = offBoresightSum / sightings;
      const bool onAxis = ratio > 50.0;
      check(onAxis ? "star_on_boresight" : "stars_near_boresight", onAxis ? "error" : "warning",
            "alpha_z ends " + fmt("%.0f", ratio) + " times less certain than alpha_x/alpha_y (" +
                fmt("%.3g", rep.finalSigma[kAlpha + 2] / units::kArcsec) + " arcsec): the stars lie " +
                fmt("%.1f", meanOffBoresight / units::kArcsec) +
                " arcsec from the boresight on average, so a turn about the boresight hardly moves them.",
            "Choose stars well off the boresight (a few tenths of the field or more), or use a wider field.",
            {kAlpha + 2}, -1,
            {fmt("%.0f", ratio), fmt("%.3g", rep.finalSigma[kAlpha + 2] / units::kArcsec),
             fmt("%.1f", meanOffBoresight / units::kArcsec)});
    }
  }
  for (const WeakDirection& w : rep.finalWeak) {
    const bool phiAlpha = std::any_of(w.states.begin(), w.states.end(), [](int s) { return s < 3; }) &&
                          std::any_of(w.states.begin(), w.states.end(), [](int s) { return s >= kAlpha; });
    if (phiAlpha && axesN.size() < 2) {
      check("single_rotation_axis", "error",
            std::string(axesN.empty() ? "The plan has no rotation" : "Every rotation turns about one axis") + ": " +
                w.text + ".",
            "Add a rotation about a second axis (for example roll 45 deg at 15 deg/s) after the first one.", w.states,
            -1, withWeak({axesN.empty() ? "none" : "one"}, w));
    } else if (static_cast<int>(starIds.size()) < 3) {
      check("few_star_sightings", "error",
            "Only " + std::to_string(starIds.size()) + " distinct star(s) seen: " + w.text + ".",
            "Sight at least three different stars, at different attitudes.", w.states, -1,
            withWeak({std::to_string(starIds.size())}, w));
    } else if (w.states.size() == 1) {
      check("weakly_observable_state", "info", w.text + " over this plan.",
            "Expected for gyro drift under angle random walk (see docs); a longer plan reduces it as 1/sqrt(T).",
            w.states, -1, withWeak({}, w));
    } else {
      check("weak_direction", "warning", w.text + ".",
            "Lengthen the plan, or dwell at a new attitude reached by a rotation about another axis.", w.states, -1,
            withWeak({}, w));
    }
  }
  if (static_cast<int>(starIds.size()) < 3 &&
      std::none_of(rep.checks.begin(), rep.checks.end(),
                   [](const PlanCheck& c) { return c.code == "few_star_sightings"; }))
    check("few_star_sightings", "error",
          "Only " + std::to_string(starIds.size()) + " distinct star(s) seen in the whole plan.",
          "Sight at least three different stars, at different attitudes.", {kAlpha, kAlpha + 1, kAlpha + 2}, -1,
          {std::to_string(starIds.size())});
  // Dwells that add no information: no phi/eps/nabla/alpha sigma drops by 1 % over the dwell.
  for (std::size_t i = 0; i < spans.size(); ++i) {
    const auto& sp = spans[i];
    if (std::abs(sp.angle) > 1e-9 || sp.end - sp.start < 10.0) continue;
    const Eigen::VectorXd& before = i == 0 ? sigma0 : rep.segments[i - 1].sigma;
    const Eigen::VectorXd& after = rep.segments[i].sigma;
    double best = 0.0;
    for (int k = 0; k < L.size(); ++k) {
      if (k >= kDv && k < kEps) continue;
      const double gain = 1.0 - after[k] / before[k];
      best = std::max(best, gain);
    }
    if (best < 0.01)
      check("dwell_no_information", "info",
            "The dwell of segment " + std::to_string(i + 1) + " (" + fmt("%.0f", sp.end - sp.start) +
                " s) reduces no uncertainty by even 1 %.",
            "Shorten it, or move it to an attitude reached by a rotation about a new axis.", {}, static_cast<int>(i),
            {std::to_string(i + 1), fmt("%.0f", sp.end - sp.start)});
  }
  // Rotations fast enough to lose the star between two frames: the boresight sweeps the sky at
  // the rate component perpendicular to it.
  const Vec3 boresight_m = C_m_s * Vec3::UnitZ();
  for (std::size_t i = 0; i < spans.size(); ++i) {
    const auto& sp = spans[i];
    if (sp.peakRate <= 0.0) continue;
    const double sweep = sp.peakRate * sp.axis.cross(boresight_m).norm();
    if (sweep <= 0.0) continue;
    const double crossing = field / sweep;
    if (crossing < starPeriod)
      check("rotation_loses_star", "warning",
            "Segment " + std::to_string(i + 1) + " sweeps the boresight at " + fmt("%.1f", sweep / units::kDeg) +
                " deg/s: a star crosses the " + fmt("%.1f", field / units::kDeg) + " deg field in " +
                fmt("%.2f", crossing) + " s, faster than the " + fmt("%.1f", starPeriod) +
                " s frame period, so no star is tracked during the turn.",
            "Turn slower than " + fmt("%.2f", field / starPeriod / units::kDeg) +
                " deg/s to keep tracking, or accept re-acquisition after the turn.",
            {}, static_cast<int>(i),
            {std::to_string(i + 1), fmt("%.1f", sweep / units::kDeg), fmt("%.1f", field / units::kDeg),
             fmt("%.2f", crossing), fmt("%.1f", starPeriod), fmt("%.2f", field / starPeriod / units::kDeg)});
  }
  // Catalogue stars: a field too small for the catalogue's density.
  if (sc.star.mode == StarMode::Catalog) {
    const sky::StarAvailability av = sky::assessStarAvailability(sim.scenario());
    if (av.few)
      check("few_catalog_stars", av.emptyDwells > 0 ? "warning" : "info", av.message, av.suggestion, {}, -1,
            {fmt("%g", sc.star.fieldX / units::kDeg) + "x" + fmt("%g", sc.star.fieldY / units::kDeg),
             fmt("%.2f", av.expectedInField), fmt("%.1f", sc.star.magnitudeLimit), std::to_string(av.catalogStars),
             fmt("%.3f", av.perSquareDegree), std::to_string(av.emptyDwells), std::to_string(av.dwells),
             av.emptySegments});
  }
  // Requested accuracy (targets of states the layout does not hold: the design and the verdict say so).
  for (int k = 0; k < L.size(); ++k) {
    const double target = opt.target[L.id(k)];
    if (target <= 0 || rep.finalSigma[k] <= target) continue;
    const double factor = std::pow(rep.finalSigma[k] / target, 2.0);
    check("plan_too_short", "warning",
          name(L, k) + " reaches " + fmt("%.3g", rep.finalSigma[k] * L.scale(k)) + " " + std::string(L.unit(k)) +
              " (1 sigma), not the requested " + fmt("%.3g", target * L.scale(k)) + ".",
          "For a noise-limited state, about " + fmt("%.0f", T * factor) + " s of plan would be needed (" +
              fmt("%.1f", factor) + "x longer), or better stars/sensors.",
          {k}, -1,
          {name(L, k), fmt("%.3g", rep.finalSigma[k] * L.scale(k)), std::string(L.unit(k)),
           fmt("%.3g", target * L.scale(k)), fmt("%.0f", T * factor), fmt("%.1f", factor)});
  }
  // The IMU model's weak states, with the motion that makes each observable.
  if (L.extras() > 0) obs_detail::modelStateChecks(traj, rep, opt.target);
  // States the plan does not improve at all.
  for (int k = 0; k < L.size(); ++k) {
    if (k >= kDv && k < kEps) continue;
    if (rep.finalDegree[k] < 1.05 && std::none_of(rep.checks.begin(), rep.checks.end(), [&](const PlanCheck& c) {
          return std::find(c.states.begin(), c.states.end(), k) != c.states.end();
        }))
      check("state_not_improved", "warning",
            name(L, k) + " ends with almost its initial uncertainty (degree " + fmt("%.2f", rep.finalDegree[k]) + ").",
            "See the weak directions: the plan does not excite this state.", {k}, -1,
            {name(L, k), fmt("%.2f", rep.finalDegree[k])});
  }
  return rep;
}

std::vector<WhatIfRow> compareObservability(const ObservabilityReport& a, const ObservabilityReport& b) {
  std::vector<WhatIfRow> rows;
  const int n = static_cast<int>(std::min(a.finalSigma.size(), b.finalSigma.size()));
  for (int k = 0; k < n; ++k)
    rows.push_back(
        {k, a.finalSigma[k], b.finalSigma[k], a.finalSigma[k] > 0 ? b.finalSigma[k] / a.finalSigma[k] : 0.0});
  return rows;
}

json observabilityJson(const ObservabilityReport& r) {
  const StateLayout& L = r.layout;
  auto states = [&](const Eigen::VectorXd& v, bool scale) {
    json o = json::object();
    for (int i = 0; i < L.size(); ++i) o[name(L, i)] = scale ? v[i] * L.scale(i) : v[i];
    return o;
  };
  json segs = json::array();
  for (const auto& s : r.segments) {
    json w = json::array();
    for (const auto& d : s.weak) w.push_back(d.text);
    segs.push_back({{"segment", s.segment},
                    {"end_s", s.end},
                    {"rank", s.rank},
                    {"sigma", states(s.sigma, true)},
                    {"degree", states(s.degree, false)},
                    {"weak_directions", w},
                    {"star_sightings", s.starSightings}});
  }
  json checks = json::array();
  for (const auto& c : r.checks) {
    json st = json::array();
    for (int s : c.states) st.push_back(name(L, s));
    json o = {{"code", c.code}, {"severity", c.severity}, {"message", c.message}, {"states", st}, {"fix", c.fix}};
    if (c.segment >= 0) o["segment"] = c.segment;
    checks.push_back(o);
  }
  json units = json::object();
  for (int i = 0; i < L.size(); ++i) units[name(L, i)] = std::string(L.unit(i));
  json j = {{"schema_version", 1},
          {"segments", segs},
          {"final",
           {{"sigma", states(r.finalSigma, true)}, {"degree", states(r.finalDegree, false)}, {"rank", r.finalRank}}},
          {"checks", checks},
          {"units", units},
          {"degree_definition", "sqrt(P0_ii / P_ii(t))"}};
  if (L.extras() > 0) j["model"] = L.modelName();  // the paper's layout: the JSON as before
  return j;
}

std::vector<ObservabilityStatus> observabilityStatus(const StateLayout& L, const Eigen::VectorXd& sigma0,
                                                     const Eigen::VectorXd& sigma, double threshold) {
  std::vector<ObservabilityStatus> out;
  const int n = static_cast<int>(std::min({static_cast<Eigen::Index>(L.size()), sigma0.size(), sigma.size()}));
  for (int i = 0; i < n; ++i) {
    ObservabilityStatus s;
    s.state = i;
    s.degree = sigma[i] > 0 ? sigma0[i] / sigma[i] : 1e9;
    s.observable = s.degree >= threshold;
    const std::string name(L.name(i));
    const std::string_view group = L.group(i);
    if (!s.observable) {
      std::string hint;
      if (group == "Kg")
        hint = name.size() > 3 && name[name.size() - 1] == name[name.size() - 2]
                   ? std::string("turn at least 180 deg about ") + name.back() + ", with stars before and after"
                   : std::string("turn about ") + name.back() + ", with stars before and after";
      else if (group == "Ka" || group == "gsens")
        hint = std::string("dwell with the ") + name.back() + " axis up, then down";
      else if (group == "lever")
        hint = "turn faster, about an axis across the lever arm";
      else if (group == "time_skew" || group == "time_offset")
        hint = "turn while the stars are tracked";
      else if (name == "alpha_z" || name == "phi_U")
        hint = "rotate about a second axis";
      else if (name.rfind("alpha", 0) == 0)
        hint = "wait for more star frames";
      else if (name.rfind("eps", 0) == 0)
        hint = "hold still longer, then rotate heading";
      else if (name.rfind("nabla", 0) == 0)
        hint = "tilt (roll) the IMU to separate it from the attitude error";
      else
        hint = "keep the session running";
      s.text = name + " not observable yet: " + hint;
    } else {
      char buf[64];
      std::snprintf(buf, sizeof buf, " observable (sigma reduced %.1f-fold)", s.degree);
      s.text = name + buf;
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace starcal
