// SPDX-License-Identifier: GPL-3.0-or-later
#include "output_file.h"

#include <atomic>
#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "error.h"

namespace starcal::io {

namespace {

std::atomic<std::int64_t> gBudget{-1};  // bytes left before the injected ENOSPC; < 0: off
std::string gBudgetPaths;               // only paths containing this (set before any thread writes)

/// write(2) of all n bytes to fd (the file `path`), through the test seam; false with errno set
/// when not all were written.
bool writeAllFd(int fd, const std::string& path, const std::uint8_t* p, std::size_t n, std::size_t& done) {
  done = 0;
  std::size_t allowed = n;
  bool injected = false;
  const bool seam = gBudgetPaths.empty() || path.find(gBudgetPaths) != std::string::npos;
  for (std::int64_t b = seam ? gBudget.load() : -1; b >= 0;) {
    const std::int64_t take = std::min<std::int64_t>(b, static_cast<std::int64_t>(n));
    if (gBudget.compare_exchange_weak(b, b - take)) {
      allowed = static_cast<std::size_t>(take);
      injected = allowed < n;
      break;
    }
  }
  while (done < allowed) {
    const ssize_t w = ::write(fd, p + done, allowed - done);
    if (w < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    if (w == 0) {
      errno = EIO;
      return false;
    }
    done += static_cast<std::size_t>(w);
  }
  if (injected) {
    errno = ENOSPC;
    return false;
  }
  return true;
}

std::string reason(int err) { return std::strerror(err); }

std::string dirOf(const std::string& p) {
  const auto s = p.find_last_of('/');
  if (s == std::string::npos) return ".";
  return s == 0 ? "/" : p.substr(0, s);
}

/// fsync that accepts what cannot be synced (EINVAL: a FIFO, a device).
bool syncOk(int fd) { return ::fsync(fd) == 0 || errno == EINVAL || errno == EROFS; }

}  // namespace

void failWritesAfter(std::int64_t bytes, const std::string& pathContains) {
  gBudgetPaths = pathContains;
  gBudget.store(bytes < 0 ? -1 : bytes);
}

OutputPath resolveOutputPath(const std::string& path) {
  if (path.empty()) throw InputError("output path: expected a file name, got an empty one");
  std::string p = path;
  for (int hop = 0; hop < 40; ++hop) {
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0) {
      if (errno == ENOENT) return {OutputPath::Kind::Missing, p};
      throw InputError(path + ": cannot examine the output path (" + reason(errno) + ")");
    }
    if (S_ISLNK(st.st_mode)) {
      std::string t(4096, '\0');
      const ssize_t n = ::readlink(p.c_str(), t.data(), t.size());
      if (n < 0) throw InputError(path + ": cannot read the symbolic link " + p + " (" + reason(errno) + ")");
      t.resize(static_cast<std::size_t>(n));
      p = (!t.empty() && t[0] == '/') ? t : dirOf(p) + "/" + t;
      continue;
    }
    if (S_ISREG(st.st_mode)) return {OutputPath::Kind::Regular, p};
    if (S_ISCHR(st.st_mode)) return {OutputPath::Kind::CharDevice, p};
    if (S_ISFIFO(st.st_mode)) return {OutputPath::Kind::Fifo, p};
    const std::string what = S_ISDIR(st.st_mode)    ? "is a directory"
                             : S_ISBLK(st.st_mode)  ? "is a block device"
                             : S_ISSOCK(st.st_mode) ? "is a socket"
                                                    : "is not a regular file, a character device or a FIFO";
    throw InputError(path + (p == path ? std::string() : " (-> " + p + ")") + ": " + what +
                     ", expected a file to write: refusing to write over it");
  }
  throw InputError(path + ": too many levels of symbolic links");
}

void writeFileAtomic(const std::string& path, const std::string& data) {
  const OutputPath out = resolveOutputPath(path);
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(data.data());
  std::size_t done = 0;
  if (out.kind == OutputPath::Kind::CharDevice || out.kind == OutputPath::Kind::Fifo) {
    // In place: a device or a pipe is never replaced by a file.
    const int fd = ::open(out.target.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0) throw InputError(path + ": cannot open for writing (" + reason(errno) + ")");
    const bool ok = writeAllFd(fd, out.target, bytes, data.size(), done);
    const int err = errno;
    if (::close(fd) != 0 && ok) throw InputError(path + ": write failed (" + reason(errno) + ")");
    if (!ok)
      throw InputError(path + ": write failed after " + std::to_string(done) + " of " + std::to_string(data.size()) +
                       " bytes (" + reason(err) + ")");
    return;
  }
  // A new file beside the target, never an existing one (O_EXCL: not a stale temporary, not a
  // symlink planted in its place).
  std::string tmp;
  int fd = -1;
  for (int k = 0; k < 100 && fd < 0; ++k) {
    tmp = out.target + (k == 0 ? std::string() : "." + std::to_string(::getpid()) + "." + std::to_string(k)) + ".tmp~";
    fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST) break;
  }
  if (fd < 0) throw InputError(path + ": cannot create a file in " + dirOf(out.target) + " (" + reason(errno) + ")");
  bool ok = writeAllFd(fd, out.target, bytes, data.size(), done);
  const char* op = "write";
  if (ok && out.kind == OutputPath::Kind::Regular) {
    struct stat st {};
    if (::stat(out.target.c_str(), &st) == 0) (void)::fchmod(fd, st.st_mode & 07777);
  }
  if (ok && !(ok = syncOk(fd))) op = "fsync";
  int err = errno;
  if (::close(fd) != 0 && ok) {
    ok = false;
    op = "close";
    err = errno;
  }
  if (ok && ::rename(tmp.c_str(), out.target.c_str()) != 0) {
    ok = false;
    op = "rename";
    err = errno;
  }
  if (!ok) {
    ::unlink(tmp.c_str());
    throw InputError(path + ": " + op + " failed" +
                     (std::strcmp(op, "write") == 0
                          ? " after " + std::to_string(done) + " of " + std::to_string(data.size()) + " bytes"
                          : std::string()) +
                     " (" + reason(err) + "); " +
                     (out.kind == OutputPath::Kind::Regular ? "the file was left as it was" : "nothing was written"));
  }
}

// ---- StreamFile ----

StreamFile::StreamFile(const std::string& path, const std::string& what) : path_(path), what_(what) {
  const OutputPath out = resolveOutputPath(path);
  target_ = out.target;
  if (out.kind == OutputPath::Kind::Regular)
    throw InputError(path + ": " + what + " exists already; refusing to overwrite it");
  if (out.kind == OutputPath::Kind::Missing) {
    fd_ = ::open(target_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    regular_ = created_ = fd_ >= 0;
  } else {
    fd_ = ::open(target_.c_str(), O_WRONLY | O_CLOEXEC);
  }
  if (fd_ < 0) throw InputError(path + ": cannot create the " + what + " (" + reason(errno) + ")");
  buf_.reserve(1 << 16);
}

StreamFile::~StreamFile() { close(); }

void StreamFile::fail(const char* op, int err) {
  if (error_.empty())
    error_ = path_ + ": " + what_ + " " + op + " failed (" + reason(err) + ") after " + std::to_string(kept_) +
             " bytes were kept";
}

bool StreamFile::writeOut(const std::uint8_t* p, std::size_t n) {
  std::size_t done = 0;
  const bool ok = writeAllFd(fd_, target_, p, n, done);
  const int err = errno;
  kept_ += done;
  if (!ok) fail("write", err);
  return ok;
}

bool StreamFile::write(const void* p, std::size_t n) {
  if (failed() || fd_ < 0) return false;
  const auto* b = static_cast<const std::uint8_t*>(p);
  if (buf_.size() + n > buf_.capacity() && !flush()) return false;
  if (n >= buf_.capacity()) return writeOut(b, n);  // unitEnds_ is empty after the flush
  buf_.insert(buf_.end(), b, b + n);
  return true;
}

void StreamFile::endUnit() {
  if (failed()) return;
  if (buf_.empty())
    ++keptUnits_;  // its bytes went out directly
  else
    unitEnds_.push_back(buf_.size());
}

bool StreamFile::flush() {
  if (failed() || fd_ < 0) return false;
  const std::uint64_t before = kept_;
  const bool ok = buf_.empty() || writeOut(buf_.data(), buf_.size());
  const std::uint64_t out = kept_ - before;
  for (const std::size_t e : unitEnds_)
    if (e <= out) ++keptUnits_;
  unitEnds_.clear();
  buf_.clear();
  return ok;
}

bool StreamFile::close() {
  if (fd_ < 0) return !failed();
  bool ok = flush();
  if (ok && regular_ && !syncOk(fd_)) {
    fail("fsync", errno);
    ok = false;
  }
  if (::close(fd_) != 0 && ok) {
    fail("close", errno);
    ok = false;
  }
  fd_ = -1;
  return ok && !failed();
}

void StreamFile::removeCreated() {
  close();
  if (created_) ::unlink(target_.c_str());
  created_ = false;
}

}  // namespace starcal::io
