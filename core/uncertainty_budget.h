// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file uncertainty_budget.h
/// The uncertainty budget of a calibration (docs/algorithm.md, "Uncertainty budget"): what the
/// filter's covariance does not hold. The filter's sigma covers the noise it models (IMU noise,
/// star noise, its priors); it assumes the inputs it is given are exact: the star catalogue, the
/// star time tags (their offset from the IMU's, their rounding to the IMU samples, the clock fits,
/// and the absolute time of the data, which turns the sky), the refraction model, the star
/// sensor's own calibration, the site's position and its gravity. Each of those inputs has a standard uncertainty
/// (scenario "uncertainty", docs/formats.md; the link's clock fits add theirs), and each moves the estimate.
///
/// Sensitivity: one-at-a-time perturbation of a noise-free twin of the run. The twin simulates
/// the run's plan (its site, epoch, star sensor and filter tuning, the run's alignment mode and
/// time-offset state) without IMU, star or velocity noise; the receiver side of the twin is then
/// given the input off by -u and +u (a site off by u, star times late by u, ...) and the filter
/// run again to the run's end. The contribution of the term to state i is half the difference of
/// the two final estimates, (x_i(+u) - x_i(-u)) / 2: the linear sensitivity times u (GUM 5.1.3,
/// evaluated by a central difference), through the same filter, gate and alignment as the run.
/// A random input (the catalogue position of each star, the rounding of each frame's time to the
/// IMU sample) is drawn instead: its contribution is the rms change of the final estimate over
/// `catalogDraws` draws. The twin knows its truth, but the
/// budget only uses differences between twins: no answer of the simulator enters the result.
///
/// The filter's sigma itself is checked by a Monte Carlo of the same plan with its noise
/// (`monteCarloRuns` runs): NEES per state against the band that holds all nine calibrated states
/// (eps, nabla, alpha) with 95 % together. A state whose NEES is above the band has its filter
/// sigma scaled by sqrt(NEES) in the budget.
///
/// Combination: u_c^2 = u_filter^2 + sum of the terms' contributions^2 (uncorrelated inputs),
/// U = k u_c with k = 2 (kCoverageFactor). eps and nabla whose sigma did not shrink 2-fold are
/// reported as not calibrated by the run. The tolerance on alpha is decided with the scenario's
/// decision rule (ILAC-G8: simple acceptance or a guard band). No I/O, no Qt.
#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "run_result.h"
#include "scenario.h"
#include "states.h"

namespace starcal {

/// What the budget needs beyond the run's result (RunResult::scenario is the receiver's scenario).
struct BudgetInputs {
  /// The run was a receiver of data StarCal did not simulate (live, replay, device logs): the
  /// twin aligns from its data and has the time-offset state on unless the scenario says off.
  bool receiver = false;
  /// Sigma at the start of the engine (the run's first history row when unset).
  std::optional<StateVec> sigma0;
  /// The time-offset state's final estimate and sigma, s (when it was on).
  std::optional<double> timeOffset, timeOffsetSigma;
  /// The star references came from a catalogue (true), or were synthetic or announced by the
  /// sender (false); unset: from the scenario's star mode.
  std::optional<bool> catalogueStars;
  /// The time reference of a live link: per clock fit to TAI its rms residual and the accuracy its
  /// device states (TIME_SYNC accuracy_ns), s; and its reference ("gnss", "ptp", ...).
  struct Clock {
    std::string source;
    double residualRms = 0.0;
    std::optional<double> accuracy;
    std::string reference;
  };
  std::vector<Clock> clocks;
};

/// Fills the clock part of in from a live session's link summary (LiveSession::linkJson), as
/// addLinkVerdictInputs does for the verdict.
void addLinkBudgetInputs(BudgetInputs& in, const nlohmann::json& link);

// receiverBudgetInputs(const live::LivePipeline&): the inputs of a receiver, receiver/live_pipeline.h.

struct BudgetOptions {
  int monteCarloRuns = 50;  ///< runs of the NEES check (0 = none)
  int catalogDraws = 8;     ///< draws of the random terms (catalogue positions, star time rounding)
  int threads = 0;          ///< 0 = std::thread::hardware_concurrency()
  std::uint64_t seed = 20260101;
  const std::atomic<bool>* cancel = nullptr;
  /// eps and nabla count as calibrated when their sigma shrank this much (VerdictThresholds::
  /// observabilityFactor, the verdict's default rule).
  double calibratedFactor = 2.0;
};

/// One input the filter does not estimate.
struct BudgetTerm {
  std::string code;        ///< "catalog_position", "time_offset", "time_reference", "refraction", ...
  std::string name;        ///< "catalogue position of the stars"
  double u = 0.0;          ///< standard uncertainty, SI (rad, s, m, m/s^2 or a fraction)
  std::string uText;       ///< u in its display unit: "0.4\" per axis", "1 ms", "2 %", ...
  std::string source;      ///< where u comes from: "scenario uncertainty.latitude_arcsec", "clock fits", ...
  std::string method;      ///< "central difference", "8 draws", "held by the filter", "not applicable"
  bool evaluated = false;  ///< contribution computed by the twin
  StateVec contribution = StateVec::Zero();  ///< standard uncertainty it adds to each state, SI (>= 0)
  StateVec shiftPlus = StateVec::Zero();     ///< final estimate at +u minus the unperturbed twin, SI
  bool nonlinear = false;                    ///< the responses to -u and +u differ by more than 20 % in size
  std::string note;
};

struct UncertaintyBudget {
  bool computed = false;
  std::string error;  ///< why it was not computed ("" when computed)
  double coverageFactor = 2.0;
  std::vector<BudgetTerm> terms;
  StateVec filterSigma = StateVec::Zero();  ///< the run's final sigma
  StateVec filterU1 = StateVec::Zero();     ///< the filter's standard uncertainty used (sigma, or scaled by sqrt(NEES))
  StateVec combined = StateVec::Zero();     ///< u_c
  StateVec expanded = StateVec::Zero();     ///< U = k u_c
  /// eps, nabla, alpha: calibrated by the run (sigma shrank at least 2-fold; alpha always).
  std::array<bool, kNumStates> calibrated{};
  StateVec degree = StateVec::Zero();  ///< sigma0 / sigma (0 when unknown)
  // Monte Carlo check of the filter's sigma.
  int monteCarloRuns = 0;
  StateVec nees = StateVec::Zero();
  double neesLow = 0.0, neesHigh = 0.0;  ///< band of the NEES mean: 95 % for the nine states together
  std::array<bool, kNumStates> neesConsistent{};
  // The decision on the tolerance (alpha).
  DecisionRule rule = DecisionRule::SimpleAcceptance;
  double tolerance = 0.0;   ///< rad (0: none)
  double guardBand = 0.0;   ///< rad
  double acceptance = 0.0;  ///< rad: the largest U accepted (tolerance - guard band)
  std::array<bool, 3> alphaConforms{};
  bool conforms = false;
  double twinEndTime = 0.0;  ///< s: the twins ran to the run's end
  std::string twinStars;     ///< which stars the twins saw
  double wallSeconds = 0.0;
};

/// The budget of run r. Never throws for a run it cannot redo (a scenario the twin cannot
/// simulate): computed = false with the reason.
UncertaintyBudget computeUncertaintyBudget(const RunResult& r, const BudgetInputs& in, const BudgetOptions& opt = {});

/// What the result is traceable to (the certificate's traceability; docs/formats.md
/// "traceability"): {"star_references": {"source": "catalogue" | "synthetic" | "sent by the device",
/// "catalogue": {"file", "description", "stars"} | null}, "erfa": "2.0.0", "eop": {"file" | "ut1_utc_s",
/// "polar_motion_arcsec"}, "time": {"mode", "sources": [{"source", "reference", "pairs_in_fit",
/// "residual_rms_ns", "accuracy_ns"}]} | null}. link: the session's link summary (null: a simulation).
/// catalogueStars as BudgetInputs::catalogueStars.
nlohmann::json traceabilityJson(const Scenario& sc, const nlohmann::json& link, std::optional<bool> catalogueStars);

/// The summary JSON's "uncertainty_budget" object (docs/formats.md).
nlohmann::json uncertaintyBudgetJson(const UncertaintyBudget& b);
/// The budget as a text table (the CLI prints it under the result banner).
std::string uncertaintyBudgetTable(const UncertaintyBudget& b);

}  // namespace starcal
