// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file design.h
/// Plan design: given the sigma that must be reached and what the table can do, find the
/// shortest plan whose covariance-only prediction (analyzeObservability) reaches every target;
/// and, during a session, the next best maneuver from the live covariance.
///
/// The search (docs/design.md): a beam search over "stages" of the form
///   rotate(axis, angle) at the table's rate limits, then hold(dwell),
/// after an initial hold, each candidate plan scored by its predicted worst ratio
/// sigma_i / target_i; a stage may also only extend the last dwell. Once a plan reaches every
/// target, local refinement shortens each dwell and drops turns while the prediction still
/// reaches. Stars come from the scenario's star source, so with a catalogue the real sky
/// (elevation mask, Sun and Moon exclusion, stars in the field at each dwell) decides what a
/// dwell can see. The core computes only: no printing.
#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "observability.h"
#include "plan.h"
#include "scenario.h"
#include "states.h"

namespace starcal {

enum class TableKind { TwoAxis, ThreeAxis, Manual };

/// What the table (or the person) can do.
struct TableLimits {
  TableKind kind = TableKind::TwoAxis;
  std::vector<std::string> axes;   ///< body axes "x", "y", "z" the table turns about
  double maxRate = 0.0;            ///< rad/s (> 0)
  std::optional<double> maxAccel;  ///< rad/s^2; unset = rate steps
  double settle = 0.0;             ///< s, hold after each turn before the next one starts
  double maxDuration = 0.0;        ///< s, longest plan allowed
  int maxTurns = 0;                ///< most turns in a plan
  std::vector<double> angles;      ///< candidate turn angles, rad (positive; both signs tried)
};

/// Defaults for a table kind: two-axis z,y (heading and roll, like the paper's table), 15 deg/s;
/// three-axis x,y,z, 15 deg/s; manual: z,y, 5 deg/s, 60 s settle, at most 4 turns of 45, 90
/// or 180 deg. maxDuration 1000 s.
TableLimits defaultTable(TableKind kind);
/// "two-axis" | "three-axis" | "manual"; InputError naming `field` otherwise.
TableKind parseTableKind(const std::string& s, const std::string& field = "--table");
const char* tableKindName(TableKind k);
/// Checks the limits; InputError naming the option otherwise.
void validateTable(const TableLimits& t);

/// Sigma targets in display units: "alpha=1,1,3[,eps=a,b,c,nabla=...]" (a group takes 1 or 3
/// values, x y z), or single states "alpha_z=3" (starcal-cli observability's form). SI result,
/// 0 where no target. InputError naming the item on a bad spec.
StateVec parseDesignTargets(const std::string& spec, const std::string& field = "--target");

struct DesignOptions {
  StateVec target = StateVec::Zero();  ///< SI, 0 = no target
  TableLimits table = defaultTable(TableKind::TwoAxis);
  int beamWidth = 3;
  /// The predicted sigma must reach target * (1 - margin): a Monte Carlo std of the designed plan
  /// scatters about the prediction (a 100-run std by about 7 %, 1/sqrt(2 (n - 1))), and a plan
  /// designed to touch the target misses it about half the time. 0.15 keeps a 100-run std under
  /// the target unless it lands 2 of its own standard errors above the prediction (docs/design.md).
  double margin = 0.15;
  /// Progress in [0, 1] with a short text; may be empty. Called from the searching thread.
  std::function<void(double, const std::string&)> progress{};
  const std::atomic<bool>* cancel = nullptr;
};

/// Why a segment is there: what the prediction gains over it.
struct DesignSegmentNote {
  int segment = 0;
  double end = 0.0;              ///< s
  double worstRatioAfter = 0.0;  ///< max_i sigma_i / target_i at its end
  int stars = 0;                 ///< star sightings during it
  std::string text;
};

struct DesignResult {
  bool reached = false;
  bool cancelled = false;
  Plan plan;                          ///< the designed plan (the best one when not reached)
  double duration = 0.0;              ///< s
  StateVec sigma = StateVec::Zero();  ///< predicted final 1-sigma, SI
  StateVec target = StateVec::Zero();
  double margin = 0.0;                       ///< DesignOptions::margin used
  StateVec designTarget = StateVec::Zero();  ///< target * (1 - margin): what the search reached for
  double worstRatio = 0.0;                   ///< max_i sigma_i / target_i
  std::vector<DesignSegmentNote> notes;
  std::vector<int> unreached;              ///< states whose target the best plan misses
  std::string refusal;                     ///< empty when reached: which target and why
  std::vector<std::string> reasons;        ///< one per unreached state
  StateVec paperSigma = StateVec::Zero();  ///< the paper plan in the same scenario
  double paperDuration = 0.0;
  int evaluations = 0;  ///< predictions run
  double searchSeconds = 0.0;
  TableLimits table;
};

/// The search. sc: the scenario (site, time, sensor, noise; its plan is ignored except for the
/// initial attitude). Throws InputError for bad limits or when no target is given.
DesignResult designPlan(const Scenario& sc, const DesignOptions& opt);

/// JSON of `starcal-cli design --json` (display units).
nlohmann::json designJson(const DesignResult& r);

/// The rotation that would now most reduce the worst sigma against its target.
struct ManeuverSuggestion {
  bool valid = false;    ///< a rotation was found that beats the plan and holding
  std::string axis;      ///< "x", "y" or "z" (body)
  double angle = 0.0;    ///< rad, signed
  double rate = 0.0;     ///< rad/s used (the table's limit)
  double dwell = 0.0;    ///< s held after the turn in the prediction
  double horizon = 0.0;  ///< s compared (turn + dwell)
  int worstState = -1;   ///< state with the worst sigma / target now
  double worstRatioNow = 0.0;
  double worstRatioAfter = 0.0;  ///< after the suggestion (predicted)
  double worstRatioPlan = 0.0;   ///< after following the plan (or holding) for the same time
  double worstRatioHold = 0.0;   ///< after holding for the same time
  bool confirmed = false;        ///< predicted worst ratio after <= after the plan
  StateVec sigmaAfter = StateVec::Zero();
  StateVec sigmaPlan = StateVec::Zero();
  std::string text;  ///< one line for the operator
};

/// From the live covariance P (SI) at session time t with the computed attitude C_n_m: tries
/// every turn the table allows (its axes, angles, rate), each followed by a dwell of
/// max(settle, 60 s), predicts the covariance from P, and keeps the one with the smallest
/// worst sigma / target. Targets 0 everywhere: the objective is the worst installation sigma
/// against its initial sigma. plan: the session's plan (resolved), to compare with following
/// it over the same time; empty = compare with holding.
ManeuverSuggestion nextBestManeuver(const Scenario& sc, double t, const Mat3& C_n_m, const StateMat& P,
                                    const StateVec& target, const TableLimits& table, const Plan* plan = nullptr);
nlohmann::json maneuverJson(const ManeuverSuggestion& s);

}  // namespace starcal
