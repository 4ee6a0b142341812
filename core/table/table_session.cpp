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

void TableSession::submit(TableRequest r) {
  if (r.kind == TableRequest::Kind::Poll || r.kind == TableRequest::Kind::Stop) r.axes = channels_;
  queue_.push_back(std::move(r));
}

void TableSession::emergencyStop(std::int64_t now_ns) {
  queue_.clear();
  TableRequest s;
  s.kind = TableRequest::Kind::Stop;
  s.axes = channels_;
  if (up_) send(s, now_ns);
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
                           r.kind == K::InterlockClose || r.kind == K::InterlockOpen ||
                           r.kind == K::InterlockReset || r.kind == K::QueryLimits;
  if (axisRequest && !a) return "axis " + std::to_string(r.axis) + " is not an axis of this table";
  const double eps = 1e-12;
  switch (r.kind) {
    case K::DemandPosition:
      if (!std::isfinite(r.value) || r.value < a->posMin - eps || r.value > a->posMax + eps)
        return "position " + g(r.value / kDeg) + " deg is outside the range [" + g(a->posMin / kDeg) + ", " +
               g(a->posMax / kDeg) + "] deg of " + cfg_.axisLabel(idx);
      break;
    case K::DemandDelta: {
      if (!latest_ || idx >= latest_->axes.size()) return "a relative move needs a reading of the axis first";
      const double to = latest_->axes[idx].position + r.value;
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
        return "rate limit " + g(r.value / kDeg) + " deg/s is beyond the table's " + g(a->maxRate / kDeg) + " deg/s of " +
               cfg_.axisLabel(idx);
      if (!std::isfinite(r.value2) || r.value2 <= 0 || r.value2 > a->maxAccel * (1 + eps))
        return "acceleration limit " + g(r.value2 / kDeg) + " deg/s^2 is beyond the table's " +
               g(a->maxAccel / kDeg) + " deg/s^2 of " + cfg_.axisLabel(idx);
      break;
    default: break;
  }
  return "";
}

void TableSession::send(const TableRequest& r, std::int64_t now_ns) {
  const std::string why = guard(r);
  if (!why.empty()) {
    events_.push_back({SessionEvent::Kind::Refused, r, "not sent: " + why, now_ns});
    return;
  }
  const std::string line = codec_->encode(r);
  out_ += line + codec_->terminator();
  sentLines_.push_back(line);
  inFlight_.push_back({r, now_ns});
  lastSent_ = now_ns;
  ++sent_;
  if (r.kind == TableRequest::Kind::Poll) lastPoll_ = now_ns;
}

void TableSession::tick(std::int64_t now_ns) {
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
    if (!rp.refused) ++bad_;
    events_.push_back({rp.refused ? SessionEvent::Kind::Refused : SessionEvent::Kind::BadReply, pd.r,
                       std::string(requestName(pd.r.kind)) + " \"" + codec_->encode(pd.r).substr(0, 120) + "\": " +
                           rp.text,
                       rx_ns});
    return;
  }
  if (pd.r.kind == K::Poll && rp.reading) {
    rp.reading->host_ns = rx_ns;
    latest_ = *rp.reading;
    readings_.push_back(*rp.reading);
    return;
  }
  if (pd.r.kind == K::Identify) identity_ = rp.identity;
  if (pd.r.kind == K::QueryLimits && rp.limits) limits_[pd.r.axis] = *rp.limits;
  events_.push_back({SessionEvent::Kind::Reply, pd.r, rp.identity, rx_ns});
}

void TableSession::linkClosed(std::int64_t now_ns, const std::string& why) {
  if (lost_) return;
  lost_ = true;
  up_ = false;
  inFlight_.clear();
  events_.push_back({SessionEvent::Kind::LinkLost, TableRequest{}, why, now_ns});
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
