// SPDX-License-Identifier: GPL-3.0-or-later
// The filter: measurement Jacobians and the transition matrix against finite differences of
// the nonlinear models, the M1 sign of the paper, convergence, the covariance interval.
#include <QtTest>

#include "engine.h"
#include "error.h"
#include "mechanization.h"
#include "pipeline/simulation_run.h"
#include "simulator.h"
#include "units.h"

using namespace starcal;
using units::kArcmin;
using units::kArcsec;
using units::kDeg;

namespace {
using H3 = Eigen::Matrix<double, 3, kNumStates>;

FilterConfig cfg(MeasurementModel m, bool printed = false) {
  FilterConfig c;
  c.model = m;
  c.paperPrintedM1Sign = printed;
  return c;
}

/// The exact star direction in s for an error state dx about the nominal (Chat, alphaNom):
/// true C_n_m = Rot(phi) Chat, true alpha = alphaNom + dalpha.
Vec3 trueStar(const Vec3& r_n, const Mat3& Chat, const Vec3& alphaNom, const StateVec& dx) {
  const Mat3 C = rotvecToDcm(dx.segment<3>(kPhi)) * Chat;
  return installationDcm(alphaNom + dx.segment<3>(kAlpha)).transpose() * C.transpose() * r_n;
}

Scenario shortScenario() {
  Scenario sc = Scenario::preset("paper-group1");
  Plan p;
  Segment h;
  h.type = SegmentType::Hold;
  h.duration = 60;
  Segment z;
  z.type = SegmentType::Rotate;
  z.axis = Vec3::UnitZ();
  z.axisName = "z";
  z.rate = 15 * kDeg;
  z.duration = 6;
  Segment y = z;
  y.axis = Vec3::UnitY();
  y.axisName = "y";
  y.duration = 3;
  p.segments = {h, z, h, y, h};
  sc.plan = p;
  return sc;
}
}  // namespace

class TstFilter : public QObject {
  Q_OBJECT
 private slots:
  void starJacobianRelinearized() {
    const Site site{108.9 * kDeg, 34.2 * kDeg, 400};
    CalibrationFilter f(site, cfg(MeasurementModel::Relinearized));
    Rng rng(5);
    for (int trial = 0; trial < 30; ++trial) {
      const Mat3 Chat = eulerToDcm({rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-3, 3)});
      const Vec3 alphaNom(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1));
      const Vec3 r_n = Vec3(rng.normal(), rng.normal(), rng.normal()).normalized();
      Vec3 rp;
      H3 H;
      f.starModel(r_n, Chat, alphaNom, rp, H);
      QVERIFY((rp - trueStar(r_n, Chat, alphaNom, StateVec::Zero())).norm() < 1e-15);
      const double h = 1e-6;
      for (int k = 0; k < kNumStates; ++k) {
        StateVec d = StateVec::Zero();
        d[k] = h;
        const Vec3 fd = (trueStar(r_n, Chat, alphaNom, d) - trueStar(r_n, Chat, alphaNom, -d)) / (2 * h);
        QVERIFY2(
            (fd - H.col(k)).norm() < 1e-9,
            qPrintable(
                QString("trial %1 state %2: fd %3 vs H %4").arg(trial).arg(k).arg(fd.norm()).arg(H.col(k).norm())));
      }
    }
  }
  void starJacobianPaperLinearAndPrintedSign() {
    // PaperLinear: prediction with C_m_sp = I; linearised about alpha = 0 with M1 from eq. (1).
    const Site site{108.9 * kDeg, 34.2 * kDeg, 400};
    CalibrationFilter f(site, cfg(MeasurementModel::PaperLinear));
    CalibrationFilter printed(site, cfg(MeasurementModel::PaperLinear, true));
    const Mat3 Chat = eulerToDcm({0.2, -0.3, 1.0});
    const Vec3 r_n = Vec3(0.3, 0.5, 0.8).normalized();
    Vec3 rp;
    H3 H, Hp;
    f.starModel(r_n, Chat, Vec3::Zero(), rp, H);
    printed.starModel(r_n, Chat, Vec3::Zero(), rp, Hp);
    const double h = 1e-6;
    for (int k = kAlpha; k < kAlpha + 3; ++k) {
      StateVec d = StateVec::Zero();
      d[k] = h;
      const Vec3 fd = (trueStar(r_n, Chat, Vec3::Zero(), d) - trueStar(r_n, Chat, Vec3::Zero(), -d)) / (2 * h);
      QVERIFY((fd - H.col(k)).norm() < 1e-9);
      // The printed M1 = -[(C_n^m r^n) x] has the opposite sign to eq. (1).
      QVERIFY((fd + Hp.col(k)).norm() < 1e-9);
    }
    // M2 (eq. 8): C_n^m [(r^n) x].
    QVERIFY((H.block<3, 3>(0, kPhi) - Chat.transpose() * skew(r_n)).norm() < 1e-15);
  }
  void transitionMatrixAgainstMechanization() {
    // Perturb one error at a time, run the real mechanization over 20 s that include a roll
    // at 15 deg/s, and compare the error it produces with Phi (the product of the filter's
    // 1 s transitions) applied to the perturbation.
    Plan p;
    p.initialAttitude = Euler{5 * kDeg, 10 * kDeg, 30 * kDeg};
    Segment h;
    h.type = SegmentType::Hold;
    h.duration = 8;
    Segment r;
    r.type = SegmentType::Rotate;
    r.axis = Vec3::UnitY();
    r.axisName = "y";
    r.rate = 15 * kDeg;
    r.duration = 4;
    p.segments = {h, r, h};
    Scenario sc = Scenario::preset("paper-group1");
    sc.imu.gyroBias.setZero();
    sc.imu.accelBias.setZero();
    sc.imu.arw.setZero();
    sc.imu.vrw.setZero();
    sc.plan = p;
    const Site site = sc.site;
    StateVec scale;
    scale << Vec3::Constant(20 * kArcsec), Vec3::Constant(0.01), Vec3::Constant(0.5 * units::kDegPerHour),
        Vec3::Constant(100 * units::kMicroG), Vec3::Constant(10 * kArcsec);
    // Nominal run and Phi.
    CalibrationFilter f(site, cfg(MeasurementModel::Relinearized));
    StateMat Phi = StateMat::Identity();
    {
      Simulator sim(sc, 1);
      Mechanization mech(site, sim.trueAttitude(), Vec3::Zero());
      ImuSample s;
      while (sim.next(s)) {
        const Mat3 C0 = mech.C_n_m();
        mech.update(s.dtheta, s.dvel, s.dt);
        f.accumulate(0.5 * (C0 + mech.C_n_m()), mech.f_n(), mech.v_n(), s.dt);
        if (f.pending() >= 1.0 - 1e-9) {
          f.propagate();
          Phi = f.lastPhi() * Phi;
        }
      }
      f.propagate();
      if (f.pending() == 0.0) Phi = Phi;  // nothing pending
    }
    for (int k = 0; k < kEps + 6; ++k) {
      if (k >= kAlpha) break;
      StateVec dx0 = StateVec::Zero();
      dx0[k] = scale[k];
      Simulator sim(sc, 1);
      const Mat3 C0 = sim.trueAttitude();
      // phi0: computed attitude (I - [phi x]) C; dV0: computed velocity; eps/nabla: sensor errors.
      Mechanization mech(site, rotvecToDcm(-dx0.segment<3>(kPhi)) * C0, dx0.segment<3>(kDv));
      ImuSample s;
      while (sim.next(s)) {
        mech.update(s.dtheta + dx0.segment<3>(kEps) * s.dt, s.dvel + dx0.segment<3>(kNabla) * s.dt, s.dt);
      }
      StateVec dx;
      dx.segment<3>(kPhi) = attitudeError(mech.C_n_m(), sim.trueAttitude());
      dx.segment<3>(kDv) = mech.v_n();
      dx.tail<9>() = dx0.tail<9>();
      const StateVec pred = Phi * dx0;
      for (int blk : {kPhi, kDv}) {
        const Vec3 a = dx.segment<3>(blk), b = pred.segment<3>(blk);
        const double tol = 0.02 * a.norm() + (blk == kPhi ? 1e-3 * kArcsec : 2e-6);
        QVERIFY2((a - b).norm() < tol,
                 qPrintable(QString("perturbing %1: block %2 actual (%3 %4 %5) predicted (%6 %7 %8)")
                                .arg(QString::fromLatin1(kStateNames[k].data(), int(kStateNames[k].size())))
                                .arg(blk)
                                .arg(a.x())
                                .arg(a.y())
                                .arg(a.z())
                                .arg(b.x())
                                .arg(b.y())
                                .arg(b.z())));
      }
    }
  }
  void convergesOnShortSeededRun() {
    const Scenario sc = shortScenario();
    const RunResult r = runSimulation(sc, 7);
    for (int k = 0; k < kNumStates; ++k) {
      const double e = r.finalEst[k] - r.finalTruth[k];
      QVERIFY2(std::abs(e) < 4 * r.finalSigma[k],
               qPrintable(QString("%1: error %2 sigma %3")
                              .arg(QString::fromLatin1(kStateNames[k].data(), int(kStateNames[k].size())))
                              .arg(e)
                              .arg(r.finalSigma[k])));
    }
    // Installation error 10' 10' 20' is found to a few arcsec within 140 s.
    for (int k = kAlpha; k < kAlpha + 3; ++k) QVERIFY(r.finalSigma[k] < 10 * kArcsec);
    QCOMPARE(r.counters.starsRejected, 0ULL);
  }
  void severalStarsPerFrame() {
    // Regression: with several stars in one frame each star must be predicted with the
    // installation estimate updated by the stars before it (it once used the frame's first
    // nominal, and 3 stars per frame diverged to 1000" errors with sigmas below 1").
    Scenario sc = Scenario::preset("paper-group1");
    sc.star.starsPerFrame = 3;
    sc.filter.gateChi2 = 0;
    int inside = 0, total = 0;
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      const RunResult r = runSimulation(sc, seed);
      for (int k = 0; k < kNumStates; ++k) {
        inside += std::abs(r.finalEst[k] - r.finalTruth[k]) < 3.5 * r.finalSigma[k];
        ++total;
      }
    }
    QVERIFY2(inside >= total - 2, qPrintable(QString("%1 of %2 inside 3.5 sigma").arg(inside).arg(total)));
  }
  void printedM1SignConvergesToMinusAlpha() {
    // The paper's literal linear form with the printed M1 and eq. (1) truth: alpha_hat -> -alpha.
    Scenario sc = Scenario::preset("paper-group1");
    sc.filter.model = MeasurementModel::PaperLinear;
    sc.filter.paperPrintedM1Sign = true;
    sc.filter.gateChi2 = 0;
    sc.filter.p0Alpha = Vec3::Constant(30 * kArcmin);
    const RunResult bad = runSimulation(sc, 3);
    sc.filter.paperPrintedM1Sign = false;
    const RunResult good = runSimulation(sc, 3);
    for (int k = kAlpha; k < kAlpha + 3; ++k) {
      const double truth = good.finalTruth[k];
      qInfo("%s: truth %.1f\", printed-M1 estimate %.1f\", eq.(1) M1 estimate %.1f\"", kStateNames[k].data(),
            truth / kArcsec, bad.finalEst[k] / kArcsec, good.finalEst[k] / kArcsec);
      QVERIFY(std::abs(bad.finalEst[k] + truth) < 0.1 * std::abs(truth));
      QVERIFY(std::abs(good.finalEst[k] - truth) < 0.02 * std::abs(truth));
    }
  }
  void inflateCovarianceAddsAtCurrentTime() {
    // CalibrationEngine::inflateCovariance: the variance lands on the diagonal at time(), the
    // pending propagation is flushed first (not lost, not propagated twice), and the next
    // propagation carries it as Phi D Phi^T.
    const Scenario sc = shortScenario();
    Simulator sim(sc, 3);
    CalibrationEngine a(sim.engineConfig()), b(sim.engineConfig());
    ImuSample s;
    for (int i = 0; i < 137; ++i) {  // 1.37 s at 100 Hz: one propagation done, 0.37 s pending
      QVERIFY(sim.next(s));
      a.addImu(s);
      b.addImu(s);
    }
    QVERIFY(std::abs(a.filter().pending() - 0.37) < 1e-9);
    const std::uint64_t props = a.counters().propagations;
    StateVec q;
    for (int k = 0; k < kNumStates; ++k) q[k] = 1e-3 * (k + 1) * a.covariance()(k, k);
    a.inflateCovariance(q);
    QCOMPARE(a.filter().pending(), 0.0);
    QCOMPARE(a.counters().propagations, props + 1);
    QCOMPARE(a.time(), b.time());
    b.inflateCovariance(StateVec::Zero());  // flushes b to the same epoch, adds nothing
    const StateMat d0 = a.covariance() - b.covariance();
    for (int i = 0; i < kNumStates; ++i)
      for (int j = 0; j < kNumStates; ++j) {
        const double expect = i == j ? q[i] : 0.0;
        const double tol = 1e-14 * std::sqrt(a.covariance()(i, i) * a.covariance()(j, j));
        QVERIFY2(std::abs(d0(i, j) - expect) <= tol,
                 qPrintable(QString("P(%1,%2): %3 vs %4").arg(i).arg(j).arg(d0(i, j)).arg(expect)));
      }
    // Two halves are one whole (nothing is double-counted by the flush).
    CalibrationEngine c = b;
    c.inflateCovariance(StateVec(0.5 * q));
    c.inflateCovariance(StateVec(0.5 * q));
    QVERIFY((c.covariance() - a.covariance()).cwiseAbs().maxCoeff() <= 1e-14 * a.covariance().cwiseAbs().maxCoeff());
    // One covariance interval later: the difference is exactly the propagated inflation.
    for (int i = 0; i < 100; ++i) {
      QVERIFY(sim.next(s));
      a.addImu(s);
      b.addImu(s);
    }
    QCOMPARE(a.counters().propagations, props + 2);
    QCOMPARE(a.filter().pending(), 0.0);
    const StateMat& Phi = a.filter().lastPhi();
    QVERIFY((Phi - b.filter().lastPhi()).cwiseAbs().maxCoeff() < 1e-15);
    const StateMat expect = Phi * StateMat(q.asDiagonal()) * Phi.transpose();
    const StateMat d1 = a.covariance() - b.covariance();
    for (int i = 0; i < kNumStates; ++i)
      for (int j = 0; j < kNumStates; ++j) {
        const double tol = 1e-12 * std::sqrt(a.covariance()(i, i) * a.covariance()(j, j));
        QVERIFY2(std::abs(d1(i, j) - expect(i, j)) <= tol,
                 qPrintable(QString("P(%1,%2): %3 vs %4").arg(i).arg(j).arg(d1(i, j)).arg(expect(i, j))));
      }
    // The full form is the same operation; bad input is refused.
    CalibrationEngine e = b;
    e.inflateCovarianceMatrix(StateMat(q.asDiagonal()));
    CalibrationEngine f = b;
    f.inflateCovariance(q);
    QVERIFY((e.covariance() - f.covariance()).cwiseAbs().maxCoeff() == 0.0);
    StateVec neg = StateVec::Zero();
    neg[kAlpha] = -1e-12;
    QVERIFY_THROWS_EXCEPTION(InputError, e.inflateCovariance(neg));
    StateMat asym = StateMat::Zero();
    asym(0, 1) = 1e-10;
    QVERIFY_THROWS_EXCEPTION(InputError, e.inflateCovarianceMatrix(asym));
  }
  void covarianceIntervalChangesSigmaBelowPointOnePercent() {
    // Issue 2: propagating P every 1 s instead of every 10 ms IMU sample changes sigma by < 0.1 %.
    Scenario sc = Scenario::preset("paper-group1");
    sc.filter.covarianceInterval = 0.01;
    const RunResult fine = runSimulation(sc, 11);
    sc.filter.covarianceInterval = 1.0;
    const RunResult coarse = runSimulation(sc, 11);
    double worst = 0;
    int worstState = 0;
    // Compare along the whole history, not only at the end.
    QCOMPARE(fine.history.size(), coarse.history.size());
    for (std::size_t i = 1; i < fine.history.size(); ++i)
      for (int k = 0; k < kNumStates; ++k) {
        const double d = std::abs(coarse.history[i].sigma[k] / fine.history[i].sigma[k] - 1.0);
        if (d > worst) {
          worst = d;
          worstState = k;
        }
      }
    qInfo("largest relative sigma change over the run: %.3g %% (%s)", 100 * worst, kStateNames[worstState].data());
    QVERIFY2(worst < 1e-3, qPrintable(QString::number(worst)));
  }
};

QTEST_GUILESS_MAIN(TstFilter)
#include "tst_filter.moc"
