// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file states.h
/// Every state StarCal can estimate, declared once (kAllStates): its name as it appears in every
/// file, the unit it is reported in outside the core, the factor from SI, and its group. The
/// paper's 15 states X = [phi^n, dV^n, eps^m, nabla^m, alpha] come first; a scenario's model
/// adds the whole IMU model (docs/algorithm.md, "The whole IMU model"): the gyro scale factors and
/// misalignments Kg (9), the accelerometer's Ka (6, lower triangular), and the optional gyro
/// g-sensitivity (9), accelerometer size effect (6), gyro-accelerometer time skew (1), and the
/// star-minus-IMU time offset (1). A StateLayout is the chosen set, in the order of kAllStates.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "units.h"

namespace starcal {

inline constexpr int kNumStates = 15;  ///< the paper's states, always the first of every layout
using StateVec = Eigen::Matrix<double, kNumStates, 1>;
using StateMat = Eigen::Matrix<double, kNumStates, kNumStates>;

/// The most states a layout holds (every term on), and the filter's vectors and matrices over a
/// layout: sized at run time, never beyond kMaxStates, so they live on the stack (no allocation per
/// update). Results (estimates, history rows) are Eigen::VectorXd of the layout's size.
inline constexpr int kMaxStates = 47;
using StateVecX = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxStates, 1>;
using StateMatX = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxStates, kMaxStates>;

enum StateBlock : int { kPhi = 0, kDv = 3, kEps = 6, kNabla = 9, kAlpha = 12 };

/// One state: name, reporting unit, factor SI -> unit, group key and label.
struct StateInfo {
  std::string_view name;
  std::string_view unit;
  double scale;                 ///< reporting value = SI value * scale
  std::string_view group;       ///< "phi", "dV", "eps", "nabla", "alpha", "Kg", "Ka", "gsens", "lever", ...
  std::string_view groupLabel;  ///< for a user: "gyro scale factor and misalignment", ...
  /// Initial 1-sigma (SI) of the states beyond the paper's 15 when the scenario states neither the
  /// error nor filter.p0 (a tactical-grade IMU); 0 for the paper's 15, whose P0 the scenario sets.
  double sigma0 = 0.0;
};

namespace detail {
inline constexpr StateInfo st(std::string_view n, std::string_view u, double s, std::string_view g, std::string_view l,
                              double sigma0 = 0.0) {
  return StateInfo{n, u, s, g, l, sigma0};
}
inline constexpr double kAs = 1.0 / units::kArcsec;              // rad -> arcsec
inline constexpr double kDh = 1.0 / units::kDegPerHour;          // rad/s -> deg/h
inline constexpr double kUg = 1.0 / units::kMicroG;              // m/s^2 -> ug
inline constexpr double kDhg = units::kG0 / units::kDegPerHour;  // rad/s per m/s^2 -> deg/h/g
inline constexpr std::string_view kGa = "gyro scale factor and misalignment";
inline constexpr std::string_view kAa = "accelerometer scale factor and misalignment";
inline constexpr std::string_view kGs = "gyro g-sensitivity";
inline constexpr std::string_view kLv = "accelerometer size effect";
}  // namespace detail

/// Every state, in layout order. Kg_ij: gyro i's output per unit rate about j (diagonal: scale
/// factor error, ppm; off-diagonal: misalignment, arcsec). Ka_ij likewise (lower triangular: the
/// accelerometer triad defines the IMU frame m). gsens_ij: gyro i's output per specific force along
/// j. lever_ij: the i accelerometer's position relative to the x accelerometer, component j.
/// time_skew: accelerometer time minus gyro time; time_offset: star time minus IMU time.
inline constexpr std::array<StateInfo, kMaxStates> kAllStates = {
    detail::st("phi_E", "arcsec", detail::kAs, "phi", "attitude error"),
    detail::st("phi_N", "arcsec", detail::kAs, "phi", "attitude error"),
    detail::st("phi_U", "arcsec", detail::kAs, "phi", "attitude error"),
    detail::st("dV_E", "m/s", 1.0, "dV", "velocity error"),
    detail::st("dV_N", "m/s", 1.0, "dV", "velocity error"),
    detail::st("dV_U", "m/s", 1.0, "dV", "velocity error"),
    detail::st("eps_x", "deg/h", detail::kDh, "eps", "gyro bias"),
    detail::st("eps_y", "deg/h", detail::kDh, "eps", "gyro bias"),
    detail::st("eps_z", "deg/h", detail::kDh, "eps", "gyro bias"),
    detail::st("nabla_x", "ug", detail::kUg, "nabla", "accelerometer bias"),
    detail::st("nabla_y", "ug", detail::kUg, "nabla", "accelerometer bias"),
    detail::st("nabla_z", "ug", detail::kUg, "nabla", "accelerometer bias"),
    detail::st("alpha_x", "arcsec", detail::kAs, "alpha", "star sensor installation error"),
    detail::st("alpha_y", "arcsec", detail::kAs, "alpha", "star sensor installation error"),
    detail::st("alpha_z", "arcsec", detail::kAs, "alpha", "star sensor installation error"),
    detail::st("Kg_xx", "ppm", 1e6, "Kg", detail::kGa, 100e-6),
    detail::st("Kg_xy", "arcsec", detail::kAs, "Kg", detail::kGa, 100.0 * units::kArcsec),
    detail::st("Kg_xz", "arcsec", detail::kAs, "Kg", detail::kGa, 100.0 * units::kArcsec),
    detail::st("Kg_yx", "arcsec", detail::kAs, "Kg", detail::kGa, 100.0 * units::kArcsec),
    detail::st("Kg_yy", "ppm", 1e6, "Kg", detail::kGa, 100e-6),
    detail::st("Kg_yz", "arcsec", detail::kAs, "Kg", detail::kGa, 100.0 * units::kArcsec),
    detail::st("Kg_zx", "arcsec", detail::kAs, "Kg", detail::kGa, 100.0 * units::kArcsec),
    detail::st("Kg_zy", "arcsec", detail::kAs, "Kg", detail::kGa, 100.0 * units::kArcsec),
    detail::st("Kg_zz", "ppm", 1e6, "Kg", detail::kGa, 100e-6),
    detail::st("Ka_xx", "ppm", 1e6, "Ka", detail::kAa, 100e-6),
    detail::st("Ka_yx", "arcsec", detail::kAs, "Ka", detail::kAa, 100.0 * units::kArcsec),
    detail::st("Ka_yy", "ppm", 1e6, "Ka", detail::kAa, 100e-6),
    detail::st("Ka_zx", "arcsec", detail::kAs, "Ka", detail::kAa, 100.0 * units::kArcsec),
    detail::st("Ka_zy", "arcsec", detail::kAs, "Ka", detail::kAa, 100.0 * units::kArcsec),
    detail::st("Ka_zz", "ppm", 1e6, "Ka", detail::kAa, 100e-6),
    detail::st("gsens_xx", "deg/h/g", detail::kDhg, "gsens", detail::kGs, 0.1 * units::kDegPerHour / units::kG0),
    detail::st("gsens_xy", "deg/h/g", detail::kDhg, "gsens", detail::kGs, 0.1 * units::kDegPerHour / units::kG0),
    detail::st("gsens_xz", "deg/h/g", detail::kDhg, "gsens", detail::kGs, 0.1 * units::kDegPerHour / units::kG0),
    detail::st("gsens_yx", "deg/h/g", detail::kDhg, "gsens", detail::kGs, 0.1 * units::kDegPerHour / units::kG0),
    detail::st("gsens_yy", "deg/h/g", detail::kDhg, "gsens", detail::kGs, 0.1 * units::kDegPerHour / units::kG0),
    detail::st("gsens_yz", "deg/h/g", detail::kDhg, "gsens", detail::kGs, 0.1 * units::kDegPerHour / units::kG0),
    detail::st("gsens_zx", "deg/h/g", detail::kDhg, "gsens", detail::kGs, 0.1 * units::kDegPerHour / units::kG0),
    detail::st("gsens_zy", "deg/h/g", detail::kDhg, "gsens", detail::kGs, 0.1 * units::kDegPerHour / units::kG0),
    detail::st("gsens_zz", "deg/h/g", detail::kDhg, "gsens", detail::kGs, 0.1 * units::kDegPerHour / units::kG0),
    detail::st("lever_yx", "cm", 100.0, "lever", detail::kLv, 0.01),
    detail::st("lever_yy", "cm", 100.0, "lever", detail::kLv, 0.01),
    detail::st("lever_yz", "cm", 100.0, "lever", detail::kLv, 0.01),
    detail::st("lever_zx", "cm", 100.0, "lever", detail::kLv, 0.01),
    detail::st("lever_zy", "cm", 100.0, "lever", detail::kLv, 0.01),
    detail::st("lever_zz", "cm", 100.0, "lever", detail::kLv, 0.01),
    detail::st("time_skew", "ms", 1e3, "time_skew", "gyro-accelerometer time skew", 1e-3),
    detail::st("time_offset", "ms", 1e3, "time_offset", "star-minus-IMU time offset", 0.05),
};

/// Where each block of kAllStates starts (global ids), and its length.
enum GlobalState : int {
  kGlobalKg = 15,
  kGlobalKa = 24,
  kGlobalGsens = 30,
  kGlobalLever = 39,
  kGlobalSkew = 45,
  kGlobalTimeOffset = 46,
};

namespace detail {
inline constexpr std::array<std::string_view, kNumStates> coreNames() {
  std::array<std::string_view, kNumStates> a{};
  for (int i = 0; i < kNumStates; ++i) a[static_cast<std::size_t>(i)] = kAllStates[static_cast<std::size_t>(i)].name;
  return a;
}
}  // namespace detail

/// The paper's state names as they appear in every file: phi_E ... alpha_z.
inline constexpr std::array<std::string_view, kNumStates> kStateNames = detail::coreNames();

/// Reporting unit of state i of the paper's 15 ("arcsec", "m/s", "deg/h", "ug").
std::string_view stateUnit(int i);
/// Factor from SI (rad, m/s, rad/s, m/s^2) to the reporting unit of state i.
double stateScale(int i);
/// Index of one of the paper's 15 state names, or -1.
int stateIndex(std::string_view name);

/// The terms of the IMU model a scenario switches on (bits of StateLayout::terms()).
namespace model_term {
inline constexpr unsigned kScaleMisalignment = 1u;  ///< Kg (9) and Ka (6): model "scale_misalignment"
inline constexpr unsigned kGSensitivity = 2u;       ///< gsens (9)
inline constexpr unsigned kSizeEffect = 4u;         ///< lever (6)
inline constexpr unsigned kTimeSkew = 8u;           ///< time_skew (1)
inline constexpr unsigned kTimeOffset = 16u;        ///< time_offset (1)
inline constexpr unsigned kAll = 31u;
}  // namespace model_term

/// The chosen state set: the paper's 15, then the blocks of the terms switched on, in the order of
/// kAllStates. A small value type (no allocation): copy it freely.
class StateLayout {
 public:
  /// The paper's 15 states.
  StateLayout() : StateLayout(0u) {}
  explicit StateLayout(unsigned terms);

  unsigned terms() const { return terms_; }
  bool has(unsigned term) const { return (terms_ & term) != 0; }
  int size() const { return size_; }
  /// States beyond the paper's 15.
  int extras() const { return size_ - kNumStates; }
  /// Where each block starts in this layout; -1 when it is not in it.
  int kg() const { return kg_; }
  int ka() const { return ka_; }
  int gsens() const { return gsens_; }
  int lever() const { return lever_; }
  int skew() const { return skew_; }
  int timeOffset() const { return offset_; }

  /// Global id (index into kAllStates) of state i of the layout.
  int id(int i) const;
  /// The state i of this layout, and where a global id sits in it (-1 when absent).
  const StateInfo& info(int i) const { return kAllStates[static_cast<std::size_t>(id(i))]; }
  int position(int globalId) const;
  std::string_view name(int i) const { return info(i).name; }
  std::string_view unit(int i) const { return info(i).unit; }
  double scale(int i) const { return info(i).scale; }
  std::string_view group(int i) const { return info(i).group; }
  /// Index of a state name in this layout, or -1 (not a state, or not in this layout).
  int index(std::string_view name) const;

  /// "paper" or "scale_misalignment" (the scenario's model), and the optional terms' names
  /// ("g_sensitivity, size_effect, time_skew, time_offset"), for messages.
  std::string modelName() const;
  std::string describe() const;

  bool operator==(const StateLayout& o) const { return terms_ == o.terms_; }
  bool operator!=(const StateLayout& o) const { return terms_ != o.terms_; }

 private:
  unsigned terms_ = 0;
  int size_ = kNumStates;
  int kg_ = -1, ka_ = -1, gsens_ = -1, lever_ = -1, skew_ = -1, offset_ = -1;
};

/// Global id of a state name (kAllStates), or -1.
int globalStateIndex(std::string_view name);

/// A value per state of kAllStates, indexed by global id (per-state sigma targets: they name any
/// state, whatever the layout; the paper's 15 have the same index in both).
using GlobalStateVec = Eigen::Matrix<double, kMaxStates, 1>;
/// The entries of a layout's states: out[i] = v[layout.id(i)].
Eigen::VectorXd onLayout(const StateLayout& layout, const GlobalStateVec& v);

/// v's first 15 entries, as the paper's state vector (v must hold at least 15).
template <typename V>
inline StateVec coreStates(const V& v) {
  return v.template head<kNumStates>();
}

}  // namespace starcal
