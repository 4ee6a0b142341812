// SPDX-License-Identifier: GPL-3.0-or-later
// LiveSession in process: simulated device frames -> session -> engine. Convergence, every
// fault type counted, gap limit, recordings (bit-for-bit replay, cut files), guidance, and the
// simulation data source against runSimulation.
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include "guidance/guidance_observer.h"
#include "pipeline/engine_feeder.h"
#include "pipeline/pipeline.h"
#include "pipeline/simulation_run.h"
#include "pipeline/simulation_source.h"
#include "receiver/live_pipeline.h"
#include "receiver/live_session.h"
#include "receiver/recording.h"
#include "simdevice/sim_device.h"
#include "sky/catalog_source.h"
#include "sky/pointing.h"
#include "stars/star_reference.h"
#include "verdict.h"

using namespace starcal;
using namespace starcal::live;

namespace {

/// The receiver's loop as LivePipeline wires it (session -> Pipeline: feeder, guidance, observability
/// messages), fed with hand-made chunks.
struct Run {
  MessageLog log;
  std::unique_ptr<LiveSession> session;
  std::unique_ptr<EngineFeeder> feeder;
  std::unique_ptr<Pipeline> pipe;
  std::unique_ptr<GuidanceObserver> guidance;
  std::unique_ptr<ObservabilityMessenger> observability;
  InjectedFaults injected;
  void pump() { pipe->pump(*session); }
  RunResult result() const { return pipe->result(false); }
};

Scenario group1() { return Scenario::fromJson(Scenario::preset("paper-group1").toJson(), "scenario"); }

std::unique_ptr<Run> makeRun(const Scenario& sc, std::uint64_t /*seed: the receiver has none*/, LiveOptions lo = {}) {
  auto r = std::make_unique<Run>();
  // The receiver knows only the scenario: no truth, no seed (it aligns from the data).
  const Scenario res = sky::resolvedPointing(sc);
  lo.zeroVelocityInterval = sc.zeroVelocityInterval;
  lo.zeroVelocitySigma = sc.zeroVelocitySigma;
  r->feeder = EngineFeeder::receiver(res, {}, &r->log);
  r->session = std::make_unique<LiveSession>(lo, std::make_unique<SkyReference>(res));
  PipelineRows rows;
  rows.historyInterval = 0.0;
  rows.keepInnovations = false;
  r->pipe = std::make_unique<Pipeline>(*r->feeder, res.plan, rows);
  r->guidance = std::make_unique<GuidanceObserver>(res.plan, r->log);
  r->observability = std::make_unique<ObservabilityMessenger>(60.0, r->log);
  r->pipe->addObserver(*r->guidance);
  r->pipe->addObserver(*r->observability);
  return r;
}

/// Plays the device into the session as a TCP-like stream, chunks of every frame batch, 1 ms
/// of receive time per chunk. rec: also recorded. skip: frames to withhold (by index).
std::unique_ptr<Run> play(const SimDeviceOptions& o, RecordingWriter* rec = nullptr,
                          std::function<bool(const OutFrame&)> skip = {}, const LiveOptions& lo = {}) {
  const Scenario sc = group1();
  auto r = makeRun(sc, sc.seed, lo);
  SimDevice dev(sc, sc.seed, o);
  std::vector<OutFrame> frames;
  std::vector<std::uint8_t> buf;
  std::int64_t rx = 0;
  while (dev.next(frames)) {
    buf.clear();
    for (const auto& f : frames)
      if (!skip || !skip(f)) buf.insert(buf.end(), f.bytes.begin(), f.bytes.end());
    frames.clear();
    rx += 1'000'000;
    if (rec) rec->append(RecordKind::Stream, rx, buf.data(), buf.size());
    r->session->feedStream(buf.data(), buf.size(), rx);
    r->pump();
  }
  r->session->finish();
  r->pump();
  r->pipe->finish();
  r->injected = dev.injected();
  return r;
}

QString within3Sigma(const RunResult& r) {
  QString bad;
  for (int i = 0; i < kNumStates; ++i) {
    if (i >= kDv && i < kEps) continue;  // dV is fed back to 0; its truth is the computed velocity
    const double e = std::abs(r.finalEst[i] - r.finalTruth[i]);
    if (!(e <= 3.0 * r.finalSigma[i]))
      bad += QString("%1: |error| %2 > 3 sigma %3; ")
                 .arg(QString::fromUtf8(kStateNames[i].data(), int(kStateNames[i].size())))
                 .arg(e * stateScale(i))
                 .arg(3 * r.finalSigma[i] * stateScale(i));
  }
  return bad;
}

std::uint64_t lostImu(const LiveSession& s) {
  const auto* st = s.health().stream({1, 0x01});
  return st ? st->lost : 0;
}

/// Device (its own seed 9) -> stream -> LivePipeline of the receiver's scenario rx; the verdict.
RunResult pipelineRun(const Scenario& rx, const Scenario& device, const SimDeviceOptions& o, Verdict& v) {
  LivePipeline p(LivePipeline::header(rx, LivePipeline::optionsFor(rx), "test"));
  SimDevice dev(device, 9, o);
  std::vector<OutFrame> frames;
  std::vector<std::uint8_t> buf;
  std::int64_t rxNs = 0;
  while (dev.next(frames)) {
    buf.clear();
    for (const auto& f : frames) buf.insert(buf.end(), f.bytes.begin(), f.bytes.end());
    frames.clear();
    p.apply(RecordKind::Stream, rxNs += 1'000'000, buf.data(), buf.size());
  }
  p.finish();
  const RunResult r = p.result(false);
  VerdictOptions vo;
  vo.sigma0 = p.sigma0();
  v = computeVerdict(r, vo);
  return r;
}

bool hasReason(const Verdict& v, const std::string& code) {
  for (const auto& r : v.reasons)
    if (r.code == code) return true;
  return false;
}

}  // namespace

class TstLiveSession : public QObject {
  Q_OBJECT
 private slots:
  void cleanRunConvergesAndCountsNothing() {
    auto r = play({});
    const RunResult res = r->result();
    QVERIFY(r->pipe->truth().has_value());
    const QString bad = within3Sigma(res);
    QVERIFY2(bad.isEmpty(), qPrintable(bad));
    const auto& c = r->session->counters();
    QCOMPARE(c.imu_samples, std::uint64_t(100000));
    QCOMPARE(c.star_frames_used, c.star_frames);
    QCOMPARE(c.imu_samples_bridged, std::uint64_t(0));
    QCOMPARE(c.time_base_splits, std::uint64_t(0));
    QCOMPARE(r->session->decoderCounters().crcFailures(), std::uint64_t(0));
    // The engine starts at the alignment (16 s: the second synthetic star comes at 15 s).
    QVERIFY(res.alignment.has_value());
    const double vu = static_cast<double>(res.counters.velocityUpdates);
    QVERIFY2(vu >= 999.0 - res.alignment->t && vu <= 1002.0 - res.alignment->t, qPrintable(QString::number(vu)));
    QVERIFY(!r->session->stopped());
    // The gyros confirm every step of the plan.
    QCOMPARE(r->guidance->stepWarnings(), std::uint64_t(0));
    QCOMPARE(int(r->guidance->guidance()->checks().size()), 7);
  }

  void bridgedGapCovarianceMatchesTheStepModel() {
    // A 15 deg/s turn starts (or a rate steps) at a uniform point of a 0.1 s gap that the session
    // bridges by interpolating the rates linearly. Simulated here at 1 ms: the attitude error e(t) =
    // int (true - interpolated rate) and the velocity error int [f x] e dt; their sample covariance
    // at the end of the gap must be bridgedGapCovariance(v v^T, T, f) with v = change x T / sqrt(12).
    // (The phi-only inflation it replaced gave zero for the dV rows: that fails here.)
    const double T = 0.1;
    const Vec3 dr(0.05, 0.2618, -0.03), f(0.0, 0.0, 9.79);
    const int M = 100, N = 40000;
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    Eigen::Matrix<double, 6, 6> S = Eigen::Matrix<double, 6, 6>::Zero();
    for (int n = 0; n < N; ++n) {
      const double s0 = uni(rng) * T;
      Vec3 e = Vec3::Zero(), dv = Vec3::Zero();
      const double h = T / M;
      for (int k = 0; k < M; ++k) {
        // midpoint rule on each 1 ms step
        const double tm = (k + 0.5) * h;
        const double step = std::clamp((k + 1) * h - std::max(s0, k * h), 0.0, h);  // time with the new rate
        const Vec3 de = dr * step - dr * (tm / T) * h;
        dv += f.cross(e + 0.5 * de) * h;
        e += de;
      }
      Eigen::Matrix<double, 6, 1> x;
      x << e, dv;
      S += x * x.transpose();
    }
    S /= N;
    const Vec3 v = dr * T / std::sqrt(12.0);
    const Eigen::Matrix<double, 6, 6> Q = bridgedGapCovariance(v * v.transpose(), T, f);
    const double scaleE = Q.topLeftCorner<3, 3>().cwiseAbs().maxCoeff(),
                 scaleV = Q.bottomRightCorner<3, 3>().cwiseAbs().maxCoeff();
    const double scaleX = std::sqrt(scaleE * scaleV);
    const double dE = (S - Q).topLeftCorner<3, 3>().cwiseAbs().maxCoeff() / scaleE;
    const double dX = (S - Q).topRightCorner<3, 3>().cwiseAbs().maxCoeff() / scaleX;
    const double dV = (S - Q).bottomRightCorner<3, 3>().cwiseAbs().maxCoeff() / scaleV;
    QVERIFY2(dE < 0.03 && dX < 0.03 && dV < 0.03,
             qPrintable(QString("relative differences e %1, e-dv %2, dv %3").arg(dE).arg(dX).arg(dV)));
    // The velocity part matters: about T/2 g e, a few mm/s for a 0.75 deg error (the ZUPT sigma is 1 mm/s).
    QVERIFY(std::sqrt(scaleV) > 1e-3);
  }

  void eachFaultAloneCountedAndConverges_data() {
    QTest::addColumn<QString>("fault");
    for (const char* f : {"drop", "duplicate", "reorder", "corrupt", "bad-stars", "clock-jump", "all"})
      QTest::newRow(f) << f;
  }
  void eachFaultAloneCountedAndConverges() {
    QFETCH(QString, fault);
    SimDeviceOptions o;
    const bool all = fault == "all";
    if (all || fault == "drop") o.faults.drop = 0.002;
    if (all || fault == "duplicate") o.faults.duplicate = 0.01;
    if (all || fault == "reorder") o.faults.reorder = 0.01;
    if (all || fault == "corrupt") o.faults.corrupt = 0.002;
    if (all || fault == "bad-stars") o.faults.badStars = 0.05;
    if (all || fault == "clock-jump") o.faults.clockJump = 3.7;
    auto r = play(o);
    const InjectedFaults& in = r->injected;
    const auto& c = r->session->counters();
    const auto& d = r->session->decoderCounters();
    const link::LinkTotals t = r->session->health().totals();
    QVERIFY2(!r->session->stopped(), r->session->stopReason().c_str());
    QCOMPARE(c.duplicates_dropped, in.duplicated);
    QCOMPARE(t.streams.late, in.reordered);
    QVERIFY(d.crcFailures() >= in.corrupted);
    QCOMPARE(t.streams.lost, in.dropped + in.corrupted);
    QCOMPARE(lostImu(*r->session), in.imuDropped + in.imuCorrupted);
    QCOMPARE(c.imu_samples_bridged, 10 * (in.imuDropped + in.imuCorrupted));
    QCOMPARE(c.imu_samples + c.imu_samples_bridged, std::uint64_t(100000));
    QCOMPARE(c.imu_late_discarded, std::uint64_t(0));
    const RunResult res = r->result();
    // A bad star before the engine starts is the aligner's: left out as an outlier there, or lost
    // with a static window that restarts; at most one per 10 frames of the 16 s alignment.
    const std::uint64_t caught = res.counters.starsRejected + (res.alignment ? res.alignment->outliers : 0);
    QVERIFY2(caught + 2 >= in.badStars,
             qPrintable(QString("rejected %1 + alignment outliers, bad stars %2").arg(caught).arg(in.badStars)));
    QVERIFY2(res.counters.starsRejected <= in.badStars + 12,  // the clean run rejects a few by chance
             qPrintable(QString("rejected %1, bad stars %2").arg(res.counters.starsRejected).arg(in.badStars)));
    if (in.clockJumps) {
      QCOMPARE(t.streams.time_discontinuities,
               std::uint64_t(7));  // imu, stars, truth, status, info, time sync, star define
      QCOMPARE(std::abs(r->session->imuTime() - 1000.0) < 1e-6, true);  // engine time kept continuous
    }
    if (fault != "all") {
      if (fault != "drop" && fault != "corrupt") QCOMPARE(c.imu_samples_bridged, std::uint64_t(0));
      if (fault == "bad-stars") QVERIFY(in.badStars > 20);
      if (fault == "duplicate") QVERIFY(in.duplicated > 50);
      if (fault == "reorder") QVERIFY(in.reordered > 50);
      if (fault == "drop") QVERIFY(in.dropped > 10);
      if (fault == "corrupt") QVERIFY(in.corrupted > 10);
    }
    const QString bad = within3Sigma(res);
    QVERIFY2(bad.isEmpty(), qPrintable(bad));
  }

  /// Star lists 420 ms late cut the IMU batches at 0.42 s past each second (2 + 8 samples
  /// instead of 10), and the IMU clock runs 35 ppm slow. The IMU stream is not split (the batch
  /// frames were taken for clock jumps ~once a second, which paused the IMU clock's TAI rate
  /// for half the samples: the accelerometer bias absorbed half of 35 ppm of g), every sample
  /// after the first TIME_SYNC pair gets its dt on the TAI scale, and every state is within 3
  /// sigma of the truth.
  void lateStarsAndImuClockRate() {
    SimDeviceOptions o;
    o.starLatency = 0.42;
    o.imuClockPpm = -35.0;
    o.starTimeOffset = 0.006;
    auto r = play(o);
    const auto& c = r->session->counters();
    QVERIFY2(!r->session->stopped(), r->session->stopReason().c_str());
    QCOMPARE(c.time_base_splits, std::uint64_t(0));
    QCOMPARE(r->session->health().stream({1, 0x01})->clock_jumps, std::uint64_t(0));
    QCOMPARE(c.imu_samples, std::uint64_t(100000));
    // The first pair comes at the first whole TAI second: at most 100 samples before it.
    QVERIFY2(c.imu_samples_tai_rate + 101 >= c.imu_samples,
             qPrintable(QString("%1 of %2").arg(c.imu_samples_tai_rate).arg(c.imu_samples)));
    const RunResult res = r->result();
    const QString bad = within3Sigma(res);
    QVERIFY2(bad.isEmpty(), qPrintable(bad));
  }

  /// No TIME_SYNC and the IMU clock 35 ppm slow: the rate cannot be measured. Left unknown, the
  /// accelerometers absorb 35 ppm of g (nabla_z far beyond 3 sigma: what the verdict's
  /// imu_clock_rate_unknown warns of); stated (LiveOptions::imuClockPpm), every sample gets it and
  /// every state is within 3 sigma.
  void statedImuClockRateWithoutTimeSync() {
    SimDeviceOptions o;
    o.imuClockPpm = -35.0;
    o.sendTimeSync = false;
    auto unknown = play(o);
    QCOMPARE(unknown->session->counters().imu_samples_tai_rate, std::uint64_t(0));
    QCOMPARE(unknown->session->counters().imu_samples_stated_rate, std::uint64_t(0));
    const RunResult u = unknown->result();
    const double ez = (u.finalEst[kNabla + 2] - u.finalTruth[kNabla + 2]) / u.finalSigma[kNabla + 2];
    QVERIFY2(std::abs(ez) > 3.0, qPrintable(QString::number(ez)));
    LiveOptions lo;
    lo.imuClockPpm = -35.0;
    auto stated = play(o, nullptr, {}, lo);
    const auto& c = stated->session->counters();
    QCOMPARE(c.imu_samples_tai_rate, std::uint64_t(0));
    QVERIFY2(c.imu_samples_stated_rate + 1 >= c.imu_samples,  // all but the first sample
             qPrintable(QString("%1 of %2").arg(c.imu_samples_stated_rate).arg(c.imu_samples)));
    const QString bad = within3Sigma(stated->result());
    QVERIFY2(bad.isEmpty(), qPrintable(bad));
    const nlohmann::json ts = stated->session->linkJson()["time_sync"];
    QCOMPARE(ts["imu_clock_ppm_stated"].get<double>(), -35.0);
    QCOMPARE(ts["imu_time_base"].get<int>(), 0);
  }

  /// A tracker whose u_s has its x axis mirrored (a sign slip): the geometry of two stars can
  /// still be rotated onto the sky, so the alignment succeeds, but the turns expose it: FAIL.
  void mirroredAxisFails() {
    SimDeviceOptions o;
    o.faults.mirrorAxis = 0;
    Verdict v;
    pipelineRun(group1(), group1(), o, v);
    QVERIFY2(v.status == Verdict::Status::Fail, verdictLine(v).c_str());
    // The innovation gate (NIS > 25) rejects the stars: too few or none are used.
    QVERIFY2(hasReason(v, "nis_too_large") || hasReason(v, "stars_used_fraction_low") || hasReason(v, "no_stars_used"),
             verdictLine(v).c_str());
  }

  /// The receiver's catalogue is not the tracker's (every HR number one row off): FAIL, never a
  /// calibration of the wrong stars.
  void wrongCatalogueFails() {
    QTemporaryDir dir;
    auto cat = sky::sharedCatalog(kBundledCatalog);
    sky::StarCatalog shifted = *cat;
    for (std::size_t i = 0; i < shifted.stars.size(); ++i)
      shifted.stars[i].id = cat->stars[(i + 1) % cat->stars.size()].id;
    const std::string path = dir.filePath("shifted.csv").toStdString();
    {
      std::ofstream out(path);
      sky::writeStarCsv(out, shifted, "bundled catalogue with every id one row off");
    }
    const Scenario device = Scenario::preset("sky-wide");
    // The receiver's plan as the device resolved it (pointing at a star of the wrong catalogue
    // would already be refused when the plan is resolved: another way the mismatch shows).
    Scenario rx = sky::resolvedPointing(device);
    rx.star.catalog = path;
    Verdict v;
    const RunResult r = pipelineRun(rx, device, SimDeviceOptions{}, v);
    QVERIFY2(v.status == Verdict::Status::Fail, verdictLine(v).c_str());
    // And the right catalogue calibrates (the test is about the catalogue, not the geometry).
    Verdict good;
    pipelineRun(device, device, SimDeviceOptions{}, good);
    QVERIFY2(good.status == Verdict::Status::Pass, verdictLine(good).c_str());
    (void)r;
  }

  /// device.star_vectors: a tracker that removes aberration on board (astrometric u_s) calibrates
  /// when the scenario says so; taken as observed, the aberration (about 20") moves the stars
  /// almost alike across a 10 deg field: alpha is biased and, over 2700 updates, the NIS shows it.
  void starVectorsMustMatchTheTracker() {
    Scenario device = Scenario::preset("sky-wide");
    device.starVectors = StarVectors::Astrometric;
    Verdict v;
    RunResult r = pipelineRun(device, device, SimDeviceOptions{}, v);
    double worst = 0.0;
    for (int i = kAlpha; i < kAlpha + 3; ++i)
      worst = std::max(worst, std::abs(r.finalEst[i] - r.finalTruth[i]) / r.finalSigma[i]);
    qInfo("astrometric u_s, astrometric reference: %s; worst alpha error %.2f sigma", verdictLine(v).c_str(), worst);
    QVERIFY2(worst < 3.0, qPrintable(QString::number(worst)));
    QVERIFY(v.status == Verdict::Status::Pass);
    Scenario rx = device;
    rx.starVectors = StarVectors::Observed;
    r = pipelineRun(rx, device, SimDeviceOptions{}, v);
    worst = 0.0;
    for (int i = kAlpha; i < kAlpha + 3; ++i)
      worst = std::max(worst, std::abs(r.finalEst[i] - r.finalTruth[i]) / r.finalSigma[i]);
    qInfo("astrometric u_s, observed reference: %s; worst alpha error %.2f sigma", verdictLine(v).c_str(), worst);
    QVERIFY2(worst > 5.0, qPrintable(QString::number(worst)));
    QVERIFY2(v.status == Verdict::Status::Fail, verdictLine(v).c_str());
  }

  /// 30 % of the star frames carry a misidentified star: FAIL, or PASS with the rejected fraction
  /// named and every alpha within 3 sigma; never a biased PASS.
  void badStarsNeverABiasedPass() {
    SimDeviceOptions o;
    o.faults.badStars = 0.3;
    Verdict v;
    const RunResult r = pipelineRun(group1(), group1(), o, v);
    qInfo("%s", verdictLine(v).c_str());
    if (v.status == Verdict::Status::Pass) {
      QVERIFY(hasReason(v, "stars_rejected"));
      for (int i = kAlpha; i < kAlpha + 3; ++i)
        QVERIFY2(std::abs(r.finalEst[i] - r.finalTruth[i]) <= 3.0 * r.finalSigma[i], qPrintable(QString::number(i)));
    } else {
      QVERIFY(v.status == Verdict::Status::Fail);
    }
  }

  void largeGapStopsWithReason() {
    auto r = play({}, nullptr, [](const OutFrame& f) { return f.type == 0x01 && f.t > 100.0 && f.t <= 101.0; });
    QVERIFY(r->session->stopped());
    QVERIFY2(r->session->stopReason().find("exceeds the bridge limit of 50 samples") != std::string::npos,
             r->session->stopReason().c_str());
    QVERIFY(std::abs(r->session->imuTime() - 100.0) < 0.01);
  }

  void replayIsBitForBitAndCutFilesReplay() {
    QTemporaryDir dir;
    const std::string path = dir.filePath("s.scr").toStdString();
    SimDeviceOptions o;
    o.faults.drop = 0.002;
    o.faults.reorder = 0.01;
    o.faults.duplicate = 0.01;
    std::unique_ptr<Run> live;
    {
      RecordingWriter w(path, nlohmann::json{{"schema_version", 1}});
      live = play(o, &w);
    }
    QVERIFY_THROWS_EXCEPTION(InputError, RecordingWriter(path, nlohmann::json::object()));
    auto replay = [&](const std::string& p, bool& truncated) {
      const Scenario sc = group1();
      auto r = makeRun(sc, sc.seed);
      RecordingReader rd(p);
      Record rec;
      while (rd.next(rec)) {
        applyRecord(*r->session, rec);
        r->pump();
      }
      truncated = rd.truncated();
      r->session->finish();
      r->pump();
      return r;
    };
    bool trunc = true;
    auto full = replay(path, trunc);
    QVERIFY(!trunc);
    const Estimate a = live->feeder->engine().estimate(), b = full->feeder->engine().estimate();
    QVERIFY(std::memcmp(a.x.data(), b.x.data(), sizeof(double) * kNumStates) == 0);
    QVERIFY(std::memcmp(a.sigma.data(), b.sigma.data(), sizeof(double) * kNumStates) == 0);
    QCOMPARE(live->session->linkJson().dump(), full->session->linkJson().dump());
    // Cut anywhere: replays up to the cut.
    const auto size = std::filesystem::file_size(path);
    std::ifstream in(path, std::ios::binary);
    std::vector<char> all(size);
    in.read(all.data(), static_cast<std::streamsize>(size));
    double prevT = -1;
    for (double frac : {0.1, 0.37, 0.5, 0.81, 0.999}) {
      const std::string cut = dir.filePath(QString("cut%1.scr").arg(frac)).toStdString();
      std::ofstream(cut, std::ios::binary).write(all.data(), static_cast<std::streamsize>(size * frac));
      bool t2 = false;
      auto r = replay(cut, t2);
      QVERIFY(t2);
      const double t = r->session->imuTime();
      QVERIFY2(t > prevT && t < 1000.0, qPrintable(QString::number(t)));
      QVERIFY(std::abs(t - 1000.0 * frac) < 30.0);
      prevT = t;
    }
  }

  void guidanceTextAndPlanCheck() {
    const Scenario sc = group1();
    Guidance g(sc.plan);
    QCOMPARE(int(g.steps().size()), 7);
    QCOMPARE(QString::fromStdString(g.steps()[1].instruction), QString("rotate heading +90 deg at 15 deg/s now"));
    QCOMPARE(QString::fromStdString(g.steps()[0].instruction), QString("hold still for 300 s"));
    const GuidanceState s = g.state(290.0);
    QCOMPARE(s.step, 0);
    QVERIFY(std::abs(s.remaining - 10.0) < 1e-9);
    QCOMPARE(QString::fromStdString(s.next), QString("rotate heading +90 deg at 15 deg/s now"));
    // The device turns only 45 deg at step 2: the gyro check warns.
    Scenario wrong = sc;
    wrong.plan.segments[1].duration = 3.0;
    Simulator sim(wrong, 1);
    ImuSample smp;
    std::vector<StepCheck> checks;
    while (sim.next(smp) && smp.t < 320.0)
      for (const auto& c :
           g.onImu(smp.t, smp.dtheta - sim.trueAttitude().transpose() * earthRateN(sc.site) * smp.dt, smp.dt))
        checks.push_back(c);
    QCOMPARE(int(checks.size()), 2);
    QVERIFY(checks[0].ok);
    QVERIFY(!checks[1].ok);
    QVERIFY2(checks[1].text.find("angle 45.00 deg instead of 90.00 deg") != std::string::npos, checks[1].text.c_str());
    // Observability hints.
    StateVec s0 = StateVec::Ones(), s1 = StateVec::Ones();
    s1[kAlpha + 2] = 0.9;
    const auto st = observabilityStatus(s0, s1);
    QCOMPARE(QString::fromStdString(st[kAlpha + 2].text),
             QString("alpha_z not observable yet: rotate about a second axis"));
  }

  void simulationSourceMatchesRunSimulation() {
    const Scenario sc = Scenario::preset("paper-group1");
    RunOptions ro;
    ro.historyInterval = 0;
    ro.pairSamples = false;  // one sample at a time, as the feeder gets them here
    const RunResult ref = runSimulation(sc, 3, ro);
    ro.pairSamples = true;  // the default: blocks in the holds, pairs in the turns
    const RunResult paired = runSimulation(sc, 3, ro);
    ro.blockSamples = false;  // pairs only (Mechanization::update2)
    const RunResult pairsOnly = runSimulation(sc, 3, ro);
    SimulationSource src(sc, 3);
    EngineFeeder f(src.simulator().engineConfig(), src.simulator().scenario(), 3, FeederOptions{0.0});
    PipelineRows rows;
    rows.historyInterval = 0.0;
    Pipeline p(f, src.simulator().scenario().plan, rows, &src);
    p.pump(src);
    QVERIFY(src.ended());
    const RunResult r = p.result(false);
    QVERIFY(std::memcmp(r.finalEst.data(), ref.finalEst.data(), sizeof(double) * kNumStates) == 0);
    QVERIFY(std::memcmp(r.finalTruth.data(), ref.finalTruth.data(), sizeof(double) * kNumStates) == 0);
    // Blocks and pairs change the arithmetic, not the result (docs/results.md, "Speed and memory";
    // docs/history.md, issue 14's fourth and fifth sessions: 7e-6 sigma on the five presets); the
    // bound here is 1e-4 sigma, and neither run is identical to the single samples.
    for (const RunResult* g : {&paired, &pairsOnly}) {
      double worst = 0.0;
      for (int i = 0; i < kNumStates; ++i)
        worst = std::max(worst, std::abs(g->finalEst[i] - ref.finalEst[i]) / ref.finalSigma[i]);
      qInfo("%s against single samples: %.3g sigma at most", g == &paired ? "blocks" : "pairs", worst);
      QVERIFY2(worst < 1e-4, qPrintable(QString::number(worst)));
      QVERIFY(worst > 0.0);
      QCOMPARE(g->counters.imuSamples, ref.counters.imuSamples);
      QCOMPARE(g->counters.propagations, ref.counters.propagations);
    }
    QVERIFY(std::memcmp(paired.finalEst.data(), pairsOnly.finalEst.data(), sizeof(double) * kNumStates) != 0);
    // Block boundaries come from the data, not from how the run is stepped: a run advanced 16
    // samples at a time (as the GUI paces it) ends bit for bit where runSimulation does.
    RunOptions h1;  // the default 1 s history, so history rows cut the blocks too
    const RunResult whole = runSimulation(sc, 3, h1);
    SimulationRun stepped(sc, 3, h1);
    while (stepped.step(16)) {
    }
    const RunResult sr = stepped.finish(false);
    QVERIFY(std::memcmp(sr.finalEst.data(), whole.finalEst.data(), sizeof(double) * kNumStates) == 0);
    QCOMPARE(sr.history.size(), whole.history.size());
    QCOMPARE(sr.counters.imuSamples, whole.counters.imuSamples);
  }
};

QTEST_GUILESS_MAIN(TstLiveSession)
#include "tst_live_session.moc"
