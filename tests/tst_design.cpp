// SPDX-License-Identifier: GPL-3.0-or-later
// Plan design (core/design.h): the target syntax, a designed plan that the prediction confirms
// and that keeps to the table, a refusal that names the target and why, and the next best
// maneuver from a live covariance.
#include <QtTest>

#include <nlohmann/json.hpp>

#include "design.h"
#include "error.h"
#include "observability.h"
#include "pipeline/simulation_run.h"
#include "units.h"

using namespace starcal;
using units::kArcsec;
using units::kDeg;

namespace {
/// Every rotation of the plan keeps to the table: allowed axis, |rate| <= max, |angle| <= 180.
void checkWithinTable(const Plan& p, const TableLimits& tb) {
  int turns = 0;
  for (const Segment& s : p.segments) {
    if (s.type == SegmentType::Hold) continue;
    ++turns;
    QCOMPARE(s.type, SegmentType::Rotate);
    QVERIFY(std::find(tb.axes.begin(), tb.axes.end(), s.axisName) != tb.axes.end());
    QVERIFY(std::abs(s.rate) <= tb.maxRate * (1 + 1e-12));
    QVERIFY(s.angle && std::abs(*s.angle) <= 180.0 * kDeg + 1e-9);
  }
  QVERIFY(turns <= tb.maxTurns);
}
}  // namespace

class TstDesign : public QObject {
  Q_OBJECT
 private slots:
  void targets() {
    const StateVec t = parseDesignTargets("alpha=1,1,3,eps=0.01");
    QCOMPARE(t[kAlpha] / kArcsec, 1.0);
    QCOMPARE(t[kAlpha + 2] / kArcsec, 3.0);
    QVERIFY(std::abs(t[kEps + 2] / units::kDegPerHour - 0.01) < 1e-12);
    QCOMPARE(t[kNabla], 0.0);
    const StateVec z = parseDesignTargets("alpha_z=2");
    QCOMPARE(z[kAlpha + 2] / kArcsec, 2.0);
    QCOMPARE(z[kAlpha], 0.0);
    for (const char* bad : {"alpha=1,2", "alpha=-1", "beta=1", "1,2,3", "alpha=1,1,1,1", "dv_x=1", ""}) {
      bool threw = false;
      try {
        parseDesignTargets(bad);
      } catch (const InputError& e) {
        threw = std::string(e.what()).find("--target") != std::string::npos;
      }
      QVERIFY2(threw, bad);
    }
    bool threw = false;
    try {
      parseTableKind("four-axis");
    } catch (const InputError&) {
      threw = true;
    }
    QVERIFY(threw);
  }

  // The paper's sensor and noise: reach the paper plan's final alpha sigma in a shorter plan;
  // the prediction of the designed plan reaches every target and the plan keeps to the table.
  void reachesPaperAlpha() {
    const Scenario sc = Scenario::preset("paper-group1");
    ObservabilityOptions o;
    o.historyInterval = 0;
    o.runChecks = false;
    const ObservabilityReport paper = analyzeObservability(sc, o);
    DesignOptions opt;
    opt.target.segment<3>(kAlpha) = paper.finalSigma.segment<3>(kAlpha);
    opt.table = defaultTable(TableKind::TwoAxis);
    const DesignResult r = designPlan(sc, opt);
    QVERIFY2(r.reached, r.refusal.c_str());
    QVERIFY(r.duration < 1000.0);
    checkWithinTable(r.plan, opt.table);
    Scenario d = sc;
    d.plan = r.plan;
    const ObservabilityReport check = analyzeObservability(d, o);
    // With the default margin the prediction reaches the target less the margin, not just the target.
    QCOMPARE(r.margin, 0.15);
    for (int k = kAlpha; k < kAlpha + 3; ++k) {
      QVERIFY(std::abs(r.designTarget[k] - 0.85 * opt.target[k]) <= 1e-15);
      QVERIFY(check.finalSigma[k] <= r.designTarget[k] * (1 + 1e-9));
    }
    const nlohmann::json j = designJson(r);
    QCOMPARE(j["reached"].get<bool>(), true);
    QCOMPARE(j["margin"].get<double>(), 0.15);
    QVERIFY(std::abs(j["design_target"]["alpha_z"].get<double>() -
                     0.85 * opt.target[kAlpha + 2] * stateScale(kAlpha + 2)) < 1e-12);
    QVERIFY(Plan::fromJson(j["plan"]).segments.size() == r.plan.segments.size());
    QCOMPARE(j["segments"].size(), r.plan.segments.size());
  }

  // A star on the boresight cannot give alpha_z: the refusal names alpha_z and the boresight,
  // with the best sigma reached.
  void refusesAlphaZOnBoresight() {
    const Scenario sc = Scenario::preset("paper-group3");
    DesignOptions opt;
    opt.target = parseDesignTargets("alpha=5,5,5");
    opt.table = defaultTable(TableKind::Manual);
    const DesignResult r = designPlan(sc, opt);
    QVERIFY(!r.reached);
    QVERIFY(std::find(r.unreached.begin(), r.unreached.end(), kAlpha + 2) != r.unreached.end());
    QVERIFY2(r.refusal.find("alpha_z") != std::string::npos, r.refusal.c_str());
    QVERIFY2(r.refusal.find("boresight") != std::string::npos, r.refusal.c_str());
    QVERIFY2(r.refusal.find("best") != std::string::npos, r.refusal.c_str());
    QVERIFY(r.sigma[kAlpha + 2] > opt.target[kAlpha + 2]);
    checkWithinTable(r.plan, opt.table);
  }

  // Hold-only session at 300 s: the suggestion is a turn the prediction confirms (better than
  // holding, and at least as good as the plan, which holds), within the table's limits.
  void nextBestManeuverOnHold() {
    Scenario sc = Scenario::preset("paper-group1");
    Segment h;
    h.type = SegmentType::Hold;
    h.duration = 1000.0;
    sc.plan.segments = {h};
    SimulationRun run(sc, 1);
    run.step(30000);  // 300 s at 100 Hz
    QVERIFY(std::abs(run.time() - 300.0) < 1e-6);
    const StateMat P = run.engine().covariance();
    const Mat3 C = run.engine().attitude();
    for (const TableLimits& tb : {defaultTable(TableKind::TwoAxis), defaultTable(TableKind::Manual)}) {
      TableLimits t = tb;
      t.maxRate = 7.5 * kDeg;
      const ManeuverSuggestion s = nextBestManeuver(sc, 300.0, C, P, StateVec::Zero(), t, &sc.plan);
      QVERIFY2(s.valid, s.text.c_str());
      QVERIFY2(s.confirmed, s.text.c_str());
      QVERIFY(s.worstRatioAfter < s.worstRatioHold);
      QVERIFY(std::find(t.axes.begin(), t.axes.end(), s.axis) != t.axes.end());
      QVERIFY(s.rate <= t.maxRate);
      QVERIFY(std::abs(s.angle) <= 180.0 * kDeg + 1e-12);
      bool allowedAngle = false;
      for (double a : t.angles) allowedAngle = allowedAngle || std::abs(std::abs(s.angle) - a) < 1e-12;
      QVERIFY(allowedAngle);
      // Independent check: predict the suggested turn and dwell from P.
      Scenario p = sc;
      p.plan.initialAttitude = dcmToEuler(C);
      Segment r;
      r.type = SegmentType::Rotate;
      r.axisName = s.axis;
      r.axis = s.axis == "x" ? Vec3::UnitX() : s.axis == "y" ? Vec3::UnitY() : Vec3::UnitZ();
      r.rate = s.angle > 0 ? s.rate : -s.rate;
      r.angle = s.angle;
      Segment d = h;
      d.duration = s.dwell;
      p.plan.segments = {r, d};
      ObservabilityOptions o;
      o.historyInterval = 0;
      o.runChecks = false;
      o.initialP = P;
      const ObservabilityReport rep = analyzeObservability(p, o);
      for (int k = kAlpha; k < kAlpha + 3; ++k)
        QVERIFY(std::abs(rep.finalSigma[k] - s.sigmaAfter[k]) <= 1e-9 * s.sigmaAfter[k]);
      // The suggestion reduces the worst installation sigma below what holding gives.
      QVERIFY(rep.finalSigma.segment<3>(kAlpha).cwiseQuotient(P.diagonal().segment<3>(kAlpha).cwiseSqrt()).maxCoeff() <
              1.0);
    }
  }
};

QTEST_GUILESS_MAIN(TstDesign)
#include "tst_design.moc"
