// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file visibility.h
/// Which catalogue stars a star sensor can see: elevation mask, Sun and Moon exclusion,
/// magnitude limit, and the sensor's rectangular field.
///
/// Sensor frame s: boresight = +z_s. A direction v_s is in the field of width w and height h
/// (rad, full angles) when z > 0, |x/z| <= tan(w/2) and |y/z| <= tan(h/2). C_n_s maps s into
/// n (ENU): v_n = C_n_s v_s.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "attitude.h"
#include "sky/catalog.h"
#include "sky/observe.h"
#include "units.h"

namespace starcal::sky {

/// Limits applied to every star. Angles in rad.
struct VisibilityLimits {
  double elevationMask = 10.0 * units::kDeg;  ///< minimum observed elevation
  double sunExclusion = 30.0 * units::kDeg;   ///< minimum angle star-Sun
  double moonExclusion = 10.0 * units::kDeg;  ///< minimum angle star-Moon
  double magnitudeLimit = 6.5;                ///< faintest V accepted
  /// If set, no star is visible while the Sun is higher than this (e.g. -12 deg for nautical
  /// twilight with a sensor that cannot see by day). Unset: daytime observation allowed.
  std::optional<double> sunMaxElevation;
  /// Throws InputError naming the bad field.
  void validate() const;
};

/// Rectangular field, full angles in rad.
struct SensorField {
  double width = 0.0;
  double height = 0.0;
  void validate() const;  ///< 0 < w, h < 180 deg
};

/// A star that passed the limits.
struct VisibleStar {
  std::string id;
  std::string name;
  double vmag = 0.0;
  double azimuth = 0.0;        ///< rad, north = 0, east = pi/2
  double elevation = 0.0;      ///< rad (observed)
  Vec3 enu = Vec3::Zero();     ///< unit vector in n
  Vec3 sensor = Vec3::Zero();  ///< unit vector in s (zero for sky-wide queries)
  double sunAngle = 0.0;       ///< rad, angle to the Sun
  double moonAngle = 0.0;      ///< rad, angle to the Moon
};

/// Result of a query, with a plain-language diagnosis when it found fewer stars than needed.
struct SkyQueryResult {
  std::vector<VisibleStar> stars;  ///< brightest first (ties: by id)
  std::size_t needed = 1;          ///< how many the caller asked for
  bool ok = false;                 ///< stars.size() >= needed
  std::string message;             ///< what was found, e.g. "0 stars in the 1x1 deg field ..."
  std::string suggestion;          ///< what to do about it (empty when ok)
  /// How many catalogue stars each test removed (a star is counted at the first test it fails,
  /// in this order: magnitude, elevation, Sun, Moon, field).
  std::size_t rejectedMagnitude = 0, rejectedElevation = 0, rejectedSun = 0, rejectedMoon = 0, rejectedField = 0;
  double expectedInField = 0.0;  ///< catalogue density to the magnitude limit times the field's solid angle
  Vec3 sunEnu = Vec3::Zero();
  Vec3 moonEnu = Vec3::Zero();
};

/// True when the sensor-frame vector v_s lies in the field (see file comment).
bool inField(const Vec3& v_s, const SensorField& field);

/// C_n_s for a boresight at azimuth az (north = 0, east = pi/2) and elevation el, rad:
/// z_s along the boresight, x_s horizontal to the right ((cos az, -sin az, 0) in ENU: east when
/// looking north), y_s = z_s x x_s (towards the lower edge, the usual image convention).
/// roll turns the sensor about its boresight by +roll (right-handed about z_s).
Mat3 boresightAttitude(double azimuth, double elevation, double roll = 0.0);

/// All catalogue stars passing the limits anywhere on the sky, brightest first.
SkyQueryResult visibleStars(const ObservingContext& ctx, const StarCatalog& catalog, const VisibilityLimits& limits,
                            std::size_t needed = 1);

/// Stars passing the limits inside the field of a sensor with attitude C_n_s, brightest first.
/// When fewer than `needed` are found, message and suggestion say why and what to try (a
/// deeper catalogue, pointing at a bright star, moving away from the Sun or the horizon).
SkyQueryResult starsInField(const ObservingContext& ctx, const StarCatalog& catalog, const Mat3& C_n_s,
                            const SensorField& field, const VisibilityLimits& limits, std::size_t needed = 1);

/// The n brightest of a result (already sorted), as a new result with ok/needed set for n.
SkyQueryResult brightest(const SkyQueryResult& result, std::size_t n);

}  // namespace starcal::sky
