// SPDX-License-Identifier: GPL-3.0-or-later
#include "star_reference.h"

#include <cmath>

#include "live_events.h"

namespace starcal::live {

const char* severityName(StatusEvent::Severity s) {
  switch (s) {
    case StatusEvent::Severity::Info: return "info";
    case StatusEvent::Severity::Warning: return "warning";
    case StatusEvent::Severity::Error: return "error";
  }
  return "info";
}

SimulatedSkyReference::SimulatedSkyReference(const Scenario& sc, std::uint64_t seed) : sim_(sc, seed) {}

void SimulatedSkyReference::advanceTo(double t) {
  ImuSample s;
  while (sim_.time() < t - 0.25 * sim_.dt() && sim_.next(s)) {
    if (!sim_.starFrameDue()) continue;
    const StarFrame f = sim_.starFrame();
    const Mat3 C_i_n = sim_.C_n_i(f.t).transpose();
    for (const StarMeasurement& m : f.stars) stars_[m.id] = Known{f.t, m.r_n, C_i_n * m.r_n};
  }
}

std::optional<Vec3> SimulatedSkyReference::direction(std::uint8_t, std::int64_t id, double t) {
  advanceTo(t);
  auto it = stars_.find(id);
  if (it == stars_.end()) return std::nullopt;
  if (std::abs(it->second.t - t) < 1e-7) return it->second.r_n;
  return Vec3(sim_.C_n_i(t) * it->second.r_i);
}

}  // namespace starcal::live
