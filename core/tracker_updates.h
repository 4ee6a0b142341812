// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file tracker_updates.h
/// Measurements beyond the paper's star vectors, kept apart from the 15-state filter so its
/// hot path is unchanged (docs/algorithm.md, "Attitude-output trackers" and "Time offset"):
///
///  - the attitude measurement of a tracker that outputs C_n_s instead of star vectors:
///      z = log(C_s_n(measured) C_s_n(predicted)^T)   (rotation vector, in s)
///      C_s_n(predicted) = C_s_m(alpha_hat) C_m_n_hat,
///      H = [-C_s_n_hat, 0, 0, 0, -G(alpha_hat)]  (+ C_s_m w_m in the time-offset column)
///    with G the right Jacobian of eq. (1): C_m_s(alpha + d) = C_m_s(alpha) Exp(G d);
///  - the optional 16th state dt = star time minus IMU time (s): a frame stamped t was taken at
///    IMU time t - dt, when the sensor pointed Rot(w_m dt) earlier along the body rate w_m.
///
/// The time-offset state is carried as an augmentation of the 15-state filter: its variance
/// and its cross-covariance with the 15 states. Propagation is P_xd <- Phi P_xd (dt is
/// constant, plus an optional random walk); updates run in 16 dimensions and write back.
#include <functional>

#include "filter.h"

namespace starcal {

/// Right Jacobian of eq. (1): C_m_s(alpha + d) = C_m_s(alpha) Exp([G d x]) to first order.
/// Columns (x, y, z): Ry(ay)^T e_x, e_y, (Rx(ax) Ry(ay))^T e_z.
Mat3 installationRightJacobian(const Vec3& alpha);

/// The attitude measurement at the linearisation point (C_n_m, alpha). C_n_s: measured.
/// dtheta: the body rotation from the instant of the measurement to the engine time, rad in m
/// (w_m x (engine time - frame time + dt)); zero without the time-offset state. The prediction
/// is C_s_n = C_s_m(alpha) Rot(dtheta) C_m_n. Returns the residual
/// z = log(C_s_n(measured) C_s_n(predicted)^T) and H (3 x 15) with z ~ H x + v for the error
/// state x about this point. The time-offset column is C_s_m(alpha) w_m (the caller's).
void attitudeModel(const Mat3& C_n_s, const Mat3& C_n_m, const Vec3& alpha, const Vec3& dtheta, Vec3& z,
                   Eigen::Matrix<double, 3, kNumStates>& H);

/// The star direction of a frame taken d seconds before the engine time, while the body turned
/// at w (rad/s in m): r_s = C_s_m(alpha) Rot(w d) C_m_n r_n. dr_dd: its derivative with respect
/// to d, C_s_m (w x Rot(w d) C_m_n r_n) (the time-offset column of the star measurement).
Vec3 delayedStar(const Vec3& r_n, const Mat3& C_n_m, const Vec3& alpha, const Vec3& w, double d, Vec3* dr_dd = nullptr);

/// The time-offset augmentation (state 16).
struct TimeOffsetState {
  double nominal = 0.0;               ///< fed-back estimate, s
  double x = 0.0;                     ///< error-state part (zero after feedback), s
  double var = 0.0;                   ///< variance, s^2
  StateVec cross = StateVec::Zero();  ///< cross-covariance with the 15 states
  double randomWalk = 0.0;            ///< s/sqrt(s)

  /// After the 15-state filter propagated over T with transition Phi.
  void propagated(const StateMat& Phi, double T) {
    cross = Phi * cross;
    var += randomWalk * randomWalk * T;
  }
};

/// Linearised measurement about the state xi (16: 15 states, then dt): y and H such that
/// y ~ H (x - xi) + v. For a linear model y = z - H xi.
template <int M>
using AugModel = std::function<void(const Eigen::Matrix<double, kNumStates + 1, 1>& xi, Eigen::Matrix<double, M, 1>& y,
                                    Eigen::Matrix<double, M, kNumStates + 1>& H)>;

/// Iterated (Gauss-Newton) EKF update of filter f, and of the time offset when d is given (else
/// its column is ignored), with noise R. Gating on the first linearisation (gate <= 0: off).
/// maxIter 1 = the ordinary EKF. Joseph form with the final linearisation. Writes x and P back.
template <int M>
UpdateInfo augmentedUpdate(CalibrationFilter& f, TimeOffsetState* d, const AugModel<M>& model,
                           const Eigen::Matrix<double, M, M>& R, double gate, int maxIter);

}  // namespace starcal
