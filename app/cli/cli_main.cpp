// SPDX-License-Identifier: GPL-3.0-or-later
// starcal-cli: headless calibration runs, Monte Carlo and observability analysis.
// Exit codes: 0 success (a PASS or INCONCLUSIVE verdict), 1 internal error, 2 usage error, 3 bad input,
// 4 live session stopped, 5 calibration verdict FAIL. Errors go to stderr, progress to stderr.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <thread>
#include <tuple>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "cli_args.h"
#include "cli_budget.h"
#include "cli_commands.h"
#include "cli_exit.h"
#include "cli_import.h"
#include "cli_live.h"
#include "cli_options.h"
#include "cli_progress.h"
#include "cli_scenario.h"
#include "cli_sky.h"
#include "design.h"
#include "error.h"
#include "json_util.h"
#include "montecarlo.h"
#include "pipeline/simulation_run.h"
#include "receiver/live_pipeline.h"
#include "scenario.h"
#include "simulator.h"
#include "units.h"
#include "verdict.h"

using namespace starcal;
using cli::Args;
using cli::UsageError;
using nlohmann::json;

namespace {
using cli::loadScenarioArgs;

void writeText(const std::string& path, const std::string& text) { jsonu::writeFileAtomic(path, text); }

int cmdPresets(const std::vector<std::string>& args) {
  cli::argsFor(cli::presetsCommand(), args);  // no options: --help, or an unknown option refused
  for (const auto& n : Scenario::presetNames())
    std::printf("%-14s %s\n", n.c_str(), Scenario::presetDescription(n).c_str());
  return 0;
}

int cmdScenario(const std::vector<std::string>& args) {
  const Args a = cli::argsFor(cli::scenarioCommand(), args);
  const Scenario sc = loadScenarioArgs(a);
  if (a.has("--print-options")) {
    // Every declared key (core/options.h) with unit, range, default and the resolved value; the
    // live options are those live and replay derive from this scenario.
    std::printf("%s\n%s", sc.print().c_str(), live::LivePipeline::optionsFor(sc).print().c_str());
    return 0;
  }
  if (a.has("--out"))
    sc.save(a.get("--out"));
  else
    std::printf("%s\n", sc.toJson().dump(2).c_str());
  return 0;
}

int cmdRun(const std::vector<std::string>& args) {
  const Args a = cli::argsFor(cli::runCommand(), args);
  const Scenario sc = loadScenarioArgs(a);
  RunOptions opt;
  opt.historyInterval = a.real("--decimate", 1.0);
  if (!(opt.historyInterval > 0)) throw UsageError("--decimate: expected a positive interval in s");
  cli::ProgressLine prog(a.has("--quiet"));
  opt.progress = [&](double f) { prog(f); };
  // Every star update into the verdict's statistics (the kept innovation rows may be decimated).
  StarUpdateStats stars(sc.filter.gateChi2);
  opt.onInnovation = [&](const InnovationRow& ir) { stars.add(ir); };
  opt.keepInnovations = true;  // the uncertainty budget's twin sees the run's own stars
  opt.maxHistoryRows = 200000;
  const auto t0 = std::chrono::steady_clock::now();
  // runSimulation's loop, keeping the run's engine for the next step of an INCONCLUSIVE verdict.
  SimulationRun run(sc, sc.seed, opt);
  {
    const std::int64_t n = run.sampleCount();
    const std::int64_t step = std::max<std::int64_t>(1, n / 100);
    for (bool more = n > 0; more;) {
      more = run.step(step);
      prog(static_cast<double>(run.samplesDone()) / static_cast<double>(n));
    }
  }
  const RunResult r = run.finish(false);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  SessionEnd end;
  end.result = r;
  end.summary = runSummaryJson(r);
  end.summary["wall_s"] = wall;
  end.stars = stars;
  if (a.has("--target")) end.target = cli::sigmaTargetsArg(a);  // else the scenario's targets
  const std::optional<UncertaintyBudget> budget = cli::budgetFor(a, r, BudgetInputs{}, a.has("--quiet"));
  end.summary["uncertainty_budget"] = cli::budgetJson(budget);
  end.summary["traceability"] = traceabilityJson(r.scenario, nullptr, std::nullopt);
  end.budget = budget ? &*budget : nullptr;
  // The filter at the end, for the next best maneuver (as live, replay and calibrate give it).
  if (run.engine().time() > 0.0)
    end.filter = SessionEnd::FilterState{r.endTime, run.engine().attitude(), run.engine().covariance()};
  const SessionJudgement jd = judgeSession(std::move(end));
  const Verdict& verdict = jd.verdict;
  // The next step of an INCONCLUSIVE run: the rotation that now most reduces the worst sigma.
  const std::string nextStep = verdict.status != Verdict::Status::Inconclusive ? std::string()
                               : jd.nextBest                                   ? jd.nextBest->text
                                                                               : jd.nextBestNote;
  const json& summary = jd.summary;
  if (a.has("--out")) {
    const std::filesystem::path dir = a.get("--out");
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw InputError(dir.string() + ": cannot create the output directory (" + ec.message() + ")");
    writeText((dir / "timeseries.csv").string(), timeseriesCsv(r));
    writeText((dir / "summary.json").string(), summary.dump(2) + "\n");
  }
  if (a.has("--json")) writeText(a.get("--json"), summary.dump(2) + "\n");
  // Human-readable summary.
  std::printf("scenario %s, seed %llu, %.0f s simulated in %.3f s\n", sc.name.c_str(),
              static_cast<unsigned long long>(r.seed), r.endTime, wall);
  std::printf("%-9s %14s %14s %12s %12s %7s  %s\n", "state", "estimate", "truth", "error", "sigma", "err/sig", "unit");
  for (int i = 0; i < kNumStates; ++i) {
    const double k = stateScale(i);
    const double e = r.finalEst[i] - r.finalTruth[i];
    std::printf("%-9s %14.6g %14.6g %12.4g %12.4g %7.2f  %s\n", std::string(kStateNames[i]).c_str(), r.finalEst[i] * k,
                r.finalTruth[i] * k, e * k, r.finalSigma[i] * k, r.finalSigma[i] > 0 ? e / r.finalSigma[i] : 0.0,
                std::string(stateUnit(i)).c_str());
  }
  std::printf("%s", imuCalibrationText(r).c_str());  // the whole IMU model's (nothing with the paper's)
  std::printf("stars used %llu, rejected %llu, velocity updates %llu\n",
              static_cast<unsigned long long>(r.counters.starsUsed),
              static_cast<unsigned long long>(r.counters.starsRejected),
              static_cast<unsigned long long>(r.counters.velocityUpdates));
  if (r.lsq) {
    std::printf("least squares alpha (free SINS attitude), error arcsec: %.3f %.3f %.3f\n",
                (r.lsq->alpha.x() - r.finalTruth[kAlpha]) / units::kArcsec,
                (r.lsq->alpha.y() - r.finalTruth[kAlpha + 1]) / units::kArcsec,
                (r.lsq->alpha.z() - r.finalTruth[kAlpha + 2]) / units::kArcsec);
  }
  // The result banner (the window's and the report's), then the full verdict line.
  if (budget) std::printf("%s", uncertaintyBudgetTable(*budget).c_str());
  const std::vector<std::string> banner = resultBannerLines(r, verdict, jd.alphaTolerance, budget ? &*budget : nullptr);
  std::printf("result:\n");
  for (std::size_t i = 0; i + 1 < banner.size(); ++i) std::printf("  %s\n", banner[i].c_str());
  std::printf("%s\n", verdictLine(verdict).c_str());
  for (const std::string& l : resultBannerNotes(verdict, nextStep)) std::printf("%s\n", l.c_str());
  return cli::exitCodeFor(jd);
}

/// The per-run CSV of a Monte Carlo: run number, then each state's error and sigma.
std::string monteCarloCsv(const MonteCarloResult& r) {
  std::string csv = "run";
  for (int i = 0; i < kNumStates; ++i)
    csv += "," + std::string(kStateNames[i]) + "_error," + std::string(kStateNames[i]) + "_sigma";
  csv += "\n";
  char buf[64];
  for (std::size_t k = 0; k < r.errors.size(); ++k) {
    csv += std::to_string(k < r.runIndex.size() ? r.runIndex[k] : static_cast<int>(k));
    for (int i = 0; i < kNumStates; ++i) {
      std::snprintf(buf, sizeof buf, ",%.9g,%.9g", r.errors[k][i] * stateScale(i), r.sigmas[k][i] * stateScale(i));
      csv += buf;
    }
    csv += "\n";
  }
  return csv;
}

/// --shard K/N (K = "slurm": the job array's task, $SLURM_ARRAY_TASK_ID counted from
/// $SLURM_ARRAY_TASK_MIN, so arrays that start at 0 or at 1 both work).
std::pair<int, int> shardArg(const std::string& spec) {
  const auto slash = spec.find('/');
  if (slash == std::string::npos) throw UsageError("--shard: expected K/N, e.g. 2/4, or slurm/N");
  long long n = 0, k = 0;
  const std::string ks = spec.substr(0, slash), ns = spec.substr(slash + 1);
  if (!cli::parseInteger(ns, n) || n < 1 || n > 100000)
    throw UsageError("--shard: N must be a whole number 1..100000, not '" + ns + "'");
  if (ks == "slurm") {
    const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
    const char* mn = std::getenv("SLURM_ARRAY_TASK_MIN");
    long long v = 0, m = 0;
    if (!id || !cli::parseInteger(id, v))
      throw UsageError("--shard slurm/N: SLURM_ARRAY_TASK_ID is not set (run it as an sbatch --array job)");
    if (mn && !cli::parseInteger(mn, m)) throw UsageError("--shard slurm/N: SLURM_ARRAY_TASK_MIN is not a number");
    k = v - (mn ? m : 0) + 1;
  } else if (!cli::parseInteger(ks, k)) {
    throw UsageError("--shard: K must be a whole number or 'slurm', not '" + ks + "'");
  }
  if (k < 1 || k > n) throw UsageError("--shard: K = " + std::to_string(k) + " is outside 1.." + std::to_string(n));
  return {static_cast<int>(k), static_cast<int>(n)};
}

int cmdMonteCarloMerge(const std::vector<std::string>& args) {
  const Args a = cli::argsFor(cli::monteCarloMergeCommand(), args);
  if (a.positional().empty()) throw UsageError("montecarlo merge: expected the shard JSON files");
  std::vector<MonteCarloResult> shards;
  for (const std::string& f : a.positional()) shards.push_back(monteCarloFromShardJson(jsonu::readFile(f), f));
  const MonteCarloResult r = mergeMonteCarlo(shards, a.positional());
  if (a.has("--json")) writeText(a.get("--json"), monteCarloJson(r).dump(2) + "\n");
  if (a.has("--csv")) writeText(a.get("--csv"), monteCarloCsv(r));
  std::printf("%s", monteCarloTable(r).c_str());
  std::printf("%d runs merged from %zu shards\n", r.runs, shards.size());
  return 0;
}

int cmdMonteCarlo(const std::vector<std::string>& args) {
  if (!args.empty() && args[0] == "merge") return cmdMonteCarloMerge({args.begin() + 1, args.end()});
  const Args a = cli::argsFor(cli::monteCarloCommand(), args);
  if (!a.has("--runs")) throw UsageError("montecarlo: --runs N is required");
  const Scenario sc = loadScenarioArgs(a);
  MonteCarloOptions opt;
  opt.runs = static_cast<int>(a.integer("--runs", 100));
  const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  opt.threads = static_cast<int>(a.integer("--threads", hw));
  opt.seed = sc.seed;
  if (a.has("--shard")) std::tie(opt.shard, opt.shardCount) = shardArg(a.get("--shard"));
  cli::ProgressLine prog(a.has("--quiet"));
  opt.progress = [&](int done, int total) {
    prog(total > 0 ? static_cast<double>(done) / total : 1.0,
         std::to_string(done) + " / " + std::to_string(total) + " runs");
  };
  const MonteCarloResult r = runMonteCarlo(sc, opt);
  const bool shard = a.has("--shard");
  if (a.has("--json")) writeText(a.get("--json"), (shard ? monteCarloShardJson(r) : monteCarloJson(r)).dump(2) + "\n");
  if (a.has("--csv")) writeText(a.get("--csv"), monteCarloCsv(r));
  std::printf("%s", monteCarloTable(r).c_str());
  if (shard)
    std::printf("shard %d of %d: %d of the %d runs on %d threads in %.2f s\n", r.shard, r.shardCount, r.runs,
                r.totalRuns, r.threads, r.wallSeconds);
  else
    std::printf("%d runs on %d threads in %.2f s\n", r.runs, r.threads, r.wallSeconds);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string usage = cli::programUsage();
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::fputs(usage.c_str(), args.empty() ? stderr : stdout);
    return args.empty() ? 2 : 0;
  }
  const std::string cmd = args[0];
  args.erase(args.begin());
  // The commands that run: only those declared (cli::allCommands(), which the usage lists).
  using Run = std::function<int(const std::vector<std::string>&)>;
  const std::map<std::string, Run> run = {
      {"presets", cmdPresets},
      {"run", cmdRun},
      {"montecarlo", cmdMonteCarlo},
      {"scenario", cmdScenario},
      {"observability", cli::cmdObservability},
      {"stars", cli::cmdStars},
      {"design", cli::cmdDesign},
      {"live", cli::runLiveCommand},
      {"replay", cli::runReplayCommand},
      {"import", cli::cmdImport},
      {"calibrate", cli::cmdCalibrate},
      {"noise", cli::cmdNoise},
      {"compensate", cli::cmdCompensate},
      {"sky",
       [](const std::vector<std::string>& a) {
         return cli::runSkyCommand(a, std::cout, std::cerr, cli::defaultSkyCatalogPath());
       }},
  };
  // A usage error inside a command shows that command's usage line, not the whole program's.
  std::string cmdUsage = usage;
  for (const cli::CommandSpec& c : cli::allCommands())
    if (c.name == cmd) cmdUsage = c.usage + "\n(starcal-cli " + cmd + " --help lists its options)\n";
  return cli::runMapped("starcal-cli", cmdUsage.c_str(), [&]() -> int {
    for (const cli::CommandSpec& c : cli::allCommands())
      if (c.name == cmd) return run.at(cmd)(args);  // a declared command without code: internal error
    throw UsageError("unknown command \"" + cmd + "\"");
  });
}
