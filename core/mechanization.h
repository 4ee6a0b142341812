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
/// A block of N samples (SampleBlock, applyBlock) for the small body rotations of a hold: the
/// body rotation vector composed to second order (Theta <- Theta + phi + Theta x phi / 2), each
/// sample's velocity increment brought to the block's start frame through Rot(Theta) to second
/// order, the navigation-frame rotation of sample k taken at k - 1/2 samples, and one attitude,
/// velocity and normalisation step for the block. Its error is third order in the block's body
/// rotation, bounded by SampleBlock::add's angle limit (docs/algorithm.md, "Sample blocks").
#include "attitude.h"
#include "earth.h"

namespace starcal {

/// The sums of a block of consecutive samples of equal length, built sample by sample
/// (Mechanization::beginBlock, add) and applied in one step (Mechanization::applyBlock).
struct SampleBlock {
  /// Adds one sample (increments compensated for the biases) unless the block's body rotation
  /// would then exceed maxAngle (rad): false, and the block is unchanged. The first sample is
  /// always taken.
  [[gnu::always_inline]] inline bool add(const Vec3& dtheta, const Vec3& dv, double maxAngle) {
    // Written out in scalars (six cross products of 3-vectors: Eigen's 2-wide packets only add
    // shuffles here).
    const double tx = dtheta.x(), ty = dtheta.y(), tz = dtheta.z();
    const double vx = dv.x(), vy = dv.y(), vz = dv.z();
    const double Tx = theta.x(), Ty = theta.y(), Tz = theta.z();
    // phi = dtheta + prev x dtheta / 12 (coning); theta' = theta + phi + theta x phi / 2.
    const double px = tx + (1.0 / 12.0) * (prev.y() * tz - prev.z() * ty);
    const double py = ty + (1.0 / 12.0) * (prev.z() * tx - prev.x() * tz);
    const double pz = tz + (1.0 / 12.0) * (prev.x() * ty - prev.y() * tx);
    const double nx = Tx + px + 0.5 * (Ty * pz - Tz * py);
    const double ny = Ty + py + 0.5 * (Tz * px - Tx * pz);
    const double nz = Tz + pz + 0.5 * (Tx * py - Ty * px);
    if (n > 0 && nx * nx + ny * ny + nz * nz > maxAngle * maxAngle) return false;
    // u = dv + dtheta x dv / 2 + dtheta x (dtheta x dv) / 12, the sample's increment in its start
    // frame (update()'s terms); w = Rot(theta) u to second order, in the block's start frame.
    const double cx = ty * vz - tz * vy, cy = tz * vx - tx * vz, cz = tx * vy - ty * vx;
    const double ux = vx + 0.5 * cx + (1.0 / 12.0) * (ty * cz - tz * cy);
    const double uy = vy + 0.5 * cy + (1.0 / 12.0) * (tz * cx - tx * cz);
    const double uz = vz + 0.5 * cz + (1.0 / 12.0) * (tx * cy - ty * cx);
    const double ax = Ty * uz - Tz * uy, ay = Tz * ux - Tx * uz, az = Tx * uy - Ty * ux;
    const double wx = ux + ax + 0.5 * (Ty * az - Tz * ay);
    const double wy = uy + ay + 0.5 * (Tz * ax - Tx * az);
    const double wz = uz + az + 0.5 * (Tx * ay - Ty * ax);
    const double k = n + 0.5;  // the sample's middle, in samples from the block's start
    const double k2 = k * k;
    u0.x() += wx;
    u0.y() += wy;
    u0.z() += wz;
    u1.x() += k * wx;
    u1.y() += k * wy;
    u1.z() += k * wz;
    u2.x() += k2 * wx;
    u2.y() += k2 * wy;
    u2.z() += k2 * wz;
    theta = Vec3(nx, ny, nz);
    prev = dtheta;
    ++n;
    return true;
  }
  Vec3 theta = Vec3::Zero();  ///< rotation vector of the body rotation over the block so far
  Vec3 u0 = Vec3::Zero();     ///< sum of the velocity increments w_k in the block's start frame
  Vec3 u1 = Vec3::Zero();     ///< sum of (k - 1/2) w_k, k = 1..n
  Vec3 u2 = Vec3::Zero();     ///< sum of (k - 1/2)^2 w_k
  Vec3 prev = Vec3::Zero();   ///< dtheta of the sample before (coning)
  int n = 0;                  ///< samples in the block
  double dt = 0.0;            ///< length of one sample, s
};

class Mechanization {
 public:
  Mechanization(const Site& site, const Mat3& C_n_m, const Vec3& v_n);

  /// Advances by one IMU sample. dtheta (rad) and dv (m/s) are the increments over dt (s),
  /// already compensated for the estimated sensor biases.
  void update(const Vec3& dtheta, const Vec3& dv, double dt);
  /// Advances by two consecutive samples of equal length in one step (see above); dt is the
  /// length of both together.
  void update2(const Vec3& dtheta1, const Vec3& dv1, const Vec3& dtheta2, const Vec3& dv2, double dt);

  /// An empty block of samples of length dt that continues from the current state.
  SampleBlock beginBlock(double dt) const {
    SampleBlock b;
    b.prev = prevDtheta_;
    b.dt = dt;
    return b;
  }
  /// Advances by the samples of the block in one step (see above). f_n() is then the block's mean.
  void applyBlock(const SampleBlock& b);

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
