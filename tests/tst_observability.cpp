// SPDX-License-Identifier: GPL-3.0-or-later
// The paper's observability claims, each in a form that could fail, and the prediction against
// the Monte Carlo truth.
#include <QtTest>

#include <nlohmann/json.hpp>

#include "montecarlo.h"
#include "observability.h"
#include "plan_test_util.h"
#include "units.h"

using namespace starcal;
using starcal::test::hold;
using starcal::test::rot;
using starcal::test::withPlan;
using units::kArcsec;
using units::kDeg;

namespace {
bool hasCheck(const ObservabilityReport& r, const std::string& code) {
  for (const auto& c : r.checks)
    if (c.code == code) return true;
  return false;
}
bool weakCouples(const ObservabilityReport& r, int a, int b) {
  for (const auto& w : r.finalWeak) {
    const bool ha = std::find(w.states.begin(), w.states.end(), a) != w.states.end();
    const bool hb = std::find(w.states.begin(), w.states.end(), b) != w.states.end();
    if (ha && hb) return true;
  }
  return false;
}
constexpr int kPhiU = kPhi + 2, kAlphaZ = kAlpha + 2;
}  // namespace

class TstObservability : public QObject {
  Q_OBJECT
 private slots:
  void claimA_headingAloneLeavesPhiUAlphaZ() {
    // Heading rotation only: phi_U and alpha_z stay inseparable.
    const Scenario a = withPlan("paper-group1", {hold(300), rot("z", 15, 6), hold(394)});
    const ObservabilityReport ra = analyzeObservability(a);
    QVERIFY2(weakCouples(ra, kPhiU, kAlphaZ), "phi_U and alpha_z should form a weak direction");
    bool sumText = false;
    for (const auto& w : ra.finalWeak)
      sumText = sumText || QString::fromStdString(w.text).contains("only their sum is seen");
    QVERIFY(sumText);
    QVERIFY(hasCheck(ra, "single_rotation_axis"));
    // The first rotation about a second axis separates them.
    const Scenario b = withPlan("paper-group1", {hold(300), rot("z", 15, 6), hold(194), rot("y", 15, 3), hold(197)});
    const ObservabilityReport rb = analyzeObservability(b);
    QVERIFY(!weakCouples(rb, kPhiU, kAlphaZ));
    QVERIFY(!hasCheck(rb, "single_rotation_axis"));
    qInfo("alpha_z sigma: heading only %.1f\", with a roll %.2f\"; phi_U %.1f\" -> %.2f\"",
          ra.finalSigma[kAlphaZ] / kArcsec, rb.finalSigma[kAlphaZ] / kArcsec, ra.finalSigma[kPhiU] / kArcsec,
          rb.finalSigma[kPhiU] / kArcsec);
    QVERIFY(rb.finalSigma[kAlphaZ] < 0.05 * ra.finalSigma[kAlphaZ]);
    // In the paper plan itself the separation appears in the segment of the first roll (index 3).
    const ObservabilityReport rp = analyzeObservability(Scenario::preset("paper-group1"));
    QVERIFY(rp.segments[2].sigma[kAlphaZ] > 20 * kArcsec);
    QVERIFY(rp.segments[3].sigma[kAlphaZ] < 5 * kArcsec);
  }
  void claimB_boresightStarLeavesAlphaZ() {
    // Rotations about two axes, but the star on the boresight (group 3): alpha_z stays unknown.
    const ObservabilityReport r3 = analyzeObservability(Scenario::preset("paper-group3"));
    const ObservabilityReport r2 = analyzeObservability(Scenario::preset("paper-group2"));
    qInfo("alpha_z sigma: boresight %.1f\" vs off-boresight %.2f\"; phi_U %.2f\" vs %.2f\"",
          r3.finalSigma[kAlphaZ] / kArcsec, r2.finalSigma[kAlphaZ] / kArcsec, r3.finalSigma[kPhiU] / kArcsec,
          r2.finalSigma[kPhiU] / kArcsec);
    QVERIFY(r3.finalSigma[kAlphaZ] > 5 * r2.finalSigma[kAlphaZ]);
    QVERIFY(hasCheck(r3, "star_on_boresight"));
    QVERIFY(!hasCheck(r2, "star_on_boresight"));
    // phi_U itself stays observable (eq. 15: its coefficient is not zero).
    QVERIFY(r3.finalSigma[kPhiU] < 2 * r2.finalSigma[kPhiU]);
  }
  void claimC_fixedAttitudeCouplesPhiAndAlpha() {
    // At any single fixed attitude, level or tilted: phi + C^T alpha is seen, not phi and alpha.
    for (const Euler e : {Euler{0, 0, 0}, Euler{0, 0, 90 * kDeg}, Euler{20 * kDeg, -35 * kDeg, 50 * kDeg}}) {
      const ObservabilityReport r = analyzeObservability(withPlan("paper-group1", {hold(1000)}, e));
      int phiAlpha = 0;
      for (const auto& w : r.finalWeak) {
        bool p = false, a = false;
        for (int s : w.states) {
          p = p || s < 3;
          a = a || s >= kAlpha;
        }
        phiAlpha += p && a;
      }
      qInfo("fixed attitude (%.0f, %.0f, %.0f) deg: %d weak phi-alpha directions, alpha sigma %.1f %.1f %.1f\"",
            e.pitch / kDeg, e.roll / kDeg, e.yaw / kDeg, phiAlpha, r.finalSigma[kAlpha] / kArcsec,
            r.finalSigma[kAlpha + 1] / kArcsec, r.finalSigma[kAlphaZ] / kArcsec);
      QVERIFY2(phiAlpha >= 2, qPrintable(QString::number(phiAlpha)));
    }
  }
  void claimC_dwellAtMultiplesOf90() {
    // After the paper's rotations, a final dwell at a multiple of 90 deg against a tilted one.
    // Measured, and the two must be within a factor 2 of each other for every phi/alpha state
    // (nothing singular happens at 90 deg for the star measurement); the numbers go to docs/.
    auto plan = [](const Euler& dwell) {
      Segment to;
      to.type = SegmentType::RotateTo;
      to.target = dwell;
      to.maxRate = 15 * kDeg;
      return withPlan("paper-group1",
                      {hold(300), rot("z", 15, 6), hold(194), rot("y", 15, 3), hold(100), to, hold(300)});
    };
    const ObservabilityReport r90 = analyzeObservability(plan(Euler{0, 90 * kDeg, 90 * kDeg}));
    const ObservabilityReport rt = analyzeObservability(plan(Euler{0, 30 * kDeg, 60 * kDeg}));
    for (int k : {0, 1, 2, 12, 13, 14, 6, 7, 8}) {
      qInfo("%s: dwell at (0, 90, 90) %.4g, tilted (0, 30, 60) %.4g %s", kStateNames[k].data(),
            r90.finalSigma[k] * stateScale(k), rt.finalSigma[k] * stateScale(k), stateUnit(k).data());
      const double ratio = r90.finalSigma[k] / rt.finalSigma[k];
      QVERIFY(ratio > 0.5 && ratio < 2.0);
    }
  }
  void threeSightingsSufficeTwoLevelDoNot() {
    // One star per dwell: the narrow field loses its star at every turn and keeps it otherwise.
    auto sc = [](std::vector<Segment> segs) {
      Scenario s = withPlan("paper-group2", std::move(segs));
      s.star.changeInterval = 1e6;
      return s;
    };
    const ObservabilityReport two = analyzeObservability(sc({hold(300), rot("z", 15, 6), hold(300)}));
    const ObservabilityReport three =
        analyzeObservability(sc({hold(300), rot("z", 15, 6), hold(300), rot("y", 15, 3), hold(300)}));
    QVERIFY(weakCouples(two, kPhiU, kAlphaZ));
    QVERIFY(!weakCouples(three, kPhiU, kAlphaZ));
    for (int k = kAlpha; k < kAlpha + 3; ++k)
      QVERIFY2(three.finalDegree[k] > 50, qPrintable(QString::number(three.finalDegree[k])));
  }
  void fewStarsAreReported() {
    // A turn about the boresight keeps the star in a wide field: one star in the whole plan.
    Scenario s = withPlan("paper-group1", {hold(300), rot("z", 15, 6), hold(300)});
    s.star.changeInterval = 1e6;
    const ObservabilityReport r = analyzeObservability(s);
    qInfo("checks: %d", int(r.checks.size()));
    QVERIFY(hasCheck(r, "few_star_sightings"));
  }
  void predictionMatchesMonteCarlo_data() {
    QTest::addColumn<QString>("preset");
    QTest::newRow("group1") << "paper-group1";
    QTest::newRow("group2") << "paper-group2";
    QTest::newRow("group5") << "paper-group5";
  }
  void predictionMatchesMonteCarlo() {
    QFETCH(QString, preset);
    Scenario sc = Scenario::preset(preset.toStdString());
    sc.truth = TruthMode::Drawn;  // errors drawn from the prior, so the MC std is the posterior sigma
    const ObservabilityReport pred = analyzeObservability(sc);
    MonteCarloOptions mo;
    mo.runs = 100;
    mo.threads = 2;
    mo.seed = 2024;
    const MonteCarloResult mc = runMonteCarlo(sc, mo);
    for (int k = 0; k < kNumStates; ++k) {
      if (k >= kDv && k < kEps) continue;
      const double ratio = pred.finalSigma[k] / mc.states[k].std;
      qInfo("%s %s: predicted %.4g, Monte Carlo std %.4g (ratio %.2f)", qPrintable(preset), kStateNames[k].data(),
            pred.finalSigma[k] * stateScale(k), mc.states[k].std * stateScale(k), ratio);
      QVERIFY2(ratio > 0.75 && ratio < 1.25, qPrintable(QString("%1 ratio %2").arg(k).arg(ratio)));
    }
  }
  void jsonLayout() {
    const ObservabilityReport r = analyzeObservability(Scenario::preset("paper-group3"));
    const auto j = observabilityJson(r);
    QVERIFY(j.at("segments").size() == 7);
    QVERIFY(j.at("segments")[0].contains("end_s") && j.at("segments")[0].contains("rank") &&
            j.at("segments")[0].at("sigma").contains("alpha_z") && j.at("segments")[0].contains("weak_directions"));
    QVERIFY(j.at("final").at("degree").contains("phi_E"));
    QVERIFY(!j.at("checks").empty());
    for (const auto& c : j.at("checks"))
      QVERIFY(c.contains("code") && c.contains("severity") && c.contains("message") && c.contains("states"));
  }
};

QTEST_GUILESS_MAIN(TstObservability)
#include "tst_observability.moc"
