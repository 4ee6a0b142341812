// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file receiver_test_util.h
/// Shared by tests and benches of the receiver path: a short plan with turns about two axes, and a
/// simulated device played straight into a LivePipeline (no socket, no pacing).
#include <cstdint>
#include <vector>

#include "receiver/live_pipeline.h"
#include "simdevice/sim_device.h"
#include "units.h"

namespace starcal::testutil {

/// paper-group1 on a 177 s plan: hold 30 s, z 90 deg at 10 deg/s, hold 40, x 90, hold 40, z 90,
/// hold 40 (every calibrated state observable).
inline Scenario turnsPlan177() {
  Scenario sc = Scenario::preset("paper-group1");
  Plan p;
  auto hold = [](double d) {
    Segment g;
    g.duration = d;
    return g;
  };
  auto turn = [](const char* axis, const Vec3& a) {
    Segment g;
    g.type = SegmentType::Rotate;
    g.axisName = axis;
    g.axis = a;
    g.rate = 10 * units::kDeg;
    g.duration = 9.0;
    return g;
  };
  p.segments = {hold(30), turn("z", Vec3::UnitZ()), hold(40), turn("x", Vec3::UnitX()),
                hold(40), turn("z", Vec3::UnitZ()), hold(40)};
  sc.plan = p;
  return Scenario::fromJson(sc.toJson(), "scenario");
}

/// Every frame of dev into p, one chunk per SimDevice::next (receipt times 1 ms apart), then finish.
inline void playInto(live::SimDevice& dev, live::LivePipeline& p) {
  std::vector<live::OutFrame> frames;
  std::vector<std::uint8_t> buf;
  std::int64_t rxNs = 0;
  while (dev.next(frames)) {
    buf.clear();
    for (const auto& f : frames) buf.insert(buf.end(), f.bytes.begin(), f.bytes.end());
    frames.clear();
    p.apply(live::RecordKind::Stream, rxNs += 1'000'000, buf.data(), buf.size());
  }
  p.finish();
}

}  // namespace starcal::testutil
