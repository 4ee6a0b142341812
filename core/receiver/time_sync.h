// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file time_sync.h
/// The relation between one device clock and TAI, fitted from TIME_SYNC pairs
/// (docs/protocol.md 5.3, docs/live.md "Clocks"): tai = a + b * device over a sliding window of
/// the most recent pairs, with the residual rms, the drift b - 1, the reference kind and
/// accuracy the device states, and a check of its leap-second count against ERFA's table.
///
/// Robustness: a new pair is first compared with the fit of the pairs before it; when it
/// disagrees by more than outlierSigma x sigma plus a floor, where sigma combines its stated
/// accuracy with the fit's prediction uncertainty at that device time (line-fit standard error
/// from the residual rms or the stated accuracies, whichever is larger; with a single pair, a
/// prior rate error of priorDriftPpm), it is an outlier and does not enter the fit. Several consecutive outliers that
/// agree with each other mean the relation itself changed (an unannounced clock step): the fit
/// restarts from them. Reboots and announced steps are the caller's to report (reset()).
///
/// Numerics: times are int64 ns (TAI since 1970-01-01T00:00:00 TAI is ~1.8e18 ns, beyond a
/// double's 2^53); the fit works on differences from the newest pair, in double ns, and maps
/// back to int64, so a mapping is exact to well under 1 ns over hours.
/// Plain C++ (ERFA for the leap seconds), deterministic, no I/O.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "link/link_protocol.h"
#include "sky/sky_clock.h"

namespace starcal::live {

/// Device and receive times the receiver accepts, ns (+-126 years; TAI since 1970 is 1.8e18
/// ns in 2027): any difference of two of them fits an int64. Derived times saturate at these
/// bounds (tadd, tsub), so no time arithmetic overflows whatever a device sends.
inline constexpr std::int64_t kMaxAbsTimeNs = 4'000'000'000'000'000'000LL;
inline std::int64_t clampTime(std::int64_t t) {
  return t < -kMaxAbsTimeNs ? -kMaxAbsTimeNs : t > kMaxAbsTimeNs ? kMaxAbsTimeNs : t;
}
/// a + b and a - b, clamped to +-kMaxAbsTimeNs (also when the exact result overflows an int64).
inline std::int64_t tadd(std::int64_t a, std::int64_t b) {
  std::int64_t r = 0;
  if (__builtin_add_overflow(a, b, &r)) return b > 0 ? kMaxAbsTimeNs : -kMaxAbsTimeNs;
  return clampTime(r);
}
inline std::int64_t tsub(std::int64_t a, std::int64_t b) {
  std::int64_t r = 0;
  if (__builtin_sub_overflow(a, b, &r)) return b < 0 ? kMaxAbsTimeNs : -kMaxAbsTimeNs;
  return clampTime(r);
}
/// llround of a double ns value, clamped (a cast of an out-of-range double is undefined).
inline std::int64_t roundNs(double x) {
  if (!(x == x)) return 0;
  return x <= -4e18 ? -kMaxAbsTimeNs : x >= 4e18 ? kMaxAbsTimeNs : static_cast<std::int64_t>(std::llround(x));
}

struct ClockFitOptions {
  std::size_t window = 60;           ///< pairs in the fit (the most recent by device time)
  double outlierSigma = 5.0;         ///< a pair is an outlier beyond outlierSigma x sigma + floor
  double outlierFloorNs = 1000.0;    ///< ns, the floor of that tolerance
  double unknownAccuracyNs = 1.0e6;  ///< ns, 1-sigma assumed when the device sends 0xFFFFFFFF
  int restartAfterOutliers = 3;      ///< consecutive, mutually consistent outliers that restart the fit
  /// ppm, 1-sigma rate error assumed while the fit has a single pair (a free-running crystal is
  /// good to ~100 ppm): the tolerance for the second pair grows with its distance from the first.
  double priorDriftPpm = 200.0;
};

/// What one pair did to the fit.
struct PairResult {
  enum class Kind {
    Accepted,   ///< entered the fit
    Outlier,    ///< disagreed with the fit: not used
    Restarted,  ///< the last outliers agree with each other: the fit restarted from them
    Ignored,    ///< same device time as a pair already in the fit (a repeat): not used
  };
  Kind kind = Kind::Accepted;
  double residualNs = 0.0;        ///< tai_ns minus the fit before this pair (0 for the first pair)
  double toleranceNs = 0.0;       ///< the outlier tolerance it was compared with
  int tableTaiMinusUtc = 0;       ///< TAI - UTC from ERFA at the pair's date, s (0 = not checked)
  bool leapMismatch = false;      ///< the device's tai_minus_utc_s (non-zero) differs from the table
  bool leapTableDubious = false;  ///< ERFA flags the date as past its table's validity (eraDat +1)
};

class ClockFit {
 public:
  explicit ClockFit(ClockFitOptions o = {});

  /// Adds one TIME_SYNC pair (device_ns, tai_ns, accuracy_ns, tai_minus_utc_s are used).
  PairResult add(const link::TimeSync& ts);
  /// Forgets every pair: the relation must be re-established (reboot, clock step).
  void reset();

  /// True when at least one pair is in the fit (one pair: offset only, rate 1).
  bool ready() const { return !pairs_.empty(); }
  std::size_t size() const { return pairs_.size(); }
  /// Consecutive outliers since the last accepted pair (the newest pair disagreed when > 0).
  std::size_t pendingOutliers() const { return outliers_.size(); }
  /// TAI at device time device_ns, ns (extrapolated outside the window). Requires ready().
  std::int64_t toTai(std::int64_t device_ns) const;
  /// Device time at TAI tai_ns, ns: the inverse of toTai. Requires ready().
  std::int64_t toDevice(std::int64_t tai_ns) const;
  /// b - 1, in parts per million (0 with fewer than two pairs): TAI gained per device second.
  /// A device clock that runs fast by r ppm gives -r / (1 + r 1e-6).
  double driftPpm() const { return c1_ * 1e6; }
  /// How fast the device clock runs against TAI, ppm: +r for a clock r ppm fast (1/b - 1), the
  /// sense of starcal-simdevice --star-clock-drift. The summary's drift_ppm.
  double rateErrorPpm() const { return (1.0 / (1.0 + c1_) - 1.0) * 1e6; }
  /// rms of the residuals of the pairs in the fit, ns (with n - 2 degrees of freedom; 0 below 3 pairs).
  double residualRmsNs() const { return rms_; }
  /// TAI - device at the newest pair's device time, per the fit, ns (the "a" of the newest segment).
  std::int64_t offsetNs() const;
  /// Device time of the newest pair, ns (where offsetNs() holds).
  std::int64_t referenceDeviceNs() const { return refDev_; }
  const ClockFitOptions& options() const { return opt_; }

 private:
  struct Pair {
    std::int64_t dev, tai;
    double sigma;  // ns
  };
  double sigmaOf(const link::TimeSync& ts) const;
  double predictDelta(std::int64_t device_ns) const;     // (tai - taiRef) - (dev - devRef) per the fit, ns
  double predictionSigma(std::int64_t device_ns) const;  // 1-sigma of toTai(device_ns), ns
  void refit();

  ClockFitOptions opt_;
  std::vector<Pair> pairs_;               // sorted by device time, at most window
  std::vector<Pair> outliers_;            // consecutive outliers since the last accepted pair
  std::int64_t refDev_ = 0, refTai_ = 0;  // the newest pair
  double c0_ = 0.0, c1_ = 0.0;            // (tai - refTai) - (dev - refDev) = c0 + c1 (dev - refDev)
  double rms_ = 0.0;
  double xm_ = 0.0, sxx_ = 0.0, sPair_ = 0.0;  // centre and spread of the device times, rms stated sigma
};

/// TAI - UTC at a TAI instant (ns since 1970-01-01T00:00:00 TAI) from ERFA's leap-second
/// table (eraTaiutc, eraDat), s; 0 before 1960. dubious: set when eraDat warns that the date is
/// past the table's reliable range (a leap second may have been announced since).
int taiMinusUtcAt(std::int64_t tai_ns, bool* dubious = nullptr);
using sky::taiNsFromUtcJd;  // TAI of a UTC Julian date: sky/sky_clock.h
/// TAI = GPS + 19 s, and the GPS epoch 1980-01-06T00:00:00 GPS is 315 964 819 s of TAI after the TAI epoch of 1970.
inline constexpr std::int64_t kGpsToTaiNs = 315'964'819'000'000'000LL;

const char* timeReferenceName(std::uint8_t reference);

}  // namespace starcal::live
