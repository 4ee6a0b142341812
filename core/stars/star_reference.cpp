// SPDX-License-Identifier: GPL-3.0-or-later
#include "stars/star_reference.h"

#include <cmath>
#include <cstdlib>

#include <erfa.h>

#include "alignment.h"
#include "earth.h"
#include "error.h"
#include "link/link_protocol.h"
#include "pipeline/events.h"
#include "sky/catalog_source.h"
#include "sky/eop.h"

namespace starcal::live {

namespace lk = starcal::link;

const char* severityName(StatusEvent::Severity s) {
  switch (s) {
    case StatusEvent::Severity::Info: return "info";
    case StatusEvent::Severity::Warning: return "warning";
    case StatusEvent::Severity::Error: return "error";
  }
  return "info";
}

namespace {

/// "HR5435" -> (2, 5435); "HIP91262" -> (1, 91262); "TYC1234-567-1" -> (3, 123405671).
std::optional<std::pair<int, std::int64_t>> codeOf(const std::string& id) {
  auto num = [](const std::string& s, std::int64_t& out) {
    if (s.empty() || s.size() > 12) return false;
    for (char c : s)
      if (c < '0' || c > '9') return false;
    out = std::strtoll(s.c_str(), nullptr, 10);
    return true;
  };
  std::int64_t n = 0;
  if (id.rfind("HIP", 0) == 0 && num(id.substr(3), n)) return std::make_pair(int(lk::catalogue::kHipparcos), n);
  if (id.rfind("HR", 0) == 0 && num(id.substr(2), n)) return std::make_pair(int(lk::catalogue::kBsc), n);
  if (id.rfind("TYC", 0) == 0) {
    std::string rest = id.substr(3);
    const auto d1 = rest.find('-'), d2 = rest.find('-', d1 == std::string::npos ? 0 : d1 + 1);
    std::int64_t a = 0, b = 0, c = 0;
    if (d1 != std::string::npos && d2 != std::string::npos && num(rest.substr(0, d1), a) &&
        num(rest.substr(d1 + 1, d2 - d1 - 1), b) && num(rest.substr(d2 + 1), c))
      return std::make_pair(int(lk::catalogue::kTycho2), a * 100000 + b * 10 + c);
  }
  return std::nullopt;
}

}  // namespace

SkyReference::SkyReference(const Scenario& sc) : sc_(sc), clock_(sc.epochUtc), C_n_e_(dcmNE(sc.site)) {}

SkyReference::~SkyReference() = default;

void SkyReference::loadCatalogue() {
  catTried_ = true;
  try {
    Scenario c = sc_;
    c.star.mode = StarMode::Catalog;
    auto catalog = sky::sharedCatalog(c.star.catalog);
    cat_ = std::make_unique<sky::CatalogStarSource>(catalog, sky::catalogSourceConfig(c));
    for (std::size_t i = 0; i < catalog->stars.size(); ++i) {
      if (auto k = codeOf(catalog->stars[i].id)) index_.emplace(*k, i);
      index_.emplace(std::make_pair(int(lk::catalogue::kDevice), static_cast<std::int64_t>(i + 1)), i);
    }
  } catch (const std::exception& e) {
    catError_ = e.what();
    cat_.reset();
  }
}

void SkyReference::define(std::int64_t id, const Vec3& r_i) {
  const double n = r_i.norm();
  if (!(n > 0.5 && n < 1.5) || !r_i.allFinite()) return;
  defined_[id] = r_i / n;
}

double SkyReference::simpleAngle(double t) {
  // The simple model's angle: GAST at the first use (UT1 = UTC), then the Earth's rate. Over a
  // session this equals GAST to well under a milliarcsecond; it is the sender's model too.
  if (!anchorT_) {
    anchorT_ = t;
    double u1, u2, t1, t2;
    clock_.utc(t, u1, u2);
    clock_.tt(t, t1, t2);
    anchorA_ = eraGst06a(u1, u2, t1, t2);
  }
  return anchorA_ + wgs84::kWie * (t - *anchorT_);
}

std::optional<Mat3> SkyReference::celestialToN(std::uint8_t frame, const FrameTime& ft) {
  const double t = secondsSinceEpoch(ft);
  if (frame == lk::attitude_frame::kSimpleInertial) return Mat3(C_n_e_ * dcmEI(simpleAngle(t)));
  if (frame == lk::attitude_frame::kGcrs) return gcrsToEnu(sc_, t);
  return std::nullopt;
}

std::optional<AttitudeReference> StarReferenceProvider::attitudeToN(std::uint8_t frame, const Mat3& C_c_s,
                                                                    const Mat3& cov, int starsUsed,
                                                                    const FrameTime& t) {
  (void)cov, (void)starsUsed;
  const std::optional<Mat3> C_n_c = celestialToN(frame, t);
  if (!C_n_c) return std::nullopt;
  return AttitudeReference{Mat3(*C_n_c * C_c_s), Mat3::Zero()};
}

sky::ObservingContext SkyReference::attitudeContext(double t) {
  const double step = sc_.sky.refreshInterval > 0 ? sc_.sky.refreshInterval : 5.0;
  const double tr = std::floor(t / step) * step;
  if (!actx_ || tr != actxT_) {
    actx_ = std::make_unique<sky::ObservingContext>(sky::scenarioContext(sc_, tr));
    actxT_ = tr;
  }
  return actx_->advancedBy(t - actxT_);
}

std::optional<AttitudeReference> SkyReference::attitudeToN(std::uint8_t frame, const Mat3& C_c_s, const Mat3& cov,
                                                           int starsUsed, const FrameTime& ft) {
  if (frame != lk::attitude_frame::kGcrs || sc_.starVectors == StarVectors::Geometric)
    return StarReferenceProvider::attitudeToN(frame, C_c_s, cov, starsUsed, ft);
  // The tracker solved C_c_s from its stars' directions u_s (with aberration, and refraction
  // when the scenario's weather refracts) against their catalogue places r_c: for a star at u in
  // the field, C_c_s u is the catalogue place of the direction the sensor sees at u. Those places
  // seen as the tracker's u_s contain (observe with the scenario's contents) give n.
  const sky::ObservingContext ctx = attitudeContext(secondsSinceEpoch(ft));
  const auto contents = sc_.starVectors == StarVectors::Astrometric ? sky::ObservingContext::Contents::Astrometric
                                                                    : sky::ObservingContext::Contents::Observed;
  const double hx = std::tan(0.5 * sc_.star.fieldX), hy = std::tan(0.5 * sc_.star.fieldY);
  // The boresight, the middles of the edges, then the corners (for the map's curvature only).
  const double grid[9][2] = {{0, 0}, {hx, 0}, {-hx, 0}, {0, hy}, {0, -hy}, {hx, hy}, {hx, -hy}, {-hx, hy}, {-hx, -hy}};
  std::vector<Vec3> b, r;
  for (const auto& g : grid) {
    const Vec3 p = Vec3(g[0], g[1], 1.0).normalized();
    const Vec3 rc = C_c_s * p;
    double v[3] = {rc.x(), rc.y(), rc.z()}, ra = 0.0, dec = 0.0;
    eraC2s(v, &ra, &dec);
    b.push_back(p);
    r.push_back(ctx.observeDirection(ra, dec, contents).enu);
  }
  const Mat3 R = wahba({b.begin(), b.begin() + 5}, {r.begin(), r.begin() + 5}, std::vector<double>(5, 1.0));
  // What is left of the map after that rotation, in the gnomonic coordinates p of s: the
  // displacement D(p) = D0 + S p + T(p, p) / 2 (annual aberration: an isotropic scale S of up to
  // 1e-4; refraction: A sec^2 z along the vertical and A sec z across it, and a curvature of
  // 2 A sec^2 z tan z that moves a 10 deg field's stars by 0.5"). The tracker's own solution fits
  // its stars p_k (weights w): the small rotation omega minimising sum w |D_k - (omega_y - omega_z
  // y_k, omega_z x_k - omega_x)|^2 has the roll omega_z = sum w (q x S q) / sum w |q|^2 about the
  // weighted centroid c (q = p - c), and (-omega_x, omega_y) = (Dbar_y, Dbar_x) - omega_z (x_c,
  // y_c)... that is (omega_x, omega_y) = M Dbar + omega_z c with Dbar = D0 + S c + T : m / 2 the
  // stars' mean displacement (m their second moments) and M the turn of a displacement at the
  // boresight into a rotation, (-d_y, d_x). C_n_s(true) = R Exp(omega).
  auto gn = [](const Vec3& q) { return Eigen::Vector2d(q.x() / q.z(), q.y() / q.z()); };
  Eigen::Vector2d d[9];
  for (int k = 0; k < 9; ++k) d[k] = gn(R.transpose() * r[k]) - gn(b[k]);
  Eigen::Matrix2d S;
  S.col(0) = (d[1] - d[2]) / (2.0 * hx);
  S.col(1) = (d[3] - d[4]) / (2.0 * hy);
  const Eigen::Vector2d Txx = (d[1] + d[2] - 2.0 * d[0]) / (hx * hx), Tyy = (d[3] + d[4] - 2.0 * d[0]) / (hy * hy);
  const Eigen::Vector2d Txy = (d[5] - d[6] - d[7] + d[8]) / (4.0 * hx * hy);
  auto meanDisplacement = [&](const Eigen::Vector2d& c, double mxx, double mxy, double myy) {
    return Eigen::Vector2d(d[0] + S * c + 0.5 * (Txx * mxx + 2.0 * Txy * mxy + Tyy * myy));
  };
  Eigen::Matrix2d M;
  M << 0, -1, 1, 0;
  const double sxy = 0.5 * (S(0, 1) + S(1, 0)), delta = S(1, 1) - S(0, 0);
  AttitudeReference out;
  // The stars' weighted moments from the information matrix of a Wahba solution, sum w (I - u u^T)
  // with u = (x, y, 1) / |.|: to leading order in the field, I_xx = W - sum w x^2, I_yy = W -
  // sum w y^2, I_xy = -sum w x y, I_xz = -sum w x, I_yz = -sum w y, I_zz = sum w (x^2 + y^2).
  const Eigen::LDLT<Mat3> ldlt(0.5 * (cov + cov.transpose()));
  const Mat3 info = ldlt.solve(Mat3::Identity());
  const double W = 0.5 * (info(0, 0) + info(1, 1) + info(2, 2));  // sum w (to second order)
  const bool moments = ldlt.info() == Eigen::Success && W > 0 &&
                       (info(0, 2) != 0.0 || info(1, 2) != 0.0 || info(0, 1) != 0.0) && info.allFinite();
  if (moments) {
    // Moments about the boresight, mean x^2, x y, y^2, then about the centroid.
    const Eigen::Vector2d c(-info(0, 2) / W, -info(1, 2) / W);
    const double s2 = info(2, 2) / W, dxy = (info(1, 1) - info(0, 0)) / W;
    const double mxx = 0.5 * (s2 + dxy), myy = 0.5 * (s2 - dxy), mxy = -info(0, 1) / W;
    const double qxx = mxx - c.x() * c.x(), qyy = myy - c.y() * c.y(), qxy = mxy - c.x() * c.y();
    Vec3 omega;
    omega.z() = qxx + qyy > 0 ? (sxy * (qxx - qyy) + delta * qxy) / (qxx + qyy) : 0.0;
    omega.head<2>() = M * meanDisplacement(c, mxx, mxy, myy) + omega.z() * c;
    out.C_n_s = R * rotvecToDcm(omega);
    return out;
  }
  // Stars unknown: n of them uniform in the field (mean displacement at the expected moments
  // hx^2 / 3, hy^2 / 3), c with covariance diag(hx^2, hy^2) / (3 n), and the roll's variance from
  // those of sum(x^2 - y^2) and sum(x y) over the mean of sum(x^2 + y^2).
  Vec3 expected = Vec3::Zero();
  expected.head<2>() = M * meanDisplacement(Eigen::Vector2d::Zero(), hx * hx / 3.0, 0.0, hy * hy / 3.0);
  out.C_n_s = R * rotvecToDcm(expected);
  const double n = starsUsed > 0 ? starsUsed : 2;
  const Eigen::Matrix2d Cc = Eigen::Vector2d(hx * hx, hy * hy).asDiagonal() * (1.0 / (3.0 * n));
  out.addedCov.topLeftCorner<2, 2>() = M * S * Cc * S.transpose() * M.transpose();
  const double h2 = hx * hx + hy * hy;
  out.addedCov(2, 2) =
      (sxy * sxy * 4.0 * (hx * hx * hx * hx + hy * hy * hy * hy) / 45.0 + delta * delta * hx * hx * hy * hy / 9.0) /
      (n * h2 * h2 / 9.0);
  out.addedCov.topLeftCorner<2, 2>() += out.addedCov(2, 2) * Cc;  // omega_z c
  return out;
}

Mat3 gcrsToEnu(const Scenario& sc, double t) {
  const sky::SkyClock clock(sc.epochUtc);
  double tt1, tt2, c1, c2, ut11, ut12;
  clock.tt(t, tt1, tt2);
  clock.utc(t, c1, c2);
  sky::EarthOrientation eo{sc.sky.ut1MinusUtc, sc.sky.polarX, sc.sky.polarY};
  if (!sc.sky.eopFile.empty()) {
    static thread_local std::string cachedPath;
    static thread_local std::optional<sky::EopTable> cached;
    if (!cached || cachedPath != sc.sky.eopFile) {
      cached = sky::EopTable::readFinals2000A(sc.sky.eopFile);
      cachedPath = sc.sky.eopFile;
    }
    eo = cached->at((c1 - 2400000.5) + c2).eo;
  }
  eraUtcut1(c1, c2, eo.dut1, &ut11, &ut12);
  double r[3][3];
  eraC2t06a(tt1, tt2, ut11, ut12, eo.xp, eo.yp, r);
  Mat3 C_itrs_gcrs;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) C_itrs_gcrs(i, j) = r[i][j];
  return dcmNE(sc.site) * C_itrs_gcrs;
}

std::optional<Vec3> SkyReference::direction(std::uint8_t code, std::int64_t id, const FrameTime& ft) {
  const double t = secondsSinceEpoch(ft);
  if (code == lk::catalogue::kDefined) {
    auto it = defined_.find(id);
    if (it == defined_.end()) return std::nullopt;
    return Vec3(C_n_e_ * dcmEI(simpleAngle(t)) * it->second);
  }
  if (!catTried_) loadCatalogue();
  if (!cat_) return std::nullopt;
  auto it = index_.find({code, id});
  if (it == index_.end()) return std::nullopt;
  const sky::ObservingContext ctx = cat_->contextAt(t);
  return ctx.observe(cat_->catalog().stars[it->second], cat_->config().contents).enu;
}

}  // namespace starcal::live
