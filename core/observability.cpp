// SPDX-License-Identifier: GPL-3.0-or-later
#include "observability.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include <Eigen/Eigenvalues>
#include <nlohmann/json.hpp>

#include "imu_model.h"
#include "simulator.h"
#include "sky/pointing.h"
#include "units.h"

namespace starcal {

using nlohmann::json;

namespace {

std::string name(int i) { return std::string(kStateNames[i]); }

/// Below this field width (rad) stars as far off the boresight as the field allows still give
/// alpha_z a short lever arm: the narrow_field check (the paper's 1x1 deg field, group 2).
constexpr double kNarrowField = 3.0 * units::kDeg;

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

/// Weak directions from the predicted posterior covariance.
/// (1) Couplings: eigenvectors of the posterior correlation matrix (velocity errors left out)
///     with a small eigenvalue mu. For such a vector v the combination sum_i v_i x_i / sigma_i is
///     known with variance mu while each x_i alone is not: with two states, "only their sum (or
///     difference) is seen". mu < couplingThreshold (0.1, i.e. |correlation| > 0.9 for a pair).
/// (2) States the plan barely improves: degree sqrt(P0/P) below 1.5.
/// N: the states without dV (12 for the paper's 15, Eigen::Dynamic over a larger layout); P and
/// sigma0 over the layout L.
template <int N, typename PM, typename SV>
std::vector<WeakDirection> weakDirectionsOf(const PM& P, const SV& sigma0, double couplingThreshold,
                                            const StateLayout& L) {
  std::vector<WeakDirection> out;
  const int n = L.size();
  std::vector<int> idx;
  for (int i = 0; i < n; ++i)
    if (i < kDv || i >= kEps) idx.push_back(i);
  const int kN = static_cast<int>(idx.size());
  auto stateName = [&](int i) { return std::string(L.name(i)); };
  auto setComponent = [&](WeakDirection& w, int i, double v) {
    if (i < kNumStates)
      w.vector[i] = v;
    else
      w.vectorExtra[i - kNumStates] = v;
  };
  Eigen::Matrix<double, N, N> Corr;
  Eigen::Matrix<double, N, 1> sig;
  Corr.resize(kN, kN);
  sig.resize(kN);
  for (int a = 0; a < kN; ++a) sig[a] = std::sqrt(std::max(P(idx[a], idx[a]), 1e-300));
  for (int a = 0; a < kN; ++a)
    for (int b = 0; b < kN; ++b) Corr(a, b) = P(idx[a], idx[b]) / (sig[a] * sig[b]);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, N, N>> es(Corr);
  for (int k = 0; k < kN; ++k) {
    const double mu = es.eigenvalues()[k];
    if (mu >= couplingThreshold) break;
    const Eigen::Matrix<double, N, 1> v = es.eigenvectors().col(k);
    const double vmax = v.cwiseAbs().maxCoeff();
    WeakDirection w;
    if (n > kNumStates) w.vectorExtra = Eigen::VectorXd::Zero(n - kNumStates);
    w.information = std::max(0.0, mu);
    std::vector<std::pair<int, double>> comp;
    for (int a = 0; a < kN; ++a) {
      setComponent(w, idx[a], v[a]);
      if (std::abs(v[a]) > 0.3 * vmax) comp.push_back({idx[a], v[a]});
    }
    std::sort(comp.begin(), comp.end(), [](auto& x, auto& y) { return std::abs(x.second) > std::abs(y.second); });
    for (auto& c : comp) w.states.push_back(c.first);
    if (comp.size() == 2) {
      const bool same = comp[0].second * comp[1].second > 0;
      w.text = stateName(comp[0].first) + " and " + stateName(comp[1].first) + " move together: only their " +
               (same ? "sum" : "difference") + " is seen";
      w.args = {same ? "sum" : "difference"};
    } else {
      std::string list;
      for (std::size_t i = 0; i < comp.size(); ++i)
        list += (i == 0 ? "" : i + 1 == comp.size() ? " and " : ", ") + stateName(comp[i].first);
      w.text = list + " move together: only a combination of them is seen";
      w.args = {"combination"};
    }
    w.args.push_back(fmt("%.3g", mu));
    w.text += " (correlation eigenvalue " + fmt("%.3g", mu) + ")";
    out.push_back(w);
  }
  for (int i = 0; i < n; ++i) {
    if (i >= kDv && i < kEps) continue;
    const double degree = sigma0[i] / std::sqrt(std::max(P(i, i), 1e-300));
    if (degree >= 1.5) continue;
    WeakDirection w;
    if (n > kNumStates) w.vectorExtra = Eigen::VectorXd::Zero(n - kNumStates);
    w.information = degree;
    setComponent(w, i, 1.0);
    w.states = {i};
    w.text = stateName(i) + " is weakly observable: its uncertainty falls only by a factor " + fmt("%.2f", degree);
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

}  // namespace

namespace {

/// The covariance-only run of the filter along the plan behind analyzeObservability: the predicted
/// covariance P and, with the segment details, the information J about x(0), stepped through the
/// plan's exact motion. One object a prediction; its steps read top to bottom in run().
class Prediction {
 public:
  Prediction(const Scenario& sc, const ObservabilityOptions& opt);
  ObservabilityReport run();

 private:
  void propagate(double t, double tNext);
  // The states beyond the 15 (the IMU model's): the filter's model columns fed with the true
  // increments, and the whole covariance propagated and updated as one (docs/observability.md).
  void accumulateModel(const Mat3& C, const Vec3& w_nm, double h);
  void propagateLayout(double T);
  using Rows3 = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxStates>;
  template <int M>
  void downdateLayout(const Eigen::Matrix<double, M, Eigen::Dynamic, 0, M, kMaxStates>& HP,
                      const Eigen::Matrix<double, M, M>& S);
  void observeStars(double t, const Mat3& C_n_m);
  void zeroVelocity();
  void pushCurve(double t);
  StateVec sigmaNow() const { return StateVec(P_.diagonal().cwiseMax(0.0).cwiseSqrt()); }
  Eigen::VectorXd sigmaExtraNow() const { return Pf_.diagonal().tail(na_).cwiseMax(0.0).cwiseSqrt(); }
  /// sigma0 over the whole layout.
  Eigen::VectorXd sigma0Layout() const;
  SegmentObservability segmentReport(int segment, double tEnd) const;
  void planChecks();
  void check(std::string code, std::string sev, std::string msg, std::string fix, std::vector<int> states, int seg = -1,
             std::vector<std::string> args = {});
  void checkBoresight();
  void checkWeakDirections();
  void checkDwells();
  void checkFastRotations();
  void checkCatalogStars();
  void checkTargets();
  void checkNotImproved();
  void checkImuModel();
  void rankChecks();

  const Scenario& sc_;
  const ObservabilityOptions& opt_;
  Simulator sim_;
  const Trajectory& traj_;
  FilterConfig fcfg_;
  CalibrationFilter filter_;
  StateVec sigma0_;
  Mat3 C_m_s_;
  InstallationRotations trueInstallation_;  // the star model's, once
  Vec3 f_n_;
  double dtImu_, starNoiseX_, starNoiseY_;
  std::unique_ptr<StarSource> source_;
  Rng rng_;
  std::vector<SkyStar> sky_;
  // Phi(t, 0) = [A 0; 0 I]: Phi is the identity outside its phi and dV rows, whose alpha columns
  // are zero, so only A (those rows, columns phi to nabla) changes. Kept with J only when the
  // segment details ask for it. A is kept transposed (At = A^T, 12 x 6): its products then run
  // down 12-long columns.
  bool details_;
  Eigen::Matrix<double, 12, 6> At_ = Eigen::Matrix<double, 12, 6>::Zero();
  StateMat J_ = StateMat::Zero();  // information about x(0)
  StateMat P_;                     // the predicted covariance; the filter builds the transitions
  Eigen::Matrix<double, 6, kNumStates> phiTop_;
  Eigen::Matrix<double, 6, 6> Qd_;
  double T_, starPeriod_;
  // Reciprocals for the information's R^-1/2 H (a multiplication a sighting instead of a division).
  double invNoiseX_, invNoiseY_, invVelSigma_;
  double tanHalfX_, tanHalfY_;
  double nextStar_, nextVel_, nextCurve_ = 0.0;
  std::vector<std::int64_t> starIds_;  // every sighting's id; sorted and made unique at the end
  int sightings_ = 0;
  // Each sighting's direction in s, for the boresight check (its mean off-boresight angle is taken
  // only when that check needs it).
  std::vector<Vec3> sightedRs_;
  std::size_t pieceIdx_ = 0;
  // The last transition, when its step was one accumulate call at attitude cachedC_.
  bool haveCached_ = false;
  Mat3 cachedC_ = Mat3::Zero();
  double cachedDt_ = 0.0;
  StepUpdates updates_;
  // The states beyond the 15 (none with the paper's model: then nothing below is used).
  StateLayout layout_;
  int na_ = 0;
  bool lever_ = false;  // the size effect's columns depend on the rate change: no cached transition
  using TopRows = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxStates>;
  StateMatX Pf_;                          // the whole covariance
  StateMatX Jf_;                          // the information about x(0) over the layout
  TopRows PsiTop_;                        // Phi(t, 0)'s phi and dV rows (the others are the identity's)
  CalibrationFilter::TopExtra phiExtra_;  // the last transition's extra columns (phi and dV rows)
  Eigen::VectorXd sigma0Extra_, qExtra_;
  Vec3 w_ie_n_ = Vec3::Zero(), prevW_ = Vec3::Zero();
  bool havePrevW_ = false;
  ObservabilityReport rep_;
};

Prediction::Prediction(const Scenario& sc, const ObservabilityOptions& opt)
    : sc_(sc),
      opt_(opt),
      sim_(sc, sc.seed),
      traj_(sim_.trajectory()),
      fcfg_([&] {
        FilterConfig f = sim_.engineConfig().filter;
        f.model = MeasurementModel::Relinearized;
        f.gateChi2 = 0.0;
        if (opt.initialP) {
          f.p0 = *opt.initialP;
          f.p0Sigma = opt.initialP->diagonal().cwiseMax(0.0).cwiseSqrt();
        }
        if (f.layout.has(model_term::kTimeOffset)) {
          // The time offset stays outside the prediction (as before the chosen layouts): it is the
          // layout's last state.
          const StateLayout L(f.layout.terms() & ~model_term::kTimeOffset);
          const Eigen::VectorXd s0 = f.p0SigmaExtra.head(L.extras());
          f.p0SigmaExtra = s0;
          if (f.randomWalkExtra.size() > L.extras()) {
            const Eigen::VectorXd rw = f.randomWalkExtra.head(L.extras());
            f.randomWalkExtra = rw;
          }
          f.layout = L;
        }
        return f;
      }()),
      filter_(sc.site, fcfg_),
      sigma0_(opt.sigma0 ? *opt.sigma0 : fcfg_.p0Sigma),
      C_m_s_(installationDcm(sim_.truth().installation)),
      trueInstallation_(sim_.truth().installation),
      f_n_(-gravityN(sc.site)),
      dtImu_(1.0 / sc.imu.rateHz),
      starNoiseX_(sc.filter.starNoise ? *sc.filter.starNoise : sc.star.noiseX),
      starNoiseY_(sc.filter.starNoise ? *sc.filter.starNoise : sc.star.noiseY),
      source_(makeStarSource(sim_.scenario())),
      rng_(Rng::deriveSeed(sc.seed, 2)),
      details_(opt.segmentDetails),
      P_(filter_.P()),
      T_(traj_.duration()),
      starPeriod_(1.0 / sc.star.rateHz),
      invNoiseX_(1.0 / starNoiseX_),
      invNoiseY_(1.0 / starNoiseY_),
      invVelSigma_(1.0 / sc.zeroVelocitySigma),
      tanHalfX_(std::tan(0.5 * sc.star.fieldX)),
      tanHalfY_(std::tan(0.5 * sc.star.fieldY)),
      nextStar_(starPeriod_),
      nextVel_(sc.zeroVelocityInterval) {
  At_.topRows<6>().setIdentity();
  symmetrize(P_);
  rep_.duration = T_;
  layout_ = fcfg_.layout;
  rep_.layout = layout_;
  na_ = layout_.extras();
  if (na_ > 0) {
    const int n = layout_.size();
    lever_ = layout_.lever() >= 0;
    // Linearised at the truth: the compensation's inverses of the true model.
    const ImuCompensation truthModel(sim_.truth().imu);
    filter_.setImuInverses(truthModel.gyroInverse(), truthModel.accelInverse());
    Pf_ = filter_.fullP();
    Pf_ = (0.5 * (Pf_ + Pf_.transpose())).eval();
    sigma0Extra_ = fcfg_.p0SigmaExtra;
    qExtra_ = fcfg_.randomWalkExtra.size() == na_ ? Eigen::VectorXd(fcfg_.randomWalkExtra.array().square().matrix())
                                                  : Eigen::VectorXd::Zero(na_);
    w_ie_n_ = earthRateN(sc.site);
    if (details_) {
      Jf_ = StateMatX::Zero(n, n);
      PsiTop_ = TopRows::Zero(6, n);
      PsiTop_.leftCols<6>().setIdentity();
    }
  }
}

Eigen::VectorXd Prediction::sigma0Layout() const {
  Eigen::VectorXd s(layout_.size());
  s.head<kNumStates>() = sigma0_;
  if (na_ > 0) s.tail(na_) = sigma0Extra_;
  return s;
}

void Prediction::accumulateModel(const Mat3& C, const Vec3& w_nm, double h) {
  // The true (compensated) increments of the step: the gyros sense the earth rate and the table's
  // turn, the accelerometers the reaction to gravity; the size effect's rate change from the
  // previous step (as ImuCompensation::lastRateChange).
  const Vec3 w = C.transpose() * w_ie_n_ + w_nm;
  const Vec3 dw = havePrevW_ ? Vec3(w - prevW_) : Vec3::Zero();
  prevW_ = w;
  havePrevW_ = true;
  filter_.accumulateModel(C, w * h, C.transpose() * f_n_ * h, h, dw);
}

void Prediction::propagateLayout(double T) {
  // P <- Phi P Phi^T + Qd over the whole layout, as CalibrationFilter::propagate with its blocks:
  // Phi is the identity but in its phi and dV rows Ft = [phiTop phiExtra].
  const int n = layout_.size();
  TopRows Ft(6, n);
  Ft.leftCols<kNumStates>() = phiTop_;
  Ft.rightCols(na_) = phiExtra_;
  // Small products, coefficient-based (lazyProduct): at these sizes the dynamic-size GEMM's packing
  // costs more than the arithmetic. P stays exactly symmetric (the new top-left block symmetrised).
  const TopRows M = Ft.lazyProduct(Pf_);
  const Eigen::Matrix<double, 6, 6> tl = M.lazyProduct(Ft.transpose()) + Qd_;
  Pf_.topRows<6>() = M;
  Pf_.leftCols<6>() = M.transpose();
  Pf_.topLeftCorner<6, 6>() = 0.5 * (tl + tl.transpose());
  Pf_.diagonal().tail(na_) += qExtra_ * T;
  if (details_) {
    // Phi(t, 0) <- Phi Phi(t, 0): its top rows Ft[:, 0:6] PsiTop + [0 Ft[:, 6:n]].
    TopRows Pn = Ft.leftCols<6>().lazyProduct(PsiTop_);
    Pn.rightCols(n - 6) += Ft.rightCols(n - 6);
    PsiTop_ = Pn;
  }
}

template <int M>
void Prediction::downdateLayout(const Eigen::Matrix<double, M, Eigen::Dynamic, 0, M, kMaxStates>& HP,
                                const Eigen::Matrix<double, M, M>& S) {
  // P <- P - (HP)^T S^-1 HP, as a factor: U = L^-1 HP with S = L L^T (no update when S is not
  // positive definite, like the filter's).
  const Eigen::LLT<Eigen::Matrix<double, M, M>> llt(S);
  if (llt.info() != Eigen::Success) return;
  const Eigen::Matrix<double, M, Eigen::Dynamic, 0, M, kMaxStates> U = llt.matrixL().solve(HP);
  Pf_.noalias() -= U.transpose().lazyProduct(U);  // entry (i, j) and (j, i) summed alike: P stays symmetric
}

void Prediction::pushCurve(double t) {
  if (opt_.historyInterval <= 0) return;
  ObservabilityPoint p;
  p.t = t;
  p.sigma = sigmaNow();
  p.degree = sigma0_.cwiseQuotient(p.sigma);
  if (na_ > 0) {
    p.sigmaExtra = sigmaExtraNow();
    p.degreeExtra = sigma0Extra_.cwiseQuotient(p.sigmaExtra);
  }
  rep_.curve.push_back(p);
  nextCurve_ = t + opt_.historyInterval;
}

SegmentObservability Prediction::segmentReport(int segment, double tEnd) const {
  SegmentObservability s;
  s.segment = segment;
  s.end = tEnd;
  s.sigma = sigmaNow();
  s.degree = sigma0_.cwiseQuotient(s.sigma);
  s.starSightings = sightings_;
  if (na_ > 0) {
    s.sigmaExtra = sigmaExtraNow();
    s.degreeExtra = sigma0Extra_.cwiseQuotient(s.sigmaExtra);
    if (!opt_.segmentDetails) return s;
    const Eigen::VectorXd s0 = sigma0Layout();
    const StateMatX Jn = s0.asDiagonal() * Jf_ * s0.asDiagonal();
    Eigen::SelfAdjointEigenSolver<StateMatX> es(0.5 * (Jn + Jn.transpose()), Eigen::EigenvaluesOnly);
    s.eigenvaluesLayout = es.eigenvalues();
    const double mx = es.eigenvalues().maxCoeff();
    s.rank = static_cast<int>((es.eigenvalues().array() > opt_.rankTolerance * mx).count());
    s.weak = weakDirectionsOf<Eigen::Dynamic>(Pf_, s0, opt_.couplingThreshold, layout_);
    return s;
  }
  if (!opt_.segmentDetails) return s;
  const auto D = sigma0_.asDiagonal();
  const StateMat Js = J_.selfadjointView<Eigen::Lower>();  // J is kept as its lower triangle
  const StateMat Jn = D * Js * D;
  // Only the eigenvalues are reported (and ranked): no eigenvectors to accumulate.
  Eigen::SelfAdjointEigenSolver<StateMat> es(0.5 * (Jn + Jn.transpose()), Eigen::EigenvaluesOnly);
  s.eigenvalues = es.eigenvalues();
  s.rank = rankOf(es, opt_.rankTolerance);
  s.weak = weakDirectionsOf<12>(P_, sigma0_, opt_.couplingThreshold, layout_);
  return s;
}

void Prediction::propagate(double t, double tNext) {
  // Accumulate the covariance sums over [t, tNext] from the exact motion: one call per
  // constant-attitude piece, IMU-rate sub-steps inside rotations. The pieces are in time order and
  // a only grows, so the search resumes where it stopped (the same piece as a search from the first
  // one).
  const auto& pieces = traj_.pieces();
  double a = t;
  bool single = false;  // the step is one accumulate call: (C1, dt1) below
  Mat3 C1 = Mat3::Zero();
  double dt1 = 0.0;
  while (a < tNext - 1e-12) {
    while (pieceIdx_ < pieces.size() && !(a < pieces[pieceIdx_].t1 - 1e-12)) ++pieceIdx_;
    const MotionPiece* piece =
        pieceIdx_ < pieces.size() && a >= pieces[pieceIdx_].t0 - 1e-12 ? &pieces[pieceIdx_] : nullptr;
    const double b = piece ? std::min(tNext, piece->t1) : tNext;
    if (!piece || (piece->rate0 == 0.0 && piece->accel == 0.0)) {
      const Mat3 C = traj_.attitude(a);
      if (a == t && !(b < tNext - 1e-12)) {
        // The whole step at one attitude. Its transition depends only on C and the step length
        // (the filter's sums start from zero): a hold repeats the previous step's.
        single = true;
        C1 = C;
        dt1 = b - a;
        if (haveCached_ && dt1 == cachedDt_ && C1 == cachedC_) break;
      }
      filter_.accumulate(C, f_n_, Vec3::Zero(), b - a);
      if (na_ > 0) accumulateModel(C, Vec3::Zero(), b - a);
    } else {
      // At a constant rate the attitude of the next full sub-step is this one's turned by rate *
      // dtImu about the same body axis: one matrix product instead of a Rodrigues rotation (the
      // same attitudes to rounding, about 1e-14 rad over a turn).
      const bool constantRate = piece->accel == 0.0;
      const Mat3 Rd = constantRate ? axisAngle(piece->axis, piece->rate0 * dtImu_) : Mat3::Identity();
      Mat3 C;
      bool haveC = false;  // C is the previous full sub-step's attitude at a constant rate
      double u = a;        // the sub-step's start: a + k dtImu, summed as before (the same times)
      while (u < b - 1e-12) {
        const double h = std::min(dtImu_, b - u);
        if (haveC && h == dtImu_) {
          const Mat3 Cn = C * Rd;
          C = Cn;
        } else {
          C = traj_.attitude(u + 0.5 * h);
          haveC = constantRate && h == dtImu_;
        }
        filter_.accumulate(C, f_n_, Vec3::Zero(), h);
        if (na_ > 0) accumulateModel(C, piece->axis * piece->rateAt(u + 0.5 * h), h);
        u += dtImu_;
      }
    }
    a = b;
  }
  const bool cached = single && haveCached_ && dt1 == cachedDt_ && C1 == cachedC_;
  if (!cached && !(filter_.pending() > 0.0)) return;
  const double T = cached ? dt1 : filter_.pending();
  if (!cached) {
    if (na_ > 0)
      filter_.transition(phiTop_, Qd_, phiExtra_);
    else
      filter_.transition(phiTop_, Qd_);
    haveCached_ = single && !lever_;
    if (single) {
      cachedC_ = C1;
      cachedDt_ = dt1;
    }
  }
  if (na_ > 0) return propagateLayout(T);
  // P <- Phi P Phi^T + Qd as CalibrationFilter::propagate does it, on P's lower triangle (the step
  // ends by mirroring it). With Pt = Phi's top rows, phi to nabla columns (the alpha ones are
  // zero): M = Pt P[0:12, :] gives the new rows 0-5 right of the first 6 columns, and the new
  // top-left block is Qd + M[:, 0:12] Pt^T (its lower triangle is kept).
  const Eigen::Matrix<double, 6, 12> Pt = phiTop_.leftCols<12>();
  const Eigen::Matrix<double, 6, kNumStates> M = Pt.lazyProduct(P_.topRows<12>());
  const Eigen::Matrix<double, 6, 6> Ptl = M.leftCols<12>().lazyProduct(Pt.transpose());
  P_.topLeftCorner<6, 6>() = Ptl + Qd_;
  P_.bottomLeftCorner<9, 6>() = M.rightCols<9>().transpose();
  if (details_) {
    // [A 0] <- Phi_top [A 0; 0 I]: A <- Phi_top[:, 0:6] A + [0, Phi_top[:, 6:12]], i.e.
    // At <- At Phi_top[:, 0:6]^T + [0; Phi_top[:, 6:12]^T].
    Eigen::Matrix<double, 12, 6> An = At_.lazyProduct(phiTop_.leftCols<6>().transpose());
    An.bottomRows<6>() += phiTop_.middleCols<6>(6).transpose();
    At_ = An;
  }
}

void Prediction::observeStars(double t, const Mat3& C_n_m) {
  const Mat3 C_n_s = C_n_m * C_m_s_;
  source_->observe(t, C_n_s, sim_.C_n_i(t), rng_, sky_);
  for (const SkyStar& st : sky_) {
    const Vec3 r_s = C_n_s.transpose() * st.r_n;
    // inField(r_s, fieldX, fieldY) with its two tangents taken once.
    if (!(r_s.z() > 0.0) || !(std::abs(r_s.x() / r_s.z()) <= tanHalfX_ && std::abs(r_s.y() / r_s.z()) <= tanHalfY_))
      continue;
    // Information: H at the truth, projected on the tangent plane like the filter does.
    Vec3 rp;
    Eigen::Matrix<double, 3, kNumStates> H3;
    CalibrationFilter::starModel(st.r_n, C_n_m, trueInstallation_, rp, H3);
    const Eigen::Matrix<double, 2, 3> E = tangentBasis(rp);  // the filter's update basis
    const Eigen::Matrix<double, 2, 3> Hup = E * H3.middleCols<3>(kPhi), Hua = E * H3.middleCols<3>(kAlpha);
    if (na_ > 0) {
      using Rows2 = Eigen::Matrix<double, 2, Eigen::Dynamic, 0, 2, kMaxStates>;
      if (details_) {
        // H Phi(t, 0) = Hphi PsiTop[0:3, :] + [0 Halpha 0]: the alpha columns of PsiTop are zero.
        Rows2 HPsi = Rows2::Zero(2, layout_.size());
        HPsi.middleCols<3>(kAlpha) = Hua;
        HPsi.noalias() += Hup.lazyProduct(PsiTop_.topRows<3>());
        HPsi.row(0) *= invNoiseX_;
        HPsi.row(1) *= invNoiseY_;
        Jf_.noalias() += HPsi.transpose().lazyProduct(HPsi);
      }
      // The filter's star update (updateStar, R with its second-order term) over the layout.
      const double trTheta = Pf_.block<3, 3>(kAlpha, kAlpha).trace() + Pf_.block<3, 3>(kPhi, kPhi).trace();
      const double var2 = 0.25 * trTheta * trTheta;
      // Small products: coefficient-based (lazyProduct), the dynamic-size GEMM's packing costs more.
      Rows2 HP = Hup.lazyProduct(Pf_.middleRows<3>(kPhi));
      HP.noalias() += Hua.lazyProduct(Pf_.middleRows<3>(kAlpha));
      Eigen::Matrix2d S = HP.middleCols<3>(kPhi).lazyProduct(Hup.transpose());
      S.noalias() += HP.middleCols<3>(kAlpha).lazyProduct(Hua.transpose());
      S(0, 0) += starNoiseX_ * starNoiseX_ + var2;
      S(1, 1) += starNoiseY_ * starNoiseY_ + var2;
      downdateLayout<2>(HP, S);
      starIds_.push_back(st.id);
      ++sightings_;
      if (opt_.runChecks) sightedRs_.push_back(r_s);
      continue;
    }
    if (details_) {
      // H Phi(t, 0) = [Hphi A[0:3, :], Halpha]: H has only phi and alpha columns.
      Eigen::Matrix<double, 2, 3> Hp = Hup, Ha = Hua;
      Hp.row(0) *= invNoiseX_;  // R^-1/2 H
      Hp.row(1) *= invNoiseY_;
      Ha.row(0) *= invNoiseX_;
      Ha.row(1) *= invNoiseY_;
      Eigen::Matrix<double, kNumStates, 2> HPsiT;  // (H Phi(t, 0))^T
      HPsiT.topRows<12>() = At_.leftCols<3>().lazyProduct(Hp.transpose());
      HPsiT.bottomRows<3>() = Ha.transpose();
      addGramLower<2, kNumStates>(J_, HPsiT);
    }
    updates_.star(P_, Hup, Hua, starNoiseX_, starNoiseY_);
    starIds_.push_back(st.id);
    ++sightings_;
    if (opt_.runChecks) sightedRs_.push_back(r_s);
  }
}

void Prediction::zeroVelocity() {
  if (na_ > 0) {
    if (details_) {
      const Rows3 HPsi = PsiTop_.middleRows<3>(kDv) * invVelSigma_;
      Jf_.noalias() += HPsi.transpose().lazyProduct(HPsi);
    }
    const Rows3 HP = Pf_.middleRows<3>(kDv);
    Eigen::Matrix3d S = HP.middleCols<3>(kDv);
    S.diagonal().array() += sc_.zeroVelocitySigma * sc_.zeroVelocitySigma;
    downdateLayout<3>(HP, S);
    return;
  }
  if (details_) {
    const Eigen::Matrix<double, 12, 3> HPsiT = At_.middleCols<3>(kDv) * invVelSigma_;
    addGramLower<3, 12>(J_, HPsiT);
  }
  updates_.velocity(P_, sc_.zeroVelocitySigma);
}

ObservabilityReport Prediction::run() {
  const auto& spans = traj_.spans();
  const double step = std::min({opt_.stepInterval, starPeriod_, sc_.zeroVelocityInterval});
  if (opt_.historyInterval > 0) rep_.curve.reserve(static_cast<std::size_t>(T_ / opt_.historyInterval) + 2);
  pushCurve(0.0);
  std::size_t segIdx = 0;
  double t = 0.0;
  while (t < T_ - 1e-9) {
    const double tNext = std::min(T_, t + step);
    propagate(t, tNext);
    t = tNext;
    if (t >= nextStar_ - 1e-9) {
      nextStar_ += starPeriod_;
      observeStars(t, traj_.attitude(t));
    }
    if (t >= nextVel_ - 1e-9) {
      nextVel_ += sc_.zeroVelocityInterval;
      zeroVelocity();
    }
    if (na_ > 0) {
      P_ = Pf_.topLeftCorner<kNumStates, kNumStates>();  // the 15's sigma
    } else {
      updates_.flush(P_);
      // The updates leave only P's lower triangle current: mirror it (P is then exactly symmetric).
      mirrorLower(P_);
    }
    if (opt_.historyInterval > 0 && t >= nextCurve_ - 1e-9) pushCurve(t);
    while (segIdx < spans.size() && spans[segIdx].end <= t + 1e-9) {
      rep_.segments.push_back(segmentReport(static_cast<int>(segIdx), spans[segIdx].end));
      ++segIdx;
    }
  }
  while (segIdx < spans.size()) {
    rep_.segments.push_back(segmentReport(static_cast<int>(segIdx), spans[segIdx].end));
    ++segIdx;
  }
  std::sort(starIds_.begin(), starIds_.end());
  starIds_.erase(std::unique(starIds_.begin(), starIds_.end()), starIds_.end());
  const SegmentObservability& last = rep_.segments.back();
  rep_.finalSigma = last.sigma;
  rep_.finalDegree = last.degree;
  rep_.finalWeak = last.weak;
  rep_.finalRank = last.rank;
  rep_.finalSigmaExtra = last.sigmaExtra;
  rep_.finalDegreeExtra = last.degreeExtra;
  if (opt_.runChecks) planChecks();
  return std::move(rep_);
}

void Prediction::check(std::string code, std::string sev, std::string msg, std::string fix, std::vector<int> states,
                       int seg, std::vector<std::string> args) {
  PlanCheck c;
  c.code = std::move(code);
  c.severity = std::move(sev);
  c.message = std::move(msg);
  c.fix = std::move(fix);
  c.states = std::move(states);
  c.segment = seg;
  c.args = std::move(args);
  rep_.checks.push_back(std::move(c));
}

// ---- Plan checks, derived from what the analysis found. ----
void Prediction::planChecks() {
  checkBoresight();
  checkWeakDirections();
  checkDwells();
  checkFastRotations();
  checkCatalogStars();
  checkTargets();
  checkNotImproved();
  checkImuModel();
  rankChecks();
}

namespace {

/// Which what-if a check's cause takes (checks of one family share one prediction).
std::string whatIfFamily(const PlanCheck& c) {
  if (c.code == "star_on_boresight" || c.code == "stars_near_boresight") return "off-axis";
  if (c.code == "narrow_field") return "wide-field";
  if (c.code == "single_rotation_axis") return !c.args.empty() && c.args[0] == "none" ? "two-turns" : "turn";
  if (c.code == "weak_direction" || c.code == "state_not_improved") return "turn";
  if (c.code == "few_star_sightings") return "new-stars";
  if (c.code == "rotation_loses_star") return "slower";  // one cause: turns too fast to track
  if (c.code == "weakly_observable_state") return "longer-2";
  if (c.code == "plan_too_short") return "longer-" + (c.args.size() > 5 ? c.args[5] : std::string());
  return "";
}

int severityRank(const std::string& s) { return s == "error" ? 0 : s == "warning" ? 1 : 2; }

}  // namespace

void Prediction::rankChecks() {
  // Each cause removed, predicted (covariance only, no checks, no segment details): how much
  // sigma it explains. Then severity first, the larger improvement first within a severity.
  ObservabilityOptions o = opt_;
  o.runChecks = false;
  o.segmentDetails = false;
  o.historyInterval = 0.0;
  // improvedState is one of the paper's 15 (what the user interfaces index by): the IMU model's
  // states are named by checkImuModel, which has no what-if.
  std::vector<std::pair<std::string, std::optional<StateVec>>> done;
  for (PlanCheck& c : rep_.checks) {
    const std::string family = whatIfFamily(c);
    if (family.empty()) continue;
    auto it = std::find_if(done.begin(), done.end(), [&](const auto& d) { return d.first == family; });
    if (it == done.end()) {
      std::optional<StateVec> sigma;
      if (const std::optional<Scenario> s2 = scenarioWithoutCause(sim_.scenario(), c))
        sigma = analyzeObservability(*s2, o).finalSigma;
      done.emplace_back(family, sigma);
      it = done.end() - 1;
    }
    if (!it->second) continue;
    const StateVec& fixed = *it->second;
    std::vector<int> states = c.states;
    if (states.empty())
      for (int k = 0; k < kNumStates; ++k)
        if (k < kDv || k >= kEps) states.push_back(k);
    for (int k : states) {
      if (k >= kNumStates || !(fixed[k] > 0.0)) continue;
      const double r = rep_.finalSigma[k] / fixed[k];
      if (c.improvedState < 0 || r > c.improvement) {
        c.improvement = r;
        c.improvedState = k;
        c.sigmaIfFixed = fixed[k];
      }
    }
  }
  std::stable_sort(rep_.checks.begin(), rep_.checks.end(), [](const PlanCheck& a, const PlanCheck& b) {
    const int ra = severityRank(a.severity), rb = severityRank(b.severity);
    return ra != rb ? ra < rb : a.improvement > b.improvement;
  });
}

void Prediction::checkBoresight() {
  // alpha_z against the cross-boresight installation angles: a star on the boresight gives no
  // lever arm for a turn about it.
  const double ratio = rep_.finalSigma[kAlpha + 2] / std::max(rep_.finalSigma[kAlpha], rep_.finalSigma[kAlpha + 1]);
  if (ratio > 20.0 && sightings_ > 0) {
    double offBoresightSum = 0.0;
    for (const Vec3& r_s : sightedRs_) offBoresightSum += std::atan2(std::hypot(r_s.x(), r_s.y()), r_s.z());
    const double meanOffBoresight = offBoresightSum / sightings_;
    // Stars spread uniformly over a square field lie 0.77 of its half width off the boresight on
    // average. Below 0.3 of the half width they are near it; above, they are already as far off
    // as the field allows, and the advice to choose stars off the boresight would teach the wrong
    // lesson: either the field is narrow (the lever arm it allows is small) or the cause is
    // elsewhere (a single rotation axis: the weak-direction checks name it).
    const double field = std::min(sc_.star.fieldX, sc_.star.fieldY);
    const double fraction = meanOffBoresight / (0.5 * field);
    const std::vector<std::string> args = {fmt("%.0f", ratio),
                                           fmt("%.3g", rep_.finalSigma[kAlpha + 2] / units::kArcsec),
                                           fmt("%.1f", meanOffBoresight / units::kArcsec)};
    const std::string lead = "alpha_z ends " + args[0] + " times less certain than alpha_x/alpha_y (" + args[1] +
                             " arcsec): the stars lie " + args[2] + " arcsec from the boresight on average";
    if (fraction < 0.3) {
      const bool onAxis = ratio > 50.0;
      check(onAxis ? "star_on_boresight" : "stars_near_boresight", onAxis ? "error" : "warning",
            lead + ", so a turn about the boresight hardly moves them.",
            "Choose stars well off the boresight (a few tenths of the field or more), or use a wider field.",
            {kAlpha + 2}, -1, args);
    } else if (field < kNarrowField) {
      check("narrow_field", "warning",
            lead + " (" + fmt("%.2f", fraction) + " of the half field): as far off as the " +
                fmt("%g", field / units::kDeg) + " deg field allows, so a turn about the boresight moves them little.",
            "Use a wider field: alpha_z's lever arm is the stars' offset from the boresight.", {kAlpha + 2}, -1,
            {args[0], args[1], args[2], fmt("%.2f", fraction), fmt("%g", field / units::kDeg)});
    }
  }
}

void Prediction::checkWeakDirections() {
  auto withWeak = [](std::vector<std::string> a, const WeakDirection& w) {
    a.insert(a.end(), w.args.begin(), w.args.end());
    return a;
  };
  const auto& spans = traj_.spans();
  // Rotation axes in n (the geometry behind a phi-alpha coupling).
  std::vector<Vec3> axesN;
  for (const auto& sp : spans) {
    if (std::abs(sp.angle) < 1e-9) continue;
    const Vec3 e = eulerToDcm(sp.startAttitude) * sp.axis;
    bool dup = false;
    for (const Vec3& a2 : axesN) dup = dup || a2.cross(e).norm() < std::sin(5 * units::kDeg);
    if (!dup) axesN.push_back(e);
  }
  for (const WeakDirection& w : rep_.finalWeak) {
    // A single IMU-model state: checkImuModel names it with the motion it lacks.
    if (w.states.size() == 1 && w.states[0] >= kNumStates) continue;
    const bool phiAlpha =
        std::any_of(w.states.begin(), w.states.end(), [](int s) { return s < 3; }) &&
        std::any_of(w.states.begin(), w.states.end(), [](int s) { return s >= kAlpha && s < kNumStates; });
    if (phiAlpha && axesN.size() < 2) {
      check("single_rotation_axis", "error",
            std::string(axesN.empty() ? "The plan has no rotation" : "Every rotation turns about one axis") + ": " +
                w.text + ".",
            axesN.empty()
                ? "Add rotations about two different axes (for example heading 90 deg, then roll 45 deg at "
                  "15 deg/s), each followed by a dwell."
                : "Add a rotation about a second axis (for example roll 45 deg at 15 deg/s) after the first one.",
            w.states, -1, withWeak({axesN.empty() ? "none" : "one"}, w));
    } else if (static_cast<int>(starIds_.size()) < 3) {
      check("few_star_sightings", "error",
            "Only " + std::to_string(starIds_.size()) + " distinct star(s) seen: " + w.text + ".",
            "Sight at least three different stars, at different attitudes.", w.states, -1,
            withWeak({std::to_string(starIds_.size())}, w));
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
  if (static_cast<int>(starIds_.size()) < 3 &&
      std::none_of(rep_.checks.begin(), rep_.checks.end(),
                   [](const PlanCheck& c) { return c.code == "few_star_sightings"; }))
    check("few_star_sightings", "error",
          "Only " + std::to_string(starIds_.size()) + " distinct star(s) seen in the whole plan.",
          "Sight at least three different stars, at different attitudes.", {kAlpha, kAlpha + 1, kAlpha + 2}, -1,
          {std::to_string(starIds_.size())});
}

void Prediction::checkDwells() {
  const auto& spans = traj_.spans();
  // Dwells that add no information: no phi/eps/nabla/alpha sigma drops by 1 % over the dwell.
  for (std::size_t i = 0; i < spans.size(); ++i) {
    const auto& sp = spans[i];
    if (std::abs(sp.angle) > 1e-9 || sp.end - sp.start < 10.0) continue;
    const StateVec before = i == 0 ? sigma0_ : rep_.segments[i - 1].sigma;
    const StateVec after = rep_.segments[i].sigma;
    double best = 0.0;
    for (int k = 0; k < kNumStates; ++k) {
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
}

void Prediction::checkFastRotations() {
  const auto& spans = traj_.spans();
  const double field = std::min(sc_.star.fieldX, sc_.star.fieldY);
  // Rotations fast enough to lose the star between two frames: the boresight sweeps the sky at
  // the rate component perpendicular to it.
  const Vec3 boresight_m = C_m_s_ * Vec3::UnitZ();
  for (std::size_t i = 0; i < spans.size(); ++i) {
    const auto& sp = spans[i];
    if (sp.peakRate <= 0.0) continue;
    const double sweep = sp.peakRate * sp.axis.cross(boresight_m).norm();
    if (sweep <= 0.0) continue;
    const double crossing = field / sweep;
    if (crossing < starPeriod_)
      check("rotation_loses_star", "warning",
            "Segment " + std::to_string(i + 1) + " sweeps the boresight at " + fmt("%.1f", sweep / units::kDeg) +
                " deg/s: a star crosses the " + fmt("%.1f", field / units::kDeg) + " deg field in " +
                fmt("%.2f", crossing) + " s, faster than the " + fmt("%.1f", starPeriod_) +
                " s frame period, so no star is tracked during the turn.",
            "Turn slower than " + fmt("%.2f", field / starPeriod_ / units::kDeg) +
                " deg/s to keep tracking, or accept re-acquisition after the turn.",
            {}, static_cast<int>(i),
            {std::to_string(i + 1), fmt("%.1f", sweep / units::kDeg), fmt("%.1f", field / units::kDeg),
             fmt("%.2f", crossing), fmt("%.1f", starPeriod_), fmt("%.2f", field / starPeriod_ / units::kDeg)});
  }
}

void Prediction::checkCatalogStars() {
  // Catalogue stars: a field too small for the catalogue's density.
  if (sc_.star.mode == StarMode::Catalog) {
    const sky::StarAvailability av = sky::assessStarAvailability(sim_.scenario());
    if (av.few)
      check("few_catalog_stars", av.emptyDwells > 0 ? "warning" : "info", av.message, av.suggestion, {}, -1,
            {fmt("%g", sc_.star.fieldX / units::kDeg) + "x" + fmt("%g", sc_.star.fieldY / units::kDeg),
             fmt(av.expectedInField < 10.0 ? "%.2g" : "%.0f", av.expectedInField), fmt("%.1f", sc_.star.magnitudeLimit),
             std::to_string(av.catalogStars), fmt("%.3f", av.perSquareDegree), std::to_string(av.emptyDwells),
             std::to_string(av.dwells), av.emptySegments});
  }
}

void Prediction::checkTargets() {
  // Requested accuracy.
  for (int k = 0; k < kNumStates; ++k) {
    if (opt_.target[k] <= 0 || rep_.finalSigma[k] <= opt_.target[k]) continue;
    const double factor = std::pow(rep_.finalSigma[k] / opt_.target[k], 2.0);
    check("plan_too_short", "warning",
          name(k) + " reaches " + fmt("%.3g", rep_.finalSigma[k] * stateScale(k)) + " " + std::string(stateUnit(k)) +
              " (1 sigma), not the requested " + fmt("%.3g", opt_.target[k] * stateScale(k)) + ".",
          "For a noise-limited state, about " + fmt("%.0f", T_ * factor) + " s of plan would be needed (" +
              fmt("%.1f", factor) + "x longer), or better stars/sensors.",
          {k}, -1,
          {name(k), fmt("%.3g", rep_.finalSigma[k] * stateScale(k)), std::string(stateUnit(k)),
           fmt("%.3g", opt_.target[k] * stateScale(k)), fmt("%.0f", T_ * factor), fmt("%.1f", factor)});
  }
}

void Prediction::checkNotImproved() {
  // States the plan does not improve at all.
  for (int k = 0; k < kNumStates; ++k) {
    if (k >= kDv && k < kEps) continue;
    if (rep_.finalDegree[k] < 1.05 && std::none_of(rep_.checks.begin(), rep_.checks.end(), [&](const PlanCheck& c) {
          return std::find(c.states.begin(), c.states.end(), k) != c.states.end();
        }))
      check("state_not_improved", "warning",
            name(k) + " ends with almost its initial uncertainty (degree " + fmt("%.2f", rep_.finalDegree[k]) + ").",
            "See the weak directions: the plan does not excite this state.", {k}, -1,
            {name(k), fmt("%.2f", rep_.finalDegree[k])});
  }
}

void Prediction::checkImuModel() {
  // The IMU model's states the plan leaves weak (degree below kImuWeakDegree), each with the
  // motion that makes it observable (docs/observability.md, "Which motion shows which IMU term")
  // and what this plan has of it: the turn angle about each body axis, and the range of gravity
  // along each body axis over the dwells.
  if (na_ == 0) return;
  constexpr double kImuWeakDegree = 3.0;
  const char* axisName[3] = {"x", "y", "z"};
  std::array<double, 3> turned{}, largest{};  // rad, about each body axis
  std::array<double, 3> upMin{1.0, 1.0, 1.0}, upMax{-1.0, -1.0, -1.0};
  bool anyDwell = false;
  for (const auto& sp : traj_.spans()) {
    if (std::abs(sp.angle) > 1e-9) {
      for (int j = 0; j < 3; ++j) {
        const double a = std::abs(sp.angle * sp.axis[j]);
        turned[static_cast<std::size_t>(j)] += a;
        largest[static_cast<std::size_t>(j)] = std::max(largest[static_cast<std::size_t>(j)], a);
      }
    } else if (sp.end - sp.start >= 10.0) {
      const Vec3 up_m = eulerToDcm(sp.startAttitude).transpose() * Vec3::UnitZ();  // gravity's reaction, in g
      anyDwell = true;
      for (int j = 0; j < 3; ++j) {
        upMin[static_cast<std::size_t>(j)] = std::min(upMin[static_cast<std::size_t>(j)], up_m[j]);
        upMax[static_cast<std::size_t>(j)] = std::max(upMax[static_cast<std::size_t>(j)], up_m[j]);
      }
    }
  }
  auto deg = [](double rad) { return fmt("%.0f", rad / units::kDeg); };
  auto gravityHas = [&](int j) {
    const auto u = static_cast<std::size_t>(j);
    return anyDwell ? "gravity along " + std::string(axisName[j]) + " spans " + fmt("%+.2f", upMin[u]) + " g to " +
                          fmt("%+.2f", upMax[u]) + " g over its dwells"
                    : std::string("it has no dwell of 10 s or more");
  };
  for (int k = kNumStates; k < layout_.size(); ++k) {
    const double degree = rep_.finalDegreeOf(k);
    if (degree >= kImuWeakDegree) continue;
    const std::string nm(layout_.name(k));
    const int id = layout_.id(k);
    std::string what, fix, has;
    std::vector<std::string> args = {nm, fmt("%.2f", degree)};
    if (id >= kGlobalKg && id < kGlobalKa) {
      const int i = (id - kGlobalKg) / 3, j = (id - kGlobalKg) % 3;
      const auto u = static_cast<std::size_t>(j);
      const std::string gi = axisName[i], aj = axisName[j];
      has = "this plan turns " + deg(turned[u]) + " deg about " + aj + " in all (largest turn " + deg(largest[u]) +
            " deg)";
      if (i == j) {
        what = "gyro " + gi + "'s scale factor";
        fix = nm + " needs a rotation about " + aj + " of at least 180 deg measured by stars before and after it.";
      } else {
        what = "gyro " + gi + "'s misalignment towards " + aj;
        fix = nm + " needs a rotation about " + aj + " sensed by gyro " + gi + ": turn about " + aj +
              " by about 180 deg (not a whole 360 deg, which cancels it), with stars measured before and after it.";
      }
      args.insert(args.end(), {aj, deg(turned[u]), deg(largest[u])});
    } else if (id >= kGlobalKa && id < kGlobalGsens) {
      static constexpr int kaRow[6] = {0, 1, 1, 2, 2, 2}, kaCol[6] = {0, 0, 1, 0, 1, 2};
      const int i = kaRow[id - kGlobalKa], j = kaCol[id - kGlobalKa];
      const std::string ai = axisName[i], aj = axisName[j];
      what =
          i == j ? "accelerometer " + ai + "'s scale factor" : "accelerometer " + ai + "'s misalignment towards " + aj;
      has = gravityHas(j);
      fix = nm + " needs dwells with the " + aj + " axis up and with it down (gravity along " + aj +
            " of both signs, e.g. a 180 deg turn about a horizontal axis), each with zero-velocity updates and stars.";
      args.insert(args.end(), {aj, fmt("%+.2f", upMin[static_cast<std::size_t>(j)]),
                               fmt("%+.2f", upMax[static_cast<std::size_t>(j)])});
    } else if (id >= kGlobalGsens && id < kGlobalLever) {
      const int i = (id - kGlobalGsens) / 3, j = (id - kGlobalGsens) % 3;
      const std::string aj = axisName[j];
      what = "gyro " + std::string(axisName[i]) + "'s sensitivity to specific force along " + aj;
      has = gravityHas(j);
      fix = nm + " needs long dwells with the " + aj + " axis up and with it down, stars measured through them.";
      args.push_back(aj);
    } else {
      what = std::string(layout_.info(k).groupLabel);
      has = "this plan turns " + deg(turned[0] + turned[1] + turned[2]) + " deg in all";
      fix = nm +
            " needs fast turns (high rates and rate changes) about axes across the IMU, with stars and "
            "zero-velocity updates between them.";
    }
    check("imu_model_state_weak", "warning",
          nm + " (" + what + ") is weakly observable: its uncertainty falls only by a factor " + fmt("%.2f", degree) +
              "; " + has + ".",
          fix, {k}, -1, args);
  }
}

}  // namespace

ObservabilityReport analyzeObservability(const Scenario& sc, const ObservabilityOptions& opt) {
  return Prediction(sc, opt).run();
}

namespace {

/// The plan with a 45 deg turn at 15 deg/s about the body axis (z, y or x) most perpendicular in
/// n to the plan's turn axes, in the middle of its longest hold (the hold shortened by the turn).
/// False when no hold is long enough (20 s).
bool insertTurn(Plan& plan) {
  plan = plan.withDurations();
  const Trajectory traj(plan);
  const auto& spans = traj.spans();
  std::vector<Vec3> axesN;
  for (const auto& sp : spans)
    if (std::abs(sp.angle) > 1e-9) axesN.push_back(eulerToDcm(sp.startAttitude) * sp.axis);
  std::size_t hold = spans.size();
  double longest = 20.0;
  for (std::size_t i = 0; i < spans.size() && i < plan.segments.size(); ++i)
    if (plan.segments[i].type == SegmentType::Hold && spans[i].end - spans[i].start >= longest) {
      hold = i;
      longest = spans[i].end - spans[i].start;
    }
  if (hold == spans.size()) return false;
  const Mat3 C = eulerToDcm(spans[hold].startAttitude);
  const char* names[3] = {"z", "y", "x"};
  const Vec3 body[3] = {Vec3::UnitZ(), Vec3::UnitY(), Vec3::UnitX()};
  int pick = 0;
  double pickDot = 2.0;
  for (int b = 0; b < 3; ++b) {
    double worst = 0.0;
    for (const Vec3& a : axesN) worst = std::max(worst, std::abs((C * body[b]).dot(a)));
    if (worst < pickDot - 1e-9) {
      pick = b;
      pickDot = worst;
    }
  }
  Segment turn;
  turn.type = SegmentType::Rotate;
  turn.label = "what-if: turn about a new axis";
  turn.axis = body[pick];
  turn.axisName = names[pick];
  turn.rate = 15.0 * units::kDeg;
  turn.angle = 45.0 * units::kDeg;
  const double turnTime = *turn.angle / turn.rate;
  Segment first = plan.segments[hold], second = plan.segments[hold];
  first.duration = 0.5 * longest;
  second.duration = 0.5 * longest - turnTime;
  plan.segments[hold] = first;
  const auto at = plan.segments.begin() + static_cast<std::ptrdiff_t>(hold) + 1;
  plan.segments.insert(plan.segments.insert(at, turn) + 1, second);
  return true;
}

/// A final hold making the plan `factor` times as long (within Plan::kMaxDuration).
bool lengthen(Plan& plan, double factor) {
  plan = plan.withDurations();
  const double T = Trajectory(plan).duration();
  const double add = std::min(T * (factor - 1.0), Plan::kMaxDuration - T);
  if (!(add >= 1.0)) return false;
  Segment h;
  h.type = SegmentType::Hold;
  h.label = "what-if: a longer plan";
  h.duration = add;
  plan.segments.push_back(h);
  return true;
}

/// Segment k turned at no more than maxRate (rad/s), the following hold shortened by the time
/// added when it is long enough. False when it turns no faster already (or does not turn).
bool slowDown(Plan& plan, std::size_t k, double maxRate) {
  plan = plan.withDurations();
  if (k >= plan.segments.size()) return false;
  const double before = Trajectory(plan).spans()[k].end - Trajectory(plan).spans()[k].start;
  Segment& s = plan.segments[k];
  if (s.type == SegmentType::Rotate) {
    if (std::abs(s.rate) <= maxRate) return false;
    const double angle = s.angle ? *s.angle : s.rate * *s.duration;
    s.rate = std::copysign(maxRate, s.rate);
    s.angle = angle;
    s.duration.reset();
  } else if (s.type == SegmentType::RotateTo) {
    if (s.maxRate <= maxRate) return false;
    s.maxRate = maxRate;
  } else {
    return false;
  }
  const Trajectory traj(plan);
  const double added = traj.spans()[k].end - traj.spans()[k].start - before;
  if (k + 1 < plan.segments.size() && plan.segments[k + 1].type == SegmentType::Hold &&
      *plan.segments[k + 1].duration > added + 1.0)
    *plan.segments[k + 1].duration -= added;
  return true;
}

}  // namespace

std::optional<Scenario> scenarioWithoutCause(const Scenario& sc, const PlanCheck& c) {
  Scenario s = sc;
  const std::string family = whatIfFamily(c);
  try {
    bool changed = false;
    if (family == "off-axis") {
      s.star.mode = StarMode::Synthetic;
      changed = true;
    } else if (family == "wide-field") {
      s.star.fieldX = std::max(s.star.fieldX, 10.0 * units::kDeg);
      s.star.fieldY = std::max(s.star.fieldY, 10.0 * units::kDeg);
      changed = true;
    } else if (family == "turn") {
      changed = insertTurn(s.plan);
    } else if (family == "two-turns") {
      changed = insertTurn(s.plan);               // the first axis
      if (changed) changed = insertTurn(s.plan);  // and a second one
    } else if (family == "new-stars") {
      const double quarter = 0.25 * Trajectory(s.plan).duration();
      changed = s.star.changeInterval > quarter;
      s.star.changeInterval = std::min(s.star.changeInterval, quarter);
    } else if (family == "slower") {
      const double maxRate = 0.8 * std::min(s.star.fieldX, s.star.fieldY) * s.star.rateHz;
      for (std::size_t k = 0; k < s.plan.segments.size(); ++k) changed = slowDown(s.plan, k, maxRate) || changed;
    } else if (family == "longer-2") {
      changed = lengthen(s.plan, 2.0);
    } else if (family.rfind("longer-", 0) == 0 && c.args.size() > 5) {
      changed = lengthen(s.plan, std::min(4.0, std::max(1.0, std::stod(c.args[5]))));
    }
    if (!changed) return std::nullopt;
    s.plan.validate();
    return s;
  } catch (const std::exception&) {
    return std::nullopt;  // the changed plan is refused: no what-if for this cause
  }
}

std::vector<WhatIfRow> compareObservability(const ObservabilityReport& a, const ObservabilityReport& b) {
  std::vector<WhatIfRow> rows;
  rows.reserve(kNumStates);
  for (int k = 0; k < kNumStates; ++k)
    rows.push_back(
        {k, a.finalSigma[k], b.finalSigma[k], a.finalSigma[k] > 0 ? b.finalSigma[k] / a.finalSigma[k] : 0.0});
  return rows;
}

json observabilityJson(const ObservabilityReport& r) {
  const StateLayout& L = r.layout;
  auto states = [&](const StateVec& v, const Eigen::VectorXd& extra, bool scale) {
    json o = json::object();
    for (int i = 0; i < kNumStates; ++i) o[name(i)] = scale ? v[i] * stateScale(i) : v[i];
    for (int i = 0; i < extra.size(); ++i)
      o[std::string(L.name(kNumStates + i))] = scale ? extra[i] * L.scale(kNumStates + i) : extra[i];
    return o;
  };
  json segs = json::array();
  for (const auto& s : r.segments) {
    json w = json::array();
    for (const auto& d : s.weak) w.push_back(d.text);
    segs.push_back({{"segment", s.segment},
                    {"end_s", s.end},
                    {"rank", s.rank},
                    {"sigma", states(s.sigma, s.sigmaExtra, true)},
                    {"degree", states(s.degree, s.degreeExtra, false)},
                    {"weak_directions", w},
                    {"star_sightings", s.starSightings}});
  }
  json checks = json::array();
  for (const auto& c : r.checks) {
    json st = json::array();
    for (int s : c.states) st.push_back(std::string(L.name(s)));
    json o = {{"code", c.code}, {"severity", c.severity}, {"message", c.message}, {"states", st}, {"fix", c.fix}};
    if (c.segment >= 0) o["segment"] = c.segment;
    if (c.improvedState >= 0) {
      o["improvement_if_fixed"] = c.improvement;
      o["improved_state"] = std::string(L.name(c.improvedState));
      o["sigma_if_fixed"] = c.sigmaIfFixed * L.scale(c.improvedState);
    }
    checks.push_back(o);
  }
  json units = json::object();
  for (int i = 0; i < L.size(); ++i) units[std::string(L.name(i))] = std::string(L.unit(i));
  json out = {{"schema_version", 1},
              {"segments", segs},
              {"final",
               {{"sigma", states(r.finalSigma, r.finalSigmaExtra, true)},
                {"degree", states(r.finalDegree, r.finalDegreeExtra, false)},
                {"rank", r.finalRank}}},
              {"checks", checks},
              {"units", units},
              {"degree_definition", "sqrt(P0_ii / P_ii(t))"}};
  // The model only when it is not the paper's (whose output stays as it was).
  if (L.extras() > 0) out["model"] = L.modelName();
  return out;
}

std::vector<ObservabilityStatus> observabilityStatus(const StateVec& sigma0, const StateVec& sigma, double threshold) {
  std::vector<ObservabilityStatus> out;
  for (int i = 0; i < kNumStates; ++i) {
    ObservabilityStatus s;
    s.state = i;
    s.degree = sigma[i] > 0 ? sigma0[i] / sigma[i] : 1e9;
    s.observable = s.degree >= threshold;
    const std::string name(kStateNames[i]);
    if (!s.observable) {
      std::string hint;
      if (name == "alpha_z" || name == "phi_U")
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
