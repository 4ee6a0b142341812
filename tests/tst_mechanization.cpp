// SPDX-License-Identifier: GPL-3.0-or-later
// The strapdown mechanization against the exact truth of the simulator.
#include <QtTest>

#include "engine.h"
#include "mechanization.h"
#include "simulator.h"
#include "units.h"

using namespace starcal;
using units::kArcsec;
using units::kDeg;

namespace {
Scenario errorFree(const Plan& plan) {
  Scenario sc = Scenario::preset("paper-group1");
  sc.imu.gyroBias.setZero();
  sc.imu.arw.setZero();
  sc.imu.accelBias.setZero();
  sc.imu.vrw.setZero();
  sc.misalignment.setZero();
  sc.plan = plan;
  return sc;
}

struct Errors {
  double att = 0, vel = 0, maxAtt = 0, maxVel = 0;
};

/// pairs: two samples at a time (Mechanization::update2, as a simulated run feeds the engine).
/// blocks: as a simulated run's holds do, 1 s of samples at a time, in blocks while the rotation
/// stays within CalibrationEngine::kBlockMaxAngle (Mechanization::applyBlock), single steps
/// otherwise; the errors are then taken once a second.
Errors runFree(const Scenario& sc, bool pairs = false, bool blocks = false) {
  Simulator sim(sc, 1);
  Mechanization mech(sc.site, sim.trueAttitude(), Vec3::Zero());
  ImuSample s, s2;
  Errors e;
  std::vector<ImuSample> buf;
  while (sim.next(s)) {
    if (blocks) {
      buf.assign(1, s);
      while (buf.size() < 100 && sim.next(s)) buf.push_back(s);
      for (std::size_t i = 0; i < buf.size();) {
        SampleBlock b = mech.beginBlock(buf[i].dt);
        std::size_t j = i;
        while (j < buf.size() && b.add(buf[j].dtheta, buf[j].dvel, CalibrationEngine::kBlockMaxAngle)) ++j;
        if (j - i >= 3) {
          mech.applyBlock(b);
          i = j;
        } else {
          mech.update(buf[i].dtheta, buf[i].dvel, buf[i].dt);
          ++i;
        }
      }
    } else if (pairs && sim.next(s2))
      mech.update2(s.dtheta, s.dvel, s2.dtheta, s2.dvel, s.dt + s2.dt);
    else
      mech.update(s.dtheta, s.dvel, s.dt);
    e.att = attitudeError(mech.C_n_m(), sim.trueAttitude()).norm();
    e.vel = mech.v_n().norm();
    e.maxAtt = std::max(e.maxAtt, e.att);
    e.maxVel = std::max(e.maxVel, e.vel);
  }
  return e;
}
}  // namespace

class TstMechanization : public QObject {
  Q_OBJECT
 private slots:
  void errorFreePaperPlan() {
    // Issue 2: attitude error below 0.001 arcsec and velocity below 1e-5 m/s at 1000 s.
    const Errors e = runFree(errorFree(Plan::paperDefault()));
    qInfo("paper plan, error-free IMU: attitude %.3g arcsec (max %.3g), velocity %.3g m/s (max %.3g)", e.att / kArcsec,
          e.maxAtt / kArcsec, e.vel, e.maxVel);
    QVERIFY2(e.att < 0.001 * kArcsec, qPrintable(QString::number(e.att / kArcsec)));
    QVERIFY2(e.vel < 1e-5, qPrintable(QString::number(e.vel)));
    // And at every sample on the way, not only at the end.
    QVERIFY2(e.maxVel < 1e-5, qPrintable(QString::number(e.maxVel)));
    // The same bounds two samples at a time (the two-subsample algorithm).
    const Errors p = runFree(errorFree(Plan::paperDefault()), true);
    qInfo("paper plan, error-free IMU, sample pairs: attitude %.3g arcsec (max %.3g), velocity %.3g m/s (max %.3g)",
          p.att / kArcsec, p.maxAtt / kArcsec, p.vel, p.maxVel);
    QVERIFY2(p.att < 0.001 * kArcsec, qPrintable(QString::number(p.att / kArcsec)));
    QVERIFY2(p.maxVel < 1e-5, qPrintable(QString::number(p.maxVel)));
  }
  void blocksMatchSingleSteps() {
    // Blocks of up to 100 samples (Mechanization::applyBlock, as a simulated run's holds feed the
    // engine), single steps where the rotation bound cuts a block short, against single steps
    // over the same noisy samples (paper-group1's IMU noise; the biases and the velocity are taken
    // out every second, as the filter's feedback does, so that both see the velocities of a run).
    Scenario sc = Scenario::preset("paper-group1");
    sc.imu.gyroBias.setZero();
    sc.imu.accelBias.setZero();
    Simulator sim(sc, 1);
    Mechanization one(sc.site, sim.trueAttitude(), Vec3::Zero()), blk = one;
    std::vector<ImuSample> buf;
    ImuSample s;
    double worstAtt = 0, worstVel = 0;
    long blocks = 0;
    bool more = true;
    while (more) {
      buf.clear();
      while (buf.size() < 100 && (more = sim.next(s))) buf.push_back(s);
      for (const ImuSample& x : buf) one.update(x.dtheta, x.dvel, x.dt);
      std::size_t i = 0;
      while (i < buf.size()) {
        SampleBlock b = blk.beginBlock(buf[i].dt);
        std::size_t j = i;
        while (j < buf.size() && b.add(buf[j].dtheta, buf[j].dvel, CalibrationEngine::kBlockMaxAngle)) ++j;
        if (j - i >= 3) {
          blk.applyBlock(b);
          ++blocks;
        } else {
          blk.update(buf[i].dtheta, buf[i].dvel, buf[i].dt);
          j = i + 1;
        }
        i = j;
      }
      worstAtt = std::max(worstAtt, attitudeError(blk.C_n_m(), one.C_n_m()).norm());
      worstVel = std::max(worstVel, (blk.v_n() - one.v_n()).norm());
      one.correct(Vec3::Zero(), one.v_n());
      blk.correct(Vec3::Zero(), blk.v_n());
    }
    qInfo(
        "blocks against single steps over the paper plan: %ld blocks, attitude %.3g arcsec, velocity %.3g m/s at most",
        blocks, worstAtt / kArcsec, worstVel);
    QVERIFY(blocks > 900);
    QVERIFY2(worstAtt < 1e-6 * kArcsec, qPrintable(QString::number(worstAtt / kArcsec)));
    QVERIFY2(worstVel < 1e-9, qPrintable(QString::number(worstVel)));
    // The same blocks with an error-free IMU against the truth: the single steps' bounds (taken once a second).
    const Errors e = runFree(errorFree(Plan::paperDefault()), false, true);
    qInfo("paper plan, error-free IMU, sample blocks: attitude %.3g arcsec (max %.3g), velocity %.3g m/s (max %.3g)",
          e.att / kArcsec, e.maxAtt / kArcsec, e.vel, e.maxVel);
    QVERIFY2(e.att < 0.001 * kArcsec, qPrintable(QString::number(e.att / kArcsec)));
    QVERIFY2(e.maxVel < 1e-5, qPrintable(QString::number(e.maxVel)));
  }
  void errorFreeTumblingPlan() {
    // A harder plan: rotate_to with acceleration limits about skew axes, fast rotations.
    Plan p;
    Segment hold;
    hold.type = SegmentType::Hold;
    hold.duration = 20;
    Segment r1;
    r1.type = SegmentType::RotateTo;
    r1.target = Euler{30 * kDeg, -60 * kDeg, 135 * kDeg};
    r1.maxRate = 20 * kDeg;
    r1.maxAccel = 10 * kDeg;
    Segment r2;
    r2.type = SegmentType::Rotate;
    r2.axis = Vec3(1, 1, 1).normalized();
    r2.axisName = "vector";
    r2.rate = -25 * kDeg;
    r2.duration = 7.3;
    p.segments = {hold, r1, hold, r2, hold};
    const Errors e = runFree(errorFree(p));
    qInfo("tumbling plan: attitude %.3g arcsec (max %.3g), velocity %.3g m/s (max %.3g)", e.att / kArcsec,
          e.maxAtt / kArcsec, e.vel, e.maxVel);
    QVERIFY(e.att < 0.001 * kArcsec);
    QVERIFY(e.vel < 1e-5);
    // During accelerating rotations the one-sample velocity algorithm is not exact (measured
    // peak 1.7e-5 m/s here); it returns to the truth once the rate is constant again.
    QVERIFY(e.maxVel < 5e-5);
    const Errors q = runFree(errorFree(p), true);
    qInfo("tumbling plan, sample pairs: attitude %.3g arcsec (max %.3g), velocity %.3g m/s (max %.3g)", q.att / kArcsec,
          q.maxAtt / kArcsec, q.vel, q.maxVel);
    QVERIFY(q.att < 0.001 * kArcsec);
    QVERIFY(q.vel < 1e-5);
    QVERIFY(q.maxVel < 5e-5);
    const Errors b = runFree(errorFree(p), false, true);
    qInfo("tumbling plan, sample blocks: attitude %.3g arcsec (max %.3g), velocity %.3g m/s (max %.3g)",
          b.att / kArcsec, b.maxAtt / kArcsec, b.vel, b.maxVel);
    QVERIFY(b.att < 0.001 * kArcsec);
    QVERIFY(b.vel < 1e-5);
    QVERIFY(b.maxVel < 5e-5);
  }
  void oneFastRollSampleIsExact() {
    // One sample of a fast roll (0.1 rad in 10 ms about x) on a static, level base, with the
    // exact body increments of that motion: the specific force -g is fixed in n, so the body sees
    // it turn, dv_m = integral of R_x(-w t) f0. The velocity must stay at 0: the rotation
    // compensation (1/2 dtheta x dv) removes 4.9e-3 m/s here and the second-order term
    // (1/12 dtheta x (dtheta x dv)) 8.2e-5 m/s, so an implementation without either fails.
    const Site site{108.9 * kDeg, 34.2 * kDeg, 400.0};
    const double dt = 0.01, w = 10.0, a = w * dt;
    // g_n of the mechanization's own model: one step without motion and without force.
    Mechanization g(site, Mat3::Identity(), Vec3::Zero());
    g.update(Vec3::Zero(), Vec3::Zero(), dt);
    const Vec3 gn = g.v_n() / dt;
    QVERIFY(std::abs(gn.norm() - 9.79) < 0.03 && gn.z() < 0);
    const Vec3 f0 = -gn;  // specific force in m at t = 0 (m = n at the start)
    // R_x(-w t) applied to f0: y' = cos fy + sin fz, z' = -sin fy + cos fz; integrated over dt.
    const double S = std::sin(a) / w, C = (1.0 - std::cos(a)) / w;
    const Vec3 dv(f0.x() * dt, S * f0.y() + C * f0.z(), -C * f0.y() + S * f0.z());
    Mechanization m(site, Mat3::Identity(), Vec3::Zero());
    m.update(Vec3(a, 0, 0), dv, dt);
    qInfo("one 0.1 rad roll sample: velocity error %.3g m/s", m.v_n().norm());
    QVERIFY2(m.v_n().norm() < 2e-6, qPrintable(QString::number(m.v_n().norm())));
    // The attitude turned by the increment (and the Earth's rotation, 7e-7 rad): roll 0.1 rad.
    const Vec3 phi = attitudeError(m.C_n_m(), Mat3(Eigen::AngleAxisd(a, Vec3::UnitX())));
    QVERIFY2(phi.norm() < 1e-5, qPrintable(QString::number(phi.norm())));
    // And what the two terms are worth, so the bound above means something: the uncompensated
    // increment dv alone is off by half the turn.
    QVERIFY((dv - f0 * dt).norm() > 1e-3);
  }
  void biasesPropagateWithPsinsSigns() {
    // A gyro bias eps (m frame) turns the computed frame: phi' = -C_n_m eps.
    // An accelerometer bias nabla: dV' = C_n_m nabla. Checked over 10 s at a tilted attitude.
    Plan p;
    p.initialAttitude = Euler{10 * kDeg, -20 * kDeg, 30 * kDeg};
    Segment hold;
    hold.type = SegmentType::Hold;
    hold.duration = 10;
    p.segments = {hold};
    Scenario sc = errorFree(p);
    sc.imu.gyroBias = Vec3(1, -2, 3) * units::kDegPerHour * 100;
    Simulator sim(sc, 1);
    const Mat3 C = sim.trueAttitude();
    Mechanization mech(sc.site, C, Vec3::Zero());
    ImuSample s;
    while (sim.next(s)) mech.update(s.dtheta, s.dvel, s.dt);
    const Vec3 phi = attitudeError(mech.C_n_m(), sim.trueAttitude());
    const Vec3 phiRef = -C * sc.imu.gyroBias * 10.0;
    QVERIFY2((phi - phiRef).norm() < 0.01 * phiRef.norm(),
             qPrintable(QString("%1").arg((phi - phiRef).norm() / phiRef.norm())));
    // Velocity without gyro bias: dV = C_n_m nabla t.
    sc.imu.gyroBias.setZero();
    sc.imu.accelBias = Vec3(100, 200, -300) * units::kMicroG;
    Simulator sim2(sc, 1);
    Mechanization mech2(sc.site, C, Vec3::Zero());
    while (sim2.next(s)) mech2.update(s.dtheta, s.dvel, s.dt);
    const Vec3 vRef = C * sc.imu.accelBias * 10.0;
    QVERIFY2((mech2.v_n() - vRef).norm() < 0.01 * vRef.norm(),
             qPrintable(QString("%1").arg((mech2.v_n() - vRef).norm() / vRef.norm())));
  }
};

QTEST_GUILESS_MAIN(TstMechanization)
#include "tst_mechanization.moc"
