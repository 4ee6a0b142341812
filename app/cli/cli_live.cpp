// SPDX-License-Identifier: GPL-3.0-or-later
#include "cli_live.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <map>
#include <memory>

#include <QCoreApplication>
#include <QSocketNotifier>
#include <QTimer>

#include <nlohmann/json.hpp>

#include "cli_args.h"
#include "cli_exit.h"
#include "cli_options.h"
#include "cli_scenario.h"
#include "design.h"
#include "error.h"
#include "json_util.h"
#include "link/link_url.h"
#include "live/live_link.h"
#include "live/table_link.h"
#include "live/transports.h"
#include "pipeline/engine_feeder.h"
#include "receiver/live_pipeline.h"
#include "receiver/live_session.h"
#include "receiver/recording.h"
#include "simulator.h"
#include "sky/pointing.h"
#include "stars/star_reference.h"
#include "table/acutrol_codec.h"
#include "table/table_run.h"
#include "units.h"
#include "verdict.h"

namespace starcal::cli {

namespace {
using live::EngineFeeder;
using live::LivePipeline;
using live::LiveSession;
using nlohmann::json;

std::atomic<bool> gInterrupted{false};
extern "C" void onSignal(int) { gInterrupted.store(true); }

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
};

int finishAndReport(LivePipeline& p, MessagePrinter& pr, const std::string& jsonPath, const json& extra, bool quiet,
                    VerdictContext& vc) {
  p.finish();
  pr.print(p.takeMessages());
  SessionEnd end = p.end();
  for (auto& [k, v] : extra.items()) end.summary[k] = v;
  end.summary["messages"] = pr.counts();
  end.stars = vc.stars;
  end.target = vc.target;
  if (!vc.stopReason.empty()) end.operatorStopReason = vc.stopReason;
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
    const std::vector<std::string> banner = resultBannerLines(r, verdict, jd.alphaTolerance);
    std::printf("result:\n");
    for (std::size_t i = 0; i + 1 < banner.size(); ++i) std::printf("  %s\n", banner[i].c_str());
  }
  if (!quiet && !nextBest.empty()) std::printf("%s\n", nextBest.c_str());
  std::printf("%s\n", verdictLine(verdict).c_str());
  if (jd.outcome == SessionJudgement::Outcome::Stopped)
    std::fprintf(stderr, "starcal-cli: session stopped: %s\n", jd.stopReason.c_str());
  return exitCodeFor(jd);
}

Vec3 bodyAxisVector(const std::string& a) {
  if (a == "x") return Vec3::UnitX();
  if (a == "y") return Vec3::UnitY();
  return Vec3::UnitZ();
}

/// The plan on the motion table in a `live` session (docs/table.md): the driver and executor
/// (table::TableRun) over a TableLink, the end of the session when the plan is done or the table
/// stopped, the stop on a lost device link or SIGINT, and the next best maneuver once confirmed.
class CliTableRun {
 public:
  CliTableRun(LivePipeline& pipe, app::LiveLinkRun& run, const Args& a, const table::TableConfig& cfg,
              table::TableProgram prog, const StateVec& target, bool quiet)
      : pipe_(pipe), run_(run), cfg_(cfg), target_(target), quiet_(quiet) {
    table::ExecutorOptions xo;
    xo.closeInterlock = a.has("--close-interlock");
    table::SessionOptions so;
    so.pollPeriodNs = static_cast<std::int64_t>(a.real("--table-poll-ms", 50.0) * 1e6);
    stallNs_ = static_cast<std::int64_t>(a.real("--table-stall", 0.5) * 1e9);
    nextBest_ = a.get("--next-best", "no");
    trun_ = std::make_unique<table::TableRun>(pipe, std::make_unique<table::AcutrolCodec>(), cfg, std::move(prog), xo,
                                              so);
    app::TableLink::Hooks h;
    h.bytes = [this](const char* p, std::size_t n, std::int64_t rx) { trun_->feed(p, n, rx); };
    h.tick = [this](std::int64_t now) { trun_->tick(now); };
    h.output = [this] { return trun_->takeOutput(); };
    h.closed = [this](std::int64_t now, const std::string& why) { trun_->linkClosed(now, why); };
    h.opened = [this](std::int64_t now) { trun_->linkOpened(now); };
    link_ = std::make_unique<app::TableLink>(app::parseTableUrl(a.get("--table")), h);
  }
  QString open() { return link_->open(); }
  QString where() const { return link_->where(); }

  /// Polled with the device link's tick: a reason ends the session.
  std::string poll() {
    const std::int64_t now = app::monotonicNs();
    const table::PlanExecutor& x = trun_->executor();
    if (!x.finished() && !x.stopped() && run_.gotData() && now - run_.lastDataNs() > stallNs_)
      trun_->stop(now, "device link lost: no data for " + std::to_string(stallNs_ / 1000000) + " ms", false);
    if (asking_ || !x.finished()) return "";
    if (x.state() == table::PlanExecutor::State::Stopped) return "table stopped: " + x.stopCause();
    if (offerNextBest()) return "";
    return "plan done on the table";
  }

  /// The device link ended (or SIGINT): the table stops, then `then` runs (at most 3 s later).
  void endThen(const std::string& reason, std::function<void()> then) {
    const std::int64_t now = app::monotonicNs();
    if (!trun_->finished()) {
      if (reason == "interrupted")
        trun_->stop(now, "interrupted", true);
      else
        trun_->stop(now, "device link lost (" + reason + ")", false);
    }
    auto* t = new QTimer(QCoreApplication::instance());
    t->setInterval(10);
    QObject::connect(t, &QTimer::timeout, [this, t, then, now] {
      if (trun_->finished() || app::monotonicNs() - now > 3'000'000'000LL) {
        t->stop();
        t->deleteLater();
        link_->close();
        then();
      }
    });
    t->start();
  }

 private:
  /// After the plan: the next best maneuver on the table, once confirmed. True while one runs or
  /// waits for the operator.
  bool offerNextBest() {
    if (nextBest_ == "no" || offered_) return false;
    offered_ = true;
    const SessionEnd e = pipe_.end();
    if (!e.filter) {
      std::fprintf(stderr, "next best maneuver: none (the session never aligned)
");
      return false;
    }
    const table::PlanExecutor& x = trun_->executor();
    try {
      const TableLimits lim = tableLimitsFor(cfg_, x.angles());
      const StateVec tgt = !target_.isZero() ? target_ : pipe_.scenario().sigmaTarget;
      m_ = nextBestManeuver(pipe_.scenario(), e.filter->t, e.filter->C_n_m, e.filter->P, tgt, lim,
                            &pipe_.scenario().plan);
    } catch (const InputError& ex) {
      std::fprintf(stderr, "next best maneuver: not computed (%s)
", ex.what());
      return false;
    }
    std::fprintf(stderr, "next best maneuver on the table: %s
", m_.text.c_str());
    if (!m_.valid) return false;
    if (nextBest_ == "yes") return runManeuver();
    std::fprintf(stderr, "Run it on the table? [y/N] ");
    std::fflush(stderr);
    asking_ = true;
    // Read the answer without blocking: the table keeps being polled (its watchdog) meanwhile.
    notifier_ = std::make_unique<QSocketNotifier>(0, QSocketNotifier::Read);
    QObject::connect(notifier_.get(), &QSocketNotifier::activated, [this] {
      char line[64] = {};
      const bool yes = std::fgets(line, sizeof line, stdin) && (line[0] == 'y' || line[0] == 'Y');
      notifier_->setEnabled(false);
      asking_ = false;
      if (!yes || !runManeuver()) std::fprintf(stderr, "next best maneuver: not run
");
    });
    return true;
  }
  bool runManeuver() {
    char label[96];
    std::snprintf(label, sizeof label, "next best: turn %s %+.0f deg", m_.axis.c_str(), m_.angle / units::kDeg);
    try {
      trun_->appendTurn(bodyAxisVector(m_.axis), m_.angle, m_.rate, m_.dwell, label, app::monotonicNs());
    } catch (const InputError& ex) {
      std::fprintf(stderr, "next best maneuver: the table cannot perform it (%s)
", ex.what());
      return false;
    }
    if (!quiet_) std::fprintf(stderr, "next best maneuver: running on the table (%s)
", label);
    return true;
  }

  LivePipeline& pipe_;
  app::LiveLinkRun& run_;
  table::TableConfig cfg_;
  StateVec target_;
  bool quiet_;
  std::unique_ptr<table::TableRun> trun_;
  std::unique_ptr<app::TableLink> link_;
  std::int64_t stallNs_ = 500'000'000;
  std::string nextBest_ = "no";
  bool offered_ = false, asking_ = false;
  ManeuverSuggestion m_;
  std::unique_ptr<QSocketNotifier> notifier_;
};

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

  // The plan on a motion table: checked against the table before anything opens.
  const bool withTable = a.has("--table");
  for (const char* o : {"--close-interlock", "--next-best", "--table-poll-ms", "--table-stall"})
    if (!withTable && a.has(o)) throw UsageError(std::string(o) + " needs --table URL");
  const std::string nb = a.get("--next-best", "no");
  if (nb != "ask" && nb != "yes" && nb != "no")
    throw UsageError("--next-best: expected ask, yes or no, got \"" + nb + "\"");
  table::TableConfig tcfg = sc.table ? *sc.table : table::TableConfig::defaults();
  table::TableProgram tprog;
  if (withTable) {
    app::parseTableUrl(a.get("--table"));
    if (!sc.table && !quiet)
      std::fprintf(stderr,
                   "table: the scenario has no table section: the default two-axis table (axis 1 about z, axis 2 "
                   "about y, 20 deg/s, 20 deg/s^2, -360..360 deg, settle 2 s, accuracy 2\") is assumed\n");
    tprog = table::compileTablePlan(sky::resolvedPointing(sc).plan, tcfg);
  }

  live::PipelineOptions po;
  po.historyInterval = 0.0;  // the command line keeps no history
  po.keepInnovations = false;
  po.onInnovation = [&vc](const InnovationRow& ir) { vc.stars.add(ir); };
  // From the header: the replay builds exactly this.
  json header = LivePipeline::header(sc, lo, url.toString());
  if (withTable) header["table"] = a.get("--table");
  LivePipeline pipe(header, po);
  vc.stars = StarUpdateStats(pipe.scenario().filter.gateChi2);
  if (a.has("--record")) pipe.record(a.get("--record"));

  static int argc = 1;
  static char name[] = "starcal-cli";
  static char* argv[] = {name, nullptr};
  QCoreApplication app(argc, argv);
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  MessagePrinter pr(quiet);
  app::LiveLinkRun run(pipe, url, {duration, idle});
  std::unique_ptr<CliTableRun> tr;
  if (withTable) tr = std::make_unique<CliTableRun>(pipe, run, a, tcfg, tprog, vc.target, quiet);
  run.onProcessed = [&] { pr.print(pipe.takeMessages()); };
  run.stopRequested = [&tr] {
    if (gInterrupted.load()) return std::string("interrupted");
    return tr ? tr->poll() : std::string();
  };
  run.onEnd = [&tr, &pr, &pipe](const std::string& reason) {
    if (!tr) return QCoreApplication::quit();
    tr->endThen(reason, [&pr, &pipe] {
      pr.print(pipe.takeMessages());
      QCoreApplication::quit();
    });
  };
  const QString err = run.open();
  if (!err.isEmpty()) throw InputError(err.toStdString());
  std::fprintf(stderr, "listening on %s\n", run.where().toStdString().c_str());
  if (tr) {
    const QString terr = tr->open();
    if (!terr.isEmpty()) throw InputError(terr.toStdString());
    std::fprintf(stderr, "table on %s\n", tr->where().toStdString().c_str());
  }
  std::fflush(stderr);
  app.exec();
  pipe.flushRecording();
  const std::string endReason = run.endReason();
  const live::LatencyHistogram& latency = run.latency();
  if (!quiet) std::fprintf(stderr, "live session ended: %s\n", endReason.c_str());
  // Latency from a chunk's arrival (its receipt stamp) to the end of its processing by the filter.
  json extra = {
      {"end_reason", endReason}, {"max_chunk_latency_ms", latency.max()}, {"chunk_latency_ms", latency.toJson()}};
  if (const auto* rec = pipe.recording())
    extra["recording"] = {
        {"file", jsonu::printable(a.get("--record"), 4096)}, {"records", rec->records()}, {"bytes", rec->bytes()}};
  // Cancelled by the user (an early end by --duration or by the idle time shows as plan_incomplete).
  if (endReason == "interrupted") vc.stopReason = endReason;
  return finishAndReport(pipe, pr, a.get("--json"), extra, quiet, vc);
}

int runReplayCommand(const std::vector<std::string>& args) {
  const Args a = argsFor(replayCommand(), args);
  if (a.positional().size() != 1) throw UsageError("replay: expected one recording FILE");
  VerdictContext vc;
  vc.target = sigmaTargetsArg(a);
  live::RecordingReader rd(a.positional()[0]);
  live::PipelineOptions po;
  po.historyInterval = 0.0;
  po.keepInnovations = false;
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
  json extra = {{"recording",
                 {{"file", file}, {"records", rd.records()}, {"truncated", rd.truncated()}, {"corrupt_records", bad}}}};
  const int rc = finishAndReport(pipe, pr, a.get("--json"), extra, a.has("--quiet"), vc);
  if (!rd.corruptions().empty()) {
    // Corruption is bad input: the replay went on past it, but the result is not the recording's.
    std::fprintf(stderr, "starcal-cli: error: %s: %zu corrupt record(s) skipped; the result above lacks their data\n",
                 file.c_str(), rd.corruptions().size());
    return kExitBadInput;
  }
  return rc;
}

}  // namespace starcal::cli
