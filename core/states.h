// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file states.h
/// The 15 states X = [phi^n, dV^n, eps^m, nabla^m, alpha] of the paper's filter, their names,
/// and the units they are reported in outside the core.
#include <array>
#include <string_view>

#include <Eigen/Core>

namespace starcal {

inline constexpr int kNumStates = 15;
using StateVec = Eigen::Matrix<double, kNumStates, 1>;
using StateMat = Eigen::Matrix<double, kNumStates, kNumStates>;

enum StateBlock : int { kPhi = 0, kDv = 3, kEps = 6, kNabla = 9, kAlpha = 12 };

/// State names as they appear in every file: phi_E ... alpha_z.
inline constexpr std::array<std::string_view, kNumStates> kStateNames = {
    "phi_E", "phi_N",   "phi_U",   "dV_E",    "dV_N",    "dV_U",    "eps_x",  "eps_y",
    "eps_z", "nabla_x", "nabla_y", "nabla_z", "alpha_x", "alpha_y", "alpha_z"};

/// Reporting unit of state i ("arcsec", "m/s", "deg/h", "ug").
std::string_view stateUnit(int i);
/// Factor from SI (rad, m/s, rad/s, m/s^2) to the reporting unit of state i.
double stateScale(int i);
/// Index of a state name, or -1.
int stateIndex(std::string_view name);

}  // namespace starcal
