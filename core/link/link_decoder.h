// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file link_decoder.h
/// Incremental stream decoder for live-link frames (docs/protocol.md, "Receiver rules").
///
/// Feed it any bytes, in chunks of any size; it finds frames by their sync word, checks both
/// CRCs and decodes the payload. It resynchronises after garbage or a bad CRC by searching
/// again from the byte after the rejected sync word, so a good frame hidden inside a broken
/// one is still found. Memory is bounded: one frame buffer of kMaxFrameSize bytes plus a
/// queue bounded in frames and in payload bytes. Every byte it is given ends up counted as
/// either part of a good frame, skipped, or pending (waiting for more bytes):
///   bytes_fed == bytes_in_frames + bytes_skipped + pendingBytes().
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "link/link_codec.h"
#include "link/link_protocol.h"

namespace starcal::link {

/// What the decoder has seen. All counters only grow (until reset()).
struct DecoderCounters {
  std::uint64_t bytes_fed = 0;          ///< all bytes given to feed()
  std::uint64_t bytes_in_frames = 0;    ///< bytes of frames whose two CRCs were good
  std::uint64_t bytes_skipped = 0;      ///< bytes discarded: garbage, rejected frames, truncated tails
  std::uint64_t frames_ok = 0;          ///< frames decoded; delivered unless in queue_overflow
  std::uint64_t bad_header_crc = 0;     ///< sync word found, header CRC-16 wrong
  std::uint64_t bad_payload_crc = 0;    ///< header good, CRC-32 over header+payload wrong
  std::uint64_t oversize = 0;           ///< header good, payload_length above the limit
  std::uint64_t unknown_type = 0;       ///< good frame of a type v1 does not define: skipped
  std::uint64_t unsupported_major = 0;  ///< good frame of another major version: skipped
  std::uint64_t malformed = 0;          ///< good CRCs, known type, payload fields invalid: skipped
  std::uint64_t newer_minor = 0;        ///< frames of a later minor version than kVersionMinor (decoded as this one)
  std::uint64_t resyncs = 0;            ///< times the decoder lost frame lock and hunted again
  std::uint64_t truncated = 0;          ///< incomplete frames discarded by finish()
  std::uint64_t queue_overflow = 0;     ///< decoded frames dropped because nobody polled

  /// Checksum failures of either kind.
  std::uint64_t crcFailures() const { return bad_header_crc + bad_payload_crc; }
  bool operator==(const DecoderCounters&) const = default;
};

struct DecoderOptions {
  /// Largest payload accepted; larger declared lengths count as oversize. At most kMaxPayload.
  std::uint32_t max_payload = kMaxPayload;
  /// Queue bounds for poll(); unused when a callback is set.
  std::size_t max_queued_frames = 1024;
  std::size_t max_queued_payload_bytes = std::size_t(4) << 20;
};

class FrameDecoder {
 public:
  using Callback = std::function<void(const Frame&)>;

  explicit FrameDecoder(DecoderOptions opts = {});

  /// Consumes n bytes. Decoded frames go to the callback if one is set (called from inside
  /// feed, in stream order), otherwise into the queue for poll(). Not reentrant: calling
  /// feed() from the callback throws std::logic_error. If the callback throws, the exception
  /// propagates; bytes not yet consumed at that point are not counted in bytes_fed.
  void feed(const std::uint8_t* data, std::size_t n);
  void feed(std::span<const std::uint8_t> bytes) { feed(bytes.data(), bytes.size()); }

  /// Takes the oldest queued frame; false (out untouched) when the queue is empty.
  bool poll(Frame& out);
  std::optional<Frame> poll();
  std::size_t queued() const { return queue_.size(); }

  /// Routes decoded frames to cb instead of the queue (nullptr: back to the queue).
  void setCallback(Callback cb) { callback_ = std::move(cb); }

  /// End of a stream or datagram (file end, TCP close, port closed, the end of each UDP
  /// datagram, since frames never span datagrams): an incomplete frame still pending is
  /// counted as truncated and abandoned, and the bytes after its sync word are parsed again,
  /// so good frames behind a cut frame (whose length field promised more) are recovered.
  /// Afterwards nothing is pending; the decoder can be fed again.
  void finish();
  /// Drops pending bytes and queued frames and zeroes the counters.
  void reset();

  /// Bytes held while waiting for the rest of a frame (or for a possible sync word).
  std::size_t pendingBytes() const { return buf_.size() - pos_; }
  const DecoderCounters& counters() const { return c_; }
  const DecoderOptions& options() const { return opts_; }

 private:
  void parse();
  bool tryFrameAt();  // false: need more bytes
  void skip(std::size_t n);
  void deliver(Frame&& f);

  DecoderOptions opts_;
  std::vector<std::uint8_t> buf_;  // capacity fixed at construction
  std::size_t cap_;
  std::size_t pos_ = 0;     // start of unconsumed bytes
  bool header_ok_ = false;  // the candidate at pos_ passed the header checks
  FrameHeader header_;      // valid when header_ok_
  bool skipping_ = false;   // inside a run of skipped bytes (for resync counting)
  std::deque<Frame> queue_;
  std::size_t queued_payload_ = 0;
  Callback callback_;
  bool in_feed_ = false;
  DecoderCounters c_;
};

}  // namespace starcal::link
