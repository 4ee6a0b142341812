// SPDX-License-Identifier: GPL-3.0-or-later
#include "receiver/source_clocks.h"

#include <cstdio>

#include <nlohmann/json.hpp>

namespace starcal::live {

using nlohmann::json;
namespace lk = starcal::link;

SourceClocks::SourceClocks(const ClockFitOptions& opt, StatusFn status) : opt_(opt), status_(std::move(status)) {}

void SourceClocks::suspend(std::uint8_t source) {
  if (auto it = sources_.find(source); it != sources_.end() && it->second.fit.ready()) it->second.suspended = true;
}

void SourceClocks::warn(Source& s, const std::string& code, const std::string& text) {
  ++s.warnings;
  status_(StatusEvent::Severity::Warning, code, text);
}

void SourceClocks::onTimeSync(const lk::FrameHeader& h, const lk::Verdict& v, const lk::TimeSync& ts) {
  auto [it, inserted] = sources_.try_emplace(h.source_id, Source{ClockFit(opt_)});
  Source& s = it->second;
  char buf[256];
  if (!inserted && v.splitsTimeBase() && v.seq != lk::SeqEvent::First && s.fit.ready()) {
    s.fit.reset();
    ++s.resets;
    std::snprintf(buf, sizeof buf,
                  "source %u: clock relation to TAI reset (%s); re-established from the next TIME_SYNC pairs",
                  h.source_id,
                  v.seq == lk::SeqEvent::Reboot                ? "device reboot"
                  : v.seq == lk::SeqEvent::Restart             ? "counter restart"
                  : v.clock == lk::ClockEvent::TimeBaseChanged ? "time-base change"
                                                               : "clock step");
    warn(s, "time_sync_reset", buf);
  }
  s.timeBase = h.time_base;
  s.reference = ts.reference;
  s.accuracyNs = ts.accuracy_ns;
  s.taiMinusUtc = ts.tai_minus_utc_s;
  s.suspended = false;
  ++s.pairs;
  const PairResult r = s.fit.add(ts);
  if (r.kind == PairResult::Kind::Outlier) {
    ++s.outliers;
    std::snprintf(
        buf, sizeof buf,
        "source %u: TIME_SYNC pair (PPS %u) disagrees with the clock fit by %.3f us (tolerance %.3f us): not used",
        h.source_id, ts.pps_counter, r.residualNs * 1e-3, r.toleranceNs * 1e-3);
    warn(s, "time_sync_outlier", buf);
  } else if (r.kind == PairResult::Kind::Restarted) {
    ++s.outliers;
    ++s.restarts;
    std::snprintf(
        buf, sizeof buf,
        "source %u: %d consecutive TIME_SYNC pairs agree with each other but not with the clock fit (by %.6f s): "
        "the clock relation changed without an announced step; fit restarted from them",
        h.source_id, opt_.restartAfterOutliers, r.residualNs * 1e-9);
    warn(s, "time_sync_reset", buf);
  }
  if (r.leapMismatch) {
    ++s.leapMismatches;
    if (!s.leapWarned || s.leapWarnedValue != ts.tai_minus_utc_s) {
      s.leapWarned = true;
      s.leapWarnedValue = ts.tai_minus_utc_s;
      std::snprintf(buf, sizeof buf,
                    "source %u: device says TAI-UTC = %d s, the leap-second table (ERFA) says %d s at that date",
                    h.source_id, ts.tai_minus_utc_s, r.tableTaiMinusUtc);
      warn(s, "leap_seconds", buf);
    }
  }
  if (r.leapTableDubious && !s.dubiousWarned) {
    s.dubiousWarned = true;
    std::snprintf(buf, sizeof buf,
                  "source %u: the date of its TIME_SYNC is past the reliable range of ERFA's leap-second table: "
                  "check that no leap second was announced since",
                  h.source_id);
    status_(StatusEvent::Severity::Info, "leap_second_table", buf);
  }
}

const ClockFit* SourceClocks::usable(std::uint8_t source, std::uint8_t timeBase) const {
  const auto it = sources_.find(source);
  if (it == sources_.end()) return nullptr;
  const Source& s = it->second;
  // The pairs relate the clock of their header's time base; a disagreeing newest pair or a
  // split data stream pauses the relation until the next pair settles it.
  if (!s.fit.ready() || s.suspended || s.fit.pendingOutliers() > 0 || s.timeBase != timeBase) return nullptr;
  return &s.fit;
}

bool SourceClocks::toTai(std::uint8_t source, std::uint8_t tb, std::int64_t tov, std::int64_t& tai) const {
  if (tb == lk::time_base::kTai) {
    tai = tov;
    return true;
  }
  if (tb == lk::time_base::kGps) {
    tai = tov + kGpsToTaiNs;
    return true;
  }
  const ClockFit* fit = usable(source, tb);
  if (!fit) return false;
  tai = fit->toTai(tov);
  return true;
}

bool SourceClocks::fromTai(std::uint8_t source, std::uint8_t tb, std::int64_t tai, std::int64_t& tov) const {
  if (tb == lk::time_base::kTai) {
    tov = tai;
    return true;
  }
  if (tb == lk::time_base::kGps) {
    tov = tai - kGpsToTaiNs;
    return true;
  }
  const ClockFit* fit = usable(source, tb);
  if (!fit) return false;
  tov = fit->toDevice(tai);
  return true;
}

json SourceClocks::sourcesJson() const {
  json sources = json::array();
  for (const auto& [id, s] : sources_) {
    json e = {{"source", id},
              {"time_base", s.timeBase},
              {"pairs", s.pairs},
              {"pairs_in_fit", s.fit.size()},
              {"fitted", s.fit.ready()},
              {"drift_ppm", s.fit.rateErrorPpm()},
              {"residual_rms_ns", s.fit.residualRmsNs()},
              {"reference", timeReferenceName(s.reference)},
              {"tai_minus_utc_s", s.taiMinusUtc},
              {"outliers", s.outliers},
              {"restarts", s.restarts},
              {"resets", s.resets},
              {"leap_second_mismatches", s.leapMismatches},
              {"warnings", s.warnings}};
    e["a_ns"] = s.fit.ready() ? json(s.fit.offsetNs()) : json(nullptr);
    e["at_device_ns"] = s.fit.ready() ? json(s.fit.referenceDeviceNs()) : json(nullptr);
    e["accuracy_ns"] = s.accuracyNs == 0xFFFFFFFFu ? json(nullptr) : json(s.accuracyNs);
    sources.push_back(e);
  }
  return sources;
}

}  // namespace starcal::live
