// SPDX-License-Identifier: GPL-3.0-or-later
// Filter consistency over Monte Carlo runs, and the paper's qualitative results.
// Q and R are the simulated noise (matched automatically), never inflated.
#include <QtTest>

#include <cstring>

#include <nlohmann/json.hpp>

#include "error.h"
#include "montecarlo.h"
#include "units.h"

using namespace starcal;

namespace {
MonteCarloResult mc(const std::string& preset, int runs, std::uint64_t seed = 1) {
  MonteCarloOptions o;
  o.runs = runs;
  o.threads = 2;
  o.seed = seed;
  return runMonteCarlo(Scenario::preset(preset), o);
}
}  // namespace

class TstMonteCarlo : public QObject {
  Q_OBJECT
 private slots:
  void consistent_data() {
    QTest::addColumn<QString>("preset");
    for (const char* p : {"paper-group1", "paper-group2", "paper-group4", "paper-group5"}) QTest::newRow(p) << p;
  }
  void consistent() {
    QFETCH(QString, preset);
    const MonteCarloResult r = mc(preset.toStdString(), 200);
    QCOMPARE(r.runs, 200);
    for (int k = 0; k < kNumStates; ++k) {
      if (k >= kDv && k < kEps) continue;  // the issue asks for phi, eps, nabla, alpha
      const StateStats& s = r.states[k];
      QVERIFY2(s.nees > 0.6 && s.nees < 1.4, qPrintable(QString("%1 NEES %2").arg(kStateNames[k].data()).arg(s.nees)));
      QVERIFY2(s.within3Sigma >= 0.95,
               qPrintable(QString("%1 within 3 sigma %2").arg(kStateNames[k].data()).arg(s.within3Sigma)));
    }
  }
  void threeStarsPerFrameConsistent() {
    // Investigated: "phi_U NEES 1.6 with 3 stars per frame against 1.1 with one" is the first
    // 100 runs of seed 1 (1.603). Over 2000 runs phi_U NEES is 1.025 with 3 stars and 1.020 with
    // one; blocks of 100 runs range 0.77-1.60 (3 stars) and 0.78-1.51 (one star), no dependence
    // on the geometry (phi_U sigma quintiles 0.93-1.12), z kurtosis 2.95 (docs/results.md).
    // 600 runs put the standard error of a NEES near 0.06: a real 1.6 would fail here.
    Scenario sc = Scenario::preset("paper-group1");
    sc.star.starsPerFrame = 3;
    MonteCarloOptions o;
    o.runs = 600;
    o.threads = 2;
    o.seed = 11;
    const MonteCarloResult r = runMonteCarlo(sc, o);
    for (int k = 0; k < kNumStates; ++k) {
      if (k >= kDv && k < kEps) continue;
      const StateStats& s = r.states[k];
      qInfo("%s NEES %.3f", kStateNames[k].data(), s.nees);
      QVERIFY2(s.nees > 0.75 && s.nees < 1.25,
               qPrintable(QString("%1 NEES %2").arg(kStateNames[k].data()).arg(s.nees)));
    }
  }
  void threadsDoNotChangeResults() {
    MonteCarloOptions o;
    o.runs = 6;
    o.seed = 9;
    o.threads = 1;
    const MonteCarloResult a = runMonteCarlo(Scenario::preset("paper-group1"), o);
    o.threads = 3;
    const MonteCarloResult b = runMonteCarlo(Scenario::preset("paper-group1"), o);
    for (int i = 0; i < 6; ++i) QVERIFY(a.errors[i] == b.errors[i]);
  }
  void group3LeavesAlphaZ() {
    const MonteCarloResult g3 = mc("paper-group3", 40);
    const MonteCarloResult g2 = mc("paper-group2", 40);
    qInfo("alpha_z std: group 3 %.1f\", group 2 %.2f\"", g3.states[kAlpha + 2].std / units::kArcsec,
          g2.states[kAlpha + 2].std / units::kArcsec);
    QVERIFY(g3.states[kAlpha + 2].std > 5 * g2.states[kAlpha + 2].std);
    QVERIFY(g3.states[kAlpha + 2].std > 20 * g3.states[kAlpha].std);
  }
  void group5WorseThanGroup1() {
    const MonteCarloResult g1 = mc("paper-group1", 60);
    const MonteCarloResult g5 = mc("paper-group5", 60);
    for (int k = kAlpha; k < kAlpha + 3; ++k) {
      qInfo("%s rms: group 1 %.3f\", group 5 %.3f\"", kStateNames[k].data(), g1.states[k].rms / units::kArcsec,
            g5.states[k].rms / units::kArcsec);
      QVERIFY(g5.states[k].rms > g1.states[k].rms);
    }
  }
  void shardsMergeToTheSingleRunBitForBit() {
    // Issue 24 item 7: 200 runs as 4 shards (each through its JSON, as on four machines) merged in
    // any order equal the single run: every run's error and sigma, and every statistic, bit for bit.
    // Group 6 has the least-squares baseline, so its rows travel too.
    const Scenario sc = Scenario::preset("paper-group6");
    MonteCarloOptions o;
    o.runs = 200;
    o.threads = 2;
    o.seed = 11;
    const MonteCarloResult all = runMonteCarlo(sc, o);
    std::vector<MonteCarloResult> shards;
    for (int k : {3, 1, 4, 2}) {
      MonteCarloOptions so = o;
      so.threads = 1;
      so.shard = k;
      so.shardCount = 4;
      const MonteCarloResult s = runMonteCarlo(sc, so);
      QCOMPARE(s.runs, 50);
      const nlohmann::json j = nlohmann::json::parse(monteCarloShardJson(s).dump(2));
      shards.push_back(monteCarloFromShardJson(j, "shard " + std::to_string(k)));
    }
    const MonteCarloResult m = mergeMonteCarlo(shards, {"3", "1", "4", "2"});
    QCOMPARE(m.runs, all.runs);
    QCOMPARE(m.runIndex, all.runIndex);
    for (int i = 0; i < all.runs; ++i) {
      QVERIFY(std::memcmp(m.errors[i].data(), all.errors[i].data(), sizeof(double) * kNumStates) == 0);
      QVERIFY(std::memcmp(m.sigmas[i].data(), all.sigmas[i].data(), sizeof(double) * kNumStates) == 0);
    }
    for (int k = 0; k < kNumStates; ++k) QVERIFY(std::memcmp(&m.states[k], &all.states[k], sizeof(StateStats)) == 0);
    QVERIFY(m.lsq && all.lsq);
    for (int k = 0; k < 3; ++k) QVERIFY(std::memcmp(&(*m.lsq)[k], &(*all.lsq)[k], sizeof(StateStats)) == 0);
    QCOMPARE(monteCarloJson(m)["states"].dump(), monteCarloJson(all)["states"].dump());
    // A shard given twice, or one missing, is refused by name.
    QVERIFY_THROWS_EXCEPTION(InputError, mergeMonteCarlo({shards[0], shards[0], shards[1], shards[2]}, {}));
    QVERIFY_THROWS_EXCEPTION(InputError, mergeMonteCarlo({shards[0], shards[1], shards[2]}, {}));
  }

  void leastSquaresWorseThanFilter() {
    const MonteCarloResult g6 = mc("paper-group6", 40);
    QVERIFY(g6.lsq.has_value());
    for (int k = 0; k < 3; ++k) {
      qInfo("alpha_%c rms: filter %.3f\", least squares %.3f\"", "xyz"[k], g6.states[kAlpha + k].rms / units::kArcsec,
            (*g6.lsq)[k].rms / units::kArcsec);
      QVERIFY((*g6.lsq)[k].rms > 2 * g6.states[kAlpha + k].rms);
    }
  }
};

QTEST_GUILESS_MAIN(TstMonteCarlo)
#include "tst_montecarlo.moc"
