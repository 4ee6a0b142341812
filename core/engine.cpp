// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine.h"

#include <cmath>
#include <string>

#include <Eigen/Eigenvalues>

#include "error.h"

namespace starcal {

FilterConfig CalibrationEngine::filterConfigOf(const EngineConfig& cfg) {
  FilterConfig f = cfg.filter;
  if (!cfg.timeOffset.enabled) return f;
  // The time offset is the last state of the layout (after the IMU model's).
  const int na = f.layout.extras();
  f.layout = StateLayout(f.layout.terms() | model_term::kTimeOffset);
  Eigen::VectorXd s = Eigen::VectorXd::Zero(na + 1), q = Eigen::VectorXd::Zero(na + 1);
  if (f.p0SigmaExtra.size() == na) s.head(na) = f.p0SigmaExtra;
  if (f.randomWalkExtra.size() == na) q.head(na) = f.randomWalkExtra;
  s[na] = cfg.timeOffset.sigma0;
  q[na] = cfg.timeOffset.randomWalk;
  f.p0SigmaExtra = s;
  f.randomWalkExtra = q;
  return f;
}

CalibrationEngine::CalibrationEngine(const EngineConfig& cfg)
    : cfg_(cfg),
      mech_(cfg.site, cfg.C_n_m0, cfg.v_n0),
      filter_(cfg.site, filterConfigOf(cfg)),
      prevC_(mech_.C_n_m()) {
  offsetAt_ = filter_.layout().timeOffset();
  model_ = (filter_.layout().terms() & ~model_term::kTimeOffset) != 0;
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
  if (offsetAt_ >= 0 && s.dt > 0) rate_ = model_ ? Vec3(dth / s.dt) : Vec3(s.dtheta / s.dt - eps_);
  if (filter_.pending() >= cfg_.covarianceInterval - 1e-9) {
    filter_.propagate();
    ++counters_.propagations;
  }
}

void CalibrationEngine::addImuPair(const ImuSample& a, const ImuSample& b) {
  if (offsetAt_ >= 0 || filter_.pending() + a.dt >= cfg_.covarianceInterval - 1e-9) {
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
  if (offsetAt_ >= 0) {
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
    ImuCompensation comp0 = comp_;
    Vec3 sumTh = Vec3::Zero(), sumDv = Vec3::Zero(), sumDw = Vec3::Zero();
    if (model_) {
      while (j < n && s[j].dt == b.dt) {
        ImuCompensation c = comp_;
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
    if (j - i < 3) {  // a turn (or the end of an interval): pairs and single samples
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
    const UpdateInfo info = offsetAt_ >= 0
                                ? offsetStarUpdate(m, f.t)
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
  const UpdateInfo info =
      offsetAt_ >= 0 ? offsetVelocityUpdate(v_ref, sigma) : filter_.updateVelocity(mech_.v_n(), v_ref, sigma);
  if (info.accepted) {
    ++counters_.velocityUpdates;
    feedback();
  }
  return info;
}

void CalibrationEngine::flushPropagation() {
  if (filter_.pending() > 0.0) {
    filter_.propagate();
    ++counters_.propagations;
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
  if (filter_.extras() == 0) return;
  const CalibrationFilter::ExtraVec xa = filter_.takeExtraFeedback();
  const StateLayout& L = filter_.layout();
  auto at = [&](int i) { return xa[i - kNumStates]; };
  if (offsetAt_ >= 0) offsetNominal_ += at(offsetAt_);
  if (!model_) return;
  // The IMU model's states into the compensation (ImuCompensation), and its inverses into the
  // error model's columns.
  ImuErrors e = comp_.errors();
  forEachImuState(L, e, [&](int i, double& v) { v += at(i); });
  comp_.set(e);
  filter_.setImuInverses(comp_.gyroInverse(), comp_.accelInverse());
}

Vec3 CalibrationEngine::installation() const { return alpha_ + filter_.x().segment<3>(kAlpha); }

Estimate CalibrationEngine::estimate() const {
  Estimate e;
  e.t = t_;
  e.layout = filter_.layout();
  const int n = e.layout.size();
  e.x.resize(n);
  e.sigma.resize(n);
  e.x.head<kNumStates>() = filter_.x();
  e.x.segment<3>(kEps) += eps_;
  e.x.segment<3>(kNabla) += nabla_;
  e.x.segment<3>(kAlpha) += alpha_;
  e.sigma.head<kNumStates>() = filter_.P().diagonal().cwiseMax(0.0).cwiseSqrt();
  e.imu = comp_.errors();
  if (n == kNumStates) return e;
  const StateLayout& L = e.layout;
  const int na = filter_.extras();
  e.x.tail(na) = filter_.xa();
  e.sigma.tail(na) = filter_.Paa().diagonal().cwiseMax(0.0).cwiseSqrt();
  // Totals: the fed-back model plus what is not fed back yet.
  forEachImuState(L, comp_.errors(), [&](int i, const double& v) { e.x[i] += v; });
  if (offsetAt_ >= 0) {
    e.x[offsetAt_] += offsetNominal_;
    e.hasTimeOffset = true;
    e.timeOffset = e.x[offsetAt_];
    e.timeOffsetSigma = e.sigma[offsetAt_];
  }
  return e;
}

// ---- updates through tracker_updates.h (attitude measurements, the time-offset state) ----

UpdateInfo CalibrationEngine::offsetVelocityUpdate(const Vec3& v_ref, double sigma) {
  const Vec3 z = mech_.v_n() - v_ref;
  const AugModel<3> model = [&](const StateVecX& xi, Eigen::Vector3d& y, FullRowsH& H) {
    H.setZero();
    H.block<3, 3>(0, kDv).setIdentity();
    y = z - xi.segment<3>(kDv);
  };
  return augmentedUpdate<3>(filter_, model, Mat3::Identity() * (sigma * sigma), 0.0, 1);
}

UpdateInfo CalibrationEngine::offsetStarUpdate(const StarMeasurement& m, double frameT) {
  // The star was seen at IMU time frameT - dt: the sensor then pointed Rot(w (t - frameT + dt))
  // back along the body rate w. Predicted with C_n_m Rot(-w d), as filter.starModel takes it.
  const bool relin = cfg_.filter.model == MeasurementModel::Relinearized;
  const Vec3 alphaNom = relin ? alpha_ : Vec3::Zero();
  const Mat3 C = mech_.C_n_m();
  const int o = offsetAt_;
  const double d0 = (t_ - frameT) + offsetNominal_;
  const Vec3 w = rate_;
  Eigen::Matrix<double, 2, 3> E;
  bool haveE = false;
  Eigen::Vector2d zLin = Eigen::Vector2d::Zero();
  FullRowsH HLin;
  const AugModel<2> model = [&](const StateVecX& xi, Eigen::Vector2d& y, FullRowsH& H) {
    if (!relin && haveE) {  // the paper's linear form: one fixed linearisation
      H = HLin;
      y = zLin - HLin * xi;
      return;
    }
    const double di = d0 + (relin ? xi[o] : 0.0);
    const Mat3 Ci = (relin ? rotvecToDcm(xi.segment<3>(kPhi)) * C : C) * rotvecToDcm(-w * di);
    const Vec3 al = relin ? Vec3(alphaNom + xi.segment<3>(kAlpha)) : alphaNom;
    Vec3 rp;
    Eigen::Matrix<double, 3, kNumStates> H3;
    filter_.starModel(m.r_n, Ci, al, rp, H3);
    if (!haveE) {
      E = tangentBasis(rp);
      haveE = true;
    }
    Vec3 drdd;
    delayedStar(m.r_n, Ci, relin ? al : Vec3::Zero(), w, 0.0, &drdd);  // Ci already holds Rot(-w d)
    H.setZero();
    H.leftCols<kNumStates>() = E * H3;
    H.col(o) = E * drdd;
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
    const StateVec cross = filter_.Pxa().col(o - kNumStates);
    const double var = filter_.Paa()(o - kNumStates, o - kNumStates);
    const Mat3 C_s_m = installationDcm(alphaNom).transpose();
    Eigen::Matrix<double, 3, kNumStates> A = Eigen::Matrix<double, 3, kNumStates>::Zero();
    A.block<3, 3>(0, kPhi) = C_s_m * rotvecToDcm(w * d0) * C.transpose();
    A.block<3, 3>(0, kAlpha) = installationRightJacobian(alphaNom);
    const Vec3 ad = C_s_m * w;
    const double tr = (A * P * A.transpose()).trace() + 2.0 * ad.dot(A * cross) + ad.squaredNorm() * var;
    R.diagonal().array() += 0.25 * tr * tr;
  }
  return augmentedUpdate<2>(filter_, model, R, cfg_.filter.gateChi2, relin ? 10 : 1);
}

UpdateInfo CalibrationEngine::attitudeUpdate(const AttitudeMeasurement& a, double frameT) {
  // Always relinearised (the model is exact); alpha_ is zero in PaperLinear, where x holds alpha.
  const Vec3 alphaNom = cfg_.filter.model == MeasurementModel::Relinearized ? alpha_ : Vec3::Zero();
  const Mat3 C = mech_.C_n_m();
  const int o = offsetAt_;
  const double d0 = o >= 0 ? (t_ - frameT) + offsetNominal_ : 0.0;
  const Vec3 w = rate_;
  const AugModel<3> model = [&](const StateVecX& xi, Eigen::Vector3d& y, FullRowsH& H) {
    const Vec3 al = alphaNom + xi.segment<3>(kAlpha);
    const Vec3 dth = o >= 0 ? Vec3(w * (d0 + xi[o])) : Vec3::Zero();
    Eigen::Matrix<double, 3, kNumStates> H3;
    attitudeModel(a.C_n_s, rotvecToDcm(xi.segment<3>(kPhi)) * C, al, dth, y, H3);
    H.setZero();
    H.leftCols<kNumStates>() = H3;
    if (o >= 0) H.col(o) = installationDcm(al).transpose() * w;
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
    if (o >= 0) {
      const StateVec cross = filter_.Pxa().col(o - kNumStates);
      const double var = filter_.Paa()(o - kNumStates, o - kNumStates);
      const Vec3 ad = installationDcm(alphaNom).transpose() * w;
      tr += 2.0 * ad.dot(A * cross) + ad.squaredNorm() * var;
    }
    R.diagonal().array() += 0.25 * tr * tr;
  }
  flushPropagation();
  return augmentedUpdate<3>(filter_, model, R, cfg_.filter.gateChi2, 10);
}

}  // namespace starcal
