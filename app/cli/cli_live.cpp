// SPDX-License-Identifier: GPL-3.0-or-later
#include "cli_live.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>

#include <QCoreApplication>

#include <nlohmann/json.hpp>

#include "cli_args.h"
#include "cli_budget.h"
#include "cli_exit.h"
#include "cli_options.h"
#include "cli_scenario.h"
#include "design.h"
#include "error.h"
#include "json_util.h"
#include "link/link_url.h"
#include "live/live_link.h"
#include "live/transports.h"
#include "pipeline/engine_feeder.h"
#include "receiver/live_pipeline.h"
#include "receiver/live_session.h"
#include "receiver/recording.h"
#include "simulator.h"
#include "stars/star_reference.h"
#include "uncertainty_budget.h"
#include "verdict.h"

namespace starcal::cli {

namespace {
using live::LivePipeline;
using nlohmann::json;

std::atomic<int> gSignal{0};  // the signal that asked the session to end, 0 = none
extern "C" void onSignal(int sig) { gSignal.store(sig); }
const char* signalName(int sig) { return sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "SIGHUP"; }

/// Prints operator messages; floods of one kind are cut after 10 lines.
class MessagePrinter {
 public:
  explicit MessagePrinter(bool quiet) : quiet_(quiet) {}
  void print(const std::vector<live::StatusEvent>& v) {
    for (const auto& m : v) {
      if (quiet_ && m.severity == live::StatusEvent::Severity::Info) continue;
      const int n = ++count_[m.code];
      if (n <= 10) {
        std::fprintf(stderr, "[%9.2f s] %s: %s\n", m.t, live::severityName(m.severity), m.text.c_str());
      } else if (n == 11) {
        std::fprintf(stderr, "[%9.2f s] (further \"%s\" messages are counted, not shown)\n", m.t, m.code.c_str());
      }
    }
  }
  json counts() const {
    json j = json::object();
    for (const auto& [k, v] : count_) j[k] = v;
    return j;
  }

 private:
  bool quiet_;
  std::map<std::string, int> count_;
};

/// What the verdict needs beyond the pipeline: the star statistics fed by the pipeline's
/// onInnovation, the --target spec, and why the session ended early ("" = it did not).
struct VerdictContext {
  StarUpdateStats stars;
  StateVec target = StateVec::Zero();
  std::string stopReason;
  /// The uncertainty budget's Monte Carlo runs; unset: no budget (--no-budget).
  std::optional<int> budgetRuns;
};

/// What the summary says about a recording being written: appended, kept on disk, its error.
json recordingJson(const LivePipeline& p, const std::string& file) {
  const live::RecordingWriter* rec = p.recording();
  if (!rec) return nullptr;
  return {{"file", jsonu::printable(file, 4096)},
          {"records", rec->records()},
          {"bytes", rec->bytes()},
          {"kept_records", rec->keptRecords()},
          {"kept_file_bytes", rec->keptBytes()},
          {"error", rec->failed() ? json(jsonu::printable(rec->error(), 4096)) : json(nullptr)}};
}

/// --no-budget / --budget-runs into vc.
void budgetArgs(const Args& a, VerdictContext& vc) {
  if (!budgetSkipped(a)) vc.budgetRuns = static_cast<int>(a.integer("--budget-runs", BudgetOptions{}.monteCarloRuns));
}

int finishAndReport(LivePipeline& p, MessagePrinter& pr, const std::string& jsonPath, json extra, bool quiet,
                    VerdictContext& vc, const std::string& recordPath = std::string()) {
  p.finish();
  if (p.recording()) extra["recording"] = recordingJson(p, recordPath);  // after its close: what was kept
  pr.print(p.takeMessages());
  SessionEnd end = p.end();
  for (auto& [k, v] : extra.items()) end.summary[k] = v;
  end.summary["messages"] = pr.counts();
  end.stars = vc.stars;
  end.target = vc.target;
  end.operatorStopReason = vc.stopReason;
  std::optional<UncertaintyBudget> budget;
  const BudgetInputs bi = receiverBudgetInputs(p);
  if (vc.budgetRuns) {
    if (!quiet)
      std::fprintf(stderr, "uncertainty budget: twin runs of the plan and %d Monte Carlo runs...\n", *vc.budgetRuns);
    BudgetOptions bo;
    bo.monteCarloRuns = *vc.budgetRuns;
    // The budget's twin sees the star updates the pipeline kept.
    RunResult forBudget = end.result;
    forBudget.innovations = p.result(false).innovations;
    budget = computeUncertaintyBudget(forBudget, bi, bo);
  }
  end.summary["traceability"] = traceabilityJson(p.scenario(), end.summary["link"], bi.catalogueStars);
  end.summary["uncertainty_budget"] = budgetJson(budget);
  end.budget = budget ? &*budget : nullptr;
  const RunResult r = end.result;
  const SessionJudgement jd = judgeSession(std::move(end));
  const Verdict& verdict = jd.verdict;
  const std::string nextBest = jd.nextBest ? jd.nextBest->text : jd.nextBestNote;
  if (!jsonPath.empty())
    jsonu::writeFileAtomic(jsonPath, jd.summary.dump(2, ' ', false, json::error_handler_t::replace) + "\n");
  const bool truth = p.hasTruth();
  if (!quiet) {
    std::printf("scenario %s, %.1f s of IMU data, %llu star frames, %llu stars used, %llu rejected\n",
                p.scenario().name.c_str(), r.endTime, static_cast<unsigned long long>(r.counters.starFrames),
                static_cast<unsigned long long>(r.counters.starsUsed),
                static_cast<unsigned long long>(r.counters.starsRejected));
    std::printf("%-9s %14s %14s %12s %12s  %s\n", "state", "estimate", "truth", "error", "sigma", "unit");
    for (int i = 0; i < kNumStates; ++i) {
      const double k = stateScale(i);
      if (truth)
        std::printf("%-9s %14.6g %14.6g %12.4g %12.4g  %s\n", std::string(kStateNames[i]).c_str(), r.finalEst[i] * k,
                    r.finalTruth[i] * k, (r.finalEst[i] - r.finalTruth[i]) * k, r.finalSigma[i] * k,
                    std::string(stateUnit(i)).c_str());
      else
        std::printf("%-9s %14.6g %14s %12s %12.4g  %s\n", std::string(kStateNames[i]).c_str(), r.finalEst[i] * k, "-",
                    "-", r.finalSigma[i] * k, std::string(stateUnit(i)).c_str());
    }
    std::printf("%s", imuCalibrationText(r).c_str());  // the whole IMU model's (nothing with the paper's)
    const auto& c = p.session().counters();
    const auto& d = p.session().decoderCounters();
    std::printf(
        "link: %llu frames, %llu CRC failures, %llu duplicates dropped, %llu IMU gaps bridged (%llu samples), "
        "%llu late frames used, %llu time-base splits\n",
        static_cast<unsigned long long>(c.frames), static_cast<unsigned long long>(d.crcFailures()),
        static_cast<unsigned long long>(c.duplicates_dropped), static_cast<unsigned long long>(c.imu_gaps_bridged),
        static_cast<unsigned long long>(c.imu_samples_bridged), static_cast<unsigned long long>(c.imu_late_used),
        static_cast<unsigned long long>(c.time_base_splits));
  }
  if (!quiet) {
    if (budget) std::printf("%s", uncertaintyBudgetTable(*budget).c_str());
    const std::vector<std::string> banner =
        resultBannerLines(r, verdict, jd.alphaTolerance, budget ? &*budget : nullptr);
    std::printf("result:\n");
    for (std::size_t i = 0; i + 1 < banner.size(); ++i) std::printf("  %s\n", banner[i].c_str());
  }
  if (!quiet && !nextBest.empty()) std::printf("%s\n", nextBest.c_str());
  std::printf("%s\n", verdictLine(verdict).c_str());
  // What a PASS did not calibrate (the next step of an INCONCLUSIVE one is the line above).
  if (!quiet)
    for (const std::string& l : resultBannerNotes(verdict)) std::printf("%s\n", l.c_str());
  if (p.recording() && p.recording()->failed()) {
    std::fprintf(stderr, "starcal-cli: error: %s (%llu of %llu records kept)%s\n",
                 jsonu::printable(p.recording()->error(), 4096).c_str(),
                 static_cast<unsigned long long>(p.recording()->keptRecords()),
                 static_cast<unsigned long long>(p.recording()->records()),
                 p.recordingStopped() ? "; the session stopped there" : "; the calibration went on without it");
    if (p.recordingStopped()) return kExitBadInput;
  }
  if (gSignal.load() != 0) {
    std::fprintf(stderr, "starcal-cli: interrupted by %s\n", signalName(gSignal.load()));
    return kExitInterrupted;
  }
  if (jd.outcome == SessionJudgement::Outcome::Stopped)
    std::fprintf(stderr, "starcal-cli: session stopped: %s\n", jd.stopReason.c_str());
  return exitCodeFor(jd);
}

}  // namespace

int runLiveCommand(const std::vector<std::string>& args) {
  const Args a = argsFor(liveCommand(), args);
  if (!a.has("--listen"))
    throw UsageError("live: --listen URL is required (udp://:5600, tcp://HOST:PORT[?listen=1], serial:///dev/ttyUSB0)");
  const link::LinkUrl url = link::parseLinkUrl(a.get("--listen"));
  const Scenario sc = loadScenarioArgs(a);
  live::LiveOptions lo = LivePipeline::optionsFor(sc);
  // Ranges and defaults: liveCommand() (cli_options.h) and LiveOptions.
  lo.maxBridgeSamples = static_cast<int>(a.integer("--max-bridge", lo.maxBridgeSamples));
  const double reorderMs = a.real("--reorder-ms", static_cast<double>(lo.reorderWindowNs) * 1e-6);
  lo.reorderWindowNs = static_cast<std::int64_t>(reorderMs * 1e6);
  lo.mapStarTimes = !a.has("--no-star-time-mapping");
  if (a.has("--imu-clock-ppm")) lo.imuClockPpm = a.real("--imu-clock-ppm", 0.0);
  const double duration = a.real("--duration", 0.0);
  const double idle = a.real("--idle", app::kDefaultIdleTimeoutS);
  lo.validate("live options");
  const bool quiet = a.has("--quiet");
  VerdictContext vc;
  vc.target = sigmaTargetsArg(a);
  budgetArgs(a, vc);

  live::PipelineOptions po;
  po.historyInterval = 0.0;    // the command line keeps no history
  po.keepInnovations = true;   // the uncertainty budget's twin sees the session's own stars
  po.maxHistoryRows = 200000;  // (innovation rows: up to an hour of 50 stars a second)
  po.onInnovation = [&vc](const InnovationRow& ir) { vc.stars.add(ir); };
  po.continueWithoutRecording = a.has("--continue-without-recording");
  // From the header: the replay builds exactly this.
  LivePipeline pipe(LivePipeline::header(sc, lo, url.toString()), po);
  vc.stars = StarUpdateStats(pipe.scenario().filter.gateChi2);
  if (a.has("--record")) pipe.record(a.get("--record"));

  static int argc = 1;
  static char name[] = "starcal-cli";
  static char* argv[] = {name, nullptr};
  QCoreApplication app(argc, argv);
  // SIGINT, SIGTERM and SIGHUP (a closed terminal) end the session the same way: the recording
  // is closed at a record boundary, the summary written, exit 130.
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  for (const int sig : {SIGINT, SIGTERM, SIGHUP}) sigaction(sig, &sa, nullptr);
  MessagePrinter pr(quiet);
  app::LiveLinkRun run(pipe, url, {duration, idle});
  bool recordWarned = false;
  run.onProcessed = [&] {
    pr.print(pipe.takeMessages());
    if (!recordWarned && pipe.recording() && pipe.recording()->failed() && !pipe.recordingStopped()) {
      recordWarned = true;  // the operator asked to go on: said once, and in the summary
      std::fprintf(stderr, "starcal-cli: warning: %s: calibrating on without the recording\n",
                   jsonu::printable(pipe.recordingError(), 4096).c_str());
    }
  };
  run.stopRequested = [] { return gSignal.load() ? std::string("interrupted") : std::string(); };
  run.onEnd = [](const std::string&) { QCoreApplication::quit(); };
  const QString err = run.open();
  if (!err.isEmpty()) throw InputError(err.toStdString());
  std::fprintf(stderr, "listening on %s\n", run.where().toStdString().c_str());
  std::fflush(stderr);
  app.exec();
  pipe.flushRecording();
  const std::string endReason = run.endReason();
  const live::LatencyHistogram& latency = run.latency();
  if (!quiet) std::fprintf(stderr, "live session ended: %s\n", endReason.c_str());
  // Latency from a chunk's arrival (its receipt stamp) to the end of its processing by the filter.
  json extra = {
      {"end_reason", endReason}, {"max_chunk_latency_ms", latency.max()}, {"chunk_latency_ms", latency.toJson()}};
  extra["signal"] = gSignal.load() ? json(signalName(gSignal.load())) : json(nullptr);
  // Cancelled by the user (an early end by --duration or by the idle time shows as plan_incomplete).
  if (endReason == "interrupted") vc.stopReason = endReason + " (" + signalName(gSignal.load()) + ")";
  if (pipe.recordingStopped()) vc.stopReason = "recording failed";
  return finishAndReport(pipe, pr, a.get("--json"), extra, quiet, vc, a.get("--record"));
}

int runReplayCommand(const std::vector<std::string>& args) {
  const Args a = argsFor(replayCommand(), args);
  if (a.positional().size() != 1) throw UsageError("replay: expected one recording FILE");
  VerdictContext vc;
  vc.target = sigmaTargetsArg(a);
  budgetArgs(a, vc);
  live::RecordingReader rd(a.positional()[0]);
  live::PipelineOptions po;
  po.historyInterval = 0.0;
  po.keepInnovations = true;   // the uncertainty budget's twin sees the session's own stars
  po.maxHistoryRows = 200000;  // (innovation rows: up to an hour of 50 stars a second)
  po.onInnovation = [&vc](const InnovationRow& ir) { vc.stars.add(ir); };
  LivePipeline pipe(rd.header(), po);
  vc.stars = StarUpdateStats(pipe.scenario().filter.gateChi2);
  MessagePrinter pr(a.has("--quiet"));
  live::Record r;
  std::size_t corrupt = 0;
  while (rd.next(r)) {
    for (; corrupt < rd.corruptions().size(); ++corrupt)
      if (corrupt < 10)
        std::fprintf(stderr, "starcal-cli: error: %s\n",
                     jsonu::printable(rd.describe(rd.corruptions()[corrupt]), 4096).c_str());
    pipe.apply(r);
    pr.print(pipe.takeMessages());
  }
  for (; corrupt < rd.corruptions().size(); ++corrupt)
    if (corrupt < 10)
      std::fprintf(stderr, "starcal-cli: error: %s\n",
                   jsonu::printable(rd.describe(rd.corruptions()[corrupt]), 4096).c_str());
  const std::string file = jsonu::printable(a.positional()[0], 4096);
  if (rd.truncated())
    std::fprintf(stderr,
                 "starcal-cli: %s: the recording ends in a partial record at byte offset %llu (receiver killed?): "
                 "replayed up to it\n",
                 file.c_str(), static_cast<unsigned long long>(rd.truncatedAt()));
  json bad = json::array();
  for (const auto& c : rd.corruptions())
    bad.push_back({{"record", c.record}, {"offset", c.offset}, {"skipped_bytes", c.skipped}, {"why", c.why}});
  // Version 2 ends with the writer's end record: without it the writer did not close the file.
  const bool v2 = rd.formatVersion() >= 2;
  const bool unclosed = v2 && !rd.closed();
  const double rxSpan = static_cast<double>(rd.lastRxNs() - rd.firstRxNs()) * 1e-9;
  json extra = {{"recording",
                 {{"file", file},
                  {"records", rd.records()},
                  {"truncated", rd.truncated()},
                  {"corrupt_records", bad},
                  {"format_version", rd.formatVersion()},
                  {"closed", v2 ? json(rd.closed()) : json(nullptr)},
                  {"receipt_span_s", rxSpan},
                  {"notes", rd.notes()}}}};
  for (const std::string& n : rd.notes())
    std::fprintf(stderr, "starcal-cli: note: %s: %s\n", file.c_str(), jsonu::printable(n, 4096).c_str());
  const int rc = finishAndReport(pipe, pr, a.get("--json"), extra, a.has("--quiet"), vc);
  if (unclosed || rd.truncated())
    std::fprintf(stderr,
                 "starcal-cli: warning: %s: the recording is incomplete: its writer did not close it (receiver "
                 "killed?); it covers %.1f s of IMU data (%.1f s of receipt time, %llu records)\n",
                 file.c_str(), pipe.session().imuTime(), rxSpan, static_cast<unsigned long long>(rd.records()));
  if (!rd.corruptions().empty()) {
    // Corruption is bad input: the replay went on past it, but the result is not the recording's.
    std::fprintf(stderr, "starcal-cli: error: %s: %zu corrupt record(s) skipped; the result above lacks their data\n",
                 file.c_str(), rd.corruptions().size());
    return kExitBadInput;
  }
  return rc;
}

}  // namespace starcal::cli
