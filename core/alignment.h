// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file alignment.h
/// Coarse alignment on a static base from the data alone: no truth, no plan attitude.
///
///  - Level (pitch, roll of m) from the mean specific force over the static samples so far
///    (error about nabla / g).
///  - Heading from the identified stars seen while static: C_n_s from Wahba's problem (SVD) over
///    the pairs (u_s, r_n(t)) of every frame of the static window (the base is still, so C_n_s is
///    one matrix; the sky's rotation is in r_n(t)), then C_n_m = C_n_s C_s_m(alpha prior). Its
///    heading error is the heading part of the installation error plus noise / star separation.
///    The tilt of that C_n_m is replaced by the levelled one.
///  - With one star only (a narrow field, or a tracker that reports one star) after
///    AlignmentOptions::singleStarWait of static data: the heading that turns that star, seen
///    through the installation prior and the level, onto its r_n (one rotation about the
///    vertical). Its error carries the level's error divided by the star's zenith distance (the
///    Jacobian of nabla says so): a zenith-looking sensor's one star gives no usable heading, and
///    a heading sigma (without the installation's correlated part) above maxSingleStarSigma, or
///    a whole heading sigma above maxSingleStarHeadingSigma, is refused (keep waiting).
///  - Without stars (none identified within AlignmentOptions::maxStarWait of static data):
///    analytic gyrocompassing, the heading from the horizontal part of the mean gyro rate (error
///    about eps / (w_ie cos L): fine for navigation-grade gyros, hopeless for 1 deg/h ones; the
///    covariance says so).
///
/// The initial covariance is the alignment's own: phi = J_alpha d_alpha + J_nabla d_nabla +
/// J_eps d_eps + J_noise n, with every Jacobian taken by central differences of the very solver
/// that produced the attitude, so P0 carries the phi-alpha, phi-nabla and phi-eps correlations
/// (the heading from stars is wrong by exactly the installation error's heading part, and the
/// filter must know it to stay consistent).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine.h"

namespace starcal {

struct AlignmentOptions {
  double staticRate = 0.3 * 0.017453292519943295;      ///< rad/s: a sample turning faster is motion
  double staticAccel = 0.2;                            ///< m/s^2: | |f| - g | above this is motion
  double minStatic = 1.0;                              ///< s of static data before the level is trusted
  int minStars = 2;                                    ///< distinct stars for a heading from stars
  double maxNoiseSigma = 0.02 * 0.017453292519943295;  ///< rad: accept when the noise part of phi is below
  double singleStarWait = 20.0;  ///< s of static data with one star only: heading from the level and that star
  int minSingleStarFrames = 3;   ///< frames of that star before it is used alone
  double maxSingleStarSigma =
      0.1 * 0.017453292519943295;  ///< rad: refused when the heading sigma from all but the
                                   ///< installation (which the filter undoes) is above: a star near the zenith
                                   ///< carries the level's error divided by its zenith distance
  /// rad: a level-and-star heading whose whole 1-sigma (the installation's part included) is above
  /// this is refused too: the filter undoes that part only while it is linear, and a 3.5 deg heading
  /// error (a 10' installation prior through a star 5 deg from the zenith) left alpha 32 sigma off.
  double maxSingleStarHeadingSigma = 1.0 * 0.017453292519943295;
  double maxStarWait = 120.0;  ///< s of static data without a usable star geometry: gyrocompass
  double maxGyrocompassSigma = 2.0 * 0.017453292519943295;  ///< rad: a worse heading is refused (keep waiting)
  double outlierSigma = 6.0;  ///< a star pair off the common C_n_s by more sigmas is left out (misidentified)
};

/// Priors of the error states the alignment depends on (1-sigma, SI) and the installation
/// nominal: from the scenario's P0 (initialSigma) and noise densities.
struct AlignmentPriors {
  Vec3 alpha0 = Vec3::Zero();          ///< installation prior (nominal), rad
  Vec3 sigmaAlpha = Vec3::Zero();      ///< rad
  Vec3 sigmaNabla = Vec3::Zero();      ///< m/s^2
  Vec3 sigmaEps = Vec3::Zero();        ///< rad/s
  Vec3 arw = Vec3::Zero();             ///< rad/sqrt(s)
  Vec3 vrw = Vec3::Zero();             ///< m/s/sqrt(s)
  StateVec sigma0 = StateVec::Ones();  ///< the diagonal P0 the covariance starts from (dV, eps, nabla, alpha)
};

struct AlignmentResult {
  double t = 0.0;                      ///< s, time of validity: the engine starts here
  Mat3 C_n_m = Mat3::Identity();       ///< aligned attitude
  StateMat P0 = StateMat::Identity();  ///< full initial covariance (phi blocks from the alignment)
  std::string method;                  ///< "stars", "level_and_star" or "gyrocompass"
  int stars = 0;                       ///< distinct stars used
  int frames = 0;                      ///< star frames used
  double staticSeconds = 0.0;          ///< length of the static window used
  int outliers = 0;                    ///< star pairs left out as misidentified
  Vec3 sigmaPhi = Vec3::Zero();        ///< rad, sqrt(diag(P0_phi))
  std::string text;                    ///< one line for the operator
};

/// Feed it the events of a session from its start, in order. It keeps the current static
/// window (a moving sample resets it) and the star pairs seen inside it.
class CoarseAligner {
 public:
  CoarseAligner(const Site& site, const AlignmentPriors& priors, AlignmentOptions opt = {});
  void addImu(const ImuSample& s);
  /// A star frame (identified stars with r_n). Returns the alignment when this frame completes it.
  std::optional<AlignmentResult> addStars(const StarFrame& f);
  /// After an IMU sample: the gyrocompass alignment when no usable star geometry came within
  /// maxStarWait of static data (and its heading sigma is acceptable).
  std::optional<AlignmentResult> fallback();
  /// Mean body rate over the static window (Earth rate + drift), rad/s; zero before any.
  Vec3 staticRate() const;
  double staticSeconds() const { return staticT_; }
  /// Why there is no alignment yet (for the operator).
  std::string waitingFor() const;

 private:
  struct Pair {
    Vec3 u_s, r_n;
    double sigma;
    std::int64_t id;
  };
  struct Inputs {
    Vec3 f_m, w_m, alpha0;
    std::vector<Pair> pairs;
  };
  enum class Heading { Stars, LevelAndStar, Gyrocompass };
  std::optional<Mat3> solve(const Inputs& in, Heading how) const;
  std::optional<AlignmentResult> finish(double t, Heading how);
  void rejectOutliers();
  void reset();
  Site site_;
  AlignmentPriors pri_;
  AlignmentOptions opt_;
  double g_;
  Vec3 sumDv_ = Vec3::Zero(), sumDth_ = Vec3::Zero();
  double staticT_ = 0.0;
  double lastT_ = 0.0;
  std::vector<Pair> pairs_;
  int frames_ = 0;
  int outliers_ = 0;
  double lastFallbackTry_ = -1.0;
  double lastSingleTry_ = -1.0;
};

/// Deterministic Wahba solution C maximising sum w_i r_i^T C b_i (SVD, proper rotation).
Mat3 wahba(const std::vector<Vec3>& b, const std::vector<Vec3>& r, const std::vector<double>& w);

}  // namespace starcal
