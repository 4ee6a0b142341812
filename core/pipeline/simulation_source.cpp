// SPDX-License-Identifier: GPL-3.0-or-later
#include "pipeline/simulation_source.h"

namespace starcal::live {

SimulationSource::SimulationSource(const Scenario& sc, std::uint64_t seed) : sim_(sc, seed) {}

TruthEvent SimulationSource::truthNow() const {
  TruthEvent t;
  t.t = sim_.time();
  t.C_n_m = sim_.trueAttitude();
  t.gyroBias = sim_.gyroBiasNow();
  t.accelBias = sim_.accelBiasNow();
  t.installation = sim_.truth().installation;
  return t;
}

bool SimulationSource::next(Event& out) {
  if (q_.empty() && !done_) {
    ImuSample s;
    if (!sim_.next(s)) {
      done_ = true;
      q_.push_back(truthNow());
    } else {
      q_.push_back(ImuEvent{s, 0});
      std::vector<Event> after;  // empty (no allocation) for most samples
      eventsAfter(s, after);
      for (Event& e : after) q_.push_back(std::move(e));
    }
  }
  if (q_.empty()) return false;
  out = std::move(q_.front());
  q_.pop_front();
  return true;
}

bool SimulationSource::nextSample(std::vector<Event>& out) {
  out.clear();
  if (!q_.empty() || done_) {
    // Events left by next(): hand them over in order.
    Event e;
    if (!next(e)) return false;
    out.push_back(std::move(e));
    while (!q_.empty()) {
      out.push_back(std::move(q_.front()));
      q_.pop_front();
    }
    return true;
  }
  // The same events as next() would queue, built in place (no queue round trip per sample).
  ImuSample s;
  if (!sim_.next(s)) {
    done_ = true;
    out.emplace_back(truthNow());
    return true;
  }
  out.emplace_back(std::in_place_type<ImuEvent>, ImuEvent{s, 0});
  eventsAfter(s, out);
  return true;
}

void SimulationSource::eventsAfter(const ImuSample& s, std::vector<Event>& out) {
  if (sim_.starFrameDue()) {
    StarFrame f = sim_.starFrame();
    if (sim_.scenario().filter.starNoise)
      for (auto& m : f.stars) m.sigmaX = m.sigmaY = *sim_.scenario().filter.starNoise;
    out.emplace_back(std::in_place_type<StarEvent>, StarEvent{std::move(f), {}, std::nullopt});
    out.emplace_back(truthNow());
  }
  if (sim_.velocityDue())
    out.emplace_back(std::in_place_type<VelocityEvent>,
                     VelocityEvent{s.t, sim_.velocityReference(), sim_.scenario().zeroVelocitySigma});
}

bool SimulationSource::nextImu(ImuSample& s, std::vector<Event>& after) {
  if (done_) return false;
  if (!sim_.next(s)) {
    done_ = true;
    after.emplace_back(truthNow());
    return false;
  }
  eventsAfter(s, after);
  return true;
}

}  // namespace starcal::live
