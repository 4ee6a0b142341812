// SPDX-License-Identifier: GPL-3.0-or-later
#include "stars/star_reference.h"

#include <cmath>
#include <cstdlib>

#include <erfa.h>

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
