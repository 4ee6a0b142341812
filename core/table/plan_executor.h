// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file plan_executor.h
/// PlanExecutor: runs a TableProgram on a table through a TableSession (docs/table.md, "A plan
/// on the table"). Before anything moves it identifies the controller, reads every axis' absolute
/// limits (the scenario's table must lie within them), locks the front panel out and checks the
/// interlocks (closed by the operator, or with closeInterlock by the driver); it takes the table
/// home (every axis to 0) and then performs the steps: a move is a position demand at the step's
/// rate and acceleration, done once the axis reads within the position window at rest and has
/// stayed so for the settle time; a hold keeps the position for its duration of data time (the
/// IMU's clock, so a simulated rig run faster than real time holds the plan's seconds). At the
/// end the table holds the last position, the interlocks as they were. On a fault (an interlock
/// not closed, the controller's fault bit, a refused or unreadable reply, a position outside the
/// range, an axis that does not settle, the table link lost) or stop() it sends the emergency stop
/// and waits for every axis to read rate zero.
///
/// What happens is told as events (step start and end, faults, the stop, rate zero reached),
/// which the caller records (table_record.h): the receiver's TableTrack checks each executed
/// step from them, live and in replay alike. No I/O, no clock: times come from the caller.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "table/table_program.h"
#include "table/table_session.h"

namespace starcal::table {

struct ExecutorOptions {
  /// The operator lets the driver close open interlocks (and reset faulted ones) before the run
  /// (starcal-cli live --close-interlock, the Table dock's "Close interlocks"). Without it an open
  /// interlock refuses the run.
  bool closeInterlock = false;
  /// |rate| below this is at rest, rad/s.
  double restRate = 0.01 * 0.017453292519943295;
  /// A move is done within this of its target; 0 = max(3 x accuracy, 0.0002 deg).
  double positionWindow = 0.0;
  /// Data time a move may take beyond its profile and the settle time before it is a fault, s.
  double settleTimeout = 30.0;
  /// Host time without a reading after a stop before it counts as unconfirmed, ns.
  std::int64_t stopConfirmTimeoutNs = 2'000'000'000;
  /// Home speed, rad/s (at most each axis' limit).
  double homeRate = 10.0 * 0.017453292519943295;
};

class PlanExecutor {
 public:
  enum class State { Preparing, WaitingForData, Running, Done, Stopping, Stopped };
  PlanExecutor(TableProgram program, ExecutorOptions opt = {});

  /// One step of the state machine: after new readings or replies, or as time passes.
  /// dataTime: the latest IMU time of the session (s; 0 before any data).
  void step(TableSession& s, double dataTime, std::int64_t now_ns);
  /// What the session reported (refusals, lost link, replies).
  void onSessionEvent(const SessionEvent& e, TableSession& s, double dataTime, std::int64_t now_ns);
  /// Stops the run: the emergency stop, then rate zero awaited. byOperator: Stop, SIGINT; else a fault.
  void stop(TableSession& s, const std::string& cause, bool byOperator, double dataTime, std::int64_t now_ns);
  /// More steps after the program (the next best maneuver, confirmed by the operator). Only when
  /// Done; InputError otherwise.
  void append(std::vector<TableStep> steps);

  State state() const { return state_; }
  bool finished() const { return state_ == State::Done || state_ == State::Stopped; }
  bool stopped() const { return state_ == State::Stopping || state_ == State::Stopped; }
  const std::string& stopCause() const { return cause_; }
  bool stoppedByOperator() const { return byOperator_; }
  /// Index of the step running (steps().size() when done).
  std::size_t current() const { return cur_; }
  const std::vector<TableStep>& steps() const { return prog_.steps; }
  /// The axis angles the program ends at (the next best maneuver starts from there).
  std::vector<double> angles() const;
  /// What happened since the last call, for the recording: {"event": ..., ...}.
  std::vector<nlohmann::json> takeEvents();
  /// One line on the state ("step 3 of 8: turn axis 1 (outer) to 90 deg", "stopped: ...").
  std::string describe() const;

 private:
  void fault(TableSession& s, const std::string& why, double dataTime, std::int64_t now_ns);
  void prepare(TableSession& s, double dataTime, std::int64_t now_ns);
  void runStep(TableSession& s, double dataTime, std::int64_t now_ns);
  void startStep(TableSession& s, double dataTime, std::int64_t now_ns);
  void endStep(double dataTime, std::int64_t now_ns);
  double window(const TableSession& s) const;
  void emit(nlohmann::json e) { events_.push_back(std::move(e)); }

  TableProgram prog_;
  ExecutorOptions opt_;
  State state_ = State::Preparing;
  // Preparing
  int prepPhase_ = 0;
  std::int64_t prepStartNs_ = 0;
  std::size_t pendingReplies_ = 0;
  bool homeInserted_ = false;
  // Running
  std::size_t cur_ = 0;
  int phase_ = 0;  // 0 not started, 1 commanded/moving, 2 settling, 3 holding
  double stepStartData_ = 0.0, settledSince_ = -1.0;
  std::int64_t stepStartHost_ = 0;
  std::vector<double> holdPos_;
  double maxOvershoot_ = 0.0, maxHoldDev_ = 0.0;
  std::size_t lastReadingSeen_ = 0;
  std::int64_t lastReadingNs_ = 0;
  // Stopping
  std::string cause_;
  bool byOperator_ = false, stopSent_ = false;
  std::int64_t stopNs_ = 0;
  double stopData_ = 0.0;
  std::vector<nlohmann::json> events_;
};

const char* executorStateName(PlanExecutor::State s);

}  // namespace starcal::table
