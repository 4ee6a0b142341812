// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file plan_test_util.h
/// Plans written in a line, shared by the observability tests (tst_observability,
/// tst_checkranking): a hold, a turn about a body axis at a rate for a time, and a preset with
/// its plan replaced.
#include <utility>
#include <vector>

#include "scenario.h"
#include "units.h"

namespace starcal::test {

inline Segment hold(double d) {
  Segment s;
  s.type = SegmentType::Hold;
  s.duration = d;
  return s;
}

inline Segment rot(const char* axis, double rateDeg, double dur) {
  Segment s;
  s.type = SegmentType::Rotate;
  s.axisName = axis;
  s.axis = axis[0] == 'x' ? Vec3::UnitX() : axis[0] == 'y' ? Vec3::UnitY() : Vec3::UnitZ();
  s.rate = rateDeg * units::kDeg;
  s.duration = dur;
  return s;
}

inline Scenario withPlan(const char* preset, std::vector<Segment> segs, Euler start = {}) {
  Scenario sc = Scenario::preset(preset);
  sc.plan.segments = std::move(segs);
  sc.plan.initialAttitude = start;
  return sc;
}

}  // namespace starcal::test
