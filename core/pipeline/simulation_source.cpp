// SPDX-License-Identifier: GPL-3.0-or-later
#include "pipeline/simulation_source.h"

namespace starcal::live {

SimulationSource::SimulationSource(const Scenario& sc, std::uint64_t seed, SampleGrouping grouping,
                                   std::unique_ptr<StarSource> source)
    : sim_(sc, seed, std::move(source)),
      imuTruth_(std::make_shared<const ImuErrors>(sim_.truth().imu)),
      grouping_(grouping) {}

TruthEvent SimulationSource::truthNow() const {
  TruthEvent t;
  t.t = sim_.time();
  t.C_n_m = sim_.trueAttitude();
  t.gyroBias = sim_.gyroBiasNow();
  t.accelBias = sim_.accelBiasNow();
  t.installation = sim_.truth().installation;
  t.imu = imuTruth_;
  return t;
}

bool SimulationSource::next(Event& out) {
  if (q_.empty() && !done_) {
    ImuSample s;
    if (!sim_.next(s)) {
      done_ = true;
      q_.push_back(truthNow());
    } else {
      ++emitted_;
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
  ++emitted_;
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
  ++emitted_;
  eventsAfter(s, after);
  return true;
}

bool SimulationSource::nextBatch(EventBatch& b, const BatchHints& h) {
  b.samples.clear();
  b.events.clear();
  b.grouping = SampleGrouping::Single;
  b.sampleEnd = false;
  if (h.group && grouping_ == SampleGrouping::Block && q_.empty()) {
    // The samples up to the next star frame, velocity reference or history row, as one block; the
    // events after the last one follow it.
    b.grouping = SampleGrouping::Block;
    ImuSample s;
    while (b.samples.size() < kMaxBlock && nextImu(s, b.events)) {
      b.samples.push_back(s);
      if (!b.events.empty() || s.t >= h.rowDueAt) break;
    }
    b.sampleEnd = !b.samples.empty();
    return b.sampleEnd || !b.events.empty();  // the final truth alone, once
  }
  if (!nextSample(b.events)) return false;
  const auto* a = b.events.size() == 1 ? std::get_if<ImuEvent>(&b.events[0]) : nullptr;
  b.sampleEnd = std::holds_alternative<ImuEvent>(b.events[0]);
  // Two samples at once when the first (an odd one) has nothing after it and no history row falls
  // on it (docs/algorithm.md, "Sample pairs").
  if (a && h.group && grouping_ == SampleGrouping::Pair && emitted_ % 2 == 1 && !(a->sample.t >= h.rowDueAt) &&
      nextSample(second_)) {
    if (const auto* c = std::get_if<ImuEvent>(&second_[0])) {
      b.grouping = SampleGrouping::Pair;
      b.samples = {a->sample, c->sample};
      b.events.assign(std::make_move_iterator(second_.begin() + 1), std::make_move_iterator(second_.end()));
    } else {
      for (Event& e : second_) b.events.push_back(std::move(e));  // the final truth
    }
  }
  return true;
}

}  // namespace starcal::live
