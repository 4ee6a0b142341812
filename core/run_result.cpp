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
