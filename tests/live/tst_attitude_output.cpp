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
  return e ? std::max(1, std::atoi(e)) : dflt;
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
    const double truth = std::getenv("STARCAL_OFFSET_MS") ? std::atof(std::getenv("STARCAL_OFFSET_MS")) * 1e-3 : 0.020;
    o.starTimeOffset = truth;
    double nees = 0;
    const int seed0 = std::getenv("STARCAL_SEED0") ? std::atoi(std::getenv("STARCAL_SEED0")) : 200;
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
};

QTEST_APPLESS_MAIN(TstAttitudeOutput)
#include "tst_attitude_output.moc"
