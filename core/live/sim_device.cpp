// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim_device.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "scenario.h"
#include "time_sync.h"
#include "units.h"

namespace starcal::live {

namespace lk = starcal::link;
using nlohmann::json;

json InjectedFaults::toJson() const {
  return {{"frames", frames},         {"sent", sent},           {"dropped", dropped},
          {"duplicated", duplicated}, {"reordered", reordered}, {"corrupted", corrupted},
          {"bad_stars", badStars},    {"clock_jumps", clockJumps}, {"imu_dropped", imuDropped},
          {"imu_corrupted", imuCorrupted}};
}

SimDevice::SimDevice(const Scenario& sc, std::uint64_t seed, SimDeviceOptions opt)
    : sim_(sc, seed),
      opt_(opt),
      enc_(opt.sourceId, lk::time_base::kSimulation, lk::flag::kSimulated),
      starEnc_(opt.starClock.starSourceId, lk::time_base::kDevice, lk::flag::kSimulated),
      rng_(Rng::deriveSeed(opt.faults.seed, 99)),
      syncRng_(Rng::deriveSeed(opt.faults.seed, 98)) {
  if (opt_.batch < 1 || opt_.batch > 50) throw InputError("simdevice: batch must be 1..50 samples");
  if (opt_.starClock.separate && opt_.starClock.starSourceId == opt_.sourceId)
    throw InputError("simdevice: the star sensor's source id must differ from the IMU's");
  if (!std::isfinite(opt_.starClock.offset) || !std::isfinite(opt_.starClock.driftPpm) || std::abs(opt_.starClock.driftPpm) > 1e4)
    throw InputError("simdevice: star clock offset and drift must be finite, |drift| <= 10000 ppm");
  {
    double u1 = 0, u2 = 0;
    parseUtc(sc.epochUtc, u1, u2, "scenario.epoch_utc");
    taiEpochNs_ = taiNsFromUtcJd(u1, u2);
    taiMinusUtc_ = static_cast<std::int8_t>(taiMinusUtcAt(taiEpochNs_));
    // The first PPS edge: the first whole TAI second at or after t = 0.
    const std::int64_t sub = ((taiEpochNs_ % 1'000'000'000) + 1'000'000'000) % 1'000'000'000;
    nextSync_ = sub == 0 ? 0.0 : static_cast<double>(1'000'000'000 - sub) * 1e-9;
  }
  duration_ = static_cast<double>(sim_.sampleCount()) * sim_.dt();
  jumpAt_ = opt_.faults.clockJumpAt >= 0 ? opt_.faults.clockJumpAt : 0.5 * duration_;
  starCatalogue_ = sim_.scenario().star.mode == StarMode::Catalog ? lk::catalogue::kBsc : lk::catalogue::kDevice;
  batch_.sample_period_ns = static_cast<std::uint32_t>(std::llround(sim_.dt() * 1e9));
  batch_.time_mode = lk::ImuTimeMode::OffsetFromHeader;
}

std::int64_t SimDevice::tov(double t) const { return static_cast<std::int64_t>(std::llround(t * 1e9)) + shift_; }

std::int64_t SimDevice::starTov(double t) const {
  if (!opt_.starClock.separate) return tov(t);
  const StarClockOptions& c = opt_.starClock;
  // offset + (1 + drift) t in ns, the drift term separately so t * 1e9 stays exact.
  return static_cast<std::int64_t>(std::llround(t * 1e9)) + std::llround((c.offset + c.driftPpm * 1e-6 * t) * 1e9) + shift_;
}

void SimDevice::sendTimeSyncs(std::vector<OutFrame>& out, double tEdge) {
  const std::int64_t tai = taiEpochNs_ + static_cast<std::int64_t>(std::llround(tEdge * 1e9));
  auto pair = [&](std::int64_t device) {
    lk::TimeSync ts;
    ts.device_ns = device + static_cast<std::int64_t>(std::llround(opt_.timeSyncJitterNs * syncRng_.normal()));
    ts.tai_ns = tai;
    ts.pps_counter = ppsCount_;
    ts.accuracy_ns = opt_.timeSyncAccuracyNs;
    ts.reference = 1;  // GNSS
    ts.tai_minus_utc_s = taiMinusUtc_;
    return ts;
  };
  lk::TimeSync imu = pair(tov(tEdge));
  sendFrame(out, tEdge, imu, imu.device_ns);
  if (opt_.starClock.separate) {
    lk::TimeSync st = pair(starTov(tEdge));
    sendFrame(out, tEdge, st, st.device_ns, true);
  }
  ++ppsCount_;
}

bool SimDevice::faultsAllowed(double t) const {
  if (t > duration_ - opt_.faults.quietTail) return false;
  if (opt_.faults.clockJump && std::abs(t - jumpAt_) < 1.5) return false;
  return true;
}

void SimDevice::sendFrame(std::vector<OutFrame>& out, double t, const lk::Message& m, std::optional<std::int64_t> tv,
                          bool fromStar) {
  const std::uint8_t type = static_cast<std::uint8_t>(lk::messageType(m));
  const std::size_t stream = type + (fromStar ? 256u : 0u);
  std::uint8_t extra = 0;
  if (t < 1.0) extra |= lk::flag::kRebooted;
  if (discPending_[stream]) {
    extra |= lk::flag::kTimeDiscontinuity;
    discPending_[stream] = false;
  }
  OutFrame f;
  f.t = t;
  f.type = type;
  (fromStar ? starEnc_ : enc_).append(f.bytes, m, extra, tv);
  ++inj_.frames;
  const FaultOptions& fo = opt_.faults;
  // A held-back frame goes out after the next one of its stream; it is counted as reordered
  // only when that one arrives (not dropped, not corrupted): otherwise it is simply in order.
  auto put = [&](OutFrame&& fr, bool arrives = true) {
    ++inj_.sent;
    out.push_back(std::move(fr));
    if (heldBack_[stream]) {
      if (arrives) ++inj_.reordered;
      ++inj_.sent;
      out.push_back(std::move(*heldBack_[stream]));
      heldBack_[stream].reset();
    }
  };
  if (!faultsAllowed(t) || (extra & lk::flag::kTimeDiscontinuity)) {
    put(std::move(f));
    return;
  }
  const double u = rng_.uniform();
  double acc = fo.drop;
  if (u < acc) {
    ++inj_.dropped;
    if (type == 0x01) ++inj_.imuDropped;
    // a held-back frame still goes out after this (missing) one
    if (heldBack_[stream]) {
      ++inj_.sent;
      out.push_back(std::move(*heldBack_[stream]));
      heldBack_[stream].reset();
    }
    return;
  }
  if (u < (acc += fo.duplicate)) {
    ++inj_.duplicated;
    OutFrame copy = f;
    put(std::move(f));
    ++inj_.sent;
    out.push_back(std::move(copy));
    return;
  }
  if (u < (acc += fo.reorder) && !heldBack_[stream]) {
    heldBack_[stream] = std::move(f);
    return;
  }
  bool arrives = true;
  if (u >= acc && u < acc + fo.corrupt) {
    arrives = false;
    ++inj_.corrupted;
    if (type == 0x01) ++inj_.imuCorrupted;
    const std::size_t pos = 2 + static_cast<std::size_t>(rng_.uniform() * static_cast<double>(f.bytes.size() - 2));
    f.bytes[std::min(pos, f.bytes.size() - 1)] ^= static_cast<std::uint8_t>(1u << static_cast<int>(rng_.uniform() * 8.0));
  }
  put(std::move(f), arrives);
}

void SimDevice::flushBatch(std::vector<OutFrame>& out) {
  if (batch_.samples.empty()) return;
  sendFrame(out, lastT_, batch_);
  batch_.samples.clear();
}

bool SimDevice::next(std::vector<OutFrame>& out) {
  if (done_) return false;
  ImuSample s;
  while (true) {
    if (!sim_.next(s)) {
      flushBatch(out);
      if (opt_.sendTruth && lastT_ > lastTruthT_) {
        lk::SimTruth tr;
        tr.q_n_m = Quat(sim_.trueAttitude());
        tr.gyro_bias_m = sim_.truth().gyroBias;
        tr.accel_bias_m = sim_.truth().accelBias;
        tr.install_alpha = sim_.truth().installation;
        sendFrame(out, lastT_, tr, tov(lastT_));
      }
      for (auto& h : heldBack_)
        if (h) {
          ++inj_.sent;
          out.push_back(std::move(*h));
          h.reset();
        }
      done_ = true;
      return true;
    }
    if (opt_.faults.clockJump && !jumped_ && s.t >= jumpAt_ - 0.5 * sim_.dt()) {
      flushBatch(out);
      jumped_ = true;
      shift_ += static_cast<std::int64_t>(std::llround(*opt_.faults.clockJump * 1e9));
      ++inj_.clockJumps;
      std::fill(discPending_.begin(), discPending_.end(), true);
    }
    lastT_ = s.t;
    if (opt_.sendTimeSync && s.t >= nextSync_ - 0.5 * sim_.dt()) {
      sendTimeSyncs(out, nextSync_);
      nextSync_ += 1.0;
    }
    if (s.t >= nextInfo_ - 0.5 * sim_.dt()) {
      nextInfo_ += 10.0;
      lk::DeviceInfo di;
      di.kind = lk::device_kind::kSimulator;
      di.name = "starcal-simdevice";
      di.firmware_version = "scenario=" + sim_.scenario().name;
      sendFrame(out, s.t, di, tov(s.t));
    }
    lk::ImuSample w;
    w.tov_ns = tov(s.t);
    w.dtheta_m = s.dtheta;
    w.dvel_m = s.dvel;
    batch_.samples.push_back(w);
    bool flushed = false;
    if (sim_.starFrameDue()) {
      flushBatch(out);
      flushed = true;
      const StarFrame f = sim_.starFrame();
      lk::StarList sl;
      const bool fromStar = opt_.starClock.separate;
      sl.frame_counter = static_cast<std::uint32_t>((fromStar ? starEnc_ : enc_).nextSequence(0x02));
      sl.exposure_mid_ns = starTov(f.t);
      sl.exposure_ns = 100'000'000;
      const bool bad = !f.stars.empty() && faultsAllowed(s.t) && rng_.uniform() < opt_.faults.badStars;
      const std::size_t badIdx = bad ? static_cast<std::size_t>(rng_.uniform() * static_cast<double>(f.stars.size())) % f.stars.size() : 0;
      for (std::size_t i = 0; i < f.stars.size(); ++i) {
        const StarMeasurement& m = f.stars[i];
        lk::StarObs o;
        o.catalogue_id = static_cast<std::uint32_t>(m.id);
        o.catalogue = starCatalogue_;
        o.u_s = m.r_s;
        if (bad && i == badIdx) {
          Vec3 perp = m.r_s.cross(Vec3::UnitX());
          if (perp.norm() < 1e-3) perp = m.r_s.cross(Vec3::UnitY());
          o.u_s = (axisAngle(perp.normalized(), 0.5 * units::kDeg) * m.r_s).normalized();
          ++inj_.badStars;
        }
        o.sigma_rad = static_cast<float>(m.sigmaX);
        o.magnitude = 5.0f;
        o.flags = lk::star_flag::kIdentified;
        sl.stars.push_back(o);
      }
      sendFrame(out, s.t, sl, std::nullopt, fromStar);
      if (opt_.sendTruth) nextTruth_ = s.t - 1e-9;  // a truth with every star frame
    }
    if (opt_.sendTruth && s.t >= nextTruth_ - 0.5 * sim_.dt()) {
      if (!flushed) flushBatch(out);
      flushed = true;
      nextTruth_ = s.t + opt_.truthInterval;
      lastTruthT_ = s.t;
      lk::SimTruth tr;
      tr.q_n_m = Quat(sim_.trueAttitude());
      tr.gyro_bias_m = sim_.truth().gyroBias;
      tr.accel_bias_m = sim_.truth().accelBias;
      tr.install_alpha = sim_.truth().installation;
      sendFrame(out, s.t, tr, tov(s.t));
    }
    if (s.t >= nextStatus_ - 0.5 * sim_.dt()) {
      nextStatus_ += 1.0;
      lk::DeviceStatus st;
      st.temperature_degC = 25.0f;
      st.uptime_s = static_cast<std::uint32_t>(s.t);
      sendFrame(out, s.t, st, tov(s.t));
    }
    if (static_cast<int>(batch_.samples.size()) >= opt_.batch) {
      flushBatch(out);
      flushed = true;
    }
    if (flushed) return true;
  }
}

}  // namespace starcal::live
