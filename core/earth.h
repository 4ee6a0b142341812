// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file earth.h
/// WGS-84 Earth, normal gravity and the frames tied to the site.
#include "attitude.h"

namespace starcal {

namespace wgs84 {
inline constexpr double kA = 6378137.0;            ///< semi-major axis, m
inline constexpr double kF = 1.0 / 298.257223563;  ///< flattening
inline constexpr double kE2 = kF * (2.0 - kF);     ///< first eccentricity squared
inline constexpr double kWie = 7.2921150e-5;       ///< Earth rotation rate, rad/s
inline constexpr double kGM = 3.986004418e14;      ///< m^3/s^2
}  // namespace wgs84

/// Geodetic site: longitude east-positive and latitude in rad, height above the ellipsoid in m.
struct Site {
  double lon = 0.0;
  double lat = 0.0;
  double height = 0.0;
};

/// Normal gravity magnitude (Somigliana with the second-order height correction), m/s^2.
double normalGravity(const Site& site);
/// Gravity vector in n (ENU): (0, 0, -g).
Vec3 gravityN(const Site& site);
/// Earth rate in n: (0, w cos L, w sin L), rad/s.
Vec3 earthRateN(const Site& site);
/// Meridian and prime-vertical radii of curvature, m.
double radiusMeridian(double lat);
double radiusPrimeVertical(double lat);
/// C_n_e (the paper's C_e^n): maps Earth-fixed to ENU at the site.
Mat3 dcmNE(const Site& site);
/// C_e_i (the paper's C_i^e) for the Earth rotation angle A (rad) of eq. (6): Rz(A)^T.
Mat3 dcmEI(double earthAngle);

}  // namespace starcal
