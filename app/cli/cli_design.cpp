// SPDX-License-Identifier: GPL-3.0-or-later
// starcal-cli design: the shortest plan whose predicted sigma reaches every target on a given
// table (core/design.h), or a refusal naming the target it cannot reach and why.
#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_args.h"
#include "cli_commands.h"
#include "cli_options.h"
#include "cli_progress.h"
#include "cli_scenario.h"
#include "design.h"
#include "json_util.h"
#include "units.h"

namespace starcal::cli {

namespace {
std::vector<std::string> splitAxes(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(item);
  return out;
}
}  // namespace

int cmdDesign(const std::vector<std::string>& args) {
  const Args a = argsFor(designCommand(), args);
  const Scenario sc = loadScenarioArgs(a);
  if (!a.has("--target")) throw UsageError("--target: expected the sigma to reach, e.g. --target alpha=1,1,3");
  DesignOptions opt;
  try {
    opt.target = parseDesignTargets(a.get("--target"));
    opt.table = defaultTable(parseTableKind(a.get("--table", "two-axis")));
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
  if (a.has("--margin")) opt.margin = a.real("--margin", 0);
  if (!(opt.margin >= 0.0 && opt.margin < 0.9))
    throw UsageError("--margin: expected a fraction in [0, 0.9), e.g. 0.15");
  TableLimits& tb = opt.table;
  if (a.has("--axes")) tb.axes = splitAxes(a.get("--axes"));
  if (a.has("--max-rate")) tb.maxRate = a.real("--max-rate", 0) * units::kDeg;
  if (a.has("--max-accel")) tb.maxAccel = a.real("--max-accel", 0) * units::kDeg;
  if (a.has("--settle")) tb.settle = a.real("--settle", 0);
  if (a.has("--max-duration")) tb.maxDuration = a.real("--max-duration", 0);
  try {
    validateTable(tb);
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
  cli::ProgressLine prog(a.has("--quiet"));
  opt.progress = [&prog](double f, const std::string& what) { prog(f, what); };
  const DesignResult r = designPlan(sc, opt);
  if (a.has("--json")) jsonu::writeFileAtomic(a.get("--json"), designJson(r).dump(2) + "\n");
  if (a.has("--out")) r.plan.save(a.get("--out"));

  std::string axes;
  for (const auto& x : tb.axes) axes += (axes.empty() ? "" : ",") + x;
  char accel[48] = "";
  if (tb.maxAccel) std::snprintf(accel, sizeof accel, ", %.3g deg/s^2", *tb.maxAccel / units::kDeg);
  std::printf("design for %s: %s table (axes %s, %.3g deg/s%s, settle %.0f s, at most %.0f s)\n", sc.name.c_str(),
              tableKindName(tb.kind), axes.c_str(), tb.maxRate / units::kDeg, accel, tb.settle, tb.maxDuration);
  std::printf("search: %d predictions in %.2f s; designed for the target less a %.0f %% margin\n", r.evaluations,
              r.searchSeconds, 100.0 * r.margin);
  if (r.reached)
    std::printf("REACHED: a %.0f s plan (the paper plan takes %.0f s)\n", r.duration, r.paperDuration);
  else
    std::printf("NOT REACHED within the limits:\n%s\nbest plan found (%.0f s) below.\n", r.refusal.c_str(), r.duration);
  std::printf("plan:\n");
  for (const DesignSegmentNote& n : r.notes)
    std::printf("  %2d  end %7.1f s  worst sigma/target %7.3g  %s\n", n.segment + 1, n.end, n.worstRatioAfter,
                n.text.c_str());
  std::printf("%-9s %12s %12s %12s %8s  %s\n", "state", "target", "designed", "paper plan", "ratio", "unit");
  for (int i = 0; i < kNumStates; ++i) {
    if (i >= kDv && i < kEps) continue;
    const double k = stateScale(i);
    char tgt[32] = "-";
    if (r.target[i] > 0) std::snprintf(tgt, sizeof tgt, "%.4g", r.target[i] * k);
    std::printf("%-9s %12s %12.4g %12.4g %8.3f  %s\n", std::string(kStateNames[i]).c_str(), tgt, r.sigma[i] * k,
                r.paperSigma[i] * k, r.paperSigma[i] > 0 ? r.sigma[i] / r.paperSigma[i] : 0.0,
                std::string(stateUnit(i)).c_str());
  }
  return r.reached ? 0 : 6;
}

}  // namespace starcal::cli
