// SPDX-License-Identifier: GPL-3.0-or-later
// `starcal-cli import` (device logs -> a recording that `replay` runs) and `starcal-cli
// calibrate` (the same logs through the same pipeline directly). docs/formats.md, "Device logs".
#include "cli_import.h"

#include <cstdio>
#include <map>
#include <optional>

#include <nlohmann/json.hpp>

#include "cli_args.h"
#include "cli_budget.h"
#include "cli_exit.h"
#include "cli_options.h"
#include "cli_scenario.h"
#include "error.h"
#include "json_util.h"
#include "logs/log_reader.h"
#include "receiver/live_pipeline.h"
#include "verdict.h"

namespace starcal::cli {

namespace {
using nlohmann::json;

live::ImportOptions importOptions(const Args& a, const char* cmd) {
  if (!a.has("--imu") || !a.has("--stars"))
    throw UsageError(std::string(cmd) + ": --imu FILE and --stars FILE are required");
  live::ImportOptions o;
  o.imuFile = a.get("--imu");
  o.starFile = a.get("--stars");
  o.syncFile = a.get("--sync");
  o.imu.format = a.get("--imu-format", "auto");
  o.imu.columns = a.get("--imu-columns");
  if (a.has("--imu-axes")) o.imu.axes = live::parseAxisMap(a.get("--imu-axes"), "--imu-axes");
  o.stars.columns = a.get("--star-columns");
  if (a.has("--star-axes")) o.stars.axes = live::parseAxisMap(a.get("--star-axes"), "--star-axes");
  o.starOffsetNs = static_cast<std::int64_t>(a.real("--star-offset-ms", 0.0) * 1e6);
  return o;
}

void printSummary(const live::ImportSummary& s, const std::string& what) {
  std::fprintf(stderr,
               "%s: IMU %llu samples (%s: %s%s), %.1f s at %.3f ms; %llu star frames, %llu identified stars, %llu "
               "unidentified spots, %llu attitude records; %llu clock pairs; %llu frames\n",
               what.c_str(), static_cast<unsigned long long>(s.imuSamples), s.imuFormat.c_str(), s.imuLayout.c_str(),
               s.imuRates ? ", rates integrated" : "", s.durationS, s.imuPeriodS * 1e3,
               static_cast<unsigned long long>(s.starFrames), static_cast<unsigned long long>(s.stars),
               static_cast<unsigned long long>(s.spots), static_cast<unsigned long long>(s.attitudes),
               static_cast<unsigned long long>(s.clockPairs), static_cast<unsigned long long>(s.frames));
}

}  // namespace

int cmdImport(const std::vector<std::string>& args) {
  const Args a = argsFor(importCommand(), args);
  if (!a.has("--out")) throw UsageError("import: --out session.scr is required");
  const Scenario sc = loadScenarioArgs(a);
  const live::ImportSummary s = live::importLogsToRecording(importOptions(a, "import"), sc, a.get("--out"));
  if (!a.has("--quiet")) printSummary(s, "import");
  if (a.has("--json")) jsonu::writeFileAtomic(a.get("--json"), s.toJson().dump(2) + "\n");
  std::printf("wrote %s\n", a.get("--out").c_str());
  return 0;
}

int cmdCalibrate(const std::vector<std::string>& args) {
  const Args a = argsFor(calibrateCommand(), args);
  const bool quiet = a.has("--quiet");
  const StateVec target = sigmaTargetsArg(a);  // a bad --target is refused before the calibration runs
  const Scenario sc = loadScenarioArgs(a);
  live::ImportedSession imp = live::importLogs(importOptions(a, "calibrate"), sc);
  if (!quiet) printSummary(imp.summary, "calibrate");
  StarUpdateStats stars;
  live::PipelineOptions po;
  po.historyInterval = 0.0;
  po.keepInnovations = true;   // the uncertainty budget's twin sees the session's own stars
  po.maxHistoryRows = 200000;  // (innovation rows: up to an hour of 50 stars a second)
  po.onInnovation = [&stars](const InnovationRow& ir) { stars.add(ir); };
  live::LivePipeline pipe(imp.header, po);
  stars = StarUpdateStats(pipe.scenario().filter.gateChi2);
  if (a.has("--out")) pipe.record(a.get("--out"));
  std::map<std::string, int> shown;
  auto print = [&] {
    for (const auto& m : pipe.takeMessages()) {
      if (quiet && m.severity == live::StatusEvent::Severity::Info) continue;
      if (++shown[m.code] <= 10)
        std::fprintf(stderr, "[%9.2f s] %s: %s\n", m.t, live::severityName(m.severity), m.text.c_str());
    }
  };
  for (const live::Record& r : imp.records) {
    pipe.apply(r);
    print();
  }
  pipe.finish();
  print();
  SessionEnd end = pipe.end();
  end.summary["import"] = imp.header["import"];
  json counts = json::object();
  for (const auto& [k, v] : shown) counts[k] = v;
  end.summary["messages"] = counts;
  if (const live::RecordingWriter* rec = pipe.recording()) {
    end.summary["recording"] = {{"file", jsonu::printable(a.get("--out"), 4096)},
                                {"records", rec->records()},
                                {"kept_records", rec->keptRecords()},
                                {"error", rec->failed() ? json(jsonu::printable(rec->error(), 4096)) : json(nullptr)}};
    if (rec->failed()) {
      // The logs remain: the partial recording is removed, the calibration stopped where it failed.
      const std::string why = rec->error();
      pipe.discardRecording();
      if (a.has("--json")) jsonu::writeFileAtomic(a.get("--json"), end.summary.dump(2) + "\n");
      throw InputError(why + "; the calibration stopped there and the incomplete recording was removed");
    }
  }
  end.stars = stars;
  end.target = target;
  // The budget's twin sees the star updates the pipeline kept.
  RunResult forBudget = end.result;
  forBudget.innovations = pipe.result(false).innovations;
  const BudgetInputs bi = receiverBudgetInputs(pipe);
  const std::optional<UncertaintyBudget> budget = budgetFor(a, forBudget, bi, quiet);
  end.summary["traceability"] = traceabilityJson(pipe.scenario(), end.summary["link"], bi.catalogueStars);
  end.summary["uncertainty_budget"] = budgetJson(budget);
  end.budget = budget ? &*budget : nullptr;
  const RunResult r = end.result;
  const SessionJudgement jd = judgeSession(std::move(end));
  const Verdict& verdict = jd.verdict;
  const json& s = jd.summary;
  if (a.has("--json")) jsonu::writeFileAtomic(a.get("--json"), s.dump(2) + "\n");
  if (!quiet) {
    std::printf("scenario %s, %.1f s of IMU data, %llu star frames, %llu stars used, %llu rejected",
                pipe.scenario().name.c_str(), r.endTime, static_cast<unsigned long long>(r.counters.starFrames),
                static_cast<unsigned long long>(r.counters.starsUsed),
                static_cast<unsigned long long>(r.counters.starsRejected));
    if (r.counters.attitudesUsed + r.counters.attitudesRejected > 0)
      std::printf(", %llu attitudes used, %llu rejected", static_cast<unsigned long long>(r.counters.attitudesUsed),
                  static_cast<unsigned long long>(r.counters.attitudesRejected));
    std::printf("\n");
    if (const auto* id = pipe.identifier()) {
      const auto& c = id->counters();
      std::printf(
          "spots: %llu in %llu frames: %llu identified, %llu unmatched, %llu ambiguous, %llu rejected; "
          "lost in space %llu times (%llu solved)\n",
          static_cast<unsigned long long>(c.spots), static_cast<unsigned long long>(c.frames),
          static_cast<unsigned long long>(c.identified), static_cast<unsigned long long>(c.unmatched),
          static_cast<unsigned long long>(c.ambiguous), static_cast<unsigned long long>(c.rejected),
          static_cast<unsigned long long>(c.lost_in_space_frames),
          static_cast<unsigned long long>(c.lost_in_space_solved));
    }
    std::printf("%-9s %14s %12s  %s\n", "state", "estimate", "sigma", "unit");
    for (int i = 0; i < kNumStates; ++i) {
      const double k = stateScale(i);
      std::printf("%-9s %14.6g %12.4g  %s\n", std::string(kStateNames[i]).c_str(), r.finalEst[i] * k,
                  r.finalSigma[i] * k, std::string(stateUnit(i)).c_str());
    }
    std::printf("%s", imuCalibrationText(r).c_str());  // the whole IMU model's (nothing with the paper's)
  }
  if (!quiet) {
    if (budget) std::printf("%s", uncertaintyBudgetTable(*budget).c_str());
    const std::vector<std::string> banner =
        resultBannerLines(r, verdict, jd.alphaTolerance, budget ? &*budget : nullptr);
    std::printf("result:\n");
    for (std::size_t i = 0; i + 1 < banner.size(); ++i) std::printf("  %s\n", banner[i].c_str());
    if (jd.nextBest) std::printf("%s\n", jd.nextBest->text.c_str());
  }
  std::printf("%s\n", verdictLine(verdict).c_str());
  if (!quiet)
    for (const std::string& l : resultBannerNotes(verdict)) std::printf("%s\n", l.c_str());
  if (jd.outcome == SessionJudgement::Outcome::Stopped)
    std::fprintf(stderr, "starcal-cli: session stopped: %s\n", jd.stopReason.c_str());
  return exitCodeFor(jd);
}

}  // namespace starcal::cli
