// SPDX-License-Identifier: GPL-3.0-or-later
#include "states.h"

namespace starcal {

std::string_view stateUnit(int i) { return kAllStates[static_cast<std::size_t>(i)].unit; }

double stateScale(int i) { return kAllStates[static_cast<std::size_t>(i)].scale; }

int stateIndex(std::string_view name) {
  for (int i = 0; i < kNumStates; ++i)
    if (kStateNames[static_cast<std::size_t>(i)] == name) return i;
  return -1;
}

int globalStateIndex(std::string_view name) {
  for (int i = 0; i < kMaxStates; ++i)
    if (kAllStates[static_cast<std::size_t>(i)].name == name) return i;
  return -1;
}

StateLayout::StateLayout(unsigned terms) : terms_(terms & model_term::kAll) {
  int n = kNumStates;
  auto add = [&](unsigned term, int len, int& at) {
    if (!has(term)) return;
    at = n;
    n += len;
  };
  int kgka = -1;
  add(model_term::kScaleMisalignment, 15, kgka);
  if (kgka >= 0) {
    kg_ = kgka;
    ka_ = kgka + 9;
  }
  add(model_term::kGSensitivity, 9, gsens_);
  add(model_term::kSizeEffect, 6, lever_);
  add(model_term::kTimeSkew, 1, skew_);
  add(model_term::kTimeOffset, 1, offset_);
  size_ = n;
}

int StateLayout::id(int i) const {
  if (i < kNumStates) return i;
  if (kg_ >= 0 && i < kg_ + 15) return kGlobalKg + (i - kg_);
  if (gsens_ >= 0 && i >= gsens_ && i < gsens_ + 9) return kGlobalGsens + (i - gsens_);
  if (lever_ >= 0 && i >= lever_ && i < lever_ + 6) return kGlobalLever + (i - lever_);
  if (i == skew_) return kGlobalSkew;
  return kGlobalTimeOffset;
}

int StateLayout::position(int g) const {
  if (g < 0) return -1;
  if (g < kNumStates) return g;
  if (g < kGlobalGsens) return kg_ >= 0 ? kg_ + (g - kGlobalKg) : -1;
  if (g < kGlobalLever) return gsens_ >= 0 ? gsens_ + (g - kGlobalGsens) : -1;
  if (g < kGlobalSkew) return lever_ >= 0 ? lever_ + (g - kGlobalLever) : -1;
  if (g == kGlobalSkew) return skew_;
  if (g == kGlobalTimeOffset) return offset_;
  return -1;
}

int StateLayout::index(std::string_view name) const { return position(globalStateIndex(name)); }

Eigen::VectorXd onLayout(const StateLayout& layout, const GlobalStateVec& v) {
  Eigen::VectorXd out(layout.size());
  for (int i = 0; i < layout.size(); ++i) out[i] = v[layout.id(i)];
  return out;
}

std::string StateLayout::modelName() const {
  return has(model_term::kScaleMisalignment) ? "scale_misalignment" : "paper";
}

std::string StateLayout::describe() const {
  std::string s = modelName() + " (" + std::to_string(size_) + " states";
  if (has(model_term::kGSensitivity)) s += ", g_sensitivity";
  if (has(model_term::kSizeEffect)) s += ", size_effect";
  if (has(model_term::kTimeSkew)) s += ", time_skew";
  if (has(model_term::kTimeOffset)) s += ", time_offset";
  return s + ")";
}

}  // namespace starcal
