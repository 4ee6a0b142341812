// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file cli_sky_options.h
/// The options of `starcal-cli sky`, declared once (OptionSpec, cli_args.h) like the other
/// commands' (cli_options.h, which lists this one too); a header of its own so the sky library
/// (app/sky.cmake) needs neither Qt nor the live link. Every range the scenario also has (site,
/// field, magnitude limit, refraction, Earth orientation, visibility limits) is the scenario's
/// declared range (Scenario::schema(), core/scenario.cpp), read from there: the two cannot drift
/// apart. The UTC is parsed by the scenario's parser (sky::parseUtcIso8601, years 1960 to 2199).
/// A physical value out of its range is bad input (exit 3), as before the declaration; a
/// non-number or a wrong shape is a usage error (exit 2).
#include <stdexcept>
#include <string>

#include "cli_args.h"
#include "options.h"
#include "scenario.h"
#include "sky/observe.h"
#include "sky/visibility.h"
#include "units.h"

namespace starcal::cli {

/// The declared range of scenario key (its JSON unit: deg, m, hPa, ...) as a part labelled label.
inline OptionSpec scenarioRange(const std::string& key, std::string label) {
  for (const auto& f : Scenario::schema().fields())
    if (f.key == key)
      return part(std::move(label), f.unit.name, f.range.lo, f.range.hi, f.range.loOpen, f.range.hiOpen);
  throw std::logic_error("sky options: no scenario key " + key);
}
/// A number option with the range of scenario key.
inline OptionSpec scenarioRangeOpt(std::string name, std::string metavar, const std::string& key, std::string label,
                                   std::string dflt, std::string help) {
  OptionSpec o = scenarioRange(key, std::move(label));
  o.name = std::move(name);
  o.metavar = std::move(metavar);
  o.dflt = std::move(dflt);
  o.help = std::move(help);
  return rangeIsBadInput(std::move(o));
}

inline CommandSpec skyCommand() {
  const sky::VisibilityLimits lim;
  const sky::Weather wx;
  const double deg = units::kDeg;
  return {
      "sky", "observed star places, Sun and Moon, and the stars in a sensor's field",
      "usage: starcal-cli sky --site LON,LAT,H --utc ISO8601 [options]\n"
      "  LON east-positive deg, LAT geodetic deg, H m above the ellipsoid; AZ from north to east, deg.\n"
      "  A field: --field-deg W,H with --boresight AZ,EL or --star ID; refraction: --pressure and --temperature.\n"
      "  Exit: 0 ok, 2 usage error, 3 bad input (a file, a value out of its range, an unknown star).",
      OptionSpecs{
          rangeIsBadInput(
              realsOpt("--site", "LON,LAT,H",
                       {scenarioRange("site.lon_deg", "a longitude"), scenarioRange("site.lat_deg", "a latitude"),
                        scenarioRange("site.height_m", "a height")},
                       "", "the observer (required)")),
          textOpt("--utc", "ISO8601", "UTC, e.g. 2025-06-15T14:00:00Z, years 1960 to 2199 (required)"),
          textOpt("--catalog", "FILE", "StarCal CSV, BSC5 or KStars stars.dat", "the bundled V <= 6.5 catalogue"),
          textOpt("--star", "ID", "one star's observed place (HR7001, \"alp lyr\", Vega); with --field-deg the centre"),
          scenarioRangeOpt("--pressure", "HPA", "sky.pressure_hpa", "a pressure", "",
                           "air pressure: refraction (without it, none)"),
          scenarioRangeOpt("--temperature", "C", "sky.temperature_c", "a temperature", "",
                           "air temperature (with --pressure)"),
          scenarioRangeOpt("--humidity", "FRACTION", "sky.humidity", "a relative humidity",
                           OptionSpec::num(wx.humidity), "relative humidity (with --pressure)"),
          scenarioRangeOpt("--wavelength", "UM", "sky.wavelength_um", "a wavelength", OptionSpec::num(wx.wavelengthUm),
                           "effective wavelength (with --pressure)"),
          scenarioRangeOpt("--dut1", "S", "sky.ut1_utc_s", "UT1-UTC", "0", "UT1-UTC"),
          rangeIsBadInput(
              realsOpt("--polar-motion", "XP,YP",
                       {scenarioRange("sky.polar_motion_arcsec", "xp"), scenarioRange("sky.polar_motion_arcsec", "yp")},
                       "0,0", "polar motion", "XP,YP (arcsec)")),
          textOpt("--eop", "FINALS2000A_FILE", "UT1-UTC and polar motion from an IERS file (not with --dut1)"),
          rangeIsBadInput(realsOpt(
              "--field-deg", "W,H",
              {scenarioRange("star_sensor.field_deg", "a width"), scenarioRange("star_sensor.field_deg", "a height")},
              "", "the stars in a sensor field of W x H deg", "W,H (deg)")),
          rangeIsBadInput(realsOpt("--boresight", "AZ,EL",
                                   {part("an azimuth", "deg", -360, 360), part("an elevation", "deg", -90, 90)}, "",
                                   "the field's centre (with --field-deg)", "AZ,EL (deg)")),
          rangeIsBadInput(realOpt("--roll", "DEG", "deg", -360, 360, "0", "the field's roll about the boresight")),
          intOpt("--min-stars", "N", 1, 1e6, "1", "stars needed in the field"),
          scenarioRangeOpt("--mag-limit", "V", "star_sensor.magnitude_limit", "a V magnitude",
                           "the catalogue's faintest", "faintest star"),
          scenarioRangeOpt("--elevation-mask", "DEG", "sky.elevation_mask_deg", "an elevation",
                           OptionSpec::num(lim.elevationMask / deg), "lowest observed elevation"),
          scenarioRangeOpt("--sun-exclusion", "DEG", "sky.sun_exclusion_deg", "an angle",
                           OptionSpec::num(lim.sunExclusion / deg), "least star-Sun angle"),
          scenarioRangeOpt("--moon-exclusion", "DEG", "sky.moon_exclusion_deg", "an angle",
                           OptionSpec::num(lim.moonExclusion / deg), "least star-Moon angle"),
          intOpt("--count", "N", 1, 1e6, "10", "length of the sky-wide list (brightest first)"),
          textOpt("--json", "FILE", "also write the result as JSON (- = standard output)")}};
}

}  // namespace starcal::cli
