// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file plan.h
/// Maneuver plans: typed segments, the versioned JSON format, validation, and the exact
/// kinematics (attitude and body rate at any time, and the integrals that make exact IMU
/// increments).
///
/// Every segment turns the IMU about one body-fixed axis e with an angle profile
/// theta(tau) that is piecewise quadratic (constant rate, or trapezoidal with an angular
/// acceleration limit): C_n_m(t) = C_n_m(t0) * Rot(e, theta(t - t0)).
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "attitude.h"
#include "error.h"

namespace starcal {

/// PointAt turns the sensor boresight onto a catalogue star. The plan itself knows no sky:
/// sky::resolvePointing (core/sky/pointing.h) replaces every PointAt with a RotateTo to the
/// computed attitude before a Trajectory is built; Trajectory rejects an unresolved PointAt.
enum class SegmentType { Hold, Rotate, RotateTo, PointAt };

struct Segment {
  SegmentType type = SegmentType::Hold;
  std::string label;  ///< optional, shown to the operator
  // hold
  std::optional<double> duration;  ///< s (hold, rotate)
  std::optional<double> until;     ///< s, absolute end time (hold only)
  // rotate
  Vec3 axis = Vec3::UnitZ();    ///< body axis, unit vector
  std::string axisName = "z";   ///< "x", "y", "z" or "vector"
  double rate = 0.0;            ///< rad/s, signed (rotate)
  std::optional<double> angle;  ///< rad, signed (rotate): duration = angle / rate
  // rotate_to
  Euler target;                    ///< target attitude (rotate_to; point_at once resolved)
  double maxRate = 0.0;            ///< rad/s (rotate_to, point_at), > 0
  std::optional<double> maxAccel;  ///< rad/s^2 (rotate_to, point_at), optional
  // point_at (maxRate and maxAccel as for rotate_to)
  std::string star;            ///< catalogue id or name, e.g. "HR7001" (point_at; kept when resolved)
  std::optional<double> roll;  ///< rad, turn about the boresight (point_at); unset = smallest turn
};

/// One piece of motion with a quadratic angle profile about a fixed body axis.
struct MotionPiece {
  double t0 = 0.0, t1 = 0.0;   ///< s
  Mat3 C0 = Mat3::Identity();  ///< C_n_m at t0
  Vec3 axis = Vec3::UnitZ();   ///< body axis
  double theta0 = 0.0;         ///< angle at t0 relative to C0 (always 0)
  double rate0 = 0.0;          ///< rad/s at t0
  double accel = 0.0;          ///< rad/s^2
  int segment = 0;             ///< index of the plan segment it belongs to
  double angleAt(double t) const {
    const double tau = t - t0;
    return rate0 * tau + 0.5 * accel * tau * tau;
  }
  double rateAt(double t) const { return rate0 + accel * (t - t0); }
};

/// Times and attitudes of a compiled segment, for display and checks.
struct SegmentSpan {
  double start = 0.0, end = 0.0;  ///< s
  Euler startAttitude, endAttitude;
  Vec3 axis = Vec3::UnitZ();  ///< body axis of the motion (hold: none, left at z)
  double angle = 0.0;         ///< rad turned (signed)
  double peakRate = 0.0;      ///< rad/s
};

class Plan {
 public:
  /// Longest plan accepted, s (1 day): sample counts and histories stay bounded.
  static constexpr double kMaxDuration = 86400.0;
  /// Most segments accepted (docs/formats.md, "Limits"): a day with a segment every 8.6 s; the
  /// paper's and the designed plans have fewer than 50. Every use of a plan is linear in its
  /// segments (measured: run 0.7 s, observability 3.9 s at 10 000); a plan of 1.5 M segments took
  /// 477 s and 2.6 GB before it was refused.
  static constexpr std::size_t kMaxSegments = 10000;
  Euler initialAttitude;
  std::vector<Segment> segments;

  /// The paper's plan (Section 3): hold to 300 s at (0,0,0); heading +15 deg/s for 6 s;
  /// hold to 500 s; roll +15 deg/s for 3 s; hold to 800 s; roll -15 deg/s for 3 s;
  /// hold to 1000 s.
  static Plan paperDefault();

  /// Checks every segment; throws InputError naming the segment and field.
  void validate() const;

  /// The same plan with every hold given as a duration (until_s turned into duration_s), so that
  /// segments can be removed, inserted or repeated without moving later segments' absolute ends.
  Plan withDurations() const;

  static Plan fromJson(const nlohmann::json& j, const std::string& where = "plan");
  nlohmann::json toJson() const;
  static Plan load(const std::string& path);
  void save(const std::string& path) const;  ///< atomic: write then rename
};

/// A validated plan compiled into motion pieces. Queries are O(1) amortised when times
/// increase (a cursor), O(log n) otherwise.
class Trajectory {
 public:
  explicit Trajectory(const Plan& plan);
  double duration() const { return duration_; }
  const std::vector<MotionPiece>& pieces() const { return pieces_; }
  const std::vector<SegmentSpan>& spans() const { return spans_; }

  /// True C_n_m(t).
  Mat3 attitude(double t) const;
  /// Body rate of m relative to n, in m (w_nm_m), rad/s.
  Vec3 bodyRate(double t) const;
  /// Exact integrals over [ta, tb] used for IMU increments:
  ///   M = int C_m_n(t) dt (3x3),  rot = int w_nm_m dt (3).
  void integrate(double ta, double tb, Mat3& M, Vec3& rot) const;
  /// Index of the segment active at t.
  int segmentAt(double t) const;

 private:
  const MotionPiece& pieceAt(double t) const;
  std::vector<MotionPiece> pieces_;
  std::vector<SegmentSpan> spans_;
  double duration_ = 0.0;
  mutable std::size_t cursor_ = 0;
};

/// Rodrigues: rotation by angle a about unit axis e.
Mat3 axisAngle(const Vec3& e, double a);

}  // namespace starcal
