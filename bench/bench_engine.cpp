// SPDX-License-Identifier: GPL-3.0-or-later
// Engine benchmarks (issue 2, 3 and 14 targets). Run on demand: ctest -L bench -V, or directly.
//   1. one 1000 s paper-group1 run (simulation, mechanization, filter): issue 2 asked for 20 ms
//      (issue 14's 8 ms: bench/speed_ratio.sh)
//   2. Monte Carlo scales with --threads (ratio of wall times measured in the same process)
//   3. a 10-hour session runs in bounded memory (history decimated to a fixed number of rows)
//   4. covariance-only observability prediction of the paper's plan: issue 3 asked for 10 ms (issue
//      14's 1 ms: bench/speed_ratio.sh)
//   5. a design search for a two-axis table (paper-group1, the paper plan's alpha sigma): <= 10 s
// The issue-14 run and prediction targets are ratios to the code of the day the issue was filed:
// bench/speed_ratio.sh measures them (both builds alternately, same session). The exit code judges
// the older absolute targets and the design search's 10 s.
// Exits 1 when a target is missed. Timings are medians; the machine is shared, so compare ratios.
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "design.h"
#include "montecarlo.h"
#include "observability.h"
#include "pipeline/simulation_run.h"

using namespace starcal;
using Clock = std::chrono::steady_clock;

namespace {
double ms(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }
double threadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}
/// Median wall time of n calls.
template <typename F>
double medianMs(int n, F f) {
  std::vector<double> t;
  for (int i = 0; i < n; ++i) {
    const auto a = Clock::now();
    f();
    t.push_back(ms(a, Clock::now()));
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}
/// Median CPU time of this thread over n calls: what one core spends, less sensitive than wall
/// time to other processes on a shared machine (still inflated by shared caches).
template <typename F>
double medianCpuMs(int n, F f) {
  std::vector<double> t;
  for (int i = 0; i < n; ++i) {
    const double a = threadCpuMs();
    f();
    t.push_back(threadCpuMs() - a);
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}
long maxRssKb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}
}  // namespace

int main(int argc, char** argv) {
  bool ok = true;
  const Scenario g1 = Scenario::preset("paper-group1");
  // Profiling aid: "bench_engine run N" or "bench_engine predict N" repeats one item N times, no report.
  // "bench_engine dump": the numbers a speed-up must not change (predictions and runs of five presets,
  // a 100-run Monte Carlo of paper-group1), printed to 17 digits for a diff against the previous code.
  if (argc == 2 && std::string(argv[1]) == "dump") {
    for (const char* name : {"paper-group1", "paper-group2", "paper-group3", "sky-wide", "sky-narrow"}) {
      const Scenario sc = Scenario::preset(name);
      const ObservabilityReport r = analyzeObservability(sc);
      for (const auto& seg : r.segments)
        for (int i = 0; i < kNumStates; ++i)
          std::printf("pred %s seg %d %d %.17g\n", name, seg.segment, i, seg.sigma[i]);
      for (int i = 0; i < kNumStates; ++i)
        std::printf("pred %s eig %d %.17g\n", name, i, r.segments.back().eigenvalues[i]);
      for (const auto& c : r.checks) std::printf("pred %s check %s\n", name, c.code.c_str());
      const RunResult rr = runSimulation(sc, 3);
      for (int i = 0; i < kNumStates; ++i)
        std::printf("run %s %d est %.17g sigma %.17g\n", name, i, rr.finalEst[i], rr.finalSigma[i]);
    }
    MonteCarloOptions mo;
    mo.runs = 100;
    mo.threads = 2;
    const MonteCarloResult mc = runMonteCarlo(g1, mo);
    for (int i = 0; i < kNumStates; ++i)
      std::printf("mc %d mean %.17g std %.17g rms %.17g sigma %.17g nees %.17g\n", i, mc.states[i].mean,
                  mc.states[i].std, mc.states[i].rms, mc.states[i].meanSigma, mc.states[i].nees);
    return 0;
  }
  if (argc == 3) {
    const std::string what = argv[1];
    const int n = std::atoi(argv[2]);
    for (int i = 0; i < n; ++i) {
      if (what == "run")
        runSimulation(g1, 1);
      else if (what == "predict")
        analyzeObservability(g1);
      else if (what == "sigma") {  // what a design search asks: sigma only
        ObservabilityOptions o;
        o.historyInterval = 0;
        o.runChecks = false;
        o.segmentDetails = false;
        analyzeObservability(g1, o);
      } else
        return 2;
    }
    return 0;
  }
  runSimulation(g1, 1);  // warm up

  RunOptions noHist;
  noHist.historyInterval = 0;
  noHist.keepInnovations = false;
  const double tRun = medianCpuMs(21, [&] { runSimulation(g1, 1); });
  const double tBare = medianCpuMs(21, [&] { runSimulation(g1, 1, noHist); });
  const double tWall = medianMs(21, [&] { runSimulation(g1, 1); });
  std::printf(
      "1. paper-group1, 1000 s: %.2f ms CPU with 1 s history (wall %.2f ms), %.2f ms CPU without history "
      "(issue 2's 20 ms: %s; issue 14's 8 ms is a ratio to the code of its day: bench/speed_ratio.sh)\n",
      tRun, tWall, tBare, tRun <= 20.0 ? "met" : "MISSED");
  ok = ok && tRun <= 20.0;

  const double tObs = medianCpuMs(21, [&] { analyzeObservability(g1); });
  std::printf(
      "4. observability prediction, paper plan: %.2f ms CPU (wall %.2f ms) (issue 3's 10 ms: %s; issue 14's 1 ms: "
      "bench/speed_ratio.sh)\n",
      tObs, medianMs(11, [&] { analyzeObservability(g1); }), tObs <= 10.0 ? "met" : "MISSED");
  ok = ok && tObs <= 10.0;

  {
    ObservabilityOptions o;
    o.historyInterval = 0;
    o.runChecks = false;
    DesignOptions dopt;
    dopt.target.segment<3>(kAlpha) = analyzeObservability(g1, o).finalSigma.segment<3>(kAlpha);
    dopt.table = defaultTable(TableKind::TwoAxis);
    const double c0 = threadCpuMs();
    const DesignResult dr = designPlan(g1, dopt);
    const double tDesign = (threadCpuMs() - c0) / 1000.0;
    std::printf(
        "5. design search, two-axis table, paper-group1 to the paper plan's alpha sigma: %.2f s CPU (wall %.2f s), "
        "%d predictions, %s a %.0f s plan (target <= 10 s: %s)\n",
        tDesign, dr.searchSeconds, dr.evaluations, dr.reached ? "reached with" : "NOT reached, best", dr.duration,
        tDesign <= 10.0 ? "met" : "MISSED");
    ok = ok && dr.reached && tDesign <= 10.0;
  }

  const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  MonteCarloOptions mo;
  mo.runs = 40;
  mo.threads = 1;
  const double t1 = medianMs(3, [&] { runMonteCarlo(g1, mo); });
  mo.threads = hw;
  const double tk = medianMs(3, [&] { runMonteCarlo(g1, mo); });
  double load = 0;
  if (FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf", &load) != 1) load = 0;
    std::fclose(f);
  }
  const bool busy = load > 0.75 * hw;
  std::printf(
      "2. Monte Carlo 40 runs: %.0f ms on 1 thread, %.0f ms on %d threads (speed-up %.2f of %d; load average %.1f%s)\n",
      t1, tk, hw, t1 / tk, hw, load, busy ? ": machine busy, scaling not judged" : "");
  if (hw > 1 && !busy) ok = ok && t1 / tk > 0.6 * hw;

  // 10 hours: the paper plan's motions repeated, holds stretched.
  Scenario longSc = g1;
  const Plan one = Plan::paperDefault().withDurations();
  Plan lp;
  for (int rep = 0; rep < 36; ++rep) lp.segments.insert(lp.segments.end(), one.segments.begin(), one.segments.end());
  longSc.plan = lp;
  const long rss0 = maxRssKb();
  RunOptions lo;
  lo.historyInterval = 1.0;
  lo.maxHistoryRows = 20000;
  const auto a = Clock::now();
  const RunResult lr = runSimulation(longSc, 1, lo);
  const double tLong = ms(a, Clock::now());
  const long rss1 = maxRssKb();
  std::printf(
      "3. 10-hour session: %.2f s, %zu history rows (interval %.0f s, bound 20000), %zu innovation rows, "
      "peak RSS %ld -> %ld kB (+%ld kB)\n",
      tLong / 1000, lr.history.size(), lr.history.size() > 1 ? lr.history[1].t - lr.history[0].t : 0.0,
      lr.innovations.size(), rss0, rss1, rss1 - rss0);
  ok = ok && lr.history.size() <= 20000 && lr.innovations.size() <= 20000 && (rss1 - rss0) < 200000;
  std::printf("%s\n", ok ? "all engine targets met" : "TARGET MISSED");
  return ok ? 0 : 1;
}
