// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file imu_noise.h
/// The IMU's noise from a static log (`starcal-cli noise`, the workbench's "IMU noise..."
/// dialog; docs/algorithm.md "IMU noise from its own data", docs/formats.md "IMU noise"): the
/// overlapping Allan deviation of the six channels (allan.h), the five-term fit of each
/// (noise_fit.h), and the warnings a static log needs (too short, not static, gaps and clock
/// jumps). The log is streamed: an 8 h log at 200 Hz is read and analysed without holding it.
/// Plain C++20, no I/O beyond reading the log.
#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "attitude.h"
#include "logs/log_reader.h"
#include "noise/noise_fit.h"
#include "scenario.h"

namespace starcal::noise {

inline constexpr int kChannels = 6;
/// "gyro_x", "gyro_y", "gyro_z", "accel_x", "accel_y", "accel_z".
const char* channelName(int c);
inline bool isGyro(int c) { return c < 3; }

/// The units a term is shown in: the scenario's (deg/sqrt(h), ug/sqrt(Hz), deg/h, ug, ...) and
/// SI, with the factor from SI to the display unit.
struct TermUnit {
  const char* display = "";
  const char* si = "";
  double perSi = 1.0;  ///< display value = SI value * perSi
};
TermUnit termUnit(Term t, bool gyro);

struct NoiseWarning {
  /// "too_short_bias_instability", "not_static", "vibration", "gaps", "clock_jumps", "too_short".
  std::string code;
  std::string message;
};

struct ChannelNoise {
  std::string name;
  ChannelCurve curve;
};

struct NoiseReport {
  std::string file;
  std::string source;  ///< "log" (a text IMU log) or "recording"
  std::string format, layout;
  Mat3 axes = Mat3::Identity();
  bool rates = false;  ///< the log has rates (each sample taken as rate x period)
  std::uint64_t samples = 0;
  double periodS = 0.0;    ///< the nominal sample interval (median of the first intervals)
  double durationS = 0.0;  ///< first to last sample
  std::uint64_t pieces = 0, gaps = 0, missingSamples = 0, clockJumps = 0;
  int perDecade = 10;
  double maxTauS = 0.0;  ///< the longest tau analysed (a tenth of the log)
  std::array<ChannelNoise, kChannels> channels;
  std::vector<NoiseWarning> warnings;
  bool cancelled = false;
};

struct NoiseOptions {
  int perDecade = 10;           ///< averaging times per decade
  double maxTauFraction = 0.1;  ///< the longest tau, as a fraction of the samples
  FitOptions fit;
  /// Called with the fraction done (0..1), at most about every 1 %; may be empty.
  std::function<void(double)> progress;
  const std::atomic<bool>* cancel = nullptr;  ///< stops the analysis (report.cancelled)
};

/// Takes the samples of a static log one by one and makes the report.
class NoiseAnalyzer {
 public:
  /// maxSamples: an upper bound on the samples to come (the ring buffers are sized from it).
  /// rates: the samples are rates (rad/s, m/s^2) instead of increments (rad, m/s).
  NoiseAnalyzer(std::uint64_t maxSamples, bool rates, const NoiseOptions& opt = {});
  ~NoiseAnalyzer();
  NoiseAnalyzer(const NoiseAnalyzer&) = delete;
  NoiseAnalyzer& operator=(const NoiseAnalyzer&) = delete;
  /// One sample at t_ns (any epoch), frame m.
  void add(std::int64_t t_ns, const Vec3& a, const Vec3& b);
  std::uint64_t samples() const;
  /// The report (file fields empty: the caller fills them).
  NoiseReport finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

/// A text IMU log (any layout readImuLog reads, with its axis map).
NoiseReport analyzeImuLog(const std::string& path, const live::ImuLogOptions& opt, const NoiseOptions& no = {});
/// The IMU samples of a recording (the first IMU source; frame m as sent).
NoiseReport analyzeRecording(const std::string& path, const NoiseOptions& no = {});
/// A recording (by its magic) or a text log.
NoiseReport analyzeImuFile(const std::string& path, const live::ImuLogOptions& opt, const NoiseOptions& no = {});

/// docs/formats.md, "IMU noise": the curves, the terms (SI and display units), the warnings.
nlohmann::json noiseJson(const NoiseReport& r);
/// The human table: one line per channel and term, then the warnings.
std::string noiseTable(const NoiseReport& r);
/// The curves: channel, tau_s, m, adev, lo, hi, edf, dominant term, model adev.
std::string noiseCsv(const NoiseReport& r);

/// The scenario that simulates a static log of sc's IMU (its noise, biases, site and seed): one hold of
/// the given length at rateHz, and next to no stars (0.01 Hz). For the benchmark's logs and tests.
Scenario staticLogScenario(const Scenario& sc, double seconds, double rateHz);

/// The scenario keys the fit fills, per sensor: white noise imu.arw_deg_sqrt_h /
/// imu.vrw_ug_sqrt_hz, bias instability imu.gyro_bias_instability_deg_h /
/// imu.accel_bias_instability_ug, rate random walk imu.gyro_rrw_deg_h_sqrt_h /
/// imu.accel_rrw_ug_sqrt_h. A key is written only when its term is seen on all three axes;
/// notes (if given) say what was written and what was left, and why.
Scenario withFittedNoise(const Scenario& base, const NoiseReport& r, std::vector<std::string>* notes = nullptr);

}  // namespace starcal::noise
