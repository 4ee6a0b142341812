// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file live_counters.h
/// The counters of a LiveSession (what it received, used, bridged, refused) and the JSON of its
/// link report (LiveSession::linkJson: "decoder", "streams", "totals", "session"). Each part of the
/// session counts into the one LiveCounters it is given; users script against these JSON keys.
#include <cstddef>
#include <cstdint>

#include <nlohmann/json_fwd.hpp>

#include "link/link_decoder.h"
#include "link/link_health.h"

namespace starcal::live {

struct LiveCounters {
  std::uint64_t frames = 0;  ///< good frames decoded
  std::uint64_t duplicates_dropped = 0;
  std::uint64_t imu_frames = 0;
  std::uint64_t imu_samples = 0;               ///< real samples passed to the engine
  std::uint64_t imu_late_used = 0;             ///< reordered IMU frames put back in order
  std::uint64_t imu_late_discarded = 0;        ///< arrived after their slot was released
  std::uint64_t imu_out_of_order_samples = 0;  ///< samples not after the previous one: skipped
  std::uint64_t imu_gaps_bridged = 0;
  std::uint64_t imu_samples_bridged = 0;
  std::uint64_t imu_device_faults = 0;  ///< samples with status bits set
  /// Of them, samples flagged GYRO_FAULT, ACCEL_FAULT, GYRO_SATURATED or ACCEL_SATURATED: a value the
  /// sensor says is wrong (the verdict warns, and FAILs above 0.1 %: imu_samples_faulty).
  std::uint64_t imu_samples_faulty = 0;
  std::uint64_t time_base_splits = 0;   ///< all streams
  std::uint64_t star_frames = 0;        ///< star lists received
  std::uint64_t star_frames_used = 0;   ///< passed to the engine
  std::uint64_t star_frames_stale = 0;  ///< their time had passed already
  std::uint64_t stars_received = 0;
  std::uint64_t stars_unidentified = 0;  ///< not flagged identified, or no catalogue
  std::uint64_t stars_no_reference = 0;  ///< the reference provider does not know them
  std::uint64_t truth_frames = 0;
  std::uint64_t status_frames = 0;
  std::uint64_t info_frames = 0;
  std::uint64_t time_sync_frames = 0;
  std::uint64_t star_frames_mapped = 0;    ///< star times mapped onto the IMU clock through TAI
  std::uint64_t star_frames_unsynced = 0;  ///< not used: their clock relation was being re-established
  std::uint64_t velocity_references = 0;
  std::uint64_t star_defines = 0;             ///< STAR_DEFINE frames (protocol 1.1)
  std::uint64_t stars_defined = 0;            ///< star definitions in them
  std::uint64_t imu_samples_tai_rate = 0;     ///< samples whose dt was put on the TAI scale by the clock fit
  std::uint64_t imu_samples_stated_rate = 0;  ///< ... by the stated rate (LiveOptions::imuClockPpm), no fit
  std::uint64_t star_frames_tai_held =
      0;  ///< star frames timed through the last engine-to-TAI offset (relation being re-established)
  // Hostile or broken input (docs/live.md "What the receiver refuses"): counted and said, never used.
  std::uint64_t frames_rejected = 0;              ///< whole frames refused (time out of range, non-finite truth)
  std::uint64_t frames_with_rejected_values = 0;  ///< frames of which some samples or stars were refused
  std::uint64_t imu_samples_rejected = 0;         ///< non-finite or absurd IMU samples (then bridged as missing)
  std::uint64_t stars_rejected = 0;               ///< non-unit directions, bad sigmas
  std::uint64_t star_frames_dropped_memory = 0;   ///< oldest waiting star lists dropped: kMaxPendingStars held
  std::uint64_t attitude_frames =
      0;  ///< STAR_ATTITUDE frames received (protocol 1.1); the used ones count in star_frames_used
  std::uint64_t attitude_invalid = 0;  ///< not used: quaternion not unit, covariance not finite and positive definite
  std::uint64_t attitude_no_reference = 0;  ///< not used: a reference frame the sky reference does not know
  /// Not used: a covariance axis outside [kMinMeasurementSigma, kMaxMeasurementSigma] (live_session.h).
  std::uint64_t attitude_cov_out_of_range = 0;
  /// Stars not used: sigma_rad neither 0 (unknown) nor within [kMinMeasurementSigma, kMaxMeasurementSigma]
  /// (also counted in stars_rejected).
  std::uint64_t star_sigma_out_of_range = 0;
};

/// {"decoder": {...}, "streams": [...], "totals": {...}, "session": {...}} of LiveSession::linkJson:
/// the decoder's and the link health's counters, the session's counters c, and the star frames
/// still waiting for the IMU (session.star_frames_waiting).
nlohmann::json linkCountersJson(const link::DecoderCounters& d, const link::LinkHealth& health, const LiveCounters& c,
                                std::size_t starFramesWaiting);

}  // namespace starcal::live
