// SPDX-License-Identifier: GPL-3.0-or-later
// LinkHealth: wrap-aware sequence logic (gaps across the wrap, duplicates, reordering, reboots,
// unexplained restarts), clock steps, receive rates and totals.
#include <QtTest>

#include "link/link_health.h"

using namespace starcal::link;

namespace {
constexpr std::int64_t kMs = 1'000'000;
constexpr StreamKey kImu{1, 0x01};
constexpr StreamKey kStatus{1, 0x04};

// A 100 Hz IMU stream: sequence n has tov n*10 ms (+ offset) and is received at the same time.
struct Feed {
  LinkHealth& h;
  StreamKey key = kImu;
  std::int64_t offset = 0;
  Verdict operator()(std::uint32_t seq, std::uint8_t flags = 0, std::int64_t tov_override = INT64_MIN,
                     std::uint8_t tb = 0) {
    const std::int64_t tov = tov_override != INT64_MIN ? tov_override : offset + std::int64_t(seq) * 10 * kMs;
    return h.onFrame(key, seq, flags, tb, tov, tov);
  }
};
}  // namespace

class TstLinkHealth : public QObject {
  Q_OBJECT
 private slots:
  void seqDeltaIsWrapAware() {
    QCOMPARE(seqDelta(1, 0), 1);
    QCOMPARE(seqDelta(0, 0xFFFFFFFFu), 1);
    QCOMPARE(seqDelta(0xFFFFFFFFu, 0), -1);
    QCOMPARE(seqDelta(5, 5), 0);
    QCOMPARE(seqDelta(3, 0xFFFFFFFEu), 5);
    QCOMPARE(seqDelta(0x80000000u, 0), std::numeric_limits<std::int32_t>::min());
  }
  void inOrderAcrossTheWrap() {
    LinkHealth h;
    Feed f{h, kImu, 0};
    QVERIFY(f(0xFFFFFFFEu).seq == SeqEvent::First);
    // tov computed from uint32 seq would jump at the wrap: give explicit times.
    QVERIFY(f(0xFFFFFFFFu, 0, 10 * kMs).seq == SeqEvent::InOrder);
    QVERIFY(f(0, 0, 20 * kMs).seq == SeqEvent::InOrder);
    QVERIFY(f(1, 0, 30 * kMs).seq == SeqEvent::InOrder);
    QCOMPARE(h.stream(kImu)->in_order, std::uint64_t(3));
    QCOMPARE(h.stream(kImu)->lost, std::uint64_t(0));
  }
  void gapAcrossTheWrapThenLateArrivals() {
    LinkHealth h;
    auto at = [&](std::uint32_t seq, std::int64_t tov) { return h.onFrame(kImu, seq, 0, 0, tov, tov); };
    QVERIFY(at(0xFFFFFFFDu, 0).seq == SeqEvent::First);
    QVERIFY(at(0xFFFFFFFEu, 10 * kMs).seq == SeqEvent::InOrder);
    Verdict v = at(1, 40 * kMs);  // 0xFFFFFFFF and 0 missing
    QVERIFY(v.seq == SeqEvent::Gap);
    QCOMPARE(v.lost, 2u);
    QVERIFY(v.clock == ClockEvent::Ok);  // 30 ms for 3 steps: consistent
    QCOMPARE(h.stream(kImu)->lost, std::uint64_t(2));
    QVERIFY(at(0xFFFFFFFFu, 20 * kMs).seq == SeqEvent::Late);
    QVERIFY(at(0, 30 * kMs).seq == SeqEvent::Late);
    QCOMPARE(h.stream(kImu)->lost, std::uint64_t(0));
    QCOMPARE(h.stream(kImu)->late, std::uint64_t(2));
    QCOMPARE(h.stream(kImu)->gaps, std::uint64_t(1));
    QVERIFY(at(0, 30 * kMs).seq == SeqEvent::Duplicate);
    const Verdict dup = at(1, 40 * kMs);
    QVERIFY(dup.seq == SeqEvent::Duplicate && dup.drop());
    QCOMPARE(h.stream(kImu)->duplicates, std::uint64_t(2));
    QVERIFY(at(2, 50 * kMs).seq == SeqEvent::InOrder);
  }
  void reorderWithinTheWindow() {
    LinkHealth h;
    Feed f{h};
    const SeqEvent want[] = {SeqEvent::First, SeqEvent::InOrder, SeqEvent::Gap, SeqEvent::Late, SeqEvent::InOrder};
    const std::uint32_t seqs[] = {1, 2, 4, 3, 5};
    for (int i = 0; i < 5; ++i) QVERIFY2(f(seqs[i]).seq == want[i], qPrintable(QString("frame %1").arg(i)));
    const StreamStats* s = h.stream(kImu);
    QCOMPARE(s->late, std::uint64_t(1));
    QCOMPARE(s->lost, std::uint64_t(0));
    QCOMPARE(s->clock_backwards, std::uint64_t(0));  // late frames are not clock steps
    QCOMPARE(s->last_sequence, 5u);
    // 63 back is still late; 64 back is beyond the window: a counter restart.
    for (std::uint32_t q = 6; q <= 200; ++q) f(q);
    QVERIFY(f(137).seq == SeqEvent::Duplicate);  // 63 back, received: inside the window
    LinkHealth h2;
    Feed g{h2};
    g(0);
    g(100);  // gap of 99
    QVERIFY(g(100 - 63).seq == SeqEvent::Late);
    QVERIFY(g(100 - 64).seq == SeqEvent::Restart);
    QCOMPARE(h2.stream(kImu)->restarts, std::uint64_t(1));
  }
  void duplicateNeedsTheSameTime() {
    LinkHealth h;
    Feed f{h};
    for (std::uint32_t q = 0; q < 10; ++q) f(q);
    QVERIFY(f(5).seq == SeqEvent::Duplicate);
    // Same number, another time: the counter was reused (a restart without the flag).
    const Verdict v = f(5, 0, 12345);
    QVERIFY(v.seq == SeqEvent::Restart);
    QVERIFY(v.splitsTimeBase());
  }
  void rebootWithFlag() {
    LinkHealth h;
    Feed f{h};
    for (std::uint32_t q = 0; q < 500; ++q) f(q);
    // Device restarts: counter from 0, REBOOTED set during its first second, clock from 0.
    f.offset = -5000 * kMs;
    Verdict v = f(0, flag::kRebooted);
    QVERIFY(v.seq == SeqEvent::Reboot);
    QVERIFY(v.splitsTimeBase());
    QCOMPARE(h.stream(kImu)->reboots, std::uint64_t(1));
    for (std::uint32_t q = 1; q < 100; ++q) QVERIFY(f(q, flag::kRebooted).seq == SeqEvent::InOrder);
    QVERIFY(f(100).seq == SeqEvent::InOrder);  // flag cleared after one second
    QCOMPARE(h.stream(kImu)->clock_backwards, std::uint64_t(0));
    QCOMPARE(h.stream(kImu)->reboots, std::uint64_t(1));
  }
  void rebootDetectedEvenWhenFirstFramesAreLost() {
    LinkHealth h;
    Feed f{h};
    for (std::uint32_t q = 0; q < 1000; ++q) f(q);
    f.offset = -20000 * kMs;
    QVERIFY(f(7, flag::kRebooted).seq == SeqEvent::Reboot);  // 0..6 lost: the flag turning on says it
  }
  void rebootLoopAndReorderDuringBootSecond() {
    LinkHealth h;
    Feed f{h};
    for (std::uint32_t q = 0; q <= 50; ++q) f(q, flag::kRebooted);
    QVERIFY(f(53, flag::kRebooted).seq == SeqEvent::Gap);
    QVERIFY(f(52, flag::kRebooted).seq == SeqEvent::Late);  // reordering while flagged is not a reboot
    // Crash and restart within the first second: seq 0 again, at another device time.
    f.offset = 777 * kMs;
    QVERIFY(f(0, flag::kRebooted).seq == SeqEvent::Reboot);
    QVERIFY(f(1, flag::kRebooted).seq == SeqEvent::InOrder);
  }
  void restartWithoutFlag() {
    LinkHealth h;
    Feed f{h};
    for (std::uint32_t q = 1000; q < 1100; ++q) f(q);
    QVERIFY(f(3).seq == SeqEvent::Restart);
    QVERIFY(f(4).seq == SeqEvent::InOrder);
    // Huge forward jumps are restarts too (the default limit is 2^24 frames).
    QVERIFY(f(4 + (1u << 24) + 1).seq == SeqEvent::Restart);
    QCOMPARE(h.stream(kImu)->restarts, std::uint64_t(2));
  }
  void clockSteps() {
    LinkHealth h;
    Feed f{h};
    for (std::uint32_t q = 0; q < 20; ++q) QVERIFY(f(q).clock != ClockEvent::Jump);
    QCOMPARE(h.stream(kImu)->period_s, 0.01);
    Verdict v = f(20, 0, 19 * 10 * kMs - 5 * kMs);  // 5 ms before the previous frame
    QVERIFY(v.clock == ClockEvent::Backwards);
    QCOMPARE(v.tov_step_ns, -5 * kMs);
    QVERIFY(v.splitsTimeBase());
    f.offset = -15 * kMs;  // the new time line
    for (std::uint32_t q = 21; q < 30; ++q) QVERIFY(f(q).clock == ClockEvent::Ok);
    f.offset += 1000 * kMs;  // +1 s step
    v = f(30);
    QVERIFY(v.clock == ClockEvent::Jump);
    for (std::uint32_t q = 31; q < 40; ++q) QVERIFY(f(q).clock == ClockEvent::Ok);
    // A gap of 10 frames with the matching time interval is not a clock step.
    v = f(50);
    QVERIFY(v.seq == SeqEvent::Gap && v.clock == ClockEvent::Ok);
    // A small step, within tolerance (50 ms + 25 %): ok.
    f.offset += 30 * kMs;
    QVERIFY(f(51).clock == ClockEvent::Ok);
    // An announced step.
    f.offset += 3000 * kMs;
    v = f(52, flag::kTimeDiscontinuity);
    QVERIFY(v.clock == ClockEvent::Announced);
    QVERIFY(f(53, 0, INT64_MIN, time_base::kTai).clock == ClockEvent::TimeBaseChanged);
    const StreamStats* s = h.stream(kImu);
    QCOMPARE(s->clock_backwards, std::uint64_t(1));
    QCOMPARE(s->clock_jumps, std::uint64_t(1));
    QCOMPARE(s->time_discontinuities, std::uint64_t(1));
    QCOMPARE(s->time_base_changes, std::uint64_t(1));
  }
  void eventDrivenTypesAreOnlyCheckedForGoingBackwards() {
    LinkHealth h;
    std::int64_t t = 0;
    const std::int64_t steps[] = {1000, 1000, 1000, 1000, 1000, 7000, 200, 60000};
    std::uint32_t seq = 0;
    for (std::int64_t dt : steps) {
      t += dt * kMs;
      QVERIFY(h.onFrame(kStatus, seq++, 0, 0, t, t).clock != ClockEvent::Jump);
    }
    QVERIFY(h.onFrame(kStatus, seq++, 0, 0, t - 1, t).clock == ClockEvent::Backwards);
  }
  void ratesAndTotals() {
    LinkHealth h;
    for (std::uint32_t q = 0; q < 301; ++q) {
      const std::int64_t t = std::int64_t(q) * 10 * kMs;  // 100 Hz
      h.onFrame(kImu, q, q % 10 == 0 ? flag::kDegraded : 0, 0, t, t);
      if (q % 100 == 0) h.onFrame({2, 0x02}, q / 100, 0, 0, t, t);  // 1 Hz stars
    }
    QVERIFY(std::abs(h.stream(kImu)->rate_hz - 100.0) < 1e-9);
    QVERIFY(std::abs(h.stream({2, 0x02})->rate_hz - 1.0) < 1e-9);
    QCOMPARE(h.stream(kImu)->degraded, std::uint64_t(31));
    QVERIFY(h.stream({9, 9}) == nullptr);
    DecoderCounters c;
    c.bad_header_crc = 3;
    c.bad_payload_crc = 4;
    c.bytes_skipped = 99;
    h.setDecoderCounters(c);
    const LinkTotals t = h.totals();
    QCOMPARE(t.stream_count, std::size_t(2));
    QCOMPARE(t.streams.frames, std::uint64_t(301 + 4));
    QCOMPARE(t.crc_failures, std::uint64_t(7));
    QCOMPARE(t.bytes_skipped, std::uint64_t(99));
    QVERIFY(std::abs(t.streams.rate_hz - 101.0) < 1e-9);
    QCOMPARE(h.streams().size(), std::size_t(2));
    h.reset();
    QCOMPARE(h.totals().stream_count, std::size_t(0));
  }
  void rateIsInDeviceTime() {
    // A replay fed ten times faster than real time: frames 10 ms apart in tov arrive 1 ms apart.
    LinkHealth h;
    for (std::uint32_t q = 0; q < 3001; ++q)
      h.onFrame(kImu, q, 0, 0, (std::int64_t(q) + 1) * 10 * kMs, std::int64_t(q) * kMs);
    QVERIFY2(std::abs(h.stream(kImu)->rate_hz - 100.0) < 1e-9, qPrintable(QString::number(h.stream(kImu)->rate_hz)));
    // Without times of validity the receipt time is all there is.
    LinkHealth n;
    for (std::uint32_t q = 0; q < 3001; ++q) n.onFrame(kImu, q, 0, 0, 0, std::int64_t(q) * kMs);
    QVERIFY(std::abs(n.stream(kImu)->rate_hz - 1000.0) < 1e-9);
  }
  void streamCountIsBounded() {
    LinkHealth::Options o;
    o.max_streams = 2;
    LinkHealth h(o);
    QVERIFY(h.onFrame({1, 1}, 0, 0, 0, 0, 0).seq == SeqEvent::First);
    QVERIFY(h.onFrame({1, 2}, 0, 0, 0, 0, 0).seq == SeqEvent::First);
    QVERIFY(h.onFrame({2, 1}, 0, 0, 0, 0, 0).seq == SeqEvent::Ignored);
    QVERIFY(h.onFrame({1, 1}, 1, 0, 0, 10, 10).seq == SeqEvent::InOrder);
    QCOMPARE(h.totals().untracked_frames, std::uint64_t(1));
  }
  /// An IMU whose batches carry a varying number of samples (cut where a star list goes out,
  /// 1 to 10 samples, 100 Hz): the frame period varies from 10 to 100 ms, which the header
  /// times took for ~1 clock jump a second (a live session split its IMU time base 934 times in
  /// 952 s and paused the IMU clock's TAI rate for half the samples: nabla_z 48 sigma off). The
  /// batch frames are checked sample to sample: no jump; a real step, a step hidden behind a lost
  /// frame and a sample going backwards still are.
  void variableBatchesAreCheckedSampleToSample() {
    LinkHealth h;
    constexpr std::int64_t kP = 9'999'650;  // a 35 ppm slow clock's 10 ms
    std::int64_t next = 123 * kMs;          // the next sample's time of validity
    std::uint32_t seq = 0;
    std::int64_t offset = 0;  // clock steps added to every later sample
    auto frame = [&](int n, std::uint8_t flags = 0) {
      Frame f;
      f.header.source_id = kImu.source_id;
      f.header.type = kImu.type;
      f.header.sequence = seq++;
      f.header.flags = flags;
      ImuBatch b;
      b.sample_period_ns = 10'000'000;
      for (int i = 0; i < n; ++i, next += kP) {
        ImuSample s;
        s.tov_ns = next + offset;
        b.samples.push_back(s);
      }
      f.header.tov_ns = b.samples.back().tov_ns;
      f.message = b;
      return f;
    };
    const int sizes[] = {10, 10, 10, 10, 2, 8, 10, 10, 10, 10, 10, 10, 1, 9, 10, 10, 3, 7};
    std::uint64_t jumps = 0;
    for (int round = 0; round < 20; ++round)
      for (int n : sizes) {
        const Frame f = frame(n);
        const Verdict v = h.onFrame(f, f.header.tov_ns);
        if (v.clock == ClockEvent::Jump || v.clock == ClockEvent::Backwards) ++jumps;
      }
    QCOMPARE(jumps, std::uint64_t(0));
    QCOMPARE(h.stream(kImu)->clock_jumps, std::uint64_t(0));
    // The header-only check (the old path) calls the same frames jumps: the case is real.
    {
      LinkHealth old;
      std::int64_t t = 0;
      std::uint64_t oldJumps = 0;
      std::uint32_t q = 0;
      for (int round = 0; round < 20; ++round)
        for (int n : sizes) {
          t += n * kP;
          if (old.onFrame(kImu, q++, 0, 0, t, t).clock == ClockEvent::Jump) ++oldJumps;
        }
      QVERIFY2(oldJumps >= 20, qPrintable(QString::number(oldJumps)));
    }
    // A real step of +1 s: a jump (and the next frames are fine again).
    offset += 1000 * kMs;
    Frame f = frame(10);
    QVERIFY(h.onFrame(f, 0).clock == ClockEvent::Jump);
    for (int i = 0; i < 5; ++i) {
      f = frame(i % 2 ? 3 : 10);
      QVERIFY(h.onFrame(f, 0).clock == ClockEvent::Ok);
    }
    // Two frames lost (up to 10 samples each), then a frame: not a jump...
    frame(10);
    frame(4);
    f = frame(10);
    Verdict v = h.onFrame(f, 0);
    QVERIFY(v.seq == SeqEvent::Gap && v.clock == ClockEvent::Ok);
    // ...but a lost frame and a 0.5 s step: more than the lost frame's samples can explain.
    frame(10);
    offset += 500 * kMs;
    f = frame(10);
    v = h.onFrame(f, 0);
    QVERIFY(v.seq == SeqEvent::Gap && v.clock == ClockEvent::Jump);
    // A step back of 100 ms (first sample before the previous frame's last): backwards.
    offset -= 100 * kMs;
    f = frame(10);
    QVERIFY(h.onFrame(f, 0).clock == ClockEvent::Backwards);
    QVERIFY(h.onFrame(frame(10), 0).clock == ClockEvent::Ok);
    // A forward step of 30 ms is within the tolerance (50 ms + 25 %), as for other streams.
    offset += 30 * kMs;
    QVERIFY(h.onFrame(frame(10), 0).clock == ClockEvent::Ok);
    const StreamStats* s = h.stream(kImu);
    QCOMPARE(s->clock_jumps, std::uint64_t(2));
    QCOMPARE(s->clock_backwards, std::uint64_t(1));
  }
  void headerOverload() {
    LinkHealth h;
    FrameHeader fh;
    fh.source_id = 4;
    fh.type = 0x02;
    fh.sequence = 10;
    fh.tov_ns = 5;
    QVERIFY(h.onFrame(fh, 0).seq == SeqEvent::First);
    fh.sequence = 11;
    fh.tov_ns = 6;
    QVERIFY(h.onFrame(fh, 1).seq == SeqEvent::InOrder);
    QVERIFY(h.stream({4, 0x02}) != nullptr);
  }
};

QTEST_GUILESS_MAIN(TstLinkHealth)
#include "tst_link_health.moc"
