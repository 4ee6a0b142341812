// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine.h"

#include <cmath>
#include <string>

#include <Eigen/Eigenvalues>

#include "error.h"

namespace starcal {

CalibrationEngine::CalibrationEngine(const EngineConfig& cfg)
    : cfg_(cfg), mech_(cfg.site, cfg.C_n_m0, cfg.v_n0), filter_(cfg.site, cfg.filter), prevC_(mech_.C_n_m()) {}

void CalibrationEngine::addImu(const ImuSample& s) {
  mech_.update(s.dtheta - eps_ * s.dt, s.dvel - nabla_ * s.dt, s.dt);
  // Mid-step attitude for the covariance sums (average of the two ends, orthogonal to 2nd order).
  const Mat3 C1 = mech_.C_n_m();
  const Mat3 Cmid = 0.5 * (prevC_ + C1);
  prevC_ = C1;
  filter_.accumulate(Cmid, mech_.f_n(), mech_.v_n(), s.dt);
  t_ = s.t;
  ++counters_.imuSamples;
  if (filter_.pending() >= cfg_.covarianceInterval - 1e-9) {
    filter_.propagate();
    ++counters_.propagations;
  }
}

const std::vector<UpdateInfo>& CalibrationEngine::addStars(const StarFrame& f) {
  lastInfo_.clear();
  flushPropagation();
  ++counters_.starFrames;
  for (const StarMeasurement& m : f.stars) {
    // The installation nominal changes with every accepted star (feedback): take it per star.
    const Vec3 alphaNom = cfg_.filter.model == MeasurementModel::Relinearized ? alpha_ : Vec3::Zero();
    const UpdateInfo info = filter_.updateStar(m.r_s, m.r_n, mech_.C_n_m(), alphaNom, m.sigmaX, m.sigmaY);
    if (info.accepted) {
      ++counters_.starsUsed;
      feedback();
    } else {
      ++counters_.starsRejected;
    }
    lastInfo_.push_back(info);
  }
  return lastInfo_;
}

UpdateInfo CalibrationEngine::addVelocityReference(const Vec3& v_ref, double sigma) {
  flushPropagation();
  const UpdateInfo info = filter_.updateVelocity(mech_.v_n(), v_ref, sigma);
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
}

Vec3 CalibrationEngine::installation() const { return alpha_ + filter_.x().segment<3>(kAlpha); }

Estimate CalibrationEngine::estimate() const {
  Estimate e;
  e.t = t_;
  e.x = filter_.x();
  e.x.segment<3>(kEps) += eps_;
  e.x.segment<3>(kNabla) += nabla_;
  e.x.segment<3>(kAlpha) += alpha_;
  e.sigma = filter_.P().diagonal().cwiseMax(0.0).cwiseSqrt();
  return e;
}

}  // namespace starcal
