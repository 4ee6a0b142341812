// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file montecarlo.h
/// Monte Carlo over seeds: run i uses seed Rng::deriveSeed(seed, i), so the result does not
/// depend on the number of threads. Statistics of the final error (estimate - truth).
#include <atomic>
#include <functional>
#include <optional>

#include <nlohmann/json_fwd.hpp>

#include "run_result.h"
#include "scenario.h"

namespace starcal {

struct StateStats {
  double mean = 0, std = 0, rms = 0, meanSigma = 0, nees = 0, within3Sigma = 0;  ///< SI
};

struct MonteCarloResult {
  std::string scenario;
  int runs = 0;
  int threads = 1;
  std::uint64_t seed = 0;
  bool cancelled = false;
  std::array<StateStats, kNumStates> states;
  /// Final errors per run, SI (runs x 15), for histograms.
  std::vector<StateVec> errors;
  std::vector<StateVec> sigmas;
  /// Least-squares baseline errors of alpha (group 6), if the scenario asks for it.
  std::optional<std::array<StateStats, 3>> lsq;
  double wallSeconds = 0;
  /// The run index of each row of errors and sigmas (0 .. totalRuns - 1), in increasing order; run i
  /// used seed Rng::deriveSeed(seed, i). The least-squares errors per row, when the scenario asks.
  std::vector<int> runIndex;
  std::vector<Vec3> lsqErrors;
  /// A shard (MonteCarloOptions::shard): its number 1 .. shardCount; 1 of 1 for a whole run or a merge.
  int shard = 1, shardCount = 1;
  int totalRuns = 0;  ///< the runs of the whole Monte Carlo the shards are part of
};

struct MonteCarloOptions {
  int runs = 100;
  int threads = 1;
  std::uint64_t seed = 1;
  /// Each run's table heading (the plan's initial yaw) drawn uniformly in [-180, 180) deg from the
  /// run's seed: with "alignment": "from_data" this measures the whole procedure at any heading.
  bool randomHeading = false;
  std::function<void(int done, int total)> progress;  ///< called from worker threads, serialised
  const std::atomic<bool>* cancel = nullptr;
  /// Run only shard `shard` (1 .. shardCount) of the runs: run indices i with i % shardCount ==
  /// shard - 1, each with the seed it has in the whole Monte Carlo (docs/results.md, "Monte Carlo on
  /// several machines"). mergeMonteCarlo() combines the shards into the result of one run, bit for bit.
  int shard = 1, shardCount = 1;
};

MonteCarloResult runMonteCarlo(const Scenario& sc, const MonteCarloOptions& opt);

/// The statistics of rows already in r (errors, sigmas, lsqErrors, in run order), as runMonteCarlo
/// computes them: the one place of that arithmetic, so a merge equals a single run bit for bit.
void computeMonteCarloStats(MonteCarloResult& r, bool lsq);

/// The shards of one Monte Carlo (the same scenario, seed and total of runs, every shard once, none
/// cancelled) combined into its result: rows in run order and the statistics of a single run. Throws
/// InputError naming the shard (its `names` entry) that does not fit.
MonteCarloResult mergeMonteCarlo(const std::vector<MonteCarloResult>& shards, const std::vector<std::string>& names);

/// monteCarloJson plus what a merge needs: "shard": {"index", "count", "total_runs"} and "run_results":
/// [{"run", "error": [15, SI], "sigma": [15, SI], "lsq_error": [3, SI] or null}], the doubles written so
/// that they read back exactly.
nlohmann::json monteCarloShardJson(const MonteCarloResult& r);
/// The result in a shard JSON (monteCarloShardJson); InputError naming `where` and the field otherwise.
MonteCarloResult monteCarloFromShardJson(const nlohmann::json& j, const std::string& where);

/// {"runs", "threads", "seed", "scenario", "states": {NAME:
/// {"mean","std","rms","mean_sigma","nees","within_3sigma","unit"}}, "lsq"}
nlohmann::json monteCarloJson(const MonteCarloResult& r);
/// A text table laid out like Table 2 of the paper (mean and standard deviation per state,
/// plus the filter's mean sigma and NEES).
std::string monteCarloTable(const MonteCarloResult& r);

}  // namespace starcal
