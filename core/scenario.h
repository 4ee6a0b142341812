// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file scenario.h
/// A calibration scenario: site, epoch, IMU errors, star sensor, initial misalignment, filter
/// tuning, plan and seed; the versioned JSON format (keys carry their units) and the built-in
/// presets paper-group1 ... paper-group6 (Table 1 and Section 3 of Xu et al. 2022).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "earth.h"
#include "filter.h"
#include "imu_model.h"
#include "plan.h"
#include "table/table_config.h"
#include "units.h"

namespace starcal {

namespace opt {
template <class S>
class Schema;
}

/// How the constant errors of a run are chosen.
enum class TruthMode {
  Fixed,  ///< exactly the stated values (gyro and accelerometer bias, misalignment, installation error)
  Drawn,  ///< drawn per run from N(0, stated value^2), axis by axis
};

struct ImuConfig {
  double rateHz = 100.0;
  Vec3 gyroBias = Vec3::Zero();   ///< rad/s
  Vec3 arw = Vec3::Zero();        ///< rad/sqrt(s)
  Vec3 accelBias = Vec3::Zero();  ///< m/s^2
  Vec3 vrw = Vec3::Zero();        ///< m/s/sqrt(s)
  /// The whole IMU model's errors (core/imu_model.h): the simulator's truth (fixed, or drawn per run
  /// like the biases) and the prior magnitude of the filter's Kg, Ka, ... states. Zero: the paper's IMU.
  ImuErrors errors;
  /// Bias instability B of IEEE Std 952 (the flat Allan floor is 0.664 B), simulated as a sum of
  /// first-order Gauss-Markov processes with correlation times from biasInstabilityTauMin to
  /// biasInstabilityTauMax (docs/algorithm.md, "Simulated bias instability and rate random
  /// walk"). Zero: none, and no random numbers drawn for it.
  Vec3 gyroBiasInstability = Vec3::Zero();   ///< rad/s
  Vec3 accelBiasInstability = Vec3::Zero();  ///< m/s^2
  Vec3 gyroRrw = Vec3::Zero();               ///< rate random walk, rad/s/sqrt(s)
  Vec3 accelRrw = Vec3::Zero();              ///< accelerometer bias random walk, m/s^2/sqrt(s)
  double biasInstabilityTauMin = 0.01;       ///< s (processes below 2 samples are left out)
  double biasInstabilityTauMax = 10000.0;    ///< s
  /// Whether any of the four is on (the simulator then draws them from a stream of their own).
  bool coloredNoise() const {
    auto on = [](const Vec3& v) { return (v.array() != 0.0).any(); };
    return on(gyroBiasInstability) || on(accelBiasInstability) || on(gyroRrw) || on(accelRrw);
  }
};

/// Which states the filter estimates (JSON "model" and "model_terms"; docs/algorithm.md, "The whole
/// IMU model"): the paper's 15, or 15 + Kg (9) + Ka (6). The optional terms of states.h (g-sensitivity,
/// size effect, time skew) are not parsed yet.
enum class ImuModel {
  Paper,              ///< "paper": phi, dV, eps, nabla, alpha
  ScaleMisalignment,  ///< "scale_misalignment": + the gyro and accelerometer scale factors and misalignments
};
struct ModelChoice {
  ImuModel model = ImuModel::Paper;
  /// The model_term bits (states.h) of the IMU model (the time offset is the filter's own choice).
  unsigned terms() const;
};

enum class StarMode {
  Synthetic,  ///< random direction in the field, uniform on the tangent plane, then fixed in i
  Boresight,  ///< within boresightRadius of the boresight (the paper's group 3)
  Catalog,    ///< real catalogue stars (see the sky module)
};

struct StarSensorConfig {
  double fieldX = 10.0 * 0.017453292519943295;  ///< full field width about s-x, rad
  double fieldY = 10.0 * 0.017453292519943295;  ///< full field height, rad
  double rateHz = 1.0;
  double changeInterval = 15.0;       ///< s, a new star at least this often
  Vec3 installation = Vec3::Zero();   ///< alpha, rad (eq. (1))
  double noiseX = 0.0, noiseY = 0.0;  ///< 1-sigma about the cross axes, rad
  StarMode mode = StarMode::Synthetic;
  double boresightRadius = 0.0;  ///< rad (Boresight mode)
  int starsPerFrame = 1;
  std::string catalog;          ///< catalogue file, or kBundledCatalog / empty (Catalog mode, point_at)
  double magnitudeLimit = 6.5;  ///< faintest V the sensor detects (Catalog mode)
};

/// Where the catalogue of StarMode::Catalog (and of point_at segments) comes from. The value
/// kBundledCatalog (or an empty string) means the V <= 6.5 catalogue bundled with StarCal,
/// found by sky::resolveCatalogPath (core/sky/catalog_source.h) from any build or install.
inline constexpr const char* kBundledCatalog = "bundled";

/// The real sky of StarMode::Catalog: visibility limits, weather for refraction, Earth
/// orientation, and how often the cached ERFA context is refreshed. Angles in rad.
struct SkyConfig {
  double elevationMask = 10.0 * 0.017453292519943295;  ///< rad, minimum observed elevation
  double sunExclusion = 30.0 * 0.017453292519943295;   ///< rad, minimum star-Sun angle
  double moonExclusion = 10.0 * 0.017453292519943295;  ///< rad, minimum star-Moon angle
  std::optional<double> sunMaxElevation;               ///< rad; unset = the sensor sees by day
  double pressureHpa = 0.0;                            ///< hPa; 0 = no refraction
  double temperatureC = 15.0;                          ///< deg C
  double humidity = 0.5;                               ///< 0..1
  double wavelengthUm = 0.55;                          ///< micrometres
  double ut1MinusUtc = 0.0;                            ///< s (ignored when eopFile is set)
  double polarX = 0.0, polarY = 0.0;                   ///< rad (ignored when eopFile is set)
  std::string eopFile;                                 ///< IERS finals2000A file; empty = the values above
  double refreshInterval = 5.0;  ///< s of simulated time between full ERFA contexts (eraApco13); <= 45 s
};

struct FilterTuning {
  MeasurementModel model = MeasurementModel::Relinearized;
  bool paperPrintedM1Sign = false;
  // 1-sigma of P0; unset = matched to the truth configuration.
  std::optional<Vec3> p0Phi, p0Dv, p0Eps, p0Nabla, p0Alpha;
  std::optional<Vec3> arw, vrw;     ///< Q; unset = the simulated IMU noise
  std::optional<double> starNoise;  ///< R, 1-sigma rad; unset = the simulated sensor noise
  double covarianceInterval = 1.0;  ///< s
  double gateChi2 = 25.0;           ///< star innovation gate (2 dof); 0 = off
  /// The time-offset state (star time minus IMU time, docs/algorithm.md): JSON
  /// filter.time_offset_state true | false; unset = on for receivers of real data (live, replay,
  /// files: EngineFeeder::receiver) and off for simulations (the paper presets).
  std::optional<bool> timeOffsetState;
  double timeOffsetSigma = 0.05;  ///< s, its initial 1-sigma (JSON filter.time_offset_sigma_ms)
  // 1-sigma of P0 of the whole IMU model's states (SI); unset = the stated errors' magnitude, or a
  // typical value where none is stated (initialSigmaExtra, simulator.h).
  std::optional<Vec3> p0GyroScale, p0AccelScale;                  ///< Kg_xx Kg_yy Kg_zz; Ka_xx Ka_yy Ka_zz
  std::optional<Eigen::Matrix<double, 6, 1>> p0GyroMisalignment;  ///< Kg_xy Kg_xz Kg_yx Kg_yz Kg_zx Kg_zy
  std::optional<Vec3> p0AccelMisalignment;                        ///< Ka_yx Ka_zx Ka_zy
};

/// Where a simulated run's initial attitude comes from (live, replay and file sessions always
/// align from their data).
enum class AlignmentMode {
  Given,     ///< the true attitude perturbed by initial_misalignment_deg (the paper's phi0)
  FromData,  ///< the coarse alignment of core/alignment.h, as for real hardware
};

/// What a star tracker's u_s already contains (scenario "device": {"star_vectors": ...}); the
/// receiver's reference directions, and the simulator's star vectors, contain the same.
enum class StarVectors {
  Observed,     ///< "observed": aberration, light deflection and refraction in (a camera on the ground)
  Astrometric,  ///< "astrometric": the tracker removed aberration on board; refraction in
  Geometric,    ///< "geometric": aberration and refraction removed
};

/// An item calibrated (scenario "items", docs/formats.md): its model and serial number as the
/// certificate names it; "" = not stated (a live device's DEVICE_INFO may name it instead).
struct CalibrationItem {
  std::string model;
  std::string serial;
};

/// How the statement on the tolerance is decided (ILAC-G8:09/2019; docs/verdict.md): JSON
/// verdict.decision_rule.
enum class DecisionRule {
  SimpleAcceptance,  ///< "simple_acceptance": met when U <= the tolerance (shared risk)
  GuardBand,         ///< "guard_band": met when U <= the tolerance minus verdict.guard_band_arcsec
};

/// Standard uncertainties of the inputs the filter takes as exact (scenario "uncertainty"; the
/// uncertainty budget, core/uncertainty_budget.h). SI.
struct InputUncertainties {
  /// rad per axis, each star's catalogue position; unset: 0 for synthetic stars (their directions
  /// are exact), kCatalogPositionArcsec for catalogue stars.
  std::optional<double> catalogPosition;
  static constexpr double kCatalogPositionArcsec = 0.4;  ///< the bundled BSC5: RA to 0.1 s, Dec to 1"
  double timeOffset = 1e-3;  ///< s: star time minus IMU time, when the time-offset state is off
  /// s: the absolute time of the data (their UTC against the sky); unset: the stated accuracy of
  /// the link's TIME_SYNC sources (1 us when they state none), 1 s for a receiver without
  /// TIME_SYNC (its time is the scenario's epoch_utc, set by hand), 1 ms for a simulation.
  std::optional<double> timeReference;
  double refraction = 0.02;                 ///< relative error of the refraction the model applies
  double sensorScale = 20e-6;               ///< relative error of the star sensor's plate scale (focal length)
  double latitude = 1.0 * units::kArcsec;   ///< rad: the site's, with the deflection of the vertical
  double longitude = 1.0 * units::kArcsec;  ///< rad
  double height = 1.0;                      ///< m
  double gravity = 20.0 * units::kMicroG;   ///< m/s^2: local gravity against the normal gravity used
};

struct Scenario {
  std::string name = "custom";
  std::string description;
  Site site;
  std::string epochUtc = "2025-06-15T14:00:00Z";
  std::uint64_t seed = 1;
  TruthMode truth = TruthMode::Fixed;
  ImuConfig imu;
  ModelChoice model;  ///< JSON "model" and "model_terms": the states the filter estimates
  StarSensorConfig star;
  Vec3 misalignment = Vec3::Zero();   ///< initial attitude error phi (E, N, U), rad
  double zeroVelocityInterval = 1.0;  ///< s
  double zeroVelocitySigma = 1e-3;    ///< m/s, reference noise (simulated and assumed)
  FilterTuning filter;
  Plan plan = Plan::paperDefault();
  SkyConfig sky;                                    ///< the real sky (Catalog mode and point_at)
  bool lsqBaseline = false;                         ///< also run the least-squares estimate of alpha (group 6)
  AlignmentMode alignment = AlignmentMode::Given;   ///< JSON "alignment": "given" | "from_data"
  StarVectors starVectors = StarVectors::Observed;  ///< JSON "device": {"star_vectors": ...}
  /// JSON "verdict": {"alpha_tolerance_arcsec": ...}: the operator's tolerance on the result, rad.
  /// alpha has converged when its expanded uncertainty U = 2 sigma (k = 2) is at most this on every
  /// axis; otherwise the verdict is INCONCLUSIVE (tolerance_not_met, docs/verdict.md).
  double alphaTolerance = kDefaultAlphaToleranceArcsec * units::kArcsec;
  static constexpr double kDefaultAlphaToleranceArcsec = 10.0;
  /// JSON "verdict": {"sigma_targets": {"alpha_z": 3, "eps_x": 0.01, ...}}: the requested final
  /// 1-sigma per state (reporting units in JSON, SI here; 0 = no target). The observability
  /// analysis checks the plan against them (plan_too_short) and the verdict (target_not_reached).
  StateVec sigmaTarget = StateVec::Zero();
  /// JSON "verdict": {"decision_rule": ..., "guard_band_arcsec": ...}: how the tolerance is
  /// decided on the budget's U (docs/verdict.md); the guard band in rad.
  DecisionRule decisionRule = DecisionRule::SimpleAcceptance;
  double guardBand = 0.0;
  /// JSON "items": {"imu": {"model", "serial"}, "star_sensor": {...}, "table": {...}}.
  CalibrationItem imuItem, starSensorItem, tableItem;
  /// JSON "uncertainty": the inputs' standard uncertainties for the budget.
  InputUncertainties uncertainty;
  /// JSON "table": the motion table the plan runs on (table/table_config.h, docs/table.md): its axes
  /// and their IMU axes, rate, acceleration, position range, settle time and accuracy. Unset: none
  /// stated (a table run then assumes table::TableConfig::defaults(); design its --table kind).
  std::optional<table::TableConfig> table;

  void validate() const;  ///< throws InputError naming the field
  /// The declaration of every key (core/options.h): key, unit, range, default, description;
  /// validate, fromJson and toJson come from it (the plan has its own format, core/plan.h).
  static const opt::Schema<Scenario>& schema();
  /// The listing of every key with its unit, range, default (paper-group1) and the value here.
  std::string print() const;
  static Scenario fromJson(const nlohmann::json& j, const std::string& where = "scenario",
                           const std::string& baseDir = ".");
  nlohmann::json toJson() const;
  static Scenario load(const std::string& path);
  void save(const std::string& path) const;

  /// Names of the built-in presets, in order.
  static std::vector<std::string> presetNames();
  /// A built-in preset; throws InputError for an unknown name (the message lists the names).
  static Scenario preset(const std::string& name);
  /// One-line description of a preset.
  static std::string presetDescription(const std::string& name);
};

/// Earth rotation angle A of eq. (6) at t = 0 for the scenario epoch (Greenwich apparent
/// sidereal time, ERFA eraGst06a with UT1 = UTC), rad. Throws InputError for a bad epoch.
double earthAngleAtEpoch(const std::string& epochUtc);
/// Parses ISO 8601 UTC (sky::parseUtcIso8601: "2025-06-15T14:00:00Z", "2025-06-15T14:00Z", ...) into a
/// two-part UTC Julian date; throws InputError naming field.
void parseUtc(const std::string& iso, double& jd1, double& jd2, const std::string& field);

}  // namespace starcal
