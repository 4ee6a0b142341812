// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file sky_clock.h
/// The one conversion of a scenario's epoch (UTC, ISO 8601) to the TAI scale, and of a frame's time
/// to seconds of TAI since that epoch. The star references (stars/star_reference.h), the spot
/// identifier (stars/star_identifier.h), the GCRS-to-n rotation of attitude frames and the simulated
/// device's clock all use it, so a frame is placed on the sky the same way everywhere.
#include <cstdint>
#include <optional>
#include <string>

namespace starcal::sky {

class SkyClock {
 public:
  /// epochUtc: ISO 8601 UTC ("2025-06-15T14:00:00Z"); InputError naming `field` when it is not.
  explicit SkyClock(const std::string& epochUtc, const std::string& field = "scenario.epoch_utc");
  /// Seconds of TAI since the epoch of a time stamped t s of engine time and, when its source's clock is
  /// related to TAI, taiNs ns since 1970-01-01T00:00:00 TAI (then the TAI stamp decides).
  double secondsSinceEpoch(double t, std::optional<std::int64_t> taiNs) const {
    if (!taiNs) return t;
    // TAI elapsed since the epoch: (JD(1970 TAI) - epoch TAI) days + tai_ns.
    return ((2440587.5 - tai1_) - tai2_) * 86400.0 + static_cast<double>(*taiNs) * 1e-9;
  }
  /// The epoch plus t s of TAI, as a two-part Julian date on the TAI scale (ERFA's convention).
  void tai(double t, double& d1, double& d2) const {
    d1 = tai1_;
    d2 = tai2_ + t / 86400.0;
  }
  /// The same instant on the UTC and TT scales (eraTaiutc, eraTaitt).
  void utc(double t, double& d1, double& d2) const;
  void tt(double t, double& d1, double& d2) const;
  /// The epoch in ns since 1970-01-01T00:00:00 TAI (taiNsFromUtcJd).
  std::int64_t epochTaiNs() const;
  /// The epoch as a two-part Julian date on the UTC scale.
  double utc1() const { return utc1_; }
  double utc2() const { return utc2_; }

 private:
  double utc1_ = 0.0, utc2_ = 0.0, tai1_ = 0.0, tai2_ = 0.0;
};

/// ns of TAI since 1970-01-01T00:00:00 TAI of a UTC two-part Julian date (eraUtctai), rounded to the
/// microsecond (whole days and their fraction taken apart: one double would lose 0.3 us).
std::int64_t taiNsFromUtcJd(double utc1, double utc2);

}  // namespace starcal::sky
