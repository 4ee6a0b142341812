// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file link_health.h
/// Per-stream sequence and clock tracking for the live link (docs/protocol.md, "Receiver
/// rules"). A stream is one (source id, message type) pair; each has its own 32-bit
/// sequence counter that wraps from 2^32-1 to 0.
///
/// LinkHealth classifies every good frame (SeqEvent, ClockEvent) so that the receiver can
/// drop duplicates, hold late frames in a reorder window, account for lost IMU increments and
/// split the time base at reboots and clock steps; and it keeps plain counters for the
/// operator. It never drops anything itself. No Qt: receive times are passed in (ns of any
/// monotonic clock, e.g. QElapsedTimer::nsecsElapsed()).
#include <array>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "link/link_decoder.h"
#include "link/link_protocol.h"

namespace starcal::link {

/// Wrap-aware difference of two 32-bit sequence counters: the signed distance from prev to
/// now, in (-2^31, 2^31]. seqDelta(0, 0xFFFFFFFF) == 1.
inline std::int32_t seqDelta(std::uint32_t now, std::uint32_t prev) { return static_cast<std::int32_t>(now - prev); }

enum class SeqEvent : std::uint8_t {
  First,      ///< first frame of this stream
  InOrder,    ///< sequence = previous + 1
  Gap,        ///< sequence jumped forward: Verdict::lost frames are missing (so far)
  Late,       ///< older than the newest, not seen before: a reordered frame (fills a gap)
  Duplicate,  ///< same sequence and same time of validity as a frame already seen: drop it
  Reboot,     ///< counter restarted with the REBOOTED flag: new session, new time base
  Restart,    ///< counter went back (or reused) without the flag: treated as a new session
  Ignored,    ///< too many streams; not tracked
};

enum class ClockEvent : std::uint8_t {
  None,  ///< not checked (first, late, duplicate, new session)
  Ok,
  Backwards,        ///< time of validity lower than the previous frame's
  Jump,             ///< interval differs from sequence-step x period by more than the tolerance (for a
                    ///< frame of samples: the first sample's time from the previous frame's last)
  Announced,        ///< TIME_DISCONTINUITY flag set: a step the device told us about
  TimeBaseChanged,  ///< time-base code differs from the previous frame's
};

struct Verdict {
  SeqEvent seq = SeqEvent::First;
  ClockEvent clock = ClockEvent::None;
  std::uint32_t lost = 0;        ///< for Gap: frames missing between the previous and this one
  std::int64_t tov_step_ns = 0;  ///< tov minus the previous frame's tov (when checked)
  /// True when the frame must not be used: it is a duplicate of one already delivered.
  bool drop() const { return seq == SeqEvent::Duplicate; }
  /// True when this frame starts a new time-base segment for the stream.
  bool splitsTimeBase() const {
    return seq == SeqEvent::Reboot || seq == SeqEvent::Restart || clock == ClockEvent::Backwards ||
           clock == ClockEvent::Jump || clock == ClockEvent::Announced || clock == ClockEvent::TimeBaseChanged;
  }
};

struct StreamKey {
  std::uint8_t source_id = 0;
  std::uint8_t type = 0;
  auto operator<=>(const StreamKey&) const = default;
};

/// Counters of one stream. Monotonic except rate_hz, lost and the last_* fields.
struct StreamStats {
  std::uint64_t frames = 0;  ///< every frame offered, duplicates included
  std::uint64_t in_order = 0;
  std::uint64_t gaps = 0;  ///< gap events
  std::uint64_t lost = 0;  ///< frames missing now: gap sizes minus late arrivals
  std::uint64_t late = 0;  ///< reordered frames that filled a gap
  std::uint64_t duplicates = 0;
  std::uint64_t reboots = 0;
  std::uint64_t restarts = 0;
  std::uint64_t clock_backwards = 0;
  std::uint64_t clock_jumps = 0;
  std::uint64_t time_discontinuities = 0;  ///< frames with TIME_DISCONTINUITY
  std::uint64_t time_base_changes = 0;
  std::uint64_t degraded = 0;  ///< frames with DEGRADED
  double rate_hz = 0.0;   ///< frame rate in device time (tov; receipt time without tov) over the last completed window
  double period_s = 0.0;  ///< estimated tov interval per sequence step, 0 = unknown
  std::uint32_t last_sequence = 0;
  std::int64_t last_tov_ns = 0;
  std::int64_t last_rx_ns = 0;
};

/// Sum over streams plus the decoder's checksum counters.
struct LinkTotals {
  StreamStats streams;  ///< field-wise sum (rate_hz summed, period_s and last_* unused)
  std::uint64_t crc_failures = 0;
  std::uint64_t bad_header_crc = 0;
  std::uint64_t bad_payload_crc = 0;
  std::uint64_t bytes_skipped = 0;
  std::uint64_t untracked_frames = 0;  ///< frames of streams beyond Options::max_streams
  std::size_t stream_count = 0;
};

class LinkHealth {
 public:
  struct Options {
    /// How far back (in sequence numbers, at most 64) a frame is still "late" rather than a
    /// counter restart. 64 frames is 640 ms at 100 Hz: more than any sane UDP reordering.
    std::uint32_t reorder_window = 64;
    /// A forward jump larger than this is taken as a restart, not a gap (~46 h at 100 Hz).
    std::uint32_t max_gap = 1u << 24;
    /// Clock-step tolerance: |dt - d*period| > clock_tolerance_ns + clock_tolerance_frac*d*period.
    std::int64_t clock_tolerance_ns = 50'000'000;
    double clock_tolerance_frac = 0.25;
    /// Intervals needed before the period estimate is trusted for Jump detection.
    int period_settle_intervals = 4;
    /// Message types checked for forward jumps (bit k = type k, types 0..63). Status and info
    /// are event-driven and only checked for going backwards.
    std::uint64_t regular_type_mask = (1ull << 0x01) | (1ull << 0x02) | (1ull << 0x03) | (1ull << 0x06);
    /// Receive-rate averaging window.
    std::int64_t rate_window_ns = 1'000'000'000;
    std::size_t max_streams = 64;
  };

  LinkHealth();
  explicit LinkHealth(Options opts);

  /// The samples a frame carries (an IMU batch): the first and the last sample's time of validity
  /// and their number. A device may batch a varying number of samples (our simulator cuts a batch
  /// where a star list goes out), so such a stream's clock is checked sample to sample: the first
  /// sample of a frame must follow the previous frame's last one by one sample period (plus the
  /// samples of any lost frames), not by a frame period.
  struct Span {
    std::int64_t first_tov_ns = 0;
    std::int64_t last_tov_ns = 0;
    std::uint32_t count = 0;  ///< 0: the frame carries no samples (checked by its header time)
  };

  /// Classifies a good frame and updates the counters. rx_ns: receipt time, monotonic ns.
  Verdict onFrame(const FrameHeader& h, std::int64_t rx_ns);
  /// The same, with an IMU batch's samples as its Span (every other message: the header only).
  Verdict onFrame(const Frame& f, std::int64_t rx_ns);
  Verdict onFrame(StreamKey key, std::uint32_t sequence, std::uint8_t flags, std::uint8_t time_base,
                  std::int64_t tov_ns, std::int64_t rx_ns);
  Verdict onFrame(StreamKey key, std::uint32_t sequence, std::uint8_t flags, std::uint8_t time_base,
                  std::int64_t tov_ns, std::int64_t rx_ns, const Span& span);

  /// Records the decoder's counters (checksum failures, skipped bytes) for totals().
  void setDecoderCounters(const DecoderCounters& c) { decoder_ = c; }

  /// The stream's counters, or nullptr when it has not been seen.
  const StreamStats* stream(StreamKey key) const;
  std::vector<std::pair<StreamKey, StreamStats>> streams() const;
  LinkTotals totals() const;
  void reset();

 private:
  struct State {
    StreamStats stats;
    bool started = false;
    bool last_rebooted = false;
    std::uint8_t time_base = 0;
    std::uint64_t seen = 0;                   // bit k: sequence last_sequence - k was received
    std::array<std::int64_t, 64> tov_ring{};  // tov by sequence & 63, for the duplicate test
    double period_ns = 0.0;
    int period_intervals = 0;
    // frames with samples (Span): the last in-order frame's last sample, the sample period
    // estimate and the largest batch seen (0: no frame with samples yet)
    std::int64_t last_sample_tov = 0;
    double sample_period_ns = 0.0;
    int sample_intervals = 0;
    std::uint32_t max_count = 0;
    std::int64_t window_start_ns = 0;
    std::uint64_t window_count = 0;
    bool window_tov = false;  // the window counts in tov (device time), not receipt time
  };
  void baseline(State& s, std::uint32_t seq, std::uint8_t time_base, std::int64_t tov, const Span& span);
  ClockEvent checkSpan(State& s, std::int64_t d, const Span& span) const;
  void countRate(State& s, std::int64_t rx_ns, std::int64_t tov_ns) const;
  /// The state of stream key, added on its first frame; null beyond max_streams.
  State* stateOf(StreamKey key);
  /// What the sequence number of a frame of a started stream says; d: seq - last_sequence.
  SeqEvent sequenceEvent(const State& s, std::uint32_t seq, std::int64_t d, bool rebooted, std::int64_t tov_ns) const;
  /// Counts a duplicate, late, reboot or restart frame (the last two start the stream anew):
  /// true then, false for an in-order frame or one after a gap.
  bool countOutOfOrder(State& s, SeqEvent e, std::uint32_t seq, std::int64_t d, std::uint8_t time_base,
                       std::int64_t tov_ns, bool rebooted, const Span& span);
  /// An in-order frame or one after a gap (v.lost lost) moves the window on: the step of its
  /// time of validity from the previous frame's.
  std::int64_t advance(State& s, const Verdict& v, std::uint32_t seq, std::int64_t d, std::int64_t tov_ns,
                       bool rebooted);
  /// The frame period's average, with a step of per_step ns per sequence number.
  static void averagePeriod(State& s, double per_step);
  /// The clock of a frame that moved the window (v.clock; dt its tov step, d its sequence
  /// step): true when the period estimate starts anew.
  bool checkClock(State& s, Verdict& v, StreamKey key, std::uint8_t flags, std::uint8_t time_base, std::int64_t d,
                  std::int64_t dt, const Span& span) const;
  /// checkClock of a frame of samples: checked sample to sample (checkSpan).
  bool checkSampleClock(State& s, Verdict& v, std::int64_t d, std::int64_t dt, const Span& span) const;
  /// checkClock of a frame without samples: a regular stream's step against its settled period.
  bool checkFrameClock(State& s, Verdict& v, StreamKey key, std::int64_t d, std::int64_t dt) const;

  Options opts_;
  std::map<StreamKey, State> streams_;
  DecoderCounters decoder_;
  std::uint64_t untracked_ = 0;
};

}  // namespace starcal::link
