// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file live_options.h
/// LiveOptions: the receiver's tuning (reordering, bridging, star latency, clock fit), and its
/// JSON (the "live_options" of a recording header and of the live summary).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "receiver/time_sync.h"

namespace starcal::opt {
template <class S>
class Schema;
}

namespace starcal::live {

struct LiveOptions {
  int maxBridgeSamples = 50;                  ///< longest IMU gap bridged, samples; longer stops the session
  std::int64_t reorderWindowNs = 50'000'000;  ///< receive time a frame waits for a missing earlier IMU frame
  std::size_t reorderMaxFrames = 64;          ///< ... or this many frames held
  double zeroVelocityInterval = 1.0;          ///< s of engine time between zero-velocity references; 0 = none
  double zeroVelocitySigma = 1e-3;            ///< m/s
  std::optional<double> starNoise;            ///< R override, rad 1-sigma (else the star's sigma_rad)
  double fallbackStarSigma = 1e-5;            ///< rad, when the device sends sigma 0
  double maxStarLag = 10.0;                   ///< s: star frames this far ahead of the IMU are kept waiting
  /// s: latency budget of star lists (and star definitions). IMU samples are held back until the
  /// IMU is this far past them, so a list up to this late is used at its time of validity; a
  /// later one is stale (counted, not used). Default 1.5 s: trackers deliver 50-500 ms late, and a
  /// 1 Hz list reordered behind the next one is 1 s late.
  double maxStarLatency = 1.5;
  /// Map star times onto the IMU clock through TAI when the star source differs from the IMU
  /// source and both clocks are related to TAI (TIME_SYNC, or TAI/GPS time bases). false: take
  /// them as one clock (the behaviour without TIME_SYNC).
  bool mapStarTimes = true;
  ClockFitOptions timeSync;  ///< the per-source clock fit
  /// ppm, + = fast: the IMU clock's rate error as the operator knows it (a calibrated crystal),
  /// applied to the IMU's sample intervals when its clock is a free-running DEVICE clock with no
  /// TIME_SYNC fit. Unset: unknown (the verdict says what that can leave in nabla).
  std::optional<double> imuClockPpm;

  nlohmann::json toJson() const;
  /// Reads what toJson wrote (every key optional, older recordings lack some); InputError naming
  /// where.key for a wrong type, an unknown key or a value out of range (validate()).
  static LiveOptions fromJson(const nlohmann::json& j, const std::string& where = "live_options");
  /// InputError naming where.key and the range when a value is out of range or not finite.
  void validate(const std::string& where = "live_options") const;
  /// The declaration of every key (core/options.h): key, unit, range, default, description.
  static const opt::Schema<LiveOptions>& schema();
  /// The listing of every key with its unit, range, default and the value here.
  std::string print(const std::string& where = "live_options") const;
};

}  // namespace starcal::live
