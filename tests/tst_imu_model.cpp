// SPDX-License-Identifier: GPL-3.0-or-later
// The whole IMU model (model "scale_misalignment", issue 27): the state-layout table, the
// compensation of raw samples and its Jacobian, the error model's columns for Kg and Ka (and the
// eps/nabla columns they change) against finite differences of the engine's own mechanization, and
// a bounded Monte Carlo of the 30-state NEES.
#include <QtTest>

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "chi2.h"
#include "engine.h"
#include "imu_model.h"
#include "pipeline/simulation_run.h"
#include "random.h"
#include "run_result.h"
#include "simulator.h"
#include "states.h"
#include "units.h"

using namespace starcal;
using units::kArcsec;
using units::kDeg;

namespace {

const StateLayout kSm(model_term::kScaleMisalignment);

QString name(const StateLayout& L, int i) {
  const std::string_view n = L.name(i);
  return QString::fromLatin1(n.data(), static_cast<int>(n.size()));
}

/// A short plan that turns about three axes from a tilted attitude, so that every column of Kg and
/// Ka is excited (the body rate and the specific force have all three components in m).
Scenario turningScenario() {
  Plan p;
  p.initialAttitude = Euler{20 * kDeg, -35 * kDeg, 30 * kDeg};
  Segment h;
  h.type = SegmentType::Hold;
  h.duration = 3;
  Segment r;
  r.type = SegmentType::Rotate;
  r.axis = Vec3(1.0, 2.0, 3.0).normalized();
  r.axisName = "x";
  r.rate = 12 * kDeg;
  r.duration = 4;
  Segment r2 = r;
  r2.axis = Vec3(-2.0, 1.0, 0.5).normalized();
  r2.rate = 9 * kDeg;
  r2.duration = 3;
  p.segments = {h, r, h, r2, h};
  Scenario sc = Scenario::preset("paper-group1");
  sc.imu.arw.setZero();
  sc.imu.vrw.setZero();
  sc.misalignment.setZero();
  sc.model.model = ImuModel::ScaleMisalignment;
  sc.plan = p;
  return sc;
}

/// An engine over kSm fed the IMU samples of sc (no star, no velocity update): its attitude and
/// velocity at the end, and (when phi is given) the product of its transitions over kSm,
/// [Phi11 B; 0 I] interval by interval.
struct Ran {
  Mat3 C = Mat3::Identity();
  Vec3 v = Vec3::Zero();
};
Ran runEngine(const Scenario& sc, const ImuErrors& estimate, bool blocks, Eigen::MatrixXd* phi) {
  Simulator sim(sc, 1);
  EngineConfig cfg = sim.engineConfig();
  cfg.C_n_m0 = sim.trueAttitude();
  cfg.imu0 = estimate;
  CalibrationEngine eng(cfg);
  const int n = kSm.size();
  if (phi) *phi = Eigen::MatrixXd::Identity(n, n);
  std::vector<ImuSample> buf;
  ImuSample s;
  std::uint64_t props = 0;
  auto collect = [&]() {
    if (!phi || eng.counters().propagations == props) return;
    props = eng.counters().propagations;
    Eigen::MatrixXd step = Eigen::MatrixXd::Identity(n, n);
    step.topLeftCorner<kNumStates, kNumStates>() = eng.filter().lastPhi();
    step.block(0, kNumStates, 6, n - kNumStates) = eng.filter().lastPhiExtra();
    *phi = step * *phi;
  };
  while (sim.next(s)) {
    if (!blocks) {
      eng.addImu(s);
      collect();
      continue;
    }
    buf.push_back(s);
    if (buf.size() == 25) {
      eng.addImuBlock(buf.data(), buf.size());
      buf.clear();
    }
  }
  if (!buf.empty()) eng.addImuBlock(buf.data(), buf.size());
  return {eng.attitude(), eng.velocity()};
}

/// Sets the entry of an IMU error (truth) that state i of kSm stands for.
void setState(ImuErrors& e, int i, double v) {
  forEachImuState(kSm, e, [&](int k, double& x) {
    if (k == i) x = v;
  });
}

}  // namespace

class TstImuModel : public QObject {
  Q_OBJECT
 private slots:
  void layoutTableDeclaresEveryStateOnce() {
    const StateLayout paper;
    QCOMPARE(paper.size(), kNumStates);
    QCOMPARE(kSm.size(), 30);
    QCOMPARE(kSm.kg(), 15);
    QCOMPARE(kSm.ka(), 24);
    QCOMPARE(kSm.modelName(), std::string("scale_misalignment"));
    const char* names[15] = {"Kg_xx", "Kg_xy", "Kg_xz", "Kg_yx", "Kg_yy", "Kg_yz", "Kg_zx", "Kg_zy",
                             "Kg_zz", "Ka_xx", "Ka_yx", "Ka_yy", "Ka_zx", "Ka_zy", "Ka_zz"};
    for (int k = 0; k < 15; ++k) {
      const int i = kNumStates + k;
      QCOMPARE(name(kSm, i), QString(names[k]));
      QCOMPARE(kSm.index(names[k]), i);
      const bool diag = names[k][3] == names[k][4];
      QCOMPARE(QString::fromLatin1(kSm.unit(i).data(), static_cast<int>(kSm.unit(i).size())),
               QString(diag ? "ppm" : "arcsec"));
      QVERIFY(kSm.info(i).sigma0 > 0);
    }
    // The paper's 15 keep their names, units and factors.
    for (int i = 0; i < kNumStates; ++i) {
      QCOMPARE(kSm.name(i), kStateNames[static_cast<std::size_t>(i)]);
      QCOMPARE(kSm.scale(i), stateScale(i));
      QCOMPARE(paper.index(kStateNames[static_cast<std::size_t>(i)]), i);
    }
    QCOMPARE(paper.index("Kg_xx"), -1);
    QCOMPARE(stateIndex("Kg_xx"), -1);
  }

  void compensationInvertsTheRawModel() {
    Rng rng(3);
    for (int trial = 0; trial < 20; ++trial) {
      ImuErrors e;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          e.Kg(i, j) = rng.normal() * 2e-3;
          if (j <= i) e.Ka(i, j) = rng.normal() * 2e-3;
        }
      const Vec3 th(rng.normal() * 1e-3, rng.normal() * 1e-3, rng.normal() * 1e-3);
      const Vec3 dv(rng.normal() * 0.1, rng.normal() * 0.1, 0.098 + rng.normal() * 0.01);
      const Vec3 eps(1e-6, -2e-6, 3e-6), nabla(5e-4, -3e-4, 2e-4);
      const double h = 0.01;
      const Vec3 rawTh = rawGyro(e, th, dv) + eps * h;
      const Vec3 rawDv = rawAccel(e, dv, Vec3::Zero(), Mat3::Zero()) + nabla * h;
      ImuCompensation c(e);
      Vec3 thc, dvc;
      c.apply(rawTh, rawDv, h, eps, nabla, thc, dvc);
      QVERIFY((thc - th).norm() < 1e-15);
      QVERIFY((dvc - dv).norm() < 1e-15);
    }
  }

  void compensationJacobianAgainstFiniteDifferences() {
    // The error model's inputs: with the estimate E and the truth E + d (d = the state), the
    // compensated rate and specific force err by
    //   dw = (I + Kg_hat)^-1 (dKg w + d_eps),  df = (I + Ka_hat)^-1 (dKa f + d_nabla)
    // (docs/algorithm.md, "The whole IMU model"). Central differences of ImuCompensation::apply.
    Rng rng(11);
    ImuErrors est;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        est.Kg(i, j) = rng.normal() * 3e-3;
        if (j <= i) est.Ka(i, j) = rng.normal() * 3e-3;
      }
    const Vec3 w(0.2, -0.15, 0.3), f(1.5, -2.0, 9.3);
    const double h = 0.01, d = 1e-6;
    ImuCompensation c(est);
    const Mat3& Gi = c.gyroInverse();
    const Mat3& Ai = c.accelInverse();
    double worst = 0.0;
    for (int i = kNumStates; i < kSm.size(); ++i) {
      auto compensated = [&](double delta, Vec3& thc, Vec3& dvc) {
        ImuErrors truth = est;
        double base = 0.0;
        forEachImuState(kSm, est, [&](int k, const double& x) {
          if (k == i) base = x;
        });
        setState(truth, i, base + delta);
        ImuCompensation cc(est);
        cc.apply(rawGyro(truth, w * h, f * h), rawAccel(truth, f * h, Vec3::Zero(), Mat3::Zero()), h, Vec3::Zero(),
                 Vec3::Zero(), thc, dvc);
      };
      Vec3 tp, vp, tm, vm;
      compensated(d, tp, vp);
      compensated(-d, tm, vm);
      const Vec3 fdW = (tp - tm) / (2 * d * h), fdF = (vp - vm) / (2 * d * h);
      Vec3 anW = Vec3::Zero(), anF = Vec3::Zero();
      const int k = i - kNumStates;
      if (k < 9) {
        anW = Gi.col(k / 3) * w[k % 3];
      } else {
        const int rows[6] = {0, 1, 1, 2, 2, 2}, cols[6] = {0, 0, 1, 0, 1, 2};
        anF = Ai.col(rows[k - 9]) * f[cols[k - 9]];
      }
      const double err =
          std::max((fdW - anW).norm() / std::max(w.norm(), 1e-12), (fdF - anF).norm() / std::max(f.norm(), 1e-12));
      worst = std::max(worst, err);
      QVERIFY2(
          err < 1e-6,
          qPrintable(QString("%1: finite difference and Jacobian differ by %2 (relative)").arg(name(kSm, i)).arg(err)));
    }
    qInfo("compensation Jacobian: worst relative difference %.2e", worst);
  }

  void transitionColumnsAgainstMechanization_data() {
    QTest::addColumn<bool>("blocks");
    QTest::addColumn<bool>("withEstimate");
    QTest::newRow("samples, zero estimate") << false << false;
    QTest::newRow("samples, estimate 3 % / 3000 arcsec") << false << true;
    QTest::newRow("sample blocks, estimate") << true << true;
  }
  void transitionColumnsAgainstMechanization() {
    // Perturb the truth of one state at a time (Kg, Ka, and eps, nabla whose columns pass through
    // the inverses), run the engine's own compensation and mechanization over the turning plan, and
    // compare the attitude and velocity errors with the product of the engine's transitions
    // (the error model's columns, CalibrationFilter::lastPhiExtra) applied to the perturbation.
    QFETCH(bool, blocks);
    QFETCH(bool, withEstimate);
    const Scenario sc = turningScenario();
    ImuErrors est;
    if (withEstimate) {
      Rng rng(21);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          est.Kg(i, j) = rng.uniform(-1, 1) * (i == j ? 3e-2 : 3000 * kArcsec);
          if (j <= i) est.Ka(i, j) = rng.uniform(-1, 1) * (i == j ? 3e-2 : 3000 * kArcsec);
        }
    }
    Eigen::MatrixXd Phi;
    Scenario base = sc;
    base.imu.errors = est;  // truth = estimate: the states are zero
    (void)runEngine(base, est, false, &Phi);
    std::vector<int> states;
    for (int k = kEps; k < kNabla + 3; ++k) states.push_back(k);
    for (int k = kNumStates; k < kSm.size(); ++k) states.push_back(k);
    double worstPhi = 0.0, worstDv = 0.0;
    for (int i : states) {
      const double d = i < kNabla
                           ? 0.5 * units::kDegPerHour
                           : (i < kNumStates ? 100 * units::kMicroG : (kSm.unit(i) == "ppm" ? 1e-4 : 20 * kArcsec));
      auto perturbed = [&](double delta) {
        Scenario p = base;
        if (i < kNabla)
          p.imu.gyroBias[i - kEps] += delta;
        else if (i < kNumStates)
          p.imu.accelBias[i - kNabla] += delta;
        else {
          double x0 = 0.0;
          forEachImuState(kSm, p.imu.errors, [&](int k, const double& x) {
            if (k == i) x0 = x;
          });
          setState(p.imu.errors, i, x0 + delta);
        }
        return runEngine(p, est, blocks, nullptr);
      };
      const Ran a = perturbed(d), b = perturbed(-d);
      const Vec3 fdPhi = attitudeError(a.C, b.C) / (2 * d);
      const Vec3 fdDv = (a.v - b.v) / (2 * d);
      const Vec3 anPhi = Phi.col(i).segment<3>(kPhi), anDv = Phi.col(i).segment<3>(kDv);
      const double ePhi = (fdPhi - anPhi).norm() / std::max(anPhi.norm(), 1e-300);
      const double eDv = (fdDv - anDv).norm() / std::max(anDv.norm(), 1e-300);
      worstPhi = std::max(worstPhi, ePhi);
      worstDv = std::max(worstDv, eDv);
      QVERIFY2(anPhi.norm() > 0 && anDv.norm() > 0, qPrintable(name(kSm, i) + ": a zero column"));
      QVERIFY2(ePhi < 0.005 && eDv < 0.005,
               qPrintable(QString("%1: finite difference (phi %2 %3 %4, dV %5 %6 %7) and Phi's column (phi %8 %9 "
                                  "%10, dV %11 %12 %13) differ by %14 / %15 (relative)")
                              .arg(name(kSm, i))
                              .arg(fdPhi.x())
                              .arg(fdPhi.y())
                              .arg(fdPhi.z())
                              .arg(fdDv.x())
                              .arg(fdDv.y())
                              .arg(fdDv.z())
                              .arg(anPhi.x())
                              .arg(anPhi.y())
                              .arg(anPhi.z())
                              .arg(anDv.x())
                              .arg(anDv.y())
                              .arg(anDv.z())
                              .arg(ePhi)
                              .arg(eDv)));
    }
    qInfo("transition columns: worst relative difference phi %.2e, dV %.2e", worstPhi, worstDv);
  }

  void aWrongColumnFailsTheCheck() {
    // The check above can fail: the same comparison with the Kg columns' sign flipped (the error
    // model of the opposite convention, w_meas = (I - Kg) w) disagrees by about 200 %.
    const Scenario sc = turningScenario();
    Eigen::MatrixXd Phi;
    (void)runEngine(sc, ImuErrors{}, false, &Phi);
    const int i = kSm.index("Kg_yy");
    const double d = 1e-4;
    Scenario p = sc, m = sc;
    p.imu.errors.Kg(1, 1) = d;
    m.imu.errors.Kg(1, 1) = -d;
    const Ran a = runEngine(p, ImuErrors{}, false, nullptr), b = runEngine(m, ImuErrors{}, false, nullptr);
    const Vec3 fd = attitudeError(a.C, b.C) / (2 * d);
    const Vec3 wrong = -Phi.col(i).segment<3>(kPhi);
    QVERIFY((fd - wrong).norm() / wrong.norm() > 1.5);
  }

  void summaryAndTimeseriesCarryTheNewStates() {
    Scenario sc = Scenario::preset("paper-group1");
    sc.model.model = ImuModel::ScaleMisalignment;
    sc.imu.errors.Kg(0, 0) = 300e-6;
    sc.imu.errors.Ka(2, 1) = 60 * kArcsec;
    Plan p = sc.plan;
    p.segments.resize(std::min<std::size_t>(p.segments.size(), 3));
    sc.plan = p;
    const RunResult r = runSimulation(sc, 1);
    QCOMPARE(r.layout.size(), 30);
    QCOMPARE(static_cast<int>(r.finalEstExtra.size()), 15);
    QCOMPARE(r.finalCovariance.rows(), 30);
    const nlohmann::json j = runSummaryJson(r);
    QCOMPARE(QString::fromStdString(j.at("model").get<std::string>()), QString("scale_misalignment"));
    QVERIFY(j.at("final").contains("Kg_xx"));
    QVERIFY(j.at("final").contains("Ka_zz"));
    QCOMPARE(j.at("final").at("Kg_xx").at("truth").get<double>(), 300.0);
    QVERIFY(std::abs(j.at("final").at("Ka_zy").at("truth").get<double>() - 60.0) < 1e-9);
    QCOMPARE(QString::fromStdString(j.at("final").at("Kg_xx").at("unit").get<std::string>()), QString("ppm"));
    const std::string csv = timeseriesCsv(r);
    const std::string header = csv.substr(0, csv.find('\n'));
    QVERIFY(header.find(",Kg_xx,Kg_xx_truth,Kg_xx_sigma") != std::string::npos);
    QVERIFY(header.find(",Ka_zz,Ka_zz_truth,Ka_zz_sigma") != std::string::npos);
    // The paper's model: no new key, no new column.
    Scenario paper = sc;
    paper.model.model = ImuModel::Paper;
    paper.imu.errors = ImuErrors{};
    const RunResult rp = runSimulation(paper, 1);
    QVERIFY(!runSummaryJson(rp).contains("model"));
    QVERIFY(timeseriesCsv(rp).find("Kg_") == std::string::npos);
  }

  void monteCarloNeesIsConsistent() {
    // 20 runs of the paper's two-axis plan (1000 s) with Kg and Ka drawn per seed from their
    // stated 1-sigma (100 ppm, 100 arcsec): the NEES of the 30 states at the end, e^T P^-1 e,
    // summed over the runs is chi-square with 20 x 30 dof if the filter is consistent.
    Scenario sc = Scenario::preset("paper-group1");
    sc.model.model = ImuModel::ScaleMisalignment;
    sc.truth = TruthMode::Drawn;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        sc.imu.errors.Kg(i, j) = i == j ? 100e-6 : 100 * kArcsec;
        if (j <= i) sc.imu.errors.Ka(i, j) = i == j ? 100e-6 : 100 * kArcsec;
      }
    const int runs = 20, n = 30;
    double sum = 0.0;
    Eigen::VectorXd perState = Eigen::VectorXd::Zero(n);
    for (int k = 0; k < runs; ++k) {
      const RunResult r = runSimulation(sc, 100 + static_cast<std::uint64_t>(k));
      QCOMPARE(r.finalCovariance.rows(), n);
      Eigen::VectorXd e(n);
      e.head<kNumStates>() = r.finalEst - r.finalTruth;
      e.tail(n - kNumStates) = r.finalEstExtra - r.finalTruthExtra;
      QVERIFY(e.allFinite());
      const double nees = e.dot(r.finalCovariance.ldlt().solve(e));
      sum += nees;
      perState += e.cwiseQuotient(r.finalCovariance.diagonal().cwiseSqrt()).cwiseAbs2();
    }
    const double lo = chi2Quantile(0.005, runs * n), hi = chi2Quantile(0.995, runs * n);
    qInfo("30-state NEES: mean %.2f over %d runs (99 %% interval of the mean %.2f .. %.2f)", sum / runs, runs,
          lo / runs, hi / runs);
    perState /= runs;
    QString worst;
    for (int i = kNumStates; i < n; ++i) worst += QString(" %1 %2").arg(name(kSm, i)).arg(perState[i], 0, 'f', 2);
    qInfo("mean (error / sigma)^2 of the new states:%s", qPrintable(worst));
    QVERIFY2(sum >= lo && sum <= hi, qPrintable(QString("NEES sum %1 outside [%2, %3]").arg(sum).arg(lo).arg(hi)));
    // No single state far off: chi-square(20) / 20 beyond its 99.9 % quantile is a broken state.
    const double hiState = chi2Quantile(0.999, runs) / runs;
    for (int i = 0; i < n; ++i)
      QVERIFY2(
          perState[i] < hiState,
          qPrintable(QString("%1: mean (error/sigma)^2 %2 above %3").arg(name(kSm, i)).arg(perState[i]).arg(hiState)));
  }
};

QTEST_GUILESS_MAIN(TstImuModel)
#include "tst_imu_model.moc"
