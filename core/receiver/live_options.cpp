// SPDX-License-Identifier: GPL-3.0-or-later
#include "receiver/live_options.h"

#include <nlohmann/json.hpp>

#include "options.h"

namespace starcal::live {

using nlohmann::json;

namespace {

using Schema = opt::Schema<LiveOptions>;
#define LIVE_REF(T, member) [](LiveOptions& o) -> T& { return o.member; }

Schema declare() {
  using opt::closed;
  using opt::openLo;
  Schema s;
  s.integer<int>("max_bridge_samples", LIVE_REF(int, maxBridgeSamples), closed(0, 1000000), "samples",
                 "longest IMU gap bridged by holding the last rates; a longer one stops the session")
      .why("0 to 1000000 samples");
  s.number<std::int64_t>("reorder_window_ms", LIVE_REF(std::int64_t, reorderWindowNs), opt::Unit{"ms", 1e6, 1.0, 1e-6},
                         closed(0, 10000), "receive time a frame waits for a missing earlier IMU frame")
      .why("0 to 10000 ms");
  s.integer<std::size_t>("reorder_max_frames", LIVE_REF(std::size_t, reorderMaxFrames), closed(1, 100000), "frames",
                         "... or this many frames held")
      .why("1 to 100000 frames");
  s.number("zero_velocity_interval_s", LIVE_REF(double, zeroVelocityInterval), opt::Unit{"s"}, closed(0, 3600),
           "engine time between zero-velocity references; 0 = none")
      .why("0 (none) to 3600 s");
  s.number("zero_velocity_sigma_m_s", LIVE_REF(double, zeroVelocitySigma), opt::Unit{"m/s"}, openLo(0, 10),
           "1-sigma of the zero-velocity reference")
      .why("a sigma in (0, 10] m/s");
  s.number("fallback_star_sigma_rad", LIVE_REF(double, fallbackStarSigma), opt::Unit{"rad"}, openLo(0, 0.1),
           "star 1-sigma when the device sends 0")
      .why("a sigma in (0, 0.1] rad");
  s.number("max_star_lag_s", LIVE_REF(double, maxStarLag), opt::Unit{"s"}, openLo(0, 3600),
           "star frames this far ahead of the IMU are kept waiting")
      .why("a lag in (0, 3600] s");
  s.number("max_star_latency_s", LIVE_REF(double, maxStarLatency), opt::Unit{"s"}, closed(0, 60),
           "latency budget of star lists: IMU samples wait this long for them")
      .why("a latency from 0 to 60 s");
  s.boolean("map_star_times", LIVE_REF(bool, mapStarTimes),
            "map star times onto the IMU clock through TAI when both clocks are related to TAI");
  s.integer<std::size_t>("time_sync_window", LIVE_REF(std::size_t, timeSync.window), closed(1, 100000), "pairs",
                         "TIME_SYNC pairs in the clock fit (the most recent)")
      .why("1 to 100000 pairs");
  s.number("time_sync_outlier_sigma", LIVE_REF(double, timeSync.outlierSigma), opt::Unit{""}, openLo(0, 1000),
           "a pair is an outlier beyond this many sigma plus the floor")
      .why("a factor in (0, 1000]");
  s.number("time_sync_outlier_floor_ns", LIVE_REF(double, timeSync.outlierFloorNs), opt::Unit{"ns"}, closed(0, 1e12),
           "floor of the outlier tolerance")
      .why("0 to 1e12 ns");
  s.number("time_sync_unknown_accuracy_ns", LIVE_REF(double, timeSync.unknownAccuracyNs), opt::Unit{"ns"},
           openLo(0, 1e12), "1-sigma assumed when the device sends accuracy 0xFFFFFFFF")
      .why("a sigma in (0, 1e12] ns");
  s.integer<int>("time_sync_restart_after_outliers", LIVE_REF(int, timeSync.restartAfterOutliers), closed(1, 1000),
                 "pairs", "consecutive, mutually consistent outliers that restart the fit")
      .why("1 to 1000 pairs");
  s.number("time_sync_prior_drift_ppm", LIVE_REF(double, timeSync.priorDriftPpm), opt::Unit{"ppm"}, closed(0, 1e5),
           "1-sigma rate error assumed while the fit has a single pair")
      .why("0 to 1e5 ppm");
  s.optNumber("star_noise_rad", LIVE_REF(std::optional<double>, starNoise), opt::Unit{"rad"}, openLo(0, 0.1),
              "R override, 1-sigma; null = each star's sigma_rad", true)
      .why("null or a sigma in (0, 0.1] rad");
  s.optNumber("imu_clock_ppm", LIVE_REF(std::optional<double>, imuClockPpm), opt::Unit{"ppm"}, closed(-10000, 10000),
              "the IMU clock's known rate error (+ = fast), applied without a TIME_SYNC fit; null = unknown", true)
      .why("null or a rate error from -10000 to 10000 ppm");
  return s;
}
#undef LIVE_REF

}  // namespace

const opt::Schema<LiveOptions>& LiveOptions::schema() {
  static const Schema s = declare();
  return s;
}

json LiveOptions::toJson() const { return schema().write(*this); }

LiveOptions LiveOptions::fromJson(const json& j, const std::string& w) {
  LiveOptions o;
  schema().read(o, j, w);
  o.validate(w);
  return o;
}

void LiveOptions::validate(const std::string& w) const { schema().validate(*this, w); }

std::string LiveOptions::print(const std::string& w) const { return schema().print(*this, w); }

}  // namespace starcal::live
