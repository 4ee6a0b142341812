// SPDX-License-Identifier: GPL-3.0-or-later
#include "alignment.h"

#include <cmath>
#include <cstdio>
#include <set>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include "earth.h"
#include "units.h"

namespace starcal {

Mat3 wahba(const std::vector<Vec3>& b, const std::vector<Vec3>& r, const std::vector<double>& w) {
  // maximise sum w r^T C b = tr(C B^T), B = sum w r b^T = U S V^T  =>  C = U diag(1,1,d) V^T.
  Mat3 B = Mat3::Zero();
  for (std::size_t i = 0; i < b.size(); ++i) B += w[i] * r[i] * b[i].transpose();
  Eigen::JacobiSVD<Mat3> svd(B, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const double d = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  return svd.matrixU() * Eigen::Vector3d(1, 1, d).asDiagonal() * svd.matrixV().transpose();
}

CoarseAligner::CoarseAligner(const Site& site, const AlignmentPriors& priors, AlignmentOptions opt)
    : site_(site), pri_(priors), opt_(opt), g_(normalGravity(site)) {}

void CoarseAligner::reset() {
  sumDv_.setZero();
  sumDth_.setZero();
  staticT_ = 0.0;
  pairs_.clear();
  outliers_ = 0;
  frames_ = 0;
  lastSingleTry_ = -1.0;
}

void CoarseAligner::addImu(const ImuSample& s) {
  lastT_ = s.t;
  if (!(s.dt > 0.0) || !s.dtheta.allFinite() || !s.dvel.allFinite()) return;
  const double rate = s.dtheta.norm() / s.dt;
  const double acc = s.dvel.norm() / s.dt;
  if (rate > opt_.staticRate || std::abs(acc - g_) > opt_.staticAccel) {
    if (staticT_ > 0.0) reset();
    return;
  }
  sumDv_ += s.dvel;
  sumDth_ += s.dtheta;
  staticT_ += s.dt;
}

Vec3 CoarseAligner::staticRate() const { return staticT_ > 0 ? Vec3(sumDth_ / staticT_) : Vec3::Zero(); }

std::string CoarseAligner::waitingFor() const {
  std::set<std::int64_t> ids;
  for (const Pair& p : pairs_) ids.insert(p.id);
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "aligning: %.1f s static, %zu star(s) in %d frame(s) (need %d well-separated stars, or one for %.0f s)",
                staticT_, ids.size(), frames_, opt_.minStars, opt_.singleStarWait);
  return buf;
}

std::optional<Mat3> CoarseAligner::solve(const Inputs& in, Heading how) const {
  const double fn = in.f_m.norm();
  if (!(fn > 0.0)) return std::nullopt;
  const Vec3 f = in.f_m / fn;
  // C_n_m = Rz(yaw) Rx(pitch) Ry(roll); f_m / g = Ry^T Rx^T z = (-sin r cos p, sin p, cos r cos p).
  const double pitch = std::asin(std::clamp(f.y(), -1.0, 1.0));
  const double roll = std::atan2(-f.x(), f.z());
  const Mat3 L = rotX(pitch) * rotY(roll);  // m -> level frame (heading 0)
  double yaw = 0.0;
  if (how == Heading::LevelAndStar) {
    // r_n = Rz(yaw) a with a = L C_m_s u_s: maximise sum w r^T Rz(yaw) a over the pairs.
    const Mat3 C_m_s = installationDcm(in.alpha0);  // C_n_m = C_n_s C_s_m with C_s_m = D(alpha)^T
    double sy = 0.0, cy = 0.0;
    for (const Pair& p : in.pairs) {
      const Vec3 a = L * (C_m_s * p.u_s);
      const double w = 1.0 / (p.sigma * p.sigma);
      sy += w * (a.x() * p.r_n.y() - a.y() * p.r_n.x());
      cy += w * (a.x() * p.r_n.x() + a.y() * p.r_n.y());
    }
    if (std::hypot(sy, cy) <= 0.0) return std::nullopt;
    yaw = std::atan2(sy, cy);
  } else if (how == Heading::Stars) {
    std::vector<Vec3> b, r;
    std::vector<double> w;
    for (const Pair& p : in.pairs) {
      b.push_back(p.u_s);
      r.push_back(p.r_n);
      w.push_back(1.0 / (p.sigma * p.sigma));
    }
    const Mat3 C_n_s = wahba(b, r, w);
    const Mat3 C_star = C_n_s * installationDcm(in.alpha0).transpose();  // C_n_m = C_n_s C_s_m
    const Mat3 M = C_star * L.transpose();                               // ~ Rz(yaw)
    yaw = std::atan2(M(1, 0) - M(0, 1), M(0, 0) + M(1, 1));
  } else {
    const Vec3 wl = L * in.w_m;
    if (std::hypot(wl.x(), wl.y()) <= 0.0) return std::nullopt;
    // Rz(yaw) must turn the horizontal Earth rate to north (+y).
    yaw = 0.5 * units::kPi - std::atan2(wl.y(), wl.x());
  }
  return Mat3(rotZ(yaw) * L);
}

std::optional<AlignmentResult> CoarseAligner::finish(double t, Heading how) {
  const bool useStars = how != Heading::Gyrocompass;
  if (staticT_ <= 0.0) return std::nullopt;
  Inputs in;
  in.f_m = sumDv_ / staticT_;
  in.w_m = sumDth_ / staticT_;
  in.alpha0 = pri_.alpha0;
  in.pairs = pairs_;
  const std::optional<Mat3> C0 = solve(in, how);
  if (!C0) return std::nullopt;
  // phi = attitudeError(C_est, C_true) with C_true = solve(true inputs); each Jacobian by central
  // differences of solve() itself.
  auto phiOf = [&](const Inputs& x) -> Vec3 {
    const std::optional<Mat3> C = solve(x, how);
    return C ? attitudeError(*C0, *C) : Vec3::Zero();
  };
  Mat3 Ja, Jn, Je;
  const double ha = 1e-5, hf = 1e-4, hw = 1e-9;
  for (int i = 0; i < 3; ++i) {
    Inputs p = in, m = in;
    p.alpha0[i] += ha;  // the true installation is alpha0 + d_alpha
    m.alpha0[i] -= ha;
    Ja.col(i) = (phiOf(p) - phiOf(m)) / (2 * ha);
    p = in;
    m = in;
    p.f_m[i] -= hf;  // true f = measured - nabla
    m.f_m[i] += hf;
    Jn.col(i) = (phiOf(p) - phiOf(m)) / (2 * hf);
    p = in;
    m = in;
    p.w_m[i] -= hw;  // true rate = measured - eps
    m.w_m[i] += hw;
    Je.col(i) = (phiOf(p) - phiOf(m)) / (2 * hw);
  }
  Mat3 Pnoise = Mat3::Zero();
  if (useStars) {
    const double hs = 1e-6;
    for (std::size_t k = 0; k < in.pairs.size(); ++k) {
      const Vec3 u = in.pairs[k].u_s;
      const Eigen::Matrix<double, 2, 3> E = tangentBasis(u);
      for (const Vec3& e : {Vec3(E.row(0).transpose()), Vec3(E.row(1).transpose())}) {
        Inputs p = in, m = in;
        p.pairs[k].u_s = (u - hs * e).normalized();  // true u = measured - noise
        m.pairs[k].u_s = (u + hs * e).normalized();
        const Vec3 j = (phiOf(p) - phiOf(m)) / (2 * hs);
        const double s = in.pairs[k].sigma;
        Pnoise += (s * s) * j * j.transpose();
      }
    }
  }
  const Mat3 Pa = pri_.sigmaAlpha.cwiseProduct(pri_.sigmaAlpha).asDiagonal();
  const Mat3 Pn = pri_.sigmaNabla.cwiseProduct(pri_.sigmaNabla).asDiagonal();
  const Mat3 Pe = pri_.sigmaEps.cwiseProduct(pri_.sigmaEps).asDiagonal();
  // White noise of the means over the window: VRW^2 / T on f, ARW^2 / T on the rate.
  const Mat3 Pvrw = (pri_.vrw.cwiseProduct(pri_.vrw) / staticT_).asDiagonal();
  const Mat3 Parw = (pri_.arw.cwiseProduct(pri_.arw) / staticT_).asDiagonal();
  Pnoise += Jn * Pvrw * Jn.transpose() + Je * Parw * Je.transpose();
  const double noiseMax = std::sqrt(Pnoise.diagonal().maxCoeff());
  if (useStars && noiseMax > opt_.maxNoiseSigma) return std::nullopt;

  AlignmentResult r;
  r.t = t;
  r.C_n_m = *C0;
  StateVec s0 = pri_.sigma0;
  s0.segment<3>(kAlpha) = pri_.sigmaAlpha;
  s0.segment<3>(kNabla) = pri_.sigmaNabla;
  s0.segment<3>(kEps) = pri_.sigmaEps;
  r.P0 = s0.cwiseProduct(s0).asDiagonal();
  const Mat3 Ppp = Ja * Pa * Ja.transpose() + Jn * Pn * Jn.transpose() + Je * Pe * Je.transpose() + Pnoise;
  r.P0.block<3, 3>(kPhi, kPhi) = 0.5 * (Ppp + Ppp.transpose());
  r.P0.block<3, 3>(kPhi, kAlpha) = Ja * Pa;
  r.P0.block<3, 3>(kAlpha, kPhi) = (Ja * Pa).transpose();
  r.P0.block<3, 3>(kPhi, kNabla) = Jn * Pn;
  r.P0.block<3, 3>(kNabla, kPhi) = (Jn * Pn).transpose();
  r.P0.block<3, 3>(kPhi, kEps) = Je * Pe;
  r.P0.block<3, 3>(kEps, kPhi) = (Je * Pe).transpose();
  r.sigmaPhi = r.P0.block<3, 3>(kPhi, kPhi).diagonal().cwiseSqrt();
  if (how == Heading::Gyrocompass && r.sigmaPhi.z() > opt_.maxGyrocompassSigma) return std::nullopt;
  if (how == Heading::LevelAndStar) {
    // The installation's part is correlated with alpha and the filter undoes it (as for two stars);
    // the rest (the level's error over the star's zenith distance, the noise) is not.
    const Mat3 Prest = Jn * Pn * Jn.transpose() + Je * Pe * Je.transpose() + Pnoise;
    if (!(std::sqrt(Prest(2, 2)) <= opt_.maxSingleStarSigma)) return std::nullopt;
    if (!(r.sigmaPhi.z() <= opt_.maxSingleStarHeadingSigma)) return std::nullopt;
  }
  std::set<std::int64_t> ids;
  for (const Pair& p : pairs_) ids.insert(p.id);
  r.method = how == Heading::Stars ? "stars" : how == Heading::LevelAndStar ? "level_and_star" : "gyrocompass";
  r.stars = useStars ? static_cast<int>(ids.size()) : 0;
  r.frames = useStars ? frames_ : 0;
  r.staticSeconds = staticT_;
  r.outliers = outliers_;
  const Euler e = dcmToEuler(*C0);
  char buf[320];
  std::snprintf(
      buf, sizeof buf,
      "aligned from %s at t = %.2f s (%.1f s static%s%s): pitch %.4f, roll %.4f, heading %.4f deg; "
      "1-sigma E %.1f\", N %.1f\", U %.1f\"",
      r.method.c_str(), t, staticT_,
      useStars ? (", " + std::to_string(r.stars) + " stars in " + std::to_string(r.frames) + " frames").c_str() : "",
      outliers_ ? (", " + std::to_string(outliers_) + " outlying star(s) left out").c_str() : "", e.pitch / units::kDeg,
      e.roll / units::kDeg, e.yaw / units::kDeg, r.sigmaPhi.x() / units::kArcsec, r.sigmaPhi.y() / units::kArcsec,
      r.sigmaPhi.z() / units::kArcsec);
  r.text = buf;
  return r;
}

void CoarseAligner::rejectOutliers() {
  // A misidentified star (0.5 deg off, say) must not set the heading: the stars of a static window
  // agree with one C_n_s to their noise (the installation error turns them all alike), so the
  // worst pair is dropped while its residual exceeds outlierSigma x its sigma (floored at 2") and
  // at least 3 pairs remain to tell it from the others.
  for (;;) {
    if (pairs_.size() < 3) return;
    std::vector<Vec3> b, r;
    std::vector<double> w;
    for (const Pair& p : pairs_) {
      b.push_back(p.u_s);
      r.push_back(p.r_n);
      w.push_back(1.0 / (p.sigma * p.sigma));
    }
    const Mat3 C_s_n = wahba(b, r, w).transpose();
    std::size_t worst = 0;
    double worstZ = 0.0;
    for (std::size_t k = 0; k < pairs_.size(); ++k) {
      const Vec3 pred = C_s_n * pairs_[k].r_n;
      const double res = std::atan2(pred.cross(pairs_[k].u_s).norm(), pred.dot(pairs_[k].u_s));
      const double z = res / std::max(pairs_[k].sigma, 2.0 * units::kArcsec);
      if (z > worstZ) worstZ = z, worst = k;
    }
    if (worstZ <= opt_.outlierSigma) return;
    pairs_.erase(pairs_.begin() + static_cast<std::ptrdiff_t>(worst));
    ++outliers_;
  }
}

std::optional<AlignmentResult> CoarseAligner::addStars(const StarFrame& f) {
  if (staticT_ <= 0.0) return std::nullopt;
  bool any = false;
  for (const StarMeasurement& m : f.stars) {
    if (!m.r_s.allFinite() || !m.r_n.allFinite()) continue;
    const double s = std::max(1e-7, std::hypot(m.sigmaX, m.sigmaY) / std::sqrt(2.0));
    pairs_.push_back({m.r_s.normalized(), m.r_n.normalized(), s, m.id});
    any = true;
  }
  if (f.attitude && f.attitude->C_n_s.allFinite() && f.attitude->cov.allFinite()) {
    // An attitude-output tracker: three pseudo-stars along the principal axes v_k of its
    // covariance, u_s = v_k, r_n = C_n_s v_k, with weights w_k such that the information about
    // axis j, sum over k != j of w_k, is 1 / lambda_j: w_k = (sum_j 1/lambda_j) / 2 - 1/lambda_k.
    const Eigen::SelfAdjointEigenSolver<Mat3> es(0.5 * (f.attitude->cov + f.attitude->cov.transpose()));
    const Vec3 lam = es.eigenvalues().cwiseMax(1e-18);
    const Vec3 inv = lam.cwiseInverse();
    const double half = 0.5 * inv.sum();
    for (int k = 0; k < 3; ++k) {
      const double w = std::max(half - inv[k], 1e-3 * inv.maxCoeff());
      const Vec3 v = es.eigenvectors().col(k).normalized();
      pairs_.push_back({v, (f.attitude->C_n_s * v).normalized(), 1.0 / std::sqrt(w), -1 - k});
    }
    any = true;
  }
  if (!any) return std::nullopt;
  ++frames_;
  rejectOutliers();
  if (staticT_ < opt_.minStatic) return std::nullopt;
  std::set<std::int64_t> ids;
  for (const Pair& p : pairs_) ids.insert(p.id);
  if (static_cast<int>(ids.size()) >= std::max(2, opt_.minStars)) return finish(f.t, Heading::Stars);
  if (ids.size() == 1 && staticT_ >= opt_.singleStarWait && frames_ >= opt_.minSingleStarFrames &&
      (lastSingleTry_ < 0 || f.t - lastSingleTry_ >= 10.0)) {  // refused: try again every 10 s
    lastSingleTry_ = f.t;
    return finish(f.t, Heading::LevelAndStar);
  }
  return std::nullopt;
}

std::optional<AlignmentResult> CoarseAligner::fallback() {
  if (staticT_ < opt_.maxStarWait) return std::nullopt;
  // Try again every 10 s of data (the random-walk part shrinks with time).
  if (lastFallbackTry_ >= 0 && lastT_ - lastFallbackTry_ < 10.0) return std::nullopt;
  lastFallbackTry_ = lastT_;
  return finish(lastT_, Heading::Gyrocompass);
}

}  // namespace starcal
