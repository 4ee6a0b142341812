// SPDX-License-Identifier: GPL-3.0-or-later
#include "simdevice/sim_device.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include <nlohmann/json.hpp>

#include "receiver/time_sync.h"
#include "scenario.h"
#include "sky/catalog_source.h"
#include "sky/pointing.h"
#include "sky/sky_clock.h"
#include "stars/star_reference.h"
#include "units.h"

namespace starcal::live {

namespace lk = starcal::link;
using nlohmann::json;

json InjectedFaults::toJson() const {
  return {{"frames", frames},
          {"sent", sent},
          {"dropped", dropped},
          {"duplicated", duplicated},
          {"reordered", reordered},
          {"corrupted", corrupted},
          {"bad_stars", badStars},
          {"clock_jumps", clockJumps},
          {"imu_dropped", imuDropped},
          {"imu_corrupted", imuCorrupted},
          {"star_definitions", starDefinitions},
          {"attitude_frames", attitudeFrames},
          {"attitude_skipped", attitudeSkipped},
          {"star_frames_smeared", starFramesSmeared}};
}

bool RigOptions::any() const {
  return attitudeOffset.pitch != 0.0 || attitudeOffset.roll != 0.0 || attitudeOffset.yaw != 0.0 || jitterAngle != 0.0 ||
         jitterStart != 0.0 || startUtc.has_value();
}

namespace {

// Duration of a rotate_to turn by th (rad) with the profile Trajectory compiles (plan.cpp).
double turnDuration(double th, double w, const std::optional<double>& a) {
  if (!a) return th / w;
  if (th >= w * w / *a) return th / w + w / *a;
  return 2.0 * std::sqrt(th / *a);
}

}  // namespace

Scenario rigScenario(const Scenario& scIn, const RigOptions& rig, std::uint64_t seed) {
  const Euler& off = rig.attitudeOffset;
  if (!std::isfinite(off.pitch) || !std::isfinite(off.roll) || !std::isfinite(off.yaw))
    throw InputError("simdevice: the attitude offset must be finite");
  if (!(rig.jitterAngle >= 0.0 && rig.jitterAngle <= units::kPi) ||
      !(rig.jitterStart >= 0.0 && std::isfinite(rig.jitterStart)))
    throw InputError("simdevice: plan jitter must be 0..180 deg and a finite time >= 0");
  Scenario sc = scIn;
  if (rig.startUtc) {
    double u1 = 0, u2 = 0;
    parseUtc(*rig.startUtc, u1, u2, "simdevice start UTC");
    sc.epochUtc = *rig.startUtc;
  }
  // The rig computes its point_at turns against the sky it runs under, from the attitude it
  // believes it starts at (the nominal one).
  sky::resolvePointing(sc);
  const bool offset = off.pitch != 0.0 || off.roll != 0.0 || off.yaw != 0.0;
  if (!offset && rig.jitterAngle == 0.0 && rig.jitterStart == 0.0) return sc;

  const Plan nominal = sc.plan;
  const Trajectory nomTraj(nominal);
  const std::vector<SegmentSpan>& spans = nomTraj.spans();
  const std::size_t n = nominal.segments.size();
  // Two draws per rotation, angle then start, in plan order (drawn even when unused, so one
  // jitter does not change the other's values).
  Rng rng(Rng::deriveSeed(seed, 77));
  std::vector<double> dAngle(n, 0.0), dStart(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    if (nominal.segments[i].type == SegmentType::Hold) continue;
    dAngle[i] = rng.uniform(-1.0, 1.0) * rig.jitterAngle;
    dStart[i] = rng.uniform(-1.0, 1.0) * rig.jitterStart;
    if (i == 0 || nominal.segments[i - 1].type != SegmentType::Hold) dStart[i] = 0.0;
  }

  Plan out = nominal;
  out.segments.clear();
  out.initialAttitude = Euler{nominal.initialAttitude.pitch + off.pitch, nominal.initialAttitude.roll + off.roll,
                              nominal.initialAttitude.yaw + off.yaw};
  Mat3 Cnom = eulerToDcm(nominal.initialAttitude);  // where the rig believes it is
  Mat3 Ctrue = eulerToDcm(out.initialAttitude);     // where it is
  double t = 0.0;                                   // time in the rig's plan
  for (std::size_t i = 0; i < n; ++i) {
    Segment s = nominal.segments[i];
    switch (s.type) {
      case SegmentType::Hold: {
        double end = spans[i].end;
        if (i + 1 < n && nominal.segments[i + 1].type != SegmentType::Hold) end += dStart[i + 1];
        const double planned = spans[i].end - spans[i].start;
        const double len = std::max(end - t, 0.5 * planned);
        s.until.reset();
        s.duration = len;
        t += len;
        break;
      }
      case SegmentType::Rotate: {
        const double d0 = s.duration ? *s.duration : *s.angle / s.rate;
        const double th0 = s.rate * d0;  // signed, as planned
        const double mag = std::max(std::abs(th0) + dAngle[i], 0.5 * std::abs(th0));
        const double th = std::copysign(mag, th0);
        s.angle.reset();
        s.duration = th / s.rate;
        Cnom = Cnom * axisAngle(s.axis, th0);
        Ctrue = Ctrue * axisAngle(s.axis, th);
        t += *s.duration;
        break;
      }
      case SegmentType::RotateTo: {
        const Mat3 Ct = eulerToDcm(s.target);
        const Vec3 rv = dcmToRotvec(Cnom.transpose() * Ct);  // the body turn the plan asks for
        const double th0 = rv.norm();
        Cnom = Ct;
        if (th0 >= 1e-12) {
          // At most just under 180 deg: a longer turn would be flown the short way round.
          const double th = std::min(std::max(th0 + dAngle[i], 0.5 * th0), units::kPi - 1e-6);
          Ctrue = Ctrue * axisAngle(rv / th0, th);
          t += turnDuration(th, s.maxRate, s.maxAccel);
        }
        s.target = dcmToEuler(Ctrue);
        break;
      }
      case SegmentType::PointAt:
        throw InputError("simdevice: unresolved point_at segment");  // resolvePointing replaced them
    }
    out.segments.push_back(s);
  }
  out.validate();
  sc.plan = out;
  return sc;
}

SimDevice::SimDevice(const Scenario& scIn, std::uint64_t seed, SimDeviceOptions opt)
    : seed_(seed),
      sim_(rigScenario(scIn, opt.rig, seed), seed),
      opt_(opt),
      enc_(opt.sourceId, opt.imuClockPpm != 0.0 ? lk::time_base::kDevice : lk::time_base::kSimulation,
           lk::flag::kSimulated),
      starEnc_(opt.starClock.starSourceId, lk::time_base::kDevice, lk::flag::kSimulated),
      rng_(Rng::deriveSeed(opt.faults.seed, 99)),
      syncRng_(Rng::deriveSeed(opt.faults.seed, 98)),
      defRng_(Rng::deriveSeed(opt.faults.seed, 97)) {
  if (opt_.batch < 1 || opt_.batch > 50) throw InputError("simdevice: batch must be 1..50 samples");
  if (opt_.starClock.separate && opt_.starClock.starSourceId == opt_.sourceId)
    throw InputError("simdevice: the star sensor's source id must differ from the IMU's");
  if (!std::isfinite(opt_.starClock.offset) || !std::isfinite(opt_.starClock.driftPpm) ||
      std::abs(opt_.starClock.driftPpm) > 1e4)
    throw InputError("simdevice: star clock offset and drift must be finite, |drift| <= 10000 ppm");
  if (!(std::abs(opt_.imuClockPpm) <= 1e4))
    throw InputError("simdevice: the IMU clock rate error must be |ppm| <= 10000");
  if (!(opt_.starLatency >= 0.0 && opt_.starLatency <= 60.0))
    throw InputError("simdevice: star latency must be 0..60 s");
  const Scenario& sc = sim_.scenario();
  {
    taiEpochNs_ = sky::SkyClock(sc.epochUtc).epochTaiNs();
    taiMinusUtc_ = static_cast<std::int8_t>(taiMinusUtcAt(taiEpochNs_));
    // The first PPS edge: the first whole TAI second at or after t = 0.
    const std::int64_t sub = ((taiEpochNs_ % 1'000'000'000) + 1'000'000'000) % 1'000'000'000;
    nextSync_ = sub == 0 ? 0.0 : static_cast<double>(1'000'000'000 - sub) * 1e-9;
  }
  duration_ = static_cast<double>(sim_.sampleCount()) * sim_.dt();
  jumpAt_ = opt_.faults.clockJumpAt >= 0 ? opt_.faults.clockJumpAt : 0.5 * duration_;
  synthetic_ = sc.star.mode != StarMode::Catalog;
  batch_.sample_period_ns = static_cast<std::uint32_t>(std::llround(sim_.dt() * 1e9));
  batch_.time_mode = lk::ImuTimeMode::OffsetFromHeader;
}

std::int64_t SimDevice::tov(double t) const {
  // (1 + ppm 1e-6) t in ns, the rate term separately so t * 1e9 stays exact.
  std::int64_t v = static_cast<std::int64_t>(std::llround(t * 1e9)) + shift_;
  if (opt_.imuClockPpm != 0.0) v += static_cast<std::int64_t>(std::llround(opt_.imuClockPpm * 1e3 * t));
  return v;
}

std::pair<std::uint8_t, std::uint32_t> SimDevice::starCode(std::int64_t skyId) {
  if (synthetic_) return {lk::catalogue::kDefined, static_cast<std::uint32_t>(skyId)};
  if (auto it = codes_.find(skyId); it != codes_.end()) return it->second;
  std::pair<std::uint8_t, std::uint32_t> code{lk::catalogue::kDevice, static_cast<std::uint32_t>(skyId)};
  const auto* src = dynamic_cast<const sky::CatalogStarSource*>(&sim_.starSource());
  if (const sky::CatalogStar* st = src ? src->star(skyId) : nullptr) {
    // "HR<n>": the Bright Star number, sent under code 2.
    const std::string& id = st->id;
    if (id.size() > 2 && id.size() <= 12 && id[0] == 'H' && id[1] == 'R' &&
        std::all_of(id.begin() + 2, id.end(), [](char c) { return c >= '0' && c <= '9'; })) {
      const unsigned long long hr = std::stoull(id.substr(2));
      if (hr > 0 && hr <= std::numeric_limits<std::uint32_t>::max())
        code = {lk::catalogue::kBsc, static_cast<std::uint32_t>(hr)};
    }
  }
  codes_.emplace(skyId, code);
  return code;
}

json SimDevice::truthJson() const {
  using namespace units;
  const RunTruth& tr = sim_.truth();
  const Scenario& sc = sim_.scenario();
  auto arr = [](const Vec3& v, double unit) { return json::array({v.x() / unit, v.y() / unit, v.z() / unit}); };
  const Euler& e0 = sc.plan.initialAttitude;
  const Quat q0(eulerToDcm(e0));
  json rotations = json::array();
  const auto& spans = sim_.trajectory().spans();
  for (std::size_t i = 0; i < spans.size() && i < sc.plan.segments.size(); ++i) {
    const Segment& seg = sc.plan.segments[i];
    if (seg.type == SegmentType::Hold) continue;
    rotations.push_back({{"segment", i},
                         {"type", seg.type == SegmentType::Rotate ? "rotate" : "rotate_to"},
                         {"start_s", spans[i].start},
                         {"end_s", spans[i].end},
                         {"angle_deg", spans[i].angle / kDeg},
                         {"axis_m", arr(spans[i].axis, 1.0)}});
  }
  return {{"seed", seed_},
          {"gyro_bias_rad_s", arr(tr.gyroBias, 1.0)},
          {"gyro_bias_deg_h", arr(tr.gyroBias, kDegPerHour)},
          {"accel_bias_m_s2", arr(tr.accelBias, 1.0)},
          {"accel_bias_ug", arr(tr.accelBias, kMicroG)},
          {"install_alpha_rad", arr(tr.installation, 1.0)},
          {"install_alpha_arcsec", arr(tr.installation, kArcsec)},
          {"initial_attitude_deg", {{"pitch", e0.pitch / kDeg}, {"roll", e0.roll / kDeg}, {"yaw", e0.yaw / kDeg}}},
          {"initial_q_n_m", json::array({q0.w(), q0.x(), q0.y(), q0.z()})},
          {"epoch_utc", sc.epochUtc},
          {"scenario", sc.toJson()},  // the true motion and errors, loadable by starcal-cli run --scenario
          {"duration_s", duration_},
          {"imu_clock_ppm", opt_.imuClockPpm},
          {"star_latency_s", opt_.starLatency},
          {"star_output", opt_.starOutput == StarOutput::Attitude ? "attitude" : "vectors"},
          {"star_time_offset_s", opt_.starTimeOffset},
          {"rotations", rotations}};
}

std::int64_t SimDevice::starTov(double t) const {
  if (!opt_.starClock.separate) return tov(t);
  const StarClockOptions& c = opt_.starClock;
  // offset + (1 + drift) t in ns, the drift term separately so t * 1e9 stays exact.
  return static_cast<std::int64_t>(std::llround(t * 1e9)) + std::llround((c.offset + c.driftPpm * 1e-6 * t) * 1e9) +
         shift_;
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
  // STAR_DEFINE frames draw their faults from a stream of their own, so that the faults of all
  // other frames are the same with and without them.
  Rng& rng = type == static_cast<std::uint8_t>(lk::MsgType::StarDefine) ? defRng_ : rng_;
  const double u = rng.uniform();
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
  // A definition is not held back behind the next STAR_DEFINE (that may be many star lists
  // later): reordering models frames overtaking each other, not a definition arriving after use.
  if (u < (acc += fo.reorder) && !heldBack_[stream] && type != static_cast<std::uint8_t>(lk::MsgType::StarDefine)) {
    heldBack_[stream] = std::move(f);
    return;
  }
  bool arrives = true;
  if (u >= acc && u < acc + fo.corrupt) {
    arrives = false;
    ++inj_.corrupted;
    if (type == 0x01) ++inj_.imuCorrupted;
    const std::size_t pos = 2 + static_cast<std::size_t>(rng.uniform() * static_cast<double>(f.bytes.size() - 2));
    f.bytes[std::min(pos, f.bytes.size() - 1)] ^=
        static_cast<std::uint8_t>(1u << static_cast<int>(rng.uniform() * 8.0));
  }
  put(std::move(f), arrives);
}

void SimDevice::flushBatch(std::vector<OutFrame>& out) {
  if (batch_.samples.empty()) return;
  sendFrame(out, lastT_, batch_);
  batch_.samples.clear();
}

void SimDevice::releaseStars(std::vector<OutFrame>& out, double upTo) {
  const bool fromStar = opt_.starClock.separate;
  while (!pendingStars_.empty() && pendingStars_.front().release <= upTo + 0.5 * sim_.dt()) {
    PendingStars ps = std::move(pendingStars_.front());
    pendingStars_.erase(pendingStars_.begin());
    if (ps.attitude) {
      sendFrame(out, lastT_, *ps.attitude, std::nullopt, fromStar);
      continue;
    }
    // Definitions first (on the star list's source, announced now), then the list itself.
    if (!ps.defs.stars.empty()) sendFrame(out, lastT_, ps.defs, fromStar ? starTov(lastT_) : tov(lastT_), fromStar);
    sendFrame(out, lastT_, ps.list, std::nullopt, fromStar);
  }
}

void SimDevice::finish(std::vector<OutFrame>& out) {
  flushBatch(out);
  releaseStars(out, std::numeric_limits<double>::infinity());
  if (opt_.sendTruth && lastT_ > lastTruthT_) sendTruth(out, lastT_);
  for (auto& h : heldBack_)
    if (h) {
      ++inj_.sent;
      out.push_back(std::move(*h));
      h.reset();
    }
  done_ = true;
}

void SimDevice::jumpClock(std::vector<OutFrame>& out) {
  flushBatch(out);
  releaseStars(out, std::numeric_limits<double>::infinity());  // on the clock they were stamped with
  jumped_ = true;
  shift_ += static_cast<std::int64_t>(std::llround(*opt_.faults.clockJump * 1e9));
  ++inj_.clockJumps;
  std::fill(discPending_.begin(), discPending_.end(), true);
}

void SimDevice::sendDeviceInfo(std::vector<OutFrame>& out, double t) {
  lk::DeviceInfo di;
  di.kind = opt_.identity.kind;
  di.serial_number = opt_.identity.serial;
  di.name = opt_.identity.name;
  di.firmware_version = opt_.identity.firmware.empty() ? "scenario=" + sim_.scenario().name : opt_.identity.firmware;
  sendFrame(out, t, di, tov(t));
  if (opt_.starIdentity) {
    lk::DeviceInfo ds;
    ds.kind = opt_.starIdentity->kind;
    ds.serial_number = opt_.starIdentity->serial;
    ds.name = opt_.starIdentity->name;
    ds.firmware_version = opt_.starIdentity->firmware;
    sendFrame(out, t, ds, starTov(t), true);
  }
}

void SimDevice::sendTruth(std::vector<OutFrame>& out, double t) {
  lk::SimTruth tr;
  tr.q_n_m = Quat(sim_.trueAttitude());
  tr.gyro_bias_m = sim_.truth().gyroBias;
  tr.accel_bias_m = sim_.truth().accelBias;
  tr.install_alpha = sim_.truth().installation;
  sendFrame(out, t, tr, tov(t));
}

void SimDevice::sendStatus(std::vector<OutFrame>& out, double t) {
  lk::DeviceStatus st;
  st.temperature_degC = 25.0f;
  st.uptime_s = static_cast<std::uint32_t>(t);
  sendFrame(out, t, st, tov(t));
}

SimDevice::PendingStars SimDevice::starList(const StarFrame& f, double t) {
  PendingStars ps;
  ps.release = f.t + opt_.starLatency;
  lk::StarList& sl = ps.list;
  sl.frame_counter = starFrameCounter_++;
  sl.exposure_mid_ns = starTov(f.t) + std::llround(opt_.starTimeOffset * 1e9);
  sl.exposure_ns = 100'000'000;
  const bool redefine = synthetic_ && f.t >= nextRedefine_ - 0.5 * sim_.dt();
  if (redefine) nextRedefine_ += 10.0;
  const bool bad = !f.stars.empty() && faultsAllowed(t) && rng_.uniform() < opt_.faults.badStars;
  const std::size_t badIdx =
      bad ? static_cast<std::size_t>(rng_.uniform() * static_cast<double>(f.stars.size())) % f.stars.size() : 0;
  for (std::size_t i = 0; i < f.stars.size(); ++i) {
    const StarMeasurement& m = f.stars[i];
    lk::StarObs o;
    std::tie(o.catalogue, o.catalogue_id) = starCode(m.id);
    if (o.catalogue == lk::catalogue::kDefined && opt_.starOutput == StarOutput::Vectors) {
      const bool first = defined_.insert(m.id).second;
      // New stars are defined before their first list; every 10 s the list's stars are
      // defined again, so a receiver that lost a STAR_DEFINE (or joined late) recovers.
      if (first || redefine) {
        // r_n = C_n_i(t) r_i exactly (the synthetic source keeps r_i fixed), so r_i = C_n_i(t)^T r_n.
        ps.defs.stars.push_back({o.catalogue_id, sim_.C_n_i(f.t).transpose() * m.r_n});
        if (first) ++inj_.starDefinitions;
      }
    }
    o.u_s = m.r_s;
    if (opt_.faults.mirrorAxis >= 0 && opt_.faults.mirrorAxis < 3)
      o.u_s[opt_.faults.mirrorAxis] = -o.u_s[opt_.faults.mirrorAxis];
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
  return ps;
}

lk::StarAttitude SimDevice::solveAttitude(const StarFrame& f, const lk::StarList& sl) {
  // A catalogue-star tracker solves against its catalogue, the stars' astrometric places
  // on the GCRS axes (proper motion to the date, no aberration): its attitude then holds
  // whatever its u_s hold of aberration and refraction (the scenario's
  // device.star_vectors; protocol.md 5.8). Synthetic stars: their directions in the
  // simple model's inertial frame.
  const auto* cat = synthetic_ ? nullptr : dynamic_cast<const sky::CatalogStarSource*>(&sim_.starSource());
  if (cat && !astroCtx_)
    astroCtx_ = std::make_shared<const sky::ObservingContext>(sky::scenarioContext(sim_.scenario(), 0.0));
  const Mat3 C_i_n = sim_.C_n_i(f.t).transpose();
  std::vector<Vec3> b, r;
  std::vector<double> w;
  Mat3 info = Mat3::Zero();
  for (std::size_t i = 0; i < sl.stars.size(); ++i) {
    const Vec3 u = sl.stars[i].u_s.normalized();
    const double sg = std::max(1e-9, f.stars[i].sigmaX);
    const sky::CatalogStar* cs = cat ? cat->star(f.stars[i].id) : nullptr;
    b.push_back(u);
    r.push_back(cs ? astroCtx_->astrometricDirection(*cs) : Vec3(C_i_n * f.stars[i].r_n));
    w.push_back(1.0 / (sg * sg));
    info += (Mat3::Identity() - u * u.transpose()) / (sg * sg);
  }
  const Mat3 C_c_s = wahba(b, r, w);
  const Mat3 cov = info.inverse();
  lk::StarAttitude a;
  a.frame_counter = sl.frame_counter;
  a.exposure_mid_ns = sl.exposure_mid_ns;
  a.exposure_ns = sl.exposure_ns;
  a.frame = synthetic_ ? lk::attitude_frame::kSimpleInertial : lk::attitude_frame::kGcrs;
  a.stars_used = static_cast<std::uint16_t>(sl.stars.size());
  a.q_c_s = Quat(C_c_s).normalized();
  a.cov = {cov(0, 0), cov(0, 1), cov(0, 2), cov(1, 1), cov(1, 2), cov(2, 2)};
  if (sl.stars.size() < 3) a.flags |= lk::attitude_flag::kDegraded;
  return a;
}

void SimDevice::takeStarFrame(std::vector<OutFrame>& out, double t) {
  StarFrame f = sim_.starFrame();
  // Turning too fast, the tracker loses its smeared stars: it sends a list with none (also in
  // attitude mode: no solution). Not nothing: a star stream that stops would look like a clock
  // step to the receiver (protocol.md 9.5).
  const bool smeared = opt_.starMaxRate > 0.0 && sim_.trajectory().bodyRate(f.t).norm() > opt_.starMaxRate;
  if (smeared) {
    f.stars.clear();
    ++inj_.starFramesSmeared;
  }
  PendingStars ps = starList(f, t);
  if (opt_.starOutput == StarOutput::Attitude && !smeared) {
    // The tracker solves its attitude from the frame's stars (Wahba, weights 1/sigma^2) and
    // sends C_c_s with the covariance of that solution, (sum w (I - u u^T))^-1 in s. Synthetic
    // stars: c = the simple model's inertial frame; catalogue stars: c = GCRS (ERFA).
    ps.defs.stars.clear();
    if (ps.list.stars.size() < 2) {
      ++inj_.attitudeSkipped;
    } else {
      ps.attitude = solveAttitude(f, ps.list);
      ++inj_.attitudeFrames;
      pendingStars_.push_back(std::move(ps));
    }
  } else {
    pendingStars_.push_back(std::move(ps));
  }
  releaseStars(out, t);                       // now, without latency
  if (opt_.sendTruth) nextTruth_ = t - 1e-9;  // a truth with every star frame
}

bool SimDevice::next(std::vector<OutFrame>& out) {
  if (done_) return false;
  ImuSample s;
  while (true) {
    if (!sim_.next(s)) {
      finish(out);
      return true;
    }
    if (opt_.faults.clockJump && !jumped_ && s.t >= jumpAt_ - 0.5 * sim_.dt()) jumpClock(out);
    lastT_ = s.t;
    if (opt_.sendTimeSync && s.t >= nextSync_ - 0.5 * sim_.dt()) {
      sendTimeSyncs(out, nextSync_);
      nextSync_ += 1.0;
    }
    if (s.t >= nextInfo_ - 0.5 * sim_.dt()) {
      nextInfo_ += 10.0;
      sendDeviceInfo(out, s.t);
    }
    lk::ImuSample w;
    w.tov_ns = tov(s.t);
    w.dtheta_m = s.dtheta;
    w.dvel_m = s.dvel;
    batch_.samples.push_back(w);
    bool flushed = false;
    // Star lists whose latency is over go out after the IMU frame that ends with this sample.
    if (!pendingStars_.empty() && pendingStars_.front().release <= s.t + 0.5 * sim_.dt()) {
      flushBatch(out);
      flushed = true;
      releaseStars(out, s.t);
    }
    if (sim_.starFrameDue()) {
      flushBatch(out);
      flushed = true;
      takeStarFrame(out, s.t);
    }
    if (opt_.sendTruth && s.t >= nextTruth_ - 0.5 * sim_.dt()) {
      if (!flushed) flushBatch(out);
      flushed = true;
      nextTruth_ = s.t + opt_.truthInterval;
      lastTruthT_ = s.t;
      sendTruth(out, s.t);
    }
    if (s.t >= nextStatus_ - 0.5 * sim_.dt()) {
      nextStatus_ += 1.0;
      sendStatus(out, s.t);
    }
    if (static_cast<int>(batch_.samples.size()) >= opt_.batch) {
      flushBatch(out);
      flushed = true;
    }
    if (flushed) return true;
  }
}

}  // namespace starcal::live
