// SPDX-License-Identifier: GPL-3.0-or-later
#include "table/table_session.h"

#include <cmath>
#include <cstdio>

#include "units.h"

namespace starcal::table {

using units::kDeg;

namespace {
std::string g(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}
}  // namespace

TableSession::TableSession(std::unique_ptr<TableCodec> codec, const TableConfig& cfg, SessionOptions opt)
    : codec_(std::move(codec)), cfg_(cfg), opt_(opt) {
  for (const auto& a : cfg_.axes) channels_.push_back(a.channel);
}

const char* sessionEventName(SessionEvent::Kind k) {
  using K = SessionEvent::Kind;
  switch (k) {
    case K::Reply: return "reply";
    case K::Refused: return "refused";
    case K::BadReply: return "bad reply";
    case K::Timeout: return "timeout";
    case K::LinkLost: return "link lost";
    case K::Fault: return "fault";
    case K::InterlockOpened: return "interlock opened";
    case K::Stopped: return "stopped";
    case K::Settled: return "settled";
    case K::SettleTimeout: return "settle timeout";
  }
  return "?";
}

void TableSession::submit(TableRequest r) {
  if (r.kind == TableRequest::Kind::Poll) r.axes = channels_;
  queue_.push_back(std::move(r));
}

namespace {
TableRequest request(TableRequest::Kind k, int axis, double v = 0.0, AxisMode m = AxisMode::Position, double v2 = 0.0) {
  TableRequest r;
  r.kind = k;
  r.axis = axis;
  r.value = v;
  r.value2 = v2;
  r.mode = m;
  return r;
}
}  // namespace

void TableSession::identify() { submit(request(TableRequest::Kind::Identify, 1)); }
void TableSession::setMode(int axis, AxisMode m) { submit(request(TableRequest::Kind::SetMode, axis, 0.0, m)); }
void TableSession::demandPosition(int axis, double rad) {
  submit(request(TableRequest::Kind::DemandPosition, axis, rad));
}
void TableSession::demandRelative(int axis, double rad) { submit(request(TableRequest::Kind::DemandDelta, axis, rad)); }
void TableSession::demandRate(int axis, double rad_s) { submit(request(TableRequest::Kind::DemandRate, axis, rad_s)); }
void TableSession::setLimits(int axis, AxisMode mode, double rate, double accel) {
  submit(request(TableRequest::Kind::SetLimits, axis, rate, mode, accel));
}

void TableSession::emergencyStop(std::int64_t now_ns) { stopNow(now_ns, "emergency stop"); }

void TableSession::stopNow(std::int64_t now_ns, const std::string& cause) {
  queue_.clear();
  endWait(SettleStatus::Failed, now_ns, "stopped: " + cause);
  if (!up_) return;  // nothing can be sent: the controller's watchdog stops the table
  for (int ch : channels_) send(request(TableRequest::Kind::Stop, ch), now_ns);
  ++stops_;
  events_.push_back({SessionEvent::Kind::Stopped, TableRequest{}, cause, now_ns});
}

void TableSession::fault(SessionEvent::Kind k, const TableRequest& r, const std::string& text, std::int64_t now_ns) {
  events_.push_back({k, r, text, now_ns});
  if (opt_.stopOnFault) stopNow(now_ns, text);
}

void TableSession::endWait(SettleStatus st, std::int64_t now_ns, const std::string& text) {
  if (settle_ != SettleStatus::Waiting) return;
  settle_ = st;
  if (st == SettleStatus::Settled) events_.push_back({SessionEvent::Kind::Settled, TableRequest{}, text, now_ns});
  if (st == SettleStatus::TimedOut)
    events_.push_back({SessionEvent::Kind::SettleTimeout, TableRequest{}, text, now_ns});
}

void TableSession::waitSettled(std::int64_t now_ns, std::int64_t timeout_ns, double tolerance) {
  settle_ = SettleStatus::Waiting;
  settleDeadline_ = now_ns + timeout_ns;
  settledSince_ = -1;
  settleTol_ = tolerance;
  if (!up_) endWait(SettleStatus::Failed, now_ns, "the table's link is down");
}

bool TableSession::motionPending() const {
  for (const TableRequest& r : queue_)
    if (r.kind != TableRequest::Kind::Poll) return true;
  for (const Pending& p : inFlight_)
    if (p.r.kind != TableRequest::Kind::Poll) return true;
  return false;
}

std::optional<double> TableSession::positionDemand(int channel) const {
  const auto it = posDemand_.find(channel);
  if (it == posDemand_.end()) return std::nullopt;
  return it->second;
}

std::string TableSession::guard(const TableRequest& r) const {
  using K = TableRequest::Kind;
  const TableAxisConfig* a = nullptr;
  std::size_t idx = 0;
  for (std::size_t i = 0; i < cfg_.axes.size(); ++i)
    if (cfg_.axes[i].channel == r.axis) {
      a = &cfg_.axes[i];
      idx = i;
    }
  const bool axisRequest = r.kind == K::SetLimits || r.kind == K::SetMode || r.kind == K::QueryMode ||
                           r.kind == K::DemandPosition || r.kind == K::DemandDelta || r.kind == K::DemandRate ||
                           r.kind == K::InterlockClose || r.kind == K::InterlockOpen || r.kind == K::InterlockReset ||
                           r.kind == K::QueryLimits;
  if (axisRequest && !a) return "axis " + std::to_string(r.axis) + " is not an axis of this table";
  const double eps = 1e-12;
  switch (r.kind) {
    case K::DemandPosition:
      if (!std::isfinite(r.value) || r.value < a->posMin - eps || r.value > a->posMax + eps)
        return "position " + g(r.value / kDeg) + " deg is outside the range [" + g(a->posMin / kDeg) + ", " +
               g(a->posMax / kDeg) + "] deg of " + cfg_.axisLabel(idx);
      break;
    case K::DemandDelta: {
      const auto d = posDemand_.find(r.axis);
      if (d == posDemand_.end() && (!latest_ || idx >= latest_->axes.size()))
        return "a relative move needs a position demand or a reading of the axis first";
      const double to = (d != posDemand_.end() ? d->second : latest_->axes[idx].position) + r.value;
      if (!std::isfinite(to) || to < a->posMin - eps || to > a->posMax + eps)
        return "a move by " + g(r.value / kDeg) + " deg would leave the range [" + g(a->posMin / kDeg) + ", " +
               g(a->posMax / kDeg) + "] deg of " + cfg_.axisLabel(idx);
      break;
    }
    case K::DemandRate:
      if (!std::isfinite(r.value) || std::abs(r.value) > a->maxRate * (1 + eps))
        return "rate " + g(r.value / kDeg) + " deg/s is beyond the limit " + g(a->maxRate / kDeg) + " deg/s of " +
               cfg_.axisLabel(idx);
      break;
    case K::SetLimits:
      if (!std::isfinite(r.value) || r.value <= 0 || r.value > a->maxRate * (1 + eps))
        return "rate limit " + g(r.value / kDeg) + " deg/s is beyond the table's " + g(a->maxRate / kDeg) +
               " deg/s of " + cfg_.axisLabel(idx);
      if (!std::isfinite(r.value2) || r.value2 <= 0 || r.value2 > a->maxAccel * (1 + eps))
        return "acceleration limit " + g(r.value2 / kDeg) + " deg/s^2 is beyond the table's " + g(a->maxAccel / kDeg) +
               " deg/s^2 of " + cfg_.axisLabel(idx);
      break;
    default: break;
  }
  return "";
}

void TableSession::send(const TableRequest& r, std::int64_t now_ns) {
  const std::string why = guard(r);
  if (!why.empty()) {
    fault(SessionEvent::Kind::Refused, r, std::string(requestName(r.kind)) + " not sent: " + why, now_ns);
    return;
  }
  const std::string line = codec_->encode(r);
  out_ += line + codec_->terminator();
  sentLines_.push_back(line);
  inFlight_.push_back({r, now_ns});
  if (r.kind == TableRequest::Kind::InterlockOpen) openAsked_[r.axis] = true;
  lastSent_ = now_ns;
  ++sent_;
  if (r.kind == TableRequest::Kind::Poll) lastPoll_ = now_ns;
}

void TableSession::tick(std::int64_t now_ns) {
  if (settle_ == SettleStatus::Waiting && now_ns > settleDeadline_)
    endWait(SettleStatus::TimedOut, now_ns, "not settled within the time allowed");
  if (!up_) return;
  if (!inFlight_.empty()) {
    if (now_ns - inFlight_.front().sent_ns > opt_.replyTimeoutNs) {
      events_.push_back({SessionEvent::Kind::Timeout, inFlight_.front().r,
                         std::string("no reply to the ") + requestName(inFlight_.front().r.kind) + " within " +
                             g(static_cast<double>(opt_.replyTimeoutNs) * 1e-9) + " s",
                         now_ns});
      up_ = false;
      lost_ = true;
      inFlight_.clear();
      endWait(SettleStatus::Failed, now_ns, "no reply from the table");
    }
    return;
  }
  // A poll goes first when it is overdue, so that readings keep coming while requests queue.
  if (now_ns - lastPoll_ >= opt_.pollPeriodNs) {
    TableRequest p;
    p.kind = TableRequest::Kind::Poll;
    p.axes = channels_;
    send(p, now_ns);
    return;
  }
  while (!queue_.empty() && inFlight_.empty()) {
    const TableRequest r = queue_.front();
    queue_.pop_front();
    send(r, now_ns);
  }
}

void TableSession::feed(const char* p, std::size_t n, std::int64_t rx_ns) {
  for (std::size_t i = 0; i < n; ++i) {
    const char c = p[i];
    if (c == '\n') {
      std::string line = in_;
      in_.clear();
      if (!line.empty() && line.back() == '\r') line.pop_back();
      onLine(line, rx_ns);
    } else if (in_.size() < opt_.maxLine) {
      in_ += c;
    } else {
      ++bad_;
      in_.clear();
      events_.push_back({SessionEvent::Kind::BadReply, TableRequest{},
                         "a reply line longer than " + std::to_string(opt_.maxLine) + " bytes", rx_ns});
    }
  }
}

void TableSession::onLine(const std::string& line, std::int64_t rx_ns) {
  if (inFlight_.empty()) {
    ++bad_;
    std::string t = line.substr(0, 80);
    for (char& c : t)
      if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e) c = '?';
    events_.push_back({SessionEvent::Kind::BadReply, TableRequest{}, "a reply nobody asked for: \"" + t + "\"", rx_ns});
    return;
  }
  const Pending pd = inFlight_.front();
  inFlight_.pop_front();
  TableReply rp = codec_->decode(pd.r, line);
  for (char& c : rp.text)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e) c = '?';
  using K = TableRequest::Kind;
  if (!rp.ok) {
    const std::string what =
        std::string(requestName(pd.r.kind)) + " \"" + codec_->encode(pd.r).substr(0, 120) + "\": " + rp.text;
    if (!rp.refused) {
      // What the controller did is not known: stop.
      ++bad_;
      fault(SessionEvent::Kind::BadReply, pd.r, what, rx_ns);
    } else if (pd.r.kind == K::Stop) {
      // An axis whose interlock is open or faulted is stopped by its controller already.
      events_.push_back({SessionEvent::Kind::Refused, pd.r, what, rx_ns});
    } else {
      fault(SessionEvent::Kind::Refused, pd.r, what, rx_ns);
    }
    return;
  }
  if (pd.r.kind == K::Poll && rp.reading) {
    onReading(*rp.reading, rx_ns);
    return;
  }
  onAccepted(pd.r, rx_ns);
  events_.push_back({SessionEvent::Kind::Reply, pd.r, rp.identity, rx_ns});
  if (rp.limits) limits_[pd.r.axis] = *rp.limits;
  if (pd.r.kind == K::Identify) identity_ = rp.identity;
}

void TableSession::onAccepted(const TableRequest& r, std::int64_t rx_ns) {
  (void)rx_ns;
  using K = TableRequest::Kind;
  switch (r.kind) {
    case K::DemandPosition: posDemand_[r.axis] = r.value; break;
    case K::DemandDelta: {
      const auto d = posDemand_.find(r.axis);
      std::size_t idx = 0;
      while (idx < channels_.size() && channels_[idx] != r.axis) ++idx;
      if (d != posDemand_.end())
        d->second += r.value;
      else if (latest_ && idx < latest_->axes.size())
        posDemand_[r.axis] = latest_->axes[idx].position + r.value;
      break;
    }
    case K::SetMode:
      mode_[r.axis] = r.mode;
      if (r.mode != AxisMode::Position) posDemand_.erase(r.axis);
      break;
    case K::Stop:
      mode_[r.axis] = AxisMode::Rate;
      posDemand_.erase(r.axis);
      break;
    default: break;
  }
}

void TableSession::onReading(TableReading rd, std::int64_t rx_ns) {
  rd.host_ns = rx_ns;
  rd.moving = rd.anyFaster(opt_.movingThreshold);
  latest_ = rd;
  readings_.push_back(rd);
  // Faults: the interlock answers and the status byte (docs/table.md, "Interlocks and faults").
  std::string why;
  bool opened = false;
  for (std::size_t i = 0; i < rd.axes.size() && i < channels_.size(); ++i) {
    const int ch = channels_[i];
    const Interlock il = rd.axes[i].interlock;
    const std::string label = cfg_.axisLabel(i);
    if (il == Interlock::Fault && why.empty()) why = label + ": interlock fault (opened by the controller)";
    if (il == Interlock::Unknown && why.empty()) why = label + ": an interlock answer the driver does not know";
    const auto last = lastInterlock_.find(ch);
    if (il == Interlock::Open && last != lastInterlock_.end() && last->second == Interlock::Closed && !openAsked_[ch] &&
        why.empty()) {
      why = label + ": the interlock opened, not by this session";
      opened = true;
    }
    if (il == Interlock::Closed) openAsked_[ch] = false;
    lastInterlock_[ch] = il;
  }
  if (why.empty() && rd.fault) why = "the controller's status byte " + std::to_string(rd.status) + " has its fault bit";
  const bool onset = !why.empty() && !faultActive_;
  faultActive_ = !why.empty();
  if (onset) {
    fault(opened ? SessionEvent::Kind::InterlockOpened : SessionEvent::Kind::Fault, TableRequest{}, why, rx_ns);
    return;
  }
  // waitSettled: every axis at rest (position mode: at its demand) for the settle time.
  if (settle_ != SettleStatus::Waiting) return;
  bool ok = !motionPending();
  for (std::size_t i = 0; ok && i < rd.axes.size() && i < channels_.size(); ++i) {
    const AxisReading& a = rd.axes[i];
    if (std::abs(a.rate) > opt_.movingThreshold) ok = false;
    const auto d = posDemand_.find(channels_[i]);
    if (d != posDemand_.end() && std::abs(a.position - d->second) > settleTol_) ok = false;
  }
  if (!ok) {
    settledSince_ = -1;
  } else if (settledSince_ < 0) {
    settledSince_ = rx_ns;
  }
  if (ok && static_cast<double>(rx_ns - settledSince_) * 1e-9 >= cfg_.settle)
    endWait(SettleStatus::Settled, rx_ns, "settled");
  else if (rx_ns > settleDeadline_)
    endWait(SettleStatus::TimedOut, rx_ns, "not settled within the time allowed");
}

void TableSession::linkClosed(std::int64_t now_ns, const std::string& why) {
  if (lost_) return;
  lost_ = true;
  up_ = false;
  inFlight_.clear();
  events_.push_back({SessionEvent::Kind::LinkLost, TableRequest{}, why, now_ns});
  endWait(SettleStatus::Failed, now_ns, "the table's link is lost");
}

void TableSession::linkOpened(std::int64_t now_ns) {
  up_ = true;
  lost_ = false;
  inFlight_.clear();
  in_.clear();
  out_.clear();
  lastPoll_ = now_ns - opt_.pollPeriodNs;
}

std::string TableSession::takeOutput() {
  std::string s;
  s.swap(out_);
  return s;
}

std::vector<std::string> TableSession::takeSentLines() {
  std::vector<std::string> v;
  v.swap(sentLines_);
  return v;
}

std::vector<TableReading> TableSession::takeReadings() {
  std::vector<TableReading> v;
  v.swap(readings_);
  return v;
}

std::vector<SessionEvent> TableSession::takeEvents() {
  std::vector<SessionEvent> v;
  v.swap(events_);
  return v;
}

std::optional<AxisLimitsReading> TableSession::absoluteLimits(int channel) const {
  const auto it = limits_.find(channel);
  if (it == limits_.end()) return std::nullopt;
  return it->second;
}

}  // namespace starcal::table
