// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file hostile_test_util.h
/// Shared by the hostile-input tests (tst_hostile, tst_hostile2, tst_hostile_cli): the message of
/// an InputError, files written and read whole, finiteness of a state, paper-group1 on one hold.
#include <QString>
#include <QTemporaryDir>

#include <cmath>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>

#include "error.h"
#include "scenario.h"

namespace starcal::testutil {

/// The message of the InputError f throws, or "" (no InputError; other exceptions propagate).
inline QString inputErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

/// Writes text to d/name; returns the path.
inline std::string writeText(const QTemporaryDir& d, const char* name, const std::string& text) {
  const std::string p = d.filePath(name).toStdString();
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

inline std::string readAll(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

inline bool allFinite(const StateVec& v) {
  for (int i = 0; i < kNumStates; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

/// paper-group1 with its plan replaced by one hold of `seconds` (0: the paper's plan).
inline Scenario holdScenario(double seconds) {
  Scenario sc = Scenario::preset("paper-group1");
  if (seconds > 0) {
    Plan p;
    Segment h;
    h.type = SegmentType::Hold;
    h.duration = seconds;
    p.segments = {h};
    sc.plan = p;
  }
  return sc;
}

}  // namespace starcal::testutil
