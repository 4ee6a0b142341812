// SPDX-License-Identifier: GPL-3.0-or-later
// The IMU's noise from its own data (issue 25, core/noise): the streamed overlapping Allan
// variance against the direct computation, the confidence intervals' coverage, the five-term
// fit and its "not seen" rule, the simulator's bias instability and rate random walk, the
// warnings of a log that is not static or has gaps, and the log and recording front ends.
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>

#include <nlohmann/json.hpp>

#include "error.h"
#include "link/link_codec.h"
#include "logs/log_reader.h"
#include "noise/allan.h"
#include "noise/imu_noise.h"
#include "noise/noise_fit.h"
#include "pipeline/simulation_run.h"
#include "random.h"
#include "receiver/recording.h"
#include "scenario.h"
#include "simulator.h"
#include "units.h"
#include "verdict.h"

using namespace starcal;
using namespace starcal::noise;
using namespace starcal::units;

namespace {

/// Increments of one channel: white noise N (per sqrt(s)), a rate random walk K (per s sqrt(s)),
/// a constant rate b, over n samples of tau0.
std::vector<double> channel(std::size_t n, double tau0, double N, double K, double b, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<double> v(n);
  double rate = b;
  for (std::size_t i = 0; i < n; ++i) {
    if (K > 0) rate += K * std::sqrt(tau0) * rng.normal();
    v[i] = rate * tau0 + N * std::sqrt(tau0) * rng.normal();
  }
  return v;
}

/// A static 1-hold scenario of the given length and rate, with no stars to speak of.
Scenario staticScenario(double seconds, double rateHz) {
  return staticLogScenario(Scenario::preset("paper-group1"), seconds, rateHz);
}

/// One channel streamed and fitted.
ChannelCurve fitChannel(const std::vector<double>& v, double tau0) {
  const std::vector<std::int64_t> ms = tauGrid(static_cast<std::int64_t>(v.size() / 10));
  AllanAccumulator acc(1, ms, {v[0]});
  for (double x : v) acc.add(&x);
  acc.flush();
  std::vector<double> av;
  std::vector<std::uint64_t> terms;
  for (std::size_t j = 0; j < ms.size(); ++j) {
    av.push_back(acc.avar(j, 0, tau0));
    terms.push_back(acc.terms(j));
  }
  return fitCurve(ms, av, terms, acc.pieceLengths(), tau0);
}

/// Every sample of the simulator into the analyzer.
NoiseReport analyzeSimulated(const Scenario& sc, std::uint64_t seed, const NoiseOptions& no = {}) {
  Simulator sim(sc, seed);
  NoiseAnalyzer an(static_cast<std::uint64_t>(sim.sampleCount()), false, no);
  ImuSample s;
  while (sim.next(s)) an.add(std::llround(s.t * 1e9), s.dtheta, s.dvel);
  return an.finish();
}

const TermFit& term(const NoiseReport& r, int c, Term t) { return r.channels[c].curve.fit.terms[static_cast<int>(t)]; }

bool hasWarning(const NoiseReport& r, const std::string& code) {
  for (const NoiseWarning& w : r.warnings)
    if (w.code == code) return true;
  return false;
}

}  // namespace

class TestNoise : public QObject {
  Q_OBJECT
 private slots:
  void tauGridTenPerDecade();
  void allanMatchesDirect();
  void allanPiecesMatchDirect();
  void intervalsCoverTheTruth();
  void fitRecoversWhiteAndRandomWalk();
  void fitNotSeenRule();
  void simulatedBiasInstabilityIsFlat();
  void colouredNoiseOffByDefault();
  void warningsOfABadLog();
  void logFrontEndAndAxisMap();
  void recordingFrontEnd();
  void writeScenario();
  void verdictNamesTheNoiseTerm();
};

void TestNoise::tauGridTenPerDecade() {
  const std::vector<std::int64_t> g = tauGrid(1000);
  QCOMPARE(g.front(), std::int64_t(1));
  QCOMPARE(g.back(), std::int64_t(1000));
  // Strictly increasing, about 10 per decade once the integers no longer collide.
  for (std::size_t i = 1; i < g.size(); ++i) QVERIFY(g[i] > g[i - 1]);
  int inLastDecade = 0;
  for (std::int64_t m : g) inLastDecade += m > 100 && m <= 1000;
  QCOMPARE(inLastDecade, 10);
  QVERIFY(tauGrid(0).empty());
}

void TestNoise::allanMatchesDirect() {
  // A short log of six channels with white noise, a random walk of the rate and a large constant
  // rate (Earth rate and gravity: the offset keeps the cumulative sums small), streamed in
  // chunks, against the textbook averages in long double: 1e-9 relative (issue 25).
  const std::size_t n = 3000;
  const double tau0 = 0.01;
  std::vector<std::vector<double>> ch;
  for (int c = 0; c < 6; ++c)
    ch.push_back(channel(n, tau0, 1e-5 * (c + 1), 1e-6 * c, c < 3 ? 7e-5 : 9.8, 100 + static_cast<std::uint64_t>(c)));
  const std::vector<std::int64_t> ms = tauGrid(static_cast<std::int64_t>(n / 10));
  std::vector<double> off;
  for (int c = 0; c < 6; ++c) off.push_back(ch[c][0]);
  AllanAccumulator acc(6, ms, off);
  for (std::size_t i = 0; i < n; ++i) {
    double v[6];
    for (int c = 0; c < 6; ++c) v[c] = ch[c][i];
    acc.add(v);
  }
  acc.flush();
  double worst = 0.0;
  for (int c = 0; c < 6; ++c) {
    const std::vector<double> direct = directAvar(ch[c], ms, tau0);
    for (std::size_t j = 0; j < ms.size(); ++j) {
      QCOMPARE(acc.terms(j), static_cast<std::uint64_t>(n + 1 - 2 * static_cast<std::size_t>(ms[j])));
      worst = std::max(worst, std::abs(acc.avar(j, c, tau0) / direct[j] - 1.0));
    }
  }
  qInfo("streamed against direct: %zu taus x 6 channels, worst relative difference %.3g", ms.size(), worst);
  QVERIFY2(worst < 1e-9, qPrintable(QString::number(worst)));
}

void TestNoise::allanPiecesMatchDirect() {
  // A break (a gap) splits the log: no difference spans it, and the sums are those of the two
  // pieces computed apart.
  const double tau0 = 0.005;
  const std::vector<double> a = channel(1500, tau0, 2e-5, 1e-6, 1e-4, 7), b = channel(900, tau0, 2e-5, 1e-6, 1e-4, 8);
  const std::vector<std::int64_t> ms = tauGrid(200);
  AllanAccumulator acc(1, ms, {a[0]});
  for (double x : a) acc.add(&x);
  acc.breakSeries();
  for (double x : b) acc.add(&x);
  acc.flush();
  QCOMPARE(acc.pieces(), std::uint64_t(2));
  const std::vector<double> da = directAvar(a, ms, tau0), db = directAvar(b, ms, tau0);
  for (std::size_t j = 0; j < ms.size(); ++j) {
    const double na = static_cast<double>(a.size() + 1 - 2 * static_cast<std::size_t>(ms[j]));
    const double nb = std::max(0.0, static_cast<double>(b.size() + 1) - 2.0 * static_cast<double>(ms[j]));
    QCOMPARE(static_cast<double>(acc.terms(j)), na + nb);
    const double pooled = (da[j] * na + (nb > 0 ? db[j] * nb : 0.0)) / (na + nb);
    QVERIFY2(std::abs(acc.avar(j, 0, tau0) / pooled - 1.0) < 1e-9, qPrintable(QString::number(ms[j])));
  }
}

void TestNoise::intervalsCoverTheTruth() {
  // The 68.3 % interval of each point holds the true Allan deviation in about 68 % of
  // realizations (white noise: true ADEV = N / sqrt(tau)); the IEEE 952 cluster count would give
  // wider intervals (docs/results.md has both coverages).
  const int runs = 300;
  const std::size_t n = 4000;
  const double tau0 = 0.01, N = 1e-4;
  const std::vector<std::int64_t> ms = {1, 10, 100, 400};
  std::vector<int> inside(ms.size(), 0), insideIeee(ms.size(), 0);
  for (int k = 0; k < runs; ++k) {
    const std::vector<double> v = channel(n, tau0, N, 0, 0, 1000 + static_cast<std::uint64_t>(k));
    AllanAccumulator acc(1, ms, {0.0});
    for (double x : v) acc.add(&x);
    acc.flush();
    for (std::size_t j = 0; j < ms.size(); ++j) {
      const double s2 = acc.avar(j, 0, tau0), truth = N * N / (static_cast<double>(ms[j]) * tau0);
      const auto iv =
          varianceInterval(s2, overlappingEdf(NoiseType::White, static_cast<double>(n + 1), ms[j]), 0.682689);
      inside[j] += truth >= iv[0] && truth <= iv[1];
      const auto ie = varianceInterval(s2, ieee952Edf(static_cast<double>(n), ms[j]), 0.682689);
      insideIeee[j] += truth >= ie[0] && truth <= ie[1];
    }
  }
  for (std::size_t j = 0; j < ms.size(); ++j) {
    const double f = static_cast<double>(inside[j]) / runs, fi = static_cast<double>(insideIeee[j]) / runs;
    qInfo("m = %lld: 68.3 %% interval (overlapping edf) holds the truth in %.1f %%, with the IEEE 952 count %.1f %%",
          static_cast<long long>(ms[j]), 100 * f, 100 * fi);
    // 300 runs: the binomial sigma of 68 % is 2.7 %; 4 sigma either way.
    QVERIFY2(f > 0.57 && f < 0.79, qPrintable(QString::number(f)));
  }
}

void TestNoise::fitRecoversWhiteAndRandomWalk() {
  // 400 000 samples at 100 Hz (1.1 h): white noise and a rate random walk, both seen, each within
  // 3 of its sigma and the stated bounds; the terms that are not there are not seen.
  const double tau0 = 0.01, N = 3e-5, K = 4e-6;
  const std::size_t n = 400000;
  const ChannelCurve cc = fitChannel(channel(n, tau0, N, K, 5e-5, 42), tau0);
  const TermFit& w = cc.fit.terms[static_cast<int>(Term::White)];
  const TermFit& k = cc.fit.terms[static_cast<int>(Term::RateRandomWalk)];
  qInfo("white %.4g +- %.2g (true %.4g), rrw %.4g +- %.2g (true %.4g), chi2 %.1f / %d", w.value, w.sigma, N, k.value,
        k.sigma, K, cc.fit.chi2, cc.fit.dof);
  QVERIFY(w.seen && k.seen);
  QVERIFY(std::abs(w.value / N - 1) < 0.03);
  QVERIFY(std::abs(w.value - N) < 3 * w.sigma);
  QVERIFY(std::abs(k.value / K - 1) < 0.25);
  QVERIFY(std::abs(k.value - K) < 3 * k.sigma);
  QVERIFY(!cc.fit.terms[static_cast<int>(Term::Quantization)].seen);
  QVERIFY(!cc.fit.terms[static_cast<int>(Term::RateRamp)].seen);
  QVERIFY(w.tauLo <= tau0 + 1e-12 && w.tauHi < k.tauLo);
  // Every point carries its interval.
  for (const AllanPoint& p : cc.points) QVERIFY(p.lo < p.adev && p.adev < p.hi && p.edf > 0);
}

void TestNoise::fitNotSeenRule() {
  // Pure white noise: only the white term is seen. The others are "not seen", with a bound the
  // curve allows (never a number taken from noise), and a bias instability far below that bound
  // would indeed not have shown.
  const double tau0 = 0.01, N = 1e-4;
  const std::size_t n = 100000;
  const ChannelCurve cc = fitChannel(channel(n, tau0, N, 0, 0, 5), tau0);
  for (const TermFit& t : cc.fit.terms) {
    if (t.term == Term::White) {
      QVERIFY(t.seen);
      continue;
    }
    QVERIFY2(!t.seen, termKey(t.term));
    QVERIFY(!t.why.empty());
    QVERIFY(t.bound > 0);
  }
  // The bias instability bound: at the longest tau the white ADEV is N / sqrt(tau_max); a floor
  // must lie below about that (its 95 % upper end), divided by 0.664.
  const double tauMax = cc.points.back().tau;
  const double bi = cc.fit.terms[static_cast<int>(Term::BiasInstability)].bound;
  QVERIFY(bi > 0.5 * N / std::sqrt(tauMax) / 0.664 && bi < 3.0 * N / std::sqrt(tauMax) / 0.664);
}

void TestNoise::simulatedBiasInstabilityIsFlat() {
  // The simulator's bias instability alone (correlation times 0.2 to 200 s): the Allan deviation is
  // flat at 0.664 B within 10 % between 20 tauMin and tauMax / 5 (the Gauss-Markov sum is flicker
  // noise only there). Its rate random walk alone follows K sqrt(tau / 3).
  Scenario sc = staticScenario(4000.0, 20.0);
  sc.imu.arw.setZero();
  sc.imu.vrw.setZero();
  sc.imu.gyroBiasInstability = Vec3(1.0, 2.0, 3.0) * kDegPerHour;
  sc.imu.accelRrw = Vec3::Constant(100.0 * kMicroG / 60.0);  // 100 ug/sqrt(h)
  sc.imu.biasInstabilityTauMin = 0.2;
  sc.imu.biasInstabilityTauMax = 200.0;
  const NoiseReport r = analyzeSimulated(sc, 3);
  for (int c = 0; c < 3; ++c) {
    const double B = sc.imu.gyroBiasInstability[c];
    int points = 0;
    for (const AllanPoint& p : r.channels[c].curve.points)
      if (p.tau >= 4.0 && p.tau <= 40.0) {
        ++points;
        QVERIFY2(std::abs(p.adev / (0.664 * B) - 1.0) < 0.10,
                 qPrintable(QString("%1 at %2 s: %3").arg(c).arg(p.tau).arg(p.adev / (0.664 * B))));
      }
    QVERIFY(points >= 10);
  }
  for (int c = 3; c < 6; ++c) {
    const TermFit& k = term(r, c, Term::RateRandomWalk);
    qInfo("accel %d: rrw %.4g ug/sqrt(h) (simulated 100)", c - 3, k.value * 60.0 / kMicroG);
    QVERIFY(k.seen && std::abs(k.value / sc.imu.accelRrw[c - 3] - 1.0) < 0.25);
  }
  // With white noise below it and correlation times beyond the log, as in a real IMU's log: the
  // fit finds the bias instability within 25 %.
  sc.imu.arw = Vec3::Constant(0.03 * kDegPerSqrtHour);  // meets the floor of 1 deg/h at ~8 s
  sc.imu.biasInstabilityTauMin = 0.5;
  sc.imu.biasInstabilityTauMax = 10000.0;
  const NoiseReport f = analyzeSimulated(sc, 4);
  for (int c = 0; c < 3; ++c) {
    const double B = sc.imu.gyroBiasInstability[c];
    const TermFit& bi = term(f, c, Term::BiasInstability);
    qInfo("gyro %d: bias instability %.4g +- %.2g deg/h (simulated %.4g), range %.3g - %.3g s", c,
          bi.value / kDegPerHour, bi.sigma / kDegPerHour, B / kDegPerHour, bi.tauLo, bi.tauHi);
    QVERIFY(bi.seen && std::abs(bi.value / B - 1.0) < 0.25);
  }
}

void TestNoise::colouredNoiseOffByDefault() {
  // Off by default: the presets draw the same samples as a scenario whose four keys are zero,
  // and their JSON carries none of the keys.
  const Scenario p = Scenario::preset("paper-group1");
  QVERIFY(!p.imu.coloredNoise());
  const std::string j = p.toJson().dump();
  QVERIFY(j.find("bias_instability") == std::string::npos && j.find("rrw") == std::string::npos);
  Scenario q = p;
  q.imu.gyroBiasInstability = Vec3::Zero();
  q.imu.accelRrw = Vec3::Zero();
  Simulator a(p, 9), b(q, 9);
  ImuSample sa, sb;
  for (int i = 0; i < 5000; ++i) {
    QVERIFY(a.next(sa) && b.next(sb));
    QVERIFY(sa.dtheta == sb.dtheta && sa.dvel == sb.dvel);
  }
  // On: the white noise stays as it was (the coloured noise has its own stream), and the
  // truth's bias follows the drift.
  Scenario c = p;
  c.imu.gyroBiasInstability = Vec3::Constant(0.01 * kDegPerHour);
  Simulator s1(p, 9), s2(c, 9);
  for (int i = 0; i < 1000; ++i) {
    s1.next(sa);
    s2.next(sb);
    QVERIFY(sa.dvel == sb.dvel);  // accelerometers: no coloured noise on, the same draws
  }
  QVERIFY(s2.gyroBiasNow() != s2.truth().gyroBias);
  QVERIFY(s1.gyroBiasNow() == s1.truth().gyroBias);
}

void TestNoise::warningsOfABadLog() {
  // A log with a gap, a clock jump back and a turn of 10 deg in the middle: each is named.
  const double tau0 = 0.01;
  const std::size_t n = 120000;
  NoiseAnalyzer an(n, false);
  Rng rng(11);
  std::int64_t t = 0;
  for (std::size_t i = 0; i < n; ++i) {
    t += 10'000'000;
    if (i == 50000) t += 500'000'000;  // 0.5 s of samples missing
    if (i == 80000) t -= 30'000'000;   // the clock steps back 30 ms
    Vec3 w = Vec3::Constant(1e-6) + 1e-6 * Vec3(rng.normal(), rng.normal(), rng.normal());
    if (i >= 100000 && i < 100100) w.z() += 10.0 * kDeg * tau0;  // 10 deg/s for 1 s
    const Vec3 f = Vec3(0, 0, 9.8 * tau0) + 1e-5 * Vec3(rng.normal(), rng.normal(), rng.normal());
    an.add(t, w, f);
  }
  const NoiseReport r = an.finish();
  QVERIFY(hasWarning(r, "gaps"));
  QVERIFY(hasWarning(r, "clock_jumps"));
  QVERIFY(hasWarning(r, "not_static"));
  QCOMPARE(r.gaps, std::uint64_t(1));
  QCOMPARE(r.missingSamples, std::uint64_t(50));
  QCOMPARE(r.clockJumps, std::uint64_t(1));
  QCOMPARE(r.pieces, std::uint64_t(3));
  for (const NoiseWarning& w : r.warnings) qInfo("%s: %s", w.code.c_str(), w.message.c_str());
  // 20 min of white noise only: too short for the bias instability.
  QVERIFY(hasWarning(r, "too_short_bias_instability"));
}

void TestNoise::logFrontEndAndAxisMap() {
  // A KF-GINS file (frd axes, no header) with noise on the device's x gyro only: after the axis
  // map the noise is on m y (m_y = dev_x); the same file given as rates (deg/s) gives the same.
  QTemporaryDir dir;
  const QString path = dir.filePath("imu.txt");
  {
    std::ofstream o(path.toStdString());
    Rng rng(3);
    char b[256];
    for (int i = 1; i <= 20000; ++i) {
      std::snprintf(b, sizeof b, "%.3f %.12e %.12e %.12e %.12e %.12e %.12e\n", i * 0.01, 3e-7 * rng.normal(), 0.0, 0.0,
                    0.0, 0.0, -0.098);
      o << b;
    }
  }
  const NoiseReport r = analyzeImuFile(path.toStdString(), {});
  QCOMPARE(r.format, std::string("kf-gins"));
  QCOMPARE(r.samples, std::uint64_t(20000));
  QVERIFY(std::abs(r.periodS - 0.01) < 1e-12);
  const TermFit& w = term(r, 1, Term::White);
  QVERIFY(w.seen);
  QVERIFY(std::abs(w.value / 3e-6 - 1.0) < 0.05);  // 3e-7 rad per sqrt(0.01 s)
  QVERIFY(!term(r, 0, Term::White).seen);          // no noise on m x: nothing to fit
  // The JSON and the CSV carry every channel and point.
  const nlohmann::json j = noiseJson(r);
  QCOMPARE(j["channels"].size(), std::size_t(6));
  QVERIFY(j["channels"]["gyro_y"]["terms"]["white"]["seen"].get<bool>());
  QVERIFY(!j["channels"]["gyro_y"]["terms"]["bias_instability"]["seen"].get<bool>());
  QVERIFY(noiseCsv(r).find("gyro_y,") != std::string::npos);
  QVERIFY(noiseTable(r).find("not seen") != std::string::npos);
  // A file that is not a log: an error naming it, never a crash.
  const QString bad = dir.filePath("bad.txt");
  {
    std::ofstream o(bad.toStdString());
    o << "t[s] gyro_x[deg/s]\n1 2\n";
  }
  bool threw = false;
  try {
    analyzeImuFile(bad.toStdString(), {});
  } catch (const InputError& e) {
    threw = std::string(e.what()).find("bad.txt") != std::string::npos;
  }
  QVERIFY(threw);
  // Times that never advance: the analysis says so, naming the file.
  const QString still = dir.filePath("still.txt");
  {
    std::ofstream o(still.toStdString());
    o << "t[s] dtheta_x[rad] dtheta_y[rad] dtheta_z[rad] dv_x[m/s] dv_y[m/s] dv_z[m/s]\n";
    for (int i = 0; i < 2500; ++i) o << "1.0 0 0 0 0 0 0.098\n";
  }
  std::string msg;
  try {
    analyzeImuFile(still.toStdString(), {});
  } catch (const InputError& e) {
    msg = e.what();
  }
  QVERIFY2(msg.find("still.txt") != std::string::npos && msg.find("do not advance") != std::string::npos, msg.c_str());
}

void TestNoise::recordingFrontEnd() {
  // The IMU samples of a recording (frames as a device sends them) give the same curve as the
  // samples themselves.
  QTemporaryDir dir;
  const std::string path = dir.filePath("s.scr").toStdString();
  const std::size_t n = 30000;
  Rng rng(17);
  std::vector<std::int64_t> t(n);
  std::vector<Vec3> w(n), f(n);
  for (std::size_t i = 0; i < n; ++i) {
    t[i] = static_cast<std::int64_t>(i + 1) * 5'000'000;
    w[i] = 2e-7 * Vec3(rng.normal(), rng.normal(), rng.normal());
    f[i] = Vec3(0, 0, 0.049) + 2e-6 * Vec3(rng.normal(), rng.normal(), rng.normal());
  }
  {
    live::RecordingWriter wr(path, nlohmann::json{{"schema_version", 1}});
    link::FrameEncoder enc(1, link::time_base::kDevice);
    for (std::size_t k = 0; k < n; k += 10) {
      link::ImuBatch b;
      b.time_mode = link::ImuTimeMode::Absolute;
      b.sample_period_ns = 5'000'000;
      for (std::size_t j = k; j < k + 10; ++j) b.samples.push_back({t[j], w[j], f[j], 0});
      const std::vector<std::uint8_t> bytes = enc.encode(b);
      wr.append(live::RecordKind::Stream, static_cast<std::int64_t>(k), bytes.data(), bytes.size());
    }
  }
  const NoiseReport r = analyzeImuFile(path, {});
  QCOMPARE(r.source, std::string("recording"));
  QCOMPARE(r.samples, std::uint64_t(n));
  NoiseAnalyzer an(n, false);
  for (std::size_t i = 0; i < n; ++i) an.add(t[i], w[i], f[i]);
  const NoiseReport d = an.finish();
  for (int c = 0; c < 6; ++c) {
    QCOMPARE(r.channels[c].curve.points.size(), d.channels[c].curve.points.size());
    for (std::size_t i = 0; i < d.channels[c].curve.points.size(); ++i)
      QCOMPARE(r.channels[c].curve.points[i].adev, d.channels[c].curve.points[i].adev);
  }
}

void TestNoise::writeScenario() {
  // The fitted figures go into the IMU noise keys; a term not seen on every axis leaves its key.
  Scenario sc = staticScenario(3600.0, 50.0);
  sc.imu.arw = Vec3(0.01, 0.02, 0.03) * kDegPerSqrtHour;
  sc.imu.vrw = Vec3::Constant(20.0 * kMicroGPerSqrtHz);
  const NoiseReport r = analyzeSimulated(sc, 21);
  std::vector<std::string> notes;
  Scenario base = Scenario::preset("paper-group1");
  const Scenario out = withFittedNoise(base, r, &notes);
  for (int a = 0; a < 3; ++a) {
    QVERIFY(std::abs(out.imu.arw[a] / sc.imu.arw[a] - 1.0) < 0.05);
    QVERIFY(std::abs(out.imu.vrw[a] / sc.imu.vrw[a] - 1.0) < 0.05);
  }
  QVERIFY(out.imu.gyroBiasInstability == base.imu.gyroBiasInstability);  // not seen: left
  bool leftNoted = false;
  for (const std::string& n : notes) leftNoted |= n.find("imu.gyro_bias_instability_deg_h left") == 0;
  QVERIFY(leftNoted);
  // The scenario written loads back with the fitted values.
  const Scenario back = Scenario::fromJson(out.toJson());
  QVERIFY((back.imu.arw - out.imu.arw).norm() < 1e-12 * out.imu.arw.norm());
}

void TestNoise::verdictNamesTheNoiseTerm() {
  // paper-group1's run with a scenario that states 3x the true ARW, and one that states a third:
  // the verdict names ARW and the value the data suggest (the simulated 0.005 deg/sqrt(h) within
  // 10 %); as simulated, the noise is consistent. The same for the star noise and VRW.
  struct Case {
    const char* what;
    std::function<void(Scenario&)> edit;
    const char* code;
    const char* term;
    VerdictReason::Severity severity;
    double truth;  // in the reason's unit
  };
  const double arw = 0.005, vrw = 10.0;
  const std::vector<Case> cases = {
      {"ARW 3x", [](Scenario& s) { s.filter.arw = 3.0 * s.imu.arw; }, "noise_overstated", "ARW",
       VerdictReason::Severity::Warning, arw},
      {"ARW 1/3", [](Scenario& s) { s.filter.arw = s.imu.arw / 3.0; }, "noise_understated", "ARW",
       VerdictReason::Severity::Fail, arw},
      {"VRW 1/3", [](Scenario& s) { s.filter.vrw = s.imu.vrw / 3.0; }, "noise_understated", "VRW",
       VerdictReason::Severity::Fail, vrw},
      {"star noise 3x", [](Scenario& s) { s.filter.starNoise = 3.0 * s.star.noiseX; }, "noise_overstated", "star noise",
       VerdictReason::Severity::Warning, 3.0},
  };
  for (const Case& c : cases) {
    Scenario sc = Scenario::preset("paper-group1");
    c.edit(sc);
    const RunResult r = runSimulation(sc, 1);
    QVERIFY(r.noise.has_value());
    const Verdict v = computeVerdict(r);
    const VerdictReason* found = nullptr;
    for (const VerdictReason& x : v.reasons)
      if (x.code == c.code && !x.args.empty() && x.args[0] == c.term) found = &x;
    QVERIFY2(found, c.what);
    QCOMPARE(found->severity, c.severity);
    qInfo("%s: %s", c.what, found->message.c_str());
    // The value the data suggest: args[3] lists it per axis.
    const double data = std::stod(found->args[3]);
    QVERIFY2(std::abs(data / c.truth - 1.0) < 0.10, qPrintable(QString::fromStdString(found->args[3])));
    if (c.severity == VerdictReason::Severity::Fail) QCOMPARE(v.status, Verdict::Status::Fail);
  }
  // As simulated: every term within 2x, nothing but the Info reason.
  const RunResult r = runSimulation(Scenario::preset("paper-group1"), 1);
  const Verdict v = computeVerdict(r);
  bool consistent = false;
  for (const VerdictReason& x : v.reasons) {
    QVERIFY(x.code != "noise_understated" && x.code != "noise_overstated");
    consistent |= x.code == "noise_consistent";
  }
  QVERIFY(consistent);
  for (const noise::NoiseTermCheck& t : r.noise->terms) QVERIFY2(t.measured, t.term.c_str());
}

QTEST_GUILESS_MAIN(TestNoise)
#include "tst_noise.moc"
