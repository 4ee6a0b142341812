// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file verdict.h
/// The verdict of a calibration run (docs/verdict.md): PASS, FAIL or INCONCLUSIVE with the
/// reasons, from what every run has (final sigma, the star updates' NIS and acceptance, the
/// counters), the initial sigma, optional per-state sigma targets and, for a live link, the
/// clock fits' residuals. So that a wrong result never looks like a good one. No I/O.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "chi2.h"
#include "run_result.h"
#include "states.h"

namespace starcal {

struct UncertaintyBudget;

struct VerdictReason {
  enum class Severity { Info, Warning, Fail, Inconclusive };
  std::string code;  ///< e.g. "nis_too_large"
  Severity severity = Severity::Info;
  std::string message;              ///< one sentence with the numbers
  std::vector<std::string> states;  ///< state names (states.h) the reason is about, often none
  /// The numbers and names in message, in order, formatted as there (state names as in states.h),
  /// so that a user interface can say the sentence in its own language (by code; docs/verdict.md).
  /// Not part of the JSON.
  std::vector<std::string> args;
};

struct Verdict {
  enum class Status { Pass, Fail, Inconclusive };
  Status status = Status::Pass;
  std::vector<VerdictReason> reasons;  ///< Fail first, then Inconclusive, Warning, Info
};

/// Statistics of the star updates of a run, fed one update at a time (a live session keeps no
/// innovation rows) or from a run's innovation rows.
///
/// NIS: the innovation gate rejects an update whose NIS exceeds the gate g, so the NIS of the
/// accepted updates is a chi-square of dof degrees truncated at g. The NIS sums run over the
/// accepted updates, against the exact mean and variance of that truncated chi-square; the sum over
/// N updates is matched to a scaled chi-square (Satterthwaite) for its interval. The rejected
/// updates are judged by their number (the stars-used fraction and the runs of rejected stars):
/// counting their NIS in, even capped at g, lets a few percent of outliers that the gate handled
/// correctly (misidentified stars) FAIL a good run (measured: --bad-stars 0.05 of the simulated
/// device, every final error within 1.7 sigma, NIS mean 1.41 with the rejected capped in). A filter
/// whose NIS is too large still shows it: 3x too large gives 2.8 per dof among the accepted ones.
///
/// Start-up: the NIS sums leave out the updates of the first burnInFrames star frames. While the
/// installation and attitude are still uncertain by arcminutes the filter adds the second-order
/// term (tr P)^2 / 4 to R (filter.cpp), deliberately pessimistic: measured on paper-group1 over 40
/// seeds, updates 2-17 have a NIS mean of 0.1 per dof, from the 20th on 1.00. Those updates still
/// count for the stars used and the runs of rejected stars.
class StarUpdateStats {
 public:
  static constexpr std::uint64_t kDefaultBurnInFrames = 30;
  /// gateChi2: the filter's gate (FilterTuning::gateChi2), 0 = no gate (no cap).
  explicit StarUpdateStats(double gateChi2 = 0.0, std::uint64_t burnInFrames = kDefaultBurnInFrames)
      : gate_(gateChi2), burnIn_(burnInFrames) {}
  /// One star update at frame time t (updates in the order they were made).
  void add(double t, double nis, int dof, bool accepted);
  void add(const InnovationRow& r) { add(r.t, r.nis, r.dof, r.accepted); }
  static StarUpdateStats of(const std::vector<InnovationRow>& rows, double gateChi2);

  double gate() const { return gate_; }
  std::uint64_t burnInFrames() const { return burnIn_; }
  std::uint64_t frames() const { return frames_; }                     ///< star frames seen (distinct times)
  std::uint64_t burnInUpdates() const { return burnInN_; }             ///< updates left out of the NIS sums
  std::uint64_t updates() const { return n_; }                         ///< accepted updates in the NIS sums
  std::uint64_t rejected() const { return rejected_; }                 ///< all rejected updates, start-up included
  std::uint64_t rejectedAfterBurnIn() const { return rejectedLate_; }  ///< rejected, not in the sums
  double dofSum() const { return dof_; }
  double nisSum() const { return nis_; }          ///< sum of the NIS of the accepted updates
  double expectedSum() const { return expSum_; }  ///< its expectation for a consistent filter
  double expectedVar() const { return expVar_; }  ///< its variance
  /// Central interval of the NIS sum holding probability p for a consistent filter.
  std::pair<double, double> interval(double p) const;
  /// Longest run of consecutive rejected updates: its length in updates and in star frames
  /// (distinct frame times), and the time of its first update.
  std::uint64_t longestRejectedRun() const { return runMaxN_; }
  std::uint64_t longestRejectedRunFrames() const { return runMaxFrames_; }
  double longestRejectedRunStart() const { return runMaxStart_; }

 private:
  void runs(double t, bool accepted);
  double gate_;
  std::uint64_t burnIn_, frames_ = 0, burnInN_ = 0;
  double lastT_ = 0;
  std::uint64_t n_ = 0, rejected_ = 0, rejectedLate_ = 0;
  double dof_ = 0, nis_ = 0, expSum_ = 0, expVar_ = 0;
  int cachedDof_ = -1;
  std::pair<double, double> cached_{0.0, 0.0};
  std::uint64_t runN_ = 0, runFrames_ = 0, runMaxN_ = 0, runMaxFrames_ = 0;
  double runStart_ = 0, runLastT_ = 0, runMaxStart_ = 0;
};

/// The residual of one device clock's fit to TAI (live links; link.time_sync.sources[]).
struct ClockResidual {
  std::string source;        ///< e.g. "source 1"
  double residualRmsNs = 0;  ///< rms residual of the fit, ns
};

/// The IMU clock's rate against TAI (live links; link.time_sync and link.session). A sample whose
/// interval stays on a clock r ppm off integrates r 1e-6 of the specific force too much or too
/// little: on a static base the accelerometer bias absorbs up to r 1e-6 g times the share of
/// such samples.
struct ImuClockRate {
  bool deviceClock = false;         ///< the IMU's times are on a free-running DEVICE clock
  bool fitted = false;              ///< that clock has a TIME_SYNC fit to TAI
  double driftPpm = 0.0;            ///< the fitted rate error (fitted)
  std::optional<double> statedPpm;  ///< the rate the operator stated (LiveOptions::imuClockPpm)
  std::uint64_t samples = 0;        ///< IMU samples received (not bridged)
  std::uint64_t samplesOnTai = 0;   ///< of them, with their interval put on the TAI scale by the fit
  std::uint64_t samplesStated = 0;  ///< ... by the stated rate
  /// Bound on the accelerometer bias left by the samples not on TAI (fitted), m/s^2: the fitted
  /// rate on the samples left on the device clock, the fitted minus the stated on the stated ones.
  double biasBound() const;
};

/// Thresholds of the verdict (docs/verdict.md says why each is what it is).
struct VerdictThresholds {
  double minUsedFraction = 0.8;             ///< FAIL below: used / (used + rejected)
  double rejectedWarnFraction = 0.01;       ///< Warning at or above this rejected fraction, Info below
  double nisProbability = 0.99;             ///< two-sided interval of the NIS mean
  std::uint64_t minNisUpdates = 10;         ///< fewer star updates: no NIS test (Info)
  std::uint64_t maxRejectedRunFrames = 10;  ///< FAIL when a run of rejected stars spans more frames
  double observabilityFactor = 2.0;         ///< default rule: sigma must shrink by this factor
  double alphaObservabilityFactor =
      20.0;  ///< default rule for alpha (INCONCLUSIVE below); eps, nabla: observabilityFactor (warning)
  double clockWarnNs = 1.0e5;  ///< clock-fit rms residual: Warning above (100 us)
  double clockFailNs = 1.0e6;  ///< FAIL above (1 ms)
  /// ImuClockRate::biasBound against the smallest final nabla sigma: Warning above, FAIL above.
  double imuClockWarnSigma = 0.5;
  double imuClockFailSigma = 2.0;
  /// ppm: the rate error assumed for a DEVICE clock with neither a fit nor a stated rate (a
  /// common crystal's tolerance); Warning when it could move nabla by imuClockWarnSigma.
  double imuClockAssumedPpm = 20.0;
  double planEndTolerance = 1.0;  ///< s: a run ending earlier than the plan is incomplete
  /// IMU samples the sensor flagged wrong (imu_samples_faulty): Warning from the first, FAIL above this share.
  double imuFaultFailShare = 0.001;
  /// rad: FAIL (alignment_tilt_far) when the coarse alignment's vertical in m is further than this
  /// from the vertical of the attitude the scenario's plan states for that time.
  double maxAlignmentTilt = 20.0 * 0.017453292519943295;
  /// FAIL (installation_outside_prior) when an alpha axis's estimate is further than this many
  /// of its prior sigmas (the initial sigma) from the prior's centre, 0.
  double maxInstallationPriorSigmas = 5.0;
  /// time_offset_beyond_prior: the final time offset must agree with the search that restarted
  /// it within this many combined sigma (else FAIL).
  double timeOffsetAgreeSigmas = 5.0;
  /// time_offset_not_checked (warning): the offset's final sigma above this fraction of its prior.
  double timeOffsetUndeterminedFraction = 0.5;
  /// Noise check (RunResult::noise): a term the scenario states more than this factor off what
  /// the static data show is a reason (too small: FAIL, too large: warning).
  double noiseFactor = 2.0;
};

struct VerdictOptions {
  /// Requested final 1-sigma per state, SI (0 = none). Any > 0: states above their target are
  /// INCONCLUSIVE; all 0: the default rule (alpha, eps, nabla must shrink observabilityFactor-fold).
  StateVec target = StateVec::Zero();
  /// Initial 1-sigma; unset: the run's first history row when it is at t = 0.
  std::optional<StateVec> sigma0;
  /// Star update statistics; unset: from the run's innovation rows (complete unless decimated).
  std::optional<StarUpdateStats> stars;
  std::vector<ClockResidual> clock;
  /// The IMU clock's rate (live links with a fit of the IMU's clock to TAI); unset: not checked.
  std::optional<ImuClockRate> imuClock;
  /// s; 0: the end of the run's last segment span (none: not checked).
  double planDuration = 0.0;
  /// Why the run stopped early ("" = it did not; RunResult::cancelled also counts).
  std::string stopReason;
  /// The operator's tolerance on alpha (Scenario::alphaTolerance), rad: each axis's expanded
  /// uncertainty U = 2 sigma (k = 2) must be at most this, else INCONCLUSIVE (tolerance_not_met).
  /// 0 = not judged.
  double alphaTolerance = 0.0;
  /// IMU samples received and, of them, those flagged GYRO_FAULT, ACCEL_FAULT or saturated (live
  /// links: link.session.imu_samples, imu_samples_faulty); 0 = not known.
  std::uint64_t imuSamples = 0, imuSamplesFaulty = 0;
  /// The run's uncertainty budget (core/uncertainty_budget.h), or null. When it was computed, the
  /// tolerance is judged on its U (every term, k = 2) with its decision rule instead of the
  /// filter's 2 sigma (tolerance_met / tolerance_not_met say so), and a Monte Carlo check that
  /// found the filter's sigma too small is a warning (filter_sigma_too_small); when it could not
  /// be computed, a warning says why (budget_not_computed). Not owned; must outlive the call.
  const UncertaintyBudget* budget = nullptr;
  VerdictThresholds thresholds;
};

/// Fills the verdict inputs that a live session's link summary carries (the "link" object of
/// its JSON, LiveSession::linkJson): the clock fits with 3 pairs or more (clock), the IMU
/// clock's rate (imuClock) and the faulty IMU samples. Missing or ill-typed members are left out.
void addLinkVerdictInputs(VerdictOptions& opt, const nlohmann::json& link);

/// The verdict of a run.
Verdict computeVerdict(const RunResult& r, const VerdictOptions& opt = {});

/// "PASS", "FAIL", "INCONCLUSIVE"; "info", "warning", "fail", "inconclusive".
const char* verdictStatusName(Verdict::Status s);
const char* verdictSeverityName(VerdictReason::Severity s);
/// {"status", "reasons": [{"code", "severity", "message", "states": [...]}]}
nlohmann::json verdictJson(const Verdict& v);
/// One line for a human: "verdict: FAIL - nis_too_large: ...; ..." (Info reasons left out).
std::string verdictLine(const Verdict& v);

// kCoverageFactor, the k of U = k sigma in every result StarCal reports: core/chi2.h.

/// The decimals that show U to two significant digits (never negative): 3.14 -> 1, 0.0314 -> 3, 194 -> 0.
int uncertaintyDecimals(double U);
/// "v" rounded to the decimal place of U's second significant digit, with its sign: (-26.437, 3.14) -> "-26.4".
std::string roundedToUncertainty(double v, double U);

/// The result banner of a run, the same in the CLI summary, the window and page 1 of the report:
///   alpha_x = -26.4" = -0.440' +- 3.1" (U, k = 2)        (one line per axis)
///   tolerance U <= 10" (k = 2): met | not met: alpha_z U = 194"
///   verdict: PASS - weakly_observable: <first reason's message>
/// With truth unknown (replay, live) nothing changes: the banner never shows the truth. With a
/// computed uncertainty budget, U is the budget's (every term, k = 2) and the tolerance line
/// applies its decision rule (a guard band is named); otherwise U = 2 sigma of the filter.
std::vector<std::string> resultBannerLines(const RunResult& r, const Verdict& v, double alphaTolerance,
                                           const UncertaintyBudget* budget = nullptr);
/// The banner's numbers for the summary JSON: {"alpha_arcsec": [x, y, z], "u_arcsec": [...],
/// "u_filter_arcsec": [...], "u_from": "uncertainty_budget" | "filter", "coverage_factor": 2,
/// "alpha_tolerance_arcsec": T, "converged": bool}.
nlohmann::json resultJson(const RunResult& r, double alphaTolerance, const UncertaintyBudget* budget = nullptr);
/// U (k = 2) of state i as the banner states it: the budget's when computed, else 2 sigma.
double expandedUncertainty(const RunResult& r, int i, const UncertaintyBudget* budget = nullptr);
/// The reason the banner shows: the first one that is not Info, else the first one (null if none).
const VerdictReason* firstVerdictReason(const Verdict& v);
/// What the banner adds under its verdict line (the window and the certificate list every reason
/// besides; the CLI prints verdictLine):
///   on PASS: "not calibrated by this run: eps_x 1.44-fold, ... (sigma shrank less than 2-fold)"
///     when the weakly_observable reason names states;
///   on INCONCLUSIVE: "next step: <nextStep>" when nextStep is not empty.
std::vector<std::string> resultBannerNotes(const Verdict& v, const std::string& nextStep = std::string());

/// Per-state sigma targets "NAME=VALUE[,NAME=VALUE...]" in reporting units (stateUnit), e.g.
/// "alpha_z=0.5,eps_x=0.01"; returns SI, 0 where not given. InputError for a bad spec.
StateVec parseSigmaTargets(std::string_view spec);

// The chi-square helpers (regularizedGammaP, chi2Cdf, normalQuantile, chi2Quantile): core/chi2.h.

}  // namespace starcal
