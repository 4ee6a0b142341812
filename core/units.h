// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file units.h
/// SI constants and the conversions used at the edges of the core (JSON, CSV, CLI, GUI).
/// Inside the core everything is SI: rad, s, m, m/s, m/s^2.

namespace starcal::units {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDeg = kPi / 180.0;             ///< 1 deg in rad
inline constexpr double kArcmin = kDeg / 60.0;          ///< 1 arcmin in rad
inline constexpr double kArcsec = kDeg / 3600.0;        ///< 1 arcsec in rad
inline constexpr double kHour = 3600.0;                 ///< 1 h in s
inline constexpr double kDegPerHour = kDeg / kHour;     ///< 1 deg/h in rad/s
inline constexpr double kDegPerSqrtHour = kDeg / 60.0;  ///< 1 deg/sqrt(h) in rad/sqrt(s)
inline constexpr double kG0 = 9.80665;                  ///< standard gravity, used for ug
inline constexpr double kMicroG = 1e-6 * kG0;           ///< 1 ug in m/s^2
inline constexpr double kMicroGPerSqrtHz = kMicroG;     ///< 1 ug/sqrt(Hz) in m/s^2/sqrt(Hz) = m/s/sqrt(s)

}  // namespace starcal::units
