// SPDX-License-Identifier: GPL-3.0-or-later
#include "link/link_decoder.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "link/link_crc.h"

namespace starcal::link {

FrameDecoder::FrameDecoder(DecoderOptions opts) : opts_(opts) {
  opts_.max_payload = std::min(opts_.max_payload, kMaxPayload);
  // Twice the largest frame, so that compaction (moving a pending partial frame to the
  // front) happens at most once per max-frame's worth of consumed bytes in normal streams.
  cap_ = 2 * (kFrameOverhead + opts_.max_payload);
  buf_.reserve(cap_);
}

void FrameDecoder::feed(const std::uint8_t* data, std::size_t n) {
  if (in_feed_) throw std::logic_error("FrameDecoder::feed called from its own callback");
  struct Guard {
    bool& f;
    ~Guard() { f = false; }
  } guard{in_feed_};
  in_feed_ = true;
  while (n > 0) {
    if (pos_ == buf_.size()) {
      buf_.clear();
      pos_ = 0;
    } else if (pos_ > 0 && buf_.size() + n > cap_) {
      buf_.erase(buf_.begin(), buf_.begin() + static_cast<std::ptrdiff_t>(pos_));
      pos_ = 0;
    }
    const std::size_t take = std::min(n, cap_ - buf_.size());
    buf_.insert(buf_.end(), data, data + take);
    c_.bytes_fed += take;
    data += take;
    n -= take;
    parse();
  }
}

void FrameDecoder::skip(std::size_t n) {
  if (n == 0) return;
  if (!skipping_) {
    skipping_ = true;
    ++c_.resyncs;
  }
  pos_ += n;
  c_.bytes_skipped += n;
}

void FrameDecoder::parse() {
  while (tryFrameAt()) {
  }
}

// Examines the bytes at pos_: skips garbage up to the next sync word, checks the header, and
// once the whole frame is there checks the CRC-32 and consumes it. Returns true when it made
// progress and should be called again, false when it needs more bytes.
bool FrameDecoder::tryFrameAt() {
  const std::uint8_t* base = buf_.data();
  const std::size_t size = buf_.size();
  if (!header_ok_) {
    // Hunt for EB 90. A lone EB as the last byte may be the start of a sync word: keep it.
    std::size_t i = pos_;
    while (i < size) {
      const void* hit = std::memchr(base + i, kSync0, size - i);
      if (!hit) {
        i = size;
        break;
      }
      i = static_cast<std::size_t>(static_cast<const std::uint8_t*>(hit) - base);
      if (i + 1 >= size || base[i + 1] == kSync1) break;
      ++i;
    }
    skip(i - pos_);
    if (size - pos_ < kHeaderSize) return false;
    const std::uint8_t* h = base + pos_;
    if (!headerCrcOk(h)) {
      ++c_.bad_header_crc;
      skip(1);
      return true;
    }
    header_ = readHeader(h);
    if (header_.payload_length > opts_.max_payload) {
      ++c_.oversize;
      skip(1);
      return true;
    }
    header_ok_ = true;
  }
  const std::size_t body = kHeaderSize + header_.payload_length;
  const std::size_t frame_len = body + kTrailerSize;
  if (size - pos_ < frame_len) return false;
  const std::uint8_t* f = base + pos_;
  const std::uint32_t got = std::uint32_t(f[body]) | std::uint32_t(f[body + 1]) << 8 |
                            std::uint32_t(f[body + 2]) << 16 | std::uint32_t(f[body + 3]) << 24;
  header_ok_ = false;
  if (crc32Ieee(f, body) != got) {
    // The length may have been a lie (a frame cut short by a lost byte run): the next good
    // frame can start anywhere after this sync word, so search again from the next byte.
    ++c_.bad_payload_crc;
    skip(1);
    return true;
  }
  skipping_ = false;
  c_.bytes_in_frames += frame_len;
  pos_ += frame_len;
  if (header_.version_major != kVersionMajor) {
    ++c_.unsupported_major;
    return true;
  }
  if (header_.version_minor > kVersionMinor) ++c_.newer_minor;
  Frame fr{header_, ImuBatch{}};
  switch (decodePayload(header_, f + kHeaderSize, header_.payload_length, fr.message)) {
    case PayloadResult::UnknownType: ++c_.unknown_type; return true;
    case PayloadResult::Malformed: ++c_.malformed; return true;
    case PayloadResult::Ok: break;
  }
  ++c_.frames_ok;
  deliver(std::move(fr));  // last: the callback may throw, and the frame is already consumed
  return true;
}

void FrameDecoder::deliver(Frame&& f) {
  if (callback_) {
    callback_(f);
    return;
  }
  if (queue_.size() >= opts_.max_queued_frames ||
      queued_payload_ + f.header.payload_length > opts_.max_queued_payload_bytes) {
    ++c_.queue_overflow;
    return;
  }
  queued_payload_ += f.header.payload_length;
  queue_.push_back(std::move(f));
}

bool FrameDecoder::poll(Frame& out) {
  if (queue_.empty()) return false;
  out = std::move(queue_.front());
  queue_.pop_front();
  queued_payload_ -= out.header.payload_length;
  return true;
}

std::optional<Frame> FrameDecoder::poll() {
  Frame f;
  if (!poll(f)) return std::nullopt;
  return f;
}

void FrameDecoder::finish() {
  // No more bytes will come, so a candidate still waiting is truncated (or its length field
  // lied). Abandon it, skip its sync byte, and parse what follows it: the frames behind a cut
  // frame are recovered instead of being thrown away with it.
  while (pendingBytes() > 0) {
    // A lone byte that could only have been the start of a sync word is garbage, not a frame.
    if (header_ok_ || pendingBytes() >= 2) ++c_.truncated;
    header_ok_ = false;
    skip(1);
    parse();
  }
  buf_.clear();
  pos_ = 0;
  skipping_ = false;
}

void FrameDecoder::reset() {
  buf_.clear();
  pos_ = 0;
  header_ok_ = false;
  skipping_ = false;
  queue_.clear();
  queued_payload_ = 0;
  c_ = DecoderCounters{};
}

}  // namespace starcal::link
