// SPDX-License-Identifier: GPL-3.0-or-later
// The uncertainty budget (core/uncertainty_budget.h, issue 22): each term's sensitivity from the
// noise-free twin against what a receiver whose input is off by u actually does (a simulated
// device on the live-link path, with its own noise, through LivePipeline: an independent path
// that computes its star references from its own scenario), the gravity term against the normal
// gravity's height derivative, linearity, the combination and the decision rule, the Monte Carlo
// check of the filter's sigma, and the verdict and JSON that carry it.
#include <QtTest>

#include <cmath>

#include <nlohmann/json.hpp>

#include "earth.h"
#include "pipeline/simulation_run.h"
#include "receiver/live_pipeline.h"
#include "receiver_test_util.h"
#include "run_result.h"
#include "simdevice/sim_device.h"
#include "uncertainty_budget.h"
#include "units.h"
#include "verdict.h"

using namespace starcal;
using namespace starcal::live;
using namespace starcal::units;

namespace {

/// paper-group1 on a 240 s plan: hold, heading +90 deg, hold, roll +45 deg, hold (every alpha
/// axis determined).
Scenario shortPlan() {
  Scenario sc = Scenario::preset("paper-group1");
  Plan p;
  Segment h1, z, h2, y, h3;
  h1.until = 60.0;
  z.type = SegmentType::Rotate;
  z.axisName = "z";
  z.axis = Vec3::UnitZ();
  z.rate = 15 * kDeg;
  z.duration = 6.0;
  h2.until = 140.0;
  y.type = SegmentType::Rotate;
  y.axisName = "y";
  y.axis = Vec3::UnitY();
  y.rate = 15 * kDeg;
  y.duration = 3.0;
  h3.until = 240.0;
  p.segments = {h1, z, h2, y, h3};
  sc.plan = p;
  return Scenario::fromJson(sc.toJson(), "scenario");
}

/// A receiver of a simulated device (seed fixed): the final estimate and the result.
struct Received {
  RunResult r;
  std::unique_ptr<LivePipeline> p;
};
Received receive(const Scenario& rx, const Scenario& device, const SimDeviceOptions& o = {}, std::uint64_t seed = 17) {
  Received out;
  out.p = std::make_unique<LivePipeline>(LivePipeline::header(rx, LivePipeline::optionsFor(rx), "test"));
  SimDevice dev(device, seed, o);
  testutil::playInto(dev, *out.p);
  out.r = out.p->result(false);
  return out;
}

const BudgetTerm* term(const UncertaintyBudget& b, const std::string& code) {
  for (const BudgetTerm& t : b.terms)
    if (t.code == code) return &t;
  return nullptr;
}

/// |a - b| within rel of |b| plus abs.
bool near(double a, double b, double rel, double abs) { return std::abs(a - b) <= rel * std::abs(b) + abs; }

/// The twin's response to its input off by +u (t.shiftPlus) against what a receiver did when that
/// input was off (b - a, the same device and noise): every calibrated state within 15 % plus half
/// its sigma (the twin's and the session's stars agree, its alignment and gate are the run's), and
/// the alpha axis that moved most (in sigma) within mostRel. what: the input, for the log. Returns
/// the failures ("" = none) and that axis.
std::pair<QString, int> compare(const Received& a, const Received& b, const BudgetTerm& t, const char* what,
                                double mostRel) {
  QString fail;
  int most = kAlpha;
  const auto moved = [&](int i) { return b.r.finalEst[i] - a.r.finalEst[i]; };
  for (int i = kEps; i < kNumStates; ++i) {
    const double actual = moved(i), twin = t.shiftPlus[i];
    qInfo("%s: %s moved %+.4g, the twin %+.4g (sigma %.4g) %s", std::string(kStateNames[i]).c_str(), what,
          actual * stateScale(i), twin * stateScale(i), a.r.finalSigma[i] * stateScale(i),
          std::string(stateUnit(i)).c_str());
    if (!near(twin, actual, 0.15, 0.5 * a.r.finalSigma[i]))
      fail += QString("%1: receiver %2, twin %3; ").arg(i).arg(actual * stateScale(i)).arg(twin * stateScale(i));
    if (i >= kAlpha && std::abs(actual) / a.r.finalSigma[i] > std::abs(moved(most)) / a.r.finalSigma[most]) most = i;
  }
  if (!near(t.shiftPlus[most], moved(most), mostRel, 0.0))
    fail += QString("the most moved, %1: receiver %2\", twin %3\"")
                .arg(most)
                .arg(moved(most) / kArcsec)
                .arg(t.shiftPlus[most] / kArcsec);
  return {fail, most};
}

}  // namespace

class TstUncertaintyBudget : public QObject {
  Q_OBJECT
 private slots:
  /// A receiver whose latitude is off by 0.001 deg: its alpha moves as the budget's twin says.
  void latitudeAsAReceiverSeesIt() {
    Scenario sc = shortPlan();
    sc.uncertainty.latitude = 0.001 * kDeg;
    const Received a = receive(sc, sc);
    Scenario off = sc;
    off.site.lat += 0.001 * kDeg;
    const Received b = receive(off, sc);
    const UncertaintyBudget bud = computeUncertaintyBudget(a.r, receiverBudgetInputs(*a.p), {0, 4, 2});
    QVERIFY2(bud.computed, bud.error.c_str());
    const BudgetTerm* t = term(bud, "latitude");
    QVERIFY(t && t->evaluated);
    const auto [fail, most] = compare(a, b, *t, "a receiver off by 0.001 deg", 0.1);
    QVERIFY2(fail.isEmpty(), qPrintable(fail));
    const double actualMost = b.r.finalEst[most] - a.r.finalEst[most];
    // The move is not small against sigma (the issue: 6 sigma on alpha_x for its rig).
    QVERIFY2(std::abs(actualMost) > 3.0 * a.r.finalSigma[most], qPrintable(QString::number(actualMost / kArcsec)));
  }

  /// Star times late by u on a receiver without the time-offset state: alpha moves as the
  /// budget's timing term says. The offset is two IMU periods (the receiver takes a frame at the
  /// nearest sample, and the simulated frames lie on the IMU grid: a smaller offset rounds away),
  /// and the turns are slow (0.05 deg/s: 20 ms of them is 3.6", inside the gate; at 15 deg/s the
  /// turn's stars are rejected and the response is no longer linear, which the budget flags).
  void starTimesLateAsAReceiverSeesThem() {
    Scenario sc = Scenario::preset("paper-group1");
    Plan p;
    Segment h1, z, h2, y, h3;
    h1.until = 60.0;
    z.type = y.type = SegmentType::Rotate;
    z.axisName = "z";
    z.axis = Vec3::UnitZ();
    z.rate = 0.1 * kDeg;
    z.duration = 200.0;
    h2.until = 300.0;
    y.axisName = "y";
    y.axis = Vec3::UnitY();
    y.rate = 0.05 * kDeg;
    y.duration = 200.0;
    h3.until = 560.0;
    p.segments = {h1, z, h2, y, h3};
    sc.plan = p;
    sc.filter.timeOffsetState = false;
    sc.uncertainty.timeOffset = 20e-3;
    sc = Scenario::fromJson(sc.toJson(), "scenario");
    const Received a = receive(sc, sc);
    SimDeviceOptions o;
    o.starTimeOffset = 20e-3;
    const Received b = receive(sc, sc, o);
    QCOMPARE(b.r.counters.starsRejected, a.r.counters.starsRejected);
    const UncertaintyBudget bud = computeUncertaintyBudget(a.r, receiverBudgetInputs(*a.p), {0, 4, 2});
    QVERIFY2(bud.computed, bud.error.c_str());
    const BudgetTerm* t = term(bud, "time_offset");
    QVERIFY(t && t->evaluated);
    QVERIFY2(!t->nonlinear, t->note.c_str());
    const auto [fail, most] = compare(a, b, *t, "star times 20 ms late", 0.15);
    QVERIFY2(fail.isEmpty(), qPrintable(fail));
    const double actualMost = b.r.finalEst[most] - a.r.finalEst[most];
    QVERIFY(std::abs(actualMost) > a.r.finalSigma[most]);
    // Without the state, each frame's instant is also rounded to the IMU sample: drawn per frame.
    const BudgetTerm* rnd = term(bud, "time_rounding");
    QVERIFY(rnd && rnd->evaluated);
    QVERIFY(near(rnd->u, 0.01 / std::sqrt(12.0), 1e-12, 0.0));
    // With the time-offset state on, the offset is the filter's: the term is held by it.
    Scenario on = sc;
    on.filter.timeOffsetState = true;
    RunResult r = a.r;
    r.scenario = on;
    const UncertaintyBudget held = computeUncertaintyBudget(r, receiverBudgetInputs(*a.p), {0, 2, 2});
    QVERIFY(held.computed);
    QVERIFY(!term(held, "time_offset")->evaluated);
    QCOMPARE(QString::fromStdString(term(held, "time_offset")->method), QString("held by the filter"));
  }

  /// A receiver whose clock is 1 s off (no TIME_SYNC: its time is the scenario's epoch): the sky
  /// it computes has turned by 15", as the budget's time-reference term says.
  void absoluteTimeAsAReceiverSeesIt() {
    Scenario sc = shortPlan();
    sc.uncertainty.timeReference = 1.0;
    SimDeviceOptions o;
    o.sendTimeSync = false;
    const Received a = receive(sc, sc, o);
    Scenario late = sc;
    late.epochUtc = "2025-06-15T14:00:01Z";
    QCOMPARE(sc.epochUtc, std::string("2025-06-15T14:00:00Z"));
    const Received b = receive(late, sc, o);
    const UncertaintyBudget bud = computeUncertaintyBudget(a.r, receiverBudgetInputs(*a.p), {0, 4, 2});
    QVERIFY2(bud.computed, bud.error.c_str());
    const BudgetTerm* t = term(bud, "time_reference");
    QVERIFY(t && t->evaluated);
    QCOMPARE(t->u, 1.0);
    const auto [fail, most] = compare(a, b, *t, "a clock 1 s late", 0.1);
    QVERIFY2(fail.isEmpty(), qPrintable(fail));
    const double actualMost = b.r.finalEst[most] - a.r.finalEst[most];
    QVERIFY(std::abs(actualMost) > 3.0 * a.r.finalSigma[most]);
    // Without TIME_SYNC and no stated value, a receiver's clock is the hand-set epoch: 1 s.
    RunResult r = a.r;
    r.scenario.uncertainty.timeReference.reset();
    const UncertaintyBudget d = computeUncertaintyBudget(r, receiverBudgetInputs(*a.p), {0, 2, 2});
    QCOMPARE(term(d, "time_reference")->u, 1.0);
    QVERIFY(!term(d, "clock_fits")->evaluated);
  }

  /// A height off by 30 m: the normal gravity off by 30 m x dg/dh goes into nabla_z (the issue:
  /// 25 sigma on paper-group1), and a gravity anomaly of the same size does the same.
  void heightAndGravityGoToNablaZ() {
    Scenario sc = shortPlan();
    sc.uncertainty.height = 30.0;
    Site up = sc.site;
    up.height += 30.0;
    const double dg = std::abs(normalGravity(up) - normalGravity(sc.site));
    sc.uncertainty.gravity = dg;
    const RunResult r = runSimulation(sc, 3);
    const UncertaintyBudget b = computeUncertaintyBudget(r, BudgetInputs{}, {0, 2, 2});
    QVERIFY2(b.computed, b.error.c_str());
    const BudgetTerm *h = term(b, "height"), *g = term(b, "gravity");
    qInfo("30 m: dg %.3f ug; nabla_z moves %.3f ug (height), %.3f ug (gravity); sigma %.3f ug", dg / kMicroG,
          h->contribution[kNabla + 2] / kMicroG, g->contribution[kNabla + 2] / kMicroG,
          r.finalSigma[kNabla + 2] / kMicroG);
    // The two are one input (the engine's gravity is the normal gravity at the height), and the
    // vertical accelerometer bias takes most of it: the 45 deg roll shares the rest with nabla_y.
    for (int i = kEps; i < kNumStates; ++i) QVERIFY(near(g->contribution[i], h->contribution[i], 1e-3, 1e-15));
    QVERIFY2(h->contribution[kNabla + 2] > 0.8 * dg && h->contribution[kNabla + 2] < 1.05 * dg,
             qPrintable(QString::number(h->contribution[kNabla + 2] / dg)));
    QVERIFY(h->contribution[kNabla + 2] > 5.0 * r.finalSigma[kNabla + 2]);
  }

  /// The central difference is the linear sensitivity: twice the input, twice the contribution;
  /// and the sign of the response follows the sign of the input.
  void linearInTheInput() {
    Scenario sc = shortPlan();
    sc.uncertainty.latitude = 2.0 * kArcsec;
    const RunResult r = runSimulation(sc, 5);
    const UncertaintyBudget b1 = computeUncertaintyBudget(r, BudgetInputs{}, {0, 2, 2});
    RunResult r2 = r;
    r2.scenario.uncertainty.latitude = 4.0 * kArcsec;
    const UncertaintyBudget b2 = computeUncertaintyBudget(r2, BudgetInputs{}, {0, 2, 2});
    QVERIFY(b1.computed && b2.computed);
    const BudgetTerm *t1 = term(b1, "latitude"), *t2 = term(b2, "latitude");
    QVERIFY(!t1->nonlinear && !t2->nonlinear);
    for (int i = kAlpha; i < kAlpha + 3; ++i) {
      if (t1->contribution[i] < 0.05 * r.finalSigma[i]) continue;
      QVERIFY2(near(t2->contribution[i], 2.0 * t1->contribution[i], 0.05, 0.0),
               qPrintable(QString("%1 %2").arg(t1->contribution[i] / kArcsec).arg(t2->contribution[i] / kArcsec)));
      QVERIFY(t1->shiftPlus[i] * t2->shiftPlus[i] > 0);
    }
  }

  /// u_c^2 = u_filter^2 + sum of the contributions^2, U = 2 u_c; the decision rule: simple
  /// acceptance meets the tolerance when U <= T, a guard band when U <= T - w; the verdict says
  /// which U and which rule, and the banner and "result" carry the budget's U.
  void combinationAndDecisionRule() {
    Scenario sc = shortPlan();
    const RunResult r = runSimulation(sc, 7);
    UncertaintyBudget b = computeUncertaintyBudget(r, BudgetInputs{}, {0, 2, 2});
    QVERIFY2(b.computed, b.error.c_str());
    for (int i = kEps; i < kNumStates; ++i) {
      double v = b.filterU1[i] * b.filterU1[i];
      for (const BudgetTerm& t : b.terms) v += t.contribution[i] * t.contribution[i];
      QVERIFY(near(b.combined[i], std::sqrt(v), 1e-12, 0.0));
      QCOMPARE(b.expanded[i], 2.0 * b.combined[i]);
      QVERIFY(b.combined[i] >= r.finalSigma[i]);
    }
    const double Umax = std::max({b.expanded[kAlpha], b.expanded[kAlpha + 1], b.expanded[kAlpha + 2]});
    // Simple acceptance with the tolerance just above the largest U: met.
    RunResult rr = r;
    rr.scenario.alphaTolerance = 1.01 * Umax;
    b = computeUncertaintyBudget(rr, BudgetInputs{}, {0, 2, 2});
    QVERIFY(b.conforms);
    VerdictOptions vo;
    vo.alphaTolerance = rr.scenario.alphaTolerance;
    vo.budget = &b;
    Verdict v = computeVerdict(rr, vo);
    const auto has = [&v](const char* code) {
      return std::any_of(v.reasons.begin(), v.reasons.end(), [code](const VerdictReason& x) { return x.code == code; });
    };
    QVERIFY(has("tolerance_met"));
    // A guard band of 5 % of the tolerance: not met, INCONCLUSIVE, the rule named.
    rr.scenario.decisionRule = DecisionRule::GuardBand;
    rr.scenario.guardBand = 0.05 * rr.scenario.alphaTolerance;
    b = computeUncertaintyBudget(rr, BudgetInputs{}, {0, 2, 2});
    QVERIFY(!b.conforms);
    QCOMPARE(b.acceptance, rr.scenario.alphaTolerance - rr.scenario.guardBand);
    vo.budget = &b;
    v = computeVerdict(rr, vo);
    QVERIFY(has("tolerance_not_met"));
    QCOMPARE(v.status, Verdict::Status::Inconclusive);
    for (const auto& x : v.reasons)
      if (x.code == "tolerance_not_met") QVERIFY2(x.message.find("guard band") != std::string::npos, x.message.c_str());
    // Without the budget the filter's 2 sigma alone meets the tolerance: the budget is what fails it.
    vo.budget = nullptr;
    QVERIFY(computeVerdict(rr, vo).status != Verdict::Status::Inconclusive ||
            2.0 * r.finalSigma.segment<3>(kAlpha).maxCoeff() > rr.scenario.alphaTolerance);
    // The banner and the summary's "result": the budget's U.
    const nlohmann::json res = resultJson(rr, rr.scenario.alphaTolerance, &b);
    QCOMPARE(res["u_from"].get<std::string>(), std::string("uncertainty_budget"));
    QVERIFY(near(res["u_arcsec"][0].get<double>(), b.expanded[kAlpha] / kArcsec, 1e-12, 0.0));
    QVERIFY(!res["converged"].get<bool>());
    const std::vector<std::string> lines = resultBannerLines(rr, v, rr.scenario.alphaTolerance, &b);
    QVERIFY2(lines[3].find("guard band") != std::string::npos, lines[3].c_str());
    // A budget that could not be computed: a warning, the filter's U.
    UncertaintyBudget none;
    none.error = "test";
    vo.budget = &none;
    v = computeVerdict(rr, vo);
    QVERIFY(has("budget_not_computed"));
  }

  /// The Monte Carlo check: a consistent filter stays inside the NEES band; a filter told the
  /// star noise is 3 times smaller than it is gets its sigma scaled and a warning.
  void monteCarloCheckOfTheFilter() {
    Scenario sc = shortPlan();
    const RunResult r = runSimulation(sc, 11);
    const UncertaintyBudget ok = computeUncertaintyBudget(r, BudgetInputs{}, {20, 2, 2});
    QVERIFY2(ok.computed, ok.error.c_str());
    QCOMPARE(ok.monteCarloRuns, 20);
    QVERIFY(ok.neesLow < 1.0 && ok.neesHigh > 1.0);
    qInfo("consistent: NEES alpha %.2f %.2f %.2f, band [%.2f, %.2f]", ok.nees[kAlpha], ok.nees[kAlpha + 1],
          ok.nees[kAlpha + 2], ok.neesLow, ok.neesHigh);
    for (int i = kAlpha; i < kAlpha + 3; ++i) QVERIFY(ok.neesConsistent[i]);
    Scenario bad = sc;
    bad.filter.starNoise = sc.star.noiseX / 3.0;
    const RunResult rb = runSimulation(bad, 11);
    const UncertaintyBudget over = computeUncertaintyBudget(rb, BudgetInputs{}, {20, 2, 2});
    QVERIFY(over.computed);
    qInfo("overconfident: NEES alpha %.2f %.2f %.2f", over.nees[kAlpha], over.nees[kAlpha + 1], over.nees[kAlpha + 2]);
    bool scaled = false;
    for (int i = kAlpha; i < kAlpha + 3; ++i)
      if (!over.neesConsistent[i]) {
        scaled = true;
        QVERIFY(near(over.filterU1[i], rb.finalSigma[i] * std::sqrt(over.nees[i]), 1e-12, 0.0));
      }
    QVERIFY(scaled);
    VerdictOptions vo;
    vo.budget = &over;
    const Verdict v = computeVerdict(rb, vo);
    QVERIFY(std::any_of(v.reasons.begin(), v.reasons.end(),
                        [](const VerdictReason& x) { return x.code == "filter_sigma_too_small"; }));
  }

  /// The Monte Carlo check of a receiver: its twin aligns from the stars the session aligned from.
  /// paper-group1 shows one star at a time, a new one every 15 s: the session aligns at 16 s from
  /// the two stars of its first 16 frames. Without those frames (they are no updates) the twin saw
  /// its first star at 17 s and aligned from that one star at 20 s (level and star), another
  /// alignment than the session's, whose NEES it reported: alpha_z 373 for device seed 1001 on this
  /// 177 s plan, where 50 such receiver sessions give 0.66-1.37 (bench_receiver_nees).
  void monteCarloCheckOfAReceiver() {
    const Scenario sc = testutil::turnsPlan177();
    const Received rx = receive(sc, sc, {}, 1001);
    QVERIFY(rx.r.alignment);
    QCOMPARE(rx.r.alignment->method, std::string("stars"));
    QVERIFY(!rx.r.alignmentStars.empty());
    for (const InnovationRow& a : rx.r.alignmentStars) QVERIFY(a.t <= rx.r.alignment->t);
    QVERIFY(rx.r.innovations.front().t > rx.r.alignment->t);
    const UncertaintyBudget b = computeUncertaintyBudget(rx.r, receiverBudgetInputs(*rx.p), {10, 2, 2});
    QVERIFY2(b.computed, b.error.c_str());
    qInfo("receiver: NEES eps %.2f %.2f %.2f nabla %.2f %.2f %.2f alpha %.2f %.2f %.2f, band [%.2f, %.2f] (%s)",
          b.nees[kEps], b.nees[kEps + 1], b.nees[kEps + 2], b.nees[kNabla], b.nees[kNabla + 1], b.nees[kNabla + 2],
          b.nees[kAlpha], b.nees[kAlpha + 1], b.nees[kAlpha + 2], b.neesLow, b.neesHigh, b.twinStars.c_str());
    for (int i = kEps; i < kNumStates; ++i) QVERIFY2(b.neesConsistent[i], std::string(kStateNames[i]).c_str());
    QVERIFY(b.twinStars.find("its alignment took") != std::string::npos);
  }

  /// What the run did not calibrate: the paper plan's gyro drifts shrink 1.4-fold; the summary
  /// JSON holds every term, the combined U and the decision; synthetic stars have no catalogue
  /// error, catalogue stars do.
  void calibratedStatesAndJson() {
    const Scenario sc = Scenario::preset("paper-group1");
    const RunResult r = runSimulation(sc, 1);
    const UncertaintyBudget b = computeUncertaintyBudget(r, BudgetInputs{}, {0, 2, 2});
    QVERIFY2(b.computed, b.error.c_str());
    for (int i = kEps; i < kEps + 3; ++i) {
      QVERIFY(!b.calibrated[i]);
      QVERIFY(b.degree[i] > 1.2 && b.degree[i] < 2.0);
    }
    for (int i = kAlpha; i < kAlpha + 3; ++i) QVERIFY(b.calibrated[i]);
    QVERIFY(!term(b, "catalog_position")->evaluated);
    const nlohmann::json j = uncertaintyBudgetJson(b);
    for (const char* k : {"method", "coverage_factor", "terms", "filter", "combined", "monte_carlo", "decision"})
      QVERIFY2(j.contains(k), k);
    QCOMPARE(j["terms"].size(), b.terms.size());
    QVERIFY(j["combined"]["alpha_x"]["U"].get<double>() > 0);
    QVERIFY(!j["combined"]["eps_x"]["calibrated"].get<bool>());
    QCOMPARE(j["decision"]["rule"].get<std::string>(), std::string("simple_acceptance"));
    const std::string table = uncertaintyBudgetTable(b);
    QVERIFY2(table.find("not calibrated by this run") != std::string::npos, table.c_str());
    // Catalogue stars: the catalogue's position error is drawn per star.
    BudgetInputs cat;
    cat.catalogueStars = true;
    RunResult rs = runSimulation(shortPlan(), 2);
    const UncertaintyBudget c = computeUncertaintyBudget(rs, cat, {0, 4, 2});
    QVERIFY(c.computed);
    const BudgetTerm* ct = term(c, "catalog_position");
    QVERIFY(ct->evaluated);
    QCOMPARE(ct->u, InputUncertainties::kCatalogPositionArcsec * kArcsec);
    QVERIFY(ct->contribution.segment<3>(kAlpha).maxCoeff() > 0);
  }
};

QTEST_MAIN(TstUncertaintyBudget)
#include "tst_uncertainty_budget.moc"
