// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file sky_test_util.h
/// Small helpers shared by the sky tests.
#include <QString>

#include <fstream>
#include <string>

#include "error.h"
#include "sky/catalog.h"
#include "units.h"

namespace skytest {

inline std::string sourceDir() { return STARCAL_SOURCE_DIR; }
inline std::string bundledPath() { return starcal::sky::bundledCatalogPath(sourceDir()); }
inline std::string dataPath(const std::string& name) { return sourceDir() + "/tests/sky/data/" + name; }
/// shared/ sits beside the work tree (and beside CI's clone).
inline std::string sharedBsc5Path() { return sourceDir() + "/../shared/catalog/bsc5.dat"; }
inline bool exists(const std::string& p) { return std::ifstream(p).good(); }

/// The message of the InputError f throws, or "" when it throws none.
template <class F>
QString inputErrorOf(F&& f) {
  try {
    f();
  } catch (const starcal::InputError& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

inline constexpr double kDeg = starcal::units::kDeg;
inline constexpr double kArcsec = starcal::units::kArcsec;
inline constexpr double kMas = starcal::units::kArcsec / 1000.0;

}  // namespace skytest
