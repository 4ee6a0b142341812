// SPDX-License-Identifier: GPL-3.0-or-later
// Decode throughput of the live-link FrameDecoder on realistic traffic: 100 Hz IMU sent as
// single-sample frames and as 10-sample batches, 1 Hz star lists of 20 stars, fed in 1400-byte
// chunks (a UDP datagram) and byte by byte (a slow serial driver). Prints frames/s and MB/s.
// Last, the adversarial worst case: nothing but valid headers promising maximal payloads.
#include <chrono>
#include <cstdio>
#include <vector>

#include "link/link_codec.h"
#include "link/link_decoder.h"

using namespace starcal;
using namespace starcal::link;

namespace {

std::vector<std::uint8_t> traffic(std::size_t imu_per_frame, std::size_t seconds, std::size_t* n_frames) {
  FrameEncoder enc(1, time_base::kDevice, flag::kPpsLocked);
  std::vector<std::uint8_t> out;
  std::size_t n = 0;
  std::int64_t t = 0;
  for (std::size_t s = 0; s < seconds; ++s) {
    for (std::size_t k = 0; k < 100 / imu_per_frame; ++k) {
      ImuBatch b;
      b.sample_period_ns = 10'000'000;
      for (std::size_t i = 0; i < imu_per_frame; ++i) {
        t += 10'000'000;
        b.samples.push_back({t, Vec3(1e-6, 2e-6, 3e-6), Vec3(0, 0, 0.098), 0});
      }
      enc.append(out, b);
      ++n;
    }
    StarList st;
    st.exposure_mid_ns = t - 50'000'000;
    st.stars.resize(20);
    enc.append(out, st);
    ++n;
  }
  *n_frames = n;
  return out;
}

void run(const char* name, const std::vector<std::uint8_t>& bytes, std::size_t frames, std::size_t chunk, int reps) {
  FrameDecoder d;
  std::size_t got = 0;
  d.setCallback([&](const Frame&) { ++got; });
  const auto t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < reps; ++r)
    for (std::size_t at = 0; at < bytes.size(); at += chunk)
      d.feed(bytes.data() + at, std::min(chunk, bytes.size() - at));
  const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (got != frames * reps) std::fprintf(stderr, "decoded %zu of %zu frames!\n", got, frames * reps);
  std::printf("%-34s chunk %5zu: %10.0f frames/s  %7.1f MB/s\n", name, chunk, got / dt,
              bytes.size() * double(reps) / dt / 1e6);
}

}  // namespace

int main() {
  std::size_t n1 = 0, n10 = 0;
  const auto single = traffic(1, 200, &n1);     // 20 000 IMU frames + 200 star frames
  const auto batched = traffic(10, 200, &n10);  // 2 000 IMU frames + 200 star frames
  run("IMU 1 sample/frame + stars", single, n1, 1400, 20);
  run("IMU 10 samples/frame + stars", batched, n10, 1400, 20);
  run("IMU 1 sample/frame + stars", single, n1, 1, 2);
  run("IMU 10 samples/frame + stars", batched, n10, 1, 2);

  // Worst case: valid headers that promise 64 KiB payloads that never come (1 MiB of them).
  std::vector<std::uint8_t> hostile;
  FrameHeader h;
  h.type = 0x02;
  h.payload_length = kMaxPayload;
  std::uint8_t hdr[kHeaderSize];
  writeHeader(h, hdr);
  while (hostile.size() < (1u << 20)) hostile.insert(hostile.end(), hdr, hdr + kHeaderSize);
  FrameDecoder d;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t at = 0; at < hostile.size(); at += 1400)
    d.feed(hostile.data() + at, std::min<std::size_t>(1400, hostile.size() - at));
  d.finish();
  const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%-34s chunk  1400: %10.3f MB/s (%llu payload CRCs over 64 KiB)\n", "hostile: max-length headers only",
              hostile.size() / dt / 1e6, static_cast<unsigned long long>(d.counters().bad_payload_crc));
  return 0;
}
