// SPDX-License-Identifier: GPL-3.0-or-later
// The parts of LiveSession on their own (docs/live.md section 2), with crafted frames and verdicts:
// ImuSequencer (reordering, sequence wrap, late frames, gap bridging, the bridge limit, time-base
// splits, the latency delay), SourceClocks (TAI mapping from TIME_SYNC pairs, pauses, outliers,
// resets, leap seconds), StreamClocks (per-stream offsets across clock steps, star times through
// TAI) and StarQueue (time order, release, lateness, the memory cap).
#include <QtTest>

#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "receiver/imu_sequencer.h"
#include "receiver/source_clocks.h"
#include "receiver/star_queue.h"
#include "receiver/stream_clocks.h"

using namespace starcal;
using namespace starcal::live;
namespace lk = starcal::link;

namespace {

constexpr std::int64_t kPeriod = 10'000'000;  // 100 Hz

struct Said {
  StatusEvent::Severity sev;
  std::string code, text;
};

/// An ImuSequencer with hooks that record what it releases and says.
struct Seq {
  LiveCounters c;
  std::vector<ImuEvent> out;
  std::vector<Said> said;
  std::vector<std::string> stops;
  ImuSequencer seq;
  explicit Seq(ImuSequencer::Options o) : seq(o, c, hooks()) {}
  ImuSequencer::Hooks hooks() {
    ImuSequencer::Hooks k;
    k.status = [this](StatusEvent::Severity s, const std::string& code, const std::string& text) {
      said.push_back({s, code, text});
    };
    k.release = [this](const ImuEvent& e) { out.push_back(e); };
    k.stopped = [this](const std::string& r) { stops.push_back(r); };
    return k;
  }
  bool saidCode(const std::string& code) const {
    for (const auto& s : said)
      if (s.code == code) return true;
    return false;
  }
};

ImuSequencer::Options noDelay() {
  ImuSequencer::Options o;
  o.maxStarLatency = 0.0;  // release every sample as soon as it is converted
  return o;
}

/// An IMU frame of n samples, the first at sample index k0 (tov = k0 * period on time base
/// SIMULATION), sequence seq; sample k turns by (k + 1) urad about x.
lk::Frame imuFrame(std::uint32_t seq, std::int64_t k0, int n = 1, std::uint8_t tb = lk::time_base::kSimulation,
                   std::int64_t tovShift = 0) {
  lk::Frame f;
  f.header.type = static_cast<std::uint8_t>(lk::MsgType::ImuIncrements);
  f.header.source_id = 1;
  f.header.time_base = tb;
  f.header.sequence = seq;
  lk::ImuBatch b;
  b.sample_period_ns = kPeriod;
  for (int i = 0; i < n; ++i) {
    lk::ImuSample s;
    s.tov_ns = (k0 + i) * kPeriod + tovShift;
    s.dtheta_m = Vec3(1e-6 * static_cast<double>(k0 + i + 1), 0, 0);
    s.dvel_m = Vec3(0, 0, 0.098);
    b.samples.push_back(s);
  }
  f.header.tov_ns = b.samples.front().tov_ns;
  f.message = b;
  return f;
}

lk::Verdict verdict(lk::SeqEvent s, lk::ClockEvent c = lk::ClockEvent::Ok) {
  lk::Verdict v;
  v.seq = s;
  v.clock = c;
  return v;
}

/// The sample times, rounded to the ns (engine times are whole ns).
std::vector<double> times(const std::vector<ImuEvent>& ev) {
  std::vector<double> t;
  for (const auto& e : ev) t.push_back(std::round(e.sample.t * 1e9) * 1e-9);
  return t;
}
std::vector<double> ms(std::initializer_list<int> v) {
  std::vector<double> t;
  for (int x : v) t.push_back(std::round(x * 1e6) * 1e-9);
  return t;
}

lk::TimeSync pair(std::int64_t device, std::int64_t tai, std::int8_t leap = 37) {
  lk::TimeSync ts;
  ts.device_ns = device;
  ts.tai_ns = tai;
  ts.accuracy_ns = 50;
  ts.reference = 1;
  ts.tai_minus_utc_s = leap;
  return ts;
}

lk::FrameHeader syncHeader(std::uint8_t source, std::int64_t device, std::uint8_t tb = lk::time_base::kDevice) {
  lk::FrameHeader h;
  h.type = static_cast<std::uint8_t>(lk::MsgType::TimeSync);
  h.source_id = source;
  h.time_base = tb;
  h.tov_ns = device;
  return h;
}

// 2025-06-15 in ns of TAI since 1970 (TAI - UTC = 37 s then).
constexpr std::int64_t kTai2025 = 1'749'945'600'000'000'000LL + 37'000'000'000LL;

}  // namespace

class TstLiveParts : public QObject {
  Q_OBJECT
 private slots:
  // ----- ImuSequencer -----
  void reorderedFramesComeOutInOrder() {
    Seq s(noDelay());
    // Wire order 0 1 3 2 4: frame 3 waits in the reorder buffer until 2 comes.
    s.seq.onFrame(imuFrame(0, 0), verdict(lk::SeqEvent::First, lk::ClockEvent::None), 1'000'000);
    s.seq.onFrame(imuFrame(1, 1), verdict(lk::SeqEvent::InOrder), 2'000'000);
    s.seq.onFrame(imuFrame(3, 3), verdict(lk::SeqEvent::Gap), 3'000'000);
    QVERIFY(s.seq.holding());
    QCOMPARE(s.out.size(), std::size_t(2));
    s.seq.onFrame(imuFrame(2, 2), verdict(lk::SeqEvent::Late), 4'000'000);
    QVERIFY(!s.seq.holding());
    s.seq.onFrame(imuFrame(4, 4), verdict(lk::SeqEvent::InOrder), 5'000'000);
    QCOMPARE(times(s.out), ms({0, 10, 20, 30, 40}));
    for (std::size_t i = 1; i < s.out.size(); ++i) {
      QCOMPARE(s.out[i].sample.dt, 0.01);
      QCOMPARE(s.out[i].flags, 0u);
      QCOMPARE(s.out[i].sample.dtheta.x(), 1e-6 * static_cast<double>(i + 1));  // the frame's own increments
    }
    QCOMPARE(s.out[0].flags, imu_flag::kAssumedInterval);  // the first sample's dt is the nominal period
    QCOMPARE(s.c.imu_late_used, std::uint64_t(1));
    QCOMPARE(s.c.imu_frames, std::uint64_t(5));
    QCOMPARE(s.c.imu_samples, std::uint64_t(5));
    QCOMPARE(s.c.imu_gaps_bridged, std::uint64_t(0));
    QVERIFY(s.said.empty());
  }

  void sequenceWrapIsUnwrapped() {
    Seq s(noDelay());
    // 0xFFFFFFFE, then 0 before 0xFFFFFFFF: 0 is two ahead of the first, not 4 billion behind.
    s.seq.onFrame(imuFrame(0xFFFFFFFEu, 0), verdict(lk::SeqEvent::First, lk::ClockEvent::None), 1'000'000);
    s.seq.onFrame(imuFrame(0u, 2), verdict(lk::SeqEvent::Gap), 2'000'000);
    QVERIFY(s.seq.holding());
    s.seq.onFrame(imuFrame(0xFFFFFFFFu, 1), verdict(lk::SeqEvent::Late), 3'000'000);
    s.seq.onFrame(imuFrame(1u, 3), verdict(lk::SeqEvent::InOrder), 4'000'000);
    QCOMPARE(times(s.out), ms({0, 10, 20, 30}));
    QCOMPARE(s.c.imu_late_discarded, std::uint64_t(0));
    QCOMPARE(s.c.imu_gaps_bridged, std::uint64_t(0));
  }

  void windowExpiryBridgesTheGapAndLateFrameIsDiscarded() {
    ImuSequencer::Options o = noDelay();
    o.reorderWindowNs = 50'000'000;
    Seq s(o);
    s.seq.onFrame(imuFrame(0, 0), verdict(lk::SeqEvent::First, lk::ClockEvent::None), 0);
    s.seq.onFrame(imuFrame(1, 1), verdict(lk::SeqEvent::InOrder), 1'000'000);
    s.seq.onFrame(imuFrame(3, 3), verdict(lk::SeqEvent::Gap), 2'000'000);  // frame 2 (sample 2) missing
    s.seq.releaseHeld(51'000'000, false);                                  // 49 ms held: still waiting
    QVERIFY(s.seq.holding());
    QCOMPARE(s.out.size(), std::size_t(2));
    s.seq.releaseHeld(52'000'000, false);  // 50 ms: released, the gap bridged
    QVERIFY(!s.seq.holding());
    QCOMPARE(times(s.out), ms({0, 10, 20, 30}));
    const ImuEvent& b = s.out[2];
    QCOMPARE(b.flags, imu_flag::kBridged);
    // Rates interpolated halfway between the one before (2e-6 rad / 10 ms) and after (4e-6 rad / 10 ms).
    QVERIFY(std::abs(b.sample.dtheta.x() - 3e-6) < 1e-18);
    QVERIFY(std::abs(b.rateSigma.x() - (4e-4 - 2e-4) / std::sqrt(12.0)) < 1e-15);
    QCOMPARE(s.out[3].flags, 0u);
    QCOMPARE(s.c.imu_gaps_bridged, std::uint64_t(1));
    QCOMPARE(s.c.imu_samples_bridged, std::uint64_t(1));
    QCOMPARE(s.c.imu_samples, std::uint64_t(3));
    QVERIFY(s.saidCode("imu_gap_bridged"));
    // Frame 2 arrives after its slot was released: discarded, said.
    s.seq.onFrame(imuFrame(2, 2), verdict(lk::SeqEvent::Late), 60'000'000);
    QCOMPARE(s.c.imu_late_discarded, std::uint64_t(1));
    QVERIFY(s.saidCode("imu_late_discarded"));
    QCOMPARE(s.out.size(), std::size_t(4));
  }

  void reorderMaxFramesReleasesEarly() {
    ImuSequencer::Options o = noDelay();
    o.reorderMaxFrames = 2;
    Seq s(o);
    s.seq.onFrame(imuFrame(0, 0), verdict(lk::SeqEvent::First, lk::ClockEvent::None), 0);
    s.seq.onFrame(imuFrame(2, 2), verdict(lk::SeqEvent::Gap), 0);
    s.seq.onFrame(imuFrame(3, 3), verdict(lk::SeqEvent::InOrder), 0);
    QCOMPARE(s.out.size(), std::size_t(1));  // two held: still waiting for 1
    s.seq.onFrame(imuFrame(4, 4), verdict(lk::SeqEvent::InOrder), 0);
    QCOMPARE(times(s.out), ms({0, 10, 20, 30, 40}));  // three held: released
    QCOMPARE(s.c.imu_samples_bridged, std::uint64_t(1));
  }

  void gapBeyondTheBridgeLimitStops() {
    ImuSequencer::Options o = noDelay();
    o.maxBridgeSamples = 2;
    o.maxStarLatency = 0.01;  // the newest sample delayed: it is released by the stop
    Seq s(o);
    s.seq.onFrame(imuFrame(0, 0, 2), verdict(lk::SeqEvent::First, lk::ClockEvent::None), 0);
    QCOMPARE(s.out.size(), std::size_t(1));
    // Next frame 3 samples later than expected: 3 missing > 2.
    s.seq.onFrame(imuFrame(1, 5, 2), verdict(lk::SeqEvent::InOrder), 1'000'000);
    QVERIFY(s.seq.stopped());
    QCOMPARE(s.stops.size(), std::size_t(1));
    QVERIFY2(s.seq.stopReason().find("IMU gap of 3 samples") != std::string::npos, s.seq.stopReason().c_str());
    QVERIFY(s.seq.stopReason().find("bridge limit of 2 samples") != std::string::npos);
    QCOMPARE(times(s.out), ms({0, 10}));  // what came before the gap is released
    QCOMPARE(s.c.imu_gaps_bridged, std::uint64_t(0));
    QVERIFY(s.stops[0] == s.seq.stopReason());
    s.seq.releaseDelayed(true);
    QCOMPARE(s.out.size(), std::size_t(2));
  }

  void gapAtTheBridgeLimitIsBridged() {
    ImuSequencer::Options o = noDelay();
    o.maxBridgeSamples = 3;
    Seq s(o);
    s.seq.onFrame(imuFrame(0, 0, 2), verdict(lk::SeqEvent::First, lk::ClockEvent::None), 0);
    s.seq.onFrame(imuFrame(1, 5, 2), verdict(lk::SeqEvent::InOrder), 1'000'000);
    QVERIFY(!s.seq.stopped());
    QCOMPARE(s.c.imu_samples_bridged, std::uint64_t(3));
    QCOMPARE(times(s.out), ms({0, 10, 20, 30, 40, 50, 60}));
  }

  void clockStepKeepsEngineTimeContinuous() {
    Seq s(noDelay());
    s.seq.onFrame(imuFrame(0, 0, 3, lk::time_base::kDevice, 5'000'000'000), verdict(lk::SeqEvent::First), 0);
    // DEVICE time base: the first sample is put at one period.
    QCOMPARE(s.seq.offsetNs(), 5'000'000'000 - kPeriod);
    // The clock steps by +7 s: the sample after the step is one period after the last one.
    lk::Verdict v = verdict(lk::SeqEvent::InOrder, lk::ClockEvent::Jump);
    s.seq.onFrame(imuFrame(1, 3, 2, lk::time_base::kDevice, 12'000'000'000), v, 1'000'000);
    QCOMPARE(times(s.out), ms({10, 20, 30, 40, 50}));
    QCOMPARE(s.out[3].flags, imu_flag::kAssumedInterval);
    QCOMPARE(s.out[4].flags, 0u);
    QCOMPARE(s.seq.offsetNs(), 12'000'000'000 - kPeriod);
    QVERIFY(s.saidCode("imu_time_split"));
    QCOMPARE(s.c.imu_samples_bridged, std::uint64_t(0));
  }

  void samplesWaitForTheStarLatency() {
    ImuSequencer::Options o = noDelay();
    o.maxStarLatency = 0.05;
    Seq s(o);
    s.seq.onFrame(imuFrame(0, 0, 10), verdict(lk::SeqEvent::First, lk::ClockEvent::None), 0);
    // Newest sample 0.09 s: released are those at least 0.05 s older (0 ... 0.04).
    QCOMPARE(times(s.out), ms({0, 10, 20, 30, 40}));
    QCOMPARE(s.seq.lastT(), 0.09);
    s.seq.releaseDelayed(true);
    QCOMPARE(s.out.size(), std::size_t(10));
  }

  void outOfOrderSamplesAreSkipped() {
    Seq s(noDelay());
    lk::Frame f = imuFrame(0, 0, 3);
    std::get<lk::ImuBatch>(f.message).samples[2].tov_ns = kPeriod;  // same time as the one before
    s.seq.onFrame(f, verdict(lk::SeqEvent::First, lk::ClockEvent::None), 0);
    QCOMPARE(times(s.out), ms({0, 10}));
    QCOMPARE(s.c.imu_out_of_order_samples, std::uint64_t(1));
  }

  // ----- SourceClocks -----
  void sourceClocksMapToTaiAndBack() {
    std::vector<Said> said;
    SourceClocks sc({}, [&](StatusEvent::Severity s, const std::string& c, const std::string& t) {
      said.push_back({s, c, t});
    });
    std::int64_t tai = 0, tov = 0;
    QVERIFY(!sc.toTai(2, lk::time_base::kDevice, 0, tai));  // nothing known yet
    QVERIFY(sc.usable(2, lk::time_base::kDevice) == nullptr);
    // TAI and GPS time bases need no TIME_SYNC.
    QVERIFY(sc.toTai(9, lk::time_base::kTai, 123, tai));
    QCOMPARE(tai, std::int64_t(123));
    QVERIFY(sc.toTai(9, lk::time_base::kGps, 123, tai));
    QCOMPARE(tai, 123 + kGpsToTaiNs);
    QVERIFY(sc.fromTai(9, lk::time_base::kGps, tai, tov));
    QCOMPARE(tov, std::int64_t(123));
    // Source 2: a device clock 100 s behind TAI's 2025 epoch that runs 50 ppm fast:
    // device = 50e9 + (1 + 50e-6) (tai - kTai2025).
    auto dev = [](std::int64_t taiNs) {
      return 50'000'000'000LL +
             static_cast<std::int64_t>(std::llround(1.00005 * static_cast<double>(taiNs - kTai2025)));
    };
    for (int k = 0; k < 10; ++k) {
      const std::int64_t t = kTai2025 + k * 1'000'000'000LL;
      sc.onTimeSync(syncHeader(2, dev(t)), verdict(k == 0 ? lk::SeqEvent::First : lk::SeqEvent::InOrder),
                    pair(dev(t), t));
    }
    QVERIFY(said.empty());
    const ClockFit* fit = sc.usable(2, lk::time_base::kDevice);
    QVERIFY(fit != nullptr);
    QVERIFY(std::abs(fit->rateErrorPpm() - 50.0) < 1e-3);
    QVERIFY(sc.usable(2, lk::time_base::kSimulation) == nullptr);  // the pairs are on time base DEVICE
    const std::int64_t t = kTai2025 + 4'500'000'000LL;
    QVERIFY(sc.toTai(2, lk::time_base::kDevice, dev(t), tai));
    QVERIFY2(std::llabs(tai - t) <= 2, std::to_string(tai - t).c_str());
    QVERIFY(sc.fromTai(2, lk::time_base::kDevice, t, tov));
    QVERIFY(std::llabs(tov - dev(t)) <= 2);
    // A split data stream of the source pauses the relation until its next pair.
    sc.suspend(2);
    QVERIFY(!sc.toTai(2, lk::time_base::kDevice, dev(t), tai));
    const std::int64_t t10 = kTai2025 + 10'000'000'000LL;
    sc.onTimeSync(syncHeader(2, dev(t10)), verdict(lk::SeqEvent::InOrder), pair(dev(t10), t10));
    QVERIFY(sc.toTai(2, lk::time_base::kDevice, dev(t), tai));
    // A pair 1 ms off is an outlier: warned, and the relation pauses while it is the newest.
    const std::int64_t t11 = kTai2025 + 11'000'000'000LL;
    sc.onTimeSync(syncHeader(2, dev(t11)), verdict(lk::SeqEvent::InOrder), pair(dev(t11), t11 + 1'000'000));
    QCOMPARE(said.size(), std::size_t(1));
    QCOMPARE(said[0].code, std::string("time_sync_outlier"));
    QVERIFY(sc.usable(2, lk::time_base::kDevice) == nullptr);
    const std::int64_t t12 = kTai2025 + 12'000'000'000LL;
    sc.onTimeSync(syncHeader(2, dev(t12)), verdict(lk::SeqEvent::InOrder), pair(dev(t12), t12));
    QVERIFY(sc.usable(2, lk::time_base::kDevice) != nullptr);
    const nlohmann::json j = sc.sourcesJson();
    QCOMPARE(j.size(), std::size_t(1));
    QCOMPARE(j[0]["source"].get<int>(), 2);
    QCOMPARE(j[0]["pairs"].get<int>(), 13);
    QCOMPARE(j[0]["outliers"].get<int>(), 1);
    QCOMPARE(j[0]["warnings"].get<int>(), 1);
    QCOMPARE(j[0]["fitted"].get<bool>(), true);
    QCOMPARE(j[0]["accuracy_ns"].get<int>(), 50);
    QVERIFY(std::abs(j[0]["drift_ppm"].get<double>() - 50.0) < 1e-3);
  }

  void sourceClocksResetOnSplitAndCheckLeapSeconds() {
    std::vector<Said> said;
    SourceClocks sc({}, [&](StatusEvent::Severity s, const std::string& c, const std::string& t) {
      said.push_back({s, c, t});
    });
    for (int k = 0; k < 3; ++k) {
      const std::int64_t t = kTai2025 + k * 1'000'000'000LL;
      sc.onTimeSync(syncHeader(1, k * 1'000'000'000LL), verdict(lk::SeqEvent::InOrder), pair(k * 1'000'000'000LL, t));
    }
    std::int64_t tai = 0;
    QVERIFY(sc.toTai(1, lk::time_base::kDevice, 500'000'000, tai));
    QVERIFY(std::llabs(tai - (kTai2025 + 500'000'000)) <= 1);
    // The device reboots: the relation is reset and rebuilt from the new pair (clock restarted at 0).
    sc.onTimeSync(syncHeader(1, 0), verdict(lk::SeqEvent::Reboot), pair(0, kTai2025 + 100'000'000'000LL));
    QCOMPARE(said.size(), std::size_t(1));
    QCOMPARE(said[0].code, std::string("time_sync_reset"));
    QVERIFY(said[0].text.find("device reboot") != std::string::npos);
    QVERIFY(sc.toTai(1, lk::time_base::kDevice, 500'000'000, tai));
    QCOMPARE(tai, kTai2025 + 100'500'000'000LL);
    // A device that believes in 30 leap seconds in 2025 (ERFA: 37): said once per value.
    sc.onTimeSync(syncHeader(1, 1'000'000'000), verdict(lk::SeqEvent::InOrder),
                  pair(1'000'000'000, kTai2025 + 101'000'000'000LL, 30));
    sc.onTimeSync(syncHeader(1, 2'000'000'000), verdict(lk::SeqEvent::InOrder),
                  pair(2'000'000'000, kTai2025 + 102'000'000'000LL, 30));
    QCOMPARE(said.size(), std::size_t(2));
    QCOMPARE(said[1].code, std::string("leap_seconds"));
    QVERIFY(said[1].text.find("TAI-UTC = 30 s") != std::string::npos);
    QCOMPARE(sc.sourcesJson()[0]["leap_second_mismatches"].get<int>(), 2);
    QCOMPARE(sc.sourcesJson()[0]["resets"].get<int>(), 1);
  }

  // ----- StreamClocks -----
  void streamClocksFollowStepsAndMapStarsThroughTai() {
    std::vector<Said> said;
    auto say = [&](StatusEvent::Severity s, const std::string& c, const std::string& t) { said.push_back({s, c, t}); };
    StreamClocks st(true, say);
    lk::FrameHeader h;
    h.type = static_cast<std::uint8_t>(lk::MsgType::StarList);
    h.source_id = 1;
    h.tov_ns = 3'000'000'000;
    // First frame of the stream: the IMU's offset.
    QCOMPARE(st.mapTime(h, verdict(lk::SeqEvent::First, lk::ClockEvent::None), 1'000'000'000), 2'000'000'000);
    st.notePeriod({1, h.type}, 1.0);
    // The stream's clock steps by +5 s (the frame after one period comes 6 s later): the offset takes up 5 s.
    h.tov_ns = 9'000'000'000;
    lk::Verdict v = verdict(lk::SeqEvent::InOrder, lk::ClockEvent::Jump);
    v.tov_step_ns = 6'000'000'000;
    QCOMPARE(st.mapTime(h, v, 1'000'000'000), 3'000'000'000);
    QCOMPARE(said.size(), std::size_t(1));
    QCOMPARE(said[0].code, std::string("clock_step"));
    // Star frames of source 2 through TAI onto the IMU clock (source 1 on time base TAI, offset 1 s).
    SourceClocks clocks({}, say);
    for (int k = 0; k < 3; ++k) {
      const std::int64_t d = 10'000'000'000LL + k * 1'000'000'000LL;  // star clock = TAI - kTai2025 + 10 s
      clocks.onTimeSync(syncHeader(2, d), verdict(lk::SeqEvent::InOrder), pair(d, kTai2025 + k * 1'000'000'000LL));
    }
    ImuClock imu{true, 1, lk::time_base::kTai, true, kTai2025 - 1'000'000'000LL};
    lk::FrameHeader hs = h;
    hs.source_id = 2;
    hs.tov_ns = 12'500'000'000LL;  // TAI kTai2025 + 2.5 s
    std::int64_t t = 0;
    QVERIFY(!st.otherStarSource());
    QVERIFY(st.mapStarTime(hs, imu, clocks, t) == StreamClocks::StarTime::ViaTai);
    QVERIFY2(std::llabs(t - 3'500'000'000LL) <= 2, std::to_string(t).c_str());
    QVERIFY(st.otherStarSource());
    // Same source as the IMU: one clock.
    QVERIFY(st.mapStarTime(h, imu, clocks, t) == StreamClocks::StarTime::SharedClock);
    // The star source's relation pauses: its frames are not used (said once).
    clocks.suspend(2);
    const std::size_t n = said.size();
    QVERIFY(st.mapStarTime(hs, imu, clocks, t) == StreamClocks::StarTime::Unsynced);
    QVERIFY(st.mapStarTime(hs, imu, clocks, t) == StreamClocks::StarTime::Unsynced);
    QCOMPARE(said.size(), n + 1);
    QCOMPARE(said.back().code, std::string("star_time_unsynced"));
    // Mapping off: taken as one clock, said once.
    StreamClocks off(false, say);
    QVERIFY(off.mapStarTime(hs, imu, clocks, t) == StreamClocks::StarTime::SharedClock);
    QCOMPARE(said.back().code, std::string("shared_clock"));
  }

  // ----- StarQueue -----
  void starQueueReleasesInTimeOrderAndCapsMemory() {
    StarQueue q;
    auto stars = [](std::int64_t t, std::size_t n, std::uint32_t id) {
      StarQueue::Stars s{t, {}, std::nullopt, std::nullopt};
      s.list.frame_counter = id;
      s.list.stars.resize(n);
      return s;
    };
    QCOMPARE(q.push(stars(30'000'000, 1, 3)), std::size_t(0));
    QCOMPARE(q.push(stars(10'000'000, 1, 1)), std::size_t(0));
    QCOMPARE(q.push(stars(20'000'000, 1, 2)), std::size_t(0));
    q.push(StarQueue::Truth{15'000'000, {}});
    QCOMPARE(q.waiting(), std::size_t(3));
    std::vector<std::uint32_t> got;
    std::vector<std::int64_t> truth;
    auto onStars = [&](StarQueue::Stars&& s) { got.push_back(s.list.frame_counter); };
    auto onTruth = [&](const StarQueue::Truth& t) { truth.push_back(t.t_ns); };
    // The sample at 15 ms releases what is up to half a period (5 ms) past it: 10 and 20 ms.
    q.release(15'000'000, kPeriod, onStars, onTruth);
    QCOMPARE(got, (std::vector<std::uint32_t>{1, 2}));
    QCOMPARE(truth, (std::vector<std::int64_t>{15'000'000}));
    QCOMPARE(q.released(), std::int64_t(15'000'000));
    QVERIFY(!q.late(10'000'000, kPeriod));  // exactly half a period before: still in time
    QVERIFY(q.late(9'999'999, kPeriod));
    // Memory: star lists beyond kMaxPendingStars drop the oldest waiting ones.
    QCOMPARE(q.push(stars(40'000'000, StarQueue::kMaxPendingStars - 1, 4)), std::size_t(0));
    QCOMPARE(q.push(stars(50'000'000, 1, 5)), std::size_t(1));  // 3 (the oldest) goes
    got.clear();
    q.release(100'000'000, kPeriod, onStars, onTruth);
    QCOMPARE(got, (std::vector<std::uint32_t>{4, 5}));
    QCOMPARE(q.waiting(), std::size_t(0));
  }
};

QTEST_GUILESS_MAIN(TstLiveParts)
#include "tst_live_parts.moc"
