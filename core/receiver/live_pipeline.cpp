// SPDX-License-Identifier: GPL-3.0-or-later
#include "receiver/live_pipeline.h"

#include "error.h"
#include "json_util.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "observability.h"
#include "pipeline/run_recorder.h"
#include "simulator.h"
#include "sky/pointing.h"
#include "stars/star_reference.h"

namespace starcal::live {

using nlohmann::json;

void LatencyHistogram::add(double ms) {
  max_ = std::max(max_, ms);
  ++hist_[std::min<std::size_t>(hist_.size() - 1, static_cast<std::size_t>(std::max(0.0, ms) * 100.0))];
  ++n_;
}

double LatencyHistogram::quantile(double q) const {
  std::uint64_t acc = 0;
  const auto need = static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(n_)));
  for (std::size_t i = 0; i < hist_.size(); ++i)
    if ((acc += hist_[i]) >= need && need > 0) return static_cast<double>(i + 1) * 0.01;
  return 0.0;
}

json LatencyHistogram::toJson() const {
  return {{"chunks", n_}, {"p50", quantile(0.5)}, {"p99", quantile(0.99)}, {"p999", quantile(0.999)}, {"max", max_}};
}

LiveOptions LivePipeline::optionsFor(const Scenario& sc, LiveOptions lo) {
  lo.zeroVelocityInterval = sc.zeroVelocityInterval;
  lo.zeroVelocitySigma = sc.zeroVelocitySigma;
  lo.starNoise = sc.filter.starNoise;
  return lo;
}

json LivePipeline::header(const Scenario& sc, const LiveOptions& lo, const std::string& listen) {
  return {{"schema_version", 1},
          {"format", "starcal-live-recording"},
          {"scenario", sc.toJson()},
          {"live_options", lo.toJson()},
          {"listen", listen}};
}

LivePipeline::LivePipeline(const json& header, PipelineOptions opt) : header_(header), opt_(std::move(opt)) {
  jsonu::object(header, "recording header");
  // A key no writer puts there, or another format, is not this program's recording.
  jsonu::onlyKeys(header, {"schema_version", "format", "scenario", "live_options", "listen", "seed", "import"},
                  "recording header");
  if (header.contains("format") && header["format"] != "starcal-live-recording")
    jsonu::fail("recording header.format", "\"starcal-live-recording\"", &header["format"]);
  if (header.contains("schema_version") && header["schema_version"] != 1)
    jsonu::fail("recording header.schema_version", "1", &header["schema_version"]);
  if (!jsonu::has(header, "scenario"))
    throw InputError("recording header.scenario: expected the scenario object (field is missing)");
  const Scenario sc = Scenario::fromJson(header.at("scenario"), "recording.scenario");
  // The header's seed (older recordings) is kept for the record only: nothing here simulates.
  seed_ = header.contains("seed") && header["seed"].is_number_unsigned() ? header["seed"].get<std::uint64_t>() : 0;
  const LiveOptions lo = LiveOptions::fromJson(
      jsonu::has(header, "live_options") ? header.at("live_options") : json(json::object()), "recording.live_options");
  sc_ = sky::resolvedPointing(sc);  // the plan as the guidance follows it
  log_ = std::make_unique<MessageLog>(opt_.maxMessages);
  // No truth, no seed, no plan attitude: the engine starts from a coarse alignment of the data,
  // and star references come from the sky (catalogue and ERFA, or the sender's STAR_DEFINE).
  feeder_ = EngineFeeder::receiver(sc_, opt_.feeder, log_.get());
  auto sky = std::make_unique<SkyReference>(sc_);
  SkyReference& skyRef = *sky;
  session_ = std::make_unique<LiveSession>(lo, std::move(sky));
  // Unidentified spots are identified on the source side, against the star reference's catalogue
  // and sky clock, tracking with the engine's attitude once aligned.
  session_->identifySpots(skyRef, sc_, opt_.identifier, feeder_.get());
  PipelineRows rows;
  rows.historyInterval = opt_.historyInterval;
  rows.maxHistoryRows = opt_.maxHistoryRows;
  rows.keepInnovations = opt_.keepInnovations;
  rows.onRow = opt_.onRow;
  rows.onInnovation = opt_.onInnovation;
  pipe_ = std::make_unique<Pipeline>(*feeder_, sc_.plan, rows);
  if (opt_.guidance) {
    guidance_ = std::make_unique<GuidanceObserver>(sc_.plan, *log_);
    pipe_->addObserver(*guidance_);
  }
  if (opt_.observabilityInterval > 0) {
    obsMessages_ = std::make_unique<ObservabilityMessenger>(opt_.observabilityInterval, *log_);
    pipe_->addObserver(*obsMessages_);
  }
  noise_ = std::make_unique<noise::NoiseObserver>(sc_);
  pipe_->addObserver(*noise_);
}

LivePipeline::~LivePipeline() = default;

void LivePipeline::record(const std::string& path) {
  rec_ = std::make_unique<RecordingWriter>(path, header_);
  checkRecording();
}

void LivePipeline::discardRecording() {
  if (rec_) rec_->removeFile();
}

std::string LivePipeline::recordingError() const { return rec_ ? rec_->error() : std::string(); }

void LivePipeline::checkRecording() {
  if (rec_ && rec_->failed() && !opt_.continueWithoutRecording) recordingStopped_ = true;
}

void LivePipeline::apply(RecordKind kind, std::int64_t rx_ns, const std::uint8_t* p, std::size_t n) {
  if (recordingStopped_) return;  // the session ended where its recording failed
  if (rec_) {
    rec_->append(kind, rx_ns, p, n);
    checkRecording();
    if (recordingStopped_) return;
  }
  Record r{kind, rx_ns, {}};
  if (n) r.bytes.assign(p, p + n);
  applyRecord(*session_, r);
  pipe_->pump(*session_);
}

void LivePipeline::apply(const Record& r) {
  if (recordingStopped_) return;
  if (rec_) {
    rec_->append(r.kind, r.rx_ns, r.bytes.data(), r.bytes.size());
    checkRecording();
    if (recordingStopped_) return;
  }
  applyRecord(*session_, r);
  pipe_->pump(*session_);
}

bool LivePipeline::tick(std::int64_t now_ns) {
  if (!session_->holding() || recordingStopped_) return false;
  if (rec_) {
    rec_->append(RecordKind::Tick, now_ns, nullptr, 0);
    checkRecording();
    if (recordingStopped_) return false;
  }
  session_->tick(now_ns);
  pipe_->pump(*session_);
  return true;
}

void LivePipeline::finish() {
  session_->finish();
  pipe_->pump(*session_);
  pipe_->finish();
  if (rec_) {
    rec_->close();
    checkRecording();
  }
}

void LivePipeline::flushRecording() {
  if (rec_) {
    rec_->flush();
    checkRecording();
  }
}

std::vector<StatusEvent> LivePipeline::takeMessages() { return log_->take(); }

const Guidance* LivePipeline::guidance() const { return guidance_ ? guidance_->guidance() : nullptr; }

std::uint64_t LivePipeline::stepWarnings() const { return guidance_ ? guidance_->stepWarnings() : 0; }

const StarIdentifier* LivePipeline::identifier() const { return session_->identifier(); }

double LivePipeline::duration() const { return pipe_->trajectory().duration(); }

HistoryRow LivePipeline::current() const { return pipe_->row(); }

RunResult LivePipeline::finalResult() const {
  RunResult r = feeder_->result();
  if (const auto& tr = pipe_->truth()) {
    const CalibrationEngine& eng = feeder_->engine();
    r.finalTruth =
        truthVector(eng.attitude(), tr->C_n_m, eng.velocity(), tr->gyroBias, tr->accelBias, tr->installation);
    if (r.layout.extras() > 0) r.finalTruthExtra = truthExtra(r.layout, tr->imu.get());
  }
  r.noise = noise_->evidence();
  return r;
}

json LivePipeline::summaryJson() const {
  const RunResult r = finalResult();
  json j = runSummaryJson(r);
  if (!pipe_->truth()) {
    for (auto& [k, v] : j["final"].items()) {
      v["truth"] = nullptr;
      v["error"] = nullptr;
    }
  } else {
    j["truth_time_s"] = pipe_->truth()->t;
  }
  j["link"] = session_->linkJson();
  j["seed"] = nullptr;  // a receiver of real data has no seed
  if (!feeder_->alignment()) j["alignment"] = {{"mode", "from_data"}, {"method", nullptr}, {"text", "never aligned"}};
  json g = json::array();
  if (const Guidance* gd = guidance())
    for (const StepCheck& c : gd->checks()) g.push_back({{"step", c.step + 1}, {"ok", c.ok}, {"text", c.text}});
  j["guidance"] = {{"checks", g}, {"warnings", guidance_ ? guidance_->stepWarnings() : 0}};
  json o = json::object();
  for (const ObservabilityStatus& s : observabilityStatus(feeder_->sigma0(), r.finalSigma))
    o[std::string(kStateNames[s.state])] = {{"degree", s.degree}, {"observable", s.observable}, {"text", s.text}};
  j["observability"] = o;
  j["bridged_imu_samples"] = feeder_->bridgedSamples();
  const Estimate e = feeder_->engine().estimate();
  j["time_offset"] =
      e.hasTimeOffset
          ? json{{"estimated", true}, {"star_minus_imu_ms", e.timeOffset * 1e3}, {"sigma_ms", e.timeOffsetSigma * 1e3}}
          : json{{"estimated", false}};
  if (e.hasTimeOffset && r.timeOffset) {
    json s = json::array();
    for (const TimeOffsetFinding& f : r.timeOffset->findings)
      s.push_back({{"t_s", f.t},
                   {"turn_s", {f.turnStart, f.turnEnd}},
                   {"frames", f.frames},
                   {"pairs", f.pairs},
                   {"outliers", f.outliers},
                   {"best_ms", f.best * 1e3},
                   {"sigma_ms", f.sigma * 1e3},
                   {"held_ms", f.held * 1e3},
                   {"held_sigma_ms", f.heldSigma * 1e3},
                   {"chi2", f.chi2},
                   {"excluded", f.excluded},
                   {"at_edge", f.atEdge},
                   {"reset", f.reset},
                   {"unreliable", f.unreliable},
                   {"bridged_samples", f.bridgedSamples}});
    j["time_offset"]["prior_sigma_ms"] = r.timeOffset->prior * 1e3;
    j["time_offset"]["searches"] = s;
  }
  j["attitude_updates"] = {{"used", r.counters.attitudesUsed}, {"rejected", r.counters.attitudesRejected}};
  j["identification"] = identifier() ? identifier()->toJson() : json(nullptr);
  return j;
}

SessionEnd LivePipeline::end() const {
  SessionEnd e;
  e.result = finalResult();
  e.summary = summaryJson();
  e.sigma0 = sigma0();
  e.planDuration = duration();
  if (session_->stopped())
    e.sourceStopReason = session_->stopReason().empty() ? std::string("stopped") : session_->stopReason();
  if (feeder_->aligned()) {
    const CalibrationEngine& eng = feeder_->engine();
    e.filter = SessionEnd::FilterState{e.result.endTime, eng.attitude(), eng.covariance()};
  }
  return e;
}

RunResult LivePipeline::result(bool cancelled) const {
  RunResult r = pipe_->result(cancelled);
  r.noise = noise_->evidence();
  return r;
}

}  // namespace starcal::live

namespace starcal {

BudgetInputs receiverBudgetInputs(const live::LivePipeline& p) {
  BudgetInputs in;
  in.receiver = true;
  in.sigma0 = p.sigma0();
  const Estimate e = p.feeder().engine().estimate();
  if (e.hasTimeOffset) {
    in.timeOffset = e.timeOffset;
    in.timeOffsetSigma = e.timeOffsetSigma;
  }
  const live::LiveCounters& c = p.session().counters();
  if (c.stars_defined > 0)
    in.catalogueStars = false;
  else if (c.stars_received > 0 || c.attitude_frames > 0)
    in.catalogueStars = true;
  addLinkBudgetInputs(in, p.session().linkJson());
  return in;
}

}  // namespace starcal
