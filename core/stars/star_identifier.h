// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file star_identifier.h
/// Identification of unidentified star spots (catalogue code 0, or logs without ids) against
/// the scenario's catalogue, the way a star tracker's host does it (docs/live.md, "Unidentified
/// spots"):
///  - tracking: the catalogue stars in the field are predicted from the current attitude and
///    installation estimate (C_n_s), each spot is matched within a chi-square gate from the
///    predicted direction's covariance (the estimate's rotation covariance plus the spot noise);
///    a spot with two candidates, or a star with two spots, is ambiguous and left out; the
///    unique matches then fix the frame's rotation (Wahba, SVD) and every spot is matched again
///    within a tight gate of its noise, a tentative match that fails it being rejected;
///  - lost in space, for the first frame or after a loss (too few tracked stars): triangles of
///    the brightest spots are matched against an index of catalogue star pairs sorted by
///    angular separation, built for the field size (pairs closer than the field diagonal), with
///    the handedness of the triangle checked; each triangle hypothesis gives an attitude from the
///    real sky at the frame's time, which must be confirmed by at least one further star (a
///    4th spot within the tight gate of a predicted star) and by at least half the stars it
///    predicts, and must be the only such hypothesis.
/// Counters say how many spots were identified, unmatched, ambiguous and rejected.
/// Deterministic (no clock, no random numbers). Plain C++20, no Qt.
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "engine.h"
#include "pipeline/events.h"
#include "scenario.h"
#include "sky/sky_clock.h"
#include "stars/star_reference.h"
#include "states.h"

namespace starcal::sky {
class CatalogStarSource;
}

namespace starcal::live {

struct IdentifierOptions {
  double trackGateSigma = 5.0;                        ///< tracking gate, sigma (chi-square of 2 dof below its square)
  double tightGateSigma = 5.0;                        ///< after the frame's rotation fit: spot sigma times this ...
  double tightGateFloor = 2.0 * 4.84813681109536e-6;  ///< ... plus this, rad
  /// A spot with a second catalogue star within this many tight gates is ambiguous: it may be
  /// the blend of the two (a double star the sensor does not resolve).
  double blendFactor = 3.0;
  int lisSpots = 10;       ///< brightest spots tried in triangles
  int lisMinVerified = 4;  ///< stars a lost-in-space solution must match (3 of the pattern + 1)
  int trackMinStars = 3;   ///< fewer identified in tracking (of at least 3 spots): lost
  double fieldMargin = 1.0 * 0.017453292519943295;  ///< rad, predicted field widened by this on each side
  int maxHypothesesPerTriangle = 50;                ///< a triangle with more candidates does not discriminate: next one
  double fallbackSigma = 1e-5;                      ///< rad, a spot with sigma 0
};

struct IdentificationCounters {
  std::uint64_t frames = 0;  ///< frames with spots
  std::uint64_t spots = 0;
  std::uint64_t identified = 0;  ///< spots matched to a catalogue star
  std::uint64_t unmatched = 0;   ///< no catalogue star within the gate (false spots, stars not in the catalogue)
  std::uint64_t ambiguous = 0;   ///< two or more candidates (or a candidate claimed by two spots)
  std::uint64_t rejected = 0;    ///< a tentative match that failed the tight gate after the frame's fit
  std::uint64_t tracked_frames = 0;
  std::uint64_t lost_in_space_frames = 0;  ///< frames that ran lost in space
  std::uint64_t lost_in_space_solved = 0;
  std::uint64_t lost_in_space_failed = 0;
  std::uint64_t losses = 0;            ///< tracking found too few stars: lost in space instead
  std::uint64_t untracked_frames = 0;  ///< the estimate too uncertain for tracking (gate beyond the field margin)
};

/// What tracking predicts from: the attitude of s and the covariance of its rotation error
/// delta in s (rad^2), r_s(true) = r_s(pred) + r_s(pred) x delta.

/// Jacobian of the rotation error delta of a predicted star direction in s with respect to the
/// filter's error state (states.h): r_s = C_s_m(alpha) C_m_n (I - [phi x]) r_n (filter.cpp) is, to
/// first order, r_pred + r_pred x (J x), J = [C_s_n (phi) | 0 | 0 | 0 | -A (alpha)], with
/// C_s_m(alpha + h e_j) C_m_s(alpha) = I + h [a_j x] (central differences). C_n_m: computed
/// attitude; alpha: installation estimate. Checked against finite differences (tst_star_identifier).
Eigen::Matrix<double, 3, kNumStates> starRotationJacobian(const Mat3& C_n_m, const Vec3& alpha);

class StarIdentifier {
 public:
  /// The scenario's catalogue (in catalogue mode whatever its star mode), sensor field, sky
  /// (site, epoch, Earth orientation, weather, device.star_vectors) and magnitude limit.
  explicit StarIdentifier(const Scenario& sc, IdentifierOptions opt = {});
  /// The same, on a given sky clock (the star reference's: SkyReference::clock()).
  StarIdentifier(const Scenario& sc, const sky::SkyClock& clock, IdentifierOptions opt = {});
  ~StarIdentifier();

  struct Result {
    bool solved = false;                 ///< an attitude was found (tracking or lost in space)
    bool lostInSpace = false;            ///< it came from lost in space
    Mat3 C_n_s = Mat3::Identity();       ///< the frame's fitted attitude when solved
    std::vector<int> star;               ///< per spot: catalogue row (0-based) or -1
    std::vector<StarMeasurement> stars;  ///< the identified spots, with r_n of the frame time
  };
  /// Identifies the spots of one frame. With a prior, tracking first (lost in space after a
  /// loss); without, lost in space. Counts into counters().
  Result identify(const FrameTime& ft, const std::vector<Spot>& spots, const AttitudePrior* prior);
  /// Lost in space alone (no counters): for tests and the benchmark.
  Result lostInSpace(const FrameTime& ft, const std::vector<Spot>& spots);

  const IdentificationCounters& counters() const { return c_; }
  nlohmann::json toJson() const;
  /// Pairs in the lost-in-space index (built on first use).
  std::size_t indexPairs();
  const sky::CatalogStarSource& sky() const { return *sky_; }

 private:
  struct FieldCand;
  struct LisSearch;  ///< one lost-in-space search (star_identifier.cpp)
  double skyTime(const FrameTime& ft) const { return clock_.secondsSinceEpoch(ft.t, ft.taiNs); }
  double spotSigma(const Spot& s) const;
  void buildIndex();
  /// Matches spots to the stars predicted at C_n_s within gates; fills r.
  int matchTight(double t, const std::vector<Spot>& spots, const Mat3& C_n_s, Result& r,
                 std::vector<int>* rejected = nullptr);
  Result track(double t, const std::vector<Spot>& spots, const AttitudePrior& prior, int& ambiguous, int& rejected);
  Scenario sc_;
  IdentifierOptions opt_;
  std::unique_ptr<sky::CatalogStarSource> sky_;
  sky::SkyClock clock_;
  double maxSep_ = 0.0;
  bool indexBuilt_ = false;
  std::vector<Vec3> cat_;                     // catalogue unit vectors (ICRS at the epoch), usable stars only
  std::vector<std::uint32_t> catRow_;         // row in the catalogue of cat_[k]
  std::vector<double> pairAngle_;             // sorted
  std::vector<std::uint32_t> pairA_, pairB_;  // indices into cat_
  IdentificationCounters c_;
};

/// The spots of star events identified on the source side (LiveSession::identifySpots): the
/// identifier is built on the first frame with spots, on the given sky clock (the star reference's),
/// and tracks with the attitude `prior` gives at that time (the engine's), lost in space without.
class SpotIdentification {
 public:
  SpotIdentification(const Scenario& sc, const sky::SkyClock& clock, IdentifierOptions opt,
                     const AttitudePriorSource* prior)
      : sc_(sc), clock_(clock), opt_(opt), prior_(prior) {}
  /// The identified spots join the event's stars; its spots stay as they came (what the tracker saw:
  /// a frame of spots is not an empty frame, EngineFeeder's empty_star_frames).
  void identify(StarEvent& st);
  /// Null before the first frame with spots.
  const StarIdentifier* identifier() const { return id_.get(); }

 private:
  Scenario sc_;
  sky::SkyClock clock_;
  IdentifierOptions opt_;
  const AttitudePriorSource* prior_;
  std::unique_ptr<StarIdentifier> id_;
};

}  // namespace starcal::live
