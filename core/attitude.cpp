// SPDX-License-Identifier: GPL-3.0-or-later
#include "attitude.h"

#include <algorithm>
#include <cmath>

namespace starcal {

Eigen::Matrix<double, 2, 3> tangentBasis(const Vec3& rIn) {
  const Vec3 r = rIn.normalized();
  Vec3 e1 = Vec3::UnitX() - r.x() * r;
  if (e1.norm() < 1e-6) e1 = Vec3::UnitY() - r.y() * r;
  e1.normalize();
  Eigen::Matrix<double, 2, 3> E;
  E.row(0) = e1.transpose();
  E.row(1) = r.cross(e1).transpose();
  return E;
}

Mat3 skew(const Vec3& a) {
  Mat3 m;
  m << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return m;
}

Mat3 rotX(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 m;
  m << 1, 0, 0, 0, c, -s, 0, s, c;
  return m;
}

Mat3 rotY(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 m;
  m << c, 0, s, 0, 1, 0, -s, 0, c;
  return m;
}

Mat3 rotZ(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 m;
  m << c, -s, 0, s, c, 0, 0, 0, 1;
  return m;
}

Mat3 eulerToDcm(const Euler& e) { return rotZ(e.yaw) * rotX(e.pitch) * rotY(e.roll); }

double wrapPi(double a) {
  a = std::remainder(a, 2.0 * M_PI);
  if (a <= -M_PI) a += 2.0 * M_PI;
  return a;
}

Euler dcmToEuler(const Mat3& C) {
  // C = Rz(y) Rx(p) Ry(r):
  //   C(2,1) = sin p, C(2,0) = -cos p sin r, C(2,2) = cos p cos r,
  //   C(0,1) = -sin y cos p, C(1,1) = cos y cos p.
  Euler e;
  const double sp = std::clamp(C(2, 1), -1.0, 1.0);
  e.pitch = std::asin(sp);
  const double cp = std::hypot(C(0, 1), C(1, 1));
  if (cp > 1e-12) {
    e.roll = std::atan2(-C(2, 0), C(2, 2));
    e.yaw = std::atan2(-C(0, 1), C(1, 1));
    e.pitch = std::atan2(C(2, 1), cp);
  } else {
    // Singular branch: pitch = +-90 deg. With roll = 0, C = Rz(y) Rx(+-90):
    //   C(0,0) = cos y, C(1,0) = sin y.
    e.pitch = sp > 0 ? M_PI / 2 : -M_PI / 2;
    e.roll = 0.0;
    e.yaw = std::atan2(C(1, 0), C(0, 0));
  }
  e.roll = wrapPi(e.roll);
  e.yaw = wrapPi(e.yaw);
  return e;
}

Quat rotvecToQuat(const Vec3& rv) {
  const double a = rv.norm();
  Quat q;
  if (a < 1e-4) {
    // Series: the next terms are a^4/384 and a^4/3840, below 1e-18 at this size.
    const double a2 = a * a;
    const double s = 0.5 - a2 / 48.0 + a2 * a2 / 3840.0;
    q.w() = 1.0 - a2 / 8.0 + a2 * a2 / 384.0;
    q.vec() = s * rv;
  } else {
    q.w() = std::cos(0.5 * a);
    q.vec() = (std::sin(0.5 * a) / a) * rv;
  }
  return q;
}

Mat3 rotvecToDcm(const Vec3& rv) { return rotvecToQuat(rv).toRotationMatrix(); }

Vec3 quatToRotvec(const Quat& qin) {
  Quat q = qin;
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const double s = q.vec().norm();
  if (s < 1e-12) return 2.0 * q.vec() / q.w();
  const double a = 2.0 * std::atan2(s, q.w());
  return (a / s) * q.vec();
}

Vec3 dcmToRotvec(const Mat3& C) { return quatToRotvec(Quat(C)); }

Mat3 installationDcm(const Vec3& alpha) { return rotZ(alpha.z()) * rotX(alpha.x()) * rotY(alpha.y()); }

Vec3 installationAngles(const Mat3& C_m_s) {
  const Euler e = dcmToEuler(C_m_s);
  return Vec3(e.pitch, e.roll, e.yaw);
}

InstallationRotations::InstallationRotations(const Vec3& alpha)
    : RxT(rotX(alpha.x()).transpose()), RyT(rotY(alpha.y()).transpose()), RzT(rotZ(alpha.z()).transpose()) {
  // installationDcm's product in its order (the transposes are exact): the same numbers.
  C_s_m = (RzT.transpose() * RxT.transpose() * RyT.transpose()).transpose();
}

Mat3 installationTransposeJacobian(const Vec3& alpha, const Vec3& u) {
  return installationTransposeJacobian(InstallationRotations(alpha), u);
}

Mat3 installationTransposeJacobian(const InstallationRotations& r, const Vec3& u) {
  // h(alpha) = Ry(ay)^T Rx(ax)^T Rz(az)^T u, with d/da Rk(a)^T = -[e_k x] Rk(a)^T.
  const Mat3& RxT = r.RxT;
  const Mat3& RyT = r.RyT;
  const Mat3& RzT = r.RzT;
  const Vec3 w1 = RzT * u;   // after Rz^T
  const Vec3 w2 = RxT * w1;  // after Rx^T
  const Vec3 ex = Vec3::UnitX(), ey = Vec3::UnitY(), ez = Vec3::UnitZ();
  Mat3 J;
  J.col(0) = RyT * (-ex.cross(w2));
  J.col(1) = -ey.cross(RyT * w2);
  J.col(2) = RyT * RxT * (-ez.cross(w1));
  return J;
}

Vec3 attitudeError(const Mat3& C_p_m, const Mat3& C_n_m) {
  // C_p_n = C_p_m C_m_n = I - [phi x]  =>  phi = -rotvec(C_p_n) = rotvec(C_n_p).
  const Mat3 C_n_p = C_n_m * C_p_m.transpose();
  return dcmToRotvec(C_n_p);
}

}  // namespace starcal
