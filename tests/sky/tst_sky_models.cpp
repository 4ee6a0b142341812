// SPDX-License-Identifier: GPL-3.0-or-later
// How far the paper's simple star model is from the full ERFA model, and the size of each
// effect, measured over the bundled catalogue. The numbers printed here are the ones quoted in
// docs/astrometry.md; the checks keep them from drifting silently.
#include <QtTest>

#include <erfa.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "sky/catalog.h"
#include "sky/observe.h"
#include "sky_test_util.h"

using namespace starcal;
using namespace starcal::sky;
using namespace skytest;

namespace {

const Site kXian{108.9 * kDeg, 34.2 * kDeg, 400.0};

double angle(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

struct Stats {
  double median = 0, p95 = 0, max = 0;
  std::size_t n = 0;
};

Stats stats(std::vector<double> v) {
  Stats s;
  s.n = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.median = v[v.size() / 2];
  s.p95 = v[std::min(v.size() - 1, static_cast<std::size_t>(0.95 * static_cast<double>(v.size())))];
  s.max = v.back();
  return s;
}

void report(const char* what, const Stats& s) {
  qInfo("%-58s n %5zu  median %9.3f\"  95%% %9.3f\"  max %9.3f\"", what, s.n, s.median, s.p95, s.max);
}

/// ENU of a CIRS direction (ri, di) through astrom (observed, with diurnal aberration).
Vec3 observedEnu(double ri, double di, eraASTROM& astrom) {
  double aob, zob, hob, dob, rob;
  eraAtioq(ri, di, &astrom, &aob, &zob, &hob, &dob, &rob);
  return enuFromAzZenith(aob, zob);
}

}  // namespace

class TestSkyModels : public QObject {
  Q_OBJECT
 private slots:
  void simpleVersusFull() {
    const StarCatalog cat = loadBundledCatalog(bundledPath());
    const std::vector<std::string> epochs = {"2025-06-15T14:00:00Z", "2025-06-15T18:00:00Z", "2025-12-15T12:00:00Z"};
    std::vector<double> dGast, dGmst, dEra, dPn, dPm, dPx, dAb, dUt1, dPolar, dRefr45;
    for (const auto& ep : epochs) {
      const UtcTime t = parseUtcIso8601(ep);
      const ObservingContext ctx(t, kXian);
      const ObservingContext ctxUt1(t, kXian, EarthOrientation{0.05, 0, 0});
      const ObservingContext ctxPolar(t, kXian, EarthOrientation{0, 0.3 * kArcsec, 0.3 * kArcsec});
      eraASTROM astrom;
      double eo;
      eraApco13(t.jd1, t.jd2, 0, kXian.lon, kXian.lat, kXian.height, 0, 0, 0, 0, 0, 0.55, &astrom, &eo);
      double rnpb[3][3];
      eraPnm06a(ctx.tt1(), ctx.tt2(), rnpb);  // GCRS -> true equator and equinox of date
      const Mat3 NPB = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(&rnpb[0][0]);
      for (const auto& s : cat.stars) {
        const ObservedPlace full = ctx.observe(s);
        if (full.elevation < 20.0 * kDeg) continue;
        dGast.push_back(angle(simpleModelEnu(s, kXian, ctx.greenwichApparentSiderealTime()), full.enu) / kArcsec);
        dGmst.push_back(angle(simpleModelEnu(s, kXian, ctx.greenwichMeanSiderealTime()), full.enu) / kArcsec);
        dEra.push_back(angle(simpleModelEnu(s, kXian, ctx.earthRotationAngle()), full.enu) / kArcsec);
        // Simple model plus precession-nutation (true of date), still without proper motion,
        // parallax, aberration, light deflection, polar motion and diurnal aberration.
        const Vec3 r_i(std::cos(s.dec) * std::cos(s.ra), std::cos(s.dec) * std::sin(s.ra), std::sin(s.dec));
        const Vec3 pn = dcmNE(kXian) * dcmEI(ctx.greenwichApparentSiderealTime()) * (NPB * r_i);
        dPn.push_back(angle(pn, full.enu) / kArcsec);
        // Single effects, by switching each off in the full model.
        CatalogStar noPm = s;
        noPm.pmRa = noPm.pmDec = 0;
        dPm.push_back(angle(ctx.observe(noPm).enu, full.enu) / kArcsec);
        CatalogStar noPx = s;
        noPx.parallax = 0;
        dPx.push_back(angle(ctx.observe(noPx).enu, full.enu) / kArcsec);
        // Annual aberration and light deflection: the geometric direction (proper motion and
        // parallax applied, eraPmpx) rotated to CIRS with the bias-precession-nutation matrix.
        double pco[3], c[3], ri, di;
        eraPmpx(s.ra, s.dec, s.pmRa, s.pmDec, s.parallax, s.rv, astrom.pmt, astrom.eb, pco);
        eraRxp(astrom.bpn, pco, c);
        eraC2s(c, &ri, &di);
        dAb.push_back(angle(observedEnu(eraAnp(ri), di, astrom), full.enu) / kArcsec);
        dUt1.push_back(angle(ctxUt1.observe(s).enu, full.enu) / kArcsec);
        dPolar.push_back(angle(ctxPolar.observe(s).enu, full.enu) / kArcsec);
      }
    }
    qInfo(
        "Bundled catalogue (V <= 6.5), site 108.9 E 34.2 N 400 m, stars above 20 deg, epochs 2025-06-15 14h, 18h, "
        "2025-12-15 12h UTC; angle to the full ERFA model (no refraction):");
    const Stats sGast = stats(dGast), sPn = stats(dPn), sEra = stats(dEra);
    report("paper model, J2000 vector, A = GAST (eraGst06a)", sGast);
    report("paper model, J2000 vector, A = GMST (eraGmst06)", stats(dGmst));
    report("paper model, J2000 vector, A = ERA (eraEra00)", sEra);
    report("precession-nutation applied (true of date), nothing else", sPn);
    report("effect of proper motion (2025 - J2000)", stats(dPm));
    report("effect of parallax", stats(dPx));
    report("effect of annual aberration + light deflection", stats(dAb));
    report("effect of 0.05 s UT1-UTC", stats(dUt1));
    report("effect of 0.3\", 0.3\" polar motion", stats(dPolar));
    // Guards on the quoted numbers (ASTROMETRY.md: 18-22 arcmin for the paper's model, 18-21" with
    // precession-nutation only).
    QVERIFY2(sGast.median > 15 * 60 && sGast.max < 25 * 60, qPrintable(QString::number(sGast.median)));
    QVERIFY2(sPn.median > 10 && sPn.median < 30 && sPn.max < 200, qPrintable(QString::number(sPn.median)));
    QVERIFY2(sEra.median < sGast.median, "ERA with a J2000 vector should beat GAST (no precession in RA)");

    // Refraction at 966 hPa, 20 C, RH 0.5, 0.7 um against elevation.
    const UtcTime t = parseUtcIso8601("2025-06-15T14:00:00Z");
    const ObservingContext dry(t, kXian), wet(t, kXian, EarthOrientation{}, Weather{966, 20, 0.5, 0.7});
    const ObservingContext wetCold(t, kXian, EarthOrientation{}, Weather{966, 10, 0.5, 0.7});
    const ObservingContext wetHigh(t, kXian, EarthOrientation{}, Weather{976, 20, 0.5, 0.7});
    for (double el : {80.0, 60.0, 45.0, 30.0, 20.0, 10.0}) {
      // A direction at this elevation: pick the ICRS direction the dry model puts there.
      const double az = 200.0 * kDeg;
      const Vec3 enu(std::cos(el * kDeg) * std::sin(az), std::cos(el * kDeg) * std::cos(az), std::sin(el * kDeg));
      // Observed -> ICRS by ERFA's inverse (eraAtoc13), then forward with and without refraction.
      double rc, dc;
      eraAtoc13("A", az, (90.0 - el) * kDeg, t.jd1, t.jd2, 0, kXian.lon, kXian.lat, kXian.height, 0, 0, 0, 0, 0, 0.55,
                &rc, &dc);
      const Vec3 a = dry.observeDirection(rc, dc).enu, b = wet.observeDirection(rc, dc).enu;
      const double r = angle(a, b) / kArcsec;
      const double dT = (angle(a, wetCold.observeDirection(rc, dc).enu) / kArcsec - r) / -10.0;
      const double dP = (angle(a, wetHigh.observeDirection(rc, dc).enu) / kArcsec - r) / 10.0;
      qInfo("refraction at %4.0f deg elevation: %7.2f\"  (%+.3f\"/hPa, %+.3f\"/K)", el, r, dP, dT);
      QVERIFY(angle(a, enu) < 1e-3 * kArcsec);
      if (el == 45.0) QVERIFY2(std::abs(r - 52.9) < 1.0, qPrintable(QString::number(r)));  // 45.1235 - 45.1088 deg
      dRefr45.push_back(r);
    }
  }
};

QTEST_GUILESS_MAIN(TestSkyModels)
#include "tst_sky_models.moc"
