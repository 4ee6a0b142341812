// SPDX-License-Identifier: GPL-3.0-or-later
#include "link/link_codec.h"

#include <bit>
#include <cstring>
#include <string>
#include <type_traits>

#include "error.h"
#include "link/link_crc.h"

namespace starcal::link {
namespace {

// Little-endian writer/reader, independent of host byte order. Floats travel as their
// IEEE-754 bit patterns (std::bit_cast), so NaN payloads and -0.0 survive bit-exactly.
class Writer {
 public:
  explicit Writer(std::vector<std::uint8_t>& out) : out_(out) {}
  void u8(std::uint8_t v) { out_.push_back(v); }
  void u16(std::uint16_t v) { put(v, 2); }
  void u32(std::uint32_t v) { put(v, 4); }
  void u64(std::uint64_t v) { put(v, 8); }
  void i64(std::int64_t v) { put(static_cast<std::uint64_t>(v), 8); }
  void f32(float v) { u32(std::bit_cast<std::uint32_t>(v)); }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
  void vec3(const Vec3& v) {
    f64(v.x());
    f64(v.y());
    f64(v.z());
  }
  void bytes(const void* p, std::size_t n) {
    const auto* b = static_cast<const std::uint8_t*>(p);
    out_.insert(out_.end(), b, b + n);
  }

 private:
  void put(std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) out_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  std::vector<std::uint8_t>& out_;
};

class Reader {
 public:
  Reader(const std::uint8_t* p, std::size_t n) : p_(p), n_(n) {}
  bool ok() const { return ok_; }
  std::size_t pos() const { return pos_; }
  std::size_t remaining() const { return ok_ ? n_ - pos_ : 0; }
  bool seek(std::size_t pos) {
    if (pos > n_)
      ok_ = false;
    else
      pos_ = pos;
    return ok_;
  }
  std::uint8_t u8() { return static_cast<std::uint8_t>(get(1)); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(get(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(get(4)); }
  std::uint64_t u64() { return get(8); }
  std::int64_t i64() { return static_cast<std::int64_t>(get(8)); }
  float f32() { return std::bit_cast<float>(u32()); }
  double f64() { return std::bit_cast<double>(u64()); }
  Vec3 vec3() {
    const double x = f64(), y = f64(), z = f64();
    return {x, y, z};
  }
  std::string str(std::size_t n) {
    if (!ok_ || n > n_ - pos_) {
      ok_ = false;
      return {};
    }
    std::string s(reinterpret_cast<const char*>(p_ + pos_), n);
    pos_ += n;
    return s;
  }

 private:
  std::uint64_t get(int n) {
    if (!ok_ || static_cast<std::size_t>(n) > n_ - pos_) {
      ok_ = false;
      return 0;
    }
    std::uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= std::uint64_t(p_[pos_ + i]) << (8 * i);
    pos_ += n;
    return v;
  }
  const std::uint8_t* p_;
  std::size_t n_;
  std::size_t pos_ = 0;
  bool ok_ = true;
};

std::uint64_t le(const std::uint8_t* p, int n) {
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i) v |= std::uint64_t(p[i]) << (8 * i);
  return v;
}

// Modular arithmetic keeps offset <-> absolute conversions exact and free of signed overflow.
std::int64_t addWrap(std::int64_t a, std::int64_t b) {
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(a) + static_cast<std::uint64_t>(b));
}
std::int64_t subWrap(std::int64_t a, std::int64_t b) {
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(a) - static_cast<std::uint64_t>(b));
}

void encodeBody(Writer& w, const ImuBatch& m, std::int64_t header_tov) {
  if (m.samples.empty() || m.samples.size() > kImuMaxSamples)
    throw InputError("link: an IMU batch carries 1.." + std::to_string(kImuMaxSamples) + " samples, got " +
                     std::to_string(m.samples.size()));
  if (m.time_mode != ImuTimeMode::OffsetFromHeader && m.time_mode != ImuTimeMode::Absolute)
    throw InputError("link: IMU time_mode must be 0 (offset) or 1 (absolute)");
  w.u8(static_cast<std::uint8_t>(m.samples.size()));
  w.u8(static_cast<std::uint8_t>(m.time_mode));
  w.u16(static_cast<std::uint16_t>(kImuRecordSize));
  w.u32(m.sample_period_ns);
  for (const ImuSample& s : m.samples) {
    w.i64(m.time_mode == ImuTimeMode::Absolute ? s.tov_ns : subWrap(s.tov_ns, header_tov));
    w.vec3(s.dtheta_m);
    w.vec3(s.dvel_m);
    w.u32(s.status);
  }
}

void encodeBody(Writer& w, const StarList& m, std::int64_t) {
  if (m.stars.size() > 0xFFFF)
    throw InputError("link: a star list carries at most 65535 stars, got " + std::to_string(m.stars.size()));
  w.u32(m.frame_counter);
  w.i64(m.exposure_mid_ns);
  w.u32(m.exposure_ns);
  w.u16(static_cast<std::uint16_t>(m.stars.size()));
  w.u16(static_cast<std::uint16_t>(kStarRecordSize));
  for (const StarObs& s : m.stars) {
    w.u32(s.catalogue_id);
    w.u8(s.catalogue);
    w.vec3(s.u_s);
    w.f32(s.magnitude);
    w.f32(s.sigma_rad);
    w.u8(s.flags);
  }
}

void encodeBody(Writer& w, const TimeSync& m, std::int64_t) {
  w.i64(m.device_ns);
  w.i64(m.tai_ns);
  w.u32(m.pps_counter);
  w.u32(m.accuracy_ns);
  w.u8(m.reference);
  w.u8(static_cast<std::uint8_t>(m.tai_minus_utc_s));
}

void encodeBody(Writer& w, const DeviceStatus& m, std::int64_t) {
  w.u32(m.health);
  w.u32(m.error_code);
  w.f32(m.temperature_degC);
  w.u32(m.uptime_s);
  w.u32(m.frames_dropped);
}

void encodeBody(Writer& w, const DeviceInfo& m, std::int64_t) {
  if (m.name.size() > kMaxInfoString || m.firmware_version.size() > kMaxInfoString)
    throw InputError("link: device name and firmware version are at most 255 bytes each");
  w.u8(m.kind);
  w.u32(m.serial_number);
  w.u8(static_cast<std::uint8_t>(m.name.size()));
  w.bytes(m.name.data(), m.name.size());
  w.u8(static_cast<std::uint8_t>(m.firmware_version.size()));
  w.bytes(m.firmware_version.data(), m.firmware_version.size());
}

void encodeBody(Writer& w, const SimTruth& m, std::int64_t) {
  w.f64(m.q_n_m.w());
  w.f64(m.q_n_m.x());
  w.f64(m.q_n_m.y());
  w.f64(m.q_n_m.z());
  w.vec3(m.gyro_bias_m);
  w.vec3(m.accel_bias_m);
  w.vec3(m.install_alpha);
}

void encodeBody(Writer& w, const StarDefine& m, std::int64_t) {
  if (m.stars.size() > 0xFFFF)
    throw InputError("link: a star definition carries at most 65535 stars, got " + std::to_string(m.stars.size()));
  w.u16(static_cast<std::uint16_t>(m.stars.size()));
  w.u16(static_cast<std::uint16_t>(kStarDefineRecordSize));
  for (const StarDefinition& s : m.stars) {
    w.u32(s.id);
    w.vec3(s.r_i);
  }
}

void encodeBody(Writer& w, const StarAttitude& m, std::int64_t) {
  w.u32(m.frame_counter);
  w.i64(m.exposure_mid_ns);
  w.u32(m.exposure_ns);
  w.u8(m.frame);
  w.u8(m.flags);
  w.u16(m.stars_used);
  w.f64(m.q_c_s.w());
  w.f64(m.q_c_s.x());
  w.f64(m.q_c_s.y());
  w.f64(m.q_c_s.z());
  for (double c : m.cov) w.f64(c);
}

std::vector<std::uint8_t> encodePayloadAt(const Message& m, std::int64_t header_tov) {
  std::vector<std::uint8_t> out;
  Writer w(out);
  std::visit([&](const auto& body) { encodeBody(w, body, header_tov); }, m);
  if (out.size() > kMaxPayload)
    throw InputError("link: payload of " + std::to_string(out.size()) + " bytes exceeds the limit of " +
                     std::to_string(kMaxPayload));
  return out;
}

// ---- payload decoding ----

bool decodeBody(Reader& r, const FrameHeader& h, ImuBatch& m) {
  const std::uint8_t count = r.u8();
  const std::uint8_t mode = r.u8();
  const std::uint16_t rec = r.u16();
  m.sample_period_ns = r.u32();
  if (!r.ok() || count == 0 || count > kImuMaxSamples || mode > 1 || rec < kImuRecordSize) return false;
  if (std::size_t(count) * rec > r.remaining()) return false;
  m.time_mode = static_cast<ImuTimeMode>(mode);
  m.samples.resize(count);
  const std::size_t base = r.pos();
  for (std::size_t i = 0; i < count; ++i) {
    r.seek(base + i * rec);
    ImuSample& s = m.samples[i];
    const std::int64_t t = r.i64();
    s.tov_ns = m.time_mode == ImuTimeMode::Absolute ? t : addWrap(h.tov_ns, t);
    s.dtheta_m = r.vec3();
    s.dvel_m = r.vec3();
    s.status = r.u32();
  }
  return r.ok();
}

bool decodeBody(Reader& r, const FrameHeader&, StarList& m) {
  m.frame_counter = r.u32();
  m.exposure_mid_ns = r.i64();
  m.exposure_ns = r.u32();
  const std::uint16_t count = r.u16();
  const std::uint16_t rec = r.u16();
  if (!r.ok() || rec < kStarRecordSize) return false;
  if (std::size_t(count) * rec > r.remaining()) return false;
  m.stars.resize(count);
  const std::size_t base = r.pos();
  for (std::size_t i = 0; i < count; ++i) {
    r.seek(base + i * rec);
    StarObs& s = m.stars[i];
    s.catalogue_id = r.u32();
    s.catalogue = r.u8();
    s.u_s = r.vec3();
    s.magnitude = r.f32();
    s.sigma_rad = r.f32();
    s.flags = r.u8();
  }
  return r.ok();
}

bool decodeBody(Reader& r, const FrameHeader&, TimeSync& m) {
  m.device_ns = r.i64();
  m.tai_ns = r.i64();
  m.pps_counter = r.u32();
  m.accuracy_ns = r.u32();
  m.reference = r.u8();
  m.tai_minus_utc_s = static_cast<std::int8_t>(r.u8());
  return r.ok();
}

bool decodeBody(Reader& r, const FrameHeader&, DeviceStatus& m) {
  m.health = r.u32();
  m.error_code = r.u32();
  m.temperature_degC = r.f32();
  m.uptime_s = r.u32();
  m.frames_dropped = r.u32();
  return r.ok();
}

bool decodeBody(Reader& r, const FrameHeader&, DeviceInfo& m) {
  m.kind = r.u8();
  m.serial_number = r.u32();
  m.name = r.str(r.u8());
  m.firmware_version = r.str(r.u8());
  return r.ok();
}

bool decodeBody(Reader& r, const FrameHeader&, SimTruth& m) {
  const double w = r.f64(), x = r.f64(), y = r.f64(), z = r.f64();
  m.q_n_m = Quat(w, x, y, z);
  m.gyro_bias_m = r.vec3();
  m.accel_bias_m = r.vec3();
  m.install_alpha = r.vec3();
  return r.ok();
}

bool decodeBody(Reader& r, const FrameHeader&, StarDefine& m) {
  const std::uint16_t count = r.u16();
  const std::uint16_t rec = r.u16();
  if (!r.ok() || rec < kStarDefineRecordSize) return false;
  if (std::size_t(count) * rec > r.remaining()) return false;
  m.stars.resize(count);
  const std::size_t base = r.pos();
  for (std::size_t i = 0; i < count; ++i) {
    r.seek(base + i * rec);
    StarDefinition& s = m.stars[i];
    s.id = r.u32();
    s.r_i = r.vec3();
  }
  return r.ok();
}

bool decodeBody(Reader& r, const FrameHeader&, StarAttitude& m) {
  if (r.remaining() < kStarAttitudeSize) return false;
  m.frame_counter = r.u32();
  m.exposure_mid_ns = r.i64();
  m.exposure_ns = r.u32();
  m.frame = r.u8();
  m.flags = r.u8();
  m.stars_used = r.u16();
  const double w = r.f64(), x = r.f64(), y = r.f64(), z = r.f64();
  m.q_c_s = Quat(w, x, y, z);
  for (double& c : m.cov) c = r.f64();
  return r.ok();
}

template <class T>
PayloadResult decodeAs(const FrameHeader& h, const std::uint8_t* p, std::size_t n, Message& out) {
  T body;
  Reader r(p, n);
  if (!decodeBody(r, h, body)) return PayloadResult::Malformed;
  out = std::move(body);
  return PayloadResult::Ok;
}

}  // namespace

MsgType messageType(const Message& m) {
  static constexpr MsgType kTypes[] = {MsgType::ImuIncrements, MsgType::StarList,    MsgType::TimeSync,
                                       MsgType::DeviceStatus,  MsgType::DeviceInfo,  MsgType::SimTruth,
                                       MsgType::StarDefine,    MsgType::StarAttitude};
  static_assert(std::variant_size_v<Message> == std::size(kTypes));
  return kTypes[m.index()];
}

const char* messageTypeName(std::uint8_t type) {
  switch (static_cast<MsgType>(type)) {
    case MsgType::ImuIncrements: return "imu";
    case MsgType::StarList: return "stars";
    case MsgType::TimeSync: return "timesync";
    case MsgType::DeviceStatus: return "status";
    case MsgType::DeviceInfo: return "info";
    case MsgType::SimTruth: return "truth";
    case MsgType::StarDefine: return "stardefine";
    case MsgType::StarAttitude: return "attitude";
  }
  return "unknown";
}

void writeHeader(const FrameHeader& h, std::uint8_t out[kHeaderSize]) {
  out[0] = kSync0;
  out[1] = kSync1;
  out[2] = h.version_major;
  out[3] = h.version_minor;
  out[4] = h.type;
  out[5] = h.source_id;
  out[6] = h.time_base;
  out[7] = h.flags;
  for (int i = 0; i < 4; ++i) out[8 + i] = static_cast<std::uint8_t>(h.sequence >> (8 * i));
  for (int i = 0; i < 4; ++i) out[12 + i] = static_cast<std::uint8_t>(h.payload_length >> (8 * i));
  const auto t = static_cast<std::uint64_t>(h.tov_ns);
  for (int i = 0; i < 8; ++i) out[16 + i] = static_cast<std::uint8_t>(t >> (8 * i));
  const std::uint16_t crc = crc16CcittFalse(out, kHeaderCrcOffset);
  out[24] = static_cast<std::uint8_t>(crc);
  out[25] = static_cast<std::uint8_t>(crc >> 8);
}

FrameHeader readHeader(const std::uint8_t p[kHeaderSize]) {
  FrameHeader h;
  h.version_major = p[2];
  h.version_minor = p[3];
  h.type = p[4];
  h.source_id = p[5];
  h.time_base = p[6];
  h.flags = p[7];
  h.sequence = static_cast<std::uint32_t>(le(p + 8, 4));
  h.payload_length = static_cast<std::uint32_t>(le(p + 12, 4));
  h.tov_ns = static_cast<std::int64_t>(le(p + 16, 8));
  return h;
}

bool headerCrcOk(const std::uint8_t p[kHeaderSize]) {
  return crc16CcittFalse(p, kHeaderCrcOffset) == static_cast<std::uint16_t>(le(p + kHeaderCrcOffset, 2));
}

std::vector<std::uint8_t> encodePayload(const Message& m) { return encodePayloadAt(m, impliedTov(m).value_or(0)); }

void appendRawFrame(std::vector<std::uint8_t>& out, FrameHeader h, const std::uint8_t* payload, std::size_t n) {
  if (n > kMaxPayload)
    throw InputError("link: payload of " + std::to_string(n) + " bytes exceeds the limit of " +
                     std::to_string(kMaxPayload));
  h.payload_length = static_cast<std::uint32_t>(n);
  const std::size_t start = out.size();
  out.resize(start + kHeaderSize);
  writeHeader(h, out.data() + start);
  if (n) out.insert(out.end(), payload, payload + n);
  const std::uint32_t crc = crc32Ieee(out.data() + start, kHeaderSize + n);
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(crc >> (8 * i)));
}

void appendFrame(std::vector<std::uint8_t>& out, FrameHeader h, const Message& m) {
  h.type = static_cast<std::uint8_t>(messageType(m));
  const std::vector<std::uint8_t> payload = encodePayloadAt(m, h.tov_ns);
  appendRawFrame(out, h, payload.data(), payload.size());
}

std::vector<std::uint8_t> encodeFrame(FrameHeader h, const Message& m) {
  std::vector<std::uint8_t> out;
  appendFrame(out, h, m);
  return out;
}

std::optional<std::int64_t> impliedTov(const Message& m) {
  if (const auto* imu = std::get_if<ImuBatch>(&m)) {
    if (!imu->samples.empty()) return imu->samples.back().tov_ns;
  } else if (const auto* st = std::get_if<StarList>(&m)) {
    return st->exposure_mid_ns;
  } else if (const auto* ts = std::get_if<TimeSync>(&m)) {
    return ts->device_ns;
  } else if (const auto* sa = std::get_if<StarAttitude>(&m)) {
    return sa->exposure_mid_ns;
  }
  return std::nullopt;
}

PayloadResult decodePayload(const FrameHeader& h, const std::uint8_t* p, std::size_t n, Message& out) {
  switch (static_cast<MsgType>(h.type)) {
    case MsgType::ImuIncrements: return decodeAs<ImuBatch>(h, p, n, out);
    case MsgType::StarList: return decodeAs<StarList>(h, p, n, out);
    case MsgType::TimeSync: return decodeAs<TimeSync>(h, p, n, out);
    case MsgType::DeviceStatus: return decodeAs<DeviceStatus>(h, p, n, out);
    case MsgType::DeviceInfo: return decodeAs<DeviceInfo>(h, p, n, out);
    case MsgType::SimTruth: return decodeAs<SimTruth>(h, p, n, out);
    case MsgType::StarDefine: return decodeAs<StarDefine>(h, p, n, out);
    case MsgType::StarAttitude: return decodeAs<StarAttitude>(h, p, n, out);
  }
  return PayloadResult::UnknownType;
}

FrameEncoder::FrameEncoder(std::uint8_t source_id, std::uint8_t time_base, std::uint8_t flags)
    : source_(source_id), time_base_(time_base), flags_(flags) {}

void FrameEncoder::append(std::vector<std::uint8_t>& out, const Message& m, std::uint8_t extra_flags,
                          std::optional<std::int64_t> tov_ns) {
  if (!tov_ns) tov_ns = impliedTov(m);
  if (!tov_ns)
    throw InputError(std::string("link: a ") + messageTypeName(static_cast<std::uint8_t>(messageType(m))) +
                     " frame needs an explicit time of validity");
  FrameHeader h;
  h.source_id = source_;
  h.time_base = time_base_;
  h.flags = static_cast<std::uint8_t>(flags_ | extra_flags);
  h.tov_ns = *tov_ns;
  const auto type = static_cast<std::uint8_t>(messageType(m));
  h.sequence = seq_[type];
  appendFrame(out, h, m);  // may throw: the counter advances only for frames actually made
  ++seq_[type];
}

std::vector<std::uint8_t> FrameEncoder::encode(const Message& m, std::uint8_t extra_flags,
                                               std::optional<std::int64_t> tov_ns) {
  std::vector<std::uint8_t> out;
  append(out, m, extra_flags, tov_ns);
  return out;
}

}  // namespace starcal::link
