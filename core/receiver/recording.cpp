// SPDX-License-Identifier: GPL-3.0-or-later
#include "receiver/recording.h"

#include <cstring>
#include <filesystem>

#include "error.h"
#include "json_util.h"
#include "link/link_crc.h"
#include "receiver/live_session.h"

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
  if (std::filesystem::exists(path, ec))
    throw InputError(path + ": recording exists already; refusing to overwrite it");
  f_ = std::fopen(path.c_str(), "wb");
  if (!f_) throw InputError(path + ": cannot create the recording (" + std::strerror(errno) + ")");
  // Invalid UTF-8 (a path or device string) is replaced, never thrown on.
  const std::string h = header.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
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
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a directory, expected a recording file");
  f_ = std::fopen(path.c_str(), "rb");
  if (!f_) throw InputError(path + ": cannot open the recording (" + std::strerror(errno) + ")");
  try {
    readHeader();
  } catch (...) {
    std::fclose(f_);  // the destructor does not run for a constructor that throws
    f_ = nullptr;
    throw;
  }
}

void RecordingReader::readHeader() {
  const std::string& path = path_;
  std::uint8_t head[16];
  if (std::fread(head, 1, 16, f_) != 16 || std::memcmp(head, kMagic, 8) != 0)
    throw InputError(path + ": not a StarCal recording (expected the magic \"STARCALR\")");
  if (get32(head + 8) != kVersion)
    throw InputError(path + ": recording format version " + std::to_string(get32(head + 8)) + ", expected 1");
  const std::uint32_t hl = get32(head + 12);
  if (hl > (1u << 26)) throw InputError(path + ": header length " + std::to_string(hl) + " is not plausible");
  std::string h(hl, '\0');
  if (std::fread(h.data(), 1, hl, f_) != hl) throw InputError(path + ": recording header cut short");
  header_ = jsonu::parse(h, path + " (recording header)");
  offset_ = 16 + hl;
  std::fseek(f_, 0, SEEK_END);
  size_ = static_cast<std::uint64_t>(std::ftell(f_));
  if (!header_.is_object())
    throw InputError(path + ": recording header: expected a JSON object, got " + jsonu::brief(header_));
}

RecordingReader::~RecordingReader() {
  if (f_) std::fclose(f_);
}

const char* RecordingReader::readAt(std::uint64_t off, Record& r, bool& cut) {
  cut = false;
  std::uint8_t head[16];
  if (off + 16 > size_) {
    cut = true;
    return "cut short";
  }
  if (std::fseek(f_, static_cast<long>(off), SEEK_SET) != 0 || std::fread(head, 1, 16, f_) != 16) return "read failed";
  if (head[0] < 1 || head[0] > 4 || head[1] || head[2] || head[3]) return "bad record head (unknown kind)";
  const std::uint32_t n = get32(head + 4);
  if (n > (1u << 24)) return "bad record head (length beyond 16 MiB)";
  if (off + 16 + n + 4 > size_) {
    cut = true;
    return "cut short";
  }
  r.kind = static_cast<RecordKind>(head[0]);
  r.rx_ns = static_cast<std::int64_t>(get64(head + 8));
  r.bytes.resize(n);
  std::uint8_t tail[4];
  if ((n && std::fread(r.bytes.data(), 1, n, f_) != n) || std::fread(tail, 1, 4, f_) != 4) return "read failed";
  std::uint32_t crc = link::crc32Ieee(head, 16);
  if (n) crc = link::crc32Ieee(r.bytes.data(), n, crc);
  if (crc != get32(tail)) return "CRC mismatch";
  return nullptr;
}

bool RecordingReader::next(Record& r) {
  if (!f_ || done_) return false;
  if (offset_ >= size_) {
    done_ = true;
    return false;
  }
  bool cut = false;
  const char* why = readAt(offset_, r, cut);
  if (!why) {
    offset_ += 16 + r.bytes.size() + 4;
    ++records_;
    return true;
  }
  // Corruption: scan on for the next offset whose head and CRC are good. The head test (kind
  // 1..4, three zero bytes) passes random bytes about once in 2^26, so the CRC is rarely computed.
  Corruption c{records_ + 1, offset_, 0, why};
  std::vector<std::uint8_t> buf(1 << 16);
  std::uint64_t pos = offset_ + 1;
  bool found = false;
  while (pos + 16 <= size_ && !found) {
    std::fseek(f_, static_cast<long>(pos), SEEK_SET);
    const std::size_t got = std::fread(buf.data(), 1, buf.size(), f_);
    if (got < 16) break;
    std::size_t i = 0;
    for (; i + 4 <= got; ++i) {
      if (buf[i] < 1 || buf[i] > 4 || buf[i + 1] || buf[i + 2] || buf[i + 3]) continue;
      bool c2 = false;
      if (!readAt(pos + i, r, c2)) {
        found = true;
        break;
      }
    }
    pos += found ? i : (i > 0 ? i : 1);
  }
  if (!found && cut) {
    // A good-looking head whose record runs past the end, and nothing good after it: the
    // writer was stopped mid-record (a flipped length bit would leave good records behind it).
    truncated_ = true;
    truncatedAt_ = offset_;
    done_ = true;
    return false;
  }
  if (!found) pos = size_;
  c.skipped = pos - offset_;
  corruptions_.push_back(c);
  offset_ = pos;
  if (!found) {
    done_ = true;
    return false;
  }
  offset_ += 16 + r.bytes.size() + 4;
  ++records_;
  return true;
}

std::string RecordingReader::describe(const Corruption& c) const {
  return path_ + ": record " + std::to_string(c.record) + " at byte offset " + std::to_string(c.offset) + ": " + c.why +
         "; " + std::to_string(c.skipped) + " bytes skipped" +
         (c.offset + c.skipped >= size_
              ? " to the end of the file (no good record after it)"
              : ", resumed at the next good record (byte offset " + std::to_string(c.offset + c.skipped) + ")");
}

}  // namespace starcal::live
