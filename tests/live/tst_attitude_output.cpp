// SPDX-License-Identifier: GPL-3.0-or-later
// Attitude-output trackers (STAR_ATTITUDE) and the time offset between tracker and IMU, through
// the whole receiver: SimDevice frames -> LivePipeline (LiveSession -> EngineFeeder). The
// receiver knows only the scenario; it aligns from the data and estimates the time offset when
// the scenario switches the state on (filter.time_offset_state; off by default for now).
//
// STARCAL_MC_RUNS=N sets the Monte Carlo size of the NEES tests (default small for CI; the
// docs/results.md figures use 200 for attitude mode and 50 for the time offset).
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <cstdlib>

#include <cstdio>
#include <fstream>

#include "device_log_writer.h"
#include "link/link_decoder.h"
#include "logs/log_reader.h"
#include "receiver/live_pipeline.h"
#include "receiver/recording.h"
#include "simdevice/sim_device.h"
#include "units.h"
#include "verdict.h"

using namespace starcal;
using namespace starcal::live;

namespace {

int mcRuns(int dflt) {
  const char* e = std::getenv("STARCAL_MC_RUNS");
  return e ? std::max(1, static_cast<int>(std::strtol(e, nullptr, 10))) : dflt;
}

/// paper-group1 with three stars per frame (an attitude needs at least two).
Scenario threeStars() {
  Scenario sc = Scenario::preset("paper-group1");
  sc.star.starsPerFrame = 3;
  return Scenario::fromJson(sc.toJson(), "scenario");
}

struct Outcome {
  RunResult r;
  Estimate e;
  Verdict v;
  LiveCounters c;
  std::string alignMethod;
};

Outcome run(const Scenario& rx, const Scenario& device, std::uint64_t seed, const SimDeviceOptions& o,
            const std::string& recordTo = {}) {
  LivePipeline p(LivePipeline::header(rx, LivePipeline::optionsFor(rx), "test"));
  if (!recordTo.empty()) p.record(recordTo);
  SimDevice dev(device, seed, o);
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
  Outcome out;
  out.r = p.result(false);
  out.e = p.feeder().engine().estimate();
  VerdictOptions vo;
  vo.sigma0 = p.sigma0();
  out.v = computeVerdict(out.r, vo);
  out.c = p.session().counters();
  out.alignMethod = out.r.alignment ? out.r.alignment->method : "";
  return out;
}

/// The verdict as `starcal-cli calibrate` and `replay` compute it (link inputs, plan duration).
Verdict verdictOf(LivePipeline& p, const RunResult& r) {
  VerdictOptions vo;
  vo.sigma0 = p.sigma0();
  addLinkVerdictInputs(vo, p.session().linkJson());
  vo.planDuration = p.duration();
  return computeVerdict(r, vo);
}

/// The outcome of a finished pipeline, judged as `starcal-cli calibrate` and `replay` judge it.
Outcome outcomeOf(LivePipeline& p) {
  Outcome out;
  out.r = p.result(false);
  out.e = p.feeder().engine().estimate();
  out.v = verdictOf(p, out.r);
  out.c = p.session().counters();
  out.alignMethod = out.r.alignment ? out.r.alignment->method : "";
  return out;
}

Outcome runChunks(const Scenario& rx, const std::vector<std::vector<std::uint8_t>>& chunks) {
  LivePipeline p(LivePipeline::header(rx, LivePipeline::optionsFor(rx), "test"));
  std::int64_t rxNs = 0;
  for (const auto& c : chunks) p.apply(RecordKind::Stream, rxNs += 1'000'000, c.data(), c.size());
  p.finish();
  return outcomeOf(p);
}

/// Imports the logs for receiver rx and calibrates them as `starcal-cli calibrate` does.
Outcome calibrateLogs(const Scenario& rx, const ImportOptions& io) {
  ImportedSession imp = importLogs(io, rx);
  LivePipeline p(imp.header);
  for (const Record& rec : imp.records) p.apply(rec);
  p.finish();
  return outcomeOf(p);
}

QString reasonsText(const Verdict& v) {
  QString why;
  for (const auto& r : v.reasons)
    if (r.severity != VerdictReason::Severity::Info) why += QString::fromStdString(r.code + ": " + r.message + "; ");
  return why;
}

const char* starVectorsName(StarVectors v) {
  return v == StarVectors::Observed ? "observed" : v == StarVectors::Astrometric ? "astrometric" : "geometric";
}

/// Normalised squared errors of alpha, eps, nabla (the calibrated states).
std::vector<double> nes(const RunResult& r) {
  std::vector<double> v;
  for (int i = kEps; i < kNumStates; ++i) {
    const double z = (r.finalEst[i] - r.finalTruth[i]) / r.finalSigma[i];
    v.push_back(z * z);
  }
  return v;
}

}  // namespace

class TstAttitudeOutput : public QObject {
  Q_OBJECT
 private slots:
  void attitudeModeCalibratesAndReplaysBitForBit() {
    const Scenario sc = threeStars();
    SimDeviceOptions o;
    o.starOutput = StarOutput::Attitude;
    QTemporaryDir dir;
    const std::string path = dir.filePath("att.scr").toStdString();
    const Outcome a = run(sc, sc, 9, o, path);
    for (const auto& r : a.v.reasons) qInfo("%s: %s", r.code.c_str(), r.message.c_str());
    QCOMPARE(a.v.status, Verdict::Status::Pass);
    QCOMPARE(a.alignMethod, std::string("stars"));  // from the attitude frames' pseudo-stars
    QVERIFY(a.c.attitude_frames >= 999);
    QCOMPARE(a.c.star_frames, std::uint64_t(0));
    QCOMPARE(a.c.star_frames_used, a.c.attitude_frames);
    QCOMPARE(a.c.attitude_invalid + a.c.attitude_no_reference, std::uint64_t(0));
    QVERIFY(a.r.counters.attitudesUsed > 900);
    for (int i = kEps; i < kNumStates; ++i) {
      const double err = std::abs(a.r.finalEst[i] - a.r.finalTruth[i]);
      QVERIFY2(
          err <= 3.0 * a.r.finalSigma[i],
          qPrintable(
              QString("%1: error %2 sigma %3").arg(i).arg(err * stateScale(i)).arg(a.r.finalSigma[i] * stateScale(i))));
    }
    // Replay of the recording: the same numbers bit for bit.
    RecordingReader rr(path);
    LivePipeline q(rr.header());
    Record rec;
    while (rr.next(rec)) q.apply(rec);
    q.finish();
    const RunResult b = q.result(false);
    QVERIFY(b.finalEst == a.r.finalEst);
    QVERIFY(b.finalSigma == a.r.finalSigma);
    QCOMPARE(q.feeder().engine().estimate().timeOffset, a.e.timeOffset);
  }

  void attitudeModeNeesAndSigmaAgainstVectorMode() {
    // Same device seeds, same geometry (3 synthetic stars per frame): star vectors vs the
    // attitude the tracker solves from them. NEES of the calibrated states over the runs.
    const Scenario sc = threeStars();
    const int n = mcRuns(6);
    SimDeviceOptions vec, att;
    att.starOutput = StarOutput::Attitude;
    double neesAtt = 0, neesVec = 0;
    StateVec sigAtt = StateVec::Zero(), sigVec = StateVec::Zero();
    std::vector<double> perState(kNumStates - kEps, 0.0);
    for (int k = 0; k < n; ++k) {
      const Outcome a = run(sc, sc, 100 + k, att), v = run(sc, sc, 100 + k, vec);
      const auto na = nes(a.r), nv = nes(v.r);
      for (std::size_t i = 0; i < na.size(); ++i) {
        neesAtt += na[i];
        neesVec += nv[i];
        perState[i] += na[i];
      }
      sigAtt += a.r.finalSigma;
      sigVec += v.r.finalSigma;
    }
    const double m = static_cast<double>(n * (kNumStates - kEps));
    neesAtt /= m;
    neesVec /= m;
    QString per;
    for (std::size_t i = 0; i < perState.size(); ++i)
      per += QString("%1 %2; ").arg(QString::fromUtf8(kStateNames[kEps + i].data())).arg(perState[i] / n, 0, 'f', 2);
    qInfo("runs %d: NEES per state (attitude mode) %s", n, qPrintable(per));
    qInfo("mean NEES of eps, nabla, alpha: attitude %.3f, vectors %.3f", neesAtt, neesVec);
    for (int i = kAlpha; i < kNumStates; ++i)
      qInfo("%s mean sigma: attitude %.3f\", vectors %.3f\" (ratio %.3f)", kStateNames[i].data(),
            sigAtt[i] / n / units::kArcsec, sigVec[i] / n / units::kArcsec, sigAtt[i] / sigVec[i]);
    QVERIFY2(neesAtt > 0.5 && neesAtt < 1.6, qPrintable(QString::number(neesAtt)));
    QVERIFY2(neesVec > 0.5 && neesVec < 1.6, qPrintable(QString::number(neesVec)));
    // Full covariance: the attitude carries the frame's information; alpha sigma within 10 %.
    for (int i = kAlpha; i < kNumStates; ++i) QVERIFY(std::abs(sigAtt[i] / sigVec[i] - 1.0) < 0.1);
  }

  void timeOffsetEstimatedWithinOneMillisecond() {
    // A 20 ms offset (star time of validity 20 ms late on the IMU clock); the receiver's
    // time-offset state switched on (filter.time_offset_state, off by default for now). Over a few
    // device seeds: within 1 ms, honest sigma.
    Scenario sc = Scenario::fromJson(Scenario::preset("paper-group1").toJson(), "scenario");
    sc.filter.timeOffsetState = true;
    const int n = mcRuns(3);
    SimDeviceOptions o;
    const double truth =
        std::getenv("STARCAL_OFFSET_MS") ? std::strtod(std::getenv("STARCAL_OFFSET_MS"), nullptr) * 1e-3 : 0.020;
    o.starTimeOffset = truth;
    double nees = 0;
    const int seed0 =
        std::getenv("STARCAL_SEED0") ? static_cast<int>(std::strtol(std::getenv("STARCAL_SEED0"), nullptr, 10)) : 200;
    for (int k = 0; k < n; ++k) {
      const Outcome a = run(sc, sc, seed0 + k, o);
      QVERIFY(a.e.hasTimeOffset);
      const double err = a.e.timeOffset - truth;
      qInfo("seed %d: offset %.4f ms, sigma %.4f ms; alpha error (%.2f %.2f %.2f)\" sigma (%.2f %.2f %.2f)\"",
            seed0 + k, a.e.timeOffset * 1e3, a.e.timeOffsetSigma * 1e3,
            (a.r.finalEst[12] - a.r.finalTruth[12]) / units::kArcsec,
            (a.r.finalEst[13] - a.r.finalTruth[13]) / units::kArcsec,
            (a.r.finalEst[14] - a.r.finalTruth[14]) / units::kArcsec, a.r.finalSigma[12] / units::kArcsec,
            a.r.finalSigma[13] / units::kArcsec, a.r.finalSigma[14] / units::kArcsec);
      QVERIFY2(std::abs(err) < 1e-3, qPrintable(QString::number(err * 1e3)));
      QVERIFY2(a.e.timeOffsetSigma < 1e-3, qPrintable(QString::number(a.e.timeOffsetSigma * 1e3)));
      QVERIFY2(std::abs(err) < 3.5 * a.e.timeOffsetSigma,
               qPrintable(QString("%1 ms vs sigma %2 ms").arg(err * 1e3).arg(a.e.timeOffsetSigma * 1e3)));
      QString why;
      for (const auto& r : a.v.reasons)
        if (r.severity != VerdictReason::Severity::Info)
          why += QString::fromStdString(r.code + ": " + r.message + "; ");
      QVERIFY2(a.v.status == Verdict::Status::Pass, qPrintable(why));
      nees += err * err / (a.e.timeOffsetSigma * a.e.timeOffsetSigma);
    }
    qInfo("time offset NEES over %d runs: %.3f", n, nees / n);
  }

  void timeOffsetWithoutTheStateBiasesAlpha() {
    // Offsets from 3 to 50 ms with the state switched off (filter.time_offset_state false) and
    // on, same device seed; without the state also with the gate off. Without the state the
    // 15-state path applies a frame at the IMU sample nearest its stamp, so an offset below half
    // a sample (5 ms) is rounded away, and every star seen during the turns is w x (the offset
    // rounded to samples) off: 15 deg/s x 10 ms = 540". The gate rejects those (the turns'
    // information is lost); with the gate off they bias alpha.
    const Scenario dev = Scenario::fromJson(Scenario::preset("paper-group1").toJson(), "scenario");
    Scenario rx = dev;
    rx.filter.timeOffsetState = false;
    Scenario rxOn = dev;
    rxOn.filter.timeOffsetState = true;
    Scenario rxNoGate = rx;
    rxNoGate.filter.gateChi2 = 0.0;
    for (double ms : {3.0, 10.0, 20.0, 50.0}) {
      SimDeviceOptions o;
      o.starTimeOffset = ms * 1e-3;
      const Outcome off = run(rx, dev, 200, o);
      const Outcome on = run(rxOn, dev, 200, o);
      const Outcome ng = run(rxNoGate, dev, 200, o);
      QVERIFY(!off.e.hasTimeOffset);
      QString line = QString("offset %1 ms: ").arg(ms);
      double worstOn = 0;
      for (int i = kAlpha; i < kNumStates; ++i) {
        const double eo = off.r.finalEst[i] - off.r.finalTruth[i], en = on.r.finalEst[i] - on.r.finalTruth[i];
        const double eg = ng.r.finalEst[i] - ng.r.finalTruth[i];
        line += QString("%1 off %2\" (%3 s, sigma %4\") on %5\" (%6 s, sigma %7\") no gate %8\" (%9 s); ")
                    .arg(QString::fromUtf8(kStateNames[i].data()))
                    .arg(eo / units::kArcsec, 0, 'f', 2)
                    .arg(eo / off.r.finalSigma[i], 0, 'f', 1)
                    .arg(off.r.finalSigma[i] / units::kArcsec, 0, 'f', 2)
                    .arg(en / units::kArcsec, 0, 'f', 2)
                    .arg(en / on.r.finalSigma[i], 0, 'f', 1)
                    .arg(on.r.finalSigma[i] / units::kArcsec, 0, 'f', 2)
                    .arg(eg / units::kArcsec, 0, 'f', 1)
                    .arg(eg / ng.r.finalSigma[i], 0, 'f', 1);
        worstOn = std::max(worstOn, std::abs(en) / on.r.finalSigma[i]);
      }
      line += QString("rejected off %1 on %2; verdict off %3; dt estimate %4 +- %5 ms")
                  .arg(off.r.counters.starsRejected)
                  .arg(on.r.counters.starsRejected)
                  .arg(int(off.v.status))
                  .arg(on.e.timeOffset * 1e3, 0, 'f', 4)
                  .arg(on.e.timeOffsetSigma * 1e3, 0, 'f', 4);
      qInfo("%s", qPrintable(line));
      QVERIFY2(worstOn < 3.5, qPrintable(line));
      QVERIFY2(std::abs(on.e.timeOffset - ms * 1e-3) < 3.5 * on.e.timeOffsetSigma, qPrintable(line));
      if (ms >= 10.0) QVERIFY2(off.r.counters.starsRejected >= 6, qPrintable(line));  // the turn's stars are gated
    }
  }

  /// Issue 22, item 1: an attitude-output tracker that keeps the aberration (its star vectors
  /// hold it, device star_vectors "observed", and it solves against catalogue places), sky-wide,
  /// sent live and written as an attitude log. The receiver with each star_vectors setting: PASS
  /// within 3 sigma where the setting matches the tracker, FAIL where it does not.
  void attitudeTrackerKeepingAberration() {
    Scenario dev = Scenario::fromJson(Scenario::preset("sky-wide").toJson(), "scenario");
    dev.starVectors = StarVectors::Observed;
    SimDeviceOptions o;
    o.starOutput = StarOutput::Attitude;
    RunTruth truth;
    const auto chunks = deviceChunks(dev, 31, o, &truth);
    QTemporaryDir dir;
    const ImportOptions io = writeLogs(chunks, dir);
    for (StarVectors sv : {StarVectors::Observed, StarVectors::Astrometric, StarVectors::Geometric}) {
      Scenario rx = dev;
      rx.starVectors = sv;
      for (const bool fromLog : {false, true}) {
        const Outcome a = fromLog ? calibrateLogs(rx, io) : runChunks(rx, chunks);
        QString line = QString("%1, receiver %2: verdict %3, attitudes used %4 rejected %5; ")
                           .arg(fromLog ? "attitude log" : "live stream")
                           .arg(starVectorsName(sv))
                           .arg(verdictStatusName(a.v.status))
                           .arg(a.r.counters.attitudesUsed)
                           .arg(a.r.counters.attitudesRejected);
        double worst = 0;
        for (int i = kEps; i < kNumStates; ++i) {
          const double t = i < kNabla   ? truth.gyroBias[i - kEps]
                           : i < kAlpha ? truth.accelBias[i - kNabla]
                                        : truth.installation[i - kAlpha];
          const double z = (a.r.finalEst[i] - t) / a.r.finalSigma[i];
          worst = std::max(worst, std::abs(z));
          if (i >= kAlpha)
            line += QString("%1 %2\" (%3 sigma) ")
                        .arg(QString::fromUtf8(kStateNames[i].data()))
                        .arg((a.r.finalEst[i] - t) / units::kArcsec, 0, 'f', 2)
                        .arg(z, 0, 'f', 1);
        }
        line += QString("worst %1 sigma; %2").arg(worst, 0, 'f', 2).arg(reasonsText(a.v));
        qInfo("%s", qPrintable(line));
        QVERIFY2(a.r.counters.attitudesUsed > 500, qPrintable(line));
        if (sv == StarVectors::Observed) {
          QVERIFY2(a.v.status == Verdict::Status::Pass, qPrintable(line));
          QVERIFY2(worst <= 3.0, qPrintable(line));
        } else {
          QVERIFY2(a.v.status == Verdict::Status::Fail, qPrintable(line));
        }
      }
    }
  }

  /// Issue 22, item 2: the time-offset column is the body's inertial rate at the exposure. Against
  /// the truth (finite differences of the true inertial attitude): in a hold the last sample's rate,
  /// which the column took before, is off by its gyro noise, 20 % of the Earth rate on
  /// paper-group1; the rate now is the Earth's through the computed attitude. In the turn both are
  /// the turn rate. With a noise-free IMU the column is the derivative of the delay rotation
  /// (finite differences of delayRotation), in the hold and in the turn.
  void timeOffsetColumnIsTheRateAtTheExposure() {
    for (const bool noisy : {true, false}) {
      Scenario sc = Scenario::fromJson(Scenario::preset("paper-group1").toJson(), "scenario");
      if (!noisy) {
        sc.imu.arw = sc.imu.vrw = Vec3::Zero();
        sc.imu.gyroBias = Vec3::Zero();
      }
      Simulator sim(sc, 5);
      EngineConfig cfg = sim.engineConfig();
      cfg.timeOffset.enabled = true;
      CalibrationEngine eng(cfg);
      auto trueCim = [&](double t) { return Mat3(sim.C_n_i(t).transpose() * sim.trajectory().attitude(t)); };
      const double wie = wgs84::kWie;
      double worstOldHold = 0, worstNewHold = 0, worstOldTurn = 0, worstNewTurn = 0, worstFd = 0;
      ImuSample s;
      while (sim.next(s)) {
        eng.addImu(s);
        const bool probe = std::abs(s.t - std::round(s.t * 4) / 4) < 1e-9 && s.t > 2.0 &&
                           ((s.t > 290 && s.t < 310) || (s.t > 100 && s.t < 104));
        if (!probe) continue;
        const Vec3 oldRate = s.dtheta / s.dt - eng.gyroBias();
        for (double d : {0.0, 0.004, 0.05}) {
          const double te = s.t - d, h = 1e-4;
          // The exposure inside the heading turn (300-306 s) or in a hold, away from the rate steps.
          const bool turn = te > 300.06 && te < 305.94, hold = te < 299.94 || te > 306.06;
          const Vec3 truth = dcmToRotvec(trueCim(te - h).transpose() * trueCim(te + h)) / (2 * h);
          const Vec3 now = eng.exposureRate(d);
          const double scale = turn ? truth.norm() : wie;
          const double eOld = (oldRate - truth).norm() / scale, eNew = (now - truth).norm() / scale;
          if (turn) {
            worstOldTurn = std::max(worstOldTurn, eOld);
            worstNewTurn = std::max(worstNewTurn, eNew);
          } else if (hold) {
            worstOldHold = std::max(worstOldHold, eOld);
            worstNewHold = std::max(worstNewHold, eNew);
          }
          if (!noisy && d > 0.0) {
            // The column against the derivative of the prediction: d/dd Rot(d) v = w(t - d) x Rot(d) v.
            const Vec3 v(0.3, -0.5, 0.81);
            const Vec3 fd = (eng.delayRotation(d + h) * v - eng.delayRotation(d - h) * v) / (2 * h);
            const Vec3 col = now.cross(eng.delayRotation(d) * v);
            worstFd = std::max(worstFd, (fd - col).norm() / std::max(col.norm(), wie));
          }
        }
        if (s.t > 310) break;
      }
      qInfo(
          "%s IMU: rate error / Earth rate in the hold: last sample %.4f, at the exposure %.2e; / turn rate in "
          "the turn: %.2e, %.2e; column against finite differences of the delay rotation %.2e",
          noisy ? "noisy" : "noise-free", worstOldHold, worstNewHold, worstOldTurn, worstNewTurn, worstFd);
      QVERIFY(worstNewHold < 0.01);
      QVERIFY(worstNewTurn < 1e-3);
      if (noisy) QVERIFY2(worstOldHold > 0.1, "the old column's noise is what the test is about");
      if (!noisy) QVERIFY2(worstFd < 1e-6, qPrintable(QString::number(worstFd)));
    }
  }

  /// Issue 22, item 2: NEES of the time offset with stars in the turns and without (the tracker
  /// loses its stars above 1 deg/s), the true offset drawn from the state's prior N(0, 50 ms) per
  /// run (without turn stars only the frames stamped inside a turn, or whose exposure the offset
  /// moves into one, tell the offset; the rest keep the prior, and only a truth drawn from it tests
  /// that). 200 runs (STARCAL_MC_RUNS=200, ctest tst_time_offset_nees, label slow) must give
  /// 0.6-1.4; the default 20 catch an overconfident state (before the fix: sigma 4 ms, errors 5
  /// times that).
  void timeOffsetNees() {
    const Scenario sc = [] {
      Scenario s = Scenario::fromJson(Scenario::preset("paper-group1").toJson(), "scenario");
      s.filter.timeOffsetState = true;
      return s;
    }();
    const int n = mcRuns(20);
    for (const bool turnStars : {true, false}) {
      Rng draw(2200 + (turnStars ? 0 : 1));
      double nees = 0, mean = 0, sig = 0, worst = 0;
      int passes = 0;
      for (int k = 0; k < n; ++k) {
        SimDeviceOptions o;
        if (!turnStars) o.starMaxRate = 1.0 * units::kDeg;
        o.starTimeOffset = sc.filter.timeOffsetSigma * draw.normal();
        const Outcome a = run(sc, sc, 500 + k, o);
        const double err = a.e.timeOffset - o.starTimeOffset, z = err / a.e.timeOffsetSigma;
        nees += z * z;
        mean += err;
        sig += a.e.timeOffsetSigma;
        worst = std::max(worst, std::abs(z));
        passes += a.v.status == Verdict::Status::Pass;
        if (n <= 10 || std::abs(z) > 3.0 || a.v.status != Verdict::Status::Pass)
          qInfo("  seed %d: truth %+.3f ms, estimate %+.3f +- %.3f ms; stars used %llu rejected %llu, frames %llu (%s)",
                500 + k, o.starTimeOffset * 1e3, a.e.timeOffset * 1e3, a.e.timeOffsetSigma * 1e3,
                static_cast<unsigned long long>(a.r.counters.starsUsed),
                static_cast<unsigned long long>(a.r.counters.starsRejected),
                static_cast<unsigned long long>(a.c.star_frames), qPrintable(reasonsText(a.v)));
        if (std::getenv("STARCAL_DEBUG_SEARCH") && a.r.timeOffset)
          for (const TimeOffsetFinding& f : a.r.timeOffset->findings)
            qInfo(
                "    search at %.1f: turn %.1f-%.1f frames %d pairs %d best %+.3f +- %.3f ms held %+.3f +- %.3f chi2 "
                "%.1f "
                "(J %.1f) %s%s",
                f.t, f.turnStart, f.turnEnd, f.frames, f.pairs, f.best * 1e3, f.sigma * 1e3, f.held * 1e3,
                f.heldSigma * 1e3, f.chi2, f.chi2Best, f.excluded ? "excluded " : "", f.reset ? "reset" : "");
      }
      nees /= n;
      qInfo(
          "time offset, %s stars in the turns, %d runs: NEES %.3f, mean error %.4f ms, mean sigma %.4f ms, worst "
          "%.2f sigma, %d PASS",
          turnStars ? "with" : "without", n, nees, mean / n * 1e3, sig / n * 1e3, worst, passes);
      if (n >= 100) {
        QVERIFY2(nees > 0.6 && nees < 1.4, qPrintable(QString::number(nees)));
      } else {
        QVERIFY2(nees < 2.5, qPrintable(QString::number(nees)));  // chi-square(20) / 20: 99.9 % below 2.27
      }
    }
  }

  /// Issue 22, item 2: star times 500 ms late, ten times the state's prior: the search after the
  /// first turn finds it, the state restarts there, and the run ends within 3 sigma (a warning says
  /// so). 1.5 s late, beyond the range searched: FAIL naming it.
  void timeOffsetBeyondThePrior() {
    Scenario sc = Scenario::fromJson(Scenario::preset("paper-group1").toJson(), "scenario");
    sc.filter.timeOffsetState = true;
    for (const double late : {0.5, 1.5}) {
      SimDeviceOptions o;
      o.starTimeOffset = late;
      const Outcome a = run(sc, sc, 77, o);
      QString line = QString("%1 ms late: estimate %2 +- %3 ms, verdict %4; ")
                         .arg(late * 1e3)
                         .arg(a.e.timeOffset * 1e3, 0, 'f', 3)
                         .arg(a.e.timeOffsetSigma * 1e3, 0, 'f', 3)
                         .arg(verdictStatusName(a.v.status));
      double worst = 0;
      for (int i = kEps; i < kNumStates; ++i)
        worst = std::max(worst, std::abs(a.r.finalEst[i] - a.r.finalTruth[i]) / a.r.finalSigma[i]);
      line += QString("worst calibrated state %1 sigma; rejected %2 of %3; %4")
                  .arg(worst, 0, 'f', 2)
                  .arg(a.r.counters.starsRejected)
                  .arg(a.r.counters.starsRejected + a.r.counters.starsUsed)
                  .arg(reasonsText(a.v));
      qInfo("%s", qPrintable(line));
      const VerdictReason* why = nullptr;
      for (const auto& r : a.v.reasons)
        if (r.code == "time_offset_beyond_prior") why = &r;
      QVERIFY2(why, qPrintable(line));
      if (late < 1.0) {
        QVERIFY2(std::abs(a.e.timeOffset - late) < 3.0 * a.e.timeOffsetSigma, qPrintable(line));
        QVERIFY2(worst <= 3.0, qPrintable(line));
        QVERIFY2(a.v.status == Verdict::Status::Pass, qPrintable(line));
        QCOMPARE(why->severity, VerdictReason::Severity::Warning);
      } else {
        QVERIFY2(a.v.status == Verdict::Status::Fail, qPrintable(line));
        QCOMPARE(why->severity, VerdictReason::Severity::Fail);
      }
    }
  }
};

QTEST_APPLESS_MAIN(TstAttitudeOutput)
#include "tst_attitude_output.moc"
