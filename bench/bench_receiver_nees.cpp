// SPDX-License-Identifier: GPL-3.0-or-later
// NEES of real receiver sessions against the uncertainty budget's twin Monte Carlo (core/
// uncertainty_budget.h) for the same plan. N device seeds are played by SimDevice straight into a
// LivePipeline of the receiver's scenario (alignment from the data, the time-offset state on): the
// NEES of each calibrated state is the mean of ((estimate - device truth) / final sigma)^2 over the
// sessions. The budget of the first session then runs its own twin Monte Carlo of N runs.
//
//   bench_receiver_nees [runs=50] [plan=short|group1] [truth=fixed|drawn] [seed0=1000]
//                       [single_star_wait_s=0] [budgets=1]
//
// Session k has device seed seed0 + k; the budgets are those of sessions 0 .. budgets-1.
// single_star_wait_s > 0 sets the receivers' AlignmentOptions::singleStarWait (10: most sessions
// align from one star, level_and_star; the twins keep the default).
//
// short: paper-group1 with a 177 s plan (hold 30, z 90 deg at 10 deg/s, hold 40, x 90, hold 40,
// z 90, hold 40). Prints both NEES rows and the band; exits 1 when a receiver NEES is above it.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "chi2.h"
#include "receiver/live_pipeline.h"
#include "receiver_test_util.h"
#include "simdevice/sim_device.h"
#include "units.h"

using namespace starcal;
using namespace starcal::live;

namespace {

struct Session {
  StateVec x = StateVec::Zero(), sigma = StateVec::Zero(), truth = StateVec::Zero();
  bool aligned = false;
  std::string method, alignText;
  RunResult result;
  BudgetInputs inputs;
};

double gSingleStarWait = 0.0;  // > 0: the receiver's AlignmentOptions::singleStarWait

Session play(const Scenario& sc, std::uint64_t seed, bool keep) {
  PipelineOptions po;
  if (gSingleStarWait > 0) po.feeder.alignment.singleStarWait = gSingleStarWait;
  LivePipeline p(LivePipeline::header(sc, LivePipeline::optionsFor(sc), "bench"), po);
  SimDevice dev(sc, seed);
  testutil::playInto(dev, p);
  Session s;
  s.aligned = p.feeder().aligned();
  if (!s.aligned) return s;
  s.method = p.feeder().alignment() ? p.feeder().alignment()->method : "given";
  if (p.feeder().alignment()) s.alignText = p.feeder().alignment()->text;
  const Estimate e = p.feeder().engine().estimate();
  s.x = e.x;
  s.sigma = e.sigma;
  const RunTruth& tr = dev.simulator().truth();
  s.truth.segment<3>(kEps) = tr.gyroBias;
  s.truth.segment<3>(kNabla) = tr.accelBias;
  s.truth.segment<3>(kAlpha) = tr.installation;
  if (keep) {
    s.result = p.result(false);
    s.inputs = receiverBudgetInputs(p);
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(2, std::atoi(argv[1])) : 50;
  const std::string plan = argc > 2 ? argv[2] : "short";
  const std::string truth = argc > 3 ? argv[3] : "fixed";
  Scenario sc = plan == "group1" ? Scenario::preset("paper-group1") : testutil::turnsPlan177();
  if (truth == "drawn") sc.truth = TruthMode::Drawn;
  const std::uint64_t seed0 = argc > 4 ? std::strtoull(argv[4], nullptr, 10) : 1000;
  if (argc > 5) gSingleStarWait = std::atof(argv[5]);

  std::vector<Session> sessions(static_cast<std::size_t>(runs));
  std::atomic<int> next{0};
  auto worker = [&] {
    for (int k; (k = next.fetch_add(1)) < runs;)
      sessions[static_cast<std::size_t>(k)] = play(sc, seed0 + static_cast<std::uint64_t>(k), k == 0);
  };
  std::thread t2(worker);
  worker();
  t2.join();

  StateVec sum = StateVec::Zero();
  int n = 0;
  std::map<std::string, int> methods;
  for (const Session& s : sessions) {
    if (!s.aligned) continue;
    ++n;
    ++methods[s.method];
    for (int i = kEps; i < kNumStates; ++i) sum[i] += std::pow((s.x[i] - s.truth[i]) / s.sigma[i], 2);
  }
  const double tail = 0.05 / 9.0 / 2.0;
  const double lo = chi2Quantile(tail, n) / n, hi = chi2Quantile(1.0 - tail, n) / n;
  std::printf("plan %s, truth %s: %d of %d receiver sessions aligned; band [%.2f, %.2f]\n", plan.c_str(), truth.c_str(),
              n, runs, lo, hi);
  for (const auto& [m, c] : methods) std::printf("  aligned from %s: %d\n", m.c_str(), c);
  std::printf("%-22s", "state");
  for (int i = kEps; i < kNumStates; ++i) std::printf(" %8s", std::string(kStateNames[i]).c_str());
  std::printf("\n%-22s", "receiver sessions");
  bool over = false;
  for (int i = kEps; i < kNumStates; ++i) {
    std::printf(" %8.2f", sum[i] / n);
    over = over || sum[i] / n > hi;
  }
  std::printf("\n");

  // The budgets of the first `budgets` sessions (each its own twin Monte Carlo of `runs` runs).
  const int budgets = argc > 6 ? std::max(1, std::atoi(argv[6])) : 1;
  StateVec worst = StateVec::Zero();
  for (int k = 0; k < budgets && k < runs; ++k) {
    Session& s0 = sessions[static_cast<std::size_t>(k)];
    if (k > 0) s0 = play(sc, seed0 + static_cast<std::uint64_t>(k), true);
    BudgetOptions bo;
    bo.monteCarloRuns = runs;
    bo.threads = 2;
    const UncertaintyBudget b = computeUncertaintyBudget(s0.result, s0.inputs, bo);
    std::printf("%-22s", ("twin MC of seed " + std::to_string(seed0 + static_cast<std::uint64_t>(k))).c_str());
    if (!b.computed) {
      std::printf(" not computed: %s\n", b.error.c_str());
      continue;
    }
    for (int i = kEps; i < kNumStates; ++i) {
      std::printf(" %8.2f", b.nees[i]);
      worst[i] = std::max(worst[i], b.nees[i]);
    }
    std::printf("   (%s; %s)\n", b.twinStars.c_str(), s0.alignText.c_str());
  }
  if (budgets > 1) {
    std::printf("%-22s", "twin MC, largest");
    for (int i = kEps; i < kNumStates; ++i) std::printf(" %8.2f", worst[i]);
    std::printf("\n");
  }
  return over ? 1 : 0;
}
