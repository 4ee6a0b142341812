// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file guidance.h
/// Operator guidance for a live session: the plan as a procedure (current step, countdown,
/// instruction text), a check from the gyros that each step was done as planned (axis, angle,
/// rate), and the observability status from the filter covariance.
#include <string>
#include <vector>

#include "plan.h"
#include "states.h"

namespace starcal::live {

struct GuidanceStep {
  /// What the operator does (the instruction's parts, for a GUI that words it in its language).
  enum class Kind { Hold, Rotate, Slew };
  int segment = 0;
  double start = 0.0, end = 0.0;  ///< s, engine time
  Kind kind = Kind::Hold;
  std::string label;              ///< the segment's label, "" when none
  std::string axisName;           ///< Rotate: "x", "y", "z" or "vector"
  Euler endAttitude;              ///< attitude when the step ends
  bool rotation = false;
  Vec3 axis = Vec3::UnitZ();      ///< body axis (rotations)
  double angle = 0.0;             ///< rad, signed
  double rate = 0.0;              ///< rad/s, peak planned
  std::string instruction;        ///< "rotate heading +90 deg at 15 deg/s now" / "hold still"
};

/// Result of checking one finished step against the gyros.
struct StepCheck {
  int step = 0;
  bool ok = true;
  double angleMeasured = 0.0;   ///< rad, |integrated rotation vector|
  double axisErrorAngle = 0.0;  ///< rad between measured and planned axis (rotations)
  double peakRate = 0.0;        ///< rad/s measured
  // What failed (all false when ok), with the planned values and the hold limit, so a GUI can word it.
  bool moved = false;           ///< a hold turned more than holdLimit
  bool angleOff = false, axisOff = false, rateOff = false;
  double anglePlanned = 0.0, ratePlanned = 0.0, holdLimit = 0.0;  ///< rad, rad/s, rad
  std::string text;             ///< what was found, and the warning when not ok
};

struct GuidanceState {
  int step = -1;          ///< index into steps(), -1 before the first
  int stepCount = 0;
  double remaining = 0.0; ///< s until the current step ends
  std::string instruction;
  std::string next;       ///< the next step's instruction, "" at the last step
};

class Guidance {
 public:
  struct Tolerances {
    double angleAbs = 2.0 * 0.017453292519943295;  ///< rad
    double angleRel = 0.05;
    double axis = 5.0 * 0.017453292519943295;      ///< rad
    double rateRel = 0.2;
    double holdMotion = 0.5 * 0.017453292519943295;  ///< rad turned during a hold
    double margin = 1.0;                           ///< s around a rotation that still belongs to it
  };
  explicit Guidance(const Plan& resolvedPlan);
  Guidance(const Plan& resolvedPlan, Tolerances tol);

  const std::vector<GuidanceStep>& steps() const { return steps_; }
  /// Feeds one gyro sample (angle increment in m, rad, over dt s ending at t). Returns the
  /// checks of steps that finished with this sample (usually none).
  std::vector<StepCheck> onImu(double t, const Vec3& dtheta, double dt);
  GuidanceState state(double t) const;
  const std::vector<StepCheck>& checks() const { return done_; }

 private:
  struct Acc {
    Vec3 rot = Vec3::Zero();
    double peak = 0.0;
  };
  StepCheck evaluate(int i) const;
  std::vector<GuidanceStep> steps_;
  std::vector<Acc> acc_;
  std::vector<StepCheck> done_;
  std::size_t nextCheck_ = 0;
  Tolerances tol_;
};

/// Observability of one state from the filter covariance: degree = sigma0 / sigma.
struct ObservabilityStatus {
  int state = 0;
  double degree = 1.0;
  bool observable = false;  ///< degree >= threshold
  std::string text;         ///< "alpha_z not observable yet: rotate about a second axis"
};
/// Per state, with a hint for those whose sigma has not shrunk below sigma0 / threshold.
std::vector<ObservabilityStatus> observabilityStatus(const StateVec& sigma0, const StateVec& sigma,
                                                     double threshold = 2.0);

}  // namespace starcal::live
