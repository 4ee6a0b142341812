// SPDX-License-Identifier: GPL-3.0-or-later
#include "table/table_track.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "table/table_record.h"
#include "units.h"

namespace starcal::table {

using nlohmann::json;
using units::kArcsec;
using units::kDeg;

namespace {

std::string fmt(const char* f, double a) {
  char b[64];
  std::snprintf(b, sizeof b, f, a);
  return b;
}

double num(const json& e, const char* k, double d = 0.0) {
  return e.contains(k) && e[k].is_number() ? e[k].get<double>() : d;
}
std::string str(const json& e, const char* k) { return e.contains(k) && e[k].is_string() ? e[k].get<std::string>() : ""; }

live::StatusEvent msg(double t, live::StatusEvent::Severity s, const char* code, std::string text) {
  live::StatusEvent e;
  e.t = t;
  e.severity = s;
  e.code = code;
  e.text = std::move(text);
  return e;
}

/// The largest 1-sigma of the filter's attitude error phi, rad.
double phiSigma(const live::EngineFeeder& f) {
  const Estimate est = f.engine().estimate();
  return std::max({est.sigma[kPhi], est.sigma[kPhi + 1], est.sigma[kPhi + 2]});
}

}  // namespace

TableTrack::TableTrack(TableConfig cfg) : cfg_(std::move(cfg)) {}

void TableTrack::apply(const std::uint8_t* p, std::size_t n, std::int64_t rx_ns, const live::EngineFeeder& f,
                       double dataTime, live::MessageLog* log) {
  ++records_;
  TableRecord r;
  std::string why;
  if (!decodeTableRecord(p, n, rx_ns, r, why)) {
    if (++rejected_ <= 10 && log)
      log->add(msg(dataTime, live::StatusEvent::Severity::Warning, "table_record_rejected", "table record: " + why));
    return;
  }
  switch (r.type) {
    case TableRecordType::Reading: {
      ++readings_;
      if (r.reading.axes.size() != cfg_.axes.size()) {
        if (++rejected_ <= 10 && log)
          log->add(msg(dataTime, live::StatusEvent::Severity::Warning, "table_record_rejected",
                       "table reading with " + std::to_string(r.reading.axes.size()) + " axes, the table has " +
                           std::to_string(cfg_.axes.size())));
        return;
      }
      if (lastReadingData_ >= 0 && dataTime > lastReadingData_) {
        // Data time between readings: how fast the rig's clock runs against the polls.
        const double d = dataTime - lastReadingData_;
        dataPerReading_ = dataGaps_ == 0 ? d : 0.9 * dataPerReading_ + 0.1 * d;
        ++dataGaps_;
      }
      lastReadingData_ = dataTime;
      if (running_ && start_.value("kind", "") == "hold" && startReading_)
        for (std::size_t i = 0; i < r.reading.axes.size() && i < startReading_->axes.size(); ++i)
          holdDev_ = std::max(holdDev_, std::abs(r.reading.axes[i].position - startReading_->axes[i].position));
      latest_ = r.reading;
      return;
    }
    case TableRecordType::Command: ++commands_; return;
    case TableRecordType::Event: ++events_; onEvent(r.event, f, dataTime, log); return;
  }
}

void TableTrack::onEvent(const json& e, const live::EngineFeeder& f, double dataTime, live::MessageLog* log) {
  using Sev = live::StatusEvent::Severity;
  const std::string ev = str(e, "event");
  auto say = [&](Sev s, const char* code, const std::string& text) {
    if (log) log->add(msg(dataTime, s, code, text));
  };
  if (ev == "identified") {
    identity_ = str(e, "identity").substr(0, 200);
    driver_ = str(e, "driver").substr(0, 40);
    say(Sev::Info, "table_identified", "table: " + identity_ + " (driver " + driver_ + ")");
  } else if (ev == "plan_start") {
    started_ = true;
    say(Sev::Info, "table_plan_start",
        "table: running the plan, " + std::to_string(static_cast<long long>(num(e, "steps"))) + " steps");
  } else if (ev == "step_start") {
    running_ = static_cast<std::size_t>(std::max(0.0, num(e, "step")));
    runningLabel_ = str(e, "label").substr(0, 120);
    start_ = e;
    startReading_ = latest_;
    startData_ = dataTime;
    holdDev_ = 0.0;
    startAttitude_.reset();
    if (f.aligned()) {
      startAttitude_ = f.engine().attitude();
      startSigma_ = phiSigma(f);
    }
  } else if (ev == "step_end") {
    if (!running_ || static_cast<std::size_t>(std::max(0.0, num(e, "step"))) != *running_) return;
    StepCheck c;
    c.step = *running_;
    c.segment = static_cast<int>(num(start_, "segment", -1));
    c.label = runningLabel_;
    c.move = start_.value("kind", "") == "move";
    c.plannedS = num(start_, "planned_s");
    c.takenS = dataTime - startData_;
    // The polls see the rig's clock in steps of dataPerReading_: a step ends up to a few of them late.
    const double slack = 1.0 + 3.0 * dataPerReading_;
    if (c.move) {
      const std::size_t ax = static_cast<std::size_t>(std::max(0.0, num(start_, "axis")));
      c.channel = static_cast<int>(num(start_, "channel"));
      c.axis = cfg_.axisLabel(ax);
      c.plannedDeg = num(start_, "delta_deg");
      c.expectedS = num(start_, "expected_s");
      c.overshootDeg = num(e, "overshoot_deg");
      const double acc = cfg_.accuracy;
      if (startReading_ && latest_ && ax < latest_->axes.size() && ax < startReading_->axes.size()) {
        c.tableDeg = (latest_->axes[ax].position - startReading_->axes[ax].position) / kDeg;
        c.tableErrorArcsec = (c.tableDeg - c.plannedDeg) * kDeg / kArcsec;
        c.tableOk = std::abs(c.tableErrorArcsec) * kArcsec <= acc;
      } else {
        c.tableOk = false;
      }
      Vec3 b = Vec3::Zero();
      if (start_.contains("body_axis") && start_["body_axis"].is_array() && start_["body_axis"].size() == 3)
        for (int k = 0; k < 3; ++k) b[k] = start_["body_axis"][static_cast<std::size_t>(k)].is_number()
                                               ? start_["body_axis"][static_cast<std::size_t>(k)].get<double>()
                                               : 0.0;
      const double bodyDeg = num(start_, "body_angle_deg");
      const double sense = (bodyDeg * c.plannedDeg < 0) ? -1.0 : 1.0;  // body angle to table sense
      if (startAttitude_ && f.aligned() && b.norm() > 0.5) {
        b.normalize();
        const Vec3 rv = dcmToRotvec(startAttitude_->transpose() * f.engine().attitude());
        const double along = rv.dot(b);
        c.filterDeg = sense * along / kDeg;
        c.filterMinusTableArcsec = (*c.filterDeg - c.tableDeg) * kDeg / kArcsec;
        c.filterOffAxisArcsec = (rv - along * b).norm() / kArcsec;
        const double sig = std::hypot(startSigma_, phiSigma(f));
        c.filterToleranceArcsec = (3.0 * sig + std::sqrt(2.0) * acc) / kArcsec;
        c.filterOk = std::abs(c.filterMinusTableArcsec) <= c.filterToleranceArcsec &&
                     c.filterOffAxisArcsec <= c.filterToleranceArcsec;
      }
      c.timingOk = c.takenS <= c.expectedS + slack;
      c.ok = c.tableOk && c.filterOk;
      c.text = "table step " + std::to_string(c.step + 1) + " (" + c.label + "): " + c.axis + " turned " +
               fmt("%.5f", c.tableDeg) + " deg for " + fmt("%.5f", c.plannedDeg) + " planned (" +
               fmt("%+.2f", c.tableErrorArcsec) + "\", accuracy " + fmt("%.2f", acc / kArcsec) + "\")";
      if (c.filterDeg)
        c.text += "; filter " + fmt("%.5f", *c.filterDeg) + " deg (" + fmt("%+.2f", c.filterMinusTableArcsec) +
                  "\" from the table, off-axis " + fmt("%.2f", c.filterOffAxisArcsec) + "\", tolerance " +
                  fmt("%.2f", c.filterToleranceArcsec) + "\")";
      else
        c.text += "; filter not aligned";
      c.text += "; " + fmt("%.1f", c.takenS) + " s (profile and settle " + fmt("%.1f", c.expectedS) + " s)";
      if (c.overshootDeg > 10.0 * acc / kDeg) c.text += "; overshot by " + fmt("%.3f", c.overshootDeg) + " deg";
      if (!c.tableOk) c.text += " - WARNING: the table did not turn the planned angle";
      if (!c.filterOk) c.text += " - WARNING: the filter's turn disagrees with the table's";
      if (!c.timingOk) c.text += " - took longer than expected";
    } else {
      c.expectedS = num(start_, "duration_s");
      c.holdDeviationArcsec = holdDev_ / kArcsec;
      c.ok = holdDev_ <= 3.0 * cfg_.accuracy;
      c.timingOk = c.takenS <= c.expectedS + slack;
      c.text = "table step " + std::to_string(c.step + 1) + " (" + c.label + "): held " + fmt("%.1f", c.takenS) +
               " s of " + fmt("%.1f", c.expectedS) + " s, largest movement " + fmt("%.2f", c.holdDeviationArcsec) +
               "\"";
      if (!c.ok) c.text += " - WARNING: the table moved during the hold";
    }
    say(c.ok ? Sev::Info : Sev::Warning, "table_step", c.text);
    checks_.push_back(std::move(c));
    running_.reset();
    runningLabel_.clear();
  } else if (ev == "done") {
    done_ = true;
    running_.reset();
    say(Sev::Info, "table_done", "table: plan done, the table holds its last position");
  } else if (ev == "appended") {
    done_ = false;
  } else if (ev == "fault") {
    faults_.push_back(str(e, "text").substr(0, 400));
    say(Sev::Error, "table_fault", "table fault: " + faults_.back());
  } else if (ev == "stop") {
    stopCause_ = str(e, "cause").substr(0, 400);
    if (stopCause_.empty()) stopCause_ = "stopped";
    byOperator_ = str(e, "by") == "operator";
    say(Sev::Warning, "table_stop", "table: stop commanded (rate zero on every axis): " + stopCause_);
  } else if (ev == "stopped") {
    stoppedAfterMs_ = num(e, "after_ms");
    say(Sev::Info, "table_stopped", "table: every axis at rate zero " + fmt("%.0f", *stoppedAfterMs_) + " ms after the stop");
  } else if (ev == "stop_unconfirmed") {
    stopUnconfirmed_ = true;
    say(Sev::Error, "table_stop_unconfirmed", "table: " + str(e, "text").substr(0, 300));
  }
}

json TableTrack::toJson() const {
  if (!active()) return nullptr;
  json steps = json::array();
  std::size_t ok = 0;
  for (const StepCheck& c : checks_) {
    ok += c.ok;
    json j = {{"step", c.step + 1},
              {"segment", c.segment >= 0 ? json(c.segment) : json(nullptr)},
              {"label", c.label},
              {"kind", c.move ? "move" : "hold"},
              {"ok", c.ok},
              {"planned_s", c.plannedS},
              {"expected_s", c.expectedS},
              {"taken_s", c.takenS},
              {"timing_ok", c.timingOk},
              {"text", c.text}};
    if (c.move) {
      j["axis"] = c.axis;
      j["channel"] = c.channel;
      j["planned_deg"] = c.plannedDeg;
      j["table_deg"] = c.tableDeg;
      j["table_error_arcsec"] = c.tableErrorArcsec;
      j["table_ok"] = c.tableOk;
      j["filter_deg"] = c.filterDeg ? json(*c.filterDeg) : json(nullptr);
      j["filter_minus_table_arcsec"] = c.filterDeg ? json(c.filterMinusTableArcsec) : json(nullptr);
      j["filter_off_axis_arcsec"] = c.filterDeg ? json(c.filterOffAxisArcsec) : json(nullptr);
      j["filter_tolerance_arcsec"] = c.filterDeg ? json(c.filterToleranceArcsec) : json(nullptr);
      j["filter_ok"] = c.filterOk;
      j["overshoot_deg"] = c.overshootDeg;
    } else {
      j["hold_deviation_arcsec"] = c.holdDeviationArcsec;
    }
    steps.push_back(j);
  }
  json last = nullptr;
  if (latest_) {
    last = json::array();
    for (const AxisReading& a : latest_->axes)
      last.push_back({{"position_deg", a.position / kDeg},
                      {"rate_deg_s", a.rate / kDeg},
                      {"interlock", interlockName(a.interlock)}});
  }
  return {{"identity", identity_},
          {"driver", driver_},
          {"config", cfg_.toJson()},
          {"records", records_},
          {"readings", readings_},
          {"commands", commands_},
          {"events", events_},
          {"rejected_records", rejected_},
          {"plan_started", started_},
          {"done", done_},
          {"steps", steps},
          {"steps_ok", ok},
          {"steps_failed", checks_.size() - ok},
          {"faults", faults_},
          {"stop", stopCause_.empty() ? json(nullptr)
                                      : json{{"cause", stopCause_},
                                             {"by", byOperator_ ? "operator" : "fault"},
                                             {"stopped_after_ms", stoppedAfterMs_ ? json(*stoppedAfterMs_) : json(nullptr)},
                                             {"unconfirmed", stopUnconfirmed_}}},
          {"last_reading", last}};
}

}  // namespace starcal::table
