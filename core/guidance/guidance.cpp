// SPDX-License-Identifier: GPL-3.0-or-later
#include "guidance/guidance.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "attitude.h"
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
constexpr double kPi = 3.141592653589793;
constexpr std::size_t kMaxProfile = 360000;  ///< samples of a turn's angle profile (1 h at 100 Hz)
constexpr double kEdge = 0.1 * units::kDeg;  ///< rad: a turn's start and end, from its angle profile
constexpr double kCreep = 10.0;  ///< s: motion that is not a turn (minTurn) by then is motion during the hold
/// What a step does, for the check texts: "heading +90 deg" (or its label), "turn to ...".
std::string whatText(const GuidanceStep& st) {
  const double deg = 1.0 / units::kDeg;
  switch (st.kind) {
    case GuidanceStep::Kind::Hold: return "hold still";
    case GuidanceStep::Kind::Rotate: {
      if (!st.label.empty()) return st.label;
      const std::string axis = st.axisName == "z"   ? "heading"
                               : st.axisName == "y" ? "roll"
                               : st.axisName == "x" ? "pitch"
                                                    : "the plan axis";
      return axis + fmt(" %+.0f deg", st.angle * deg);
    }
    case GuidanceStep::Kind::Slew: {
      std::string t = fmt("turn to pitch %.1f, roll %.1f, heading %.1f deg", st.endAttitude.pitch * deg,
                          st.endAttitude.roll * deg, st.endAttitude.yaw * deg);
      if (!st.label.empty()) t += " (" + st.label + ")";
      return t;
    }
  }
  return st.instruction;
}
/// ", started 3.2 s late" / "... early" / ", started on time" (within 0.05 s).
std::string timingText(double offset) {
  if (std::abs(offset) < 0.05) return ", started on time";
  return fmt(offset > 0 ? ", started %.1f s late" : ", started %.1f s early", std::abs(offset));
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
    st.kind = !st.rotation                      ? GuidanceStep::Kind::Hold
              : seg.type == SegmentType::Rotate ? GuidanceStep::Kind::Rotate
                                                : GuidanceStep::Kind::Slew;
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
      const std::string what = !seg.label.empty() ? seg.label : axisWord(seg) + fmt(" %+.0f deg", sp.angle * deg);
      st.instruction = "rotate " + what + fmt(" at %.0f deg/s now", std::abs(sp.peakRate) * deg);
    } else {
      st.instruction = fmt("turn to pitch %.1f, roll %.1f, heading %.1f deg", sp.endAttitude.pitch * deg,
                           sp.endAttitude.roll * deg, sp.endAttitude.yaw * deg) +
                       fmt(" at up to %.0f deg/s now", std::abs(sp.peakRate) * deg);
      if (!seg.label.empty()) st.instruction += " (" + seg.label + ")";
    }
    steps_.push_back(st);
  }
  // A turn must be told from a bump: minTurn is at most half the smallest planned rotation.
  for (const GuidanceStep& st : steps_)
    if (st.rotation) tol_.minTurn = std::min(tol_.minTurn, 0.5 * std::abs(st.angle));
  nextRot_ = nextRotation(0);
}

// ---- turn detection ------------------------------------------------------------------------

void Guidance::Motion::add(const Sample& s, double activeRate, bool keep) {
  if (count == 0) {
    start = s.t - s.dt;
    lastActive = s.t;
  }
  end = s.t;
  // Body-frame increments compose on the right: C(t) = C(t0) * R(d1) * R(d2) * ...
  q = (q * rotvecToQuat(s.d)).normalized();
  sum += s.d;
  // Peak rate of the average only over windows inside this motion (not mixed with the one before).
  if (s.windowStart >= start - 1e-9) peakFull = std::max(peakFull, s.rate);
  peakAny = std::max(peakAny, s.rate);
  // The end of a turn: its last sample above the start rate, alone and averaged.
  if (s.raw > activeRate && s.rate > activeRate) lastActive = s.t;
  ++count;
  if (keep) samples.push_back(s);
  if (ts.size() < kMaxProfile) {
    ts.push_back(s.t);
    cum.push_back(sum);
  }
}

namespace {
/// Where a motion's edge is, from its angle profile seen from that edge: tau[i] s away from the
/// edge's sample, theta[i] turned since (both ascending from 0). The angle theta ~ tau^p from
/// the true edge (p = 1 constant rate, p = 2 constant acceleration) is fitted through the
/// crossings of delta and 4 delta, so that neither vibration below delta nor a ramp moves it.
double edgeOffset(const std::vector<double>& tau, const std::vector<double>& theta, double delta) {
  auto cross = [&](double level, double& r) {
    for (std::size_t i = 1; i < tau.size(); ++i)
      if (theta[i] > level) {
        r = (theta[i] - theta[i - 1]) / std::max(tau[i] - tau[i - 1], 1e-12);
        return tau[i - 1] + (level - theta[i - 1]) / std::max(r, 1e-12);
      }
    r = 0.0;
    return -1.0;
  };
  double r1 = 0.0, r4 = 0.0;
  const double t1 = cross(delta, r1), t4 = cross(4.0 * delta, r4);
  if (t1 < 0 || t4 < 0 || r1 <= 0) return std::max(0.0, t1);
  // (4^(1/p) - 1) p = (t4 - t1) r1 / delta: 3 at p = 1, 2 at p = 2, decreasing.
  const double g = (t4 - t1) * r1 / delta;
  double lo = 1.0, hi = 4.0;
  auto f = [](double p) { return (std::pow(4.0, 1.0 / p) - 1.0) * p; };
  if (g >= f(lo))
    hi = lo;
  else if (g <= f(hi))
    lo = hi;
  for (int it = 0; it < 40 && hi - lo > 1e-4; ++it) {
    const double m = 0.5 * (lo + hi);
    (f(m) > g ? lo : hi) = m;
  }
  const double p = 0.5 * (lo + hi);
  return std::max(0.0, t1 - p * delta / r1);
}
}  // namespace

bool Guidance::Motion::span(double delta, double& t0, double& t1) const {
  const Vec3 rv = rotvec();
  if (ts.size() < 2 || ts.size() != static_cast<std::size_t>(count) || rv.norm() < 10.0 * delta) return false;
  const Vec3 u = rv.normalized();
  const double total = sum.dot(u);
  const std::size_t n = ts.size();
  std::vector<double> tau{0.0}, theta{0.0};
  tau.reserve(n + 1);
  theta.reserve(n + 1);
  for (std::size_t i = 0; i < n; ++i) {
    tau.push_back(ts[i] - start);
    theta.push_back(cum[i].dot(u));
  }
  t0 = start + edgeOffset(tau, theta, delta);
  tau.assign(1, 0.0);
  theta.assign(1, 0.0);
  for (std::size_t i = n - 1; i-- > 0;) {
    tau.push_back(ts[n - 1] - ts[i]);
    theta.push_back(total - cum[i].dot(u));
  }
  tau.push_back(ts[n - 1] - start);
  theta.push_back(total);
  t1 = ts[n - 1] - edgeOffset(tau, theta, delta);
  return t1 > t0;
}

void Guidance::Motion::append(const Motion& m) {
  if (m.count == 0) return;
  if (count == 0) {
    *this = m;
    return;
  }
  end = m.end;
  q = (q * m.q).normalized();
  sum += m.sum;
  peakFull = std::max(peakFull, m.peakFull);
  peakAny = std::max(peakAny, m.peakAny);
  above += m.above;
  lastActive = m.lastActive > m.start ? m.lastActive : lastActive;
  for (std::size_t i = 0; i < m.ts.size() && ts.size() < kMaxProfile; ++i) {
    ts.push_back(m.ts[i]);
    cum.push_back(sum - m.sum + m.cum[i]);
  }
  count += m.count;
  samples.insert(samples.end(), m.samples.begin(), m.samples.end());
}

Vec3 Guidance::Motion::rotvec() const {
  // The composed rotation, with its angle unwrapped past 180 deg: of the equivalent rotation
  // vectors (a + 2 pi n) u, the one nearest the summed increments.
  const Vec3 rv = quatToRotvec(q);
  const double a = rv.norm();
  if (a < 1e-12) return rv;
  const Vec3 u = rv / a;
  const double n = std::round((sum.dot(u) - a) / (2.0 * kPi));
  return (a + 2.0 * kPi * n) * u;
}

std::vector<StepCheck> Guidance::onImu(double t, const Vec3& dtheta, double dt) {
  std::vector<StepCheck> out;
  Sample s;
  s.t = t;
  s.dt = dt;
  s.d = dtheta;
  s.raw = dt > 0 ? dtheta.norm() / dt : 0.0;
  // Moving average of the rate over the last `smoothing` s (vibration averages out).
  window_.push_back(s);
  double wdt = 0.0;
  for (const Sample& w : window_) wdt += w.dt;
  while (window_.size() > 1 && wdt - window_.front().dt >= tol_.smoothing) {
    wdt -= window_.front().dt;
    window_.pop_front();
  }
  Vec3 wsum = Vec3::Zero();
  for (const Sample& w : window_) wsum += w.d;
  s.rate = wdt > 0 ? wsum.norm() / wdt : 0.0;
  window_.back().rate = s.rate;
  s.windowStart = t - wdt;

  if (mode_ == Mode::Idle) {
    if (s.rate > tol_.stopRate) {
      cand_.add(s, tol_.startRate, true);
      if (s.rate > tol_.startRate) cand_.above += dt;
      if (cand_.duration() > kCreep && cand_.above < tol_.startPersist) {
        // Creeping for so long without becoming a turn: motion during the hold.
        for (const Sample& c : cand_.samples) toHold(c);
        cand_ = Motion{};
      } else if (cand_.above >= tol_.startPersist) {
        turn_ = cand_;
        turn_.samples.clear();
        cand_ = Motion{};
        mode_ = Mode::Turning;
        committed_ = false;
        if (turn_.rotvec().norm() >= tol_.minTurn) commitTurn();
      }
    } else {
      for (const Sample& c : cand_.samples) toHold(c);
      cand_ = Motion{};
      toHold(s);
    }
  } else {
    if (s.rate <= tol_.startRate) {
      // Quiet or slow: the turn has ended once the rate averaged over the last settle s is below
      // stopRate (an average over 1 s, so that vibration does not hold the turn open). Slow
      // motion before that window still belongs to the turn.
      tail_.push_back(s);
      if (tail_.back().t - (tail_.front().t - tail_.front().dt) >= tol_.settle - 1e-9) {
        Vec3 sum = Vec3::Zero();
        double dur = 0.0;
        std::size_t w = tail_.size();
        while (w > 0 && dur < tol_.settle - 1e-9) {
          --w;
          sum += tail_[w].d;
          dur += tail_[w].dt;
        }
        Motion& into = split_.count > 0 ? split_ : turn_;
        const bool settled = dur > 0 && sum.norm() / dur < tol_.stopRate;
        for (std::size_t i = 0; i < w; ++i) into.add(tail_[i], tol_.startRate, false);
        if (!settled && w > 0) creptUntil_ = tail_[w - 1].t;  // still moving slowly: the turn goes on
        tail_.erase(tail_.begin(), tail_.begin() + static_cast<std::ptrdiff_t>(w));
        if (settled) finishTurn(out, creptUntil_);
      }
    } else {
      Motion& into = split_.count > 0 ? split_ : turn_;
      for (const Sample& c : tail_) into.add(c, tol_.startRate, false);
      tail_.clear();
      // The axis test uses this sample's own rate: the moving average would mix the two axes of
      // back-to-back rotations for a window and put the change late.
      const Vec3 rv = turn_.rotvec();
      const bool axisKnown = rv.norm() >= 1.0 * units::kDeg && s.raw > tol_.startRate;
      const bool deviates =
          axisKnown && std::acos(std::clamp(s.d.dot(rv) / (s.d.norm() * rv.norm()), -1.0, 1.0)) > tol_.axisSplit;
      if (deviates) {
        split_.add(s, tol_.startRate, false);
        split_.above += dt;
        if (split_.above >= tol_.startPersist && split_.rotvec().norm() >= tol_.minTurn) {
          // The rate axis has turned away for a turn of its own (not an overshoot being taken
          // back): the turn so far ended, a new one started, with no hold between.
          Motion next = split_;
          split_ = Motion{};
          finishTurn(out, -1e300);
          mode_ = Mode::Turning;
          turn_ = next;
          commitTurn();
        }
      } else if (axisKnown || split_.count == 0) {
        turn_.append(split_);
        split_ = Motion{};
        turn_.add(s, tol_.startRate, false);
      } else {
        split_.add(s, tol_.startRate, false);
      }
      if (!committed_ && turn_.rotvec().norm() >= tol_.minTurn) commitTurn();
      // Rate above the thresholds for so long without turning minTurn (slow sway, vibration
      // below the averaging window's frequencies): motion during the hold.
      if (!committed_ && turn_.duration() > kCreep) finishTurn(out, -1e300);
    }
  }
  // Samples older than margin before any turn that may still start belong to the hold.
  if (mode_ == Mode::Idle) releaseHold((cand_.count > 0 ? cand_.start : t) - tol_.margin);

  // The holds after the last rotation end when their planned time has passed.
  if (!finished_ && nextRot_ == npos && mode_ == Mode::Idle && cand_.count == 0 && !steps_.empty() &&
      t >= planEnd() - tol_.margin) {
    releaseHold(1e300);
    for (std::size_t i = static_cast<std::size_t>(lastRot_ + 1); i < steps_.size(); ++i) record(holdCheck(i), out);
    finished_ = true;
  }
  return out;
}

void Guidance::toHold(const Sample& s) {
  if (s.t - s.dt < holdAfter_ - 1e-9) return;  // in the margin after a turn
  delay_.push_back(s);
}

void Guidance::releaseHold(double upTo) {
  while (!delay_.empty() && delay_.front().t <= upTo) {
    const Sample& s = delay_.front();
    holdSum_ += s.d;
    holdMax_ = std::max(holdMax_, holdSum_.norm());
    if (std::isnan(holdFrom_)) holdFrom_ = s.t - s.dt;
    holdTo_ = s.t;
    delay_.pop_front();
  }
}

void Guidance::commitTurn() {
  // A real turn (not a bump): the samples within margin before it are not part of the hold.
  committed_ = true;
  turn_.seen = turn_.start;
  releaseHold(turn_.start - tol_.margin);
  // They go to the turn instead: the start of a ramp (below stopRate) is in them.
  if (!delay_.empty()) {
    Motion pre;
    for (const Sample& d : delay_) pre.add(d, tol_.startRate, false);
    pre.append(turn_);
    pre.seen = turn_.seen;
    turn_ = pre;
  }
  delay_.clear();
}

void Guidance::finishTurn(std::vector<StepCheck>& out, double creptUntil) {
  turn_.append(split_);
  split_ = Motion{};
  Motion m = turn_;
  turn_ = Motion{};
  mode_ = Mode::Idle;
  const std::deque<Sample> tail = std::move(tail_);
  tail_.clear();
  // A real turn takes its quiet tail too: the end of a ramp (below startRate) is in it.
  if (committed_)
    for (const Sample& c : tail) m.add(c, tol_.startRate, false);
  // Start and end where the angle is 0.1 deg from its first and final values: not moved by
  // vibration or the moving average's window. Without a profile: where the rate rose, and the
  // last sample above startRate (or the end of slow motion after it).
  double t0 = 0.0, t1 = 0.0;
  if (m.span(kEdge, t0, t1)) {
    m.start = t0;
    m.end = t1;
  } else {
    m.start = std::max(m.start, m.seen);
    m.end = std::max(m.lastActive, creptUntil);
  }
  creptUntil_ = -1e300;
  const Vec3 rv = m.rotvec();
  if (!committed_) {
    // Too small for a turn: motion during the hold, as one increment.
    Sample b;
    b.t = m.end;
    b.dt = m.duration();
    b.d = rv;
    toHold(b);
    for (const Sample& c : tail) toHold(c);
    return;
  }
  if (finished_) return;  // the plan is done: the operator may move the IMU
  m.samples.clear();
  bool axisOk = false, angleOk = false;
  std::size_t match = npos;
  const std::size_t k = nextRot_;
  if (k != npos) {
    const bool full = matches(k, rv, axisOk, angleOk);
    if (full) match = k;
    for (std::size_t j = nextRotation(k + 1); match == npos && j != npos; j = nextRotation(j + 1)) {
      bool a = false, b = false;
      if (matches(j, rv, a, b)) match = j;
    }
    if (match == npos && (axisOk || angleOk)) match = k;  // the expected turn, not done as planned
  }
  const double deg = 1.0 / units::kDeg;
  if (match == npos) {
    // A turn that is no step of the plan: reported; the expected rotation stays due.
    const std::size_t i = k != npos ? k : steps_.size() - 1;
    StepCheck c = k != npos ? rotationCheck(k, m, dueTime(k)) : holdCheck(i);
    c.step = static_cast<int>(i);
    c.ok = false;
    c.unexpected = true;
    c.moved = false;
    c.start = m.start;
    c.end = m.end;
    c.rotation = rv;
    c.angleMeasured = rv.norm();
    c.peakRate = m.peak();
    Vec3 u = rv.norm() > 0 ? Vec3(rv.normalized()) : Vec3::UnitZ();
    for (int j = 0; j < 3; ++j) u[j] = std::round(u[j] * 100.0) / 100.0 + 0.0;  // no "-0.00"
    c.text = fmt("step %.0f: unexpected turn of %.2f deg", i + 1.0, c.angleMeasured * deg) +
             fmt(" about body (%.2f, %.2f, %.2f)", u.x(), u.y(), u.z()) + fmt(", peak %.1f deg/s", m.peak() * deg) +
             " - WARNING: it matches no step of the plan; expected: " +
             (k != npos ? whatText(steps_[k]) : std::string("hold still"));
    record(c, out);
    holdAfter_ = m.end + tol_.margin;
    return;
  }
  // The holds before the expected rotation end where this turn started.
  for (std::size_t i = static_cast<std::size_t>(lastRot_ + 1); i < k; ++i) record(holdCheck(i), out);
  for (std::size_t i = k; i < match; ++i) {
    StepCheck c;
    c.step = static_cast<int>(i);
    c.skipped = true;
    c.seenStep = static_cast<int>(match);
    c.holdLimit = tol_.holdMotion;
    c.anglePlanned = std::abs(steps_[i].angle);
    c.ratePlanned = std::abs(steps_[i].rate);
    c.start = c.end = m.start;
    c.rotation = rv;
    if (steps_[i].rotation) {
      c.ok = false;
      c.text = fmt("step %.0f (rotation): not seen", i + 1.0) + " - WARNING: skipped: expected " + whatText(steps_[i]) +
               fmt("; the turn seen (%.2f deg) matches step %.0f", rv.norm() * deg, match + 1.0);
    } else {
      c.text = fmt("step %.0f (hold): skipped (the turn seen matches step %.0f)", i + 1.0, match + 1.0);
    }
    record(c, out);
  }
  const double due = dueTime(match);
  record(rotationCheck(match, m, due), out);
  lastRot_ = static_cast<long>(match);
  lastEnd_ = m.end;
  nextRot_ = nextRotation(match + 1);
  // A new hold starts margin after this turn.
  delay_.clear();
  holdSum_.setZero();
  holdMax_ = 0.0;
  holdFrom_ = holdTo_ = std::nan("");
  holdAfter_ = m.end + tol_.margin;
}

void Guidance::record(StepCheck c, std::vector<StepCheck>& out) {
  done_.push_back(c);
  out.push_back(std::move(c));
}

bool Guidance::matches(std::size_t i, const Vec3& rv, bool& axisOk, bool& angleOk) const {
  const GuidanceStep& s = steps_[i];
  const double a = rv.norm();
  const Vec3 planned = s.axis * s.angle;
  const double axisErr = a > 0 ? std::acos(std::clamp(rv.dot(planned) / (a * std::abs(s.angle)), -1.0, 1.0)) : kPi;
  axisOk = axisErr <= tol_.axis;
  angleOk = std::abs(a - std::abs(s.angle)) <= std::max(tol_.angleAbs, tol_.angleRel * std::abs(s.angle));
  return axisOk && angleOk;
}

std::size_t Guidance::nextRotation(std::size_t from) const {
  for (std::size_t i = from; i < steps_.size(); ++i)
    if (steps_[i].rotation) return i;
  return npos;
}

double Guidance::dueTime(std::size_t i) const {
  if (lastRot_ < 0) return steps_[i].start;
  return lastEnd_ + (steps_[i].start - steps_[static_cast<std::size_t>(lastRot_)].end);
}

double Guidance::planEnd() const {
  if (lastRot_ < 0) return steps_.back().end;
  return lastEnd_ + (steps_.back().end - steps_[static_cast<std::size_t>(lastRot_)].end);
}

StepCheck Guidance::holdCheck(std::size_t i) const {
  StepCheck c;
  c.step = static_cast<int>(i);
  const double deg = 1.0 / units::kDeg;
  c.holdLimit = tol_.holdMotion;
  c.angleMeasured = holdMax_;
  c.start = std::isnan(holdFrom_) ? 0.0 : holdFrom_;  // 0, 0: no sample in the hold
  c.end = std::isnan(holdTo_) ? 0.0 : holdTo_;
  c.ok = c.angleMeasured <= tol_.holdMotion;
  c.moved = !c.ok;
  c.text = fmt("step %.0f (hold): %.3f deg turned", i + 1.0, c.angleMeasured * deg);
  if (!c.ok) c.text += fmt(" - WARNING: the IMU moved during a hold (limit %.2f deg)", tol_.holdMotion * deg);
  return c;
}

StepCheck Guidance::rotationCheck(std::size_t i, const Motion& m, double due) const {
  const GuidanceStep& s = steps_[i];
  const Vec3 rv = m.rotvec();
  StepCheck c;
  c.step = static_cast<int>(i);
  c.rotation = rv;
  c.start = m.start;
  c.end = m.end;
  c.timingOffset = m.start - due;
  c.planOffset = m.start - s.start;
  c.angleMeasured = rv.norm();
  c.peakRate = m.peak();
  const double deg = 1.0 / units::kDeg;
  c.holdLimit = tol_.holdMotion;
  c.anglePlanned = std::abs(s.angle);
  c.ratePlanned = std::abs(s.rate);
  const Vec3 planned = s.axis * s.angle;
  c.axisErrorAngle = c.angleMeasured > 0
                         ? std::acos(std::clamp(rv.dot(planned) / (c.angleMeasured * std::abs(s.angle)), -1.0, 1.0))
                         : kPi;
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
  c.text = fmt("step %.0f (rotation): %.2f deg, axis error %.1f deg", i + 1.0, c.angleMeasured * deg,
               c.axisErrorAngle * deg) +
           fmt(", peak %.1f deg/s", c.peakRate * deg) + timingText(c.timingOffset);
  if (!c.ok) c.text += " - WARNING: not done as planned:" + warn.substr(0, warn.size() - 1);
  return c;
}

GuidanceState Guidance::state(double t) const {
  GuidanceState g;
  g.stepCount = static_cast<int>(steps_.size());
  if (steps_.empty()) return g;
  auto set = [&](std::size_t i, double remaining) {
    g.step = static_cast<int>(i);
    g.remaining = std::max(0.0, remaining);
    g.instruction = instructionNow(i);
    if (i + 1 < steps_.size()) g.next = instructionNow(i + 1);
  };
  if (hasAttitude_) {
    g.hasAttitude = true;
    g.attitude = dcmToEuler(C_now_);
  }
  if (!finished_ && nextRot_ != npos && mode_ == Mode::Turning && committed_) {
    const GuidanceStep& s = steps_[nextRot_];
    set(nextRot_, (s.end - s.start) - (t - turn_.seen));
    g.turning = true;
    return g;
  }
  if (finished_) {
    set(steps_.size() - 1, 0.0);
    return g;
  }
  double ref = lastRot_ < 0 ? steps_.front().start : lastEnd_;
  for (std::size_t i = static_cast<std::size_t>(lastRot_ + 1); i < steps_.size(); ++i) {
    if (steps_[i].rotation) {
      set(i, 0.0);
      g.due = true;
      g.overdue = std::max(0.0, t - ref);
      return g;
    }
    const double len = steps_[i].end - steps_[i].start;
    if (t < ref + len || i + 1 == steps_.size()) {
      set(i, ref + len - t);
      return g;
    }
    ref += len;
  }
  set(steps_.size() - 1, 0.0);
  return g;
}

std::string Guidance::instructionNow(std::size_t i) const {
  const GuidanceStep& st = steps_.at(i);
  if (st.kind != GuidanceStep::Kind::Slew || !hasAttitude_) return st.instruction;
  const double deg = 1.0 / units::kDeg;
  const Euler now = dcmToEuler(C_now_);
  const double dyaw = std::remainder(st.endAttitude.yaw - now.yaw, 2.0 * units::kPi);
  char buf[128];
  std::snprintf(buf, sizeof buf, " (now pitch %.1f, roll %.1f, heading %.1f deg: heading %+.1f deg to go)",
                now.pitch * deg, now.roll * deg, now.yaw * deg, dyaw * deg);
  return st.instruction + buf;
}

double Guidance::startsIn(int step, double t) const {
  const GuidanceState g = state(t);
  if (step <= g.step || step >= g.stepCount) return 0.0;
  double in = g.remaining;
  for (int i = g.step + 1; i < step; ++i)
    in += steps_[static_cast<std::size_t>(i)].end - steps_[static_cast<std::size_t>(i)].start;
  return in;
}

}  // namespace starcal::live
