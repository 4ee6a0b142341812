// SPDX-License-Identifier: GPL-3.0-or-later
#include "receiver/imu_sequencer.h"

#include <cmath>
#include <cstdio>

namespace starcal::live {

namespace lk = starcal::link;

ImuSequencer::ImuSequencer(const Options& opt, LiveCounters& c, Hooks hooks)
    : opt_(opt), c_(c), hooks_(std::move(hooks)) {}

void ImuSequencer::status(StatusEvent::Severity sev, const std::string& code, const std::string& text) {
  if (hooks_.status) hooks_.status(sev, code, text);
}

void ImuSequencer::onFrame(const lk::Frame& f, const lk::Verdict& v, std::int64_t rx_ns) {
  const lk::FrameHeader& h = f.header;
  haveSource_ = true;
  source_ = h.source_id;
  timeBase_ = h.time_base;
  const bool restart = v.seq == lk::SeqEvent::First || v.seq == lk::SeqEvent::Reboot ||
                       v.seq == lk::SeqEvent::Restart || v.seq == lk::SeqEvent::Ignored || v.splitsTimeBase();
  if (restart || !started_) {
    releaseHeld(rx_ns, true);
    if (stopped_) return;
    started_ = true;
    next_ = h.sequence;
    held_.emplace(nextU_, Held{f, v, rx_ns});
    releaseHeld(rx_ns, false);
    return;
  }
  const std::int64_t u = nextU_ + lk::seqDelta(h.sequence, next_);
  if (u < nextU_) {
    ++c_.imu_late_discarded;
    status(StatusEvent::Severity::Warning, "imu_late_discarded",
           "IMU frame " + std::to_string(h.sequence) + " arrived after its slot was released: not used");
    return;
  }
  if (v.seq == lk::SeqEvent::Late) ++c_.imu_late_used;
  held_.emplace(u, Held{f, v, rx_ns});
  releaseHeld(rx_ns, false);
  return;
}

void ImuSequencer::releaseHeld(std::int64_t now, bool all) {
  while (!held_.empty() && !stopped_) {
    auto first = held_.begin();
    const bool inOrder = first->first == nextU_;
    if (!inOrder && !all && tsub(now, first->second.rx_ns) < opt_.reorderWindowNs &&
        held_.size() <= opt_.reorderMaxFrames)
      break;
    Held h = std::move(first->second);
    const std::int64_t u = first->first;
    held_.erase(first);
    nextU_ = u + 1;
    next_ = h.frame.header.sequence + 1;
    process(h.frame, h.verdict);
  }
}

void ImuSequencer::process(const lk::Frame& f, const lk::Verdict& v) {
  ++c_.imu_frames;
  const auto& b = std::get<lk::ImuBatch>(f.message);
  if (b.sample_period_ns > 0) periodNs_ = b.sample_period_ns;
  const bool split = v.splitsTimeBase() && v.seq != lk::SeqEvent::First;
  const double period = static_cast<double>(periodNs_);
  for (std::size_t i = 0; i < b.samples.size() && !stopped_; ++i) {
    const lk::ImuSample& w = b.samples[i];
    std::uint32_t flags = 0;
    if (w.status != 0) {
      flags |= imu_flag::kDeviceFault;
      ++c_.imu_device_faults;
      // The sensor says the value is wrong: judged by the verdict (imu_samples_faulty).
      constexpr std::uint32_t kWrong = lk::imu_status::kGyroFault | lk::imu_status::kAccelFault |
                                       lk::imu_status::kGyroSaturated | lk::imu_status::kAccelSaturated;
      if (w.status & kWrong) ++c_.imu_samples_faulty;
    }
    std::int64_t eng;
    if (!haveSample_) {
      offset_ = f.header.time_base == lk::time_base::kSimulation ? 0 : tsub(w.tov_ns, periodNs_);
      eng = tsub(w.tov_ns, offset_);
      flags |= imu_flag::kAssumedInterval;
      ImuSample s{static_cast<double>(eng) * 1e-9, period * 1e-9, w.dtheta_m, w.dvel_m};
      haveSample_ = true;
      lastTov_ = w.tov_ns;
      emitSample(s, flags);
      lastEng_ = eng;
      continue;
    }
    if (i == 0 && split) {
      eng = tadd(lastEng_, periodNs_);
      const std::int64_t step = tsub(tsub(w.tov_ns, lastTov_), periodNs_);
      offset_ = tsub(w.tov_ns, eng);
      flags |= imu_flag::kAssumedInterval;
      char buf[160];
      std::snprintf(buf, sizeof buf,
                    "IMU time base split (%s): step %.6f s; the interval across it is taken as %.3f ms",
                    v.seq == lk::SeqEvent::Reboot    ? "device reboot"
                    : v.seq == lk::SeqEvent::Restart ? "counter restart"
                                                     : "clock step",
                    static_cast<double>(step) * 1e-9, period * 1e-6);
      status(StatusEvent::Severity::Warning, "imu_time_split", buf);
      ImuSample s{static_cast<double>(eng) * 1e-9, period * 1e-9, w.dtheta_m, w.dvel_m};
      lastTov_ = w.tov_ns;
      emitSample(s, flags);
      lastEng_ = eng;
      continue;
    }
    const std::int64_t delta = tsub(w.tov_ns, lastTov_);
    if (delta <= 0) {
      ++c_.imu_out_of_order_samples;
      continue;
    }
    const std::int64_t missing = static_cast<std::int64_t>(std::llround(static_cast<double>(delta) / period)) - 1;
    if (missing >= 1) {
      if (missing > opt_.maxBridgeSamples) {
        char buf[200];
        std::snprintf(buf, sizeof buf,
                      "IMU gap of %lld samples (%.3f s) after t = %.3f s exceeds the bridge limit of %d samples",
                      static_cast<long long>(missing), static_cast<double>(missing) * period * 1e-9, lastT_,
                      opt_.maxBridgeSamples);
        stop(buf);
        return;
      }
      // The sample after the gap is here: interpolate the rates linearly between the last one
      // before and this one (a constant rate or a ramp is then exact), and say how uncertain
      // that is: for a rate step at a uniformly random point of the gap (a turn starting) the
      // interpolated angle is off by a uniform error of +-half the change times the gap, whose
      // sigma is the change times the gap over sqrt(12).
      const double dtAfter = period * 1e-9;
      const Vec3 rateThetaAfter = w.dtheta_m / dtAfter, rateVelAfter = w.dvel_m / dtAfter;
      const Vec3 rate0 = lastRateTheta_, vel0 = lastRateVel_;
      const Vec3 rateSigma = (rateThetaAfter - rate0) / std::sqrt(12.0);
      for (std::int64_t k = 0; k < missing; ++k) {
        const std::int64_t e = tadd(lastEng_, periodNs_);
        const double dt = period * 1e-9;
        const double fr = static_cast<double>(k + 1) / static_cast<double>(missing + 1);
        const Vec3 rt = rate0 + fr * (rateThetaAfter - rate0), rv = vel0 + fr * (rateVelAfter - vel0);
        ImuSample s{static_cast<double>(e) * 1e-9, dt, rt * dt, rv * dt};
        emitSample(s, imu_flag::kBridged, rateSigma);
        lastRateTheta_ = rate0;
        lastRateVel_ = vel0;
        lastEng_ = e;
        lastTov_ += periodNs_;
        ++c_.imu_samples_bridged;
      }
      ++c_.imu_gaps_bridged;
      char buf[160];
      std::snprintf(buf, sizeof buf, "IMU gap of %lld samples (%.3f s) bridged by interpolating the rates",
                    static_cast<long long>(missing), static_cast<double>(missing) * period * 1e-9);
      status(StatusEvent::Severity::Warning, "imu_gap_bridged", buf);
    }
    eng = tadd(lastEng_, tsub(w.tov_ns, lastTov_));
    // dt on the TAI scale when the IMU clock is fitted to TAI (a clock r ppm fast counts r ppm
    // too many ns); engine time stays on the device clock, as star times are mapped onto it.
    double dt = static_cast<double>(eng - lastEng_) * 1e-9;
    if (const ClockFit* fit = haveSource_ && hooks_.taiClock ? hooks_.taiClock(source_, timeBase_) : nullptr) {
      dt /= 1.0 + fit->rateErrorPpm() * 1e-6;
      ++c_.imu_samples_tai_rate;
    } else if (opt_.imuClockPpm && timeBase_ == lk::time_base::kDevice) {
      // No fit (no TIME_SYNC, or it is being re-established): the rate the operator stated.
      dt /= 1.0 + *opt_.imuClockPpm * 1e-6;
      ++c_.imu_samples_stated_rate;
    }
    ImuSample s{static_cast<double>(eng) * 1e-9, dt, w.dtheta_m, w.dvel_m};
    lastTov_ = w.tov_ns;
    emitSample(s, flags);
    lastEng_ = eng;
  }
}

void ImuSequencer::emitSample(const ImuSample& s, std::uint32_t flags, const Vec3& rateSigma) {
  if (!(flags & imu_flag::kBridged)) ++c_.imu_samples;
  if (s.dt > 0) {
    lastRateTheta_ = s.dtheta / s.dt;
    lastRateVel_ = s.dvel / s.dt;
  }
  lastT_ = s.t;
  delay_.push_back(ImuEvent{s, flags, rateSigma});
  releaseDelayed(false);
}

void ImuSequencer::releaseDelayed(bool all) {
  // A sample waits until the IMU is maxStarLatency past it: every star list (and STAR_DEFINE)
  // of its time that is at most that late has come by then, whatever the order of arrival, and
  // is applied exactly at its time of validity. The price: the engine runs maxStarLatency behind
  // the link. (Releasing earlier when a later star list has come fails for reordered lists.)
  const std::int64_t budget = static_cast<std::int64_t>(std::llround(opt_.maxStarLatency * 1e9));
  const std::int64_t newest = static_cast<std::int64_t>(std::llround(lastT_ * 1e9));
  while (!delay_.empty()) {
    const std::int64_t t = static_cast<std::int64_t>(std::llround(delay_.front().sample.t * 1e9));
    if (!all && tsub(newest, t) < budget) break;
    const ImuEvent e = delay_.front();
    delay_.pop_front();
    if (hooks_.release) hooks_.release(e);
  }
}

void ImuSequencer::stop(const std::string& reason) {
  if (stopped_) return;
  stopped_ = true;
  stopReason_ = reason;
  held_.clear();
  releaseDelayed(true);  // what came before the fault is good data
  if (hooks_.stopped) hooks_.stopped(reason);
}

}  // namespace starcal::live
