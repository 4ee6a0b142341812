// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Eigenvalues>

#include "error.h"

namespace starcal {

CalibrationEngine::CalibrationEngine(const EngineConfig& cfg)
    : cfg_(cfg), mech_(cfg.site, cfg.C_n_m0, cfg.v_n0), filter_(cfg.site, cfg.filter), prevC_(mech_.C_n_m()) {
  if (cfg.timeOffset.enabled) {
    offset_.emplace();
    offset_->var = cfg.timeOffset.sigma0 * cfg.timeOffset.sigma0;
    offset_->randomWalk = cfg.timeOffset.randomWalk;
  }
  model_ = filter_.layout().kg() >= 0;
  if (model_) {
    comp_.set(cfg.imu0);
    filter_.setImuInverses(comp_.gyroInverse(), comp_.accelInverse());
  }
  if (filter_.extras() > 0 && offset_)
    throw InputError("model " + filter_.layout().modelName() +
                     ": the time-offset state (filter.time_offset_state) is not supported with the IMU model's "
                     "states yet; set filter.time_offset_state to false");
}

void CalibrationEngine::compensate(const ImuSample& s, Vec3& dtheta, Vec3& dv, Vec3& dw) {
  comp_.apply(s.dtheta, s.dvel, s.dt, eps_, nabla_, dtheta, dv);
  dw = comp_.lastRateChange();
}

void CalibrationEngine::addImu(const ImuSample& s) {
  Vec3 dth = Vec3::Zero(), dv = Vec3::Zero(), dw = Vec3::Zero();
  if (model_) {
    compensate(s, dth, dv, dw);
    mech_.update(dth, dv, s.dt);
  } else {
    mech_.update(s.dtheta - eps_ * s.dt, s.dvel - nabla_ * s.dt, s.dt);
  }
  // Mid-step attitude for the covariance sums (average of the two ends, orthogonal to 2nd order).
  const Mat3 Cmid = 0.5 * (prevC_ + mech_.C_n_m());
  prevC_ = mech_.C_n_m();
  filter_.accumulate(Cmid, mech_.f_n(), mech_.v_n(), s.dt);
  if (model_) filter_.accumulateModel(Cmid, dth, dv, s.dt, dw);
  t_ = s.t;
  ++counters_.imuSamples;
  if (offset_ && s.dt > 0) {
    OffsetSample o;
    o.t = s.t;
    o.dt = s.dt;
    o.dtheta = s.dtheta - eps_ * s.dt;
    o.rel = o.dtheta / s.dt - mech_.C_n_m().transpose() * mech_.w_ie_n();
    history_.push_back(o);
    const double keep = std::max(kOffsetHistory, std::abs(offset_->nominal) + 1.5);
    while (history_.size() > 1 && (history_.front().t < s.t - keep || history_.size() > 400000)) history_.pop_front();
  }
  if (filter_.pending() >= cfg_.covarianceInterval - 1e-9) {
    const double T = filter_.pending();
    filter_.propagate();
    ++counters_.propagations;
    if (offset_) offset_->propagated(filter_.lastPhi(), T);
  }
}

void CalibrationEngine::addImuPair(const ImuSample& a, const ImuSample& b) {
  if (offset_ || filter_.pending() + a.dt >= cfg_.covarianceInterval - 1e-9) {
    addImu(a);
    addImu(b);
    return;
  }
  const double T = a.dt + b.dt;
  Vec3 tha = Vec3::Zero(), dva = Vec3::Zero(), dwa = Vec3::Zero(), thb = Vec3::Zero(), dvb = Vec3::Zero(),
       dwb = Vec3::Zero();
  if (model_) {
    compensate(a, tha, dva, dwa);
    compensate(b, thb, dvb, dwb);
    mech_.update2(tha, dva, thb, dvb, T);
  } else {
    mech_.update2(a.dtheta - eps_ * a.dt, a.dvel - nabla_ * a.dt, b.dtheta - eps_ * b.dt, b.dvel - nabla_ * b.dt, T);
  }
  const Mat3 Cmid = 0.5 * (prevC_ + mech_.C_n_m());
  prevC_ = mech_.C_n_m();
  filter_.accumulate(Cmid, mech_.f_n(), mech_.v_n(), T);
  if (model_) filter_.accumulateModel(Cmid, tha + thb, dva + dvb, T, dwa + dwb);
  t_ = b.t;
  counters_.imuSamples += 2;
  if (filter_.pending() >= cfg_.covarianceInterval - 1e-9) {
    filter_.propagate();
    ++counters_.propagations;
  }
}

void CalibrationEngine::addImuBlock(const ImuSample* s, std::size_t n) {
  if (offset_) {
    for (std::size_t i = 0; i < n; ++i) addImu(s[i]);
    return;
  }
  const double interval = cfg_.covarianceInterval - 1e-9;
  std::size_t i = 0;
  while (i < n) {
    // The longest block from i: equal sample lengths, the rotation bound, and ending with the
    // sample that completes a covariance interval.
    SampleBlock b = mech_.beginBlock(s[i].dt);
    const Vec3 epsDt = eps_ * b.dt, nablaDt = nabla_ * b.dt;
    double pending = filter_.pending();
    std::size_t j = i;
    // With the IMU model: the compensated samples (the compensation keeps the previous sample's
    // rate, so a sample the block refuses is compensated again as the next block's first, from
    // the same previous rate), and their sums for the model's columns.
    const ImuCompensation comp0 = comp_;
    Vec3 sumTh = Vec3::Zero(), sumDv = Vec3::Zero(), sumDw = Vec3::Zero();
    if (model_) {
      while (j < n && s[j].dt == b.dt) {
        const ImuCompensation c = comp_;
        Vec3 th, dv, dw;
        compensate(s[j], th, dv, dw);
        if (!b.add(th, dv, kBlockMaxAngle)) {
          comp_ = c;
          break;
        }
        sumTh += th;
        sumDv += dv;
        sumDw += dw;
        pending += b.dt;
        ++j;
        if (pending >= interval) break;
      }
    } else {
      while (j < n && s[j].dt == b.dt && b.add(s[j].dtheta - epsDt, s[j].dvel - nablaDt, kBlockMaxAngle)) {
        pending += b.dt;
        ++j;
        if (pending >= interval) break;
      }
    }
    if (j - i < 3) {              // a turn (or the end of an interval): pairs and single samples
      if (model_) comp_ = comp0;  // compensated again there
      if (i + 1 < n && s[i + 1].dt == s[i].dt) {
        addImuPair(s[i], s[i + 1]);
        i += 2;
      } else {
        addImu(s[i]);
        ++i;
      }
      continue;
    }
    mech_.applyBlock(b);
    const Mat3 Cmid = 0.5 * (prevC_ + mech_.C_n_m());
    prevC_ = mech_.C_n_m();
    filter_.accumulate(Cmid, mech_.f_n(), mech_.v_n(), b.n * b.dt);
    if (model_) filter_.accumulateModel(Cmid, sumTh, sumDv, b.n * b.dt, sumDw);
    t_ = s[j - 1].t;
    counters_.imuSamples += static_cast<std::uint64_t>(b.n);
    if (filter_.pending() >= interval) {
      filter_.propagate();
      ++counters_.propagations;
    }
    i = j;
  }
}

const std::vector<UpdateInfo>& CalibrationEngine::addStars(const StarFrame& f) {
  lastInfo_.clear();
  flushPropagation();
  ++counters_.starFrames;
  for (const StarMeasurement& m : f.stars) {
    // The installation nominal changes with every accepted star (feedback): take it per star.
    const Vec3 alphaNom = cfg_.filter.model == MeasurementModel::Relinearized ? alpha_ : Vec3::Zero();
    const UpdateInfo info = offset_ ? offsetStarUpdate(m, f.t)
                                    : filter_.updateStar(m.r_s, m.r_n, mech_.C_n_m(), alphaNom, m.sigmaX, m.sigmaY);
    if (info.accepted) {
      ++counters_.starsUsed;
      feedback();
    } else {
      ++counters_.starsRejected;
    }
    lastInfo_.push_back(info);
  }
  if (f.attitude) {
    const UpdateInfo info = attitudeUpdate(*f.attitude, f.t);
    if (info.accepted) {
      ++counters_.attitudesUsed;
      feedback();
    } else {
      ++counters_.attitudesRejected;
    }
    lastInfo_.push_back(info);
  }
  return lastInfo_;
}

UpdateInfo CalibrationEngine::addVelocityReference(const Vec3& v_ref, double sigma) {
  flushPropagation();
  UpdateInfo info = offset_ ? offsetVelocityUpdate(v_ref, sigma) : filter_.updateVelocity(mech_.v_n(), v_ref, sigma);
  if (info.accepted) {
    ++counters_.velocityUpdates;
    counters_.velocityNisSum += info.nis;
    if (vWinN_++ == 0) vWinStart_ = t_;
    vWinSum_ += info.nis;
    if (vWinN_ == kVelocityNisWindow) {
      ++counters_.velocityNisWindows;
      if (!(vWinSum_ <= counters_.velocityNisWindowMax)) {  // NaN too
        counters_.velocityNisWindowMax = vWinSum_;
        counters_.velocityNisWindowMaxStart = vWinStart_;
        counters_.velocityNisWindowMaxEnd = t_;
      }
      vWinSum_ = 0.0;
      vWinN_ = 0;
    }
    feedback();
  }
  return info;
}

void CalibrationEngine::flushPropagation() {
  if (filter_.pending() > 0.0) {
    const double T = filter_.pending();
    filter_.propagate();
    ++counters_.propagations;
    if (offset_) offset_->propagated(filter_.lastPhi(), T);
  }
}

void CalibrationEngine::inflateCovariance(const StateVec& q) {
  for (int i = 0; i < kNumStates; ++i)
    if (!std::isfinite(q[i]) || q[i] < 0.0)
      throw InputError("inflateCovariance: the added variance of " + std::string(kStateNames[i]) +
                       " must be finite and >= 0");
  flushPropagation();
  StateMat P = filter_.P();
  P.diagonal() += q;
  filter_.setP(P);
}

void CalibrationEngine::inflateCovarianceMatrix(const StateMat& Q) {
  if (!Q.allFinite()) throw InputError("inflateCovarianceMatrix: the added covariance must be finite");
  const double scale = Q.cwiseAbs().maxCoeff();
  if ((Q - Q.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale)
    throw InputError("inflateCovarianceMatrix: the added covariance must be symmetric");
  if (scale > 0.0) {
    const Eigen::SelfAdjointEigenSolver<StateMat> es(Q, Eigen::EigenvaluesOnly);
    if (es.eigenvalues().minCoeff() < -1e-12 * scale)
      throw InputError("inflateCovarianceMatrix: the added covariance must be positive semi-definite");
  }
  flushPropagation();
  StateMat P = filter_.P() + Q;
  P = 0.5 * (P + P.transpose()).eval();
  filter_.setP(P);
}

void CalibrationEngine::feedback() {
  const StateVec fb = filter_.takeFeedback();
  mech_.correct(fb.segment<3>(kPhi), fb.segment<3>(kDv));
  prevC_ = mech_.C_n_m();
  eps_ += fb.segment<3>(kEps);
  nabla_ += fb.segment<3>(kNabla);
  alpha_ += fb.segment<3>(kAlpha);
  if (offset_) {
    offset_->nominal += offset_->x;
    offset_->x = 0.0;
  }
  if (!model_) return;
  // The IMU model's states into the compensation (ImuCompensation), and its inverses into the
  // error model's columns.
  const CalibrationFilter::ExtraVec xa = filter_.takeExtraFeedback();
  ImuErrors e = comp_.errors();
  forEachImuState(filter_.layout(), e, [&](int i, double& v) { v += xa[i - kNumStates]; });
  comp_.set(e);
  filter_.setImuInverses(comp_.gyroInverse(), comp_.accelInverse());
}

Vec3 CalibrationEngine::installation() const { return alpha_ + filter_.x().segment<3>(kAlpha); }

void CalibrationEngine::resetTimeOffset(double value, double sigma) {
  if (!offset_) return;
  offset_->nominal = value;
  offset_->x = 0.0;
  offset_->var = sigma * sigma;
  offset_->cross.setZero();
}

Vec3 CalibrationEngine::relativeRateAt(double te) const {
  auto after = [](const OffsetSample& o, double t) { return o.t < t; };
  // The sample whose interval (t - dt, t] holds te (the first or the last beyond them).
  auto k = std::lower_bound(history_.begin(), history_.end(), te, after);
  if (k == history_.end()) --k;
  // Is the base still around te? The mean relative rate of the samples within kStillWindow / 2
  // (the last or first kStillWindow of them beyond the ends) against the gyro noise of that mean
  // (the filter's ARW; a floor for a noise-free IMU).
  const double w0 =
      std::clamp(te - 0.5 * kStillWindow, history_.front().t - history_.front().dt, history_.back().t - kStillWindow);
  Vec3 sum = Vec3::Zero();
  double T = 0.0;
  for (auto it = std::lower_bound(history_.begin(), history_.end(), w0, after);
       it != history_.end() && it->t - it->dt < w0 + kStillWindow; ++it) {
    sum += it->rel * it->dt;
    T += it->dt;
  }
  if (T <= 0.0) return k->rel;
  const Vec3 mean = sum / T;
  for (int i = 0; i < 3; ++i)
    if (std::abs(mean[i]) > kStillSigmas * std::max(cfg_.filter.arw[i], 1e-12) / std::sqrt(T)) return k->rel;
  return Vec3::Zero();
}

Mat3 CalibrationEngine::delayRotation(double d) const {
  if (!offset_ || history_.empty()) return Mat3::Identity();
  if (d <= 0.0) return rotvecToDcm(exposureRate(0.0) * d);  // ahead of the samples: the present rate on
  // C_m(t-d)_m(t) = Exp(dtheta_1) ... Exp(dtheta_N), the earliest first, the earliest in part.
  Mat3 R = Mat3::Identity();
  double left = d;
  for (auto it = history_.rbegin(); it != history_.rend() && left > 0.0; ++it) {
    if (left < it->dt) {
      R = rotvecToDcm(it->dtheta * (left / it->dt)) * R;
      left = 0.0;
    } else {
      R = rotvecToDcm(it->dtheta) * R;
      left -= it->dt;
    }
  }
  if (left > 0.0) R = rotvecToDcm(history_.front().dtheta * (left / history_.front().dt)) * R;
  return R;
}

Vec3 CalibrationEngine::exposureRate(double d) const {
  if (!offset_ || history_.empty()) return Vec3::Zero();
  const Vec3 earth_m = mech_.C_n_m().transpose() * mech_.w_ie_n();
  if (d <= 0.0) return earth_m + relativeRateAt(t_);  // the present rate, also ahead of the samples
  return delayRotation(d) * earth_m + relativeRateAt(t_ - d);
}

Estimate CalibrationEngine::estimate() const {
  Estimate e;
  e.t = t_;
  e.x = filter_.x();
  e.x.segment<3>(kEps) += eps_;
  e.x.segment<3>(kNabla) += nabla_;
  e.x.segment<3>(kAlpha) += alpha_;
  e.sigma = filter_.P().diagonal().cwiseMax(0.0).cwiseSqrt();
  if (offset_) {
    e.hasTimeOffset = true;
    e.timeOffset = offset_->nominal + offset_->x;
    e.timeOffsetSigma = std::sqrt(std::max(0.0, offset_->var));
  }
  e.layout = filter_.layout();
  e.imu = comp_.errors();
  if (filter_.extras() == 0) return e;
  // Totals: the fed-back model plus what is not fed back yet.
  e.xExtra = filter_.xa();
  e.sigmaExtra = filter_.Paa().diagonal().cwiseMax(0.0).cwiseSqrt();
  forEachImuState(e.layout, comp_.errors(), [&](int i, const double& v) { e.xExtra[i - kNumStates] += v; });
  return e;
}

// ---- updates through tracker_updates.h (attitude measurements, the time-offset state) ----

namespace {
using Vec16 = Eigen::Matrix<double, kNumStates + 1, 1>;
}

UpdateInfo CalibrationEngine::offsetVelocityUpdate(const Vec3& v_ref, double sigma) {
  const Vec3 z = mech_.v_n() - v_ref;
  const AugModel<3> model = [&](const Vec16& xi, Eigen::Vector3d& y, Eigen::Matrix<double, 3, kNumStates + 1>& H) {
    H.setZero();
    H.block<3, 3>(0, kDv).setIdentity();
    y = z - xi.segment<3>(kDv);
  };
  return augmentedUpdate<3>(filter_, &*offset_, model, Mat3::Identity() * (sigma * sigma), 0.0, 1);
}

UpdateInfo CalibrationEngine::offsetStarUpdate(const StarMeasurement& m, double frameT) {
  // The star was seen at IMU time frameT - dt: the sensor then pointed Rot(w (t - frameT + dt))
  // back along the body rate w. Predicted with C_n_m Rot(-w d), as filter.starModel takes it.
  // r_n is the star's direction at the frame's stamp; at the engine time the sky has turned by
  // the Earth's rate over t - frameT (dr_n/dt = -w_in x r_n). The body then turned by the
  // increments between the exposure (IMU time frameT - dt) and t: delayRotation(d).
  const bool relin = cfg_.filter.model == MeasurementModel::Relinearized;
  const Vec3 alphaNom = relin ? alpha_ : Vec3::Zero();
  const Mat3 C = mech_.C_n_m();
  const double tau = t_ - frameT;
  const double d0 = tau + offset_->nominal;
  const Vec3 r_n = rotvecToDcm(-mech_.w_ie_n() * tau) * m.r_n;
  Eigen::Matrix<double, 2, 3> E;
  bool haveE = false;
  Eigen::Vector2d zLin = Eigen::Vector2d::Zero();
  Eigen::Matrix<double, 2, kNumStates + 1> HLin;
  const AugModel<2> model = [&](const Vec16& xi, Eigen::Vector2d& y, Eigen::Matrix<double, 2, kNumStates + 1>& H) {
    if (!relin && haveE) {  // the paper's linear form: one fixed linearisation
      H = HLin;
      y = zLin - HLin * xi;
      return;
    }
    const double di = d0 + (relin ? xi[kNumStates] : 0.0);
    const Mat3 Ci = (relin ? rotvecToDcm(xi.segment<3>(kPhi)) * C : C) * delayRotation(di).transpose();
    const Vec3 al = relin ? Vec3(alphaNom + xi.segment<3>(kAlpha)) : alphaNom;
    Vec3 rp;
    Eigen::Matrix<double, 3, kNumStates> H3;
    filter_.starModel(r_n, Ci, al, rp, H3);
    if (!haveE) {
      E = tangentBasis(rp);
      haveE = true;
    }
    Vec3 drdd;
    delayedStar(r_n, Ci, relin ? al : Vec3::Zero(), exposureRate(di), 0.0, &drdd);  // Ci holds the delay
    H.leftCols<kNumStates>() = E * H3;
    H.col(kNumStates) = E * drdd;
    y = E * (m.r_s - rp);
    if (!relin) {
      HLin = H;
      zLin = y;
      y = zLin - HLin * xi;
    }
  };
  Eigen::Matrix2d R = Eigen::Matrix2d::Zero();
  R(0, 0) = m.sigmaX * m.sigmaX;
  R(1, 1) = m.sigmaY * m.sigmaY;
  if (relin) {
    // The second-order term of CalibrationFilter::updateStar, (tr P_theta)^2 / 4, with P_theta the
    // covariance of the sensor-to-sky rotation theta = C_s_m C_m_n phi + G d_alpha + C_s_m w d_dt
    // (as the attitude update): the separate traces of phi and alpha would stay tens of arcseconds
    // until the first turn separates phi_U from alpha_z, and weaken the very stars of the turn
    // that carry the time offset (its sigma came out 6 times its error).
    const StateMat& P = filter_.P();
    const Mat3 C_s_m = installationDcm(alphaNom).transpose();
    Eigen::Matrix<double, 3, kNumStates> A = Eigen::Matrix<double, 3, kNumStates>::Zero();
    A.block<3, 3>(0, kPhi) = C_s_m * delayRotation(d0) * C.transpose();
    A.block<3, 3>(0, kAlpha) = installationRightJacobian(alphaNom);
    const Vec3 ad = C_s_m * exposureRate(d0);
    const double tr =
        (A * P * A.transpose()).trace() + 2.0 * ad.dot(A * offset_->cross) + ad.squaredNorm() * offset_->var;
    R.diagonal().array() += 0.25 * tr * tr;
  }
  return augmentedUpdate<2>(filter_, &*offset_, model, R, cfg_.filter.gateChi2, relin ? 10 : 1);
}

UpdateInfo CalibrationEngine::attitudeUpdate(const AttitudeMeasurement& a, double frameT) {
  // Always relinearised (the model is exact); alpha_ is zero in PaperLinear, where x holds alpha.
  // With the time-offset state: C_n_s is the tracker's attitude at its exposure (IMU time
  // frameT - dt) brought to n at the stamp frameT; predicted C_s_m R(d) C_m_n(t) Rot(-w_in tau)
  // with R(d) = delayRotation(d) and the sky's turn over tau = t - frameT (as for stars).
  const Vec3 alphaNom = cfg_.filter.model == MeasurementModel::Relinearized ? alpha_ : Vec3::Zero();
  const double tau = offset_ ? t_ - frameT : 0.0;
  const Mat3 C = offset_ ? Mat3(rotvecToDcm(mech_.w_ie_n() * tau) * mech_.C_n_m()) : mech_.C_n_m();
  const double d0 = offset_ ? tau + offset_->nominal : 0.0;
  const AugModel<3> model = [&](const Vec16& xi, Eigen::Vector3d& y, Eigen::Matrix<double, 3, kNumStates + 1>& H) {
    const Vec3 al = alphaNom + xi.segment<3>(kAlpha);
    const double di = d0 + (offset_ ? xi[kNumStates] : 0.0);
    const Vec3 dth = offset_ ? dcmToRotvec(delayRotation(di)) : Vec3::Zero();
    Eigen::Matrix<double, 3, kNumStates> H3;
    attitudeModel(a.C_n_s, rotvecToDcm(xi.segment<3>(kPhi)) * C, al, dth, y, H3);
    H.leftCols<kNumStates>() = H3;
    H.col(kNumStates) = offset_ ? Vec3(installationDcm(al).transpose() * exposureRate(di)) : Vec3::Zero();
  };
  Mat3 R = 0.5 * (a.cov + a.cov.transpose());
  {
    // Second-order term as for stars, (tr P_theta)^2 / 4, but with P_theta the covariance of the
    // sensor-to-sky rotation itself, theta = C_s_n phi + G d_alpha (+ C_s_m w d_dt): phi and
    // alpha are nearly opposite before the first turn, and their separate traces would add tens
    // of arcseconds to R for a rotation known to a fraction of one.
    const StateMat& P = filter_.P();
    Eigen::Matrix<double, 3, kNumStates> A = Eigen::Matrix<double, 3, kNumStates>::Zero();
    A.block<3, 3>(0, kPhi) = installationDcm(alphaNom).transpose() * C.transpose();
    A.block<3, 3>(0, kAlpha) = installationRightJacobian(alphaNom);
    double tr = (A * P * A.transpose()).trace();
    if (offset_) {
      const Vec3 ad = installationDcm(alphaNom).transpose() * exposureRate(d0);
      tr += 2.0 * ad.dot(A * offset_->cross) + ad.squaredNorm() * offset_->var;
    }
    R.diagonal().array() += 0.25 * tr * tr;
  }
  flushPropagation();
  return augmentedUpdate<3>(filter_, offset_ ? &*offset_ : nullptr, model, R, cfg_.filter.gateChi2, 10);
}

}  // namespace starcal
