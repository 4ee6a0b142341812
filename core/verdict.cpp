// SPDX-License-Identifier: GPL-3.0-or-later
#include "verdict.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <nlohmann/json.hpp>

#include "error.h"
#include "observability.h"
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

}  // namespace

// ---- chi-square helpers ----

double regularizedGammaP(double a, double x) {
  if (!(a > 0)) throw InputError("regularizedGammaP: expected a > 0");
  if (x <= 0) return 0.0;
  const double lnPre = a * std::log(x) - x - std::lgamma(a);
  if (x < a + 1.0) {
    // Series: P = x^a e^-x / Gamma(a+1) * sum x^n / ((a+1)...(a+n)).
    double term = 1.0 / a, sum = term, ap = a;
    for (int n = 0; n < 10000; ++n) {
      ap += 1.0;
      term *= x / ap;
      sum += term;
      if (std::abs(term) < std::abs(sum) * 1e-16) break;
    }
    return std::min(1.0, sum * std::exp(lnPre));
  }
  // Continued fraction for Q (modified Lentz), P = 1 - Q.
  const double tiny = 1e-300;
  double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
  for (int i = 1; i < 10000; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::abs(del - 1.0) < 1e-16) break;
  }
  return std::max(0.0, 1.0 - std::exp(lnPre) * h);
}

double chi2Cdf(double x, double dof) { return regularizedGammaP(0.5 * dof, 0.5 * x); }

double normalQuantile(double p) {
  // Acklam's rational approximation (relative error < 1.2e-9), one Halley step on erfc.
  if (!(p > 0 && p < 1))
    return p <= 0 ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                             1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01, -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                             -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                             3.754408661907416e+00};
  double x;
  if (p < 0.02425) {
    const double q = std::sqrt(-2 * std::log(p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  } else if (p > 1 - 0.02425) {
    const double q = std::sqrt(-2 * std::log(1 - p));
    x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  } else {
    const double q = p - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
  }
  const double e = 0.5 * std::erfc(-x / std::sqrt(2.0)) - p;
  const double u = e * std::sqrt(2 * 3.141592653589793) * std::exp(x * x / 2);
  return x - u / (1 + x * u / 2);
}

double chi2Quantile(double p, double dof) {
  if (!(dof > 0)) throw InputError("chi2Quantile: expected dof > 0");
  // Wilson-Hilferty: (X/nu)^(1/3) is nearly normal with mean 1 - 2/(9 nu), variance 2/(9 nu).
  const double s = 2.0 / (9.0 * dof);
  const double base = std::max(0.0, 1.0 - s + normalQuantile(p) * std::sqrt(s));
  return dof * base * base * base;
}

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

Verdict computeVerdict(const RunResult& r, const VerdictOptions& opt) {
  const VerdictThresholds& th = opt.thresholds;
  Verdict v;
  auto add = [&](const std::string& code, VerdictReason::Severity s, const std::string& msg,
                 std::vector<std::string> states = {}, std::vector<std::string> args = {}) {
    v.reasons.push_back(VerdictReason{code, s, msg, std::move(states), std::move(args)});
  };
  using Args = std::vector<std::string>;
  auto u = [](std::uint64_t n) { return std::to_string(n); };
  using S = VerdictReason::Severity;

  // Stopped or incomplete.
  if (r.cancelled || !opt.stopReason.empty())
    add("run_stopped", S::Inconclusive,
        "the run was stopped before its end" + (opt.stopReason.empty() ? std::string() : " (" + opt.stopReason + ")"),
        {}, Args{opt.stopReason});
  const double planEnd = opt.planDuration > 0 ? opt.planDuration : (r.spans.empty() ? 0.0 : r.spans.back().end);
  if (planEnd > 0 && r.endTime < planEnd - th.planEndTolerance)
    add("plan_incomplete", S::Inconclusive, fmt("the data end at %.1f s, the plan at %.1f s", r.endTime, planEnd), {},
        Args{fmt("%.1f", r.endTime), fmt("%.1f", planEnd)});

  // Stars used and rejected.
  // Attitude measurements (STAR_ATTITUDE) count as star updates.
  const std::uint64_t used = r.counters.starsUsed + r.counters.attitudesUsed,
                      rej = r.counters.starsRejected + r.counters.attitudesRejected;
  if (used == 0) {
    add("no_stars_used", S::Fail,
        rej == 0
            ? std::string("no star update was made: nothing calibrated alpha")
            : fmt("all %llu star updates were rejected by the innovation gate", static_cast<unsigned long long>(rej)),
        {}, rej == 0 ? Args{} : Args{u(rej)});
  } else {
    const double fr = static_cast<double>(rej) / static_cast<double>(used + rej);
    const std::string msg = fmt("%.1f %% of the star updates rejected (%llu of %llu)", 100.0 * fr,
                                static_cast<unsigned long long>(rej), static_cast<unsigned long long>(used + rej));
    const Args a{fmt("%.1f", 100.0 * fr), u(rej), u(used + rej)};
    if (1.0 - fr < th.minUsedFraction)
      add("stars_used_fraction_low", S::Fail, msg + fmt(": fewer than %.0f %% used", 100.0 * th.minUsedFraction), {},
          Args{a[0], a[1], a[2], fmt("%.0f", 100.0 * th.minUsedFraction)});
    else if (rej > 0)
      add("stars_rejected", fr >= th.rejectedWarnFraction ? S::Warning : S::Info, msg, {}, a);
  }

  // NIS consistency and runs of rejected stars.
  const StarUpdateStats st = opt.stars ? *opt.stars : StarUpdateStats::of(r.innovations, r.scenario.filter.gateChi2);
  if (st.updates() < th.minNisUpdates) {
    if (used + rej > 0)
      add("nis_not_tested", S::Info,
          fmt("%llu accepted star updates after the first %llu star frames: too few for a NIS test (at least %llu)",
              static_cast<unsigned long long>(st.updates()), static_cast<unsigned long long>(st.burnInFrames()),
              static_cast<unsigned long long>(th.minNisUpdates)),
          {}, Args{u(st.updates()), u(st.burnInFrames()), u(th.minNisUpdates)});
  } else {
    const auto [lo, hi] = st.interval(th.nisProbability);
    const double k = st.dofSum();
    const double mean = st.nisSum() / k;
    std::string msg =
        fmt("NIS mean %.3f per degree of freedom over %llu accepted star updates, %.0f %% interval [%.3f, %.3f]", mean,
            static_cast<unsigned long long>(st.updates()), 100.0 * th.nisProbability, lo / k, hi / k);
    if (st.gate() > 0) msg += fmt(" (chi-square truncated at the gate %.3g)", st.gate());
    if (st.burnInUpdates() > 0)
      msg +=
          fmt("; the %llu updates of the first %llu star frames left out (filter start-up)",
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
      add("nis_too_large", S::Fail,
          msg + ": the innovations are larger than the filter expects (R or Q too small, or a model error)", {}, a);
    else if (st.nisSum() < lo)
      // Conservative, not wrong: the estimate is at least as good as its sigma says.
      add("nis_too_small", S::Warning,
          msg +
              ": the innovations are smaller than the filter expects (R too large or "
              "covariance inflated: the sigmas are pessimistic)",
          {}, a);
    else
      add("nis_consistent", S::Info, msg, {}, a);
  }
  if (st.longestRejectedRunFrames() > th.maxRejectedRunFrames)
    add("rejected_run_long", S::Fail,
        fmt("%llu consecutive star updates rejected over %llu star frames from t = %.1f s (limit %llu frames)",
            static_cast<unsigned long long>(st.longestRejectedRun()),
            static_cast<unsigned long long>(st.longestRejectedRunFrames()), st.longestRejectedRunStart(),
            static_cast<unsigned long long>(th.maxRejectedRunFrames)),
        {},
        Args{u(st.longestRejectedRun()), u(st.longestRejectedRunFrames()), fmt("%.1f", st.longestRejectedRunStart()),
             u(th.maxRejectedRunFrames)});

  // Targets, or the default observability rule.
  const StateLayout& L = r.layout;
  std::optional<Eigen::VectorXd> sigma0 = opt.sigma0;
  if (!sigma0 && !r.history.empty() && r.history.front().t == 0.0) sigma0 = r.history.front().sigma;
  if ((opt.target.array() > 0).any()) {
    std::vector<std::string> missed;
    std::string detail;
    for (int g = 0; g < kMaxStates; ++g) {
      if (!(opt.target[g] > 0)) continue;
      const StateInfo& si = kAllStates[static_cast<std::size_t>(g)];
      const int i = L.position(g);
      if (i < 0) {
        // A target for a state this run does not estimate (model "paper" and Kg_zz=5): not reached.
        missed.emplace_back(si.name);
        detail += fmt("%s%s not estimated (model %s)", detail.empty() ? "" : ", ", std::string(si.name).c_str(),
                      L.modelName().c_str());
        continue;
      }
      if (!(r.finalSigma[i] <= opt.target[g])) {
        missed.emplace_back(si.name);
        detail += fmt("%s%s %.4g > %.4g %s", detail.empty() ? "" : ", ", std::string(si.name).c_str(),
                      r.finalSigma[i] * si.scale, opt.target[g] * si.scale, std::string(si.unit).c_str());
      }
    }
    if (!missed.empty())
      add("target_not_reached", S::Inconclusive, "final sigma above the target: " + detail, missed, Args{detail});
    else
      add("targets_reached", S::Info, "every requested sigma target was reached");
  } else if (!sigma0 || sigma0->size() != L.size()) {
    add("observability_not_checked", S::Info, "no initial sigma: the shrinking of the sigmas was not checked");
  } else {
    // alpha is what the calibration is for: each axis must shrink alphaObservabilityFactor-fold
    // (20). A weaker shrink is what a plan that does not observe an axis still gets from the
    // others: on a hold-only plan alpha_z falls 1200" -> 141" (8.5-fold) only because the sum
    // phi_U + alpha_z is seen and phi_U's prior is smaller; on the boresight star of group 3
    // alpha_z falls 12-fold. Determined axes shrink several hundred-fold (paper-group1: 900-fold).
    // eps and nabla not shrinking observabilityFactor-fold is a warning: with the paper's noise
    // the gyro drifts shrink only about 1.4-fold in 1000 s (docs/results.md). The IMU model's
    // states are judged like eps and nabla (a plan that does not excite one leaves it at its
    // prior, which the summary states; a target makes it binding). The time offset is a property
    // of the link, not of the calibration: not judged here.
    std::vector<std::string> weakAlpha, weakOther;
    std::string detailAlpha, detailOther, argAlpha, argOther;  // arg*: "alpha_z 8.5" (without "-fold")
    for (const ObservabilityStatus& s : observabilityStatus(L, *sigma0, r.finalSigma, th.observabilityFactor)) {
      if (s.state < kEps || s.state == L.timeOffset()) continue;
      const std::string name(L.name(s.state));
      if (s.state >= kAlpha && s.state < kNumStates) {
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
      add("not_observable", S::Inconclusive,
          "the installation error is not determined: sigma shrank only " + detailAlpha +
              fmt(" from its initial value (at least %.3g-fold expected; the plan or the star data did not make these "
                  "states observable)",
                  th.alphaObservabilityFactor),
          weakAlpha, Args{argAlpha, fmt("%.3g", th.alphaObservabilityFactor)});
    if (!weakOther.empty())
      add("weakly_observable", S::Warning,
          fmt("sigma shrank less than %.3g-fold from its initial value: ", th.observabilityFactor) + detailOther,
          weakOther, Args{fmt("%.3g", th.observabilityFactor), argOther});
    if (weakAlpha.empty() && weakOther.empty())
      add("observable", S::Info,
          fmt("every alpha sigma shrank at least %.3g-fold, every eps and nabla sigma at least %.3g-fold",
              th.alphaObservabilityFactor, th.observabilityFactor) +
              std::string(L.extras() > (L.timeOffset() >= 0 ? 1 : 0) ? ", and every IMU model state too" : ""),
          {}, Args{fmt("%.3g", th.alphaObservabilityFactor), fmt("%.3g", th.observabilityFactor)});
  }

  // The operator's tolerance on alpha: U = k sigma on every axis.
  if (opt.alphaTolerance > 0) {
    std::vector<std::string> over;
    std::string detail;
    for (int i = kAlpha; i < kAlpha + 3; ++i) {
      const double U = kCoverageFactor * r.finalSigma[i];
      if (U <= opt.alphaTolerance) continue;
      over.emplace_back(kStateNames[i]);
      detail +=
          fmt("%s%s U = %.4g\"", detail.empty() ? "" : ", ", std::string(kStateNames[i]).c_str(), U / units::kArcsec);
    }
    if (!over.empty())
      add("tolerance_not_met", S::Inconclusive,
          "alpha has not converged to the tolerance U <= " +
              fmt("%.4g\" (k = 2): ", opt.alphaTolerance / units::kArcsec) + detail,
          over, Args{fmt("%.4g", opt.alphaTolerance / units::kArcsec), detail});
    else
      add("tolerance_met", S::Info,
          fmt("every alpha axis converged to U <= %.4g\" (k = 2)", opt.alphaTolerance / units::kArcsec), {},
          Args{fmt("%.4g", opt.alphaTolerance / units::kArcsec)});
  }

  // Clock fits of a live link.
  for (const ClockResidual& c : opt.clock) {
    const std::string msg = fmt("clock fit of %s: rms residual %.3g us", c.source.c_str(), c.residualRmsNs * 1e-3);
    if (c.residualRmsNs > th.clockFailNs)
      add("clock_residual_high", S::Fail,
          msg + fmt(" above %.3g us: star times are not trustworthy", th.clockFailNs * 1e-3), {},
          Args{c.source, fmt("%.3g", c.residualRmsNs * 1e-3), fmt("%.3g", th.clockFailNs * 1e-3), "fail"});
    else if (c.residualRmsNs > th.clockWarnNs)
      add("clock_residual_high", S::Warning, msg + fmt(" above %.3g us", th.clockWarnNs * 1e-3), {},
          Args{c.source, fmt("%.3g", c.residualRmsNs * 1e-3), fmt("%.3g", th.clockWarnNs * 1e-3), "warning"});
  }

  // The IMU clock's rate: samples whose interval was not put on the TAI scale.
  if (opt.imuClock && opt.imuClock->samples > 0) {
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
        add("imu_clock_rate_partial", fail ? S::Fail : S::Warning,
            msg + fmt(", more than %.3g sigma (%.3g ug)", k, sigma / units::kMicroG), nabla,
            Args{fmt("%.1f", 100.0 * share), fmt("%+.3g", c.driftPpm), fmt("%.3g", bound / units::kMicroG),
                 fmt("%.3g", k), fmt("%.3g", sigma / units::kMicroG)});
        break;
      }
    } else if (c.deviceClock && c.statedPpm) {
      add("imu_clock_rate_stated", S::Info,
          fmt("the IMU sample intervals were corrected by the stated clock rate of %+.3g ppm (no TIME_SYNC: not "
              "measured)",
              *c.statedPpm),
          {}, Args{fmt("%+.3g", *c.statedPpm)});
    } else if (c.deviceClock) {
      const double perPpm = 1e-6 * units::kG0;
      if (std::isfinite(sigma) && th.imuClockAssumedPpm * perPpm > th.imuClockWarnSigma * sigma)
        add("imu_clock_rate_unknown", S::Warning,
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

  std::stable_sort(v.reasons.begin(), v.reasons.end(),
                   [](const VerdictReason& a, const VerdictReason& b) { return rank(a.severity) < rank(b.severity); });
  v.status = Verdict::Status::Pass;
  for (const auto& x : v.reasons) {
    if (x.severity == S::Fail)
      v.status = Verdict::Status::Fail;
    else if (x.severity == S::Inconclusive && v.status == Verdict::Status::Pass)
      v.status = Verdict::Status::Inconclusive;
  }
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

nlohmann::json resultJson(const RunResult& r, double alphaTolerance) {
  nlohmann::json a = nlohmann::json::array(), u = nlohmann::json::array();
  bool converged = true;
  for (int i = kAlpha; i < kAlpha + 3; ++i) {
    a.push_back(r.finalEst[i] / units::kArcsec);
    u.push_back(kCoverageFactor * r.finalSigma[i] / units::kArcsec);
    converged = converged && kCoverageFactor * r.finalSigma[i] <= alphaTolerance;
  }
  return {{"alpha_arcsec", a},
          {"u_arcsec", u},
          {"coverage_factor", kCoverageFactor},
          {"alpha_tolerance_arcsec", alphaTolerance / units::kArcsec},
          {"converged", converged}};
}

const VerdictReason* firstVerdictReason(const Verdict& v) {
  for (const auto& r : v.reasons)
    if (r.severity != VerdictReason::Severity::Info) return &r;
  return v.reasons.empty() ? nullptr : &v.reasons.front();
}

std::vector<std::string> resultBannerLines(const RunResult& r, const Verdict& v, double alphaTolerance) {
  std::vector<std::string> out;
  std::string over;
  for (int i = kAlpha; i < kAlpha + 3; ++i) {
    const double est = r.finalEst[i] / units::kArcsec, U = kCoverageFactor * r.finalSigma[i] / units::kArcsec;
    const std::string name(kStateNames[i]);
    out.push_back(name + " = " + roundedToUncertainty(est, U) + "\" = " + roundedToUncertainty(est / 60.0, U / 60.0) +
                  "' +- " + fmt("%.*f", uncertaintyDecimals(U), U) + "\" (U, k = 2)");
    if (alphaTolerance > 0 && !(U * units::kArcsec <= alphaTolerance))
      over += (over.empty() ? "" : ", ") + name + " U = " + fmt("%.*f", uncertaintyDecimals(U), U) + "\"";
  }
  if (alphaTolerance > 0)
    out.push_back(fmt("tolerance U <= %g\" (k = 2): ", alphaTolerance / units::kArcsec) +
                  (over.empty() ? std::string("met") : "not met: " + over));
  std::string line = std::string("verdict: ") + verdictStatusName(v.status);
  if (const VerdictReason* first = firstVerdictReason(v)) line += " - " + first->code + ": " + first->message;
  out.push_back(line);
  return out;
}

GlobalStateVec parseSigmaTargets(std::string_view spec) {
  GlobalStateVec t = GlobalStateVec::Zero();
  std::size_t pos = 0;
  while (pos <= spec.size()) {
    const std::size_t comma = spec.find(',', pos);
    const std::string item(spec.substr(pos, comma == std::string_view::npos ? std::string_view::npos : comma - pos));
    const std::size_t eq = item.find('=');
    const int k = eq == std::string::npos ? -1 : globalStateIndex(item.substr(0, eq));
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
    t[k] = x / kAllStates[static_cast<std::size_t>(k)].scale;
    if (comma == std::string_view::npos) break;
    pos = comma + 1;
  }
  return t;
}

}  // namespace starcal
