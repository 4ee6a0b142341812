// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file link_codec.h
/// Encoding of live-link frames and decoding of single, complete payloads (docs/protocol.md).
/// The incremental stream decoder is in link_decoder.h.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "link/link_protocol.h"

namespace starcal::link {

/// Writes the 26-byte header of h, exactly as given (type, payload_length included), and its
/// CRC-16 at bytes 24..25. Does not validate anything: tests use it to build hostile frames.
void writeHeader(const FrameHeader& h, std::uint8_t out[kHeaderSize]);

/// Parses the 26-byte header at p (no CRC check; see headerCrcOk).
FrameHeader readHeader(const std::uint8_t p[kHeaderSize]);
/// True when bytes 24..25 hold the CRC-16/CCITT-FALSE of bytes 0..23.
bool headerCrcOk(const std::uint8_t p[kHeaderSize]);

/// Serialises the v1.1 payload of m (this implementation's layout: 1.0 plus STAR_DEFINE). IMU sample offsets
/// (ImuTimeMode::OffsetFromHeader) are taken relative to impliedTov(m), the tov a frame carrying this payload must
/// have. Throws InputError when m cannot be represented (IMU batch with 0 or more than 50 samples, more than 65535
/// stars, a string longer than 255 bytes, a payload larger than kMaxPayload).
std::vector<std::uint8_t> encodePayload(const Message& m);

/// Appends a whole frame to out: header h with payload_length = n (type as given in h),
/// header CRC, the n payload bytes, CRC-32. Throws InputError when n > kMaxPayload.
void appendRawFrame(std::vector<std::uint8_t>& out, FrameHeader h, const std::uint8_t* payload, std::size_t n);

/// Appends the frame carrying m; h.type and h.payload_length are set from m.
void appendFrame(std::vector<std::uint8_t>& out, FrameHeader h, const Message& m);
/// The frame carrying m as a new buffer.
std::vector<std::uint8_t> encodeFrame(FrameHeader h, const Message& m);

/// The header time of validity a message implies (IMU: last sample, stars: mid-exposure,
/// time sync: device_ns), or nothing for messages that carry no time of their own.
std::optional<std::int64_t> impliedTov(const Message& m);

/// Result of decoding one payload.
enum class PayloadResult {
  Ok,           ///< out holds the message
  UnknownType,  ///< h.type is not a v1 message type: skip the frame
  Malformed,    ///< known type, but the payload is shorter than its fields or out of range
};

/// Decodes the payload of a frame whose CRCs are already checked. Fields appended by later
/// minor versions (bytes after the fields this version knows, longer records) are ignored. Never reads
/// outside [p, p + n) and allocates at most proportionally to n.
PayloadResult decodePayload(const FrameHeader& h, const std::uint8_t* p, std::size_t n, Message& out);

/// A sender: assigns per-type sequence numbers and a fixed source id, time base and flags.
/// Model for device firmware and for the StarCal simulator.
class FrameEncoder {
 public:
  explicit FrameEncoder(std::uint8_t source_id, std::uint8_t time_base = time_base::kDevice, std::uint8_t flags = 0);

  /// Appends m as the next frame of its type. tov_ns defaults to impliedTov(m); a message
  /// without an implied time needs it (InputError otherwise). extra_flags are OR-ed into the
  /// encoder's flags for this frame only.
  void append(std::vector<std::uint8_t>& out, const Message& m, std::uint8_t extra_flags = 0,
              std::optional<std::int64_t> tov_ns = std::nullopt);
  std::vector<std::uint8_t> encode(const Message& m, std::uint8_t extra_flags = 0,
                                   std::optional<std::int64_t> tov_ns = std::nullopt);

  void setFlags(std::uint8_t f) { flags_ = f; }
  std::uint8_t flags() const { return flags_; }
  void setTimeBase(std::uint8_t tb) { time_base_ = tb; }
  std::uint8_t sourceId() const { return source_; }
  /// The sequence number the next frame of this type will carry.
  std::uint32_t nextSequence(std::uint8_t type) const { return seq_[type]; }
  void setNextSequence(std::uint8_t type, std::uint32_t s) { seq_[type] = s; }
  /// A device restart: all counters back to 0.
  void restartCounters() { seq_.fill(0); }

 private:
  std::uint8_t source_;
  std::uint8_t time_base_;
  std::uint8_t flags_;
  std::array<std::uint32_t, 256> seq_{};
};

}  // namespace starcal::link
