// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file observe.h
/// Observed star directions at a site with ERFA (IAU 2006/2000A, CIO based), and the Sun and
/// the Moon for exclusion.
///
/// ObservingContext is built once per epoch (eraApco13: Earth position and velocity, precession-
/// nutation, Earth rotation, polar motion, site, refraction constants); each star then costs
/// eraAtciq (proper motion, parallax, light deflection, annual aberration, to CIRS) and eraAtioq
/// (Earth rotation, polar motion, diurnal aberration, refraction, to observed az/zenith).
///
/// Output frame: n = East-North-Up at the site (geodetic normal, WGS-84). Azimuth from north
/// towards east; ENU = (sin z sin A, sin z cos A, cos z) with z the observed zenith distance.
#include <memory>
#include <string>

#include "attitude.h"
#include "earth.h"
#include "sky/catalog.h"
#include "sky/eop.h"

namespace starcal::sky {

/// A UTC instant as ERFA's two-part quasi Julian date (eraDtf2d), jd1 + jd2.
struct UtcTime {
  double jd1 = 0.0;
  double jd2 = 0.0;
  double mjd() const { return (jd1 - 2400000.5) + jd2; }
};

/// Calendar UTC to UtcTime (handles a leap second 23:59:60). Throws InputError for an invalid date.
UtcTime utcFromCalendar(int year, int month, int day, int hour, int minute, double second);
/// ISO 8601 UTC: "2025-06-15T14:00:00Z", "2025-06-15 14:00:00.25", "2025-06-15T14:00Z",
/// "2025-06-15" (midnight); a trailing "Z", "+00:00" or nothing (UTC assumed). Other offsets
/// are rejected. Throws InputError naming the text and what was expected.
UtcTime parseUtcIso8601(const std::string& text);
/// "YYYY-MM-DDThh:mm:ss.sssZ".
std::string formatUtcIso8601(const UtcTime& t, int secondDecimals = 3);

/// Atmosphere for refraction. pressureHpa = 0 turns refraction off (the other fields are then
/// ignored).
struct Weather {
  double pressureHpa = 0.0;    ///< hPa; 0 = no refraction
  double temperatureC = 15.0;  ///< deg C
  double humidity = 0.5;       ///< relative humidity 0..1
  double wavelengthUm = 0.55;  ///< effective wavelength, micrometres (star sensors: 0.5-0.9)
  /// Throws InputError naming the bad field (pressure 0 or 500-1100 hPa, -60..60 C, 0..1, 0.3-20 um).
  void validate() const;
};

/// Observed place of one star.
struct ObservedPlace {
  double azimuth = 0.0;     ///< rad, north = 0, east = pi/2, [0, 2 pi)
  double zenith = 0.0;      ///< observed zenith distance, rad (refracted when refraction is on)
  double elevation = 0.0;   ///< pi/2 - zenith, rad
  Vec3 enu = Vec3::Zero();  ///< unit vector in n (East, North, Up)
  double hourAngle = 0.0;   ///< observed hour angle, rad
  double decObs = 0.0;      ///< observed declination, rad
  double raCirs = 0.0;      ///< CIRS right ascension (before Earth rotation), rad
  double decCirs = 0.0;     ///< CIRS declination, rad
};

/// Everything that depends on the epoch and site, computed once (eraApco13). Cheap to copy
/// (the ERFA state is shared and immutable).
class ObservingContext {
 public:
  /// site: lon east-positive and lat geodetic in rad, height above the ellipsoid in m.
  /// eo: UT1-UTC (s) and polar motion (rad). Throws InputError for an unacceptable date, an
  /// out-of-range site or weather. A "dubious year" (UTC after ERFA's leap-second table, from
  /// about 2027 with ERFA 2.0) is a warning(), not an error.
  ObservingContext(const UtcTime& utc, const Site& site, const EarthOrientation& eo = {}, const Weather& weather = {});
  /// Same, with UT1-UTC and polar motion interpolated from a Bulletin A table (throws outside it).
  ObservingContext(const UtcTime& utc, const Site& site, const EopTable& eop, const Weather& weather = {});

  /// What a direction contains (a star tracker's u_s, scenario "device": {"star_vectors"}).
  enum class Contents {
    Observed,     ///< everything a camera on the ground sees: aberration, light deflection, refraction
    Astrometric,  ///< annual and diurnal aberration removed (refraction still in)
    Geometric,    ///< aberration and refraction removed (light deflection, < 0.01" away from the Sun, kept)
  };
  /// Observed place of a catalogue star: eraAtciq + eraAtioq.
  ObservedPlace observe(const CatalogStar& star) const;
  /// The same with aberration and/or refraction left out (eraASTROM copies with v = 0, bm1 = 1,
  /// diurab = 0, and refa = refb = 0 for Geometric).
  ObservedPlace observe(const CatalogStar& star, Contents contents) const;
  /// The same context with Earth rotation advanced by `seconds` of time (eraAper13 with UT1 =
  /// UTC + seconds + UT1-UTC): the observed places of stars, Sun and Moon follow the Earth's
  /// rotation, while the star-independent quantities of eraApco13 stay those of this context's
  /// epoch: annual aberration, light deflection, precession-nutation, polar motion, the Sun and
  /// Moon among the stars, and the observer's velocity, whose diurnal part (0.3" of diurnal
  /// aberration) turns with the Earth. That last one dominates: star directions drift from a
  /// fresh context by 0.022 mas per second advanced (measured in tst_sky_source: 0.11 mas after
  /// 5 s, 0.22 mas after 10 s, 1.3 mas after 60 s). Costs a few microseconds instead of
  /// eraApco13's ~50. utc() and the Earth angles are advanced; GAST keeps this epoch's equation
  /// of the equinoxes.
  ObservingContext advancedBy(double seconds) const;
  /// Observed place of an ICRS astrometric direction with no proper motion or parallax
  /// (a quasar-like source): eraAtciqz + eraAtioq.
  ObservedPlace observeDirection(double ra, double dec) const;
  /// The same with aberration and/or refraction left out, as observe(star, contents).
  ObservedPlace observeDirection(double ra, double dec, Contents contents) const;
  /// The astrometric place of a catalogue star at this epoch (proper motion and parallax to the
  /// date, eraAtccq; no light deflection, aberration or refraction) as a unit vector on the ICRS
  /// (GCRS) axes: the catalogue place a star tracker solves its attitude against.
  Vec3 astrometricDirection(const CatalogStar& star) const;
  /// Unit vector in n of the Sun and of the Moon (topocentric, observed, with refraction as
  /// set). Accurate to well under an arcminute: meant for exclusion angles.
  Vec3 sunEnu() const { return sunEnu_; }
  Vec3 moonEnu() const { return moonEnu_; }

  const UtcTime& utc() const { return utc_; }
  const Site& site() const { return site_; }
  const EarthOrientation& earthOrientation() const { return eo_; }
  const Weather& weather() const { return weather_; }
  bool refraction() const { return weather_.pressureHpa > 0.0; }
  /// TT as a two-part Julian date.
  double tt1() const { return tt1_; }
  double tt2() const { return tt2_; }
  /// Earth rotation angle (eraEra00 of UT1), rad.
  double earthRotationAngle() const { return era_; }
  /// Greenwich apparent sidereal time (eraGst06a), rad: the angle of the true equinox of date.
  double greenwichApparentSiderealTime() const { return gast_; }
  /// Greenwich mean sidereal time (eraGmst06), rad.
  double greenwichMeanSiderealTime() const { return gmst_; }
  /// Non-empty for a dubious year (ERFA status +1).
  const std::string& warning() const { return warning_; }

 private:
  struct Erfa;
  void init(const EarthOrientation& eo);
  ObservedPlace fromCirs(double ri, double di) const;
  Vec3 enuOfGeocentric(const double pGcrsAu[3]) const;
  void updateSunMoon();

  UtcTime utc_;
  Site site_;
  EarthOrientation eo_;
  Weather weather_;
  std::shared_ptr<const Erfa> erfa_;
  double tt1_ = 0.0, tt2_ = 0.0;
  double era_ = 0.0, gast_ = 0.0, gmst_ = 0.0;
  Vec3 sunEnu_ = Vec3::Zero(), moonEnu_ = Vec3::Zero();
  std::string warning_;
};

/// ENU unit vector of an observed azimuth (north = 0, east = pi/2) and zenith distance.
Vec3 enuFromAzZenith(double azimuth, double zenith);
/// Azimuth in [0, 2 pi) and elevation of an ENU vector (need not be unit).
void azElFromEnu(const Vec3& enu, double& azimuth, double& elevation);

/// The paper's simple model, eq. (6) with a J2000 catalogue vector:
///   r^n = C_n_e * Rz(A)^T * r^i,  r^i = (cos d cos a, cos d sin a, sin d) of the J2000 RA/Dec,
/// with A the Earth angle (the paper's sidereal angle: use the context's GAST, GMST or ERA).
/// No precession, nutation, aberration, proper motion, parallax, polar motion or refraction.
Vec3 simpleModelEnu(const CatalogStar& star, const Site& site, double earthAngle);

}  // namespace starcal::sky
