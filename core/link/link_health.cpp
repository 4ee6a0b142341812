// SPDX-License-Identifier: GPL-3.0-or-later
#include "link/link_health.h"

#include <algorithm>
#include <cmath>

namespace starcal::link {

namespace {
/// a - b of two times of validity, mod 2^64 (no signed overflow).
std::int64_t wrapDiff(std::int64_t a, std::int64_t b) {
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(a) - static_cast<std::uint64_t>(b));
}
}  // namespace

LinkHealth::LinkHealth() : LinkHealth(Options{}) {}

LinkHealth::LinkHealth(Options opts) : opts_(opts) {
  opts_.reorder_window = std::clamp<std::uint32_t>(opts_.reorder_window, 1, 64);
  opts_.max_gap = std::max<std::uint32_t>(opts_.max_gap, 1);
}

Verdict LinkHealth::onFrame(const FrameHeader& h, std::int64_t rx_ns) {
  return onFrame({h.source_id, h.type}, h.sequence, h.flags, h.time_base, h.tov_ns, rx_ns);
}

Verdict LinkHealth::onFrame(const Frame& f, std::int64_t rx_ns) {
  const FrameHeader& h = f.header;
  Span span;
  if (const auto* b = std::get_if<ImuBatch>(&f.message); b && !b->samples.empty()) {
    span.first_tov_ns = b->samples.front().tov_ns;
    span.last_tov_ns = b->samples.back().tov_ns;
    span.count = static_cast<std::uint32_t>(b->samples.size());
  }
  return onFrame({h.source_id, h.type}, h.sequence, h.flags, h.time_base, h.tov_ns, rx_ns, span);
}

Verdict LinkHealth::onFrame(StreamKey key, std::uint32_t seq, std::uint8_t flags, std::uint8_t time_base,
                            std::int64_t tov_ns, std::int64_t rx_ns) {
  return onFrame(key, seq, flags, time_base, tov_ns, rx_ns, Span{});
}

void LinkHealth::baseline(State& s, std::uint32_t seq, std::uint8_t time_base, std::int64_t tov, const Span& span) {
  s.started = true;
  s.stats.last_sequence = seq;
  s.stats.last_tov_ns = tov;
  s.time_base = time_base;
  s.seen = 1;
  s.tov_ring[seq & 63u] = tov;
  s.period_ns = 0.0;
  s.period_intervals = 0;
  s.stats.period_s = 0.0;
  s.last_sample_tov = span.last_tov_ns;
  s.sample_period_ns = 0.0;
  s.sample_intervals = 0;
  s.max_count = span.count;
  if (span.count > 1) {
    // the frame's own samples give the first estimate of the sample period
    s.sample_period_ns =
        static_cast<double>(wrapDiff(span.last_tov_ns, span.first_tov_ns)) / static_cast<double>(span.count - 1);
    s.sample_intervals = static_cast<int>(span.count - 1);
  }
}

ClockEvent LinkHealth::checkSpan(State& s, std::int64_t d, const Span& span) const {
  // The first sample of this frame against the last one of the previous in-order frame: one
  // sample period when no frame is missing; with d - 1 frames lost, between d periods (a sample
  // in each lost frame) and (d - 1) x the largest batch seen + 1 periods.
  const std::int64_t gap = wrapDiff(span.first_tov_ns, s.last_sample_tov);
  ClockEvent ev = ClockEvent::Ok;
  if (gap <= 0 || wrapDiff(span.last_tov_ns, span.first_tov_ns) < 0) {
    ev = ClockEvent::Backwards;
  } else if (s.sample_intervals >= opts_.period_settle_intervals && s.sample_period_ns > 0.0) {
    const double p = s.sample_period_ns;
    const double lo = static_cast<double>(d) * p;
    const double hi = (static_cast<double>(d - 1) * std::max(s.max_count, span.count) + 1.0) * p;
    const double g = static_cast<double>(gap);
    const double tolLo = static_cast<double>(opts_.clock_tolerance_ns) + opts_.clock_tolerance_frac * lo;
    const double tolHi = static_cast<double>(opts_.clock_tolerance_ns) + opts_.clock_tolerance_frac * hi;
    if (g < lo - tolLo || g > hi + tolHi) ev = ClockEvent::Jump;
  }
  if (ev == ClockEvent::Ok) {
    // The sample period: the frame's samples and, without a loss, the step into it.
    const std::int64_t span_ns = wrapDiff(span.last_tov_ns, d == 1 ? s.last_sample_tov : span.first_tov_ns);
    const int steps = static_cast<int>(span.count) - (d == 1 ? 0 : 1);
    if (steps > 0) {
      const double per = static_cast<double>(span_ns) / steps;
      const int n = std::min(s.sample_intervals + steps, 16 * steps);
      s.sample_period_ns += (per - s.sample_period_ns) * steps / std::max(n, 1);
      s.sample_intervals += steps;
    }
  }
  return ev;
}

void LinkHealth::countRate(State& s, std::int64_t rx_ns, std::int64_t tov_ns) const {
  // The frame rate in the device's time (time of validity), so that a replay fed faster than real
  // time, or a burst after a stall, still shows the device's rate (100 Hz, not the 988 Hz the
  // frames arrived at). A stream without times (tov 0) falls back to the receipt time; a tov
  // going backwards (a restart) starts a new window.
  const bool useTov = tov_ns > 0;
  const std::int64_t now = useTov ? tov_ns : rx_ns;
  if (s.stats.frames == 1 || useTov != s.window_tov || now < s.window_start_ns) {
    s.window_start_ns = now;
    s.window_count = 0;
    s.window_tov = useTov;
    return;
  }
  ++s.window_count;
  const std::int64_t span = now - s.window_start_ns;
  if (span >= opts_.rate_window_ns && span > 0) {
    s.stats.rate_hz = static_cast<double>(s.window_count) * 1e9 / static_cast<double>(span);
    s.window_start_ns = now;
    s.window_count = 0;
  }
}

LinkHealth::State* LinkHealth::stateOf(StreamKey key) {
  auto it = streams_.find(key);
  if (it == streams_.end()) {
    if (streams_.size() >= opts_.max_streams) return nullptr;
    it = streams_.emplace(key, State{}).first;
  }
  return &it->second;
}

SeqEvent LinkHealth::sequenceEvent(const State& s, std::uint32_t seq, std::int64_t d, bool rebooted,
                                   std::int64_t tov_ns) const {
  if (rebooted && !s.last_rebooted) {
    // The device sets REBOOTED only during its first second: turning on means it restarted,
    // whatever the counter says.
    return SeqEvent::Reboot;
  }
  if (d > 0 && d <= std::int64_t(opts_.max_gap)) return d == 1 ? SeqEvent::InOrder : SeqEvent::Gap;
  if (d <= 0 && -d < std::int64_t(opts_.reorder_window)) {
    const std::uint64_t bit = 1ull << static_cast<unsigned>(-d);
    if (!(s.seen & bit)) return SeqEvent::Late;
    if (s.tov_ring[seq & 63u] == tov_ns) return SeqEvent::Duplicate;
    // Same sequence number, different time: the counter was reused, not repeated.
  }
  return rebooted ? SeqEvent::Reboot : SeqEvent::Restart;
}

bool LinkHealth::countOutOfOrder(State& s, SeqEvent e, std::uint32_t seq, std::int64_t d, std::uint8_t time_base,
                                 std::int64_t tov_ns, bool rebooted, const Span& span) {
  StreamStats& st = s.stats;
  switch (e) {
    case SeqEvent::Duplicate: ++st.duplicates; return true;
    case SeqEvent::Late:
      ++st.late;
      if (st.lost > 0) --st.lost;
      s.seen |= 1ull << static_cast<unsigned>(-d);
      s.tov_ring[seq & 63u] = tov_ns;
      return true;
    case SeqEvent::Reboot:
    case SeqEvent::Restart:
      ++(e == SeqEvent::Reboot ? st.reboots : st.restarts);
      baseline(s, seq, time_base, tov_ns, span);
      s.last_rebooted = rebooted;
      return true;
    default: return false;
  }
}

std::int64_t LinkHealth::advance(State& s, const Verdict& v, std::uint32_t seq, std::int64_t d, std::int64_t tov_ns,
                                 bool rebooted) {
  StreamStats& st = s.stats;
  if (v.seq == SeqEvent::Gap) {
    ++st.gaps;
    st.lost += v.lost;
  } else {
    ++st.in_order;
  }
  s.seen = (d >= 64 ? 0 : s.seen << d) | 1u;
  s.tov_ring[seq & 63u] = tov_ns;
  s.last_rebooted = rebooted;
  st.last_sequence = seq;
  const std::int64_t dt = wrapDiff(tov_ns, st.last_tov_ns);
  st.last_tov_ns = tov_ns;
  return dt;
}

void LinkHealth::averagePeriod(State& s, double per_step) {
  // Exponential average with a short start-up (plain mean of the first 16 intervals).
  const int n = std::min(s.period_intervals + 1, 16);
  s.period_ns += (per_step - s.period_ns) / n;
  ++s.period_intervals;
  s.stats.period_s = s.period_ns * 1e-9;
}

bool LinkHealth::checkSampleClock(State& s, Verdict& v, std::int64_t d, std::int64_t dt, const Span& span) const {
  StreamStats& st = s.stats;
  v.clock = checkSpan(s, d, span);
  if (v.clock == ClockEvent::Jump) {
    ++st.clock_jumps;
    return true;
  }
  if (v.clock == ClockEvent::Backwards) {
    ++st.clock_backwards;
    return true;
  }
  averagePeriod(s, static_cast<double>(dt) / static_cast<double>(d));
  return false;
}

bool LinkHealth::checkFrameClock(State& s, Verdict& v, StreamKey key, std::int64_t d, std::int64_t dt) const {
  v.clock = ClockEvent::Ok;
  const double per_step = static_cast<double>(dt) / static_cast<double>(d);
  const bool regular = key.type < 64 && ((opts_.regular_type_mask >> key.type) & 1u);
  if (regular && s.period_intervals >= opts_.period_settle_intervals) {
    const double expected = static_cast<double>(d) * s.period_ns;
    const double tol = static_cast<double>(opts_.clock_tolerance_ns) + opts_.clock_tolerance_frac * expected;
    if (std::abs(static_cast<double>(dt) - expected) > tol) {
      v.clock = ClockEvent::Jump;
      ++s.stats.clock_jumps;
      return true;
    }
  }
  averagePeriod(s, per_step);
  return false;
}

bool LinkHealth::checkClock(State& s, Verdict& v, StreamKey key, std::uint8_t flags, std::uint8_t time_base,
                            std::int64_t d, std::int64_t dt, const Span& span) const {
  StreamStats& st = s.stats;
  if (time_base != s.time_base) {
    v.clock = ClockEvent::TimeBaseChanged;
    ++st.time_base_changes;
    s.time_base = time_base;
    return true;
  }
  if (flags & flag::kTimeDiscontinuity) {
    v.clock = ClockEvent::Announced;
    ++st.time_discontinuities;
    return true;
  }
  if (dt < 0) {
    v.clock = ClockEvent::Backwards;
    ++st.clock_backwards;
    return true;
  }
  // A frame of samples: its clock is checked sample to sample (checkSpan); the frame period
  // is still averaged for the stream's statistics.
  if (span.count > 0 && s.max_count > 0) return checkSampleClock(s, v, d, dt, span);
  return checkFrameClock(s, v, key, d, dt);
}

Verdict LinkHealth::onFrame(StreamKey key, std::uint32_t seq, std::uint8_t flags, std::uint8_t time_base,
                            std::int64_t tov_ns, std::int64_t rx_ns, const Span& span) {
  Verdict v;
  State* const known = stateOf(key);
  if (!known) {
    ++untracked_;
    v.seq = SeqEvent::Ignored;
    return v;
  }
  State& s = *known;
  StreamStats& st = s.stats;
  ++st.frames;
  st.last_rx_ns = rx_ns;
  countRate(s, rx_ns, tov_ns);
  if (flags & flag::kDegraded) ++st.degraded;
  const bool rebooted = (flags & flag::kRebooted) != 0;

  if (!s.started) {
    v.seq = SeqEvent::First;
    baseline(s, seq, time_base, tov_ns, span);
    s.last_rebooted = rebooted;
    return v;
  }

  const std::int64_t d = seqDelta(seq, st.last_sequence);
  v.seq = sequenceEvent(s, seq, d, rebooted, tov_ns);
  if (countOutOfOrder(s, v.seq, seq, d, time_base, tov_ns, rebooted, span)) return v;

  // In order or a gap: advance the window, then check the clock.
  v.lost = static_cast<std::uint32_t>(d - 1);
  const std::int64_t dt = advance(s, v, seq, d, tov_ns, rebooted);
  v.tov_step_ns = dt;
  if (checkClock(s, v, key, flags, time_base, d, dt, span)) {
    s.period_ns = 0.0;
    s.period_intervals = 0;
    st.period_s = 0.0;
  }
  if (span.count > 0) {
    // The sample clock goes on from this frame's last sample (after a split too: the IMU's
    // sample period does not change with its clock's offset).
    s.last_sample_tov = span.last_tov_ns;
    s.max_count = std::max(s.max_count, span.count);
  }
  return v;
}

const StreamStats* LinkHealth::stream(StreamKey key) const {
  const auto it = streams_.find(key);
  return it == streams_.end() ? nullptr : &it->second.stats;
}

std::vector<std::pair<StreamKey, StreamStats>> LinkHealth::streams() const {
  std::vector<std::pair<StreamKey, StreamStats>> out;
  out.reserve(streams_.size());
  for (const auto& [k, s] : streams_) out.emplace_back(k, s.stats);
  return out;
}

LinkTotals LinkHealth::totals() const {
  LinkTotals t;
  StreamStats& a = t.streams;
  for (const auto& [k, s] : streams_) {
    const StreamStats& b = s.stats;
    a.frames += b.frames;
    a.in_order += b.in_order;
    a.gaps += b.gaps;
    a.lost += b.lost;
    a.late += b.late;
    a.duplicates += b.duplicates;
    a.reboots += b.reboots;
    a.restarts += b.restarts;
    a.clock_backwards += b.clock_backwards;
    a.clock_jumps += b.clock_jumps;
    a.time_discontinuities += b.time_discontinuities;
    a.time_base_changes += b.time_base_changes;
    a.degraded += b.degraded;
    a.rate_hz += b.rate_hz;
  }
  t.bad_header_crc = decoder_.bad_header_crc;
  t.bad_payload_crc = decoder_.bad_payload_crc;
  t.crc_failures = decoder_.crcFailures();
  t.bytes_skipped = decoder_.bytes_skipped;
  t.untracked_frames = untracked_;
  t.stream_count = streams_.size();
  return t;
}

void LinkHealth::reset() {
  streams_.clear();
  decoder_ = DecoderCounters{};
  untracked_ = 0;
}

}  // namespace starcal::link
