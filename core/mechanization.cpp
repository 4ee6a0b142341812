// SPDX-License-Identifier: GPL-3.0-or-later
#include "mechanization.h"

#include <cmath>

namespace starcal {

namespace {
/// rotvecToQuat for the small rotation vectors of one IMU step: the series of cos(a/2) and
/// sin(a/2)/a to a^8, no sqrt, sin or cos. Below a = 0.05 rad (17 deg/s at 100 Hz is 0.003) the
/// first neglected terms (a^10 / 3.7e9, a^10 / 1.3e12) are below 3e-23; above it, the exact form.
inline Quat stepQuat(const Vec3& rv) {
  const double a2 = rv.squaredNorm();
  if (a2 > 0.05 * 0.05) return rotvecToQuat(rv);
  Quat q;
  q.w() = 1.0 + a2 * (-1.0 / 8.0 + a2 * (1.0 / 384.0 + a2 * (-1.0 / 46080.0 + a2 * (1.0 / 10321920.0))));
  q.vec() = (0.5 + a2 * (-1.0 / 48.0 + a2 * (1.0 / 3840.0 + a2 * (-1.0 / 645120.0 + a2 * (1.0 / 185794560.0))))) * rv;
  return q;
}
}  // namespace

Mechanization::Mechanization(const Site& site, const Mat3& C_n_m, const Vec3& v_n)
    : site_(site), q_n_m_(C_n_m), v_n_(v_n) {
  q_n_m_.normalize();
  C_n_m_ = q_n_m_.toRotationMatrix();
  g_n_ = gravityN(site);
  w_ie_n_ = earthRateN(site);
  rm_ = radiusMeridian(site.lat) + site.height;
  rn_ = radiusPrimeVertical(site.lat) + site.height;
  tanLat_ = std::tan(site.lat);
}

void Mechanization::update(const Vec3& dtheta, const Vec3& dv, double dt) {
  const Vec3 w_en_n(-v_n_.y() / rm_, v_n_.x() / rn_, v_n_.x() * tanLat_ / rn_);
  const Vec3 w_in_n = w_ie_n_ + w_en_n;

  // Velocity (uses the attitude at the start of the step).
  const Vec3 dvRot = 0.5 * dtheta.cross(dv);
  const Vec3 dv2 = (1.0 / 12.0) * dtheta.cross(dtheta.cross(dv));
  const Vec3 dvSf_m = dv + dvRot + dv2;
  const Vec3 Cdv = C_n_m_ * dvSf_m;
  const Vec3 dvSf_n = Cdv - 0.5 * (w_in_n * dt).cross(Cdv);
  f_n_ = dvSf_n / dt;
  v_n_ += dvSf_n + (g_n_ - (2.0 * w_ie_n_ + w_en_n).cross(v_n_)) * dt;

  // Attitude.
  const Vec3 phi = dtheta + (1.0 / 12.0) * prevDtheta_.cross(dtheta);
  prevDtheta_ = dtheta;
  q_n_m_ = stepQuat(-w_in_n * dt) * q_n_m_ * stepQuat(phi);
  q_n_m_.normalize();
  C_n_m_ = q_n_m_.toRotationMatrix();
}

void Mechanization::correct(const Vec3& phi, const Vec3& dv) {
  q_n_m_ = rotvecToQuat(phi) * q_n_m_;
  q_n_m_.normalize();
  C_n_m_ = q_n_m_.toRotationMatrix();
  v_n_ -= dv;
}

}  // namespace starcal
