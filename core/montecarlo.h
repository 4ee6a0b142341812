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
  StateLayout layout;               ///< the states of the runs (the scenario's model)
  std::vector<StateStats> states;  ///< one per state of the layout
  /// Final errors per run, SI (runs x layout size), for histograms.
  std::vector<Eigen::VectorXd> errors;
  std::vector<Eigen::VectorXd> sigmas;
  /// Least-squares baseline errors of alpha (group 6), if the scenario asks for it.
  std::optional<std::array<StateStats, 3>> lsq;
  double wallSeconds = 0;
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
};

MonteCarloResult runMonteCarlo(const Scenario& sc, const MonteCarloOptions& opt);

/// {"runs", "threads", "seed", "scenario", "states": {NAME:
/// {"mean","std","rms","mean_sigma","nees","within_3sigma","unit"}}, "lsq"}
nlohmann::json monteCarloJson(const MonteCarloResult& r);
/// A text table laid out like Table 2 of the paper (mean and standard deviation per state,
/// plus the filter's mean sigma and NEES).
std::string monteCarloTable(const MonteCarloResult& r);

}  // namespace starcal
