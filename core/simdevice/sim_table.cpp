// SPDX-License-Identifier: GPL-3.0-or-later
#include "simdevice/sim_table.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "error.h"
#include "units.h"

namespace starcal::live {

namespace tb = starcal::table;
using nlohmann::json;
using units::kDeg;

namespace {

struct Refusal {
  int code;
  std::string text;
};

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

double number(const std::string& s, const std::string& what) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || !end || *end != '\0' || !std::isfinite(v))
    throw Refusal{-224, "illegal parameter value \"" + s.substr(0, 40) + "\" for " + what};
  return v;
}

std::string g(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

const char* interlockWord(tb::Interlock i) {
  switch (i) {
    case tb::Interlock::Closed: return "Closed";
    case tb::Interlock::Open: return "Open";
    case tb::Interlock::Fault: return "Fault";
    default: return "Unknown";
  }
}

const char* modeWord(tb::AxisMode m) {
  switch (m) {
    case tb::AxisMode::Position: return "Position";
    case tb::AxisMode::Rate: return "Rate";
    default: return "Off";
  }
}

}  // namespace

const char* simTableFaultName(SimTableFault::Kind k) {
  switch (k) {
    case SimTableFault::Kind::Interlock: return "interlock";
    case SimTableFault::Kind::Refuse: return "refuse";
    case SimTableFault::Kind::Drop: return "drop";
    case SimTableFault::Kind::Overshoot: return "overshoot";
    case SimTableFault::Kind::DeviceLink: return "device-link";
  }
  return "?";
}

SimTableFault parseSimTableFault(const std::string& s) {
  const auto at = s.find('@');
  const std::string kind = s.substr(0, at), when = at == std::string::npos ? "" : s.substr(at + 1);
  SimTableFault f;
  if (kind == "interlock")
    f.kind = SimTableFault::Kind::Interlock;
  else if (kind == "refuse")
    f.kind = SimTableFault::Kind::Refuse;
  else if (kind == "drop")
    f.kind = SimTableFault::Kind::Drop;
  else if (kind == "overshoot")
    f.kind = SimTableFault::Kind::Overshoot;
  else if (kind == "device-link")
    f.kind = SimTableFault::Kind::DeviceLink;
  else
    throw InputError("--table-fault: expected interlock, refuse, drop, overshoot or device-link before '@', got \"" +
                     kind + "\"");
  if (when.rfind("move", 0) == 0) {
    char* end = nullptr;
    const long n = std::strtol(when.c_str() + 4, &end, 10);
    if (when.size() == 4 || !end || *end != '\0' || n < 1 || n > 100000)
      throw InputError("--table-fault " + s + ": expected @moveN with N >= 1 (the N-th move of the table)");
    f.move = static_cast<int>(n);
    return f;
  }
  char* end = nullptr;
  const double t = std::strtod(when.c_str(), &end);
  if (when.empty() || !end || *end != '\0' || !(t >= 0 && t <= 1e7))
    throw InputError("--table-fault " + s + ": expected KIND@moveN or KIND@SECONDS (simulation time, 0 to 1e7)");
  f.at = t;
  return f;
}

SimTable::SimTable(SimTableOptions opt) : opt_(std::move(opt)), rng_(Rng::deriveSeed(opt_.seed, 55)) {
  opt_.cfg.validate("table");
  axes_.resize(opt_.cfg.axes.size());
  for (std::size_t i = 0; i < axes_.size(); ++i) {
    Axis& a = axes_[i];
    const auto& c = opt_.cfg.axes[i];
    a.posRate = a.rateRate = c.maxRate;
    a.posAccel = a.rateAccel = c.maxAccel;
    a.interlock = opt_.interlockClosed ? tb::Interlock::Closed : tb::Interlock::Open;
  }
  armed_ = opt_.interlockClosed;
  for (const SimTableFault& f : opt_.faults) {
    if (f.move > 0)
      byMove_.push_back(f);
    else
      pending_.push_back({f, f.at});
  }
}

void SimTable::begin(const Mat3& C_home, double t0) {
  C_home_ = C_home;
  t_ = t0;
}

std::vector<double> SimTable::positions() const {
  std::vector<double> p;
  for (const Axis& a : axes_) p.push_back(a.pos);
  return p;
}

bool SimTable::atRest() const {
  for (const Axis& a : axes_)
    if (!a.phases.empty() || a.settling || a.rate != 0.0) return false;
  return true;
}

std::vector<std::string> SimTable::takeLog() {
  std::vector<std::string> v;
  v.swap(log_);
  return v;
}

void SimTable::planPosition(Axis& a, double goal, double W, double A) {
  a.phases.clear();
  a.settling = false;
  double t = t_, th = a.pos, w = a.rate;
  auto push = [&](double dur, double acc) {
    if (!(dur > 1e-12)) return;
    a.phases.push_back({t + dur, acc});
    th += w * dur + 0.5 * acc * dur * dur;
    w += acc * dur;
    t += dur;
  };
  double D = goal - th;
  if (w != 0.0) {
    const double stop = w * w / (2.0 * A);
    if (w * D < 0.0 || stop > std::abs(D) + 1e-12) {
      push(std::abs(w) / A, w > 0 ? -A : A);
      w = 0.0;
      D = goal - th;
    }
  }
  const double s = D >= 0 ? 1.0 : -1.0;
  double v0 = std::abs(w);
  if (v0 > W) {
    push((v0 - W) / A, -s * A);
    v0 = W;
    w = s * W;
  }
  const double dist = std::abs(goal - th);
  const double vp = std::sqrt(A * dist + 0.5 * v0 * v0);
  if (vp <= W) {
    push((vp - v0) / A, s * A);
    push(vp / A, -s * A);
  } else {
    push((W - v0) / A, s * A);
    const double cruise = (dist - (W * W - v0 * v0) / (2.0 * A) - W * W / (2.0 * A)) / W;
    push(cruise, 0.0);
    push(W / A, -s * A);
  }
  a.positionGoal = true;
  a.goal = goal;
}

void SimTable::planRate(Axis& a, double r, double A) {
  a.phases.clear();
  a.settling = false;
  a.positionGoal = false;
  a.thenGoal.reset();
  const double dv = r - a.rate;
  if (std::abs(dv) > 1e-15) a.phases.push_back({t_ + std::abs(dv) / A, dv > 0 ? A : -A});
  a.goal = r;  // the rate after the phases
}

void SimTable::planStop(Axis& a, double decel) {
  planRate(a, 0.0, decel);
  a.positionGoal = false;
}

void SimTable::noteStop(const std::string& cause) {
  stopLog_.push_back({{"cause", cause}, {"sim_s", t_}, {"wall_ns", wall_}, {"moving", !atRest()}});
  log_.push_back("stop (" + cause + ") at " + g(t_) + " s");
}

void SimTable::tripAll(const std::string& cause, tb::Interlock state) {
  for (Axis& a : axes_) {
    planStop(a, opt_.abortDecel);
    a.mode = tb::AxisMode::Off;
    a.interlock = state;
    a.thenGoal.reset();
  }
  armed_ = false;
  noteStop(cause);
}

void SimTable::startMove(std::size_t k, double demand) {
  Axis& a = axes_[k];
  a.demand = demand;
  a.thenGoal.reset();
  const double real = demand + opt_.servoError * rng_.normal();
  const double dir = real >= a.pos ? 1.0 : -1.0;
  const bool moves = std::abs(real - a.pos) > 1e-5;
  if (moves) ++moves_;
  bool over = overshootNext_ && moves;
  for (const SimTableFault& f : byMove_)
    if (f.kind == SimTableFault::Kind::Overshoot && f.move == moves_ && moves) over = true;
  double first = real + (opt_.cfg.settle > 0 ? dir * opt_.settleResidual : 0.0);
  if (over) {
    overshootNext_ = false;
    first = real + dir * opt_.overshoot;
    a.thenGoal = real;
    faultLog_.push_back({{"kind", "overshoot"}, {"move", moves_}, {"sim_s", t_}, {"wall_ns", wall_}});
    log_.push_back("fault injected: move " + std::to_string(moves_) + " overshoots by " + g(opt_.overshoot / kDeg) +
                   " deg");
  }
  a.settleTo = real;
  const double from = a.pos;
  planPosition(a, first, a.posRate, a.posAccel);
  if (moves) {
    const double dur = a.phases.empty() ? 0.0 : a.phases.back().tEnd - t_;
    moveLog_.push_back({{"move", moves_},
                        {"axis", opt_.cfg.axes[k].channel},
                        {"from_deg", from / kDeg},
                        {"to_deg", demand / kDeg},
                        {"start_s", t_},
                        {"profile_s", dur},
                        {"wall_ns", wall_}});
    log_.push_back("move " + std::to_string(moves_) + ": " + opt_.cfg.axisLabel(k) + " " + g(from / kDeg) + " -> " +
                   g(demand / kDeg) + " deg (" + g(dur) + " s)");
    for (const SimTableFault& f : byMove_)
      if (f.move == moves_ && f.kind != SimTableFault::Kind::Overshoot) pending_.push_back({f, t_ + 0.5 * dur});
  }
}

void SimTable::triggerFault(const SimTableFault& f) {
  faultLog_.push_back({{"kind", simTableFaultName(f.kind)}, {"move", f.move}, {"sim_s", t_}, {"wall_ns", wall_}});
  log_.push_back(std::string("fault injected: ") + simTableFaultName(f.kind) + " at " + g(t_) + " s");
  switch (f.kind) {
    case SimTableFault::Kind::Interlock: tripAll("interlock opened by itself (injected)", tb::Interlock::Fault); break;
    case SimTableFault::Kind::Refuse: refuseNext_ = true; break;
    case SimTableFault::Kind::Drop: drop_ = true; break;
    case SimTableFault::Kind::Overshoot: overshootNext_ = true; break;
    case SimTableFault::Kind::DeviceLink: dropDevice_ = true; break;
  }
}

void SimTable::checkFaults() {
  for (std::size_t i = 0; i < pending_.size();) {
    if (t_ >= pending_[i].at - 1e-12) {
      const SimTableFault f = pending_[i].f;
      pending_.erase(pending_.begin() + static_cast<long>(i));
      triggerFault(f);
    } else {
      ++i;
    }
  }
}

void SimTable::advanceTo(double T, std::vector<MotionPiece>& out) {
  const std::size_t n = axes_.size();
  while (t_ < T - 1e-12) {
    double tb = T;
    for (const Pending& p : pending_)
      if (p.at > t_ + 1e-12) tb = std::min(tb, p.at);
    std::vector<std::size_t> movers;
    std::vector<double> acc(n, 0.0);
    for (std::size_t k = 0; k < n; ++k) {
      const Axis& a = axes_[k];
      if (!a.phases.empty()) {
        tb = std::min(tb, a.phases.front().tEnd);
        acc[k] = a.phases.front().accel;
      }
      if (a.settling) tb = std::min(tb, t_ + 0.01);
      if (!a.phases.empty() || a.settling || a.rate != 0.0) movers.push_back(k);
    }
    if (movers.size() > 1) tb = std::min(tb, t_ + 0.001);
    if (tb <= t_) tb = std::min(T, t_ + 1e-9);
    const double h = tb - t_;
    // Where each axis is at tb, and its rate over the interval.
    std::vector<double> newPos(n), newRate(n), meanRate(n);
    for (std::size_t k = 0; k < n; ++k) {
      const Axis& a = axes_[k];
      if (a.settling) {
        const double tau = std::max(opt_.cfg.settle / 5.0, 0.02);
        const double off = (a.settleFrom - a.settleTo) * std::exp(-(tb - a.settleStart) / tau);
        newPos[k] = a.settleTo + off;
        newRate[k] = -off / tau;
        meanRate[k] = (newPos[k] - a.pos) / h;
      } else {
        newPos[k] = a.pos + a.rate * h + 0.5 * acc[k] * h * h;
        newRate[k] = a.rate + acc[k] * h;
        meanRate[k] = 0.0;
      }
    }
    // The motion pieces: the IMU turns about the body axis of the moving table axis.
    MotionPiece p;
    p.t0 = t_;
    p.t1 = tb;
    p.C0 = opt_.cfg.attitude(C_home_, positions());
    if (movers.empty()) {
      out.push_back(p);
    } else if (movers.size() == 1) {
      const std::size_t k = movers[0];
      p.axis = opt_.cfg.bodyAxis(k, positions());
      if (axes_[k].settling) {
        p.rate0 = meanRate[k];
      } else {
        p.rate0 = axes_[k].rate;
        p.accel = acc[k];
      }
      out.push_back(p);
    } else {
      // Several axes at once: one after the other within the interval (1 ms at most), each at the
      // rate that makes its angle change; the attitude at the interval's ends is exact.
      std::vector<double> ang = positions();
      const double part = h / static_cast<double>(movers.size());
      double t = t_;
      for (std::size_t m = 0; m < movers.size(); ++m) {
        const std::size_t k = movers[m];
        MotionPiece q;
        q.t0 = t;
        q.t1 = m + 1 == movers.size() ? tb : t + part;
        q.C0 = opt_.cfg.attitude(C_home_, ang);
        q.axis = opt_.cfg.bodyAxis(k, ang);
        q.rate0 = (newPos[k] - ang[k]) / (q.t1 - q.t0);
        out.push_back(q);
        ang[k] = newPos[k];
        t = q.t1;
      }
    }
    // The new state.
    for (std::size_t k = 0; k < n; ++k) {
      Axis& a = axes_[k];
      a.pos = newPos[k];
      a.rate = newRate[k];
      if (a.settling) {
        if (std::abs(a.pos - a.settleTo) < 1e-11) {
          a.pos = a.settleTo;
          a.rate = 0.0;
          a.settling = false;
        }
        continue;
      }
      if (a.phases.empty() || tb < a.phases.front().tEnd - 1e-12) continue;
      a.phases.pop_front();
      if (!a.phases.empty()) continue;
      if (a.positionGoal) {
        a.pos = a.goal;  // the profile lands exactly (round-off removed)
        a.rate = 0.0;
        if (a.thenGoal) {
          const double real = *a.thenGoal;
          a.thenGoal.reset();
          const double dir = real >= a.pos ? 1.0 : -1.0;
          planPosition(a, real + (opt_.cfg.settle > 0 ? dir * opt_.settleResidual : 0.0), a.posRate, a.posAccel);
        } else if (opt_.cfg.settle > 0 && std::abs(a.pos - a.settleTo) > 1e-11) {
          a.settling = true;
          a.settleStart = tb;
          a.settleFrom = a.pos;
        }
      } else {
        a.rate = a.goal;  // rate mode: the demanded rate exactly
      }
    }
    t_ = tb;
    checkFaults();
    const bool moving = !atRest();
    if (wasMoving_ && !moving) {
      restLog_.push_back({{"sim_s", t_}, {"wall_ns", wall_}});
      log_.push_back("at rest at " + g(t_) + " s");
    }
    wasMoving_ = moving;
  }
}

void SimTable::poll(std::int64_t wall_ns) {
  wall_ = wall_ns;
  if (opt_.watchdog > 0 && armed_ && lastCommand_ > 0 &&
      static_cast<double>(wall_ns - lastCommand_) * 1e-9 > opt_.watchdog) {
    ++watchdogTrips_;
    faultLog_.push_back(
        {{"kind", "watchdog"}, {"sim_s", t_}, {"wall_ns", wall_ns}, {"last_command_wall_ns", lastCommand_}});
    tripAll("host watchdog: no command or query for " + g(opt_.watchdog * 1e3) + " ms", tb::Interlock::Fault);
  }
}

void SimTable::clientConnected(std::int64_t wall_ns) {
  client_ = true;
  log_.push_back("host connected");
  lastCommand_ = wall_ns;
}

void SimTable::clientGone(std::int64_t wall_ns) {
  client_ = false;
  (void)wall_ns;
  log_.push_back("host gone");
}

std::size_t SimTable::axisIndex(const std::string& arg, std::string& err) const {
  char* end = nullptr;
  const long ch = std::strtol(arg.c_str(), &end, 10);
  if (arg.empty() || !end || *end != '\0') {
    err = "expected an axis number, got \"" + arg.substr(0, 20) + "\"";
    return static_cast<std::size_t>(-1);
  }
  for (std::size_t i = 0; i < opt_.cfg.axes.size(); ++i)
    if (opt_.cfg.axes[i].channel == ch) return i;
  err = "no axis " + arg;
  return static_cast<std::size_t>(-1);
}

double SimTable::reading(std::size_t k) { return axes_[k].pos + opt_.readNoise * rng_.normal(); }

std::size_t SimTable::argAxis(const tb::AcutrolCommand& c, std::size_t i) const {
  if (c.args.size() <= i) throw Refusal{-109, "missing parameter: the axis number in \"" + c.text + "\""};
  std::string err;
  const std::size_t k = axisIndex(c.args[i], err);
  if (k == static_cast<std::size_t>(-1)) throw Refusal{-224, err + " in \"" + c.text + "\""};
  return k;
}

void SimTable::requireClosed(std::size_t k) const {
  if (axes_[k].interlock != tb::Interlock::Closed)
    throw Refusal{-221, "settings conflict: the interlock of " + opt_.cfg.axisLabel(k) + " is " +
                            lower(interlockWord(axes_[k].interlock))};
}

std::string SimTable::runMode(const tb::AcutrolCommand& c) {
  if (c.path.size() == 1 && c.query) return modeWord(axes_[argAxis(c, 0)].mode);
  tb::AxisMode m = tb::AxisMode::Unknown;
  std::size_t k = 0;
  if (c.path.size() == 2) {
    k = argAxis(c, 0);
    m = c.path[1] == "position" ? tb::AxisMode::Position : c.path[1] == "rate" ? tb::AxisMode::Rate : tb::AxisMode::Off;
  } else {
    k = argAxis(c, 0);
    if (c.args.size() < 2) throw Refusal{-109, "missing parameter: the mode in \"" + c.text + "\""};
    const std::string v = lower(c.args[1]);
    if (v == "off")
      m = tb::AxisMode::Off;
    else if (!v.empty() && std::string("position").rfind(v, 0) == 0)
      m = tb::AxisMode::Position;
    else if (!v.empty() && std::string("rate").rfind(v, 0) == 0)
      m = tb::AxisMode::Rate;
    else
      throw Refusal{-224, "illegal parameter value \"" + c.args[1].substr(0, 20) + "\" (pos, rate or off)"};
  }
  Axis& a = axes_[k];
  if (m == tb::AxisMode::Off) {
    if (!atRest()) noteStop("mode off");
    planStop(a, opt_.abortDecel);
    a.mode = m;
    return "";
  }
  requireClosed(k);
  if (m == a.mode) return "";
  if (m == tb::AxisMode::Rate) {
    a.phases.clear();
    a.settling = false;
    a.positionGoal = false;
    a.thenGoal.reset();
    a.goal = a.rate;
  } else {
    // Position mode holds where the axis comes to rest.
    const double stopAt =
        a.pos + (a.rate == 0.0 ? 0.0 : (a.rate > 0 ? 1.0 : -1.0) * a.rate * a.rate / (2.0 * a.posAccel));
    a.demand = stopAt;
    a.settleTo = stopAt;
    if (a.rate != 0.0 || !a.phases.empty()) planPosition(a, stopAt, a.posRate, a.posAccel);
  }
  a.mode = m;
  return "";
}

std::string SimTable::runDemand(const tb::AcutrolCommand& c) {
  const auto& cfg = opt_.cfg;
  if (c.path.size() < 2) throw Refusal{-113, "incomplete header in \"" + c.text + "\""};
  const std::size_t k = argAxis(c, 0);
  if (c.args.size() < 2) throw Refusal{-109, "missing parameter: the value in \"" + c.text + "\""};
  const double v = number(c.args[1], c.path[1]) * kDeg;
  Axis& a = axes_[k];
  requireClosed(k);
  if (refuseNext_) {
    refuseNext_ = false;
    ++refused_;
    throw Refusal{-200, "execution error: the demand \"" + c.text + "\" was refused (injected fault)"};
  }
  const auto& ac = cfg.axes[k];
  if (c.path[1] == "rate") {
    if (a.mode != tb::AxisMode::Rate)
      throw Refusal{-221, "settings conflict: " + cfg.axisLabel(k) + " is not in rate mode"};
    if (std::abs(v) > a.rateRate * (1 + 1e-9))
      throw Refusal{-222, "data out of range: " + g(v / kDeg) + " deg/s beyond the rate limit " + g(a.rateRate / kDeg) +
                              " deg/s"};
    if (v == 0.0 && a.rate != 0.0) noteStop("rate demand 0");
    planRate(a, v, a.rateAccel);
    return "";
  }
  if (a.mode != tb::AxisMode::Position)
    throw Refusal{-221, "settings conflict: " + cfg.axisLabel(k) + " is not in position mode"};
  double goal = v;
  if (c.path[1] == "delta") {
    if (std::abs(v) > 180.0 * kDeg) throw Refusal{-222, "data out of range: a relative move is at most 180 deg"};
    goal = a.demand + v;
  }
  if (goal < ac.posMin - 1e-12 || goal > ac.posMax + 1e-12)
    throw Refusal{-222, "data out of range: " + g(goal / kDeg) + " deg outside the position limits [" +
                            g(ac.posMin / kDeg) + ", " + g(ac.posMax / kDeg) + "] deg"};
  startMove(k, goal);
  return "";
}

std::string SimTable::runLimit(const tb::AcutrolCommand& c) {
  const auto& cfg = opt_.cfg;
  if (c.path.size() < 2) throw Refusal{-113, "incomplete header in \"" + c.text + "\""};
  if (c.path[1] == "absolute") {
    const std::size_t k = argAxis(c, 0);
    const auto& ac = cfg.axes[k];
    return tb::acutrolNumber(ac.maxRate / kDeg) + "," + tb::acutrolNumber(ac.maxAccel / kDeg) + "," +
           tb::acutrolNumber(10000.0) + "," + tb::acutrolNumber(ac.posMin / kDeg) + "," +
           tb::acutrolNumber(ac.posMax / kDeg) + "," + tb::acutrolNumber(1.1 * ac.maxRate / kDeg);
  }
  if (c.args.size() < 2) throw Refusal{-109, "missing parameter in \"" + c.text + "\" (mode, axis[, value])"};
  const std::string m = lower(c.args[0]);
  const bool pos = !m.empty() && std::string("position").rfind(m, 0) == 0;
  if (!pos && !(!m.empty() && std::string("rate").rfind(m, 0) == 0))
    throw Refusal{-224, "illegal parameter value \"" + c.args[0].substr(0, 20) + "\" (pos or rate)"};
  const std::size_t k = argAxis(c, 1);
  Axis& a = axes_[k];
  const bool rate = c.path[1] == "rate";
  double& lim = rate ? (pos ? a.posRate : a.rateRate) : (pos ? a.posAccel : a.rateAccel);
  if (c.query) return tb::acutrolNumber(lim / kDeg);
  if (c.args.size() < 3) throw Refusal{-109, "missing parameter: the value in \"" + c.text + "\""};
  const double v = number(c.args[2], "a limit") * kDeg;
  const double absl = rate ? cfg.axes[k].maxRate : cfg.axes[k].maxAccel;
  if (!(v > 0) || v > absl * (1 + 1e-9))
    throw Refusal{-222, "data out of range: " + g(v / kDeg) + " beyond the absolute limit " + g(absl / kDeg)};
  lim = v;
  return "";
}

std::string SimTable::runInterlock(const tb::AcutrolCommand& c) {
  const auto& cfg = opt_.cfg;
  const std::size_t k = argAxis(c, 0);
  Axis& a = axes_[k];
  if (c.path.size() == 1) {
    if (!c.query) throw Refusal{-113, "incomplete header in \"" + c.text + "\""};
    return interlockWord(a.interlock);
  }
  if (c.path[1] == "close") {
    if (a.interlock == tb::Interlock::Fault)
      throw Refusal{-221, "settings conflict: the interlock of " + cfg.axisLabel(k) + " faulted: reset it first"};
    a.interlock = tb::Interlock::Closed;
    armed_ = true;
    return "";
  }
  if (c.path[1] == "open") {
    if (!atRest()) noteStop("interlock opened by command");
    planStop(a, opt_.abortDecel);
    a.mode = tb::AxisMode::Off;
    a.interlock = tb::Interlock::Open;
    return "";
  }
  if (a.interlock == tb::Interlock::Fault) a.interlock = tb::Interlock::Open;  // reset
  return "";
}

std::string SimTable::run(const tb::AcutrolCommand& c) {
  const std::string& root = c.path[0];
  // Only these answer: a '?' on anything else is refused before it does anything.
  const bool answers = root == "*idn" || root == "*stb" || root == "read" || root == "limit" || root == "utility" ||
                       ((root == "mode" || root == "interlock") && c.path.size() == 1);
  if (c.query && !answers) throw Refusal{-113, "\"" + c.text + "\" is not a query"};
  if (root == "*idn") {
    return "StarCal,simulated table (ACUTROL-style),SIM" + std::to_string(axes_.size()) + ",1.0";
  }
  if (root == "*stb") {
    int st = 0;
    for (const Axis& a : axes_)
      if (a.interlock == tb::Interlock::Fault) st |= 1 | 64;
    if (lockout_) st |= 4;
    return std::to_string(st);
  }
  if (root == "*rst" || root == "*cls") return "";
  if (root == "mode") return runMode(c);
  if (root == "demand") return runDemand(c);
  if (root == "read") {
    if (c.path.size() < 2) throw Refusal{-113, "incomplete header in \"" + c.text + "\""};
    const std::size_t k = argAxis(c, 0);
    if (c.path[1] == "position") return tb::acutrolNumber(reading(k) / kDeg);
    if (c.path[1] == "rate") return tb::acutrolNumber((axes_[k].rate + opt_.readNoise / 0.05 * rng_.normal()) / kDeg);
    double a = 0.0;
    if (!axes_[k].phases.empty()) a = axes_[k].phases.front().accel;
    return tb::acutrolNumber(a / kDeg);
  }
  if (root == "limit") return runLimit(c);
  if (root == "interlock") return runInterlock(c);
  if (root == "utility") {
    if (c.path.size() < 2) throw Refusal{-113, "incomplete header in \"" + c.text + "\""};
    if (c.query) return lockout_ ? "On" : "Off";
    if (c.args.empty()) throw Refusal{-109, "missing parameter: on or off"};
    const std::string v = lower(c.args[0]);
    if (v != "on" && v != "off") throw Refusal{-224, "illegal parameter value (on or off)"};
    lockout_ = v == "on";
    return "";
  }
  throw Refusal{-113, "undefined header in \"" + c.text + "\""};
}

std::string SimTable::command(const std::string& line, std::int64_t wall_ns) {
  wall_ = wall_ns;
  lastCommand_ = wall_ns;
  ++commands_;
  const tb::AcutrolLine L = tb::parseAcutrolLine(line);
  std::string answers;
  bool any = false;
  for (const tb::AcutrolCommand& c : L.commands) {
    try {
      const std::string a = run(c);
      if (c.query) {
        answers += (any ? ";" : "") + a;
        any = true;
      }
    } catch (const Refusal& r) {
      ++refused_;
      log_.push_back("refused \"" + c.text + "\": " + r.text);
      return tb::acutrolError(r.code, r.text);
    }
  }
  if (L.error) {
    ++refused_;
    return tb::acutrolError(L.error->code, L.error->text);
  }
  return any ? answers : "OK";
}

json SimTable::report() const {
  json fin = json::array();
  for (std::size_t k = 0; k < axes_.size(); ++k)
    fin.push_back({{"axis", opt_.cfg.axes[k].channel},
                   {"position_deg", axes_[k].pos / kDeg},
                   {"rate_deg_s", axes_[k].rate / kDeg},
                   {"mode", modeWord(axes_[k].mode)},
                   {"interlock", interlockWord(axes_[k].interlock)}});
  return {{"axes", axes_.size()}, {"config", opt_.cfg.toJson()}, {"commands", commands_},
          {"refused", refused_},  {"moves", moveLog_},           {"faults", faultLog_},
          {"stops", stopLog_},    {"rests", restLog_},           {"watchdog_trips", watchdogTrips_},
          {"time_s", t_},         {"at_rest", atRest()},         {"final", fin}};
}

}  // namespace starcal::live
