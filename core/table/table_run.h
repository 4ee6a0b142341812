// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file table_run.h
/// TableRun: a plan run on the table inside a live session (docs/table.md). It joins the driver
/// (TableSession with its codec), the PlanExecutor and the session's LivePipeline: every reading,
/// every command line sent and every executor event goes into the pipeline as a table record
/// (RecordKind::Table: recorded, and checked by the pipeline's TableTrack), and the executor is
/// timed by the pipeline's data time. The caller moves the bytes (feed, takeOutput) and ticks it
/// (every 10 ms or so); no Qt, no socket: tests run it against the simulated table in process.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "receiver/live_pipeline.h"
#include "table/plan_executor.h"
#include "table/table_session.h"

namespace starcal::table {

class TableRun {
 public:
  /// cfg: the scenario's table (or TableConfig::defaults()); prog: the plan compiled for it.
  TableRun(live::LivePipeline& pipe, std::unique_ptr<TableCodec> codec, const TableConfig& cfg, TableProgram prog,
           ExecutorOptions xo = {}, SessionOptions so = {});

  /// Bytes from the table.
  void feed(const char* p, std::size_t n, std::int64_t rx_ns);
  /// Time passes (polls, timeouts, the executor's holds).
  void tick(std::int64_t now_ns);
  /// Bytes to write to the table.
  std::string takeOutput() { return session_.takeOutput(); }
  /// The table link closed or failed; opened again (a reconnection).
  void linkClosed(std::int64_t now_ns, const std::string& why);
  void linkOpened(std::int64_t now_ns);
  /// Stop the table (rate zero on every axis): the operator's Stop, or a fault seen outside the
  /// table (the device link lost).
  void stop(std::int64_t now_ns, const std::string& cause, bool byOperator);
  /// The next best maneuver (or any turn), confirmed by the operator: InputError when the table
  /// cannot perform it or the plan is not done.
  void appendTurn(const Vec3& axis, double angle, double rate, double dwell, const std::string& label,
                  std::int64_t now_ns);

  bool finished() const { return exec_.finished(); }
  TableSession& session() { return session_; }
  const TableSession& session() const { return session_; }
  const PlanExecutor& executor() const { return exec_; }

 private:
  void process(std::int64_t now_ns);
  live::LivePipeline& pipe_;
  TableSession session_;
  PlanExecutor exec_;
};

}  // namespace starcal::table
