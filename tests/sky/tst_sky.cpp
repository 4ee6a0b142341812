// SPDX-License-Identifier: GPL-3.0-or-later
// Observed places with ERFA, IERS Bulletin A, Sun and Moon, visibility and the sensor field.
#include <QtTest>

#include <erfa.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <sstream>

#include "sky/catalog.h"
#include "sky/eop.h"
#include "sky/observe.h"
#include "sky/visibility.h"
#include "sky_test_util.h"

using namespace starcal;
using namespace starcal::sky;
using namespace skytest;

namespace {

// ASTROMETRY.md's reference site.
const Site kXian{108.9 * kDeg, 34.2 * kDeg, 400.0};

double angle(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

const StarCatalog& bundled() {
  static const StarCatalog c = loadBundledCatalog(bundledPath());
  return c;
}

/// Portable uniform [0, 1) from mt19937 (std::uniform_real_distribution is not specified bit for bit).
double uniform(std::mt19937& g) { return static_cast<double>(g() >> 5) / 134217728.0; }

}  // namespace

class TestSky : public QObject {
  Q_OBJECT
 private slots:
  // --- time --------------------------------------------------------------------------------
  void utcParsing() {
    const UtcTime a = parseUtcIso8601("2025-06-15T14:00:00Z");
    double u1 = 0, u2 = 0;
    eraDtf2d("UTC", 2025, 6, 15, 14, 0, 0.0, &u1, &u2);
    QCOMPARE(a.jd1 + a.jd2, u1 + u2);
    for (const char* s :
         {"2025-06-15 14:00:00", "2025-06-15T14:00Z", "2025-06-15T14:00:00.000+00:00", " 2025-06-15T14:00:00z "}) {
      const UtcTime b = parseUtcIso8601(s);
      QVERIFY2(std::abs((b.jd1 + b.jd2) - (u1 + u2)) < 1e-9, s);
    }
    const UtcTime c = parseUtcIso8601("2025-06-15T14:00:00.25Z");
    QCOMPARE_LE(std::abs(((c.jd1 - a.jd1) + (c.jd2 - a.jd2)) * 86400.0 - 0.25), 1e-5);
    QCOMPARE(formatUtcIso8601(c, 3), std::string("2025-06-15T14:00:00.250Z"));
    QCOMPARE(formatUtcIso8601(parseUtcIso8601("2016-12-31T23:59:60Z"), 0), std::string("2016-12-31T23:59:60Z"));
    QCOMPARE_LE(std::abs(parseUtcIso8601("2025-06-15").mjd() - 60841.0), 1e-9);
    // The hand parser accepts what the former regex accepted: a blank before the zone, +0000, -00:00,
    // a date alone with a zone, any number of fraction digits (read as strtod would in the C locale).
    for (const char* s :
         {"2025-06-15T14:00 Z", "2025-06-15T14:00:00+0000", "2025-06-15T14:00:00-00:00", "\t2025-06-15 14:00\n"}) {
      const UtcTime b = parseUtcIso8601(s);
      QVERIFY2(std::abs((b.jd1 + b.jd2) - (u1 + u2)) < 1e-9, s);
    }
    QCOMPARE_LE(std::abs(parseUtcIso8601("2025-06-15 Z").mjd() - 60841.0), 1e-9);
    {
      const UtcTime f = parseUtcIso8601("2025-06-15T14:00:07.123456789Z");
      double f1 = 0, f2 = 0;
      eraDtf2d("UTC", 2025, 6, 15, 14, 0, 7.123456789, &f1, &f2);
      QCOMPARE(f.jd1, f1);
      QCOMPARE(f.jd2, f2);
    }
    for (const char* bad : {"2025-13-01T00:00:00Z",
                            "2025-02-30T00:00:00Z",
                            "2025-06-15T25:00:00Z",
                            "yesterday",
                            "2025-06-15T14:00:00+08:00",
                            "2025-06-15T14:00:61Z",
                            "",
                            "   ",
                            "2025-06-15T14",
                            "2025-06-15T14:",
                            "2025-06-15T14:00:",
                            "2025-06-15T14:00:00.",
                            "2025-06-15T14:00:0",
                            "2025-6-15",
                            "25-06-15",
                            "2025-06-15T14:00:00+00:0",
                            "2025-06-15T14:00:00+01",
                            "2025-06-15T14:00:00ZZ",
                            "2025-06-15x",
                            "2025-06-15T14:00:00 Z junk",
                            "2025-06-15T14:00:00.5e3Z",
                            "1959-12-31",
                            "2200-01-01"}) {
      const QString e = inputErrorOf([&] { parseUtcIso8601(bad); });
      QVERIFY2(e.contains(bad) || e.contains("expected"), qPrintable(QString(bad) + " -> " + e));
      QVERIFY2(!e.isEmpty(), bad);
    }
  }

  // --- the ERFA chain ----------------------------------------------------------------------
  void vegaReference() {
    // ASTROMETRY.md: HR 7001 catalogue values, 2025-06-15 14:00:00 UTC, 108.9 E 34.2 N 400 m,
    // UT1-UTC = xp = yp = 0; eraAtco13 gives azimuth 66.9584 deg, elevation 45.1088 deg without
    // refraction and 45.1235 deg with 966 hPa, 20 C, RH 0.5, 0.7 um.
    const CatalogStar* vega = bundled().find("HR7001");
    QVERIFY(vega);
    const UtcTime t = parseUtcIso8601("2025-06-15T14:00:00Z");
    const ObservingContext dry(t, kXian);
    const ObservedPlace p = dry.observe(*vega);
    QCOMPARE_LE(std::abs(p.azimuth / kDeg - 66.9584), 1e-4);
    QCOMPARE_LE(std::abs(p.elevation / kDeg - 45.1088), 1e-4);
    const Vec3 enu(std::sin(p.zenith) * std::sin(p.azimuth), std::sin(p.zenith) * std::cos(p.azimuth),
                   std::cos(p.zenith));
    QCOMPARE_LE((p.enu - enu).norm(), 1e-15);
    QCOMPARE_LE(std::abs(p.enu.norm() - 1.0), 1e-15);
    const ObservingContext wet(t, kXian, EarthOrientation{}, Weather{966.0, 20.0, 0.5, 0.7});
    const ObservedPlace q = wet.observe(*vega);
    QCOMPARE_LE(std::abs(q.azimuth / kDeg - 66.9584), 1e-4);
    QCOMPARE_LE(std::abs(q.elevation / kDeg - 45.1235), 1e-4);
    QVERIFY(wet.refraction() && !dry.refraction());
    QVERIFY(dry.warning().empty());
  }

  void twoStepMatchesAtco13() {
    // eraApco13 + eraAtciq + eraAtioq against the one-call eraAtco13, to 1 mas, for stars over
    // the whole sky, three sites, four epochs, with and without refraction and EOP.
    std::vector<CatalogStar> stars;
    for (std::size_t i = 0; i < bundled().size(); i += 61) stars.push_back(bundled().stars[i]);
    CatalogStar fast{"FAST",          "",    269.45 * kDeg, 4.69 * kDeg, -0.798 * kArcsec / std::cos(4.69 * kDeg),
                     10.33 * kArcsec, 0.548, -110.5,        9.5};  // Barnard's star-like: 10"/yr, 0.55" parallax
    CatalogStar polar{"POLE", "", 37.95 * kDeg, 89.264 * kDeg, 0.0, 0.0, 0.0, 0.0, 2.0};
    stars.push_back(fast);
    stars.push_back(polar);
    const std::vector<Site> sites = {kXian, {-70.40 * kDeg, -24.63 * kDeg, 2635.0}, {15.0 * kDeg, 78.2 * kDeg, 10.0}};
    const std::vector<std::string> epochs = {"2000-01-01T12:00:00Z", "2016-12-31T23:59:59.5Z", "2025-06-15T14:00:00Z",
                                             "2026-11-30T03:17:41.125Z"};
    const EarthOrientation eo{0.1234, 0.12 * kArcsec, 0.35 * kArcsec};
    double worst = 0.0;
    std::size_t n = 0;
    for (const auto& site : sites)
      for (const auto& ep : epochs)
        for (const Weather w : {Weather{}, Weather{1013.25, 5.0, 0.8, 0.65}}) {
          const UtcTime t = parseUtcIso8601(ep);
          const ObservingContext ctx(t, site, eo, w);
          for (const auto& s : stars) {
            double aob, zob, hob, dob, rob, eoo;
            const int j = eraAtco13(s.ra, s.dec, s.pmRa, s.pmDec, s.parallax, s.rv, t.jd1, t.jd2, eo.dut1, site.lon,
                                    site.lat, site.height, eo.xp, eo.yp, w.pressureHpa, w.temperatureC, w.humidity,
                                    w.wavelengthUm, &aob, &zob, &hob, &dob, &rob, &eoo);
            QVERIFY(j >= 0);
            const ObservedPlace p = ctx.observe(s);
            const double d = angle(p.enu, enuFromAzZenith(aob, zob));
            worst = std::max(worst, d);
            ++n;
            QVERIFY2(d < 1.0 * kMas,
                     qPrintable(QString::fromStdString(s.id + " " + ep) + " " + QString::number(d / kMas)));
          }
        }
    qInfo("two-step vs eraAtco13: %zu cases, worst %.3g mas", n, worst / kMas);
  }

  void earthAnglesAndSimpleModel() {
    const UtcTime t = parseUtcIso8601("2025-06-15T14:00:00Z");
    const ObservingContext ctx(t, kXian);
    double u1, u2;
    eraUtcut1(t.jd1, t.jd2, 0.0, &u1, &u2);
    QCOMPARE_LE(std::abs(ctx.earthRotationAngle() - eraEra00(u1, u2)), 1e-15);
    // GAST - ERA = -(equation of the origins): about 1.4 arcmin per year since 2000 (precession in RA).
    const double eoDeg = eraAnpm(ctx.greenwichApparentSiderealTime() - ctx.earthRotationAngle()) / kDeg;
    QVERIFY2(eoDeg > 0.3 && eoDeg < 0.45, qPrintable(QString::number(eoDeg)));
    // The simple model points Vega about 20 arcmin away from the full model (mostly precession).
    const CatalogStar* vega = bundled().find("HR7001");
    const double d = angle(simpleModelEnu(*vega, kXian, ctx.greenwichApparentSiderealTime()), ctx.observe(*vega).enu);
    QVERIFY2(d > 10.0 * units::kArcmin && d < 25.0 * units::kArcmin, qPrintable(QString::number(d / units::kArcmin)));
  }

  void contextValidation() {
    const UtcTime t = parseUtcIso8601("2025-06-15T14:00:00Z");
    QString e = inputErrorOf([&] { ObservingContext(t, Site{0, 95 * kDeg, 0}); });
    QVERIFY2(e.contains("latitude"), qPrintable(e));
    e = inputErrorOf([&] { ObservingContext(t, kXian, EarthOrientation{1.2, 0, 0}); });
    QVERIFY2(e.contains("UT1-UTC"), qPrintable(e));
    e = inputErrorOf([&] { ObservingContext(t, kXian, EarthOrientation{}, Weather{966, 20, 50, 0.7}); });
    QVERIFY2(e.contains("humidity") && e.contains("fraction"), qPrintable(e));
    e = inputErrorOf([&] { ObservingContext(t, kXian, EarthOrientation{}, Weather{96.6, 20, 0.5, 0.7}); });
    QVERIFY2(e.contains("pressure"), qPrintable(e));
    // Past ERFA 2.0's leap-second table: a warning, not an error.
    const ObservingContext late(parseUtcIso8601("2031-01-01T00:00:00Z"), kXian);
    QVERIFY2(late.warning().find("dubious") != std::string::npos, late.warning().c_str());
  }

  // --- IERS Bulletin A ---------------------------------------------------------------------
  void bulletinAParse() {
    const EopTable t = EopTable::readFinals2000A(dataPath("finals2000A_sample.data"));
    QCOMPARE(t.rows().size(), std::size_t(11));  // the 3 rows without values at the end are skipped
    QCOMPARE(t.firstMjd(), 60836.0);
    QCOMPARE(t.lastMjd(), 60846.0);
    QVERIFY(!t.rows()[5].predicted && t.rows()[6].predicted);
    const EopRow r = t.at(60838.25);  // a quarter of the way from 2025-06-12 to 06-13
    QCOMPARE_LE(std::abs(r.eo.xp / kArcsec - 0.18225), 1e-9);
    QCOMPARE_LE(std::abs(r.eo.yp / kArcsec - 0.4155), 1e-9);
    QCOMPARE_LE(std::abs(r.eo.dut1 - 0.04775), 1e-9);
    QVERIFY(!r.predicted);
    QCOMPARE_LE(std::abs(t.at(60836.0).eo.dut1 - 0.05), 1e-12);
    QCOMPARE_LE(std::abs(t.at(60846.0).eo.dut1 - 0.04), 1e-12);
    QVERIFY(t.at(60841.5).predicted);
    // Outside the table: a clear error naming the date and the span.
    const QString e = inputErrorOf([&] { t.at(60846.5); });
    QVERIFY2(e.contains("outside") && e.contains("2025-06-20") && e.contains("2025-06-10") && e.contains("by hand"),
             qPrintable(e));
    QVERIFY(!inputErrorOf([&] { t.at(60835.9); }).isEmpty());
    // The context takes its EOP from the table.
    const UtcTime utc = parseUtcIso8601("2025-06-15T14:00:00Z");
    const ObservingContext ctx(utc, kXian, t);
    QCOMPARE_LE(std::abs(ctx.earthOrientation().dut1 - (0.045 - 0.001 * 14.0 / 24.0)), 1e-9);
  }

  void bulletinARealLineAndLeapSecond() {
    // A line of the IERS finals file (1992-01-01) as published; PM 0.182987", 0.168775", UT1-UTC -0.1251659 s.
    std::istringstream real(
        "92 1 1 48622.00 I  0.182987 0.000672  0.168775 0.000345  I-0.1251659 0.0000207  1.8335 0.0201  I   -10.437    "
        " .507"
        "   -16.125     .507\n"
        "92 1 2 48623.00 I  0.180592 0.000672  0.168928 0.000345  I-0.1269796 0.0000207  1.7976 0.0201  I   -10.516    "
        " .507"
        "   -16.123     .507\n");
    const EopTable r = EopTable::parseFinals2000A(real, "finals.data");
    QCOMPARE_LE(std::abs(r.rows()[0].eo.xp / kArcsec - 0.182987), 1e-12);
    QCOMPARE_LE(std::abs(r.rows()[0].eo.yp / kArcsec - 0.168775), 1e-12);
    QCOMPARE_LE(std::abs(r.rows()[0].eo.dut1 + 0.1251659), 1e-12);
    // Leap second at the end of 2016-12-31: UT1-UTC jumps by +1 s; interpolate UT1-TAI.
    std::istringstream leap(
        "161230 57752.00 I  0.100000 0.000010  0.300000 0.000010  I-0.4080000 0.0000100\n"
        "161231 57753.00 I  0.100000 0.000010  0.300000 0.000010  I-0.4086000 0.0000100\n"
        "17 1 1 57754.00 I  0.100000 0.000010  0.300000 0.000010  I 0.5908000 0.0000100\n"
        "17 1 2 57755.00 I  0.100000 0.000010  0.300000 0.000010  I 0.5902000 0.0000100\n");
    const EopTable l = EopTable::parseFinals2000A(leap, "leap.data");
    QCOMPARE_LE(std::abs(l.at(57753.5).eo.dut1 - (-0.4089)), 1e-9);  // not the naive +0.0911
    QCOMPARE_LE(std::abs(l.at(57754.5).eo.dut1 - 0.5905), 1e-9);
  }

  void bulletinAErrors() {
    auto err = [](const std::string& text) {
      std::istringstream in(text);
      return inputErrorOf([&] { EopTable::parseFinals2000A(in, "bad.data"); });
    };
    const std::string good = "25 610 60836.00 I  0.180000 0.000020  0.420000 0.000020  I 0.0500000 0.0000100\n";
    QString e = err(good + "25 611 60837.00 I  0.18x000 0.000020  0.418000 0.000020  I 0.0490000 0.0000100\n");
    QVERIFY2(e.contains("bad.data:2:") && e.contains("PM-x") && e.contains("columns 19-27") && e.contains("0.18x000"),
             qPrintable(e));
    e = err(good + good);
    QVERIFY2(e.contains("bad.data:2:") && e.contains("MJD") && e.contains("after the previous"), qPrintable(e));
    e = err("25 611 60836.00 I  0.180000 0.000020  0.420000 0.000020  I 0.0500000 0.0000100\n");
    QVERIFY2(e.contains("bad.data:1:") && e.contains("MJD of the date"), qPrintable(e));
    e = err(good + "25 611 60837.00 I  0.181000 0.000020  0.418000 0.000020  X 0.0490000 0.0000100\n");
    QVERIFY2(e.contains("UT1-UTC flag") && e.contains("column"), qPrintable(e));
    e = err("\n");
    QVERIFY2(e.contains("no rows") && e.contains("finals2000A"), qPrintable(e));
    e = inputErrorOf([] { EopTable::readFinals2000A("/nonexistent/finals2000A.data"); });
    QVERIFY2(e.contains("/nonexistent/finals2000A.data"), qPrintable(e));
  }

  // --- Sun and Moon ------------------------------------------------------------------------
  void sunAtNoon() {
    // 2025-06-15 at 34.2 N: the Sun's declination is +23.3 deg, so it culminates at about
    // 90 - 34.2 + 23.3 = 79.1 deg, near 04:44 UTC at 108.9 E (12:00 - 7.26 h, equation of time +0.3 min).
    double best = -1.0, bestMin = 0.0;
    for (int m = 4 * 60; m <= 5 * 60 + 30; ++m) {
      const ObservingContext c(utcFromCalendar(2025, 6, 15, m / 60, m % 60, 0.0), kXian);
      if (c.sunEnu().z() > best) best = c.sunEnu().z(), bestMin = m;
    }
    const double el = std::asin(best) / kDeg;
    QVERIFY2(std::abs(el - 79.1) < 0.1, qPrintable(QString::number(el)));
    QVERIFY2(std::abs(bestMin - (4 * 60 + 44)) <= 3, qPrintable(QString::number(bestMin)));
    // At the Vega epoch (21:16 local mean time) the Sun is below the horizon.
    const ObservingContext night(parseUtcIso8601("2025-06-15T14:00:00Z"), kXian);
    QVERIFY(night.sunEnu().z() < 0.0);
    QCOMPARE_LE(std::abs(night.sunEnu().norm() - 1.0), 1e-12);
  }

  void moonPhases() {
    // Full Moon 2025-06-11 07:44 UTC, new Moon 2025-06-25 10:31 UTC (published lunar phases).
    const ObservingContext full(parseUtcIso8601("2025-06-11T07:44:00Z"), kXian);
    const double af = angle(full.sunEnu(), full.moonEnu()) / kDeg;
    QVERIFY2(af > 173.0, qPrintable(QString::number(af)));
    const ObservingContext nu(parseUtcIso8601("2025-06-25T10:31:00Z"), kXian);
    const double an = angle(nu.sunEnu(), nu.moonEnu()) / kDeg;
    QVERIFY2(an < 7.0, qPrintable(QString::number(an)));
    QCOMPARE_LE(std::abs(nu.moonEnu().norm() - 1.0), 1e-12);
  }

  // --- visibility and the field ------------------------------------------------------------
  void visibleAtNight() {
    const ObservingContext ctx(parseUtcIso8601("2025-06-15T14:00:00Z"), kXian);
    VisibilityLimits lim;
    const SkyQueryResult r = visibleStars(ctx, bundled(), lim);
    QVERIFY(r.ok);
    QVERIFY2(r.stars.size() > 1500, qPrintable(QString::number(r.stars.size())));
    bool vega = false;
    for (std::size_t i = 0; i < r.stars.size(); ++i) {
      QVERIFY(r.stars[i].elevation >= lim.elevationMask);
      if (i) QVERIFY(r.stars[i - 1].vmag <= r.stars[i].vmag);
      vega = vega || r.stars[i].id == "HR7001";
    }
    QVERIFY(vega);
    QCOMPARE(r.stars.size() + r.rejectedElevation + r.rejectedSun + r.rejectedMoon + r.rejectedMagnitude,
             bundled().size());
    const SkyQueryResult top = brightest(r, 5);
    QCOMPARE(top.stars.size(), std::size_t(5));
    QVERIFY(top.ok);
    QCOMPARE(top.stars[0].id, r.stars[0].id);
    QVERIFY(!brightest(r, 100000).ok);
  }

  void sunExclusion() {
    const ObservingContext day(parseUtcIso8601("2025-06-15T04:44:00Z"), kXian);  // Sun at 79 deg
    VisibilityLimits lim;
    lim.sunExclusion = 30.0 * kDeg;
    const SkyQueryResult r = visibleStars(day, bundled(), lim);
    QVERIFY(r.rejectedSun > 50);
    for (const auto& s : r.stars) QVERIFY(angle(s.enu, day.sunEnu()) >= 30.0 * kDeg);
    lim.sunExclusion = 0.0;
    const SkyQueryResult all = visibleStars(day, bundled(), lim);
    QCOMPARE(all.rejectedSun, std::size_t(0));
    QCOMPARE(all.stars.size(), r.stars.size() + r.rejectedSun);
    // A sensor that cannot see by day: nothing is visible and the result says why.
    lim.sunMaxElevation = -12.0 * kDeg;
    const SkyQueryResult none = visibleStars(day, bundled(), lim);
    QVERIFY(none.stars.empty() && !none.ok);
    QVERIFY2(none.suggestion.find("Sun") != std::string::npos, none.suggestion.c_str());
    // A field aimed next to the Sun is empty and the suggestion says so.
    double saz, sel;
    azElFromEnu(day.sunEnu(), saz, sel);
    lim.sunMaxElevation.reset();
    lim.sunExclusion = 30.0 * kDeg;
    const SkyQueryResult f =
        starsInField(day, bundled(), boresightAttitude(saz, sel - 10.0 * kDeg), SensorField{20 * kDeg, 20 * kDeg}, lim);
    for (const auto& s : f.stars) QVERIFY(angle(s.enu, day.sunEnu()) >= 30.0 * kDeg);
    QVERIFY(f.rejectedSun > 0);
    if (!f.ok) QVERIFY2(f.suggestion.find("from the Sun") != std::string::npos, f.suggestion.c_str());
  }

  void moonExclusion() {
    const ObservingContext full(parseUtcIso8601("2025-06-11T16:00:00Z"), kXian);  // Moon up at night
    VisibilityLimits lim;
    lim.moonExclusion = 15.0 * kDeg;
    const SkyQueryResult r = visibleStars(full, bundled(), lim);
    for (const auto& s : r.stars) QVERIFY(angle(s.enu, full.moonEnu()) >= 15.0 * kDeg);
    if (full.moonEnu().z() > 0.3) QVERIFY(r.rejectedMoon > 0);
  }

  void boresightFrame() {
    for (double az : {0.0, 66.9, 180.0, 301.0})
      for (double el : {0.0, 45.1, 89.0, 90.0}) {
        const Mat3 C = boresightAttitude(az * kDeg, el * kDeg, 0.3);
        QCOMPARE_LE((C.transpose() * C - Mat3::Identity()).norm(), 1e-14);
        QCOMPARE_LE(std::abs(C.determinant() - 1.0), 1e-14);
        const Vec3 z = C.col(2);
        double a2, e2;
        azElFromEnu(z, a2, e2);
        QCOMPARE_LE(std::abs(e2 - el * kDeg), 1e-12);
        if (el < 89.5) QCOMPARE_LE(std::abs(eraAnpm(a2 - az * kDeg)), 1e-12);
      }
    const Mat3 C = boresightAttitude(0.0, 30.0 * kDeg);
    QCOMPARE_LE((Vec3(C.col(0)) - Vec3(1, 0, 0)).norm(), 1e-15);  // x_s east when looking north
    QVERIFY(C.col(1).z() < 0.0);                                  // y_s towards the lower edge
    // In-field test at the edges.
    const SensorField f{2.0 * kDeg, 1.0 * kDeg};
    QVERIFY(inField(Vec3(0, 0, 1), f));
    QVERIFY(inField(Vec3(std::tan(1.0 * kDeg) * (1 - 1e-12), std::tan(0.5 * kDeg) * (1 - 1e-12), 1.0), f));
    QVERIFY(!inField(Vec3(std::tan(1.0 * kDeg) * (1 + 1e-9), 0, 1.0), f));
    QVERIFY(!inField(Vec3(0, std::tan(0.5 * kDeg) * (1 + 1e-9), 1.0), f));
    QVERIFY(!inField(Vec3(0, 0, -1), f));
  }

  void fieldOnVega() {
    const ObservingContext ctx(parseUtcIso8601("2025-06-15T14:00:00Z"), kXian);
    const CatalogStar* vega = bundled().find("HR7001");
    const ObservedPlace p = ctx.observe(*vega);
    const Mat3 C_n_s = boresightAttitude(p.azimuth, p.elevation, 0.7);
    const SkyQueryResult r = starsInField(ctx, bundled(), C_n_s, SensorField{1 * kDeg, 1 * kDeg}, VisibilityLimits{});
    QVERIFY(r.ok);
    QCOMPARE(r.stars.front().id, std::string("HR7001"));
    QCOMPARE_LE((r.stars.front().sensor - Vec3(0, 0, 1)).norm(), 1e-12);
    QCOMPARE_LE((C_n_s * r.stars.front().sensor - r.stars.front().enu).norm(), 1e-15);
    QVERIFY(r.suggestion.empty());
  }

  void smallFieldMostlyEmpty() {
    // 1x1 deg fields at random pointings (fixed seed) with the bundled V <= 6.5 catalogue:
    // 8404 stars / 41253 deg^2 = 0.20 per field, so about 82 % should be empty.
    const ObservingContext ctx(parseUtcIso8601("2025-06-15T16:00:00Z"), kXian);
    std::mt19937 g(20250615u);
    const int n = 200;
    int empty = 0, big = 0;
    for (int i = 0; i < n; ++i) {
      const double az = 2.0 * units::kPi * uniform(g);
      const double el =
          std::asin(std::sin(25.0 * kDeg) + (1.0 - std::sin(25.0 * kDeg)) * uniform(g));  // uniform on the cap
      const Mat3 C = boresightAttitude(az, el);
      const SkyQueryResult r = starsInField(ctx, bundled(), C, SensorField{1 * kDeg, 1 * kDeg}, VisibilityLimits{});
      if (!r.ok) {
        ++empty;
        QVERIFY(r.stars.empty());
        QVERIFY2(r.suggestion.find("kstars-data") != std::string::npos, r.suggestion.c_str());
        QVERIFY2(r.suggestion.find("bright star") != std::string::npos, r.suggestion.c_str());
        QVERIFY2(r.expectedInField > 0.1 && r.expectedInField < 0.3, qPrintable(QString::number(r.expectedInField)));
      }
      if (i < 40) {  // 10x10 deg fields at the same pointings almost always hold stars
        const SkyQueryResult w = starsInField(ctx, bundled(), C, SensorField{10 * kDeg, 10 * kDeg}, VisibilityLimits{});
        if (w.ok) ++big;
      }
    }
    qInfo("1x1 deg fields empty: %d of %d; 10x10 deg fields with a star: %d of 40", empty, n, big);
    QVERIFY2(empty >= 0.7 * n, qPrintable(QString::number(empty)));
    QVERIFY2(empty <= 0.95 * n, qPrintable(QString::number(empty)));
    QVERIFY2(big >= 38, qPrintable(QString::number(big)));
  }

  void limitsValidation() {
    const ObservingContext ctx(parseUtcIso8601("2025-06-15T14:00:00Z"), kXian);
    VisibilityLimits lim;
    lim.elevationMask = 95.0 * kDeg;
    QString e = inputErrorOf([&] { visibleStars(ctx, bundled(), lim); });
    QVERIFY2(e.contains("elevation_mask_deg"), qPrintable(e));
    e = inputErrorOf([&] { starsInField(ctx, bundled(), Mat3::Identity(), SensorField{0, 1}, VisibilityLimits{}); });
    QVERIFY2(e.contains("sensor field"), qPrintable(e));
  }
};

QTEST_GUILESS_MAIN(TestSky)
#include "tst_sky.moc"
