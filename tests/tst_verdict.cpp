// SPDX-License-Identifier: GPL-3.0-or-later
// The verdict of a calibration run (core/verdict.h): chi-square helpers, each reason on
// synthetic runs, and the real simulation (hold-only plan, the paper's plan).
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <random>

#include <nlohmann/json.hpp>

#include "error.h"
#include "pipeline/simulation_run.h"
#include "scenario.h"
#include "verdict.h"

using namespace starcal;
using nlohmann::json;

namespace {

/// A finished run with n star updates, one star per 1 s frame: NIS = scale x chi2(2) draws; the
/// updates whose index is in [rejFrom, rejFrom + rejCount) are rejected. Sigma shrinks 10-fold.
RunResult synthetic(int n, double scale, int rejFrom = 0, int rejCount = 0, std::uint32_t seed = 1) {
  RunResult r;
  r.scenario.filter.gateChi2 = 25.0;
  r.endTime = n;
  r.finalSigma = StateVec::Constant(0.1);
  r.finalSigma.segment<3>(kAlpha).setConstant(0.01);  // alpha determined: 100-fold below sigma0 = 1
  std::mt19937 g(seed);
  std::chi_squared_distribution<double> chi(2.0);
  for (int i = 0; i < n; ++i) {
    InnovationRow ir;
    ir.t = i;
    ir.dof = 2;
    ir.nis = scale * chi(g);
    ir.accepted = !(i >= rejFrom && i < rejFrom + rejCount) && ir.nis <= 25.0;
    if (ir.accepted)
      ++r.counters.starsUsed;
    else
      ++r.counters.starsRejected;
    r.innovations.push_back(ir);
  }
  return r;
}

VerdictOptions withSigma0() {
  VerdictOptions o;
  o.sigma0 = StateVec::Ones();
  return o;
}

bool hasCode(const Verdict& v, const std::string& code, VerdictReason::Severity s) {
  return std::any_of(v.reasons.begin(), v.reasons.end(),
                     [&](const VerdictReason& r) { return r.code == code && r.severity == s; });
}
const VerdictReason* reason(const Verdict& v, const std::string& code) {
  for (const auto& r : v.reasons)
    if (r.code == code) return &r;
  return nullptr;
}
QString describe(const Verdict& v) { return QString::fromStdString(verdictJson(v).dump(1)); }

Scenario scenarioFrom(const char* text) { return Scenario::fromJson(json::parse(text), "test"); }

/// A real simulated run of sc with its verdict (every star update counted).
Verdict simulate(const Scenario& sc, const StateVec& target = StateVec::Zero(), json* summary = nullptr) {
  RunOptions ro;
  ro.historyInterval = 10.0;
  ro.keepInnovations = false;
  StarUpdateStats st(sc.filter.gateChi2);
  ro.onInnovation = [&](const InnovationRow& ir) { st.add(ir); };
  const RunResult r = runSimulation(sc, sc.seed, ro);
  VerdictOptions vo;
  vo.stars = st;
  vo.target = target;
  const Verdict v = computeVerdict(r, vo);
  if (summary) *summary = verdictJson(v);
  return v;
}

}  // namespace

class TstVerdict : public QObject {
  Q_OBJECT
 private slots:
  void chiSquareHelpers() {
    QVERIFY(std::abs(normalQuantile(0.995) - 2.5758293035489) < 1e-8);
    QVERIFY(std::abs(normalQuantile(0.5)) < 1e-12);
    QVERIFY(std::abs(chi2Cdf(25.0, 2.0) - (1.0 - std::exp(-12.5))) < 1e-12);
    QVERIFY(std::abs(chi2Cdf(3.0, 5.0) - 0.3000142) < 1e-6);
    // Exact chi2 quantiles 0.005 / 0.995 (incomplete gamma, to 1e-9): 1000 dof 888.5635, 1118.9481;
    // 20 dof 7.4338, 39.9968. Wilson-Hilferty is within 0.01 at 1000 dof and 0.7 % at 20 (the fewest the test uses).
    QVERIFY(std::abs(chi2Quantile(0.995, 1000) - 1118.9481) < 0.02);
    QVERIFY(std::abs(chi2Quantile(0.005, 1000) - 888.5635) < 0.02);
    QVERIFY(std::abs(chi2Quantile(0.995, 20) / 39.9968 - 1) < 0.007);
    QVERIFY(std::abs(chi2Quantile(0.005, 20) / 7.4338 - 1) < 0.007);
  }
  void truncatedNisMoments() {
    // Without a gate the expected sum is N dof with variance 2 N dof; with a gate, the accepted
    // NIS is a truncated chi-square: for 2 dof E[X | X <= g] = 2 - g e^{-g/2} / (1 - e^{-g/2}).
    StarUpdateStats a(0.0, 0), b(25.0, 0), c(9.0, 0);
    for (int i = 0; i < 100; ++i) a.add(i, 1.0, 2, true), b.add(i, 1.0, 2, true), c.add(i, 1.0, 2, true);
    QVERIFY(std::abs(a.expectedSum() - 200.0) < 1e-9 && std::abs(a.expectedVar() - 400.0) < 1e-9);
    auto trunc = [](double g) { return 2.0 - g * std::exp(-g / 2) / (1 - std::exp(-g / 2)); };
    QVERIFY(std::abs(b.expectedSum() - 100.0 * trunc(25.0)) < 1e-9);
    QVERIFY(std::abs(c.expectedSum() - 100.0 * trunc(9.0)) < 1e-9);
    QVERIFY(c.expectedVar() < b.expectedVar());
    b.add(100, 1e6, 2, false);  // a rejected outlier is counted as rejected, not in the NIS sums
    QCOMPARE(b.rejected(), std::uint64_t(1));
    QCOMPARE(b.updates(), std::uint64_t(100));
    QVERIFY(std::abs(b.nisSum() - 100.0) < 1e-9);
    // The first frames are left out of the sums (filter start-up), but their rejections count.
    StarUpdateStats d(25.0, 3);
    for (int i = 0; i < 10; ++i) d.add(i, 1.0, 2, i != 1);
    QCOMPARE(d.burnInUpdates(), std::uint64_t(3));
    QCOMPARE(d.updates(), std::uint64_t(7));
    QCOMPARE(d.rejected(), std::uint64_t(1));
  }
  void outliersHandledByTheGatePass() {
    // 3 % wild outliers (misidentified stars), rejected by the gate, among consistent updates:
    // a warning, not a FAIL.
    RunResult r = synthetic(3000, 1.0);
    r.counters = {};
    for (std::size_t i = 0; i < r.innovations.size(); ++i) {
      if (i % 33 == 5) r.innovations[i].nis = 1e5, r.innovations[i].accepted = false;
      if (r.innovations[i].accepted)
        ++r.counters.starsUsed;
      else
        ++r.counters.starsRejected;
    }
    const Verdict v = computeVerdict(r, withSigma0());
    QVERIFY2(v.status == Verdict::Status::Pass, qPrintable(describe(v)));
    QVERIFY(hasCode(v, "stars_rejected", VerdictReason::Severity::Warning));
  }
  void allGoodPasses() {
    const Verdict v = computeVerdict(synthetic(3000, 1.0), withSigma0());
    QVERIFY2(v.status == Verdict::Status::Pass, qPrintable(describe(v)));
    QVERIFY(hasCode(v, "nis_consistent", VerdictReason::Severity::Info));
    QVERIFY(hasCode(v, "observable", VerdictReason::Severity::Info));
  }
  void thirtyPercentRejectedFails() {
    // 30 % rejected, spread (every third-ish update) so no long run: the fraction alone fails.
    RunResult r = synthetic(3000, 1.0);
    r.counters = {};
    for (std::size_t i = 0; i < r.innovations.size(); ++i) {
      r.innovations[i].accepted = (i % 10) >= 3;
      if (r.innovations[i].accepted)
        ++r.counters.starsUsed;
      else
        ++r.counters.starsRejected;
    }
    const Verdict v = computeVerdict(r, withSigma0());
    QVERIFY2(v.status == Verdict::Status::Fail, qPrintable(describe(v)));
    QVERIFY(hasCode(v, "stars_used_fraction_low", VerdictReason::Severity::Fail));
    QVERIFY(reason(v, "stars_used_fraction_low")->message.find("30.0 %") != std::string::npos);
    QVERIFY(!reason(v, "rejected_run_long"));
    QCOMPARE(v.reasons.front().severity, VerdictReason::Severity::Fail);  // sorted by severity
  }
  void fewRejectedWarns() {
    RunResult r = synthetic(3000, 1.0, 100, 60);  // 2 % rejected in one run of 60 frames
    const Verdict v = computeVerdict(r, withSigma0());
    QVERIFY(hasCode(v, "stars_rejected", VerdictReason::Severity::Warning));
    QVERIFY(hasCode(v, "rejected_run_long", VerdictReason::Severity::Fail));
    QVERIFY(reason(v, "rejected_run_long")->message.find("60 consecutive") != std::string::npos);
    // A run of 10 frames is still tolerated.
    const Verdict w = computeVerdict(synthetic(3000, 1.0, 100, 10), withSigma0());
    QVERIFY2(w.status == Verdict::Status::Pass, qPrintable(describe(w)));
    QVERIFY(!reason(w, "rejected_run_long"));
  }
  void nisTooLargeFails() {
    const Verdict v = computeVerdict(synthetic(3000, 3.0), withSigma0());
    QVERIFY2(v.status == Verdict::Status::Fail, qPrintable(describe(v)));
    QVERIFY(hasCode(v, "nis_too_large", VerdictReason::Severity::Fail));
    // A NIS 20 % too large over 3000 updates is still well outside the 99 % interval.
    QVERIFY(
        hasCode(computeVerdict(synthetic(3000, 1.2), withSigma0()), "nis_too_large", VerdictReason::Severity::Fail));
  }
  void nisTooSmallWarns() {
    // Pessimistic sigmas are not a wrong result: a warning, the run still PASSes.
    const Verdict v = computeVerdict(synthetic(3000, 0.5), withSigma0());
    QVERIFY2(v.status == Verdict::Status::Pass, qPrintable(describe(v)));
    QVERIFY(hasCode(v, "nis_too_small", VerdictReason::Severity::Warning));
  }
  void nisSeedsMostlyPass() {
    // A consistent filter falls outside the 99 % interval about 1 time in 100.
    int fails = 0;
    for (std::uint32_t s = 1; s <= 200; ++s)
      fails += computeVerdict(synthetic(500, 1.0, 0, 0, s), withSigma0()).status == Verdict::Status::Fail;
    QVERIFY2(fails <= 8, qPrintable(QString::number(fails)));
  }
  void targetNotReachedIsInconclusive() {
    VerdictOptions o = withSigma0();
    o.target = parseSigmaTargets("alpha_z=0.5,eps_x=1");  // arcsec, deg/h
    RunResult r = synthetic(3000, 1.0);
    r.finalSigma[kAlpha + 2] = 0.6 / stateScale(kAlpha + 2);
    r.finalSigma[kEps] = 0.9 / stateScale(kEps);
    const Verdict v = computeVerdict(r, o);
    QVERIFY2(v.status == Verdict::Status::Inconclusive, qPrintable(describe(v)));
    const VerdictReason* t = reason(v, "target_not_reached");
    QVERIFY(t);
    QCOMPARE(t->states, std::vector<std::string>{"alpha_z"});
    // Reached: PASS.
    r.finalSigma[kAlpha + 2] = 0.4 / stateScale(kAlpha + 2);
    QVERIFY(computeVerdict(r, o).status == Verdict::Status::Pass);
    // Parser: the observability command's syntax, errors name the item.
    QVERIFY_THROWS_EXCEPTION(InputError, parseSigmaTargets("alpha_q=1"));
    QVERIFY_THROWS_EXCEPTION(InputError, parseSigmaTargets("alpha_z=-1"));
    QVERIFY_THROWS_EXCEPTION(InputError, parseSigmaTargets("alpha_z=1x"));
    QVERIFY_THROWS_EXCEPTION(InputError, parseSigmaTargets(""));
  }
  void notShrunkIsInconclusive() {
    RunResult r = synthetic(3000, 1.0);
    r.finalSigma[kAlpha + 2] = 0.08;  // sigma0 = 1: shrank 12.5-fold (alpha must shrink 20-fold)
    r.finalSigma[kNabla] = 0.6;
    r.finalSigma[kPhi + 2] = 0.9;  // phi is not in the rule
    const Verdict v = computeVerdict(r, withSigma0());
    QVERIFY2(v.status == Verdict::Status::Inconclusive, qPrintable(describe(v)));
    QCOMPARE(reason(v, "not_observable")->states, (std::vector<std::string>{"alpha_z"}));
    QCOMPARE(reason(v, "weakly_observable")->states, (std::vector<std::string>{"nabla_x"}));
    // nabla alone not shrinking is a warning, not a missing calibration.
    r.finalSigma[kAlpha + 2] = 0.04;
    QVERIFY2(computeVerdict(r, withSigma0()).status == Verdict::Status::Pass,
             qPrintable(describe(computeVerdict(r, withSigma0()))));
  }
  void noStarsFails() {
    RunResult r;
    r.finalSigma = StateVec::Constant(0.1);
    const Verdict v = computeVerdict(r, withSigma0());
    QVERIFY(v.status == Verdict::Status::Fail);
    QVERIFY(hasCode(v, "no_stars_used", VerdictReason::Severity::Fail));
  }
  void axisMapsNamedByAlignmentTilt() {
    // Issue 22, item 3 (a): a consistent mis-mapping of the axes (an frd IMU and tracker read as
    // rfu) calibrates consistently; only the scenario shows it: the alignment finds the IMU upside
    // down against the stated level attitude. The limit is 20 deg (VerdictThresholds).
    using units::kDeg;
    for (const double rollDeg : {-179.6, 90.0, 21.0, 19.0, 4.0}) {
      RunResult r = synthetic(600, 1.0);
      AlignmentResult a;
      a.t = 20.0;
      a.method = "stars";
      a.C_n_m = eulerToDcm(Euler{0.0, rollDeg * kDeg, 137.0 * kDeg});  // any heading: not judged
      r.alignment = a;
      const Verdict v = computeVerdict(r, withSigma0());
      const VerdictReason* x = reason(v, "alignment_tilt_far");
      if (std::abs(rollDeg) > 20.0) {
        QVERIFY2(x && x->severity == VerdictReason::Severity::Fail && v.status == Verdict::Status::Fail,
                 qPrintable(describe(v)));
        QVERIFY2(x->message.find("axis maps") != std::string::npos, x->message.c_str());
        QCOMPARE(x->args.size(), std::size_t(6));
      } else {
        QVERIFY2(!x && v.status == Verdict::Status::Pass, qPrintable(describe(v)));
      }
    }
    // Against the attitude the plan states at the alignment time (here: pitched up 90 deg).
    RunResult r = synthetic(600, 1.0);
    r.scenario.plan.initialAttitude = Euler{90.0 * kDeg, 0.0, 0.0};
    AlignmentResult a;
    a.t = 20.0;
    a.C_n_m = eulerToDcm(Euler{88.0 * kDeg, 0.0, 10.0 * kDeg});
    r.alignment = a;
    QVERIFY2(!reason(computeVerdict(r, withSigma0()), "alignment_tilt_far"), "stated 90 deg pitch, found 88");
  }

  void axisMapsNamedByInstallationOutsideItsPrior() {
    // Issue 22, item 3 (b): the installation estimate against its stated prior (centre 0, the
    // initial sigma): more than 5 sigma fails naming the axis and the axis maps.
    using units::kArcsec;
    VerdictOptions o = withSigma0();
    o.sigma0->segment<3>(kAlpha) = Vec3(600, 600, 1200) * kArcsec;
    RunResult r = synthetic(600, 1.0);
    r.finalEst.segment<3>(kAlpha) = Vec3(2900, -1000, 6100) * kArcsec;  // 4.8, 1.7, 5.1 sigma
    const Verdict v = computeVerdict(r, o);
    const VerdictReason* x = reason(v, "installation_outside_prior");
    QVERIFY2(x && x->severity == VerdictReason::Severity::Fail, qPrintable(describe(v)));
    QCOMPARE(x->states, std::vector<std::string>{"alpha_z"});
    QVERIFY2(
        x->message.find("axis maps") != std::string::npos && x->message.find("alpha_z +6100\"") != std::string::npos,
        x->message.c_str());
    r.finalEst[kAlpha + 2] = 5900 * kArcsec;  // 4.9 sigma
    QVERIFY2(!reason(computeVerdict(r, o), "installation_outside_prior"), "4.9 sigma is inside");
  }

  void timeOffsetSearchReasons() {
    // Issue 22, item 2: the time-offset state's searches (core/time_offset_search.h) in the verdict.
    RunResult r = synthetic(600, 1.0);
    TimeOffsetReport t;
    t.prior = 0.05;
    t.maxOffset = 1.0;
    t.estimate = 0.49999;
    t.sigma = 1e-5;
    TimeOffsetFinding f;
    f.turnStart = 300;
    f.turnEnd = 306;
    f.best = 0.5;
    f.sigma = 2e-5;
    f.excluded = f.reset = true;
    t.findings = {f};
    r.timeOffset = t;
    Verdict v = computeVerdict(r, withSigma0());
    QVERIFY2(
        hasCode(v, "time_offset_beyond_prior", VerdictReason::Severity::Warning) && v.status == Verdict::Status::Pass,
        qPrintable(describe(v)));
    QVERIFY(reason(v, "time_offset_beyond_prior")->message.find("+500.0 ms") != std::string::npos);
    r.timeOffset->estimate = 0.48;  // the state moved away from what the search found
    QVERIFY(hasCode(computeVerdict(r, withSigma0()), "time_offset_beyond_prior", VerdictReason::Severity::Fail));
    // A later turn excluded a state the turns had settled (no restart): the offset changed.
    r.timeOffset->findings[0].reset = false;
    v = computeVerdict(r, withSigma0());
    QVERIFY2(hasCode(v, "time_offset_beyond_prior", VerdictReason::Severity::Fail) &&
                 reason(v, "time_offset_beyond_prior")->message.find("the offset changed") != std::string::npos,
             qPrintable(describe(v)));
    r.timeOffset->findings[0].atEdge = true;
    r.timeOffset->findings[0].best = 1.0;
    v = computeVerdict(r, withSigma0());
    QVERIFY2(hasCode(v, "time_offset_beyond_prior", VerdictReason::Severity::Fail) && v.status == Verdict::Status::Fail,
             qPrintable(describe(v)));
    QVERIFY(reason(v, "time_offset_beyond_prior")->message.find("end of the range searched") != std::string::npos);
    // No search told anything and the state kept its prior: a warning that a large offset would go unseen.
    r.timeOffset->findings.clear();
    r.timeOffset->estimate = 0.001;
    r.timeOffset->sigma = 0.045;
    QVERIFY(hasCode(computeVerdict(r, withSigma0()), "time_offset_not_checked", VerdictReason::Severity::Warning));
    r.timeOffset->sigma = 0.002;
    v = computeVerdict(r, withSigma0());
    QVERIFY(!reason(v, "time_offset_not_checked") && !reason(v, "time_offset_beyond_prior"));
  }

  void stoppedIsInconclusive() {
    RunResult r = synthetic(3000, 1.0);
    r.cancelled = true;
    QVERIFY(computeVerdict(r, withSigma0()).status == Verdict::Status::Inconclusive);
    VerdictOptions o = withSigma0();
    o.planDuration = 5000;  // data end at 3000 s
    const Verdict v = computeVerdict(synthetic(3000, 1.0), o);
    QVERIFY(hasCode(v, "plan_incomplete", VerdictReason::Severity::Inconclusive));
  }
  void clockResiduals() {
    VerdictOptions o = withSigma0();
    o.clock = {{"source 1", 2e5}};
    Verdict v = computeVerdict(synthetic(3000, 1.0), o);
    QVERIFY(v.status == Verdict::Status::Pass && hasCode(v, "clock_residual_high", VerdictReason::Severity::Warning));
    o.clock = {{"source 1", 2e6}};
    v = computeVerdict(synthetic(3000, 1.0), o);
    QVERIFY(v.status == Verdict::Status::Fail && hasCode(v, "clock_residual_high", VerdictReason::Severity::Fail));
  }
  /// The IMU clock's rate left off some samples: the accelerometer bias it can leave, against
  /// nabla's smallest sigma (0.1 m/s^2 in synthetic(): a huge 10^4 ug, so the rates are scaled).
  void imuClockRatePartial() {
    RunResult r = synthetic(3000, 1.0);
    r.finalSigma.segment<3>(kNabla).setConstant(0.35 * units::kMicroG);  // sky-wide's nabla_z
    VerdictOptions o = withSigma0();
    // Every sample on TAI (the first 100 before the first pair are not): nothing to say.
    o.imuClock = ImuClockRate{true, true, -35.0, std::nullopt, 100000, 99900, 0};
    QCOMPARE(o.imuClock->biasBound(), 35e-6 * units::kG0 * 1e-3);
    Verdict v = computeVerdict(r, o);
    QVERIFY(!reason(v, "imu_clock_rate_partial"));
    // The case found in the field: 41173 of 94426 samples on TAI at -35 ppm (19.7 ug; 17.2 ug was seen on nabla_z):
    // FAIL.
    o.imuClock = ImuClockRate{true, true, -35.0, std::nullopt, 94426, 41173, 0};
    v = computeVerdict(r, o);
    QVERIFY(v.status == Verdict::Status::Fail && hasCode(v, "imu_clock_rate_partial", VerdictReason::Severity::Fail));
    const VerdictReason* x = reason(v, "imu_clock_rate_partial");
    QVERIFY2(x->message.find("56.4 %") != std::string::npos && x->message.find("19.7 ug") != std::string::npos,
             x->message.c_str());
    QCOMPARE(x->states, (std::vector<std::string>{"nabla_x", "nabla_y", "nabla_z"}));
    // 0.5 % off at 35 ppm: 0.17 ug, between 0.5 and 2 sigma: a warning, still PASS.
    o.imuClock = ImuClockRate{true, true, 35.0, std::nullopt, 100000, 99500, 0};
    v = computeVerdict(r, o);
    QVERIFY(v.status == Verdict::Status::Pass &&
            hasCode(v, "imu_clock_rate_partial", VerdictReason::Severity::Warning));
    // The samples left off TAI had the stated rate: only its difference from the fit counts.
    o.imuClock = ImuClockRate{true, true, -35.0, -30.0, 94426, 41173, 53253};
    QVERIFY(std::abs(o.imuClock->biasBound() / units::kMicroG - 5.0 * 53253.0 / 94426.0 * units::kG0 / 9.80665) < 1e-9);
    // No fit on a device clock: unknown rate, a warning naming nabla; stated: an info.
    o.imuClock = ImuClockRate{true, false, 0.0, std::nullopt, 100000, 0, 0};
    v = computeVerdict(r, o);
    QVERIFY(v.status == Verdict::Status::Pass &&
            hasCode(v, "imu_clock_rate_unknown", VerdictReason::Severity::Warning));
    QCOMPARE(reason(v, "imu_clock_rate_unknown")->states, (std::vector<std::string>{"nabla_x", "nabla_y", "nabla_z"}));
    o.imuClock->statedPpm = 20.0;
    v = computeVerdict(r, o);
    QVERIFY(!reason(v, "imu_clock_rate_unknown") && hasCode(v, "imu_clock_rate_stated", VerdictReason::Severity::Info));
    // TAI, GPS or simulation time: nothing to say. And a nabla sigma of 100 ug: 20 ppm is noise.
    o.imuClock = ImuClockRate{false, false, 0.0, std::nullopt, 100000, 0, 0};
    QVERIFY(!reason(computeVerdict(r, o), "imu_clock_rate_unknown"));
    o.imuClock = ImuClockRate{true, false, 0.0, std::nullopt, 100000, 0, 0};
    r.finalSigma.segment<3>(kNabla).setConstant(100 * units::kMicroG);
    QVERIFY(!reason(computeVerdict(r, o), "imu_clock_rate_unknown"));
  }
  /// The link summary's members the verdict reads (one home for the CLI, import and the GUI).
  void linkVerdictInputs() {
    const json link = json::parse(R"({
      "session": {"imu_samples": 1000, "imu_samples_tai_rate": 400},
      "time_sync": {"imu_source": 1, "imu_time_base": 0, "sources": [
        {"source": 1, "time_base": 0, "fitted": true, "pairs_in_fit": 60, "residual_rms_ns": 21.0, "drift_ppm": -35.0},
        {"source": 2, "time_base": 0, "fitted": true, "pairs_in_fit": 2, "residual_rms_ns": 5e6, "drift_ppm": 1.0},
        {"source": 3, "time_base": 0, "fitted": true, "pairs_in_fit": "x", "residual_rms_ns": 5e6}]}})");
    VerdictOptions o;
    addLinkVerdictInputs(o, link);
    QCOMPARE(int(o.clock.size()), 1);  // source 2: fewer than 3 pairs; source 3: ill-typed
    QCOMPARE(QString::fromStdString(o.clock[0].source), QString("source 1"));
    QVERIFY(o.imuClock.has_value());
    QVERIFY(o.imuClock->fitted && o.imuClock->deviceClock && !o.imuClock->statedPpm);
    QCOMPARE(o.imuClock->driftPpm, -35.0);
    QCOMPARE(o.imuClock->samples, std::uint64_t(1000));
    QCOMPARE(o.imuClock->samplesOnTai, std::uint64_t(400));
    // IMU data on another time base than the pairs (TAI): not fitted, not a device clock.
    json other = link;
    other["time_sync"]["imu_time_base"] = 1;
    VerdictOptions o2;
    addLinkVerdictInputs(o2, other);
    QVERIFY(o2.imuClock.has_value() && !o2.imuClock->fitted && !o2.imuClock->deviceClock);
    // No TIME_SYNC of the IMU's source, a stated rate.
    json none = link;
    none["time_sync"]["imu_source"] = 7;
    none["time_sync"]["imu_clock_ppm_stated"] = 12.5;
    none["session"]["imu_samples_stated_rate"] = 990;
    VerdictOptions o3;
    addLinkVerdictInputs(o3, none);
    QVERIFY(o3.imuClock && !o3.imuClock->fitted && o3.imuClock->deviceClock);
    QCOMPARE(*o3.imuClock->statedPpm, 12.5);
    QCOMPARE(o3.imuClock->samplesStated, std::uint64_t(990));
    // Anything else: nothing read, no throw.
    for (const char* bad : {R"(null)", R"([])", R"({"time_sync": 3})", R"({"time_sync": {"sources": {}}})",
                            R"({"time_sync": {"sources": [1, null]}, "session": []})"}) {
      VerdictOptions ob;
      addLinkVerdictInputs(ob, json::parse(bad));
      QVERIFY2(ob.clock.empty() && !ob.imuClock, bad);
    }
  }
  void jsonLayout() {
    RunResult r = synthetic(3000, 1.0);
    r.finalSigma[kAlpha + 2] = 0.8;
    const json j = verdictJson(computeVerdict(r, withSigma0()));
    QCOMPARE(QString::fromStdString(j["status"].get<std::string>()), QString("INCONCLUSIVE"));
    QVERIFY(j["reasons"].is_array() && !j["reasons"].empty());
    for (const auto& x : j["reasons"])
      for (const char* k : {"code", "severity", "message", "states"}) QVERIFY2(x.contains(k), k);
    QCOMPARE(QString::fromStdString(j["reasons"][0]["severity"].get<std::string>()), QString("inconclusive"));
    QCOMPARE(QString::fromStdString(j["reasons"][0]["states"][0].get<std::string>()), QString("alpha_z"));
  }
  void holdOnlyPlanIsInconclusive() {
    // A single 1000 s hold: no rotation. The horizontal accelerometer biases stay inseparable from
    // the tilt and the drifts barely move: INCONCLUSIVE naming them.
    const Scenario sc =
        scenarioFrom(R"({"preset": "paper-group1", "plan": {"segments": [{"type": "hold", "duration_s": 1000}]}})");
    json j;
    const Verdict v = simulate(sc, StateVec::Zero(), &j);
    QVERIFY2(v.status == Verdict::Status::Inconclusive, qPrintable(QString::fromStdString(j.dump(1))));
    // alpha_z: its sigma falls 1200" -> 141" (8.5-fold) only because phi_U + alpha_z is seen;
    // a determined axis shrinks hundreds-fold (the alpha rule asks 20).
    const VerdictReason* t = reason(v, "not_observable");
    QVERIFY(t);
    QVERIFY2(std::find(t->states.begin(), t->states.end(), "alpha_z") != t->states.end(), t->message.c_str());
    QCOMPARE(t->states, std::vector<std::string>{"alpha_z"});
    // The horizontal accelerometer biases stay inseparable from the tilt and the drifts barely move.
    const VerdictReason* w0 = reason(v, "weakly_observable");
    QVERIFY(w0);
    for (const char* n : {"nabla_x", "nabla_y", "eps_x", "eps_y", "eps_z"})
      QVERIFY2(std::find(w0->states.begin(), w0->states.end(), n) != w0->states.end(), n);
    // A target says what the rule cannot: alpha_z is far from calibrated.
    const Verdict w = simulate(sc, parseSigmaTargets("alpha_z=5"), &j);
    QVERIFY2(w.status == Verdict::Status::Inconclusive, qPrintable(QString::fromStdString(j.dump(1))));
    QCOMPARE(reason(w, "target_not_reached")->states, std::vector<std::string>{"alpha_z"});
  }
  void paperPlan() {
    // The paper's plan, default seed: every alpha determined, PASS; the gyro drifts are weakly
    // observable in 1000 s (sigma 0.01 -> 0.0069 deg/h, docs/results.md): a warning naming them.
    json j;
    const Scenario sc = Scenario::preset("paper-group1");
    const Verdict v = simulate(sc, StateVec::Zero(), &j);
    QVERIFY2(v.status == Verdict::Status::Pass, qPrintable(QString::fromStdString(j.dump(1))));
    QVERIFY(!reason(v, "not_observable"));
    QCOMPARE(reason(v, "weakly_observable")->states, (std::vector<std::string>{"eps_x", "eps_y", "eps_z"}));
    QVERIFY(hasCode(v, "nis_consistent", VerdictReason::Severity::Info));
    // With the targets of an installation calibration (arcsec) it PASSes.
    const Verdict w = simulate(sc, parseSigmaTargets("alpha_x=1,alpha_y=0.5,alpha_z=2"), &j);
    QVERIFY2(w.status == Verdict::Status::Pass, qPrintable(QString::fromStdString(j.dump(1))));
  }
  void toleranceJudgesU() {
    // U = 2 sigma against the operator's tolerance: synthetic alpha sigma 0.01 rad = 2063", so a
    // tolerance of 5000" is met and 4000" is not (INCONCLUSIVE naming every axis).
    RunResult r = synthetic(3000, 1.0);
    VerdictOptions o = withSigma0();
    o.alphaTolerance = 5000 * units::kArcsec;
    Verdict v = computeVerdict(r, o);
    QVERIFY2(v.status == Verdict::Status::Pass && hasCode(v, "tolerance_met", VerdictReason::Severity::Info),
             qPrintable(describe(v)));
    r.finalSigma[kAlpha + 1] = 2500 * units::kArcsec;  // U = 5000": exactly at the tolerance, met
    QVERIFY(computeVerdict(r, o).status == Verdict::Status::Pass);
    o.alphaTolerance = 4000 * units::kArcsec;
    v = computeVerdict(r, o);
    QVERIFY2(v.status == Verdict::Status::Inconclusive, qPrintable(describe(v)));
    QCOMPARE(reason(v, "tolerance_not_met")->states, (std::vector<std::string>{"alpha_x", "alpha_y", "alpha_z"}));
    QVERIFY2(reason(v, "tolerance_not_met")->message.find("alpha_y U = 5000\"") != std::string::npos,
             reason(v, "tolerance_not_met")->message.c_str());
    // Not judged without a tolerance.
    QVERIFY(!reason(computeVerdict(r, withSigma0()), "tolerance_not_met"));
  }
  void bannerRounding() {
    QCOMPARE(uncertaintyDecimals(3.14), 1);
    QCOMPARE(uncertaintyDecimals(0.0314), 3);
    QCOMPARE(uncertaintyDecimals(1.0), 1);
    QCOMPARE(uncertaintyDecimals(9.99), 1);
    QCOMPARE(uncertaintyDecimals(10.0), 0);
    QCOMPARE(uncertaintyDecimals(194.0), 0);
    QCOMPARE(roundedToUncertainty(-26.437, 3.14), std::string("-26.4"));
    QCOMPARE(roundedToUncertainty(1198.56, 3.2), std::string("+1198.6"));
    QCOMPARE(roundedToUncertainty(-0.01, 3.2), std::string("0.0"));
    RunResult r = synthetic(3000, 1.0);
    r.finalEst[kAlpha] = -26.437 * units::kArcsec;
    r.finalSigma[kAlpha] = 1.57 * units::kArcsec;  // U = 3.14"
    r.finalEst[kAlpha + 1] = 60.0 * units::kArcsec;
    r.finalSigma[kAlpha + 1] = 0.5 * units::kArcsec;
    r.finalEst[kAlpha + 2] = 1198.55 * units::kArcsec;
    r.finalSigma[kAlpha + 2] = 97.0 * units::kArcsec;
    VerdictOptions o = withSigma0();
    o.alphaTolerance = 10 * units::kArcsec;
    const Verdict v = computeVerdict(r, o);
    const std::vector<std::string> b = resultBannerLines(r, v, o.alphaTolerance);
    QCOMPARE(b.size(), std::size_t(5));
    QCOMPARE(QString::fromStdString(b[0]), QString("alpha_x = -26.4\" = -0.441' +- 3.1\" (U, k = 2)"));
    QCOMPARE(QString::fromStdString(b[1]), QString("alpha_y = +60.0\" = +1.000' +- 1.0\" (U, k = 2)"));
    QCOMPARE(QString::fromStdString(b[2]), QString("alpha_z = +1199\" = +20.0' +- 194\" (U, k = 2)"));
    QCOMPARE(QString::fromStdString(b[3]), QString("tolerance U <= 10\" (k = 2): not met: alpha_z U = 194\""));
    QVERIFY2(b[4].rfind("verdict: INCONCLUSIVE - tolerance_not_met: ", 0) == 0, b[4].c_str());
    const json j = resultJson(r, o.alphaTolerance);
    QCOMPARE(j["converged"].get<bool>(), false);
    QCOMPARE(j["coverage_factor"].get<double>(), 2.0);
    QVERIFY(std::abs(j["u_arcsec"][2].get<double>() - 194.0) < 1e-9);
  }
  void starNoiseUnderstatedFails() {
    // The filter assumes 0.3 arcsec (3 sigma) where the sensor has 3: NIS about 100 times too large.
    const Scenario sc =
        scenarioFrom(R"({"preset": "paper-group1", "filter": {"r": {"star_noise_arcsec_3sigma": 0.3}}})");
    json j;
    const Verdict v = simulate(sc, StateVec::Zero(), &j);
    QVERIFY2(v.status == Verdict::Status::Fail, qPrintable(QString::fromStdString(j.dump(1))));
    QVERIFY(hasCode(v, "nis_too_large", VerdictReason::Severity::Fail));
  }
};

QTEST_GUILESS_MAIN(TstVerdict)
#include "tst_verdict.moc"
