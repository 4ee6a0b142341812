// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file star_reference.h
/// Where the receiver gets a star's reference direction r_n. A star tracker sends, per star, a
/// catalogue id and the measured direction u_s; the filter also needs the star's direction in
/// n at the frame time, which comes from a catalogue and the sky model.
///
/// For StarCal's simulated device the "catalogue" is the simulation itself:
/// SimulatedSkyReference runs the same scenario's star source with the same seed (a mirror
/// Simulator) and answers with the direction that star had there. The link protocol stays
/// unchanged (no reference directions on the wire, as with a real tracker), and a device that
/// lies about u_s is still caught by the filter's innovation gate.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>

#include "scenario.h"
#include "simulator.h"

namespace starcal::live {

class StarReferenceProvider {
 public:
  virtual ~StarReferenceProvider() = default;
  /// Reference direction in n (unit) of star `id` of catalogue code `catalogue`
  /// (link::catalogue) at engine time t, s; nothing when the star is unknown.
  virtual std::optional<Vec3> direction(std::uint8_t catalogue, std::int64_t id, double t) = 0;
};

/// The simulated device's sky: a mirror Simulator (same scenario, same seed) stepped up to
/// the asked time. Stars are remembered as inertial directions, so a star asked for at another
/// time is rotated to it (exact at the time the mirror saw it). Queries should come in roughly
/// increasing time; the mirror never steps back.
class SimulatedSkyReference : public StarReferenceProvider {
 public:
  SimulatedSkyReference(const Scenario& sc, std::uint64_t seed);
  std::optional<Vec3> direction(std::uint8_t catalogue, std::int64_t id, double t) override;
  const Simulator& mirror() const { return sim_; }

 private:
  struct Known {
    double t;   // time the mirror saw it
    Vec3 r_n;   // direction at t
    Vec3 r_i;   // inertial direction
  };
  void advanceTo(double t);
  Simulator sim_;
  std::map<std::int64_t, Known> stars_;
};

}  // namespace starcal::live
