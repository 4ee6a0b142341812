// SPDX-License-Identifier: GPL-3.0-or-later
#include "simulator.h"

#include <algorithm>
#include <cmath>

#include "sky/catalog_source.h"
#include "sky/pointing.h"
#include "units.h"

namespace starcal {

bool inField(const Vec3& r, double fx, double fy) {
  if (r.z() <= 0.0) return false;
  return std::abs(r.x() / r.z()) <= std::tan(0.5 * fx) && std::abs(r.y() / r.z()) <= std::tan(0.5 * fy);
}

void SyntheticStarSource::observe(double t, const Mat3& C_n_s, const Mat3& C_n_i, Rng& rng, std::vector<SkyStar>& out) {
  out.clear();
  const Mat3 C_s_n = C_n_s.transpose();
  // Keep the stars still in the field and younger than the change interval (in place, in order).
  tracked_.erase(std::remove_if(tracked_.begin(), tracked_.end(),
                                [&](const Tracked& s) {
                                  const Vec3 r_n = C_n_i * s.r_i;
                                  return !(t - s.born < cfg_.changeInterval - 1e-9 &&
                                           inField(C_s_n * r_n, cfg_.fieldX, cfg_.fieldY));
                                }),
                 tracked_.end());
  while (static_cast<int>(tracked_.size()) < cfg_.starsPerFrame) {
    double x, y;
    if (cfg_.mode == StarMode::Boresight) {
      const double rho = cfg_.boresightRadius * std::sqrt(rng.uniform());
      const double th = 2.0 * units::kPi * rng.uniform();
      x = std::tan(rho) * std::cos(th);
      y = std::tan(rho) * std::sin(th);
    } else {
      x = std::tan(0.5 * cfg_.fieldX) * rng.uniform(-1.0, 1.0);
      y = std::tan(0.5 * cfg_.fieldY) * rng.uniform(-1.0, 1.0);
    }
    const Vec3 r_s = Vec3(x, y, 1.0).normalized();
    tracked_.push_back({nextId_++, C_n_i.transpose() * (C_n_s * r_s), t});
  }
  for (const Tracked& s : tracked_) out.push_back({s.id, C_n_i * s.r_i});
}

std::unique_ptr<StarSource> makeStarSource(const Scenario& sc) {
  if (sc.star.mode == StarMode::Catalog) return sky::makeCatalogStarSource(sc);
  return std::make_unique<SyntheticStarSource>(sc.star);
}

Simulator::Simulator(const Scenario& scIn, std::uint64_t seed, std::unique_ptr<StarSource> source)
    : sc_(sky::resolvedPointing(scIn)),
      traj_(sc_.plan),
      rngImu_(Rng::deriveSeed(seed, 1)),
      rngStar_(Rng::deriveSeed(seed, 2)),
      rngVel_(Rng::deriveSeed(seed, 3)),
      source_(std::move(source)) {
  const Scenario& sc = sc_;
  sc_.validate();
  if (!source_) source_ = makeStarSource(sc_);
  dt_ = 1.0 / sc.imu.rateHz;
  nSamples_ = static_cast<std::int64_t>(std::llround(traj_.duration() * sc.imu.rateHz));
  nextStar_ = 1.0 / sc.star.rateHz;
  nextVel_ = sc.zeroVelocityInterval;
  w_ie_n_ = earthRateN(sc.site);
  f_n_ = -gravityN(sc.site);
  C_n_e_ = dcmNE(sc.site);
  A0_ = earthAngleAtEpoch(sc.epochUtc);
  // sigma sqrt(dt) per axis, the factor of each sample's normal (the same product as before).
  arwScale_ = sc.imu.arw * std::sqrt(dt_);
  vrwScale_ = sc.imu.vrw * std::sqrt(dt_);
  colored_ = sc.imu.coloredNoise();
  if (colored_) {
    // Bias instability: a sum of first-order Gauss-Markov processes with correlation times
    // log-spaced over [tauMin, tauMax], 3 per decade, equal variance per unit of ln T (half at
    // the two ends): the sum's PSD is B^2 / (2 pi f) between 1 / (2 pi tauMax) and
    // 1 / (2 pi tauMin), flicker noise, whose Allan deviation is 0.664 B (docs/algorithm.md).
    rngColored_.reseed(Rng::deriveSeed(seed, 4));
    const double t0 = sc.imu.biasInstabilityTauMin, t1 = sc.imu.biasInstabilityTauMax;
    const int n = std::max(2, static_cast<int>(std::ceil(3.0 * std::log10(t1 / t0))) + 1);
    const double du = std::log(t1 / t0) / (n - 1);
    std::vector<double> var(static_cast<std::size_t>(n));
    // Processes faster than two samples are left out: the trapezoid rule below needs T >> dt, and
    // their power lies where the white noise dominates.
    for (int i = 0; i < n; ++i) {
      const double T = t0 * std::pow(t1 / t0, static_cast<double>(i) / (n - 1));
      if (T < 2.0 * dt_) continue;
      gmPhi_.push_back(std::exp(-dt_ / T));
      var[gmPhi_.size() - 1] = du * ((i == 0 || i == n - 1) ? 0.5 : 1.0) / units::kPi;  // per B^2
    }
    for (int c = 0; c < 6; ++c) {
      const double B = c < 3 ? sc.imu.gyroBiasInstability[c] : sc.imu.accelBiasInstability[c - 3];
      const double K = c < 3 ? sc.imu.gyroRrw[c] : sc.imu.accelRrw[c - 3];
      rrwScale_[c] = K * std::sqrt(dt_);
      if (B <= 0) continue;
      for (std::size_t i = 0; i < gmPhi_.size(); ++i) {
        const double sig = B * std::sqrt(var[i]);
        const double phi = gmPhi_[i];
        gmScale_[c].push_back(sig * std::sqrt(1.0 - phi * phi));
        gmState_[c].push_back(sig * rngColored_.normal());  // stationary from the start
        drift_[c] += gmState_[c].back();
      }
    }
  }
  Rng rngTruth(Rng::deriveSeed(seed, 0));
  if (sc.truth == TruthMode::Fixed) {
    truth_.gyroBias = sc.imu.gyroBias;
    truth_.accelBias = sc.imu.accelBias;
    truth_.installation = sc.star.installation;
    truth_.misalignment = sc.misalignment;
  } else {
    auto draw = [&](const Vec3& s) {
      return Vec3(s.x() * rngTruth.normal(), s.y() * rngTruth.normal(), s.z() * rngTruth.normal());
    };
    truth_.gyroBias = draw(sc.imu.gyroBias);
    truth_.accelBias = draw(sc.imu.accelBias);
    truth_.installation = draw(sc.star.installation);
    truth_.misalignment = draw(sc.misalignment);
  }
  // The whole IMU model, after the paper's draws (a paper scenario's truth is drawn as before).
  truth_.imu = sc.imu.errors;
  if (sc.truth == TruthMode::Drawn && sc.imu.errors.any()) {
    auto drawM = [&](Mat3& m, bool lower) {
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < (lower ? i + 1 : 3); ++j) m(i, j) *= rngTruth.normal();
    };
    drawM(truth_.imu.Kg, false);
    drawM(truth_.imu.Ka, true);
    drawM(truth_.imu.Gs, false);
    for (int i = 0; i < 3; ++i) truth_.imu.leverY[i] *= rngTruth.normal();
    for (int i = 0; i < 3; ++i) truth_.imu.leverZ[i] *= rngTruth.normal();
    truth_.imu.skew *= rngTruth.normal();
  }
  imuModel_ = truth_.imu.any();
}

namespace {
/// The integral of [w x]^2 over [a, b] for the body's inertial rate w = w_nm_m + C_m_n w_ie (the
/// accelerometer size effect), 3-point Gauss-Legendre on each motion piece (exact for the pieces'
/// linear rates up to the Earth-rate term).
Mat3 rateSquaredIntegral(const Trajectory& traj, const Vec3& w_ie_n, double a, double b) {
  static const double xg[3] = {-0.7745966692414834, 0.0, 0.7745966692414834};
  static const double wg[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  Mat3 S = Mat3::Zero();
  double t = a;
  for (const MotionPiece& p : traj.pieces()) {
    if (t >= b) break;
    if (p.t1 <= t) continue;
    const double e = std::min(b, p.t1), h = e - t;
    for (int k = 0; k < 3; ++k) {
      const double tk = 0.5 * (t + e) + 0.5 * h * xg[k];
      const Vec3 w = traj.bodyRate(tk) + traj.attitude(tk).transpose() * w_ie_n;
      const Mat3 W = skew(w);
      S += (0.5 * h * wg[k]) * (W * W);
    }
    t = e;
  }
  if (t < b) {  // beyond the plan's ends: at rest
    const Mat3 W = skew(traj.attitude(t).transpose() * w_ie_n);
    S += (b - t) * (W * W);
  }
  return S;
}
}  // namespace

void Simulator::rawSample(double ta, double tb, const Vec3& dthetaTrue, const Vec3& dvTrue, ImuSample& s) const {
  // The accelerometers' interval lags the gyros' by the time skew: their increment is over
  // (ta - tau, tb - tau] (before t = 0 the IMU rests at the initial attitude, after the end at the last).
  const ImuErrors& e = truth_.imu;
  Vec3 dvA = dvTrue;
  const double a = ta - e.skew, b = tb - e.skew;
  if (e.skew != 0.0) {
    Mat3 M;
    Vec3 rot;
    const double a0 = std::max(a, 0.0);
    traj_.integrate(a0, std::max(b, a0), M, rot);
    if (a < 0.0) M += (std::min(b, 0.0) - a) * traj_.attitude(0.0).transpose();
    dvA = M * f_n_;
  }
  Vec3 dw = Vec3::Zero();
  Mat3 W2 = Mat3::Zero();
  if (!e.leverY.isZero(0.0) || !e.leverZ.isZero(0.0)) {
    auto rate = [&](double t) { return Vec3(traj_.bodyRate(t) + traj_.attitude(t).transpose() * w_ie_n_); };
    dw = rate(b) - rate(a);  // right-continuous: a rate step at b belongs to this sample
    W2 = rateSquaredIntegral(traj_, w_ie_n_, a, b);
  }
  s.dtheta = rawGyro(e, dthetaTrue, dvTrue);
  s.dvel = rawAccel(e, dvA, dw, W2);
}

void Simulator::appendMotion(const std::vector<MotionPiece>& pieces) {
  for (const MotionPiece& p : pieces) traj_.append(p);
  nSamples_ = static_cast<std::int64_t>(std::floor(traj_.duration() * sc_.imu.rateHz + 1e-6));
}

Mat3 Simulator::C_n_i(double t) const { return C_n_e_ * dcmEI(A0_ + wgs84::kWie * t); }

bool Simulator::next(ImuSample& s) {
  if (k_ >= nSamples_) return false;
  const double ta = static_cast<double>(k_) * dt_;
  ++k_;
  t_ = static_cast<double>(k_) * dt_;
  s.t = t_;
  s.dt = dt_;
  // A sample inside a hold: M = h C0^T and no rotation, so the increments are h C0^T w_ie and
  // h C0^T f with those two vectors taken once per hold (the general path below multiplies M).
  const auto& pieces = traj_.pieces();
  while (holdPiece_ < pieces.size() && ta >= pieces[holdPiece_].t1) ++holdPiece_;
  const MotionPiece* hp = holdPiece_ < pieces.size() ? &pieces[holdPiece_] : nullptr;
  if (hp && hp->rate0 == 0.0 && hp->accel == 0.0 && ta >= hp->t0 && t_ <= hp->t1) {
    if (holdCached_ != holdPiece_) {
      holdCached_ = holdPiece_;
      holdW_ = hp->C0.transpose() * w_ie_n_;
      holdF_ = hp->C0.transpose() * f_n_;
    }
    const double h = t_ - ta;
    if (imuModel_) {
      rawSample(ta, t_, h * holdW_, h * holdF_, s);
      s.dtheta += truth_.gyroBias * dt_;
      s.dvel += truth_.accelBias * dt_;
    } else {
      s.dtheta = h * holdW_ + truth_.gyroBias * dt_;
      s.dvel = h * holdF_ + truth_.accelBias * dt_;
    }
  } else {
    Mat3 M;
    Vec3 rot;
    traj_.integrate(ta, t_, M, rot);
    if (imuModel_) {
      rawSample(ta, t_, rot + M * w_ie_n_, M * f_n_, s);
      s.dtheta += truth_.gyroBias * dt_;
      s.dvel += truth_.accelBias * dt_;
    } else {
      s.dtheta = rot + M * w_ie_n_ + truth_.gyroBias * dt_;
      s.dvel = M * f_n_ + truth_.accelBias * dt_;
    }
  }
  // Noise in the draw order of one gyro and one accelerometer axis at a time; axes without
  // noise draw nothing.
  for (int i = 0; i < 3; ++i) {
    if (arwScale_[i] > 0) s.dtheta[i] += arwScale_[i] * rngImu_.normal();
    if (vrwScale_[i] > 0) s.dvel[i] += vrwScale_[i] * rngImu_.normal();
  }
  if (colored_) addColoredNoise(s);
  starDue_ = t_ >= nextStar_ - 0.5 * dt_;
  if (starDue_) nextStar_ += 1.0 / sc_.star.rateHz;
  velDue_ = t_ >= nextVel_ - 0.5 * dt_;
  if (velDue_) nextVel_ += sc_.zeroVelocityInterval;
  return true;
}

void Simulator::addColoredNoise(ImuSample& s) {
  // Each channel's drift b(t) integrated over the sample by the trapezoid rule (the processes
  // change little within a sample: their correlation times are >> dt).
  for (int c = 0; c < 6; ++c) {
    const double before = drift_[c];
    double now = 0.0;
    std::vector<double>& x = gmState_[c];
    const std::vector<double>& q = gmScale_[c];
    for (std::size_t i = 0; i < x.size(); ++i) {
      x[i] = gmPhi_[i] * x[i] + q[i] * rngColored_.normal();
      now += x[i];
    }
    if (rrwScale_[c] > 0) rrwState_[c] += rrwScale_[c] * rngColored_.normal();
    now += rrwState_[c];
    drift_[c] = now;
    const double inc = 0.5 * (before + now) * dt_;
    if (c < 3)
      s.dtheta[c] += inc;
    else
      s.dvel[c - 3] += inc;
  }
}

Vec3 Simulator::gyroBiasNow() const {
  if (!colored_) return truth_.gyroBias;
  return truth_.gyroBias + Vec3(drift_[0], drift_[1], drift_[2]);
}

Vec3 Simulator::accelBiasNow() const {
  if (!colored_) return truth_.accelBias;
  return truth_.accelBias + Vec3(drift_[3], drift_[4], drift_[5]);
}

StarFrame Simulator::starFrame() {
  StarFrame f;
  f.t = t_;
  const Mat3 C_n_m = traj_.attitude(t_);
  const Mat3 C_m_s = installationDcm(truth_.installation);
  const Mat3 C_n_s = C_n_m * C_m_s;
  source_->observe(t_, C_n_s, C_n_i(t_), rngStar_, sky_);
  const Mat3 C_s_n = C_n_s.transpose();
  const double sx = sc_.star.noiseX, sy = sc_.star.noiseY;
  for (const SkyStar& s : sky_) {
    const Vec3 r = C_s_n * s.r_n;
    if (!inField(r, sc_.star.fieldX, sc_.star.fieldY)) continue;
    const Eigen::Matrix<double, 2, 3> E = tangentBasis(r);  // the filter's sigma_x, sigma_y axes
    StarMeasurement m;
    m.id = s.id;
    // The draw order of main before the basis had one home (GCC evaluated the e2 term first).
    const double ny = sy * rngStar_.normal();
    const double nx = sx * rngStar_.normal();
    m.r_s = (r + nx * E.row(0).transpose() + ny * E.row(1).transpose()).normalized();
    m.r_n = s.r_n;
    m.sigmaX = sx;
    m.sigmaY = sy;
    f.stars.push_back(m);
  }
  if (f.stars.empty()) ++emptyStarFrames_;
  return f;
}

Vec3 Simulator::velocityReference() {
  const double s = sc_.zeroVelocitySigma;
  return Vec3(s * rngVel_.normal(), s * rngVel_.normal(), s * rngVel_.normal());
}

StateVec initialSigma(const Scenario& sc) {
  using namespace units;
  auto floorAbs = [](const Vec3& v, double lo) { return v.cwiseAbs().cwiseMax(lo); };
  const FilterTuning& t = sc.filter;
  StateVec s;
  s.segment<3>(kPhi) = t.p0Phi ? *t.p0Phi : floorAbs(sc.misalignment, 1.0 * kArcsec);
  s.segment<3>(kDv) = t.p0Dv ? *t.p0Dv : Vec3::Constant(1e-3);
  s.segment<3>(kEps) = t.p0Eps ? *t.p0Eps : floorAbs(sc.imu.gyroBias, 1e-3 * kDegPerHour);
  s.segment<3>(kNabla) = t.p0Nabla ? *t.p0Nabla : floorAbs(sc.imu.accelBias, 1.0 * kMicroG);
  s.segment<3>(kAlpha) = t.p0Alpha ? *t.p0Alpha : floorAbs(sc.star.installation, 1.0 * kArcsec);
  return s;
}

StateLayout stateLayoutFor(const Scenario& sc, bool timeOffset) {
  return StateLayout(sc.model.terms() | (timeOffset ? model_term::kTimeOffset : 0u));
}

Eigen::VectorXd initialSigmaExtra(const Scenario& sc, const StateLayout& layout) {
  const FilterTuning& t = sc.filter;
  Eigen::VectorXd s(layout.extras());
  // The stated error's magnitude (floored at a hundredth of the typical value), or the typical
  // value of the state (states.h, StateInfo::sigma0) where none is stated.
  ImuErrors stated = sc.imu.errors;
  forEachImuState(layout, stated, [&](int i, double& v) {
    const double typical = layout.info(i).sigma0;
    s[i - kNumStates] = v != 0.0 ? std::max(std::abs(v), 0.01 * typical) : typical;
  });
  if (layout.kg() >= 0) {
    // filter.p0.*: Kg_xx Kg_yy Kg_zz; Kg_xy Kg_xz Kg_yx Kg_yz Kg_zx Kg_zy; Ka_xx Ka_yy Ka_zz; Ka_yx Ka_zx Ka_zy.
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        double& v = s[layout.kg() - kNumStates + 3 * i + j];
        if (i == j && t.p0GyroScale) v = (*t.p0GyroScale)[i];
        if (i != j && t.p0GyroMisalignment) v = (*t.p0GyroMisalignment)[2 * i + (j < i ? j : j - 1)];
      }
    int k = 0;  // Ka: xx yx yy zx zy zz (lower triangle, row by row)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j <= i; ++j, ++k) {
        double& v = s[layout.ka() - kNumStates + k];
        if (i == j && t.p0AccelScale) v = (*t.p0AccelScale)[i];
        if (i != j && t.p0AccelMisalignment) v = (*t.p0AccelMisalignment)[i == 1 ? 0 : j + 1];
      }
  }
  if (layout.timeOffset() >= 0) s[layout.timeOffset() - kNumStates] = t.timeOffsetSigma;
  return s;
}

EngineConfig engineConfigFor(const Scenario& sc, const Mat3& C_n_m0) {
  EngineConfig c;
  c.site = sc.site;
  c.C_n_m0 = C_n_m0;
  c.v_n0 = Vec3::Zero();
  c.covarianceInterval = sc.filter.covarianceInterval;
  FilterConfig& f = c.filter;
  f.model = sc.filter.model;
  f.paperPrintedM1Sign = sc.filter.paperPrintedM1Sign;
  f.gateChi2 = sc.filter.gateChi2;
  const FilterTuning& t = sc.filter;
  f.p0Sigma = initialSigma(sc);
  f.arw = t.arw ? *t.arw : sc.imu.arw;
  f.vrw = t.vrw ? *t.vrw : sc.imu.vrw;
  c.timeOffset.enabled = t.timeOffsetState.value_or(false);
  c.timeOffset.sigma0 = t.timeOffsetSigma;
  f.layout = StateLayout(sc.model.terms());  // the engine adds the time offset (timeOffset)
  f.p0SigmaExtra = initialSigmaExtra(sc, f.layout);
  return c;
}

AlignmentPriors alignmentPriors(const Scenario& sc) {
  const EngineConfig c = engineConfigFor(sc, Mat3::Identity());
  AlignmentPriors p;
  p.sigma0 = c.filter.p0Sigma;
  p.alpha0 = Vec3::Zero();
  p.sigmaAlpha = p.sigma0.segment<3>(kAlpha);
  p.sigmaNabla = p.sigma0.segment<3>(kNabla);
  p.sigmaEps = p.sigma0.segment<3>(kEps);
  p.arw = c.filter.arw;
  p.vrw = c.filter.vrw;
  return p;
}

EngineConfig engineConfigFor(const Scenario& sc, const AlignmentResult& a) {
  EngineConfig c = engineConfigFor(sc, a.C_n_m);
  c.filter.p0 = a.P0;
  c.filter.p0Sigma = a.P0.diagonal().cwiseSqrt();
  return c;
}

EngineConfig Simulator::engineConfig() const {
  // The paper's phi0: the true initial attitude perturbed by the stated misalignment.
  return engineConfigFor(sc_, Mat3(rotvecToDcm(-truth_.misalignment) * traj_.attitude(0.0)));
}

}  // namespace starcal
