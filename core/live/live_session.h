// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file live_session.h
/// LiveSession: bytes from a live link (or a recording of one) in, engine events out.
///
/// Pipeline: FrameDecoder (CRC, resync) -> LinkHealth (gaps, duplicates, reordering, reboots,
/// clock steps) -> IMU reorder buffer -> conversion to engine events:
///  - IMU batches become ImuSample (dt from consecutive times of validity); gaps of up to
///    maxBridgeSamples are bridged by holding the last rates (flagged, counted, attitude
///    covariance inflated by the feeder); a larger gap stops the session with the reason.
///  - star lists wait until the IMU time reaches their time of validity; each identified star
///    becomes a StarMeasurement whose r_n comes from the StarReferenceProvider. STAR_ATTITUDE
///    frames travel the same way and become the frame's AttitudeMeasurement (C_n_s = C_n_c C_c_s
///    with C_n_c from the provider at the frame time).
///  - zero-velocity references at the scenario's interval of engine time (static base).
///  - TIME_SYNC pairs fit each source's clock to TAI (ClockFit, time_sync.h). When the star
///    lists come from another source than the IMU and both clocks are related to TAI, star
///    times of validity are mapped onto the IMU clock through TAI before they wait; otherwise
///    the two are taken as one clock (said once).
///  - clock steps, reboots and restarts split the time base: the first sample after a split is
///    taken one nominal period after the last one, and later times of that stream are shifted
///    by the measured step so engine time stays continuous.
/// Deterministic: the output depends only on the sequence of calls and their rx_ns arguments,
/// so a recording replayed through the same calls gives the same events bit for bit.
/// No Qt, no I/O; the app does the sockets and the clock.
#include <cstdint>
#include <deque>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "link_decoder.h"
#include "link_health.h"
#include "live_events.h"
#include "live_options.h"
#include "star_reference.h"
#include "time_sync.h"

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
  std::uint64_t star_defines = 0;          ///< STAR_DEFINE frames (protocol 1.1)
  std::uint64_t stars_defined = 0;         ///< star definitions in them
  std::uint64_t imu_samples_tai_rate = 0;  ///< samples whose dt was put on the TAI scale by the clock fit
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
};

class LiveSession : public DataSource {
 public:
  LiveSession(const LiveOptions& opt, std::unique_ptr<StarReferenceProvider> refs);

  /// Bytes of a byte stream (TCP, serial) received at rx_ns (any monotonic clock, ns).
  void feedStream(const std::uint8_t* p, std::size_t n, std::int64_t rx_ns);
  /// One UDP datagram (frames never span datagrams).
  void feedDatagram(const std::uint8_t* p, std::size_t n, std::int64_t rx_ns);
  /// End of a byte stream (TCP closed, port closed): an incomplete frame is abandoned.
  void endOfStream(std::int64_t rx_ns);
  /// Time passes without data: releases IMU frames held longer than the reorder window.
  void tick(std::int64_t rx_ns);
  /// True when tick() could change something (frames are held for reordering).
  bool holding() const { return !held_.empty(); }
  /// End of the session: releases everything held and the star frames the IMU has reached.
  void finish();

  bool next(Event& out) override;
  bool ended() const override { return finished_ && out_.empty(); }

  bool stopped() const { return stopped_; }
  const std::string& stopReason() const { return stopReason_; }
  /// Engine time of the last IMU sample emitted, s.
  double imuTime() const { return lastT_; }
  const LiveCounters& counters() const { return c_; }
  const link::DecoderCounters& decoderCounters() const { return dec_.counters(); }
  const link::LinkHealth& health() const { return health_; }
  /// The DEVICE_INFO strings seen last ("" when none).
  const std::string& deviceName() const { return deviceName_; }
  const std::string& deviceFirmware() const { return deviceFw_; }
  bool simulated() const { return simulated_; }
  /// {"decoder": {...}, "streams": [...], "session": {...}, "time_sync": {...}, "stopped": reason|null}
  nlohmann::json linkJson() const;

 private:
  struct Held {
    link::Frame frame;
    link::Verdict verdict;
    std::int64_t rx_ns;
  };
  struct PendingStars {
    std::int64_t t_ns;  // engine ns
    link::StarList list;
    std::optional<std::int64_t> taiNs;           // TAI of the time of validity, when the source's clock is related
    std::optional<link::StarAttitude> attitude;  // a STAR_ATTITUDE frame instead of a star list
  };
  struct PendingTruth {
    std::int64_t t_ns;
    link::SimTruth truth;
  };
  /// One source's clock against TAI.
  struct SourceSync {
    ClockFit fit;
    std::uint64_t pairs = 0, outliers = 0, restarts = 0, resets = 0, leapMismatches = 0, warnings = 0;
    std::uint8_t timeBase = 0;  // header time base of its TIME_SYNC frames (the clock device_ns is on)
    std::uint8_t reference = 0;
    std::uint32_t accuracyNs = 0xFFFFFFFFu;
    std::int8_t taiMinusUtc = 0;
    bool suspended = false;  // a data stream of the source split: wait for the next pair
    bool leapWarned = false, dubiousWarned = false;
    std::int8_t leapWarnedValue = 0;
  };
  struct StreamClock {
    std::int64_t offset_ns = 0;  // engine ns = tov - offset
    double period_ns = 0.0;      // last settled period before a split
  };

  void onFrame(link::Frame& f);
  /// Refuses what no device sends (times beyond +-126 years, non-finite or absurd values): a
  /// reason to drop the whole frame, or "" after removing the bad samples or stars (counted).
  std::string screen(link::Frame& f);
  void releaseHeld(std::int64_t now_ns, bool all);
  void processImu(const link::Frame& f, const link::Verdict& v);
  void emitSample(const ImuSample& s, std::uint32_t flags, const Vec3& rateSigma = Vec3::Zero());
  void releaseImu(bool all);
  void releaseSample(const ImuEvent& e);
  void releaseDue(std::int64_t upTo_ns);
  void emitStars(const PendingStars& p);
  void status(StatusEvent::Severity sev, const std::string& code, const std::string& text);
  void stop(const std::string& reason);
  std::int64_t mapTime(const link::FrameHeader& h, const link::Verdict& v);
  void onTimeSync(const link::FrameHeader& h, const link::Verdict& v, const link::TimeSync& ts);
  void syncWarning(SourceSync& s, const std::string& code, const std::string& text);
  /// TAI of time tov on the clock of (source, time base); false when not related to TAI.
  bool toTai(std::uint8_t source, std::uint8_t timeBase, std::int64_t tov, std::int64_t& tai) const;
  bool fromTai(std::uint8_t source, std::uint8_t timeBase, std::int64_t tai, std::int64_t& tov) const;
  const SourceSync* usableSync(std::uint8_t source, std::uint8_t timeBase) const;
  /// How star frames of source src get their engine time: true when through TAI (t set), false
  /// when the caller uses the shared-clock mapping; unsynced set when the frame must be dropped.
  bool mapStarTime(const link::FrameHeader& h, std::int64_t& t, bool& unsynced);
  nlohmann::json timeSyncJson() const;

  LiveOptions opt_;
  std::unique_ptr<StarReferenceProvider> refs_;
  link::FrameDecoder dec_;
  link::LinkHealth health_;
  std::vector<link::Frame> decoded_;
  std::int64_t rx_ = 0;
  // IMU ordering
  bool imuStarted_ = false;
  std::uint32_t imuNext_ = 0;  // wire sequence expected next
  std::int64_t imuNextU_ = 0;  // the same, unwrapped (keys of held_)
  std::map<std::int64_t, Held> held_;
  std::int64_t periodNs_ = 10'000'000;  // nominal IMU sample period
  // IMU state
  bool haveSample_ = false;
  std::int64_t lastTov_ = 0;    // device ns of the last sample
  std::int64_t lastEng_ = 0;    // engine ns of the last sample
  std::int64_t imuOffset_ = 0;  // engine = tov - imuOffset_
  bool pendingSplit_ = false;
  Vec3 lastRateTheta_ = Vec3::Zero(), lastRateVel_ = Vec3::Zero();  // per second
  double lastT_ = 0.0;
  double nextVel_ = 0.0;
  std::map<link::StreamKey, StreamClock> clocks_;
  std::map<std::uint8_t, SourceSync> syncs_;
  bool haveImuSource_ = false;
  std::uint8_t imuSource_ = 0, imuTimeBase_ = 0;
  std::map<std::uint8_t, bool> starSourceMapped_;   // star source -> has been mapped through TAI
  std::map<std::uint8_t, bool> sharedClockWarned_;  // star source -> the "shared clock" message was given
  std::map<std::uint8_t, bool> starOutageWarned_;   // star source -> "not used until related again" given
  std::deque<PendingStars> stars_;
  std::size_t starsPending_ = 0;                           // stars in stars_
  static constexpr std::size_t kMaxPendingStars = 100000;  // ~10 MB of star lists waiting for the IMU
  std::deque<ImuEvent> imuDelay_;                          // samples waiting for their star lists (maxStarLatency)
  std::int64_t releasedEng_ = std::numeric_limits<std::int64_t>::min() / 4;  // engine ns of the last sample released
  std::optional<std::int64_t> engToTai_;  // TAI - engine ns of the last star frame with TAI
  std::deque<PendingTruth> truth_;
  std::deque<Event> out_;
  LiveCounters c_;
  std::set<std::pair<int, std::int64_t>> unknownNamed_;  // unknown (code, id) already named
  bool noTaiWarned_ = false;
  bool stopped_ = false, finished_ = false, simulated_ = false;
  std::string stopReason_, deviceName_, deviceFw_;
};

}  // namespace starcal::live
