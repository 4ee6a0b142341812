// SPDX-License-Identifier: GPL-3.0-or-later
#include "receiver/live_counters.h"

#include <nlohmann/json.hpp>

namespace starcal::live {

using nlohmann::json;
namespace lk = starcal::link;

json linkCountersJson(const lk::DecoderCounters& d, const lk::LinkHealth& health, const LiveCounters& c,
                      std::size_t starFramesWaiting) {
  json dec = {{"bytes_fed", d.bytes_fed},
              {"bytes_in_frames", d.bytes_in_frames},
              {"bytes_skipped", d.bytes_skipped},
              {"frames_ok", d.frames_ok},
              {"bad_header_crc", d.bad_header_crc},
              {"bad_payload_crc", d.bad_payload_crc},
              {"crc_failures", d.crcFailures()},
              {"oversize", d.oversize},
              {"unknown_type", d.unknown_type},
              {"unsupported_major", d.unsupported_major},
              {"malformed", d.malformed},
              {"newer_minor", d.newer_minor},
              {"resyncs", d.resyncs},
              {"truncated", d.truncated},
              {"queue_overflow", d.queue_overflow}};
  json streams = json::array();
  for (const auto& [k, s] : health.streams()) {
    streams.push_back({{"source", k.source_id},
                       {"type", lk::messageTypeName(k.type)},
                       {"frames", s.frames},
                       {"in_order", s.in_order},
                       {"gaps", s.gaps},
                       {"lost", s.lost},
                       {"late", s.late},
                       {"duplicates", s.duplicates},
                       {"reboots", s.reboots},
                       {"restarts", s.restarts},
                       {"clock_backwards", s.clock_backwards},
                       {"clock_jumps", s.clock_jumps},
                       {"time_discontinuities", s.time_discontinuities},
                       {"time_base_changes", s.time_base_changes},
                       {"degraded", s.degraded},
                       {"period_s", s.period_s}});
  }
  const lk::LinkTotals t = health.totals();
  json totals = {{"frames", t.streams.frames},
                 {"gaps", t.streams.gaps},
                 {"lost", t.streams.lost},
                 {"late", t.streams.late},
                 {"duplicates", t.streams.duplicates},
                 {"reboots", t.streams.reboots},
                 {"restarts", t.streams.restarts},
                 {"clock_backwards", t.streams.clock_backwards},
                 {"clock_jumps", t.streams.clock_jumps},
                 {"time_discontinuities", t.streams.time_discontinuities},
                 {"crc_failures", d.crcFailures()}};
  json ses = {{"frames", c.frames},
              {"duplicates_dropped", c.duplicates_dropped},
              {"imu_frames", c.imu_frames},
              {"imu_samples", c.imu_samples},
              {"imu_late_used", c.imu_late_used},
              {"imu_late_discarded", c.imu_late_discarded},
              {"imu_out_of_order_samples", c.imu_out_of_order_samples},
              {"imu_gaps_bridged", c.imu_gaps_bridged},
              {"imu_samples_bridged", c.imu_samples_bridged},
              {"imu_device_faults", c.imu_device_faults},
              {"imu_samples_faulty", c.imu_samples_faulty},
              {"time_base_splits", c.time_base_splits},
              {"star_frames", c.star_frames},
              {"star_frames_used", c.star_frames_used},
              {"star_frames_stale", c.star_frames_stale},
              {"stars_received", c.stars_received},
              {"stars_unidentified", c.stars_unidentified},
              {"stars_no_reference", c.stars_no_reference},
              {"stars_unknown_id", c.stars_no_reference},
              {"star_defines", c.star_defines},
              {"stars_defined", c.stars_defined},
              {"imu_samples_tai_rate", c.imu_samples_tai_rate},
              {"imu_samples_stated_rate", c.imu_samples_stated_rate},
              {"star_frames_tai_held", c.star_frames_tai_held},
              {"attitude_frames", c.attitude_frames},
              {"attitude_invalid", c.attitude_invalid},
              {"attitude_no_reference", c.attitude_no_reference},
              {"attitude_cov_out_of_range", c.attitude_cov_out_of_range},
              {"star_sigma_out_of_range", c.star_sigma_out_of_range},
              {"truth_frames", c.truth_frames},
              {"status_frames", c.status_frames},
              {"info_frames", c.info_frames},
              {"time_sync_frames", c.time_sync_frames},
              {"star_frames_mapped", c.star_frames_mapped},
              {"star_frames_unsynced", c.star_frames_unsynced},
              {"velocity_references", c.velocity_references},
              {"star_frames_waiting", starFramesWaiting},
              {"frames_rejected", c.frames_rejected},
              {"star_frames_dropped_memory", c.star_frames_dropped_memory},
              {"frames_with_rejected_values", c.frames_with_rejected_values},
              {"imu_samples_rejected", c.imu_samples_rejected},
              {"stars_rejected", c.stars_rejected}};
  return {{"decoder", dec}, {"streams", streams}, {"totals", totals}, {"session", ses}};
}

}  // namespace starcal::live
