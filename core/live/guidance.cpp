// SPDX-License-Identifier: GPL-3.0-or-later
#include "guidance.h"

#include <cmath>
#include <cstdio>

#include "units.h"

namespace starcal::live {

namespace {
std::string axisWord(const Segment& s) {
  if (s.axisName == "z") return "heading";
  if (s.axisName == "y") return "roll";
  if (s.axisName == "x") return "pitch";
  return "the plan axis";
}
std::string fmt(const char* f, double a, double b = 0.0, double c = 0.0) {
  char buf[200];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}
}  // namespace

Guidance::Guidance(const Plan& p) : Guidance(p, Tolerances{}) {}

Guidance::Guidance(const Plan& plan, Tolerances tol) : tol_(tol) {
  const Trajectory traj(plan);
  const auto& spans = traj.spans();
  for (std::size_t i = 0; i < spans.size() && i < plan.segments.size(); ++i) {
    const Segment& seg = plan.segments[i];
    const SegmentSpan& sp = spans[i];
    GuidanceStep st;
    st.segment = static_cast<int>(i);
    st.start = sp.start;
    st.end = sp.end;
    st.rotation = seg.type != SegmentType::Hold && std::abs(sp.angle) > 1e-9;
    st.kind = !st.rotation ? GuidanceStep::Kind::Hold
                           : seg.type == SegmentType::Rotate ? GuidanceStep::Kind::Rotate : GuidanceStep::Kind::Slew;
    st.label = seg.label;
    st.axisName = seg.axisName;
    st.endAttitude = sp.endAttitude;
    st.axis = sp.axis;
    st.angle = sp.angle;
    st.rate = sp.peakRate;
    const double deg = 1.0 / units::kDeg;
    if (!st.rotation) {
      st.instruction = fmt("hold still for %.0f s", sp.end - sp.start);
    } else if (seg.type == SegmentType::Rotate) {
      const std::string what = !seg.label.empty() ? seg.label
                                                  : axisWord(seg) + fmt(" %+.0f deg", sp.angle * deg);
      st.instruction = "rotate " + what + fmt(" at %.0f deg/s now", std::abs(sp.peakRate) * deg);
    } else {
      st.instruction = fmt("turn to pitch %.1f, roll %.1f, heading %.1f deg", sp.endAttitude.pitch * deg,
                           sp.endAttitude.roll * deg, sp.endAttitude.yaw * deg) +
                       fmt(" at up to %.0f deg/s now", std::abs(sp.peakRate) * deg);
      if (!seg.label.empty()) st.instruction += " (" + seg.label + ")";
    }
    steps_.push_back(st);
  }
  acc_.resize(steps_.size());
}

std::vector<StepCheck> Guidance::onImu(double t, const Vec3& dtheta, double dt) {
  std::vector<StepCheck> out;
  const double rate = dt > 0 ? dtheta.norm() / dt : 0.0;
  for (std::size_t i = nextCheck_; i < steps_.size(); ++i) {
    const GuidanceStep& s = steps_[i];
    const double a = s.rotation ? s.start - tol_.margin : s.start + tol_.margin;
    const double b = s.rotation ? s.end + tol_.margin : s.end - tol_.margin;
    if (t - 0.5 * dt < a) break;
    if (t - 0.5 * dt <= b) {
      acc_[i].rot += dtheta;
      acc_[i].peak = std::max(acc_[i].peak, rate);
    }
  }
  while (nextCheck_ < steps_.size()) {
    const GuidanceStep& s = steps_[nextCheck_];
    const double b = s.rotation ? s.end + tol_.margin : s.end - tol_.margin;
    if (t < b) break;
    StepCheck c = evaluate(static_cast<int>(nextCheck_));
    done_.push_back(c);
    out.push_back(c);
    ++nextCheck_;
  }
  return out;
}

StepCheck Guidance::evaluate(int i) const {
  const GuidanceStep& s = steps_[static_cast<std::size_t>(i)];
  const Acc& a = acc_[static_cast<std::size_t>(i)];
  StepCheck c;
  c.step = i;
  c.angleMeasured = a.rot.norm();
  c.peakRate = a.peak;
  const double deg = 1.0 / units::kDeg;
  c.holdLimit = tol_.holdMotion;
  c.anglePlanned = std::abs(s.angle);
  c.ratePlanned = std::abs(s.rate);
  if (!s.rotation) {
    c.ok = c.angleMeasured <= tol_.holdMotion;
    c.moved = !c.ok;
    c.text = fmt("step %.0f (hold): %.3f deg turned", i + 1.0, c.angleMeasured * deg);
    if (!c.ok) c.text += fmt(" - WARNING: the IMU moved during a hold (limit %.2f deg)", tol_.holdMotion * deg);
    return c;
  }
  const Vec3 planned = s.axis * s.angle;
  c.axisErrorAngle = c.angleMeasured > 0 ? std::acos(std::clamp(a.rot.dot(planned) / (c.angleMeasured * std::abs(s.angle)), -1.0, 1.0))
                                         : 3.141592653589793;
  const double angErr = c.angleMeasured - std::abs(s.angle);
  const double rateErr = c.peakRate - std::abs(s.rate);
  std::string warn;
  c.angleOff = std::abs(angErr) > std::max(tol_.angleAbs, tol_.angleRel * std::abs(s.angle));
  c.axisOff = c.axisErrorAngle > tol_.axis;
  c.rateOff = std::abs(rateErr) > tol_.rateRel * std::abs(s.rate);
  if (c.angleOff) warn += fmt(" angle %.2f deg instead of %.2f deg;", c.angleMeasured * deg, std::abs(s.angle) * deg);
  if (c.axisOff) warn += fmt(" axis off by %.1f deg (or the wrong sense);", c.axisErrorAngle * deg);
  if (c.rateOff) warn += fmt(" peak rate %.1f deg/s instead of %.1f deg/s;", c.peakRate * deg, std::abs(s.rate) * deg);
  c.ok = warn.empty();
  c.text = fmt("step %.0f (rotation): %.2f deg, axis error %.1f deg", i + 1.0, c.angleMeasured * deg, c.axisErrorAngle * deg) +
           fmt(", peak %.1f deg/s", c.peakRate * deg);
  if (!c.ok) c.text += " - WARNING: not done as planned:" + warn.substr(0, warn.size() - 1);
  return c;
}

GuidanceState Guidance::state(double t) const {
  GuidanceState g;
  g.stepCount = static_cast<int>(steps_.size());
  for (std::size_t i = 0; i < steps_.size(); ++i) {
    if (t < steps_[i].end || i + 1 == steps_.size()) {
      g.step = static_cast<int>(i);
      g.remaining = std::max(0.0, steps_[i].end - t);
      g.instruction = steps_[i].instruction;
      if (i + 1 < steps_.size()) g.next = steps_[i + 1].instruction;
      return g;
    }
  }
  return g;
}

std::vector<ObservabilityStatus> observabilityStatus(const StateVec& sigma0, const StateVec& sigma, double threshold) {
  std::vector<ObservabilityStatus> out;
  for (int i = 0; i < kNumStates; ++i) {
    ObservabilityStatus s;
    s.state = i;
    s.degree = sigma[i] > 0 ? sigma0[i] / sigma[i] : 1e9;
    s.observable = s.degree >= threshold;
    const std::string name(kStateNames[i]);
    if (!s.observable) {
      std::string hint;
      if (name == "alpha_z" || name == "phi_U") hint = "rotate about a second axis";
      else if (name.rfind("alpha", 0) == 0) hint = "wait for more star frames";
      else if (name.rfind("eps", 0) == 0) hint = "hold still longer, then rotate heading";
      else if (name.rfind("nabla", 0) == 0) hint = "tilt (roll) the IMU to separate it from the attitude error";
      else hint = "keep the session running";
      s.text = name + " not observable yet: " + hint;
    } else {
      s.text = name + fmt(" observable (sigma reduced %.1f-fold)", s.degree);
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace starcal::live
