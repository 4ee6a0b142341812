// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file recording.h
/// Session recordings: every chunk of bytes the receiver got, with its receipt time, in the
/// order it was handed to the LiveSession, so that a replay through the same calls gives the
/// same estimates bit for bit. Format (all little-endian), docs/live.md:
///   magic "STARCALR" (8 bytes), u32 format version (1), u32 header length H,
///   H bytes of UTF-8 JSON (schema_version, scenario, seed, live options, link URL, ...),
///   then records: u8 kind, u8[3] zero, u32 length L, i64 rx_ns, L bytes, u32 CRC-32 (of the
///   16-byte record head and the L bytes).
/// kind: 1 stream bytes, 2 one datagram, 3 tick (L = 0), 4 end of stream (L = 0).
/// A file cut anywhere (receiver killed) replays up to its last complete record (truncated()).
/// A damaged record (bad head or CRC) in the middle is corruption: the reader names it (its
/// index and byte offset), scans on for the next record whose head and CRC are good, and
/// resumes there (corruptions()).
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace starcal::live {

enum class RecordKind : std::uint8_t { Stream = 1, Datagram = 2, Tick = 3, EndOfStream = 4 };

struct Record {
  RecordKind kind = RecordKind::Stream;
  std::int64_t rx_ns = 0;
  std::vector<std::uint8_t> bytes;
};

class LiveSession;
/// Hands a record to the session the way the receiver did.
void applyRecord(LiveSession& s, const Record& r);

class RecordingWriter {
 public:
  /// Creates path (InputError if it exists or cannot be created) and writes the header.
  RecordingWriter(const std::string& path, const nlohmann::json& header);
  ~RecordingWriter();
  RecordingWriter(const RecordingWriter&) = delete;
  RecordingWriter& operator=(const RecordingWriter&) = delete;
  /// Appends a record; flushes to the OS when flushIntervalNs of rx time passed since the last flush.
  void append(RecordKind kind, std::int64_t rx_ns, const std::uint8_t* p, std::size_t n);
  void flush();
  std::uint64_t records() const { return records_; }
  std::uint64_t bytes() const { return bytes_; }
  std::int64_t flushIntervalNs = 200'000'000;

 private:
  std::FILE* f_ = nullptr;
  std::string path_;
  std::int64_t lastFlush_ = 0;
  std::uint64_t records_ = 0, bytes_ = 0;
};

class RecordingReader {
 public:
  /// Opens path and reads the header; InputError naming the file when it is not a recording.
  explicit RecordingReader(const std::string& path);
  ~RecordingReader();
  RecordingReader(const RecordingReader&) = delete;
  RecordingReader& operator=(const RecordingReader&) = delete;
  const nlohmann::json& header() const { return header_; }
  /// A damaged stretch of the file.
  struct Corruption {
    std::uint64_t record = 0;   ///< 1-based index the damaged record would have had
    std::uint64_t offset = 0;   ///< byte offset of its head in the file
    std::uint64_t skipped = 0;  ///< bytes skipped to the next good record (to the end: none found)
    std::string why;            ///< "CRC mismatch", "bad record head", ...
  };
  /// The next good record; false at the end. Damaged records are skipped (corruptions()); a
  /// record cut by the end of the file ends it (truncated()).
  bool next(Record& r);
  bool truncated() const { return truncated_; }
  /// Byte offset of the cut record when truncated().
  std::uint64_t truncatedAt() const { return truncatedAt_; }
  const std::vector<Corruption>& corruptions() const { return corruptions_; }
  std::uint64_t records() const { return records_; }
  /// "FILE: record N at byte offset X: why; K bytes skipped, resumed at the next good record".
  std::string describe(const Corruption& c) const;

 private:
  /// Reads the record at offset (full check); 0 = good, else the reason.
  void readHeader();
  const char* readAt(std::uint64_t offset, Record& r, bool& cut);
  std::FILE* f_ = nullptr;
  std::string path_;
  nlohmann::json header_;
  bool truncated_ = false, done_ = false;
  std::uint64_t records_ = 0, offset_ = 0, size_ = 0, truncatedAt_ = 0;
  std::vector<Corruption> corruptions_;
};

}  // namespace starcal::live
