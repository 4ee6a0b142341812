// SPDX-License-Identifier: GPL-3.0-or-later
// The catalogue star source, pointing plans (point_at), stars per dwell, star availability,
// the sky presets and the empty-frame count.
#include <QtTest>

#include <cmath>
#include <cstdlib>

#include <nlohmann/json.hpp>

#include "observability.h"
#include "pipeline/simulation_run.h"
#include "simulator.h"
#include "sky/catalog_source.h"
#include "sky/pointing.h"
#include "sky/visibility.h"
#include "sky_test_util.h"

using namespace starcal;
using namespace starcal::sky;
using namespace skytest;

namespace {

double angle(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

/// A scenario in catalogue mode with the paper's plan, epoch and site (group 1 otherwise).
Scenario catalogScenario(double fieldDeg, int perFrame) {
  Scenario s = Scenario::preset("paper-group1");
  s.name = "test-catalog";
  s.star.mode = StarMode::Catalog;
  s.star.catalog = kBundledCatalog;
  s.star.fieldX = s.star.fieldY = fieldDeg * kDeg;
  s.star.starsPerFrame = perFrame;
  return s;
}

Segment hold(double d) {
  Segment g;
  g.type = SegmentType::Hold;
  g.duration = d;
  return g;
}

Segment pointAt(const std::string& star, double rateDeg, std::optional<double> accelDeg = 2.0,
                std::optional<double> rollDeg = std::nullopt) {
  Segment g;
  g.type = SegmentType::PointAt;
  g.star = star;
  g.maxRate = rateDeg * kDeg;
  if (accelDeg) g.maxAccel = *accelDeg * kDeg;
  if (rollDeg) g.roll = *rollDeg * kDeg;
  return g;
}

}  // namespace

class TestSkySource : public QObject {
  Q_OBJECT

 private slots:
  void bundledCatalogResolves();
  void advancedContextMatchesFresh();
  void sourceMatchesFullQuery();
  void reportsBrightestN();
  void narrowFieldReportsOne();
  void emptyFramesCounted();
  void sunMaxElevationEmptiesFrames();
  void pointAtAimsBoresight();
  void pointAtWithRoll();
  void pointAtErrors();
  void pointAtJsonRoundTrip();
  void scenarioSkyJsonRoundTrip();
  void simulatorUsesCatalogue();
  void presetsFromFreshClone();
  void narrowFieldFewStars();
  void observabilityWithCatalogue();
};

void TestSkySource::bundledCatalogResolves() {
  const std::string p = resolveCatalogPath(kBundledCatalog);
  QVERIFY2(exists(p), p.c_str());
  QCOMPARE(resolveCatalogPath(""), p);
  QCOMPARE(resolveCatalogPath("/some/other.csv"), std::string("/some/other.csv"));
  const auto a = sharedCatalog(kBundledCatalog), b = sharedCatalog(p);
  QCOMPARE(a.get(), b.get());  // read once
  QCOMPARE(a->size(), std::size_t(8404));
  // STARCAL_CATALOG_DIR wins; a folder without the file falls through to the source tree.
  qputenv("STARCAL_CATALOG_DIR", "/nonexistent-dir");
  QCOMPARE(resolveCatalogPath(kBundledCatalog), p);
  qunsetenv("STARCAL_CATALOG_DIR");
}

// The refresh choice: frames use a context refreshed every 5 s with only Earth rotation advanced.
// Against a fresh eraApco13 context at the frame time, over every 97th bundled star above 5 deg,
// with refraction on and off and with EOP.
void TestSkySource::advancedContextMatchesFresh() {
  const auto cat = sharedCatalog(kBundledCatalog);
  const UtcTime t0 = parseUtcIso8601("2025-06-15T14:00:00Z");
  const Site site{108.9 * kDeg, 34.2 * kDeg, 400.0};
  double worst5 = 0.0, worst10 = 0.0, worst45 = 0.0;
  for (int w = 0; w < 2; ++w) {
    const Weather weather = w ? Weather{966.0, 20.0, 0.5, 0.7} : Weather{};
    const EarthOrientation eo{0.05, 0.2 * kArcsec, 0.35 * kArcsec};
    const ObservingContext base(t0, site, eo, weather);
    for (double dt : {4.999, 9.999, 44.99}) {
      const ObservingContext adv = base.advancedBy(dt);
      const ObservingContext fresh(UtcTime{t0.jd1, t0.jd2 + dt / 86400.0}, site, eo, weather);
      QVERIFY(std::abs(adv.earthRotationAngle() - fresh.earthRotationAngle()) < 1e-12);
      // The Sun and the Moon move among the stars by about 0.04"/s and 0.55"/s: their positions
      // are frozen at the refresh (good for exclusion angles of degrees).
      QVERIFY(angle(adv.sunEnu(), fresh.sunEnu()) < (0.1 + 0.05 * dt) * kArcsec);
      QVERIFY(angle(adv.moonEnu(), fresh.moonEnu()) < (1.0 + 0.7 * dt) * kArcsec);
      for (std::size_t i = 0; i < cat->size(); i += 97) {
        const ObservedPlace f = fresh.observe(cat->stars[i]);
        if (f.elevation < 5.0 * kDeg) continue;
        const double e = angle(adv.observe(cat->stars[i]).enu, f.enu);
        double& worst = dt < 5 ? worst5 : dt < 10 ? worst10 : worst45;
        worst = std::max(worst, e);
      }
    }
  }
  qInfo("advancedBy against a fresh context: max %.4f mas after 5 s, %.4f mas after 10 s, %.4f mas after 45 s",
        worst5 / kMas, worst10 / kMas, worst45 / kMas);
  QVERIFY2(worst5 < 0.15 * kMas, "the default 5 s refresh must stay far below 1 mas");
  QVERIFY2(worst10 < 0.3 * kMas, "10 s");
  QVERIFY2(worst45 < 1.0 * kMas, "the largest refresh interval allowed must stay below 1 mas");
}

// The source's cone pre-selection loses nothing: same stars as sky::starsInField over the full
// catalogue with a fresh context, for pointings all over the sky.
void TestSkySource::sourceMatchesFullQuery() {
  Scenario sc = catalogScenario(10.0, 50);
  sc.sky.pressureHpa = 966.0;
  sc.sky.temperatureC = 20.0;
  CatalogStarSource src(sharedCatalog(sc.star.catalog), catalogSourceConfig(sc));
  const auto cat = sharedCatalog(sc.star.catalog);
  int compared = 0;
  for (int k = 0; k < 24; ++k) {
    const double t = 37.3 * k;
    const double az = (15.0 * k) * kDeg, el = (12.0 + 3.3 * k) * kDeg;
    const Mat3 C = boresightAttitude(az, el, 0.4 * k);
    const std::vector<FieldStar> mine = src.starsInField(t, C);
    const SkyQueryResult ref = sky::starsInField(scenarioContext(sc, t), *cat, C, {sc.star.fieldX, sc.star.fieldY},
                                                 catalogSourceConfig(sc).limits);
    QCOMPARE(mine.size(), ref.stars.size());
    for (std::size_t i = 0; i < mine.size(); ++i) {
      QCOMPARE(mine[i].star->id, ref.stars[i].id);
      const double e = angle(mine[i].r_n, ref.stars[i].enu);
      QVERIFY2(e < 0.15 * kMas, qPrintable(QString("t %1: %2 mas").arg(t).arg(e / kMas)));
      ++compared;
    }
  }
  QVERIFY(compared > 100);
}

void TestSkySource::reportsBrightestN() {
  const Scenario sc = catalogScenario(10.0, 3);
  auto src = makeCatalogStarSource(sc);
  QCOMPARE(src->config().maxStars, 3);
  Rng rng(1);
  std::vector<SkyStar> out;
  const Mat3 C = boresightAttitude(66.9584 * kDeg, 45.1088 * kDeg);  // on Vega
  src->observe(0.0, C, Mat3::Identity(), rng, out);
  const auto all = src->starsInField(0.0, C);
  QVERIFY(all.size() > 3);
  QCOMPARE(out.size(), std::size_t(3));
  QCOMPARE(src->star(out[0].id)->id, std::string("HR7001"));
  for (int i = 0; i < 3; ++i) {
    QCOMPARE(out[i].id, all[i].id);
    QVERIFY(out[i].r_n.isApprox(all[i].r_n, 1e-15));
  }
  QVERIFY(src->star(out[1].id)->vmag <= src->star(out[2].id)->vmag);
  QCOMPARE(src->stats().frames, std::uint64_t(1));
  QCOMPARE(src->stats().emptyFrames, std::uint64_t(0));
  QCOMPARE(src->stats().distinctStars, std::size_t(3));
}

void TestSkySource::narrowFieldReportsOne() {
  const Scenario sc = catalogScenario(1.0, 5);
  auto src = makeCatalogStarSource(sc);
  QCOMPARE(src->config().maxStars, 1);  // narrow: the brightest only
  Rng rng(1);
  std::vector<SkyStar> out;
  src->observe(0.0, boresightAttitude(66.9584 * kDeg, 45.1088 * kDeg), Mat3::Identity(), rng, out);
  QCOMPARE(out.size(), std::size_t(1));
  QCOMPARE(src->star(out[0].id)->id, std::string("HR7001"));
}

// A narrow field at the zenith, then a plan with no star: frames carry no star, the run goes on,
// the count reaches RunResult and the summary.
void TestSkySource::emptyFramesCounted() {
  Scenario sc = catalogScenario(1.0, 1);
  sc.plan = Plan();
  // Zenith at 14:00 UTC holds no V <= 6.5 star within 0.5 deg (checked below).
  sc.plan.segments = {hold(60.0)};
  {
    CatalogStarSource src(sharedCatalog(sc.star.catalog), catalogSourceConfig(sc));
    QVERIFY(src.starsInField(0.0, Mat3::Identity()).empty());
    QVERIFY(src.starsInField(60.0, Mat3::Identity()).empty());
  }
  const RunResult r = runSimulation(sc, 3);
  QVERIFY(!r.cancelled);
  QCOMPARE(r.endTime, 60.0);
  QCOMPARE(r.counters.starFrames, std::uint64_t(60));
  QCOMPARE(r.emptyStarFrames, std::uint64_t(60));
  QCOMPARE(r.counters.starsUsed, std::uint64_t(0));
  const nlohmann::json j = runSummaryJson(r);
  QCOMPARE(j["counters"]["empty_star_frames"].get<std::uint64_t>(), std::uint64_t(60));
  QVERIFY(std::isfinite(r.finalSigma[kAlpha]));
  // Synthetic stars never leave a frame empty.
  const RunResult g = runSimulation(Scenario::preset("paper-group1"), 1);
  QCOMPARE(g.emptyStarFrames, std::uint64_t(0));
  QCOMPARE(runSummaryJson(g)["counters"]["empty_star_frames"].get<std::uint64_t>(), std::uint64_t(0));
}

void TestSkySource::sunMaxElevationEmptiesFrames() {
  Scenario sc = catalogScenario(10.0, 3);
  sc.epochUtc = "2025-06-15T04:44:00Z";  // local noon, Sun at 79 deg
  sc.sky.sunMaxElevation = -12.0 * kDeg;
  sc.sky.sunExclusion = 0.0;
  auto src = makeCatalogStarSource(sc);
  Rng rng(1);
  std::vector<SkyStar> out;
  src->observe(0.0, boresightAttitude(0.0, 60.0 * kDeg), Mat3::Identity(), rng, out);
  QVERIFY(out.empty());
  QCOMPARE(src->stats().emptyFrames, std::uint64_t(1));
}

// point_at puts m-z (the nominal boresight) on the star's observed direction when the turn ends.
void TestSkySource::pointAtAimsBoresight() {
  Scenario sc = catalogScenario(10.0, 3);
  sc.sky.pressureHpa = 966.0;
  sc.plan = Plan();
  sc.plan.segments = {hold(20.0), pointAt("HR7001", 5.0),       hold(30.0), pointAt("alp boo", 3.0, std::nullopt),
                      hold(30.0), pointAt("hr 4905", 4.0, 1.0), hold(10.0)};
  const Scenario r = resolvedPointing(sc);
  QCOMPARE(r.plan.segments.size(), sc.plan.segments.size());
  const Trajectory tr(r.plan);
  const auto cat = sharedCatalog(kBundledCatalog);
  for (std::size_t i : {std::size_t(1), std::size_t(3), std::size_t(5)}) {
    const Segment& g = r.plan.segments[i];
    QCOMPARE(g.type, SegmentType::RotateTo);
    QVERIFY(!g.label.empty());
    const double tEnd = tr.spans()[i].end;
    QVERIFY(tEnd > tr.spans()[i].start + 1.0);  // a real turn
    const Vec3 bore = tr.attitude(tEnd).col(2);
    const Vec3 star = scenarioContext(sc, tEnd).observe(*cat->find(g.star)).enu;
    const double err = angle(bore, star);
    qInfo("point_at %s: boresight %.2e arcsec from the star at the end of the %.1f s turn", g.star.c_str(),
          err / kArcsec, tEnd - tr.spans()[i].start);
    QVERIFY2(err < 1.0 * kArcsec, "boresight not on the star");
    // Smallest turn: about an axis perpendicular to the boresight.
    QVERIFY(std::abs(tr.spans()[i].axis.dot(Vec3::UnitZ())) < 1e-9);
  }
  // The star stays in the (nominal) field during the following dwell.
  const auto dw = starsPerDwell(sc);
  QCOMPARE(dw.size(), std::size_t(4));
  QCOMPARE(dw[1].segment, 2);
  QVERIFY(!dw[1].stars.empty());
  QCOMPARE(dw[1].stars.front().id, std::string("HR7001"));
  QVERIFY(dw[1].stars.front().offset < 0.2 * kDeg);
  QCOMPARE(dw[1].stars.front().visibleFraction, 1.0);
  QCOMPARE(dw[2].stars.front().id, std::string("HR5340"));
  // A plan without point_at is left as it is.
  Scenario g1 = Scenario::preset("paper-group1");
  const Scenario g1r = resolvedPointing(g1);
  QCOMPARE(g1r.plan.toJson(), g1.plan.toJson());
}

void TestSkySource::pointAtWithRoll() {
  Scenario sc = catalogScenario(10.0, 3);
  sc.plan = Plan();
  sc.plan.segments = {pointAt("HR7001", 5.0, 2.0, 30.0), hold(10.0)};
  const Scenario r = resolvedPointing(sc);
  const Trajectory tr(r.plan);
  const double tEnd = tr.spans()[0].end;
  const ObservedPlace p = scenarioContext(sc, tEnd).observe(*sharedCatalog(kBundledCatalog)->find("HR7001"));
  const Mat3 C = tr.attitude(tEnd);
  QVERIFY(angle(C.col(2), p.enu) < 1.0 * kArcsec);
  const Mat3 want = boresightAttitude(p.azimuth, p.elevation, 30.0 * kDeg);
  QVERIFY2((C - want).cwiseAbs().maxCoeff() < 1e-9, "roll convention of boresightAttitude");
}

void TestSkySource::pointAtErrors() {
  Scenario sc = catalogScenario(10.0, 3);
  sc.plan = Plan();
  sc.plan.segments = {hold(5.0), pointAt("HR7001", 5.0), hold(10.0)};
  // Unresolved: Trajectory refuses.
  QString m = inputErrorOf([&] { Trajectory t(sc.plan); });
  QVERIFY2(m.contains("point_at HR7001") && m.contains("resolvePointing"), qPrintable(m));
  // Unknown star.
  sc.plan.segments[1].star = "HR99999";
  m = inputErrorOf([&] { resolvedPointing(sc); });
  QVERIFY2(m.contains("segments[1]") && m.contains("HR99999"), qPrintable(m));
  // Below the horizon: Canopus (HR2326) never rises at 34 N.
  sc.plan.segments[1].star = "HR2326";
  m = inputErrorOf([&] { Simulator s(sc, 1); });
  QVERIFY2(m.contains("elevation mask"), qPrintable(m));
  // Validation.
  sc.plan.segments[1].star = "";
  m = inputErrorOf([&] { sc.plan.validate(); });
  QVERIFY2(m.contains(".star"), qPrintable(m));
  sc.plan.segments[1].star = "HR7001";
  sc.plan.segments[1].maxRate = 0.0;
  m = inputErrorOf([&] { sc.plan.validate(); });
  QVERIFY2(m.contains("max_rate_deg_s"), qPrintable(m));
}

void TestSkySource::pointAtJsonRoundTrip() {
  const nlohmann::json j = nlohmann::json::parse(R"({
    "schema_version": 1,
    "segments": [
      {"type": "hold", "duration_s": 10},
      {"type": "point_at", "star": "HR7001", "max_rate_deg_s": 5, "max_accel_deg_s2": 2, "roll_deg": 15, "label": "Vega"},
      {"type": "point_at", "star": "Arcturus", "max_rate_deg_s": 3},
      {"type": "hold", "duration_s": 60}
    ]})");
  const Plan p = Plan::fromJson(j);
  QCOMPARE(p.segments[1].type, SegmentType::PointAt);
  QCOMPARE(p.segments[1].star, std::string("HR7001"));
  QVERIFY(std::abs(p.segments[1].maxRate - 5.0 * kDeg) < 1e-15);
  QVERIFY(std::abs(*p.segments[1].maxAccel - 2.0 * kDeg) < 1e-15);
  QVERIFY(std::abs(*p.segments[1].roll - 15.0 * kDeg) < 1e-15);
  QVERIFY(!p.segments[2].maxAccel && !p.segments[2].roll);
  const nlohmann::json out = p.toJson();
  QCOMPARE(out["segments"][1]["type"].get<std::string>(), std::string("point_at"));
  QCOMPARE(out["segments"][1]["star"].get<std::string>(), std::string("HR7001"));
  QVERIFY(!out["segments"][2].contains("roll_deg"));
  QCOMPARE(Plan::fromJson(out).toJson(), out);
  // Unknown keys and a missing star are named.
  nlohmann::json bad = j;
  bad["segments"][1]["attitude_deg"] = {0, 0, 0};
  QString m = inputErrorOf([&] { Plan::fromJson(bad); });
  QVERIFY2(m.contains("attitude_deg"), qPrintable(m));
  bad = j;
  bad["segments"][1].erase("star");
  m = inputErrorOf([&] { Plan::fromJson(bad); });
  QVERIFY2(m.contains("segments[1].star"), qPrintable(m));
}

void TestSkySource::scenarioSkyJsonRoundTrip() {
  Scenario s = Scenario::preset("sky-wide");
  s.sky.pressureHpa = 950.0;
  s.sky.sunMaxElevation = -6.0 * kDeg;
  s.sky.polarX = 0.1 * kArcsec;
  s.sky.refreshInterval = 2.5;
  const nlohmann::json j = s.toJson();
  QCOMPARE(j["star_sensor"]["catalog"].get<std::string>(), std::string("bundled"));
  QCOMPARE(j["sky"]["pressure_hpa"].get<double>(), 950.0);
  const Scenario b = Scenario::fromJson(j);
  QCOMPARE(b.toJson(), j);
  QCOMPARE(b.plan.segments[1].type, SegmentType::PointAt);  // kept unresolved in the file
  nlohmann::json bad = j;
  bad["sky"]["refresh_interval_s"] = 0;
  QString m = inputErrorOf([&] { Scenario::fromJson(bad); });
  QVERIFY2(m.contains("sky.refresh_interval_s"), qPrintable(m));
  // A relative catalogue path is relative to the scenario's folder.
  nlohmann::json rel = j;
  rel["star_sensor"]["catalog"] = "cats/my.csv";
  QCOMPARE(Scenario::fromJson(rel, "scenario", "/data/run1").star.catalog, std::string("/data/run1/cats/my.csv"));
}

// Truth and filter use the same r_n (SkyStar.r_n becomes StarMeasurement.r_n): the measured
// vector differs from C_s_n r_n by the noise only.
void TestSkySource::simulatorUsesCatalogue() {
  const Scenario sc = Scenario::preset("sky-wide");
  Simulator sim(sc, 5);
  QCOMPARE(sim.scenario().plan.segments[1].type, SegmentType::RotateTo);  // resolved
  auto* src = dynamic_cast<CatalogStarSource*>(&sim.starSource());
  QVERIFY(src);
  const Mat3 C_m_s = installationDcm(sim.truth().installation);
  ImuSample s;
  int frames = 0;
  double worst = 0.0;
  while (sim.next(s) && frames < 150) {
    if (!sim.starFrameDue()) continue;
    const StarFrame f = sim.starFrame();
    ++frames;
    const Mat3 C_s_n = (sim.trueAttitude() * C_m_s).transpose();
    for (const StarMeasurement& m : f.stars) {
      QVERIFY(src->star(m.id));
      worst = std::max(worst, angle(m.r_s, C_s_n * m.r_n));
    }
  }
  QCOMPARE(frames, 150);
  QVERIFY2(worst < 10.0 * sc.star.noiseX, "r_s must be the true sensor view of r_n plus noise");
  QVERIFY(src->stats().starsReported >= 3u * 140u);
}

void TestSkySource::presetsFromFreshClone() {
  const auto names = Scenario::presetNames();
  QVERIFY(std::find(names.begin(), names.end(), "sky-wide") != names.end());
  QVERIFY(std::find(names.begin(), names.end(), "sky-narrow") != names.end());
  for (const char* n : {"sky-wide", "sky-narrow"}) {
    const Scenario s = Scenario::preset(n);
    QVERIFY(!Scenario::presetDescription(n).empty());
    QCOMPARE(s.star.mode, StarMode::Catalog);
    QCOMPARE(s.star.catalog, std::string(kBundledCatalog));
    QCOMPARE(s.epochUtc, std::string("2025-06-15T14:00:00Z"));
    QVERIFY(std::abs(s.site.lon - 108.9 * kDeg) < 1e-12);
    // Every pointed dwell sees its star; the targets are high in the sky.
    const auto dw = starsPerDwell(s);
    const Scenario r = resolvedPointing(s);
    for (const DwellStars& d : dw) {
      if (d.segment == 0) continue;  // the first dwell at the zenith
      QVERIFY2(!d.stars.empty(), qPrintable(QString("%1 dwell %2 sees no star").arg(n).arg(d.segment)));
      const std::string& target = r.plan.segments[static_cast<std::size_t>(d.segment - 1)].star;
      QVERIFY(std::any_of(d.stars.begin(), d.stars.end(), [&](const DwellStar& x) { return x.id == target; }));
      const ObservedPlace p = scenarioContext(s, d.start).observe(*sharedCatalog(kBundledCatalog)->find(target));
      QVERIFY2(p.elevation > 40.0 * kDeg, target.c_str());
    }
  }
  const Scenario w = Scenario::preset("sky-wide");
  QCOMPARE(w.star.starsPerFrame, 3);
  QVERIFY(std::abs(w.star.fieldX - 10.0 * kDeg) < 1e-12);
  const Scenario nw = Scenario::preset("sky-narrow");
  QVERIFY(std::abs(nw.star.fieldX - 1.0 * kDeg) < 1e-12);
}

// A narrow 1x1 deg field with the bundled catalogue: few stars, and StarCal says so.
void TestSkySource::narrowFieldFewStars() {
  Scenario sc = catalogScenario(1.0, 1);  // paper plan: zenith, heading turn, roll
  const StarAvailability a = assessStarAvailability(sc);
  QVERIFY(a.catalogMode);
  QVERIFY(a.few);
  QVERIFY(!a.ok);
  QVERIFY2(std::abs(a.expectedInField - 0.204) < 0.01, qPrintable(QString::number(a.expectedInField)));
  QCOMPARE(a.catalogStars, std::size_t(8404));
  QVERIFY(a.emptyDwells > 0);
  const QString msg = QString::fromStdString(a.message), fix = QString::fromStdString(a.suggestion);
  qInfo("%s | %s", qPrintable(msg), qPrintable(fix));
  QVERIFY2(msg.contains("1x1 deg field") && msg.contains("holds 0.2 stars"), qPrintable(msg));
  // The catalogue by its name, not the path it was found at on this machine (issue 28).
  QVERIFY2(msg.contains("the bundled BSC5 catalogue") && !msg.contains(QLatin1Char('/')), qPrintable(msg));
  QVERIFY2(fix.contains("kstars-data") && fix.contains("stellarium-data") && fix.contains("point_at"), qPrintable(fix));
  // The run itself reports the empty frames.
  const RunResult r = runSimulation(sc, 1);
  qInfo("1x1 deg, paper plan: %llu of %llu frames empty", static_cast<unsigned long long>(r.emptyStarFrames),
        static_cast<unsigned long long>(r.counters.starFrames));
  QVERIFY(r.emptyStarFrames > 0);
  // A wide field is fine; the pointing preset is too, but the field is still small for the catalogue.
  const StarAvailability w = assessStarAvailability(catalogScenario(10.0, 3));
  QVERIFY(w.ok && !w.few);
  QVERIFY(w.expectedInField > 19.0);
  // An average number of stars, written as one (issue 28: "20.32 stars").
  QVERIFY2(QString::fromStdString(w.message).contains("holds 20 stars"), w.message.c_str());
  const StarAvailability n = assessStarAvailability(Scenario::preset("sky-narrow"));
  QVERIFY(n.few);
  QCOMPARE(n.emptyDwells, std::size_t(1));  // only the zenith dwell
  // Synthetic stars: nothing to say.
  QVERIFY(assessStarAvailability(Scenario::preset("paper-group2")).ok);
}

void TestSkySource::observabilityWithCatalogue() {
  ObservabilityOptions o;
  o.historyInterval = 0.0;
  auto find = [](const ObservabilityReport& r, const std::string& code) {
    return std::find_if(r.checks.begin(), r.checks.end(), [&](const PlanCheck& c) { return c.code == code; });
  };
  const ObservabilityReport narrow = analyzeObservability(catalogScenario(1.0, 1), o);
  auto c = find(narrow, "few_catalog_stars");
  QVERIFY(c != narrow.checks.end());
  QCOMPARE(c->severity, std::string("warning"));
  QVERIFY(QString::fromStdString(c->fix).contains("kstars"));
  const ObservabilityReport wide = analyzeObservability(Scenario::preset("sky-wide"), o);
  QVERIFY(find(wide, "few_catalog_stars") == wide.checks.end());
  QVERIFY(wide.segments.back().starSightings > 2000);
  QCOMPARE(wide.segments.size(), Scenario::preset("sky-wide").plan.segments.size());
  const ObservabilityReport sn = analyzeObservability(Scenario::preset("sky-narrow"), o);
  c = find(sn, "few_catalog_stars");
  QVERIFY(c != sn.checks.end());
  QCOMPARE(c->severity, std::string("warning"));  // the zenith dwell sees nothing
  // The prediction agrees with the filter: alpha_x within 20 %.
  const RunResult r = runSimulation(Scenario::preset("sky-wide"), 1);
  const double ratio = wide.finalSigma[kAlpha] / r.finalSigma[kAlpha];
  QVERIFY2(ratio > 0.8 && ratio < 1.25, qPrintable(QString::number(ratio)));
}

QTEST_GUILESS_MAIN(TestSkySource)
#include "tst_sky_source.moc"
