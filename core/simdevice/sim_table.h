// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file sim_table.h
/// The simulated motion table of `starcal-simdevice --table-listen URL` (docs/table.md): two or
/// three gimbal axes (the scenario's table section) that speak the ACUTROL-style command language
/// (table/acutrol_codec.h), with rate and acceleration limits per mode, time-optimal position
/// moves, a servo that ends each move a little off its demand and settles onto it (the settle
/// time), position noise on the readings, interlocks, a host watchdog (no command or query for
/// `watchdog` s of wall time: every axis decelerates to rest and its interlock faults), and
/// injected faults: an interlock that opens by itself, a refused command, the link dropped, an
/// overshoot, the device's link lost. It moves the simulated device (SimDevice with this as its
/// MotionFeed), so the IMU and the star frames follow what the table did, not the plan.
///
/// Time: the table moves in simulation time (the device's clock, paced by --speed); the watchdog
/// and the report's stop times are wall time (monotonic ns) given by the caller.
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "random.h"
#include "simdevice/sim_device.h"
#include "table/acutrol_codec.h"
#include "table/table_config.h"

namespace starcal::live {

/// A fault injected into the table run (--table-fault KIND@WHEN).
struct SimTableFault {
  enum class Kind { Interlock, Refuse, Drop, Overshoot, DeviceLink };
  Kind kind = Kind::Interlock;
  double at = -1.0;  ///< s of simulation time (when move == 0)
  int move = 0;      ///< 1-based: halfway through the profile of the N-th move (0: at `at`)
};
/// "interlock@move2", "refuse@350", "drop@move1", "overshoot@move1", "device-link@move1";
/// InputError naming the text otherwise.
SimTableFault parseSimTableFault(const std::string& s);
const char* simTableFaultName(SimTableFault::Kind k);

struct SimTableOptions {
  table::TableConfig cfg = table::TableConfig::defaults();
  double readNoise = 0.2 * 4.84813681109536e-06;   ///< rad, 1-sigma of a position reading
  double servoError = 0.3 * 4.84813681109536e-06;  ///< rad, 1-sigma of where a move really ends
  /// rad: a move's profile ends this far past its goal, then settles onto it within cfg.settle
  double settleResidual = 0.002 * 0.017453292519943295;
  double abortDecel = 100.0 * 0.017453292519943295;  ///< rad/s^2: interlock, watchdog, mode off
  double watchdog = 0.5;                             ///< s of wall time; 0 = off
  bool interlockClosed = false;                      ///< at power-on
  double overshoot = 2.0 * 0.017453292519943295;     ///< rad, the overshoot fault's
  std::vector<SimTableFault> faults;
  std::uint64_t seed = 31;
};

class SimTable : public MotionFeed {
 public:
  explicit SimTable(SimTableOptions opt);

  // MotionFeed (SimDevice): the IMU's true attitude is C_home when every axis reads 0.
  void begin(const Mat3& C_home, double t0) override;
  void advanceTo(double t, std::vector<MotionPiece>& out) override;

  /// A command line from the host (terminator removed) at the table's time: its reply line.
  std::string command(const std::string& line, std::int64_t wall_ns);
  /// Time passes (wall ns): the watchdog. Call between commands and motion.
  void poll(std::int64_t wall_ns);
  /// The wall time of the motion advanced next (for the report's rest times).
  void setWall(std::int64_t wall_ns) { wall_ = wall_ns; }
  void clientConnected(std::int64_t wall_ns);
  void clientGone(std::int64_t wall_ns);

  /// The injected link drop is due: close the client and take no other (once true, stays true).
  bool dropLink() const { return drop_; }
  /// The injected loss of the device's link is due: stop sending frames.
  bool dropDeviceLink() const { return dropDevice_; }
  double time() const { return t_; }
  std::vector<double> positions() const;
  bool atRest() const;
  /// One line per thing that happened since the last call ("move 1: axis 1 (outer) 0 -> 90 deg"),
  /// for stderr.
  std::vector<std::string> takeLog();
  /// Moves, faults, stops and rest times (sim s and wall ns), watchdog trips, the final state.
  nlohmann::json report() const;

 private:
  struct Phase {
    double tEnd;
    double accel;
  };
  struct Axis {
    double pos = 0.0, rate = 0.0;
    table::AxisMode mode = table::AxisMode::Off;
    table::Interlock interlock = table::Interlock::Open;
    std::deque<Phase> phases;
    bool positionGoal = false;       // after the phases: at goal, at rest
    double goal = 0.0;               // rad, where the phases end (position mode)
    std::optional<double> thenGoal;  // overshoot fault: the real goal after the overshoot
    double demand = 0.0;             // rad, the last position demand
    bool settling = false;
    double settleStart = 0.0, settleFrom = 0.0, settleTo = 0.0;
    double posRate = 0.0, posAccel = 0.0, rateRate = 0.0, rateAccel = 0.0;  // mode limits
  };
  std::string run(const table::AcutrolCommand& c);
  std::string runMode(const table::AcutrolCommand& c);
  std::string runDemand(const table::AcutrolCommand& c);
  std::string runLimit(const table::AcutrolCommand& c);
  std::string runInterlock(const table::AcutrolCommand& c);
  /// The axis index of argument i (refused: missing, not a number, no such axis).
  std::size_t argAxis(const table::AcutrolCommand& c, std::size_t i) const;
  /// Refused unless the axis's interlock is closed.
  void requireClosed(std::size_t k) const;
  void planPosition(Axis& a, double goal, double w, double acc);
  void planRate(Axis& a, double r, double acc);
  void planStop(Axis& a, double decel);
  void startMove(std::size_t k, double demand);
  void tripAll(const std::string& cause, table::Interlock state);
  void noteStop(const std::string& cause);
  void triggerFault(const SimTableFault& f);
  void checkFaults();
  std::size_t axisIndex(const std::string& arg, std::string& err) const;
  double reading(std::size_t k);

  SimTableOptions opt_;
  Mat3 C_home_ = Mat3::Identity();
  double t_ = 0.0;
  std::int64_t wall_ = 0, lastCommand_ = 0;
  bool client_ = false, armed_ = false, lockout_ = false;
  bool drop_ = false, dropDevice_ = false, refuseNext_ = false, overshootNext_ = false;
  std::vector<Axis> axes_;
  Rng rng_;
  int moves_ = 0;
  struct Pending {
    SimTableFault f;
    double at;
  };
  std::vector<Pending> pending_;
  std::vector<SimTableFault> byMove_;
  std::vector<std::string> log_;
  nlohmann::json moveLog_ = nlohmann::json::array(), faultLog_ = nlohmann::json::array(),
                 stopLog_ = nlohmann::json::array(), restLog_ = nlohmann::json::array();
  bool wasMoving_ = false;
  int watchdogTrips_ = 0;
  std::uint64_t commands_ = 0, refused_ = 0;
};

}  // namespace starcal::live
