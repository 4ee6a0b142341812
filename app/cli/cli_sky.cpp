// SPDX-License-Identifier: GPL-3.0-or-later
#include "cli_sky.h"

#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "cli_exit.h"
#include "cli_sky_options.h"
#include "error.h"
#include "json_util.h"
#include "sky/catalog.h"
#include "sky/catalog_source.h"
#include "sky/eop.h"
#include "sky/observe.h"
#include "sky/visibility.h"
#include "units.h"

namespace starcal::cli {

namespace {

using nlohmann::json;
using starcal::units::kDeg;
namespace sky = starcal::sky;

using starcal::cli::UsageError;  // cli_args.h: the one usage error, mapped to exit 2 by cli_exit.h

std::string f(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

json vec(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

double deg(double rad) { return rad / kDeg; }

json starJson(const sky::VisibleStar& v, bool withSensor) {
  json j = {{"star", v.id},
            {"name", v.name},
            {"vmag", v.vmag},
            {"azimuth_deg", deg(v.azimuth)},
            {"elevation_deg", deg(v.elevation)},
            {"enu", vec(v.enu)},
            {"sun_angle_deg", deg(v.sunAngle)},
            {"moon_angle_deg", deg(v.moonAngle)}};
  if (withSensor) j["sensor"] = vec(v.sensor);
  return j;
}

void printStarRow(std::ostream& out, const sky::VisibleStar& v, bool withSensor) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "  %-9s %-14s V %5.2f  az %9.4f  el %8.4f deg", v.id.c_str(),
                v.name.substr(0, 14).c_str(), v.vmag, deg(v.azimuth), deg(v.elevation));
  out << buf;
  if (withSensor) {
    std::snprintf(buf, sizeof buf, "  x/z %+8.5f y/z %+8.5f", v.sensor.x() / v.sensor.z(), v.sensor.y() / v.sensor.z());
    out << buf;
  }
  out << "\n";
}

void writeJson(const std::string& path, const json& j, std::ostream& out) {
  if (path == "-")
    out << j.dump(2) << "\n";
  else
    jsonu::writeFileAtomic(path, j.dump(2) + "\n");
}

/// The Earth orientation of the query and how it was given (the first line of the output).
struct EarthOrientationInput {
  sky::EarthOrientation eo;
  std::string note = "UT1-UTC 0 s, polar motion 0 (give --dut1/--polar-motion or --eop)";
};

/// The field of view asked for (--field-deg and its centre), checked against each other.
struct FieldRequest {
  bool on = false;  ///< --field-deg: stars in the field, else the sky's brightest
  std::optional<std::vector<double>> fieldDeg, boreDeg;
  double rollDeg = 0.0;
};

/// --pressure with --temperature (and --humidity, --wavelength): refraction.
sky::Weather weatherOf(const Args& a) {
  sky::Weather weather;
  if (a.has("--pressure")) {
    if (!a.has("--temperature")) throw UsageError("--pressure needs --temperature C (and optionally --humidity)");
    weather.pressureHpa = a.real("--pressure", weather.pressureHpa);
    weather.temperatureC = a.real("--temperature", weather.temperatureC);
    weather.humidity = a.real("--humidity", weather.humidity);
    weather.wavelengthUm = a.real("--wavelength", weather.wavelengthUm);
  } else if (a.has("--temperature") || a.has("--humidity") || a.has("--wavelength")) {
    throw UsageError("--temperature, --humidity and --wavelength only act with --pressure (refraction)");
  }
  return weather;
}

/// --eop (the Bulletin A row of utc), or --dut1 and --polar-motion, or zeros.
EarthOrientationInput earthOrientationOf(const Args& a, const sky::UtcTime& utc) {
  EarthOrientationInput e;
  sky::EarthOrientation& eo = e.eo;
  if (a.has("--eop")) {
    if (a.has("--dut1") || a.has("--polar-motion"))
      throw UsageError("--eop and --dut1/--polar-motion exclude each other");
    const auto table = sky::EopTable::readFinals2000A(a.get("--eop"));
    const auto row = table.at(utc.mjd());
    eo = row.eo;
    e.note = "Bulletin A " + std::string(row.predicted ? "(predicted) " : "") + "UT1-UTC " + f("%.4f", eo.dut1) +
             " s, polar motion " + f("%.4f", eo.xp / units::kArcsec) + ", " + f("%.4f", eo.yp / units::kArcsec) +
             " arcsec";
    return e;
  }
  eo.dut1 = a.real("--dut1", eo.dut1);
  if (a.has("--polar-motion")) {
    const auto pm = a.reals("--polar-motion");
    eo.xp = pm[0] * units::kArcsec;
    eo.yp = pm[1] * units::kArcsec;
  }
  if (a.has("--dut1") || a.has("--polar-motion"))
    e.note = "UT1-UTC " + f("%.4f", eo.dut1) + " s, polar motion " + f("%.4f", eo.xp / units::kArcsec) + ", " +
             f("%.4f", eo.yp / units::kArcsec) + " arcsec";
  return e;
}

/// The elevation mask and the Sun and Moon exclusions given (the magnitude limit comes later,
/// from the catalogue).
sky::VisibilityLimits limitsOf(const Args& a) {
  sky::VisibilityLimits lim;
  if (a.has("--elevation-mask")) lim.elevationMask = a.real("--elevation-mask", 0.0) * kDeg;
  if (a.has("--sun-exclusion")) lim.sunExclusion = a.real("--sun-exclusion", 0.0) * kDeg;
  if (a.has("--moon-exclusion")) lim.moonExclusion = a.real("--moon-exclusion", 0.0) * kDeg;
  return lim;
}

FieldRequest fieldOf(const Args& a) {
  FieldRequest r;
  r.on = a.has("--field-deg");
  if (a.has("--boresight") && !r.on) throw UsageError("--boresight needs --field-deg W,H");
  if (a.has("--roll") && !r.on) throw UsageError("--roll needs --field-deg W,H");
  if (a.has("--min-stars") && !r.on) throw UsageError("--min-stars needs --field-deg W,H");
  if (r.on && !a.has("--boresight") && !a.has("--star"))
    throw UsageError("--field-deg needs --boresight AZ,EL or --star ID (the field centred on the star)");
  if (r.on && a.has("--boresight") && a.has("--star"))
    throw UsageError("give either --boresight or --star as the field's centre, not both");
  if (r.on) r.fieldDeg = a.reals("--field-deg");
  if (a.has("--boresight")) r.boreDeg = a.reals("--boresight");
  r.rollDeg = a.real("--roll", 0.0);
  return r;
}

/// The first lines: the time, the site, refraction and Earth orientation, the catalogue, the
/// Sun and the Moon; the context's warning on err.
void printContext(std::ostream& out, std::ostream& err, const sky::ObservingContext& ctx, const sky::UtcTime& utc,
                  const std::vector<double>& site3, const sky::Weather& weather, const std::string& eopNote,
                  const sky::StarCatalog& cat) {
  double sunAz = 0, sunEl = 0, moonAz = 0, moonEl = 0;
  sky::azElFromEnu(ctx.sunEnu(), sunAz, sunEl);
  sky::azElFromEnu(ctx.moonEnu(), moonAz, moonEl);
  const std::string refrNote =
      ctx.refraction() ? "refraction " + f("%.1f", weather.pressureHpa) + " hPa, " + f("%.1f", weather.temperatureC) +
                             " C, RH " + f("%.2f", weather.humidity) + ", " + f("%.2f", weather.wavelengthUm) + " um"
                       : std::string("no refraction");
  out << "UTC " << sky::formatUtcIso8601(utc) << ", site " << f("%.6f", site3[0]) << " E " << f("%.6f", site3[1])
      << " N " << f("%.1f", site3[2]) << " m; " << refrNote << "; " << eopNote << "\n";
  out << "catalogue " << cat.source << " (" << cat.format << ", " << cat.size() << " stars)\n";
  out << "Sun  az " << f("%8.3f", deg(sunAz)) << " el " << f("%7.3f", deg(sunEl)) << " deg; Moon az "
      << f("%8.3f", deg(moonAz)) << " el " << f("%7.3f", deg(moonEl)) << " deg\n";
  if (!ctx.warning().empty()) err << "warning: " << ctx.warning() << "\n";
}

/// The JSON's context: time, site, refraction and weather, catalogue, UT1-UTC, Sun and Moon.
json contextJson(const sky::ObservingContext& ctx, const sky::UtcTime& utc, const std::vector<double>& site3,
                 const sky::Weather& weather, const sky::EarthOrientation& eo, const sky::StarCatalog& cat) {
  json j = {{"utc", sky::formatUtcIso8601(utc)},
            {"site", {{"lon_deg", site3[0]}, {"lat_deg", site3[1]}, {"height_m", site3[2]}}},
            {"refraction", ctx.refraction()},
            {"catalog", cat.source},
            {"ut1_utc_s", eo.dut1},
            {"sun_enu", vec(ctx.sunEnu())},
            {"moon_enu", vec(ctx.moonEnu())}};
  if (ctx.refraction())
    j["weather"] = {{"pressure_hpa", weather.pressureHpa},
                    {"temperature_c", weather.temperatureC},
                    {"humidity", weather.humidity},
                    {"wavelength_um", weather.wavelengthUm}};
  if (!ctx.warning().empty()) j["warning"] = ctx.warning();
  return j;
}

/// --star ID in the catalogue (null without --star).
const sky::CatalogStar* starOf(const Args& a, const sky::StarCatalog& cat) {
  if (!a.has("--star")) return nullptr;
  const sky::CatalogStar* star = cat.find(a.get("--star"));
  if (!star)
    throw InputError("--star: no star '" + a.get("--star") + "' in " + cat.source + " (ids look like " +
                     (cat.stars.empty() ? std::string("HR7001") : cat.stars.front().id) + ")");
  return star;
}

/// One star's observed place.
void observeStar(std::ostream& out, json& j, const sky::ObservingContext& ctx, const sky::CatalogStar& star) {
  const sky::ObservedPlace p = ctx.observe(star);
  out << star.id << (star.name.empty() ? "" : " (" + star.name + ")") << " V " << f("%.2f", star.vmag) << ":\n"
      << "  azimuth   " << f("%.6f", deg(p.azimuth)) << " deg\n"
      << "  elevation " << f("%.6f", deg(p.elevation)) << " deg" << (ctx.refraction() ? " (refracted)" : "")
      << "\n  enu       " << f("%.9f", p.enu.x()) << " " << f("%.9f", p.enu.y()) << " " << f("%.9f", p.enu.z()) << "\n";
  if (p.elevation < 0.0) out << "  (below the horizon)\n";
  j["star"] = star.id;
  j["name"] = star.name;
  j["vmag"] = star.vmag;
  j["azimuth_deg"] = deg(p.azimuth);
  j["elevation_deg"] = deg(p.elevation);
  j["enu"] = vec(p.enu);
}

/// The stars in the field at the boresight (or centred on star), at least minStars of them.
void starsInField(std::ostream& out, json& j, const sky::ObservingContext& ctx, const sky::StarCatalog& cat,
                  const FieldRequest& fr, const sky::CatalogStar* star, const sky::VisibilityLimits& lim,
                  std::size_t minStars) {
  sky::SensorField field{(*fr.fieldDeg)[0] * kDeg, (*fr.fieldDeg)[1] * kDeg};
  double az = 0.0, el = 0.0;
  if (fr.boreDeg) {
    az = (*fr.boreDeg)[0] * kDeg;
    el = (*fr.boreDeg)[1] * kDeg;
  } else {
    sky::azElFromEnu(ctx.observe(*star).enu, az, el);
  }
  const Mat3 C_n_s = sky::boresightAttitude(az, el, fr.rollDeg * kDeg);
  const sky::SkyQueryResult r = sky::starsInField(ctx, cat, C_n_s, field, lim, minStars);
  out << r.message << "\n";
  for (const auto& v : r.stars) printStarRow(out, v, true);
  if (!r.ok) out << "suggestion: " << r.suggestion << "\n";
  j["field_deg"] = json::array({(*fr.fieldDeg)[0], (*fr.fieldDeg)[1]});
  j["boresight_deg"] = json::array({deg(az), deg(el)});
  j["roll_deg"] = fr.rollDeg;
  j["C_n_s"] =
      json::array({vec(C_n_s.row(0).transpose()), vec(C_n_s.row(1).transpose()), vec(C_n_s.row(2).transpose())});
  if (star) j["star"] = star->id;
  j["magnitude_limit"] = lim.magnitudeLimit;
  j["ok"] = r.ok;
  j["needed"] = r.needed;
  j["expected_in_field"] = r.expectedInField;
  j["message"] = r.message;
  j["suggestion"] = r.suggestion;
  j["stars"] = json::array();
  for (const auto& v : r.stars) j["stars"].push_back(starJson(v, true));
}

/// The count brightest of the stars visible in the whole sky.
void brightestStars(std::ostream& out, json& j, const sky::ObservingContext& ctx, const sky::StarCatalog& cat,
                    const sky::VisibilityLimits& lim, std::size_t count) {
  const sky::SkyQueryResult all = sky::visibleStars(ctx, cat, lim);
  const sky::SkyQueryResult r = sky::brightest(all, count);
  out << all.message << "; the " << r.stars.size() << " brightest:\n";
  for (const auto& v : r.stars) printStarRow(out, v, false);
  j["visible_count"] = all.stars.size();
  j["message"] = all.message;
  j["stars"] = json::array();
  for (const auto& v : r.stars) j["stars"].push_back(starJson(v, false));
}

int run(const std::vector<std::string>& argsIn, std::ostream& out, std::ostream& err,
        const std::string& defaultCatalog) {
  std::vector<std::string> args = argsIn;
  if (!args.empty() && args.front() == "sky") args.erase(args.begin());
  for (auto& x : args)
    if (x == "-h") x = "--help";
  // The declared options (cli_sky_options.h): their kinds, shapes and ranges are checked here.
  const Args a = argsFor(skyCommand(), args);
  if (!a.positional().empty()) throw UsageError("unexpected argument '" + a.positional().front() + "'");
  if (!a.has("--site")) throw UsageError("--site LON,LAT,H is required");
  if (!a.has("--utc")) throw UsageError("--utc ISO8601 is required");

  const auto site3 = a.reals("--site");
  Site site{site3[0] * kDeg, site3[1] * kDeg, site3[2]};
  const sky::Weather weather = weatherOf(a);
  const sky::UtcTime utc = sky::parseUtcIso8601(a.get("--utc"));
  const EarthOrientationInput eo = earthOrientationOf(a, utc);
  sky::VisibilityLimits lim = limitsOf(a);
  const FieldRequest field = fieldOf(a);
  const auto count = static_cast<std::size_t>(a.integer("--count", 10));
  const auto minStars = static_cast<std::size_t>(a.integer("--min-stars", 1));
  const bool haveMagLimit = a.has("--mag-limit");
  const double magLimit = a.real("--mag-limit", 0.0);

  // Inputs parsed: from here on, problems are bad input (exit 3).
  const std::string catPath = a.has("--catalog") ? a.get("--catalog") : defaultCatalog;
  const sky::StarCatalog cat = a.has("--catalog") ? sky::readCatalog(catPath) : sky::loadBundledCatalog(catPath);
  lim.magnitudeLimit = haveMagLimit ? magLimit : cat.faintestMagnitude();
  const sky::ObservingContext ctx(utc, site, eo.eo, weather);
  printContext(out, err, ctx, utc, site3, weather, eo.note, cat);
  json j = contextJson(ctx, utc, site3, weather, eo.eo, cat);

  const sky::CatalogStar* star = starOf(a, cat);
  if (!field.on && star)
    observeStar(out, j, ctx, *star);
  else if (field.on)
    starsInField(out, j, ctx, cat, field, star, lim, minStars);
  else
    brightestStars(out, j, ctx, cat, lim, count);
  if (a.has("--json")) writeJson(a.get("--json"), j, out);
  return 0;
}

}  // namespace

int runSkyCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err,
                  const std::string& defaultCatalogPath) {
  static const std::string usage =
      skyCommand().usage + "\nstarcal-cli sky --help: every option, its unit, range and default\n";
  return runMappedTo([&err](const std::string& s) { err << s; }, "starcal-cli sky", usage.c_str(),
                     [&] {
                       try {
                         return run(args, out, err, defaultCatalogPath);
                       } catch (const HelpRequested& h) {  // the generated --help, to out
                         out << h.text;
                         return static_cast<int>(kExitOk);
                       }
                     });
}

std::string defaultSkyCatalogPath() {
  // The scenarios' "bundled" catalogue: an installed tree's own copy first (sky::resolveCatalogPath).
  try {
    return sky::resolveCatalogPath(starcal::kBundledCatalog);
  } catch (const InputError&) {
  }
#ifdef STARCAL_SKY_DEFAULT_CATALOG
  return STARCAL_SKY_DEFAULT_CATALOG;
#else
  return "resources/catalog/bsc5.csv";
#endif
}

}  // namespace starcal::cli
