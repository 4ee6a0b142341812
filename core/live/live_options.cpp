// SPDX-License-Identifier: GPL-3.0-or-later
#include "live_options.h"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "error.h"
#include "json_util.h"

namespace starcal::live {

using nlohmann::json;

json LiveOptions::toJson() const {
  json j = {{"max_bridge_samples", maxBridgeSamples},
            {"reorder_window_ms", static_cast<double>(reorderWindowNs) * 1e-6},
            {"reorder_max_frames", reorderMaxFrames},
            {"zero_velocity_interval_s", zeroVelocityInterval},
            {"zero_velocity_sigma_m_s", zeroVelocitySigma},
            {"fallback_star_sigma_rad", fallbackStarSigma},
            {"max_star_lag_s", maxStarLag},
            {"max_star_latency_s", maxStarLatency},
            {"map_star_times", mapStarTimes},
            {"time_sync_window", timeSync.window},
            {"time_sync_outlier_sigma", timeSync.outlierSigma},
            {"time_sync_outlier_floor_ns", timeSync.outlierFloorNs},
            {"time_sync_unknown_accuracy_ns", timeSync.unknownAccuracyNs},
            {"time_sync_restart_after_outliers", timeSync.restartAfterOutliers},
            {"time_sync_prior_drift_ppm", timeSync.priorDriftPpm}};
  j["star_noise_rad"] = starNoise ? json(*starNoise) : json(nullptr);
  return j;
}

LiveOptions LiveOptions::fromJson(const json& j, const std::string& w) {
  using namespace jsonu;
  object(j, w);
  onlyKeys(
      j,
      {"max_bridge_samples", "reorder_window_ms", "reorder_max_frames", "zero_velocity_interval_s",
       "zero_velocity_sigma_m_s", "fallback_star_sigma_rad", "max_star_lag_s", "max_star_latency_s", "map_star_times",
       "time_sync_window", "time_sync_outlier_sigma", "time_sync_outlier_floor_ns", "time_sync_unknown_accuracy_ns",
       "time_sync_restart_after_outliers", "time_sync_prior_drift_ppm", "star_noise_rad"},
      w);
  LiveOptions o;
  auto integer = [&](const char* k, std::uint64_t dflt, std::uint64_t hi) {
    const std::uint64_t v = uintOr(j, k, w, dflt);
    if (v > hi) fail(w + "." + k, "an integer from 0 to " + std::to_string(hi), &j.at(k));
    return v;
  };
  o.maxBridgeSamples =
      static_cast<int>(integer("max_bridge_samples", static_cast<std::uint64_t>(o.maxBridgeSamples), 1000000));
  o.reorderWindowNs = static_cast<std::int64_t>(std::llround(
      std::clamp(numberOr(j, "reorder_window_ms", w, static_cast<double>(o.reorderWindowNs) * 1e-6), -1.0, 1e7) * 1e6));
  o.reorderMaxFrames = static_cast<std::size_t>(integer("reorder_max_frames", o.reorderMaxFrames, 1000000));
  o.zeroVelocityInterval = numberOr(j, "zero_velocity_interval_s", w, o.zeroVelocityInterval);
  o.zeroVelocitySigma = numberOr(j, "zero_velocity_sigma_m_s", w, o.zeroVelocitySigma);
  o.fallbackStarSigma = numberOr(j, "fallback_star_sigma_rad", w, o.fallbackStarSigma);
  o.maxStarLag = numberOr(j, "max_star_lag_s", w, o.maxStarLag);
  o.maxStarLatency = numberOr(j, "max_star_latency_s", w, o.maxStarLatency);
  o.mapStarTimes = boolOr(j, "map_star_times", w, o.mapStarTimes);
  o.timeSync.window = static_cast<std::size_t>(integer("time_sync_window", o.timeSync.window, 100000));
  o.timeSync.outlierSigma = numberOr(j, "time_sync_outlier_sigma", w, o.timeSync.outlierSigma);
  o.timeSync.outlierFloorNs = numberOr(j, "time_sync_outlier_floor_ns", w, o.timeSync.outlierFloorNs);
  o.timeSync.unknownAccuracyNs = numberOr(j, "time_sync_unknown_accuracy_ns", w, o.timeSync.unknownAccuracyNs);
  o.timeSync.restartAfterOutliers = static_cast<int>(
      integer("time_sync_restart_after_outliers", static_cast<std::uint64_t>(o.timeSync.restartAfterOutliers), 1000));
  o.timeSync.priorDriftPpm = numberOr(j, "time_sync_prior_drift_ppm", w, o.timeSync.priorDriftPpm);
  if (auto v = optNumber(j, "star_noise_rad", w)) o.starNoise = *v;
  o.validate(w);
  return o;
}

void LiveOptions::validate(const std::string& w) const {
  auto bad = [&](const char* k, const std::string& why) { throw InputError(w + "." + k + ": expected " + why); };
  if (!(maxBridgeSamples >= 0 && maxBridgeSamples <= 1000000)) bad("max_bridge_samples", "0 to 1000000 samples");
  if (!(reorderWindowNs >= 0 && reorderWindowNs <= 10'000'000'000LL)) bad("reorder_window_ms", "0 to 10000 ms");
  if (!(reorderMaxFrames >= 1 && reorderMaxFrames <= 100000)) bad("reorder_max_frames", "1 to 100000 frames");
  if (!(zeroVelocityInterval >= 0 && zeroVelocityInterval <= 3600))
    bad("zero_velocity_interval_s", "0 (none) to 3600 s");
  if (!(zeroVelocitySigma > 0 && zeroVelocitySigma <= 10)) bad("zero_velocity_sigma_m_s", "a sigma in (0, 10] m/s");
  if (!(fallbackStarSigma > 0 && fallbackStarSigma <= 0.1)) bad("fallback_star_sigma_rad", "a sigma in (0, 0.1] rad");
  if (!(maxStarLag > 0 && maxStarLag <= 3600)) bad("max_star_lag_s", "a lag in (0, 3600] s");
  if (!(maxStarLatency >= 0 && maxStarLatency <= 60)) bad("max_star_latency_s", "a latency from 0 to 60 s");
  if (!(timeSync.window >= 1 && timeSync.window <= 100000)) bad("time_sync_window", "1 to 100000 pairs");
  if (!(timeSync.outlierSigma > 0 && timeSync.outlierSigma <= 1000))
    bad("time_sync_outlier_sigma", "a factor in (0, 1000]");
  if (!(timeSync.outlierFloorNs >= 0 && timeSync.outlierFloorNs <= 1e12))
    bad("time_sync_outlier_floor_ns", "0 to 1e12 ns");
  if (!(timeSync.unknownAccuracyNs > 0 && timeSync.unknownAccuracyNs <= 1e12))
    bad("time_sync_unknown_accuracy_ns", "a sigma in (0, 1e12] ns");
  if (!(timeSync.restartAfterOutliers >= 1 && timeSync.restartAfterOutliers <= 1000))
    bad("time_sync_restart_after_outliers", "1 to 1000 pairs");
  if (!(timeSync.priorDriftPpm >= 0 && timeSync.priorDriftPpm <= 1e5)) bad("time_sync_prior_drift_ppm", "0 to 1e5 ppm");
  if (starNoise && !(*starNoise > 0 && *starNoise <= 0.1)) bad("star_noise_rad", "null or a sigma in (0, 0.1] rad");
}

}  // namespace starcal::live
