// SPDX-License-Identifier: GPL-3.0-or-later
#include "receiver/live_session.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <nlohmann/json.hpp>

#include "error.h"
#include "json_util.h"

namespace starcal::live {

using nlohmann::json;
namespace lk = starcal::link;

bool attitudeCovarianceInRange(const Mat3& cov) {
  if (!cov.allFinite()) return false;
  const Eigen::SelfAdjointEigenSolver<Mat3> es(cov, Eigen::EigenvaluesOnly);
  if (es.info() != Eigen::Success) return false;
  const Vec3& ev = es.eigenvalues();
  return ev.minCoeff() >= kMinMeasurementSigma * kMinMeasurementSigma &&
         ev.maxCoeff() <= kMaxMeasurementSigma * kMaxMeasurementSigma;
}

LiveSession::LiveSession(const LiveOptions& opt, std::unique_ptr<StarReferenceProvider> refs)
    : opt_(opt),
      refs_(std::move(refs)),
      sources_(opt.timeSync, [this](StatusEvent::Severity sev, const std::string& code,
                                    const std::string& text) { status(sev, code, text); }),
      streams_(opt.mapStarTimes, [this](StatusEvent::Severity sev, const std::string& code,
                                        const std::string& text) { status(sev, code, text); }),
      seq_({opt.maxBridgeSamples, opt.reorderWindowNs, opt.reorderMaxFrames, opt.maxStarLatency, opt.imuClockPpm}, c_,
           imuHooks()) {
  dec_.setCallback([this](const lk::Frame& f) { decoded_.push_back(f); });
  nextVel_ = opt_.zeroVelocityInterval;
}

ImuSequencer::Hooks LiveSession::imuHooks() {
  ImuSequencer::Hooks k;
  k.status = [this](StatusEvent::Severity sev, const std::string& code, const std::string& text) {
    status(sev, code, text);
  };
  k.release = [this](const ImuEvent& e) { releaseSample(e); };
  k.stopped = [this](const std::string& reason) { status(StatusEvent::Severity::Error, "stopped", reason); };
  k.taiClock = [this](std::uint8_t source, std::uint8_t timeBase) { return sources_.usable(source, timeBase); };
  return k;
}

void LiveSession::feedStream(const std::uint8_t* p, std::size_t n, std::int64_t rx_ns) {
  rx_ = clampTime(rx_ns);
  dec_.feed(p, n);
  for (lk::Frame& f : decoded_) onFrame(f);
  decoded_.clear();
  seq_.releaseHeld(rx_, false);
}

void LiveSession::feedDatagram(const std::uint8_t* p, std::size_t n, std::int64_t rx_ns) {
  rx_ = clampTime(rx_ns);
  dec_.feed(p, n);
  dec_.finish();
  for (lk::Frame& f : decoded_) onFrame(f);
  decoded_.clear();
  seq_.releaseHeld(rx_, false);
}

void LiveSession::endOfStream(std::int64_t rx_ns) {
  rx_ = clampTime(rx_ns);
  dec_.finish();
  for (lk::Frame& f : decoded_) onFrame(f);
  decoded_.clear();
}

void LiveSession::tick(std::int64_t rx_ns) {
  rx_ = clampTime(rx_ns);
  seq_.releaseHeld(rx_, false);
}

void LiveSession::finish() {
  if (finished_) return;
  dec_.finish();
  for (lk::Frame& f : decoded_) onFrame(f);
  decoded_.clear();
  seq_.releaseHeld(rx_, true);
  seq_.releaseDelayed(true);
  finished_ = true;
}

bool LiveSession::next(Event& out) {
  if (out_.empty()) return false;
  out = std::move(out_.front());
  out_.pop_front();
  if (auto* st = std::get_if<StarEvent>(&out); st && !st->spots.empty() && spots_) spots_->identify(*st);
  return true;
}

void LiveSession::identifySpots(const SkyReference& sky, const Scenario& sc, const IdentifierOptions& opt,
                                const AttitudePriorSource* prior) {
  spots_.emplace(sc, sky.clock(), opt, prior);
}

void LiveSession::status(StatusEvent::Severity sev, const std::string& code, const std::string& text) {
  out_.push_back(StatusEvent{seq_.lastT(), sev, code, text});
}

std::string LiveSession::screen(lk::Frame& f) {
  // Times within +-kMaxAbsTimeNs (126 years): every difference of two then fits an int64.
  auto timeOk = [](std::int64_t t) { return t >= -kMaxAbsTimeNs && t <= kMaxAbsTimeNs; };
  auto finite = [](const Vec3& v) { return v.allFinite(); };
  char buf[200];
  if (!timeOk(f.header.tov_ns)) {
    std::snprintf(buf, sizeof buf, "time of validity %lld ns is beyond +-%.0f years",
                  static_cast<long long>(f.header.tov_ns), static_cast<double>(kMaxAbsTimeNs) * 1e-9 / 3.15576e7);
    return buf;
  }
  std::size_t dropped = 0;
  std::string what;
  if (auto* b = std::get_if<lk::ImuBatch>(&f.message)) {
    // Increments beyond pi rad or 1000 m/s per sample (>10 000 g at 100 Hz) are not a sensor's.
    auto bad = [&](const lk::ImuSample& w) {
      return !timeOk(w.tov_ns) || !finite(w.dtheta_m) || !finite(w.dvel_m) || w.dtheta_m.norm() > M_PI ||
             w.dvel_m.norm() > 1000.0;
    };
    const std::size_t n0 = b->samples.size();
    b->samples.erase(std::remove_if(b->samples.begin(), b->samples.end(), bad), b->samples.end());
    dropped = n0 - b->samples.size();
    c_.imu_samples_rejected += dropped;
    what = "IMU samples (non-finite, beyond pi rad or 1000 m/s per sample, or time out of range): treated as missing";
    if (b->samples.empty() && n0 > 0) return "every IMU sample of the frame is non-finite, absurd or out of time range";
  } else if (auto* l = std::get_if<lk::StarList>(&f.message)) {
    auto bad = [&](const lk::StarObs& o) {
      const double n = o.u_s.norm();
      const float sg = o.sigma_rad;  // compared as sent (0.1f is 0.1 rad)
      const bool sigmaOk = sg == 0.0f || (sg >= static_cast<float>(kMinMeasurementSigma) &&
                                          sg <= static_cast<float>(kMaxMeasurementSigma));
      if (!sigmaOk) ++c_.star_sigma_out_of_range;
      return !finite(o.u_s) || !(n > 0.5 && n < 1.5) || !sigmaOk;
    };
    const std::size_t n0 = l->stars.size();
    l->stars.erase(std::remove_if(l->stars.begin(), l->stars.end(), bad), l->stars.end());
    dropped = n0 - l->stars.size();
    c_.stars_rejected += dropped;
    what = "stars (direction not a unit vector, or sigma neither 0 nor in [1e-8, 0.1] rad): not used";
  } else if (auto* d = std::get_if<lk::StarDefine>(&f.message)) {
    const std::size_t n0 = d->stars.size();
    d->stars.erase(std::remove_if(d->stars.begin(), d->stars.end(),
                                  [&](const lk::StarDefinition& x) {
                                    const double n = x.r_i.norm();
                                    return !finite(x.r_i) || !(n > 0.5 && n < 1.5);
                                  }),
                   d->stars.end());
    dropped = n0 - d->stars.size();
    c_.stars_rejected += dropped;
    what = "star definitions (direction not a unit vector): not used";
  } else if (auto* a = std::get_if<lk::StarAttitude>(&f.message)) {
    // A non-unit quaternion or a covariance that is not positive definite is counted as
    // attitude_invalid where the frame is used; its time must fit the arithmetic first.
    if (!timeOk(a->exposure_mid_ns)) return "STAR_ATTITUDE exposure time beyond +-126 years";
  } else if (auto* t = std::get_if<lk::TimeSync>(&f.message)) {
    if (!timeOk(t->device_ns) || !timeOk(t->tai_ns)) return "TIME_SYNC times beyond +-126 years";
  } else if (auto* tr = std::get_if<lk::SimTruth>(&f.message)) {
    if (!tr->q_n_m.coeffs().allFinite() || !(tr->q_n_m.norm() > 0.5) || !finite(tr->gyro_bias_m) ||
        !finite(tr->accel_bias_m) || !finite(tr->install_alpha))
      return "truth values not finite";
  } else if (auto* di = std::get_if<lk::DeviceInfo>(&f.message)) {
    // Device strings go to terminals and JSON: invalid UTF-8 and control characters become \xNN.
    di->name = jsonu::printable(di->name, 64);
    di->firmware_version = jsonu::printable(di->firmware_version, 64);
  }
  if (dropped > 0) {
    ++c_.frames_with_rejected_values;
    if (c_.frames_with_rejected_values <= 10) {
      std::snprintf(buf, sizeof buf, "%s frame %u: %zu ", lk::messageTypeName(f.header.type), f.header.sequence,
                    dropped);
      status(StatusEvent::Severity::Warning, "values_rejected",
             buf + what + (c_.frames_with_rejected_values == 10 ? " (further ones are only counted)" : ""));
    }
  }
  return {};
}

void LiveSession::rejectFrame(const lk::Frame& f, const std::string& why) {
  ++c_.frames_rejected;
  if (c_.frames_rejected <= 10) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s frame %u rejected: ", lk::messageTypeName(f.header.type), f.header.sequence);
    status(StatusEvent::Severity::Warning, "frame_rejected",
           buf + why + (c_.frames_rejected == 10 ? " (further rejected frames are only counted)" : ""));
  }
}

void LiveSession::onStarFrame(const lk::Frame& f, const lk::Verdict& v) {
  const lk::FrameHeader& h = f.header;
  // An attitude frame takes the star list's path (clock mapping, latency, staleness) with no stars.
  const auto* att = std::get_if<lk::StarAttitude>(&f.message);
  static const lk::StarList kNoStars;
  if (att)
    ++c_.attitude_frames;
  else
    ++c_.star_frames;
  const lk::StarList& sl = att ? kNoStars : std::get<lk::StarList>(f.message);
  c_.stars_received += sl.stars.size();
  if (!seq_.started() && h.time_base != lk::time_base::kSimulation) {
    ++c_.star_frames_stale;  // no IMU time to relate it to yet
    return;
  }
  std::int64_t t = streams_.mapTime(h, v, seq_.offsetNs());
  std::int64_t viaTai = 0;
  const StreamClocks::StarTime how = streams_.mapStarTime(h, seq_.clock(), sources_, viaTai);
  if (how == StreamClocks::StarTime::ViaTai) {
    t = viaTai;
    ++c_.star_frames_mapped;
  } else if (how == StreamClocks::StarTime::Unsynced) {
    ++c_.star_frames_unsynced;
    return;
  }
  if (seq_.started() && queue_.late(t, seq_.periodNs())) {
    ++c_.star_frames_stale;
    char buf[200];
    std::snprintf(
        buf, sizeof buf,
        "%s frame %u arrived %.3f s after its time of validity, beyond the latency budget of %.3f s: not used",
        att ? "attitude" : "star", att ? att->frame_counter : sl.frame_counter,
        static_cast<double>(tsub(seq_.lastEngineNs(), t)) * 1e-9, opt_.maxStarLatency);
    status(StatusEvent::Severity::Warning, "star_frame_stale", buf);
    return;
  }
  StarQueue::Stars ps{t, sl, std::nullopt, std::nullopt};
  if (att) ps.attitude = *att;
  std::int64_t tai = 0;
  if (sources_.toTai(h.source_id, h.time_base, h.tov_ns, tai)) ps.taiNs = tai;
  const std::size_t dropped = queue_.push(std::move(ps));  // the oldest ones, beyond the memory cap
  c_.star_frames_stale += dropped;
  c_.star_frames_dropped_memory += dropped;
  if (seq_.started()) releaseDue(queue_.released());
}

void LiveSession::onStarDefine(const lk::StarDefine& sd) {
  ++c_.star_defines;
  for (const lk::StarDefinition& d : sd.stars) {
    if (refs_) refs_->define(d.id, d.r_i);
    ++c_.stars_defined;
  }
}

void LiveSession::onTruth(const lk::Frame& f, const lk::Verdict& v) {
  const lk::FrameHeader& h = f.header;
  ++c_.truth_frames;
  if (!seq_.started() && h.time_base != lk::time_base::kSimulation) return;
  const std::int64_t t = streams_.mapTime(h, v, seq_.offsetNs());
  queue_.push(StarQueue::Truth{t, std::get<lk::SimTruth>(f.message)});
  if (seq_.started()) releaseDue(queue_.released());
}

void LiveSession::onDeviceStatus(std::uint8_t source, const lk::DeviceStatus& st) {
  ++c_.status_frames;
  Device& d = devices_[source];
  d.source = source;
  const double tc = st.temperature_degC;
  if (std::isfinite(tc) && tc > -273.15 && tc < 1000.0) {
    d.temperatureMin = d.temperatures ? std::min(d.temperatureMin, tc) : tc;
    d.temperatureMax = d.temperatures ? std::max(d.temperatureMax, tc) : tc;
    d.temperatureSum += tc;
    ++d.temperatures;
  }
  if (st.health != 0) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "device health bits 0x%08x, error code %u", st.health, st.error_code);
    status(StatusEvent::Severity::Warning, "device_health", buf);
  }
}

void LiveSession::onDeviceInfo(std::uint8_t source, const lk::DeviceInfo& di) {
  ++c_.info_frames;
  Device& d = devices_[source];
  d.source = source;
  d.kind = di.kind;
  d.serial = di.serial_number;
  d.name = di.name;
  d.firmware = di.firmware_version;
  d.info = true;
  if (di.name != deviceName_ || di.firmware_version != deviceFw_) {
    deviceName_ = di.name;
    deviceFw_ = di.firmware_version;
    status(StatusEvent::Severity::Info, "device_info",
           "device \"" + deviceName_ + "\", firmware \"" + deviceFw_ + "\"");
  }
}

void LiveSession::onFrame(lk::Frame& f) {
  ++c_.frames;
  if (const std::string why = screen(f); !why.empty()) {
    rejectFrame(f, why);
    return;
  }
  const lk::FrameHeader& h = f.header;
  if (h.flags & lk::flag::kSimulated) simulated_ = true;
  const lk::Verdict v = health_.onFrame(f, rx_);
  health_.setDecoderCounters(dec_.counters());
  if (v.drop()) {
    ++c_.duplicates_dropped;
    return;
  }
  if (seq_.stopped()) return;
  const lk::StreamKey key{h.source_id, h.type};
  if (v.splitsTimeBase() && v.seq != lk::SeqEvent::First) {
    ++c_.time_base_splits;
    // The source's clock restarted or stepped: its relation to TAI holds again only from the
    // next TIME_SYNC pair (a split of the TIME_SYNC stream itself resets the fit, onTimeSync).
    if (h.type != static_cast<std::uint8_t>(lk::MsgType::TimeSync)) sources_.suspend(h.source_id);
  }

  switch (static_cast<lk::MsgType>(h.type)) {
    case lk::MsgType::ImuIncrements: seq_.onFrame(f, v, rx_); return;
    case lk::MsgType::StarList:
    case lk::MsgType::StarAttitude: onStarFrame(f, v); break;
    case lk::MsgType::StarDefine: onStarDefine(std::get<lk::StarDefine>(f.message)); break;
    case lk::MsgType::SimTruth: onTruth(f, v); break;
    case lk::MsgType::DeviceStatus: onDeviceStatus(h.source_id, std::get<lk::DeviceStatus>(f.message)); break;
    case lk::MsgType::DeviceInfo: onDeviceInfo(h.source_id, std::get<lk::DeviceInfo>(f.message)); break;
    case lk::MsgType::TimeSync:
      ++c_.time_sync_frames;
      sources_.onTimeSync(h, v, std::get<lk::TimeSync>(f.message));
      break;
    default: break;
  }
  // Remember the settled period of regular streams for the next split.
  if (const lk::StreamStats* st = health_.stream(key); st && st->period_s > 0) streams_.notePeriod(key, st->period_s);
}

json LiveSession::timeSyncJson() const {
  std::string mode = "one_source";
  if (streams_.otherStarSource()) mode = c_.star_frames_mapped > 0 ? "tai" : "shared_clock";
  json j = {{"mode", mode},
            {"map_star_times", opt_.mapStarTimes},
            {"star_frames_mapped", c_.star_frames_mapped},
            {"star_frames_unsynced", c_.star_frames_unsynced},
            {"sources", sources_.sourcesJson()}};
  j["imu_source"] = seq_.clock().known ? json(seq_.clock().source) : json(nullptr);
  j["imu_time_base"] = seq_.clock().known ? json(seq_.clock().timeBase) : json(nullptr);
  j["imu_clock_ppm_stated"] = opt_.imuClockPpm ? json(*opt_.imuClockPpm) : json(nullptr);
  return j;
}

void LiveSession::releaseSample(const ImuEvent& ev) {
  const ImuSample& s = ev.sample;
  out_.push_back(ev);
  const std::int64_t eng = static_cast<std::int64_t>(std::llround(s.t * 1e9));
  releaseDue(eng);
  if (opt_.zeroVelocityInterval > 0 && s.t >= nextVel_ - 0.5 * s.dt) {
    out_.push_back(VelocityEvent{s.t, Vec3::Zero(), opt_.zeroVelocitySigma});
    ++c_.velocity_references;
    nextVel_ += opt_.zeroVelocityInterval;
  }
}

void LiveSession::releaseDue(std::int64_t upTo) {
  queue_.release(
      upTo, seq_.periodNs(), [this](StarQueue::Stars&& p) { emitStars(p); },
      [this](const StarQueue::Truth& p) {
        TruthEvent te;
        te.t = static_cast<double>(p.t_ns) * 1e-9;
        te.C_n_m = p.truth.q_n_m.normalized().toRotationMatrix();
        te.gyroBias = p.truth.gyro_bias_m;
        te.accelBias = p.truth.accel_bias_m;
        te.installation = p.truth.install_alpha;
        out_.push_back(te);
      });
}

void LiveSession::emitStars(const StarQueue::Stars& p) {
  // TAI of the frame: its own source's, else through the last engine-to-TAI offset seen (engine
  // time is continuous across clock steps, so an outage of the relation does not move the sky).
  std::optional<std::int64_t> tai = p.taiNs;
  if (tai) {
    engToTai_ = tsub(*tai, p.t_ns);
  } else if (engToTai_) {
    tai = tadd(p.t_ns, *engToTai_);
    ++c_.star_frames_tai_held;
  }
  if (!tai && !noTaiWarned_) {
    noTaiWarned_ = true;
    status(StatusEvent::Severity::Warning, "sky_time_from_epoch",
           "star frames carry no time related to TAI (no TIME_SYNC from their source): the sky is taken at the "
           "scenario's epoch_utc + engine time; an error in it biases the calibration (the sky moves 15\"/s)");
  }
  StarFrame f;
  f.t = static_cast<double>(p.t_ns) * 1e-9;
  std::vector<Spot> spots;
  for (const lk::StarObs& o : p.list.stars) {
    if (!(o.flags & lk::star_flag::kIdentified) || o.catalogue == lk::catalogue::kNone) {
      // Identified by the feeder (star_identifier.h) from the catalogue.
      ++c_.stars_unidentified;
      const double nrm = o.u_s.norm();
      if (o.u_s.allFinite() && nrm > 0.5 && nrm < 1.5)
        spots.push_back(Spot{o.u_s / nrm, std::isfinite(o.sigma_rad) && o.sigma_rad > 0 ? double(o.sigma_rad) : 0.0,
                             o.magnitude != 0.0f && std::isfinite(o.magnitude) ? double(o.magnitude) : std::nan(""),
                             static_cast<std::int64_t>(o.catalogue_id)});
      continue;
    }
    const std::optional<Vec3> r_n =
        refs_ ? refs_->direction(o.catalogue, o.catalogue_id, FrameTime{f.t, tai}) : std::nullopt;
    if (!r_n) {
      ++c_.stars_no_reference;
      const std::pair<int, std::int64_t> key{o.catalogue, o.catalogue_id};
      if (unknownNamed_.size() < 10 && unknownNamed_.insert(key).second) {
        char buf[200];
        std::snprintf(buf, sizeof buf, "star %lld of catalogue code %d is not known to the sky reference%s: not used",
                      static_cast<long long>(o.catalogue_id), o.catalogue,
                      unknownNamed_.size() == 10 ? " (further unknown ids are only counted: stars_unknown_id)" : "");
        status(StatusEvent::Severity::Warning, "star_unknown_id", buf);
      }
      continue;
    }
    StarMeasurement m;
    m.id = o.catalogue_id;
    const double nrm = o.u_s.norm();
    m.r_s = std::abs(nrm - 1.0) < 1e-9 ? o.u_s : Vec3(o.u_s / nrm);
    m.r_n = *r_n;
    const double sig = opt_.starNoise ? *opt_.starNoise
                                      : (o.sigma_rad > 0 ? static_cast<double>(o.sigma_rad) : opt_.fallbackStarSigma);
    m.sigmaX = m.sigmaY = sig;
    f.stars.push_back(m);
  }
  if (p.attitude) {
    const lk::StarAttitude& a = *p.attitude;
    Mat3 cov;
    cov << a.cov[0], a.cov[1], a.cov[2], a.cov[1], a.cov[3], a.cov[4], a.cov[2], a.cov[4], a.cov[5];
    const double qn = a.q_c_s.coeffs().norm();
    const Eigen::LLT<Mat3> llt(cov);
    if (!(std::abs(qn - 1.0) < 1e-6) || !cov.allFinite() || llt.info() != Eigen::Success ||
        !(cov.diagonal().minCoeff() > 0)) {
      if (c_.attitude_invalid++ == 0)
        status(
            StatusEvent::Severity::Warning, "attitude_invalid",
            "attitude frame " + std::to_string(a.frame_counter) +
                ": the quaternion is not of unit norm or the covariance is not finite and positive definite: not used "
                "(further ones are only counted: attitude_invalid)");
      return;
    }
    if (!attitudeCovarianceInRange(cov)) {
      if (c_.attitude_cov_out_of_range++ == 0) {
        char buf[320];
        std::snprintf(buf, sizeof buf,
                      "attitude frame %u: a covariance axis outside [%.3g, %.3g] rad (1-sigma; largest variance "
                      "%.3g rad2): not used (further ones are only counted: attitude_cov_out_of_range)",
                      a.frame_counter, kMinMeasurementSigma, kMaxMeasurementSigma, cov.diagonal().maxCoeff());
        status(StatusEvent::Severity::Warning, "attitude_cov_out_of_range", buf);
      }
      return;
    }
    const std::optional<AttitudeReference> ref =
        refs_ ? refs_->attitudeToN(a.frame, Quat(a.q_c_s.coeffs() / qn).toRotationMatrix(), cov, a.stars_used,
                                   FrameTime{f.t, tai})
              : std::nullopt;
    if (!ref) {
      if (c_.attitude_no_reference++ == 0)
        status(StatusEvent::Severity::Warning, "attitude_unknown_frame",
               "attitude frame " + std::to_string(a.frame_counter) + ": reference frame code " +
                   std::to_string(a.frame) + " is not known (0 simple-model inertial, 1 GCRS): not used");
      return;
    }
    AttitudeMeasurement am;
    am.C_n_s = ref->C_n_s;
    am.cov = cov + ref->addedCov;
    am.stars = a.stars_used;
    f.attitude = am;
  }
  ++c_.star_frames_used;
  out_.push_back(StarEvent{std::move(f), std::move(spots), tai});
}

json LiveSession::linkJson() const {
  json j = linkCountersJson(dec_.counters(), health_, c_, queue_.waiting());
  j["time_sync"] = timeSyncJson();
  j["device"] = {{"name", deviceName_}, {"firmware", deviceFw_}, {"simulated", simulated_}};
  json devs = json::array();
  for (const auto& [id, d] : devices_) {
    static const char* const kKinds[] = {"unknown", "imu", "star_sensor", "combined", "simulator"};
    json e = {{"source", id},
              {"kind", d.kind < 5 ? kKinds[d.kind] : "unknown"},
              {"serial", d.info ? json(d.serial) : json(nullptr)},
              {"name", d.info ? json(d.name) : json(nullptr)},
              {"firmware", d.info ? json(d.firmware) : json(nullptr)}};
    e["temperature_c"] = d.temperatures ? json{{"min", d.temperatureMin},
                                               {"max", d.temperatureMax},
                                               {"mean", d.temperatureSum / static_cast<double>(d.temperatures)},
                                               {"reports", d.temperatures}}
                                        : json(nullptr);
    devs.push_back(e);
  }
  j["devices"] = devs;
  j["stopped"] = seq_.stopped() ? json(seq_.stopReason()) : json(nullptr);
  return j;
}

}  // namespace starcal::live
