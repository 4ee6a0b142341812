// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file mechanization.h
/// Strapdown mechanization in the local-level ENU frame at IMU rate, position held (static base).
///
/// Attitude: q_n_m(k) = q(-w_in_n dt) * q_n_m(k-1) * q(phi_k), with the rotation vector
///   phi_k = dtheta_k + (1/12) dtheta_{k-1} x dtheta_k           (coning, one previous sample).
/// Velocity: v_k = v_{k-1} + [I - (w_in_n dt x)/2] C_n_m(k-1) dv_sf + (g_n - (2 w_ie_n + w_en_n) x v) dt,
///   dv_sf = dv + (1/2) dtheta x dv + (1/12) dtheta x (dtheta x dv)  (rotation compensation and the
///   second-order term; this one-sample form is exact for piecewise-constant rates, see docs/algorithm.md).
/// Two samples at a time (update2): the two update() steps composed into one, to second order in
/// the rotation angles of a sample: the attitude as q(-w_in 2dt) q q(phi_1) q(phi_2) (one
/// navigation-frame rotation for both), the second sample's velocity increment brought to the
/// first's frame through Rot(phi_1), the navigation-frame rotation applied at 1/2 and 3/2 of a
/// sample, one normalisation and one C_n_m. Like update(), exact for rates constant over each sample
/// (a rate step between the two samples included).
#include "attitude.h"
#include "earth.h"

namespace starcal {

class Mechanization {
 public:
  Mechanization(const Site& site, const Mat3& C_n_m, const Vec3& v_n);

  /// Advances by one IMU sample. dtheta (rad) and dv (m/s) are the increments over dt (s),
  /// already compensated for the estimated sensor biases.
  void update(const Vec3& dtheta, const Vec3& dv, double dt);
  /// Advances by two consecutive samples of equal length in one step (see above); dt is the
  /// length of both together.
  void update2(const Vec3& dtheta1, const Vec3& dv1, const Vec3& dtheta2, const Vec3& dv2, double dt);

  const Quat& q_n_m() const { return q_n_m_; }
  /// C_n_m of q_n_m(), kept with the quaternion (computed once per update, not per query).
  const Mat3& C_n_m() const { return C_n_m_; }
  const Vec3& v_n() const { return v_n_; }
  /// Specific force in n of the last step (C_n_m dv_sf / dt), m/s^2.
  const Vec3& f_n() const { return f_n_; }
  const Site& site() const { return site_; }
  const Vec3& w_ie_n() const { return w_ie_n_; }

  /// Closed-loop feedback: removes the estimated attitude error phi (rad, n frame),
  /// C_n_m <- Rot(phi) C_n_m, and the velocity error dv (m/s): v <- v - dv.
  void correct(const Vec3& phi, const Vec3& dv);

 private:
  Site site_;
  Quat q_n_m_;
  Mat3 C_n_m_;
  Vec3 v_n_;
  Vec3 f_n_ = Vec3::Zero();
  Vec3 g_n_, w_ie_n_;
  Vec3 prevDtheta_ = Vec3::Zero();
  double rm_, rn_, tanLat_;
};

}  // namespace starcal
