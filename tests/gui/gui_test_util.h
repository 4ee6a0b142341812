// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file gui_test_util.h
/// What the GUI tests share.
#include <cstdio>
#include <fstream>
#include <string>

#include "scenario.h"
#include "simulator.h"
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

/// Device logs of a simulation of sc with seed: an IMU table (t, increments in StarCal's axes, the
/// KF-GINS header) and a star table of unidentified spots (t, code 0, id 0, unit vector, 1").
/// Returns the number of star frames written.
inline int writeSimulatedLogs(const Scenario& sc, std::uint64_t seed, const std::string& imuPath,
                              const std::string& starPath) {
  Simulator sim(sc, seed);
  std::string imu = "t[s] dtheta_x[rad] dtheta_y[rad] dtheta_z[rad] dv_x[m/s] dv_y[m/s] dv_z[m/s]\n";
  std::string stars = "t[s] code id u_x u_y u_z sigma[arcsec]\n";
  ImuSample smp;
  char buf[256];
  int frames = 0;
  while (sim.next(smp)) {
    std::snprintf(buf, sizeof buf, "%.2f %.17g %.17g %.17g %.17g %.17g %.17g\n", smp.t, smp.dtheta.x(), smp.dtheta.y(),
                  smp.dtheta.z(), smp.dvel.x(), smp.dvel.y(), smp.dvel.z());
    imu += buf;
    if (!sim.starFrameDue()) continue;
    const StarFrame f = sim.starFrame();
    for (const StarMeasurement& m : f.stars) {
      std::snprintf(buf, sizeof buf, "%.2f 0 0 %.17g %.17g %.17g 1\n", f.t, m.r_s.x(), m.r_s.y(), m.r_s.z());
      stars += buf;
    }
    ++frames;
  }
  std::ofstream(imuPath) << imu;
  std::ofstream(starPath) << stars;
  return frames;
}

}  // namespace starcal::gui::test
