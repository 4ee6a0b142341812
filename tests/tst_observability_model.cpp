// SPDX-License-Identifier: GPL-3.0-or-later
// The observability prediction over the whole IMU model (model "scale_misalignment", issue 27):
// the predicted sigma of every state against the filter's own covariance after a run, the plan
// checks that name the IMU model's states a plan leaves weak with the motion that shows them, and
// the JSON's extra states.
#include <QtTest>

#include <string>

#include <nlohmann/json.hpp>

#include "observability.h"
#include "pipeline/simulation_run.h"
#include "plan_test_util.h"
#include "run_result.h"
#include "states.h"
#include "units.h"

using namespace starcal;
using starcal::test::hold;
using starcal::test::rot;
using starcal::test::withPlan;

namespace {

Scenario fullModel(std::vector<Segment> segs) {
  Scenario sc = withPlan("paper-group1", std::move(segs));
  sc.model.model = ImuModel::ScaleMisalignment;
  return sc;
}

/// The check of `code` that names state `state`, or null.
const PlanCheck* checkNaming(const ObservabilityReport& r, const std::string& code, int state) {
  for (const auto& c : r.checks)
    if (c.code == code && std::find(c.states.begin(), c.states.end(), state) != c.states.end()) return &c;
  return nullptr;
}

/// Turns about x and y only (never about z), each followed by a dwell; 800 s.
std::vector<Segment> noTurnAboutZ() {
  return {hold(150),        rot("x", 10, 18), hold(150),        rot("y", 10, 18), hold(150),
          rot("x", -10, 9), hold(150),        rot("y", -10, 9), hold(146)};
}

}  // namespace

class TstObservabilityModel : public QObject {
  Q_OBJECT
 private slots:
  void predictionMatchesTheFilterRun() {
    // One simulated run of the 30-state filter along a plan that turns about the three axes: the
    // filter's final covariance (its own linearisation, at its estimate) against the prediction
    // (at the truth). A prediction that left out the IMU model's columns would keep Kg and Ka at
    // their prior (100 ppm, 100 arcsec) while the filter learns them.
    Scenario sc = fullModel({hold(120), rot("z", 10, 18), hold(120), rot("x", 10, 18), hold(120), rot("y", 10, 18),
                             hold(120), rot("x", 10, 9), hold(120), rot("z", -10, 9), hold(128)});
    sc.imu.errors.Kg(2, 2) = 200e-6;
    sc.imu.errors.Kg(0, 1) = 50 * units::kArcsec;
    sc.imu.errors.Ka(1, 0) = 40 * units::kArcsec;
    const ObservabilityReport pred = analyzeObservability(sc);
    QCOMPARE(pred.layout.size(), 30);
    QCOMPARE(static_cast<int>(pred.finalSigmaExtra.size()), 15);
    const RunResult run = runSimulation(sc, 7);
    QCOMPARE(run.finalCovariance.rows(), 30);
    double worst = 1.0;
    for (int k = 0; k < 30; ++k) {
      if (k >= kDv && k < kEps) continue;
      const double filterSigma = std::sqrt(run.finalCovariance(k, k));
      const double ratio = pred.finalSigmaOf(k) / filterSigma;
      qInfo("%-8s predicted %.4g, filter %.4g %s (ratio %.3f, degree %.3g)", pred.layout.name(k).data(),
            pred.finalSigmaOf(k) * pred.layout.scale(k), filterSigma * pred.layout.scale(k), pred.layout.unit(k).data(),
            ratio, pred.finalDegreeOf(k));
      if (std::abs(std::log(ratio)) > std::abs(std::log(worst))) worst = ratio;
      QVERIFY2(ratio > 0.9 && ratio < 1.1, qPrintable(QString("%1 ratio %2").arg(k).arg(ratio)));
    }
    qInfo("worst ratio predicted / filter sigma: %.4f", worst);
    // The plan turns about every axis: the IMU model is learned (Kg_zz from 100 ppm to a few).
    QVERIFY(pred.finalDegreeOf(pred.layout.index("Kg_zz")) > 10.0);
    QVERIFY(!checkNaming(pred, "imu_model_state_weak", pred.layout.index("Kg_zz")));
  }

  void kgZzNeedsATurnAboutZ() {
    // No turn about z: Kg_zz (and the z column, Kg_xz and Kg_yz) stays near its prior, and the
    // check names it with the turn it lacks.
    const Scenario a = fullModel(noTurnAboutZ());
    const ObservabilityReport ra = analyzeObservability(a);
    const int zz = ra.layout.index("Kg_zz");
    QVERIFY(zz >= kNumStates);
    qInfo("Kg_zz without a turn about z: sigma %.4g ppm (degree %.3g)", ra.finalSigmaOf(zz) * 1e6,
          ra.finalDegreeOf(zz));
    const PlanCheck* c = checkNaming(ra, "imu_model_state_weak", zz);
    QVERIFY(c);
    QCOMPARE(c->severity, std::string("warning"));
    QVERIFY2(c->fix.find("Kg_zz needs a rotation about z of at least 180 deg measured by stars before and after it") !=
                 std::string::npos,
             c->fix.c_str());
    QVERIFY2(c->message.find("turns 0 deg about z") != std::string::npos, c->message.c_str());
    for (const char* n : {"Kg_xz", "Kg_yz"}) {
      const PlanCheck* cz = checkNaming(ra, "imu_model_state_weak", ra.layout.index(n));
      QVERIFY2(cz, n);
      QVERIFY(cz->fix.find("rotation about z sensed by gyro") != std::string::npos);
    }
    // The x and y columns are seen (turns about x and y): not named.
    for (const char* n : {"Kg_xx", "Kg_yy", "Kg_zx", "Kg_zy"})
      QVERIFY2(!checkNaming(ra, "imu_model_state_weak", ra.layout.index(n)), n);
    // The JSON names the check's state by its name.
    bool named = false;
    const nlohmann::json ja = observabilityJson(ra);
    for (const auto& jc : ja.at("checks"))
      named = named || (jc.at("code") == "imu_model_state_weak" && jc.at("states")[0] == "Kg_zz");
    QVERIFY(named);

    // The same plan with a 180 deg turn about z (and a dwell after it) in the last dwell.
    std::vector<Segment> segs = noTurnAboutZ();
    segs.back() = hold(60);
    segs.push_back(rot("z", 10, 18));
    segs.push_back(hold(68));
    const ObservabilityReport rb = analyzeObservability(fullModel(segs));
    qInfo("Kg_zz with a 180 deg turn about z: sigma %.4g ppm (degree %.3g)", rb.finalSigmaOf(zz) * 1e6,
          rb.finalDegreeOf(zz));
    QVERIFY(!checkNaming(rb, "imu_model_state_weak", zz));
    QVERIFY(rb.finalSigmaOf(zz) < 0.2 * ra.finalSigmaOf(zz));
  }

  void kaZzNeedsTheZAxisUpAndDown() {
    // Level dwells with heading turns only: gravity along z is always +1 g, so Ka_zz and nabla_z
    // are one sum; a dwell upside down (a 180 deg turn about x) separates them.
    const Scenario a =
        fullModel({hold(200), rot("z", 10, 9), hold(200), rot("z", 10, 9), hold(200), rot("z", 10, 9), hold(373)});
    const ObservabilityReport ra = analyzeObservability(a);
    const int zz = ra.layout.index("Ka_zz");
    const PlanCheck* c = checkNaming(ra, "imu_model_state_weak", zz);
    QVERIFY(c);
    QVERIFY2(c->fix.find("Ka_zz needs dwells with the z axis up and with it down") != std::string::npos,
             c->fix.c_str());
    QVERIFY2(c->message.find("gravity along z spans +1.00 g to +1.00 g") != std::string::npos, c->message.c_str());
    const ObservabilityReport rb = analyzeObservability(
        fullModel({hold(200), rot("z", 10, 9), hold(200), rot("x", 10, 18), hold(200), rot("z", 10, 9), hold(364)}));
    qInfo("Ka_zz: level only %.4g ppm (degree %.3g), with a dwell upside down %.4g ppm (degree %.3g)",
          ra.finalSigmaOf(zz) * 1e6, ra.finalDegreeOf(zz), rb.finalSigmaOf(zz) * 1e6, rb.finalDegreeOf(zz));
    QVERIFY(!checkNaming(rb, "imu_model_state_weak", zz));
  }

  void jsonCarriesTheModelStates() {
    const ObservabilityReport r = analyzeObservability(fullModel(noTurnAboutZ()));
    const nlohmann::json j = observabilityJson(r);
    QCOMPARE(j.at("model").get<std::string>(), std::string("scale_misalignment"));
    QCOMPARE(j.at("final").at("sigma").size(), std::size_t(30));
    QCOMPARE(j.at("units").at("Kg_zz").get<std::string>(), std::string("ppm"));
    QCOMPARE(j.at("units").at("Ka_zy").get<std::string>(), std::string("arcsec"));
    const int k = r.layout.index("Kg_xy");
    QCOMPARE(j.at("final").at("sigma").at("Kg_xy").get<double>(), r.finalSigmaOf(k) / units::kArcsec);
    QVERIFY(j.at("segments")[0].at("degree").contains("Ka_xx"));
    // The paper's model: none of it.
    const nlohmann::json jp = observabilityJson(analyzeObservability(withPlan("paper-group1", noTurnAboutZ())));
    QVERIFY(!jp.contains("model"));
    QCOMPARE(jp.at("final").at("sigma").size(), std::size_t(15));
  }
};

QTEST_GUILESS_MAIN(TstObservabilityModel)
#include "tst_observability_model.moc"
