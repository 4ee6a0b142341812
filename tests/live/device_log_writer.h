// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file device_log_writer.h
/// Shared by the tests that calibrate a simulated device from its logs (tst_attitude_output,
/// tst_compensate): the device's link frames, and those frames written as the device logs of
/// docs/formats.md.
#include <QTemporaryDir>

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "link/link_decoder.h"
#include "logs/log_reader.h"
#include "simdevice/sim_device.h"

namespace starcal::live {

/// The device's frames, one chunk per call of SimDevice::next.
inline std::vector<std::vector<std::uint8_t>> deviceChunks(const Scenario& device, std::uint64_t seed,
                                                           const SimDeviceOptions& o, RunTruth* truth = nullptr) {
  SimDevice dev(device, seed, o);
  if (truth) *truth = dev.simulator().truth();
  std::vector<std::vector<std::uint8_t>> chunks;
  std::vector<OutFrame> frames;
  while (dev.next(frames)) {
    std::vector<std::uint8_t> buf;
    for (const auto& f : frames) buf.insert(buf.end(), f.bytes.begin(), f.bytes.end());
    frames.clear();
    chunks.push_back(std::move(buf));
  }
  return chunks;
}

/// The device's frames written as the device logs of docs/formats.md: IMU increments (t[ns] on
/// the device's clock), the tracker's attitude records (c = GCRS or the simple frame) or its star
/// vectors (catalogue code and id as sent: a catalogue scenario), and the clock pairs of its
/// TIME_SYNC frames.
inline ImportOptions writeLogs(const std::vector<std::vector<std::uint8_t>>& chunks, const QTemporaryDir& dir) {
  ImportOptions io;
  io.imuFile = dir.filePath("imu.txt").toStdString();
  io.starFile = dir.filePath("attitude.txt").toStdString();
  io.syncFile = dir.filePath("sync.txt").toStdString();
  std::FILE* imu = std::fopen(io.imuFile.c_str(), "w");
  std::FILE* att = std::fopen(io.starFile.c_str(), "w");
  std::FILE* syn = std::fopen(io.syncFile.c_str(), "w");
  std::fprintf(imu, "t[ns] dtheta_x[rad] dtheta_y[rad] dtheta_z[rad] dv_x[m/s] dv_y[m/s] dv_z[m/s]\n");
  std::fprintf(att,
               "t[ns] q_w q_x q_y q_z c_xx[rad2] c_xy[rad2] c_xz[rad2] c_yy[rad2] c_yz[rad2] c_zz[rad2] frame stars\n");
  std::fprintf(syn, "device[ns] tai[s] accuracy[ns] clock\n");
  const std::string vecFile = dir.filePath("stars.txt").toStdString();
  std::FILE* vec = nullptr;  // star vectors (STAR_LIST), when the device sends them
  link::FrameDecoder d;
  link::Frame fr;
  for (const auto& c : chunks) {
    d.feed(c.data(), c.size());
    while (d.poll(fr)) {
      if (const auto* b = std::get_if<link::ImuBatch>(&fr.message)) {
        for (const auto& x : b->samples)
          std::fprintf(imu, "%lld %.17g %.17g %.17g %.17g %.17g %.17g\n", static_cast<long long>(x.tov_ns),
                       x.dtheta_m.x(), x.dtheta_m.y(), x.dtheta_m.z(), x.dvel_m.x(), x.dvel_m.y(), x.dvel_m.z());
      } else if (const auto* a = std::get_if<link::StarAttitude>(&fr.message)) {
        std::fprintf(att, "%lld %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %s %d\n",
                     static_cast<long long>(a->exposure_mid_ns), a->q_c_s.w(), a->q_c_s.x(), a->q_c_s.y(), a->q_c_s.z(),
                     a->cov[0], a->cov[1], a->cov[2], a->cov[3], a->cov[4], a->cov[5],
                     a->frame == link::attitude_frame::kGcrs ? "gcrs" : "simple-inertial", int(a->stars_used));
      } else if (const auto* sl = std::get_if<link::StarList>(&fr.message)) {
        if (!vec) {
          vec = std::fopen(vecFile.c_str(), "w");
          std::fprintf(vec, "t[ns] code id u_x u_y u_z sigma[rad]\n");
        }
        if (sl->stars.empty()) std::fprintf(vec, "%lld - - - - - -\n", static_cast<long long>(sl->exposure_mid_ns));
        for (const auto& o : sl->stars)
          std::fprintf(vec, "%lld %d %u %.17g %.17g %.17g %.9g\n", static_cast<long long>(sl->exposure_mid_ns),
                       int(o.catalogue), static_cast<unsigned>(o.catalogue_id), o.u_s.x(), o.u_s.y(), o.u_s.z(),
                       static_cast<double>(o.sigma_rad));
      } else if (const auto* t = std::get_if<link::TimeSync>(&fr.message)) {
        std::fprintf(syn, "%lld %lld.%09lld 50 both\n", static_cast<long long>(t->device_ns),
                     static_cast<long long>(t->tai_ns / 1'000'000'000),
                     static_cast<long long>(t->tai_ns % 1'000'000'000));
      }
    }
  }
  std::fclose(imu);
  std::fclose(att);
  std::fclose(syn);
  if (vec) {
    std::fclose(vec);
    io.starFile = vecFile;
  }
  return io;
}

}  // namespace starcal::live
