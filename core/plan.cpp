// SPDX-License-Identifier: GPL-3.0-or-later
#include "plan.h"

#include <algorithm>
#include <cmath>

#include "json_util.h"
#include "units.h"

namespace starcal {

using nlohmann::json;
using units::kDeg;

Mat3 axisAngle(const Vec3& e, double a) {
  const Mat3 E = skew(e);
  return Mat3::Identity() + std::sin(a) * E + (1.0 - std::cos(a)) * E * E;
}

Plan Plan::paperDefault() {
  Plan p;
  auto hold = [](double until) {
    Segment s;
    s.type = SegmentType::Hold;
    s.until = until;
    return s;
  };
  auto rot = [](const char* axis, Vec3 e, double rateDeg, double dur, const char* label) {
    Segment s;
    s.type = SegmentType::Rotate;
    s.axisName = axis;
    s.axis = e;
    s.rate = rateDeg * kDeg;
    s.duration = dur;
    s.label = label;
    return s;
  };
  p.segments = {hold(300.0), rot("z", Vec3::UnitZ(), 15.0, 6.0, "heading +90 deg"),
                hold(500.0), rot("y", Vec3::UnitY(), 15.0, 3.0, "roll +45 deg"),
                hold(800.0), rot("y", Vec3::UnitY(), -15.0, 3.0, "roll -45 deg"),
                hold(1000.0)};
  return p;
}

namespace {

const char* typeName(SegmentType t) {
  switch (t) {
    case SegmentType::Hold: return "hold";
    case SegmentType::Rotate: return "rotate";
    case SegmentType::RotateTo: return "rotate_to";
    case SegmentType::PointAt: return "point_at";
  }
  return "?";
}

std::string segPath(std::size_t i) { return "plan.segments[" + std::to_string(i) + "]"; }

Euler eulerFromJson(const json& v, const std::string& p) {
  if (v.is_array()) {
    if (v.size() != 3) jsonu::fail(p, "[pitch, roll, yaw] in degrees", &v);
    for (std::size_t k = 0; k < 3; ++k)
      if (!v[k].is_number()) jsonu::fail(p + "[" + std::to_string(k) + "]", "a number (deg)", &v[k]);
    return Euler{v[0].get<double>() * kDeg, v[1].get<double>() * kDeg, v[2].get<double>() * kDeg};
  }
  if (v.is_object()) {
    jsonu::onlyKeys(v, {"pitch", "roll", "yaw"}, p);
    return Euler{jsonu::numberOr(v, "pitch", p, 0) * kDeg, jsonu::numberOr(v, "roll", p, 0) * kDeg,
                 jsonu::numberOr(v, "yaw", p, 0) * kDeg};
  }
  jsonu::fail(p, "[pitch, roll, yaw] in degrees or {\"pitch\", \"roll\", \"yaw\"}", &v);
}

json eulerToJson(const Euler& e) { return json::array({e.pitch / kDeg, e.roll / kDeg, e.yaw / kDeg}); }

}  // namespace

void Plan::validate() const {
  if (segments.empty()) throw InputError("plan.segments: expected at least one segment, got none");
  if (segments.size() > kMaxSegments)
    throw InputError("plan.segments: expected at most " + std::to_string(kMaxSegments) + " segments, got " +
                     std::to_string(segments.size()));
  double t = 0.0;
  // A duration below 1 ms is shorter than a sample at any supported IMU rate; plans longer than
  // kMaxDuration would overflow sample counts and memory (docs/formats.md).
  auto finitePos = [](double v) { return std::isfinite(v) && v >= 1e-3; };
  auto rateOk = [](double v) { return std::isfinite(v) && v >= 1e-3 * kDeg && v <= 1000.0 * kDeg; };
  auto accelOk = [](double v) { return std::isfinite(v) && v >= 1e-3 * kDeg && v <= 1e4 * kDeg; };
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const Segment& s = segments[i];
    const std::string p = segPath(i) + " (" + typeName(s.type) + ")";
    switch (s.type) {
      case SegmentType::Hold: {
        if (s.duration && s.until) throw InputError(p + ": give duration_s or until_s, not both");
        if (!s.duration && !s.until) throw InputError(p + ".duration_s: expected a duration in s (or until_s)");
        if (s.duration && !finitePos(*s.duration))
          throw InputError(p + ".duration_s: expected a positive duration of at least 0.001 s");
        if (s.until && !(std::isfinite(*s.until) && *s.until >= t + 1e-3))
          throw InputError(p + ".until_s: expected a time after the segment start (" + std::to_string(t) + " s)");
        t = s.until ? *s.until : t + *s.duration;
        break;
      }
      case SegmentType::Rotate: {
        if (!std::isfinite(s.axis.norm()) || std::abs(s.axis.norm() - 1.0) > 1e-9)
          throw InputError(p + ".axis: expected x, y, z or a unit vector");
        if (!std::isfinite(s.rate) || std::abs(s.rate) < 1e-3 * kDeg)
          throw InputError(p + ".rate_deg_s: expected a rate of at least 0.001 deg/s in magnitude");
        if (std::abs(s.rate) > 1000.0 * kDeg) throw InputError(p + ".rate_deg_s: expected at most 1000 deg/s");
        if (s.duration && s.angle) throw InputError(p + ": give duration_s or angle_deg, not both");
        if (!s.duration && !s.angle) throw InputError(p + ".duration_s: expected a duration in s (or angle_deg)");
        double d = 0;
        if (s.duration) {
          if (!finitePos(*s.duration))
            throw InputError(p + ".duration_s: expected a positive duration of at least 0.001 s");
          d = *s.duration;
        } else {
          if (!std::isfinite(*s.angle) || *s.angle == 0.0)
            throw InputError(p + ".angle_deg: expected a non-zero angle");
          if ((*s.angle > 0) != (s.rate > 0))
            throw InputError(p + ".angle_deg: the angle and rate_deg_s have opposite signs");
          d = *s.angle / s.rate;
        }
        if (!(d >= 1e-3)) throw InputError(p + ".angle_deg: the turn lasts under 0.001 s at that rate");
        t += d;
        break;
      }
      case SegmentType::RotateTo: {
        if (!rateOk(s.maxRate))
          throw InputError(p + ".max_rate_deg_s: expected a positive rate from 0.001 to 1000 deg/s");
        if (s.maxAccel && !accelOk(*s.maxAccel))
          throw InputError(p + ".max_accel_deg_s2: expected an angular acceleration from 0.001 to 10000 deg/s^2");
        if (!std::isfinite(s.target.pitch) || !std::isfinite(s.target.roll) || !std::isfinite(s.target.yaw))
          throw InputError(p + ".attitude_deg: expected finite angles");
        if (std::abs(s.target.pitch) > M_PI / 2 + 1e-12)
          throw InputError(p + ".attitude_deg: pitch must lie in [-90, 90] deg");
        if (std::abs(s.target.roll) > M_PI + 1e-12)
          throw InputError(p + ".attitude_deg: roll must lie in [-180, 180] deg");
        if (std::abs(s.target.yaw) > 2 * M_PI + 1e-12)
          throw InputError(p + ".attitude_deg: yaw must lie in [-360, 360] deg");
        break;
      }
      case SegmentType::PointAt: {
        if (s.star.empty()) throw InputError(p + ".star: expected a catalogue id or name such as \"HR7001\"");
        if (!rateOk(s.maxRate))
          throw InputError(p + ".max_rate_deg_s: expected a positive rate from 0.001 to 1000 deg/s");
        if (s.maxAccel && !accelOk(*s.maxAccel))
          throw InputError(p + ".max_accel_deg_s2: expected an angular acceleration from 0.001 to 10000 deg/s^2");
        if (s.roll && !(std::abs(*s.roll) <= 2 * M_PI + 1e-12))
          throw InputError(p + ".roll_deg: expected an angle in [-360, 360] deg");
        break;
      }
    }
  }
  if (!(t <= kMaxDuration))
    throw InputError("plan: the segments add up to " + std::to_string(t) + " s, more than the limit of " +
                     std::to_string(static_cast<int>(kMaxDuration)) + " s (1 day)");
  if (!std::isfinite(initialAttitude.pitch) || std::abs(initialAttitude.pitch) > M_PI / 2 + 1e-12)
    throw InputError("plan.initial_attitude_deg: pitch must lie in [-90, 90] deg");
  if (!std::isfinite(initialAttitude.roll) || std::abs(initialAttitude.roll) > M_PI + 1e-12)
    throw InputError("plan.initial_attitude_deg: roll must lie in [-180, 180] deg");
  if (!std::isfinite(initialAttitude.yaw) || std::abs(initialAttitude.yaw) > 2 * M_PI + 1e-12)
    throw InputError("plan.initial_attitude_deg: yaw must lie in [-360, 360] deg");
}

Plan Plan::withDurations() const {
  validate();
  Plan p = *this;
  double t = 0.0;
  for (Segment& s : p.segments) {
    if (s.type == SegmentType::Hold && s.until) {
      s.duration = *s.until - t;
      s.until.reset();
    }
    // Only holds carry absolute times; the others' durations follow from the segment alone, so
    // the running time is needed only up to the next until_s.
    if (s.type == SegmentType::Hold)
      t += *s.duration;
    else if (s.type == SegmentType::Rotate)
      t += s.duration ? *s.duration : *s.angle / s.rate;
    else if (s.type == SegmentType::PointAt)
      throw InputError("plan: resolve point_at segments (sky::resolvePointing) before converting holds to durations");
    else {
      // rotate_to depends on the attitude reached: measure it on the trajectory.
      Plan prefix = p;
      prefix.segments.resize(static_cast<std::size_t>(&s - p.segments.data()) + 1);
      t = Trajectory(prefix).duration();
    }
  }
  return p;
}

Plan Plan::fromJson(const json& j, const std::string& where) {
  jsonu::object(j, where);
  jsonu::onlyKeys(j, {"schema_version", "initial_attitude_deg", "segments", "name", "description"}, where);
  const auto ver = jsonu::uintOr(j, "schema_version", where, 1);
  if (ver != 1) throw InputError(where + ".schema_version: expected 1, got " + std::to_string(ver));
  Plan p;
  if (jsonu::has(j, "initial_attitude_deg"))
    p.initialAttitude = eulerFromJson(j.at("initial_attitude_deg"), where + ".initial_attitude_deg");
  if (!jsonu::has(j, "segments") || !j.at("segments").is_array())
    jsonu::fail(where + ".segments", "an array of segments", jsonu::has(j, "segments") ? &j.at("segments") : nullptr);
  const json& segs = j.at("segments");
  if (segs.size() > kMaxSegments)
    throw InputError(where + ".segments: expected at most " + std::to_string(kMaxSegments) + " segments, got " +
                     std::to_string(segs.size()) + " (docs/formats.md, \"Limits\")");
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const std::string sp = where + ".segments[" + std::to_string(i) + "]";
    const json& o = jsonu::object(segs[i], sp);
    Segment s;
    const std::string type = jsonu::string(o, "type", sp);
    s.label = jsonu::stringOr(o, "label", sp, "");
    if (type == "hold") {
      s.type = SegmentType::Hold;
      jsonu::onlyKeys(o, {"type", "label", "duration_s", "until_s"}, sp);
      s.duration = jsonu::optNumber(o, "duration_s", sp);
      s.until = jsonu::optNumber(o, "until_s", sp);
    } else if (type == "rotate") {
      s.type = SegmentType::Rotate;
      jsonu::onlyKeys(o, {"type", "label", "axis", "rate_deg_s", "duration_s", "angle_deg"}, sp);
      if (!jsonu::has(o, "axis")) jsonu::fail(sp + ".axis", "\"x\", \"y\", \"z\" or [x, y, z] (field is missing)");
      const json& ax = o.at("axis");
      if (ax.is_string()) {
        const std::string a = ax.get<std::string>();
        if (a == "x")
          s.axis = Vec3::UnitX();
        else if (a == "y")
          s.axis = Vec3::UnitY();
        else if (a == "z")
          s.axis = Vec3::UnitZ();
        else
          jsonu::fail(sp + ".axis", "\"x\", \"y\", \"z\" or [x, y, z]", &ax);
        s.axisName = a;
      } else {
        const auto v = jsonu::vec3(o, "axis", sp);
        Vec3 e(v[0], v[1], v[2]);
        if (!(e.norm() > 1e-9)) jsonu::fail(sp + ".axis", "a non-zero vector", &ax);
        s.axis = e.normalized();
        s.axisName = "vector";
      }
      s.rate = jsonu::number(o, "rate_deg_s", sp) * kDeg;
      s.duration = jsonu::optNumber(o, "duration_s", sp);
      if (auto a = jsonu::optNumber(o, "angle_deg", sp)) s.angle = *a * kDeg;
    } else if (type == "rotate_to") {
      s.type = SegmentType::RotateTo;
      jsonu::onlyKeys(o, {"type", "label", "attitude_deg", "max_rate_deg_s", "max_accel_deg_s2"}, sp);
      if (!jsonu::has(o, "attitude_deg"))
        jsonu::fail(sp + ".attitude_deg", "[pitch, roll, yaw] in degrees (field is missing)");
      s.target = eulerFromJson(o.at("attitude_deg"), sp + ".attitude_deg");
      s.maxRate = jsonu::number(o, "max_rate_deg_s", sp) * kDeg;
      if (auto a = jsonu::optNumber(o, "max_accel_deg_s2", sp)) s.maxAccel = *a * kDeg;
    } else if (type == "point_at") {
      s.type = SegmentType::PointAt;
      jsonu::onlyKeys(o, {"type", "label", "star", "max_rate_deg_s", "max_accel_deg_s2", "roll_deg"}, sp);
      s.star = jsonu::string(o, "star", sp);
      s.maxRate = jsonu::number(o, "max_rate_deg_s", sp) * kDeg;
      if (auto a = jsonu::optNumber(o, "max_accel_deg_s2", sp)) s.maxAccel = *a * kDeg;
      if (auto r = jsonu::optNumber(o, "roll_deg", sp)) s.roll = *r * kDeg;
    } else {
      jsonu::fail(sp + ".type", "\"hold\", \"rotate\", \"rotate_to\" or \"point_at\"", &o.at("type"));
    }
    p.segments.push_back(s);
  }
  try {
    p.validate();
  } catch (const InputError& e) {
    std::string m = e.what();
    if (where != "plan" && m.rfind("plan", 0) == 0) m = where + m.substr(4);
    throw InputError(m);
  }
  return p;
}

json Plan::toJson() const {
  json segs = json::array();
  for (const Segment& s : segments) {
    json o;
    o["type"] = typeName(s.type);
    if (!s.label.empty()) o["label"] = s.label;
    switch (s.type) {
      case SegmentType::Hold:
        if (s.until) o["until_s"] = *s.until;
        if (s.duration) o["duration_s"] = *s.duration;
        break;
      case SegmentType::Rotate:
        if (s.axisName == "x" || s.axisName == "y" || s.axisName == "z")
          o["axis"] = s.axisName;
        else
          o["axis"] = json::array({s.axis.x(), s.axis.y(), s.axis.z()});
        o["rate_deg_s"] = s.rate / kDeg;
        if (s.duration) o["duration_s"] = *s.duration;
        if (s.angle) o["angle_deg"] = *s.angle / kDeg;
        break;
      case SegmentType::RotateTo:
        o["attitude_deg"] = eulerToJson(s.target);
        o["max_rate_deg_s"] = s.maxRate / kDeg;
        if (s.maxAccel) o["max_accel_deg_s2"] = *s.maxAccel / kDeg;
        break;
      case SegmentType::PointAt:
        o["star"] = s.star;
        o["max_rate_deg_s"] = s.maxRate / kDeg;
        if (s.maxAccel) o["max_accel_deg_s2"] = *s.maxAccel / kDeg;
        if (s.roll) o["roll_deg"] = *s.roll / kDeg;
        break;
    }
    segs.push_back(o);
  }
  return json{{"schema_version", 1}, {"initial_attitude_deg", eulerToJson(initialAttitude)}, {"segments", segs}};
}

Plan Plan::load(const std::string& path) {
  const json j = jsonu::readFile(path);
  try {
    return fromJson(j, "plan");
  } catch (const InputError& e) {
    throw InputError(path + ": " + e.what());
  }
}

void Plan::save(const std::string& path) const { jsonu::writeFileAtomic(path, toJson().dump(2) + "\n"); }

// ---------------------------------------------------------------------------------------

Trajectory::Trajectory(const Plan& plan) {
  plan.validate();
  Mat3 C = eulerToDcm(plan.initialAttitude);
  double t = 0.0;
  auto push = [&](double dur, const Vec3& e, double w0, double acc, int seg) {
    if (dur <= 0.0) return;
    MotionPiece p;
    p.t0 = t;
    p.t1 = t + dur;
    p.C0 = C;
    p.axis = e;
    p.rate0 = w0;
    p.accel = acc;
    p.segment = seg;
    pieces_.push_back(p);
    C = C * axisAngle(e, p.angleAt(p.t1));
    t = p.t1;
  };
  for (std::size_t i = 0; i < plan.segments.size(); ++i) {
    const Segment& s = plan.segments[i];
    SegmentSpan span;
    span.start = t;
    span.startAttitude = dcmToEuler(C);
    const int seg = static_cast<int>(i);
    switch (s.type) {
      case SegmentType::Hold: {
        const double d = s.until ? *s.until - t : *s.duration;
        push(d, Vec3::UnitZ(), 0.0, 0.0, seg);
        break;
      }
      case SegmentType::Rotate: {
        const double d = s.duration ? *s.duration : *s.angle / s.rate;
        span.axis = s.axis;
        span.angle = s.rate * d;
        span.peakRate = std::abs(s.rate);
        push(d, s.axis, s.rate, 0.0, seg);
        break;
      }
      case SegmentType::RotateTo: {
        const Mat3 Ct = eulerToDcm(s.target);
        const Vec3 rv = dcmToRotvec(C.transpose() * Ct);  // body-frame rotation
        const double th = rv.norm();
        if (th < 1e-12) break;
        const Vec3 e = rv / th;
        span.axis = e;
        span.angle = th;
        const double w = s.maxRate;
        if (!s.maxAccel) {
          span.peakRate = w;
          push(th / w, e, w, 0.0, seg);
        } else {
          const double a = *s.maxAccel;
          if (th >= w * w / a) {
            span.peakRate = w;
            const double ta = w / a;
            push(ta, e, 0.0, a, seg);
            push((th - w * w / a) / w, e, w, 0.0, seg);
            push(ta, e, w, -a, seg);
          } else {
            const double ta = std::sqrt(th / a);
            span.peakRate = a * ta;
            push(ta, e, 0.0, a, seg);
            push(ta, e, a * ta, -a, seg);
          }
        }
        // Land exactly on the target (removes round-off of the profile).
        C = Ct;
        break;
      }
      case SegmentType::PointAt:
        throw InputError(segPath(i) + " (point_at " + s.star +
                         "): the star's direction is not known to the plan; resolve the pointing against the sky "
                         "first (sky::resolvePointing, done by the simulator and the observability analysis)");
    }
    span.end = t;
    span.endAttitude = dcmToEuler(C);
    spans_.push_back(span);
  }
  duration_ = t;
  if (pieces_.empty()) throw InputError("plan: the segments add up to zero duration");
  if (!(t <= Plan::kMaxDuration))
    throw InputError("plan: the segments (with their turns) add up to " + std::to_string(t) +
                     " s, more than the limit of " + std::to_string(static_cast<int>(Plan::kMaxDuration)) +
                     " s (1 day)");
}

const MotionPiece& Trajectory::pieceAt(double t) const {
  const std::size_t n = pieces_.size();
  if (cursor_ >= n) cursor_ = 0;
  if (t >= pieces_[cursor_].t0 && t < pieces_[cursor_].t1) return pieces_[cursor_];
  if (cursor_ + 1 < n && t >= pieces_[cursor_ + 1].t0 && t < pieces_[cursor_ + 1].t1) return pieces_[++cursor_];
  if (t <= pieces_.front().t0) {
    cursor_ = 0;
    return pieces_.front();
  }
  if (t >= pieces_.back().t1) {
    cursor_ = n - 1;
    return pieces_.back();
  }
  auto it =
      std::upper_bound(pieces_.begin(), pieces_.end(), t, [](double v, const MotionPiece& p) { return v < p.t1; });
  cursor_ = static_cast<std::size_t>(it - pieces_.begin());
  if (cursor_ >= n) cursor_ = n - 1;
  return pieces_[cursor_];
}

Mat3 Trajectory::attitude(double t) const {
  const MotionPiece& p = pieceAt(t);
  const double tc = std::clamp(t, p.t0, p.t1);
  if (p.rate0 == 0.0 && p.accel == 0.0) return p.C0;
  return p.C0 * axisAngle(p.axis, p.angleAt(tc));
}

Vec3 Trajectory::bodyRate(double t) const {
  const MotionPiece& p = pieceAt(t);
  if (t < p.t0 || t >= p.t1) return Vec3::Zero();
  return p.axis * p.rateAt(t);
}

int Trajectory::segmentAt(double t) const { return pieceAt(t).segment; }

void Trajectory::integrate(double ta, double tb, Mat3& M, Vec3& rot) const {
  M.setZero();
  rot.setZero();
  // Gauss-Legendre, 3 nodes on [-1, 1]: exact to degree 5; the angle changes by
  // rate*dt (~3e-3 rad at 15 deg/s and 100 Hz) so the error is far below 1e-15.
  static const double xg[3] = {-0.7745966692414834, 0.0, 0.7745966692414834};
  static const double wg[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  double t = ta;
  while (t < tb - 1e-15) {
    const MotionPiece& p = pieceAt(t);
    double b = std::min(tb, p.t1);
    if (b <= t) {
      // At or past the end of the plan: the IMU stays at the final attitude.
      if (&p == &pieces_.back() && t >= p.t1) {
        M += (tb - t) * axisAngle(p.axis, p.angleAt(p.t1)).transpose() * p.C0.transpose();
        return;
      }
      b = tb;
    }
    const double h = b - t;
    if (p.rate0 == 0.0 && p.accel == 0.0) {
      M += h * p.C0.transpose();
    } else {
      Mat3 S = Mat3::Zero();
      for (int k = 0; k < 3; ++k) {
        const double tk = 0.5 * (t + b) + 0.5 * h * xg[k];
        S += (0.5 * h * wg[k]) * axisAngle(p.axis, p.angleAt(tk)).transpose();
      }
      M += S * p.C0.transpose();
      rot += p.axis * (p.angleAt(b) - p.angleAt(t));
    }
    t = b;
  }
}

}  // namespace starcal
