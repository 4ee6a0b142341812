// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <optional>
/// @file filter.h
/// The paper's 15-state Kalman filter (Section 1.2), error-state form with closed-loop
/// feedback. Continuous error model (PSINS signs, static base, position held):
///   phi'   = -[w_in x] phi + M_pv dV - C_n_m eps - C_n_m w_g
///   dV'    = [f_n x] phi - [(2 w_ie + w_en) x] dV + C_n_m nabla + C_n_m w_a
///   eps' = nabla' = alpha' = 0
/// Measurements: the star vector difference (eqs. 8-10), projected on the plane normal to the
/// predicted star direction (2 rows per star, see docs/algorithm.md), and the zero velocity of
/// the base (eq. 11). Joseph-form updates.
#include <vector>

#include "attitude.h"
#include "earth.h"
#include "states.h"

namespace starcal {

/// How the star measurement is linearised.
enum class MeasurementModel {
  /// Predicted with the estimated installation C_m_s(alpha_hat) (eq. (1), exact) and linearised
  /// about the current estimate; alpha is fed back like the other states.
  Relinearized,
  /// The paper's literal linear form: predicted with the ideal sensor C_m_sp = I and
  /// Z1 = M2 phi + M1 alpha linearised about alpha = 0 (alpha stays a total-state estimate).
  /// M1 is derived from eq. (1): M1 = +[(C_m_n r_n) x]. The printed M1 = -[(C_m_n r_n) x]
  /// belongs to eq. (2)'s I - [alpha x] and converges to -alpha (option paperPrintedM1Sign).
  PaperLinear,
};

struct FilterConfig {
  MeasurementModel model = MeasurementModel::Relinearized;
  bool paperPrintedM1Sign = false;      ///< only with PaperLinear: use the printed sign of M1
  StateVec p0Sigma = StateVec::Ones();  ///< initial 1-sigma, SI
  /// Full initial covariance (SI), when set it replaces diag(p0Sigma^2): a coarse alignment
  /// correlates phi with alpha, nabla and eps (core/alignment.h).
  std::optional<StateMat> p0;
  Vec3 arw = Vec3::Zero();  ///< gyro angle random walk, rad/sqrt(s), per axis
  Vec3 vrw = Vec3::Zero();  ///< accelerometer velocity random walk, m/s/sqrt(s)
  double gateChi2 = 0.0;    ///< reject a star when its NIS exceeds this (0 = off)
  /// The states beyond the paper's 15 (states.h): the whole IMU model's terms and, set by the
  /// engine from EngineConfig::timeOffset, the time offset. With the paper's 15 the filter is the
  /// 15-state filter exactly (none of the code below runs).
  StateLayout layout;
  Eigen::VectorXd p0SigmaExtra;     ///< initial 1-sigma of states 15 ... (layout order), SI
  Eigen::VectorXd randomWalkExtra;  ///< their random walk, SI per sqrt(s) (0: constant); empty: all 0
};

/// Result of one measurement update.
struct UpdateInfo {
  bool accepted = false;
  double nis = 0.0;                                      ///< normalised innovation squared
  int dof = 0;                                           ///< measurement dimension
  Eigen::Vector3d innovation = Eigen::Vector3d::Zero();  ///< innovation (first dof entries), rad or m/s
};

/// P <- (P + P^T) / 2, pair by pair: the same numbers as the expression (the sum commutes, the
/// diagonal stays), without the transposed temporary.
inline void symmetrize(StateMat& P) {
  for (int j = 0; j < kNumStates; ++j)
    for (int i = j + 1; i < kNumStates; ++i) {
      const double v = 0.5 * (P(i, j) + P(j, i));
      P(i, j) = v;
      P(j, i) = v;
    }
}

class CalibrationFilter {
 public:
  CalibrationFilter(const Site& site, const FilterConfig& cfg);

  const FilterConfig& config() const { return cfg_; }
  /// Error-state estimate (entries that are fed back are zero between updates).
  const StateVec& x() const { return x_; }
  const StateMat& P() const { return P_; }
  void setP(const StateMat& P) { P_ = P; }
  /// Replaces x and P (updates computed outside, tracker_updates.h).
  void setState(const StateVec& x, const StateMat& P) {
    x_ = x;
    P_ = P;
  }

  /// Accumulates one IMU step into the pending covariance propagation: C_n_m at the middle
  /// of the step, specific force in n, and the step dt.
  void accumulate(const Mat3& C_n_m, const Vec3& f_n, const Vec3& v_n, double dt);
  /// Time accumulated since the last propagation, s.
  double pending() const { return T_; }
  /// Propagates P (and x) over the accumulated interval; a no-op when nothing is pending.
  void propagate();
  /// The transition of the pending interval without applying it (for a covariance-only
  /// prediction that keeps its own P): the top 6 rows of Phi (phi and dV; the other rows are the
  /// identity's, and the alpha columns of these rows are zero) and the phi/dV block of Qd (the
  /// rest of Qd is zero). Clears the pending sums; lastPhi() is this Phi. propagate() is this
  /// followed by P <- Phi P Phi^T + Qd. Only when pending() > 0.
  void transition(Eigen::Matrix<double, 6, kNumStates>& phiTop, Eigen::Matrix<double, 6, 6>& Qd);

  // ---- The states beyond the paper's 15 (docs/algorithm.md, "The estimator over a chosen set") ----
  /// Kept as blocks beside the 15-state filter: their estimate xa, their covariance Paa and the
  /// cross-covariance Pxa with the 15 (the full P is [P Pxa; Pxa^T Paa]).
  using ExtraVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxStates - kNumStates, 1>;
  using CrossMat = Eigen::Matrix<double, kNumStates, Eigen::Dynamic, 0, kNumStates, kMaxStates - kNumStates>;
  using ExtraMat =
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxStates - kNumStates, kMaxStates - kNumStates>;
  using TopExtra = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxStates - kNumStates>;
  const StateLayout& layout() const { return layout_; }
  int extras() const { return na_; }
  const ExtraVec& xa() const { return xa_; }
  const CrossMat& Pxa() const { return Pxa_; }
  const ExtraMat& Paa() const { return Paa_; }
  /// The whole state and covariance over the layout (assembled from the blocks).
  StateVecX fullX() const;
  StateMatX fullP() const;
  /// Replaces the whole state and covariance (sizes: the layout's).
  void setFull(const StateVecX& x, const StateMatX& P);
  /// The inverses (I + Kg)^-1 and (I + Ka)^-1 of the IMU model's estimate (ImuCompensation), which
  /// the error model's columns carry; identity until set.
  void setImuInverses(const Mat3& gyroInverse, const Mat3& accelInverse);
  /// Accumulates what the IMU model's columns need over one IMU step (after accumulate()):
  /// C_n_m at the middle of the step, the compensated increments dtheta, dv (m), the step dt and
  /// the rate change dw since the previous step (size effect). Only with IMU-model terms.
  void accumulateModel(const Mat3& C_n_m, const Vec3& dtheta, const Vec3& dv, double dt, const Vec3& dw);
  /// The phi and dV rows of the extra states' columns of the last transition (6 x extras).
  const TopExtra& lastPhiExtra() const { return PhiA_; }
  /// The transition of the pending interval for a covariance-only prediction, with the extra
  /// columns: as transition() and their top rows (6 x extras).
  void transition(Eigen::Matrix<double, 6, kNumStates>& phiTop, Eigen::Matrix<double, 6, 6>& Qd, TopExtra& phiExtra);

  /// Star update. r_s: measured unit vector in s; r_n: reference direction in n;
  /// C_n_m: computed attitude; alphaNominal: the installation estimate the prediction uses
  /// (zero in PaperLinear). sigmaX, sigmaY: 1-sigma noise about the two cross axes, rad.
  UpdateInfo updateStar(const Vec3& r_s, const Vec3& r_n, const Mat3& C_n_m, const Vec3& alphaNominal, double sigmaX,
                        double sigmaY);
  /// Zero-velocity update: v_n computed, v_ref reference, sigma 1-sigma m/s per axis.
  UpdateInfo updateVelocity(const Vec3& v_n, const Vec3& v_ref, double sigma);

  /// Star measurement model, exposed for tests: predicted r_s and the 3x15 Jacobian of
  /// r_s with respect to the error state at x = 0 (or at x_alpha for PaperLinear).
  void starModel(const Vec3& r_n, const Mat3& C_n_m, const Vec3& alphaNominal, Vec3& rsPred,
                 Eigen::Matrix<double, 3, kNumStates>& H) const;
  /// The Relinearized model at an installation given by its rotations (whatever config().model
  /// says): the same numbers as starModel with that alpha, for many stars at one alpha.
  static void starModel(const Vec3& r_n, const Mat3& C_n_m, const InstallationRotations& installation, Vec3& rsPred,
                        Eigen::Matrix<double, 3, kNumStates>& H);
  /// Discrete transition matrix of the last propagation (for tests).
  const StateMat& lastPhi() const { return Phi_; }

  /// Takes the fed-back part of x out (phi, dV, eps, nabla and, unless PaperLinear, alpha)
  /// and zeroes it in x. The caller applies it to the mechanization and the nominal biases.
  StateVec takeFeedback();
  /// The same for the states beyond the 15 (all fed back: the IMU model's compensation and the
  /// time offset's nominal); empty without them.
  ExtraVec takeExtraFeedback();

  /// The extra states' part of an update whose H has no extra columns (stars and velocity without the
  /// time offset, and the attitude update of tracker_updates.h, which calls it after setState): K's
  /// extra rows from HPa = H Pxa, x and the three blocks in Joseph form. HP0 = H P0 with the 15-state
  /// P0 before the update, Si = S^-1. nu: the innovation when x is updated here (null: the caller
  /// sets xa), K and B1 = A H^T - K R the 15-state update's (A = P0 - K HP0). Instantiated for M = 2, 3.
  template <int M>
  void updateExtras(const Eigen::Matrix<double, M, kNumStates>& H, const Eigen::Matrix<double, M, kNumStates>& HP0,
                    const Eigen::Matrix<double, M, M>& Si, const Eigen::Matrix<double, M, M>& R,
                    const Eigen::Matrix<double, M, 1>* nu, const Eigen::Matrix<double, kNumStates, M>& K,
                    const Eigen::Matrix<double, kNumStates, M>& B1);

 private:
  template <int M>
  UpdateInfo update(const Eigen::Matrix<double, M, kNumStates>& H, const Eigen::Matrix<double, M, 1>& z,
                    const Eigen::Matrix<double, M, M>& R, bool gate);
  void modelColumns(double T, const Vec3& f, const Vec3& w_in, const Vec3& cor, const Mat3& Mpv);
  Site site_;
  FilterConfig cfg_;
  StateVec x_ = StateVec::Zero();
  StateMat P_;
  StateMat Phi_ = StateMat::Identity();
  Vec3 w_ie_n_;
  double rm_, rn_, tanLat_;
  // Pending propagation sums.
  double T_ = 0.0;
  Mat3 sC_, sCt_, sQg_, sQa_;
  Vec3 sF_, sV_;
  bool isoG_ = false, isoA_ = false;  ///< the same ARW (VRW) on every axis: C Q C^T = q I
  double qg_ = 0.0, qa_ = 0.0;        ///< that q, per second
  // The states beyond the 15.
  StateLayout layout_;
  int na_ = 0;
  bool modelTerms_ = false;  ///< IMU-model terms (columns in F), beyond a time offset
  ExtraVec xa_, qx_;         ///< qx_: random-walk variance per second
  CrossMat Pxa_;
  ExtraMat Paa_;
  TopExtra PhiA_;
  Mat3 Ginv_ = Mat3::Identity(), Ainv_ = Mat3::Identity();
  // Pending sums of the IMU-model columns: sum C dtheta_j, sum t C dtheta_j (j = x, y, z side by
  // side), the same for dv, the size effect's sum C e_i L(i, k), the skew's sum C (dtheta x dv) / dt.
  Eigen::Matrix<double, 3, 9> mG_, mGt_, mF_, mFt_;
  Eigen::Matrix<double, 3, 6> mL_;
  Vec3 mS_;
};

}  // namespace starcal
