// SPDX-License-Identifier: GPL-3.0-or-later
#include "mechanization.h"

#include <cmath>

namespace starcal {

Mechanization::Mechanization(const Site& site, const Mat3& C_n_m, const Vec3& v_n)
    : site_(site), q_n_m_(C_n_m), v_n_(v_n) {
  q_n_m_.normalize();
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
  const Mat3 C = q_n_m_.toRotationMatrix();
  const Vec3 dvSf_n = C * dvSf_m - 0.5 * (w_in_n * dt).cross(C * dvSf_m);
  f_n_ = dvSf_n / dt;
  v_n_ += dvSf_n + (g_n_ - (2.0 * w_ie_n_ + w_en_n).cross(v_n_)) * dt;

  // Attitude.
  const Vec3 phi = dtheta + (1.0 / 12.0) * prevDtheta_.cross(dtheta);
  prevDtheta_ = dtheta;
  q_n_m_ = rotvecToQuat(-w_in_n * dt) * q_n_m_ * rotvecToQuat(phi);
  q_n_m_.normalize();
}

void Mechanization::correct(const Vec3& phi, const Vec3& dv) {
  q_n_m_ = rotvecToQuat(phi) * q_n_m_;
  q_n_m_.normalize();
  v_n_ -= dv;
}

}  // namespace starcal
