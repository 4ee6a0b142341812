// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file sim_device.h
/// The simulated device: plays a scenario as live-link frames (IMU batches, star lists with
/// catalogue ids, star definitions for synthetic stars, simulation truth, status and info), with
/// faults injected per frame, and counts what it injected so tests can compare with what the
/// receiver counted. Headless and deterministic (the faults have their own seed); it plays an
/// imperfect rig of its own (RigOptions, rigScenario) with its own seed, so a receiver can only
/// know what the frames tell it. app/live/simdevice_main.cpp paces it and writes it to a socket
/// or a pseudo-terminal.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "link/link_codec.h"
#include "simulator.h"

namespace starcal::sky {
class ObservingContext;
}

namespace starcal::live {

struct FaultOptions {
  double drop = 0.0;       ///< probability per frame of not sending it
  double duplicate = 0.0;  ///< ... of sending it twice
  double reorder = 0.0;    ///< ... of sending it after the next frame of its stream
  double corrupt = 0.0;    ///< ... of flipping one bit (never in the sync word)
  double badStars = 0.0;   ///< probability per star frame that one star's u_s is 0.5 deg off (misidentified)
  int mirrorAxis = -1;  ///< 0, 1, 2: every u_s has that axis mirrored (a wiring or sign slip in the tracker); -1 none
  std::optional<double> clockJump;  ///< s: step the device clock once, at clockJumpAt
  double clockJumpAt = -1.0;        ///< s of simulation time; < 0 = the middle of the run
  std::uint64_t seed = 7;
  double quietTail = 2.0;  ///< s at the end (and around the clock step) without frame faults
};

/// The star sensor as a device of its own, on its own free-running clock:
/// star_device = offset + (1 + drift) * simulation time (+ the clock jump, when one is injected).
struct StarClockOptions {
  bool separate = false;  ///< star lists from starSourceId on time base DEVICE (else from sourceId, simulation time)
  std::uint8_t starSourceId = 2;
  double offset = 0.0;    ///< s, star clock minus simulation time at t = 0
  double driftPpm = 0.0;  ///< ppm, rate error of the star clock
};

/// The device's seed when none is given (starcal-simdevice without --seed): a fixed value of
/// the device's own, never the receiver's or the scenario's seed.
inline constexpr std::uint64_t kDefaultDeviceSeed = 20260415;

/// How the rig differs from the scenario the operator planned. rigScenario applies it.
struct RigOptions {
  /// True initial attitude = the plan's initial attitude + this (pitch, roll, yaw, rad, added
  /// Euler angle by Euler angle, attitude.h convention C_n_m = Rz(yaw) Rx(pitch) Ry(roll)).
  Euler attitudeOffset;
  double jitterAngle = 0.0;  ///< rad: each rotation turns by its planned angle + U(-a, a)
  double jitterStart = 0.0;  ///< s: each rotation after a hold starts U(-s, s) off its planned start
  /// The UTC the device's sky runs at (replaces the scenario's epoch_utc); unset = the scenario's.
  std::optional<std::string> startUtc;
  bool any() const;
};

/// The scenario the rig actually performs, from the operator's scenario sc and the device seed:
///  1. epoch_utc replaced by rig.startUtc (when set);
///  2. point_at segments resolved (sky::resolvePointing) against that sky with the nominal
///     initial attitude: the rig computes its turns from where it believes it is;
///  3. the plan replayed as the rig executes it: from the true initial attitude (nominal +
///     attitudeOffset), each rotate turns about its planned body axis by its planned angle
///     (+ jitter) at its planned rate, each rotate_to turns about the body axis and by the angle
///     (+ jitter) the nominal plan needs from the nominal attitude at that point, with its
///     planned max rate and acceleration (its target becomes the attitude this reaches, so an
///     attitude offset or an earlier rotation's jitter carries through instead of being
///     corrected). Angle jitter is clamped so a turn keeps at least half its planned angle;
///  4. holds as durations that end at their planned end times, the end of a hold followed by a
///     rotation moved by that rotation's start jitter; every hold keeps at least half its
///     planned length (the jitter is clamped). So later segments keep their planned times and a
///     plan that ends with a hold keeps its total duration. A rotation not preceded by a hold
///     gets no start jitter.
/// Jitter draws come from Rng::deriveSeed(seed, 77), two per rotation (angle, then start), in
/// plan order. With no offset and no jitter, steps 3-4 leave the plan as it is.
Scenario rigScenario(const Scenario& sc, const RigOptions& rig, std::uint64_t seed);

/// What the star tracker sends.
enum class StarOutput {
  Vectors,   ///< STAR_LIST: identified stars with u_s (default)
  Attitude,  ///< STAR_ATTITUDE: the attitude solved from the frame's stars (Wahba), with its covariance
};

/// What a DEVICE_INFO frame says of a device.
struct DeviceIdentity {
  std::uint8_t kind = 4;  ///< link::device_kind (4 simulator)
  std::uint32_t serial = 0;
  std::string name = "starcal-simdevice";
  std::string firmware;  ///< "" = "scenario=<name>"
};

struct SimDeviceOptions {
  int batch = 10;  ///< IMU samples per frame (1..50)
  /// The DEVICE_INFO of the IMU's source (sourceId), every 10 s.
  DeviceIdentity identity;
  /// A second DEVICE_INFO for the star sensor, from starClock.starSourceId (also when the star
  /// lists share the IMU's source: the tracker is then named by a source of its own).
  std::optional<DeviceIdentity> starIdentity;
  std::uint8_t sourceId = 1;
  /// TIME_SYNC at every PPS edge (each whole TAI second; TAI = the scenario's UTC epoch in TAI
  /// + simulation time), one per source: the IMU source's device_ns is its simulation clock
  /// (header time base SIMULATION), the star source's its own clock (DEVICE).
  bool sendTimeSync = true;
  double timeSyncJitterNs = 20.0;         ///< 1-sigma noise of the latched device time, ns
  std::uint32_t timeSyncAccuracyNs = 50;  ///< accuracy_ns sent
  StarClockOptions starClock;
  double truthInterval = 1.0;  ///< s between SIM_TRUTH frames (also one at every star frame and at the end)
  bool sendTruth = true;
  FaultOptions faults;
  RigOptions rig;  ///< the rig's imperfections (applied by the SimDevice constructor)
  /// s of simulation time between a star list's time of validity and the moment it goes on the
  /// wire: it follows the IMU frame holding the sample at tov + starLatency (tov unchanged).
  double starLatency = 0.0;
  /// ppm: the IMU source's clock runs fast: its times of validity (IMU, truth, status, info, and
  /// star lists when they share its source) and its TIME_SYNC device_ns read
  /// (1 + ppm 1e-6) x simulation time (+ the clock jump). Non-zero: the source is on time base
  /// DEVICE instead of SIMULATION.
  double imuClockPpm = 0.0;
  StarOutput starOutput = StarOutput::Vectors;
  /// s: star times of validity (lists and attitudes) read this much later than the instant the
  /// stars were seen (star time minus IMU time; --star-time-offset).
  double starTimeOffset = 0.0;
  /// rad/s: while the body turns faster than this the tracker loses its smeared stars and sends
  /// star lists with none (--star-max-rate); 0 = no limit.
  double starMaxRate = 0.0;
};

struct InjectedFaults {
  std::uint64_t frames = 0;  ///< frames generated (before faults)
  std::uint64_t sent = 0;    ///< frames put on the wire (duplicates twice)
  /// reordered: frames that went on the wire after the next frame of their stream (a frame held
  /// back behind one that is then dropped or corrupted arrives in order and is not counted).
  std::uint64_t dropped = 0, duplicated = 0, reordered = 0, corrupted = 0, badStars = 0, clockJumps = 0;
  std::uint64_t imuDropped = 0, imuCorrupted = 0;  ///< the IMU part of dropped and corrupted
  std::uint64_t starDefinitions = 0;               ///< synthetic stars defined (first definitions; repeats not counted)
  std::uint64_t attitudeFrames = 0;                ///< STAR_ATTITUDE frames made (StarOutput::Attitude)
  std::uint64_t attitudeSkipped = 0;               ///< star frames with fewer than 2 stars: no attitude
  std::uint64_t starFramesSmeared = 0;             ///< star frames sent empty: the body turned faster than starMaxRate
  nlohmann::json toJson() const;
};

struct OutFrame {
  double t = 0.0;  ///< simulation time it belongs to, s (for pacing)
  std::uint8_t type = 0;
  std::vector<std::uint8_t> bytes;
};

class SimDevice {
 public:
  /// sc: the operator's scenario; the device plays rigScenario(sc, opt.rig, seed). seed: the
  /// device's own (truth draws, noise, stars, jitter).
  SimDevice(const Scenario& sc, std::uint64_t seed, SimDeviceOptions opt = {});
  /// Appends the frames of the next stretch (one IMU batch and what falls on it). False when
  /// the scenario is over and everything has been returned.
  bool next(std::vector<OutFrame>& out);
  const InjectedFaults& injected() const { return inj_; }
  const Simulator& simulator() const { return sim_; }
  double duration() const { return duration_; }
  std::uint64_t seed() const { return seed_; }
  /// The device's truth for an operator to compare a receiver's result with: gyro and
  /// accelerometer bias, installation angles, true initial attitude, the UTC at t = 0, the
  /// rotations as performed, the clock rate; SI values and the usual display units.
  nlohmann::json truthJson() const;
  /// How a star is sent: catalogue code and id (code 2 with the HR number for a catalogue star
  /// whose id is HR<n>, 255 with its row + 1 for other catalogue stars, 254 with the synthetic
  /// star's id).
  std::pair<std::uint8_t, std::uint32_t> starCode(std::int64_t skyId);

 private:
  void sendFrame(std::vector<OutFrame>& out, double t, const link::Message& m,
                 std::optional<std::int64_t> tov = std::nullopt, bool fromStar = false);
  void sendTimeSyncs(std::vector<OutFrame>& out, double tEdge);
  void flushBatch(std::vector<OutFrame>& out);
  void releaseStars(std::vector<OutFrame>& out, double upTo);
  std::int64_t tov(double t) const;
  std::int64_t starTov(double t) const;  ///< the star sensor's clock (tov() when it shares the IMU's)
  bool faultsAllowed(double t) const;

  std::uint64_t seed_;
  Simulator sim_;
  SimDeviceOptions opt_;
  link::FrameEncoder enc_, starEnc_;
  Rng rng_, syncRng_, defRng_;
  double duration_, jumpAt_;
  std::int64_t shift_ = 0;
  bool jumped_ = false, done_ = false;
  // Per stream: type, + 256 for the star source.
  std::vector<bool> discPending_ = std::vector<bool>(512, false);
  std::vector<std::optional<OutFrame>> heldBack_ = std::vector<std::optional<OutFrame>>(512);
  std::int64_t taiEpochNs_ = 0;  // TAI at simulation time 0, ns since 1970 TAI
  double nextSync_ = 0.0;        // simulation time of the next PPS edge
  std::uint32_t ppsCount_ = 0;
  std::int8_t taiMinusUtc_ = 0;
  link::ImuBatch batch_;
  struct PendingStars {
    double release;  // simulation time it goes on the wire
    link::StarList list;
    link::StarDefine defs;                       // synthetic stars it uses for the first time
    std::optional<link::StarAttitude> attitude;  // StarOutput::Attitude: sent instead of the list
  };
  std::vector<PendingStars> pendingStars_;
  // The steps of next().
  void finish(std::vector<OutFrame>& out);                    ///< the data's end: what is left, held back frames
  void jumpClock(std::vector<OutFrame>& out);                 ///< the clock-jump fault (faults.clockJump)
  void sendDeviceInfo(std::vector<OutFrame>& out, double t);  ///< DEVICE_INFO of the IMU and the star sensor
  void sendTruth(std::vector<OutFrame>& out, double t);       ///< SIM_TRUTH now
  void sendStatus(std::vector<OutFrame>& out, double t);      ///< DEVICE_STATUS
  /// The star frame's STAR_LIST and the STAR_DEFINEs it needs (faults: bad star, mirrored axis).
  PendingStars starList(const StarFrame& f, double t);
  /// The tracker's attitude from the list's stars (StarOutput::Attitude; at least 2 stars).
  link::StarAttitude solveAttitude(const StarFrame& f, const link::StarList& sl);
  /// The simulator's star frame due at t: its list or attitude queued, released when due.
  void takeStarFrame(std::vector<OutFrame>& out, double t);
  std::uint32_t starFrameCounter_ = 0;
  std::map<std::int64_t, std::pair<std::uint8_t, std::uint32_t>> codes_;  // SkyStar id -> (code, id)
  std::set<std::int64_t> defined_;                                        // synthetic ids already defined
  double nextRedefine_ = 10.0;  // next star list whose defined stars are announced again
  bool synthetic_ = false;
  std::shared_ptr<const sky::ObservingContext> astroCtx_;  // catalogue places for StarOutput::Attitude
  double lastT_ = 0.0, lastTruthT_ = -1.0, nextTruth_ = 0.0, nextStatus_ = 0.0, nextInfo_ = 0.0;
  InjectedFaults inj_;
};

}  // namespace starcal::live
