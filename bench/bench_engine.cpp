// SPDX-License-Identifier: GPL-3.0-or-later
// Engine benchmarks (issue 2 and 3 targets). Run on demand: ctest -L bench -V, or directly.
//   1. one 1000 s paper-group1 run (simulation, mechanization, filter): <= 20 ms on one core
//   2. Monte Carlo scales with --threads (ratio of wall times measured in the same process)
//   3. a 10-hour session runs in bounded memory (history decimated to a fixed number of rows)
//   4. covariance-only observability prediction of the paper's plan: <= 10 ms
// Exits 1 when a target is missed. Timings are medians; the machine is shared, so compare ratios.
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>
#include <vector>

#include "montecarlo.h"
#include "observability.h"
#include "session.h"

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

int main() {
  bool ok = true;
  const Scenario g1 = Scenario::preset("paper-group1");
  runSimulation(g1, 1);  // warm up

  RunOptions noHist;
  noHist.historyInterval = 0;
  noHist.keepInnovations = false;
  const double tRun = medianCpuMs(21, [&] { runSimulation(g1, 1); });
  const double tBare = medianCpuMs(21, [&] { runSimulation(g1, 1, noHist); });
  const double tWall = medianMs(21, [&] { runSimulation(g1, 1); });
  std::printf("1. paper-group1, 1000 s: %.2f ms CPU with 1 s history (wall %.2f ms), %.2f ms CPU without history "
              "(target <= 20 ms on one core)\n", tRun, tWall, tBare);
  ok = ok && tRun <= 20.0;

  const double tObs = medianCpuMs(21, [&] { analyzeObservability(g1); });
  std::printf("4. observability prediction, paper plan: %.2f ms CPU (wall %.2f ms) (target <= 10 ms)\n", tObs,
              medianMs(11, [&] { analyzeObservability(g1); }));
  ok = ok && tObs <= 10.0;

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
  std::printf("2. Monte Carlo 40 runs: %.0f ms on 1 thread, %.0f ms on %d threads (speed-up %.2f of %d; load average %.1f%s)\n",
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
  std::printf("3. 10-hour session: %.2f s, %zu history rows (interval %.0f s, bound 20000), %zu innovation rows, "
              "peak RSS %ld -> %ld kB (+%ld kB)\n",
              tLong / 1000, lr.history.size(), lr.history.size() > 1 ? lr.history[1].t - lr.history[0].t : 0.0,
              lr.innovations.size(), rss0, rss1, rss1 - rss0);
  ok = ok && lr.history.size() <= 20000 && lr.innovations.size() <= 20000 && (rss1 - rss0) < 200000;
  std::printf("%s\n", ok ? "all engine targets met" : "TARGET MISSED");
  return ok ? 0 : 1;
}
