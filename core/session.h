// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file session.h
/// One simulated calibration run through the engine: histories (decimated, bounded), the
/// final estimate against the truth, the least-squares baseline, and the run summary.
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "alignment.h"
#include "engine.h"
#include "noise/noise_check.h"
#include "scenario.h"

namespace starcal {

struct HistoryRow {
  double t = 0.0;
  StateVec est = StateVec::Zero(), truth = StateVec::Zero(), sigma = StateVec::Zero();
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

/// A history with a hard bound: when it would exceed maxRows it drops every other row and
/// doubles its interval, so a 10-hour session keeps a fixed memory.
template <typename Row>
class DecimatedHistory {
 public:
  DecimatedHistory(double interval = 1.0, std::size_t maxRows = 20000) : interval_(interval), max_(maxRows) {}
  bool due(double t) const { return rows_.empty() || t >= next_ - 1e-9; }
  void push(const Row& r) {
    rows_.push_back(r);
    next_ = r.t + interval_;
    if (rows_.size() > max_) {
      std::vector<Row> half;
      half.reserve(rows_.size() / 2 + 1);
      for (std::size_t i = 0; i < rows_.size(); i += 2) half.push_back(rows_[i]);
      rows_.swap(half);
      interval_ *= 2.0;
    }
  }
  const std::vector<Row>& rows() const { return rows_; }
  double interval() const { return interval_; }

 private:
  double interval_;
  std::size_t max_;
  double next_ = 0.0;
  std::vector<Row> rows_;
};

/// The one recorder of a run, whatever its source: history rows and one innovation row per
/// star update, each bounded (DecimatedHistory), each also handed to a callback as it comes.
class RunRecorder {
 public:
  RunRecorder(double historyInterval, std::size_t maxRows, bool keepInnovations,
              std::function<void(const HistoryRow&)> onRow = {},
              std::function<void(const InnovationRow&)> onInnovation = {})
      : hist_(historyInterval > 0 ? historyInterval : 1e300, maxRows),
        innov_(0.0, maxRows),
        keepRows_(historyInterval > 0),
        keepInnov_(keepInnovations),
        onRow_(std::move(onRow)),
        onInnov_(std::move(onInnovation)) {}
  bool keepsRows() const { return keepRows_; }
  /// Whether a history row is due at engine time t.
  bool due(double t) const { return keepRows_ && hist_.due(t); }
  double interval() const { return hist_.interval(); }
  void row(const HistoryRow& r) {
    if (!keepRows_) return;
    hist_.push(r);
    if (onRow_) onRow_(r);
  }
  /// The engine's answer to a star frame, one row per star.
  void stars(const StarFrame& f, const std::vector<UpdateInfo>& infos) {
    if (!keepInnov_ && !onInnov_) return;
    for (std::size_t i = 0; i < infos.size() && i < f.stars.size(); ++i) {
      const InnovationRow ir = InnovationRow::of(f.t, f.stars[i], infos[i]);
      if (keepInnov_) innov_.push(ir);
      if (onInnov_) onInnov_(ir);
    }
    if (f.attitude && infos.size() > f.stars.size()) {
      // The attitude measurement: star id -1, 3 dof, the boresight as its direction.
      StarMeasurement bore;
      bore.id = -1;
      const InnovationRow ir = InnovationRow::of(f.t, bore, infos[f.stars.size()]);
      if (keepInnov_) innov_.push(ir);
      if (onInnov_) onInnov_(ir);
    }
  }
  const std::vector<HistoryRow>& history() const { return hist_.rows(); }
  const std::vector<InnovationRow>& innovations() const { return innov_.rows(); }

 private:
  DecimatedHistory<HistoryRow> hist_;
  DecimatedHistory<InnovationRow> innov_;
  bool keepRows_, keepInnov_;
  std::function<void(const HistoryRow&)> onRow_;
  std::function<void(const InnovationRow&)> onInnov_;
};

struct RunOptions {
  double historyInterval = 1.0;  ///< s between stored history rows (0 = none kept)
  std::size_t maxHistoryRows = 20000;
  bool keepInnovations = true;
  /// Called about every 1 % of the run with the fraction done; may be empty.
  std::function<void(double)> progress;
  /// Called for every history row as it is produced (live plots); may be empty.
  std::function<void(const HistoryRow&)> onRow;
  /// Called for every star update as it is made; may be empty.
  std::function<void(const InnovationRow&)> onInnovation;
  const std::atomic<bool>* cancel = nullptr;
  /// Mechanize the samples two at a time where nothing comes between them (the 1st and 2nd, 3rd
  /// and 4th, ... sample: EngineFeeder::onImuPair, docs/algorithm.md "Sample pairs"). Off: one
  /// at a time, as a receiver of the same events does (the same numbers bit for bit).
  bool pairSamples = true;
  /// With pairSamples: the samples between two events (a star frame, a velocity reference, a
  /// history row) go to the engine as one run (EngineFeeder::onImuBlock): blocks in the holds,
  /// pairs in the turns (CalibrationEngine::addImuBlock, docs/algorithm.md "Sample blocks"). Off:
  /// pairs only. Block boundaries depend on the data and the history interval only, not on how
  /// the run is stepped.
  bool blockSamples = true;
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
  std::vector<HistoryRow> history;
  std::vector<InnovationRow> innovations;
  EngineCounters counters;
  std::uint64_t emptyStarFrames = 0;  ///< star frames with no star in the field (Simulator::emptyStarFrames)
  std::optional<LsqResult> lsq;
  std::vector<SegmentSpan> spans;
  /// The coarse alignment the engine started from (none: the given, paper-style phi0).
  std::optional<AlignmentResult> alignment;
  /// What the run's static data show of its noise, for the verdict's noise check (docs/verdict.md).
  std::optional<noise::NoiseEvidence> noise;
};

class CalibrationEngine;
class Simulator;

/// A simulated run that the caller advances in steps (a GUI paces it, pauses it, or lets it run):
/// the same loop as runSimulation. It is the one pipeline of every source, with the simulation as
/// the source: SimulationSource -> EngineFeeder (with its coarse alignment when the scenario says
/// "from_data") -> RunRecorder, plus what only a simulation has: the truth of every row and the
/// least-squares baseline. Not copyable; not thread-safe (one thread drives it).
class SimulationRun {
 public:
  SimulationRun(const Scenario& sc, std::uint64_t seed, const RunOptions& opt = {});
  ~SimulationRun();
  SimulationRun(const SimulationRun&) = delete;
  SimulationRun& operator=(const SimulationRun&) = delete;
  /// Advances by at least n IMU samples, or to the end: more when the n-th is inside a pair or a
  /// block (RunOptions::pairSamples, blockSamples: up to the next star frame, velocity reference or
  /// history row). False once the plan is over.
  bool step(std::int64_t n);
  double time() const;      ///< s, time of the last sample
  double duration() const;  ///< s, length of the plan
  std::int64_t samplesDone() const;
  std::int64_t sampleCount() const;
  HistoryRow current() const;  ///< estimate, truth and sigma now
  const CalibrationEngine& engine() const;
  const Simulator& simulator() const;
  /// The result so far (call once, at the end or when stopping).
  RunResult finish(bool cancelled = false);

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

/// Runs the scenario's simulation with the given seed (a SimulationRun driven to the end).
RunResult runSimulation(const Scenario& sc, std::uint64_t seed, const RunOptions& opt = {});

/// Truth in state layout: phi from the computed and true attitude, dV = v computed (true v = 0).
StateVec truthVector(const Mat3& C_n_m_est, const Mat3& C_n_m_true, const Vec3& v_est, const Vec3& gyroBias,
                     const Vec3& accelBias, const Vec3& alpha);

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
