// SPDX-License-Identifier: GPL-3.0-or-later
#include "sky/eop.h"

#include <erfa.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <tuple>

#include "error.h"
#include "sky/text_fields.h"
#include "units.h"

namespace starcal::sky {

using detail::cols;
using detail::fieldError;
using detail::FieldRef;
using detail::trim;

namespace {

/// TAI-UTC (s) at the UTC date mjd (ERFA's leap-second table; beyond its end the last value).
double taiMinusUtc(double mjd) {
  int y = 0, m = 0, d = 0;
  double fd = 0.0;
  if (eraJd2cal(2400000.5, mjd, &y, &m, &d, &fd) != 0) return 0.0;
  double dat = 0.0;
  eraDat(y, m, d, fd, &dat);  // +1 "dubious year" is fine here: the table's last value holds
  return dat;
}

std::string mjdText(double mjd) {
  int y = 0, m = 0, d = 0;
  double fd = 0.0;
  char buf[64];
  if (eraJd2cal(2400000.5, mjd, &y, &m, &d, &fd) == 0)
    std::snprintf(buf, sizeof buf, "MJD %.3f (%04d-%02d-%02d)", mjd, y, m, d);
  else
    std::snprintf(buf, sizeof buf, "MJD %.3f", mjd);
  return buf;
}

}  // namespace

EopTable EopTable::parseFinals2000A(std::istream& in, const std::string& src) {
  EopTable t;
  t.source_ = src;
  std::string raw;
  std::size_t lineNo = 0;
  while (std::getline(in, raw)) {
    ++lineNo;
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    if (trim(raw).empty()) continue;
    std::string l = raw;
    if (l.size() < 78) l.resize(78, ' ');
    auto F = [&](const char* name, int a, int b) { return FieldRef{src, lineNo, name, a, b}; };

    const double mjd = detail::requireNumber(cols(l, 8, 15), F("MJD", 8, 15), "a Modified Julian Date (F8.2)");
    // Cross-check the calendar date against the MJD: catches a shifted column layout.
    const double yy = detail::requireNumber(cols(l, 1, 2), F("year", 1, 2), "a two-digit year");
    const double mo = detail::requireNumber(cols(l, 3, 4), F("month", 3, 4), "a month 1-12");
    const double dd = detail::requireNumber(cols(l, 5, 6), F("day", 5, 6), "a day 1-31");
    {
      const int year = static_cast<int>(yy) + (mjd <= 51543.0 ? 1900 : 2000);
      double d1 = 0.0, d2 = 0.0;
      if (eraCal2jd(year, static_cast<int>(mo), static_cast<int>(dd), &d1, &d2) != 0 ||
          std::abs(d2 - std::floor(mjd)) > 0.5)
        fieldError(F("MJD", 8, 15), "the MJD of the date in columns 1-6", cols(l, 1, 15));
    }
    const std::string_view xs = cols(l, 19, 27), ys = cols(l, 38, 46), us = cols(l, 59, 68);
    if (trim(xs).empty() || trim(ys).empty() || trim(us).empty()) continue;  // beyond the predictions
    const double x = detail::requireNumber(xs, F("Bulletin A PM-x", 19, 27), "arcsec (F9.6)");
    const double y = detail::requireNumber(ys, F("Bulletin A PM-y", 38, 46), "arcsec (F9.6)");
    const double u = detail::requireNumber(us, F("Bulletin A UT1-UTC", 59, 68), "seconds (F10.7)");
    if (std::abs(u) > 0.9 + 1e-9) fieldError(F("Bulletin A UT1-UTC", 59, 68), "|UT1-UTC| <= 0.9 s", us);
    if (std::abs(x) > 2.0 || std::abs(y) > 2.0)
      fieldError(F(std::abs(x) > 2.0 ? "Bulletin A PM-x" : "Bulletin A PM-y", std::abs(x) > 2.0 ? 19 : 38,
                   std::abs(x) > 2.0 ? 27 : 46),
                 "polar motion within +-2 arcsec", std::abs(x) > 2.0 ? xs : ys);
    const std::string_view fp = cols(l, 17, 17), fu = cols(l, 58, 58);
    for (const auto& [flag, name, c] : {std::tuple{fp, "polar motion flag", 17}, std::tuple{fu, "UT1-UTC flag", 58}})
      if (flag != "I" && flag != "P" && flag != " ") fieldError(F(name, c, c), "'I', 'P' or blank", flag);
    if (!t.rows_.empty() && mjd <= t.rows_.back().mjd)
      fieldError(F("MJD", 8, 15), "an MJD after the previous row's " + mjdText(t.rows_.back().mjd), cols(l, 8, 15));
    EopRow r;
    r.mjd = mjd;
    r.eo.dut1 = u;
    r.eo.xp = x * units::kArcsec;
    r.eo.yp = y * units::kArcsec;
    r.predicted = fp == "P" || fu == "P";
    t.rows_.push_back(r);
  }
  if (in.bad()) throw InputError(src + ": read error");
  if (t.rows_.empty())
    throw InputError(src +
                     ": no rows with Bulletin A polar motion and UT1-UTC (expected the IERS finals2000A "
                     "fixed-column format)");
  return t;
}

EopTable EopTable::readFinals2000A(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the IERS Bulletin A (finals2000A) file for reading");
  return parseFinals2000A(in, path);
}

EopRow EopTable::at(double mjd) const {
  if (!(mjd >= firstMjd() && mjd <= lastMjd()))
    throw InputError(source_ + ": " + mjdText(mjd) + " is outside the Bulletin A table, which covers " +
                     mjdText(firstMjd()) + " to " + mjdText(lastMjd()) +
                     ": load a newer file or give UT1-UTC and polar motion by hand");
  auto hi = std::lower_bound(rows_.begin(), rows_.end(), mjd, [](const EopRow& r, double v) { return r.mjd < v; });
  if (hi->mjd == mjd) return *hi;
  auto lo = hi - 1;
  if (hi->mjd - lo->mjd > 5.0)
    throw InputError(source_ + ": " + mjdText(mjd) + " falls in a gap of the Bulletin A table (" + mjdText(lo->mjd) +
                     " to " + mjdText(hi->mjd) + "): expected daily rows");
  const double f = (mjd - lo->mjd) / (hi->mjd - lo->mjd);
  auto lerp = [f](double a, double b) { return a + f * (b - a); };
  EopRow r;
  r.mjd = mjd;
  r.predicted = lo->predicted || hi->predicted;
  r.eo.xp = lerp(lo->eo.xp, hi->eo.xp);
  r.eo.yp = lerp(lo->eo.yp, hi->eo.yp);
  const double ut1taiLo = lo->eo.dut1 - taiMinusUtc(lo->mjd);
  const double ut1taiHi = hi->eo.dut1 - taiMinusUtc(hi->mjd);
  r.eo.dut1 = lerp(ut1taiLo, ut1taiHi) + taiMinusUtc(mjd);
  return r;
}

}  // namespace starcal::sky
