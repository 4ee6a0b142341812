// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file guidance.h
/// Operator guidance for a live session: the plan as a procedure (current step, countdown,
/// instruction text), a check from the gyros that each step was done as planned (axis, angle,
/// rate), and the observability status from the filter covariance.
///
/// The guidance follows the gyros, not the clock: turns are detected from the angular rate
/// (start and stop thresholds with persistence), each detected turn is matched to the next
/// rotation step of the plan (or a later one: a skipped step), holds are checked between the
/// detected turns, and the countdown runs from the end of the last detected turn.
#include <cmath>
#include <cstddef>
#include <deque>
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
  std::string label;     ///< the segment's label, "" when none
  std::string axisName;  ///< Rotate: "x", "y", "z" or "vector"
  Euler endAttitude;     ///< attitude when the step ends
  bool rotation = false;
  Vec3 axis = Vec3::UnitZ();  ///< body axis (rotations)
  double angle = 0.0;         ///< rad, signed
  double rate = 0.0;          ///< rad/s, peak planned
  std::string instruction;    ///< "rotate heading +90 deg at 15 deg/s now" / "hold still"
};

/// Result of checking one finished step against the gyros.
struct StepCheck {
  int step = 0;
  bool ok = true;
  double angleMeasured = 0.0;   ///< rad, |integrated rotation vector|
  double axisErrorAngle = 0.0;  ///< rad between measured and planned axis (rotations)
  double peakRate = 0.0;        ///< rad/s measured
  // What failed (all false when ok), with the planned values and the hold limit, so a GUI can word it.
  bool moved = false;  ///< a hold turned more than holdLimit
  bool angleOff = false, axisOff = false, rateOff = false;
  double anglePlanned = 0.0, ratePlanned = 0.0, holdLimit = 0.0;  ///< rad, rad/s, rad
  std::string text;                                               ///< what was found, and the warning when not ok
  // From the detected turns (docs/live.md, section 3).
  bool skipped = false;           ///< not seen: a turn matching a later step (seenStep) came instead
  bool unexpected = false;        ///< a turn matching no step of the plan (step: the one expected)
  int seenStep = -1;              ///< skipped: the step the turn seen matched
  double start = 0.0, end = 0.0;  ///< s: the detected turn, or the part of a hold checked
  double timingOffset = 0.0;      ///< s, rotations: detected start minus when it was due (+ late)
  double planOffset = 0.0;        ///< s, rotations: detected start minus the plan's nominal start
  Vec3 rotation = Vec3::Zero();   ///< rad, measured rotation vector (body axes), rotations
};

struct GuidanceState {
  int step = -1;  ///< index into steps(), -1 before the first
  int stepCount = 0;
  double remaining = 0.0;  ///< s until the current step ends
  std::string instruction;
  std::string next;      ///< the next step's instruction, "" at the last step
  bool turning = false;  ///< a turn is being detected now (step: the rotation expected)
  bool due = false;      ///< step is a rotation whose hold is over and no turn has started yet
  double overdue = 0.0;  ///< s since that rotation became due (0 unless due)
  /// The attitude now, from the engine (setAttitude); unset before the alignment. A slew's
  /// instruction then also says where the IMU stands and the heading change that is left: the
  /// plan's targets are absolute (a point_at target comes from the sky), and the table stands at
  /// whatever heading the room gives.
  bool hasAttitude = false;
  Euler attitude;
};

class Guidance {
 public:
  struct Tolerances {
    double angleAbs = 5.0 * 0.017453292519943295;  ///< rad: an operator or a turntable is a few deg off
    double angleRel = 0.1;
    double axis = 5.0 * 0.017453292519943295;  ///< rad
    double rateRel = 0.2;
    double holdMotion = 0.5 * 0.017453292519943295;  ///< rad turned during a hold
    double margin = 1.0;                             ///< s around a detected turn left out of the holds
    // Turn detection, on the rate averaged over `smoothing` s (Earth rate removed by the caller).
    double startRate = 0.5 * 0.017453292519943295;   ///< rad/s: a turn starts above this ...
    double startPersist = 0.2;                       ///< s ... once it has been above it this long
    double stopRate = 0.2 * 0.017453292519943295;    ///< rad/s: a turn ends when the rate averaged
    double settle = 1.0;                             ///< over the last settle s is below stopRate
                                                     ///< (and the moving average below startRate)
    double smoothing = 0.1;                          ///< s, moving average of the rate
    double minTurn = 5.0 * 0.017453292519943295;     ///< rad: a shorter turn is motion during a hold
                                                     ///< (at most half the smallest planned rotation)
    double axisSplit = 20.0 * 0.017453292519943295;  ///< rad: the rate axis turning this far for
                                                     ///< startPersist s starts a new turn (back-to-back rotations)
  };
  explicit Guidance(const Plan& resolvedPlan);
  Guidance(const Plan& resolvedPlan, Tolerances tol);

  const std::vector<GuidanceStep>& steps() const { return steps_; }
  /// Feeds one gyro sample (angle increment in m, rad, over dt s ending at t). Returns the
  /// checks of steps that finished with this sample (usually none).
  std::vector<StepCheck> onImu(double t, const Vec3& dtheta, double dt);
  /// The current step from the detected progress: a hold counts down its planned length from
  /// the end of the detected turn before it; a rotation whose hold is over is due (remaining 0)
  /// until a turn is detected; during a detected turn, its planned duration counts down.
  GuidanceState state(double t) const;
  /// s until step starts, from the detected progress and the planned durations (0 when it is
  /// the current step or earlier).
  double startsIn(int step, double t) const;
  const std::vector<StepCheck>& checks() const { return done_; }
  const Tolerances& tolerances() const { return tol_; }
  /// The attitude estimate now (C_n_m of the engine, after the alignment).
  void setAttitude(const Mat3& C_n_m) {
    C_now_ = C_n_m;
    hasAttitude_ = true;
  }
  /// Step i's instruction for the attitude now: a slew adds the current attitude and the turn left.
  std::string instructionNow(std::size_t i) const;

 private:
  Mat3 C_now_ = Mat3::Identity();
  bool hasAttitude_ = false;
  struct Sample {
    double t = 0.0, dt = 0.0;
    Vec3 d = Vec3::Zero();
    double raw = 0.0, rate = 0.0;  ///< rad/s: this sample's, and the moving average's
    double windowStart = 0.0;      ///< s, start of the moving average's window
  };
  /// A run of samples composed into one rotation.
  struct Motion {
    double start = 0.0, end = 0.0, lastActive = 0.0, above = 0.0, peakFull = 0.0, peakAny = 0.0;
    double seen = -1e300;  ///< s, where the rate first rose (start also covers the margin before)
    Quat q = Quat::Identity();
    Vec3 sum = Vec3::Zero();
    int count = 0;
    std::vector<Sample> samples;  ///< kept only while needed (candidates)
    std::vector<double> ts;       ///< s, sample ends, and
    std::vector<Vec3> cum;        ///< the summed increments to them (the angle profile)
    void add(const Sample& s, double activeRate, bool keep);
    void append(const Motion& m);
    Vec3 rotvec() const;
    /// Start and end from the angle profile: where the angle along the turn's axis is delta
    /// from its first and its final value. false without a profile.
    bool span(double delta, double& t0, double& t1) const;
    double duration() const { return end - start; }
    double peak() const { return peakFull > 0 ? peakFull : peakAny; }
  };
  enum class Mode { Idle, Turning };
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

  void process(const Sample& s, std::vector<StepCheck>& out);
  void toHold(const Sample& s);
  void releaseHold(double upTo);
  void commitTurn();
  /// Ends turn_ (split_ merged): checks it against the plan. Its end: the last sample above
  /// startRate, or creptUntil when it went on slowly after that.
  void finishTurn(std::vector<StepCheck>& out, double creptUntil);
  void record(StepCheck c, std::vector<StepCheck>& out);
  StepCheck holdCheck(std::size_t i) const;
  StepCheck rotationCheck(std::size_t i, const Motion& m, double due) const;
  std::size_t nextRotation(std::size_t from) const;
  double dueTime(std::size_t i) const;  ///< when step i is due from the detected progress
  double planEnd() const;
  bool matches(std::size_t i, const Vec3& rv, bool& axisOk, bool& angleOk) const;

  std::vector<GuidanceStep> steps_;
  std::vector<StepCheck> done_;
  Tolerances tol_;
  // detection
  std::deque<Sample> window_;
  Mode mode_ = Mode::Idle;
  Motion cand_, turn_, split_;
  std::deque<Sample> tail_;     ///< after the turn's last sample above startRate
  double creptUntil_ = -1e300;  ///< s, slow motion in the tail taken into the turn up to here
  bool committed_ = false;      ///< turn_ has reached minTurn
  // progress
  std::size_t nextRot_ = npos;  ///< the rotation step expected next
  long lastRot_ = -1;           ///< the last rotation step done (or skipped past)
  double lastEnd_ = 0.0;        ///< s, end of the turn that did it
  bool finished_ = false;
  // the hold being measured (samples delayed by margin, so that a turn can still claim them)
  std::deque<Sample> delay_;
  Vec3 holdSum_ = Vec3::Zero();
  double holdMax_ = 0.0, holdFrom_ = std::nan(""), holdTo_ = std::nan(""), holdAfter_ = -1e300;
};

}  // namespace starcal::live
