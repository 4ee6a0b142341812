// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file link_test_util.h
/// Shared by the link tests and the fuzz driver: random messages and frames, stream
/// mutations, bit-exact comparison and the decoder's consistency invariants.
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "link/link_codec.h"
#include "link/link_crc.h"
#include "link/link_decoder.h"
#include "link/link_protocol.h"
#include "random.h"

namespace starcal::link::testutil {

inline std::uint32_t below(Rng& r, std::uint32_t n) { return n ? static_cast<std::uint32_t>(r.next() % n) : 0; }

/// A double that is sometimes special: NaN with a payload, +-Inf, -0, subnormal, extremes.
inline double anyDouble(Rng& r) {
  switch (below(r, 12)) {
    case 0: return std::bit_cast<double>(0x7FF8000000000000ull | (r.next() & 0x0007FFFFFFFFFFFFull));  // NaN
    case 1: return -std::numeric_limits<double>::infinity();
    case 2: return -0.0;
    case 3: return std::numeric_limits<double>::denorm_min() * double(1 + below(r, 1000));
    case 4: return std::numeric_limits<double>::max();
    case 5: return std::bit_cast<double>(r.next());  // any bit pattern
    default: return r.uniform(-1.0, 1.0) * std::pow(10.0, r.uniform(-12.0, 3.0));
  }
}
inline float anyFloat(Rng& r) {
  switch (below(r, 8)) {
    case 0: return std::bit_cast<float>(0x7FC00000u | static_cast<std::uint32_t>(r.next() & 0x3FFFFF));
    case 1: return -0.0f;
    case 2: return std::bit_cast<float>(static_cast<std::uint32_t>(r.next()));
    default: return static_cast<float>(r.uniform(-10.0, 20.0));
  }
}
inline Vec3 anyVec3(Rng& r) { return {anyDouble(r), anyDouble(r), anyDouble(r)}; }
/// An extreme but finite double (issue 23: a STAR_ATTITUDE covariance of 1e308 is finite and
/// positive definite), or any double now and then.
inline double extremeDouble(Rng& r) {
  static const double x[] = {1e308,
                             -1e308,
                             std::numeric_limits<double>::max(),
                             -std::numeric_limits<double>::max(),
                             1e-308,
                             std::numeric_limits<double>::denorm_min(),
                             1e154,
                             -1e154,
                             1e-154,
                             0.0,
                             -0.0};
  return below(r, 8) == 0 ? anyDouble(r) : x[below(r, static_cast<std::uint32_t>(std::size(x)))];
}
inline std::int64_t anyI64(Rng& r) {
  switch (below(r, 6)) {
    case 0: return std::numeric_limits<std::int64_t>::min();
    case 1: return std::numeric_limits<std::int64_t>::max();
    case 2: return static_cast<std::int64_t>(r.next());
    default: return static_cast<std::int64_t>(r.next() >> 4) - (std::int64_t(1) << 58);
  }
}

/// A random message of v1 type index k (0..7 = variant index), sizes bounded by max_items.
inline Message randomMessage(Rng& r, std::size_t k, std::size_t max_items = 50) {
  switch (k) {
    case 0: {
      ImuBatch m;
      m.time_mode = below(r, 2) ? ImuTimeMode::Absolute : ImuTimeMode::OffsetFromHeader;
      m.sample_period_ns = static_cast<std::uint32_t>(r.next());
      const std::size_t n = 1 + below(r, static_cast<std::uint32_t>(std::min(max_items, kImuMaxSamples)));
      std::int64_t t = anyI64(r);
      for (std::size_t i = 0; i < n; ++i) {
        ImuSample s;
        s.tov_ns = t;
        t = static_cast<std::int64_t>(static_cast<std::uint64_t>(t) + 10'000'000u);
        if (below(r, 10) == 0) s.tov_ns = anyI64(r);
        s.dtheta_m = anyVec3(r);
        s.dvel_m = anyVec3(r);
        s.status = static_cast<std::uint32_t>(r.next());
        m.samples.push_back(s);
      }
      return m;
    }
    case 1: {
      StarList m;
      m.frame_counter = static_cast<std::uint32_t>(r.next());
      m.exposure_mid_ns = anyI64(r);
      m.exposure_ns = static_cast<std::uint32_t>(r.next());
      const std::size_t n = below(r, static_cast<std::uint32_t>(max_items + 1));
      for (std::size_t i = 0; i < n; ++i) {
        StarObs s;
        s.catalogue_id = static_cast<std::uint32_t>(r.next());
        s.catalogue = static_cast<std::uint8_t>(r.next());
        s.u_s = anyVec3(r);
        s.magnitude = anyFloat(r);
        s.sigma_rad = anyFloat(r);
        s.flags = static_cast<std::uint8_t>(r.next());
        m.stars.push_back(s);
      }
      return m;
    }
    case 2: {
      TimeSync m;
      m.device_ns = anyI64(r);
      m.tai_ns = anyI64(r);
      m.pps_counter = static_cast<std::uint32_t>(r.next());
      m.accuracy_ns = static_cast<std::uint32_t>(r.next());
      m.reference = static_cast<std::uint8_t>(r.next());
      m.tai_minus_utc_s = static_cast<std::int8_t>(r.next());
      return m;
    }
    case 3: {
      DeviceStatus m;
      m.health = static_cast<std::uint32_t>(r.next());
      m.error_code = static_cast<std::uint32_t>(r.next());
      m.temperature_degC = anyFloat(r);
      m.uptime_s = static_cast<std::uint32_t>(r.next());
      m.frames_dropped = static_cast<std::uint32_t>(r.next());
      return m;
    }
    case 4: {
      DeviceInfo m;
      m.kind = static_cast<std::uint8_t>(r.next());
      m.serial_number = static_cast<std::uint32_t>(r.next());
      const std::size_t a = below(r, 3) == 0 ? kMaxInfoString : below(r, 40);
      const std::size_t b = below(r, 20);
      for (std::size_t i = 0; i < a; ++i) m.name.push_back(static_cast<char>(r.next()));
      for (std::size_t i = 0; i < b; ++i) m.firmware_version.push_back(static_cast<char>(r.next()));
      return m;
    }
    case 5: {
      SimTruth m;
      m.q_n_m = Quat(anyDouble(r), anyDouble(r), anyDouble(r), anyDouble(r));
      m.gyro_bias_m = anyVec3(r);
      m.accel_bias_m = anyVec3(r);
      m.install_alpha = anyVec3(r);
      return m;
    }
    case 6: {
      StarDefine m;
      const std::size_t n = below(r, static_cast<std::uint32_t>(max_items + 1));
      for (std::size_t i = 0; i < n; ++i) m.stars.push_back({static_cast<std::uint32_t>(r.next()), anyVec3(r)});
      return m;
    }
    default: {
      StarAttitude m;
      m.frame_counter = static_cast<std::uint32_t>(r.next());
      m.exposure_mid_ns = anyI64(r);
      m.exposure_ns = static_cast<std::uint32_t>(r.next());
      m.frame = static_cast<std::uint8_t>(r.next());
      m.flags = static_cast<std::uint8_t>(r.next());
      m.stars_used = static_cast<std::uint16_t>(r.next());
      // Half the time extreme but finite values (the receiver must bound, not just check finiteness).
      const bool extreme = below(r, 2) == 0;
      auto pick = [&] { return extreme ? extremeDouble(r) : anyDouble(r); };
      m.q_c_s = Quat(pick(), pick(), pick(), pick());
      for (double& c : m.cov) c = pick();
      return m;
    }
  }
}

inline bool same(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }
inline bool same(float a, float b) { return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b); }
inline bool same(const Vec3& a, const Vec3& b) {
  return same(a.x(), b.x()) && same(a.y(), b.y()) && same(a.z(), b.z());
}

/// Field-by-field, bit-exact equality (NaN payloads and signed zeros included).
inline bool sameMessage(const Message& a, const Message& b) {
  if (a.index() != b.index()) return false;
  if (const auto* x = std::get_if<ImuBatch>(&a)) {
    const auto& y = std::get<ImuBatch>(b);
    if (x->time_mode != y.time_mode || x->sample_period_ns != y.sample_period_ns ||
        x->samples.size() != y.samples.size())
      return false;
    for (std::size_t i = 0; i < x->samples.size(); ++i) {
      const auto &p = x->samples[i], &q = y.samples[i];
      if (p.tov_ns != q.tov_ns || !same(p.dtheta_m, q.dtheta_m) || !same(p.dvel_m, q.dvel_m) || p.status != q.status)
        return false;
    }
    return true;
  }
  if (const auto* x = std::get_if<StarList>(&a)) {
    const auto& y = std::get<StarList>(b);
    if (x->frame_counter != y.frame_counter || x->exposure_mid_ns != y.exposure_mid_ns ||
        x->exposure_ns != y.exposure_ns || x->stars.size() != y.stars.size())
      return false;
    for (std::size_t i = 0; i < x->stars.size(); ++i) {
      const auto &p = x->stars[i], &q = y.stars[i];
      if (p.catalogue_id != q.catalogue_id || p.catalogue != q.catalogue || !same(p.u_s, q.u_s) ||
          !same(p.magnitude, q.magnitude) || !same(p.sigma_rad, q.sigma_rad) || p.flags != q.flags)
        return false;
    }
    return true;
  }
  if (const auto* x = std::get_if<TimeSync>(&a)) {
    const auto& y = std::get<TimeSync>(b);
    return x->device_ns == y.device_ns && x->tai_ns == y.tai_ns && x->pps_counter == y.pps_counter &&
           x->accuracy_ns == y.accuracy_ns && x->reference == y.reference && x->tai_minus_utc_s == y.tai_minus_utc_s;
  }
  if (const auto* x = std::get_if<DeviceStatus>(&a)) {
    const auto& y = std::get<DeviceStatus>(b);
    return x->health == y.health && x->error_code == y.error_code && same(x->temperature_degC, y.temperature_degC) &&
           x->uptime_s == y.uptime_s && x->frames_dropped == y.frames_dropped;
  }
  if (const auto* x = std::get_if<DeviceInfo>(&a)) {
    const auto& y = std::get<DeviceInfo>(b);
    return x->kind == y.kind && x->serial_number == y.serial_number && x->name == y.name &&
           x->firmware_version == y.firmware_version;
  }
  if (const auto* x = std::get_if<StarDefine>(&a)) {
    const auto& y = std::get<StarDefine>(b);
    if (x->stars.size() != y.stars.size()) return false;
    for (std::size_t i = 0; i < x->stars.size(); ++i)
      if (x->stars[i].id != y.stars[i].id || !same(x->stars[i].r_i, y.stars[i].r_i)) return false;
    return true;
  }
  if (const auto* x = std::get_if<StarAttitude>(&a)) {
    const auto& y = std::get<StarAttitude>(b);
    bool ok = x->frame_counter == y.frame_counter && x->exposure_mid_ns == y.exposure_mid_ns &&
              x->exposure_ns == y.exposure_ns && x->frame == y.frame && x->flags == y.flags &&
              x->stars_used == y.stars_used && same(x->q_c_s.w(), y.q_c_s.w()) && same(x->q_c_s.x(), y.q_c_s.x()) &&
              same(x->q_c_s.y(), y.q_c_s.y()) && same(x->q_c_s.z(), y.q_c_s.z());
    for (std::size_t i = 0; i < 6; ++i) ok = ok && same(x->cov[i], y.cov[i]);
    return ok;
  }
  const auto& x = std::get<SimTruth>(a);
  const auto& y = std::get<SimTruth>(b);
  return same(x.q_n_m.w(), y.q_n_m.w()) && same(x.q_n_m.x(), y.q_n_m.x()) && same(x.q_n_m.y(), y.q_n_m.y()) &&
         same(x.q_n_m.z(), y.q_n_m.z()) && same(x.gyro_bias_m, y.gyro_bias_m) && same(x.accel_bias_m, y.accel_bias_m) &&
         same(x.install_alpha, y.install_alpha);
}

inline bool sameFrame(const Frame& a, const Frame& b) {
  return a.header == b.header && sameMessage(a.message, b.message);
}

/// A random valid frame appended to out; returns the frame as the decoder should deliver it.
inline Frame appendRandomFrame(Rng& r, std::vector<std::uint8_t>& out, std::size_t max_items = 12) {
  Frame f;
  f.message = randomMessage(r, below(r, static_cast<std::uint32_t>(std::variant_size_v<Message>)), max_items);
  FrameHeader& h = f.header;
  h.source_id = static_cast<std::uint8_t>(r.next());
  h.time_base = static_cast<std::uint8_t>(below(r, 5));
  h.flags = static_cast<std::uint8_t>(r.next());
  h.sequence = static_cast<std::uint32_t>(r.next());
  h.tov_ns = impliedTov(f.message).value_or(anyI64(r));
  h.type = static_cast<std::uint8_t>(messageType(f.message));
  const std::size_t start = out.size();
  appendFrame(out, h, f.message);
  h.payload_length = static_cast<std::uint32_t>(out.size() - start - kFrameOverhead);
  return f;
}

/// Recomputes both CRCs of a frame that starts at `at` (if its declared length fits).
inline void fixCrcs(std::vector<std::uint8_t>& b, std::size_t at) {
  if (at + kHeaderSize > b.size()) return;
  const std::uint16_t c16 = crc16CcittFalse(b.data() + at, kHeaderCrcOffset);
  b[at + 24] = static_cast<std::uint8_t>(c16);
  b[at + 25] = static_cast<std::uint8_t>(c16 >> 8);
  const std::uint32_t len = std::uint32_t(b[at + 12]) | std::uint32_t(b[at + 13]) << 8 |
                            std::uint32_t(b[at + 14]) << 16 | std::uint32_t(b[at + 15]) << 24;
  const std::size_t body = kHeaderSize + len;
  if (len > kMaxPayload || at + body + 4 > b.size()) return;
  const std::uint32_t c32 = crc32Ieee(b.data() + at, body);
  for (int i = 0; i < 4; ++i) b[at + body + i] = static_cast<std::uint8_t>(c32 >> (8 * i));
}

/// A buffer of 0..n random frames with byte offsets of each frame start.
struct Stream {
  std::vector<std::uint8_t> bytes;
  std::vector<std::size_t> starts;
  std::vector<Frame> frames;
};
inline Stream randomStream(Rng& r, std::size_t n_frames, std::size_t max_items = 12) {
  Stream s;
  for (std::size_t i = 0; i < n_frames; ++i) {
    s.starts.push_back(s.bytes.size());
    s.frames.push_back(appendRandomFrame(r, s.bytes, max_items));
  }
  return s;
}

/// Applies 1..4 random mutations, some of which keep the CRCs valid so that the payload
/// parsers see hostile contents behind good checksums.
inline void mutate(Rng& r, std::vector<std::uint8_t>& b, const std::vector<std::size_t>& starts) {
  const int n = 1 + static_cast<int>(below(r, 4));
  for (int k = 0; k < n; ++k) {
    const std::size_t sz = b.size();
    switch (below(r, 11)) {
      case 0:  // flip bits
        for (int j = 0, m = 1 + static_cast<int>(below(r, 8)); j < m && sz; ++j)
          b[below(r, static_cast<std::uint32_t>(sz))] ^= static_cast<std::uint8_t>(1u << below(r, 8));
        break;
      case 1:  // overwrite bytes
        for (int j = 0, m = 1 + static_cast<int>(below(r, 8)); j < m && sz; ++j)
          b[below(r, static_cast<std::uint32_t>(sz))] = static_cast<std::uint8_t>(r.next());
        break;
      case 2: {  // insert garbage, sometimes with sync words in it
        const std::size_t at = below(r, static_cast<std::uint32_t>(sz + 1));
        std::vector<std::uint8_t> g(below(r, 64));
        for (auto& x : g) x = below(r, 8) == 0 ? (below(r, 2) ? kSync0 : kSync1) : static_cast<std::uint8_t>(r.next());
        b.insert(b.begin() + static_cast<std::ptrdiff_t>(at), g.begin(), g.end());
        break;
      }
      case 3: {  // delete a range
        if (!sz) break;
        const std::size_t at = below(r, static_cast<std::uint32_t>(sz));
        const std::size_t len = std::min<std::size_t>(sz - at, 1 + below(r, 40));
        b.erase(b.begin() + static_cast<std::ptrdiff_t>(at), b.begin() + static_cast<std::ptrdiff_t>(at + len));
        break;
      }
      case 4: {  // duplicate a range (a repeated datagram or retransmission)
        if (!sz) break;
        const std::size_t at = below(r, static_cast<std::uint32_t>(sz));
        const std::size_t len = std::min<std::size_t>(sz - at, 1 + below(r, 200));
        std::vector<std::uint8_t> c(b.begin() + static_cast<std::ptrdiff_t>(at),
                                    b.begin() + static_cast<std::ptrdiff_t>(at + len));
        b.insert(b.begin() + static_cast<std::ptrdiff_t>(below(r, static_cast<std::uint32_t>(sz + 1))), c.begin(),
                 c.end());
        break;
      }
      case 5:  // truncate
        b.resize(below(r, static_cast<std::uint32_t>(sz + 1)));
        break;
      case 6:
      case 7:
      case 8: {  // mutate a frame's header/payload fields, then repair its CRCs
        if (starts.empty()) break;
        const std::size_t at = starts[below(r, static_cast<std::uint32_t>(starts.size()))];
        if (at + kHeaderSize > b.size()) break;
        const std::size_t span = std::min<std::size_t>(b.size() - at, kHeaderSize + 64);
        const std::size_t off = 2 + below(r, static_cast<std::uint32_t>(span - 2));
        if (below(r, 4) == 0 && off >= kHeaderSize)
          b[at + off] = below(r, 2) ? 0xFF : 0x00;  // counts and record sizes: extremes
        else if (below(r, 6) == 0)
          b[at + 12 + below(r, 2)] ^= static_cast<std::uint8_t>(1u << below(r, 8));  // payload length
        else
          b[at + off] ^= static_cast<std::uint8_t>(1u << below(r, 8));
        fixCrcs(b, at);
        break;
      }
      case 9: {  // a sync word at a random place
        if (sz < 2) break;
        const std::size_t at = below(r, static_cast<std::uint32_t>(sz - 1));
        b[at] = kSync0;
        b[at + 1] = kSync1;
        break;
      }
      default: {  // a valid header claiming a long payload that never comes
        FrameHeader h;
        h.type = static_cast<std::uint8_t>(1 + below(r, 8));
        h.payload_length = below(r, 2) ? below(r, 4096) : kMaxPayload + below(r, 3);
        std::uint8_t hdr[kHeaderSize];
        writeHeader(h, hdr);
        const std::size_t at = below(r, static_cast<std::uint32_t>(sz + 1));
        b.insert(b.begin() + static_cast<std::ptrdiff_t>(at), hdr, hdr + kHeaderSize);
        break;
      }
    }
  }
}

/// Pure noise, sometimes with many sync words.
inline std::vector<std::uint8_t> randomBytes(Rng& r, std::size_t n) {
  std::vector<std::uint8_t> g(n);
  const bool syncy = below(r, 2) == 0;
  for (auto& x : g)
    x = syncy && below(r, 4) == 0 ? (below(r, 2) ? kSync0 : kSync1) : static_cast<std::uint8_t>(r.next());
  return g;
}

/// The decoder's accounting invariants; returns an empty string when they hold.
inline std::string checkInvariants(const FrameDecoder& d) {
  const DecoderCounters& c = d.counters();
  if (c.bytes_fed != c.bytes_in_frames + c.bytes_skipped + d.pendingBytes())
    return "bytes_fed != bytes_in_frames + bytes_skipped + pending";
  const std::uint64_t good = c.frames_ok + c.unknown_type + c.malformed + c.unsupported_major;
  if (good * kFrameOverhead > c.bytes_in_frames) return "more good frames than their bytes allow";
  if (c.queue_overflow > c.frames_ok) return "queue_overflow > frames_ok";
  if (c.newer_minor > good) return "newer_minor > good frames";
  // Each rejection (bad CRC, oversize) skips at least one byte.
  if (c.bad_header_crc + c.bad_payload_crc + c.oversize > c.bytes_skipped) return "rejections > skipped bytes";
  if (c.resyncs > c.bytes_skipped) return "resyncs > skipped bytes";
  if (d.pendingBytes() >= kMaxFrameSize) return "pending bytes beyond one frame";
  return {};
}

}  // namespace starcal::link::testutil
