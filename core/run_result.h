// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file run_result.h
/// What a calibration run leaves, whatever its source (a simulation, a recording, a live link, device
/// logs): the history rows and star innovations, the final estimate against the truth when there is
/// one, the counters, the least-squares baseline, and the run summary JSON and time-series CSV.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "alignment.h"
#include "engine.h"
#include "noise/noise_evidence.h"
#include "plan.h"
#include "scenario.h"
#include "time_offset_search.h"

namespace starcal {

struct HistoryRow {
  double t = 0.0;
  StateVec est = StateVec::Zero(), truth = StateVec::Zero(), sigma = StateVec::Zero();
  int segment = 0;
  /// The states beyond the paper's 15 (RunResult::layout, from state 15 on), SI; empty with the
  /// paper's 15. Truth NaN where the source does not know it (a receiver).
  Eigen::VectorXd estExtra, truthExtra, sigmaExtra;
};

struct InnovationRow {
  double t = 0.0;
  std::int64_t star = 0;
  double nis = 0.0;
  int dof = 0;
  bool accepted = false;
  double innovX = 0.0, innovY = 0.0;  ///< rad, tangent-plane components
  Vec3 r_s = Vec3::UnitZ();           ///< measured direction (for the star-field view)

  /// The row of one star update at time t.
  static InnovationRow of(double t, const StarMeasurement& star, const UpdateInfo& info) {
    InnovationRow ir;
    ir.t = t;
    ir.star = star.id;
    ir.nis = info.nis;
    ir.dof = info.dof;
    ir.accepted = info.accepted;
    ir.innovX = info.innovation[0];
    ir.innovY = info.innovation[1];
    ir.r_s = star.r_s;
    return ir;
  }
};

struct LsqResult {
  Vec3 alpha = Vec3::Zero();  ///< rad
  int stars = 0;
};

struct RunResult {
  Scenario scenario;
  std::uint64_t seed = 0;
  bool cancelled = false;
  double endTime = 0.0;
  StateVec finalEst = StateVec::Zero(), finalTruth = StateVec::Zero(), finalSigma = StateVec::Zero();
  /// The states the run estimated (the scenario's model) and the final values of those beyond the
  /// paper's 15 (layout order from state 15 on, SI; empty with the paper's 15), the IMU model's
  /// estimate the samples were compensated with at the end.
  StateLayout layout;
  Eigen::VectorXd finalEstExtra, finalTruthExtra, finalSigmaExtra;
  ImuErrors imuEstimate;
  /// The final covariance over the whole layout (SI); empty with the paper's 15.
  Eigen::MatrixXd finalCovariance;
  std::vector<HistoryRow> history;
  std::vector<InnovationRow> innovations;
  EngineCounters counters;
  std::uint64_t emptyStarFrames = 0;  ///< star frames with no star in the field (Simulator::emptyStarFrames)
  std::optional<LsqResult> lsq;
  std::vector<SegmentSpan> spans;
  /// The coarse alignment the engine started from (none: the given, paper-style phi0).
  std::optional<AlignmentResult> alignment;
  /// The stars of the frames that coarse alignment took before the engine started (those frames
  /// are no updates, so no innovation row holds them): time, id and r_s of each (nis, dof,
  /// innovation zero). The uncertainty budget's twin replays them with the innovations, so that it
  /// aligns from the stars the run aligned from.
  std::vector<InnovationRow> alignmentStars;
  /// With the time-offset state (receivers): its final value and the searches for an offset
  /// beyond its prior (core/time_offset_search.h).
  std::optional<TimeOffsetReport> timeOffset;
  /// What the run's static data show of its noise, for the verdict's noise check (docs/verdict.md).
  std::optional<noise::NoiseEvidence> noise;
};

/// Truth in state layout: phi from the computed and true attitude, dV = v computed (true v = 0).
StateVec truthVector(const Mat3& C_n_m_est, const Mat3& C_n_m_true, const Vec3& v_est, const Vec3& gyroBias,
                     const Vec3& accelBias, const Vec3& alpha);
/// The truth of the states beyond the paper's 15 of a layout (from state 15 on): the IMU model's
/// errors from imu, NaN where unknown (imu null, the time offset).
Eigen::VectorXd truthExtra(const StateLayout& layout, const ImuErrors* imu);

/// Least-squares installation estimate (Wahba's problem, SVD) from pairs of measured sensor
/// vectors r_s and the same stars in m as a given attitude sees them (u = C_m_n r_n).
class InstallationLsq {
 public:
  void add(const Vec3& r_s, const Vec3& u_m, double weight = 1.0);
  bool ready() const { return n_ >= 2; }
  LsqResult solve() const;

 private:
  Mat3 B_ = Mat3::Zero();
  int n_ = 0;
};

/// The compensation model of a run with the whole IMU model: the final Kg, Ka (total estimates), eps,
/// nabla (SI, frame m) and the inverses the raw data are corrected with (docs/formats.md,
/// "IMU calibration"). valid false without Kg/Ka (model "paper").
struct ImuCalibrationModel {
  bool valid = false;
  Mat3 Kg = Mat3::Zero(), Ka = Mat3::Zero();
  Vec3 eps = Vec3::Zero(), nabla = Vec3::Zero();
  Mat3 gyroInverse = Mat3::Identity(), accelInverse = Mat3::Identity();  ///< (I + Kg)^-1, (I + Ka)^-1
};
ImuCalibrationModel imuCalibrationModel(const RunResult& r);
/// The formula written out with its numbers, one line each.
std::vector<std::string> compensationFormulaLines(const ImuCalibrationModel& m);
/// The summary's "imu_calibration" (null without Kg/Ka): "coverage_factor", "frame", "elements" {NAME:
/// {"estimate", "U", "unit"}} of Kg, Ka, eps, nabla, alpha, "Kg", "Kg_U", "Ka", "Ka_U" (SI matrices),
/// "correlation" {"states", "matrix"} of Kg, Ka, eps, nabla, alpha (null without the final
/// covariance) and "compensation" (the formula, the inverses, eps and nabla, "text").
nlohmann::json imuCalibrationJson(const RunResult& r);
/// The same for a terminal: the elements with U, the strong correlations, the formula (empty
/// without Kg/Ka).
std::string imuCalibrationText(const RunResult& r);

/// Summary JSON: {"scenario", "seed", "end_s", "final": {NAME: {"estimate","truth","error","sigma","unit"}},
/// "counters", "lsq"}.
nlohmann::json runSummaryJson(const RunResult& r);
/// {"mode": "given"} or {"mode": "from_data", "method", "t_s", "static_s", "stars", "frames",
/// "attitude_deg" [pitch, roll, heading], "sigma_phi_arcsec" [E, N, U], "text"}.
nlohmann::json alignmentJson(const std::optional<AlignmentResult>& a);
/// Time series CSV: time_s, then per state NAME, NAME_truth, NAME_sigma (reporting units).
std::string timeseriesCsv(const RunResult& r);

}  // namespace starcal
