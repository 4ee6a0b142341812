// SPDX-License-Identifier: GPL-3.0-or-later
#include "guidance/guidance_observer.h"

#include <cstdio>

#include "earth.h"
#include "observability.h"

namespace starcal::live {

GuidanceObserver::GuidanceObserver(const Plan& plan, MessageLog& log) : log_(log) {
  try {
    guidance_.emplace(plan);
  } catch (const std::exception& e) {
    message(0.0, StatusEvent::Severity::Warning, "guidance", std::string("no guidance: ") + e.what());
  }
}

void GuidanceObserver::message(double t, StatusEvent::Severity s, const std::string& code, const std::string& text) {
  log_.add(StatusEvent{t, s, code, text});
}

void GuidanceObserver::onEvent(const Event& e, const EngineFeeder& f) {
  const auto* im = std::get_if<ImuEvent>(&e);
  if (!im || !guidance_) return;
  const ImuSample& s = im->sample;
  if (f.aligningRate()) {
    // Not aligned yet (this sample went to the alignment): take out the mean static rate (Earth
    // rate and drift) instead.
    const Vec3 dth = s.dtheta - *f.aligningRate() * s.dt;
    for (const StepCheck& c : guidance_->onImu(s.t, dth, s.dt)) {
      if (!c.ok) ++stepWarnings_;
      message(s.t, c.ok ? StatusEvent::Severity::Info : StatusEvent::Severity::Warning,
              c.ok ? "step_ok" : "step_not_as_planned", c.text);
    }
    return;
  }
  const CalibrationEngine& eng = f.engine();
  guidance_->setAttitude(eng.attitude());
  // The gyros also see the Earth's rotation (15 deg/h): take it out before checking the plan.
  const Vec3 dth = s.dtheta - eng.attitude().transpose() * earthRateN(eng.config().site) * s.dt;
  for (const StepCheck& c : guidance_->onImu(s.t, dth, s.dt)) {
    if (!c.ok) ++stepWarnings_;
    message(s.t, c.ok ? StatusEvent::Severity::Info : StatusEvent::Severity::Warning,
            c.ok ? "step_ok" : "step_not_as_planned", c.text);
    const GuidanceState g = guidance_->state(s.t);
    if ((!g.next.empty() || g.step + 1 < g.stepCount) && c.step + 1 < g.stepCount) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "step %d/%d in %.0f s: ", c.step + 2, g.stepCount,
                    guidance_->startsIn(c.step + 1, s.t));
      message(s.t, StatusEvent::Severity::Info, "next_step",
              buf + guidance_->instructionNow(static_cast<std::size_t>(c.step + 1)));
    }
  }
}

void ObservabilityMessenger::onEvent(const Event& e, const EngineFeeder& f) {
  const auto* im = std::get_if<ImuEvent>(&e);
  if (!im || f.aligningRate() || im->sample.t < next_) return;
  next_ += interval_;
  std::string weak;
  for (const ObservabilityStatus& s : observabilityStatus(f.sigma0(), f.engine().estimate().sigma))
    if (!s.observable && s.state >= kEps) weak += (weak.empty() ? "" : "; ") + s.text;
  if (!weak.empty()) log_.add(StatusEvent{im->sample.t, StatusEvent::Severity::Info, "observability", weak});
}

}  // namespace starcal::live
