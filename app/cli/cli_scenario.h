// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file cli_scenario.h
/// The scenario options every command shares: (--preset NAME | --scenario FILE) [--plan FILE] [--seed N].
#include <cstdint>

#include "cli_args.h"
#include "scenario.h"

namespace starcal::cli {

/// (--preset NAME | --scenario FILE) [--plan FILE] [--seed N], declared once: loadScenarioArgs reads them.
inline OptionSpecs scenarioOptionSpecs(bool seed = true) {
  OptionSpecs o = {textOpt("--preset", "NAME", "a built-in scenario (starcal-cli presets)"),
                   textOpt("--scenario", "FILE", "a scenario JSON file (docs/formats.md)"),
                   textOpt("--plan", "FILE", "replace the scenario's plan by this plan JSON file")};
  if (seed) o.push_back(intOpt("--seed", "N", 0, 4611686018427387904.0, "the scenario's", "random seed"));
  return o;
}
/// The scenario the options name, validated; UsageError or InputError (naming the file and field).
inline Scenario loadScenarioArgs(const Args& a) {
  if (a.has("--preset") == a.has("--scenario"))
    throw UsageError("give exactly one of --preset NAME or --scenario FILE");
  Scenario sc = a.has("--preset") ? Scenario::preset(a.get("--preset")) : Scenario::load(a.get("--scenario"));
  if (a.has("--plan")) sc.plan = Plan::load(a.get("--plan"));
  if (a.has("--seed")) sc.seed = static_cast<std::uint64_t>(a.integer("--seed", 1));  // the declared range
  sc.validate();
  return sc;
}

}  // namespace starcal::cli
