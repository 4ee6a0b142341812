// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file engine.h
/// The calibration engine: a push API in the spirit of KF-GINS' GIEngine. Feed IMU samples,
/// star frames and velocity references in time order; read the state and covariance at any
/// time. It does not own a loop, a clock or a thread; the caller (simulation, replay or live
/// link) drives it. Memory does not grow with time.
#include <cstdint>
#include <deque>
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
/// time, s. A frame stamped t was taken at IMU time t - dt.
struct TimeOffsetConfig {
  bool enabled = false;
  double sigma0 = 0.05;     ///< s, initial 1-sigma (the estimate starts at 0)
  double randomWalk = 0.0;  ///< s/sqrt(s)
};

struct EngineConfig {
  Site site;
  Mat3 C_n_m0 = Mat3::Identity();  ///< initial attitude estimate (truth perturbed by the misalignment)
  Vec3 v_n0 = Vec3::Zero();
  FilterConfig filter;
  double covarianceInterval = 1.0;  ///< s between covariance propagations (flushed before every update)
  TimeOffsetConfig timeOffset;      ///< off: the 15-state filter exactly as without it
  /// With the IMU model's states (filter.layout): the Kg/Ka estimate the engine starts compensating
  /// the raw samples with (a previous calibration); its states are then the errors left. Zero: none.
  ImuErrors imu0;
};

/// Total-state estimate and its uncertainty, SI.
struct Estimate {
  double t = 0.0;
  StateVec x = StateVec::Zero();  ///< phi and dV: error-state estimate (0 after feedback); eps, nabla, alpha: totals
  StateVec sigma = StateVec::Zero();  ///< 1-sigma
  bool hasTimeOffset = false;         ///< the time-offset state is on
  double timeOffset = 0.0;            ///< s, star time minus IMU time
  double timeOffsetSigma = 0.0;       ///< s
  /// The states beyond the paper's 15 (the scenario's model, states.h): the layout, and their totals
  /// and 1-sigma in layout order from state 15 on (SI; empty with the paper's 15).
  StateLayout layout;
  Eigen::VectorXd xExtra, sigmaExtra;
  ImuErrors imu;  ///< the IMU model's estimate as the samples are compensated (zero: the paper's IMU)
};

struct EngineCounters {
  std::uint64_t imuSamples = 0;
  std::uint64_t starFrames = 0;
  std::uint64_t starsUsed = 0;
  std::uint64_t starsRejected = 0;  ///< by innovation gating
  std::uint64_t velocityUpdates = 0;
  double velocityNisSum = 0.0;  ///< sum of the NIS of the velocity updates (3 dof each): the verdict's test
  /// The velocity updates in consecutive windows of kVelocityNisWindow: how many windows were
  /// complete, the largest NIS sum of one, and the times of its first and last update. A model
  /// error that shows only after a turn (an accelerometer scale error) hides in the run's mean
  /// when zero_velocity.sigma_m_s is pessimistic; a window shows it (docs/verdict.md).
  std::uint64_t velocityNisWindows = 0;
  double velocityNisWindowMax = 0.0, velocityNisWindowMaxStart = 0.0, velocityNisWindowMaxEnd = 0.0;
  std::uint64_t propagations = 0;
  std::uint64_t attitudesUsed = 0;      ///< attitude measurements (STAR_ATTITUDE) accepted
  std::uint64_t attitudesRejected = 0;  ///< ... rejected by innovation gating
};

/// Velocity updates per window of EngineCounters::velocityNisWindow*.
inline constexpr std::uint64_t kVelocityNisWindow = 100;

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
  const StateMat& covariance() const { return filter_.P(); }
  Mat3 attitude() const { return mech_.C_n_m(); }  ///< computed C_n_m (the p frame)
  const Vec3& velocity() const { return mech_.v_n(); }
  const Vec3& gyroBias() const { return eps_; }
  const Vec3& accelBias() const { return nabla_; }
  Vec3 installation() const;  ///< alpha estimate, rad
  const EngineCounters& counters() const { return counters_; }
  const CalibrationFilter& filter() const { return filter_; }
  /// The time-offset augmentation, null when the state is off.
  const TimeOffsetState* timeOffset() const { return offset_ ? &*offset_ : nullptr; }
  /// The states the engine estimates (the filter's layout), and the covariance over all of them.
  const StateLayout& layout() const { return filter_.layout(); }
  StateMatX fullCovariance() const { return filter_.fullP(); }
  /// The IMU model's estimate the samples are compensated with (zero with the paper's 15).
  const ImuErrors& imuModel() const { return comp_.errors(); }
  /// Restarts the time-offset state at `value` with 1-sigma `sigma` (s) and no correlation with
  /// the 15 states: what a search for an offset beyond the state's prior does when it finds one
  /// (live::TimeOffsetSearch). No effect with the state off.
  void resetTimeOffset(double value, double sigma);
  /// With the time-offset state, from the recent IMU samples it keeps (docs/algorithm.md, "Time
  /// offset"; identity and zero without it):
  /// the body rotation from IMU time time() - d to time(), C_m(t-d)_m(t) = product of the
  /// compensated increments in between (the sample at the far end in part, the oldest sample's
  /// rate beyond the samples kept; for d < 0, ahead of the samples, Exp(exposureRate(0) d): the
  /// present rate without the gyro noise of a still base, which over 100 ms is 0.3");
  Mat3 delayRotation(double d) const;
  /// and the body's inertial rate at IMU time time() - d in m at that time, the derivative of the
  /// delay rotation (the time-offset column of a star or attitude update): the Earth's rate seen
  /// from the computed attitude, plus the body's rate relative to n from the sample that holds
  /// that instant, or zero when the base is still there (the mean relative rate of the samples
  /// within 50 ms of it within 5 sigma of the gyro noise). Not the last sample's rate: on a
  /// static base its gyro noise (20 % of the Earth rate in paper-group1) made the offset look
  /// observable without stars in the turns (issue 22).
  Vec3 exposureRate(double d) const;
  const EngineConfig& config() const { return cfg_; }

 private:
  void feedback();
  void flushPropagation();
  Vec3 relativeRateAt(double te) const;  ///< exposureRate's rate relative to n at IMU time te (0: still)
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
  std::optional<TimeOffsetState> offset_;
  /// The whole IMU model (Kg, Ka): the raw samples go through comp_ (ImuCompensation, the
  /// estimate) and the filter's model columns (CalibrationFilter::accumulateModel).
  bool model_ = false;
  ImuCompensation comp_;
  /// A sample through comp_: compensated increments and the rate change since the last sample.
  void compensate(const ImuSample& s, Vec3& dtheta, Vec3& dv, Vec3& dw);
  double vWinSum_ = 0.0, vWinStart_ = 0.0;  // the velocity-update window being filled
  std::uint64_t vWinN_ = 0;
  /// With the time-offset state: the compensated samples of the last kOffsetHistory s (or more
  /// while the offset is larger), their rate relative to n (C_m_n w_in taken out).
  struct OffsetSample {
    double t = 0.0, dt = 0.0;
    Vec3 dtheta = Vec3::Zero();  ///< compensated increment, rad in m
    Vec3 rel = Vec3::Zero();     ///< rate relative to n, rad/s in m
  };
  std::deque<OffsetSample> history_;
  static constexpr double kOffsetHistory = 2.5;  ///< s
  static constexpr double kStillWindow = 0.1;    ///< s: the window of the still-base test
  static constexpr double kStillSigmas = 5.0;
};

}  // namespace starcal
