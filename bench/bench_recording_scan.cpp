// SPDX-License-Identifier: GPL-3.0-or-later
// The corruption scan of a recording on crafted bodies (issue 23, item 7): after a damaged
// record the reader looks for the next good one. Bodies of many good-looking record heads with
// long lengths made it superlinear (each candidate's L bytes were read and checked: a 32 MB body
// took over 180 s, a 4 MB one 65 s). Now one pass (recording.cpp, scanForGood).
// Bodies, after a valid header: "spaced" a head every 64 bytes claiming 1 MiB (the reads the old
// scan made grow as n x 16 Ki), "dense" a head every 8 bytes claiming 2 MiB, "dense-long" a head
// every 8 bytes claiming 16 MiB - 1 (the most candidates open at once, 2 M: the new scan's worst
// case in memory; only the 32 MB body has candidates that fit). Sizes 4 and 32 MB.
// Reports the wall time to read the whole file, the bytes read (Linux /proc/self/io) and the
// peak RSS; exits 1 when a 32 MB body takes more than twice 8 x its 4 MB one plus 1 s (spaced,
// dense), or reads more than 4 x its size. Run: ctest -L bench -V -R bench_recording_scan, or directly.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "receiver/recording.h"

using namespace starcal;
using namespace starcal::live;

namespace {
std::uint64_t bytesRead() {
  std::ifstream in("/proc/self/io");
  std::string k;
  std::uint64_t v = 0;
  while (in >> k >> v)
    if (k == "rchar:") return v;
  return 0;
}
long peakRssKb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

/// A recording whose body (after its header) is `size` bytes of heads every `step` bytes claiming `len`.
std::string craft(const std::string& dir, const char* name, std::size_t size, std::size_t step, std::uint32_t len) {
  const std::string path = dir + "/" + name;
  std::filesystem::remove(path);
  { RecordingWriter w(path, nlohmann::json{{"schema_version", 1}}); }
  std::string file;
  {
    std::ifstream in(path, std::ios::binary);
    file.assign(std::istreambuf_iterator<char>(in), {});
  }
  auto le32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= std::uint32_t(static_cast<std::uint8_t>(file[at + i])) << (8 * i);
    return v;
  };
  file.resize(16 + le32(12) + (le32(8) >= 2 ? 4 : 0));  // the header only
  std::string unit(step, '\x55');
  const char head[8] = {1,
                        0,
                        0,
                        0,
                        static_cast<char>(len & 0xff),
                        static_cast<char>((len >> 8) & 0xff),
                        static_cast<char>((len >> 16) & 0xff),
                        static_cast<char>(len >> 24)};
  unit.replace(0, 8, head, 8);
  while (file.size() < size) file += unit;
  std::ofstream(path, std::ios::binary) << file;
  return path;
}

struct Result {
  double seconds = 0;
  std::uint64_t read = 0, size = 0;
};

Result scan(const std::string& path) {
  Result r;
  r.size = std::filesystem::file_size(path);
  const std::uint64_t b0 = bytesRead();
  const auto t0 = std::chrono::steady_clock::now();
  RecordingReader rd(path);
  Record rec;
  while (rd.next(rec)) {
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.read = bytesRead() - b0;
  return r;
}
}  // namespace

int main() {
  const std::string dir = (std::filesystem::temp_directory_path() / "starcal_bench_scan").string();
  std::filesystem::create_directories(dir);
  bool ok = true;
  for (const auto& [name, step, len] : {std::tuple<const char*, std::size_t, std::uint32_t>{"spaced", 64, 1u << 20},
                                        {"dense", 8, 1u << 21},
                                        {"dense-long", 8, (1u << 24) - 1}}) {
    Result small, big;
    for (const std::size_t mb : {4, 32}) {
      const std::string p = craft(dir, name, mb << 20, step, len);
      const Result r = scan(p);
      std::filesystem::remove(p);
      (mb == 4 ? small : big) = r;
      std::printf("%-10s %2zu MB: %.2f s, %.1f MB read (%.2f x the file), peak RSS %ld kB\n", name, mb, r.seconds,
                  static_cast<double>(r.read) / 1e6, static_cast<double>(r.read) / static_cast<double>(r.size),
                  peakRssKb());
    }
    // dense-long's 4 MB body has no candidate that fits (each claims 16 MiB): no ratio for it.
    const bool ratio = std::string(name) != "dense-long";
    if ((ratio && big.seconds > 2.0 * 8.0 * small.seconds + 1.0) || (big.read > 0 && big.read > 4 * big.size)) {
      std::printf("%s: not linear\n", name);
      ok = false;
    }
  }
  std::filesystem::remove_all(dir);
  return ok ? 0 : 1;
}
