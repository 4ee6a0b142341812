// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file observability.h
/// Global observability analysis of a plan and its star sequence, and a covariance-only
/// prediction (no noise realisation) of what the filter will achieve.
///
/// - Covariance observability degree of state i at time t: d_i(t) = sqrt(P0_ii / P_ii(t))
///   (1 = nothing learned; 10 = sigma reduced tenfold).
/// - Information matrix of the initial state, in P0-normalised coordinates,
///   J(t) = D (sum_k Phi_k0^T H_k^T R_k^-1 H_k Phi_k0) D with D = diag(sigma0), accumulated
///   segment by segment. Its eigenvalues say how much the measurements tell about each
///   direction compared with the prior; its eigenvectors name the weak directions.
///
/// Over the scenario's state layout (its model): the paper's 15 states always, and with
/// `model: "scale_misalignment"` (or further terms) the IMU model's states too, with the filter's own
/// columns of the error model (CalibrationFilter::accumulateModel / transition). The per-state
/// results of those states sit beside the 15's (the *Extra vectors, layout order from state 15 on;
/// empty with the paper's 15). The time-offset state is not predicted (it stays outside the layout
/// here, as before).
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "scenario.h"
#include "states.h"

namespace starcal {

struct ObservabilityOptions {
  double stepInterval = 1.0;       ///< s, covariance steps (the filter's covariance interval)
  double couplingThreshold = 0.1;  ///< posterior-correlation eigenvalue below which states are coupled
  double rankTolerance = 1e-6;     ///< relative to the largest eigenvalue
  double historyInterval = 1.0;    ///< s between stored curve points (0 = none)
  /// Requested final 1-sigma per state, SI (0 = no request) for the "plan too short" check.
  StateVec target = StateVec::Zero();
  bool runChecks = true;
  /// Start from this covariance (SI) instead of the scenario's P0: a prediction from a live
  /// session's covariance (nextBestManeuver). Degrees are then relative to sigma0 below, or
  /// to this covariance's own sigma.
  std::optional<StateMat> initialP;
  std::optional<StateVec> sigma0;
  /// Skip the per-segment eigen-analyses and weak directions (a search needs only sigma).
  bool segmentDetails = true;
};

/// A weak direction: states only a combination of which is known (a small eigenvalue of the
/// posterior correlation matrix), or a single state the plan barely improves.
struct WeakDirection {
  double information = 0.0;  ///< correlation eigenvalue (coupling) or degree (single state)
  StateVec vector = StateVec::Zero();
  Eigen::VectorXd vectorExtra;  ///< its components on the states beyond the 15 (empty with the paper's 15)
  std::string text;             ///< e.g. "phi_U and alpha_z move together: only their sum is seen"
  std::vector<int> states;      ///< the states that make up the direction (|component| > 0.3)
  /// text's form and number, for a user interface's own language: {"sum" | "difference" |
  /// "combination", eigenvalue} for a coupling of states, {"weak", degree} for a single state.
  std::vector<std::string> args;
};

struct SegmentObservability {
  int segment = 0;
  double end = 0.0;  ///< s
  int rank = 0;
  StateVec sigma = StateVec::Zero();  ///< predicted 1-sigma at the segment end, SI
  StateVec degree = StateVec::Zero();
  Eigen::Matrix<double, kNumStates, 1> eigenvalues = Eigen::Matrix<double, kNumStates, 1>::Zero();
  /// With states beyond the 15: their sigma (SI) and degree, and the information's eigenvalues over
  /// the whole layout (rank is then over the layout; eigenvalues above stays zero). Empty otherwise.
  Eigen::VectorXd sigmaExtra, degreeExtra, eigenvaluesLayout;
  std::vector<WeakDirection> weak;
  int starSightings = 0;  ///< star measurements so far
};

struct PlanCheck {
  std::string code;      ///< e.g. "single_rotation_axis"
  std::string severity;  ///< "error", "warning" or "info"
  std::string message;
  std::string fix;
  std::vector<int> states;
  int segment = -1;  ///< the segment it points at, or -1
  /// How much the check explains: the what-if of its cause removed (scenarioWithoutCause), run
  /// as a prediction. improvedState is the state of `states` (all but dV when empty) whose sigma
  /// improves most; improvement = sigma now / sigmaIfFixed of that state (> 1: better).
  /// improvedState -1 (improvement 1): no what-if for this cause (it costs time, not accuracy)
  /// or the what-if plan was refused. JSON: improvement_if_fixed, improved_state, sigma_if_fixed.
  double improvement = 1.0;
  int improvedState = -1;
  double sigmaIfFixed = 0.0;  ///< SI
  /// The numbers and names of message and fix, in order, for a user interface's own language
  /// (by code; a weak direction's args end the list). Not part of the JSON.
  std::vector<std::string> args;
};

struct ObservabilityPoint {
  double t = 0.0;
  StateVec sigma = StateVec::Zero();
  StateVec degree = StateVec::Zero();
  Eigen::VectorXd sigmaExtra, degreeExtra;  ///< the states beyond the 15 (empty with the paper's 15)
};

struct ObservabilityReport {
  StateLayout layout;  ///< the states predicted (the scenario's model, without the time offset)
  std::vector<SegmentObservability> segments;
  StateVec finalSigma = StateVec::Zero();
  StateVec finalDegree = StateVec::Zero();
  Eigen::VectorXd finalSigmaExtra, finalDegreeExtra;  ///< the states beyond the 15 (empty with the paper's 15)
  /// Final sigma (SI) and degree of state i of the layout.
  double finalSigmaOf(int i) const { return i < kNumStates ? finalSigma[i] : finalSigmaExtra[i - kNumStates]; }
  double finalDegreeOf(int i) const { return i < kNumStates ? finalDegree[i] : finalDegreeExtra[i - kNumStates]; }
  std::vector<WeakDirection> finalWeak;
  int finalRank = 0;
  std::vector<PlanCheck> checks;
  std::vector<ObservabilityPoint> curve;  ///< sigma and degree over time
  double duration = 0.0;
};

/// Analyses the scenario's plan and star sequence (the scenario's star source with its seed,
/// no noise drawn). Linearised at the truth.
ObservabilityReport analyzeObservability(const Scenario& sc, const ObservabilityOptions& opt = {});

/// The scenario with a check's cause removed, for the what-if behind PlanCheck::improvement:
/// - star_on_boresight / stars_near_boresight: synthetic stars spread over the field;
/// - single_rotation_axis, weak_direction, state_not_improved: a 45 deg turn (15 deg/s) about the
///   body axis most perpendicular (in n) to the plan's turn axes, put in the middle of the longest
///   hold (the hold is shortened by the turn: the plan keeps its length); with no rotation at all
///   two such turns (heading, then about a second axis);
/// - few_star_sightings: a new star at least every quarter of the plan;
/// - rotation_loses_star: every turn faster than 0.8 x field / frame period turned at that rate
///   (each following hold shortened by the time added, when it can be): one cause, one prediction;
/// - weakly_observable_state: the plan twice as long (a final hold); plan_too_short: as long as
///   the check estimates (at most 4x);
/// - dwell_no_information, few_catalog_stars: none (nullopt).
/// sc's plan must be resolved (no point_at). Nullopt also when the changed plan is refused.
std::optional<Scenario> scenarioWithoutCause(const Scenario& sc, const PlanCheck& check);

/// State-by-state comparison of two analyses (b relative to a): ratio of final sigmas.
struct WhatIfRow {
  int state = 0;
  double sigmaA = 0.0, sigmaB = 0.0, ratio = 0.0;  ///< SI; ratio = sigmaB / sigmaA
};
std::vector<WhatIfRow> compareObservability(const ObservabilityReport& a, const ObservabilityReport& b);

/// JSON as specified for `starcal-cli observability` (reporting units).
nlohmann::json observabilityJson(const ObservabilityReport& r);

/// Observability of one state from the filter covariance: degree = sigma0 / sigma.
struct ObservabilityStatus {
  int state = 0;
  double degree = 1.0;
  bool observable = false;  ///< degree >= threshold
  std::string text;         ///< "alpha_z not observable yet: rotate about a second axis"
};
/// Per state, with a hint for those whose sigma has not shrunk below sigma0 / threshold.
std::vector<ObservabilityStatus> observabilityStatus(const StateVec& sigma0, const StateVec& sigma,
                                                     double threshold = 2.0);

}  // namespace starcal
