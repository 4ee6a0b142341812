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
#include "attitude.h"
#include "earth.h"

namespace starcal {

class Mechanization {
 public:
  Mechanization(const Site& site, const Mat3& C_n_m, const Vec3& v_n);

  /// Advances by one IMU sample. dtheta (rad) and dv (m/s) are the increments over dt (s),
  /// already compensated for the estimated sensor biases.
  void update(const Vec3& dtheta, const Vec3& dv, double dt);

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
