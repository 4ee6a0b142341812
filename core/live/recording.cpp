// SPDX-License-Identifier: GPL-3.0-or-later
#include "recording.h"

#include <cstring>
#include <filesystem>

#include "error.h"
#include "link_crc.h"
#include "live_session.h"

namespace starcal::live {

namespace {
constexpr char kMagic[8] = {'S', 'T', 'A', 'R', 'C', 'A', 'L', 'R'};
constexpr std::uint32_t kVersion = 1;
void put32(std::uint8_t* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
void put64(std::uint8_t* p, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
std::uint32_t get32(const std::uint8_t* p) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(p[i]) << (8 * i);
  return v;
}
std::uint64_t get64(const std::uint8_t* p) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(p[i]) << (8 * i);
  return v;
}
}  // namespace

void applyRecord(LiveSession& s, const Record& r) {
  switch (r.kind) {
    case RecordKind::Stream: s.feedStream(r.bytes.data(), r.bytes.size(), r.rx_ns); break;
    case RecordKind::Datagram: s.feedDatagram(r.bytes.data(), r.bytes.size(), r.rx_ns); break;
    case RecordKind::Tick: s.tick(r.rx_ns); break;
    case RecordKind::EndOfStream: s.endOfStream(r.rx_ns); break;
  }
}

RecordingWriter::RecordingWriter(const std::string& path, const nlohmann::json& header) : path_(path) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) throw InputError(path + ": recording exists already; refusing to overwrite it");
  f_ = std::fopen(path.c_str(), "wb");
  if (!f_) throw InputError(path + ": cannot create the recording (" + std::strerror(errno) + ")");
  const std::string h = header.dump();
  std::uint8_t head[16];
  std::memcpy(head, kMagic, 8);
  put32(head + 8, kVersion);
  put32(head + 12, static_cast<std::uint32_t>(h.size()));
  std::fwrite(head, 1, 16, f_);
  std::fwrite(h.data(), 1, h.size(), f_);
  std::fflush(f_);
}

RecordingWriter::~RecordingWriter() {
  if (f_) std::fclose(f_);
}

void RecordingWriter::append(RecordKind kind, std::int64_t rx_ns, const std::uint8_t* p, std::size_t n) {
  std::uint8_t head[16] = {};
  head[0] = static_cast<std::uint8_t>(kind);
  put32(head + 4, static_cast<std::uint32_t>(n));
  put64(head + 8, static_cast<std::uint64_t>(rx_ns));
  std::uint32_t crc = link::crc32Ieee(head, 16);
  if (n) crc = link::crc32Ieee(p, n, crc);
  std::uint8_t tail[4];
  put32(tail, crc);
  std::fwrite(head, 1, 16, f_);
  if (n) std::fwrite(p, 1, n, f_);
  std::fwrite(tail, 1, 4, f_);
  ++records_;
  bytes_ += n;
  if (rx_ns - lastFlush_ >= flushIntervalNs) {
    std::fflush(f_);
    lastFlush_ = rx_ns;
  }
}

void RecordingWriter::flush() {
  if (f_) std::fflush(f_);
}

RecordingReader::RecordingReader(const std::string& path) : path_(path) {
  f_ = std::fopen(path.c_str(), "rb");
  if (!f_) throw InputError(path + ": cannot open the recording (" + std::strerror(errno) + ")");
  std::uint8_t head[16];
  if (std::fread(head, 1, 16, f_) != 16 || std::memcmp(head, kMagic, 8) != 0)
    throw InputError(path + ": not a StarCal recording (expected the magic \"STARCALR\")");
  if (get32(head + 8) != kVersion)
    throw InputError(path + ": recording format version " + std::to_string(get32(head + 8)) + ", expected 1");
  const std::uint32_t hl = get32(head + 12);
  if (hl > (1u << 26)) throw InputError(path + ": header length " + std::to_string(hl) + " is not plausible");
  std::string h(hl, '\0');
  if (std::fread(h.data(), 1, hl, f_) != hl) throw InputError(path + ": recording header cut short");
  try {
    header_ = nlohmann::json::parse(h);
  } catch (const std::exception& e) {
    throw InputError(path + ": recording header is not valid JSON (" + e.what() + ")");
  }
}

RecordingReader::~RecordingReader() {
  if (f_) std::fclose(f_);
}

bool RecordingReader::next(Record& r) {
  if (!f_ || truncated_) return false;
  std::uint8_t head[16];
  const std::size_t got = std::fread(head, 1, 16, f_);
  if (got == 0) return false;
  if (got < 16 || head[0] < 1 || head[0] > 4) {
    truncated_ = true;
    return false;
  }
  const std::uint32_t n = get32(head + 4);
  if (n > (1u << 24)) {
    truncated_ = true;
    return false;
  }
  r.kind = static_cast<RecordKind>(head[0]);
  r.rx_ns = static_cast<std::int64_t>(get64(head + 8));
  r.bytes.resize(n);
  std::uint8_t tail[4];
  if ((n && std::fread(r.bytes.data(), 1, n, f_) != n) || std::fread(tail, 1, 4, f_) != 4) {
    truncated_ = true;
    return false;
  }
  std::uint32_t crc = link::crc32Ieee(head, 16);
  if (n) crc = link::crc32Ieee(r.bytes.data(), n, crc);
  if (crc != get32(tail)) {
    truncated_ = true;
    return false;
  }
  ++records_;
  return true;
}

}  // namespace starcal::live
