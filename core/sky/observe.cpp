// SPDX-License-Identifier: GPL-3.0-or-later
#include "sky/observe.h"

#include <erfa.h>
#include <erfam.h>

#include <charconv>
#include <cmath>
#include <cstdio>

#include "error.h"
#include "units.h"

namespace starcal::sky {

struct ObservingContext::Erfa {
  eraASTROM astrom{};
  double eo = 0.0;                                         ///< equation of the origins, rad
  double sunGcrs[3] = {0, 0, 0}, moonGcrs[3] = {0, 0, 0};  ///< topocentric directions in GCRS, AU
  /// ERFA 2.0 declares its "given" arguments non-const; eraAtciq, eraAtciqz, eraAtioq and eraRxp
  /// only read them, so sharing one immutable state between copies and threads is safe.
  eraASTROM* given() const { return const_cast<eraASTROM*>(&astrom); }
};

namespace {

/// CIRS (ri, di) to the observed place with the given ERFA state (eraAtioq).
ObservedPlace placeOfCirs(double ri, double di, eraASTROM* a) {
  double aob = 0.0, zob = 0.0, hob = 0.0, dob = 0.0, rob = 0.0;
  eraAtioq(ri, di, a, &aob, &zob, &hob, &dob, &rob);
  ObservedPlace p;
  p.azimuth = aob;
  p.zenith = zob;
  p.elevation = units::kPi / 2 - zob;
  p.enu = enuFromAzZenith(aob, zob);
  p.hourAngle = hob;
  p.decObs = dob;
  p.raCirs = ri;
  p.decCirs = di;
  return p;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Time

UtcTime utcFromCalendar(int year, int month, int day, int hour, int minute, double second) {
  UtcTime t;
  const int j = eraDtf2d("UTC", year, month, day, hour, minute, second, &t.jd1, &t.jd2);
  if (j < 0 || j >= 2) {  // +2: time after the end of the day (e.g. 23:59:60 on a day without a leap second)
    char buf[160];
    std::snprintf(buf, sizeof buf, "UTC %04d-%02d-%02d %02d:%02d:%06.3f: %s", year, month, day, hour, minute, second,
                  j >= 2    ? "time after the end of the day (seconds >= 60 outside a leap second)"
                  : j == -1 ? "bad year"
                  : j == -2 ? "bad month"
                  : j == -3 ? "bad day"
                  : j == -4 ? "bad hour"
                  : j == -5 ? "bad minute"
                            : "bad second (0 <= s < 60, or 61 in a leap second)");
    throw InputError(buf);
  }
  return t;
}

namespace {

/// The pieces of YYYY-MM-DD[(T| )hh:mm[:ss[.s...]]][Z|z|+00:00|-00:00|+0000|-0000], blanks allowed around
/// it and before the zone. A hand parser (no <regex>: GCC 12 with -fsanitize=address reports
/// -Wmaybe-uninitialized inside std::regex's own code, and a regex engine is more than this needs).
struct IsoParts {
  int y = 0, mo = 0, d = 0, h = 0, mi = 0;
  double s = 0.0;
};

bool isoBlank(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
bool isoDigit(char c) { return c >= '0' && c <= '9'; }

/// Reads exactly n digits at text[i] into v; false (i unchanged) when there are not n digits.
bool isoDigits(const std::string& text, std::size_t& i, int n, int& v) {
  if (i + static_cast<std::size_t>(n) > text.size()) return false;
  int r = 0;
  for (int k = 0; k < n; ++k) {
    const char c = text[i + static_cast<std::size_t>(k)];
    if (!isoDigit(c)) return false;
    r = r * 10 + (c - '0');
  }
  v = r;
  i += static_cast<std::size_t>(n);
  return true;
}

bool isoParse(const std::string& text, IsoParts& p) {
  std::size_t i = 0;
  const std::size_t n = text.size();
  auto at = [&](std::size_t k) { return k < n ? text[k] : '\0'; };
  while (i < n && isoBlank(text[i])) ++i;
  if (!isoDigits(text, i, 4, p.y) || at(i) != '-') return false;
  ++i;
  if (!isoDigits(text, i, 2, p.mo) || at(i) != '-') return false;
  ++i;
  if (!isoDigits(text, i, 2, p.d)) return false;
  // The time: only when [T ] is followed by hh:mm (a blank before the zone is not a time).
  if ((at(i) == 'T' || at(i) == ' ') && isoDigit(at(i + 1)) && isoDigit(at(i + 2)) && at(i + 3) == ':') {
    ++i;
    isoDigits(text, i, 2, p.h);
    ++i;  // ':'
    if (!isoDigits(text, i, 2, p.mi)) return false;
    if (at(i) == ':') {
      ++i;
      const std::size_t s0 = i;
      int whole = 0;
      if (!isoDigits(text, i, 2, whole)) return false;
      if (at(i) == '.') {
        ++i;
        if (!isoDigit(at(i))) return false;
        while (isoDigit(at(i))) ++i;
      }
      // ss[.s...] to the nearest double, independent of the C locale (the GUI sets it from the user's).
      const auto r = std::from_chars(text.data() + s0, text.data() + i, p.s);
      if (r.ec != std::errc() || r.ptr != text.data() + i) return false;
    }
  }
  while (i < n && isoBlank(text[i])) ++i;
  if (at(i) == 'Z' || at(i) == 'z') {
    ++i;
  } else if (at(i) == '+' || at(i) == '-') {
    ++i;
    int zh = -1, zm = -1;
    if (!isoDigits(text, i, 2, zh)) return false;
    if (at(i) == ':') ++i;
    if (!isoDigits(text, i, 2, zm) || zh != 0 || zm != 0) return false;
  }
  while (i < n && isoBlank(text[i])) ++i;
  return i == n;
}

}  // namespace

UtcTime parseUtcIso8601(const std::string& text) {
  IsoParts p;
  if (!isoParse(text, p))
    throw InputError("UTC '" + text +
                     "': expected ISO 8601 UTC such as 2025-06-15T14:00:00Z (YYYY-MM-DD[Thh:mm[:ss[.sss]]][Z])");
  const int y = p.y, mo = p.mo, d = p.d, h = p.h, mi = p.mi;
  const double s = p.s;
  // UTC as ERFA defines it starts in 1960; far-future dates have no leap-second table.
  if (y < 1960 || y > 2199) throw InputError("UTC '" + text + "': expected a year from 1960 to 2199");
  try {
    return utcFromCalendar(y, mo, d, h, mi, s);
  } catch (const InputError& e) {
    throw InputError("UTC '" + text + "': " + e.what());
  }
}

std::string formatUtcIso8601(const UtcTime& t, int decimals) {
  decimals = decimals < 0 ? 0 : decimals > 9 ? 9 : decimals;
  int y = 0, mo = 0, d = 0, hmsf[4] = {0, 0, 0, 0};
  if (eraD2dtf("UTC", decimals, t.jd1, t.jd2, &y, &mo, &d, hmsf) < 0) return "(invalid date)";
  char buf[80];
  if (decimals > 0)
    std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%0*dZ", y, mo, d, hmsf[0], hmsf[1], hmsf[2], decimals,
                  hmsf[3]);
  else
    std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02dZ", y, mo, d, hmsf[0], hmsf[1], hmsf[2]);
  return buf;
}

// ---------------------------------------------------------------------------------------------

void Weather::validate() const {
  auto bad = [](const std::string& what) { throw InputError("weather: " + what); };
  if (!std::isfinite(pressureHpa) || pressureHpa < 0.0 ||
      (pressureHpa > 0.0 && (pressureHpa < 500.0 || pressureHpa > 1100.0)))
    bad("pressure_hpa: expected 0 (no refraction) or 500-1100 hPa, got " + std::to_string(pressureHpa));
  if (pressureHpa == 0.0) return;
  if (!std::isfinite(temperatureC) || temperatureC < -60.0 || temperatureC > 60.0)
    bad("temperature_c: expected -60..60 C, got " + std::to_string(temperatureC));
  if (!std::isfinite(humidity) || humidity < 0.0 || humidity > 1.0)
    bad("humidity: expected a relative humidity 0..1 (a fraction, not percent), got " + std::to_string(humidity));
  if (!std::isfinite(wavelengthUm) || wavelengthUm < 0.3 || wavelengthUm > 20.0)
    bad("wavelength_um: expected 0.3-20 um, got " + std::to_string(wavelengthUm));
}

Vec3 enuFromAzZenith(double az, double zen) {
  const double sz = std::sin(zen);
  return Vec3(sz * std::sin(az), sz * std::cos(az), std::cos(zen));
}

void azElFromEnu(const Vec3& v, double& az, double& el) {
  az = std::atan2(v.x(), v.y());
  if (az < 0.0) az += 2.0 * units::kPi;
  el = std::atan2(v.z(), std::hypot(v.x(), v.y()));
}

Vec3 simpleModelEnu(const CatalogStar& s, const Site& site, double earthAngle) {
  const Vec3 r_i(std::cos(s.dec) * std::cos(s.ra), std::cos(s.dec) * std::sin(s.ra), std::sin(s.dec));
  return dcmNE(site) * dcmEI(earthAngle) * r_i;
}

// ---------------------------------------------------------------------------------------------
// ObservingContext

ObservingContext::ObservingContext(const UtcTime& utc, const Site& site, const EarthOrientation& eo,
                                   const Weather& weather)
    : utc_(utc), site_(site), weather_(weather) {
  init(eo);
}

ObservingContext::ObservingContext(const UtcTime& utc, const Site& site, const EopTable& eop, const Weather& weather)
    : utc_(utc), site_(site), weather_(weather) {
  init(eop.at(utc.mjd()).eo);
}

void ObservingContext::init(const EarthOrientation& eo) {
  eo_ = eo;
  if (!std::isfinite(site_.lat) || std::abs(site_.lat) > units::kPi / 2)
    throw InputError("site: latitude must be within +-90 deg, got " + std::to_string(site_.lat / units::kDeg) + " deg");
  if (!std::isfinite(site_.lon) || std::abs(site_.lon) > 2.0 * units::kPi)
    throw InputError("site: longitude must be within +-360 deg, got " + std::to_string(site_.lon / units::kDeg));
  if (!std::isfinite(site_.height) || site_.height < -1000.0 || site_.height > 100000.0)
    throw InputError("site: height must be -1000..100000 m, got " + std::to_string(site_.height));
  if (!std::isfinite(eo.dut1) || std::abs(eo.dut1) > 0.9 + 1e-9)
    throw InputError("UT1-UTC must be within +-0.9 s, got " + std::to_string(eo.dut1) + " s");
  if (!std::isfinite(eo.xp) || !std::isfinite(eo.yp) || std::abs(eo.xp) > 2.0 * units::kArcsec ||
      std::abs(eo.yp) > 2.0 * units::kArcsec)
    throw InputError("polar motion must be within +-2 arcsec");
  weather_.validate();

  auto e = std::make_shared<Erfa>();
  const bool refr = weather_.pressureHpa > 0.0;
  const int j = eraApco13(utc_.jd1, utc_.jd2, eo.dut1, site_.lon, site_.lat, site_.height, eo.xp, eo.yp,
                          weather_.pressureHpa, refr ? weather_.temperatureC : 0.0, refr ? weather_.humidity : 0.0,
                          refr ? weather_.wavelengthUm : 0.55, &e->astrom, &e->eo);
  if (j < 0) throw InputError("UTC " + formatUtcIso8601(utc_) + ": unacceptable date for ERFA (eraApco13)");
  if (j == 1)
    warning_ = "UTC " + formatUtcIso8601(utc_, 0) +
               " is past ERFA's leap-second table (dubious year): leap seconds announced later are not applied";

  // Time scales and Earth angles.
  double tai1 = 0.0, tai2 = 0.0, ut11 = 0.0, ut12 = 0.0;
  eraUtctai(utc_.jd1, utc_.jd2, &tai1, &tai2);
  eraTaitt(tai1, tai2, &tt1_, &tt2_);
  eraUtcut1(utc_.jd1, utc_.jd2, eo.dut1, &ut11, &ut12);
  era_ = eraEra00(ut11, ut12);
  gast_ = eraGst06a(ut11, ut12, tt1_, tt2_);
  gmst_ = eraGmst06(ut11, ut12, tt1_, tt2_);
  erfa_ = e;

  // Sun and Moon: geocentric GCRS positions (AU), observer's GCRS position from eraApco13's
  // barycentric observer position minus the Earth's (TDB ~ TT: 1.7 ms, negligible here).
  double pvh[2][3], pvb[2][3];
  eraEpv00(tt1_, tt2_, pvh, pvb);
  double obs[3];
  for (int k = 0; k < 3; ++k) obs[k] = e->astrom.eb[k] - pvb[0][k];
  double moonPv[2][3];
  for (int k = 0; k < 3; ++k) e->sunGcrs[k] = -pvh[0][k] - obs[k];
  eraMoon98(tt1_, tt2_, moonPv);
  for (int k = 0; k < 3; ++k) e->moonGcrs[k] = moonPv[0][k] - obs[k];
  updateSunMoon();
}

void ObservingContext::updateSunMoon() {
  sunEnu_ = enuOfGeocentric(erfa_->sunGcrs);
  moonEnu_ = enuOfGeocentric(erfa_->moonGcrs);
}

ObservingContext ObservingContext::advancedBy(double seconds) const {
  ObservingContext c = *this;
  if (seconds == 0.0) return c;
  auto e = std::make_shared<Erfa>(*erfa_);
  const double days = seconds / ERFA_DAYSEC;
  c.utc_.jd2 += days;
  c.tt2_ += days;
  double ut11 = 0.0, ut12 = 0.0;
  eraUtcut1(c.utc_.jd1, c.utc_.jd2, eo_.dut1, &ut11, &ut12);
  eraAper13(ut11, ut12, &e->astrom);
  c.era_ = eraEra00(ut11, ut12);
  const double gmst = eraGmst06(ut11, ut12, c.tt1_, c.tt2_);
  c.gast_ = eraAnp(gmst + (gast_ - gmst_));
  c.gmst_ = gmst;
  c.erfa_ = e;
  c.updateSunMoon();
  return c;
}

ObservedPlace ObservingContext::fromCirs(double ri, double di) const { return placeOfCirs(ri, di, erfa_->given()); }

Vec3 ObservingContext::enuOfGeocentric(const double p[3]) const {
  // GCRS -> CIRS with the bias-precession-nutation matrix, then the observed place.
  double g[3] = {p[0], p[1], p[2]}, c[3];
  eraRxp(erfa_->given()->bpn, g, c);
  double ri = 0.0, di = 0.0;
  eraC2s(c, &ri, &di);
  return fromCirs(eraAnp(ri), di).enu;
}

ObservedPlace ObservingContext::observe(const CatalogStar& s) const {
  double ri = 0.0, di = 0.0;
  eraAtciq(s.ra, s.dec, s.pmRa, s.pmDec, s.parallax, s.rv, erfa_->given(), &ri, &di);
  return fromCirs(ri, di);
}

namespace {
/// The ERFA state with what `contents` leaves out taken out.
eraASTROM astromWithout(const eraASTROM& full, ObservingContext::Contents contents) {
  eraASTROM a = full;
  a.v[0] = a.v[1] = a.v[2] = 0.0;  // no annual aberration (eraAb with v = 0, bm1 = 1)
  a.bm1 = 1.0;
  a.diurab = 0.0;                                                                // no diurnal aberration (eraAtioq)
  if (contents == ObservingContext::Contents::Geometric) a.refa = a.refb = 0.0;  // no refraction
  return a;
}
}  // namespace

ObservedPlace ObservingContext::observe(const CatalogStar& s, Contents contents) const {
  if (contents == Contents::Observed) return observe(s);
  eraASTROM a = astromWithout(erfa_->astrom, contents);
  double ri = 0.0, di = 0.0;
  eraAtciq(s.ra, s.dec, s.pmRa, s.pmDec, s.parallax, s.rv, &a, &ri, &di);
  return placeOfCirs(ri, di, &a);
}

ObservedPlace ObservingContext::observeDirection(double ra, double dec) const {
  double ri = 0.0, di = 0.0;
  eraAtciqz(ra, dec, erfa_->given(), &ri, &di);
  return fromCirs(ri, di);
}

ObservedPlace ObservingContext::observeDirection(double ra, double dec, Contents contents) const {
  if (contents == Contents::Observed) return observeDirection(ra, dec);
  eraASTROM a = astromWithout(erfa_->astrom, contents);
  double ri = 0.0, di = 0.0;
  eraAtciqz(ra, dec, &a, &ri, &di);
  return placeOfCirs(ri, di, &a);
}

Vec3 ObservingContext::astrometricDirection(const CatalogStar& s) const {
  double ra = 0.0, da = 0.0;
  eraAtccq(s.ra, s.dec, s.pmRa, s.pmDec, s.parallax, s.rv, erfa_->given(), &ra, &da);
  return Vec3(std::cos(da) * std::cos(ra), std::cos(da) * std::sin(ra), std::sin(da));
}

}  // namespace starcal::sky
