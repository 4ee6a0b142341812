// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file judge.h
/// The end of every calibration session, judged once: `run` (simulation), `live`, `replay`,
/// `calibrate` (device logs) and the workbench's session worker all hand their end to
/// judgeSession() and take back the summary JSON, the verdict and the next best maneuver as typed
/// values. So the rules (which targets and tolerance apply, the initial sigma, the plan's length,
/// when a session counts as stopped) are written once, and every entry point gives the same
/// verdict and summary for the same data (tests/tst_judge.cpp). No I/O.
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "design.h"
#include "run_result.h"
#include "verdict.h"

namespace starcal {

struct UncertaintyBudget;  // core/uncertainty_budget.h

/// What a session leaves at its end, whatever its source.
struct SessionEnd {
  RunResult result;  ///< final estimate and sigma, the truth (NaN or 0 when none), counters, spans
  /// The run summary before judging: runSummaryJson(result) for a simulation, the receiver's summary
  /// (EngineFeeder::summaryJson with its "link") for a live link, a recording or device logs.
  nlohmann::json summary;
  /// Initial 1-sigma (after the coarse alignment when there was one); unset: the result's first history
  /// row at t = 0 (a simulation).
  std::optional<StateVec> sigma0;
  /// Every star update of the session; unset: from the result's innovation rows.
  std::optional<StarUpdateStats> stars;
  /// The plan's length, s; 0: the end of the result's last segment span.
  double planDuration = 0.0;
  /// The source stopped the session itself with this reason (a live session's stop: exit code 4).
  std::string sourceStopReason;
  /// The operator ended the session early ("interrupted", a GUI Stop): INCONCLUSIVE, run_stopped.
  std::string operatorStopReason;
  /// Per-state sigma targets the operator gave (--target, SI; all 0: none): these, else the scenario's.
  std::optional<StateVec> target;
  /// The filter at the end, for the next best maneuver; unset (not aligned): none suggested.
  struct FilterState {
    double t = 0.0;
    Mat3 C_n_m = Mat3::Identity();
    StateMat P = StateMat::Identity();
  };
  std::optional<FilterState> filter;
  /// The session's uncertainty budget (core/uncertainty_budget.h), or null: when set, the tolerance
  /// is judged on its U and the result's numbers carry it (VerdictOptions::budget). Not owned.
  const UncertaintyBudget* budget = nullptr;
};

/// The judgement of a session.
struct SessionJudgement {
  Verdict verdict;
  /// The summary with "verdict", "result" (the banner's numbers) and "next_best_maneuver" (null when
  /// none was computed) added.
  nlohmann::json summary;
  std::optional<ManeuverSuggestion> nextBest;
  std::string nextBestNote;  ///< why none was computed ("" when one was, or when not asked)
  /// The targets and tolerance that were applied (SI).
  StateVec target = StateVec::Zero();
  double alphaTolerance = 0.0;
  /// How the session ends for a caller that exits: the source stopped it (exit code 4 in the CLI,
  /// taking precedence), the verdict is FAIL (5), or neither (0).
  enum class Outcome { Ok, Stopped, Failed };
  Outcome outcome = Outcome::Ok;
  std::string stopReason;  ///< the source's stop reason when outcome is Stopped
};

/// Judges a session's end (docs/verdict.md). The targets are end.target when it has any non-zero
/// entry, else the scenario's (Scenario::sigmaTarget); the alpha tolerance is the scenario's.
SessionJudgement judgeSession(SessionEnd end);

}  // namespace starcal
