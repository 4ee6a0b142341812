// SPDX-License-Identifier: GPL-3.0-or-later
#include "session.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include <Eigen/SVD>
#include <nlohmann/json.hpp>

#include "simulator.h"
#include "units.h"

namespace starcal {

using nlohmann::json;

StateVec truthVector(const Mat3& Cest, const Mat3& Ctrue, const Vec3& v, const Vec3& eps, const Vec3& nabla,
                     const Vec3& alpha) {
  StateVec x;
  x.segment<3>(kPhi) = attitudeError(Cest, Ctrue);
  x.segment<3>(kDv) = v;
  x.segment<3>(kEps) = eps;
  x.segment<3>(kNabla) = nabla;
  x.segment<3>(kAlpha) = alpha;
  return x;
}

void InstallationLsq::add(const Vec3& r_s, const Vec3& u, double w) {
  B_ += w * r_s * u.transpose();
  ++n_;
}

LsqResult InstallationLsq::solve() const {
  // r_s = C_s_m u: maximise tr(C_s_m^T B), B = sum r_s u^T = U S V^T => C_s_m = U diag(1,1,d) V^T.
  Eigen::JacobiSVD<Mat3> svd(B_, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const double d = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  const Mat3 C_s_m = svd.matrixU() * Eigen::Vector3d(1, 1, d).asDiagonal() * svd.matrixV().transpose();
  LsqResult r;
  r.alpha = installationAngles(C_s_m.transpose());
  r.stars = n_;
  return r;
}

struct SimulationRun::Impl {
  Impl(const Scenario& sc, std::uint64_t seed, const RunOptions& o)
      : opt(o),
        sim(sc, seed),
        ecfg(sim.engineConfig()),
        engine(ecfg),
        hist(o.historyInterval > 0 ? o.historyInterval : 1e300, o.maxHistoryRows),
        innov(0.0, o.maxHistoryRows) {
    res.scenario = sc;
    res.seed = seed;
    res.spans = sim.trajectory().spans();
    if (sc.lsqBaseline) freeIns.emplace(sc.site, ecfg.C_n_m0, Vec3::Zero());
    HistoryRow r0 = snapshot(0);
    r0.t = 0.0;
    if (opt.historyInterval > 0) {
      hist.push(r0);
      if (opt.onRow) opt.onRow(r0);
    }
  }
  HistoryRow snapshot(int segment) const {
    HistoryRow row;
    const Estimate e = engine.estimate();
    const RunTruth& tr = sim.truth();
    row.t = e.t;
    row.est = e.x;
    row.sigma = e.sigma;
    row.truth = truthVector(engine.attitude(), sim.trueAttitude(), engine.velocity(), tr.gyroBias, tr.accelBias,
                            tr.installation);
    row.segment = segment;
    return row;
  }
  bool stepOne() {
    ImuSample s;
    if (!sim.next(s)) return false;
    const Scenario& sc = res.scenario;
    engine.addImu(s);
    if (freeIns) freeIns->update(s.dtheta, s.dvel, s.dt);
    if (sim.starFrameDue()) {
      StarFrame f = sim.starFrame();
      if (sc.filter.starNoise)
        for (auto& m : f.stars) m.sigmaX = m.sigmaY = *sc.filter.starNoise;
      const auto& infos = engine.addStars(f);
      if (opt.keepInnovations || opt.onInnovation) {
        for (std::size_t i = 0; i < infos.size(); ++i) {
          const InnovationRow ir = InnovationRow::of(f.t, f.stars[i], infos[i]);
          if (opt.keepInnovations) innov.push(ir);
          if (opt.onInnovation) opt.onInnovation(ir);
        }
      }
      if (freeIns) {
        const Mat3 C_m_n = freeIns->C_n_m().transpose();
        for (const auto& m : f.stars) lsq.add(m.r_s, C_m_n * m.r_n);
      }
    }
    if (sim.velocityDue()) engine.addVelocityReference(sim.velocityReference(), sc.zeroVelocitySigma);
    if (opt.historyInterval > 0 && hist.due(s.t)) {
      const HistoryRow row = snapshot(sim.trajectory().segmentAt(s.t - 0.5 * s.dt));
      hist.push(row);
      if (opt.onRow) opt.onRow(row);
    }
    return true;
  }
  RunOptions opt;
  RunResult res;
  Simulator sim;
  EngineConfig ecfg;
  CalibrationEngine engine;
  std::optional<Mechanization> freeIns;
  InstallationLsq lsq;
  DecimatedHistory<HistoryRow> hist;
  DecimatedHistory<InnovationRow> innov;
  std::int64_t done = 0;
};

SimulationRun::SimulationRun(const Scenario& sc, std::uint64_t seed, const RunOptions& opt)
    : d_(std::make_unique<Impl>(sc, seed, opt)) {}
SimulationRun::~SimulationRun() = default;

bool SimulationRun::step(std::int64_t n) {
  for (std::int64_t i = 0; i < n; ++i) {
    if (!d_->stepOne()) return false;
    ++d_->done;
  }
  return d_->done < d_->sim.sampleCount();
}

double SimulationRun::time() const { return d_->sim.time(); }
double SimulationRun::duration() const { return d_->sim.trajectory().duration(); }
std::int64_t SimulationRun::samplesDone() const { return d_->done; }
std::int64_t SimulationRun::sampleCount() const { return d_->sim.sampleCount(); }
HistoryRow SimulationRun::current() const { return d_->snapshot(d_->sim.trajectory().segmentAt(std::max(0.0, d_->sim.time() - 1e-9))); }
const CalibrationEngine& SimulationRun::engine() const { return d_->engine; }
const Simulator& SimulationRun::simulator() const { return d_->sim; }

RunResult SimulationRun::finish(bool cancelled) {
  RunResult& res = d_->res;
  const HistoryRow last = current();
  res.cancelled = cancelled;
  res.endTime = d_->sim.time();
  res.finalEst = last.est;
  res.finalTruth = last.truth;
  res.finalSigma = last.sigma;
  res.history = d_->hist.rows();
  res.innovations = d_->innov.rows();
  res.counters = d_->engine.counters();
  res.emptyStarFrames = d_->sim.emptyStarFrames();
  if (d_->freeIns && d_->lsq.ready()) res.lsq = d_->lsq.solve();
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

json runSummaryJson(const RunResult& r) {
  json fin = json::object();
  for (int i = 0; i < kNumStates; ++i) {
    const double k = stateScale(i);
    fin[std::string(kStateNames[i])] = {{"estimate", r.finalEst[i] * k},
                                        {"truth", r.finalTruth[i] * k},
                                        {"error", (r.finalEst[i] - r.finalTruth[i]) * k},
                                        {"sigma", r.finalSigma[i] * k},
                                        {"unit", std::string(stateUnit(i))}};
  }
  json j;
  j["schema_version"] = 1;
  j["scenario"] = r.scenario.name;
  j["seed"] = r.seed;
  j["end_s"] = r.endTime;
  j["cancelled"] = r.cancelled;
  j["final"] = fin;
  j["counters"] = {{"imu_samples", r.counters.imuSamples},   {"star_frames", r.counters.starFrames},
                   {"stars_used", r.counters.starsUsed},     {"stars_rejected", r.counters.starsRejected},
                   {"velocity_updates", r.counters.velocityUpdates}, {"empty_star_frames", r.emptyStarFrames}};
  if (r.lsq) {
    json l = json::object();
    const char* names[3] = {"alpha_x", "alpha_y", "alpha_z"};
    for (int i = 0; i < 3; ++i) {
      const double k = 1.0 / units::kArcsec;
      const double truth = r.finalTruth[kAlpha + i];
      l[names[i]] = {{"estimate", r.lsq->alpha[i] * k}, {"truth", truth * k}, {"error", (r.lsq->alpha[i] - truth) * k},
                     {"unit", "arcsec"}};
    }
    j["lsq"] = {{"attitude", "free-running SINS from the same misaligned initial attitude"},
                {"stars", r.lsq->stars}, {"final", l}};
  } else {
    j["lsq"] = nullptr;
  }
  return j;
}

std::string timeseriesCsv(const RunResult& r) {
  std::string out;
  out.reserve(r.history.size() * 15 * 3 * 16 + 1024);
  out += "time_s,segment";
  for (int i = 0; i < kNumStates; ++i) {
    const std::string n(kStateNames[i]);
    out += "," + n + "," + n + "_truth," + n + "_sigma";
  }
  out += "\n";
  char buf[64];
  for (const HistoryRow& h : r.history) {
    std::snprintf(buf, sizeof buf, "%.3f,%d", h.t, h.segment);
    out += buf;
    for (int i = 0; i < kNumStates; ++i) {
      const double k = stateScale(i);
      std::snprintf(buf, sizeof buf, ",%.9g,%.9g,%.9g", h.est[i] * k, h.truth[i] * k, h.sigma[i] * k);
      out += buf;
    }
    out += "\n";
  }
  return out;
}

}  // namespace starcal
