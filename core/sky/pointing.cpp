// SPDX-License-Identifier: GPL-3.0-or-later
#include "sky/pointing.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "error.h"
#include "sky/catalog_source.h"
#include "sky/visibility.h"

namespace starcal::sky {

namespace {

constexpr double kDeg = units::kDeg;

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

/// An expected number of stars as it can be read: two significant digits under 10 ("0.2", "2.3"),
/// whole above ("20", not "20.32": an average over the sky, not a count to a hundredth).
std::string expectedCount(double v) { return v < 10.0 ? fmt("%.2g", v) : fmt("%.0f", v); }

/// The catalogue as the scenario names it: "the bundled catalogue" rather than the path it was found
/// at on this machine (a build tree's absolute path), a file of the user's as given.
std::string catalogName(const std::string& configured) {
  return configured.empty() || configured == kBundledCatalog ? "the bundled BSC5 catalogue" : configured;
}

std::string segName(std::size_t i, const Segment& s) {
  return "plan.segments[" + std::to_string(i) + "] (point_at " + s.star + ")";
}

/// Time and attitude at the end of segments [0, n) of a plan whose first n segments are resolved.
void stateAfter(const Plan& plan, std::size_t n, double& t, Mat3& C) {
  Plan prefix;
  prefix.initialAttitude = plan.initialAttitude;
  prefix.segments.assign(plan.segments.begin(), plan.segments.begin() + static_cast<std::ptrdiff_t>(n));
  t = 0.0;
  C = eulerToDcm(plan.initialAttitude);
  bool moves = false;
  for (const Segment& s : prefix.segments) moves = moves || s.type != SegmentType::RotateTo;
  if (!moves) {
    // Only rotate_to segments so far (possibly of zero length): the attitude is the last target,
    // the time the sum of their turns.
    for (const Segment& s : prefix.segments) {
      Plan one;
      one.initialAttitude = dcmToEuler(C);
      one.segments = {s};
      try {
        t += Trajectory(one).duration();
      } catch (const InputError&) {
        // zero-length turn
      }
      C = eulerToDcm(s.target);
    }
    return;
  }
  const Trajectory tr(prefix);
  t = tr.duration();
  C = tr.attitude(t);
}

/// Duration of a rotate_to from C0 with the segment's limits to the target (0 if no turn).
double turnDuration(const Mat3& C0, const Segment& s, const Euler& target) {
  Plan one;
  one.initialAttitude = dcmToEuler(C0);
  Segment g = s;
  g.type = SegmentType::RotateTo;
  g.target = target;
  one.segments = {g};
  try {
    return Trajectory(one).duration();
  } catch (const InputError&) {
    return 0.0;  // already there
  }
}

/// C_n_m with m-z on r (unit, ENU): smallest turn from C0, or the boresightAttitude convention.
Mat3 aimAt(const Mat3& C0, const Vec3& r, const std::optional<double>& roll) {
  if (roll) {
    double az = 0.0, el = 0.0;
    azElFromEnu(r, az, el);
    return boresightAttitude(az, el, *roll);
  }
  const Vec3 b = C0.col(2);
  const Vec3 axis = b.cross(r);
  const double s = axis.norm(), c = b.dot(r);
  if (s < 1e-15) return c > 0 ? C0 : Mat3(axisAngle(C0.col(0), units::kPi) * C0);
  return axisAngle(axis / s, std::atan2(s, c)) * C0;
}

}  // namespace

void resolvePointing(Scenario& sc) {
  Plan& plan = sc.plan;
  if (std::none_of(plan.segments.begin(), plan.segments.end(),
                   [](const Segment& s) { return s.type == SegmentType::PointAt; }))
    return;
  plan.validate();
  const auto cat = sharedCatalog(sc.star.catalog);
  const double mask = sc.sky.elevationMask;
  for (std::size_t i = 0; i < plan.segments.size(); ++i) {
    Segment& s = plan.segments[i];
    if (s.type != SegmentType::PointAt) continue;
    const CatalogStar* star = cat->find(s.star);
    if (!star) throw InputError(segName(i, s) + ".star: no star \"" + s.star + "\" in " + cat->source);
    double t0 = 0.0;
    Mat3 C0;
    stateAfter(plan, i, t0, C0);
    double dur = 0.0;
    Mat3 C = C0;
    ObservedPlace p;
    for (int k = 0; k < 4; ++k) {
      p = scenarioContext(sc, t0 + dur).observe(*star);
      C = aimAt(C0, p.enu, s.roll);
      dur = turnDuration(C0, s, dcmToEuler(C));
    }
    if (p.elevation < mask)
      throw InputError(segName(i, s) + ": the star is at " + fmt("%.1f", p.elevation / kDeg) +
                       " deg elevation at t = " + fmt("%.1f", t0 + dur) + " s, below the " + fmt("%.1f", mask / kDeg) +
                       " deg elevation mask (sky.elevation_mask_deg): pick a star higher in the sky at that time");
    if (s.label.empty()) s.label = "point at " + star->id + (star->name.empty() ? "" : " (" + star->name + ")");
    s.type = SegmentType::RotateTo;
    s.target = dcmToEuler(C);
  }
}

Scenario resolvedPointing(const Scenario& sc) {
  Scenario r = sc;
  resolvePointing(r);
  return r;
}

std::vector<DwellStars> starsPerDwell(const Scenario& sc0) {
  const Scenario sc = resolvedPointing(sc0);
  const Trajectory tr(sc.plan);
  CatalogStarSource src(sharedCatalog(sc.star.catalog), catalogSourceConfig(sc));
  std::vector<DwellStars> out;
  const auto& spans = tr.spans();
  for (std::size_t i = 0; i < sc.plan.segments.size() && i < spans.size(); ++i) {
    if (sc.plan.segments[i].type != SegmentType::Hold) continue;
    DwellStars d;
    d.segment = static_cast<int>(i);
    d.start = spans[i].start;
    d.end = spans[i].end;
    const int n = std::clamp(static_cast<int>(std::ceil((d.end - d.start) / 10.0)) + 1, 2, 61);
    struct Acc {
      const CatalogStar* star;
      double offset;
      int count;
    };
    std::map<std::int64_t, Acc> seen;
    for (int k = 0; k < n; ++k) {
      // Sample just inside the dwell so the attitude is the dwell's, not the neighbours'.
      const double t = d.start + (d.end - d.start) * (k + 0.5) / n;
      for (const FieldStar& f : src.starsInField(t, tr.attitude(t))) {
        auto it = seen.find(f.id);
        if (it == seen.end())
          seen[f.id] = Acc{f.star, std::atan2(std::hypot(f.r_s.x(), f.r_s.y()), f.r_s.z()), 1};
        else
          ++it->second.count;
      }
    }
    for (const auto& [id, a] : seen)
      d.stars.push_back({a.star->id, a.star->name, a.star->vmag, a.offset, static_cast<double>(a.count) / n});
    std::sort(d.stars.begin(), d.stars.end(),
              [](const DwellStar& a, const DwellStar& b) { return a.vmag != b.vmag ? a.vmag < b.vmag : a.id < b.id; });
    out.push_back(std::move(d));
  }
  return out;
}

StarAvailability assessStarAvailability(const Scenario& sc) {
  StarAvailability a;
  a.catalogMode = sc.star.mode == StarMode::Catalog;
  if (!a.catalogMode) {
    a.message = "synthetic stars: the simulated sensor always has a star in its field";
    return a;
  }
  const auto cat = sharedCatalog(sc.star.catalog);
  for (const CatalogStar& s : cat->stars) a.catalogStars += s.vmag <= sc.star.magnitudeLimit;
  const double solid = 4.0 * std::asin(std::sin(sc.star.fieldX / 2) * std::sin(sc.star.fieldY / 2));
  a.expectedInField = static_cast<double>(a.catalogStars) / (4.0 * units::kPi) * solid;
  a.perSquareDegree = static_cast<double>(a.catalogStars) / (4.0 * units::kPi / (kDeg * kDeg));
  a.few = a.expectedInField < 1.0;
  const std::vector<DwellStars> dwells = starsPerDwell(sc);
  a.dwells = dwells.size();
  std::string emptyList;
  for (const DwellStars& d : dwells) {
    if (!d.stars.empty()) continue;
    ++a.emptyDwells;
    emptyList += (emptyList.empty() ? "" : ", ") + std::to_string(d.segment + 1);
  }
  a.ok = !a.few && a.emptyDwells == 0;
  a.emptySegments = emptyList;
  const std::string field = fmt("%g", sc.star.fieldX / kDeg) + "x" + fmt("%g", sc.star.fieldY / kDeg) + " deg field";
  a.message = "The " + field + " holds " + expectedCount(a.expectedInField) + " stars brighter than V " +
              fmt("%.1f", sc.star.magnitudeLimit) + " on average with " + catalogName(sc.star.catalog) + " (" +
              std::to_string(a.catalogStars) + " stars, " + fmt("%.3f", a.perSquareDegree) + " per square degree)";
  if (a.few) a.message += ": most pointings see no star";
  if (a.dwells > 0) {
    if (a.emptyDwells > 0)
      a.message += "; " + std::to_string(a.emptyDwells) + " of " + std::to_string(a.dwells) +
                   " dwells see no star (segment " + emptyList + ")";
    else
      a.message += "; every dwell of the plan sees at least one star";
  }
  a.message += ".";
  if (!a.ok) {
    a.suggestion =
        "Use a deeper catalogue (star_sensor.catalog = /usr/share/kstars/stars.dat from the Debian package "
        "kstars-data: about 126,000 stars to V 9, about 3 per square degree; or stellarium-data's "
        "Hipparcos/Tycho files) with a matching star_sensor.magnitude_limit, or a plan whose point_at "
        "segments aim the boresight at bright stars";
    if (a.emptyDwells > 0) a.suggestion += " before the dwells that see none";
    a.suggestion += ".";
  }
  return a;
}

}  // namespace starcal::sky
