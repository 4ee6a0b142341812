// SPDX-License-Identifier: GPL-3.0-or-later
#include "sky/catalog.h"
#include "sky/star_names.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <unordered_set>

#include "error.h"
#include "sky/text_fields.h"
#include "units.h"

namespace starcal::sky {

using detail::cols;
using detail::fieldError;
using detail::FieldRef;
using detail::trim;

namespace {

constexpr double kMasToRad = units::kArcsec / 1000.0;

std::string normalizeKey(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    if (c == ' ' || c == '\t') continue;
    out.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  }
  return out;
}

std::ifstream openOrThrow(const std::string& path, const char* what) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path + ": is a directory, expected " + std::string(what));  // was "holds no stars"
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open " + what + " for reading");
  return in;
}

/// dRA/dt from the catalogues' pmRA*cos(Dec). At the poles cos(Dec) -> 0; a star exactly at a
/// pole has no defined RA rate, keep it 0 there.
double raRate(double pmRaCosDecRad, double dec) {
  const double c = std::cos(dec);
  return c > 1e-12 ? pmRaCosDecRad / c : 0.0;
}

std::string padTo(std::string line, std::size_t n) {
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line.size() < n) line.resize(n, ' ');
  return line;
}

bool isBlank(std::string_view s) { return trim(s).empty(); }

double checkedInt(std::string_view raw, const FieldRef& f, const std::string& expected, double lo, double hi) {
  const double v = detail::requireNumber(raw, f, expected);
  if (v != std::floor(v) || v < lo || v > hi) fieldError(f, expected, trim(raw));
  return v;
}

double checkedRange(std::string_view raw, const FieldRef& f, const std::string& expected, double lo, double hiExcl) {
  const double v = detail::requireNumber(raw, f, expected);
  if (!(v >= lo && v < hiExcl)) fieldError(f, expected, trim(raw));
  return v;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// StarCatalog

const CatalogStar* StarCatalog::find(std::string_view idOrName) const {
  const std::string key = normalizeKey(idOrName);
  if (key.empty()) return nullptr;
  for (const auto& s : stars)
    if (normalizeKey(s.id) == key) return &s;
  // Names: exact match first, then the Bayer/Flamsteed tail ("alp lyr" for "3 Alp Lyr").
  for (const auto& s : stars)
    if (!s.name.empty() && normalizeKey(s.name) == key) return &s;
  for (const auto& s : stars) {
    if (s.name.empty()) continue;
    const std::string n = normalizeKey(s.name);
    if (n.size() > key.size() && n.compare(n.size() - key.size(), key.size(), key) == 0 &&
        std::isdigit(static_cast<unsigned char>(n[n.size() - key.size() - 1])))
      return &s;
  }
  // An IAU proper name ("Vega") of a bright star that the catalogue lists by its BSC id.
  const std::string id = idOfProperName(idOrName);
  if (!id.empty())
    for (const auto& s : stars)
      if (normalizeKey(s.id) == normalizeKey(id)) return &s;
  return nullptr;
}

double StarCatalog::faintestMagnitude() const {
  double m = -std::numeric_limits<double>::infinity();
  for (const auto& s : stars) m = std::max(m, s.vmag);
  return m;
}

StarCatalog StarCatalog::brighterThan(double vmax) const {
  StarCatalog out{source, format, {}};
  for (const auto& s : stars)
    if (s.vmag <= vmax) out.stars.push_back(s);
  return out;
}

// ---------------------------------------------------------------------------------------------
// BSC5

StarCatalog readBsc5(std::istream& in, const std::string& src) {
  StarCatalog cat{src, "bsc5", {}};
  std::string raw;
  std::size_t lineNo = 0;
  while (std::getline(in, raw)) {
    ++lineNo;
    if (isBlank(raw)) continue;
    const std::string l = padTo(raw, 197);
    auto F = [&](const char* name, int a, int b) { return FieldRef{src, lineNo, name, a, b}; };

    CatalogStar s;
    const double hr = checkedInt(cols(l, 1, 4), F("HR number", 1, 4), "an integer 1-9110", 1, 9110);
    s.id = "HR" + std::to_string(static_cast<int>(hr));
    std::string name;
    for (const auto part : {trim(cols(l, 5, 7)), trim(cols(l, 8, 11)), trim(cols(l, 12, 14))}) {
      if (part.empty()) continue;
      if (!name.empty()) name += ' ';
      name += part;
    }
    s.name = name;

    const double rah = checkedInt(cols(l, 76, 77), F("RA hours (J2000)", 76, 77), "an integer 0-23", 0, 23);
    const double ram = checkedInt(cols(l, 78, 79), F("RA minutes", 78, 79), "an integer 0-59", 0, 59);
    const double ras = checkedRange(cols(l, 80, 83), F("RA seconds", 80, 83), "a number 0 <= s < 60 (F4.1)", 0, 60);
    const std::string_view sign = cols(l, 84, 84);
    if (sign != "+" && sign != "-") fieldError(F("Dec sign", 84, 84), "'+' or '-'", sign);
    const double ded = checkedInt(cols(l, 85, 86), F("Dec degrees", 85, 86), "an integer 0-90", 0, 90);
    const double dem = checkedInt(cols(l, 87, 88), F("Dec arcminutes", 87, 88), "an integer 0-59", 0, 59);
    const double des = checkedInt(cols(l, 89, 90), F("Dec arcseconds", 89, 90), "an integer 0-59", 0, 59);
    s.ra = (rah + ram / 60.0 + ras / 3600.0) * 15.0 * units::kDeg;
    s.dec = (sign == "-" ? -1.0 : 1.0) * (ded + dem / 60.0 + des / 3600.0) * units::kDeg;
    if (std::abs(s.dec) > 90.0 * units::kDeg + 1e-12)
      fieldError(F("Dec degrees", 85, 90), "a declination within +-90 deg", cols(l, 84, 90));

    s.vmag = detail::requireNumber(cols(l, 103, 107), F("V magnitude", 103, 107), "a magnitude (F5.2)");
    const double pmra =
        detail::numberOr(cols(l, 149, 154), F("pmRA*cos(Dec)", 149, 154), "arcsec/yr (F6.3) or blank", 0.0);
    const double pmde = detail::numberOr(cols(l, 155, 160), F("pmDec", 155, 160), "arcsec/yr (F6.3) or blank", 0.0);
    const double plx = detail::numberOr(cols(l, 162, 166), F("parallax", 162, 166), "arcsec (F5.3) or blank", 0.0);
    s.rv = detail::numberOr(cols(l, 167, 170), F("radial velocity", 167, 170), "km/s (I4) or blank", 0.0);
    s.pmDec = pmde * units::kArcsec;
    s.pmRa = raRate(pmra * units::kArcsec, s.dec);
    s.parallax = std::max(plx, 0.0);  // a negative measured parallax: too small to measure
    cat.stars.push_back(std::move(s));
  }
  if (in.bad()) throw InputError(src + ": read error");
  return cat;
}

StarCatalog readBsc5(const std::string& path) {
  auto in = openOrThrow(path, "the BSC5 catalogue");
  return readBsc5(in, path);
}

// ---------------------------------------------------------------------------------------------
// StarCal CSV

namespace {

const std::vector<std::string> kCsvColumns = {"id",           "ra_deg",       "dec_deg", "pmra_mas_yr",
                                              "pmdec_mas_yr", "parallax_mas", "rv_km_s", "vmag"};

std::vector<std::string_view> splitComma(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (;;) {
    const auto p = s.find(',', start);
    out.push_back(trim(s.substr(start, p == std::string_view::npos ? std::string_view::npos : p - start)));
    if (p == std::string_view::npos) break;
    start = p + 1;
  }
  return out;
}

std::string csvHeader(bool withName) {
  std::string h;
  for (const auto& c : kCsvColumns) h += (h.empty() ? "" : ",") + c;
  if (withName) h += ",name";
  return h;
}

}  // namespace

StarCatalog readStarCsv(std::istream& in, const std::string& src) {
  StarCatalog cat{src, "csv", {}};
  std::string raw;
  std::size_t lineNo = 0;
  bool haveHeader = false;
  std::size_t nCols = 0;
  std::unordered_set<std::string> ids;
  while (std::getline(in, raw)) {
    ++lineNo;
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    const std::string_view line = trim(raw);
    if (line.empty() || line.front() == '#') continue;
    const auto f = splitComma(line);
    if (!haveHeader) {
      const bool ok8 = f.size() == 8, ok9 = f.size() == 9 && f[8] == "name";
      bool match = ok8 || ok9;
      for (std::size_t i = 0; match && i < kCsvColumns.size(); ++i) match = f[i] == kCsvColumns[i];
      if (!match)
        throw InputError(src + ":" + std::to_string(lineNo) + ": header: expected '" + csvHeader(false) +
                         "' (optionally followed by ',name'), got '" + std::string(line) + "'");
      haveHeader = true;
      nCols = f.size();
      continue;
    }
    if (f.size() != nCols)
      throw InputError(src + ":" + std::to_string(lineNo) + ": expected " + std::to_string(nCols) +
                       " comma-separated fields (" + csvHeader(nCols == 9) + "), got " + std::to_string(f.size()));
    auto F = [&](std::size_t i) { return FieldRef{src, lineNo, kCsvColumns[i]}; };
    CatalogStar s;
    if (f[0].empty()) fieldError(F(0), "a non-empty star id", f[0]);
    s.id = std::string(f[0]);
    if (!ids.insert(normalizeKey(s.id)).second) fieldError(F(0), "an id not used on an earlier line", f[0]);
    const double raDeg = checkedRange(f[1], F(1), "a right ascension in degrees, 0 <= ra < 360", 0.0, 360.0);
    const double decDeg = detail::requireNumber(f[2], F(2), "a declination in degrees, -90..90");
    if (decDeg < -90.0 || decDeg > 90.0) fieldError(F(2), "a declination in degrees, -90..90", f[2]);
    const double pmra = detail::numberOr(f[3], F(3), "pmRA*cos(Dec) in mas/yr or empty", 0.0);
    const double pmde = detail::numberOr(f[4], F(4), "pmDec in mas/yr or empty", 0.0);
    const double plx = detail::numberOr(f[5], F(5), "a parallax in mas or empty", 0.0);
    s.rv = detail::numberOr(f[6], F(6), "a radial velocity in km/s or empty", 0.0);
    s.vmag = detail::requireNumber(f[7], F(7), "a V magnitude");
    if (nCols == 9) s.name = std::string(f[8]);
    s.ra = raDeg * units::kDeg;
    s.dec = decDeg * units::kDeg;
    s.pmDec = pmde * kMasToRad;
    s.pmRa = raRate(pmra * kMasToRad, s.dec);
    s.parallax = std::max(plx, 0.0) / 1000.0;  // negative measured parallax: too small to measure
    cat.stars.push_back(std::move(s));
  }
  if (in.bad()) throw InputError(src + ": read error");
  if (!haveHeader)
    throw InputError(src + ": no header line: expected '" + csvHeader(false) + "' before the first star");
  return cat;
}

StarCatalog readStarCsv(const std::string& path) {
  auto in = openOrThrow(path, "the star CSV");
  return readStarCsv(in, path);
}

void writeStarCsv(std::ostream& out, const StarCatalog& catalog, const std::string& headerComment) {
  std::istringstream hc(headerComment);
  std::string l;
  while (std::getline(hc, l)) out << "# " << l << "\n";
  out << csvHeader(true) << "\n";
  char buf[256];
  for (const auto& s : catalog.stars) {
    if (s.id.find(',') != std::string::npos || s.name.find(',') != std::string::npos)
      throw InputError("writeStarCsv: star '" + s.id + "': id and name must not contain commas");
    const double pmraCosDec = s.pmRa * std::cos(s.dec) / kMasToRad;
    std::snprintf(buf, sizeof buf, ",%.9f,%.9f,%.3f,%.3f,%.3f,%.3f,%.2f,", s.ra / units::kDeg, s.dec / units::kDeg,
                  pmraCosDec, s.pmDec / kMasToRad, s.parallax * 1000.0, s.rv, s.vmag);
    out << s.id << buf << s.name << "\n";
  }
}

// ---------------------------------------------------------------------------------------------
// KStars stars.dat

StarCatalog readKstarsStars(std::istream& in, const std::string& src) {
  StarCatalog cat{src, "kstars", {}};
  std::string raw;
  std::size_t lineNo = 0;
  while (std::getline(in, raw)) {
    ++lineNo;
    if (isBlank(raw) || trim(raw).front() == '#') continue;
    const std::string l = padTo(raw, 72);
    auto F = [&](const char* name, int a, int b) { return FieldRef{src, lineNo, name, a, b}; };
    CatalogStar s;
    s.id = "KS" + std::to_string(lineNo);
    const double rah = checkedInt(cols(l, 1, 2), F("RA hours", 1, 2), "an integer 0-23", 0, 23);
    const double ram = checkedInt(cols(l, 3, 4), F("RA minutes", 3, 4), "an integer 0-59", 0, 59);
    // The file has a few "60.00" seconds (rounding carried no further, e.g. kap Cas): accept <= 60.
    const double ras = checkedRange(cols(l, 5, 9), F("RA seconds", 5, 9), "a number 0 <= s <= 60 (ss.ss)", 0, 60.0001);
    const std::string_view sign = cols(l, 11, 11);
    if (sign != "+" && sign != "-") fieldError(F("Dec sign", 11, 11), "'+' or '-'", sign);
    const double ded = checkedInt(cols(l, 12, 13), F("Dec degrees", 12, 13), "an integer 0-90", 0, 90);
    const double dem = checkedInt(cols(l, 14, 15), F("Dec arcminutes", 14, 15), "an integer 0-59", 0, 59);
    const double des =
        checkedRange(cols(l, 16, 19), F("Dec arcseconds", 16, 19), "a number 0 <= s <= 60 (ss.s)", 0, 60.0001);
    s.ra = (rah + ram / 60.0 + ras / 3600.0) * 15.0 * units::kDeg;
    s.dec = (sign == "-" ? -1.0 : 1.0) * (ded + dem / 60.0 + des / 3600.0) * units::kDeg;
    if (std::abs(s.dec) > 90.0 * units::kDeg + 1e-12)
      fieldError(F("Dec degrees", 11, 19), "a declination within +-90 deg", cols(l, 11, 19));
    const double pmra = detail::requireNumber(cols(l, 21, 29), F("pmRA*cos(Dec)", 21, 29), "mas/yr (sNNNNNN.N)");
    const double pmde = detail::requireNumber(cols(l, 30, 38), F("pmDec", 30, 38), "mas/yr (sNNNNNN.N)");
    const double plx = detail::requireNumber(cols(l, 39, 45), F("parallax", 39, 45), "mas (NNNNN.N)");
    s.vmag = detail::requireNumber(cols(l, 47, 51), F("V magnitude", 47, 51), "a magnitude (NN.NN)");
    s.pmDec = pmde * kMasToRad;
    s.pmRa = raRate(pmra * kMasToRad, s.dec);
    s.parallax = std::max(plx, 0.0) / 1000.0;
    if (raw.size() > 72) {
      const auto comma = raw.find(',', 72);
      if (comma != std::string::npos) {
        const std::string_view rest(raw.c_str() + comma + 1);
        const auto c2 = rest.find(',');
        const std::string_view genetive = trim(rest.substr(0, c2));
        const std::string_view longName = c2 == std::string_view::npos ? std::string_view{} : trim(rest.substr(c2 + 1));
        s.name = std::string(longName.empty() ? genetive : longName);
      }
    }
    cat.stars.push_back(std::move(s));
  }
  if (in.bad()) throw InputError(src + ": read error");
  return cat;
}

StarCatalog readKstarsStars(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(path +
                     ": cannot open the KStars catalogue (install the Debian package kstars-data, "
                     "or pass another catalogue)");
  return readKstarsStars(in, path);
}

// ---------------------------------------------------------------------------------------------

StarCatalog readCatalog(const std::string& path) {
  auto in = openOrThrow(path, "the star catalogue");
  std::string raw;
  while (std::getline(in, raw)) {
    const std::string_view t = trim(raw);
    if (t.empty() || t.front() == '#') continue;
    in.clear();
    in.seekg(0);
    if (t.substr(0, 3) == "id,") return readStarCsv(in, path);
    const std::string l = padTo(raw, 20);
    const bool kstars = l[6] == '.' && l[9] == ' ' && (l[10] == '+' || l[10] == '-') && l[17] == '.';
    if (kstars) return readKstarsStars(in, path);
    if (raw.size() >= 90) return readBsc5(in, path);
    throw InputError(path + ":1: unknown catalogue format: expected a StarCal CSV (header '" + csvHeader(false) +
                     "'), a BSC5 fixed-column file or KStars stars.dat");
  }
  throw InputError(path + ": the catalogue file holds no stars");
}

std::string bundledCatalogPath(const std::string& sourceDir) {
  std::string p = sourceDir;
  if (!p.empty() && p.back() != '/') p += '/';
  return p + "resources/catalog/bsc5.csv";
}

StarCatalog loadBundledCatalog(const std::string& path) {
  std::ifstream probe(path);
  if (!probe)
    throw InputError(path +
                     ": bundled star catalogue not found (regenerate it with "
                     "python3 tools/make_bsc5_csv.py bsc5.dat resources/catalog/bsc5.csv, or pass --catalog)");
  return readStarCsv(probe, path);
}

}  // namespace starcal::sky
