// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file table.h
/// The motion table as the core sees it (docs/table.md): what can be asked of it (requests),
/// what it answers (replies and readings), and the codec interface a vendor's command language
/// implements. A driver is a codec (this interface, e.g. AcutrolCodec) plus the generic
/// TableSession (table_session.h), which queues the requests, keeps one command line in flight,
/// polls the readings, watches the replies and stops the table. No Qt, no socket, no clock: the
/// caller moves the bytes and passes monotonic host times (ns), so everything is testable in
/// process and a recording replays bit for bit. Angles, rates and accelerations are SI (rad,
/// rad/s, rad/s^2); the codec converts to the controller's units.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace starcal::table {

/// The mode of one axis.
enum class AxisMode : std::uint8_t { Off = 0, Position = 1, Rate = 2, Unknown = 255 };
const char* axisModeName(AxisMode m);

/// The answer of the interlock query of one axis (docs/table.md, "Interlocks and faults").
enum class Interlock : std::uint8_t {
  Closed = 0,    ///< the axis is enabled: it may move
  Open = 1,      ///< opened by a command (the operator's safe state): it may not move
  Fault = 2,     ///< opened by the controller itself (safety chain, watchdog, drive fault): reset needed
  Unknown = 255  ///< an answer the codec does not know (the driver treats it as a fault)
};
const char* interlockName(Interlock i);

/// One axis read back.
struct AxisReading {
  double position = 0.0;  ///< rad, on the controller's (unwrapped) scale
  double rate = 0.0;      ///< rad/s
  Interlock interlock = Interlock::Unknown;
};

/// A reading of every axis at one host time.
struct TableReading {
  std::int64_t host_ns = 0;  ///< monotonic receipt time of the reply
  std::vector<AxisReading> axes;
  std::uint8_t status = 0;  ///< the controller's status byte (*stb?)
  bool fault = false;       ///< status bit 0: an error or fault is present
  bool remote = false;      ///< status bit 2: the front panel is locked out (remote control)
  bool moving = false;      ///< some axis turns faster than the session's moving threshold (set by it)
  /// Whether any axis turns faster than the given rate (rad/s).
  bool anyFaster(double threshold) const;
};

/// The absolute (factory) limits of one axis.
struct AxisLimitsReading {
  double rate = 0.0, accel = 0.0, jerk = 0.0;  ///< rad/s, rad/s^2, rad/s^3
  double posLo = 0.0, posHi = 0.0;             ///< rad
  double rateTrip = 0.0;                       ///< rad/s
};

/// What can be asked of a table. Axis numbers are the controller's (1-based channels).
struct TableRequest {
  enum class Kind : std::uint8_t {
    Identify,        ///< the identification string
    QueryLimits,     ///< the absolute limits of `axis`
    SetLimits,       ///< rate (value) and acceleration (value2) limits of `axis` in `mode`
    SetMode,         ///< `axis` to `mode`
    QueryMode,       ///< the mode of `axis`
    DemandPosition,  ///< `axis` to the absolute position `value`
    DemandDelta,     ///< `axis` by `value` from its position demand
    DemandRate,      ///< `axis` at the rate `value`
    InterlockClose,  ///< enable `axis`
    InterlockOpen,   ///< disable `axis`
    InterlockReset,  ///< clear a fault of `axis`
    Lockout,         ///< front panel locked out (value != 0) or released (value == 0)
    Poll,            ///< position, rate and interlock of every axis in `axes`, and the status byte
    Stop,            ///< `axis`: rate mode, rate zero (the emergency stop sends one per axis)
  };
  Kind kind = Kind::Poll;
  int axis = 1;
  AxisMode mode = AxisMode::Position;
  double value = 0.0, value2 = 0.0;
  std::vector<int> axes;  ///< Poll
};
const char* requestName(TableRequest::Kind k);

/// What a reply line means for its request.
struct TableReply {
  bool ok = false;                          ///< understood and accepted
  bool refused = false;                     ///< the controller refused (an error reply)
  std::string text;                         ///< refusal or parse failure: what came back and why it is not good
  std::string identity;                     ///< Identify
  AxisMode mode = AxisMode::Unknown;        ///< QueryMode
  std::optional<AxisLimitsReading> limits;  ///< QueryLimits
  std::optional<TableReading> reading;      ///< Poll (host_ns left 0: the session stamps it)
};

/// A vendor's command language: how a request becomes one command line, and what a reply line
/// means. Every command line gets exactly one reply line (docs/table.md says how a real
/// controller's writes are made to answer). Implementations are stateless.
class TableCodec {
 public:
  virtual ~TableCodec() = default;
  /// A short name for messages ("acutrol").
  virtual std::string name() const = 0;
  /// The command line of r, without its terminator.
  virtual std::string encode(const TableRequest& r) const = 0;
  /// The line terminator the controller expects ("\n").
  virtual std::string terminator() const { return "\n"; }
  /// The meaning of a reply line (terminator removed) to r. Never throws: a line it cannot read
  /// is a TableReply with ok = false and the reason in text.
  virtual TableReply decode(const TableRequest& r, const std::string& line) const = 0;
};

/// Where a waitSettled stands.
enum class SettleStatus : std::uint8_t {
  Idle,      ///< no wait asked
  Waiting,   ///< not yet settled
  Settled,   ///< every axis within tolerance of its position demand (or at rate zero) for the settle time
  TimedOut,  ///< not settled before the deadline
  Failed,    ///< the wait ended by a fault, a stop or a lost link
};
const char* settleStatusName(SettleStatus s);

/// The table as a plan executor or a workbench drives it, whatever the vendor. Sans-IO: requests
/// are queued and answered later (events), readState is the latest reading, waitSettled starts a
/// wait whose outcome settleStatus() gives as readings come in. Axis numbers are the controller's
/// channels; SI units. TableSession (table_session.h) implements it for any TableCodec.
class TableDriver {
 public:
  virtual ~TableDriver() = default;
  virtual void identify() = 0;
  virtual void setMode(int axis, AxisMode m) = 0;
  virtual void demandPosition(int axis, double rad) = 0;
  virtual void demandRelative(int axis, double rad) = 0;
  virtual void demandRate(int axis, double rad_s) = 0;
  /// The rate and acceleration limits of `axis` in `mode` (never beyond the table's, refused otherwise).
  virtual void setLimits(int axis, AxisMode mode, double rate, double accel) = 0;
  /// The latest reading (none before the first).
  virtual const std::optional<TableReading>& readState() const = 0;
  /// Starts waiting for every axis to settle: position mode within `tolerance` of its position
  /// demand, rate mode at a rate below the moving threshold, for the table's settle time without
  /// a break; TimedOut at now + timeout.
  virtual void waitSettled(std::int64_t now_ns, std::int64_t timeout_ns, double tolerance) = 0;
  virtual SettleStatus settleStatus() const = 0;
  /// Every axis to rate mode at rate zero, now, ahead of everything queued.
  virtual void emergencyStop(std::int64_t now_ns) = 0;
};

}  // namespace starcal::table
