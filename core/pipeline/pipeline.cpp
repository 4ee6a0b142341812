// SPDX-License-Identifier: GPL-3.0-or-later
#include "pipeline/pipeline.h"

#include <algorithm>
#include <cmath>

namespace starcal::live {

Pipeline::Pipeline(EngineFeeder& feeder, const Plan& plan, const PipelineRows& rows, const TruthSource* truth)
    : feeder_(feeder),
      traj_(plan),
      rec_(rows.historyInterval, rows.maxHistoryRows, rows.keepInnovations, rows.onRow, rows.onInnovation),
      truthSrc_(truth) {}

void Pipeline::addObserver(EventObserver& o) { observers_.push_back(&o); }

bool Pipeline::singles() const {
  return std::any_of(observers_.begin(), observers_.end(),
                     [](const EventObserver* o) { return o->needsSingleSamples(); });
}

std::int64_t Pipeline::pump(DataSource& src, std::int64_t maxSamples) {
  std::int64_t fed = 0;
  BatchHints hints;
  while (fed < maxSamples) {
    // Samples go in groups only to an aligned engine that nobody watches sample by sample, and a
    // group ends where a history row is due (so rows fall where single samples put them).
    hints.group = feeder_.aligned() && !singles();
    hints.rowDueAt = rec_.keepsRows() ? rec_.dueAt() : std::numeric_limits<double>::infinity();
    if (!src.nextBatch(batch_, hints)) break;
    fed += static_cast<std::int64_t>(batch_.samples.size());
    for (const Event& e : batch_.events)
      if (std::holds_alternative<ImuEvent>(e)) ++fed;
    feedBatch(batch_);
  }
  return fed;
}

void Pipeline::feedBatch(const EventBatch& b) {
  if (!b.samples.empty()) {
    if (pending_) pushRow();
    const std::size_t n = b.samples.size();
    if (b.grouping == SampleGrouping::Pair && n == 2)
      feeder_.onImuPair(ImuEvent{b.samples[0], 0}, ImuEvent{b.samples[1], 0});
    else
      feeder_.onImuBlock(b.samples.data(), n);
    for (EventObserver* o : observers_) o->onSamples(b.samples.data(), n, feeder_);
    afterImu(b.samples[n - 1].t, b.samples[n - 1].dt);
  }
  for (const Event& e : b.events) feed(e);
  // A source that knows the truth now (a simulation) ends its batches with a sample's last event:
  // the row is taken now, with that truth (the next sample moves the truth on).
  if (b.sampleEnd && truthSrc_ && feeder_.aligned() && rec_.due(lastT_)) pushRow();
}

void Pipeline::afterImu(double t, double dt) {
  lastT_ = t;
  lastDt_ = dt;
  if (truthSrc_ || !rec_.keepsRows() || !feeder_.aligned() || pending_) return;
  // With truth on the link, rows are due at the truth messages (their attitude is exact only at
  // their own time); without, every interval of engine time.
  const bool truthFlows = truth_ && t - lastTruthT_ <= 2.0 * rec_.interval();
  if (rec_.due(t) && !truthFlows) pending_ = true;
}

void Pipeline::feed(const Event& e) {
  const auto* im = std::get_if<ImuEvent>(&e);
  // A row shows the state after a sample and the star and velocity updates that fall on it, so
  // (without a truth source) it is taken just before the next sample is fed.
  if (pending_ && im) pushRow();
  feeder_.onEvent(e);
  if (const auto* st = std::get_if<StarEvent>(&e); st && feeder_.tookStarUpdate())
    rec_.stars(st->frame, feeder_.lastStarUpdate());
  for (EventObserver* o : observers_) o->onEvent(e, feeder_);
  if (im) {
    afterImu(im->sample.t, im->sample.dt);
  } else if (const auto* te = std::get_if<TruthEvent>(&e)) {
    truth_ = *te;
    lastTruthT_ = te->t;
    if (!truthSrc_ && rec_.keepsRows() && feeder_.aligned() && !pending_) {
      const double t = feeder_.engine().time();
      if (rec_.due(t) && std::abs(te->t - t) <= 0.5 * lastDt_) pending_ = true;
    }
  }
}

void Pipeline::finish() {
  if (pending_) pushRow();
}

void Pipeline::takeRow(double t) {
  HistoryRow r = row();
  r.t = t;
  rec_.row(r);
}

void Pipeline::pushRow() {
  pending_ = false;
  rec_.row(row());
}

HistoryRow Pipeline::row() const {
  const CalibrationEngine& eng = feeder_.engine();
  const Estimate est = eng.estimate();
  HistoryRow r;
  r.t = est.t;
  r.est = est.x;
  r.sigma = est.sigma;
  r.estExtra = est.xExtra;
  r.sigmaExtra = est.sigmaExtra;
  std::optional<TruthEvent> tr;
  if (truthSrc_)
    tr = truthSrc_->truthNow();
  else if (truth_ && std::abs(truth_->t - est.t) <= 0.5 * lastDt_ + 1e-9)
    tr = truth_;
  if (tr)
    r.truth = truthVector(eng.attitude(), tr->C_n_m, eng.velocity(), tr->gyroBias, tr->accelBias, tr->installation);
  else
    r.truth.setConstant(std::numeric_limits<double>::quiet_NaN());
  if (est.layout.extras() > 0) r.truthExtra = truthExtra(est.layout, tr ? tr->imu.get() : nullptr);
  // The segment of the last sample (a simulation's rows) or of the engine's time (a receiver's, as
  // before the one loop: the engine's time is 0 between an alignment and the next sample).
  const double ts = truthSrc_ ? lastT_ : est.t;
  r.segment = std::max(0, traj_.segmentAt(std::max(0.0, ts - 0.5 * lastDt_)));
  return r;
}

RunResult Pipeline::result(bool cancelled) const {
  RunResult r = feeder_.result();
  r.cancelled = cancelled;
  const std::optional<TruthEvent> tr = truthSrc_ ? std::optional<TruthEvent>(truthSrc_->truthNow()) : truth_;
  if (tr) {
    const CalibrationEngine& eng = feeder_.engine();
    r.finalTruth =
        truthVector(eng.attitude(), tr->C_n_m, eng.velocity(), tr->gyroBias, tr->accelBias, tr->installation);
  } else {
    r.finalTruth.setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  if (r.layout.extras() > 0) r.finalTruthExtra = truthExtra(r.layout, tr ? tr->imu.get() : nullptr);
  r.history = rec_.history();
  r.innovations = rec_.innovations();
  r.spans = traj_.spans();
  return r;
}

}  // namespace starcal::live
