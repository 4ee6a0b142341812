// SPDX-License-Identifier: GPL-3.0-or-later
#include "verdict.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <nlohmann/json.hpp>

#include "chi2.h"
#include "error.h"
#include "noise/noise_check.h"
#include "observability.h"
#include "plan.h"
#include "uncertainty_budget.h"
#include "units.h"

namespace starcal {

using nlohmann::json;

namespace {

template <typename... A>
std::string fmt(const char* f, A... a) {
  char buf[512];
  std::snprintf(buf, sizeof buf, f, a...);
  return buf;
}

int rank(VerdictReason::Severity s) {
  switch (s) {
    case VerdictReason::Severity::Fail: return 0;
    case VerdictReason::Severity::Inconclusive: return 1;
    case VerdictReason::Severity::Warning: return 2;
    case VerdictReason::Severity::Info: return 3;
  }
  return 3;
}

/// Mean and variance of X | X <= g for X chi-square with k degrees of freedom (g <= 0: no gate).
/// E[X 1{X<g}] = k F_{k+2}(g), E[X^2 1{X<g}] = k (k+2) F_{k+4}(g), since x f_k(x) = k f_{k+2}(x).
std::pair<double, double> truncatedChi2Moments(int k, double g) {
  const double kk = k;
  if (!(g > 0)) return {kk, 2.0 * kk};
  const double inside = chi2Cdf(g, kk);
  if (!(inside > 0)) return {kk, 2.0 * kk};
  const double m1 = kk * chi2Cdf(g, kk + 2) / inside;
  const double m2 = kk * (kk + 2) * chi2Cdf(g, kk + 4) / inside;
  return {m1, std::max(0.0, m2 - m1 * m1)};
}

using S = VerdictReason::Severity;
using Args = std::vector<std::string>;

/// What the data cannot show but the scenario can: a consistent mis-mapping of the axes (an frd IMU
/// and its tracker read as rfu) calibrates to a consistent wrong answer (docs/verdict.md, "Axis
/// maps"). (a) The coarse alignment's vertical in m against the one of the attitude the plan
/// states for that time; (b) the installation estimate against its prior (centre 0, the initial
/// sigma).
void axisMapReasons(const RunResult& r, const std::optional<StateVec>& sigma0, const VerdictThresholds& th,
                    std::vector<VerdictReason>& out) {
  const std::string maps = "the axis maps (--imu-axes, --star-axes) are the likely cause";
  if (r.alignment) {
    Mat3 stated = eulerToDcm(r.scenario.plan.initialAttitude);
    try {
      stated = Trajectory(r.scenario.plan).attitude(r.alignment->t);
    } catch (const std::exception&) {  // a plan that cannot be compiled here: its initial attitude
    }
    const Vec3 upStated = stated.transpose() * Vec3::UnitZ(), upFound = r.alignment->C_n_m.transpose() * Vec3::UnitZ();
    const double tilt = std::atan2(upStated.cross(upFound).norm(), upStated.dot(upFound));
    if (tilt > th.maxAlignmentTilt) {
      const Euler es = dcmToEuler(stated), ef = dcmToEuler(r.alignment->C_n_m);
      const double d = units::kDeg;
      out.push_back(VerdictReason{
          "alignment_tilt_far",
          S::Fail,
          fmt("the alignment found the IMU %.1f deg from the vertical the scenario states (pitch %.1f, roll %.1f deg "
              "stated; pitch %.1f, roll %.1f deg found; limit %.0f deg): ",
              tilt / d, es.pitch / d, es.roll / d, ef.pitch / d, ef.roll / d, th.maxAlignmentTilt / d) +
              maps + ", or the scenario's initial attitude",
          {},
          Args{fmt("%.1f", tilt / d), fmt("%.1f", es.pitch / d), fmt("%.1f", es.roll / d), fmt("%.1f", ef.pitch / d),
               fmt("%.1f", ef.roll / d), fmt("%.0f", th.maxAlignmentTilt / d)}});
    }
  }
  if (sigma0 && th.maxInstallationPriorSigmas > 0) {
    std::vector<std::string> far;
    std::string detail;
    for (int i = kAlpha; i < kAlpha + 3; ++i) {
      const double p = (*sigma0)[i];
      if (!(p > 0) || !(std::abs(r.finalEst[i]) > th.maxInstallationPriorSigmas * p)) continue;
      far.emplace_back(kStateNames[i]);
      detail += fmt("%s%s %+.5g\" = %.3g x %.4g\"", detail.empty() ? "" : ", ", std::string(kStateNames[i]).c_str(),
                    r.finalEst[i] / units::kArcsec, std::abs(r.finalEst[i]) / p, p / units::kArcsec);
    }
    if (!far.empty())
      out.push_back(VerdictReason{"installation_outside_prior", S::Fail,
                                  fmt("the installation estimate is far outside its stated prior (more than %.3g "
                                      "sigma): ",
                                      th.maxInstallationPriorSigmas) +
                                      detail + ": " + maps + ", or the stated installation prior is too small",
                                  far, Args{fmt("%.3g", th.maxInstallationPriorSigmas), detail}});
  }
}

/// The time-offset state and its searches (core/time_offset_search.h).
void timeOffsetReasons(const RunResult& r, const VerdictThresholds& th, std::vector<VerdictReason>& out) {
  if (!r.timeOffset) return;
  const TimeOffsetReport& t = *r.timeOffset;
  const TimeOffsetFinding* reset = nullptr;
  for (const TimeOffsetFinding& f : t.findings) {
    if (f.excluded && f.atEdge) {
      out.push_back(VerdictReason{
          "time_offset_beyond_prior",
          S::Fail,
          fmt("the star frames of the turn at t = %.1f-%.1f s fit best with star times %+.0f ms off the IMU's, the end "
              "of the range searched (+-%.0f ms): the star-IMU time offset lies beyond it and was not found; relate "
              "the "
              "clocks (TIME_SYNC, or the star log's --star-offset-ms)",
              f.turnStart, f.turnEnd, f.best * 1e3, t.maxOffset * 1e3),
          {},
          Args{"edge", fmt("%.1f", f.turnStart), fmt("%.1f", f.turnEnd), fmt("%+.0f", f.best * 1e3),
               fmt("%.0f", t.maxOffset * 1e3)}});
      return;
    }
    if (f.excluded && !f.reset) {
      out.push_back(VerdictReason{
          "time_offset_beyond_prior",
          S::Fail,
          fmt("the star frames of the turn at t = %.1f-%.1f s say the star times are %+.1f ms off the IMU's, but the "
              "time-offset state had settled at %+.2f +- %.2f ms: the offset changed (a star clock drifting against "
              "the IMU's?), the star times are not trustworthy; relate the clocks (TIME_SYNC)",
              f.turnStart, f.turnEnd, f.best * 1e3, f.held * 1e3, f.heldSigma * 1e3),
          {},
          Args{"changed", fmt("%.1f", f.turnStart), fmt("%.1f", f.turnEnd), fmt("%+.1f", f.best * 1e3),
               fmt("%+.2f", f.held * 1e3), fmt("%.2f", f.heldSigma * 1e3)}});
      return;
    }
    if (f.reset) reset = &f;
  }
  if (reset) {
    const double dev = std::abs(t.estimate - reset->best);
    const double tol = th.timeOffsetAgreeSigmas * std::hypot(reset->sigma, t.sigma);
    const bool agree = dev <= tol;
    const Args a{agree ? "found" : "disagree", fmt("%+.1f", reset->best * 1e3), fmt("%.1f", reset->turnStart),
                 fmt("%.1f", reset->turnEnd),  fmt("%.0f", t.prior * 1e3),      fmt("%+.2f", t.estimate * 1e3),
                 fmt("%.2f", t.sigma * 1e3)};
    std::string msg =
        fmt("the star times are %+.1f ms off the IMU's (search after the turn at t = %.1f-%.1f s), "
            "beyond the time-offset state's prior of %.0f ms; ",
            reset->best * 1e3, reset->turnStart, reset->turnEnd, t.prior * 1e3);
    if (agree)
      msg +=
          fmt("the state restarted there and ended at %+.2f +- %.2f ms (the stars of that turn were lost: relate "
              "the clocks, TIME_SYNC or the star log's --star-offset-ms)",
              t.estimate * 1e3, t.sigma * 1e3);
    else
      msg +=
          fmt("the state restarted there but ended at %+.2f +- %.2f ms, which disagrees: the star times are not "
              "trustworthy",
              t.estimate * 1e3, t.sigma * 1e3);
    out.push_back(VerdictReason{"time_offset_beyond_prior", agree ? S::Warning : S::Fail, msg, {}, a});
    return;
  }
  if (t.prior > 0 && t.sigma > th.timeOffsetUndeterminedFraction * t.prior)
    out.push_back(
        VerdictReason{"time_offset_not_checked",
                      S::Warning,
                      fmt("the star-IMU time offset was not determined (%+.1f +- %.1f ms against a prior of %.0f ms): "
                          "no star was seen "
                          "while the body turned, so an offset beyond the prior would go unseen",
                          t.estimate * 1e3, t.sigma * 1e3, t.prior * 1e3),
                      {},
                      Args{fmt("%+.1f", t.estimate * 1e3), fmt("%.1f", t.sigma * 1e3), fmt("%.0f", t.prior * 1e3)}});
}

}  // namespace

// ---- star update statistics ----

void StarUpdateStats::add(double t, double nis, int dof, bool accepted) {
  if (frames_ == 0 || t != lastT_) ++frames_;
  lastT_ = t;
  if (!accepted) ++rejected_;
  runs(t, accepted);
  if (frames_ <= burnIn_) {
    ++burnInN_;
    return;
  }
  if (!accepted) {
    ++rejectedLate_;
    return;
  }
  ++n_;
  dof_ += dof;
  nis_ += nis;
  const int k = std::max(1, dof);
  if (k != cachedDof_) {
    cachedDof_ = k;
    cached_ = truncatedChi2Moments(k, gate_);
  }
  expSum_ += cached_.first;
  expVar_ += cached_.second;
}

void StarUpdateStats::runs(double t, bool accepted) {
  if (accepted) {
    runN_ = runFrames_ = 0;
    return;
  }
  if (runN_ == 0) {
    runStart_ = t;
    runFrames_ = 1;
  } else if (t != runLastT_) {
    ++runFrames_;
  }
  runLastT_ = t;
  ++runN_;
  if (runFrames_ > runMaxFrames_ || (runFrames_ == runMaxFrames_ && runN_ > runMaxN_)) {
    runMaxFrames_ = runFrames_;
    runMaxN_ = runN_;
    runMaxStart_ = runStart_;
  }
}

StarUpdateStats StarUpdateStats::of(const std::vector<InnovationRow>& rows, double gateChi2) {
  StarUpdateStats s(gateChi2);
  for (const InnovationRow& r : rows) s.add(r);
  return s;
}

std::pair<double, double> StarUpdateStats::interval(double p) const {
  if (n_ == 0 || !(expVar_ > 0)) return {expSum_, expSum_};
  // Sum ~ c chi2(nu) with the same mean and variance: c = V / (2 M), nu = 2 M^2 / V.
  const double c = expVar_ / (2.0 * expSum_), nu = 2.0 * expSum_ * expSum_ / expVar_;
  const double lo = 0.5 * (1.0 - p), hi = 1.0 - lo;
  return {c * chi2Quantile(lo, nu), c * chi2Quantile(hi, nu)};
}

// ---- the verdict ----

double ImuClockRate::biasBound() const {
  if (!fitted || samples == 0 || samplesOnTai >= samples) return 0.0;
  const double n = static_cast<double>(samples);
  const double stated = static_cast<double>(std::min(samplesStated, samples - samplesOnTai)) / n;
  const double left = 1.0 - static_cast<double>(samplesOnTai) / n - stated;
  return (std::abs(driftPpm) * left + std::abs(driftPpm - statedPpm.value_or(0.0)) * stated) * 1e-6 * units::kG0;
}

void addLinkVerdictInputs(VerdictOptions& opt, const nlohmann::json& link) {
  using nlohmann::json;
  if (!link.is_object()) return;
  if (link.contains("session") && link["session"].is_object()) {
    const json& ss = link["session"];
    if (ss.contains("imu_samples") && ss["imu_samples"].is_number_unsigned() && ss.contains("imu_samples_faulty") &&
        ss["imu_samples_faulty"].is_number_unsigned()) {
      opt.imuSamples = ss["imu_samples"].get<std::uint64_t>();
      opt.imuSamplesFaulty = ss["imu_samples_faulty"].get<std::uint64_t>();
    }
  }
  const json* ts = link.contains("time_sync") && link["time_sync"].is_object() ? &link["time_sync"] : nullptr;
  const json* src = ts && ts->contains("sources") && (*ts)["sources"].is_array() ? &(*ts)["sources"] : nullptr;
  if (!src) return;
  const auto number = [](const json& o, const char* k) { return o.contains(k) && o[k].is_number(); };
  for (const json& e : *src) {
    if (!e.is_object() || !e.value("fitted", false) || !number(e, "pairs_in_fit") ||
        e["pairs_in_fit"].get<double>() < 3 || !number(e, "residual_rms_ns"))
      continue;
    opt.clock.push_back({"source " + e.value("source", json(0)).dump(), e["residual_rms_ns"].get<double>()});
  }
  // The IMU's clock: on which time base, its fitted or stated rate, the samples put on TAI.
  const json* sess = link.contains("session") && link["session"].is_object() ? &link["session"] : nullptr;
  if (!sess || !number(*ts, "imu_source") || !number(*ts, "imu_time_base") || !number(*sess, "imu_samples") ||
      !number(*sess, "imu_samples_tai_rate"))
    return;
  ImuClockRate c;
  c.deviceClock = (*ts)["imu_time_base"] == 0;
  c.samples = (*sess)["imu_samples"].get<std::uint64_t>();
  c.samplesOnTai = (*sess)["imu_samples_tai_rate"].get<std::uint64_t>();
  if (number(*sess, "imu_samples_stated_rate"))
    c.samplesStated = (*sess)["imu_samples_stated_rate"].get<std::uint64_t>();
  if (number(*ts, "imu_clock_ppm_stated")) c.statedPpm = (*ts)["imu_clock_ppm_stated"].get<double>();
  for (const json& e : *src) {
    // A fit of the IMU's source on the clock its data use (pairs of another clock relate nothing).
    if (!e.is_object() || !number(e, "source") || e["source"] != (*ts)["imu_source"] || !e.value("fitted", false) ||
        !number(e, "drift_ppm") || !number(e, "time_base") || e["time_base"] != (*ts)["imu_time_base"])
      continue;
    c.fitted = true;
    c.driftPpm = e["drift_ppm"].get<double>();
  }
  opt.imuClock = c;
}

namespace {

/// Appends one reason to the verdict's list.
void add(std::vector<VerdictReason>& out, const std::string& code, VerdictReason::Severity s, const std::string& msg,
         std::vector<std::string> states = {}, std::vector<std::string> args = {}) {
  out.push_back(VerdictReason{code, s, msg, std::move(states), std::move(args)});
}

/// A count as a reason's argument.
std::string u(std::uint64_t n) { return std::to_string(n); }

/// Stopped or incomplete: the run stopped before its end, or its data end before the plan's.
void completenessReasons(const RunResult& r, const VerdictOptions& opt, std::vector<VerdictReason>& out) {
  const VerdictThresholds& th = opt.thresholds;
  if (r.cancelled || !opt.stopReason.empty())
    add(out, "run_stopped", S::Inconclusive,
        "the run was stopped before its end" + (opt.stopReason.empty() ? std::string() : " (" + opt.stopReason + ")"),
        {}, Args{opt.stopReason});
  const double planEnd = opt.planDuration > 0 ? opt.planDuration : (r.spans.empty() ? 0.0 : r.spans.back().end);
  if (planEnd > 0 && r.endTime < planEnd - th.planEndTolerance)
    add(out, "plan_incomplete", S::Inconclusive, fmt("the data end at %.1f s, the plan at %.1f s", r.endTime, planEnd),
        {}, Args{fmt("%.1f", r.endTime), fmt("%.1f", planEnd)});
}

/// The star updates made: used and rejected. Attitude measurements (STAR_ATTITUDE) count as star
/// updates.
std::pair<std::uint64_t, std::uint64_t> starUpdatesUsedRejected(const RunResult& r) {
  return {r.counters.starsUsed + r.counters.attitudesUsed, r.counters.starsRejected + r.counters.attitudesRejected};
}

/// Stars used and rejected.
void starsUsedReasons(const RunResult& r, const VerdictThresholds& th, std::vector<VerdictReason>& out) {
  const auto [used, rej] = starUpdatesUsedRejected(r);
  if (used == 0) {
    add(out, "no_stars_used", S::Fail,
        rej == 0
            ? std::string("no star update was made: nothing calibrated alpha")
            : fmt("all %llu star updates were rejected by the innovation gate", static_cast<unsigned long long>(rej)),
        {}, rej == 0 ? Args{} : Args{u(rej)});
  } else {
    const double fr = static_cast<double>(rej) / static_cast<double>(used + rej);
    const std::string msg =
        fmt("%.1f %% of the star updates rejected (%llu of %llu)", 100.0 * fr, static_cast<unsigned long long>(rej),
            static_cast<unsigned long long>(used) + static_cast<unsigned long long>(rej));
    const Args a{fmt("%.1f", 100.0 * fr), u(rej), u(used + rej)};
    if (1.0 - fr < th.minUsedFraction)
      add(out, "stars_used_fraction_low", S::Fail, msg + fmt(": fewer than %.0f %% used", 100.0 * th.minUsedFraction),
          {}, Args{a[0], a[1], a[2], fmt("%.0f", 100.0 * th.minUsedFraction)});
    else if (rej > 0)
      add(out, "stars_rejected", fr >= th.rejectedWarnFraction ? S::Warning : S::Info, msg, {}, a);
  }
}

/// NIS consistency of the accepted star updates after the filter's start-up.
void starNisReasons(const RunResult& r, const StarUpdateStats& st, const VerdictThresholds& th,
                    std::vector<VerdictReason>& out) {
  if (st.updates() < th.minNisUpdates) {
    const auto [used, rej] = starUpdatesUsedRejected(r);
    if (used + rej > 0)
      add(out, "nis_not_tested", S::Info,
          fmt("%llu accepted star updates after the first %llu star frames: too few for a NIS test (at least %llu)",
              static_cast<unsigned long long>(st.updates()), static_cast<unsigned long long>(st.burnInFrames()),
              static_cast<unsigned long long>(th.minNisUpdates)),
          {}, Args{u(st.updates()), u(st.burnInFrames()), u(th.minNisUpdates)});
    return;
  }
  const auto [lo, hi] = st.interval(th.nisProbability);
  const double k = st.dofSum();
  const double mean = st.nisSum() / k;
  std::string msg =
      fmt("NIS mean %.3f per degree of freedom over %llu accepted star updates, %.0f %% interval [%.3f, %.3f]", mean,
          static_cast<unsigned long long>(st.updates()), 100.0 * th.nisProbability, lo / k, hi / k);
  if (st.gate() > 0) msg += fmt(" (chi-square truncated at the gate %.3g)", st.gate());
  if (st.burnInUpdates() > 0)
    msg += fmt("; the %llu updates of the first %llu star frames left out (filter start-up)",
               static_cast<unsigned long long>(st.burnInUpdates()), static_cast<unsigned long long>(st.burnInFrames()));
  // mean, updates, probability %, interval, gate ("" = none), start-up updates and frames ("" = none)
  const Args a{fmt("%.3f", mean),
               u(st.updates()),
               fmt("%.0f", 100.0 * th.nisProbability),
               fmt("%.3f", lo / k),
               fmt("%.3f", hi / k),
               st.gate() > 0 ? fmt("%.3g", st.gate()) : std::string(),
               st.burnInUpdates() > 0 ? u(st.burnInUpdates()) : std::string(),
               u(st.burnInFrames())};
  if (st.nisSum() > hi)
    add(out, "nis_too_large", S::Fail,
        msg + ": the innovations are larger than the filter expects (R or Q too small, or a model error)", {}, a);
  else if (st.nisSum() < lo)
    // Conservative, not wrong: the estimate is at least as good as its sigma says.
    add(out, "nis_too_small", S::Warning,
        msg +
            ": the innovations are smaller than the filter expects (R too large or "
            "covariance inflated: the sigmas are pessimistic)",
        {}, a);
  else
    add(out, "nis_consistent", S::Info, msg, {}, a);
}

/// The longest run of consecutive rejected star updates.
void rejectedRunReasons(const StarUpdateStats& st, const VerdictThresholds& th, std::vector<VerdictReason>& out) {
  if (st.longestRejectedRunFrames() > th.maxRejectedRunFrames)
    add(out, "rejected_run_long", S::Fail,
        fmt("%llu consecutive star updates rejected over %llu star frames from t = %.1f s (limit %llu frames)",
            static_cast<unsigned long long>(st.longestRejectedRun()),
            static_cast<unsigned long long>(st.longestRejectedRunFrames()), st.longestRejectedRunStart(),
            static_cast<unsigned long long>(th.maxRejectedRunFrames)),
        {},
        Args{u(st.longestRejectedRun()), u(st.longestRejectedRunFrames()), fmt("%.1f", st.longestRejectedRunStart()),
             u(th.maxRejectedRunFrames)});
}

/// The zero-velocity updates, judged as the stars are: their NIS sum over N updates of 3 dof is
/// chi-square with 3N dof for a consistent filter (no gate). Too large FAILs: the velocity
/// residuals are larger than the model allows (an accelerometer scale error the bias cannot
/// absorb, a moving base, a wrong gravity or site). Too small is only said: the reference is
/// exact on a static base and zero_velocity.sigma_m_s is an upper bound, so a live session has
/// a small NIS by design (docs/verdict.md).
void velocityNisReasons(const RunResult& r, const VerdictThresholds& th, std::vector<VerdictReason>& out) {
  const std::uint64_t nv = r.counters.velocityUpdates;
  if (nv > 0 && nv < th.minNisUpdates) {
    add(out, "velocity_nis_not_tested", S::Info,
        fmt("%llu zero-velocity updates: too few for a NIS test (at least %llu)", static_cast<unsigned long long>(nv),
            static_cast<unsigned long long>(th.minNisUpdates)),
        {}, Args{u(nv), u(th.minNisUpdates)});
    return;
  }
  if (nv == 0) return;
  const double k = 3.0 * static_cast<double>(nv), sum = r.counters.velocityNisSum;
  const double lo = chi2Quantile(0.5 * (1.0 - th.nisProbability), k),
               hi = chi2Quantile(1.0 - 0.5 * (1.0 - th.nisProbability), k);
  const std::string msg =
      fmt("zero-velocity NIS mean %.3f per degree of freedom over %llu updates, %.0f %% interval [%.3f, %.3f]", sum / k,
          static_cast<unsigned long long>(nv), 100.0 * th.nisProbability, lo / k, hi / k);
  const Args a{fmt("%.3f", sum / k), u(nv), fmt("%.0f", 100.0 * th.nisProbability), fmt("%.3f", lo / k),
               fmt("%.3f", hi / k)};
  static const char* kLarge =
      ": the velocity residuals are larger than the filter expects (an accelerometer scale or axis error, a moving "
      "base, or zero_velocity.sigma_m_s too small)";
  // The same test on each window of kVelocityNisWindow updates, against the upper bound that
  // holds for all of them together (Bonferroni): measured, 300 ppm of z scale error gave 1.006
  // per dof over the run (inside [0.934, 1.068], the clean run 0.051) but 5.20 over the 100 s
  // after the roll at 500 s.
  const std::uint64_t nw = r.counters.velocityNisWindows;
  const double kw = 3.0 * static_cast<double>(kVelocityNisWindow);
  const double hiW = nw >= 2 ? chi2Quantile(1.0 - 0.5 * (1.0 - th.nisProbability) / static_cast<double>(nw), kw) : 0;
  const double mx = r.counters.velocityNisWindowMax;
  if (!(sum <= hi)) {  // NaN too: a poisoned velocity update is never consistent
    add(out, "velocity_nis_too_large", S::Fail, msg + kLarge, {}, a);
  } else if (nw >= 2 && !(mx <= hiW)) {
    add(out, "velocity_nis_too_large", S::Fail,
        fmt("zero-velocity NIS mean %.3f per degree of freedom over the %llu updates from t = %.1f s to %.1f s, "
            "above "
            "%.3f (the %.0f %% bound over %llu windows of %llu updates)",
            mx / kw, static_cast<unsigned long long>(kVelocityNisWindow), r.counters.velocityNisWindowMaxStart,
            r.counters.velocityNisWindowMaxEnd, hiW / kw, 100.0 * th.nisProbability,
            static_cast<unsigned long long>(nw), static_cast<unsigned long long>(kVelocityNisWindow)) +
            kLarge,
        {},
        Args{fmt("%.3f", mx / kw), u(kVelocityNisWindow), fmt("%.1f", r.counters.velocityNisWindowMaxStart),
             fmt("%.1f", r.counters.velocityNisWindowMaxEnd), fmt("%.3f", hiW / kw),
             fmt("%.0f", 100.0 * th.nisProbability), u(nw)});
  } else if (sum < lo)
    add(out, "velocity_nis_small", S::Info,
        msg +
            ": smaller than zero_velocity.sigma_m_s implies (an upper bound: the reference is exact on a static "
            "base)",
        {}, a);
  else
    add(out, "velocity_nis_consistent", S::Info, msg, {}, a);
}

/// IMU samples the sensor itself flagged wrong (GYRO_FAULT, ACCEL_FAULT, saturated): they were
/// integrated like the others, so any is a warning, and more than th.imuFaultFailShare a FAIL.
void imuFaultReasons(const VerdictOptions& opt, std::vector<VerdictReason>& out) {
  const VerdictThresholds& th = opt.thresholds;
  if (opt.imuSamplesFaulty == 0) return;
  const double share = static_cast<double>(opt.imuSamplesFaulty) /
                       static_cast<double>(std::max<std::uint64_t>(opt.imuSamples, opt.imuSamplesFaulty));
  const bool fail = share > th.imuFaultFailShare;
  add(out, "imu_samples_faulty", fail ? S::Fail : S::Warning,
      fmt("%llu of %llu IMU samples (%.3g %%) flagged GYRO_FAULT, ACCEL_FAULT or saturated by the sensor were used",
          static_cast<unsigned long long>(opt.imuSamplesFaulty), static_cast<unsigned long long>(opt.imuSamples),
          100.0 * share) +
          (fail ? fmt(": more than %.3g %%, the estimate cannot be trusted", 100.0 * th.imuFaultFailShare)
                : std::string()),
      {},
      Args{u(opt.imuSamplesFaulty), u(opt.imuSamples), fmt("%.3g", 100.0 * share),
           fmt("%.3g", 100.0 * th.imuFaultFailShare), fail ? "fail" : "warning"});
}

/// The initial sigma: the caller's, else the history's first row when it is at t = 0.
std::optional<StateVec> initialSigmaOf(const RunResult& r, const VerdictOptions& opt) {
  std::optional<StateVec> sigma0 = opt.sigma0;
  if (!sigma0 && !r.history.empty() && r.history.front().t == 0.0) sigma0 = r.history.front().sigma;
  return sigma0;
}

/// The requested sigma targets: every state with a target must end at or below it.
void targetReasons(const RunResult& r, const VerdictOptions& opt, std::vector<VerdictReason>& out) {
  std::vector<std::string> missed;
  std::string detail;
  for (int i = 0; i < kNumStates; ++i) {
    if (!(opt.target[i] > 0)) continue;
    if (!(r.finalSigma[i] <= opt.target[i])) {
      missed.emplace_back(kStateNames[i]);
      detail += fmt("%s%s %.4g > %.4g %s", detail.empty() ? "" : ", ", std::string(kStateNames[i]).c_str(),
                    r.finalSigma[i] * stateScale(i), opt.target[i] * stateScale(i), std::string(stateUnit(i)).c_str());
    }
  }
  if (!missed.empty())
    add(out, "target_not_reached", S::Inconclusive, "final sigma above the target: " + detail, missed, Args{detail});
  else
    add(out, "targets_reached", S::Info, "every requested sigma target was reached");
}

/// The default observability rule, the shrinking of the sigmas from their initial values.
///
/// alpha is what the calibration is for: each axis must shrink alphaObservabilityFactor-fold
/// (20). A weaker shrink is what a plan that does not observe an axis still gets from the
/// others: on a hold-only plan alpha_z falls 1200" -> 141" (8.5-fold) only because the sum
/// phi_U + alpha_z is seen and phi_U's prior is smaller; on the boresight star of group 3
/// alpha_z falls 12-fold. Determined axes shrink several hundred-fold (paper-group1: 900-fold).
/// eps and nabla not shrinking observabilityFactor-fold is a warning: with the paper's noise
/// the gyro drifts shrink only about 1.4-fold in 1000 s (docs/results.md).
void observabilityReasons(const RunResult& r, const StateVec& sigma0, const VerdictThresholds& th,
                          std::vector<VerdictReason>& out) {
  std::vector<std::string> weakAlpha, weakOther;
  std::string detailAlpha, detailOther, argAlpha, argOther;  // arg*: "alpha_z 8.5" (without "-fold")
  for (const ObservabilityStatus& s : observabilityStatus(sigma0, r.finalSigma, th.observabilityFactor)) {
    if (s.state < kEps) continue;
    const std::string name(kStateNames[s.state]);
    if (s.state >= kAlpha) {
      if (s.degree >= th.alphaObservabilityFactor) continue;
      weakAlpha.push_back(name);
      detailAlpha += fmt("%s%s %.3g-fold", detailAlpha.empty() ? "" : ", ", name.c_str(), s.degree);
      argAlpha += fmt("%s%s %.3g", argAlpha.empty() ? "" : ", ", name.c_str(), s.degree);
    } else if (!s.observable) {
      weakOther.push_back(name);
      detailOther += fmt("%s%s %.2f-fold", detailOther.empty() ? "" : ", ", name.c_str(), s.degree);
      argOther += fmt("%s%s %.2f", argOther.empty() ? "" : ", ", name.c_str(), s.degree);
    }
  }
  if (!weakAlpha.empty())
    add(out, "not_observable", S::Inconclusive,
        "sigma shrank only " + detailAlpha +
            fmt(" from its initial value (at least %.3g-fold expected; the plan or the star data did not make these "
                "states observable)",
                th.alphaObservabilityFactor),
        weakAlpha, Args{argAlpha, fmt("%.3g", th.alphaObservabilityFactor)});
  if (!weakOther.empty())
    add(out, "weakly_observable", S::Warning,
        fmt("sigma shrank less than %.3g-fold from its initial value: ", th.observabilityFactor) + detailOther,
        weakOther, Args{fmt("%.3g", th.observabilityFactor), argOther});
  if (weakAlpha.empty() && weakOther.empty())
    add(out, "observable", S::Info,
        fmt("every alpha sigma shrank at least %.3g-fold, every eps and nabla sigma at least %.3g-fold",
            th.alphaObservabilityFactor, th.observabilityFactor),
        {}, Args{fmt("%.3g", th.alphaObservabilityFactor), fmt("%.3g", th.observabilityFactor)});
}

/// Targets, or the default observability rule.
void sigmaShrinkReasons(const RunResult& r, const VerdictOptions& opt, const std::optional<StateVec>& sigma0,
                        std::vector<VerdictReason>& out) {
  if ((opt.target.array() > 0).any())
    targetReasons(r, opt, out);
  else if (!sigma0)
    add(out, "observability_not_checked", S::Info, "no initial sigma: the shrinking of the sigmas was not checked");
  else
    observabilityReasons(r, *sigma0, opt.thresholds, out);
}

/// The operator's tolerance on alpha: U = k sigma on every axis, or the budget's U with its
/// decision rule (budget: the computed budget, else null).
void alphaToleranceReasons(const RunResult& r, const VerdictOptions& opt, const UncertaintyBudget* budget,
                           std::vector<VerdictReason>& out) {
  if (!(opt.alphaTolerance > 0)) return;
  std::vector<std::string> over;
  std::string detail;
  const double accept =
      budget ? std::min(opt.alphaTolerance, budget->acceptance) : opt.alphaTolerance;  // the largest U accepted
  for (int i = kAlpha; i < kAlpha + 3; ++i) {
    const double U = budget ? budget->expanded[i] : kCoverageFactor * r.finalSigma[i];
    if (U <= accept) continue;
    over.emplace_back(kStateNames[i]);
    const double Ua = U / units::kArcsec;  // two significant digits, as the banner shows it
    detail += fmt("%s%s U = %.*f\"", detail.empty() ? "" : ", ", std::string(kStateNames[i]).c_str(),
                  uncertaintyDecimals(Ua), Ua);
  }
  // With a budget: which U and which rule ("" without one).
  std::string how;
  if (budget)
    how = budget->rule == DecisionRule::GuardBand ? fmt(", uncertainty budget, guard band %.4g\": U <= %.4g\"",
                                                        budget->guardBand / units::kArcsec, accept / units::kArcsec)
                                                  : std::string(", uncertainty budget, simple acceptance");
  const std::string tol = fmt("%.4g", opt.alphaTolerance / units::kArcsec);
  // args: the tolerance, [the axes over it,] the guard band and the largest U accepted (arcsec),
  // then the rule ("" without a budget, "simple_acceptance", "guard_band").
  const std::string rule = !budget ? "" : budget->rule == DecisionRule::GuardBand ? "guard_band" : "simple_acceptance";
  const std::string gb = budget ? fmt("%.4g", budget->guardBand / units::kArcsec) : std::string();
  const std::string ac = fmt("%.4g", accept / units::kArcsec);
  if (!over.empty())
    add(out, "tolerance_not_met", S::Inconclusive,
        "alpha has not converged to the tolerance U <= " + tol + "\" (k = 2" + how + "): " + detail, over,
        Args{tol, detail, gb, ac, rule});
  else
    add(out, "tolerance_met", S::Info, "every alpha axis converged to U <= " + tol + "\" (k = 2" + how + ")", {},
        Args{tol, gb, ac, rule});
}

/// The budget's Monte Carlo check of the filter's sigma: the states whose NEES is above its band.
void monteCarloNeesReasons(const UncertaintyBudget* budget, std::vector<VerdictReason>& out) {
  if (!budget || budget->monteCarloRuns <= 0) return;
  std::vector<std::string> low;
  std::string detail;
  for (int i = kEps; i < kNumStates; ++i) {
    if (budget->neesConsistent[i]) continue;
    low.emplace_back(kStateNames[i]);
    detail += fmt("%s%s %.3g", detail.empty() ? "" : ", ", std::string(kStateNames[i]).c_str(), budget->nees[i]);
  }
  if (!low.empty())
    add(out, "filter_sigma_too_small", S::Warning,
        fmt("the Monte Carlo check of this plan (%d runs) found the filter's sigma too small: NEES ",
            budget->monteCarloRuns) +
            detail + fmt(" above %.3g (95 %% band); the budget scales those sigmas by sqrt(NEES)", budget->neesHigh),
        low, Args{fmt("%d", budget->monteCarloRuns), detail, fmt("%.3g", budget->neesHigh)});
}

/// The uncertainty budget: not computed, the tolerance on alpha, and its Monte Carlo check.
void budgetReasons(const RunResult& r, const VerdictOptions& opt, std::vector<VerdictReason>& out) {
  const UncertaintyBudget* budget = opt.budget && opt.budget->computed ? opt.budget : nullptr;
  if (opt.budget && !opt.budget->computed)
    add(out, "budget_not_computed", S::Warning,
        "the uncertainty budget could not be computed (" + opt.budget->error +
            "): U is the filter's 2 sigma alone, without the inputs it takes as exact",
        {}, Args{opt.budget->error});
  alphaToleranceReasons(r, opt, budget, out);
  monteCarloNeesReasons(budget, out);
}

/// Clock fits of a live link.
void clockFitReasons(const VerdictOptions& opt, std::vector<VerdictReason>& out) {
  const VerdictThresholds& th = opt.thresholds;
  for (const ClockResidual& c : opt.clock) {
    const std::string msg = fmt("clock fit of %s: rms residual %.3g us", c.source.c_str(), c.residualRmsNs * 1e-3);
    if (c.residualRmsNs > th.clockFailNs)
      add(out, "clock_residual_high", S::Fail,
          msg + fmt(" above %.3g us: star times are not trustworthy", th.clockFailNs * 1e-3), {},
          Args{c.source, fmt("%.3g", c.residualRmsNs * 1e-3), fmt("%.3g", th.clockFailNs * 1e-3), "fail"});
    else if (c.residualRmsNs > th.clockWarnNs)
      add(out, "clock_residual_high", S::Warning, msg + fmt(" above %.3g us", th.clockWarnNs * 1e-3), {},
          Args{c.source, fmt("%.3g", c.residualRmsNs * 1e-3), fmt("%.3g", th.clockWarnNs * 1e-3), "warning"});
  }
}

/// The IMU clock's rate: samples whose interval was not put on the TAI scale.
void imuClockRateReasons(const RunResult& r, const VerdictOptions& opt, std::vector<VerdictReason>& out) {
  const VerdictThresholds& th = opt.thresholds;
  if (!opt.imuClock || opt.imuClock->samples == 0) return;
  const ImuClockRate& c = *opt.imuClock;
  double sigma = std::numeric_limits<double>::infinity();
  for (int i = kNabla; i < kNabla + 3; ++i) sigma = std::min(sigma, r.finalSigma[i]);
  const std::vector<std::string> nabla{"nabla_x", "nabla_y", "nabla_z"};
  if (c.fitted) {
    const double bound = c.biasBound();
    const double share = 1.0 - static_cast<double>(c.samplesOnTai) / static_cast<double>(c.samples);
    const std::string msg =
        fmt("%.1f %% of the IMU samples kept their interval on the IMU clock, which runs %+.3g ppm against TAI: "
            "the accelerometer bias may be off by up to %.3g ug",
            100.0 * share, c.driftPpm, bound / units::kMicroG);
    for (const bool fail : {true, false}) {
      const double k = fail ? th.imuClockFailSigma : th.imuClockWarnSigma;
      if (!(std::isfinite(sigma) && bound > k * sigma)) continue;
      add(out, "imu_clock_rate_partial", fail ? S::Fail : S::Warning,
          msg + fmt(", more than %.3g sigma (%.3g ug)", k, sigma / units::kMicroG), nabla,
          Args{fmt("%.1f", 100.0 * share), fmt("%+.3g", c.driftPpm), fmt("%.3g", bound / units::kMicroG),
               fmt("%.3g", k), fmt("%.3g", sigma / units::kMicroG)});
      break;
    }
  } else if (c.deviceClock && c.statedPpm) {
    add(out, "imu_clock_rate_stated", S::Info,
        fmt("the IMU sample intervals were corrected by the stated clock rate of %+.3g ppm (no TIME_SYNC: not "
            "measured)",
            *c.statedPpm),
        {}, Args{fmt("%+.3g", *c.statedPpm)});
  } else if (c.deviceClock) {
    const double perPpm = 1e-6 * units::kG0;
    if (std::isfinite(sigma) && th.imuClockAssumedPpm * perPpm > th.imuClockWarnSigma * sigma)
      add(out, "imu_clock_rate_unknown", S::Warning,
          fmt("the IMU clock is not related to TAI (no TIME_SYNC) and its rate was not stated: nabla includes "
              "the clock's rate error, %.3g ug per ppm (a %.3g ppm crystal: %.3g ug; nabla sigma %.3g ug). A "
              "PPS/TIME_SYNC link or the stated rate (--imu-clock-ppm) removes it",
              perPpm / units::kMicroG, th.imuClockAssumedPpm, th.imuClockAssumedPpm * perPpm / units::kMicroG,
              sigma / units::kMicroG),
          nabla,
          Args{fmt("%.3g", perPpm / units::kMicroG), fmt("%.3g", th.imuClockAssumedPpm),
               fmt("%.3g", th.imuClockAssumedPpm * perPpm / units::kMicroG), fmt("%.3g", sigma / units::kMicroG)});
  }
}

/// The noise the data show against the scenario's (core/noise/noise_check.h).
void noiseCheckReasons(const RunResult& r, const VerdictThresholds& th, std::vector<VerdictReason>& out) {
  if (!r.noise) return;
  std::vector<noise::NoiseReason> noiseReasons;
  noise::appendNoiseReasons(*r.noise, th.noiseFactor, noiseReasons);
  using NS = noise::NoiseReason::Severity;
  for (noise::NoiseReason& n : noiseReasons) {
    const VerdictReason::Severity s = n.severity == NS::Fail      ? VerdictReason::Severity::Fail
                                      : n.severity == NS::Warning ? VerdictReason::Severity::Warning
                                                                  : VerdictReason::Severity::Info;
    out.push_back({std::move(n.code), s, std::move(n.message), {}, std::move(n.args)});
  }
}

/// The reasons ordered by severity (FAIL first, stable within one), and the status they give: any
/// FAIL fails, else any INCONCLUSIVE is inconclusive, else PASS.
void rankAndDecide(Verdict& v) {
  std::stable_sort(v.reasons.begin(), v.reasons.end(),
                   [](const VerdictReason& a, const VerdictReason& b) { return rank(a.severity) < rank(b.severity); });
  v.status = Verdict::Status::Pass;
  for (const auto& x : v.reasons) {
    if (x.severity == S::Fail)
      v.status = Verdict::Status::Fail;
    else if (x.severity == S::Inconclusive && v.status == Verdict::Status::Pass)
      v.status = Verdict::Status::Inconclusive;
  }
}

}  // namespace

Verdict computeVerdict(const RunResult& r, const VerdictOptions& opt) {
  const VerdictThresholds& th = opt.thresholds;
  Verdict v;
  completenessReasons(r, opt, v.reasons);
  starsUsedReasons(r, th, v.reasons);
  const StarUpdateStats st = opt.stars ? *opt.stars : StarUpdateStats::of(r.innovations, r.scenario.filter.gateChi2);
  starNisReasons(r, st, th, v.reasons);
  rejectedRunReasons(st, th, v.reasons);
  velocityNisReasons(r, th, v.reasons);
  imuFaultReasons(opt, v.reasons);
  const std::optional<StateVec> sigma0 = initialSigmaOf(r, opt);
  sigmaShrinkReasons(r, opt, sigma0, v.reasons);
  budgetReasons(r, opt, v.reasons);
  clockFitReasons(opt, v.reasons);
  imuClockRateReasons(r, opt, v.reasons);
  // Axis maps and the time offset (issue 22).
  axisMapReasons(r, sigma0, th, v.reasons);
  timeOffsetReasons(r, th, v.reasons);
  noiseCheckReasons(r, th, v.reasons);
  rankAndDecide(v);
  return v;
}

const char* verdictStatusName(Verdict::Status s) {
  switch (s) {
    case Verdict::Status::Pass: return "PASS";
    case Verdict::Status::Fail: return "FAIL";
    case Verdict::Status::Inconclusive: return "INCONCLUSIVE";
  }
  return "FAIL";
}

const char* verdictSeverityName(VerdictReason::Severity s) {
  switch (s) {
    case VerdictReason::Severity::Info: return "info";
    case VerdictReason::Severity::Warning: return "warning";
    case VerdictReason::Severity::Fail: return "fail";
    case VerdictReason::Severity::Inconclusive: return "inconclusive";
  }
  return "fail";
}

json verdictJson(const Verdict& v) {
  json reasons = json::array();
  for (const auto& r : v.reasons)
    reasons.push_back({{"code", r.code},
                       {"severity", verdictSeverityName(r.severity)},
                       {"message", r.message},
                       {"states", r.states}});
  return {{"status", verdictStatusName(v.status)}, {"reasons", reasons}};
}

std::string verdictLine(const Verdict& v) {
  std::string out = std::string("verdict: ") + verdictStatusName(v.status);
  std::string why;
  for (const auto& r : v.reasons) {
    if (r.severity == VerdictReason::Severity::Info) continue;
    why += (why.empty() ? "" : "; ") + r.code + ": " + r.message;
  }
  if (!why.empty()) out += " - " + why;
  return out;
}

int uncertaintyDecimals(double U) {
  if (!(U > 0) || !std::isfinite(U)) return 0;
  return std::max(0, 1 - static_cast<int>(std::floor(std::log10(U))));
}

std::string roundedToUncertainty(double v, double U) {
  const int d = uncertaintyDecimals(U);
  std::string s = fmt("%+.*f", d, v);
  if (s == fmt("%+.*f", d, -0.0) || s == fmt("%+.*f", d, 0.0)) s = fmt("%.*f", d, 0.0);  // no "-0.0"
  return s;
}

double expandedUncertainty(const RunResult& r, int i, const UncertaintyBudget* budget) {
  return budget && budget->computed ? budget->expanded[i] : kCoverageFactor * r.finalSigma[i];
}

namespace {
/// The largest U the tolerance accepts: the tolerance, less the budget's guard band.
double acceptedU(double alphaTolerance, const UncertaintyBudget* budget) {
  return budget && budget->computed ? std::min(alphaTolerance, budget->acceptance) : alphaTolerance;
}
}  // namespace

nlohmann::json resultJson(const RunResult& r, double alphaTolerance, const UncertaintyBudget* budget) {
  nlohmann::json a = nlohmann::json::array(), u = nlohmann::json::array(), uf = nlohmann::json::array();
  bool converged = true;
  const double accept = acceptedU(alphaTolerance, budget);
  for (int i = kAlpha; i < kAlpha + 3; ++i) {
    a.push_back(r.finalEst[i] / units::kArcsec);
    const double U = expandedUncertainty(r, i, budget);
    u.push_back(U / units::kArcsec);
    uf.push_back(kCoverageFactor * r.finalSigma[i] / units::kArcsec);
    converged = converged && U <= accept;
  }
  return {{"alpha_arcsec", a},
          {"u_arcsec", u},
          {"u_filter_arcsec", uf},
          {"u_from", budget && budget->computed ? "uncertainty_budget" : "filter"},
          {"coverage_factor", kCoverageFactor},
          {"alpha_tolerance_arcsec", alphaTolerance / units::kArcsec},
          {"converged", converged}};
}

std::vector<std::string> resultBannerNotes(const Verdict& v, const std::string& nextStep) {
  std::vector<std::string> out;
  if (v.status == Verdict::Status::Pass) {
    for (const VerdictReason& r : v.reasons)
      if (r.code == "weakly_observable" && r.args.size() >= 2) {
        std::string names;
        for (const std::string& st : r.states) names += (names.empty() ? "" : ", ") + st;
        out.push_back("not calibrated by this run: " + names + ": sigma shrank less than " + r.args[0] + "-fold (" +
                      r.args[1] + ")");
      }
  } else if (v.status == Verdict::Status::Inconclusive && !nextStep.empty()) {
    out.push_back("next step: " + nextStep);
  }
  return out;
}

const VerdictReason* firstVerdictReason(const Verdict& v) {
  for (const auto& r : v.reasons)
    if (r.severity != VerdictReason::Severity::Info) return &r;
  return v.reasons.empty() ? nullptr : &v.reasons.front();
}

std::vector<std::string> resultBannerLines(const RunResult& r, const Verdict& v, double alphaTolerance,
                                           const UncertaintyBudget* budget) {
  std::vector<std::string> out;
  std::string over;
  const double accept = acceptedU(alphaTolerance, budget);
  for (int i = kAlpha; i < kAlpha + 3; ++i) {
    const double est = r.finalEst[i] / units::kArcsec, U = expandedUncertainty(r, i, budget) / units::kArcsec;
    const std::string name(kStateNames[i]);
    out.push_back(name + " = " + roundedToUncertainty(est, U) + "\" = " + roundedToUncertainty(est / 60.0, U / 60.0) +
                  "' +- " + fmt("%.*f", uncertaintyDecimals(U), U) + "\" (U, k = 2)");
    if (alphaTolerance > 0 && !(U * units::kArcsec <= accept))
      over += (over.empty() ? "" : ", ") + name + " U = " + fmt("%.*f", uncertaintyDecimals(U), U) + "\"";
  }
  if (alphaTolerance > 0)
    out.push_back(fmt("tolerance U <= %g\" (k = 2", alphaTolerance / units::kArcsec) +
                  (accept < alphaTolerance ? fmt(", guard band %g\": U <= %g\"",
                                                 (alphaTolerance - accept) / units::kArcsec, accept / units::kArcsec)
                                           : std::string()) +
                  "): " + (over.empty() ? std::string("met") : "not met: " + over));
  std::string line = std::string("verdict: ") + verdictStatusName(v.status);
  if (const VerdictReason* first = firstVerdictReason(v)) line += " - " + first->code + ": " + first->message;
  out.push_back(line);
  return out;
}

StateVec parseSigmaTargets(std::string_view spec) {
  StateVec t = StateVec::Zero();
  std::size_t pos = 0;
  while (pos <= spec.size()) {
    const std::size_t comma = spec.find(',', pos);
    const std::string item(spec.substr(pos, comma == std::string_view::npos ? std::string_view::npos : comma - pos));
    const std::size_t eq = item.find('=');
    const int k = eq == std::string::npos ? -1 : stateIndex(item.substr(0, eq));
    double x = -1;
    if (k >= 0) {
      try {
        std::size_t used = 0;
        const std::string num = item.substr(eq + 1);
        x = std::stod(num, &used);
        if (used != num.size()) x = -1;
      } catch (...) {
        x = -1;
      }
    }
    if (k < 0 || !(x > 0) || !std::isfinite(x))
      throw InputError("--target: expected NAME=VALUE pairs such as alpha_z=0.5, got \"" + item + "\"");
    t[k] = x / stateScale(k);
    if (comma == std::string_view::npos) break;
    pos = comma + 1;
  }
  return t;
}

}  // namespace starcal
