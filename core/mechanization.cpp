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

void Mechanization::applyBlock(const SampleBlock& b) {
  const double h = b.dt;
  const double N = b.n;
  const double T = N * h;
  const Vec3 a0 = C_n_m_ * b.u0, a1 = C_n_m_ * b.u1, a2 = C_n_m_ * b.u2;
  // The sum of the velocities at the samples' starts, sum_{k=1..N} v_{k-1} = N v_0 + sum_j (N - j)
  // (dvn_j + g h), with dvn_j = C0 w_j - (j - 1/2) W C0 w_j to first order in W = (w h x) (the
  // navigation-frame rotation cancels most of the body's, and is kept: in a hold the increments sum
  // to g N h; the Coriolis term inside the sum is second order and dropped). W is taken with the
  // block's starting w_en here. w_en is linear in v: its mean over the block is that of this sum.
  const Vec3 w_en0(-v_n_.y() / rm_, v_n_.x() / rn_, v_n_.x() * tanLat_ / rn_);
  const Vec3 wh0 = (w_ie_n_ + w_en0) * h;
  const Vec3 sumV = N * v_n_ + (N - 0.5) * a0 - a1 - wh0.cross((N - 0.5) * a1 - a2) + (0.5 * N * (N - 1.0) * h) * g_n_;
  const Vec3 vMean = sumV / N;
  const Vec3 w_en_n(-vMean.y() / rm_, vMean.x() / rn_, vMean.x() * tanLat_ / rn_);
  const Vec3 w_in_n = w_ie_n_ + w_en_n;
  const Vec3 wh = w_in_n * h;
  // Sample k in update(): [I - (w h x)/2] C_n_m(k-1) u_k, with C_n_m(k-1) = Rot(-(k-1) w h) C0
  // Rot(Theta_{k-1}); to second order in w h that is [I - (k-1/2) W + ((k-1/2)^2 - 1/4) W^2 / 2] C0 w_k.
  const Vec3 wa2 = wh.cross(a2 - 0.25 * a0);
  const Vec3 dvn = a0 - wh.cross(a1) + 0.5 * wh.cross(wa2);
  // v_N = v_0 + sum dvn_k + N g h - h sum_k cor x v_{k-1}.
  const Vec3 cor = 2.0 * w_ie_n_ + w_en_n;
  v_n_ += dvn + g_n_ * T - cor.cross(sumV) * h;
  f_n_ = dvn / T;

  // Attitude: the N navigation-frame rotations (about w_in, nearly constant) add.
  q_n_m_ = stepQuat(-w_in_n * T) * q_n_m_ * stepQuat(b.theta);
  q_n_m_.normalize();
  C_n_m_ = q_n_m_.toRotationMatrix();
  prevDtheta_ = b.prev;
}

void Mechanization::correct(const Vec3& phi, const Vec3& dv) {
  q_n_m_ = rotvecToQuat(phi) * q_n_m_;
  q_n_m_.normalize();
  C_n_m_ = q_n_m_.toRotationMatrix();
  v_n_ -= dv;
}

}  // namespace starcal
