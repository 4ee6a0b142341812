// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file sim_device.h
/// The simulated device: plays a scenario as live-link frames (IMU batches, star lists with
/// catalogue ids, simulation truth, status and info), with faults injected per frame, and
/// counts what it injected so tests can compare with what the receiver counted. Headless and
/// deterministic (the faults have their own seed); app/live/simdevice_main.cpp paces it and
/// writes it to a socket or a pseudo-terminal.
#include <cstdint>
#include <optional>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "link_codec.h"
#include "simulator.h"

namespace starcal::live {

struct FaultOptions {
  double drop = 0.0;       ///< probability per frame of not sending it
  double duplicate = 0.0;  ///< ... of sending it twice
  double reorder = 0.0;    ///< ... of sending it after the next frame of its stream
  double corrupt = 0.0;    ///< ... of flipping one bit (never in the sync word)
  double badStars = 0.0;   ///< probability per star frame that one star's u_s is 0.5 deg off (misidentified)
  std::optional<double> clockJump;  ///< s: step the device clock once, at clockJumpAt
  double clockJumpAt = -1.0;        ///< s of simulation time; < 0 = the middle of the run
  std::uint64_t seed = 7;
  double quietTail = 2.0;  ///< s at the end (and around the clock step) without frame faults
};

/// The star sensor as a device of its own, on its own free-running clock:
/// star_device = offset + (1 + drift) * simulation time (+ the clock jump, when one is injected).
struct StarClockOptions {
  bool separate = false;           ///< star lists from starSourceId on time base DEVICE (else from sourceId, simulation time)
  std::uint8_t starSourceId = 2;
  double offset = 0.0;             ///< s, star clock minus simulation time at t = 0
  double driftPpm = 0.0;           ///< ppm, rate error of the star clock
};

struct SimDeviceOptions {
  int batch = 10;                 ///< IMU samples per frame (1..50)
  std::uint8_t sourceId = 1;
  /// TIME_SYNC at every PPS edge (each whole TAI second; TAI = the scenario's UTC epoch in TAI
  /// + simulation time), one per source: the IMU source's device_ns is its simulation clock
  /// (header time base SIMULATION), the star source's its own clock (DEVICE).
  bool sendTimeSync = true;
  double timeSyncJitterNs = 20.0;        ///< 1-sigma noise of the latched device time, ns
  std::uint32_t timeSyncAccuracyNs = 50;  ///< accuracy_ns sent
  StarClockOptions starClock;
  double truthInterval = 1.0;     ///< s between SIM_TRUTH frames (also one at every star frame and at the end)
  bool sendTruth = true;
  FaultOptions faults;
};

struct InjectedFaults {
  std::uint64_t frames = 0;  ///< frames generated (before faults)
  std::uint64_t sent = 0;    ///< frames put on the wire (duplicates twice)
  /// reordered: frames that went on the wire after the next frame of their stream (a frame held
  /// back behind one that is then dropped or corrupted arrives in order and is not counted).
  std::uint64_t dropped = 0, duplicated = 0, reordered = 0, corrupted = 0, badStars = 0, clockJumps = 0;
  std::uint64_t imuDropped = 0, imuCorrupted = 0;  ///< the IMU part of dropped and corrupted
  nlohmann::json toJson() const;
};

struct OutFrame {
  double t = 0.0;  ///< simulation time it belongs to, s (for pacing)
  std::uint8_t type = 0;
  std::vector<std::uint8_t> bytes;
};

class SimDevice {
 public:
  SimDevice(const Scenario& sc, std::uint64_t seed, SimDeviceOptions opt = {});
  /// Appends the frames of the next stretch (one IMU batch and what falls on it). False when
  /// the scenario is over and everything has been returned.
  bool next(std::vector<OutFrame>& out);
  const InjectedFaults& injected() const { return inj_; }
  const Simulator& simulator() const { return sim_; }
  double duration() const { return duration_; }

 private:
  void sendFrame(std::vector<OutFrame>& out, double t, const link::Message& m, std::optional<std::int64_t> tov = std::nullopt,
                 bool fromStar = false);
  void sendTimeSyncs(std::vector<OutFrame>& out, double tEdge);
  void flushBatch(std::vector<OutFrame>& out);
  std::int64_t tov(double t) const;
  std::int64_t starTov(double t) const;  ///< the star sensor's clock (tov() when it shares the IMU's)
  bool faultsAllowed(double t) const;

  Simulator sim_;
  SimDeviceOptions opt_;
  link::FrameEncoder enc_, starEnc_;
  Rng rng_, syncRng_;
  double duration_, jumpAt_;
  std::int64_t shift_ = 0;
  bool jumped_ = false, done_ = false;
  std::uint8_t starCatalogue_;
  // Per stream: type, + 256 for the star source.
  std::vector<bool> discPending_ = std::vector<bool>(512, false);
  std::vector<std::optional<OutFrame>> heldBack_ = std::vector<std::optional<OutFrame>>(512);
  std::int64_t taiEpochNs_ = 0;  // TAI at simulation time 0, ns since 1970 TAI
  double nextSync_ = 0.0;        // simulation time of the next PPS edge
  std::uint32_t ppsCount_ = 0;
  std::int8_t taiMinusUtc_ = 0;
  link::ImuBatch batch_;
  double lastT_ = 0.0, lastTruthT_ = -1.0, nextTruth_ = 0.0, nextStatus_ = 0.0, nextInfo_ = 0.0;
  InjectedFaults inj_;
};

}  // namespace starcal::live
