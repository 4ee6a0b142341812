// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file observability_prediction.h
/// The loop of analyzeObservability (observability.h), for the covariance of any state layout:
/// a template over the covariance's algebra (Cov), so that the paper's 15 states keep their
/// fixed-size, factored updates (CovPaper in observability.cpp) and any other layout takes the
/// block form (CovModel in observability_model.cpp) with the same loop: the exact motion of the
/// plan, the scenario's star source, the zero-velocity references, the curve and the segment
/// reports. Internal to the core (no public API).
///
/// A Cov provides:
///   static constexpr bool kModel: the IMU model's columns (else the filter's accumulate alone)
///   void step(CalibrationFilter&, const Mat3& C, double dt, const Vec3& w, const Vec3& f_n)   (kModel)
///       one accumulate call of the transition (w: true inertial body rate in m, rad/s)
///   bool cached(const Mat3& C, double dt): the last transition was one step at C, dt (a hold)
///   bool transition(CalibrationFilter&, bool cachedStep, bool single, const Mat3& C, double dt)
///       the transition of the step (false: nothing pending), cached for a single-step hold
///   void propagate(bool details)
///   void star(const Eigen::Matrix<double, 2, 3>& Hphi, const Eigen::Matrix<double, 2, 3>& Halpha,
///             const Eigen::Vector2d& Hoffset, double sx, double sy, bool details)
///   void velocity(double sigma, bool details)
///   void endStep()
///   Eigen::VectorXd sigma() const
///   SegmentObservability details(SegmentObservability s) const   (rank, eigenvalues, weak directions)
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "observability.h"
#include "simulator.h"
#include "tracker_updates.h"

namespace starcal::obs_detail {

/// What the loop leaves for the plan checks.
struct PredictionTrace {
  std::vector<std::int64_t> starIds;  ///< distinct stars sighted (sorted)
  int sightings = 0;
  std::vector<Vec3> sightedRs;  ///< each sighting's direction in s (runChecks only)
};

/// The reciprocals of the noise for the information's R^-1/2 H (a multiplication a sighting
/// instead of a division).
struct StarNoiseScale {
  double invX = 1.0, invY = 1.0, invVel = 1.0;
  static StarNoiseScale of(const Scenario& sc);
};

/// The sensor noise of a scenario.
struct StarNoise {
  double x = 0.0, y = 0.0;
};
inline StarNoise starNoiseOf(const Scenario& sc) {
  return {sc.filter.starNoise ? *sc.filter.starNoise : sc.star.noiseX,
          sc.filter.starNoise ? *sc.filter.starNoise : sc.star.noiseY};
}

inline StarNoiseScale StarNoiseScale::of(const Scenario& sc) {
  const StarNoise n = starNoiseOf(sc);
  return {1.0 / n.x, 1.0 / n.y, 1.0 / sc.zeroVelocitySigma};
}

/// The prediction's loop (see the file comment). sigma0: the degrees' reference.
template <class Cov>
PredictionTrace runPrediction(const Scenario& sc, const ObservabilityOptions& opt, Simulator& sim,
                              CalibrationFilter& filter, Cov& cov, const Eigen::VectorXd& sigma0,
                              ObservabilityReport& rep) {
  PredictionTrace tr;
  const Trajectory& traj = sim.trajectory();
  const RunTruth truth = sim.truth();
  const Mat3 C_m_s = installationDcm(truth.installation);
  const InstallationRotations trueInstallation(truth.installation);  // the star model's, once
  const Vec3 f_n = -gravityN(sc.site);
  const Vec3 w_ie_n = earthRateN(sc.site);
  const double dtImu = 1.0 / sc.imu.rateHz;
  const StarNoise noise = starNoiseOf(sc);
  const std::unique_ptr<StarSource> source = makeStarSource(sim.scenario());
  Rng rng(Rng::deriveSeed(sc.seed, 2));
  std::vector<SkyStar> sky;
  const bool details = opt.segmentDetails;
  const bool offset = filter.layout().timeOffset() >= 0;
  const double T = traj.duration();
  rep.duration = T;
  const double starPeriod = 1.0 / sc.star.rateHz;
  const double tanHalfX = std::tan(0.5 * sc.star.fieldX), tanHalfY = std::tan(0.5 * sc.star.fieldY);
  double nextStar = starPeriod, nextVel = sc.zeroVelocityInterval;
  const double step = std::min({opt.stepInterval, starPeriod, sc.zeroVelocityInterval});
  std::size_t segIdx = 0;
  const auto& spans = traj.spans();
  const auto& pieces = traj.pieces();
  std::size_t pieceIdx = 0;
  double nextCurve = 0.0;
  auto pushCurve = [&](double t) {
    if (opt.historyInterval <= 0) return;
    ObservabilityPoint p;
    p.t = t;
    p.sigma = cov.sigma();
    p.degree = sigma0.cwiseQuotient(p.sigma);
    rep.curve.push_back(p);
    nextCurve = t + opt.historyInterval;
  };
  if (opt.historyInterval > 0) rep.curve.reserve(static_cast<std::size_t>(T / opt.historyInterval) + 2);
  pushCurve(0.0);

  auto segmentReport = [&](int segment, double tEnd) {
    SegmentObservability s;
    s.segment = segment;
    s.end = tEnd;
    s.sigma = cov.sigma();
    s.degree = sigma0.cwiseQuotient(s.sigma);
    s.starSightings = tr.sightings;
    if (!opt.segmentDetails) return s;
    return cov.details(std::move(s));
  };
  // The inertial body rate in m (the IMU model's columns), from the exact motion.
  auto rateAt = [&](const MotionPiece* p, double t, const Mat3& C) {
    const Vec3 w = C.transpose() * w_ie_n;
    return p ? Vec3(w + p->axis * p->rateAt(t)) : w;
  };

  double t = 0.0;
  while (t < T - 1e-9) {
    const double tNext = std::min(T, t + step);
    // Accumulate the covariance sums over [t, tNext] from the exact motion: one call per
    // constant-attitude piece, IMU-rate sub-steps inside rotations. The pieces are in time
    // order and a only grows, so the search resumes where it stopped (the same piece as a
    // search from the first one).
    double a = t;
    bool single = false;  // the step is one accumulate call: (C1, dt1) below
    Mat3 C1 = Mat3::Zero();
    double dt1 = 0.0;
    bool cachedStep = false;
    while (a < tNext - 1e-12) {
      while (pieceIdx < pieces.size() && !(a < pieces[pieceIdx].t1 - 1e-12)) ++pieceIdx;
      const MotionPiece* piece =
          pieceIdx < pieces.size() && a >= pieces[pieceIdx].t0 - 1e-12 ? &pieces[pieceIdx] : nullptr;
      const double b = piece ? std::min(tNext, piece->t1) : tNext;
      if (!piece || (piece->rate0 == 0.0 && piece->accel == 0.0)) {
        const Mat3 C = traj.attitude(a);
        if (a == t && !(b < tNext - 1e-12)) {
          // The whole step at one attitude. Its transition depends only on C and the step
          // length (the filter's sums start from zero): a hold repeats the previous step's.
          single = true;
          C1 = C;
          dt1 = b - a;
          if (cov.cached(C1, dt1)) {
            cachedStep = true;
            break;
          }
        }
        if constexpr (Cov::kModel)
          cov.step(filter, C, b - a, rateAt(nullptr, a, C), f_n);
        else
          filter.accumulate(C, f_n, Vec3::Zero(), b - a);
      } else {
        // At a constant rate the attitude of the next full sub-step is this one's turned by
        // rate * dtImu about the same body axis: one matrix product instead of a Rodrigues
        // rotation (the same attitudes to rounding, about 1e-14 rad over a turn).
        const bool constantRate = piece->accel == 0.0;
        const Mat3 Rd = constantRate ? axisAngle(piece->axis, piece->rate0 * dtImu) : Mat3::Identity();
        Mat3 C;
        bool haveC = false;  // C is the previous full sub-step's attitude at a constant rate
        for (double u = a; u < b - 1e-12; u += dtImu) {
          const double h = std::min(dtImu, b - u);
          if (haveC && h == dtImu) {
            const Mat3 Cn = C * Rd;
            C = Cn;
          } else {
            C = traj.attitude(u + 0.5 * h);
            haveC = constantRate && h == dtImu;
          }
          if constexpr (Cov::kModel)
            cov.step(filter, C, h, rateAt(piece, u + 0.5 * h, C), f_n);
          else
            filter.accumulate(C, f_n, Vec3::Zero(), h);
        }
      }
      a = b;
    }
    if (cov.transition(filter, cachedStep, single, C1, dt1)) cov.propagate(details);
    t = tNext;
    const Mat3 C_n_m = traj.attitude(t);
    if (t >= nextStar - 1e-9) {
      nextStar += starPeriod;
      const Mat3 C_n_s = C_n_m * C_m_s;
      source->observe(t, C_n_s, sim.C_n_i(t), rng, sky);
      for (const SkyStar& st : sky) {
        const Vec3 r_s = C_n_s.transpose() * st.r_n;
        // inField(r_s, fieldX, fieldY) with its two tangents taken once.
        if (!(r_s.z() > 0.0) || !(std::abs(r_s.x() / r_s.z()) <= tanHalfX && std::abs(r_s.y() / r_s.z()) <= tanHalfY))
          continue;
        // Information: H at the truth, projected on the tangent plane like the filter does.
        Vec3 rp;
        Eigen::Matrix<double, 3, kNumStates> H3;
        CalibrationFilter::starModel(st.r_n, C_n_m, trueInstallation, rp, H3);
        const Eigen::Matrix<double, 2, 3> E = tangentBasis(rp);  // the filter's update basis
        const Eigen::Matrix<double, 2, 3> Hup = E * H3.middleCols<3>(kPhi), Hua = E * H3.middleCols<3>(kAlpha);
        Eigen::Vector2d Hoff = Eigen::Vector2d::Zero();
        if (offset) {
          // The time offset's column: the star moves at the body's inertial rate (tracker_updates.h).
          const MotionPiece* p = nullptr;
          for (const MotionPiece& q : pieces)
            if (t >= q.t0 && t < q.t1) p = &q;
          Vec3 drdd;
          delayedStar(st.r_n, C_n_m, truth.installation, rateAt(p, t, C_n_m), 0.0, &drdd);
          Hoff = E * drdd;
        }
        cov.star(Hup, Hua, Hoff, noise.x, noise.y, details);
        tr.starIds.push_back(st.id);
        ++tr.sightings;
        if (opt.runChecks) tr.sightedRs.push_back(r_s);
      }
    }
    if (t >= nextVel - 1e-9) {
      nextVel += sc.zeroVelocityInterval;
      cov.velocity(sc.zeroVelocitySigma, details);
    }
    cov.endStep();
    if (opt.historyInterval > 0 && t >= nextCurve - 1e-9) pushCurve(t);
    while (segIdx < spans.size() && spans[segIdx].end <= t + 1e-9) {
      rep.segments.push_back(segmentReport(static_cast<int>(segIdx), spans[segIdx].end));
      ++segIdx;
    }
  }
  while (segIdx < spans.size()) {
    rep.segments.push_back(segmentReport(static_cast<int>(segIdx), spans[segIdx].end));
    ++segIdx;
  }
  std::sort(tr.starIds.begin(), tr.starIds.end());
  tr.starIds.erase(std::unique(tr.starIds.begin(), tr.starIds.end()), tr.starIds.end());
  return tr;
}

/// Weak directions from the predicted posterior covariance P over layout L (observability.cpp).
std::vector<WeakDirection> weakDirections(const StateLayout& L, const StateMatX& P, const Eigen::VectorXd& sigma0,
                                          double couplingThreshold);
/// The prediction over a layout beyond the paper's 15 (observability_model.cpp): the loop with the
/// block covariance.
PredictionTrace predictModel(const Scenario& sc, const ObservabilityOptions& opt, Simulator& sim,
                             CalibrationFilter& filter, const Eigen::VectorXd& sigma0, ObservabilityReport& rep);
/// The checks that name the IMU model's weak states with the advice that makes them observable.
void modelStateChecks(const Trajectory& traj, ObservabilityReport& rep, const GlobalStateVec& target);

}  // namespace starcal::obs_detail
