// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file engine.h
/// The calibration engine: a push API in the spirit of KF-GINS' GIEngine. Feed IMU samples,
/// star frames and velocity references in time order; read the state and covariance at any
/// time. It does not own a loop, a clock or a thread; the caller (simulation, replay or live
/// link) drives it. Memory does not grow with time.
#include <cstdint>
#include <optional>
#include <vector>

#include "filter.h"
#include "imu_model.h"
#include "mechanization.h"
#include "tracker_updates.h"

namespace starcal {

/// One IMU sample: increments over (t - dt, t].
struct ImuSample {
  double t = 0.0;              ///< s, end of the integration interval
  double dt = 0.01;            ///< s
  Vec3 dtheta = Vec3::Zero();  ///< rad, in m
  Vec3 dvel = Vec3::Zero();    ///< m/s, in m
};

/// One identified star of a star frame.
struct StarMeasurement {
  std::int64_t id = 0;       ///< catalogue id or simulated star number
  Vec3 r_s = Vec3::UnitZ();  ///< measured unit vector in s
  Vec3 r_n = Vec3::UnitZ();  ///< reference direction in n at the frame time (from the sky model)
  double sigmaX = 0.0;       ///< 1-sigma about the cross axes, rad
  double sigmaY = 0.0;
};

/// The attitude of a tracker that outputs attitude (protocol STAR_ATTITUDE), brought to n.
struct AttitudeMeasurement {
  Mat3 C_n_s = Mat3::Identity();  ///< measured attitude of s in n at the frame time
  /// Covariance of the error rotation e in s, rad^2: C_s_n(measured) = Exp([e x]) C_s_n(true).
  Mat3 cov = Mat3::Identity() * 1e-10;
  int stars = 0;  ///< stars in the tracker's solution (0 = unknown)
};

struct StarFrame {
  double t = 0.0;  ///< s, time of validity (mid-exposure)
  std::vector<StarMeasurement> stars;
  std::optional<AttitudeMeasurement> attitude;  ///< from an attitude-output tracker (then stars is usually empty)
};

/// The optional time-offset state (docs/algorithm.md, "Time offset"): dt = star time minus IMU
/// time, s. A frame stamped t was taken at IMU time t - dt. One of the states beyond the 15
/// (time_offset in the layout), after the IMU model's.
struct TimeOffsetConfig {
  bool enabled = false;
  double sigma0 = 0.05;     ///< s, initial 1-sigma (the estimate starts at 0)
  double randomWalk = 0.0;  ///< s/sqrt(s)
};

struct EngineConfig {
  Site site;
  Mat3 C_n_m0 = Mat3::Identity();  ///< initial attitude estimate (truth perturbed by the misalignment)
  Vec3 v_n0 = Vec3::Zero();
  /// The filter; its layout holds the IMU model's terms (the engine adds the time offset).
  FilterConfig filter;
  double covarianceInterval = 1.0;  ///< s between covariance propagations (flushed before every update)
  TimeOffsetConfig timeOffset;      ///< off: the 15-state filter exactly as without it
};

/// Total-state estimate and its uncertainty over the engine's layout, SI.
struct Estimate {
  double t = 0.0;
  StateLayout layout;  ///< the states of x and sigma
  /// phi and dV: error-state estimate (0 after feedback); eps, nabla, alpha and every state beyond
  /// the 15: totals.
  Eigen::VectorXd x = Eigen::VectorXd::Zero(kNumStates);
  Eigen::VectorXd sigma = Eigen::VectorXd::Zero(kNumStates);  ///< 1-sigma
  bool hasTimeOffset = false;                                 ///< the time-offset state is on
  double timeOffset = 0.0;                                    ///< s, star time minus IMU time
  double timeOffsetSigma = 0.0;                               ///< s
  ImuErrors imu;  ///< the IMU model's estimate (terms outside the layout: zero)
};

struct EngineCounters {
  std::uint64_t imuSamples = 0;
  std::uint64_t starFrames = 0;
  std::uint64_t starsUsed = 0;
  std::uint64_t starsRejected = 0;  ///< by innovation gating
  std::uint64_t velocityUpdates = 0;
  std::uint64_t propagations = 0;
  std::uint64_t attitudesUsed = 0;      ///< attitude measurements (STAR_ATTITUDE) accepted
  std::uint64_t attitudesRejected = 0;  ///< ... rejected by innovation gating
};

class CalibrationEngine {
 public:
  explicit CalibrationEngine(const EngineConfig& cfg);

  /// Mechanizes one sample (compensated by the estimated biases) and accumulates the
  /// covariance propagation.
  void addImu(const ImuSample& s);
  /// Two consecutive samples, a then b: what addImu(a); addImu(b) does, except that the
  /// mechanization takes both in one two-subsample step (Mechanization::update2) and the covariance
  /// sums one step of a.dt + b.dt (docs/algorithm.md, "Sample pairs"). Falls back to the two
  /// addImu calls when a ends a covariance interval (the propagation grid stays that of single
  /// samples) and with the time-offset state on.
  void addImuPair(const ImuSample& a, const ImuSample& b);
  /// Consecutive samples s[0..n): what addImu on each does, except that runs of samples of equal
  /// length whose body rotation stays within kBlockMaxAngle are mechanized as one block
  /// (Mechanization::applyBlock) with one covariance-sum step, and the samples of faster turns two
  /// at a time (addImuPair). A block never straddles a covariance propagation; with the
  /// time-offset state on, the samples go one by one (docs/algorithm.md, "Sample blocks").
  void addImuBlock(const ImuSample* s, std::size_t n);
  /// The body rotation a block may span, rad: its error is third order in it (below 1e-12 rad
  /// and 2e-11 m/s a block at this bound).
  static constexpr double kBlockMaxAngle = 2e-4;
  /// Star update at the current IMU time (the caller feeds a frame once the IMU has reached
  /// its time of validity). Returns one UpdateInfo per star, then one for the frame's attitude
  /// measurement when it has one (dof 3).
  const std::vector<UpdateInfo>& addStars(const StarFrame& f);
  /// Velocity update against a reference (zero on a static base), 1-sigma m/s per axis.
  UpdateInfo addVelocityReference(const Vec3& v_ref, double sigma);

  /// Adds process noise to the covariance at the current engine time time(): P += diag(addedVariance).
  /// For model errors the continuous noise densities do not cover, e.g. an IMU gap bridged by
  /// interpolating the rates (the feeder adds (rate sigma x gap length)^2 to phi).
  ///
  /// Units: the variance of each state in SI squared, in the order of states.h: rad^2 (phi),
  /// (m/s)^2 (dV), (rad/s)^2 (eps), (m/s^2)^2 (nabla), rad^2 (alpha). Entries must be finite and
  /// >= 0 (throws InputError naming the state otherwise).
  ///
  /// Epoch: P is propagated lazily, every EngineConfig::covarianceInterval s of IMU time, from
  /// the IMU steps accumulated since the last propagation. Adding to P while steps are pending
  /// would put the variance at the last propagation epoch and then propagate it through the
  /// pending interval. So the pending propagation is flushed first (one extra propagation,
  /// counted in counters().propagations) and the variance is added at time(); the next
  /// propagation carries it forward as Phi D Phi^T, once. The propagation grid restarts at
  /// time() (as after a star or velocity update).
  void inflateCovariance(const StateVec& addedVariance);
  /// Full form: P += Q (a separate name: Zero() expressions would make an overload ambiguous). Q must be symmetric (to
  /// 1e-12 relative) and positive semi-definite (throws InputError otherwise); same epoch rule as the diagonal form.
  void inflateCovarianceMatrix(const StateMat& addedCovariance);

  double time() const { return t_; }
  Estimate estimate() const;
  /// The states the engine estimates (the filter's layout).
  const StateLayout& layout() const { return filter_.layout(); }
  /// The covariance of the paper's 15 states, and over the whole layout.
  const StateMat& covariance() const { return filter_.P(); }
  StateMatX fullCovariance() const { return filter_.fullP(); }
  /// The IMU model's estimate, as the samples are compensated (zero without IMU-model terms).
  const ImuErrors& imuModel() const { return comp_.errors(); }
  Mat3 attitude() const { return mech_.C_n_m(); }  ///< computed C_n_m (the p frame)
  const Vec3& velocity() const { return mech_.v_n(); }
  const Vec3& gyroBias() const { return eps_; }
  const Vec3& accelBias() const { return nabla_; }
  Vec3 installation() const;  ///< alpha estimate, rad
  const EngineCounters& counters() const { return counters_; }
  const CalibrationFilter& filter() const { return filter_; }
  /// Whether the time-offset state is on, and its fed-back value (s).
  bool hasTimeOffset() const { return offsetAt_ >= 0; }
  double timeOffsetNominal() const { return offsetNominal_; }
  const EngineConfig& config() const { return cfg_; }
  /// The filter's configuration of an engine: cfg.filter with the time offset added to its layout
  /// (the last state) when cfg.timeOffset is on.
  static FilterConfig filterConfigOf(const EngineConfig& cfg);

 private:
  void feedback();
  void flushPropagation();
  /// A sample's increments compensated by the estimated biases and, with IMU-model terms, the
  /// whole model (ImuCompensation); the rate change dw since the last sample (size effect).
  void compensate(const ImuSample& s, Vec3& dtheta, Vec3& dv, Vec3& dw);

  UpdateInfo offsetStarUpdate(const StarMeasurement& m, double frameT);
  UpdateInfo attitudeUpdate(const AttitudeMeasurement& a, double frameT);
  UpdateInfo offsetVelocityUpdate(const Vec3& v_ref, double sigma);
  EngineConfig cfg_;
  Mechanization mech_;
  CalibrationFilter filter_;
  Vec3 eps_ = Vec3::Zero(), nabla_ = Vec3::Zero(), alpha_ = Vec3::Zero();  // nominal (fed back)
  double t_ = 0.0;
  EngineCounters counters_;
  std::vector<UpdateInfo> lastInfo_;
  Mat3 prevC_;
  int offsetAt_ = -1;           // layout index of the time offset (-1: off)
  double offsetNominal_ = 0.0;  // its fed-back value, s
  bool model_ = false;          // IMU-model terms: samples go through comp_ and accumulateModel
  ImuCompensation comp_;
  Vec3 rate_ = Vec3::Zero();  // compensated body rate of the last IMU sample (w_im in m), rad/s
};

}  // namespace starcal
