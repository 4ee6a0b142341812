// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file simulator.h
/// Simulation of a static-base calibration session: the true motion from the plan, exact
/// IMU increments with the sensor error model, star frames from a star source, and the
/// zero-velocity reference. Seeded and reproducible: the truth draws, the IMU noise, the stars
/// and the velocity reference use independent streams derived from one seed.
#include <array>
#include <memory>
#include <vector>

#include "alignment.h"
#include "engine.h"
#include "random.h"
#include "scenario.h"
#include "star_source.h"

namespace starcal {

/// The paper's synthetic stars: a random direction inside the field (uniform on the tangent
/// plane, or within a radius of the boresight), then fixed in inertial space; a new star every
/// changeInterval seconds and whenever a star leaves the field.
class SyntheticStarSource : public StarSource {
 public:
  explicit SyntheticStarSource(const StarSensorConfig& cfg) : cfg_(cfg) {}
  void observe(double t, const Mat3& C_n_s, const Mat3& C_n_i, Rng& rng, std::vector<SkyStar>& out) override;
  std::int64_t starsDrawn() const { return nextId_ - 1; }

 private:
  struct Tracked {
    std::int64_t id;
    Vec3 r_i;
    double born;
  };
  StarSensorConfig cfg_;
  std::vector<Tracked> tracked_;
  std::int64_t nextId_ = 1;
};

/// The star source a scenario asks for: the catalogue source (core/sky/catalog_source.h) for
/// StarMode::Catalog, the synthetic one otherwise. Used by Simulator (when given no source) and
/// by analyzeObservability, so every mode works everywhere. Throws InputError for a missing
/// catalogue.
std::unique_ptr<StarSource> makeStarSource(const Scenario& sc);

/// True sensor-frame vector is inside a field of full width fx, height fy (boresight = s-z).
bool inField(const Vec3& r_s, double fieldX, double fieldY);

/// The filter's initial 1-sigma for a scenario (FilterConfig::p0Sigma): the stated P0 where the
/// scenario sets one, else matched to the stated errors (misalignment, biases, installation,
/// each floored: 1", 1 mm/s, 0.001 deg/h, 1 ug, 1").
StateVec initialSigma(const Scenario& sc);

/// The engine configuration for a resolved scenario and an initial attitude estimate, using no
/// truth: P0 from initialSigma, Q from the tuned or stated noise, the gate and the model.
EngineConfig engineConfigFor(const Scenario& sc, const Mat3& C_n_m0);
/// What a coarse alignment assumes of a scenario's errors (core/alignment.h): installation
/// nominal 0 with the P0 sigma of alpha, nabla and eps, and the filter's ARW and VRW.
AlignmentPriors alignmentPriors(const Scenario& sc);
/// The engine configuration after a coarse alignment: attitude and full P0 from it.
EngineConfig engineConfigFor(const Scenario& sc, const AlignmentResult& a);

/// Constant truth of one run.
struct RunTruth {
  Vec3 gyroBias = Vec3::Zero();      ///< rad/s
  Vec3 accelBias = Vec3::Zero();     ///< m/s^2
  Vec3 installation = Vec3::Zero();  ///< alpha, rad
  Vec3 misalignment = Vec3::Zero();  ///< initial phi, rad
  ImuErrors imu;                     ///< the whole IMU model's errors (zero: the paper's IMU)
};

/// The initial 1-sigma of the states beyond the paper's 15 in a layout (SI, layout order from
/// state 15 on): filter.p0.* where the scenario sets it, else the magnitude of the stated error
/// (imu.gyro_scale_ppm, ...; floored), else a typical value of a tactical IMU: 100 ppm for scale
/// factors, 100 arcsec for misalignments, 0.1 deg/h/g, 1 cm, 1 ms; the time offset's
/// filter.time_offset_sigma_ms.
Eigen::VectorXd initialSigmaExtra(const Scenario& sc, const StateLayout& layout);
/// The state layout a scenario's filter estimates: its model and terms, and the time offset when
/// timeOffset is on.
StateLayout stateLayoutFor(const Scenario& sc, bool timeOffset);

class Simulator {
 public:
  /// Resolves the plan's point_at segments against the sky first (sky::resolvePointing), so
  /// scenario() and trajectory() hold rotate_to segments in their place. source: where stars
  /// come from; null = makeStarSource(scenario).
  Simulator(const Scenario& sc, std::uint64_t seed, std::unique_ptr<StarSource> source = nullptr);

  const Scenario& scenario() const { return sc_; }
  const Trajectory& trajectory() const { return traj_; }
  const RunTruth& truth() const { return truth_; }
  double dt() const { return dt_; }
  std::int64_t sampleCount() const { return nSamples_; }
  /// Time of the last sample produced, s.
  double time() const { return t_; }

  /// The next IMU sample; false past the end of the plan.
  bool next(ImuSample& out);
  /// Motion after the plan's end (a simulated table's, simdevice/sim_table.h): the trajectory
  /// grows (Trajectory::append) and the samples run on to its new end.
  void appendMotion(const std::vector<MotionPiece>& pieces);
  /// True attitude C_n_m at the current time.
  Mat3 trueAttitude() const { return traj_.attitude(t_); }
  /// Whether a star frame, or a velocity reference, falls on the current sample.
  bool starFrameDue() const { return starDue_; }
  bool velocityDue() const { return velDue_; }
  /// The star frame at the current time (measured vectors with noise, reference directions).
  StarFrame starFrame();
  /// Star frames so far that carried no star (the field held none: an empty sky, the Sun, the
  /// horizon, a fast turn). The run goes on; the filter just propagates.
  std::uint64_t emptyStarFrames() const { return emptyStarFrames_; }
  /// The star source in use.
  StarSource& starSource() { return *source_; }
  /// The true gyro and accelerometer bias now: the constant of truth() plus, when the scenario
  /// simulates bias instability or rate random walk (ImuConfig::coloredNoise), their drift.
  Vec3 gyroBiasNow() const;
  Vec3 accelBiasNow() const;
  /// Zero-velocity reference with its simulated noise, m/s.
  Vec3 velocityReference();
  /// Inertial-to-navigation rotation at time t (simple model of eq. (6)).
  Mat3 C_n_i(double t) const;

  /// Engine configuration matched to this scenario and run: initial attitude perturbed by the
  /// misalignment, P0 from the stated errors, Q and R from the simulated noise unless tuned.
  EngineConfig engineConfig() const;

 private:
  /// The raw increments of the sample (ta, tb] from its true ones through the whole IMU model
  /// (truth_.imu): scale factors, misalignments, g-sensitivity, size effect, time skew. Biases
  /// and noise are added by next().
  void rawSample(double ta, double tb, const Vec3& dthetaTrue, const Vec3& dvTrue, ImuSample& s) const;
  Scenario sc_;
  Trajectory traj_;
  RunTruth truth_;
  Rng rngImu_, rngStar_, rngVel_;
  std::unique_ptr<StarSource> source_;
  double dt_;
  std::int64_t nSamples_, k_ = 0;
  double t_ = 0.0;
  double nextStar_, nextVel_;
  bool starDue_ = false, velDue_ = false;
  Vec3 w_ie_n_, f_n_;
  Vec3 arwScale_, vrwScale_;  ///< sigma sqrt(dt) of the IMU noise per axis
  bool imuModel_ = false;     ///< truth_.imu has an error: the samples go through rawGyro/rawAccel
  /// Bias instability and rate random walk (off unless ImuConfig::coloredNoise()): per channel
  /// (gyro x y z, accelerometer x y z) the states of its Gauss-Markov processes and its random
  /// walk, drawn from a stream of their own so that the white noise stays as it was.
  void addColoredNoise(ImuSample& s);
  bool colored_ = false;
  Rng rngColored_;
  std::vector<double> gmPhi_;                   ///< exp(-dt / T_i) per process
  std::array<std::vector<double>, 6> gmScale_;  ///< sqrt(1 - phi_i^2) sigma_i per channel and process
  std::array<std::vector<double>, 6> gmState_;  ///< the processes' values, rad/s or m/s^2
  std::array<double, 6> rrwScale_{}, rrwState_{}, drift_{};
  // The hold the samples are in: its piece index and C0^T w_ie, C0^T f (taken once per hold).
  std::size_t holdPiece_ = 0, holdCached_ = static_cast<std::size_t>(-1);
  Vec3 holdW_, holdF_;
  Mat3 C_n_e_;
  double A0_;
  std::vector<SkyStar> sky_;
  std::uint64_t emptyStarFrames_ = 0;
};

}  // namespace starcal
