// SPDX-License-Identifier: GPL-3.0-or-later
#include "pipeline/engine_feeder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "earth.h"
#include "simulator.h"
#include "stars/star_identifier.h"

namespace starcal::live {

const std::vector<UpdateInfo> EngineFeeder::kNoInfos;

EngineFeeder::EngineFeeder(const EngineConfig& cfg, const Scenario& sc, std::uint64_t seed, FeederOptions opt,
                           MessageLog* log)
    : engine_(std::in_place, cfg), sc_(sc), seed_(seed), opt_(opt), log_(log) {
  sigma0_ = engine_->estimate().sigma;
  if (opt_.alignFromData) aligner_.emplace(cfg.site, alignmentPriors(sc_), opt_.alignment);
  if (cfg.timeOffset.enabled) offsetSearch_.emplace(cfg);
}

std::unique_ptr<EngineFeeder> EngineFeeder::receiver(const Scenario& scIn, FeederOptions opt, MessageLog* log) {
  opt.alignFromData = true;
  // Real data: the time-offset state (star minus IMU time) is on unless the scenario says
  // filter.time_offset_state: false. No two real devices share a clock to the millisecond, and an
  // unmodelled 10 ms offset biases alpha by 9 sigma during the turns (docs/results.md).
  Scenario sc = scIn;
  if (!sc.filter.timeOffsetState) sc.filter.timeOffsetState = true;
  return std::make_unique<EngineFeeder>(engineConfigFor(sc, Mat3::Identity()), sc, 0, opt, log);
}

void EngineFeeder::message(StatusEvent::Severity s, const std::string& code, const std::string& text) {
  if (log_) log_->add(StatusEvent{lastT_, s, code, text});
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
    aligningRate_ = aligner_->staticRate();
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
    // Bounded (a device that never aligns sends stars for hours): the aligner takes recent
    // frames, so the oldest half goes when the rows pass kMaxAlignmentStars.
    if (alignmentStars_.size() > kMaxAlignmentStars)
      alignmentStars_.erase(alignmentStars_.begin(),
                            alignmentStars_.begin() + static_cast<std::ptrdiff_t>(kMaxAlignmentStars / 2));
    for (const StarMeasurement& m : st->frame.stars) {
      InnovationRow row;
      row.t = st->frame.t;
      row.star = m.id;
      row.r_s = m.r_s;
      alignmentStars_.push_back(row);
    }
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
  if (engine_->config().timeOffset.enabled) offsetSearch_.emplace(engine_->config());
  aligner_.reset();
  message(alignment_->method == "stars" ? StatusEvent::Severity::Info : StatusEvent::Severity::Warning, "aligned",
          alignment_->text);
  return true;
}

std::optional<AttitudePrior> EngineFeeder::attitudePrior() const {
  if (aligner_) return std::nullopt;
  // The rotation error of the predicted directions (starRotationJacobian) from the attitude and
  // installation covariance.
  const Vec3 alpha = engine_->installation();
  AttitudePrior p;
  p.C_n_s = engine_->attitude() * installationDcm(alpha);
  const Eigen::Matrix<double, 3, kNumStates> J = starRotationJacobian(engine_->attitude(), alpha);
  // The covariance may be up to one propagation interval old: doubled for the gate.
  p.P_delta = 2.0 * J * engine_->covariance() * J.transpose();
  return p;
}

void EngineFeeder::searchTimeOffset(const ImuSample& s, bool bridged) {
  std::optional<TimeOffsetFinding> f = offsetSearch_->addImu(s, *engine_, bridged);
  if (!f) return;
  char buf[400];
  // Restart only a state that still rests on its prior: a state the turns had settled that a later
  // turn excludes means the offset changed (a drifting star clock), which no restart mends.
  const double prior = engine_->config().timeOffset.sigma0;
  if (f->excluded && !f->atEdge && f->heldSigma < 0.5 * prior) {
    std::snprintf(buf, sizeof buf,
                  "the star frames of the turn at t = %.1f-%.1f s say the star times are %+.1f ms off the IMU's "
                  "(sigma %.2f ms), but the time-offset state had settled at %+.2f +- %.2f ms: the offset changed "
                  "(a star clock drifting against the IMU's?)",
                  f->turnStart, f->turnEnd, f->best * 1e3, f->sigma * 1e3, f->held * 1e3, f->heldSigma * 1e3);
    message(StatusEvent::Severity::Warning, "time_offset_changed", buf);
  } else if (f->excluded && !f->atEdge) {
    const double sigma = std::max(3.0 * f->sigma, offsetSearch_->options().minResetSigma);
    engine_->resetTimeOffset(f->best, sigma);
    f->reset = true;
    std::snprintf(buf, sizeof buf,
                  "the star frames of the turn at t = %.1f-%.1f s say the star times are %+.1f ms off the IMU's "
                  "(sigma %.2f ms), not the %+.1f +- %.1f ms the time-offset state held (chi-square %.0f): the state "
                  "restarts at %+.1f +- %.1f ms",
                  f->turnStart, f->turnEnd, f->best * 1e3, f->sigma * 1e3, f->held * 1e3, f->heldSigma * 1e3, f->chi2,
                  f->best * 1e3, sigma * 1e3);
    message(StatusEvent::Severity::Warning, "time_offset_found", buf);
  } else if (f->excluded) {
    std::snprintf(buf, sizeof buf,
                  "the star frames of the turn at t = %.1f-%.1f s fit best with star times %+.0f ms off the IMU's, the "
                  "end of the range searched (+-%.0f ms): the offset may lie beyond it",
                  f->turnStart, f->turnEnd, f->best * 1e3, offsetSearch_->options().maxOffset * 1e3);
    message(StatusEvent::Severity::Warning, "time_offset_out_of_range", buf);
  }
  offsetFindings_.push_back(*f);
}

void EngineFeeder::onImuBlock(const ImuSample* s, std::size_t n) {
  if (n == 0) return;
  if (aligner_ || bridgedTime_ > 0 || offsetSearch_) {
    for (std::size_t i = 0; i < n; ++i) onEvent(Event(ImuEvent{s[i], 0}));
    return;
  }
  lastT_ = s[n - 1].t;
  engine_->addImuBlock(s, n);
}

void EngineFeeder::onImuPair(const ImuEvent& a, const ImuEvent& b) {
  if (aligner_ || a.flags != 0 || b.flags != 0 || bridgedTime_ > 0 || offsetSearch_) {
    onEvent(Event(a));
    onEvent(Event(b));
    return;
  }
  lastT_ = b.sample.t;
  engine_->addImuPair(a.sample, b.sample);
}

void EngineFeeder::onEvent(const Event& ev) {
  if (const auto* im = std::get_if<ImuEvent>(&ev)) lastT_ = im->sample.t;  // messages carry the data's time
  if (const auto* st = std::get_if<StarEvent>(&ev)) {
    tookStars_ = false;
    // A frame that came with no star at all (a line of '-' in a star log, an empty list): counted
    // as the simulator counts its empty frames (summary counters.empty_star_frames).
    if (st->frame.stars.empty() && st->spots.empty() && !st->frame.attitude) ++emptyStarFrames_;
  }
  if (aligner_ && aligning(ev)) return;
  aligningRate_.reset();
  if (const auto* im = std::get_if<ImuEvent>(&ev)) {
    if (im->flags & imu_flag::kBridged) {
      bridgedTime_ += im->sample.dt;
      bridgedAngle_ += im->rateSigma * im->sample.dt;
      ++bridged_;
    } else {
      inflateForGap();
    }
    engine_->addImu(im->sample);
    if (offsetSearch_) searchTimeOffset(im->sample, (im->flags & imu_flag::kBridged) != 0);
  } else if (const auto* st = std::get_if<StarEvent>(&ev)) {
    inflateForGap();
    lastInfos_ = &engine_->addStars(st->frame);
    if (offsetSearch_) offsetSearch_->addStars(st->frame);
    tookStars_ = true;
  } else if (const auto* v = std::get_if<VelocityEvent>(&ev)) {
    inflateForGap();
    engine_->addVelocityReference(v->v_ref, v->sigma);
  } else if (const auto* s = std::get_if<StatusEvent>(&ev)) {
    if (log_) log_->add(*s);
  }
}

RunResult EngineFeeder::result() const {
  RunResult r;
  r.scenario = sc_;
  r.seed = seed_;
  const Estimate e = engine_->estimate();
  r.endTime = e.t;
  r.finalEst = e.x;
  r.finalSigma = e.sigma;
  r.layout = e.layout;
  r.imuEstimate = e.imu;
  r.finalEstExtra = e.xExtra;
  r.finalSigmaExtra = e.sigmaExtra;
  r.finalTruthExtra = truthExtra(e.layout, nullptr);
  if (e.layout.extras() > 0) r.finalCovariance = engine_->fullCovariance();  // for the correlations
  r.counters = engine_->counters();
  r.emptyStarFrames = emptyStarFrames_;
  r.alignment = alignment_;
  r.alignmentStars = alignmentStars_;
  if (e.hasTimeOffset) {
    TimeOffsetReport t;
    t.estimate = e.timeOffset;
    t.sigma = e.timeOffsetSigma;
    t.prior = engine_->config().timeOffset.sigma0;
    t.maxOffset = offsetSearch_ ? offsetSearch_->options().maxOffset : 0.0;
    t.findings = offsetFindings_;
    r.timeOffset = std::move(t);
  }
  return r;
}

}  // namespace starcal::live
