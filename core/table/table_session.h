// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file table_session.h
/// TableSession: the driver's session, the same for every vendor (docs/table.md). It takes
/// requests in order and sends them one command line at a time through the vendor's codec,
/// matches each reply line to its request, polls the readings (position, rate, interlock of every
/// axis, the status byte) every pollPeriod (which also keeps a controller's host watchdog fed),
/// watches for a reply that does not come (the link is lost), and puts an emergency stop (every
/// axis: rate mode, rate zero) ahead of everything, even of a line still waiting for its reply.
/// A demand beyond the table's limits (TableConfig) is never sent: it is refused here.
/// Sans-IO: the caller hands it the bytes received (feed) and takes the bytes to send
/// (takeOutput); times are monotonic host ns given by the caller.
#include <cstdint>
#include <deque>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "table/table.h"
#include "table/table_config.h"

namespace starcal::table {

struct SessionOptions {
  std::int64_t pollPeriodNs = 50'000'000;          ///< readings every 50 ms (20 Hz)
  std::int64_t replyTimeoutNs = 1'000'000'000;     ///< a reply later than this: the link is lost
  std::size_t maxLine = 4096;                      ///< a longer reply line is garbage: the link is lost
  double movingThreshold = 1.7453292519943295e-4;  ///< rad/s (0.01 deg/s): faster is "moving"
  /// On a fault, an interlock that opens by itself, a refusal or a reply it cannot read, the
  /// session stops the table by itself (docs/table.md, "What the driver does"). Off only in tests.
  bool stopOnFault = true;
};

/// Something the session saw that its user must act on.
struct SessionEvent {
  enum class Kind {
    Reply,            ///< a request was answered and accepted (not for polls)
    Refused,          ///< the controller refused a request, or the session did not send it (beyond a limit)
    BadReply,         ///< a reply the codec cannot read (counted; the request counts as failed)
    Timeout,          ///< no reply within replyTimeoutNs: the link is taken as lost
    LinkLost,         ///< the transport closed (linkClosed)
    Fault,            ///< a reading with an interlock fault, an unknown interlock answer or the fault bit
    InterlockOpened,  ///< an axis read closed before reads open, and the session did not open it
    Stopped,          ///< the emergency stop was sent (text: why)
    Settled,          ///< the wait of waitSettled ended settled
    SettleTimeout,    ///< the wait of waitSettled reached its deadline
  };
  Kind kind = Kind::Reply;
  TableRequest request;
  std::string text;
  std::int64_t host_ns = 0;
};

const char* sessionEventName(SessionEvent::Kind k);

class TableSession : public TableDriver {
 public:
  TableSession(std::unique_ptr<TableCodec> codec, const TableConfig& cfg, SessionOptions opt = {});

  /// Queues a request (sent after the ones before it).
  void submit(TableRequest r);
  // TableDriver: each queues its request.
  void identify() override;
  void setMode(int axis, AxisMode m) override;
  void demandPosition(int axis, double rad) override;
  void demandRelative(int axis, double rad) override;
  void demandRate(int axis, double rad_s) override;
  void setLimits(int axis, AxisMode mode, double rate, double accel) override;
  const std::optional<TableReading>& readState() const override { return latest_; }
  void waitSettled(std::int64_t now_ns, std::int64_t timeout_ns, double tolerance) override;
  SettleStatus settleStatus() const override { return settle_; }
  /// Drops every queued request and sends the stop (one line per axis: rate mode, rate zero) now,
  /// ahead of a line still in flight. Polling goes on. A wait of waitSettled fails.
  void emergencyStop(std::int64_t now_ns) override;
  /// Sends what is due (the next request, a poll); detects a reply that is overdue.
  void tick(std::int64_t now_ns);
  /// Bytes from the transport, with their receipt time.
  void feed(const char* p, std::size_t n, std::int64_t rx_ns);
  /// The transport closed or failed.
  void linkClosed(std::int64_t now_ns, const std::string& why);
  /// A transport is up (at the start, or after a reconnection): in-flight requests and unsent bytes
  /// are forgotten. Until then nothing is sent.
  void linkOpened(std::int64_t now_ns);

  /// The bytes to write, appended to since the last call.
  std::string takeOutput();
  /// The command lines sent since the last call (terminator removed), for the recording.
  std::vector<std::string> takeSentLines();
  /// New readings since the last call, oldest first.
  std::vector<TableReading> takeReadings();
  std::vector<SessionEvent> takeEvents();

  const std::optional<TableReading>& latest() const { return latest_; }
  bool linkUp() const { return up_; }
  /// Requests queued or in flight (polls included).
  bool busy() const { return !queue_.empty() || !inFlight_.empty(); }
  std::size_t queued() const { return queue_.size(); }
  const std::string& identity() const { return identity_; }
  std::optional<AxisLimitsReading> absoluteLimits(int channel) const;
  std::int64_t lastSentNs() const { return lastSent_; }
  const TableConfig& config() const { return cfg_; }
  const TableCodec& codec() const { return *codec_; }
  /// The channels polled and stopped, in the config's order.
  const std::vector<int>& channels() const { return channels_; }
  std::uint64_t linesSent() const { return sent_; }
  std::uint64_t badReplies() const { return bad_; }
  /// Emergency stops sent (by the caller or by the session on a fault).
  std::uint64_t stopsSent() const { return stops_; }
  /// The position demand of a channel as the controller accepted it (none: not known).
  std::optional<double> positionDemand(int channel) const;

 private:
  void send(const TableRequest& r, std::int64_t now_ns);
  /// "" when r may go out, else why not (a limit).
  std::string guard(const TableRequest& r) const;
  void onLine(const std::string& line, std::int64_t rx_ns);
  void onReading(TableReading rd, std::int64_t rx_ns);
  void onAccepted(const TableRequest& r, std::int64_t rx_ns);
  /// A fault the session reacts to: the event, then (stopOnFault) the stop with that cause.
  void fault(SessionEvent::Kind k, const TableRequest& r, const std::string& text, std::int64_t now_ns);
  void stopNow(std::int64_t now_ns, const std::string& cause);
  void endWait(SettleStatus s, std::int64_t now_ns, const std::string& text);
  bool motionPending() const;
  std::unique_ptr<TableCodec> codec_;
  TableConfig cfg_;
  SessionOptions opt_;
  std::vector<int> channels_;
  std::deque<TableRequest> queue_;
  struct Pending {
    TableRequest r;
    std::int64_t sent_ns;
  };
  std::deque<Pending> inFlight_;
  std::string in_, out_;
  std::vector<std::string> sentLines_;
  std::vector<TableReading> readings_;
  std::vector<SessionEvent> events_;
  std::optional<TableReading> latest_;
  std::map<int, AxisLimitsReading> limits_;
  std::string identity_;
  std::int64_t lastPoll_ = std::numeric_limits<std::int64_t>::min() / 2, lastSent_ = 0;
  bool up_ = false, lost_ = false;
  std::uint64_t sent_ = 0, bad_ = 0, stops_ = 0;
  std::map<int, double> posDemand_;  // channel: accepted position demand
  std::map<int, AxisMode> mode_;     // channel: accepted mode
  std::map<int, Interlock> lastInterlock_;
  std::map<int, bool> openAsked_;  // channel: the session sent an interlock open since it last read closed
  bool faultActive_ = false;       // the last reading showed a fault condition (stop sent once per onset)
  SettleStatus settle_ = SettleStatus::Idle;
  std::int64_t settleDeadline_ = 0, settledSince_ = -1;
  double settleTol_ = 0.0;
};

}  // namespace starcal::table
