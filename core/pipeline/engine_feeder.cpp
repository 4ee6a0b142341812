// SPDX-License-Identifier: GPL-3.0-or-later
#include "pipeline/engine_feeder.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "earth.h"
#include "observability.h"
#include "simulator.h"

namespace starcal::live {

using nlohmann::json;

EngineFeeder::EngineFeeder(const EngineConfig& cfg, const Scenario& sc, std::uint64_t seed, FeederOptions opt)
    : engine_(std::in_place, cfg), sc_(sc), seed_(seed), opt_(opt), noise_(sc) {
  sigma0_ = engine_->estimate().sigma;
  if (opt_.alignFromData) aligner_.emplace(cfg.site, alignmentPriors(sc_), opt_.alignment);
  if (opt_.guidance) {
    try {
      guidance_.emplace(sc_.plan);
    } catch (const std::exception& e) {
      message(StatusEvent::Severity::Warning, "guidance", std::string("no guidance: ") + e.what());
    }
  }
  nextObs_ = opt_.observabilityInterval;
}

std::unique_ptr<EngineFeeder> EngineFeeder::receiver(const Scenario& scIn, FeederOptions opt) {
  opt.alignFromData = true;
  // Real data: the time-offset state (star minus IMU time) is on unless the scenario says
  // filter.time_offset_state: false. No two real devices share a clock to the millisecond, and an
  // unmodelled 10 ms offset biases alpha by 9 sigma during the turns (docs/results.md).
  Scenario sc = scIn;
  if (!sc.filter.timeOffsetState) sc.filter.timeOffsetState = true;
  return std::make_unique<EngineFeeder>(engineConfigFor(sc, Mat3::Identity()), sc, 0, std::move(opt));
}

void EngineFeeder::message(StatusEvent::Severity s, const std::string& code, const std::string& text) {
  messages_.push_back(StatusEvent{lastT_, s, code, text});
  while (messages_.size() > opt_.maxMessages) messages_.pop_front();
}

std::vector<StatusEvent> EngineFeeder::takeMessages() {
  std::vector<StatusEvent> v(messages_.begin(), messages_.end());
  messages_.clear();
  return v;
}

Eigen::Matrix<double, 6, 6> bridgedGapCovariance(const Mat3& Se, double T, const Vec3& f_n) {
  // The made-up rotation's error e grows over the gap from 0 to its end value, and the velocity
  // integrated through the wrong attitude meanwhile is off by int [f x] e(t) dt (dV' = [f x] phi).
  // For a rate step at a uniform point of the gap its regression on e is (T/2) [f x] e, and the
  // rest is independent of e with variance (T^2/60) [f x] Se [f x]^T (docs/algorithm.md, "IMU
  // gaps"). Without the dV part the zero-velocity updates after a gap in a turn saw an unexplained
  // velocity error and moved the tilt (and, with the time-offset state, dt through its correlation
  // with the turn's attitude).
  const Mat3 fx = skew(f_n);
  Eigen::Matrix<double, 6, 3> J;
  J.topRows<3>() = Mat3::Identity();
  J.bottomRows<3>() = 0.5 * T * fx;
  Eigen::Matrix<double, 6, 6> q = J * Se * J.transpose();
  q.bottomRightCorner<3, 3>() += (T * T / 60.0) * fx * Se * fx.transpose();
  return q;
}

void EngineFeeder::inflateForGap() {
  if (bridgedTime_ <= 0) return;
  // At the end of the gap (engine time = the last bridged sample): the engine flushes its
  // pending propagation first, so the covariance is added at this epoch and propagated once.
  // The made-up rotation is off along the rate change across the gap (its samples share the
  // error, so the angles add linearly), plus a floor on every axis.
  const Vec3 v_n = engine_->attitude() * bridgedAngle_;
  const double fl = opt_.bridgeRateSigma * bridgedTime_;
  const Mat3 Se = v_n * v_n.transpose() + Mat3::Identity() * (fl * fl);
  StateMat q = StateMat::Zero();
  q.topLeftCorner<6, 6>() =
      bridgedGapCovariance(Se, bridgedTime_, -gravityN(engine_->config().site));  // f: up g, static base
  engine_->inflateCovarianceMatrix(q);
  bridgedTime_ = 0.0;
  bridgedAngle_.setZero();
}

bool EngineFeeder::aligning(const Event& ev) {
  if (const auto* im = std::get_if<ImuEvent>(&ev)) {
    aligner_->addImu(im->sample);
    if (guidance_) {
      // Not aligned yet: take out the mean static rate (Earth rate and drift) instead.
      const Vec3 dth = im->sample.dtheta - aligner_->staticRate() * im->sample.dt;
      for (const StepCheck& c : guidance_->onImu(im->sample.t, dth, im->sample.dt)) {
        if (!c.ok) ++stepWarnings_;
        message(c.ok ? StatusEvent::Severity::Info : StatusEvent::Severity::Warning,
                c.ok ? "step_ok" : "step_not_as_planned", c.text);
      }
    }
    std::optional<AlignmentResult> r = aligner_->fallback();
    if (!r) {
      if (im->sample.t - lastWaitMessage_ >= 30.0) {
        lastWaitMessage_ = im->sample.t;
        message(StatusEvent::Severity::Info, "aligning", aligner_->waitingFor());
      }
      return true;
    }
    alignment_ = std::move(r);
  } else if (const auto* st = std::get_if<StarEvent>(&ev)) {
    std::optional<AlignmentResult> r = aligner_->addStars(st->frame);
    if (!r) return true;
    alignment_ = std::move(r);
  } else if (std::holds_alternative<VelocityEvent>(ev)) {
    return true;
  } else {
    return false;  // truth and status pass through
  }
  // Aligned: the engine starts here, from the alignment's attitude and covariance.
  engine_.emplace(engineConfigFor(sc_, *alignment_));
  sigma0_ = engine_->estimate().sigma;
  aligner_.reset();
  message(alignment_->method == "stars" ? StatusEvent::Severity::Info : StatusEvent::Severity::Warning, "aligned",
          alignment_->text);
  return true;
}

StarEvent EngineFeeder::identifySpots(const StarEvent& st) {
  if (!identifier_) identifier_ = std::make_unique<StarIdentifier>(sc_, opt_.identifier);
  std::optional<AttitudePrior> prior;
  if (!aligner_) {
    // The rotation error of the predicted directions (starRotationJacobian) from the attitude
    // and installation covariance.
    const Vec3 alpha = engine_->installation();
    AttitudePrior p;
    p.C_n_s = engine_->attitude() * installationDcm(alpha);
    const Eigen::Matrix<double, 3, kNumStates> J = starRotationJacobian(engine_->attitude(), alpha);
    // The covariance may be up to one propagation interval old: doubled for the gate.
    p.P_delta = 2.0 * J * engine_->covariance() * J.transpose();
    prior = p;
  }
  StarEvent out = st;
  const StarIdentifier::Result r =
      identifier_->identify(FrameTime{st.frame.t, st.taiNs}, st.spots, prior ? &*prior : nullptr);
  out.frame.stars.insert(out.frame.stars.end(), r.stars.begin(), r.stars.end());
  out.spots.clear();
  return out;
}

void EngineFeeder::onImuBlock(const ImuSample* s, std::size_t n) {
  if (n == 0) return;
  if (aligner_ || guidance_ || opt_.observabilityInterval > 0 || bridgedTime_ > 0) {
    for (std::size_t i = 0; i < n; ++i) onEvent(Event(ImuEvent{s[i], 0}));
    return;
  }
  lastT_ = s[n - 1].t;
  noise_.addImuBlock(s, n);
  engine_->addImuBlock(s, n);
}

void EngineFeeder::onEvent(const Event& evIn) {
  // Spots first become stars (or stay unmatched); the rest sees an ordinary star frame.
  Event identified;
  const auto* spotted = std::get_if<StarEvent>(&evIn);
  if (spotted && !spotted->spots.empty()) identified = identifySpots(*spotted);
  const Event& ev = spotted && !spotted->spots.empty() ? identified : evIn;
  if (const auto* im = std::get_if<ImuEvent>(&ev)) {
    lastT_ = im->sample.t;  // messages carry the data's time
    noise_.addImu(im->sample, (im->flags & imu_flag::kBridged) != 0);
  }
  if (aligner_ && aligning(ev)) return;
  if (const auto* im = std::get_if<ImuEvent>(&ev)) {
    if (im->flags & imu_flag::kBridged) {
      bridgedTime_ += im->sample.dt;
      bridgedAngle_ += im->rateSigma * im->sample.dt;
      ++bridged_;
    } else {
      inflateForGap();
    }
    engine_->addImu(im->sample);
    if (guidance_) {
      guidance_->setAttitude(engine_->attitude());
      // The gyros also see the Earth's rotation (15 deg/h): take it out before checking the plan.
      const Vec3 dth =
          im->sample.dtheta - engine_->attitude().transpose() * earthRateN(engine_->config().site) * im->sample.dt;
      for (const StepCheck& c : guidance_->onImu(im->sample.t, dth, im->sample.dt)) {
        if (!c.ok) ++stepWarnings_;
        message(c.ok ? StatusEvent::Severity::Info : StatusEvent::Severity::Warning,
                c.ok ? "step_ok" : "step_not_as_planned", c.text);
        const GuidanceState g = guidance_->state(im->sample.t);
        if (!g.next.empty() || g.step + 1 < g.stepCount) {
          if (c.step + 1 < g.stepCount) {
            char buf[64];
            std::snprintf(buf, sizeof buf, "step %d/%d in %.0f s: ", c.step + 2, g.stepCount,
                          guidance_->startsIn(c.step + 1, im->sample.t));
            message(StatusEvent::Severity::Info, "next_step",
                    buf + guidance_->instructionNow(static_cast<std::size_t>(c.step + 1)));
          }
        }
      }
    }
    if (opt_.observabilityInterval > 0 && im->sample.t >= nextObs_) {
      nextObs_ += opt_.observabilityInterval;
      std::string weak;
      for (const ObservabilityStatus& s : observabilityStatus(sigma0_, engine_->estimate().sigma))
        if (!s.observable && s.state >= kEps) weak += (weak.empty() ? "" : "; ") + s.text;
      if (!weak.empty()) message(StatusEvent::Severity::Info, "observability", weak);
    }
  } else if (const auto* st = std::get_if<StarEvent>(&ev)) {
    inflateForGap();
    const std::vector<UpdateInfo>& infos = engine_->addStars(st->frame);
    noise_.addStars(st->frame, infos);
    if (opt_.onStarUpdate) opt_.onStarUpdate(st->frame, infos);
  } else if (const auto* v = std::get_if<VelocityEvent>(&ev)) {
    inflateForGap();
    const Vec3 before = engine_->velocity();
    engine_->addVelocityReference(v->v_ref, v->sigma);
    noise_.addVelocityUpdate(engine_->time(), before, engine_->velocity(), engine_->attitude());
  } else if (const auto* t = std::get_if<TruthEvent>(&ev)) {
    truth_ = *t;
  } else if (const auto* s = std::get_if<StatusEvent>(&ev)) {
    messages_.push_back(*s);
    while (messages_.size() > opt_.maxMessages) messages_.pop_front();
  }
}

void EngineFeeder::onImuPair(const ImuEvent& a, const ImuEvent& b) {
  if (aligner_ || guidance_ || opt_.observabilityInterval > 0 || a.flags != 0 || b.flags != 0 || bridgedTime_ > 0) {
    onEvent(Event(a));
    onEvent(Event(b));
    return;
  }
  lastT_ = b.sample.t;
  noise_.addImu(a.sample);
  noise_.addImu(b.sample);
  engine_->addImuPair(a.sample, b.sample);
}

RunResult EngineFeeder::result() const {
  RunResult r;
  r.scenario = sc_;
  r.seed = seed_;
  const Estimate e = engine_->estimate();
  r.endTime = e.t;
  r.finalEst = e.x;
  r.finalSigma = e.sigma;
  if (truth_) {
    r.finalTruth = truthVector(engine_->attitude(), truth_->C_n_m, engine_->velocity(), truth_->gyroBias,
                               truth_->accelBias, truth_->installation);
  }
  r.counters = engine_->counters();
  r.alignment = alignment_;
  r.noise = noise_.evidence();
  return r;
}

json EngineFeeder::summaryJson(const json& link) const {
  const RunResult r = result();
  json j = runSummaryJson(r);
  if (!truth_) {
    for (auto& [k, v] : j["final"].items()) {
      v["truth"] = nullptr;
      v["error"] = nullptr;
    }
  } else {
    j["truth_time_s"] = truth_->t;
  }
  j["link"] = link;
  if (opt_.alignFromData) {
    j["seed"] = nullptr;  // a receiver of real data has no seed
    if (!alignment_) j["alignment"] = {{"mode", "from_data"}, {"method", nullptr}, {"text", "never aligned"}};
  }
  json g = json::array();
  if (guidance_)
    for (const StepCheck& c : guidance_->checks()) g.push_back({{"step", c.step + 1}, {"ok", c.ok}, {"text", c.text}});
  j["guidance"] = {{"checks", g}, {"warnings", stepWarnings_}};
  json o = json::object();
  for (const ObservabilityStatus& s : observabilityStatus(sigma0_, r.finalSigma))
    o[std::string(kStateNames[s.state])] = {{"degree", s.degree}, {"observable", s.observable}, {"text", s.text}};
  j["observability"] = o;
  j["bridged_imu_samples"] = bridged_;
  const Estimate e = engine_->estimate();
  j["time_offset"] =
      e.hasTimeOffset
          ? json{{"estimated", true}, {"star_minus_imu_ms", e.timeOffset * 1e3}, {"sigma_ms", e.timeOffsetSigma * 1e3}}
          : json{{"estimated", false}};
  j["attitude_updates"] = {{"used", r.counters.attitudesUsed}, {"rejected", r.counters.attitudesRejected}};
  j["identification"] = identifier_ ? identifier_->toJson() : json(nullptr);
  return j;
}

}  // namespace starcal::live
