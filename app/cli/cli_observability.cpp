// SPDX-License-Identifier: GPL-3.0-or-later
// starcal-cli observability: per-segment predicted sigma and degree, rank, weak directions, checks.
#include <chrono>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "cli_args.h"
#include "cli_commands.h"
#include "cli_options.h"
#include "cli_scenario.h"
#include "json_util.h"
#include "observability.h"
#include "scenario.h"
#include "sky/pointing.h"

namespace starcal::cli {

int cmdObservability(const std::vector<std::string>& args) {
  const Args a = argsFor(observabilityCommand(), args);
  const Scenario sc = loadScenarioArgs(a);
  ObservabilityOptions opt;
  // --target NAME=VALUE[,NAME=VALUE...] in reporting units, e.g. alpha_z=0.5
  opt.target = sigmaTargetsArg(a);
  if (!a.has("--target")) opt.target = sc.sigmaTarget;  // the scenario's targets unless given here
  const auto t0 = std::chrono::steady_clock::now();
  const ObservabilityReport r = analyzeObservability(sc, opt);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (a.has("--json")) jsonu::writeFileAtomic(a.get("--json"), observabilityJson(r).dump(2) + "\n");

  std::printf("observability of %s (%.0f s plan), predicted in %.1f ms\n", sc.name.c_str(), r.duration, ms);
  const int order[] = {kPhi,   kPhi + 1,   kPhi + 2,   kEps,   kEps + 1,   kEps + 2,
                       kNabla, kNabla + 1, kNabla + 2, kAlpha, kAlpha + 1, kAlpha + 2};
  std::printf("predicted 1-sigma at the end of each segment (degree sqrt(P0/P) in brackets)\n");
  std::printf("%-4s %7s %4s", "seg", "end_s", "rank");
  for (int i : order) std::printf(" %15s", std::string(kStateNames[i]).c_str());
  std::printf("\n%-4s %7s %4s", "", "", "");
  for (int i : order) std::printf(" %15s", std::string(stateUnit(i)).c_str());
  std::printf("\n");
  for (const auto& s : r.segments) {
    std::printf("%-4d %7.1f %4d", s.segment + 1, s.end, s.rank);
    for (int i : order) {
      char cell[32];
      std::snprintf(cell, sizeof cell, "%.3g (%.3g)", s.sigma[i] * stateScale(i), s.degree[i]);
      std::printf(" %15s", cell);
    }
    std::printf("\n");
    for (const auto& w : s.weak) std::printf("       weak: %s\n", w.text.c_str());
  }
  // What-if: the same scenario with another plan, or with one segment removed, state by state.
  if (a.has("--compare-plan") || a.has("--without-segment")) {
    Scenario other = sc;
    std::string what;
    if (a.has("--compare-plan")) {
      other.plan = Plan::load(a.get("--compare-plan"));
      what = "plan " + a.get("--compare-plan");
    } else {
      const long long n = a.integer("--without-segment", 1, 1, static_cast<long long>(sc.plan.segments.size()));
      // Holds given as durations: removing a segment must not move later absolute hold ends.
      other.plan = sky::resolvedPointing(sc).plan.withDurations();
      other.plan.segments.erase(other.plan.segments.begin() + (n - 1));
      if (other.plan.segments.empty()) throw UsageError("--without-segment: the plan would have no segment left");
      what = "without segment " + std::to_string(n);
    }
    other.plan.validate();
    const ObservabilityReport b = analyzeObservability(other, opt);
    std::printf("what-if: %s (final 1-sigma, ratio = what-if / this plan)\n", what.c_str());
    std::printf("  %-9s %12s %12s %8s  %s\n", "state", "this plan", "what-if", "ratio", "unit");
    for (const WhatIfRow& w : compareObservability(r, b)) {
      if (w.state >= kDv && w.state < kEps) continue;
      std::printf("  %-9s %12.4g %12.4g %8.3f  %s\n", std::string(kStateNames[w.state]).c_str(),
                  w.sigmaA * stateScale(w.state), w.sigmaB * stateScale(w.state), w.ratio,
                  std::string(stateUnit(w.state)).c_str());
    }
  }
  std::printf("checks:\n");
  if (r.checks.empty()) std::printf("  none: every state is observable with this plan\n");
  for (const auto& c : r.checks) {
    std::printf("  [%s] %s: %s\n      fix: %s\n", c.severity.c_str(), c.code.c_str(), c.message.c_str(), c.fix.c_str());
    if (c.improvedState >= 0)
      std::printf("      if fixed: %s %.4g -> %.4g %s (x%.3g)\n", std::string(kStateNames[c.improvedState]).c_str(),
                  r.finalSigma[c.improvedState] * stateScale(c.improvedState),
                  c.sigmaIfFixed * stateScale(c.improvedState), std::string(stateUnit(c.improvedState)).c_str(),
                  c.improvement);
  }
  return 0;
}

}  // namespace starcal::cli
