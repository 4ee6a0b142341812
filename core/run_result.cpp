// SPDX-License-Identifier: GPL-3.0-or-later
#include "run_result.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include <Eigen/SVD>
#include <nlohmann/json.hpp>

#include "units.h"

namespace starcal {

using nlohmann::json;

StateVec truthVector(const Mat3& Cest, const Mat3& Ctrue, const Vec3& v, const Vec3& eps, const Vec3& nabla,
                     const Vec3& alpha) {
  StateVec x;
  x.segment<3>(kPhi) = attitudeError(Cest, Ctrue);
  x.segment<3>(kDv) = v;
  x.segment<3>(kEps) = eps;
  x.segment<3>(kNabla) = nabla;
  x.segment<3>(kAlpha) = alpha;
  return x;
}

Eigen::VectorXd truthExtra(const StateLayout& L, const ImuErrors* imu) {
  Eigen::VectorXd x = Eigen::VectorXd::Constant(L.extras(), std::numeric_limits<double>::quiet_NaN());
  if (imu) forEachImuState(L, *imu, [&](int i, const double& e) { x[i - kNumStates] = e; });
  return x;
}

void InstallationLsq::add(const Vec3& r_s, const Vec3& u, double w) {
  B_ += w * r_s * u.transpose();
  ++n_;
}

LsqResult InstallationLsq::solve() const {
  // r_s = C_s_m u: maximise tr(C_s_m^T B), B = sum r_s u^T = U S V^T => C_s_m = U diag(1,1,d) V^T.
  Eigen::JacobiSVD<Mat3> svd(B_, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const double d = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  const Mat3 C_s_m = svd.matrixU() * Eigen::Vector3d(1, 1, d).asDiagonal() * svd.matrixV().transpose();
  LsqResult r;
  r.alpha = installationAngles(C_s_m.transpose());
  r.stars = n_;
  return r;
}

json alignmentJson(const std::optional<AlignmentResult>& a) {
  if (!a) return {{"mode", "given"}};
  const Euler e = dcmToEuler(a->C_n_m);
  return {{"mode", "from_data"},
          {"method", a->method},
          {"t_s", a->t},
          {"static_s", a->staticSeconds},
          {"stars", a->stars},
          {"frames", a->frames},
          {"outliers", a->outliers},
          {"attitude_deg", {e.pitch / units::kDeg, e.roll / units::kDeg, e.yaw / units::kDeg}},
          {"sigma_phi_arcsec",
           {a->sigmaPhi.x() / units::kArcsec, a->sigmaPhi.y() / units::kArcsec, a->sigmaPhi.z() / units::kArcsec}},
          {"text", a->text}};
}

namespace {

/// The states of the lab's calibration, in layout positions: Kg (9), Ka (6), eps, nabla, alpha.
std::vector<int> calibrationStates(const StateLayout& L) {
  std::vector<int> s;
  s.reserve(24);
  for (int k = 0; k < 9; ++k) s.push_back(L.kg() + k);
  for (int k = 0; k < 6; ++k) s.push_back(L.ka() + k);
  for (int k = kEps; k < kNumStates; ++k) s.push_back(k);
  return s;
}

double finalEstimate(const RunResult& r, int i) {
  return i < kNumStates ? r.finalEst[i] : r.finalEstExtra[i - kNumStates];
}
double finalSigma(const RunResult& r, int i) {
  return i < kNumStates ? r.finalSigma[i] : r.finalSigmaExtra[i - kNumStates];
}

/// The final total Kg and Ka (SI) of the run, and their U (k = 2): the states' estimates in the
/// matrices, through the one mapping between the layout and ImuErrors (forEachImuState).
void finalKgKa(const RunResult& r, Mat3& Kg, Mat3& Ka, Mat3* KgU = nullptr, Mat3* KaU = nullptr) {
  ImuErrors est, u;
  forEachImuState(r.layout, est, [&](int i, double& v) { v = finalEstimate(r, i); });
  forEachImuState(r.layout, u, [&](int i, double& v) { v = 2.0 * finalSigma(r, i); });
  Kg = est.Kg;
  Ka = est.Ka;
  if (KgU) *KgU = u.Kg;
  if (KaU) *KaU = u.Ka;
}

/// The correlation of layout states i and k in the final covariance (0 when a variance is 0).
double finalCorrelation(const RunResult& r, int i, int k) {
  if (i == k) return 1.0;
  const double d = std::sqrt(r.finalCovariance(i, i) * r.finalCovariance(k, k));
  return d > 0 ? r.finalCovariance(i, k) / d : 0.0;
}

json matJson(const Mat3& m, double k = 1.0) {
  json a = json::array();
  for (int i = 0; i < 3; ++i) a.push_back({m(i, 0) * k + 0.0, m(i, 1) * k + 0.0, m(i, 2) * k + 0.0});  // no -0
  return a;
}
json vecJson(const Vec3& v, double k = 1.0) { return json::array({v.x() * k, v.y() * k, v.z() * k}); }

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

/// "[[a, b, c], [d, e, f], [g, h, i]]" with 12 significant digits.
std::string matText(const Mat3& m) {
  std::string s = "[";
  for (int i = 0; i < 3; ++i) {
    s += i ? ", [" : "[";
    for (int j = 0; j < 3; ++j) s += (j ? ", " : "") + fmt("%.12g", m(i, j) + 0.0);  // + 0.0: no "-0"
    s += "]";
  }
  return s + "]";
}
std::string vecText(const Vec3& v, double k) {
  return "[" + fmt("%.9g", v.x() * k) + ", " + fmt("%.9g", v.y() * k) + ", " + fmt("%.9g", v.z() * k) + "]";
}

}  // namespace

ImuCalibrationModel imuCalibrationModel(const RunResult& r) {
  ImuCalibrationModel m;
  if (r.layout.kg() < 0 || r.finalEstExtra.size() != r.layout.extras()) return m;
  m.valid = true;
  finalKgKa(r, m.Kg, m.Ka);
  m.eps = r.finalEst.segment<3>(kEps);
  m.nabla = r.finalEst.segment<3>(kNabla);
  m.gyroInverse = (Mat3::Identity() + m.Kg).inverse();
  m.accelInverse = (Mat3::Identity() + m.Ka).inverse();
  return m;
}

std::vector<std::string> compensationFormulaLines(const ImuCalibrationModel& m) {
  const double dh = 1.0 / units::kDegPerHour, ug = 1.0 / units::kMicroG;
  const std::string head =
      "in the IMU frame m, w and w_meas in rad/s, f and f_meas in m/s^2 (increments: eps h and nabla h, h the "
      "sample interval in s):";
  return {head,
          "w = (I + Kg)^-1 (w_meas - eps)",
          "f = (I + Ka)^-1 (f_meas - nabla)",
          "(I + Kg)^-1 = " + matText(m.gyroInverse),
          "eps = " + vecText(m.eps, 1.0) + " rad/s = " + vecText(m.eps, dh) + " deg/h",
          "(I + Ka)^-1 = " + matText(m.accelInverse),
          "nabla = " + vecText(m.nabla, 1.0) + " m/s^2 = " + vecText(m.nabla, ug) + " ug"};
}

json imuCalibrationJson(const RunResult& r) {
  const StateLayout& L = r.layout;
  const ImuCalibrationModel m = imuCalibrationModel(r);
  if (!m.valid) return nullptr;
  const std::vector<int> st = calibrationStates(L);
  json el = json::object();
  for (int i : st) {
    const double k = L.scale(i);
    el[std::string(L.name(i))] = {
        {"estimate", finalEstimate(r, i) * k}, {"U", 2.0 * finalSigma(r, i) * k}, {"unit", std::string(L.unit(i))}};
  }
  Mat3 Kg, Ka, KgU, KaU;
  finalKgKa(r, Kg, Ka, &KgU, &KaU);
  json j;
  j["coverage_factor"] = 2;
  j["frame"] =
      "m, the IMU frame the accelerometer triad defines: x along the x accelerometer, y in the plane of the x and y "
      "accelerometers, z completing a right-handed frame";
  j["elements"] = el;
  j["Kg"] = matJson(Kg);
  j["Kg_U"] = matJson(KgU);
  j["Ka"] = matJson(Ka);
  j["Ka_U"] = matJson(KaU);
  // The correlation matrix of the calibrated states, from the final covariance (null without it).
  json corr = nullptr;
  const Eigen::Index n = L.size();
  if (r.finalCovariance.rows() == n && r.finalCovariance.cols() == n) {
    json names = json::array(), rows = json::array();
    for (int i : st) names.push_back(std::string(L.name(i)));
    for (int i : st) {
      json row = json::array();
      for (int k : st) row.push_back(finalCorrelation(r, i, k));
      rows.push_back(row);
    }
    corr = {{"states", names}, {"matrix", rows}};
  }
  j["correlation"] = corr;
  const std::vector<std::string> lines = compensationFormulaLines(m);
  j["compensation"] = {
      {"gyro", "w = (I + Kg)^-1 (w_meas - eps)"},
      {"accelerometer", "f = (I + Ka)^-1 (f_meas - nabla)"},
      {"increments", "dtheta = (I + Kg)^-1 (dtheta_meas - eps h), dv = (I + Ka)^-1 (dv_meas - nabla h)"},
      {"units",
       "w, w_meas, eps rad/s; f, f_meas, nabla m/s^2; dtheta rad; dv m/s; h the sample interval, s; "
       "the inverses dimensionless"},
      {"gyro_inverse", matJson(m.gyroInverse)},
      {"eps_rad_s", vecJson(m.eps)},
      {"eps_deg_h", vecJson(m.eps, 1.0 / units::kDegPerHour)},
      {"accel_inverse", matJson(m.accelInverse)},
      {"nabla_m_s2", vecJson(m.nabla)},
      {"nabla_ug", vecJson(m.nabla, 1.0 / units::kMicroG)},
      {"text", lines}};
  return j;
}

std::string imuCalibrationText(const RunResult& r) {
  const ImuCalibrationModel m = imuCalibrationModel(r);
  if (!m.valid) return {};
  const StateLayout& L = r.layout;
  const std::vector<int> st = calibrationStates(L);
  std::string out = "IMU calibration (expanded uncertainty U, k = 2, frame m):\n";
  for (int i : st) {
    const double k = L.scale(i);
    char buf[128];
    std::snprintf(buf, sizeof buf, "  %-8s %14.6g +- %-12.4g %s\n", std::string(L.name(i)).c_str(),
                  finalEstimate(r, i) * k, 2.0 * finalSigma(r, i) * k, std::string(L.unit(i)).c_str());
    out += buf;
  }
  const Eigen::Index n = L.size();
  if (r.finalCovariance.rows() == n && r.finalCovariance.cols() == n) {
    std::string strong;
    for (std::size_t a = 0; a < st.size(); ++a)
      for (std::size_t b = a + 1; b < st.size(); ++b) {
        const int i = st[a], k = st[b];
        const double c = finalCorrelation(r, i, k);
        if (std::abs(c) >= 0.5)
          strong += " " + std::string(L.name(i)) + "/" + std::string(L.name(k)) + " " + fmt("%.2f", c);
      }
    out += "  correlations |rho| >= 0.5:" + (strong.empty() ? std::string(" none") : strong) + "\n";
  }
  out += "compensation model (starcal-cli compensate applies it):\n";
  for (const std::string& l : compensationFormulaLines(m)) out += "  " + l + "\n";
  return out;
}

json runSummaryJson(const RunResult& r) {
  json fin = json::object();
  for (int i = 0; i < kNumStates; ++i) {
    const double k = stateScale(i);
    fin[std::string(kStateNames[i])] = {{"estimate", r.finalEst[i] * k},
                                        {"truth", r.finalTruth[i] * k},
                                        {"error", (r.finalEst[i] - r.finalTruth[i]) * k},
                                        {"sigma", r.finalSigma[i] * k},
                                        {"unit", std::string(stateUnit(i))}};
  }
  const StateLayout& L = r.layout;
  for (int i = kNumStates; i < L.size() && r.finalEstExtra.size() == L.extras(); ++i) {
    const int a = i - kNumStates;
    const double k = L.scale(i);
    const double tr =
        r.finalTruthExtra.size() == L.extras() ? r.finalTruthExtra[a] : std::numeric_limits<double>::quiet_NaN();
    fin[std::string(L.name(i))] = {{"estimate", r.finalEstExtra[a] * k},
                                   {"truth", tr * k},
                                   {"error", (r.finalEstExtra[a] - tr) * k},
                                   {"sigma", r.finalSigmaExtra[a] * k},
                                   {"unit", std::string(L.unit(i))}};
  }
  json j;
  j["schema_version"] = 1;
  j["scenario"] = r.scenario.name;
  j["seed"] = r.seed;
  j["end_s"] = r.endTime;
  j["cancelled"] = r.cancelled;
  j["final"] = fin;
  if (L.extras() > 0) {  // the paper's 15: no key, the summary as before
    j["model"] = L.modelName();
    j["imu_model"] = imuErrorsJson(r.imuEstimate);
    if (L.kg() >= 0) j["imu_calibration"] = imuCalibrationJson(r);
  }
  j["counters"] = {{"imu_samples", r.counters.imuSamples},
                   {"star_frames", r.counters.starFrames},
                   {"stars_used", r.counters.starsUsed},
                   {"stars_rejected", r.counters.starsRejected},
                   {"velocity_updates", r.counters.velocityUpdates},
                   {"empty_star_frames", r.emptyStarFrames}};
  j["alignment"] = alignmentJson(r.alignment);
  if (r.lsq) {
    json l = json::object();
    const char* names[3] = {"alpha_x", "alpha_y", "alpha_z"};
    for (int i = 0; i < 3; ++i) {
      const double k = 1.0 / units::kArcsec;
      const double truth = r.finalTruth[kAlpha + i];
      l[names[i]] = {{"estimate", r.lsq->alpha[i] * k},
                     {"truth", truth * k},
                     {"error", (r.lsq->alpha[i] - truth) * k},
                     {"unit", "arcsec"}};
    }
    j["lsq"] = {{"attitude", "free-running SINS from the same misaligned initial attitude"},
                {"stars", r.lsq->stars},
                {"final", l}};
  } else {
    j["lsq"] = nullptr;
  }
  return j;
}

std::string timeseriesCsv(const RunResult& r) {
  std::string out;
  out.reserve(r.history.size() * 15 * 3 * 16 + 1024);
  out += "time_s,segment";
  for (int i = 0; i < kNumStates; ++i) {
    const std::string n(kStateNames[i]);
    out += "," + n + "," + n + "_truth," + n + "_sigma";
  }
  const StateLayout& L = r.layout;
  for (int i = kNumStates; i < L.size(); ++i) {
    const std::string n(L.name(i));
    out += "," + n + "," + n + "_truth," + n + "_sigma";
  }
  out += "\n";
  char buf[64];
  for (const HistoryRow& h : r.history) {
    std::snprintf(buf, sizeof buf, "%.3f,%d", h.t, h.segment);
    out += buf;
    for (int i = 0; i < kNumStates; ++i) {
      const double k = stateScale(i);
      std::snprintf(buf, sizeof buf, ",%.9g,%.9g,%.9g", h.est[i] * k, h.truth[i] * k, h.sigma[i] * k);
      out += buf;
    }
    for (int i = kNumStates; i < L.size(); ++i) {
      const int a = i - kNumStates;
      const double k = L.scale(i);
      const double nan = std::numeric_limits<double>::quiet_NaN();
      auto at = [&](const Eigen::VectorXd& v) { return v.size() == L.extras() ? v[a] * k : nan; };
      std::snprintf(buf, sizeof buf, ",%.9g,%.9g,%.9g", at(h.estExtra), at(h.truthExtra), at(h.sigmaExtra));
      out += buf;
    }
    out += "\n";
  }
  return out;
}

}  // namespace starcal
