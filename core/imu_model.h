// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file imu_model.h
/// The whole IMU model (docs/algorithm.md, "The whole IMU model"), in the IMU frame m that the
/// accelerometer triad defines (its x axis, its x-y plane):
///
///   gyro:          w_meas = (I + Kg) w + eps + Gs f + noise
///   accelerometer: f_meas = (I + Ka) f_a + nabla + noise,
///                  f_a,i  = e_i . (f + w' x r_i + w x (w x r_i))   at time t - tau
///
/// with w the body rate (m relative to i), f the specific force at the x accelerometer, Kg a full
/// 3x3 (diagonal: scale factor errors; off-diagonal: misalignments), Ka lower triangular, Gs the
/// gyro g-sensitivity, r_y and r_z the y and z accelerometers' positions relative to the x one
/// (size effect; r_x = 0), and tau the time skew: the accelerometer samples lag the gyro samples by
/// tau. The simulator makes raw increments with rawGyro/rawAccel (truth); the engine and `starcal-cli
/// compensate` turn raw increments into corrected ones with ImuCompensation (the estimate).
#include <nlohmann/json_fwd.hpp>

#include "attitude.h"
#include "states.h"

namespace starcal {

/// The deterministic errors beyond the biases, SI (dimensionless, rad/s per m/s^2, m, s).
struct ImuErrors {
  Mat3 Kg = Mat3::Zero();      ///< gyro scale factor (diagonal) and misalignment (off-diagonal)
  Mat3 Ka = Mat3::Zero();      ///< accelerometer, lower triangular
  Mat3 Gs = Mat3::Zero();      ///< gyro g-sensitivity, rad/s per m/s^2
  Vec3 leverY = Vec3::Zero();  ///< y accelerometer's position relative to the x accelerometer, m
  Vec3 leverZ = Vec3::Zero();  ///< z accelerometer's, m
  double skew = 0.0;           ///< s, the accelerometer samples lag the gyro samples by this
  bool any() const;
  bool operator==(const ImuErrors& o) const;
};

/// The raw gyro increment of a sample from the true one: (I + Kg) dtheta + Gs dv (dv the true
/// velocity increment at the x accelerometer, at gyro time). Biases and noise are the caller's.
Vec3 rawGyro(const ImuErrors& e, const Vec3& dtheta, const Vec3& dv);
/// The raw accelerometer increment: (I + Ka) (dv + size effect). dv: the true increment over the
/// accelerometer's own (skewed) interval; dw: w(end) - w(start) of the body rate over it; W2:
/// the integral of [w x]^2 over it (both rad/s in m, for the size effect).
Vec3 rawAccel(const ImuErrors& e, const Vec3& dv, const Vec3& dw, const Mat3& W2);

/// The estimated model applied to raw increments, sample by sample (the size effect needs the
/// rate change since the previous sample). Holds (I + Kg)^-1 and (I + Ka)^-1 of the estimate.
class ImuCompensation {
 public:
  ImuCompensation() = default;
  explicit ImuCompensation(const ImuErrors& e) { set(e); }
  void set(const ImuErrors& e);
  const ImuErrors& errors() const { return e_; }
  const Mat3& gyroInverse() const { return Ginv_; }   ///< (I + Kg)^-1
  const Mat3& accelInverse() const { return Ainv_; }  ///< (I + Ka)^-1

  /// One sample: raw increments dtheta, dv over h (s), biases eps (rad/s) and nabla (m/s^2):
  ///   dv1      = (I + Ka)^-1 (dv - nabla h)
  ///   dtheta_c = (I + Kg)^-1 (dtheta - eps h - Gs dv1)
  ///   dv_c     = dv1 - size(dw, w) - tau (dtheta_c x dv1) / h,   w = dtheta_c / h,
  /// size_i = e_i . (dw x r_i + (w x (w x r_i)) h) for i = y, z, dw the change of w since the last
  /// sample. Exact inverse of rawGyro/rawAccel for the scale and misalignment terms; the size
  /// effect and skew to first order.
  void apply(const Vec3& dtheta, const Vec3& dv, double h, const Vec3& eps, const Vec3& nabla, Vec3& dthetaC,
             Vec3& dvC);
  /// Forgets the previous sample's rate (after a gap).
  void resetRate() { havePrev_ = false; }
  /// The rate change dw of the last apply (rad/s), for the size-effect columns of the error model.
  const Vec3& lastRateChange() const { return dw_; }

 private:
  ImuErrors e_;
  Mat3 Ginv_ = Mat3::Identity(), Ainv_ = Mat3::Identity();
  bool size_ = false, skew_ = false, gs_ = false;
  Vec3 prevW_ = Vec3::Zero(), dw_ = Vec3::Zero();
  bool havePrev_ = false;
};

/// Calls f(i, v) for every IMU-model state i of the layout (Kg, Ka, gsens, lever, time_skew) with v
/// the matching entry of e (a reference: double& for a non-const e). The one mapping between the
/// layout's states and ImuErrors (Kg row by row, Ka's lower triangle row by row, lever y then z).
template <class E, class F>
void forEachImuState(const StateLayout& L, E& e, F&& f) {
  if (L.kg() >= 0) {
    for (int k = 0; k < 9; ++k) f(L.kg() + k, e.Kg(k / 3, k % 3));
    int k = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j <= i; ++j, ++k) f(L.ka() + k, e.Ka(i, j));
  }
  if (L.gsens() >= 0)
    for (int k = 0; k < 9; ++k) f(L.gsens() + k, e.Gs(k / 3, k % 3));
  if (L.lever() >= 0)
    for (int k = 0; k < 3; ++k) {
      f(L.lever() + k, e.leverY[k]);
      f(L.lever() + 3 + k, e.leverZ[k]);
    }
  if (L.skew() >= 0) f(L.skew(), e.skew);
}

/// {"gyro_scale_ppm", "gyro_misalignment_arcsec", "Kg", ...}: the model in display units.
nlohmann::json imuErrorsJson(const ImuErrors& e);

}  // namespace starcal
