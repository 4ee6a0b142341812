// SPDX-License-Identifier: GPL-3.0-or-later
#include "noise/noise_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <Eigen/SVD>

#include "attitude.h"
#include "units.h"

namespace starcal::noise {

using namespace units;

namespace {
constexpr double kHoldStartMargin = 2.0;    // s after a hold starts (the table settles)
constexpr double kHoldEndMargin = 0.5;      // s before it ends
constexpr double kStaticRate = 0.5 * kDeg;  // rad/s: a 1-s block turning faster is not static
constexpr std::size_t kMaxStretchStars = 20000;
constexpr std::size_t kMaxTerms = 500000;  // per statistic (a 5-day session of 1-s blocks)
/// The median of a chi-square with 1 degree of freedom: median(d^2) = 0.4549 sigma^2.
constexpr double kChi2Median1 = 0.454936423119572;
/// ... with 2 degrees of freedom (a star residual in two axes).
constexpr double kChi2Median2 = 1.386294361119891;

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

/// Per axis: the mean of the squared differences without those above 5 robust sigma, and the
/// number kept and left out.
struct RobustMean {
  Vec3 mean = Vec3::Zero();
  std::uint64_t kept = 0, outliers = 0;
};
RobustMean robustMean(const std::vector<Vec3>& d2) {
  RobustMean r;
  if (d2.empty()) return r;
  Vec3 lim;
  for (int a = 0; a < 3; ++a) {
    std::vector<double> v;
    v.reserve(d2.size());
    for (const Vec3& x : d2) v.push_back(x[a]);
    const auto mid = v.begin() + static_cast<long>(v.size() / 2);
    std::nth_element(v.begin(), mid, v.end());
    lim[a] = 25.0 * (*mid / kChi2Median1);
  }
  for (const Vec3& x : d2) {
    if ((x.array() > lim.array()).any()) {
      ++r.outliers;
      continue;
    }
    r.mean += x;
    ++r.kept;
  }
  if (r.kept) r.mean /= static_cast<double>(r.kept);
  return r;
}

}  // namespace

NoiseMonitor::NoiseMonitor(const Scenario& sc) {
  try {
    const Trajectory traj(sc.plan);
    const auto& spans = traj.spans();
    for (std::size_t i = 0; i < spans.size() && i < sc.plan.segments.size(); ++i)
      if (sc.plan.segments[i].type == SegmentType::Hold) {
        const double a = spans[i].start + kHoldStartMargin, b = spans[i].end - kHoldEndMargin;
        if (b > a) holds_.emplace_back(a, b);
      }
    plan_ = true;
  } catch (const std::exception&) {
    plan_ = false;  // no plan to go by (unresolved pointing): the data alone decide
  }
  statedArw_ = sc.filter.arw ? *sc.filter.arw : sc.imu.arw;
  statedVrw_ = sc.filter.vrw ? *sc.filter.vrw : sc.imu.vrw;
  arwKey_ = sc.filter.arw ? "filter.q.arw_deg_sqrt_h" : "imu.arw_deg_sqrt_h";
  vrwKey_ = sc.filter.vrw ? "filter.q.vrw_ug_sqrt_hz" : "imu.vrw_ug_sqrt_hz";
  starKey_ = sc.filter.starNoise ? "filter.r.star_noise_arcsec_3sigma" : "star_sensor.noise_arcsec_3sigma";
}

bool NoiseMonitor::inHold(double t0, double t1) const {
  for (const auto& [a, b] : holds_)
    if (t0 >= a - 1e-9 && t1 <= b + 1e-9) return true;
  return false;
}

void NoiseMonitor::addImu(const ImuSample& s, bool bridged) {
  if (M_ == 0) {
    dt_ = s.dt;
    M_ = std::max<std::int64_t>(1, std::llround(1.0 / dt_));
  }
  if (n_ == 0) {
    blockStart_ = s.t - s.dt;
    blockOk_ = true;
  }
  if (bridged || !(std::abs(s.dt - dt_) <= 0.01 * dt_)) blockOk_ = false;
  sumW_ += s.dtheta;
  sumF_ += s.dvel;
  if (++n_ >= M_) endBlock();
}

void NoiseMonitor::endBlock() {
  const double T = static_cast<double>(M_) * dt_;
  const bool isStatic = blockOk_ && (!plan_ || inHold(blockStart_, blockStart_ + T)) && sumW_.norm() < kStaticRate * T;
  if (isStatic) {
    staticSeconds_ += T;
    if (prevStatic_) {
      if (gyroD2_.size() < kMaxTerms) gyroD2_.push_back((sumW_ - prevW_).cwiseAbs2());
    } else {
      staticSince_ = blockStart_;
    }
    for (const StarObs& o : pending_) {
      stretch_.push_back(o);
      if (stretch_.size() >= kMaxStretchStars) closeStretch();
    }
  } else {
    closeStretch();
    staticSince_ = -1.0;
  }
  pending_.clear();
  prevStatic_ = isStatic;
  prevW_ = sumW_;
  sumW_.setZero();
  sumF_.setZero();
  n_ = 0;
}

void NoiseMonitor::addStars(const StarFrame& f, const std::vector<UpdateInfo>& infos) {
  if (plan_ && !inHold(f.t, f.t)) return;
  for (std::size_t i = 0; i < f.stars.size() && i < infos.size(); ++i) {
    if (!infos[i].accepted) continue;
    const StarMeasurement& m = f.stars[i];
    if (!(m.sigmaX > 0 && m.sigmaY > 0)) continue;
    pending_.push_back({m.r_s, m.r_n, m.sigmaX, m.sigmaY});
  }
}

void NoiseMonitor::closeStretch() {
  // The one attitude C_s_n of the stretch that fits its stars best (Wahba: B = sum w r_s r_n^T =
  // U S V^T, C = U diag(1, 1, det) V^T), its residuals in the filter's tangent axes, then the
  // same without the residuals above 5 robust sigma.
  std::vector<StarObs>& st = stretch_;
  if (st.size() < 3) {
    st.clear();
    return;
  }
  std::vector<char> keep(st.size(), 1);
  double chi2 = 0.0;
  std::size_t kept = 0;
  for (int pass = 0; pass < 2; ++pass) {
    Mat3 B = Mat3::Zero();
    for (std::size_t i = 0; i < st.size(); ++i)
      if (keep[i]) B += (2.0 / (st[i].sx * st[i].sx + st[i].sy * st[i].sy)) * st[i].r_s * st[i].r_n.transpose();
    const Eigen::JacobiSVD<Mat3> svd(B, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const double d = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
    const Mat3 C = svd.matrixU() * Vec3(1, 1, d).asDiagonal() * svd.matrixV().transpose();
    std::vector<double> q(st.size(), 0.0), kq;
    for (std::size_t i = 0; i < st.size(); ++i) {
      const Vec3 rp = C * st[i].r_n;
      const Eigen::Matrix<double, 2, 3> E = tangentBasis(rp);
      const Eigen::Vector2d e = E * (st[i].r_s - rp);
      q[i] = e[0] * e[0] / (st[i].sx * st[i].sx) + e[1] * e[1] / (st[i].sy * st[i].sy);
      if (keep[i]) kq.push_back(q[i]);
    }
    if (pass == 0) {
      const auto mid = kq.begin() + static_cast<long>(kq.size() / 2);
      std::nth_element(kq.begin(), mid, kq.end());
      const double lim = 28.74 * (*mid / kChi2Median2);  // P(chi2_2 > 28.74) = 5.7e-7, as 5 sigma of one
      for (std::size_t i = 0; i < st.size(); ++i) keep[i] = q[i] <= lim;
    } else {
      for (std::size_t i = 0; i < st.size(); ++i)
        if (keep[i]) {
          chi2 += q[i];
          ++kept;
        }
    }
  }
  if (kept >= 3) {
    starChi2_ += chi2;
    starDof_ += 2.0 * static_cast<double>(kept) - 3.0;
    starCount_ += kept;
    starOutliers_ += st.size() - kept;
    for (std::size_t i = 0; i < st.size(); ++i)
      if (keep[i]) {
        statedStarVar_ += 0.5 * (st[i].sx * st[i].sx + st[i].sy * st[i].sy);
        ++statedStarN_;
      }
  }
  st.clear();
}

void NoiseMonitor::addVelocityUpdate(double t, const Vec3& vBefore, const Vec3& vAfter, const Mat3& C_n_m) {
  // d_k: what the velocity grew by since the last update (the accelerometers' integral, in m).
  const Vec3 d = C_n_m.transpose() * (vBefore - lastAfter_);
  const double interval = t - lastVelT_;
  const bool valid = haveVel_ && staticSince_ >= 0 && staticSince_ <= lastVelT_ + 1e-9 &&
                     (!plan_ || inHold(lastVelT_, t)) && interval > 0;
  if (valid && haveD_ && std::abs(interval - lastInterval_) <= 1e-6 * interval) {
    if (velE2_.size() < kMaxTerms) velE2_.push_back((d - lastD_).cwiseAbs2());
    velInterval_ = interval;
  }
  haveD_ = valid;
  lastD_ = d;
  lastInterval_ = interval;
  haveVel_ = true;
  lastVelT_ = t;
  lastAfter_ = vAfter;
}

NoiseEvidence NoiseMonitor::evidence() const {
  NoiseEvidence ev;
  ev.staticSeconds = staticSeconds_;
  const double T = static_cast<double>(M_) * dt_;
  auto judge = [](NoiseTermCheck& c) { c.measured = c.count >= 30 && c.relSigma <= 0.15; };
  // ARW and VRW: Var(difference) = 2 N^2 T of the block sums (T = 1 s) or of the velocity
  // innovations (T = the update interval); N in the key's unit (scale: SI per unit).
  auto white = [&](const char* term, const std::string& key, const char* unit, const char* source, const Vec3& stated,
                   const std::vector<Vec3>& d2, double interval, double scale) {
    NoiseTermCheck c;
    c.term = term;
    c.key = key;
    c.unit = unit;
    c.source = source;
    c.stated = stated / scale;
    const RobustMean m = robustMean(d2);
    if (m.kept && interval > 0) c.data = (m.mean / (2.0 * interval)).cwiseSqrt() / scale;
    c.count = m.kept;
    c.outliers = m.outliers;
    c.relSigma = m.kept ? 0.5 * std::sqrt(3.0 / static_cast<double>(m.kept)) : 1.0;
    judge(c);
    ev.terms.push_back(c);
  };
  white("arw", arwKey_, "deg/sqrt(h)", "the gyro increments (1-s blocks)", statedArw_, gyroD2_, T, kDegPerSqrtHour);
  white("vrw", vrwKey_, "ug/sqrt(Hz)", "the velocity innovations (between zero-velocity updates)", statedVrw_, velE2_,
        velInterval_, kMicroGPerSqrtHz);
  {
    NoiseTermCheck c;
    c.term = "star_noise";
    c.key = starKey_;
    c.unit = "arcsec (3 sigma)";
    c.source = "the star residuals (about each static stretch's best-fitting attitude)";
    c.axes = 1;
    if (statedStarN_ > 0 && starDof_ > 0) {
      const double stated = std::sqrt(statedStarVar_ / static_cast<double>(statedStarN_));
      c.stated = Vec3::Constant(3.0 * stated / kArcsec);
      c.data = Vec3::Constant(3.0 * stated * std::sqrt(starChi2_ / starDof_) / kArcsec);
      c.relSigma = 0.5 * std::sqrt(2.0 / starDof_);
    } else {
      c.relSigma = 1.0;
    }
    c.count = starCount_;
    c.outliers = starOutliers_;
    judge(c);
    ev.terms.push_back(c);
  }
  return ev;
}

void appendNoiseReasons(const NoiseEvidence& ev, double factor, std::vector<NoiseReason>& out) {
  using S = NoiseReason::Severity;
  auto list = [](const Vec3& v, int axes) {
    std::string s;
    for (int a = 0; a < axes; ++a) s += (a ? ", " : "") + fmt("%.3g", v[a]);
    return s;
  };
  auto same = [](const Vec3& v) { return v.x() == v.y() && v.y() == v.z(); };
  std::string fine, unchecked;
  for (const NoiseTermCheck& c : ev.terms) {
    const std::string name = c.term == "arw" ? "ARW" : c.term == "vrw" ? "VRW" : "star noise";
    if (!c.measured) {
      unchecked += (unchecked.empty() ? "" : ", ") + name;
      continue;
    }
    double hi = 0.0, lo = std::numeric_limits<double>::infinity();  // stated / data over the axes
    for (int a = 0; a < c.axes; ++a) {
      const double r = c.data[a] > 0 ? c.stated[a] / c.data[a] : (c.stated[a] > 0 ? 1e300 : 1.0);
      hi = std::max(hi, r);
      lo = std::min(lo, r);
    }
    const std::string stated = c.axes == 3 && same(c.stated) ? fmt("%.3g", c.stated.x()) : list(c.stated, c.axes);
    const std::string data = list(c.data, c.axes);
    const std::string axes = c.axes == 3 ? " (x, y, z)" : "";
    const std::string from = fmt("%.0f", ev.staticSeconds);
    if (lo < 1.0 / factor) {
      const std::string ratio = fmt("%.2g", 1.0 / lo);
      out.push_back({"noise_understated",
                     S::Fail,
                     name + " (" + c.key + "): the scenario states " + stated + " " + c.unit + ", the data show " +
                         data + " " + c.unit + axes + ", " + ratio + "x more, from " + c.source + " of " + from +
                         " s of static segments: the filter's sigmas are too small; set " + c.key +
                         " to the data's value",
                     {name, c.key, stated, data, axes, ratio, c.unit, c.source, from}});
    } else if (hi > factor) {
      const std::string ratio = fmt("%.2g", hi);
      out.push_back({"noise_overstated",
                     S::Warning,
                     name + " (" + c.key + "): the scenario states " + stated + " " + c.unit + ", the data show " +
                         data + " " + c.unit + axes + ", " + ratio + "x less, from " + c.source + " of " + from +
                         " s of static segments: the filter's sigmas are pessimistic; set " + c.key +
                         " to the data's value",
                     {name, c.key, stated, data, axes, ratio, c.unit, c.source, from}});
    } else {
      fine += (fine.empty() ? "" : ", ") + name + " " + fmt("%.2g", std::sqrt(hi * lo)) + "x";
    }
  }
  if (!fine.empty())
    out.push_back({"noise_consistent",
                   S::Info,
                   "the scenario's noise is within " + fmt("%.3g", factor) + "x of what the static data show: " + fine +
                       " (stated / data)",
                   {fmt("%.3g", factor), fine}});
  if (!unchecked.empty())
    out.push_back({"noise_not_checked",
                   S::Info,
                   "too little static data to check " + unchecked + " (" + fmt("%.0f", ev.staticSeconds) +
                       " s of static IMU data)",
                   {unchecked, fmt("%.0f", ev.staticSeconds)}});
}

}  // namespace starcal::noise
