// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file attitude.h
/// Frames and attitude conventions, written down once.
///
/// Frames (as in Xu et al. 2022): i inertial (geocentric, equator/equinox), e Earth-fixed,
/// n navigation (East-North-Up at the site), m IMU body, s star sensor (actual), sp ideal
/// star sensor (coincides with m), p computed navigation frame.
///
/// Names: C_a_b maps a vector expressed in frame b into frame a, v_a = C_a_b * v_b; chains
/// cancel, C_n_s = C_n_m * C_m_s. q_a_b is the same rotation as a unit quaternion (Eigen,
/// Hamilton convention, q * v * q^-1). Rates: w_ib_b is the rate of b relative to i, in b.
///
/// Euler angles follow PSINS: pitch about x, roll about y, yaw about z (positive towards
/// the west, i.e. counter-clockwise seen from above, a right-handed rotation about Up):
///   C_n_m = Rz(yaw) * Rx(pitch) * Ry(roll).
/// The elementary rotations Rk(a) = exp(a [e_k x]) rotate a vector by +a about axis k
/// (active), so Rz(yaw) maps body coordinates into navigation coordinates.
///
/// Attitude error phi (PSINS): the computed attitude is C_p_m = (I - [phi x]) C_n_m,
/// i.e. C_n_p = I + [phi x].
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace starcal {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

/// Cross-product matrix: skew(a) * b = a x b.
Mat3 skew(const Vec3& a);
/// Elementary active rotations by angle a (rad).
Mat3 rotX(double a);
Mat3 rotY(double a);
Mat3 rotZ(double a);

/// Euler angles (rad) in PSINS order: x = pitch, y = roll, z = yaw.
struct Euler {
  double pitch = 0.0;
  double roll = 0.0;
  double yaw = 0.0;
};

/// C_n_m = Rz(yaw) Rx(pitch) Ry(roll).
Mat3 eulerToDcm(const Euler& e);
/// Inverse of eulerToDcm. Pitch in [-pi/2, pi/2], roll and yaw in (-pi, pi]. At the singular
/// branch (|pitch| = 90 deg) roll and yaw are not separable: roll is set to 0 and the whole
/// rotation about the vertical goes into yaw, so eulerToDcm(dcmToEuler(C)) == C still holds.
Euler dcmToEuler(const Mat3& C_n_m);

/// Rotation vector (axis * angle, rad) to quaternion and matrix, exact for any angle.
Quat rotvecToQuat(const Vec3& rv);
Mat3 rotvecToDcm(const Vec3& rv);
/// Quaternion to rotation vector, angle in [0, pi].
Vec3 quatToRotvec(const Quat& q);
Vec3 dcmToRotvec(const Mat3& C);

/// Star-sensor installation matrix of the paper's eq. (1): C_m_s = Rz(az) Rx(ax) Ry(ay).
/// Exact, not the small-angle form of eq. (2). alpha = (ax, ay, az) in rad.
Mat3 installationDcm(const Vec3& alpha);
/// Inverse of installationDcm (same Euler extraction as dcmToEuler with x<-pitch, y<-roll, z<-yaw).
Vec3 installationAngles(const Mat3& C_m_s);
/// d/d alpha of (C_m_s(alpha)^T u): 3x3, column j is the derivative with respect to alpha_j.
Mat3 installationTransposeJacobian(const Vec3& alpha, const Vec3& u);
/// The rotations of one installation alpha, for callers that take many vectors through the same
/// alpha (the prediction, at the truth): built once, they save the six sines and cosines of
/// installationDcm and installationTransposeJacobian per vector, with the same numbers.
struct InstallationRotations {
  explicit InstallationRotations(const Vec3& alpha);
  Mat3 RxT, RyT, RzT;  ///< Rx(alpha_x)^T, Ry(alpha_y)^T, Rz(alpha_z)^T
  Mat3 C_s_m;          ///< installationDcm(alpha)^T
};
/// installationTransposeJacobian(alpha, u) from alpha's rotations.
Mat3 installationTransposeJacobian(const InstallationRotations& r, const Vec3& u);

/// Attitude error between an estimated and a true C_n_m, as phi with C_p_m = (I - [phi x]) C_n_m:
/// [phi x] ~ I - C_p_m C_n_m^T, extracted exactly as a rotation vector.
Vec3 attitudeError(const Mat3& C_p_m, const Mat3& C_n_m);

/// The tangent plane of a star direction r in the sensor frame (r need not be unit: it is
/// normalised): the rows e1, e2 of an orthonormal basis of the plane normal to r. e1 is the sensor
/// x axis projected on the plane (the y axis when r is within 1e-6 rad of +-x), e2 = r x e1: the
/// axes of a star sensor's sigma_x and sigma_y. The one basis of the simulated star noise, the
/// filter's and the engine's star updates, the observability predictor, the star identifier and
/// the alignment's noise model.
Eigen::Matrix<double, 2, 3> tangentBasis(const Vec3& r);

/// Angle wrapped to (-pi, pi].
double wrapPi(double a);

}  // namespace starcal
