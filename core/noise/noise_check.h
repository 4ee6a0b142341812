// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file noise_check.h
/// The noise a calibration run's data show, against the noise its filter assumed (docs/verdict.md,
/// "Noise check"). A NoiseObserver (noise_observer.h) hands every IMU sample, star update and
/// velocity update of the session's pipeline to a NoiseMonitor; its evidence goes with the run
/// (RunResult::noise) into the verdict:
///   - ARW: the gyro increments of the static segments, summed over 1-s blocks; the difference of
///     two consecutive blocks has variance 2 N^2 T (the Allan variance at tau = T = 1 s);
///   - VRW: the static segments' velocity innovations: between two zero-velocity updates the
///     filter's velocity grows by what the accelerometers integrate, d_k = v-(t_k) - v+(t_k-1);
///     the difference of two consecutive d has variance 2 N^2 T (T the update interval);
///   - the star sensor's error: the star residuals of each static stretch about the one attitude
///     that fits them best (Wahba's problem): sum (r / sigma)^2 / (2 n - 3) = (sigma_data /
///     sigma_stated)^2.
/// A static segment is a hold of the plan (2 s after its start to 0.5 s before its end) whose 1-s
/// blocks of data turned by less than 0.5 deg/s. Outliers (above 5 robust sigma) are left out.
/// Plain C++20, no I/O; memory bounded.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine.h"
#include "noise/noise_evidence.h"
#include "scenario.h"

namespace starcal::noise {

class NoiseMonitor {
 public:
  /// sc: the resolved scenario (its plan gives the holds, its keys the stated noise: the filter's
  /// Q from filter.q.* when set, else imu.*; the star noise is each star's own sigma, which the
  /// filter uses as R).
  explicit NoiseMonitor(const Scenario& sc);
  /// Every IMU sample, in order (bridged: made up over a gap, not data).
  void addImu(const ImuSample& s, bool bridged = false);
  void addImuBlock(const ImuSample* s, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) addImu(s[i]);
  }
  /// A star frame and the engine's answer (only accepted stars count).
  void addStars(const StarFrame& f, const std::vector<UpdateInfo>& infos);
  /// A velocity update at engine time t: the velocity (n) before and after it, the attitude.
  void addVelocityUpdate(double t, const Vec3& vBefore, const Vec3& vAfter, const Mat3& C_n_m);
  NoiseEvidence evidence() const;

 private:
  struct StarObs {
    Vec3 r_s, r_n;
    double sx, sy;
  };
  bool inHold(double t0, double t1) const;
  void endBlock();
  void closeStretch();
  std::vector<std::pair<double, double>> holds_;  // plan holds with margins, s
  bool plan_ = false;
  Vec3 statedArw_, statedVrw_;
  std::string arwKey_, vrwKey_, starKey_;
  // 1-s blocks
  std::int64_t M_ = 0;
  double dt_ = 0.0;
  std::int64_t n_ = 0;
  Vec3 sumW_ = Vec3::Zero(), sumF_ = Vec3::Zero();
  double blockStart_ = 0.0;
  bool blockOk_ = true;
  bool prevStatic_ = false;
  Vec3 prevW_ = Vec3::Zero();
  double staticSince_ = -1.0;  // start of the current static stretch (s), -1: none
  double staticSeconds_ = 0.0;
  std::vector<Vec3> gyroD2_;  // squared block differences per axis, rad^2
  // velocity innovations
  bool haveVel_ = false, haveD_ = false;
  double lastVelT_ = 0.0, lastInterval_ = 0.0;
  Vec3 lastAfter_ = Vec3::Zero(), lastD_ = Vec3::Zero();
  std::vector<Vec3> velE2_;  // squared differences of d per axis, (m/s)^2
  double velInterval_ = 0.0;
  // stars
  std::vector<StarObs> pending_, stretch_;
  double starChi2_ = 0.0, starDof_ = 0.0;
  std::uint64_t starCount_ = 0, starOutliers_ = 0;
  double statedStarVar_ = 0.0;  // sum of sigma^2 (for the stated mean)
  std::uint64_t statedStarN_ = 0;
};

/// One reason of the noise check: computeVerdict makes it a VerdictReason (same code, severity,
/// message and args; no states). Its own type so that this module does not include the verdict
/// (verdict.h includes run_result.h, which holds the evidence: an include cycle).
struct NoiseReason {
  enum class Severity { Info, Warning, Fail };
  std::string code;
  Severity severity = Severity::Info;
  std::string message;
  std::vector<std::string> args;
};

/// The verdict's reasons from the evidence (computeVerdict calls it; docs/verdict.md): per
/// measured term, noise_understated (Fail) when the scenario states less than 1/factor of what the
/// data show on an axis, noise_overstated (Warning) when more than factor times; noise_consistent
/// (Info) for the others; noise_not_checked (Info) for terms with too little static data. The
/// args of the first two: term ("ARW", "VRW", "star noise"), key, stated, data (per axis), " (x, y,
/// z)" or "", ratio, unit, source, static seconds; of noise_consistent: factor, the ratios; of
/// noise_not_checked: the terms, static seconds.
void appendNoiseReasons(const NoiseEvidence& ev, double factor, std::vector<NoiseReason>& out);

}  // namespace starcal::noise
