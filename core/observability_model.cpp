// SPDX-License-Identifier: GPL-3.0-or-later
// The observability prediction over a layout beyond the paper's 15 (the whole IMU model, the time
// offset), and the plan checks that name the IMU model's weak states with the motion that makes
// each observable (docs/observability.md, "The whole IMU model").
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "observability_prediction.h"
#include "units.h"

namespace starcal::obs_detail {

namespace {

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

/// The covariance over the whole layout in the prediction: P and the information J dense (the
/// layout's size at run time), Phi(t, 0) kept as its phi and dV rows (Top, 6 x n): the states
/// beyond the 15 are constant, so Phi differs from the identity only in those rows, the IMU
/// model's columns included (CalibrationFilter::transition's phiExtra).
struct CovModel {
  static constexpr bool kModel = true;
  using Top = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxStates>;
  using Rows = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxStates>;

  CovModel(const CalibrationFilter& f, const Eigen::VectorXd& sigma0, const StarNoiseScale& sc,
           const ObservabilityOptions& o)
      : L(f.layout()), n(L.size()), P(f.fullP()), sigma0(sigma0), noise(sc), opt(o) {
    P = (0.5 * (P + P.transpose())).eval();
    J.setZero(n, n);
    top.setZero(6, n);
    top.leftCols<6>().setIdentity();
    F.setZero(6, n);
  }
  void step(CalibrationFilter& filter, const Mat3& C, double dt, const Vec3& w, const Vec3& f_n) {
    filter.accumulate(C, f_n, Vec3::Zero(), dt);
    const Vec3 dw = havePrevW ? Vec3(w - prevW) : Vec3::Zero();
    stepDw = stepDw || !dw.isZero(0.0);
    prevW = w;
    havePrevW = true;
    filter.accumulateModel(C, w * dt, C.transpose() * f_n * dt, dt, dw);
  }
  // A hold repeats the previous step's transition, unless that step held a rate change (the end of
  // a turn: the size effect's impulse belongs to that step only).
  bool cached(const Mat3& C, double dt) const { return haveCached && dt == cachedDt && C == cachedC; }
  bool transition(CalibrationFilter& filter, bool cachedStep, bool single, const Mat3& C1, double dt1) {
    if (!cachedStep && !(filter.pending() > 0.0)) return false;
    if (!cachedStep) {
      Eigen::Matrix<double, 6, kNumStates> phiTop;
      CalibrationFilter::TopExtra phiExtra;
      filter.transition(phiTop, Qd, phiExtra);
      F.leftCols<kNumStates>() = phiTop;
      F.rightCols(n - kNumStates) = phiExtra;
      haveCached = single && !stepDw;
      if (haveCached) {
        cachedC = C1;
        cachedDt = dt1;
      }
      stepDw = false;
    }
    return true;
  }
  void propagate(bool details) {
    // P <- Phi P Phi^T + Qd with Phi = I but for its phi and dV rows F: the new rows 0-5 are
    // M = F P, the new top-left block M F^T + Qd.
    const Top M = F.lazyProduct(P);
    const Eigen::Matrix<double, 6, 6> Ptl = M.lazyProduct(F.transpose());
    P.topLeftCorner<6, 6>() = Ptl + Qd;
    P.topRightCorner(6, n - 6) = M.rightCols(n - 6);
    P.bottomLeftCorner(n - 6, 6) = M.rightCols(n - 6).transpose();
    if (details) {
      // Phi(t, 0)'s top rows: F [Top; 0 I] = F[:, 0:6] Top + [0, F[:, 6:n]].
      Top t2 = F.leftCols<6>().lazyProduct(top);
      t2.rightCols(n - 6) += F.rightCols(n - 6);
      top = t2;
    }
  }
  template <int M, class HP>
  void downdate(const HP& hp, Eigen::Matrix<double, M, M> S) {
    const Eigen::LLT<Eigen::Matrix<double, M, M>> llt(S);
    if (llt.info() != Eigen::Success) return;  // no update, like the filter's
    const Eigen::Matrix<double, M, Eigen::Dynamic, 0, M, kMaxStates> U = llt.matrixL().solve(hp);
    P.noalias() -= U.transpose().lazyProduct(U);
  }
  void star(const Eigen::Matrix<double, 2, 3>& Hup, const Eigen::Matrix<double, 2, 3>& Hua,
            const Eigen::Vector2d& Hoff, double sx, double sy, bool details) {
    const int o = L.timeOffset();
    Eigen::Matrix<double, 2, Eigen::Dynamic, 0, 2, kMaxStates> HP = Hup.lazyProduct(P.middleRows<3>(kPhi));
    HP.noalias() += Hua.lazyProduct(P.middleRows<3>(kAlpha));
    if (o >= 0) HP.noalias() += Hoff * P.row(o);
    // R as CalibrationFilter::updateStar builds it, second-order term included.
    const double trTheta = P.block<3, 3>(kAlpha, kAlpha).trace() + P.block<3, 3>(kPhi, kPhi).trace();
    const double var2 = 0.25 * trTheta * trTheta;
    Eigen::Matrix2d S = HP.middleCols<3>(kPhi).lazyProduct(Hup.transpose());
    S.noalias() += HP.middleCols<3>(kAlpha).lazyProduct(Hua.transpose());
    if (o >= 0) S.noalias() += HP.col(o) * Hoff.transpose();
    S(0, 0) += sx * sx + var2;
    S(1, 1) += sy * sy + var2;
    if (details) {
      Eigen::Matrix<double, 2, Eigen::Dynamic, 0, 2, kMaxStates> H = Hup.lazyProduct(top.topRows<3>());
      H.middleCols<3>(kAlpha) += Hua;
      if (o >= 0) H.col(o) += Hoff;
      H.row(0) *= noise.invX;
      H.row(1) *= noise.invY;
      J.noalias() += H.transpose().lazyProduct(H);
    }
    downdate<2>(HP, S);
  }
  void velocity(double sigma, bool details) {
    const Rows HP = P.middleRows<3>(kDv);
    Mat3 S = HP.middleCols<3>(kDv);
    S.diagonal().array() += sigma * sigma;
    if (details) {
      const Rows H = top.middleRows<3>(kDv) * noise.invVel;
      J.noalias() += H.transpose().lazyProduct(H);
    }
    downdate<3>(HP, S);
  }
  void endStep() { P = (0.5 * (P + P.transpose())).eval(); }
  Eigen::VectorXd sigma() const { return P.diagonal().cwiseMax(0.0).cwiseSqrt(); }
  SegmentObservability details(SegmentObservability s) const {
    const auto D = sigma0.asDiagonal();
    const StateMatX Jn = D * J * D;
    Eigen::SelfAdjointEigenSolver<StateMatX> es(0.5 * (Jn + Jn.transpose()), Eigen::EigenvaluesOnly);
    s.eigenvalues = es.eigenvalues();
    const double mx = es.eigenvalues().maxCoeff();
    s.rank = 0;
    for (int k = 0; k < n; ++k) s.rank += es.eigenvalues()[k] > opt.rankTolerance * mx;
    s.weak = weakDirections(L, P, sigma0, opt.couplingThreshold);
    return s;
  }

  StateLayout L;
  int n;
  StateMatX P, J;
  Top top, F;
  Eigen::Matrix<double, 6, 6> Qd;
  bool haveCached = false, stepDw = false, havePrevW = false;
  Mat3 cachedC = Mat3::Zero();
  double cachedDt = 0.0;
  Vec3 prevW = Vec3::Zero();
  Eigen::VectorXd sigma0;
  StarNoiseScale noise;
  const ObservabilityOptions& opt;
};

/// What the plan offers the IMU model's states: the angle turned about each body axis, the fastest
/// rate about each, and the range of gravity's direction (up in m) over the dwells of 10 s or more.
struct PlanMotion {
  Vec3 turned = Vec3::Zero();    ///< rad, sum of |angle| about each body axis
  Vec3 fastest = Vec3::Zero();   ///< rad/s
  Vec3 upMin = Vec3::Constant(2.0), upMax = Vec3::Constant(-2.0);  ///< e_k . up over the dwells
  int dwells = 0;
};

PlanMotion planMotion(const Trajectory& traj) {
  PlanMotion m;
  for (const SegmentSpan& sp : traj.spans()) {
    if (std::abs(sp.angle) > 1e-9) {
      m.turned += (sp.axis * sp.angle).cwiseAbs();
      m.fastest = m.fastest.cwiseMax((sp.axis * sp.peakRate).cwiseAbs());
    } else if (sp.end - sp.start >= 10.0) {
      const Vec3 up = eulerToDcm(sp.startAttitude).transpose() * Vec3::UnitZ();
      m.upMin = m.upMin.cwiseMin(up);
      m.upMax = m.upMax.cwiseMax(up);
      ++m.dwells;
    }
  }
  return m;
}

const char* axisName(int k) { return k == 0 ? "x" : k == 1 ? "y" : "z"; }
int axisOf(char c) { return c == 'x' ? 0 : c == 'y' ? 1 : 2; }

}  // namespace

PredictionTrace predictModel(const Scenario& sc, const ObservabilityOptions& opt, Simulator& sim,
                             CalibrationFilter& filter, const Eigen::VectorXd& sigma0, ObservabilityReport& rep) {
  CovModel cov(filter, sigma0, StarNoiseScale::of(sc), opt);
  return runPrediction(sc, opt, sim, filter, cov, sigma0, rep);
}

void modelStateChecks(const Trajectory& traj, ObservabilityReport& rep, const GlobalStateVec& target) {
  const StateLayout& L = rep.layout;
  const PlanMotion m = planMotion(traj);
  const double deg = units::kDeg;
  auto gravity = [&](int k) {
    return m.dwells ? "the plan's dwells put gravity between " + fmt("%+.2f", m.upMin[k]) + " g and " +
                          fmt("%+.2f", m.upMax[k]) + " g along " + axisName(k)
                    : std::string("the plan has no dwell of 10 s or more");
  };
  for (int i = kNumStates; i < L.size(); ++i) {
    const std::string name(L.name(i));
    const std::string_view group = L.group(i);
    const double degree = rep.finalDegree[i];
    const double tgt = target[L.id(i)];
    const bool missed = tgt > 0 && rep.finalSigma[i] > tgt;
    if (degree >= 1.5 && !missed) continue;
    std::string code, fix, why;
    std::vector<std::string> args;
    if (group == "Kg") {
      const int rate = axisOf(name.back()), gyro = axisOf(name[name.size() - 2]);
      const double need = rate == gyro ? 180.0 : 90.0;
      code = rate == gyro ? "scale_needs_rotation" : "misalignment_needs_rotation";
      fix = name + " needs a rotation about " + axisName(rate) + " of at least " + fmt("%.0f", need) +
            " deg measured by stars before and after it" +
            (rate == gyro ? std::string("") : std::string(" (gyro ") + axisName(gyro) + " sees it through the misalignment)");
      why = "the plan turns " + fmt("%.0f", m.turned[rate] / deg) + " deg about " + axisName(rate);
      args = {name, axisName(rate), fmt("%.0f", need), fmt("%.0f", m.turned[rate] / deg)};
    } else if (group == "Ka" || group == "gsens") {
      const int k = axisOf(name.back());
      const bool diag = name.back() == name[name.size() - 2];
      code = group == "gsens" ? "g_sensitivity_needs_gravity" : diag ? "accel_scale_needs_gravity" : "accel_misalignment_needs_gravity";
      fix = name + " needs gravity along +" + axisName(k) + " and -" + axisName(k) + ": dwells of 60 s or more with the " +
            axisName(k) + " axis up and with it down (or as far as the star sensor allows)";
      why = gravity(k);
      args = {name, axisName(k), fmt("%+.2f", m.upMin[k]), fmt("%+.2f", m.upMax[k])};
    } else if (group == "lever") {
      // lever_ij: accelerometer i's arm along j shows in e_i . (w' x r + w x (w x r)): turns about
      // the axes across it.
      const int acc = axisOf(name[name.size() - 2]), comp = axisOf(name.back());
      const int about = acc != comp ? 3 - acc - comp : (acc + 1) % 3;
      code = "size_effect_needs_fast_turns";
      fix = name + " needs turns of 30 deg/s or more about " + axisName(about) +
            " (the arm shows in the centripetal and tangential acceleration of the " + axisName(acc) +
            " accelerometer)";
      why = "the plan's fastest turn about " + std::string(axisName(about)) + " is " +
            fmt("%.1f", m.fastest[about] / deg) + " deg/s";
      args = {name, axisName(about), fmt("%.1f", m.fastest[about] / deg)};
    } else if (group == "time_skew") {
      code = "time_skew_needs_turns";
      fix = "time_skew needs turns about horizontal axes (the specific force turns in m at the turn rate)";
      why = "the plan turns " + fmt("%.0f", m.turned.sum() / deg) + " deg in all";
      args = {name, fmt("%.0f", m.turned.sum() / deg)};
    } else if (group == "time_offset") {
      code = "time_offset_needs_turns";
      fix = "time_offset needs stars tracked while the sensor turns (slow turns, a wide field)";
      why = "the plan turns " + fmt("%.0f", m.turned.sum() / deg) + " deg in all";
      args = {name, fmt("%.0f", m.turned.sum() / deg)};
    } else {
      continue;
    }
    const std::string msg =
        missed ? name + " reaches " + fmt("%.3g", rep.finalSigma[i] * L.scale(i)) + " " + std::string(L.unit(i)) +
                     " (1 sigma), not the requested " + fmt("%.3g", tgt * L.scale(i)) + ": " + why + "."
               : name + " is weakly observable (its sigma falls only " + fmt("%.2f", degree) + "-fold): " + why + ".";
    args.push_back(fmt("%.2f", degree));
    rep.checks.push_back({code, "warning", msg, fix + ".", {i}, -1, args});
  }
}

}  // namespace starcal::obs_detail
