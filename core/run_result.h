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
#include "plan.h"
#include "scenario.h"

namespace starcal {

/// One row of a run's history: estimate, truth (NaN where unknown) and sigma of every state of the
/// run's layout (RunResult::layout), SI.
struct HistoryRow {
  double t = 0.0;
  Eigen::VectorXd est = Eigen::VectorXd::Zero(kNumStates), truth = Eigen::VectorXd::Zero(kNumStates),
                  sigma = Eigen::VectorXd::Zero(kNumStates);
  int segment = 0;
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
  /// The states of the run (the scenario's model; the time offset for a receiver that estimates it).
  StateLayout layout;
  /// Final estimate, truth (NaN where unknown) and sigma over the layout, SI.
  Eigen::VectorXd finalEst = Eigen::VectorXd::Zero(kNumStates), finalTruth = Eigen::VectorXd::Zero(kNumStates),
                  finalSigma = Eigen::VectorXd::Zero(kNumStates);
  /// The final covariance over the layout, SI (for the correlations of the summary; empty: not kept).
  Eigen::MatrixXd finalCovariance;
  std::vector<HistoryRow> history;
  std::vector<InnovationRow> innovations;
  EngineCounters counters;
  std::uint64_t emptyStarFrames = 0;  ///< star frames with no star in the field (Simulator::emptyStarFrames)
  std::optional<LsqResult> lsq;
  std::vector<SegmentSpan> spans;
  /// The coarse alignment the engine started from (none: the given, paper-style phi0).
  std::optional<AlignmentResult> alignment;
};

/// Truth in state layout: phi from the computed and true attitude, dV = v computed (true v = 0).
StateVec truthVector(const Mat3& C_n_m_est, const Mat3& C_n_m_true, const Vec3& v_est, const Vec3& gyroBias,
                     const Vec3& accelBias, const Vec3& alpha);
/// The same over a layout: the IMU model's states from imu (NaN when null: a source that does not
/// know them), the time offset's from timeOffset (s; NaN: unknown).
Eigen::VectorXd truthVector(const StateLayout& layout, const Mat3& C_n_m_est, const Mat3& C_n_m_true,
                            const Vec3& v_est, const Vec3& gyroBias, const Vec3& accelBias, const Vec3& alpha,
                            const ImuErrors* imu, double timeOffset);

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

/// Summary JSON: {"scenario", "seed", "end_s", "final": {NAME: {"estimate","truth","error","sigma","unit"}},
/// "counters", "lsq"}.
nlohmann::json runSummaryJson(const RunResult& r);
/// {"mode": "given"} or {"mode": "from_data", "method", "t_s", "static_s", "stars", "frames",
/// "attitude_deg" [pitch, roll, heading], "sigma_phi_arcsec" [E, N, U], "text"}.
nlohmann::json alignmentJson(const std::optional<AlignmentResult>& a);
/// Time series CSV: time_s, then per state NAME, NAME_truth, NAME_sigma (reporting units).
std::string timeseriesCsv(const RunResult& r);

}  // namespace starcal
