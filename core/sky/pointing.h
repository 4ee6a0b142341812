// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file pointing.h
/// Plans that point at stars, and what the sensor sees during a plan's dwells.
///
/// A point_at segment turns the IMU so that the sensor boresight, taken with the nominal
/// installation (s = m, boresight = m-z: the installation error is what is being calibrated and
/// is unknown), lies on the star's observed direction (full model, with the scenario's weather
/// and Earth orientation) at the moment the turn ends; the user's dwell follows it. The plan
/// knows no sky, so resolvePointing replaces each point_at by the rotate_to that does it.
#include <cstddef>
#include <string>
#include <vector>

#include "scenario.h"

namespace starcal::sky {

/// Replaces every point_at segment of sc.plan by a rotate_to (same max rate, acceleration and
/// label; Segment::star kept) whose target attitude puts m-z on the star when the turn ends:
/// the star's direction is computed at the end of the turn, found by iterating the turn's
/// duration (three iterations reach 1e-9 arcsec). Without roll_deg the turn is the smallest one
/// (about the axis perpendicular to the current and the new boresight); with roll_deg the attitude
/// is sky::boresightAttitude(azimuth, elevation, roll) (m-x horizontal to the right at roll 0).
/// Segments are resolved in order, each from where the plan has left the IMU. A no-op for plans
/// without point_at. Throws InputError naming the segment for a star not in the catalogue or
/// below the elevation mask when the turn ends.
void resolvePointing(Scenario& sc);
/// Same, on a copy.
Scenario resolvedPointing(const Scenario& sc);

/// A star seen during one dwell.
struct DwellStar {
  std::string id;  ///< catalogue id, e.g. "HR7001"
  std::string name;
  double vmag = 0.0;
  double offset = 0.0;           ///< rad, angle from the boresight when first seen
  double visibleFraction = 0.0;  ///< share of the dwell's sample times it is in the field
};

/// The stars of one dwell (a hold segment), brightest first.
struct DwellStars {
  int segment = 0;                ///< plan segment index
  double start = 0.0, end = 0.0;  ///< s
  std::vector<DwellStar> stars;
};

/// For each hold segment of the (resolved) plan: the catalogue stars passing the scenario's sky
/// limits inside the field of the nominally installed sensor (boresight m-z), sampled every 10 s
/// of the dwell (at least its start and end, at most 61 times). Uses the scenario's catalogue in
/// any star mode (the bundled one if none is named).
std::vector<DwellStars> starsPerDwell(const Scenario& sc);

/// Whether the scenario's catalogue can feed its sensor field, SkyQueryResult-style.
struct StarAvailability {
  bool catalogMode = false;      ///< false: synthetic stars, nothing to assess (ok = true)
  bool ok = true;                ///< expectedInField >= 1 and no dwell without a star
  bool few = false;              ///< expectedInField < 1
  double expectedInField = 0.0;  ///< catalogue stars to the magnitude limit per field solid angle
  std::size_t catalogStars = 0;  ///< stars within the magnitude limit
  double perSquareDegree = 0.0;
  std::size_t dwells = 0, emptyDwells = 0;
  std::string emptySegments;  ///< 1-based segments of the dwells that see no star, "3, 5"
  std::string message;        ///< what was found
  std::string suggestion;     ///< what to do (empty when ok)
};

/// Expected stars in the field from the catalogue's density, and how many dwells of the plan
/// see none (starsPerDwell). Throws InputError for a missing catalogue or an unresolvable plan.
StarAvailability assessStarAvailability(const Scenario& sc);

}  // namespace starcal::sky
