// SPDX-License-Identifier: GPL-3.0-or-later
#include "sky/catalog_source.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>

#include "error.h"

namespace starcal::sky {

namespace fs = std::filesystem;

namespace {

fs::path executableDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

UtcTime utcAt(const UtcTime& epoch, double t) { return UtcTime{epoch.jd1, epoch.jd2 + t / 86400.0}; }

}  // namespace

std::string resolveCatalogPath(const std::string& name) {
  if (!name.empty() && name != kBundledCatalog) return name;
  std::vector<fs::path> tried;
  if (const char* dir = std::getenv("STARCAL_CATALOG_DIR"); dir && *dir) tried.push_back(fs::path(dir) / "bsc5.csv");
  // An installed tree (<prefix>/bin/..., moved or not) uses its own copy before the source tree
  // compiled in, which may still exist on the machine that built it.
  const fs::path ed = executableDir();
  if (!ed.empty()) tried.push_back(ed / ".." / "share" / "starcal" / "catalog" / "bsc5.csv");
#ifdef STARCAL_BUNDLED_CATALOG
  tried.push_back(fs::path(STARCAL_BUNDLED_CATALOG));
#endif
  if (!ed.empty()) {
    tried.push_back(ed / "resources" / "catalog" / "bsc5.csv");
    tried.push_back(ed / ".." / "resources" / "catalog" / "bsc5.csv");
  }
  std::string list;
  for (const fs::path& p : tried) {
    std::error_code ec;
    if (fs::is_regular_file(p, ec)) return p.lexically_normal().string();
    list += (list.empty() ? "" : ", ") + p.lexically_normal().string();
  }
  throw InputError("star_sensor.catalog: the bundled catalogue (bsc5.csv) was not found (tried " + list +
                   "); set STARCAL_CATALOG_DIR to the folder holding it, or give a catalogue file");
}

std::shared_ptr<const StarCatalog> sharedCatalog(const std::string& name) {
  struct Entry {
    std::shared_ptr<const StarCatalog> cat;
    std::uintmax_t size = 0;
    fs::file_time_type mtime;
  };
  static std::mutex mu;
  static std::map<std::string, Entry> cache;
  const std::string path = resolveCatalogPath(name);
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw InputError(path + ": cannot read the star catalogue (" + ec.message() + ")");
  const fs::file_time_type mtime = fs::last_write_time(path, ec);
  std::lock_guard<std::mutex> lock(mu);
  auto it = cache.find(path);
  if (it != cache.end() && it->second.size == size && it->second.mtime == mtime) return it->second.cat;
  auto cat = std::make_shared<const StarCatalog>(readCatalog(path));
  cache[path] = Entry{cat, size, mtime};
  return cat;
}

CatalogSourceConfig catalogSourceConfig(const Scenario& sc) {
  CatalogSourceConfig c;
  c.epoch = parseUtcIso8601(sc.epochUtc);
  c.site = sc.site;
  c.eo = EarthOrientation{sc.sky.ut1MinusUtc, sc.sky.polarX, sc.sky.polarY};
  if (!sc.sky.eopFile.empty()) c.eop = std::make_shared<const EopTable>(EopTable::readFinals2000A(sc.sky.eopFile));
  c.weather = Weather{sc.sky.pressureHpa, sc.sky.temperatureC, sc.sky.humidity, sc.sky.wavelengthUm};
  c.limits.elevationMask = sc.sky.elevationMask;
  c.limits.sunExclusion = sc.sky.sunExclusion;
  c.limits.moonExclusion = sc.sky.moonExclusion;
  c.limits.sunMaxElevation = sc.sky.sunMaxElevation;
  c.limits.magnitudeLimit = sc.star.magnitudeLimit;
  c.field = SensorField{sc.star.fieldX, sc.star.fieldY};
  const bool narrow = std::max(sc.star.fieldX, sc.star.fieldY) <= kNarrowFieldLimit;
  c.maxStars = narrow ? 1 : sc.star.starsPerFrame;
  c.refreshInterval = sc.sky.refreshInterval;
  c.contents = sc.starVectors == StarVectors::Geometric     ? ObservingContext::Contents::Geometric
               : sc.starVectors == StarVectors::Astrometric ? ObservingContext::Contents::Astrometric
                                                            : ObservingContext::Contents::Observed;
  return c;
}

ObservingContext scenarioContext(const Scenario& sc, double t) {
  const CatalogSourceConfig c = catalogSourceConfig(sc);
  const UtcTime u = utcAt(c.epoch, t);
  return c.eop ? ObservingContext(u, c.site, *c.eop, c.weather) : ObservingContext(u, c.site, c.eo, c.weather);
}

CatalogStarSource::CatalogStarSource(std::shared_ptr<const StarCatalog> catalog, const CatalogSourceConfig& cfg)
    : catalog_(std::move(catalog)), cfg_(cfg) {
  if (!catalog_) throw InputError("catalogue star source: no catalogue");
  cfg_.limits.validate();
  cfg_.field.validate();
  cfg_.weather.validate();
  if (cfg_.maxStars < 1) throw InputError("catalogue star source: stars per frame must be at least 1");
  if (!(cfg_.refreshInterval > 0.0)) throw InputError("catalogue star source: refresh interval must be positive");
  C_n_e_ = dcmNE(cfg_.site);
  // CIRS directions at the epoch for the coarse cone test (they move by well under an
  // arcminute a day: aberration and precession).
  const ObservingContext c0 = makeContext(0.0);
  for (std::size_t i = 0; i < catalog_->stars.size(); ++i) {
    const CatalogStar& s = catalog_->stars[i];
    if (!(s.vmag <= cfg_.limits.magnitudeLimit)) continue;
    const ObservedPlace p = c0.observe(s);
    const double cd = std::cos(p.decCirs);
    usable_.push_back({i, Vec3(cd * std::cos(p.raCirs), cd * std::sin(p.raCirs), std::sin(p.decCirs))});
  }
  if (usable_.empty())
    throw InputError(catalog_->source + ": no star as bright as the magnitude limit V " +
                     std::to_string(cfg_.limits.magnitudeLimit) + " (star_sensor.magnitude_limit)");
  seen_.assign(catalog_->stars.size(), false);
  // Cone around the boresight holding the whole field, with 1 deg to spare for refraction
  // (34' at the horizon), diurnal aberration and the approximate CIRS-to-ENU rotation below.
  const double tx = std::tan(0.5 * cfg_.field.width), ty = std::tan(0.5 * cfg_.field.height);
  const double halfDiagonal = std::atan(std::hypot(tx, ty));
  coneCos_ = std::cos(std::min(units::kPi, halfDiagonal + 1.0 * units::kDeg));
}

ObservingContext CatalogStarSource::makeContext(double t) const {
  const UtcTime u = utcAt(cfg_.epoch, t);
  return cfg_.eop ? ObservingContext(u, cfg_.site, *cfg_.eop, cfg_.weather)
                  : ObservingContext(u, cfg_.site, cfg_.eo, cfg_.weather);
}

ObservingContext CatalogStarSource::contextAt(double t) {
  const double tr = std::floor(t / cfg_.refreshInterval) * cfg_.refreshInterval;
  if (!ctx_ || tr != ctxTime_) {
    ctx_.emplace(makeContext(tr));
    ctxTime_ = tr;
    ++stats_.refreshes;
  }
  return ctx_->advancedBy(t - ctxTime_);
}

std::vector<FieldStar> CatalogStarSource::starsInField(double t, const Mat3& C_n_s) {
  std::vector<FieldStar> out;
  const ObservingContext ctx = contextAt(t);
  const VisibilityLimits& lim = cfg_.limits;
  const Vec3 sun = ctx.sunEnu(), moon = ctx.moonEnu();
  if (lim.sunMaxElevation && std::asin(std::clamp(sun.z(), -1.0, 1.0)) > *lim.sunMaxElevation) return out;
  const Vec3 bore_n = C_n_s.col(2);
  // Approximate CIRS -> ENU: Earth rotation angle, then the site (no polar motion, refraction or
  // diurnal aberration: all inside the cone's 1 deg margin).
  const Vec3 bore_c = (C_n_e_ * dcmEI(ctx.earthRotationAngle())).transpose() * bore_n;
  const Mat3 C_s_n = C_n_s.transpose();
  auto angle = [](const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); };
  for (const Usable& u : usable_) {
    if (u.cirs.dot(bore_c) < coneCos_) continue;
    const CatalogStar& s = catalog_->stars[u.index];
    const ObservedPlace p = ctx.observe(s, cfg_.contents);
    if (p.elevation < lim.elevationMask) continue;
    if (angle(p.enu, sun) < lim.sunExclusion || angle(p.enu, moon) < lim.moonExclusion) continue;
    const Vec3 r_s = C_s_n * p.enu;
    if (!sky::inField(r_s, cfg_.field)) continue;
    out.push_back({static_cast<std::int64_t>(u.index) + 1, &s, p.enu, r_s, p.elevation});
  }
  std::sort(out.begin(), out.end(), [](const FieldStar& a, const FieldStar& b) {
    return a.star->vmag != b.star->vmag ? a.star->vmag < b.star->vmag : a.id < b.id;
  });
  return out;
}

void CatalogStarSource::observe(double t, const Mat3& C_n_s, const Mat3&, Rng&, std::vector<SkyStar>& out) {
  out.clear();
  std::vector<FieldStar> in = starsInField(t, C_n_s);
  if (static_cast<int>(in.size()) > cfg_.maxStars) in.resize(static_cast<std::size_t>(cfg_.maxStars));
  ++stats_.frames;
  if (in.empty()) ++stats_.emptyFrames;
  stats_.starsReported += in.size();
  for (const FieldStar& f : in) {
    const std::size_t i = static_cast<std::size_t>(f.id - 1);
    if (!seen_[i]) {
      seen_[i] = true;
      ++stats_.distinctStars;
    }
    out.push_back({f.id, f.r_n});
  }
}

const CatalogStar* CatalogStarSource::star(std::int64_t id) const {
  if (id < 1 || static_cast<std::size_t>(id) > catalog_->stars.size()) return nullptr;
  return &catalog_->stars[static_cast<std::size_t>(id - 1)];
}

CatalogSourceStats CatalogStarSource::stats() const { return stats_; }

std::unique_ptr<CatalogStarSource> makeCatalogStarSource(const Scenario& sc) {
  return std::make_unique<CatalogStarSource>(sharedCatalog(sc.star.catalog), catalogSourceConfig(sc));
}

}  // namespace starcal::sky
