// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file table_track.h
/// TableTrack: the receiver's view of the table's stream (table_record.h), in LivePipeline. From
/// the recorded readings and the executor's events, and the filter at the moment each record is
/// applied, it checks every executed step against the plan (docs/table.md, "Executed steps"):
///  - a move: the angle the table turned (readings before and after, at rest) against the planned
///    move, within the table's stated accuracy; the angle the filter turned (its attitude, from
///    stars and gyros, before and after) against the table's, within 3 sigma of the filter's
///    attitude and the readings' accuracy; the time taken against the profile and settle time;
///    the largest overshoot;
///  - a hold: how far any axis moved during it, and how long it lasted.
/// It keeps the stop (its cause, whether the operator or a fault), the table's last reading and
/// the messages for the operator. Live and replay apply the same records in the same order, so
/// the checks and messages are the same bit for bit. No I/O.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "attitude.h"
#include "pipeline/engine_feeder.h"
#include "pipeline/events.h"
#include "table/table.h"
#include "table/table_config.h"

namespace starcal::table {

/// The check of one executed step.
struct StepCheck {
  std::size_t step = 0;
  int segment = -1;  ///< plan segment, -1 = not from the plan (home, maneuver)
  std::string label;
  bool move = false;
  int channel = 0;
  std::string axis;  ///< "axis 1 (outer)"
  double plannedDeg = 0.0;            ///< the move, table sense
  double tableDeg = 0.0;              ///< what the readings say it turned
  double tableErrorArcsec = 0.0;      ///< table - planned
  bool tableOk = true;                ///< |table - planned| <= accuracy
  std::optional<double> filterDeg;    ///< the filter's turn about the body axis, table sense (null: not aligned)
  double filterMinusTableArcsec = 0.0;
  double filterOffAxisArcsec = 0.0;   ///< the filter's turn off the body axis
  double filterToleranceArcsec = 0.0; ///< 3 sigma of the filter's attitude (both ends) + the readings' accuracy
  bool filterOk = true;
  double plannedS = 0.0, expectedS = 0.0, takenS = 0.0;
  bool timingOk = true;
  double overshootDeg = 0.0;
  double holdDeviationArcsec = 0.0;   ///< hold: the largest movement of any axis
  bool ok = true;
  std::string text;
};

class TableTrack {
 public:
  explicit TableTrack(TableConfig cfg);
  /// One table record as received or replayed; f and dataTime: the pipeline now. Messages go to log
  /// (may be null).
  void apply(const std::uint8_t* p, std::size_t n, std::int64_t rx_ns, const live::EngineFeeder& f, double dataTime,
             live::MessageLog* log);

  bool active() const { return records_ > 0; }
  bool planStarted() const { return started_; }
  bool done() const { return done_; }
  /// A stop was recorded (its cause, and whether the operator asked for it).
  bool stopped() const { return !stopCause_.empty(); }
  const std::string& stopCause() const { return stopCause_; }
  bool stoppedByOperator() const { return byOperator_; }
  /// Rate zero was read after the stop (ms of host time after it), or the stop was not confirmed.
  std::optional<double> stoppedAfterMs() const { return stoppedAfterMs_; }
  const std::vector<StepCheck>& checks() const { return checks_; }
  const std::optional<TableReading>& latest() const { return latest_; }
  const std::string& identity() const { return identity_; }
  const TableConfig& config() const { return cfg_; }
  /// The step running (its start event) and its label, for the procedure panel.
  std::optional<std::size_t> runningStep() const { return running_; }
  const std::string& runningLabel() const { return runningLabel_; }
  std::uint64_t rejected() const { return rejected_; }
  /// The summary's "table" section (null when the session had no table).
  nlohmann::json toJson() const;

 private:
  void onEvent(const nlohmann::json& e, const live::EngineFeeder& f, double dataTime, live::MessageLog* log);
  TableConfig cfg_;
  std::uint64_t records_ = 0, readings_ = 0, commands_ = 0, events_ = 0, rejected_ = 0;
  std::optional<TableReading> latest_;
  double lastReadingData_ = -1.0, dataPerReading_ = 0.0;
  std::uint64_t dataGaps_ = 0;
  bool started_ = false, done_ = false, byOperator_ = false;
  std::string stopCause_, identity_, driver_, runningLabel_;
  std::optional<double> stoppedAfterMs_;
  bool stopUnconfirmed_ = false;
  std::vector<std::string> faults_;
  std::vector<StepCheck> checks_;
  // The step running.
  std::optional<std::size_t> running_;
  nlohmann::json start_;
  std::optional<TableReading> startReading_;
  std::optional<Mat3> startAttitude_;
  double startSigma_ = 0.0, startData_ = 0.0, holdDev_ = 0.0;
};

}  // namespace starcal::table
