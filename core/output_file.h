// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file output_file.h
/// Every file the programs write goes through here (docs/formats.md, "Output files"), so that
/// nothing is lost and nothing is destroyed:
///  - a path is resolved first: a symlink is followed to its final target (the target is
///    written, never the link); a directory, a block device or a socket is refused with a
///    message naming the path; a character device (/dev/null, /dev/full, a terminal) or a FIFO
///    is written in place, never replaced;
///  - a regular file is replaced atomically: the data go to a new temporary file beside the
///    target, every write is checked, fsync'd, then renamed over the target (which keeps its
///    permission bits); on any failure the old file stays as it was and the temporary is removed;
///  - a stream (the recording) is written as data come, every write checked; the bytes the OS
///    accepted are counted, so that a full disk says how much was kept.
/// Failures are InputError (writeFileAtomic) or a failed() state with the reason (StreamFile),
/// both naming the path and the system's reason ("No space left on device").
/// Plain C++20 and POSIX, no Qt.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace starcal::io {

/// What an output path is once its symlinks are followed.
struct OutputPath {
  enum class Kind { Missing, Regular, CharDevice, Fifo };
  Kind kind = Kind::Missing;
  std::string target;  ///< the path that is written: path itself, or the final target of its symlinks
};

/// Resolves path for writing (InputError naming path: a directory, a block device, a socket, a
/// symlink loop, or a path that cannot be examined).
OutputPath resolveOutputPath(const std::string& path);

/// Writes data to path: a regular or missing file atomically (temporary file, fsync, rename), a
/// character device or FIFO in place. InputError naming path and the reason when any write fails.
void writeFileAtomic(const std::string& path, const std::string& data);

/// A file written as the data come (a recording). Opened new: an existing regular file is
/// refused (never overwritten); a character device or FIFO is written in place; a symlink is
/// followed. Buffered; every write to the OS is checked. After a failure every call is a no-op
/// and failed() / error() say why; keptBytes() is what the OS accepted.
class StreamFile {
 public:
  /// InputError when path exists as a regular file, cannot be created, or is not writable.
  /// what names the file's role in messages ("recording").
  StreamFile(const std::string& path, const std::string& what);
  ~StreamFile();
  StreamFile(const StreamFile&) = delete;
  StreamFile& operator=(const StreamFile&) = delete;

  /// Appends n bytes (written to the OS when the buffer is full). False once failed.
  bool write(const void* p, std::size_t n);
  /// Marks the end of a unit (a record): keptUnits() counts the units whose every byte the OS accepted.
  void endUnit();
  /// Hands the buffer to the OS. False once failed.
  bool flush();
  /// flush, fsync (regular files) and close; false (and failed()) when any of them fails. Idempotent.
  bool close();
  /// Removes the file when this object created it as a new regular file (after a failure: no
  /// partial output left behind). Closes first.
  void removeCreated();

  bool failed() const { return !error_.empty(); }
  /// "PATH: write failed (No space left on device)"; empty while all is well.
  const std::string& error() const { return error_; }
  std::uint64_t keptBytes() const { return kept_; }
  std::uint64_t keptUnits() const { return keptUnits_; }
  const std::string& path() const { return path_; }
  /// True when the output is a regular file (false: a character device or a FIFO).
  bool regular() const { return regular_; }

 private:
  bool writeOut(const std::uint8_t* p, std::size_t n);
  void fail(const char* op, int err);
  std::string path_, target_, what_, error_;
  int fd_ = -1;
  bool regular_ = false, created_ = false;
  std::vector<std::uint8_t> buf_;
  std::vector<std::size_t> unitEnds_;  // ends of the units in buf_
  std::uint64_t kept_ = 0, keptUnits_ = 0;
};

/// Test seam for the disk-full tests (docs/README.md): once `bytes` more bytes were written by
/// this process through this module (to paths containing pathContains, when not empty), every
/// such write fails like a full disk (ENOSPC), a partial write first. Negative: never (the
/// default). The programs set it from the environment variable STARCAL_TEST_WRITE_LIMIT=N[:TEXT]
/// (app/cli_exit.h, applyTestWriteLimit).
void failWritesAfter(std::int64_t bytes, const std::string& pathContains = std::string());

}  // namespace starcal::io
