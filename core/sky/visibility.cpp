// SPDX-License-Identifier: GPL-3.0-or-later
#include "sky/visibility.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "error.h"

namespace starcal::sky {

namespace {

constexpr double kDeg = units::kDeg;
constexpr double kSkySquareDegrees = 41252.96124941928;  // 4 pi sr in deg^2

double angleBetween(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

std::string fmt(const char* f, double a) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, a);
  return buf;
}

std::string plural(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

/// Solid angle (sr) of a rectangular pyramid with full angles w x h.
double fieldSolidAngle(const SensorField& f) { return 4.0 * std::asin(std::sin(f.width / 2) * std::sin(f.height / 2)); }

void sortBrightestFirst(std::vector<VisibleStar>& v) {
  std::sort(v.begin(), v.end(), [](const VisibleStar& a, const VisibleStar& b) {
    return a.vmag != b.vmag ? a.vmag < b.vmag : a.id < b.id;
  });
}

struct Tester {
  const ObservingContext& ctx;
  const VisibilityLimits& lim;
  SkyQueryResult& res;
  bool sunTooHigh = false;

  /// Applies magnitude, elevation, Sun and Moon limits; fills out on success.
  bool pass(const CatalogStar& s, VisibleStar& out) {
    if (s.vmag > lim.magnitudeLimit) return ++res.rejectedMagnitude, false;
    if (sunTooHigh) return ++res.rejectedSun, false;
    const ObservedPlace p = ctx.observe(s);
    if (p.elevation < lim.elevationMask) return ++res.rejectedElevation, false;
    const double sa = angleBetween(p.enu, res.sunEnu);
    if (sa < lim.sunExclusion) return ++res.rejectedSun, false;
    const double ma = angleBetween(p.enu, res.moonEnu);
    if (ma < lim.moonExclusion) return ++res.rejectedMoon, false;
    out = VisibleStar{s.id, s.name, s.vmag, p.azimuth, p.elevation, p.enu, Vec3::Zero(), sa, ma};
    return true;
  }
};

double sunElevation(const SkyQueryResult& r) { return std::asin(std::clamp(r.sunEnu.z(), -1.0, 1.0)); }

std::string deeperCatalogueAdvice() {
  return "use a deeper catalogue (--catalog /usr/share/kstars/stars.dat from the Debian package kstars-data: about "
         "126,000 stars to V 9, about 3 per square degree; or stellarium-data's Hipparcos/Tycho files to V ~10.5), "
         "or point the boresight at a bright star (starcal-cli sky --star ID prints its azimuth and elevation)";
}

}  // namespace

void VisibilityLimits::validate() const {
  auto bad = [](const std::string& m) { throw InputError("visibility limits: " + m); };
  if (!std::isfinite(elevationMask) || elevationMask < -10.0 * kDeg || elevationMask > 89.0 * kDeg)
    bad("elevation_mask_deg: expected -10..89 deg, got " + fmt("%g", elevationMask / kDeg));
  if (!std::isfinite(sunExclusion) || sunExclusion < 0.0 || sunExclusion > 180.0 * kDeg)
    bad("sun_exclusion_deg: expected 0..180 deg, got " + fmt("%g", sunExclusion / kDeg));
  if (!std::isfinite(moonExclusion) || moonExclusion < 0.0 || moonExclusion > 180.0 * kDeg)
    bad("moon_exclusion_deg: expected 0..180 deg, got " + fmt("%g", moonExclusion / kDeg));
  if (!std::isfinite(magnitudeLimit)) bad("magnitude_limit: expected a finite V magnitude");
  if (sunMaxElevation && (!std::isfinite(*sunMaxElevation) || std::abs(*sunMaxElevation) > 90.0 * kDeg))
    bad("sun_max_elevation_deg: expected -90..90 deg");
}

void SensorField::validate() const {
  if (!(width > 0.0 && width < 180.0 * kDeg && height > 0.0 && height < 180.0 * kDeg))
    throw InputError("sensor field: width and height must be > 0 and < 180 deg, got " + fmt("%g", width / kDeg) +
                     " x " + fmt("%g", height / kDeg) + " deg");
}

bool inField(const Vec3& v, const SensorField& f) {
  if (!(v.z() > 0.0)) return false;
  return std::abs(v.x() / v.z()) <= std::tan(f.width / 2) && std::abs(v.y() / v.z()) <= std::tan(f.height / 2);
}

Mat3 boresightAttitude(double az, double el, double roll) {
  const Vec3 z(std::cos(el) * std::sin(az), std::cos(el) * std::cos(az), std::sin(el));
  const Vec3 x(std::cos(az), -std::sin(az), 0.0);
  const Vec3 y = z.cross(x);
  Mat3 C_n_s;
  C_n_s.col(0) = x;
  C_n_s.col(1) = y;
  C_n_s.col(2) = z;
  return C_n_s * rotZ(roll);
}

SkyQueryResult visibleStars(const ObservingContext& ctx, const StarCatalog& cat, const VisibilityLimits& lim,
                            std::size_t needed) {
  lim.validate();
  SkyQueryResult r;
  r.needed = needed;
  r.sunEnu = ctx.sunEnu();
  r.moonEnu = ctx.moonEnu();
  Tester t{ctx, lim, r};
  t.sunTooHigh = lim.sunMaxElevation && sunElevation(r) > *lim.sunMaxElevation;
  for (const auto& s : cat.stars) {
    VisibleStar v;
    if (t.pass(s, v)) r.stars.push_back(std::move(v));
  }
  sortBrightestFirst(r.stars);
  r.ok = r.stars.size() >= needed;
  r.message = plural(r.stars.size(), "star", "stars") + " of " + cat.source +
              " visible (V <= " + fmt("%.1f", lim.magnitudeLimit) +
              ", elevation >= " + fmt("%.1f", lim.elevationMask / kDeg) +
              " deg, Sun >= " + fmt("%.0f", lim.sunExclusion / kDeg) +
              " deg, Moon >= " + fmt("%.0f", lim.moonExclusion / kDeg) + " deg away)";
  if (!r.ok) {
    r.message += "; needed " + std::to_string(needed);
    if (t.sunTooHigh)
      r.suggestion = "the Sun is at " + fmt("%.1f", sunElevation(r) / kDeg) + " deg elevation, above the " +
                     fmt("%.1f", *lim.sunMaxElevation / kDeg) + " deg limit: observe later at night";
    else
      r.suggestion =
          "lower the elevation mask or the exclusion angles, raise the magnitude limit, or " + deeperCatalogueAdvice();
  }
  return r;
}

SkyQueryResult starsInField(const ObservingContext& ctx, const StarCatalog& cat, const Mat3& C_n_s,
                            const SensorField& field, const VisibilityLimits& lim, std::size_t needed) {
  lim.validate();
  field.validate();
  SkyQueryResult r;
  r.needed = needed;
  r.sunEnu = ctx.sunEnu();
  r.moonEnu = ctx.moonEnu();
  Tester t{ctx, lim, r};
  t.sunTooHigh = lim.sunMaxElevation && sunElevation(r) > *lim.sunMaxElevation;
  const Mat3 C_s_n = C_n_s.transpose();
  std::size_t brighter = 0;
  for (const auto& s : cat.stars) {
    if (s.vmag <= lim.magnitudeLimit) ++brighter;
    VisibleStar v;
    if (!t.pass(s, v)) continue;
    v.sensor = C_s_n * v.enu;
    if (!inField(v.sensor, field)) {
      ++r.rejectedField;
      continue;
    }
    r.stars.push_back(std::move(v));
  }
  sortBrightestFirst(r.stars);
  r.ok = r.stars.size() >= needed;
  r.expectedInField = static_cast<double>(brighter) / (4.0 * units::kPi) * fieldSolidAngle(field);

  const Vec3 bore = C_n_s.col(2);
  double baz = 0.0, bel = 0.0;
  azElFromEnu(bore, baz, bel);
  const std::string fieldText = fmt("%g", field.width / kDeg) + "x" + fmt("%g", field.height / kDeg) +
                                " deg field at azimuth " + fmt("%.2f", baz / kDeg) + ", elevation " +
                                fmt("%.2f", bel / kDeg) + " deg";
  r.message = plural(r.stars.size(), "star", "stars") + " brighter than V " + fmt("%.1f", lim.magnitudeLimit) +
              " in the " + fieldText + " (needed " + std::to_string(needed) + "; the catalogue's density predicts " +
              fmt("%.2f", r.expectedInField) + ")";
  if (r.ok) return r;

  std::vector<std::string> why;
  const double sunBore = angleBetween(bore, r.sunEnu), moonBore = angleBetween(bore, r.moonEnu);
  if (t.sunTooHigh)
    why.push_back("the Sun is at " + fmt("%.1f", sunElevation(r) / kDeg) + " deg elevation, above the " +
                  fmt("%.1f", *lim.sunMaxElevation / kDeg) + " deg limit: observe at night");
  if (bel - std::max(field.width, field.height) / 2 < lim.elevationMask)
    why.push_back("the field reaches below the " + fmt("%.1f", lim.elevationMask / kDeg) +
                  " deg elevation mask: point higher");
  if (sunBore < lim.sunExclusion + std::max(field.width, field.height))
    why.push_back("the boresight is " + fmt("%.1f", sunBore / kDeg) + " deg from the Sun (exclusion " +
                  fmt("%.0f", lim.sunExclusion / kDeg) + " deg): point further from the Sun");
  if (moonBore < lim.moonExclusion + std::max(field.width, field.height))
    why.push_back("the boresight is " + fmt("%.1f", moonBore / kDeg) + " deg from the Moon (exclusion " +
                  fmt("%.0f", lim.moonExclusion / kDeg) + " deg): point further from the Moon");
  if (r.expectedInField < 3.0 * static_cast<double>(needed)) {
    const double perSqDeg = static_cast<double>(brighter) / kSkySquareDegrees;
    std::string s = "the catalogue (" + plural(brighter, "star", "stars") + " to V " +
                    fmt("%.1f", std::min(lim.magnitudeLimit, cat.faintestMagnitude())) + ", " + fmt("%.3f", perSqDeg) +
                    " per square degree) is too shallow for a " + fmt("%g", field.width / kDeg) + "x" +
                    fmt("%g", field.height / kDeg) + " deg field: ";
    if (lim.magnitudeLimit < cat.faintestMagnitude())
      s += "raise the magnitude limit (now V " + fmt("%.1f", lim.magnitudeLimit) +
           ") if the sensor sees fainter stars, or ";
    s += deeperCatalogueAdvice();
    why.push_back(s);
  }
  if (why.empty()) why.push_back("point elsewhere, or " + deeperCatalogueAdvice());
  for (const auto& w : why) r.suggestion += (r.suggestion.empty() ? "" : "; ") + w;
  return r;
}

SkyQueryResult brightest(const SkyQueryResult& in, std::size_t n) {
  SkyQueryResult r = in;
  if (r.stars.size() > n) r.stars.resize(n);
  r.needed = n;
  r.ok = r.stars.size() >= n;
  if (!r.ok && r.suggestion.empty())
    r.suggestion = "only " + std::to_string(r.stars.size()) + " of the " + std::to_string(n) +
                   " stars asked for: " + deeperCatalogueAdvice();
  return r;
}

}  // namespace starcal::sky
