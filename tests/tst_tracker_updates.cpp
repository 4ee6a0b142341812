// SPDX-License-Identifier: GPL-3.0-or-later
// The attitude measurement of attitude-output trackers and the time-offset state
// (core/tracker_updates.h): every Jacobian against central finite differences, the engine's
// attitude update converging from a few frames, and the 15-state path unchanged when the
// time-offset state is off.
#include <QtTest>

#include <cmath>

#include <nlohmann/json.hpp>

#include "alignment.h"
#include "engine.h"
#include "error.h"
#include "imu_model.h"
#include "random.h"
#include "simulator.h"
#include "tracker_updates.h"
#include "units.h"

using namespace starcal;

namespace {

Vec3 randomVec(Rng& r, double s) { return Vec3(r.normal(), r.normal(), r.normal()) * s; }

/// The frame an attitude-output tracker sends at t: the simulator's true C_n_s turned by noise of
/// 1-sigma trueSig (x, y, z = boresight, rad) about s, stating the covariance cov.
StarFrame attitudeFrame(const Simulator& sim, double t, Rng& rng, const Vec3& trueSig, const Mat3& cov) {
  StarFrame f;
  f.t = t;
  const Mat3 C_s_n = installationDcm(sim.truth().installation).transpose() * sim.trueAttitude().transpose();
  const Vec3 e(rng.normal() * trueSig.x(), rng.normal() * trueSig.y(), rng.normal() * trueSig.z());
  AttitudeMeasurement a;
  a.C_n_s = (rotvecToDcm(e) * C_s_n).transpose();
  a.cov = cov;
  f.attitude = a;
  return f;
}

/// paper-group1 engine fed with attitude frames: true error sigmas (2", 2", 20") about s
/// (x, y, z = boresight), the covariance stated as `stated` (arcsec per axis). Returns the
/// normalised errors of alpha.
Vec3 attitudeRun(std::uint64_t seed, const Vec3& stated, Vec3* sigmaOut = nullptr, CalibrationEngine** keep = nullptr,
                 const Vec3* installation = nullptr) {
  Scenario sc = Scenario::preset("paper-group1");
  if (installation) sc.star.installation = *installation;
  Simulator sim(sc, seed);
  auto* eng = new CalibrationEngine(sim.engineConfig());
  Rng rng(seed + 1000);
  const Vec3 trueSig = Vec3(2.0, 2.0, 20.0) * units::kArcsec;
  Mat3 cov = Mat3::Zero();
  cov.diagonal() = (stated * units::kArcsec).cwiseProduct(stated * units::kArcsec);
  ImuSample s;
  while (sim.next(s)) {
    eng->addImu(s);
    if (sim.starFrameDue()) eng->addStars(attitudeFrame(sim, s.t, rng, trueSig, cov));
    if (sim.velocityDue()) eng->addVelocityReference(sim.velocityReference(), sc.zeroVelocitySigma);
  }
  const Estimate est = eng->estimate();
  Vec3 z;
  for (int i = 0; i < 3; ++i) z[i] = (est.x[kAlpha + i] - sim.truth().installation[i]) / est.sigma[kAlpha + i];
  if (sigmaOut) *sigmaOut = est.sigma.segment<3>(kAlpha);
  if (keep)
    *keep = eng;
  else
    delete eng;
  return z;
}

}  // namespace

class TstTrackerUpdates : public QObject {
  Q_OBJECT
 private slots:
  void installationRightJacobianAgainstFiniteDifferences() {
    Rng rng(3);
    for (int k = 0; k < 20; ++k) {
      const Vec3 a = randomVec(rng, k < 10 ? 20.0 * units::kArcmin : 5.0 * units::kDeg);
      const Mat3 G = installationRightJacobian(a);
      const double h = 1e-6;
      for (int j = 0; j < 3; ++j) {
        Vec3 p = a, m = a;
        p[j] += h;
        m[j] -= h;
        // C_m_s(a + d) = C_m_s(a) Exp(G d): the column is log(C(a)^T C(a +- h e_j)) / (2h).
        const Vec3 col = (dcmToRotvec(installationDcm(a).transpose() * installationDcm(p)) -
                          dcmToRotvec(installationDcm(a).transpose() * installationDcm(m))) /
                         (2 * h);
        QVERIFY2((col - G.col(j)).norm() < 1e-8,
                 qPrintable(QString("k %1 column %2: %3").arg(k).arg(j).arg((col - G.col(j)).norm())));
      }
    }
  }

  void attitudeJacobianAgainstFiniteDifferences() {
    // The measurement a state x produces: C_n_m = Rot(phi) C_hat, alpha = alpha_hat + d_alpha,
    // seen dt earlier along the rate w. z(x) from the model at the hat point must be H x (+ the
    // offset column times d_dt) to first order; checked by central differences.
    Rng rng(5);
    for (int k = 0; k < 20; ++k) {
      const Mat3 Chat = rotvecToDcm(randomVec(rng, 1.0));
      const Vec3 ahat = randomVec(rng, k < 10 ? 20.0 * units::kArcmin : 3.0 * units::kDeg);
      const Vec3 w = randomVec(rng, 10.0 * units::kDeg);
      const double d0 = 0.02;
      auto measured = [&](const Eigen::Matrix<double, 16, 1>& x) {
        const Mat3 C = rotvecToDcm(x.segment<3>(kPhi)) * Chat;
        const Mat3 C_s_n =
            installationDcm(ahat + x.segment<3>(kAlpha)).transpose() * rotvecToDcm(w * (d0 + x[15])) * C.transpose();
        return Mat3(C_s_n.transpose());
      };
      Vec3 z0;
      Eigen::Matrix<double, 3, kNumStates> H;
      attitudeModel(measured(Eigen::Matrix<double, 16, 1>::Zero()), Chat, ahat, w * d0, z0, H);
      QVERIFY(z0.norm() < 1e-12);
      const Vec3 hd = installationDcm(ahat).transpose() * w;  // the engine's offset column
      const double h = 1e-6;
      for (int j = 0; j < 16; ++j) {
        if (j >= kDv && j < kAlpha) continue;  // no dependence: H is zero there (checked below)
        Eigen::Matrix<double, 16, 1> xp = Eigen::Matrix<double, 16, 1>::Zero(), xm = xp;
        const double hj = j == 15 ? 1e-5 : h;
        xp[j] = hj;
        xm[j] = -hj;
        Vec3 zp, zm;
        Eigen::Matrix<double, 3, kNumStates> dummy;
        attitudeModel(measured(xp), Chat, ahat, w * d0, zp, dummy);
        attitudeModel(measured(xm), Chat, ahat, w * d0, zm, dummy);
        const Vec3 fd = (zp - zm) / (2 * hj);
        const Vec3 an = j == 15 ? hd : Vec3(H.col(j));
        QVERIFY2((fd - an).norm() < 1e-7 * std::max(1.0, an.norm()),
                 qPrintable(QString("k %1 state %2: fd (%3 %4 %5) H (%6 %7 %8)")
                                .arg(k)
                                .arg(j)
                                .arg(fd.x())
                                .arg(fd.y())
                                .arg(fd.z())
                                .arg(an.x())
                                .arg(an.y())
                                .arg(an.z())));
      }
      QVERIFY((H.block<3, 9>(0, kDv).isZero()));
    }
  }

  void delayedStarJacobianAgainstFiniteDifferences() {
    Rng rng(8);
    for (int k = 0; k < 20; ++k) {
      const Mat3 C = rotvecToDcm(randomVec(rng, 1.0));
      const Vec3 a = randomVec(rng, 20.0 * units::kArcmin);
      const Vec3 w = randomVec(rng, 15.0 * units::kDeg);
      const Vec3 r_n = randomVec(rng, 1.0).normalized();
      const double d = 0.03 * rng.normal(), h = 1e-6;
      Vec3 an;
      delayedStar(r_n, C, a, w, d, &an);
      const Vec3 fd = (delayedStar(r_n, C, a, w, d + h) - delayedStar(r_n, C, a, w, d - h)) / (2 * h);
      QVERIFY2((fd - an).norm() < 1e-8 * std::max(1.0, an.norm()), qPrintable(QString::number((fd - an).norm())));
      // And it is the star measurement the filter predicts for C_n_m Rot(-w d) (the engine's use).
      Vec3 rp;
      Eigen::Matrix<double, 3, kNumStates> H3;
      CalibrationFilter f(Site{}, FilterConfig{});
      f.starModel(r_n, Mat3(C * rotvecToDcm(-w * d)), a, rp, H3);
      QVERIFY((rp - delayedStar(r_n, C, a, w, d)).norm() < 1e-14);
    }
  }

  void attitudeFramesCalibrateAStaticThenTurningEngine() {
    // The engine alone: true attitude frames with noise, the paper's group-1 IMU and plan. The
    // installation is found from attitude frames as from stars.
    Scenario sc = Scenario::preset("paper-group1");
    sc.star.starsPerFrame = 3;
    Simulator sim(sc, 4);
    CalibrationEngine eng(sim.engineConfig());
    Rng rng(9);
    ImuSample s;
    const double sig = 2.0 * units::kArcsec;
    Mat3 cov = Mat3::Identity() * sig * sig;
    cov(2, 2) = std::pow(20.0 * units::kArcsec, 2);  // weak roll about the boresight
    while (sim.next(s)) {
      eng.addImu(s);
      if (sim.starFrameDue()) {
        const auto& infos = eng.addStars(attitudeFrame(sim, s.t, rng, Vec3(sig, sig, 20.0 * units::kArcsec), cov));
        QCOMPARE(int(infos.size()), 1);
        QCOMPARE(infos[0].dof, 3);
      }
      if (sim.velocityDue()) eng.addVelocityReference(sim.velocityReference(), sc.zeroVelocitySigma);
    }
    const Estimate e = eng.estimate();
    for (int i = kAlpha; i < kAlpha + 3; ++i) {
      const double err = e.x[i] - sim.truth().installation[i - kAlpha];
      QVERIFY2(std::abs(err) < 3.0 * e.sigma[i] && e.sigma[i] < 10.0 * units::kArcsec,
               qPrintable(QString("alpha %1: error %2\" sigma %3\"")
                              .arg(i - kAlpha)
                              .arg(err / units::kArcsec)
                              .arg(e.sigma[i] / units::kArcsec)));
    }
    QVERIFY(eng.counters().attitudesUsed > 900);
    QCOMPARE(eng.counters().attitudesRejected, std::uint64_t(0));
    QVERIFY(!e.hasTimeOffset);
  }

  void isotropicTrackerSigmaIsOverconfident() {
    // A tracker that states one sigma for all axes (the cross-boresight 2") while its roll is
    // 20": the filter trusts the roll of every frame and alpha comes out overconfident. With the
    // true covariance it is consistent.
    const int n = 20;
    Vec3 honest = Vec3::Zero(), iso = Vec3::Zero(), sh = Vec3::Zero(), si = Vec3::Zero();
    for (int k = 0; k < n; ++k) {
      Vec3 s1, s2;
      honest += attitudeRun(40 + k, Vec3(2.0, 2.0, 20.0), &s1).cwiseAbs2();
      iso += attitudeRun(40 + k, Vec3(2.0, 2.0, 2.0), &s2).cwiseAbs2();
      sh += s1;
      si += s2;
    }
    honest /= n;
    iso /= n;
    qInfo("alpha NEES over %d runs: true covariance (%.2f %.2f %.2f), isotropic 2\" (%.2f %.2f %.2f)", n, honest.x(),
          honest.y(), honest.z(), iso.x(), iso.y(), iso.z());
    qInfo("alpha mean sigma: true covariance (%.3f %.3f %.3f)\", isotropic (%.3f %.3f %.3f)\"",
          sh.x() / n / units::kArcsec, sh.y() / n / units::kArcsec, sh.z() / n / units::kArcsec,
          si.x() / n / units::kArcsec, si.y() / n / units::kArcsec, si.z() / n / units::kArcsec);
    for (int i = 0; i < 3; ++i) QVERIFY2(honest[i] > 0.4 && honest[i] < 2.0, qPrintable(QString::number(honest[i])));
    QVERIFY2(iso.maxCoeff() > 3.0, qPrintable(QString::number(iso.maxCoeff())));
  }

  void attitudeFramesConvergeFromDegrees() {
    // Installation errors of degrees (prior sigma = the error): the iterated update on the exact
    // eq. (1) model converges from attitude frames as from stars.
    for (double deg : {1.0, 5.0}) {
      const Vec3 inst = Vec3(1.0, -1.0, 2.0) * deg * units::kDeg;
      Vec3 sig;
      const Vec3 z = attitudeRun(77, Vec3(2.0, 2.0, 20.0), &sig, nullptr, &inst);
      qInfo("installation (%g, %g, %g) deg: alpha error/sigma (%.2f %.2f %.2f), sigma (%.2f %.2f %.2f)\"", deg, -deg,
            2 * deg, z.x(), z.y(), z.z(), sig.x() / units::kArcsec, sig.y() / units::kArcsec, sig.z() / units::kArcsec);
      QVERIFY2(z.cwiseAbs().maxCoeff() < 3.0 && sig.maxCoeff() < 5.0 * units::kArcsec,
               qPrintable(QString::number(deg)));
    }
  }

  void wahbaAttitudeCovarianceIsHonest() {
    // What the simulated tracker sends (SimDevice, --star-output attitude): the Wahba attitude of
    // a frame's stars and (sum (I - u u^T) / sigma^2)^-1. Its NEES against the truth is 1.
    Scenario sc = Scenario::preset("paper-group1");
    sc.star.starsPerFrame = 3;
    Simulator sim(sc, 12);
    ImuSample s;
    double nees = 0, roll = 0, cross = 0;
    int n = 0;
    while (sim.next(s)) {
      if (!sim.starFrameDue()) continue;
      const StarFrame f = sim.starFrame();
      if (f.stars.size() < 2) continue;
      std::vector<Vec3> b, r;
      std::vector<double> w;
      Mat3 info = Mat3::Zero();
      for (const StarMeasurement& m : f.stars) {
        b.push_back(m.r_s);
        r.push_back(m.r_n);
        w.push_back(1.0 / (m.sigmaX * m.sigmaX));
        info += (Mat3::Identity() - m.r_s * m.r_s.transpose()) / (m.sigmaX * m.sigmaX);
      }
      const Mat3 C_n_s = wahba(b, r, w);
      const Mat3 C_s_n_true = installationDcm(sim.truth().installation).transpose() * sim.trueAttitude().transpose();
      const Vec3 e = dcmToRotvec(C_n_s.transpose() * C_s_n_true.transpose());
      nees += e.dot(info * e);
      const Mat3 cov = info.inverse();
      roll += std::sqrt(cov(2, 2));
      cross += std::sqrt(0.5 * (cov(0, 0) + cov(1, 1)));
      ++n;
    }
    nees /= 3.0 * n;
    qInfo("%d frames: NEES per axis %.3f; mean sigma roll %.2f\", cross %.2f\"", n, nees, roll / n / units::kArcsec,
          cross / n / units::kArcsec);
    QVERIFY2(nees > 0.9 && nees < 1.1, qPrintable(QString::number(nees)));
  }

  void attitudeUpdateCarriesTheImuModelStates_data() {
    QTest::addColumn<int>("iterations");
    QTest::newRow("EKF") << 1;
    QTest::newRow("iterated") << 10;
  }
  void attitudeUpdateCarriesTheImuModelStates() {
    // The attitude update of a filter with the IMU model's 15 extra states (Kg, Ka) against the
    // same update done over the whole 30-state vector and covariance (H padded with zeros): the
    // block update must give the same x and P. Without the extras' part the Kg/Ka rows stay put.
    QFETCH(int, iterations);
    FilterConfig fc;
    fc.layout = StateLayout(model_term::kScaleMisalignment);
    const int n = fc.layout.size(), na = fc.layout.extras();
    fc.p0SigmaExtra = Eigen::VectorXd::Constant(na, 1e-4);
    CalibrationFilter f(Site{}, fc);
    Rng rng(11);
    Eigen::MatrixXd L = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j <= i; ++j) L(i, j) = rng.normal() * (i == j ? 1.0 : 0.3);
    Eigen::VectorXd scale(n);
    for (int i = 0; i < n; ++i) scale[i] = i < kNumStates ? 30.0 * units::kArcsec : 1e-4;
    const Eigen::MatrixXd P0 = scale.asDiagonal() * (L * L.transpose()) * scale.asDiagonal();
    Eigen::VectorXd x0 = Eigen::VectorXd::Zero(n);
    for (int i = kNumStates; i < n; ++i) x0[i] = rng.normal() * 1e-5;
    f.setFull(x0, P0);
    const Mat3 C = rotvecToDcm(Vec3(0.3, -0.2, 1.1));
    const Vec3 alpha = Vec3(0.01, -0.02, 0.015);
    const Mat3 C_n_s_true = C * installationDcm(alpha + Vec3(20, -10, 60) * units::kArcsec) *
                            rotvecToDcm(Vec3(3, 1, -2) * units::kArcsec).transpose();
    const AugModel<3> model = [&](const Eigen::Matrix<double, kNumStates + 1, 1>& xi, Eigen::Vector3d& y,
                                  Eigen::Matrix<double, 3, kNumStates + 1>& H) {
      Eigen::Matrix<double, 3, kNumStates> H3;
      attitudeModel(C_n_s_true, rotvecToDcm(xi.segment<3>(kPhi)) * C, alpha + xi.segment<3>(kAlpha), Vec3::Zero(), y,
                    H3);
      H.leftCols<kNumStates>() = H3;
      H.col(kNumStates).setZero();
    };
    const Mat3 R = Mat3(Vec3(4, 4, 400).asDiagonal()) * units::kArcsec * units::kArcsec;
    const UpdateInfo info = augmentedUpdate<3>(f, nullptr, model, R, 0.0, iterations);
    QVERIFY(info.accepted);
    // The same iterated update over all n states.
    Eigen::VectorXd xi = x0;
    Eigen::Vector3d y;
    Eigen::Matrix<double, 3, kNumStates + 1> H16;
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(3, n);
    auto linearise = [&]() {
      Eigen::Matrix<double, kNumStates + 1, 1> x16 = Eigen::Matrix<double, kNumStates + 1, 1>::Zero();
      x16.head<kNumStates>() = xi.head<kNumStates>();
      model(x16, y, H16);
      H.leftCols<kNumStates>() = H16.leftCols<kNumStates>();
    };
    linearise();
    Eigen::MatrixXd K;
    for (int it = 0; it < iterations; ++it) {
      const Eigen::Matrix3d S = H * P0 * H.transpose() + R;
      K = P0 * H.transpose() * S.inverse();
      const Eigen::VectorXd xn = x0 + K * (y - H * (x0 - xi));
      const double step = std::max((xn - xi).segment<3>(kPhi).cwiseAbs().maxCoeff(),
                                   (xn - xi).segment<3>(kAlpha).cwiseAbs().maxCoeff());
      xi = xn;
      if (it + 1 >= iterations || step < 1e-9) break;
      linearise();
    }
    const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
    const Eigen::MatrixXd P = (I - K * H) * P0 * (I - K * H).transpose() + K * R * K.transpose();
    const StateVecX xf = f.fullX();
    const StateMatX Pf = f.fullP();
    const double dx = (Eigen::VectorXd(xf) - xi).cwiseQuotient(P0.diagonal().cwiseSqrt()).cwiseAbs().maxCoeff();
    const double dp = (Eigen::MatrixXd(Pf) - P).cwiseAbs().maxCoeff() / P0.diagonal().maxCoeff();
    QVERIFY2(dx < 1e-9, qPrintable(QString("x differs by %1 sigma").arg(dx)));
    QVERIFY2(dp < 1e-9, qPrintable(QString("P differs by %1 of its largest variance").arg(dp)));
    // And the extras did move (the check above is not vacuous).
    QVERIFY((Eigen::VectorXd(xf).tail(na) - x0.tail(na)).cwiseAbs().maxCoeff() > 1e-7);
  }

  void attitudeFramesCalibrateTheWholeImuModel() {
    // An attitude-output tracker (STAR_ATTITUDE) with model scale_misalignment: the paper's two-axis
    // plan, Kg and Ka drawn from their stated sigma; every one of the 30 states ends within 4 sigma.
    Scenario sc = Scenario::preset("paper-group1");
    sc.model.model = ImuModel::ScaleMisalignment;
    sc.truth = TruthMode::Drawn;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        sc.imu.errors.Kg(i, j) = i == j ? 100e-6 : 100 * units::kArcsec;
        if (j <= i) sc.imu.errors.Ka(i, j) = i == j ? 100e-6 : 100 * units::kArcsec;
      }
    Simulator sim(sc, 21);
    const EngineConfig cfg = sim.engineConfig();
    CalibrationEngine eng(cfg);
    Rng rng(22);
    const double sig = 2.0 * units::kArcsec;
    Mat3 cov = Mat3::Identity() * sig * sig;
    cov(2, 2) = std::pow(20.0 * units::kArcsec, 2);
    ImuSample s;
    while (sim.next(s)) {
      eng.addImu(s);
      if (sim.starFrameDue()) eng.addStars(attitudeFrame(sim, s.t, rng, Vec3(sig, sig, 20.0 * units::kArcsec), cov));
      if (sim.velocityDue()) eng.addVelocityReference(sim.velocityReference(), sc.zeroVelocitySigma);
    }
    QVERIFY(eng.counters().attitudesUsed > 900);
    const Estimate e = eng.estimate();
    const StateLayout& L = e.layout;
    QCOMPARE(L.size(), 30);
    Eigen::VectorXd truth(L.extras());
    forEachImuState(L, sim.truth().imu, [&](int k, double v) { truth[k - kNumStates] = v; });
    QString bad;
    int reduced = 0;
    for (int k = 0; k < L.extras(); ++k) {
      const double z = (e.xExtra[k] - truth[k]) / e.sigmaExtra[k];
      if (!(std::abs(z) < 4.0))
        bad += QString(" %1 %2 sigma").arg(QString::fromLatin1(L.name(kNumStates + k).data())).arg(z);
      if (e.sigmaExtra[k] < 0.5 * cfg.filter.p0SigmaExtra[k]) ++reduced;
    }
    qInfo("attitude frames, model scale_misalignment on paper-group1's plan: %d of 15 Kg/Ka sigmas halved", reduced);
    QVERIFY2(bad.isEmpty(), qPrintable("outside 4 sigma:" + bad));
    // The attitudes did inform the model: the paper's two turns halve 8 of the 15 sigmas (the rest
    // need the turns this plan lacks); none would move if the update left the extra states alone.
    QVERIFY2(reduced >= 6, qPrintable(QString("%1 of 15 sigmas halved").arg(reduced)));
  }

  void timeOffsetSwitch() {
    // Off for the paper presets and simulations, on with filter.time_offset_state true; the
    // JSON round-trips; a bad sigma names the field.
    const Scenario p = Scenario::preset("paper-group1");
    QVERIFY(!p.filter.timeOffsetState.has_value());
    QVERIFY(!engineConfigFor(p, Mat3::Identity()).timeOffset.enabled);
    nlohmann::json j = p.toJson();
    QVERIFY(!j["filter"].contains("time_offset_state"));
    j["filter"]["time_offset_state"] = true;
    j["filter"]["time_offset_sigma_ms"] = 20;
    const Scenario on = Scenario::fromJson(j, "scenario");
    const EngineConfig c = engineConfigFor(on, Mat3::Identity());
    QVERIFY(c.timeOffset.enabled);
    QCOMPARE(c.timeOffset.sigma0, 0.02);
    QCOMPARE(Scenario::fromJson(on.toJson(), "scenario").filter.timeOffsetState.value_or(false), true);
    CalibrationEngine e(c);
    QVERIFY(e.estimate().hasTimeOffset);
    QCOMPARE(e.estimate().timeOffsetSigma, 0.02);
    j["filter"]["time_offset_sigma_ms"] = -1;
    try {
      Scenario::fromJson(j, "scenario");
      QFAIL("a negative sigma was accepted");
    } catch (const InputError& err) {
      QVERIFY2(std::string(err.what()).find("filter.time_offset_sigma_ms") != std::string::npos, err.what());
    }
  }

  void timeOffsetOffLeavesTheFifteenStatePathBitForBit() {
    // TimeOffsetConfig disabled: the engine is the 15-state filter exactly (same P, bit for bit,
    // as an engine that never heard of it); enabled with a tiny sigma it agrees closely.
    Scenario sc = Scenario::preset("paper-group1");
    sc.plan.segments.resize(3);  // hold, heading turn, hold to 500 s
    Simulator a(sc, 2), b(sc, 2), c(sc, 2);
    EngineConfig cfg = a.engineConfig();
    CalibrationEngine e1(cfg);
    cfg.timeOffset.enabled = false;
    cfg.timeOffset.sigma0 = 1.0;
    CalibrationEngine e2(cfg);
    cfg.timeOffset.enabled = true;
    cfg.timeOffset.sigma0 = 1e-9;
    CalibrationEngine e3(cfg);
    ImuSample s1, s2, s3;
    while (a.next(s1) && b.next(s2) && c.next(s3)) {
      e1.addImu(s1);
      e2.addImu(s2);
      e3.addImu(s3);
      if (a.starFrameDue()) {
        e1.addStars(a.starFrame());
        e2.addStars(b.starFrame());
        e3.addStars(c.starFrame());
      }
      if (a.velocityDue()) {
        e1.addVelocityReference(a.velocityReference(), sc.zeroVelocitySigma);
        e2.addVelocityReference(b.velocityReference(), sc.zeroVelocitySigma);
        e3.addVelocityReference(c.velocityReference(), sc.zeroVelocitySigma);
      }
    }
    QVERIFY(e1.covariance() == e2.covariance());
    QVERIFY(e1.estimate().x == e2.estimate().x);
    const StateVec s1v = e1.estimate().sigma, s3v = e3.estimate().sigma;
    // Not bit for bit: with the state on, the star update's second-order R term uses the
    // covariance of the sensor-to-sky rotation instead of the separate phi and alpha traces
    // (engine.cpp, offsetStarUpdate), which differs while phi_U and alpha_z are still one.
    for (int i = 0; i < kNumStates; ++i)
      QVERIFY2(std::abs(s3v[i] / s1v[i] - 1.0) < 1e-2,
               qPrintable(QString("%1: %2 vs %3").arg(i).arg(s1v[i]).arg(s3v[i])));
    QVERIFY(e3.estimate().hasTimeOffset);
    QVERIFY(std::abs(e3.estimate().timeOffset) < 1e-6);
  }
};

QTEST_APPLESS_MAIN(TstTrackerUpdates)
#include "tst_tracker_updates.moc"
