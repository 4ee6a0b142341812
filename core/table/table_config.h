// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file table_config.h
/// The motion table of a scenario (its "table" section, docs/table.md and docs/formats.md): the
/// axes from the outermost (on the base) to the innermost (carrying the IMU), each with the IMU
/// axis it turns about at the home position of the axes inside it, the controller's channel,
/// rate, acceleration and position range; the settle time and the stated position accuracy. The
/// same keys are meant to become the defaults of `starcal-cli design` (not yet: docs/table.md).
///
/// Kinematics: with the IMU at the plan's initial attitude C_home when every axis reads 0,
///   C_n_m(theta) = C_home * R(e_1, theta_1) * R(e_2, theta_2) * ... * R(e_N, theta_N),
/// e_i the IMU axis of table axis i. Axis i alone turns the IMU about the body axis
/// (R_{i+1} ... R_N)^T e_i: the innermost always about its own IMU axis, an outer one about the
/// IMU axis only while the axes inside it are at 0 (or turned so that they map it back).
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "attitude.h"

namespace starcal::table {

struct TableAxisConfig {
  std::string name;                   ///< shown to the operator ("outer", "inner"); default "axis N"
  int channel = 1;                    ///< the controller's axis number (1-based)
  Vec3 imuAxis = Vec3::UnitZ();       ///< unit, +-x, +-y or +-z of the IMU frame m
  std::string imuAxisName = "z";      ///< "x", "-y", ... as written
  double maxRate = 0.0;               ///< rad/s
  double maxAccel = 0.0;              ///< rad/s^2
  double posMin = 0.0, posMax = 0.0;  ///< rad, the positions the driver may command
};

struct TableConfig {
  std::vector<TableAxisConfig> axes;  ///< outermost first
  double settle = 2.0;                ///< s after a move before the position counts as held
  double accuracy = 0.0;              ///< rad, stated position accuracy (one reading)

  /// The default two-axis table: axis 1 (outer) about z, axis 2 (inner) about y, 20 deg/s,
  /// 20 deg/s^2, positions -360..360 deg, settle 2 s, accuracy 2 arcsec.
  static TableConfig defaults();
  /// The "table" object; InputError naming where.key and what was expected.
  static TableConfig fromJson(const nlohmann::json& j, const std::string& where);
  nlohmann::json toJson() const;
  void validate(const std::string& where) const;
  bool operator==(const TableConfig& o) const;

  /// C_home * R(e_1, a_1) * ... * R(e_N, a_N).
  Mat3 attitude(const Mat3& C_home, const std::vector<double>& angles) const;
  /// The body axis (m frame) about which axis i alone turns the IMU at these angles.
  Vec3 bodyAxis(std::size_t i, const std::vector<double>& angles) const;
  /// "axis 2 (inner)".
  std::string axisLabel(std::size_t i) const;
};

}  // namespace starcal::table
