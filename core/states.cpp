// SPDX-License-Identifier: GPL-3.0-or-later
#include "states.h"

#include "units.h"

namespace starcal {

std::string_view stateUnit(int i) {
  if (i < 3) return "arcsec";
  if (i < 6) return "m/s";
  if (i < 9) return "deg/h";
  if (i < 12) return "ug";
  return "arcsec";
}

double stateScale(int i) {
  if (i < 3) return 1.0 / units::kArcsec;
  if (i < 6) return 1.0;
  if (i < 9) return 1.0 / units::kDegPerHour;
  if (i < 12) return 1.0 / units::kMicroG;
  return 1.0 / units::kArcsec;
}

int stateIndex(std::string_view name) {
  for (int i = 0; i < kNumStates; ++i)
    if (kStateNames[i] == name) return i;
  return -1;
}

}  // namespace starcal
