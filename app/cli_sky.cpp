// SPDX-License-Identifier: GPL-3.0-or-later
#include "cli_sky.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "cli_exit.h"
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

const char* kUsage =
    "usage: starcal-cli sky --site LON,LAT,H --utc ISO8601 [--catalog FILE] [--star ID]\n"
    "         [--pressure HPA --temperature C [--humidity FRACTION] [--wavelength UM]]\n"
    "         [--dut1 S] [--polar-motion XP,YP] [--eop FINALS2000A_FILE]\n"
    "         [--field-deg W,H (--boresight AZ,EL | --star ID) [--roll DEG] [--min-stars N]]\n"
    "         [--mag-limit V] [--elevation-mask DEG] [--sun-exclusion DEG] [--moon-exclusion DEG]\n"
    "         [--count N] [--json FILE|-]\n"
    "  LON east-positive deg, LAT geodetic deg, H m above the ellipsoid; AZ from north to east, deg.\n"
    "  Without --pressure there is no refraction. Exit: 0 ok, 2 usage error, 3 bad input.\n";

const std::set<std::string> kValueOptions = {
    "--site",      "--utc",        "--catalog",   "--star",           "--pressure",      "--temperature",
    "--humidity",  "--wavelength", "--dut1",      "--polar-motion",   "--eop",           "--field-deg",
    "--boresight", "--roll",       "--mag-limit", "--elevation-mask", "--sun-exclusion", "--moon-exclusion",
    "--count",     "--min-stars",  "--json"};

double parseDouble(const std::string& opt, const std::string& text) {
  const char* b = text.data();
  const char* e = b + text.size();
  if (b != e && *b == '+') ++b;
  double v = 0.0;
  const auto [p, ec] = std::from_chars(b, e, v);
  if (ec != std::errc() || p != e || b == e || !std::isfinite(v))
    throw UsageError(opt + ": expected a number, got '" + text + "'");
  return v;
}

std::vector<double> parseList(const std::string& opt, const std::string& text, std::size_t n, const char* form) {
  std::vector<double> out;
  std::size_t start = 0;
  for (;;) {
    const auto c = text.find(',', start);
    out.push_back(parseDouble(opt, text.substr(start, c == std::string::npos ? std::string::npos : c - start)));
    if (c == std::string::npos) break;
    start = c + 1;
  }
  if (out.size() != n) throw UsageError(opt + ": expected " + form + ", got '" + text + "'");
  return out;
}

std::size_t parseCount(const std::string& opt, const std::string& text) {
  const double v = parseDouble(opt, text);
  if (v < 1 || v > 1e6 || v != std::floor(v))
    throw UsageError(opt + ": expected a whole number >= 1, got '" + text + "'");
  return static_cast<std::size_t>(v);
}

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

int run(const std::vector<std::string>& argsIn, std::ostream& out, std::ostream& err,
        const std::string& defaultCatalog) {
  std::vector<std::string> args = argsIn;
  if (!args.empty() && args.front() == "sky") args.erase(args.begin());
  std::map<std::string, std::string> o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      out << kUsage;
      return 0;
    }
    if (!kValueOptions.count(a)) throw UsageError("unknown option '" + a + "'");
    if (i + 1 >= args.size()) throw UsageError(a + ": missing value");
    if (o.count(a)) throw UsageError(a + ": given twice");
    o[a] = args[++i];
  }
  auto has = [&](const char* k) { return o.count(k) > 0; };
  if (!has("--site")) throw UsageError("--site LON,LAT,H is required");
  if (!has("--utc")) throw UsageError("--utc ISO8601 is required");

  const auto site3 = parseList("--site", o["--site"], 3, "LON,LAT,H (deg, deg, m)");
  Site site{site3[0] * kDeg, site3[1] * kDeg, site3[2]};
  if (std::abs(site3[1]) > 90.0) throw InputError("--site: latitude must be within +-90 deg, got " + f("%g", site3[1]));

  sky::Weather weather;
  if (has("--pressure")) {
    if (!has("--temperature")) throw UsageError("--pressure needs --temperature C (and optionally --humidity)");
    weather.pressureHpa = parseDouble("--pressure", o["--pressure"]);
    weather.temperatureC = parseDouble("--temperature", o["--temperature"]);
    if (has("--humidity")) weather.humidity = parseDouble("--humidity", o["--humidity"]);
    if (has("--wavelength")) weather.wavelengthUm = parseDouble("--wavelength", o["--wavelength"]);
    if (weather.pressureHpa <= 0.0) throw InputError("--pressure: expected 500-1100 hPa (omit it for no refraction)");
  } else if (has("--temperature") || has("--humidity") || has("--wavelength")) {
    throw UsageError("--temperature, --humidity and --wavelength only act with --pressure (refraction)");
  }

  const sky::UtcTime utc = sky::parseUtcIso8601(o["--utc"]);
  sky::EarthOrientation eo;
  std::string eopNote = "UT1-UTC 0 s, polar motion 0 (give --dut1/--polar-motion or --eop)";
  if (has("--eop")) {
    if (has("--dut1") || has("--polar-motion")) throw UsageError("--eop and --dut1/--polar-motion exclude each other");
    const auto table = sky::EopTable::readFinals2000A(o["--eop"]);
    const auto row = table.at(utc.mjd());
    eo = row.eo;
    eopNote = "Bulletin A " + std::string(row.predicted ? "(predicted) " : "") + "UT1-UTC " + f("%.4f", eo.dut1) +
              " s, polar motion " + f("%.4f", eo.xp / units::kArcsec) + ", " + f("%.4f", eo.yp / units::kArcsec) +
              " arcsec";
  } else {
    if (has("--dut1")) eo.dut1 = parseDouble("--dut1", o["--dut1"]);
    if (has("--polar-motion")) {
      const auto pm = parseList("--polar-motion", o["--polar-motion"], 2, "XP,YP (arcsec)");
      eo.xp = pm[0] * units::kArcsec;
      eo.yp = pm[1] * units::kArcsec;
    }
    if (has("--dut1") || has("--polar-motion"))
      eopNote = "UT1-UTC " + f("%.4f", eo.dut1) + " s, polar motion " + f("%.4f", eo.xp / units::kArcsec) + ", " +
                f("%.4f", eo.yp / units::kArcsec) + " arcsec";
  }

  sky::VisibilityLimits lim;
  if (has("--elevation-mask")) lim.elevationMask = parseDouble("--elevation-mask", o["--elevation-mask"]) * kDeg;
  if (has("--sun-exclusion")) lim.sunExclusion = parseDouble("--sun-exclusion", o["--sun-exclusion"]) * kDeg;
  if (has("--moon-exclusion")) lim.moonExclusion = parseDouble("--moon-exclusion", o["--moon-exclusion"]) * kDeg;

  const bool fieldMode = has("--field-deg");
  if (has("--boresight") && !fieldMode) throw UsageError("--boresight needs --field-deg W,H");
  if (has("--roll") && !fieldMode) throw UsageError("--roll needs --field-deg W,H");
  if (has("--min-stars") && !fieldMode) throw UsageError("--min-stars needs --field-deg W,H");
  if (fieldMode && !has("--boresight") && !has("--star"))
    throw UsageError("--field-deg needs --boresight AZ,EL or --star ID (the field centred on the star)");
  if (fieldMode && has("--boresight") && has("--star"))
    throw UsageError("give either --boresight or --star as the field's centre, not both");
  std::optional<std::vector<double>> fieldDeg, boreDeg;
  if (fieldMode) fieldDeg = parseList("--field-deg", o["--field-deg"], 2, "W,H (deg)");
  if (has("--boresight")) boreDeg = parseList("--boresight", o["--boresight"], 2, "AZ,EL (deg)");
  const double rollDeg = has("--roll") ? parseDouble("--roll", o["--roll"]) : 0.0;
  const std::size_t count = has("--count") ? parseCount("--count", o["--count"]) : 10;
  const std::size_t minStars = has("--min-stars") ? parseCount("--min-stars", o["--min-stars"]) : 1;
  const bool haveMagLimit = has("--mag-limit");
  const double magLimit = haveMagLimit ? parseDouble("--mag-limit", o["--mag-limit"]) : 0.0;

  // Inputs parsed: from here on, problems are bad input (exit 3).
  const std::string catPath = has("--catalog") ? o["--catalog"] : defaultCatalog;
  const sky::StarCatalog cat = has("--catalog") ? sky::readCatalog(catPath) : sky::loadBundledCatalog(catPath);
  lim.magnitudeLimit = haveMagLimit ? magLimit : cat.faintestMagnitude();
  const sky::ObservingContext ctx(utc, site, eo, weather);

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

  const sky::CatalogStar* star = nullptr;
  if (has("--star")) {
    star = cat.find(o["--star"]);
    if (!star)
      throw InputError("--star: no star '" + o["--star"] + "' in " + cat.source + " (ids look like " +
                       (cat.stars.empty() ? std::string("HR7001") : cat.stars.front().id) + ")");
  }

  if (!fieldMode && star) {
    const sky::ObservedPlace p = ctx.observe(*star);
    out << star->id << (star->name.empty() ? "" : " (" + star->name + ")") << " V " << f("%.2f", star->vmag) << ":\n"
        << "  azimuth   " << f("%.6f", deg(p.azimuth)) << " deg\n"
        << "  elevation " << f("%.6f", deg(p.elevation)) << " deg" << (ctx.refraction() ? " (refracted)" : "")
        << "\n  enu       " << f("%.9f", p.enu.x()) << " " << f("%.9f", p.enu.y()) << " " << f("%.9f", p.enu.z())
        << "\n";
    if (p.elevation < 0.0) out << "  (below the horizon)\n";
    j["star"] = star->id;
    j["name"] = star->name;
    j["vmag"] = star->vmag;
    j["azimuth_deg"] = deg(p.azimuth);
    j["elevation_deg"] = deg(p.elevation);
    j["enu"] = vec(p.enu);
  } else if (fieldMode) {
    sky::SensorField field{(*fieldDeg)[0] * kDeg, (*fieldDeg)[1] * kDeg};
    double az = 0.0, el = 0.0;
    if (boreDeg) {
      az = (*boreDeg)[0] * kDeg;
      el = (*boreDeg)[1] * kDeg;
      if (std::abs((*boreDeg)[1]) > 90.0) throw InputError("--boresight: elevation must be within +-90 deg");
    } else {
      sky::azElFromEnu(ctx.observe(*star).enu, az, el);
    }
    const Mat3 C_n_s = sky::boresightAttitude(az, el, rollDeg * kDeg);
    const sky::SkyQueryResult r = sky::starsInField(ctx, cat, C_n_s, field, lim, minStars);
    out << r.message << "\n";
    for (const auto& v : r.stars) printStarRow(out, v, true);
    if (!r.ok) out << "suggestion: " << r.suggestion << "\n";
    j["field_deg"] = json::array({(*fieldDeg)[0], (*fieldDeg)[1]});
    j["boresight_deg"] = json::array({deg(az), deg(el)});
    j["roll_deg"] = rollDeg;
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
  } else {
    const sky::SkyQueryResult all = sky::visibleStars(ctx, cat, lim);
    const sky::SkyQueryResult r = sky::brightest(all, count);
    out << all.message << "; the " << r.stars.size() << " brightest:\n";
    for (const auto& v : r.stars) printStarRow(out, v, false);
    j["visible_count"] = all.stars.size();
    j["message"] = all.message;
    j["stars"] = json::array();
    for (const auto& v : r.stars) j["stars"].push_back(starJson(v, false));
  }
  if (has("--json")) writeJson(o["--json"], j, out);
  return 0;
}

}  // namespace

int runSkyCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err,
                  const std::string& defaultCatalogPath) {
  return runMappedTo([&err](const std::string& s) { err << s; }, "starcal-cli sky", kUsage,
                     [&] { return run(args, out, err, defaultCatalogPath); });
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
