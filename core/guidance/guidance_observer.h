// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file guidance_observer.h
/// The operator's messages during a session, as observers of the event stream (pipeline/pipeline.h):
/// GuidanceObserver follows the plan (guidance.h) with the IMU's rates and says when a step was done
/// as planned and what comes next; ObservabilityMessenger says every so often which states are not
/// observable yet. Both read the engine through the feeder and write to the session's MessageLog.
#include <cstdint>
#include <optional>
#include <string>

#include "guidance/guidance.h"
#include "pipeline/pipeline.h"

namespace starcal::live {

class GuidanceObserver : public EventObserver {
 public:
  /// plan: the resolved plan the operator follows; log: where the messages go (not null).
  GuidanceObserver(const Plan& plan, MessageLog& log);
  void onEvent(const Event& e, const EngineFeeder& f) override;
  bool needsSingleSamples() const override { return true; }
  /// Null when the plan could not be followed (said once in the log).
  const Guidance* guidance() const { return guidance_ ? &*guidance_ : nullptr; }
  std::uint64_t stepWarnings() const { return stepWarnings_; }

 private:
  void message(double t, StatusEvent::Severity s, const std::string& code, const std::string& text);
  std::optional<Guidance> guidance_;
  MessageLog& log_;
  std::uint64_t stepWarnings_ = 0;
};

class ObservabilityMessenger : public EventObserver {
 public:
  /// interval: s of engine time between messages (> 0).
  ObservabilityMessenger(double interval, MessageLog& log) : interval_(interval), next_(interval), log_(log) {}
  void onEvent(const Event& e, const EngineFeeder& f) override;
  bool needsSingleSamples() const override { return true; }

 private:
  double interval_, next_;
  MessageLog& log_;
};

}  // namespace starcal::live
