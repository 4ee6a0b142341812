// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file recording.h
/// Session recordings: every chunk of bytes the receiver got, with its receipt time, in the
/// order it was handed to the LiveSession, so that a replay through the same calls gives the
/// same estimates bit for bit. Format (all little-endian), docs/live.md section 4:
///   magic "STARCALR" (8 bytes), u32 format version (2), u32 header length H,
///   H bytes of UTF-8 JSON (schema_version, format, scenario, live options, link URL, ...),
///   u32 CRC-32 of the 16 bytes before the JSON and the H bytes (version 2; version 1 has none),
///   then records: u8 kind, u8[3] zero, u32 length L, i64 rx_ns, L bytes, u32 CRC-32 (of the
///   16-byte record head and the L bytes).
/// kind: 1 stream bytes, 2 one datagram, 3 tick (L = 0), 4 end of stream (L = 0), 5 end of the
/// recording (version 2, L = 0): written by close(), so a recording without it was not closed
/// by its writer (the receiver was killed).
/// A file cut anywhere (receiver killed) replays up to its last complete record (truncated()).
/// A damaged record (bad head or CRC) in the middle is corruption: the reader names it (its
/// index and byte offset), scans on for the next record whose head and CRC are good, and
/// resumes there (corruptions()); the scan is linear in the bytes it passes.
/// Version 1 recordings (no header CRC, no end record) are read as before (notes() says so).
/// Every write is checked: a writer whose write fails (a full disk) stops writing, says why
/// (failed(), error()) and how much the OS accepted (keptRecords(), keptBytes()).
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace starcal::io {
class StreamFile;
}

namespace starcal::live {

enum class RecordKind : std::uint8_t { Stream = 1, Datagram = 2, Tick = 3, EndOfStream = 4, Closed = 5 };

/// The format version RecordingWriter writes; RecordingReader also reads version 1.
inline constexpr std::uint32_t kRecordingFormatVersion = 2;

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
  /// Creates path (InputError if it exists as a regular file or cannot be created; a character
  /// device or FIFO is written in place, a symlink followed: io::StreamFile) and writes the header.
  RecordingWriter(const std::string& path, const nlohmann::json& header);
  /// close() when not closed yet (its failure is then only in failed()).
  ~RecordingWriter();
  RecordingWriter(const RecordingWriter&) = delete;
  RecordingWriter& operator=(const RecordingWriter&) = delete;
  /// Appends a record; flushes to the OS when flushIntervalNs of rx time passed since the last
  /// flush. False once a write failed (nothing more is written).
  bool append(RecordKind kind, std::int64_t rx_ns, const std::uint8_t* p, std::size_t n);
  /// Hands what is buffered to the OS; false once a write failed.
  bool flush();
  /// Appends the end-of-recording record, flushes, fsyncs and closes; false when any write failed.
  bool close();
  /// Removes the file when the writer created it (a failed import leaves no partial recording).
  void removeFile();
  std::uint64_t records() const { return records_; }  ///< records appended
  std::uint64_t bytes() const { return bytes_; }      ///< payload bytes appended
  bool failed() const;
  /// "FILE: recording write failed (No space left on device) after K bytes were kept"; "" while well.
  std::string error() const;
  /// Records whose every byte the OS accepted, and the file's bytes it accepted (header included).
  std::uint64_t keptRecords() const;
  std::uint64_t keptBytes() const;
  std::int64_t flushIntervalNs = 200'000'000;

 private:
  std::unique_ptr<io::StreamFile> f_;
  std::string path_;
  std::int64_t lastFlush_ = 0, lastRx_ = 0;
  std::uint64_t records_ = 0, bytes_ = 0;
  bool closed_ = false;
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
  /// 1 or 2 (kRecordingFormatVersion).
  std::uint32_t formatVersion() const { return version_; }
  /// Version 2: the last record read was the end-of-recording record (the writer closed the
  /// file). False for version 1, which has none, and for a recording whose writer was killed.
  bool closed() const { return closed_; }
  /// Receipt times of the first and the last data record read, ns (0 before the first).
  std::int64_t firstRxNs() const { return firstRx_; }
  std::int64_t lastRxNs() const { return lastRx_; }
  /// What a replay should say about the file beyond corruption and truncation ("format version 1:
  /// ..."), in the order found.
  const std::vector<std::string>& notes() const { return notes_; }
  /// "FILE: record N at byte offset X: why; K bytes skipped, resumed at the next good record".
  std::string describe(const Corruption& c) const;

 private:
  void readHeader();
  /// Reads the record at offset (full check); nullptr = good, else the reason.
  const char* readAt(std::uint64_t offset, Record& r, bool& cut);
  /// The first offset >= from holding a good record (head and CRC), in one pass over the bytes
  /// (O(bytes + candidates log candidates)); false when there is none before the end.
  bool scanForGood(std::uint64_t from, std::uint64_t& found);
  std::FILE* f_ = nullptr;
  std::string path_;
  nlohmann::json header_;
  bool truncated_ = false, done_ = false, closed_ = false;
  std::uint32_t version_ = 0;
  std::uint8_t maxKind_ = 4;
  std::uint64_t records_ = 0, offset_ = 0, size_ = 0, truncatedAt_ = 0;
  std::int64_t firstRx_ = 0, lastRx_ = 0;
  std::vector<Corruption> corruptions_;
  std::vector<std::string> notes_;
};

}  // namespace starcal::live
