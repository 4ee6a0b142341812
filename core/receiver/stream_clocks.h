// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file stream_clocks.h
/// StreamClocks: engine time of every stream's frames. Each stream (source, message type) maps its
/// times of validity to engine time by an offset, engine = tov - offset: at its first frame (and
/// after a reboot or counter restart) the IMU's offset (one clock for the device); after a clock
/// step the offset takes up the measured step, so engine time stays continuous. Star frames from
/// another source than the IMU are mapped onto the IMU clock through TAI when both clocks are
/// related to it (SourceClocks), or taken on the IMU clock as if shared (said once per source).
/// Deterministic, no I/O: the warnings go to the status function it is given.
#include <cstdint>
#include <map>
#include <string>

#include "link/link_health.h"
#include "link/link_protocol.h"
#include "receiver/source_clocks.h"

namespace starcal::live {

/// The IMU's clock as the other streams see it (ImuSequencer).
struct ImuClock {
  bool known = false;  ///< an IMU frame has come: source and timeBase are set
  std::uint8_t source = 0, timeBase = 0;
  bool started = false;       ///< a sample has been converted: offsetNs is set
  std::int64_t offsetNs = 0;  ///< engine ns = IMU tov - offsetNs
};

class StreamClocks {
 public:
  /// mapStarTimes: LiveOptions::mapStarTimes (false: star times are always taken on the IMU clock).
  StreamClocks(bool mapStarTimes, StatusFn status);

  /// Engine ns of the frame of header h (health verdict v); imuOffsetNs: the IMU's offset now.
  /// A time-base split of the stream shifts its offset by the measured step (clock_step warning).
  std::int64_t mapTime(const link::FrameHeader& h, const link::Verdict& v, std::int64_t imuOffsetNs);
  /// Remembers the settled period of a regular stream (LinkHealth's period_s > 0) for its next split.
  void notePeriod(const link::StreamKey& key, double period_s);

  enum class StarTime {
    SharedClock,  ///< use mapTime's engine time (same source as the IMU, no IMU yet, or not both related to TAI)
    ViaTai,       ///< t is the engine time through TAI
    Unsynced,     ///< mapped through TAI before, not now: the frame must not be used
  };
  /// How the star frame of header h gets its engine time t.
  StarTime mapStarTime(const link::FrameHeader& h, const ImuClock& imu, const SourceClocks& clocks, std::int64_t& t);
  /// True once a star frame came from another source than the IMU (time_sync.mode is then "tai"
  /// or "shared_clock", else "one_source").
  bool otherStarSource() const { return !starSourceMapped_.empty() || !sharedClockWarned_.empty(); }

 private:
  struct Clock {
    std::int64_t offset_ns = 0;  // engine ns = tov - offset
    double period_ns = 0.0;      // last settled period before a split
  };
  bool mapStarTimes_;
  StatusFn status_;
  std::map<link::StreamKey, Clock> clocks_;
  std::map<std::uint8_t, bool> starSourceMapped_;   // star source -> has been mapped through TAI
  std::map<std::uint8_t, bool> sharedClockWarned_;  // star source -> the "shared clock" message was given
  std::map<std::uint8_t, bool> starOutageWarned_;   // star source -> "not used until related again" given
};

}  // namespace starcal::live
