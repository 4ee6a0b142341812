// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file catalog_source.h
/// Catalogue stars for the simulator: at each star frame, the observed directions (full ERFA
/// model, see observe.h) of the catalogue stars that a sensor with the true attitude C_n_s
/// sees, after the elevation mask, Sun and Moon exclusion and the magnitude limit, and of
/// those the ones the sensor reports: the N brightest in a wide field, the brightest one in a
/// narrow field.
///
/// Time: t = 0 is the scenario's UTC epoch; t is in SI seconds of UTC (no leap second inside a
/// run).
///
/// The cached ERFA context. eraApco13 (about 50 us) computes everything that depends on the
/// epoch; it is recomputed on a fixed grid of refreshInterval seconds of simulated time
/// (t_r = floor(t / refresh) * refresh, so the result never depends on how often frames come).
/// Between refreshes each frame advances only the Earth rotation (ObservingContext::advancedBy,
/// eraAper13): the sky turns 15"/s, which must be followed exactly, while what is frozen drifts
/// slowly: mostly the diurnal part of the observer's velocity (0.022 mas/s), then annual
/// aberration and precession-nutation (< 0.005 mas/s). With the default 5 s the frame directions
/// agree with a fresh context at the frame time to 0.11 mas (requirement < 1 mas; the scenario
/// allows up to 45 s, 1 mas).
///
/// Stars are not tracked: a real sensor reports what is in its field, so the same bright stars
/// come back frame after frame while they stay in the field, and a frame with no star in the
/// field carries no star (counted in stats().emptyFrames).
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scenario.h"
#include "sky/catalog.h"
#include "sky/eop.h"
#include "sky/observe.h"
#include "sky/visibility.h"
#include "star_source.h"

namespace starcal::sky {

/// A field narrower than this in both directions reports only its brightest star.
inline constexpr double kNarrowFieldLimit = 2.0 * units::kDeg;

/// The file behind a scenario's catalogue name. kBundledCatalog ("bundled") or an empty name is
/// the catalogue bundled with StarCal (resources/catalog/bsc5.csv), looked for in order at:
///  1. $STARCAL_CATALOG_DIR/bsc5.csv, if that environment variable is set;
///  2. <exe dir>/../share/starcal/catalog/bsc5.csv: an installed tree (cmake/install.cmake), moved
///     or not, uses its own copy;
///  3. the source tree the library was built from (compile definition STARCAL_BUNDLED_CATALOG,
///     set in core/sky/sources.cmake), so a fresh clone's build finds it without installing;
///  4. next to the running executable: <exe dir>/resources/catalog/bsc5.csv and
///     <exe dir>/../resources/catalog/bsc5.csv (a relocated build tree).
/// Any other name is returned as it is. Throws InputError listing the places tried.
std::string resolveCatalogPath(const std::string& name);

/// The catalogue behind a scenario's catalogue name (resolveCatalogPath), read once per file
/// and process and shared (thread safe; a file changed on disk, by size or time, is read again).
std::shared_ptr<const StarCatalog> sharedCatalog(const std::string& name);

/// Everything a CatalogStarSource needs.
struct CatalogSourceConfig {
  UtcTime epoch;  ///< UTC at t = 0
  Site site;
  EarthOrientation eo;                  ///< used when eop is null
  std::shared_ptr<const EopTable> eop;  ///< Bulletin A; interpolated at each refresh
  Weather weather;
  VisibilityLimits limits;       ///< elevation mask, Sun/Moon exclusion, magnitude limit
  SensorField field;             ///< full width (about s-x) and height, rad
  int maxStars = 1;              ///< stars reported per frame, brightest first
  double refreshInterval = 5.0;  ///< s, grid of the full ERFA context
  /// What the reported directions contain (the device's u_s; scenario device.star_vectors).
  ObservingContext::Contents contents = ObservingContext::Contents::Observed;
};

/// The configuration a scenario implies: its epoch, site, sky settings, field and magnitude
/// limit; maxStars = star.starsPerFrame, or 1 when the field is narrow (kNarrowFieldLimit).
CatalogSourceConfig catalogSourceConfig(const Scenario& sc);

/// The observing context a scenario implies at t seconds after its epoch (a fresh eraApco13).
ObservingContext scenarioContext(const Scenario& sc, double t = 0.0);

struct CatalogSourceStats {
  std::uint64_t frames = 0;         ///< observe() calls
  std::uint64_t emptyFrames = 0;    ///< frames with no star in the field
  std::uint64_t starsReported = 0;  ///< sum over frames
  std::uint64_t refreshes = 0;      ///< full ERFA contexts computed
  std::size_t distinctStars = 0;    ///< different catalogue stars reported
};

/// A catalogue star in a sensor's field at one instant.
struct FieldStar {
  std::int64_t id = 0;  ///< SkyStar id: index in the catalogue + 1
  const CatalogStar* star = nullptr;
  Vec3 r_n = Vec3::UnitZ();  ///< observed direction in n (ENU)
  Vec3 r_s = Vec3::UnitZ();  ///< the same in s
  double elevation = 0.0;    ///< rad
};

class CatalogStarSource : public StarSource {
 public:
  /// Throws InputError for a bad configuration, or a catalogue with no star within the
  /// magnitude limit.
  CatalogStarSource(std::shared_ptr<const StarCatalog> catalog, const CatalogSourceConfig& cfg);

  /// StarSource: the reported stars (at most maxStars, brightest first) for a sensor with the
  /// true attitude C_n_s at t; r_n is the full-model observed direction at t. C_n_i and rng are
  /// not used (the sky is not random).
  void observe(double t, const Mat3& C_n_s, const Mat3& C_n_i, Rng& rng, std::vector<SkyStar>& out) override;

  /// Every star passing the limits in the field at t, brightest first (no maxStars cut, no
  /// statistics). The same computation as observe().
  std::vector<FieldStar> starsInField(double t, const Mat3& C_n_s);

  /// The context used for frames at t (cached, Earth rotation advanced to t).
  ObservingContext contextAt(double t);
  /// The catalogue star of a SkyStar id, nullptr if none.
  const CatalogStar* star(std::int64_t id) const;
  const StarCatalog& catalog() const { return *catalog_; }
  const CatalogSourceConfig& config() const { return cfg_; }
  CatalogSourceStats stats() const;
  /// Stars of the catalogue within the magnitude limit.
  std::size_t usableStars() const { return usable_.size(); }

 private:
  struct Usable {
    std::size_t index;
    Vec3 cirs;  ///< CIRS unit vector at the epoch, for the coarse cone test
  };
  ObservingContext makeContext(double t) const;
  std::shared_ptr<const StarCatalog> catalog_;
  CatalogSourceConfig cfg_;
  std::vector<Usable> usable_;
  std::optional<ObservingContext> ctx_;
  double ctxTime_ = 0.0;
  double coneCos_ = 0.0;
  Mat3 C_n_e_;
  CatalogSourceStats stats_;
  std::vector<bool> seen_;
};

/// The catalogue source of a scenario in StarMode::Catalog (its catalogue via sharedCatalog).
std::unique_ptr<CatalogStarSource> makeCatalogStarSource(const Scenario& sc);

}  // namespace starcal::sky
