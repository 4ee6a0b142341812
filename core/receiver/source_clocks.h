// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file source_clocks.h
/// SourceClocks: each source's clock against TAI, one ClockFit per source fed with its TIME_SYNC
/// pairs (time_sync.h), with the warnings a LiveSession gives about them (outliers, resets, leap
/// seconds) and the "sources" of linkJson's "time_sync". A fit relates the clock of the time base
/// its TIME_SYNC headers carry; TAI and GPS time bases are related without one. Deterministic, no
/// I/O: the warnings go to the status function it is given.
#include <cstdint>
#include <functional>
#include <map>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "link/link_health.h"
#include "link/link_protocol.h"
#include "pipeline/events.h"
#include "receiver/time_sync.h"

namespace starcal::live {

/// Where the parts of a LiveSession say something to the operator (a StatusEvent at the IMU time).
using StatusFn = std::function<void(StatusEvent::Severity, const std::string& code, const std::string& text)>;

class SourceClocks {
 public:
  SourceClocks(const ClockFitOptions& opt, StatusFn status);

  /// A TIME_SYNC frame of source h.source_id with its health verdict v: a split of the TIME_SYNC
  /// stream (reboot, restart, step, time-base change) resets the source's fit; the pair enters the
  /// fit or is an outlier (warned), and its leap-second count is checked.
  void onTimeSync(const link::FrameHeader& h, const link::Verdict& v, const link::TimeSync& ts);
  /// A data stream of the source split its time base: a fitted relation is paused until the
  /// source's next TIME_SYNC pair.
  void suspend(std::uint8_t source);
  /// The fit relating the clock of (source, timeBase) to TAI now; nullptr when there is none, it
  /// is paused, its newest pair disagreed, or its pairs are on another time base.
  const ClockFit* usable(std::uint8_t source, std::uint8_t timeBase) const;
  /// TAI of time tov on the clock of (source, time base); false when not related to TAI.
  bool toTai(std::uint8_t source, std::uint8_t timeBase, std::int64_t tov, std::int64_t& tai) const;
  /// The inverse of toTai.
  bool fromTai(std::uint8_t source, std::uint8_t timeBase, std::int64_t tai, std::int64_t& tov) const;
  /// The "sources" array of linkJson's "time_sync": one object per source that sent TIME_SYNC.
  nlohmann::json sourcesJson() const;

 private:
  struct Source {
    ClockFit fit;
    std::uint64_t pairs = 0, outliers = 0, restarts = 0, resets = 0, leapMismatches = 0, warnings = 0;
    std::uint8_t timeBase = 0;  // header time base of its TIME_SYNC frames (the clock device_ns is on)
    std::uint8_t reference = 0;
    std::uint32_t accuracyNs = 0xFFFFFFFFu;
    std::int8_t taiMinusUtc = 0;
    bool suspended = false;  // a data stream of the source split: wait for the next pair
    bool leapWarned = false, dubiousWarned = false;
    std::int8_t leapWarnedValue = 0;
  };
  void warn(Source& s, const std::string& code, const std::string& text);

  ClockFitOptions opt_;
  StatusFn status_;
  std::map<std::uint8_t, Source> sources_;
};

}  // namespace starcal::live
