// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file time_offset_search.h
/// A search for a star-minus-IMU time offset beyond the time-offset state's prior (issue 22;
/// docs/algorithm.md, "Time offset: the search").
///
/// The time-offset state is linearised about its estimate and its stars are gated like every
/// star: star times 500 ms late against a 50 ms prior put the stars of a 15 deg/s turn 7.5 deg
/// off, the gate rejects them, and the state never learns the offset (it reported 83 +- 2.6 ms
/// under a PASS). So after every turn (the body turning relative to n faster than a threshold)
/// the search takes the star frames of the turn and of some seconds around it, and finds the
/// offset d in [-maxOffset, +maxOffset] that makes them agree with the IMU's own record of the
/// turn:
///
///   J(d) = min over (a, phi) of  sum_k w_k |E_k (u_k - Exp(a) C_s_m C_m_n(t_k - d) r_n(t_k - d))|^2
///                                + |(a, phi)|^2 / (1 deg)^2
///
/// with C_m_n(t) the attitude the gyro increments give backwards from the engine's present one
/// (no filter feedback inside the window), r_n(t_k - d) the star's reference turned back by the
/// Earth's rate, a a rotation in s and phi one in n (the installation and attitude errors the
/// filter has not settled yet; linearised, E_k the tangent basis of the prediction), w_k =
/// 1 / sigma_k^2. J is a chi-square. The offsets the turn allows are those with J within 1 of its
/// minimum, [lo, hi]: best +- sigma for a quadratic minimum (stars seen during the turn), a wide,
/// one-sided range when stars were seen only before and after it (any offset that keeps every
/// exposure out of the turn fits). The offset the filter holds is excluded when the smallest J
/// within 3 of its sigmas exceeds the smallest J by rejectChi2: the data leave none of the
/// state's prior. Then the engine's state restarts at the middle of [lo, hi] (CalibrationEngine::
/// resetTimeOffset) with 1-sigma max(half its width, the curvature's sigma 2 / J'', 3 x that
/// for the restart, minResetSigma), unless [lo, hi] reaches the end of the range searched (the
/// offset may lie beyond it: reported, the verdict FAILs). Attitude frames enter as the three
/// pseudo-stars of the coarse alignment. Outliers (a misidentified star) beyond 6 sigma of the
/// first fit are left out and the search repeated once.
#include <deque>
#include <optional>
#include <vector>

#include "engine.h"

namespace starcal {

struct TimeOffsetSearchOptions {
  double maxOffset = 1.0;                        ///< s: offsets searched, -maxOffset .. +maxOffset
  double step = 0.002;                           ///< s: the grid (then refined)
  double turnRate = 0.1 * 0.017453292519943295;  ///< rad/s relative to n: a turn (at least 10 x the gyro noise)
  double margin = 5.0;                           ///< s of frames kept before and after a turn (they pin a and phi)
  double maxTurn = 20.0;                         ///< s: a longer turn is searched over its first maxTurn s
  double rejectChi2 = 25.0;                      ///< J(held) - J(best) above this excludes the held offset
  double minResetSigma = 0.001;                  ///< s
  double priorAngle = 0.017453292519943295;      ///< rad: the 1-sigma of a and phi in J
};

/// One search, after a turn.
struct TimeOffsetFinding {
  double t = 0.0;                         ///< s, engine time of the search
  double turnStart = 0.0, turnEnd = 0.0;  ///< s, the turn (its first maxTurn s)
  int frames = 0;                         ///< star frames in the window
  int pairs = 0, outliers = 0;            ///< star directions used, and left out
  double best = 0.0, sigma = 0.0;         ///< s: the offset the turn's stars say, and its 1-sigma
  double held = 0.0, heldSigma = 0.0;     ///< s: the state's estimate then
  double chi2 = 0.0;                      ///< min J within 3 sigma of held - min J
  double chi2Best = 0.0;                  ///< min J, for pairs - 6 degrees of freedom
  bool atEdge = false;                    ///< the offsets that fit reach the end of the range: maybe beyond
  bool excluded = false;                  ///< the held offset is excluded (chi2 > rejectChi2)
  bool reset = false;                     ///< the state was restarted at best
  /// Not judged (excluded stays false): an IMU gap was bridged within the turn (its attitude is
  /// made up there, which looks like an offset).
  bool unreliable = false;
  int bridgedSamples = 0;  ///< IMU samples bridged within the turn and maxOffset around it
};

/// The state at the end of a run (RunResult::timeOffset): estimate, sigma, prior and searches.
struct TimeOffsetReport {
  double estimate = 0.0, sigma = 0.0, prior = 0.0;  ///< s
  double maxOffset = 0.0;                           ///< s, the range searched
  std::vector<TimeOffsetFinding> findings;
};

class TimeOffsetSearch {
 public:
  TimeOffsetSearch(const EngineConfig& cfg, TimeOffsetSearchOptions opt = {});
  /// After the engine took IMU sample s. Returns a finding when a search was made at this sample
  /// (finding.excluded and not atEdge: the caller restarts the state, CalibrationEngine::
  /// resetTimeOffset(best, max(3 sigma, minResetSigma)), and sets reset).
  /// bridged: the sample was made up across a gap (ImuEvent flag kBridged).
  std::optional<TimeOffsetFinding> addImu(const ImuSample& s, const CalibrationEngine& e, bool bridged = false);
  /// A star frame the engine was given (identified stars with r_n, or an attitude).
  void addStars(const StarFrame& f);
  const TimeOffsetSearchOptions& options() const { return opt_; }
  /// J(d) over the window of the last search, for tests: (d, J) on the grid.
  const std::vector<std::pair<double, double>>& lastCurve() const { return curve_; }

 private:
  struct Sample {
    double t, dt;
    Vec3 dtheta;  // compensated, rad in m
    bool bridged;
  };
  struct Pair {
    double t;  // frame stamp
    Vec3 u, r_n;
    double w;
    bool use = true;
    bool still = false;  // no offset in the range moves its exposure into a turn
  };
  class Window;  ///< one search's window and its fit (time_offset_search.cpp)
  TimeOffsetFinding search(double turnStart, double turnEnd, const CalibrationEngine& e);
  void prune(double t);
  EngineConfig cfg_;
  TimeOffsetSearchOptions opt_;
  std::deque<Sample> samples_;
  std::deque<Pair> pairs_;
  bool inTurn_ = false, searched_ = false;
  double turnStart_ = 0.0, lastTurning_ = 0.0;
  std::vector<std::pair<double, double>> curve_;
};

}  // namespace starcal
