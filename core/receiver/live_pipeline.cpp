// SPDX-License-Identifier: GPL-3.0-or-later
#include "receiver/live_pipeline.h"

#include "error.h"
#include "json_util.h"

#include <algorithm>
#include <cmath>
#include <limits>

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

/// Forwards every event to the feeder and takes the history rows the way SimulationRun does:
/// a row shows the state after a sample and the star and velocity updates that fall on it, so
/// it is taken just before the next sample is fed. With truth on the link, rows are due at the
/// truth messages (their attitude is exact only at their own time); without, every interval of
/// engine time.
class LivePipeline::Sink : public EventSink {
 public:
  Sink(LivePipeline& p)
      : p_(p),
        rec_(p.opt_.historyInterval, p.opt_.maxHistoryRows, p.opt_.keepInnovations, p.opt_.onRow, p.opt_.onInnovation),
        traj_(p.sc_.plan) {}

  void onEvent(const Event& e) override {
    const auto* im = std::get_if<ImuEvent>(&e);
    if (pending_ && im) pushRow();
    p_.feeder_->onEvent(e);
    if (!rec_.keepsRows() || !p_.feeder_->aligned()) return;  // no engine yet while aligning
    const double interval = rec_.interval();
    if (im) {
      lastDt_ = im->sample.dt;
      const double t = im->sample.t;
      const bool truthFlows = sawTruth_ && t - lastTruthT_ <= 2.0 * interval;
      if (!pending_ && rec_.due(t) && !truthFlows) pending_ = true;
    } else if (const auto* te = std::get_if<TruthEvent>(&e)) {
      sawTruth_ = true;
      lastTruthT_ = te->t;
      const double t = p_.feeder_->engine().time();
      if (!pending_ && rec_.due(t) && std::abs(te->t - t) <= 0.5 * lastDt_) pending_ = true;
    }
  }

  void onStars(const StarFrame& f, const std::vector<UpdateInfo>& infos) { rec_.stars(f, infos); }

  HistoryRow row() const {
    const CalibrationEngine& eng = p_.feeder_->engine();
    const Estimate est = eng.estimate();
    HistoryRow r;
    r.t = est.t;
    r.est = est.x;
    r.sigma = est.sigma;
    const auto& tr = p_.feeder_->truth();
    if (tr && std::abs(tr->t - est.t) <= 0.5 * lastDt_ + 1e-9)
      r.truth = truthVector(eng.attitude(), tr->C_n_m, eng.velocity(), tr->gyroBias, tr->accelBias, tr->installation);
    else
      r.truth.setConstant(std::numeric_limits<double>::quiet_NaN());
    r.segment = std::max(0, traj_.segmentAt(std::max(0.0, est.t - 0.5 * lastDt_)));
    return r;
  }

  void pushRow() {
    pending_ = false;
    rec_.row(row());
  }
  void flush() {
    if (pending_) pushRow();
  }

  LivePipeline& p_;
  RunRecorder rec_;
  Trajectory traj_;
  bool pending_ = false, sawTruth_ = false;
  double lastTruthT_ = 0.0, lastDt_ = 0.01;
};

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
  if (!jsonu::has(header, "scenario"))
    throw InputError("recording header.scenario: expected the scenario object (field is missing)");
  const Scenario sc = Scenario::fromJson(header.at("scenario"), "recording.scenario");
  // The header's seed (older recordings) is kept for the record only: nothing here simulates.
  seed_ = header.contains("seed") && header["seed"].is_number_unsigned() ? header["seed"].get<std::uint64_t>() : 0;
  const LiveOptions lo = LiveOptions::fromJson(
      jsonu::has(header, "live_options") ? header.at("live_options") : json(json::object()), "recording.live_options");
  sc_ = sky::resolvedPointing(sc);  // the plan as the guidance follows it
  FeederOptions fo = opt_.feeder;
  fo.onStarUpdate = [this](const StarFrame& f, const std::vector<UpdateInfo>& infos) {
    if (sink_) sink_->onStars(f, infos);
  };
  // No truth, no seed, no plan attitude: the engine starts from a coarse alignment of the data,
  // and star references come from the sky (catalogue and ERFA, or the sender's STAR_DEFINE).
  feeder_ = EngineFeeder::receiver(sc_, fo);
  session_ = std::make_unique<LiveSession>(lo, std::make_unique<SkyReference>(sc_));
  sink_ = std::make_unique<Sink>(*this);
}

LivePipeline::~LivePipeline() = default;

void LivePipeline::record(const std::string& path) { rec_ = std::make_unique<RecordingWriter>(path, header_); }

void LivePipeline::drain() { live::drain(*session_, *sink_); }

void LivePipeline::apply(RecordKind kind, std::int64_t rx_ns, const std::uint8_t* p, std::size_t n) {
  if (rec_) rec_->append(kind, rx_ns, p, n);
  Record r{kind, rx_ns, {}};
  if (n) r.bytes.assign(p, p + n);
  applyRecord(*session_, r);
  drain();
}

void LivePipeline::apply(const Record& r) {
  if (rec_) rec_->append(r.kind, r.rx_ns, r.bytes.data(), r.bytes.size());
  applyRecord(*session_, r);
  drain();
}

bool LivePipeline::tick(std::int64_t now_ns) {
  if (!session_->holding()) return false;
  if (rec_) rec_->append(RecordKind::Tick, now_ns, nullptr, 0);
  session_->tick(now_ns);
  drain();
  return true;
}

void LivePipeline::finish() {
  session_->finish();
  drain();
  sink_->flush();
  if (rec_) rec_->flush();
}

void LivePipeline::flushRecording() {
  if (rec_) rec_->flush();
}

double LivePipeline::duration() const { return sink_->traj_.duration(); }

HistoryRow LivePipeline::current() const { return sink_->row(); }

SessionEnd LivePipeline::end() const {
  SessionEnd e;
  e.result = feeder_->result();
  e.summary = feeder_->summaryJson(session_->linkJson());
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
  RunResult r = feeder_->result();
  r.cancelled = cancelled;
  if (!feeder_->hasTruth()) r.finalTruth.setConstant(std::numeric_limits<double>::quiet_NaN());
  r.history = sink_->rec_.history();
  r.innovations = sink_->rec_.innovations();
  r.spans = sink_->traj_.spans();
  return r;
}

}  // namespace starcal::live
