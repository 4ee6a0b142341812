// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz target for the live-link decoder.
//
// LLVMFuzzerTestOneInput feeds one input to FrameDecoder whole and in chunks chosen from the
// input's own CRC, and aborts when
//   - the byte accounting invariants break (checkInvariants),
//   - the chunked decode differs from the whole decode (frames or counters),
//   - a decoded frame does not re-encode and decode to itself,
//   - LinkHealth does not see every decoded frame.
// Crashes, hangs and sanitizer reports are found by the fuzzer itself.
//
// Two ways to run it:
//   * libFuzzer (clang): cmake -DCMAKE_CXX_COMPILER=clang++ -DSTARCAL_LINK_LIBFUZZER=ON, then
//     ./fuzz_decoder_libfuzzer -max_total_time=600 corpus/
//   * standalone (g++, what CTest runs): ./fuzz_decoder --seconds 10 --seed 1
//     generates valid frames of every type (STAR_ATTITUDE half the time with extreme but finite
//     covariances and quaternions: 1e308, denormals, 1e154; issue 23), mutates them (bit flips,
//     garbage, cuts, repeats, CRC-repaired field edits, lying length fields) and calls the same
//     entry point.
//     ./fuzz_decoder FILE... replays inputs (e.g. a saved crash). On a crash the standalone
//     driver writes the input to fuzz_decoder_crash.bin in the working directory.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "link/link_codec.h"
#include "link/link_crc.h"
#include "link/link_decoder.h"
#include "link/link_health.h"
#include "link_test_util.h"
#include "random.h"

using namespace starcal;
using namespace starcal::link;
using namespace starcal::link::testutil;

namespace {

[[noreturn]] void failed(const char* what) {
  std::fprintf(stderr, "fuzz_decoder: check failed: %s\n", what);
  std::abort();
}
#define FUZZ_CHECK(cond, what) \
  do {                         \
    if (!(cond)) failed(what); \
  } while (0)

struct Run {
  std::vector<Frame> frames;
  DecoderCounters c;
};

Run decodeChunked(const std::uint8_t* data, std::size_t size, Rng* chunker) {
  Run r;
  FrameDecoder d;
  d.setCallback([&](const Frame& f) { r.frames.push_back(f); });
  std::size_t at = 0;
  while (at < size) {
    const std::size_t n = chunker ? std::min<std::size_t>(size - at, 1 + below(*chunker, 300)) : size;
    d.feed(data + at, n);
    at += n;
    const std::string bad = checkInvariants(d);
    FUZZ_CHECK(bad.empty(), bad.c_str());
  }
  d.finish();
  FUZZ_CHECK(d.pendingBytes() == 0, "pending after finish");
  const std::string bad = checkInvariants(d);
  FUZZ_CHECK(bad.empty(), bad.c_str());
  r.c = d.counters();
  FUZZ_CHECK(r.c.frames_ok == r.frames.size(), "frames_ok != frames delivered");
  FUZZ_CHECK(r.c.bytes_fed == size, "bytes_fed != input size");
  return r;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > (std::size_t(1) << 20)) return 0;
  const Run whole = decodeChunked(data, size, nullptr);
  Rng chunker(crc32Ieee(data, size));
  const Run parts = decodeChunked(data, size, &chunker);
  FUZZ_CHECK(parts.c == whole.c, "chunked counters differ");
  FUZZ_CHECK(parts.frames.size() == whole.frames.size(), "chunked frame count differs");
  LinkHealth health;
  for (std::size_t i = 0; i < whole.frames.size(); ++i) {
    const Frame& f = whole.frames[i];
    FUZZ_CHECK(sameFrame(f, parts.frames[i]), "chunked frame differs");
    FrameHeader h = f.header;
    h.version_minor = 0;
    const std::vector<std::uint8_t> again = encodeFrame(h, f.message);
    const Run re = decodeChunked(again.data(), again.size(), nullptr);
    FUZZ_CHECK(re.frames.size() == 1 && sameMessage(re.frames[0].message, f.message), "re-encode round trip");
    health.onFrame(f.header, static_cast<std::int64_t>(i));
  }
  health.setDecoderCounters(whole.c);
  const LinkTotals t = health.totals();
  FUZZ_CHECK(t.streams.frames + t.untracked_frames == whole.frames.size(), "health frame count");
  FUZZ_CHECK(t.crc_failures == whole.c.crcFailures(), "health crc count");
  return 0;
}

#ifdef STARCAL_FUZZ_STANDALONE
#include <fcntl.h>
#include <unistd.h>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>

namespace {

const std::vector<std::uint8_t>* g_current = nullptr;

extern "C" void onCrash(int sig) {
  if (g_current) {
    const int fd = ::open("fuzz_decoder_crash.bin", O_CREAT | O_WRONLY | O_TRUNC, 0644);
    if (fd >= 0) {
      const ssize_t w = ::write(fd, g_current->data(), g_current->size());
      (void)w;
      ::close(fd);
    }
    const char msg[] = "fuzz_decoder: crashing input written to fuzz_decoder_crash.bin\n";
    const ssize_t w = ::write(2, msg, sizeof msg - 1);
    (void)w;
  }
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

int usage() {
  std::fprintf(stderr, "usage: fuzz_decoder [--seconds S] [--seed N] | FILE...\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 10.0;
  std::uint64_t seed = 1;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--seconds" && i + 1 < argc)
      seconds = std::atof(argv[++i]);
    else if (a == "--seed" && i + 1 < argc)
      seed = std::strtoull(argv[++i], nullptr, 10);
    else if (a.rfind("--", 0) == 0)
      return usage();
    else
      files.push_back(a);
  }
  std::signal(SIGABRT, onCrash);
  std::signal(SIGSEGV, onCrash);
  std::signal(SIGBUS, onCrash);
  std::signal(SIGFPE, onCrash);
  if (!files.empty()) {
    for (const std::string& f : files) {
      std::ifstream in(f, std::ios::binary);
      if (!in) {
        std::fprintf(stderr, "fuzz_decoder: cannot read %s\n", f.c_str());
        return 2;
      }
      const std::vector<std::uint8_t> buf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      g_current = &buf;
      LLVMFuzzerTestOneInput(buf.data(), buf.size());
      std::printf("%s: ok (%zu bytes)\n", f.c_str(), buf.size());
    }
    return 0;
  }

  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const auto deadline = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  Rng rng(seed);
  std::uint64_t iters = 0, bytes = 0;
  std::vector<std::uint8_t> buf;
  g_current = &buf;
  while (Clock::now() < deadline) {
    for (int k = 0; k < 64; ++k, ++iters) {
      const std::uint32_t kind = below(rng, 10);
      if (kind == 0) {
        buf = randomBytes(rng, below(rng, 2000));
      } else {
        // Longer streams now and then, with big IMU batches and star lists.
        const bool big = below(rng, 16) == 0;
        Stream s = randomStream(rng, below(rng, big ? 40 : 6), big ? 50 : 8);
        buf = std::move(s.bytes);
        if (kind != 1) {
          mutate(rng, buf, s.starts);
          if (below(rng, 4) == 0) mutate(rng, buf, s.starts);
        }
      }
      bytes += buf.size();
      LLVMFuzzerTestOneInput(buf.data(), buf.size());
    }
  }
  const double dt = std::chrono::duration<double>(Clock::now() - t0).count();
  std::printf("fuzz_decoder: seed %llu, %llu inputs, %.1f MB in %.1f s (%.0f inputs/s), all checks passed\n",
              static_cast<unsigned long long>(seed), static_cast<unsigned long long>(iters), bytes / 1e6, dt,
              iters / dt);
  return 0;
}
#endif
