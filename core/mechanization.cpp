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

void Mechanization::update2(const Vec3& th1, const Vec3& dv1, const Vec3& th2, const Vec3& dv2, double dt) {
  // Two update() steps composed in one (see the header): the same increments, the Earth terms
  // of the second step taken at the velocity the first one reaches.
  const double h1 = dt * 0.5;
  const Vec3 w_en_n(-v_n_.y() / rm_, v_n_.x() / rn_, v_n_.x() * tanLat_ / rn_);
  const Vec3 w_in_n = w_ie_n_ + w_en_n;
  const Vec3 wh = w_in_n * h1;

  // Body rotation vectors of the two samples (coning with the sample before each).
  const Vec3 phi1 = th1 + (1.0 / 12.0) * prevDtheta_.cross(th1);
  const Vec3 phi2 = th2 + (1.0 / 12.0) * th1.cross(th2);
  prevDtheta_ = th2;

  // Velocity increments of each sample in its own start frame (update()'s compensation terms),
  // the second brought to the pair's start frame through the first sample's rotation.
  const Vec3 u1 = dv1 + 0.5 * th1.cross(dv1) + (1.0 / 12.0) * th1.cross(th1.cross(dv1));
  const Vec3 u2b = dv2 + 0.5 * th2.cross(dv2) + (1.0 / 12.0) * th2.cross(th2.cross(dv2));
  const Vec3 r2 = phi1.cross(u2b);
  const Vec3 u2 = u2b + r2 + 0.5 * phi1.cross(r2);
  const Vec3 Cu1 = C_n_m_ * u1;
  const Vec3 Cu2 = C_n_m_ * u2;
  // The navigation frame turns by -w h per sample: the first increment is taken at its middle
  // (1/2 w h), the second after one sample and a half (3/2 w h).
  const Vec3 dvn1 = Cu1 - wh.cross(0.5 * Cu1);
  const Vec3 dvn2 = Cu2 - wh.cross(1.5 * Cu2);
  const Vec3 cor = 2.0 * w_ie_n_ + w_en_n;
  const Vec3 v1 = v_n_ + dvn1 + (g_n_ - cor.cross(v_n_)) * h1;
  v_n_ = v1 + dvn2 + (g_n_ - cor.cross(v1)) * h1;
  f_n_ = (dvn1 + dvn2) / dt;

  // Attitude: q(-w 2h) q q(phi1) q(phi2), update()'s two steps (the navigation rotations of the
  // two samples share their axis and add).
  q_n_m_ = stepQuat(-w_in_n * dt) * q_n_m_ * (stepQuat(phi1) * stepQuat(phi2));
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
