// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file link_protocol.h
/// StarCal live-link frame protocol, version 1.1: constants, the frame header and the typed
/// messages. The byte layout is specified in docs/protocol.md; this header is its C++ mirror.
///
/// Everything here is plain C++ (no Qt). Units are SI: rad, m/s, s; times are signed 64-bit
/// nanoseconds in the time base named by the header (TimeBase). Vectors are expressed in the
/// frame named by their suffix (m IMU body, s star sensor, n navigation), see attitude.h.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "attitude.h"

namespace starcal::link {

// ---------------------------------------------------------------------------------------------
// Envelope constants
// ---------------------------------------------------------------------------------------------
inline constexpr std::uint8_t kSync0 = 0xEB;  ///< first byte on the wire
inline constexpr std::uint8_t kSync1 = 0x90;  ///< second byte on the wire
inline constexpr std::uint8_t kVersionMajor = 1;
inline constexpr std::uint8_t kVersionMinor = 1;  ///< this implementation writes 1.1 (1.0 + STAR_ATTITUDE, STAR_DEFINE)
inline constexpr std::size_t kHeaderSize = 26;    ///< bytes 0..25, header CRC included
inline constexpr std::size_t kHeaderCrcOffset = 24;
inline constexpr std::size_t kTrailerSize = 4;  ///< CRC-32 after the payload
inline constexpr std::size_t kFrameOverhead = kHeaderSize + kTrailerSize;
inline constexpr std::uint32_t kMaxPayload = 65536;  ///< largest payload a v1 frame may carry
inline constexpr std::size_t kMaxFrameSize = kFrameOverhead + kMaxPayload;

/// Message type codes (header byte 4). 0x00 is never sent; 0x80..0xFF are vendor-private.
enum class MsgType : std::uint8_t {
  ImuIncrements = 0x01,
  StarList = 0x02,
  TimeSync = 0x03,
  DeviceStatus = 0x04,
  DeviceInfo = 0x05,
  SimTruth = 0x06,
  StarAttitude = 0x07,  ///< since 1.1
  StarDefine = 0x08,    ///< since 1.1
};

/// Time-base codes (header byte 6). Any other value is passed through as "unknown": such
/// times can only be compared with other times of the same source and code.
namespace time_base {
inline constexpr std::uint8_t kDevice = 0;      ///< free-running device clock, arbitrary epoch
inline constexpr std::uint8_t kTai = 1;         ///< TAI, ns since 1970-01-01T00:00:00 TAI (PTP epoch)
inline constexpr std::uint8_t kGps = 2;         ///< GPS time, ns since 1980-01-06T00:00:00 GPS
inline constexpr std::uint8_t kSimulation = 3;  ///< simulation time, ns since scenario start
}  // namespace time_base

/// Header flag bits (header byte 7). Bits 5..7 are reserved: sent as 0, ignored on receipt.
namespace flag {
inline constexpr std::uint8_t kSimulated = 1u << 0;          ///< data come from a simulator
inline constexpr std::uint8_t kPpsLocked = 1u << 1;          ///< device clock disciplined by PPS
inline constexpr std::uint8_t kTimeDiscontinuity = 1u << 2;  ///< clock stepped before this frame
inline constexpr std::uint8_t kRebooted = 1u << 3;           ///< sent during the first second after boot
inline constexpr std::uint8_t kDegraded = 1u << 4;           ///< data valid but of reduced quality
inline constexpr std::uint8_t kDefinedMask = 0x1F;
}  // namespace flag

/// The decoded 26-byte frame header. payload_length and type are filled in by the encoder.
struct FrameHeader {
  std::uint8_t version_major = kVersionMajor;
  std::uint8_t version_minor = kVersionMinor;
  std::uint8_t type = 0;       ///< MsgType code
  std::uint8_t source_id = 0;  ///< sender id, unique per device on a link
  std::uint8_t time_base = time_base::kDevice;
  std::uint8_t flags = 0;      ///< flag::k* bits
  std::uint32_t sequence = 0;  ///< per (source_id, type) frame counter, wraps 2^32 -> 0
  std::uint32_t payload_length = 0;
  std::int64_t tov_ns = 0;  ///< time of validity, ns in time_base (meaning per type: see docs)

  bool operator==(const FrameHeader&) const = default;
};

// ---------------------------------------------------------------------------------------------
// Messages (payloads)
// ---------------------------------------------------------------------------------------------

/// IMU sample status bits.
namespace imu_status {
inline constexpr std::uint32_t kGyroFault = 1u << 0;
inline constexpr std::uint32_t kAccelFault = 1u << 1;
inline constexpr std::uint32_t kGyroSaturated = 1u << 2;
inline constexpr std::uint32_t kAccelSaturated = 1u << 3;
inline constexpr std::uint32_t kTemperatureOutOfRange = 1u << 4;
inline constexpr std::uint32_t kInterpolated = 1u << 5;  ///< sample filled in by the device
inline constexpr std::uint32_t kBuiltInTestFail = 1u << 6;
}  // namespace imu_status

/// One IMU sample: angle and velocity increments integrated over (previous sample, tov_ns].
struct ImuSample {
  std::int64_t tov_ns = 0;       ///< end of the integration interval, absolute, header time base
  Vec3 dtheta_m = Vec3::Zero();  ///< angle increment, rad, IMU frame m
  Vec3 dvel_m = Vec3::Zero();    ///< velocity increment (specific force integral), m/s, frame m
  std::uint32_t status = 0;      ///< imu_status bits
};

/// How sample times travel on the wire. Either way ImuSample::tov_ns holds the absolute time.
enum class ImuTimeMode : std::uint8_t {
  OffsetFromHeader = 0,  ///< wire value = sample tov - header tov (two's complement, mod 2^64)
  Absolute = 1,          ///< wire value = sample tov
};

inline constexpr std::size_t kImuMaxSamples = 50;
inline constexpr std::size_t kImuPrefixSize = 8;   ///< payload bytes before the records
inline constexpr std::size_t kImuRecordSize = 60;  ///< v1.0 bytes per sample record

/// Message 0x01: a batch of 1..50 IMU samples. Header tov = tov of the last sample.
struct ImuBatch {
  ImuTimeMode time_mode = ImuTimeMode::OffsetFromHeader;
  std::uint32_t sample_period_ns = 0;  ///< nominal interval between samples, 0 = unknown
  std::vector<ImuSample> samples;
};

/// Catalogue codes for StarObs::catalogue.
namespace catalogue {
inline constexpr std::uint8_t kNone = 0;       ///< star not identified; id is a track id
inline constexpr std::uint8_t kHipparcos = 1;  ///< HIP number
inline constexpr std::uint8_t kBsc = 2;        ///< Yale Bright Star Catalogue HR number
inline constexpr std::uint8_t kTycho2 = 3;     ///< TYC1*100000+TYC2*10+TYC3 (fits in 32 bits)
inline constexpr std::uint8_t kDefined = 254;  ///< a star announced by STAR_DEFINE (0x08, since 1.1)
inline constexpr std::uint8_t kDevice = 255;   ///< the sensor's own on-board catalogue index
}  // namespace catalogue

/// Star flag bits.
namespace star_flag {
inline constexpr std::uint8_t kIdentified = 1u << 0;
inline constexpr std::uint8_t kSaturated = 1u << 1;
inline constexpr std::uint8_t kNearEdge = 1u << 2;
inline constexpr std::uint8_t kBlended = 1u << 3;  ///< double star or overlapping spots
inline constexpr std::uint8_t kSuspect = 1u << 4;  ///< moving object, hot pixel, low SNR
inline constexpr std::uint8_t kUsedInSolution = 1u << 5;
}  // namespace star_flag

/// One observed star.
struct StarObs {
  std::uint32_t catalogue_id = 0;
  std::uint8_t catalogue = catalogue::kNone;
  Vec3 u_s = Vec3::UnitZ();  ///< unit line-of-sight vector, star-sensor frame s
  float magnitude = 0.0f;    ///< visual magnitude (catalogue or instrumental)
  float sigma_rad = 0.0f;    ///< 1-sigma angular error per axis, rad
  std::uint8_t flags = 0;    ///< star_flag bits
};

inline constexpr std::size_t kStarPrefixSize = 20;
inline constexpr std::size_t kStarRecordSize = 38;

/// Message 0x02: the stars of one exposure. Header tov = exposure_mid_ns.
struct StarList {
  std::uint32_t frame_counter = 0;   ///< the sensor's own exposure counter
  std::int64_t exposure_mid_ns = 0;  ///< mid-exposure time, header time base
  std::uint32_t exposure_ns = 0;     ///< exposure duration, 0 = unknown
  std::vector<StarObs> stars;        ///< 0..65535 (bounded by the payload size)
};

/// Message 0x03: device time to TAI at one PPS edge. Header tov = device_ns.
struct TimeSync {
  std::int64_t device_ns = 0;  ///< device clock at the PPS edge (time base kDevice)
  std::int64_t tai_ns = 0;     ///< TAI at the same edge, ns since 1970-01-01T00:00:00 TAI
  std::uint32_t pps_counter = 0;
  std::uint32_t accuracy_ns = 0xFFFFFFFFu;  ///< 1-sigma accuracy of tai_ns, 0xFFFFFFFF unknown
  std::uint8_t reference = 0;               ///< 0 none/free-running, 1 GNSS, 2 PTP, 3 manual
  std::int8_t tai_minus_utc_s = 0;          ///< leap seconds the device believes in, 0 = unknown
};
inline constexpr std::size_t kTimeSyncSize = 26;

/// Device health bits.
namespace health {
inline constexpr std::uint32_t kGyroFault = 1u << 0;
inline constexpr std::uint32_t kAccelFault = 1u << 1;
inline constexpr std::uint32_t kOpticsFault = 1u << 2;
inline constexpr std::uint32_t kTemperatureWarning = 1u << 3;
inline constexpr std::uint32_t kTemperatureFault = 1u << 4;
inline constexpr std::uint32_t kPowerWarning = 1u << 5;
inline constexpr std::uint32_t kClockUnlocked = 1u << 6;
inline constexpr std::uint32_t kStrayLight = 1u << 7;  ///< Sun, Moon or Earth near the field
inline constexpr std::uint32_t kTxOverflow = 1u << 8;  ///< device dropped frames it could not send
inline constexpr std::uint32_t kCalibrationInvalid = 1u << 9;
}  // namespace health

/// Message 0x04: device status, text-free. Header tov = time of generation.
struct DeviceStatus {
  std::uint32_t health = 0;       ///< health bits
  std::uint32_t error_code = 0;   ///< device-specific numeric code, 0 = none
  float temperature_degC = 0.0f;  ///< main sensor temperature, degC; NaN = unknown
  std::uint32_t uptime_s = 0;
  std::uint32_t frames_dropped = 0;  ///< frames the device failed to send since boot
};
inline constexpr std::size_t kDeviceStatusSize = 20;

/// Device kinds for DeviceInfo::kind.
namespace device_kind {
inline constexpr std::uint8_t kUnknown = 0;
inline constexpr std::uint8_t kImu = 1;
inline constexpr std::uint8_t kStarSensor = 2;
inline constexpr std::uint8_t kCombined = 3;
inline constexpr std::uint8_t kSimulator = 4;
}  // namespace device_kind

inline constexpr std::size_t kMaxInfoString = 255;

/// Message 0x05: device identity. Strings are UTF-8, at most 255 bytes, not NUL-terminated.
struct DeviceInfo {
  std::uint8_t kind = device_kind::kUnknown;
  std::uint32_t serial_number = 0;
  std::string name;
  std::string firmware_version;
};

/// Message 0x06: simulation truth (only from simulated sources). Header tov = time it holds.
struct SimTruth {
  Quat q_n_m = Quat::Identity();      ///< true attitude C_n_m; wire order w, x, y, z
  Vec3 gyro_bias_m = Vec3::Zero();    ///< rad/s, frame m
  Vec3 accel_bias_m = Vec3::Zero();   ///< m/s^2, frame m
  Vec3 install_alpha = Vec3::Zero();  ///< installation angles of C_m_s, rad (installationDcm)
};
inline constexpr std::size_t kSimTruthSize = 104;

/// One star of a STAR_DEFINE: its fixed direction in the inertial frame i of StarCal's simple
/// sky model (paper eq. (6)): r_n(t) = C_n_e(site) * dcmEI(A(t)) * r_i, A(t) the Greenwich
/// apparent sidereal time at the UTC of t.
struct StarDefinition {
  std::uint32_t id = 0;      ///< the catalogue_id a STAR_LIST record with catalogue kDefined carries
  Vec3 r_i = Vec3::UnitZ();  ///< unit direction, inertial frame i
};

inline constexpr std::size_t kStarDefinePrefixSize = 4;
inline constexpr std::size_t kStarDefineRecordSize = 28;  ///< v1.1 bytes per definition record

/// Message 0x08 (since 1.1): defines stars that are in no catalogue (simulated synthetic stars).
/// A STAR_LIST star with catalogue kDefined and id N refers to the last definition of N from
/// the same source. Header tov = time of the announcement (no implied tov: pass it explicitly).
struct StarDefine {
  std::vector<StarDefinition> stars;  ///< 0..65535 (bounded by the payload size: at most 2 340)
};

/// Reference frames c of a STAR_ATTITUDE (StarAttitude::frame).
namespace attitude_frame {
/// The inertial frame i of StarCal's simple sky model (STAR_DEFINE's frame, paper eq. (6)):
/// r_n(t) = C_n_e(site) dcmEI(A(t)) r_i with A the Greenwich apparent sidereal time.
inline constexpr std::uint8_t kSimpleInertial = 0;
/// GCRS (axes those of the ICRS to far below a milliarcsecond). The receiver brings it to n at the
/// frame's time through ERFA (IAU 2006/2000A celestial-to-terrestrial matrix, polar motion, site).
inline constexpr std::uint8_t kGcrs = 1;
}  // namespace attitude_frame

/// STAR_ATTITUDE flag bits.
namespace attitude_flag {
inline constexpr std::uint8_t kDegraded = 1u << 0;  ///< few stars or a poor geometry (the covariance says how poor)
}  // namespace attitude_flag

inline constexpr std::size_t kStarAttitudeSize = 100;  ///< v1.1 payload bytes

/// Message 0x07 (since 1.1): the attitude of a star tracker that outputs attitude instead of
/// star vectors. Header tov = exposure_mid_ns.
struct StarAttitude {
  std::uint32_t frame_counter = 0;             ///< the sensor's own exposure counter
  std::int64_t exposure_mid_ns = 0;            ///< mid-exposure time, header time base
  std::uint32_t exposure_ns = 0;               ///< 0 = unknown
  std::uint8_t frame = attitude_frame::kGcrs;  ///< reference frame c (attitude_frame)
  std::uint8_t flags = 0;                      ///< attitude_flag bits
  std::uint16_t stars_used = 0;                ///< stars in the solution, 0 = unknown
  Quat q_c_s = Quat::Identity();               ///< C_c_s (v_c = q v_s q*), unit; wire order w, x, y, z
  /// Covariance of the attitude error e, rad^2, in s: C_s_c(measured) = Exp([e x]) C_s_c(true).
  /// Upper triangle xx, xy, xz, yy, yz, zz. A sender with sigmas per axis sends the diagonal.
  std::array<double, 6> cov{};
};

/// Any v1 message.
using Message =
    std::variant<ImuBatch, StarList, TimeSync, DeviceStatus, DeviceInfo, SimTruth, StarDefine, StarAttitude>;

/// The type code of a message.
MsgType messageType(const Message& m);
/// Human-readable name of a type code ("imu", "stars", ..., "unknown").
const char* messageTypeName(std::uint8_t type);

/// A decoded frame: header plus typed message.
struct Frame {
  FrameHeader header;
  Message message;
};

}  // namespace starcal::link
