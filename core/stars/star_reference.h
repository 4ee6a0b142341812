// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file star_reference.h
/// Where the receiver gets a star's reference direction r_n. A star tracker sends, per star, a
/// catalogue code and id and the measured direction u_s; the filter also needs the star's
/// direction in n at the frame's time, which comes from the sky: the catalogue through the
/// ERFA observed-place path (core/sky/observe.h), at the frame's UTC. Nothing here knows the
/// sender's truth, plan or seed.
///
/// Codes (link::catalogue): 1 HIP, 2 HR, 3 Tycho-2 (TYC1*100000 + TYC2*10 + TYC3), looked up by
/// the catalogue's ids ("HIP<n>", "HR<n>", "TYC<a>-<b>-<c>"); 255 the row of the scenario's
/// catalogue (1-based); 254 a star the sender announced with STAR_DEFINE (protocol 1.1): a
/// fixed direction r_i in the frame of StarCal's simple sky model, r_n = C_n_e Rz(A)^T r_i
/// with A the Greenwich apparent sidereal time (eq. (6); the simulator's synthetic stars).
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "scenario.h"
#include "sky/sky_clock.h"

namespace starcal::sky {
class CatalogStarSource;
class ObservingContext;
}  // namespace starcal::sky

namespace starcal::live {

/// The time of a star frame: engine time, and TAI when the source's clock is related to TAI.
struct FrameTime {
  double t = 0.0;                     ///< s, engine time
  std::optional<std::int64_t> taiNs;  ///< ns since 1970-01-01T00:00:00 TAI
};

/// A STAR_ATTITUDE brought to n: the attitude, and the covariance (rad^2, in s, added to the
/// tracker's own) of what the conversion cannot know: where in the field the tracker's stars were.
struct AttitudeReference {
  Mat3 C_n_s = Mat3::Identity();
  Mat3 addedCov = Mat3::Zero();
};

class StarReferenceProvider {
 public:
  virtual ~StarReferenceProvider() = default;
  /// Reference direction in n (unit) of star `id` of catalogue code `catalogue` at the frame
  /// time; nothing when the star is unknown.
  virtual std::optional<Vec3> direction(std::uint8_t catalogue, std::int64_t id, const FrameTime& t) = 0;
  /// A STAR_DEFINE announcement: star `id` of code 254 has direction r_i (simple-model frame).
  virtual void define(std::int64_t id, const Vec3& r_i) { (void)id, (void)r_i; }
  /// C_n_c at the frame time for the reference frame c of a STAR_ATTITUDE (link::attitude_frame:
  /// 0 the simple model's inertial frame, 1 GCRS); nothing for a frame it does not know.
  virtual std::optional<Mat3> celestialToN(std::uint8_t frame, const FrameTime& t) {
    (void)frame, (void)t;
    return std::nullopt;
  }
  /// A tracker's attitude C_c_s (frame code as celestialToN) as C_n_s at the frame time, with its
  /// covariance cov (rad^2, in s) and starsUsed stars in its solution (0 = unknown). Here C_n_c
  /// C_c_s and nothing added; nothing for a frame it does not know.
  virtual std::optional<AttitudeReference> attitudeToN(std::uint8_t frame, const Mat3& C_c_s, const Mat3& cov,
                                                       int starsUsed, const FrameTime& t);
};

/// C_n_gcrs at TAI elapsed tSinceEpoch s after the scenario's epoch: the ERFA celestial-to-
/// terrestrial matrix (eraC2t06a: IAU 2006/2000A precession-nutation, Earth rotation angle of
/// UT1, polar motion) then ECEF to ENU at the site. UT1-UTC and polar motion from the scenario's
/// sky (the EOP file's values at that date when it names one). Used by the receiver for
/// STAR_ATTITUDE frames in GCRS and by the simulated device that sends them.
Mat3 gcrsToEnu(const Scenario& sc, double tSinceEpoch);

/// The sky as a receiver knows it: the scenario's site, epoch, weather, Earth orientation and
/// catalogue, and the stars announced on the link.
class SkyReference : public StarReferenceProvider {
 public:
  /// r_n contains what the scenario's device.star_vectors says the tracker's u_s contains
  /// (default observed: aberration, light deflection and refraction in, as a camera on the
  /// ground sees it, the full ERFA observed place).
  explicit SkyReference(const Scenario& sc);
  ~SkyReference() override;
  std::optional<Vec3> direction(std::uint8_t catalogue, std::int64_t id, const FrameTime& t) override;
  void define(std::int64_t id, const Vec3& r_i) override;
  std::optional<Mat3> celestialToN(std::uint8_t frame, const FrameTime& t) override;
  /// A GCRS attitude solved against catalogue places from star directions that contain what the
  /// scenario's device.star_vectors says (docs/protocol.md 5.8): for `geometric` C_n_gcrs C_c_s;
  /// for `observed` and `astrometric` the attitude holds the aberration (and the refraction) of
  /// its field. C_n_s is then the rotation that takes five points of the field (the boresight and
  /// the middles of the edges) from s through C_c_s to their places in n with that content
  /// (Wahba), corrected by what the rest of that map (a scale and shear S: differential
  /// aberration, refraction) does to the tracker's own solution at its stars: their weighted
  /// centroid and second moments, which the information matrix cov^-1 of a Wahba solution holds.
  /// A covariance without them (a diagonal one: sigmas per axis) leaves the stars' positions
  /// unknown: addedCov is then what S does to stars uniform in the field (docs/algorithm.md,
  /// "Attitude-output trackers").
  std::optional<AttitudeReference> attitudeToN(std::uint8_t frame, const Mat3& C_c_s, const Mat3& cov, int starsUsed,
                                               const FrameTime& t) override;

  /// The session counts and names unknown ids (stars_unknown_id) and frames without TAI.
  /// Seconds since the scenario epoch (TAI elapsed) of a frame time.
  double secondsSinceEpoch(const FrameTime& t) const { return clock_.secondsSinceEpoch(t.t, t.taiNs); }
  /// The sky clock of the scenario's epoch (shared with the spot identifier).
  const sky::SkyClock& clock() const { return clock_; }

 private:
  void loadCatalogue();
  sky::ObservingContext attitudeContext(double t);  ///< cached per sc.sky.refreshInterval
  double simpleAngle(double t);                     ///< the simple model's Earth angle at t s since the epoch
  Scenario sc_;
  std::unique_ptr<sky::CatalogStarSource> cat_;
  bool catTried_ = false;
  std::string catError_;
  std::map<std::pair<int, std::int64_t>, std::size_t> index_;  // (code, number) -> catalogue row
  std::map<std::int64_t, Vec3> defined_;
  sky::SkyClock clock_;
  double lastT_ = -1e300;
  std::optional<double> anchorT_;  // s since epoch, where the simple model's angle is taken
  double anchorA_ = 0.0;
  Mat3 C_n_e_;
  std::unique_ptr<sky::ObservingContext> actx_;
  double actxT_ = 0.0;
};

}  // namespace starcal::live
