// SPDX-License-Identifier: GPL-3.0-or-later
// `starcal-cli compensate` (issue 27, item 4): a calibration summary's eps, nabla, Kg and Ka applied
// to a device IMU log in its own layout (core/logs/imu_compensate.h), and the summary's
// "imu_calibration" (U, correlations, the compensation model written out; core/run_result.h).
// The done-when check: a simulated device with Kg and Ka errors, its logs calibrated, the IMU log
// compensated with the summary and calibrated again: Kg, Ka, eps and nabla within 3 sigma of zero.
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_test_util.h"
#include "device_log_writer.h"
#include "logs/imu_compensate.h"
#include "logs/log_reader.h"
#include "pipeline/simulation_run.h"
#include "receiver/live_pipeline.h"
#include "run_result.h"
#include "simdevice/sim_device.h"
#include "units.h"

using namespace starcal;
using namespace starcal::live;
using units::kArcsec;

namespace {

std::string slurp(const std::string& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}
void write(const std::string& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

ImuErrors someErrors() {
  ImuErrors e;
  e.Kg << 400e-6, 250 * kArcsec, -200 * kArcsec, -300 * kArcsec, -300e-6, 150 * kArcsec, 220 * kArcsec, -180 * kArcsec,
      250e-6;
  e.Ka << 300e-6, 0, 0, 200 * kArcsec, -200e-6, 0, -250 * kArcsec, 150 * kArcsec, 350e-6;
  return e;
}

/// A summary JSON as runSummaryJson writes it, holding e, eps and nabla as the final estimates.
nlohmann::json summaryOf(const ImuErrors& e, const Vec3& eps, const Vec3& nabla) {
  const StateLayout L(model_term::kScaleMisalignment);
  nlohmann::json fin = nlohmann::json::object();
  for (int k = 0; k < 3; ++k) {
    fin[std::string(kStateNames[kEps + k])] = {{"estimate", eps[k] * stateScale(kEps + k)}};
    fin[std::string(kStateNames[kNabla + k])] = {{"estimate", nabla[k] * stateScale(kNabla + k)}};
  }
  forEachImuState(L, e, [&](int i, const double& v) { fin[std::string(L.name(i))] = {{"estimate", v * L.scale(i)}}; });
  return {{"model", "scale_misalignment"}, {"final", fin}};
}

/// The receiver's scenario: model scale_misalignment, no truth, priors wide enough for the errors.
Scenario receiverScenario() {
  // The real sky's stars (a star log names them by catalogue id) on a plan that turns about all three
  // axes from tilted attitudes, so that every element of Kg and Ka is excited (12 dwells of 50 s).
  Scenario sc = Scenario::preset("sky-wide");
  nlohmann::json segs = nlohmann::json::array();
  const std::pair<const char*, double> turns[] = {{"z", 90},   {"z", 180}, {"x", 45}, {"z", 90}, {"x", -90}, {"y", 45},
                                                  {"z", -180}, {"y", -90}, {"x", 45}, {"y", 45}, {"z", 90}};
  segs.push_back({{"type", "hold"}, {"duration_s", 50.0}});
  for (const auto& [axis, deg] : turns) {
    segs.push_back({{"type", "rotate"},
                    {"axis", axis},
                    {"rate_deg_s", deg > 0 ? 15.0 : -15.0},
                    {"duration_s", std::abs(deg) / 15.0}});
    segs.push_back({{"type", "hold"}, {"duration_s", 50.0}});
  }
  nlohmann::json j = sc.toJson();
  j["plan"] = {{"schema_version", 1}, {"initial_attitude_deg", {0.0, 0.0, 0.0}}, {"segments", segs}};
  sc = Scenario::fromJson(j, "scenario");
  sc.model.model = ImuModel::ScaleMisalignment;
  sc.imu.errors = ImuErrors{};
  // Gyro biases the plan resolves to several sigma (the truth and the prior), so that eps is checked too.
  sc.imu.gyroBias = Vec3(0.05, -0.04, 0.06) * units::kDegPerHour;
  sc.filter.p0GyroScale = Vec3::Constant(500e-6);
  sc.filter.p0AccelScale = Vec3::Constant(500e-6);
  sc.filter.p0GyroMisalignment = Eigen::Matrix<double, 6, 1>::Constant(500 * kArcsec);
  sc.filter.p0AccelMisalignment = Vec3::Constant(500 * kArcsec);
  sc.filter.timeOffsetState = false;  // not yet with the IMU model's states (filter.time_offset_state)
  return Scenario::fromJson(sc.toJson(), "scenario");
}

RunResult calibrate(const Scenario& rx, const ImportOptions& io) {
  ImportedSession imp = importLogs(io, rx);
  LivePipeline p(imp.header);
  for (const Record& rec : imp.records) p.apply(rec);
  p.finish();
  return p.result(false);
}

double estimateOf(const RunResult& r, int i) {
  return i < kNumStates ? r.finalEst[i] : r.finalEstExtra[i - kNumStates];
}
double sigmaOf(const RunResult& r, int i) {
  return i < kNumStates ? r.finalSigma[i] : r.finalSigmaExtra[i - kNumStates];
}

}  // namespace

class TstCompensate : public QObject {
  Q_OBJECT
 private slots:
  void incrementsLogInItsOwnAxesIsInverted() {
    // A KF-GINS log (no header, forward-right-down axes) of raw increments made with rawGyro and
    // rawAccel from known true increments, biases added: compensate gives back the truth.
    QTemporaryDir dir;
    const std::string in = dir.filePath("imu.txt").toStdString(), out = dir.filePath("imu2.txt").toStdString();
    const ImuErrors e = someErrors();
    const Vec3 eps(3e-5, -2e-5, 1e-5), nabla(2e-3, -1e-3, 5e-4);
    const Mat3 frd = parseAxisMap("frd", "test");  // C_m_dev
    const double h = 0.01;
    std::vector<std::pair<Vec3, Vec3>> truth;
    std::string text = "# a comment line\n";
    for (int k = 0; k < 50; ++k) {
      const Vec3 w = Vec3(0.1 * std::sin(0.1 * k), 0.2, -0.3 * std::cos(0.05 * k)) * h;
      const Vec3 f = Vec3(0.5, 0.2 * std::sin(0.7 * k), 9.8) * h;
      truth.emplace_back(w, f);
      const Vec3 g = frd.transpose() * Vec3(rawGyro(e, w, f) + eps * h);
      const Vec3 a = frd.transpose() * Vec3(rawAccel(e, f, Vec3::Zero(), Mat3::Zero()) + nabla * h);
      char buf[256];
      std::snprintf(buf, sizeof buf, "%.3f %.17g %.17g %.17g %.17g %.17g %.17g\n", 100.0 + k * h, g.x(), g.y(), g.z(),
                    a.x(), a.y(), a.z());
      text += buf;
      if (k == 20) text += "\n% another comment\n";
    }
    write(in, text);
    const ImuCalibration cal = imuCalibrationFromSummary(summaryOf(e, eps, nabla), "s.json");
    const CompensateReport rep = compensateImuLog(in, {}, cal, out);
    QCOMPARE(rep.samples, std::uint64_t(50));
    QCOMPARE(rep.lines, std::uint64_t(53));
    QCOMPARE(QString::fromStdString(rep.format), QString("kf-gins"));
    const std::string got = slurp(out);
    QCOMPARE(std::count(got.begin(), got.end(), '\n'), std::count(text.begin(), text.end(), '\n'));
    QVERIFY(got.rfind("# a comment line\n", 0) == 0);
    QVERIFY(got.find("\n\n% another comment\n") != std::string::npos);
    const ImuLog log = readImuLog(out);
    QCOMPARE(log.samples.size(), std::size_t(50));
    double worst = 0.0;
    for (std::size_t k = 0; k < truth.size(); ++k) {
      QCOMPARE(log.samples[k].t_ns, static_cast<std::int64_t>(std::llround((100.0 + k * h) * 1e9)));
      worst = std::max({worst, (log.samples[k].dtheta - truth[k].first).norm() / truth[k].first.norm(),
                        (log.samples[k].dvel - truth[k].second).norm() / truth[k].second.norm()});
    }
    qInfo("worst relative error of the compensated increments: %.3g", worst);
    QVERIFY2(worst < 1e-12, qPrintable(QString::number(worst)));
    // Without the compensation the log is far from the truth (the check can fail).
    const ImuLog raw = readImuLog(in);
    QVERIFY((raw.samples[0].dtheta - truth[0].first).norm() / truth[0].first.norm() > 1e-4);
    // An existing output is never overwritten; the log itself is refused.
    QVERIFY_THROWS_EXCEPTION(InputError, compensateImuLog(in, {}, cal, out));
    QVERIFY_THROWS_EXCEPTION(InputError, compensateImuLog(in, {}, cal, in));
  }

  void ratesLogWithHeaderUnitsAndStatus() {
    // A StarCal table of rates in deg/s and g, with a status column and an axis map given as an option.
    QTemporaryDir dir;
    const std::string in = dir.filePath("r.csv").toStdString(), out = dir.filePath("r2.csv").toStdString();
    const ImuErrors e = someErrors();
    const Vec3 eps(1e-5, 2e-5, -3e-5), nabla(1e-3, 2e-3, -1e-3);
    ImuLogOptions opt;
    opt.axes = parseAxisMap("y,x,-z", "--imu-axes");
    std::string text =
        "# rates\nt[ms],gyro_x[deg/s],gyro_y[deg/s],gyro_z[deg/s],accel_x[g],accel_y[g],accel_z[g],status\n";
    std::vector<std::pair<Vec3, Vec3>> truth;
    for (int k = 0; k < 20; ++k) {
      const Vec3 w(0.01 * k, -0.02, 0.03), f(0.1, 0.2 * std::sin(k), 9.8);
      truth.emplace_back(w, f);
      const Vec3 g = opt.axes->transpose() * Vec3(rawGyro(e, w, f) + eps) / units::kDeg;
      const Vec3 a = opt.axes->transpose() * Vec3(rawAccel(e, f, Vec3::Zero(), Mat3::Zero()) + nabla) / units::kG0;
      char buf[256];
      std::snprintf(buf, sizeof buf, "%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d\r\n", 5 * k, g.x(), g.y(), g.z(), a.x(),
                    a.y(), a.z(), k % 3);
      text += buf;
    }
    write(in, text);
    const CompensateReport rep =
        compensateImuLog(in, opt, imuCalibrationFromSummary(summaryOf(e, eps, nabla), "s.json"), out);
    QVERIFY(rep.rates);
    const std::string got = slurp(out);
    QVERIFY(got.rfind("# rates\nt[ms],gyro_x[deg/s],", 0) == 0);
    QVERIFY(got.find(",2\r\n") != std::string::npos);  // status and line ends as they were
    ImuLogStream st(out, opt);
    ImuLogStream::Sample s;
    for (std::size_t k = 0; st.next(s); ++k) {
      QCOMPARE(s.t_ns, static_cast<std::int64_t>(5'000'000 * k));
      QCOMPARE(s.status, static_cast<std::uint32_t>(k % 3));
      QVERIFY2((s.a - truth[k].first).norm() < 1e-13 && (s.b - truth[k].second).norm() < 1e-12,
               qPrintable(QString("sample %1").arg(k)));
    }
  }

  void clearErrors() {
    QTemporaryDir dir;
    const std::string in = dir.filePath("imu.txt").toStdString();
    write(in,
          "t[s] dtheta_x[rad] dtheta_y[rad] dtheta_z[rad] dv_x[m/s] dv_y[m/s] dv_z[m/s]\n1 0 0 0 0 0 0\n"
          "2 0 0 x 0 0 0\n");
    // A paper summary: no Kg/Ka.
    nlohmann::json paper = summaryOf(ImuErrors{}, Vec3::Zero(), Vec3::Zero());
    paper["final"].erase("Ka_zz");
    try {
      imuCalibrationFromSummary(paper, "summary.json");
      QFAIL("no error");
    } catch (const InputError& x) {
      QCOMPARE(QString(x.what()),
               QString("calibration summary.json: no Kg/Ka: calibrate with model \"scale_misalignment\""));
    }
    nlohmann::json bad = summaryOf(ImuErrors{}, Vec3::Zero(), Vec3::Zero());
    bad["final"]["Kg_xy"]["estimate"] = "12";
    QVERIFY_THROWS_EXCEPTION(InputError, imuCalibrationFromSummary(bad, "s.json"));
    // A bad line: file, line and column; no partial output left.
    const std::string out = dir.filePath("o.txt").toStdString();
    try {
      compensateImuLog(in, {}, imuCalibrationFromSummary(summaryOf(someErrors(), {}, {}), "s"), out);
      QFAIL("no error");
    } catch (const InputError& x) {
      QVERIFY2(QString(x.what()).startsWith(QString::fromStdString(in + ":3:")), x.what());
    }
    QVERIFY(!QFile::exists(QString::fromStdString(out)));
    // The command: a summary without Kg/Ka is exit 3 with the message.
    const std::string sj = dir.filePath("summary.json").toStdString();
    write(sj, paper.dump());
    const testutil::Out o = testutil::cli({"compensate", "--imu", QString::fromStdString(in), "--calibration",
                                           QString::fromStdString(sj), "--out", QString::fromStdString(out)});
    QCOMPARE(o.code, 3);
    QVERIFY2(o.err.contains("no Kg/Ka: calibrate with model \"scale_misalignment\""), qPrintable(o.err));
  }

  void summaryGivesUCorrelationsAndTheModel() {
    // A short simulated run of the whole model: the summary's imu_calibration.
    Scenario sc = Scenario::preset("paper-group1");
    sc.model.model = ImuModel::ScaleMisalignment;
    sc.imu.errors = someErrors();
    sc.plan.segments.resize(std::min<std::size_t>(sc.plan.segments.size(), 5));
    const RunResult r = runSimulation(sc, 3);
    const nlohmann::json j = runSummaryJson(r);
    QVERIFY(j.contains("imu_calibration"));
    const nlohmann::json& c = j.at("imu_calibration");
    QCOMPARE(c.at("coverage_factor").get<int>(), 2);
    const double sKg = j.at("final").at("Kg_yz").at("sigma").get<double>();
    QCOMPARE(c.at("elements").at("Kg_yz").at("U").get<double>(), 2 * sKg);
    QCOMPARE(c.at("elements").at("Kg_yz").at("estimate").get<double>(),
             j.at("final").at("Kg_yz").at("estimate").get<double>());
    QCOMPARE(c.at("correlation").at("states").size(), std::size_t(24));
    const auto& m = c.at("correlation").at("matrix");
    for (std::size_t i = 0; i < 24; ++i)
      for (std::size_t k = 0; k < 24; ++k) {
        QCOMPARE(m[i][k].get<double>(), m[k][i].get<double>());
        QVERIFY(std::abs(m[i][k].get<double>()) <= 1.0 + 1e-12);
      }
    QCOMPARE(m[0][0].get<double>(), 1.0);
    // The inverse written out is the inverse of I + Kg of the estimate.
    Mat3 Kg, G;
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) {
        Kg(i, k) = c.at("Kg")[i][k].get<double>();
        G(i, k) = c.at("compensation").at("gyro_inverse")[i][k].get<double>();
      }
    QVERIFY(((Mat3::Identity() + Kg) * G - Mat3::Identity()).norm() < 1e-14);
    QCOMPARE(c.at("compensation").at("eps_deg_h")[2].get<double>(),
             j.at("final").at("eps_z").at("estimate").get<double>());
    QVERIFY(imuCalibrationText(r).find("(I + Kg)^-1 = [[") != std::string::npos);
    // The paper's model: no key, no text.
    Scenario paper = Scenario::preset("paper-group1");
    paper.plan.segments.resize(2);
    const RunResult rp = runSimulation(paper, 3);
    QVERIFY(!runSummaryJson(rp).contains("imu_calibration"));
    QVERIFY(imuCalibrationText(rp).empty());
  }

  void compensatedLogCalibratesToZero() {
    // Done when: a device with Kg and Ka errors (its own seed, no truth sent), its logs calibrated;
    // the IMU log compensated with the summary; the compensated log calibrated again.
    Scenario device = receiverScenario();
    device.imu.errors = someErrors();
    const Scenario rx = receiverScenario();
    SimDeviceOptions o;
    o.sendTruth = false;
    RunTruth truth;
    const std::vector<std::vector<std::uint8_t>> chunks = deviceChunks(device, 77, o, &truth);
    QTemporaryDir dir;
    ImportOptions io = writeLogs(chunks, dir);
    const RunResult first = calibrate(rx, io);
    const StateLayout& L = first.layout;
    QVERIFY(L.kg() >= 0);
    const std::string summary = dir.filePath("summary.json").toStdString();
    write(summary, runSummaryJson(first).dump(2));
    const std::string comp = dir.filePath("imu_compensated.txt").toStdString();
    compensateImuLog(io.imuFile, io.imu, readImuCalibration(summary), comp);
    io.imuFile = comp;
    const RunResult second = calibrate(rx, io);
    QVERIFY(second.layout == L);
    // The truth of each checked state: Kg, Ka from the device's errors, eps and nabla its biases.
    std::vector<std::pair<int, double>> checked;
    forEachImuState(L, truth.imu, [&](int i, const double& v) {
      if (L.group(i) == "Kg" || L.group(i) == "Ka") checked.emplace_back(i, v);
    });
    for (int k = 0; k < 3; ++k) {
      checked.emplace_back(kEps + k, truth.gyroBias[k]);
      checked.emplace_back(kNabla + k, truth.accelBias[k]);
    }
    int sensitive = 0;
    QString fails;
    for (const auto& [i, tr] : checked) {
      const double k = L.scale(i);
      const double z1 = (estimateOf(first, i) - tr) / sigmaOf(first, i);
      const double z2 = estimateOf(second, i) / sigmaOf(second, i);
      const double zt = tr / sigmaOf(second, i);  // what the second calibration would see uncompensated
      qInfo(
          "%-8s truth %10.4g  1st %10.4g +- %8.3g (%+6.2f sigma)  2nd %10.4g +- %8.3g (%+6.2f sigma; truth %+7.1f "
          "sigma) %s",
          std::string(L.name(i)).c_str(), tr * k, estimateOf(first, i) * k, sigmaOf(first, i) * k, z1,
          estimateOf(second, i) * k, sigmaOf(second, i) * k, z2, zt, std::string(L.unit(i)).c_str());
      if (std::abs(z1) > 3) fails += QString(" 1st %1 %2 sigma;").arg(QString::fromUtf8(L.name(i).data())).arg(z1);
      if (std::abs(z2) > 3) fails += QString(" 2nd %1 %2 sigma;").arg(QString::fromUtf8(L.name(i).data())).arg(z2);
      if (std::abs(zt) > 3) ++sensitive;
    }
    QVERIFY2(fails.isEmpty(), qPrintable(fails));
    // The check fails when compensate does nothing or flips a sign: every error checked is beyond 3 sigma
    // of the second calibration (Kg, Ka and nabla beyond 20, eps beyond 3.5).
    QVERIFY2(
        sensitive == static_cast<int>(checked.size()),
        qPrintable(QString("only %1 of %2 states with the truth beyond 3 sigma").arg(sensitive).arg(checked.size())));
  }
};

QTEST_GUILESS_MAIN(TstCompensate)
#include "tst_compensate.moc"
