// SPDX-License-Identifier: GPL-3.0-or-later
#include "receiver/recording.h"

#include <cstring>
#include <deque>
#include <filesystem>
#include <queue>

#include "error.h"
#include "json_util.h"
#include "link/link_crc.h"
#include "output_file.h"
#include "receiver/live_session.h"

namespace starcal::live {

namespace {
constexpr char kMagic[8] = {'S', 'T', 'A', 'R', 'C', 'A', 'L', 'R'};
constexpr std::uint32_t kVersion = kRecordingFormatVersion;
constexpr std::uint32_t kMaxRecordBytes = 1u << 24;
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
    case RecordKind::Closed: break;  // the end of the file, nothing the receiver got
  }
}

RecordingWriter::RecordingWriter(const std::string& path, const nlohmann::json& header) : path_(path) {
  f_ = std::make_unique<io::StreamFile>(path, "recording");
  // Invalid UTF-8 (a path or device string) is replaced, never thrown on.
  const std::string h = header.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::uint8_t head[16];
  std::memcpy(head, kMagic, 8);
  put32(head + 8, kVersion);
  put32(head + 12, static_cast<std::uint32_t>(h.size()));
  // The header is protected as a record is: CRC-32 of the 16 bytes before it and its bytes.
  std::uint8_t tail[4];
  put32(tail, link::crc32Ieee(reinterpret_cast<const std::uint8_t*>(h.data()), h.size(), link::crc32Ieee(head, 16)));
  f_->write(head, 16);
  f_->write(h.data(), h.size());
  f_->write(tail, 4);
  f_->flush();
}

RecordingWriter::~RecordingWriter() { close(); }

bool RecordingWriter::failed() const { return f_->failed(); }
std::string RecordingWriter::error() const { return f_->error(); }
std::uint64_t RecordingWriter::keptRecords() const { return f_->keptUnits(); }
std::uint64_t RecordingWriter::keptBytes() const { return f_->keptBytes(); }

bool RecordingWriter::append(RecordKind kind, std::int64_t rx_ns, const std::uint8_t* p, std::size_t n) {
  if (closed_ || f_->failed()) return false;
  std::uint8_t head[16] = {};
  head[0] = static_cast<std::uint8_t>(kind);
  put32(head + 4, static_cast<std::uint32_t>(n));
  put64(head + 8, static_cast<std::uint64_t>(rx_ns));
  std::uint32_t crc = link::crc32Ieee(head, 16);
  if (n) crc = link::crc32Ieee(p, n, crc);
  std::uint8_t tail[4];
  put32(tail, crc);
  f_->write(head, 16);
  if (n) f_->write(p, n);
  f_->write(tail, 4);
  if (kind == RecordKind::Closed) return !f_->failed();
  f_->endUnit();
  ++records_;
  bytes_ += n;
  lastRx_ = rx_ns;
  if (rx_ns - lastFlush_ >= flushIntervalNs) {
    f_->flush();
    lastFlush_ = rx_ns;
  }
  return !f_->failed();
}

bool RecordingWriter::flush() { return !closed_ && f_->flush(); }

bool RecordingWriter::close() {
  if (closed_) return !f_->failed();
  append(RecordKind::Closed, lastRx_, nullptr, 0);
  closed_ = true;
  return f_->close();
}

void RecordingWriter::removeFile() {
  closed_ = true;
  f_->removeCreated();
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
  version_ = get32(head + 8);
  if (version_ != 1 && version_ != kVersion)
    throw InputError(path + ": recording format version " + std::to_string(version_) + ", expected 1 or " +
                     std::to_string(kVersion));
  const std::uint32_t hl = get32(head + 12);
  if (hl > (1u << 26)) throw InputError(path + ": header length " + std::to_string(hl) + " is not plausible");
  std::string h(hl, '\0');
  if (std::fread(h.data(), 1, hl, f_) != hl) throw InputError(path + ": recording header cut short");
  offset_ = 16 + hl;
  if (version_ >= 2) {
    std::uint8_t tail[4];
    if (std::fread(tail, 1, 4, f_) != 4) throw InputError(path + ": recording header cut short (its CRC is missing)");
    const std::uint32_t crc =
        link::crc32Ieee(reinterpret_cast<const std::uint8_t*>(h.data()), h.size(), link::crc32Ieee(head, 16));
    if (crc != get32(tail))
      throw InputError(path + ": recording header (bytes 0 to " + std::to_string(offset_ + 4) +
                       "): CRC mismatch: the header is damaged; refusing to replay with a changed scenario");
    offset_ += 4;
    maxKind_ = static_cast<std::uint8_t>(RecordKind::Closed);
  } else {
    notes_.push_back(
        "recording format version 1 (written before the header had a checksum and the end record): its "
        "header is not checked, and whether it is complete cannot be told");
  }
  header_ = jsonu::parse(h, path + " (recording header)");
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
  if (head[0] < 1 || head[0] > maxKind_ || head[1] || head[2] || head[3]) return "bad record head (unknown kind)";
  const std::uint32_t n = get32(head + 4);
  if (n > kMaxRecordBytes) return "bad record head (length beyond 16 MiB)";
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

bool RecordingReader::scanForGood(std::uint64_t from, std::uint64_t& found) {
  // One pass over the bytes from `from`, keeping the running CRC-32 C(i) of [from, i). Every
  // offset whose head passes the cheap test (kind, three zero bytes, a length that fits) is a
  // candidate; its record's CRC is that of the bytes [pos, end = pos + 16 + L), which follows
  // from the running CRCs at its two ends: CRC = C(end) ^ crc32Combine(C(pos), 0, end - pos)
  // (link_crc.h). So a candidate costs O(log L) when the pass reaches its end, not a read of its
  // L bytes: the scan is linear in the bytes passed (before, a crafted body of many heads with
  // long lengths cost O(n L): 180 s for 32 MB). Candidates are resolved in the order of their
  // ends; the answer is the first candidate (in offset order) that is good once every earlier
  // one is known to be bad.
  struct Cand {
    std::uint64_t pos;
    std::uint32_t crcAtPos;
    std::uint8_t state;  // 0 open, 1 bad, 2 good
  };
  std::deque<Cand> cands;
  std::uint64_t base = 0, next = 0;                     // absolute index of cands.front(), of the next candidate
  using End = std::pair<std::uint64_t, std::uint64_t>;  // end offset, candidate index
  std::priority_queue<End, std::vector<End>, std::greater<End>> ends;
  constexpr std::size_t kChunk = 1 << 20, kLook = 20;  // lookahead: a head (16) or a tail (4)
  std::vector<std::uint8_t> buf(kChunk + kLook);
  std::uint32_t crc = 0;  // C(crcPos)
  std::uint64_t crcPos = from;
  for (std::uint64_t c0 = from; c0 < size_; c0 += kChunk) {
    const std::size_t want = static_cast<std::size_t>(std::min<std::uint64_t>(kChunk + kLook, size_ - c0));
    if (std::fseek(f_, static_cast<long>(c0), SEEK_SET) != 0 || std::fread(buf.data(), 1, want, f_) != want)
      return false;
    const std::uint64_t c1 = std::min<std::uint64_t>(c0 + kChunk, size_);
    auto crcAt = [&](std::uint64_t i) {
      if (i > crcPos) crc = link::crc32Ieee(buf.data() + (crcPos - c0), static_cast<std::size_t>(i - crcPos), crc);
      crcPos = i;
      return crc;
    };
    for (std::uint64_t i = c0; i < c1; ++i) {
      const std::uint8_t* b = buf.data() + (i - c0);
      while (!ends.empty() && ends.top().first == i) {
        Cand& k = cands[static_cast<std::size_t>(ends.top().second - base)];
        const std::uint32_t rec = crcAt(i) ^ link::crc32Combine(k.crcAtPos, 0, i - k.pos);
        k.state = rec == get32(b) ? 2 : 1;
        ends.pop();
      }
      while (!cands.empty() && cands.front().state == 1) {
        cands.pop_front();
        ++base;
      }
      if (!cands.empty() && cands.front().state == 2) {
        found = cands.front().pos;
        return true;
      }
      if (i + 16 > size_ || b[0] < 1 || b[0] > maxKind_ || b[1] || b[2] || b[3]) continue;
      const std::uint32_t n = get32(b + 4);
      if (n > kMaxRecordBytes || i + 16 + n + 4 > size_) continue;
      cands.push_back({i, crcAt(i), 0});
      ends.push({i + 16 + n, next++});
    }
    crcAt(c1);  // the next chunk's buffer starts at c1
  }
  return false;
}

bool RecordingReader::next(Record& r) {
  if (!f_ || done_) return false;
  for (;;) {
    if (offset_ >= size_) {
      done_ = true;
      return false;
    }
    bool cut = false;
    const char* why = readAt(offset_, r, cut);
    if (!why) {
      offset_ += 16 + r.bytes.size() + 4;
      if (r.kind == RecordKind::Closed) {
        closed_ = true;
        continue;
      }
      closed_ = false;
      if (records_ == 0) firstRx_ = r.rx_ns;
      lastRx_ = r.rx_ns;
      ++records_;
      return true;
    }
    // Corruption: scan on for the next offset whose head and CRC are good. The head test (kind
    // 1..4 or 5, three zero bytes) passes random bytes about once in 2^26, the CRC then decides.
    Corruption c{records_ + 1, offset_, 0, why};
    std::uint64_t pos = size_;
    const bool found = scanForGood(offset_ + 1, pos);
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
  }
}

std::string RecordingReader::describe(const Corruption& c) const {
  return path_ + ": record " + std::to_string(c.record) + " at byte offset " + std::to_string(c.offset) + ": " + c.why +
         "; " + std::to_string(c.skipped) + " bytes skipped" +
         (c.offset + c.skipped >= size_
              ? " to the end of the file (no good record after it)"
              : ", resumed at the next good record (byte offset " + std::to_string(c.offset + c.skipped) + ")");
}

}  // namespace starcal::live
