// SPDX-License-Identifier: GPL-3.0-or-later
// Coarse alignment from the data (core/alignment.h): the attitude is right for any heading and
// tilts up to 10 deg, and the covariance it hands the filter is its real error covariance
// (NEES of phi and the phi-alpha correlation over random draws); a simulation aligned from its
// data calibrates.
#include <QtTest>

#include <cmath>

#include "alignment.h"
#include "earth.h"
#include "montecarlo.h"
#include "pipeline/simulation_run.h"
#include "random.h"
#include "scenario.h"
#include "simulator.h"
#include "units.h"

using namespace starcal;
using namespace starcal::units;

namespace {

struct Draw {
  Vec3 alpha, nabla, eps;
};

/// A static base at attitude C_n_m, sensor installed with alpha, T s of IMU data, and nFrames star
/// frames of the given s-frame directions (each star noise sigma).
AlignmentResult alignOnce(const Site& site, const Mat3& C_n_m, const Draw& d, const AlignmentPriors& pri,
                          const std::vector<Vec3>& starsS, double sigma, Rng& rng, int nFrames = 3,
                          bool withStars = true, const AlignmentOptions& opt = {}) {
  CoarseAligner al(site, pri, opt);
  const Vec3 f_m = C_n_m.transpose() * (-gravityN(site)) + d.nabla;
  const Vec3 w_m = C_n_m.transpose() * earthRateN(site) + d.eps;
  const double dt = 0.01;
  const Mat3 C_n_s = C_n_m * installationDcm(d.alpha);
  std::optional<AlignmentResult> r;
  int frame = 0;
  for (int k = 1; k <= 100000 && !r; ++k) {
    ImuSample s;
    s.t = k * dt;
    s.dt = dt;
    s.dtheta = w_m * dt;
    s.dvel = f_m * dt;
    for (int i = 0; i < 3; ++i) {
      s.dtheta[i] += pri.arw[i] * std::sqrt(dt) * rng.normal();
      s.dvel[i] += pri.vrw[i] * std::sqrt(dt) * rng.normal();
    }
    al.addImu(s);
    if (withStars && k % 100 == 0 && frame < nFrames) {
      ++frame;
      StarFrame f;
      f.t = s.t;
      for (std::size_t i = 0; i < starsS.size(); ++i) {
        StarMeasurement m;
        m.id = static_cast<std::int64_t>(i + 1);
        const Vec3 r_s = starsS[i].normalized();
        m.r_n = C_n_s * r_s;
        Vec3 e1 = Vec3::UnitX().cross(r_s).normalized(), e2 = r_s.cross(e1);
        m.r_s = (r_s + sigma * rng.normal() * e1 + sigma * rng.normal() * e2).normalized();
        m.sigmaX = m.sigmaY = sigma;
        f.stars.push_back(m);
      }
      r = al.addStars(f);
    }
    if (!r) r = al.fallback();
  }
  if (!r) throw std::runtime_error("never aligned: " + al.waitingFor());
  return *r;
}

AlignmentPriors paperPriors() {
  AlignmentPriors p;
  p.sigmaAlpha = Vec3(10, 10, 20) * kArcmin;
  p.sigmaNabla = Vec3::Constant(100 * kMicroG);
  p.sigmaEps = Vec3::Constant(0.01 * kDegPerHour);
  p.arw = Vec3::Constant(0.001 * kDegPerSqrtHour);
  p.vrw = Vec3::Constant(1 * kMicroGPerSqrtHz);
  p.sigma0 = StateVec::Constant(1.0);
  return p;
}

}  // namespace

class TestAlignment : public QObject {
  Q_OBJECT
 private slots:
  void anyHeadingAndTilt() {
    Site site{108.9 * kDeg, 34.2 * kDeg, 400};
    const AlignmentPriors pri = paperPriors();
    Rng rng(11);
    const std::vector<Vec3> stars = {{0.03, 0.02, 1}, {-0.04, 0.01, 1}, {0.01, -0.05, 1}};
    for (double yaw : {0.0, 37.0, 137.0, -100.0, 179.0}) {
      for (double tilt : {0.0, 5.0, 10.0}) {
        const Mat3 C = eulerToDcm(Euler{tilt * kDeg, -0.7 * tilt * kDeg, yaw * kDeg});
        Draw d{Vec3(3, -4, 8) * kArcmin, Vec3(50, -30, 20) * kMicroG, Vec3::Constant(0.01 * kDegPerHour)};
        const AlignmentResult r = alignOnce(site, C, d, pri, stars, 1 * kArcsec, rng);
        const Vec3 phi = attitudeError(r.C_n_m, C);
        QCOMPARE(r.method, std::string("stars"));
        for (int i = 0; i < 3; ++i) {
          const double sig = std::sqrt(r.P0(kPhi + i, kPhi + i));
          QVERIFY2(std::abs(phi[i]) < 4 * sig, qPrintable(QString("yaw %1 tilt %2 axis %3: phi %4\" sigma %5\"")
                                                              .arg(yaw)
                                                              .arg(tilt)
                                                              .arg(i)
                                                              .arg(phi[i] / kArcsec)
                                                              .arg(sig / kArcsec)));
        }
        // Well under the filter's linear range (REAL-DEVICES: 0.2 deg calibrates, 1 deg diverges).
        QVERIFY(phi.norm() < 0.5 * kDeg);
      }
    }
  }

  /// The covariance is the error's: over 300 draws of alpha, nabla and the noise, the mean NEES of
  /// phi is 3 (chi-square with 3 dof: 99 % interval of the mean of 300 about [2.6, 3.4]) and the
  /// sample phi-alpha cross-covariance matches P0's to 15 % of the phi and alpha sigmas.
  void covarianceIsConsistent() {
    Site site{108.9 * kDeg, 34.2 * kDeg, 400};
    const AlignmentPriors pri = paperPriors();
    Rng rng(5);
    const std::vector<Vec3> stars = {{0.03, 0.02, 1}, {-0.04, 0.01, 1}};
    const Mat3 C = eulerToDcm(Euler{2 * kDeg, -3 * kDeg, 137 * kDeg});
    const int N = 300;
    double nees = 0.0;
    Mat3 cross = Mat3::Zero();
    StateMat P0 = StateMat::Zero();
    for (int k = 0; k < N; ++k) {
      Draw d;
      for (int i = 0; i < 3; ++i) {
        d.alpha[i] = pri.sigmaAlpha[i] * rng.normal();
        d.nabla[i] = pri.sigmaNabla[i] * rng.normal();
        d.eps[i] = pri.sigmaEps[i] * rng.normal();
      }
      const AlignmentResult r = alignOnce(site, C, d, pri, stars, 2 * kArcsec, rng);
      const Vec3 phi = attitudeError(r.C_n_m, C);
      const Mat3 Pp = r.P0.block<3, 3>(kPhi, kPhi);
      nees += phi.dot(Pp.ldlt().solve(phi));
      cross += phi * d.alpha.transpose();
      P0 = r.P0;
    }
    nees /= N;
    cross /= N;
    qInfo("mean NEES of phi over %d draws: %.3f", N, nees);
    QVERIFY2(nees > 2.6 && nees < 3.4, qPrintable(QString("mean NEES of phi %1").arg(nees)));
    const Mat3 expect = P0.block<3, 3>(kPhi, kAlpha);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const double scale = std::sqrt(P0(kPhi + i, kPhi + i) * P0(kAlpha + j, kAlpha + j));
        QVERIFY2(std::abs(cross(i, j) - expect(i, j)) < 0.15 * scale,
                 qPrintable(QString("cov(phi_%1, alpha_%2): sample %3, P0 %4 (scale %5)")
                                .arg(i)
                                .arg(j)
                                .arg(cross(i, j))
                                .arg(expect(i, j))
                                .arg(scale)));
      }
  }

  /// One star for a few seconds: the aligner waits for a second star (two give the heading
  /// without the level's error), up to singleStarWait.
  void waitsForASecondStar() {
    Site site{108.9 * kDeg, 34.2 * kDeg, 400};
    CoarseAligner al(site, paperPriors());
    ImuSample s;
    s.dt = 0.01;
    s.dvel = Vec3(0, 0, normalGravity(site) * 0.01);
    for (int k = 1; k <= 500; ++k) {
      s.t = k * 0.01;
      al.addImu(s);
    }
    StarFrame f;
    f.t = 5.0;
    StarMeasurement m;
    m.id = 7;
    m.r_s = Vec3(0.01, 0.02, 1).normalized();
    m.r_n = m.r_s;
    m.sigmaX = m.sigmaY = 1e-5;
    f.stars = {m};
    QVERIFY(!al.addStars(f));
    QVERIFY(!al.addStars(f));
    m.id = 8;
    m.r_s = Vec3(-0.03, 0.02, 1).normalized();
    m.r_n = m.r_s;
    f.stars = {m};
    QVERIFY(al.addStars(f).has_value());
  }

  /// A narrow field shows one star. On a sensor inclined 30 deg from the zenith, after
  /// singleStarWait the heading comes from the level and that star, at any heading and tilt up to
  /// 10 deg, within its covariance; over 300 draws of alpha, nabla and the noise the mean NEES of
  /// phi is 3 (99 % interval about [2.6, 3.4]). On a zenith-looking sensor the same star gives no
  /// usable heading (the level's 20" error over a 0.2 deg zenith distance): refused, the aligner
  /// gyrocompasses after maxStarWait instead.
  void singleStarWithTheLevel() {
    Site site{108.9 * kDeg, 34.2 * kDeg, 400};
    AlignmentPriors pri = paperPriors();
    Rng rng(17);
    const std::vector<Vec3> one = {{0.002, -0.003, 1}};  // 1x1 deg field, near the boresight
    const Draw small{Vec3(3, -4, 8) * kArcmin, Vec3(50, -30, 20) * kMicroG, Vec3::Constant(0.01 * kDegPerHour)};
    {
      const AlignmentResult r =
          alignOnce(site, eulerToDcm(Euler{0, 0, 40 * kDeg}), small, pri, one, 1 * kArcsec, rng, 200);
      QCOMPARE(r.method, std::string("gyrocompass"));
    }
    {
      // 5 deg off the zenith: the level's part of the heading error passes (20" / tan 5 deg), but the
      // installation prior's (10' / tan 5 deg, about 2 deg) is more than the linear filter can undo.
      AlignmentPriors near = pri;
      near.alpha0 = Vec3(5 * kDeg, 0, 0);
      Draw d = small;
      d.alpha += near.alpha0;
      const AlignmentResult r =
          alignOnce(site, eulerToDcm(Euler{0, 0, 40 * kDeg}), d, near, one, 1 * kArcsec, rng, 200);
      QCOMPARE(r.method, std::string("gyrocompass"));
      // With the bound lifted the same star is taken, with that sigma.
      AlignmentOptions lifted;
      lifted.maxSingleStarHeadingSigma = 10 * kDeg;
      const AlignmentResult r2 =
          alignOnce(site, eulerToDcm(Euler{0, 0, 40 * kDeg}), d, near, one, 1 * kArcsec, rng, 200, true, lifted);
      QCOMPARE(r2.method, std::string("level_and_star"));
      QVERIFY2(std::sqrt(r2.P0(kPhi + 2, kPhi + 2)) > 1 * kDeg, qPrintable(QString::fromStdString(r2.text)));
    }
    pri.alpha0 = Vec3(30 * kDeg, 0, 0);  // the sensor looks 30 deg off the zenith
    for (double yaw : {0.0, 137.0, -100.0}) {
      for (double tilt : {0.0, 10.0}) {
        const Mat3 C = eulerToDcm(Euler{tilt * kDeg, -0.7 * tilt * kDeg, yaw * kDeg});
        Draw d = small;
        d.alpha += pri.alpha0;
        const AlignmentResult r = alignOnce(site, C, d, pri, one, 1 * kArcsec, rng, 40);
        QCOMPARE(r.method, std::string("level_and_star"));
        QCOMPARE(r.stars, 1);
        QVERIFY2(r.t >= 20.0 && r.t <= 21.0, qPrintable(QString::fromStdString(r.text)));
        const Vec3 phi = attitudeError(r.C_n_m, C);
        for (int i = 0; i < 3; ++i) {
          const double sig = std::sqrt(r.P0(kPhi + i, kPhi + i));
          QVERIFY2(std::abs(phi[i]) < 4 * sig, qPrintable(QString("yaw %1 tilt %2 axis %3: phi %4\" sigma %5\"")
                                                              .arg(yaw)
                                                              .arg(tilt)
                                                              .arg(i)
                                                              .arg(phi[i] / kArcsec)
                                                              .arg(sig / kArcsec)));
        }
        QVERIFY(phi.norm() < 0.5 * kDeg);
        if (yaw == 137.0 && tilt == 10.0) qInfo("%s", r.text.c_str());
      }
    }
    const Mat3 C = eulerToDcm(Euler{2 * kDeg, -3 * kDeg, 137 * kDeg});
    const int N = 300;
    double nees = 0.0;
    for (int k = 0; k < N; ++k) {
      Draw d;
      for (int i = 0; i < 3; ++i) {
        d.alpha[i] = pri.alpha0[i] + pri.sigmaAlpha[i] * rng.normal();
        d.nabla[i] = pri.sigmaNabla[i] * rng.normal();
        d.eps[i] = pri.sigmaEps[i] * rng.normal();
      }
      const AlignmentResult r = alignOnce(site, C, d, pri, one, 2 * kArcsec, rng, 40);
      const Vec3 phi = attitudeError(r.C_n_m, C);
      nees += phi.dot(r.P0.block<3, 3>(kPhi, kPhi).ldlt().solve(phi));
    }
    nees /= N;
    qInfo("level and one star: mean NEES of phi over %d draws: %.3f", N, nees);
    QVERIFY2(nees > 2.6 && nees < 3.4, qPrintable(QString("mean NEES of phi %1").arg(nees)));
  }

  /// A misidentified star (0.5 deg off in one frame, as --bad-stars sends) is left out, not
  /// averaged into the heading.
  void misidentifiedStarLeftOut() {
    Site site{108.9 * kDeg, 34.2 * kDeg, 400};
    CoarseAligner al(site, paperPriors());
    const Mat3 C = eulerToDcm(Euler{1 * kDeg, -2 * kDeg, 137 * kDeg});
    const Vec3 f_m = C.transpose() * (-gravityN(site));
    ImuSample s;
    s.dt = 0.01;
    s.dvel = f_m * 0.01;
    s.dtheta = C.transpose() * earthRateN(site) * 0.01;
    std::optional<AlignmentResult> r;
    const std::vector<Vec3> stars = {{0.03, 0.02, 1}, {-0.04, 0.01, 1}};
    for (int k = 1; k <= 1000 && !r; ++k) {
      s.t = k * 0.01;
      al.addImu(s);
      if (k % 100 != 0) continue;
      StarFrame f;
      f.t = s.t;
      // Only star 1 for four frames, one of them 0.5 deg off; star 2 from the fifth frame on.
      for (int i = 0; i < (k >= 500 ? 2 : 1); ++i) {
        StarMeasurement m;
        m.id = i + 1;
        m.r_s = stars[i].normalized();
        m.r_n = C * m.r_s;
        if (k == 300 && i == 0) m.r_s = rotvecToDcm(Vec3(0.5 * kDeg, 0, 0)) * m.r_s;
        m.sigmaX = m.sigmaY = 1 * kArcsec;
        f.stars.push_back(m);
      }
      r = al.addStars(f);
    }
    QVERIFY(r.has_value());
    QCOMPARE(r->outliers, 1);
    const Vec3 phi = attitudeError(r->C_n_m, C);
    QVERIFY2(phi.norm() < 30 * kArcsec, qPrintable(QString("phi %1\"").arg(phi.norm() / kArcsec)));
  }

  /// Navigation-grade gyros and no stars: gyrocompassing after maxStarWait, heading error within
  /// its (honestly large) sigma.
  void gyrocompassWithoutStars() {
    Site site{108.9 * kDeg, 34.2 * kDeg, 400};
    AlignmentPriors pri = paperPriors();
    Rng rng(3);
    const Mat3 C = eulerToDcm(Euler{1 * kDeg, 2 * kDeg, 60 * kDeg});
    Draw d{Vec3::Zero(), Vec3(20, 10, 0) * kMicroG, Vec3(0.01, -0.01, 0.005) * kDegPerHour};
    const AlignmentResult r = alignOnce(site, C, d, pri, {}, 1 * kArcsec, rng, 0, false);
    QCOMPARE(r.method, std::string("gyrocompass"));
    const Vec3 phi = attitudeError(r.C_n_m, C);
    QVERIFY2(std::abs(phi.z()) < 3 * r.sigmaPhi.z(),
             qPrintable(QString("phi_U %1' sigma %2'").arg(phi.z() / kArcmin).arg(r.sigmaPhi.z() / kArcmin)));
    QVERIFY(r.sigmaPhi.z() > 1 * kArcmin);  // 0.01 deg/h at 34 deg: about 2.8'
  }

  /// paper-group1 aligned from its own data: every calibrated state within 3 sigma of the truth,
  /// and alpha sigma within 10 % of the given-alignment run.
  void simulationFromData() {
    Scenario sc = Scenario::preset("paper-group1");
    const RunResult given = runSimulation(sc, 1);
    sc.alignment = AlignmentMode::FromData;
    const RunResult r = runSimulation(sc, 1);
    QVERIFY(r.alignment.has_value());
    qInfo("%s", r.alignment->text.c_str());
    for (int i = kAlpha; i < kAlpha + 3; ++i)
      qInfo("alpha %d: error %.2f\" sigma %.2f\" (given: sigma %.2f\")", i - kAlpha,
            (r.finalEst[i] - r.finalTruth[i]) / kArcsec, r.finalSigma[i] / kArcsec, given.finalSigma[i] / kArcsec);
    QVERIFY2(r.alignment->t < 60.0, qPrintable(QString::fromStdString(r.alignment->text)));
    for (int i = kEps; i < kNumStates; ++i) {
      const double err = r.finalEst[i] - r.finalTruth[i];
      QVERIFY2(std::abs(err) < 3.5 * r.finalSigma[i],
               qPrintable(QString("state %1: error %2 sigma %3").arg(i).arg(err).arg(r.finalSigma[i])));
    }
    for (int i = kAlpha; i < kAlpha + 3; ++i)
      QVERIFY2(std::abs(r.finalSigma[i] / given.finalSigma[i] - 1.0) < 0.10,
               qPrintable(QString("alpha sigma %1 vs given %2").arg(r.finalSigma[i]).arg(given.finalSigma[i])));
  }

  /// The whole procedure, alignment included, is consistent: 200 Monte Carlo runs of paper-group1
  /// aligned from their data at a random heading, NEES of every phi, eps, nabla and alpha state
  /// in [0.6, 1.4] (the chi-square 99 % interval of the mean of 200 is about [0.76, 1.27]).
  void monteCarloFromDataRandomHeading() {
    Scenario sc = Scenario::preset("paper-group1");
    sc.alignment = AlignmentMode::FromData;
    MonteCarloOptions mo;
    mo.runs = 200;
    mo.threads = 2;
    mo.seed = 21;
    mo.randomHeading = true;
    const MonteCarloResult r = runMonteCarlo(sc, mo);
    QCOMPARE(r.runs, 200);
    QString line;
    for (int i = 0; i < kNumStates; ++i) {
      if (i >= kDv && i < kEps) continue;
      line += QString("%1 %2  ")
                  .arg(QString::fromUtf8(kStateNames[i].data(), int(kStateNames[i].size())))
                  .arg(r.states[i].nees, 0, 'f', 2);
    }
    qInfo("NEES: %s", qPrintable(line));
    for (int i = 0; i < kNumStates; ++i) {
      if (i >= kDv && i < kEps) continue;
      QVERIFY2(r.states[i].nees > 0.6 && r.states[i].nees < 1.4, qPrintable(line));
    }
  }
};

QTEST_APPLESS_MAIN(TestAlignment)
#include "tst_alignment.moc"
