// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file table_program.h
/// A plan as a table performs it (docs/table.md, "A plan on the table"): every hold becomes a held
/// position of the given duration, every rotation a position move of one table axis, at the
/// plan's rate (a rotate) or maximum rate and acceleration (a rotate_to) and the axis' own
/// acceleration limit. compileTablePlan checks the whole plan before anything moves: each turn
/// must be about a body axis that one table axis turns the IMU about at that point, within that
/// axis' rate, acceleration and position range; otherwise it throws InputError naming the
/// segment, the axis and the limit. The table is never commanded beyond them.
#include <string>
#include <vector>

#include "plan.h"
#include "table/table_config.h"

namespace starcal::table {

struct TableStep {
  enum class Kind { Hold, Move };
  Kind kind = Kind::Hold;
  int segment = -1;  ///< plan segment (-1: not from the plan: going home, a maneuver)
  std::string label;
  double duration = 0.0;  ///< Hold: s of data time the position is held (after settling)
  std::size_t axis = 0;   ///< Move: table axis index (into TableConfig::axes)
  double target = 0.0;    ///< Move: rad, absolute position of that axis after the move
  double delta = 0.0;     ///< Move: rad, the move (table axis sense)
  double rate = 0.0, accel = 0.0;  ///< Move: rad/s, rad/s^2 (magnitudes) commanded
  Vec3 bodyAxis = Vec3::UnitZ();   ///< Move: the body axis the IMU turns about
  double bodyAngle = 0.0;          ///< Move: rad, signed, the turn about bodyAxis (= the plan's)
  double plannedDuration = 0.0;    ///< s, the plan's own duration of the segment
  double expectedDuration = 0.0;   ///< s, the move's profile at rate and accel (without settling)
};

struct TableProgram {
  std::vector<TableStep> steps;
  std::vector<double> finalAngles;  ///< rad, every axis at the end
};

/// Duration of a move by |angle| at rate w with acceleration a (trapezoid or triangle).
double moveDuration(double angle, double w, double a);

/// The plan (point_at resolved, sky::resolvedPointing) on the table, from the axis angles start
/// (empty = all at home). InputError naming the segment when a turn cannot be performed.
TableProgram compileTablePlan(const Plan& plan, const TableConfig& cfg, const std::vector<double>& start = {});

/// A turn of `angle` (rad, signed) about the body axis `axis` ("x", "y", "z" or a unit vector)
/// at `rate` (rad/s, magnitude) from the angles start, then a hold of `dwell` s: the steps, or
/// InputError when the table cannot perform it (the next best maneuver on the table).
std::vector<TableStep> compileTurn(const Vec3& axis, double angle, double rate, double dwell, const TableConfig& cfg,
                                   const std::vector<double>& start, const std::string& label);

/// The body axes ("x", "y", "z") that one table axis turns the IMU about at these angles, and which
/// axis does it: for the next best maneuver on the table.
std::vector<std::pair<std::string, std::size_t>> executableAxes(const TableConfig& cfg,
                                                                const std::vector<double>& angles);

/// Why the plan cannot be performed on this table ("" when it can): for the design search.
std::string tableRefusal(const Plan& plan, const TableConfig& cfg);

}  // namespace starcal::table
