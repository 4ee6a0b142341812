// SPDX-License-Identifier: GPL-3.0-or-later
#include "table/plan_executor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "error.h"
#include "units.h"

namespace starcal::table {

using nlohmann::json;
using units::kArcsec;
using units::kDeg;

namespace {
std::string g(double v, const char* f = "%.6g") {
  char b[40];
  std::snprintf(b, sizeof b, f, v);
  return b;
}
json vec(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }
}  // namespace

const char* executorStateName(PlanExecutor::State s) {
  using S = PlanExecutor::State;
  switch (s) {
    case S::Preparing: return "preparing";
    case S::WaitingForData: return "waiting for data";
    case S::Running: return "running";
    case S::Done: return "done";
    case S::Stopping: return "stopping";
    case S::Stopped: return "stopped";
  }
  return "?";
}

PlanExecutor::PlanExecutor(TableProgram program, ExecutorOptions opt) : prog_(std::move(program)), opt_(opt) {}

double PlanExecutor::window(const TableSession& s) const {
  return opt_.positionWindow > 0 ? opt_.positionWindow : std::max(3.0 * s.config().accuracy, 2e-4 * kDeg);
}

std::vector<double> PlanExecutor::angles() const {
  // The program's end; steps appended later end where their last move does.
  std::vector<double> a = prog_.finalAngles;
  for (const TableStep& st : prog_.steps)
    if (st.kind == TableStep::Kind::Move && st.axis < a.size()) a[st.axis] = st.target;
  return a;
}

std::vector<json> PlanExecutor::takeEvents() {
  std::vector<json> v;
  v.swap(events_);
  return v;
}

void PlanExecutor::append(std::vector<TableStep> steps) {
  if (state_ != State::Done) throw InputError("table: a maneuver can be added only when the plan is done");
  for (auto& s : steps) prog_.steps.push_back(std::move(s));
  state_ = State::Running;
  phase_ = 0;
  emit({{"event", "appended"}, {"steps", steps.size()}});
}

void PlanExecutor::fault(TableSession& s, const std::string& why, double dataTime, std::int64_t now_ns) {
  if (stopped()) return;
  emit({{"event", "fault"}, {"text", why}, {"host_ns", now_ns}, {"data_time_s", dataTime}});
  stop(s, why, false, dataTime, now_ns);
}

void PlanExecutor::stop(TableSession& s, const std::string& cause, bool byOperator, double dataTime,
                        std::int64_t now_ns) {
  if (stopped()) return;
  cause_ = cause;
  byOperator_ = byOperator;
  stopNs_ = now_ns;
  stopData_ = dataTime;
  const bool up = s.linkUp();
  s.emergencyStop(now_ns);
  stopSent_ = up;
  emit({{"event", "stop"},
        {"cause", cause},
        {"by", byOperator ? "operator" : "fault"},
        {"sent", up},
        {"step", cur_},
        {"host_ns", now_ns},
        {"data_time_s", dataTime}});
  state_ = State::Stopping;
}

void PlanExecutor::onSessionEvent(const SessionEvent& e, TableSession& s, double dataTime, std::int64_t now_ns) {
  using K = SessionEvent::Kind;
  switch (e.kind) {
    case K::Reply:
      if (state_ == State::Preparing && pendingReplies_ > 0 &&
          (e.request.kind == TableRequest::Kind::Identify || e.request.kind == TableRequest::Kind::QueryLimits ||
           e.request.kind == TableRequest::Kind::Lockout))
        --pendingReplies_;
      if (e.request.kind == TableRequest::Kind::Identify)
        emit({{"event", "identified"}, {"identity", s.identity()}, {"driver", s.codec().name()}});
      return;
    case K::Refused:
      if (stopped()) {
        emit({{"event", "refused_while_stopping"}, {"text", e.text}});
        return;
      }
      return fault(s, "the table refused a command: " + e.text, dataTime, now_ns);
    case K::BadReply:
      if (stopped()) return;
      return fault(s, "the table's reply could not be read: " + e.text, dataTime, now_ns);
    case K::Timeout:
    case K::LinkLost:
      if (stopped()) {
        emit({{"event", "link_lost"}, {"text", e.text}, {"host_ns", now_ns}});
        return;
      }
      return fault(s, "table link lost: " + e.text, dataTime, now_ns);
  }
}

void PlanExecutor::prepare(TableSession& s, double dataTime, std::int64_t now_ns) {
  const TableConfig& cfg = s.config();
  switch (prepPhase_) {
    case 0: {
      TableRequest r;
      r.kind = TableRequest::Kind::Identify;
      s.submit(r);
      for (const auto& a : cfg.axes) {
        TableRequest q;
        q.kind = TableRequest::Kind::QueryLimits;
        q.axis = a.channel;
        s.submit(q);
      }
      TableRequest lo;
      lo.kind = TableRequest::Kind::Lockout;
      lo.value = 1.0;
      s.submit(lo);
      pendingReplies_ = 2 + cfg.axes.size();
      prepPhase_ = 1;
      prepStartNs_ = now_ns;
      return;
    }
    case 1: {
      if (pendingReplies_ > 0) return;
      // The scenario's table must lie within the controller's absolute limits.
      for (std::size_t i = 0; i < cfg.axes.size(); ++i) {
        const TableAxisConfig& a = cfg.axes[i];
        const auto lim = s.absoluteLimits(a.channel);
        if (!lim) return fault(s, "no absolute limits read for " + cfg.axisLabel(i), dataTime, now_ns);
        std::string why;
        if (lim->rate > 0 && a.maxRate > lim->rate * (1 + 1e-9))
          why = "rate " + g(a.maxRate / kDeg) + " deg/s beyond the controller's " + g(lim->rate / kDeg) + " deg/s";
        else if (lim->accel > 0 && a.maxAccel > lim->accel * (1 + 1e-9))
          why = "acceleration " + g(a.maxAccel / kDeg) + " deg/s^2 beyond the controller's " + g(lim->accel / kDeg) +
                " deg/s^2";
        else if (lim->posLo < lim->posHi && (a.posMin < lim->posLo - 1e-9 || a.posMax > lim->posHi + 1e-9))
          why = "position range [" + g(a.posMin / kDeg) + ", " + g(a.posMax / kDeg) + "] deg beyond the controller's [" +
                g(lim->posLo / kDeg) + ", " + g(lim->posHi / kDeg) + "] deg";
        if (!why.empty())
          return fault(s, "the scenario's table limits of " + cfg.axisLabel(i) + " exceed the controller's: " + why,
                       dataTime, now_ns);
      }
      emit({{"event", "limits_checked"}});
      prepPhase_ = 2;
      prepStartNs_ = now_ns;
      return;
    }
    case 2:
    case 3: {
      const auto& rd = s.latest();
      if (!rd || rd->host_ns <= prepStartNs_) {
        if (now_ns - prepStartNs_ > 5'000'000'000LL) return fault(s, "no reading of the table", dataTime, now_ns);
        return;
      }
      bool allClosed = true;
      for (std::size_t i = 0; i < rd->axes.size() && i < cfg.axes.size(); ++i)
        if (rd->axes[i].interlock != Interlock::Closed) {
          allClosed = false;
          if (prepPhase_ == 2 && !opt_.closeInterlock)
            return fault(s,
                         "the interlock of " + cfg.axisLabel(i) + " is " + interlockName(rd->axes[i].interlock) +
                             ": close it before running the plan (or let the driver close it: --close-interlock)",
                         dataTime, now_ns);
          if (prepPhase_ == 2) {
            if (rd->axes[i].interlock != Interlock::Open) {
              TableRequest r;
              r.kind = TableRequest::Kind::InterlockReset;
              r.axis = cfg.axes[i].channel;
              s.submit(r);
            }
            TableRequest c;
            c.kind = TableRequest::Kind::InterlockClose;
            c.axis = cfg.axes[i].channel;
            s.submit(c);
            emit({{"event", "interlock_close"}, {"axis", cfg.axes[i].channel}});
          }
        }
      if (allClosed) {
        emit({{"event", "prepared"}, {"host_ns", now_ns}});
        state_ = State::WaitingForData;
        return;
      }
      if (prepPhase_ == 2) {
        prepPhase_ = 3;
        prepStartNs_ = now_ns;
      } else if (now_ns - prepStartNs_ > 5'000'000'000LL) {
        return fault(s, "the interlocks did not close", dataTime, now_ns);
      }
      return;
    }
  }
}

void PlanExecutor::startStep(TableSession& s, double dataTime, std::int64_t now_ns) {
  const TableStep& st = prog_.steps[cur_];
  const TableConfig& cfg = s.config();
  stepStartData_ = dataTime;
  stepStartHost_ = now_ns;
  settledSince_ = -1.0;
  maxOvershoot_ = 0.0;
  maxHoldDev_ = 0.0;
  json e = {{"event", "step_start"},  {"step", cur_},       {"segment", st.segment},
            {"label", st.label},      {"host_ns", now_ns},  {"data_time_s", dataTime},
            {"planned_s", st.plannedDuration}};
  if (st.kind == TableStep::Kind::Move) {
    const TableAxisConfig& a = cfg.axes[st.axis];
    TableRequest l;
    l.kind = TableRequest::Kind::SetLimits;
    l.axis = a.channel;
    l.mode = AxisMode::Position;
    l.value = st.rate;
    l.value2 = st.accel;
    s.submit(l);
    TableRequest m;
    m.kind = TableRequest::Kind::SetMode;
    m.axis = a.channel;
    m.mode = AxisMode::Position;
    s.submit(m);
    TableRequest d;
    d.kind = TableRequest::Kind::DemandPosition;
    d.axis = a.channel;
    d.value = st.target;
    s.submit(d);
    e["kind"] = "move";
    e["axis"] = st.axis;
    e["channel"] = a.channel;
    e["target_deg"] = st.target / kDeg;
    e["delta_deg"] = st.delta / kDeg;
    e["rate_deg_s"] = st.rate / kDeg;
    e["accel_deg_s2"] = st.accel / kDeg;
    e["body_axis"] = vec(st.bodyAxis);
    e["body_angle_deg"] = st.bodyAngle / kDeg;
    e["expected_s"] = st.expectedDuration + cfg.settle;
    phase_ = 1;
  } else {
    holdPos_.clear();
    if (const auto& rd = s.latest())
      for (const AxisReading& a : rd->axes) holdPos_.push_back(a.position);
    e["kind"] = "hold";
    e["duration_s"] = st.duration;
    phase_ = 3;
  }
  emit(std::move(e));
}

void PlanExecutor::endStep(double dataTime, std::int64_t now_ns) {
  const TableStep& st = prog_.steps[cur_];
  json e = {{"event", "step_end"},    {"step", cur_},          {"segment", st.segment},
            {"host_ns", now_ns},      {"data_time_s", dataTime}, {"taken_s", dataTime - stepStartData_}};
  if (st.kind == TableStep::Kind::Move)
    e["overshoot_deg"] = maxOvershoot_ / kDeg;
  else
    e["max_deviation_arcsec"] = maxHoldDev_ / kArcsec;
  emit(std::move(e));
  ++cur_;
  phase_ = 0;
  if (cur_ >= prog_.steps.size()) {
    emit({{"event", "done"}, {"host_ns", now_ns}, {"data_time_s", dataTime}});
    state_ = State::Done;
  }
}

void PlanExecutor::runStep(TableSession& s, double dataTime, std::int64_t now_ns) {
  const TableConfig& cfg = s.config();
  const auto& rd = s.latest();
  // Watch every new reading.
  const bool fresh = rd && rd->host_ns != lastReadingNs_;
  if (fresh) {
    lastReadingNs_ = rd->host_ns;
    for (std::size_t i = 0; i < rd->axes.size() && i < cfg.axes.size(); ++i) {
      if (rd->axes[i].interlock != Interlock::Closed)
        return fault(s,
                     "the interlock of " + cfg.axisLabel(i) + " is " + interlockName(rd->axes[i].interlock) +
                         " (it was closed)",
                     dataTime, now_ns);
      const TableAxisConfig& a = cfg.axes[i];
      const double p = rd->axes[i].position, w = window(s);
      if (!(p >= a.posMin - w && p <= a.posMax + w))
        return fault(s,
                     cfg.axisLabel(i) + " reads " + g(p / kDeg) + " deg, outside its range [" + g(a.posMin / kDeg) +
                         ", " + g(a.posMax / kDeg) + "] deg",
                     dataTime, now_ns);
    }
    if (rd->fault)
      return fault(s, "the controller reports a fault (status byte " + std::to_string(rd->status) + ")", dataTime,
                   now_ns);
  }
  for (int guard = 0; guard < 4 && state_ == State::Running; ++guard) {
    if (phase_ == 0) {
      startStep(s, dataTime, now_ns);
      if (prog_.steps[cur_].kind == TableStep::Kind::Move) return;  // wait for readings of the move
    }
    const TableStep& st = prog_.steps[cur_];
    if (phase_ == 1 || phase_ == 2) {
      if (dataTime - stepStartData_ > st.expectedDuration + cfg.settle + opt_.settleTimeout)
        return fault(s,
                     cfg.axisLabel(st.axis) + " did not settle at " + g(st.target / kDeg) + " deg within " +
                         g(st.expectedDuration + cfg.settle + opt_.settleTimeout, "%.1f") + " s",
                     dataTime, now_ns);
      if (!fresh || !rd || st.axis >= rd->axes.size()) return;
      // Only readings after the demand went out count.
      if (rd->host_ns <= stepStartHost_ || s.busy()) return;
      const double dev = rd->axes[st.axis].position - st.target;
      const double past = st.delta >= 0 ? dev : -dev;
      maxOvershoot_ = std::max(maxOvershoot_, past);
      const bool inWindow = std::abs(dev) <= window(s) && !rd->moving(opt_.restRate);
      if (phase_ == 1) {
        if (!inWindow) return;
        phase_ = 2;
        settledSince_ = dataTime;
      } else if (!inWindow) {
        phase_ = 1;
        return;
      }
      if (dataTime - settledSince_ < cfg.settle) return;
      endStep(dataTime, now_ns);
      continue;
    }
    if (phase_ == 3) {
      if (fresh && rd)
        for (std::size_t i = 0; i < rd->axes.size() && i < holdPos_.size(); ++i)
          maxHoldDev_ = std::max(maxHoldDev_, std::abs(rd->axes[i].position - holdPos_[i]));
      if (dataTime - stepStartData_ < st.duration) return;
      endStep(dataTime, now_ns);
      continue;
    }
    return;
  }
}

void PlanExecutor::step(TableSession& s, double dataTime, std::int64_t now_ns) {
  switch (state_) {
    case State::Preparing: prepare(s, dataTime, now_ns); return;
    case State::WaitingForData: {
      if (!(dataTime > 0.0)) return;
      const auto& rd = s.latest();
      if (!rd) return;
      if (!homeInserted_) {
        homeInserted_ = true;
        // Home first: every axis that is not at 0, outermost first.
        std::vector<TableStep> home;
        const TableConfig& cfg = s.config();
        for (std::size_t i = 0; i < cfg.axes.size() && i < rd->axes.size(); ++i) {
          const double p = rd->axes[i].position;
          if (std::abs(p) <= window(s)) continue;
          TableStep h;
          h.kind = TableStep::Kind::Move;
          h.axis = i;
          h.target = 0.0;
          h.delta = -p;
          h.rate = std::min(opt_.homeRate, cfg.axes[i].maxRate);
          h.accel = cfg.axes[i].maxAccel;
          h.label = "home " + cfg.axisLabel(i);
          h.bodyAxis = cfg.bodyAxis(i, std::vector<double>(cfg.axes.size(), 0.0));
          h.bodyAngle = -p;
          h.expectedDuration = moveDuration(p, h.rate, h.accel);
          home.push_back(h);
        }
        prog_.steps.insert(prog_.steps.begin(), home.begin(), home.end());
        emit({{"event", "plan_start"},
              {"steps", prog_.steps.size()},
              {"home_moves", home.size()},
              {"host_ns", now_ns},
              {"data_time_s", dataTime}});
      }
      state_ = State::Running;
      if (prog_.steps.empty()) {
        emit({{"event", "done"}, {"host_ns", now_ns}, {"data_time_s", dataTime}});
        state_ = State::Done;
        return;
      }
      runStep(s, dataTime, now_ns);
      return;
    }
    case State::Running: runStep(s, dataTime, now_ns); return;
    case State::Done: {
      // The table holds the last position; a fault of an interlock is still one.
      const auto& rd = s.latest();
      if (rd && rd->host_ns != lastReadingNs_) {
        lastReadingNs_ = rd->host_ns;
        for (std::size_t i = 0; i < rd->axes.size(); ++i)
          if (rd->axes[i].interlock == Interlock::Fault)
            return fault(s, "the interlock of " + s.config().axisLabel(i) + " faulted after the plan", dataTime,
                         now_ns);
      }
      return;
    }
    case State::Stopping: {
      if (!stopSent_ && s.linkUp()) {
        s.emergencyStop(now_ns);
        stopSent_ = true;
        emit({{"event", "stop_resent"}, {"host_ns", now_ns}});
      }
      const auto& rd = s.latest();
      if (stopSent_ && rd && rd->host_ns > stopNs_ && !rd->moving(opt_.restRate)) {
        emit({{"event", "stopped"},
              {"host_ns", rd->host_ns},
              {"after_ms", static_cast<double>(rd->host_ns - stopNs_) * 1e-6},
              {"data_time_s", dataTime}});
        state_ = State::Stopped;
        return;
      }
      if (now_ns - stopNs_ > opt_.stopConfirmTimeoutNs) {
        emit({{"event", "stop_unconfirmed"},
              {"text", s.linkUp() ? "no reading at rest after the stop"
                                  : "the table link is down: the stop could not be confirmed (the table's own "
                                    "watchdog has to stop it)"},
              {"host_ns", now_ns},
              {"data_time_s", dataTime}});
        state_ = State::Stopped;
      }
      return;
    }
    case State::Stopped: return;
  }
}

std::string PlanExecutor::describe() const {
  switch (state_) {
    case State::Preparing: return "preparing the table";
    case State::WaitingForData: return "waiting for the device's data";
    case State::Running: {
      if (cur_ >= prog_.steps.size()) return "running";
      const TableStep& st = prog_.steps[cur_];
      std::string s = "step " + std::to_string(cur_ + 1) + " of " + std::to_string(prog_.steps.size()) + ": ";
      if (st.kind == TableStep::Kind::Hold) return s + st.label + ", hold " + g(st.duration, "%.0f") + " s";
      return s + st.label + ", move to " + g(st.target / kDeg, "%.3f") + " deg at " + g(st.rate / kDeg, "%.3g") +
             " deg/s";
    }
    case State::Done: return "plan done: the table holds its last position";
    case State::Stopping: return "stopping: " + cause_;
    case State::Stopped: return "stopped: " + cause_;
  }
  return "";
}

}  // namespace starcal::table
