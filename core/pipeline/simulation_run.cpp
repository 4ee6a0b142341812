// SPDX-License-Identifier: GPL-3.0-or-later
#include "pipeline/simulation_run.h"

#include <algorithm>

#include "pipeline/engine_feeder.h"
#include "pipeline/run_recorder.h"
#include "pipeline/simulation_source.h"
#include "simulator.h"

namespace starcal {

struct SimulationRun::Impl {
  static live::FeederOptions feederOptions(const Scenario& sc) {
    live::FeederOptions fo;
    fo.observabilityInterval = 0.0;
    fo.guidance = false;
    fo.alignFromData = sc.alignment == AlignmentMode::FromData;
    return fo;
  }
  Impl(const Scenario& sc, std::uint64_t seed, const RunOptions& o)
      : opt(o),
        src(sc, seed),
        feeder(src.simulator().scenario().alignment == AlignmentMode::FromData
                   ? engineConfigFor(src.simulator().scenario(), Mat3::Identity())
                   : src.simulator().engineConfig(),
               src.simulator().scenario(), seed, withStars(feederOptions(src.simulator().scenario()))),
        rec(o.historyInterval, o.maxHistoryRows, o.keepInnovations, o.onRow, o.onInnovation) {
    const Simulator& sim = src.simulator();
    res.scenario = sc;
    res.seed = seed;
    res.spans = sim.trajectory().spans();
    if (sc.lsqBaseline && feeder.aligned()) freeIns.emplace(sc.site, feeder.engine().config().C_n_m0, Vec3::Zero());
    if (feeder.aligned()) {
      HistoryRow r0 = snapshot(0);
      r0.t = 0.0;
      rec.row(r0);
    }
  }
  live::FeederOptions withStars(live::FeederOptions fo) {
    fo.onStarUpdate = [this](const StarFrame& f, const std::vector<UpdateInfo>& infos) { rec.stars(f, infos); };
    return fo;
  }
  HistoryRow snapshot(int segment) const {
    HistoryRow row;
    const CalibrationEngine& engine = feeder.engine();
    const Simulator& sim = src.simulator();
    const Estimate e = engine.estimate();
    const RunTruth& tr = sim.truth();
    row.t = e.t;
    row.est = e.x;
    row.sigma = e.sigma;
    row.truth = truthVector(engine.attitude(), sim.trueAttitude(), engine.velocity(), sim.gyroBiasNow(),
                            sim.accelBiasNow(), tr.installation);
    row.segment = segment;
    return row;
  }
  /// Hands one sample's events (from index `from`) to the feeder and the free-running SINS.
  void handle(const std::vector<live::Event>& evs, std::size_t from, bool& imu, double& t, double& dt) {
    for (std::size_t k = from; k < evs.size(); ++k) {
      const live::Event& e = evs[k];
      feeder.onEvent(e);
      if (const auto* im = std::get_if<live::ImuEvent>(&e)) {
        imu = true;
        t = im->sample.t;
        dt = im->sample.dt;
        if (freeIns) freeIns->update(im->sample.dtheta, im->sample.dvel, im->sample.dt);
      } else if (const auto* st = std::get_if<live::StarEvent>(&e); st && freeIns) {
        const Mat3 C_m_n = freeIns->C_n_m().transpose();
        for (const auto& m : st->frame.stars) lsq.add(m.r_s, C_m_n * m.r_n);
      }
    }
  }
  /// The samples up to the next star frame, velocity reference or history row, as one run
  /// (RunOptions::blockSamples); then the events after it and the history row.
  int stepBlock() {
    events.clear();
    // Generated in place into a buffer sized once.
    std::size_t n = 0;
    while (n < kMaxBlock && src.nextImu(block[n], events)) {
      const double t = block[n++].t;
      if (!events.empty() || rec.due(t)) break;
    }
    if (n == 0) {
      bool imu = false;
      double t = 0.0, dt = 0.0;
      handle(events, 0, imu, t, dt);  // the final truth
      return 0;
    }
    feeder.onImuBlock(block.data(), n);
    if (freeIns)
      for (std::size_t k = 0; k < n; ++k) freeIns->update(block[k].dtheta, block[k].dvel, block[k].dt);
    bool imu = true;
    double t = block[n - 1].t, dt = block[n - 1].dt;
    handle(events, 0, imu, t, dt);
    if (rec.due(t)) rec.row(snapshot(src.simulator().trajectory().segmentAt(t - 0.5 * dt)));
    return static_cast<int>(n);
  }
  /// Blocks (stepBlock) once aligned; otherwise one sample, or two when the first (an odd one)
  /// has nothing after it and no history row falls on it: the pair goes to the engine in one
  /// step. Returns the samples taken.
  int stepOne() {
    if (opt.pairSamples && opt.blockSamples && feeder.aligned()) return stepBlock();
    if (!src.nextSample(events)) return 0;
    bool imu = false;
    double t = 0.0, dt = 0.0;
    int taken = 1;
    const auto* a = events.size() == 1 ? std::get_if<live::ImuEvent>(&events[0]) : nullptr;
    if (a && opt.pairSamples && done % 2 == 0 && feeder.aligned() && !rec.due(a->sample.t) && src.nextSample(second)) {
      if (const auto* b = std::get_if<live::ImuEvent>(&second[0])) {
        feeder.onImuPair(*a, *b);
        if (freeIns) {
          freeIns->update(a->sample.dtheta, a->sample.dvel, a->sample.dt);
          freeIns->update(b->sample.dtheta, b->sample.dvel, b->sample.dt);
        }
        imu = true;
        t = b->sample.t;
        dt = b->sample.dt;
        handle(second, 1, imu, t, dt);
        taken = 2;
      } else {
        handle(events, 0, imu, t, dt);
        handle(second, 0, imu, t, dt);  // the final truth
      }
    } else {
      handle(events, 0, imu, t, dt);
    }
    if (!imu) return 0;  // only the final truth was left
    if (feeder.aligned() && rec.due(t)) rec.row(snapshot(src.simulator().trajectory().segmentAt(t - 0.5 * dt)));
    return taken;
  }
  RunOptions opt;
  RunResult res;
  live::SimulationSource src;
  live::EngineFeeder feeder;
  RunRecorder rec;
  std::vector<live::Event> events, second;
  static constexpr std::size_t kMaxBlock = 1000;
  std::vector<ImuSample> block = std::vector<ImuSample>(kMaxBlock);
  std::optional<Mechanization> freeIns;
  InstallationLsq lsq;
  std::int64_t done = 0;
};

SimulationRun::SimulationRun(const Scenario& sc, std::uint64_t seed, const RunOptions& opt)
    : d_(std::make_unique<Impl>(sc, seed, opt)) {}
SimulationRun::~SimulationRun() = default;

bool SimulationRun::step(std::int64_t n) {
  for (std::int64_t i = 0; i < n;) {
    const int taken = d_->stepOne();
    if (taken == 0) return false;
    d_->done += taken;
    i += taken;
  }
  return d_->done < d_->src.simulator().sampleCount();
}

double SimulationRun::time() const { return d_->src.simulator().time(); }
double SimulationRun::duration() const { return d_->src.simulator().trajectory().duration(); }
std::int64_t SimulationRun::samplesDone() const { return d_->done; }
std::int64_t SimulationRun::sampleCount() const { return d_->src.simulator().sampleCount(); }
HistoryRow SimulationRun::current() const {
  return d_->snapshot(d_->src.simulator().trajectory().segmentAt(std::max(0.0, d_->src.simulator().time() - 1e-9)));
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
  res.history = d_->rec.history();
  res.innovations = d_->rec.innovations();
  res.counters = d_->feeder.engine().counters();
  res.emptyStarFrames = d_->src.simulator().emptyStarFrames();
  if (d_->freeIns && d_->lsq.ready()) res.lsq = d_->lsq.solve();
  res.alignment = d_->feeder.alignment();
  res.noise = d_->feeder.noiseEvidence();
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
