// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file cli_sky.h
/// `starcal-cli sky`: observed star places, Sun and Moon, and the stars in a sensor's field,
/// from the command line. The computing is in core/sky; this file only parses options and prints.
#include <ostream>
#include <string>
#include <vector>

namespace starcal::cli {

/// Runs `starcal-cli sky`. args are the words after "sky" (a leading "sky" is skipped too).
/// Options (angles in deg, as typed by a person):
///   --site LON,LAT,H        east longitude deg, geodetic latitude deg, height m (required)
///   --utc ISO8601           e.g. 2025-06-15T14:00:00Z (required)
///   --catalog FILE          StarCal CSV, BSC5 or KStars stars.dat (default: defaultCatalogPath)
///   --star ID               observed place of one star (id or name: HR7001, "alp lyr", Vega)
///   --pressure HPA --temperature C [--humidity FRACTION] [--wavelength UM]   refraction
///                           (without --pressure: no refraction; humidity 0.5, wavelength 0.55 um)
///   --dut1 S, --polar-motion XP,YP (arcsec), or --eop FINALS2000A_FILE
///   --field-deg W,H --boresight AZ,EL [--roll DEG]   stars in the field (or --star as boresight)
///   --mag-limit V, --elevation-mask DEG (10), --sun-exclusion DEG (30), --moon-exclusion DEG (10)
///   --count N               sky-wide list length (10), --min-stars N stars needed in a field (1)
///   --json FILE             also write the result as JSON ("-" = to out)
/// Exit codes: 0 ok, 1 internal error, 2 usage error, 3 bad input (file, value, unknown star).
/// Errors go to err, results to out.
int runSkyCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err,
                  const std::string& defaultCatalogPath);

/// The bundled catalogue: sky::resolveCatalogPath("bundled") (an installed tree's own copy, then
/// this source tree), else <source dir>/resources/catalog/bsc5.csv (STARCAL_SKY_DEFAULT_CATALOG of
/// app/sky.cmake), else "resources/catalog/bsc5.csv".
std::string defaultSkyCatalogPath();

}  // namespace starcal::cli
