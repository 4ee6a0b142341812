// SPDX-License-Identifier: GPL-3.0-or-later
// TIME_SYNC (docs/protocol.md 5.3, docs/live.md "Clocks"): the clock fit recovers offset and
// drift from noisy pairs; outliers, unannounced steps, wrong leap-second counts and reboots are
// reported; and end to end (SimDevice -> bytes -> LiveSession -> EngineFeeder) a star sensor on
// its own clock (0.5 s, 20 ppm) calibrates within 3 sigma only because its times are mapped
// through TAI.
#include <QtTest>

#include <cmath>

#include <nlohmann/json.hpp>

#include "link/link_codec.h"
#include "pipeline/engine_feeder.h"
#include "random.h"
#include "receiver/live_pipeline.h"
#include "receiver/live_session.h"
#include "receiver/time_sync.h"
#include "scenario.h"
#include "simdevice/sim_device.h"
#include "sky/pointing.h"
#include "stars/star_reference.h"
#include "units.h"
#include "verdict.h"

using namespace starcal;
using namespace starcal::live;
namespace lk = starcal::link;

namespace {

// 2025-06-15T14:00:00 UTC in TAI ns since 1970 TAI: 1 749 996 000 s of UTC since 1970 + 37 s
// (TAI - UTC since 2017-01-01, IERS Bulletin C), hand computed: 20 254 days x 86 400 + 14 h.
constexpr std::int64_t kTai2025 = (1'749'996'000LL + 37) * 1'000'000'000LL;

lk::TimeSync pair(std::int64_t dev, std::int64_t tai, std::uint32_t acc = 50, std::int8_t leap = 37) {
  lk::TimeSync t;
  t.device_ns = dev;
  t.tai_ns = tai;
  t.accuracy_ns = acc;
  t.reference = 1;
  t.tai_minus_utc_s = leap;
  return t;
}

struct Run {
  std::unique_ptr<LivePipeline> pipe;
  LiveSession* session = nullptr;
  const EngineFeeder* feeder = nullptr;
  std::vector<StatusEvent> messages;
  RunResult result() const { return pipe->result(false); }
};

Scenario group1() { return Scenario::fromJson(Scenario::preset("paper-group1").toJson(), "scenario"); }

/// SimDevice -> stream bytes (1 ms of receive time per chunk) -> LivePipeline (LiveSession -> Pipeline).
std::unique_ptr<Run> play(const SimDeviceOptions& o, LiveOptions lo, bool dropTimeSync = false) {
  const Scenario sc = group1();
  auto r = std::make_unique<Run>();
  // The receiver knows only the scenario: no truth, no seed (it aligns from the data).
  const Scenario res = sky::resolvedPointing(sc);
  lo.zeroVelocityInterval = sc.zeroVelocityInterval;
  lo.zeroVelocitySigma = sc.zeroVelocitySigma;
  PipelineOptions po;
  po.historyInterval = 0.0;
  po.keepInnovations = false;
  r->pipe = std::make_unique<LivePipeline>(LivePipeline::header(res, lo, "test"), po);
  r->session = &r->pipe->session();
  r->feeder = &r->pipe->feeder();
  SimDevice dev(sc, sc.seed, o);
  std::vector<OutFrame> frames;
  std::vector<std::uint8_t> buf;
  std::int64_t rx = 0;
  while (dev.next(frames)) {
    buf.clear();
    for (const auto& f : frames)
      if (!(dropTimeSync && f.type == 0x03)) buf.insert(buf.end(), f.bytes.begin(), f.bytes.end());
    frames.clear();
    rx += 1'000'000;
    r->pipe->apply(RecordKind::Stream, rx, buf.data(), buf.size());
  }
  r->pipe->finish();
  r->messages = r->pipe->takeMessages();
  return r;
}

int countCode(const std::vector<StatusEvent>& m, const std::string& code) {
  int n = 0;
  for (const auto& e : m) n += e.code == code;
  return n;
}

/// Largest |error| / sigma over the installation angles, and over all states but dV.
void errorsInSigma(const RunResult& r, double& alphaMax, double& allMax, QString& text) {
  alphaMax = allMax = 0;
  for (int i = 0; i < kNumStates; ++i) {
    if (i >= kDv && i < kEps) continue;  // dV is fed back to 0; its truth is the computed velocity
    const double k = std::abs(r.finalEst[i] - r.finalTruth[i]) / r.finalSigma[i];
    allMax = std::max(allMax, k);
    if (i >= kAlpha) alphaMax = std::max(alphaMax, k);
    text += QString("%1 %2\" (%3 sigma, sigma %4); ")
                .arg(QString::fromUtf8(kStateNames[i].data(), int(kStateNames[i].size())))
                .arg((r.finalEst[i] - r.finalTruth[i]) * stateScale(i), 0, 'f', 3)
                .arg(k, 0, 'f', 2)
                .arg(r.finalSigma[i] * stateScale(i), 0, 'g', 3);
  }
}

SimDeviceOptions starOnOwnClock() {
  SimDeviceOptions o;
  o.starClock.separate = true;
  o.starClock.offset = 0.5;
  o.starClock.driftPpm = 20.0;
  return o;
}

}  // namespace

class TstTimeSync : public QObject {
  Q_OBJECT
 private slots:
  void fitRecoversOffsetAndDrift() {
    // tai = T0 + 0.25 s + (1 + 37.5 ppm) dev, pairs every second with 50 ns (1 sigma) noise on tai.
    ClockFit fit;  // window 60
    Rng rng(12345);
    const double drift = 37.5e-6, sigma = 50.0;
    const std::int64_t dev0 = 123'456'789'000LL, off = 250'000'000LL;
    auto truth = [&](std::int64_t dev) {
      const std::int64_t d = dev - dev0;
      return kTai2025 + off + dev + static_cast<std::int64_t>(std::llround(drift * static_cast<double>(d)));
    };
    for (int k = 0; k < 200; ++k) {
      const std::int64_t dev = dev0 + k * 1'000'000'000LL + 1357;  // a device whose PPS edges are not on its whole ns
      const PairResult r = fit.add(pair(dev, truth(dev) + std::llround(sigma * rng.normal())));
      QVERIFY2(r.kind == PairResult::Kind::Accepted,
               qPrintable(QString("pair %1: residual %2 ns").arg(k).arg(r.residualNs)));
      QVERIFY(!r.leapMismatch);
    }
    QCOMPARE(fit.size(), std::size_t(60));
    // Expected precision for 60 pairs 1 s apart (straight-line fit, hand derivation):
    // sigma_b = sigma / sqrt(sum (x - xm)^2) = 50 ns / (1e9 ns sqrt(60 (60^2 - 1) / 12)) = 3.7e-4 ppm;
    // offset at the newest pair: sigma sqrt(1/60 + 29.5^2 / 17995) = 12.7 ns.
    const double driftErr = fit.driftPpm() - drift * 1e6;
    const std::int64_t devNow = dev0 + 199 * 1'000'000'000LL + 1357;
    const double offErr = static_cast<double>(fit.toTai(devNow) - truth(devNow));
    qInfo("drift %.6f ppm (error %.2e ppm), offset error at the newest pair %.1f ns, residual rms %.1f ns",
          fit.driftPpm(), driftErr, offErr, fit.residualRmsNs());
    QVERIFY2(std::abs(driftErr) < 4 * 3.7e-4, qPrintable(QString::number(driftErr)));
    QVERIFY2(std::abs(offErr) < 4 * 12.7, qPrintable(QString::number(offErr)));
    QVERIFY(fit.residualRmsNs() > 0.7 * sigma && fit.residualRmsNs() < 1.3 * sigma);
    // Extrapolation 10 min ahead: the drift error grows to 600 s x 3.7e-4 ppm = 0.2 us at 1 sigma.
    const std::int64_t later = devNow + 600'000'000'000LL;
    QVERIFY(std::abs(static_cast<double>(fit.toTai(later) - truth(later))) < 1000.0);
    // toDevice inverts toTai to the ns.
    for (const std::int64_t d :
         std::vector<std::int64_t>{devNow, later, dev0, dev0 - std::int64_t(3'600'000'000'000LL)})
      QVERIFY(std::abs(fit.toDevice(fit.toTai(d)) - d) <= 1);
  }

  void outlierStepAndLeapSeconds() {
    ClockFit fit;
    const std::int64_t off = 1'000'000'000'000LL;
    int k = 0;
    auto next = [&](std::int64_t extra, std::int8_t leap = 37) {
      const std::int64_t dev = k * 1'000'000'000LL;
      ++k;
      return fit.add(pair(dev, kTai2025 + off + dev + extra, 50, leap));
    };
    for (int i = 0; i < 10; ++i) QVERIFY(next(0).kind == PairResult::Kind::Accepted);
    // 20 us off: beyond 5 x 50 ns + 1 us: an outlier, not used; the next good pair is accepted.
    const PairResult o = next(20'000);
    QVERIFY(o.kind == PairResult::Kind::Outlier);
    QVERIFY(std::abs(o.residualNs - 20'000) < 10);
    QCOMPARE(fit.size(), std::size_t(10));
    QVERIFY(next(0).kind == PairResult::Kind::Accepted);
    QCOMPARE(fit.pendingOutliers(), std::size_t(0));
    // 0.9 us off: within the tolerance (1.25 us).
    QVERIFY(next(900).kind == PairResult::Kind::Accepted);
    // An unannounced step of 1 ms: two outliers, the third restarts the fit from the three.
    QVERIFY(next(1'000'000).kind == PairResult::Kind::Outlier);
    QVERIFY(next(1'000'000).kind == PairResult::Kind::Outlier);
    QCOMPARE(fit.pendingOutliers(), std::size_t(2));
    QVERIFY(next(1'000'000).kind == PairResult::Kind::Restarted);
    QCOMPARE(fit.size(), std::size_t(3));
    QVERIFY(std::abs(fit.toTai(k * 1'000'000'000LL) - (kTai2025 + off + k * 1'000'000'000LL + 1'000'000)) < 100);
    // Leap seconds: 2025 is TAI - UTC = 37 s; a device that believes 36 is reported, 0 is "unknown".
    QVERIFY(!next(1'000'000).leapMismatch);
    const PairResult l = next(1'000'000, 36);
    QVERIFY(l.leapMismatch);
    QCOMPARE(l.tableTaiMinusUtc, 37);
    QVERIFY(!next(1'000'000, 0).leapMismatch);
    // ERFA's table around the last leap second (2016-12-31T23:59:60 UTC, Bulletin C 52).
    const std::int64_t jan2017Tai = (1'483'228'800LL + 37) * 1'000'000'000LL;  // 2017-01-01T00:00:00 UTC
    QCOMPARE(taiMinusUtcAt(jan2017Tai + 1'000'000'000LL), 37);
    QCOMPARE(taiMinusUtcAt(jan2017Tai - 3'600'000'000'000LL), 36);
    // The epoch conversion the simulated device uses (eraUtctai).
    double u1 = 0, u2 = 0;
    parseUtc("2025-06-15T14:00:00Z", u1, u2, "test");
    QCOMPARE(taiNsFromUtcJd(u1, u2), kTai2025);
    // reset() forgets the relation.
    fit.reset();
    QVERIFY(!fit.ready());
  }

  void optionsRoundTrip() {
    // The options travel in a recording header (live_options): the new keys must come back.
    LiveOptions o;
    o.mapStarTimes = false;
    o.timeSync.window = 30;
    o.timeSync.outlierSigma = 4.0;
    o.timeSync.outlierFloorNs = 2500.0;
    const LiveOptions b = LiveOptions::fromJson(o.toJson());
    QCOMPARE(b.mapStarTimes, false);
    QCOMPARE(b.timeSync.window, std::size_t(30));
    QCOMPARE(b.timeSync.outlierSigma, 4.0);
    QCOMPARE(b.timeSync.outlierFloorNs, 2500.0);
    // A header written before these keys existed keeps the defaults.
    const LiveOptions old = LiveOptions::fromJson(nlohmann::json{{"max_bridge_samples", 50}});
    QCOMPARE(old.mapStarTimes, true);
    QCOMPARE(old.timeSync.window, std::size_t(60));
  }

  void sessionWarnsAndResetsOnReboot() {
    // TIME_SYNC frames straight into a LiveSession: an outlier, a wrong leap count, a reboot.
    LiveSession s(LiveOptions{}, nullptr);
    lk::FrameEncoder enc(5, lk::time_base::kDevice, 0);
    std::vector<std::uint8_t> buf;
    std::int64_t rx = 0;
    auto send = [&](const lk::TimeSync& ts, std::uint8_t flags = 0) {
      buf.clear();
      enc.append(buf, ts, flags, ts.device_ns);
      rx += 1'000'000'000;
      s.feedStream(buf.data(), buf.size(), rx);
    };
    const std::int64_t off = 5'000'000'000'000LL;
    for (int k = 0; k < 20; ++k)
      send(pair(k * 1'000'000'000LL, kTai2025 + off + k * 1'000'000'000LL + k * 20'000));            // 20 ppm
    send(pair(20 * 1'000'000'000LL, kTai2025 + off + 20 * 1'000'000'000LL + 20 * 20'000 + 50'000));  // 50 us off
    for (int k = 21; k < 25; ++k)
      send(pair(k * 1'000'000'000LL, kTai2025 + off + k * 1'000'000'000LL + k * 20'000, 50, 36));
    nlohmann::json j = s.linkJson()["time_sync"]["sources"][0];
    QCOMPARE(j["source"].get<int>(), 5);
    QCOMPARE(j["pairs"].get<int>(), 25);
    QCOMPARE(j["pairs_in_fit"].get<int>(), 24);
    QCOMPARE(j["outliers"].get<int>(), 1);
    QCOMPARE(j["leap_second_mismatches"].get<int>(), 4);
    QCOMPARE(j["reference"].get<std::string>(), std::string("gnss"));
    // TAI gains 20 ppm per device second: the device clock is slow, 1/(1 + 20e-6) - 1.
    QVERIFY(std::abs(j["drift_ppm"].get<double>() - (1.0 / (1.0 + 20e-6) - 1.0) * 1e6) < 1e-6);
    QCOMPARE(j["a_ns"].get<std::int64_t>(), kTai2025 + off + 24 * 20'000);
    // Reboot: counters restart at 0 with REBOOTED, device clock from 0 again, another offset.
    enc.restartCounters();
    const std::int64_t off2 = 7'000'000'000'000LL;
    for (int k = 0; k < 3; ++k)
      send(pair(k * 1'000'000'000LL, kTai2025 + off2 + k * 1'000'000'000LL), lk::flag::kRebooted);
    j = s.linkJson()["time_sync"]["sources"][0];
    QCOMPARE(j["resets"].get<int>(), 1);
    QCOMPARE(j["pairs_in_fit"].get<int>(), 3);
    QCOMPARE(j["outliers"].get<int>(), 1);  // the new relation is not an outlier of the old one
    QCOMPARE(j["a_ns"].get<std::int64_t>(), kTai2025 + off2);
    std::vector<std::string> codes;
    Event e;
    while (s.next(e))
      if (const auto* st = std::get_if<StatusEvent>(&e)) codes.push_back(st->code);
    QCOMPARE(int(std::count(codes.begin(), codes.end(), "time_sync_outlier")), 1);
    QCOMPARE(int(std::count(codes.begin(), codes.end(), "leap_seconds")), 1);  // once per distinct value
    QCOMPARE(int(std::count(codes.begin(), codes.end(), "time_sync_reset")), 1);
    QCOMPARE(j["warnings"].get<int>(), 3);
  }

  void starSensorOnItsOwnClock() {
    // The star sensor is device 2, its clock 0.5 s ahead of the IMU's and 20 ppm fast
    // (paper-group1, 1000 s: the clocks drift apart by a further 20 ms).
    const SimDeviceOptions o = starOnOwnClock();
    double aMax = 0, allMax = 0;
    QString text;
    auto mapped = play(o, LiveOptions{});
    const nlohmann::json ts = mapped->session->linkJson()["time_sync"];
    const LiveCounters& c = mapped->session->counters();
    QCOMPARE(ts["mode"].get<std::string>(), std::string("tai"));
    QCOMPARE(c.star_frames_mapped, c.star_frames);
    QCOMPARE(c.star_frames_used, c.star_frames);
    QCOMPARE(c.star_frames_unsynced, std::uint64_t(0));
    QCOMPARE(ts["sources"].size(), std::size_t(2));
    for (const auto& src : ts["sources"]) {
      // drift_ppm: how fast the clock runs against TAI, the sense of --star-clock-drift.
      const double want = src["source"].get<int>() == 2 ? 20.0 : 0.0;
      qInfo("source %d: %d pairs, drift %.6f ppm, rms %.1f ns", src["source"].get<int>(), src["pairs"].get<int>(),
            src["drift_ppm"].get<double>(), src["residual_rms_ns"].get<double>());
      QVERIFY(std::abs(src["drift_ppm"].get<double>() - want) < 0.01);
      QCOMPARE(src["warnings"].get<int>(), 0);
      QVERIFY(src["pairs"].get<int>() >= 1000);
    }
    QCOMPARE(countCode(mapped->messages, "shared_clock"), 0);
    errorsInSigma(mapped->result(), aMax, allMax, text);
    qInfo("mapped through TAI: alpha max %.2f sigma, all states max %.2f sigma: %s", aMax, allMax, qPrintable(text));
    QVERIFY2(allMax <= 3.0, qPrintable(text));

    // The same bytes without the mapping (option off): star times taken on the IMU clock.
    LiveOptions off;
    off.mapStarTimes = false;
    auto shared = play(o, off);
    QCOMPARE(countCode(shared->messages, "shared_clock"), 1);
    QCOMPARE(shared->session->counters().star_frames_mapped, std::uint64_t(0));
    QString text2;
    errorsInSigma(shared->result(), aMax, allMax, text2);
    qInfo("not mapped: alpha max %.2f sigma, all max %.2f sigma, stars rejected %llu: %s", aMax, allMax,
          static_cast<unsigned long long>(shared->result().counters.starsRejected), qPrintable(text2));
    // Before the sky reference used TAI this was alpha_y 5.96 sigma (the sky taken at the wrong
    // time). Now each star frame's sky comes from its own source's TAI even when its engine time
    // is taken on the IMU clock, so on the static holds the 0.5 s offset costs nothing and only
    // the turns see the wrong attitude. Until issue 22 the turns' stars were all rejected and the
    // static frames gave every state within 4 sigma. Now the time-offset search finds the 0.5 s
    // after the first turn and restarts the state there, and the later turns show the offset
    // moving with the star clock's 20 ppm (+504, +510, +516 ms): a constant state cannot follow it,
    // the second turn's stars pass the gate at the first turn's offset and the estimate suffers
    // (phi_N 7.9 sigma, nabla_y 5.7 sigma). So the verdict must FAIL, naming the changing offset.
    QCOMPARE(countCode(shared->messages, "time_offset_found"), 1);
    QVERIFY(countCode(shared->messages, "time_offset_changed") >= 1);
    VerdictOptions vo;
    vo.sigma0 = shared->feeder->sigma0();
    addLinkVerdictInputs(vo, shared->session->linkJson());
    const Verdict v = computeVerdict(shared->feeder->result(), vo);
    const auto changed = std::find_if(v.reasons.begin(), v.reasons.end(), [](const VerdictReason& x) {
      return x.code == "time_offset_beyond_prior" && x.severity == VerdictReason::Severity::Fail &&
             x.message.find("the offset changed") != std::string::npos;
    });
    QVERIFY2(v.status == Verdict::Status::Fail && changed != v.reasons.end(), qPrintable(text2));
    qInfo("not mapped: %s", changed->message.c_str());

    // TIME_SYNC frames lost on the way: the session says so once and falls back to one clock.
    auto noSync = play(o, LiveOptions{}, true);
    QCOMPARE(countCode(noSync->messages, "shared_clock"), 1);
    QCOMPARE(noSync->session->linkJson()["time_sync"]["mode"].get<std::string>(), std::string("shared_clock"));
    QString text3;
    errorsInSigma(noSync->result(), aMax, allMax, text3);
    qInfo("TIME_SYNC dropped: alpha max %.2f sigma, all max %.2f sigma", aMax, allMax);
    // Until issue 22: alpha_y 4.5 sigma, alpha_z 4.4 sigma: the 0.5 s between the clocks is 7.5" of
    // sky. Now the time-offset search finds the 0.5 s after the first turn (the sky is taken at the
    // frames' stamps, which is what the state models) and the estimate ends within 2 sigma; but the
    // star clock's 20 ppm moves the offset from +510 to +516 ms between the second and third turns,
    // which a constant offset cannot be: the verdict FAILs naming it.
    VerdictOptions vo3;
    vo3.sigma0 = noSync->feeder->sigma0();
    const Verdict v3 = computeVerdict(noSync->feeder->result(), vo3);
    QVERIFY2(v3.status == Verdict::Status::Fail && std::any_of(v3.reasons.begin(), v3.reasons.end(),
                                                               [](const VerdictReason& x) {
                                                                 return x.code == "time_offset_beyond_prior" &&
                                                                        x.message.find("the offset changed") !=
                                                                            std::string::npos;
                                                               }),
             qPrintable(text3));
  }

  void clockStepOnBothDevicesReestablishesTheRelation() {
    // Both clocks step by 3.7 s at mid-run (TIME_DISCONTINUITY on every stream), with frame
    // faults: both fits reset, the star frames between the step and the next pairs are not
    // used, and the calibration still lands within 3 sigma.
    SimDeviceOptions o = starOnOwnClock();
    o.faults.clockJump = 3.7;
    o.faults.drop = 0.002;
    o.faults.reorder = 0.01;
    o.faults.duplicate = 0.01;
    auto r = play(o, LiveOptions{});
    const nlohmann::json ts = r->session->linkJson()["time_sync"];
    const LiveCounters& c = r->session->counters();
    QVERIFY2(!r->session->stopped(), r->session->stopReason().c_str());
    for (const auto& src : ts["sources"]) QCOMPARE(src["resets"].get<int>(), 1);
    qInfo("star frames %llu, mapped %llu, unsynced %llu, stale %llu", static_cast<unsigned long long>(c.star_frames),
          static_cast<unsigned long long>(c.star_frames_mapped),
          static_cast<unsigned long long>(c.star_frames_unsynced),
          static_cast<unsigned long long>(c.star_frames_stale));
    QVERIFY(c.star_frames_unsynced <= 2);
    QCOMPARE(c.star_frames_mapped + c.star_frames_unsynced, c.star_frames);
    double aMax = 0, allMax = 0;
    QString text;
    errorsInSigma(r->result(), aMax, allMax, text);
    qInfo("clock step, mapped: all states max %.2f sigma", allMax);
    QVERIFY2(allMax <= 3.0, qPrintable(text));
  }

  void sharedClockDeviceUnchangedByTimeSync() {
    // One device (all streams from source 1): TIME_SYNC is fitted and shown, star times are not
    // moved, and the run equals the run without TIME_SYNC frames but for the sky's time: TAI
    // from the fit (20 ns of PPS jitter) instead of epoch + engine time, which is the same here.
    SimDeviceOptions o;
    auto with = play(o, LiveOptions{});
    o.sendTimeSync = false;
    auto without = play(o, LiveOptions{});
    const Estimate a = with->feeder->engine().estimate(), b = without->feeder->engine().estimate();
    for (int i = 0; i < kNumStates; ++i)
      QVERIFY2(std::abs(a.x[i] - b.x[i]) < 0.01 * a.sigma[i],
               qPrintable(QString("state %1: %2 vs %3").arg(i).arg(a.x[i]).arg(b.x[i])));
    QCOMPARE(countCode(without->messages, "sky_time_from_epoch"), 1);
    QCOMPARE(countCode(with->messages, "sky_time_from_epoch"), 0);
    const nlohmann::json ts = with->session->linkJson()["time_sync"];
    QCOMPARE(ts["mode"].get<std::string>(), std::string("one_source"));
    QCOMPARE(ts["sources"].size(), std::size_t(1));
    QCOMPARE(ts["sources"][0]["warnings"].get<int>(), 0);
    QVERIFY(std::abs(ts["sources"][0]["drift_ppm"].get<double>()) < 0.01);
  }
};

QTEST_GUILESS_MAIN(TstTimeSync)
#include "tst_time_sync.moc"
