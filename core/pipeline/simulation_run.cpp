// SPDX-License-Identifier: GPL-3.0-or-later
#include "pipeline/simulation_run.h"

#include <algorithm>

#include "noise/noise_observer.h"
#include "pipeline/engine_feeder.h"
#include "pipeline/pipeline.h"
#include "pipeline/simulation_source.h"
#include "simulator.h"

namespace starcal {

namespace {

/// The least-squares baseline of a simulation (group 6), as an observer of its events: a free-running
/// SINS from the same initial attitude and the star pairs it sees (InstallationLsq).
class LsqBaseline : public live::EventObserver {
 public:
  LsqBaseline(const Site& site, const Mat3& C_n_m0) : ins_(site, C_n_m0, Vec3::Zero()) {}
  void onEvent(const live::Event& e, const live::EngineFeeder&) override {
    if (const auto* im = std::get_if<live::ImuEvent>(&e)) {
      ins_.update(im->sample.dtheta, im->sample.dvel, im->sample.dt);
    } else if (const auto* st = std::get_if<live::StarEvent>(&e)) {
      const Mat3 C_m_n = ins_.C_n_m().transpose();
      for (const auto& m : st->frame.stars) lsq_.add(m.r_s, C_m_n * m.r_n);
    }
  }
  void onSamples(const ImuSample* s, std::size_t n, const live::EngineFeeder&) override {
    for (std::size_t k = 0; k < n; ++k) ins_.update(s[k].dtheta, s[k].dvel, s[k].dt);
  }
  std::optional<LsqResult> result() const {
    return lsq_.ready() ? std::optional<LsqResult>(lsq_.solve()) : std::nullopt;
  }

 private:
  Mechanization ins_;
  InstallationLsq lsq_;
};

live::SampleGrouping groupingOf(const RunOptions& o) {
  if (!o.pairSamples) return live::SampleGrouping::Single;
  return o.blockSamples ? live::SampleGrouping::Block : live::SampleGrouping::Pair;
}

live::PipelineRows rowsOf(const RunOptions& o) {
  live::PipelineRows r;
  r.historyInterval = o.historyInterval;
  r.maxHistoryRows = o.maxHistoryRows;
  r.keepInnovations = o.keepInnovations;
  r.onRow = o.onRow;
  r.onInnovation = o.onInnovation;
  return r;
}

}  // namespace

struct SimulationRun::Impl {
  static live::FeederOptions feederOptions(const Scenario& sc) {
    live::FeederOptions fo;
    fo.alignFromData = sc.alignment == AlignmentMode::FromData;
    return fo;
  }
  Impl(const Scenario& sc, std::uint64_t seed, const RunOptions& o)
      : src(sc, seed, groupingOf(o)),
        feeder(src.simulator().scenario().alignment == AlignmentMode::FromData
                   ? engineConfigFor(src.simulator().scenario(), Mat3::Identity())
                   : src.simulator().engineConfig(),
               src.simulator().scenario(), seed, feederOptions(src.simulator().scenario())),
        pipe(feeder, src.simulator().scenario().plan, rowsOf(o), &src),
        noise(src.simulator().scenario()) {
    res.scenario = sc;
    res.seed = seed;
    res.spans = src.simulator().trajectory().spans();
    if (sc.lsqBaseline && feeder.aligned()) {
      lsq.emplace(sc.site, feeder.engine().config().C_n_m0);
      pipe.addObserver(*lsq);
    }
    pipe.addObserver(noise);
    if (feeder.aligned()) pipe.takeRow(0.0);
  }
  RunResult res;
  live::SimulationSource src;
  live::EngineFeeder feeder;
  live::Pipeline pipe;
  std::optional<LsqBaseline> lsq;
  noise::NoiseObserver noise;  // the verdict's noise check (RunResult::noise)
  std::int64_t done = 0;
};

SimulationRun::SimulationRun(const Scenario& sc, std::uint64_t seed, const RunOptions& opt)
    : d_(std::make_unique<Impl>(sc, seed, opt)) {}
SimulationRun::~SimulationRun() = default;

bool SimulationRun::step(std::int64_t n) {
  d_->done += d_->pipe.pump(d_->src, n);
  return d_->done < d_->src.simulator().sampleCount();
}

double SimulationRun::time() const { return d_->src.simulator().time(); }
double SimulationRun::duration() const { return d_->src.simulator().trajectory().duration(); }
std::int64_t SimulationRun::samplesDone() const { return d_->done; }
std::int64_t SimulationRun::sampleCount() const { return d_->src.simulator().sampleCount(); }
HistoryRow SimulationRun::current() const {
  HistoryRow r = d_->pipe.row();
  r.segment = d_->src.simulator().trajectory().segmentAt(std::max(0.0, d_->src.simulator().time() - 1e-9));
  return r;
}
const CalibrationEngine& SimulationRun::engine() const { return d_->feeder.engine(); }
const Simulator& SimulationRun::simulator() const { return d_->src.simulator(); }

RunResult SimulationRun::finish(bool cancelled) {
  RunResult& res = d_->res;
  const HistoryRow last = current();
  res.cancelled = cancelled;
  res.endTime = d_->src.simulator().time();
  res.finalEst = last.est;
  res.finalTruth = last.truth;
  res.finalSigma = last.sigma;
  res.layout = d_->feeder.engine().layout();
  res.imuEstimate = d_->feeder.engine().imuModel();
  if (res.layout.extras() > 0) res.finalCovariance = d_->feeder.engine().fullCovariance();
  res.finalEstExtra = last.estExtra;
  res.finalTruthExtra = last.truthExtra;
  res.finalSigmaExtra = last.sigmaExtra;
  res.history = d_->pipe.recorder().history();
  res.innovations = d_->pipe.recorder().innovations();
  res.counters = d_->feeder.engine().counters();
  res.emptyStarFrames = d_->src.simulator().emptyStarFrames();
  if (d_->lsq) res.lsq = d_->lsq->result();
  res.alignment = d_->feeder.alignment();
  res.noise = d_->noise.evidence();
  return res;
}

RunResult runSimulation(const Scenario& sc, std::uint64_t seed, const RunOptions& opt) {
  SimulationRun run(sc, seed, opt);
  const std::int64_t n = run.sampleCount();
  const std::int64_t progressStep = std::max<std::int64_t>(1, n / 100);
  bool more = n > 0;
  while (more) {
    more = run.step(progressStep);
    if (opt.progress) opt.progress(static_cast<double>(run.samplesDone()) / static_cast<double>(n));
    if (more && opt.cancel && opt.cancel->load(std::memory_order_relaxed)) return run.finish(true);
  }
  return run.finish(false);
}

}  // namespace starcal
