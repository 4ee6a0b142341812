// SPDX-License-Identifier: GPL-3.0-or-later
#include "receiver/time_sync.h"

#include <algorithm>
#include <cmath>

#include <erfa.h>

namespace starcal::live {

ClockFit::ClockFit(ClockFitOptions o) : opt_(o) {
  if (opt_.window < 1) opt_.window = 1;
}

void ClockFit::reset() {
  pairs_.clear();
  outliers_.clear();
  c0_ = c1_ = rms_ = xm_ = sxx_ = sPair_ = 0.0;
  refDev_ = refTai_ = 0;
}

double ClockFit::sigmaOf(const link::TimeSync& ts) const {
  return ts.accuracy_ns == 0xFFFFFFFFu ? opt_.unknownAccuracyNs : static_cast<double>(ts.accuracy_ns);
}

double ClockFit::predictDelta(std::int64_t dev) const { return c0_ + c1_ * static_cast<double>(tsub(dev, refDev_)); }

std::int64_t ClockFit::toTai(std::int64_t dev) const {
  const std::int64_t dx = tsub(dev, refDev_);
  return tadd(tadd(refTai_, dx), roundNs(predictDelta(dev)));
}

std::int64_t ClockFit::toDevice(std::int64_t tai) const {
  // dt = dx + c0 + c1 dx  =>  dx = dt - (c0 + c1 dt) / (1 + c1)
  const std::int64_t dt = tsub(tai, refTai_);
  return tsub(tadd(refDev_, dt), roundNs((c0_ + c1_ * static_cast<double>(dt)) / (1.0 + c1_)));
}

std::int64_t ClockFit::offsetNs() const { return tsub(toTai(refDev_), refDev_); }

double ClockFit::predictionSigma(std::int64_t dev) const {
  const double x = static_cast<double>(tsub(dev, refDev_));
  const double s = std::max(rms_, sPair_);
  if (pairs_.size() < 2 || sxx_ <= 0.0) return std::hypot(s, opt_.priorDriftPpm * 1e-6 * x);
  const double n = static_cast<double>(pairs_.size());
  return s * std::sqrt(1.0 / n + (x - xm_) * (x - xm_) / sxx_);
}

void ClockFit::refit() {
  c0_ = c1_ = rms_ = xm_ = sxx_ = sPair_ = 0.0;
  if (pairs_.empty()) return;
  refDev_ = pairs_.back().dev;
  refTai_ = pairs_.back().tai;
  const std::size_t n = pairs_.size();
  {
    double ss = 0;
    for (const Pair& p : pairs_) ss += p.sigma * p.sigma;
    sPair_ = std::sqrt(ss / static_cast<double>(n));
  }
  if (n == 1) return;
  // Weighted least squares of y = (tai - refTai) - (dev - refDev) on x = dev - refDev, centred.
  double sw = 0, sx = 0, sy = 0;
  std::vector<double> x(n), y(n), w(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = static_cast<double>(tsub(pairs_[i].dev, refDev_));
    y[i] = static_cast<double>(tsub(tsub(pairs_[i].tai, refTai_), tsub(pairs_[i].dev, refDev_)));
    const double s = std::max(pairs_[i].sigma, 1.0);
    w[i] = 1.0 / (s * s);
    sw += w[i];
    sx += w[i] * x[i];
    sy += w[i] * y[i];
  }
  const double xm = sx / sw, ym = sy / sw;
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sxx += w[i] * (x[i] - xm) * (x[i] - xm);
    sxy += w[i] * (x[i] - xm) * (y[i] - ym);
  }
  c1_ = sxx > 0 ? sxy / sxx : 0.0;
  c0_ = ym - c1_ * xm;
  // Centre and spread of the device times (unweighted) for the prediction uncertainty.
  double ux = 0;
  for (std::size_t i = 0; i < n; ++i) ux += x[i];
  xm_ = ux / static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i) sxx_ += (x[i] - xm_) * (x[i] - xm_);
  if (n >= 3) {
    double ss = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double r = y[i] - (c0_ + c1_ * x[i]);
      ss += r * r;
    }
    rms_ = std::sqrt(ss / static_cast<double>(n - 2));
  }
}

PairResult ClockFit::add(const link::TimeSync& ts) {
  PairResult r;
  if (ts.tai_minus_utc_s != 0) {
    bool dubious = false;
    r.tableTaiMinusUtc = taiMinusUtcAt(ts.tai_ns, &dubious);
    r.leapTableDubious = dubious;
    r.leapMismatch = r.tableTaiMinusUtc != 0 && r.tableTaiMinusUtc != ts.tai_minus_utc_s;
  }
  const double sigma = sigmaOf(ts);
  const Pair p{ts.device_ns, ts.tai_ns, sigma};
  for (const Pair& q : pairs_)
    if (q.dev == p.dev) {
      r.kind = PairResult::Kind::Ignored;
      return r;
    }
  if (!pairs_.empty()) {
    r.residualNs = static_cast<double>(tsub(ts.tai_ns, toTai(ts.device_ns)));
    r.toleranceNs = opt_.outlierSigma * std::hypot(sigma, predictionSigma(ts.device_ns)) + opt_.outlierFloorNs;
    if (std::abs(r.residualNs) > r.toleranceNs) {
      // Consecutive outliers that agree with each other (same offset from the old fit, within
      // the tolerance) mean the relation changed, not that the pairs are wrong.
      if (!outliers_.empty()) {
        const Pair& o = outliers_.back();
        const double prevRes = static_cast<double>(tsub(o.tai, toTai(o.dev)));
        if (std::abs(prevRes - r.residualNs) > r.toleranceNs) outliers_.clear();
      }
      outliers_.push_back(p);
      r.kind = PairResult::Kind::Outlier;
      if (static_cast<int>(outliers_.size()) >= std::max(1, opt_.restartAfterOutliers)) {
        std::vector<Pair> keep = std::move(outliers_);
        reset();
        pairs_ = std::move(keep);
        std::sort(pairs_.begin(), pairs_.end(), [](const Pair& a, const Pair& b) { return a.dev < b.dev; });
        refit();
        r.kind = PairResult::Kind::Restarted;
      }
      return r;
    }
  }
  outliers_.clear();
  pairs_.insert(
      std::upper_bound(pairs_.begin(), pairs_.end(), p, [](const Pair& a, const Pair& b) { return a.dev < b.dev; }), p);
  while (pairs_.size() > opt_.window) pairs_.erase(pairs_.begin());
  refit();
  return r;
}

int taiMinusUtcAt(std::int64_t tai_ns, bool* dubious) {
  if (dubious) *dubious = false;
  // TAI Julian date: the TAI epoch 1970-01-01T00:00:00 TAI is JD 2440587.5 (TAI).
  const double tai1 = 2440587.5;
  const double tai2 = static_cast<double>(tai_ns / 1'000'000'000) / 86400.0 +
                      static_cast<double>(tai_ns % 1'000'000'000) * 1e-9 / 86400.0;
  double u1 = 0, u2 = 0;
  if (eraTaiutc(tai1, tai2, &u1, &u2) != 0 && (u1 + u2) < 2436934.5) return 0;
  int iy = 0, im = 0, id = 0;
  double fd = 0;
  if (eraJd2cal(u1, u2, &iy, &im, &id, &fd) != 0) return 0;
  double dat = 0;
  const int st = eraDat(iy, im, id, fd, &dat);
  if (st < 0) return 0;
  if (dubious) *dubious = st == 1;
  return static_cast<int>(std::lround(dat));
}

const char* timeReferenceName(std::uint8_t reference) {
  switch (reference) {
    case 0: return "none";
    case 1: return "gnss";
    case 2: return "ptp";
    case 3: return "manual";
    default: return "unknown";
  }
}

}  // namespace starcal::live
