// SPDX-License-Identifier: GPL-3.0-or-later
#include <QtTest>
#include <QTemporaryDir>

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
  void alignmentAndDeviceKeysRoundTrip() {
    const Scenario s = Scenario::fromJson(json::parse(R"({"preset":"sky-wide","alignment":"from_data","device":{"star_vectors":"geometric"}})"));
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
    const Scenario s = Scenario::fromJson(json::parse(R"({"preset":"paper-group1","verdict":{"alpha_tolerance_arcsec":2.5}})"));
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
    const Scenario s = Scenario::fromJson(json::parse(R"({"preset":"paper-group1","seed":42,"imu":{"gyro_bias_deg_h":[0.02,0,0]}})"));
    QCOMPARE(s.seed, std::uint64_t(42));
    QVERIFY(std::abs(s.imu.gyroBias.x() / units::kDegPerHour - 0.02) < 1e-15);
    QVERIFY(std::abs(s.imu.accelBias.x() / units::kMicroG - 50) < 1e-12);
  }
  void errorsNameField_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("expected");
    QTest::newRow("lat") << R"({"site":{"lat_deg":95}})" << "scenario.site.lat_deg";
    QTest::newRow("unit") << R"({"imu":{"gyro_bias_deg_h":"0.01"}})" << "scenario.imu.gyro_bias_deg_h: expected a number or an array";
    QTest::newRow("typo") << R"({"imu":{"gyro_bias":0.01}})" << "scenario.imu.gyro_bias: unknown field";
    QTest::newRow("noise") << R"({"star_sensor":{"noise_arcsec_3sigma":0}})" << "scenario.star_sensor.noise_arcsec_3sigma";
    QTest::newRow("mode") << R"({"star_sensor":{"mode":"random"}})" << "scenario.star_sensor.mode: expected";
    QTest::newRow("epoch") << R"({"epoch_utc":"yesterday"})" << "scenario.epoch_utc: expected a UTC time";
    QTest::newRow("model") << R"({"filter":{"measurement_model":"ukf"}})" << "scenario.filter.measurement_model";
    QTest::newRow("plan") << R"({"plan":{"segments":[{"type":"hold"}]}})" << "scenario.plan.segments[0] (hold).duration_s";
    QTest::newRow("field") << R"({"star_sensor":{"field_deg":[10]}})" << "scenario.star_sensor.field_deg";
    QTest::newRow("seed") << R"({"seed":-3})" << "scenario.seed: expected a non-negative integer";
    QTest::newRow("p0 zero") << R"({"filter":{"p0":{"alpha_arcsec":[10,0,10]}}})" << "scenario.filter.p0.alpha_arcsec: expected positive";
    QTest::newRow("q negative") << R"({"filter":{"q":{"arw_deg_sqrt_h":[-1,0,0]}}})" << "scenario.filter.q.arw_deg_sqrt_h: expected non-negative";
    QTest::newRow("r zero") << R"({"filter":{"r":{"star_noise_arcsec_3sigma":0}}})" << "scenario.filter.r.star_noise_arcsec_3sigma";
    QTest::newRow("alignment") << R"({"alignment":"truth"})" << "scenario.alignment: expected \"given\" or \"from_data\"";
    QTest::newRow("star vectors") << R"({"device":{"star_vectors":"apparent"}})" << "scenario.device.star_vectors: expected";
    QTest::newRow("device key") << R"({"device":{"vectors":"observed"}})" << "scenario.device.vectors: unknown field";
    QTest::newRow("tolerance") << R"({"verdict":{"alpha_tolerance_arcsec":0}})" << "scenario.verdict.alpha_tolerance_arcsec: expected a tolerance";
    QTest::newRow("tolerance key") << R"({"verdict":{"tolerance":5}})" << "scenario.verdict.tolerance: unknown field";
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
