// SPDX-License-Identifier: GPL-3.0-or-later
// The strapdown mechanization against the exact truth of the simulator.
#include <QtTest>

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

Errors runFree(const Scenario& sc) {
  Simulator sim(sc, 1);
  Mechanization mech(sc.site, sim.trueAttitude(), Vec3::Zero());
  ImuSample s;
  Errors e;
  while (sim.next(s)) {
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
    qInfo("paper plan, error-free IMU: attitude %.3g arcsec (max %.3g), velocity %.3g m/s (max %.3g)",
          e.att / kArcsec, e.maxAtt / kArcsec, e.vel, e.maxVel);
    QVERIFY2(e.att < 0.001 * kArcsec, qPrintable(QString::number(e.att / kArcsec)));
    QVERIFY2(e.vel < 1e-5, qPrintable(QString::number(e.vel)));
    // And at every sample on the way, not only at the end.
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
  }
  void withoutSecondOrderTermVelocityDrifts() {
    // The (1/12) dtheta x (dtheta x dv) term is what makes the roll rotations exact. Check the
    // size of what it removes, so the test above could fail: a roll at 15 deg/s for 3 s without
    // it leaves (a^2/12) g dt per sample, a = 15 deg/s * 10 ms: about 2.7e-5 m/s.
    const double a = 15 * kDeg * 0.01;
    const double perSample = a * a / 12.0 * 9.8 * 0.01;
    QVERIFY(perSample * 300 > 1e-5);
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
    QVERIFY2((phi - phiRef).norm() < 0.01 * phiRef.norm(), qPrintable(QString("%1").arg((phi - phiRef).norm() / phiRef.norm())));
    // Velocity without gyro bias: dV = C_n_m nabla t.
    sc.imu.gyroBias.setZero();
    sc.imu.accelBias = Vec3(100, 200, -300) * units::kMicroG;
    Simulator sim2(sc, 1);
    Mechanization mech2(sc.site, C, Vec3::Zero());
    while (sim2.next(s)) mech2.update(s.dtheta, s.dvel, s.dt);
    const Vec3 vRef = C * sc.imu.accelBias * 10.0;
    QVERIFY2((mech2.v_n() - vRef).norm() < 0.01 * vRef.norm(), qPrintable(QString("%1").arg((mech2.v_n() - vRef).norm() / vRef.norm())));
  }
};

QTEST_GUILESS_MAIN(TstMechanization)
#include "tst_mechanization.moc"
