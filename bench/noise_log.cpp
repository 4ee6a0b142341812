// SPDX-License-Identifier: GPL-3.0-or-later
// noise_log: writes a simulated static IMU log (StarCal text layout, docs/formats.md "IMU samples")
// with known noise, for the noise benchmark (bench/noise_bench.sh) and the noise NEES script
// (bench/noise_nees.sh): one hold of the given length at the given rate, the simulator's white
// noise, bias instability and rate random walk (core/simulator.h), and FILE.truth.json with the
// simulated terms in the units `starcal-cli noise --json` reports.
//   noise_log FILE [--hours H] [--rate HZ] [--seed N] [--imu mems|paper]
// mems: per axis x, y, z, gyro ARW 0.07, 0.084, 0.105 deg/sqrt(h), bias instability 2, 2.4, 3
// deg/h, rate random walk 14, 16.8, 21 deg/h/sqrt(h); accelerometer VRW 35, 42, 52.5
// ug/sqrt(Hz), bias instability 15, 18, 22.5 ug, random walk 105, 126, 157.5 ug/sqrt(h);
// correlation times 0.01 to 1e5 s. The white line meets the floor at about 10 s and the floor the
// random walk at about 100 s, so an 8 h log shows all three. paper: paper-group1's IMU (white
// noise only: ARW 0.005 deg/sqrt(h), VRW 10 ug/sqrt(Hz)).
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include <nlohmann/json.hpp>

#include "noise/imu_noise.h"
#include "scenario.h"
#include "simulator.h"
#include "units.h"

using namespace starcal;
using namespace starcal::units;

namespace {

char* put(char* p, double v) {
  *p++ = ' ';
  return std::to_chars(p, p + 32, v, std::chars_format::scientific, 10).ptr;
}

int usage() {
  std::fprintf(stderr, "usage: noise_log FILE [--hours H] [--rate HZ] [--seed N] [--imu mems|paper]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage();
  const std::string path = argv[1];
  double hours = 8.0, rate = 200.0;
  std::uint64_t seed = 1;
  std::string imu = "mems";
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--hours")
      hours = std::atof(argv[i + 1]);
    else if (k == "--rate")
      rate = std::atof(argv[i + 1]);
    else if (k == "--seed")
      seed = std::strtoull(argv[i + 1], nullptr, 10);
    else if (k == "--imu")
      imu = argv[i + 1];
    else
      return usage();
  }
  Scenario sc = noise::staticLogScenario(Scenario::preset("paper-group1"), hours * 3600.0, rate);
  if (imu == "mems") {
    sc.imu.arw = Vec3(0.07, 0.084, 0.105) * kDegPerSqrtHour;
    sc.imu.gyroBiasInstability = Vec3(2.0, 2.4, 3.0) * kDegPerHour;
    sc.imu.gyroRrw = Vec3(14.0, 16.8, 21.0) * kDegPerHour / 60.0;
    sc.imu.vrw = Vec3(35.0, 42.0, 52.5) * kMicroGPerSqrtHz;
    sc.imu.accelBiasInstability = Vec3(15.0, 18.0, 22.5) * kMicroG;
    sc.imu.accelRrw = Vec3(105.0, 126.0, 157.5) * kMicroG / 60.0;
    sc.imu.biasInstabilityTauMin = 0.01;
    sc.imu.biasInstabilityTauMax = 1e5;
  } else if (imu != "paper") {
    return usage();
  }
  Simulator sim(sc, seed);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) {
    std::fprintf(stderr, "noise_log: cannot create %s\n", path.c_str());
    return 3;
  }
  std::fprintf(f, "# simulated static IMU log (bench/noise_log.cpp, --imu %s, seed %llu)\n", imu.c_str(),
               static_cast<unsigned long long>(seed));
  std::fprintf(f, "t[s] dtheta_x[rad] dtheta_y[rad] dtheta_z[rad] dv_x[m/s] dv_y[m/s] dv_z[m/s]\n");
  std::string buf;
  buf.reserve(1 << 22);
  char line[256];
  ImuSample s;
  std::int64_t k = 0;
  const std::int64_t periodNs = std::llround(1e9 / rate);
  while (sim.next(s)) {
    ++k;
    const std::int64_t tn = k * periodNs;  // exact decimal times: t = k / rate
    char* p = line + std::snprintf(line, sizeof line, "%lld.%09lld", static_cast<long long>(tn / 1000000000),
                                   static_cast<long long>(tn % 1000000000));
    for (int a = 0; a < 3; ++a) p = put(p, s.dtheta[a]);
    for (int a = 0; a < 3; ++a) p = put(p, s.dvel[a]);
    *p++ = '\n';
    buf.append(line, p);
    if (buf.size() > (1u << 22) - 256) {
      std::fwrite(buf.data(), 1, buf.size(), f);
      buf.clear();
    }
  }
  std::fwrite(buf.data(), 1, buf.size(), f);
  const bool ok = std::fclose(f) == 0;
  auto v3 = [](const Vec3& v, double k) { return nlohmann::json::array({v.x() * k, v.y() * k, v.z() * k}); };
  nlohmann::json t = {{"samples", k}, {"rate_hz", rate}};
  t["imu"] = imu;
  t["seed"] = seed;
  t["white"] = {{"gyro_deg_sqrt_h", v3(sc.imu.arw, 1 / kDegPerSqrtHour)},
                {"accel_ug_sqrt_hz", v3(sc.imu.vrw, 1 / kMicroGPerSqrtHz)}};
  t["bias_instability"] = {{"gyro_deg_h", v3(sc.imu.gyroBiasInstability, 1 / kDegPerHour)},
                           {"accel_ug", v3(sc.imu.accelBiasInstability, 1 / kMicroG)}};
  t["rate_random_walk"] = {{"gyro_deg_h_sqrt_h", v3(sc.imu.gyroRrw, 60 / kDegPerHour)},
                           {"accel_ug_sqrt_h", v3(sc.imu.accelRrw, 60 / kMicroG)}};
  std::FILE* j = std::fopen((path + ".truth.json").c_str(), "wb");
  if (j) {
    std::fprintf(j, "%s\n", t.dump(2).c_str());
    std::fclose(j);
  }
  std::fprintf(stderr, "noise_log: wrote %s (%lld samples at %g Hz, %g h, --imu %s)\n", path.c_str(),
               static_cast<long long>(k), rate, hours, imu.c_str());
  return ok && j ? 0 : 3;
}
