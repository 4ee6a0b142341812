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
#include <QTimer>

#include <nlohmann/json.hpp>

#include "../cli_args.h"
#include "error.h"
#include "json_util.h"
#include "link_url.h"
#include "live_feeder.h"
#include "live_session.h"
#include "recording.h"
#include "simulator.h"
#include "star_reference.h"
#include "transports.h"

namespace starcal::cli {

namespace {
using nlohmann::json;
using live::EngineFeeder;
using live::LiveSession;

std::atomic<bool> gInterrupted{false};
extern "C" void onSignal(int) { gInterrupted.store(true); }

/// Everything between the bytes and the summary, built the same way for live and replay
/// from the recording header, so both compute bit for bit the same.
struct Pipeline {
  std::unique_ptr<LiveSession> session;
  std::unique_ptr<EngineFeeder> feeder;
  Scenario sc;
  std::uint64_t seed = 0;
};

std::unique_ptr<Pipeline> makePipeline(const json& header) {
  auto p = std::make_unique<Pipeline>();
  const Scenario sc = Scenario::fromJson(header.at("scenario"), "recording.scenario");
  p->seed = header.at("seed").get<std::uint64_t>();
  const live::LiveOptions lo = live::LiveOptions::fromJson(header.at("live_options"));
  const Simulator cfgSim(sc, p->seed);  // engine configuration and resolved plan
  p->sc = cfgSim.scenario();
  p->feeder = std::make_unique<EngineFeeder>(cfgSim.engineConfig(), p->sc, p->seed);
  p->session = std::make_unique<LiveSession>(lo, std::make_unique<live::SimulatedSkyReference>(sc, p->seed));
  return p;
}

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

int finishAndReport(Pipeline& p, MessagePrinter& pr, const std::string& jsonPath, const json& extra, bool quiet) {
  p.session->finish();
  live::drain(*p.session, *p.feeder);
  pr.print(p.feeder->takeMessages());
  json s = p.feeder->summaryJson(p.session->linkJson());
  for (auto& [k, v] : extra.items()) s[k] = v;
  s["messages"] = pr.counts();
  if (!jsonPath.empty()) jsonu::writeFileAtomic(jsonPath, s.dump(2) + "\n");
  const bool truth = p.feeder->hasTruth();
  const RunResult r = p.feeder->result();
  if (!quiet) {
    std::printf("scenario %s, %.1f s of IMU data, %llu star frames, %llu stars used, %llu rejected\n", p.sc.name.c_str(),
                r.endTime, static_cast<unsigned long long>(r.counters.starFrames),
                static_cast<unsigned long long>(r.counters.starsUsed), static_cast<unsigned long long>(r.counters.starsRejected));
    std::printf("%-9s %14s %14s %12s %12s  %s\n", "state", "estimate", "truth", "error", "sigma", "unit");
    for (int i = 0; i < kNumStates; ++i) {
      const double k = stateScale(i);
      if (truth)
        std::printf("%-9s %14.6g %14.6g %12.4g %12.4g  %s\n", std::string(kStateNames[i]).c_str(), r.finalEst[i] * k,
                    r.finalTruth[i] * k, (r.finalEst[i] - r.finalTruth[i]) * k, r.finalSigma[i] * k,
                    std::string(stateUnit(i)).c_str());
      else
        std::printf("%-9s %14.6g %14s %12s %12.4g  %s\n", std::string(kStateNames[i]).c_str(), r.finalEst[i] * k, "-", "-",
                    r.finalSigma[i] * k, std::string(stateUnit(i)).c_str());
    }
    const auto& c = p.session->counters();
    const auto& d = p.session->decoderCounters();
    std::printf("link: %llu frames, %llu CRC failures, %llu duplicates dropped, %llu IMU gaps bridged (%llu samples), "
                "%llu late frames used, %llu time-base splits\n",
                static_cast<unsigned long long>(c.frames), static_cast<unsigned long long>(d.crcFailures()),
                static_cast<unsigned long long>(c.duplicates_dropped), static_cast<unsigned long long>(c.imu_gaps_bridged),
                static_cast<unsigned long long>(c.imu_samples_bridged), static_cast<unsigned long long>(c.imu_late_used),
                static_cast<unsigned long long>(c.time_base_splits));
  }
  if (p.session->stopped()) {
    std::fprintf(stderr, "starcal-cli: session stopped: %s\n", p.session->stopReason().c_str());
    return 4;
  }
  return 0;
}

Scenario scenarioFromArgs(const Args& a) {
  if (a.has("--preset") == a.has("--scenario")) throw UsageError("give exactly one of --preset NAME or --scenario FILE");
  Scenario sc = a.has("--preset") ? Scenario::preset(a.get("--preset")) : Scenario::load(a.get("--scenario"));
  if (a.has("--plan")) sc.plan = Plan::load(a.get("--plan"));
  if (a.has("--seed")) sc.seed = static_cast<std::uint64_t>(a.integer("--seed", 1, 0, (1LL << 62)));
  sc.validate();
  return sc;
}

}  // namespace

int runLiveCommand(const std::vector<std::string>& args) {
  Args a(args,
         {"--listen", "--preset", "--scenario", "--plan", "--seed", "--record", "--duration", "--idle", "--json",
          "--max-bridge", "--reorder-ms"},
         {"--quiet", "--no-star-time-mapping"});
  if (!a.has("--listen")) throw UsageError("live: --listen URL is required (udp://:5600, tcp://HOST:PORT[?listen=1], serial:///dev/ttyUSB0)");
  const link::LinkUrl url = link::parseLinkUrl(a.get("--listen"));
  const Scenario sc = scenarioFromArgs(a);
  live::LiveOptions lo;
  lo.maxBridgeSamples = static_cast<int>(a.integer("--max-bridge", lo.maxBridgeSamples, 0, 1000000));
  lo.reorderWindowNs = static_cast<std::int64_t>(a.real("--reorder-ms", 50.0) * 1e6);
  lo.mapStarTimes = !a.has("--no-star-time-mapping");
  lo.zeroVelocityInterval = sc.zeroVelocityInterval;
  lo.zeroVelocitySigma = sc.zeroVelocitySigma;
  lo.starNoise = sc.filter.starNoise;
  const double duration = a.real("--duration", 0.0);
  const double idle = a.real("--idle", 0.0);
  const bool quiet = a.has("--quiet");

  json header = {{"schema_version", 1},
                 {"format", "starcal-live-recording"},
                 {"scenario", sc.toJson()},
                 {"seed", sc.seed},
                 {"live_options", lo.toJson()},
                 {"listen", url.toString()}};
  auto pipe = makePipeline(header);  // from the header: the replay builds exactly this
  std::unique_ptr<live::RecordingWriter> rec;
  if (a.has("--record")) rec = std::make_unique<live::RecordingWriter>(a.get("--record"), header);

  static int argc = 1;
  static char name[] = "starcal-cli";
  static char* argv[] = {name, nullptr};
  QCoreApplication app(argc, argv);
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  MessagePrinter pr(quiet);
  std::string endReason = "duration reached";
  qint64 lastData = app::monotonicNs();
  bool gotData = false;
  double maxLatencyMs = 0.0;
  std::vector<std::uint64_t> hist(10001, 0);  // chunk latency, 0.01 ms bins, last = overflow
  std::uint64_t chunks = 0;

  app::LinkReceiver rx(
      url,
      [&](live::RecordKind kind, const QByteArray& b, qint64 t) {
        const auto* p = reinterpret_cast<const std::uint8_t*>(b.constData());
        if (rec) rec->append(kind, t, p, static_cast<std::size_t>(b.size()));
        live::Record r{kind, t, {}};
        r.bytes.assign(p, p + b.size());
        live::applyRecord(*pipe->session, r);
        live::drain(*pipe->session, *pipe->feeder);
        const double lat = static_cast<double>(app::monotonicNs() - t) * 1e-6;
        maxLatencyMs = std::max(maxLatencyMs, lat);
        ++hist[std::min<std::size_t>(hist.size() - 1, static_cast<std::size_t>(lat * 100.0))];
        ++chunks;
        pr.print(pipe->feeder->takeMessages());
        lastData = t;
        gotData = true;
        if (pipe->session->stopped()) {
          endReason = "session stopped";
          QCoreApplication::quit();
        }
      },
      [&](const QString& why) {
        endReason = why.toStdString();
        QCoreApplication::quit();
      });
  const QString err = rx.open();
  if (!err.isEmpty()) throw InputError(err.toStdString());
  std::fprintf(stderr, "listening on %s\n", rx.where().toStdString().c_str());
  std::fflush(stderr);

  const qint64 t0 = app::monotonicNs();
  QTimer tick;
  tick.setInterval(10);
  QObject::connect(&tick, &QTimer::timeout, [&] {
    const qint64 now = app::monotonicNs();
    if (pipe->session->holding()) {
      if (rec) rec->append(live::RecordKind::Tick, now, nullptr, 0);
      pipe->session->tick(now);
      live::drain(*pipe->session, *pipe->feeder);
      pr.print(pipe->feeder->takeMessages());
    }
    if (gInterrupted.load()) {
      endReason = "interrupted";
      QCoreApplication::quit();
    }
    if (duration > 0 && static_cast<double>(now - t0) * 1e-9 >= duration) QCoreApplication::quit();
    if (idle > 0 && gotData && static_cast<double>(now - lastData) * 1e-9 >= idle) {
      endReason = "no data for the idle time";
      QCoreApplication::quit();
    }
  });
  tick.start();
  QTimer flush;
  flush.setInterval(500);
  QObject::connect(&flush, &QTimer::timeout, [&] {
    if (rec) rec->flush();
  });
  flush.start();
  app.exec();
  if (rec) rec->flush();
  if (!quiet) std::fprintf(stderr, "live session ended: %s\n", endReason.c_str());
  // Latency from a chunk's arrival (its receipt stamp) to the end of its processing by the filter.
  auto quantile = [&](double q) {
    std::uint64_t acc = 0;
    const auto need = static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(chunks)));
    for (std::size_t i = 0; i < hist.size(); ++i)
      if ((acc += hist[i]) >= need && need > 0) return static_cast<double>(i + 1) * 0.01;
    return 0.0;
  };
  json extra = {{"end_reason", endReason},
                {"max_chunk_latency_ms", maxLatencyMs},
                {"chunk_latency_ms", {{"chunks", chunks}, {"p50", quantile(0.5)}, {"p99", quantile(0.99)},
                                      {"p999", quantile(0.999)}, {"max", maxLatencyMs}}}};
  if (rec) extra["recording"] = {{"file", a.get("--record")}, {"records", rec->records()}, {"bytes", rec->bytes()}};
  return finishAndReport(*pipe, pr, a.get("--json"), extra, quiet);
}

int runReplayCommand(const std::vector<std::string>& args) {
  Args a(args, {"--json"}, {"--quiet"});
  if (a.positional().size() != 1) throw UsageError("replay: expected one recording FILE");
  live::RecordingReader rd(a.positional()[0]);
  auto pipe = makePipeline(rd.header());
  MessagePrinter pr(a.has("--quiet"));
  live::Record r;
  while (rd.next(r)) {
    live::applyRecord(*pipe->session, r);
    live::drain(*pipe->session, *pipe->feeder);
    pr.print(pipe->feeder->takeMessages());
  }
  if (rd.truncated())
    std::fprintf(stderr, "starcal-cli: %s: the recording ends in a partial record (receiver killed?): replayed up to it\n",
                 a.positional()[0].c_str());
  json extra = {{"recording", {{"file", a.positional()[0]}, {"records", rd.records()}, {"truncated", rd.truncated()}}}};
  return finishAndReport(*pipe, pr, a.get("--json"), extra, a.has("--quiet"));
}

}  // namespace starcal::cli
