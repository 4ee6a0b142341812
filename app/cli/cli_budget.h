// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file cli_budget.h
/// The uncertainty budget of run, live, replay and calibrate (core/uncertainty_budget.h): computed
/// unless --no-budget, with --budget-runs Monte Carlo runs; its table printed under the result and
/// its JSON in the summary ("uncertainty_budget", docs/formats.md).
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_args.h"
#include "uncertainty_budget.h"

namespace starcal::cli {

/// Whether to skip the budget: --no-budget, or the test seam STARCAL_TEST_NO_BUDGET=1 when no
/// --budget-runs is given (.ci/run's sanitizer stage sets it: there the budget's twin runs cost
/// minutes per command; tst_uncertainty_budget and the runs with --budget-runs still compute it).
/// For the tests only (docs/README.md).
inline bool budgetSkipped(const Args& a) {
  if (a.has("--no-budget")) return true;
  const char* v = std::getenv("STARCAL_TEST_NO_BUDGET");
  return v && std::string(v) == "1" && !a.has("--budget-runs");
}

/// The budget of r, or nothing with --no-budget. A line on stderr says what it runs (unless quiet).
inline std::optional<UncertaintyBudget> budgetFor(const Args& a, const RunResult& r, const BudgetInputs& in,
                                                  bool quiet) {
  if (budgetSkipped(a)) return std::nullopt;
  BudgetOptions o;
  o.monteCarloRuns = static_cast<int>(a.integer("--budget-runs", o.monteCarloRuns));
  if (!quiet)
    std::fprintf(stderr, "uncertainty budget: twin runs of the plan and %d Monte Carlo runs...\n", o.monteCarloRuns);
  return computeUncertaintyBudget(r, in, o);
}

/// The summary's "uncertainty_budget": the budget, or {"computed": false, "error": "--no-budget"}.
inline nlohmann::json budgetJson(const std::optional<UncertaintyBudget>& b) {
  return b ? uncertaintyBudgetJson(*b) : nlohmann::json{{"computed", false}, {"error", "skipped (--no-budget)"}};
}

}  // namespace starcal::cli
