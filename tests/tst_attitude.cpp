// SPDX-License-Identifier: GPL-3.0-or-later
// Conventions: quaternion against matrix, Euler round trips including the singular branch,
// the installation matrix of eq. (1) and its Jacobian against finite differences.
#include <QtTest>

#include "attitude.h"
#include "earth.h"
#include "random.h"
#include "units.h"

using namespace starcal;

class TstAttitude : public QObject {
  Q_OBJECT
 private slots:
  void elementaryRotationsAreActive() {
    // Rz(90 deg) turns body x into navigation y (a right-handed turn about Up).
    const Vec3 v = rotZ(M_PI / 2) * Vec3::UnitX();
    QVERIFY((v - Vec3::UnitY()).norm() < 1e-15);
    QVERIFY((rotX(M_PI / 2) * Vec3::UnitY() - Vec3::UnitZ()).norm() < 1e-15);
    QVERIFY((rotY(M_PI / 2) * Vec3::UnitZ() - Vec3::UnitX()).norm() < 1e-15);
  }
  void psinsOrder() {
    const Euler e{0.1, -0.2, 0.3};
    const Mat3 C = eulerToDcm(e);
    const Mat3 ref = rotZ(0.3) * rotX(0.1) * rotY(-0.2);
    QVERIFY((C - ref).norm() < 1e-15);
    // A pitched-up IMU (nose = body y up): body y gets an Up component sin(pitch).
    QVERIFY(std::abs((eulerToDcm({0.3, 0, 0}) * Vec3::UnitY()).z() - std::sin(0.3)) < 1e-15);
  }
  void eulerRoundTrip() {
    Rng rng(7);
    for (int i = 0; i < 2000; ++i) {
      Euler e{rng.uniform(-1.5, 1.5), rng.uniform(-3.1, 3.1), rng.uniform(-3.1, 3.1)};
      const Euler r = dcmToEuler(eulerToDcm(e));
      QVERIFY2(std::abs(r.pitch - e.pitch) < 1e-12 && std::abs(wrapPi(r.roll - e.roll)) < 1e-12 &&
                   std::abs(wrapPi(r.yaw - e.yaw)) < 1e-12,
               qPrintable(QString("case %1").arg(i)));
    }
  }
  void eulerSingularBranch() {
    for (double sgn : {1.0, -1.0}) {
      const Euler e{sgn * M_PI / 2, 0.4, -0.7};
      const Mat3 C = eulerToDcm(e);
      const Euler r = dcmToEuler(C);
      QCOMPARE(r.roll, 0.0);
      QVERIFY(std::abs(r.pitch - e.pitch) < 1e-12);
      QVERIFY((eulerToDcm(r) - C).norm() < 1e-9);
    }
  }
  void quaternionMatchesMatrix() {
    Rng rng(3);
    for (int i = 0; i < 500; ++i) {
      Vec3 rv(rng.normal(), rng.normal(), rng.normal());
      rv *= rng.uniform(0.0, 3.1) / rv.norm();
      const Mat3 C = rotvecToDcm(rv);
      // Rodrigues reference.
      const double a = rv.norm();
      const Mat3 E = skew(rv / a);
      const Mat3 R = Mat3::Identity() + std::sin(a) * E + (1 - std::cos(a)) * E * E;
      QVERIFY((C - R).norm() < 1e-14);
      QVERIFY((quatToRotvec(rotvecToQuat(rv)) - rv).norm() < 1e-12);
      QVERIFY((dcmToRotvec(C) - rv).norm() < 1e-9);
      // Quaternion action equals matrix action.
      const Vec3 v(0.3, -1.2, 0.5);
      QVERIFY((rotvecToQuat(rv) * v - C * v).norm() < 1e-14);
    }
    // Tiny angles use the series branch.
    const Vec3 small(1e-10, -2e-10, 3e-10);
    QVERIFY((quatToRotvec(rotvecToQuat(small)) - small).norm() < 1e-24);
  }
  void skewIsCross() {
    const Vec3 a(1, 2, 3), b(-0.5, 0.1, 4);
    QVERIFY((skew(a) * b - a.cross(b)).norm() < 1e-15);
  }
  void tangentBasisIsTheSensorsXY() {
    // Orthonormal, normal to r, e2 = r x e1, e1 the sensor x axis projected (positive along x);
    // at r = +-x the y axis projected. A non-unit r gives the basis of r normalised.
    std::vector<Vec3> dirs = {Vec3::UnitZ(),  Vec3(0.1, -0.2, 1.0), Vec3(-0.3, 0.05, 0.9), Vec3::UnitX(),
                              -Vec3::UnitX(), Vec3(1.0, 1e-9, 0.0), Vec3(0.0, 1.0, 0.0),   Vec3(0.2, 0.3, -0.9)};
    for (const Vec3& d : dirs) {
      const Vec3 r = d.normalized();
      const Eigen::Matrix<double, 2, 3> E = tangentBasis(d);
      const Vec3 e1 = E.row(0).transpose(), e2 = E.row(1).transpose();
      QVERIFY((E * E.transpose() - Eigen::Matrix2d::Identity()).norm() < 1e-14);
      QVERIFY(std::abs(e1.dot(r)) < 1e-14 && std::abs(e2.dot(r)) < 1e-14);
      QVERIFY((r.cross(e1) - e2).norm() < 1e-14);
      const Vec3 axis = std::abs(std::abs(r.x()) - 1.0) < 1e-12 ? Vec3::UnitY() : Vec3::UnitX();
      const Vec3 proj = (axis - axis.dot(r) * r).normalized();
      QVERIFY2((e1 - proj).norm() < 1e-12, "e1 is not the sensor axis projected");
      QVERIFY((tangentBasis(3.7 * d) - E).norm() < 1e-15);
    }
    // At the boresight the basis is the sensor's x and y: sigma_x and sigma_y act along them.
    const Eigen::Matrix<double, 2, 3> B = tangentBasis(Vec3::UnitZ());
    QVERIFY((B.row(0).transpose() - Vec3::UnitX()).norm() < 1e-15);
    QVERIFY((B.row(1).transpose() - Vec3::UnitY()).norm() < 1e-15);
  }
  void installationMatrixIsEq1() {
    // Eq. (1) written out element by element.
    const double ax = 0.01, ay = -0.02, az = 0.03;
    const double sx = std::sin(ax), cx = std::cos(ax), sy = std::sin(ay), cy = std::cos(ay), sz = std::sin(az),
                 cz = std::cos(az);
    Mat3 ref;
    ref << cz * cy - sz * sx * sy, -sz * cx, cz * sy + sz * sx * cy, sz * cy + cz * sx * sy, cz * cx,
        sz * sy - cz * sx * cy, -cx * sy, sx, cx * cy;
    QVERIFY((installationDcm(Vec3(ax, ay, az)) - ref).norm() < 1e-15);
    // Its small-angle form is I + [alpha x], not the I - [alpha x] printed as eq. (2).
    const Vec3 al(1e-6, -2e-6, 3e-6);
    QVERIFY((installationDcm(al) - (Mat3::Identity() + skew(al))).norm() < 1e-10);
    QVERIFY((installationDcm(al) - (Mat3::Identity() - skew(al))).norm() > 5e-6);
    QVERIFY((installationAngles(installationDcm(Vec3(ax, ay, az))) - Vec3(ax, ay, az)).norm() < 1e-14);
  }
  void installationJacobianFiniteDifference() {
    Rng rng(11);
    for (int i = 0; i < 50; ++i) {
      const Vec3 al(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1));
      Vec3 u(rng.normal(), rng.normal(), rng.normal());
      u.normalize();
      const Mat3 J = installationTransposeJacobian(al, u);
      const double h = 1e-6;
      for (int k = 0; k < 3; ++k) {
        Vec3 d = Vec3::Zero();
        d[k] = h;
        const Vec3 fd = (installationDcm(al + d).transpose() * u - installationDcm(al - d).transpose() * u) / (2 * h);
        QVERIFY2((fd - J.col(k)).norm() < 1e-9, qPrintable(QString("case %1 axis %2").arg(i).arg(k)));
      }
    }
  }
  void attitudeErrorSign() {
    const Mat3 C = eulerToDcm({0.2, 0.1, -0.5});
    const Vec3 phi(2e-5, -1e-5, 7e-5);
    const Mat3 Cp = (Mat3::Identity() - skew(phi)) * C;  // PSINS: C_p_m = (I - [phi x]) C_n_m
    QVERIFY((attitudeError(Cp, C) - phi).norm() < 1e-12);
  }
  void earthFrames() {
    const Site s{108.9 * units::kDeg, 34.2 * units::kDeg, 400};
    const Mat3 C = dcmNE(s);
    QVERIFY((C * C.transpose() - Mat3::Identity()).norm() < 1e-15);
    // The Earth's axis seen in ENU is (0, cos L, sin L).
    QVERIFY((C * Vec3::UnitZ() - Vec3(0, std::cos(s.lat), std::sin(s.lat))).norm() < 1e-15);
    QVERIFY((earthRateN(s) - wgs84::kWie * (C * Vec3::UnitZ())).norm() < 1e-18);
    // Normal gravity at the paper's site: 9.7966 m/s^2 within 1 mm/s^2 (Somigliana at 34.2 N
    // is 9.79667, minus 3.086e-6/m x 400 m).
    QVERIFY2(std::abs(normalGravity(s) - (9.796673 - 0.001234)) < 2e-4,
             qPrintable(QString::number(normalGravity(s), 'f', 6)));
  }
  void normalGeneratorMoments() {
    Rng rng(42);
    const int n = 2000000;
    double m1 = 0, m2 = 0, m4 = 0;
    int tail = 0;
    for (int i = 0; i < n; ++i) {
      const double x = rng.normal();
      m1 += x;
      m2 += x * x;
      m4 += x * x * x * x;
      tail += std::abs(x) > 3.0;
    }
    m1 /= n;
    m2 /= n;
    m4 /= n;
    QVERIFY2(std::abs(m1) < 0.003, qPrintable(QString::number(m1)));
    QVERIFY2(std::abs(m2 - 1) < 0.005, qPrintable(QString::number(m2)));
    QVERIFY2(std::abs(m4 - 3) < 0.03, qPrintable(QString::number(m4)));
    // P(|x| > 3) = 0.0026998.
    QVERIFY2(std::abs(tail / double(n) - 0.0026998) < 0.0002, qPrintable(QString::number(tail / double(n))));
  }
};

QTEST_GUILESS_MAIN(TstAttitude)
#include "tst_attitude.moc"
