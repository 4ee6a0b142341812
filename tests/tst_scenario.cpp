// SPDX-License-Identifier: GPL-3.0-or-later
#include <QTemporaryDir>
#include <QtTest>

#include <nlohmann/json.hpp>

#include "scenario.h"
#include "units.h"

using namespace starcal;
using nlohmann::json;

class TstScenario : public QObject {
  Q_OBJECT
 private slots:
  void presetsFollowTable1() {
    QVERIFY(Scenario::presetNames().size() >= 6);
    const Scenario g1 = Scenario::preset("paper-group1");
    QVERIFY(std::abs(g1.site.lon / units::kDeg - 108.9) < 1e-12 && std::abs(g1.site.lat / units::kDeg - 34.2) < 1e-12);
    QCOMPARE(g1.site.height, 400.0);
    QVERIFY(std::abs(g1.star.installation.z() / units::kArcmin - 20.0) < 1e-12);  // (10, 10, 20) read as arcmin
    QVERIFY(std::abs(g1.imu.arw.x() / units::kDegPerSqrtHour - 0.005) < 1e-15);
    QVERIFY(std::abs(g1.imu.vrw.x() / units::kMicroGPerSqrtHz - 10.0) < 1e-12);
    QVERIFY(std::abs(g1.star.noiseX / units::kArcsec - 1.0) < 1e-12);  // 3" (3 sigma)
    QVERIFY(std::abs(Scenario::preset("paper-group5").star.noiseX / units::kArcsec - 5.0) < 1e-12);
    QVERIFY(std::abs(Scenario::preset("paper-group4").imu.gyroBias.x() / units::kDegPerHour - 0.003) < 1e-15);
    QCOMPARE(Scenario::preset("paper-group3").star.mode, StarMode::Boresight);
    QVERIFY(std::abs(Scenario::preset("paper-group2").star.fieldX / units::kDeg - 1.0) < 1e-12);
    try {
      Scenario::preset("paper-group9");
      QFAIL("no error");
    } catch (const InputError& e) {
      QVERIFY(QString(e.what()).contains("paper-group1"));
    }
  }
  void roundTrip() {
    for (const auto& n : Scenario::presetNames()) {
      const Scenario a = Scenario::preset(n);
      QTemporaryDir dir;
      const std::string f = dir.filePath("s.json").toStdString();
      a.save(f);
      const Scenario b = Scenario::load(f);
      QCOMPARE(QString::fromStdString(b.toJson().dump()), QString::fromStdString(a.toJson().dump()));
    }
  }
  void roundTripEveryFieldNonDefault() {
    // Every field away from its default, saved and loaded, compared field by field with what
    // was set (not toJson with toJson: a field that toJson drops or fromJson ignores fails).
    using namespace units;
    Scenario a;
    a.name = "every-field";
    a.description = "non-default";
    a.site = Site{-71.5 * kDeg, -24.6 * kDeg, 2635.0};
    a.epochUtc = "2026-03-01T02:03:04.5Z";
    a.seed = 987654321;
    a.truth = TruthMode::Drawn;
    a.imu.rateHz = 400;
    a.imu.gyroBias = Vec3(0.1, -0.2, 0.3) * kDegPerHour;
    a.imu.arw = Vec3(0.01, 0.02, 0.03) * kDegPerSqrtHour;
    a.imu.accelBias = Vec3(10, -20, 30) * kMicroG;
    a.imu.vrw = Vec3(1, 2, 3) * kMicroGPerSqrtHz;
    a.star.fieldX = 8 * kDeg;
    a.star.fieldY = 6 * kDeg;
    a.star.rateHz = 4;
    a.star.changeInterval = 7;
    a.star.installation = Vec3(1, -2, 3) * kArcmin;
    a.star.noiseX = 2 * kArcsec;
    a.star.noiseY = 3 * kArcsec;
    a.star.mode = StarMode::Catalog;
    a.star.starsPerFrame = 5;
    a.star.catalog = "/data/catalogue.csv";
    a.star.magnitudeLimit = 5.5;
    a.misalignment = Vec3(0.02, -0.03, 0.04) * kDeg;
    a.zeroVelocityInterval = 2.5;
    a.zeroVelocitySigma = 0.002;
    a.filter.model = MeasurementModel::PaperLinear;
    a.filter.paperPrintedM1Sign = true;
    a.filter.p0Phi = Vec3(10, 20, 30) * kArcsec;
    a.filter.p0Dv = Vec3(0.1, 0.2, 0.3);
    a.filter.p0Eps = Vec3(0.1, 0.2, 0.3) * kDegPerHour;
    a.filter.p0Nabla = Vec3(11, 22, 33) * kMicroG;
    a.filter.p0Alpha = Vec3(100, 200, 300) * kArcsec;
    a.filter.arw = Vec3(0.004, 0.005, 0.006) * kDegPerSqrtHour;
    a.filter.vrw = Vec3(4, 5, 6) * kMicroGPerSqrtHz;
    a.filter.starNoise = 1.5 * kArcsec;
    a.filter.covarianceInterval = 0.5;
    a.filter.gateChi2 = 16;
    Plan p;
    p.initialAttitude = Euler{1 * kDeg, 2 * kDeg, 3 * kDeg};
    Segment h;
    h.type = SegmentType::Hold;
    h.duration = 42;
    p.segments = {h};
    a.plan = p;
    a.sky.elevationMask = 15 * kDeg;
    a.sky.sunExclusion = 40 * kDeg;
    a.sky.moonExclusion = 12 * kDeg;
    a.sky.sunMaxElevation = -12 * kDeg;
    a.sky.pressureHpa = 750;
    a.sky.temperatureC = -5;
    a.sky.humidity = 0.2;
    a.sky.wavelengthUm = 0.7;
    a.sky.ut1MinusUtc = 0.1;
    a.sky.polarX = 0.1 * kArcsec;
    a.sky.polarY = 0.3 * kArcsec;
    a.sky.eopFile = "/data/finals2000A.all";
    a.sky.refreshInterval = 7;
    a.lsqBaseline = true;
    a.alignment = AlignmentMode::FromData;
    a.starVectors = StarVectors::Astrometric;
    a.validate();
    QTemporaryDir dir;
    const std::string f = dir.filePath("all.json").toStdString();
    a.save(f);
    const Scenario b = Scenario::load(f);
    auto near = [](double x, double y) { return std::abs(x - y) <= 1e-12 * std::max(1.0, std::abs(y)); };
    auto near3 = [&](const Vec3& x, const Vec3& y) {
      return near(x.x(), y.x()) && near(x.y(), y.y()) && near(x.z(), y.z());
    };
    auto near3o = [&](const std::optional<Vec3>& x, const std::optional<Vec3>& y) { return x && y && near3(*x, *y); };
    QCOMPARE(b.name, a.name);
    QCOMPARE(b.description, a.description);
    QVERIFY(near(b.site.lon, a.site.lon) && near(b.site.lat, a.site.lat) && near(b.site.height, a.site.height));
    QCOMPARE(b.epochUtc, a.epochUtc);
    QCOMPARE(b.seed, a.seed);
    QVERIFY(b.truth == a.truth);
    QVERIFY(near(b.imu.rateHz, a.imu.rateHz));
    QVERIFY(near3(b.imu.gyroBias, a.imu.gyroBias) && near3(b.imu.arw, a.imu.arw));
    QVERIFY(near3(b.imu.accelBias, a.imu.accelBias) && near3(b.imu.vrw, a.imu.vrw));
    QVERIFY(near(b.star.fieldX, a.star.fieldX) && near(b.star.fieldY, a.star.fieldY));
    QVERIFY(near(b.star.rateHz, a.star.rateHz) && near(b.star.changeInterval, a.star.changeInterval));
    QVERIFY(near3(b.star.installation, a.star.installation));
    QVERIFY(near(b.star.noiseX, a.star.noiseX) && near(b.star.noiseY, a.star.noiseY));
    QVERIFY(b.star.mode == a.star.mode);
    QCOMPARE(b.star.starsPerFrame, a.star.starsPerFrame);
    QCOMPARE(b.star.catalog, a.star.catalog);
    QVERIFY(near(b.star.magnitudeLimit, a.star.magnitudeLimit));
    QVERIFY(near3(b.misalignment, a.misalignment));
    QVERIFY(near(b.zeroVelocityInterval, a.zeroVelocityInterval) && near(b.zeroVelocitySigma, a.zeroVelocitySigma));
    QVERIFY(b.filter.model == a.filter.model);
    QCOMPARE(b.filter.paperPrintedM1Sign, a.filter.paperPrintedM1Sign);
    QVERIFY(near3o(b.filter.p0Phi, a.filter.p0Phi) && near3o(b.filter.p0Dv, a.filter.p0Dv));
    QVERIFY(near3o(b.filter.p0Eps, a.filter.p0Eps) && near3o(b.filter.p0Nabla, a.filter.p0Nabla));
    QVERIFY(near3o(b.filter.p0Alpha, a.filter.p0Alpha));
    QVERIFY(near3o(b.filter.arw, a.filter.arw) && near3o(b.filter.vrw, a.filter.vrw));
    QVERIFY(b.filter.starNoise && near(*b.filter.starNoise, *a.filter.starNoise));
    QVERIFY(near(b.filter.covarianceInterval, a.filter.covarianceInterval) &&
            near(b.filter.gateChi2, a.filter.gateChi2));
    QCOMPARE(b.plan.segments.size(), std::size_t(1));
    QVERIFY(b.plan.segments[0].duration && near(*b.plan.segments[0].duration, 42));
    QVERIFY(near(b.plan.initialAttitude.pitch, a.plan.initialAttitude.pitch) &&
            near(b.plan.initialAttitude.roll, a.plan.initialAttitude.roll) &&
            near(b.plan.initialAttitude.yaw, a.plan.initialAttitude.yaw));
    QVERIFY(near(b.sky.elevationMask, a.sky.elevationMask) && near(b.sky.sunExclusion, a.sky.sunExclusion));
    QVERIFY(near(b.sky.moonExclusion, a.sky.moonExclusion));
    QVERIFY(b.sky.sunMaxElevation && near(*b.sky.sunMaxElevation, *a.sky.sunMaxElevation));
    QVERIFY(near(b.sky.pressureHpa, a.sky.pressureHpa) && near(b.sky.temperatureC, a.sky.temperatureC));
    QVERIFY(near(b.sky.humidity, a.sky.humidity) && near(b.sky.wavelengthUm, a.sky.wavelengthUm));
    QVERIFY(near(b.sky.ut1MinusUtc, a.sky.ut1MinusUtc));
    QVERIFY(near(b.sky.polarX, a.sky.polarX) && near(b.sky.polarY, a.sky.polarY));
    QCOMPARE(b.sky.eopFile, a.sky.eopFile);
    QVERIFY(near(b.sky.refreshInterval, a.sky.refreshInterval));
    QCOMPARE(b.lsqBaseline, a.lsqBaseline);
    QVERIFY(b.alignment == a.alignment);
    QVERIFY(b.starVectors == a.starVectors);
    // The boresight radius is saved in boresight mode.
    Scenario c = Scenario::preset("paper-group3");
    c.star.boresightRadius = 7 * kArcsec;
    QVERIFY(near(Scenario::fromJson(c.toJson()).star.boresightRadius, c.star.boresightRadius));
  }
  void alignmentAndDeviceKeysRoundTrip() {
    const Scenario s = Scenario::fromJson(
        json::parse(R"({"preset":"sky-wide","alignment":"from_data","device":{"star_vectors":"geometric"}})"));
    QVERIFY(s.alignment == AlignmentMode::FromData);
    QVERIFY(s.starVectors == StarVectors::Geometric);
    const Scenario b = Scenario::fromJson(s.toJson());
    QVERIFY(b.alignment == AlignmentMode::FromData);
    QVERIFY(b.starVectors == StarVectors::Geometric);
    // Defaults stay out of the JSON (older files and tools see what they saw).
    const json d = Scenario::preset("paper-group1").toJson();
    QVERIFY(!d.contains("alignment") && !d.contains("device"));
  }
  void verdictToleranceRoundTrips() {
    // The operator's tolerance on alpha: a default of 10", kept in the scenario when changed.
    const Scenario d = Scenario::preset("paper-group1");
    QCOMPARE(d.alphaTolerance / units::kArcsec, Scenario::kDefaultAlphaToleranceArcsec);
    QVERIFY(!d.toJson().contains("verdict"));
    const Scenario s =
        Scenario::fromJson(json::parse(R"({"preset":"paper-group1","verdict":{"alpha_tolerance_arcsec":2.5}})"));
    QVERIFY(std::abs(s.alphaTolerance / units::kArcsec - 2.5) < 1e-12);
    const json j = s.toJson();
    QCOMPARE(j["verdict"]["alpha_tolerance_arcsec"].get<double>(), 2.5);
    QVERIFY(std::abs(Scenario::fromJson(j).alphaTolerance - s.alphaTolerance) < 1e-18);
    QTemporaryDir dir;
    const std::string f = dir.filePath("t.json").toStdString();
    s.save(f);
    QVERIFY(std::abs(Scenario::load(f).alphaTolerance - s.alphaTolerance) < 1e-18);
  }
  void presetOverride() {
    const Scenario s =
        Scenario::fromJson(json::parse(R"({"preset":"paper-group1","seed":42,"imu":{"gyro_bias_deg_h":[0.02,0,0]}})"));
    QCOMPARE(s.seed, std::uint64_t(42));
    QVERIFY(std::abs(s.imu.gyroBias.x() / units::kDegPerHour - 0.02) < 1e-15);
    QVERIFY(std::abs(s.imu.accelBias.x() / units::kMicroG - 50) < 1e-12);
  }
  void errorsNameField_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("expected");
    QTest::newRow("lat") << R"({"site":{"lat_deg":95}})"
                         << "scenario.site.lat_deg";
    QTest::newRow("unit") << R"({"imu":{"gyro_bias_deg_h":"0.01"}})"
                          << "scenario.imu.gyro_bias_deg_h: expected a number or an array";
    QTest::newRow("typo") << R"({"imu":{"gyro_bias":0.01}})"
                          << "scenario.imu.gyro_bias: unknown field";
    QTest::newRow("noise") << R"({"star_sensor":{"noise_arcsec_3sigma":0}})"
                           << "scenario.star_sensor.noise_arcsec_3sigma";
    QTest::newRow("mode") << R"({"star_sensor":{"mode":"random"}})"
                          << "scenario.star_sensor.mode: expected";
    QTest::newRow("epoch") << R"({"epoch_utc":"yesterday"})"
                           << "scenario.epoch_utc: expected a UTC time";
    QTest::newRow("model") << R"({"filter":{"measurement_model":"ukf"}})"
                           << "scenario.filter.measurement_model";
    QTest::newRow("plan") << R"({"plan":{"segments":[{"type":"hold"}]}})"
                          << "scenario.plan.segments[0] (hold).duration_s";
    QTest::newRow("field") << R"({"star_sensor":{"field_deg":[10]}})"
                           << "scenario.star_sensor.field_deg";
    QTest::newRow("seed") << R"({"seed":-3})"
                          << "scenario.seed: expected a non-negative integer";
    QTest::newRow("p0 zero") << R"({"filter":{"p0":{"alpha_arcsec":[10,0,10]}}})"
                             << "scenario.filter.p0.alpha_arcsec: expected positive";
    QTest::newRow("q negative") << R"({"filter":{"q":{"arw_deg_sqrt_h":[-1,0,0]}}})"
                                << "scenario.filter.q.arw_deg_sqrt_h: expected non-negative";
    QTest::newRow("r zero") << R"({"filter":{"r":{"star_noise_arcsec_3sigma":0}}})"
                            << "scenario.filter.r.star_noise_arcsec_3sigma";
    QTest::newRow("alignment") << R"({"alignment":"truth"})"
                               << "scenario.alignment: expected \"given\" or \"from_data\"";
    QTest::newRow("star vectors") << R"({"device":{"star_vectors":"apparent"}})"
                                  << "scenario.device.star_vectors: expected";
    QTest::newRow("device key") << R"({"device":{"vectors":"observed"}})"
                                << "scenario.device.vectors: unknown field";
    QTest::newRow("tolerance") << R"({"verdict":{"alpha_tolerance_arcsec":0}})"
                               << "scenario.verdict.alpha_tolerance_arcsec: expected a tolerance";
    QTest::newRow("tolerance key") << R"({"verdict":{"tolerance":5}})"
                                   << "scenario.verdict.tolerance: unknown field";
  }
  void errorsNameField() {
    QFETCH(QString, text);
    QFETCH(QString, expected);
    try {
      Scenario::fromJson(json::parse(text.toStdString()));
      QFAIL("no error");
    } catch (const InputError& e) {
      QVERIFY2(QString(e.what()).contains(expected), e.what());
    }
  }
  void planFileRelativeToScenario() {
    QTemporaryDir dir;
    Plan::paperDefault().save(dir.filePath("p.json").toStdString());
    QFile f(dir.filePath("s.json"));
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(R"({"preset":"paper-group2","plan_file":"p.json"})");
    f.close();
    const Scenario s = Scenario::load(dir.filePath("s.json").toStdString());
    QCOMPARE(int(s.plan.segments.size()), 7);
    QFile g(dir.filePath("bad.json"));
    QVERIFY(g.open(QIODevice::WriteOnly));
    g.write(R"({"plan_file":"missing.json"})");
    g.close();
    try {
      Scenario::load(dir.filePath("bad.json").toStdString());
      QFAIL("no error");
    } catch (const InputError& e) {
      QVERIFY2(QString(e.what()).contains("missing.json: cannot open"), e.what());
    }
  }
};

QTEST_GUILESS_MAIN(TstScenario)
#include "tst_scenario.moc"
