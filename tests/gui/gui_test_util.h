// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file gui_test_util.h
/// What the GUI tests share.
#include "scenario.h"
#include "units.h"

namespace starcal::gui::test {

/// paper-group1 with a 60 s plan: 20 s hold, a 90 deg heading turn at 15 deg/s, hold to 60 s
/// (three steps).
inline Scenario shortScenario() {
  Scenario sc = Scenario::preset("paper-group1");
  Plan p;
  Segment h1, r, h2;
  h1.duration = 20.0;
  r.type = SegmentType::Rotate;
  r.axisName = "z";
  r.axis = Vec3::UnitZ();
  r.rate = 15 * units::kDeg;
  r.duration = 6.0;
  h2.until = 60.0;
  p.segments = {h1, r, h2};
  sc.plan = p;
  return sc;
}

}  // namespace starcal::gui::test
