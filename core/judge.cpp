// SPDX-License-Identifier: GPL-3.0-or-later
#include "judge.h"

#include <exception>

namespace starcal {

using nlohmann::json;

SessionJudgement judgeSession(SessionEnd end) {
  SessionJudgement j;
  const Scenario& sc = end.result.scenario;
  j.target = end.target && !end.target->isZero() ? *end.target : sc.sigmaTarget;
  j.alphaTolerance = sc.alphaTolerance;

  VerdictOptions vo;
  vo.target = j.target;
  vo.sigma0 = end.sigma0;
  vo.stars = end.stars;
  if (end.summary.is_object() && end.summary.contains("link")) addLinkVerdictInputs(vo, end.summary["link"]);
  vo.planDuration = end.planDuration;
  vo.stopReason = !end.sourceStopReason.empty() ? end.sourceStopReason : end.operatorStopReason;
  vo.alphaTolerance = j.alphaTolerance;
  vo.budget = end.budget;
  j.verdict = computeVerdict(end.result, vo);

  j.summary = end.summary.is_object() ? std::move(end.summary) : runSummaryJson(end.result);
  j.summary["verdict"] = verdictJson(j.verdict);
  j.summary["result"] = resultJson(end.result, j.alphaTolerance, end.budget);
  // The rotation that would now most reduce the worst sigma against its target (core/design.h), from
  // the session's final covariance, on the default two-axis table.
  j.summary["next_best_maneuver"] = nullptr;
  if (end.filter) {
    try {
      j.nextBest = nextBestManeuver(sc, end.filter->t, end.filter->C_n_m, end.filter->P, j.target,
                                    defaultTable(TableKind::TwoAxis), &sc.plan);
      j.summary["next_best_maneuver"] = maneuverJson(*j.nextBest);
    } catch (const std::exception& ex) {
      j.nextBestNote = std::string("next best maneuver: not computed (") + ex.what() + ")";
    }
  }
  if (!end.sourceStopReason.empty()) {
    j.outcome = SessionJudgement::Outcome::Stopped;
    j.stopReason = end.sourceStopReason;
  } else if (j.verdict.status == Verdict::Status::Fail) {
    j.outcome = SessionJudgement::Outcome::Failed;
  }
  return j;
}

}  // namespace starcal
