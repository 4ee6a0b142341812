// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file imu_sequencer.h
/// ImuSequencer: IMU frames in, engine IMU samples out, in order and on one continuous time line.
///  - a reorder buffer keyed by the unwrapped wire sequence: a frame waits for a missing earlier one
///    up to reorderWindowNs of receive time or reorderMaxFrames held; one that comes after its slot
///    was released is discarded (counted, warned);
///  - times: dt from consecutive times of validity; the first sample and the first after a time-base
///    split (reboot, restart, clock step) get the nominal period (kAssumedInterval), and later times
///    are shifted so engine time stays continuous; on a fitted IMU clock dt is put on the TAI scale;
///  - gaps of up to maxBridgeSamples are bridged with linearly interpolated rates (kBridged, with
///    the rate sigma); a larger gap stops the sequencer (the held frames are dropped, the samples
///    before it released, then the stopped hook is called with the reason);
///  - the latency delay: a sample is released only once the IMU is maxStarLatency past it, so the
///    star lists of its time have had their latency budget to come.
/// Deterministic: the output depends only on the calls and their receive times. No I/O.
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <optional>
#include <string>

#include "link/link_health.h"
#include "link/link_protocol.h"
#include "pipeline/events.h"
#include "receiver/live_counters.h"
#include "receiver/source_clocks.h"
#include "receiver/stream_clocks.h"
#include "receiver/time_sync.h"

namespace starcal::live {

class ImuSequencer {
 public:
  struct Options {
    int maxBridgeSamples = 50;                  ///< LiveOptions::maxBridgeSamples
    std::int64_t reorderWindowNs = 50'000'000;  ///< LiveOptions::reorderWindowNs
    std::size_t reorderMaxFrames = 64;          ///< LiveOptions::reorderMaxFrames
    double maxStarLatency = 1.5;                ///< s, LiveOptions::maxStarLatency: the delay of every sample
    std::optional<double> imuClockPpm;          ///< LiveOptions::imuClockPpm: the rate without a fit
  };
  struct Hooks {
    StatusFn status;                                  ///< warnings: imu_late_discarded, imu_time_split, imu_gap_bridged
    std::function<void(const ImuEvent&)> release;     ///< a sample leaves the latency delay
    std::function<void(const std::string&)> stopped;  ///< a gap beyond the bridge limit stopped the sequencer
    /// The IMU clock's fit to TAI now (SourceClocks::usable), or nullptr; unset: none.
    std::function<const ClockFit*(std::uint8_t source, std::uint8_t timeBase)> taiClock;
  };
  /// c: the session's counters; the sequencer counts imu_frames, imu_samples, imu_late_used,
  /// imu_late_discarded, imu_out_of_order_samples, imu_gaps_bridged, imu_samples_bridged,
  /// imu_device_faults, imu_samples_tai_rate and imu_samples_stated_rate.
  ImuSequencer(const Options& opt, LiveCounters& c, Hooks hooks);

  /// An IMU_INCREMENTS frame (not a duplicate) with its health verdict, received at rx_ns.
  void onFrame(const link::Frame& f, const link::Verdict& v, std::int64_t rx_ns);
  /// Processes the held frames that are in order, and the others held longer than the reorder
  /// window at receive time now_ns (all: every held frame).
  void releaseHeld(std::int64_t now_ns, bool all);
  /// Releases the samples whose latency delay is over (all: every delayed sample).
  void releaseDelayed(bool all);

  bool holding() const { return !held_.empty(); }
  bool stopped() const { return stopped_; }
  const std::string& stopReason() const { return stopReason_; }
  /// Engine time of the last sample converted (released or still delayed), s.
  double lastT() const { return lastT_; }
  /// Engine ns of the last sample converted.
  std::int64_t lastEngineNs() const { return lastEng_; }
  /// True once a sample has been converted (the IMU clock's offset is set).
  bool started() const { return haveSample_; }
  /// Engine ns = IMU time of validity - offsetNs() (valid once started()).
  std::int64_t offsetNs() const { return offset_; }
  /// The IMU's sample period, ns (the last batch's sample_period_ns; 10 ms before any).
  std::int64_t periodNs() const { return periodNs_; }
  ImuClock clock() const { return {haveSource_, source_, timeBase_, haveSample_, offset_}; }

 private:
  struct Held {
    link::Frame frame;
    link::Verdict verdict;
    std::int64_t rx_ns;
  };
  void process(const link::Frame& f, const link::Verdict& v);
  void emitSample(const ImuSample& s, std::uint32_t flags, const Vec3& rateSigma = Vec3::Zero());
  void stop(const std::string& reason);
  void status(StatusEvent::Severity sev, const std::string& code, const std::string& text);

  Options opt_;
  LiveCounters& c_;
  Hooks hooks_;
  // ordering
  bool started_ = false;
  std::uint32_t next_ = 0;  // wire sequence expected next
  std::int64_t nextU_ = 0;  // the same, unwrapped (keys of held_)
  std::map<std::int64_t, Held> held_;
  std::int64_t periodNs_ = 10'000'000;  // nominal IMU sample period
  // the IMU's clock and the last sample
  bool haveSource_ = false;
  std::uint8_t source_ = 0, timeBase_ = 0;  // of the last IMU frame received
  bool haveSample_ = false;
  std::int64_t lastTov_ = 0;                                        // device ns of the last sample
  std::int64_t lastEng_ = 0;                                        // engine ns of the last sample
  std::int64_t offset_ = 0;                                         // engine = tov - offset_
  Vec3 lastRateTheta_ = Vec3::Zero(), lastRateVel_ = Vec3::Zero();  // per second
  double lastT_ = 0.0;
  std::deque<ImuEvent> delay_;  // samples waiting for their star lists (maxStarLatency)
  bool stopped_ = false;
  std::string stopReason_;
};

}  // namespace starcal::live
