// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim_device.h"

#include <cmath>

#include <nlohmann/json.hpp>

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
      rng_(Rng::deriveSeed(opt.faults.seed, 99)) {
  if (opt_.batch < 1 || opt_.batch > 50) throw InputError("simdevice: batch must be 1..50 samples");
  duration_ = static_cast<double>(sim_.sampleCount()) * sim_.dt();
  jumpAt_ = opt_.faults.clockJumpAt >= 0 ? opt_.faults.clockJumpAt : 0.5 * duration_;
  starCatalogue_ = sim_.scenario().star.mode == StarMode::Catalog ? lk::catalogue::kBsc : lk::catalogue::kDevice;
  batch_.sample_period_ns = static_cast<std::uint32_t>(std::llround(sim_.dt() * 1e9));
  batch_.time_mode = lk::ImuTimeMode::OffsetFromHeader;
}

std::int64_t SimDevice::tov(double t) const { return static_cast<std::int64_t>(std::llround(t * 1e9)) + shift_; }

bool SimDevice::faultsAllowed(double t) const {
  if (t > duration_ - opt_.faults.quietTail) return false;
  if (opt_.faults.clockJump && std::abs(t - jumpAt_) < 1.5) return false;
  return true;
}

void SimDevice::sendFrame(std::vector<OutFrame>& out, double t, const lk::Message& m, std::optional<std::int64_t> tv) {
  const std::uint8_t type = static_cast<std::uint8_t>(lk::messageType(m));
  std::uint8_t extra = 0;
  if (t < 1.0) extra |= lk::flag::kRebooted;
  if (discPending_[type]) {
    extra |= lk::flag::kTimeDiscontinuity;
    discPending_[type] = false;
  }
  OutFrame f;
  f.t = t;
  f.type = type;
  enc_.append(f.bytes, m, extra, tv);
  ++inj_.frames;
  const FaultOptions& fo = opt_.faults;
  auto put = [&](OutFrame&& fr) {
    ++inj_.sent;
    out.push_back(std::move(fr));
    if (heldBack_[type]) {  // the frame held back goes after the next one of its stream
      ++inj_.sent;
      out.push_back(std::move(*heldBack_[type]));
      heldBack_[type].reset();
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
    if (heldBack_[type]) {
      ++inj_.sent;
      out.push_back(std::move(*heldBack_[type]));
      heldBack_[type].reset();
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
  if (u < (acc += fo.reorder) && !heldBack_[type]) {
    ++inj_.reordered;
    heldBack_[type] = std::move(f);
    return;
  }
  if (u >= acc && u < acc + fo.corrupt) {
    ++inj_.corrupted;
    if (type == 0x01) ++inj_.imuCorrupted;
    const std::size_t pos = 2 + static_cast<std::size_t>(rng_.uniform() * static_cast<double>(f.bytes.size() - 2));
    f.bytes[std::min(pos, f.bytes.size() - 1)] ^= static_cast<std::uint8_t>(1u << static_cast<int>(rng_.uniform() * 8.0));
  }
  put(std::move(f));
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
      sl.frame_counter = static_cast<std::uint32_t>(enc_.nextSequence(0x02));
      sl.exposure_mid_ns = tov(f.t);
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
      sendFrame(out, s.t, sl);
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
