// SPDX-License-Identifier: GPL-3.0-or-later
#include "table/table_program.h"

#include <cmath>
#include <cstdio>

#include "error.h"
#include "units.h"

namespace starcal::table {

using units::kDeg;

namespace {

std::string f1(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}
std::string vecText(const Vec3& v) {
  char b[64];
  std::snprintf(b, sizeof b, "(%.3f, %.3f, %.3f)", v.x(), v.y(), v.z());
  return b;
}

/// The table axis that turns the IMU about +-e now (innermost first), its sign; npos when none.
std::size_t axisFor(const TableConfig& cfg, const std::vector<double>& angles, const Vec3& e, double& sign) {
  for (std::size_t k = cfg.axes.size(); k-- > 0;) {
    const double d = cfg.bodyAxis(k, angles).dot(e);
    if (std::abs(std::abs(d) - 1.0) < 1e-9 && (cfg.bodyAxis(k, angles) - (d > 0 ? 1.0 : -1.0) * e).norm() < 1e-6) {
      sign = d > 0 ? 1.0 : -1.0;
      return k;
    }
  }
  return static_cast<std::size_t>(-1);
}

std::string noAxis(const TableConfig& cfg, const std::vector<double>& angles, const Vec3& e) {
  std::string s = "the turn is about body axis " + vecText(e) + ", which no table axis turns the IMU about there (";
  for (std::size_t k = 0; k < cfg.axes.size(); ++k)
    s += (k ? ", " : "") + cfg.axisLabel(k) + " turns it about " + vecText(cfg.bodyAxis(k, angles));
  return s + "): this table cannot perform it";
}

/// One move of axis k by delta with the checks of its limits; `where` names the segment.
TableStep move(const TableConfig& cfg, std::vector<double>& angles, std::size_t k, double delta, double rate,
               double accel, const std::string& where) {
  const TableAxisConfig& a = cfg.axes[k];
  if (rate > a.maxRate * (1 + 1e-12))
    throw InputError(where + ": " + f1(rate / kDeg) + " deg/s is beyond the rate limit of " + cfg.axisLabel(k) + ", " +
                     f1(a.maxRate / kDeg) + " deg/s");
  if (accel > a.maxAccel * (1 + 1e-12))
    throw InputError(where + ": " + f1(accel / kDeg) + " deg/s^2 is beyond the acceleration limit of " +
                     cfg.axisLabel(k) + ", " + f1(a.maxAccel / kDeg) + " deg/s^2");
  const double target = angles[k] + delta;
  if (target < a.posMin - 1e-12 || target > a.posMax + 1e-12)
    throw InputError(where + ": " + cfg.axisLabel(k) + " would go to " + f1(target / kDeg) +
                     " deg, outside its position range [" + f1(a.posMin / kDeg) + ", " + f1(a.posMax / kDeg) + "] deg");
  TableStep s;
  s.kind = TableStep::Kind::Move;
  s.axis = k;
  s.delta = delta;
  s.target = target;
  s.rate = rate;
  s.accel = accel;
  s.expectedDuration = moveDuration(delta, rate, accel);
  angles[k] = target;
  return s;
}

}  // namespace

double moveDuration(double angle, double w, double a) {
  const double th = std::abs(angle);
  if (th <= 0.0 || w <= 0.0 || a <= 0.0) return 0.0;
  return th >= w * w / a ? th / w + w / a : 2.0 * std::sqrt(th / a);
}

TableProgram compileTablePlan(const Plan& planIn, const TableConfig& cfg, const std::vector<double>& start) {
  cfg.validate("table");
  const Plan plan = planIn.withDurations();
  TableProgram prog;
  std::vector<double> angles = start;
  angles.resize(cfg.axes.size(), 0.0);
  const Mat3 C_home = eulerToDcm(plan.initialAttitude);
  for (std::size_t i = 0; i < plan.segments.size(); ++i) {
    const Segment& sg = plan.segments[i];
    const std::string where = "plan.segments[" + std::to_string(i) + "] (" +
                              (sg.type == SegmentType::Hold     ? "hold"
                               : sg.type == SegmentType::Rotate ? "rotate"
                                                                : "rotate_to") +
                              (sg.label.empty() ? "" : " \"" + sg.label + "\"") + ")";
    if (sg.type == SegmentType::PointAt)
      throw InputError(where.substr(0, where.find(' ')) +
                       " (point_at): resolve the pointing against the sky first (sky::resolvedPointing)");
    if (sg.type == SegmentType::Hold) {
      TableStep s;
      s.kind = TableStep::Kind::Hold;
      s.segment = static_cast<int>(i);
      s.label = sg.label.empty() ? "hold" : sg.label;
      s.duration = *sg.duration;
      s.plannedDuration = s.duration;
      prog.steps.push_back(s);
      continue;
    }
    Vec3 e;
    double th = 0, rate = 0, accel = 0, planned = 0;
    std::optional<double> segAccel;
    if (sg.type == SegmentType::Rotate) {
      const double d = sg.duration ? *sg.duration : *sg.angle / sg.rate;
      e = sg.axis.normalized();
      th = sg.rate * d;
      rate = std::abs(sg.rate);
      planned = d;
    } else {
      const Mat3 C = cfg.attitude(C_home, angles);
      const Vec3 rv = dcmToRotvec(C.transpose() * eulerToDcm(sg.target));
      th = rv.norm();
      if (th < 1e-12) continue;  // already there: the plan's own trajectory has no piece either
      e = rv / th;
      rate = sg.maxRate;
      segAccel = sg.maxAccel;
      planned = moveDuration(th, sg.maxRate, sg.maxAccel ? *sg.maxAccel : 1e300);
    }
    double sign = 1.0;
    const std::size_t k = axisFor(cfg, angles, e, sign);
    if (k == static_cast<std::size_t>(-1)) throw InputError(where + ": " + noAxis(cfg, angles, e));
    accel = segAccel ? *segAccel : cfg.axes[k].maxAccel;
    TableStep s = move(cfg, angles, k, sign * th, rate, accel, where);
    s.segment = static_cast<int>(i);
    s.label = sg.label.empty() ? "turn" : sg.label;
    s.bodyAxis = e;
    s.bodyAngle = th;
    s.plannedDuration = planned;
    prog.steps.push_back(s);
  }
  prog.finalAngles = angles;
  return prog;
}

std::vector<TableStep> compileTurn(const Vec3& axis, double angle, double rate, double dwell, const TableConfig& cfg,
                                   const std::vector<double>& start, const std::string& label) {
  std::vector<double> angles = start;
  angles.resize(cfg.axes.size(), 0.0);
  const Vec3 e = axis.normalized();
  double sign = 1.0;
  const std::size_t k = axisFor(cfg, angles, e, sign);
  const std::string where = "maneuver \"" + label + "\"";
  if (k == static_cast<std::size_t>(-1)) throw InputError(where + ": " + noAxis(cfg, angles, e));
  TableStep s = move(cfg, angles, k, sign * angle, std::abs(rate), cfg.axes[k].maxAccel, where);
  s.label = label;
  s.bodyAxis = e;
  s.bodyAngle = angle;
  s.plannedDuration = std::abs(angle) / std::abs(rate);
  std::vector<TableStep> out{s};
  if (dwell > 0) {
    TableStep h;
    h.kind = TableStep::Kind::Hold;
    h.label = label + ": dwell";
    h.duration = dwell;
    h.plannedDuration = dwell;
    out.push_back(h);
  }
  return out;
}

std::vector<std::pair<std::string, std::size_t>> executableAxes(const TableConfig& cfg,
                                                                const std::vector<double>& anglesIn) {
  std::vector<double> angles = anglesIn;
  angles.resize(cfg.axes.size(), 0.0);
  std::vector<std::pair<std::string, std::size_t>> out;
  const char* names[3] = {"x", "y", "z"};
  for (int b = 0; b < 3; ++b) {
    double sign = 1.0;
    const std::size_t k = axisFor(cfg, angles, Vec3::Unit(b), sign);
    if (k != static_cast<std::size_t>(-1)) out.emplace_back(names[b], k);
  }
  return out;
}

std::string tableRefusal(const Plan& plan, const TableConfig& cfg) {
  try {
    compileTablePlan(plan, cfg);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace starcal::table
