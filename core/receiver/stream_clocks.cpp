// SPDX-License-Identifier: GPL-3.0-or-later
#include "receiver/stream_clocks.h"

#include <cstdio>

namespace starcal::live {

namespace lk = starcal::link;

StreamClocks::StreamClocks(bool mapStarTimes, StatusFn status)
    : mapStarTimes_(mapStarTimes), status_(std::move(status)) {}

std::int64_t StreamClocks::mapTime(const lk::FrameHeader& h, const lk::Verdict& v, std::int64_t imuOffsetNs) {
  const lk::StreamKey key{h.source_id, h.type};
  auto [it, inserted] = clocks_.try_emplace(key);
  Clock& sc = it->second;
  if (inserted || v.seq == lk::SeqEvent::First || v.seq == lk::SeqEvent::Reboot || v.seq == lk::SeqEvent::Restart) {
    sc.offset_ns = imuOffsetNs;  // one clock for the device: start from the IMU's mapping
  } else if (v.splitsTimeBase()) {
    const double d = v.seq == lk::SeqEvent::Gap ? static_cast<double>(v.lost) + 1.0 : 1.0;
    if (sc.period_ns > 0) {
      sc.offset_ns = tadd(sc.offset_ns, tsub(v.tov_step_ns, roundNs(d * sc.period_ns)));
    } else {
      sc.offset_ns = imuOffsetNs;
    }
    char buf[160];
    std::snprintf(buf, sizeof buf, "clock step on stream %s/%u: %.6f s; later times shifted",
                  lk::messageTypeName(h.type), h.source_id,
                  static_cast<double>(v.tov_step_ns) * 1e-9 - d * sc.period_ns * 1e-9);
    status_(StatusEvent::Severity::Warning, "clock_step", buf);
  }
  return tsub(h.tov_ns, sc.offset_ns);
}

void StreamClocks::notePeriod(const lk::StreamKey& key, double period_s) { clocks_[key].period_ns = period_s * 1e9; }

StreamClocks::StarTime StreamClocks::mapStarTime(const lk::FrameHeader& h, const ImuClock& imu,
                                                 const SourceClocks& clocks, std::int64_t& t) {
  if (!imu.known || h.source_id == imu.source) return StarTime::SharedClock;  // one device, one clock
  const std::uint8_t src = h.source_id;
  char buf[320];
  if (!mapStarTimes_) {
    if (!sharedClockWarned_[src]) {
      sharedClockWarned_[src] = true;
      std::snprintf(buf, sizeof buf,
                    "star source %u differs from IMU source %u, and mapping through TAI is off: star times are taken "
                    "on the IMU clock as if shared",
                    src, imu.source);
      status_(StatusEvent::Severity::Warning, "shared_clock", buf);
    }
    return StarTime::SharedClock;
  }
  std::int64_t tai = 0, imuTov = 0;
  if (imu.started && clocks.toTai(src, h.time_base, h.tov_ns, tai) &&
      clocks.fromTai(imu.source, imu.timeBase, tai, imuTov)) {
    t = tsub(imuTov, imu.offsetNs);
    starSourceMapped_[src] = true;
    starOutageWarned_[src] = false;
    return StarTime::ViaTai;
  }
  if (starSourceMapped_[src]) {
    // Mapped before: the relation is being re-established (reboot, step, outlier). A frame on
    // the wrong clock would bias the estimate, so it is not used.
    if (!starOutageWarned_[src]) {
      starOutageWarned_[src] = true;
      std::snprintf(
          buf, sizeof buf,
          "star frames of source %u not used until its clock and the IMU's (source %u) are related to TAI again", src,
          imu.source);
      status_(StatusEvent::Severity::Warning, "star_time_unsynced", buf);
    }
    return StarTime::Unsynced;
  }
  if (!sharedClockWarned_[src]) {
    sharedClockWarned_[src] = true;
    std::snprintf(
        buf, sizeof buf,
        "star source %u and IMU source %u are different devices, but their clocks are not both related to TAI "
        "(TIME_SYNC): star times are taken on the IMU clock as if shared; an offset between the clocks biases "
        "the calibration (the sky moves 15\"/s)",
        src, imu.source);
    status_(StatusEvent::Severity::Warning, "shared_clock", buf);
  }
  return StarTime::SharedClock;
}

}  // namespace starcal::live
