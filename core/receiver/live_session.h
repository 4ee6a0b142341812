// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file live_session.h
/// LiveSession: bytes from a live link (or a recording of one) in, engine events out.
///
/// Pipeline: FrameDecoder (CRC, resync) -> LinkHealth (gaps, duplicates, reordering, reboots,
/// clock steps) -> IMU reorder buffer -> conversion to engine events:
///  - IMU batches become ImuSample (dt from consecutive times of validity); gaps of up to
///    maxBridgeSamples are bridged by holding the last rates (flagged, counted, attitude
///    covariance inflated by the feeder); a larger gap stops the session with the reason.
///  - star lists wait until the IMU time reaches their time of validity; each identified star
///    becomes a StarMeasurement whose r_n comes from the StarReferenceProvider. STAR_ATTITUDE
///    frames travel the same way and become the frame's AttitudeMeasurement (C_n_s = C_n_c C_c_s
///    with C_n_c from the provider at the frame time).
///  - zero-velocity references at the scenario's interval of engine time (static base).
///  - TIME_SYNC pairs fit each source's clock to TAI (ClockFit, time_sync.h). When the star
///    lists come from another source than the IMU and both clocks are related to TAI, star
///    times of validity are mapped onto the IMU clock through TAI before they wait; otherwise
///    the two are taken as one clock (said once).
///  - clock steps, reboots and restarts split the time base: the first sample after a split is
///    taken one nominal period after the last one, and later times of that stream are shifted
///    by the measured step so engine time stays continuous.
/// The jobs live in their own classes, which LiveSession wires (decoder -> health -> screen ->
/// the jobs -> events): ImuSequencer (reorder buffer, sample times, gap bridging, the latency
/// delay), SourceClocks (TIME_SYNC fits), StreamClocks (per-stream engine time, star times through
/// TAI), StarQueue (star frames and truth waiting for the IMU) and live_counters.h (LiveCounters,
/// the counter JSON).
/// Deterministic: the output depends only on the sequence of calls and their rx_ns arguments,
/// so a recording replayed through the same calls gives the same events bit for bit.
/// No Qt, no I/O; the app does the sockets and the clock.
#include <cstdint>
#include <deque>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "link/link_decoder.h"
#include "link/link_health.h"
#include "pipeline/events.h"
#include "receiver/imu_sequencer.h"
#include "receiver/live_counters.h"
#include "receiver/live_options.h"
#include "receiver/source_clocks.h"
#include "receiver/star_queue.h"
#include "receiver/stream_clocks.h"
#include "receiver/time_sync.h"
#include "stars/star_identifier.h"
#include "stars/star_reference.h"

namespace starcal::live {

/// The range of a measurement's 1-sigma that a device may send (docs/live.md, "What the receiver
/// refuses"): a star vector's sigma_rad (0 = unknown, the fallback) and every axis of a
/// STAR_ATTITUDE covariance (each eigenvalue in [kMinMeasurementSigma^2, kMaxMeasurementSigma^2]).
/// Inside it the filter stays well conditioned: a measurement is neither taken as exact (below
/// 2 mas, 50 times finer than the best tracker) nor so loose that its variance overflows the
/// update (1e308 was finite and positive definite, and made 9 of 15 estimates null). Outside it,
/// the star or the attitude frame is not used and is counted (star_sigma_out_of_range,
/// attitude_cov_out_of_range).
inline constexpr double kMinMeasurementSigma = 1e-8;  ///< rad, 2 mas
inline constexpr double kMaxMeasurementSigma = 0.1;   ///< rad, 5.7 deg
/// Whether an attitude covariance (rad^2, symmetric) has every eigenvalue within the range above.
bool attitudeCovarianceInRange(const Mat3& cov);

class LiveSession : public DataSource {
 public:
  LiveSession(const LiveOptions& opt, std::unique_ptr<StarReferenceProvider> refs);

  /// Bytes of a byte stream (TCP, serial) received at rx_ns (any monotonic clock, ns).
  void feedStream(const std::uint8_t* p, std::size_t n, std::int64_t rx_ns);
  /// One UDP datagram (frames never span datagrams).
  void feedDatagram(const std::uint8_t* p, std::size_t n, std::int64_t rx_ns);
  /// End of a byte stream (TCP closed, port closed): an incomplete frame is abandoned.
  void endOfStream(std::int64_t rx_ns);
  /// Time passes without data: releases IMU frames held longer than the reorder window.
  void tick(std::int64_t rx_ns);
  /// True when tick() could change something (frames are held for reordering).
  bool holding() const { return seq_.holding(); }
  /// End of the session: releases everything held and the star frames the IMU has reached.
  void finish();

  bool next(Event& out) override;
  bool ended() const override { return finished_ && out_.empty(); }

  bool stopped() const { return seq_.stopped(); }
  const std::string& stopReason() const { return seq_.stopReason(); }
  /// Engine time of the last IMU sample emitted, s.
  double imuTime() const { return seq_.lastT(); }
  const LiveCounters& counters() const { return c_; }
  const link::DecoderCounters& decoderCounters() const { return dec_.counters(); }
  const link::LinkHealth& health() const { return health_; }
  /// The DEVICE_INFO strings seen last ("" when none).
  const std::string& deviceName() const { return deviceName_; }
  const std::string& deviceFirmware() const { return deviceFw_; }
  bool simulated() const { return simulated_; }
  /// A device as its DEVICE_INFO names it (the last one of its source), with the temperatures
  /// its DEVICE_STATUS frames reported (NaN = unknown left out).
  struct Device {
    std::uint8_t source = 0;
    std::uint8_t kind = 0;  ///< link::device_kind
    std::uint32_t serial = 0;
    std::string name, firmware;  ///< printable (screen())
    bool info = false;           ///< a DEVICE_INFO came (else only status)
    std::uint64_t temperatures = 0;
    double temperatureMin = 0.0, temperatureMax = 0.0, temperatureSum = 0.0;  ///< degC
  };
  /// Every source that sent DEVICE_INFO or DEVICE_STATUS, by source id.
  const std::map<std::uint8_t, Device>& devices() const { return devices_; }
  /// {"decoder": {...}, "streams": [...], "session": {...}, "time_sync": {...}, "device": {...},
  /// "devices": [{"source", "kind", "serial", "name", "firmware", "temperature_c": {"min", "max",
  /// "mean", "reports"} | null}], "stopped": reason|null}
  nlohmann::json linkJson() const;

  /// Identifies the spots of star frames (catalogue code 0) as next() hands them over, on the star
  /// reference's sky clock and against the scenario's catalogue (stars/star_identifier.h): tracking
  /// with the attitude `prior` gives at that time (the engine's; its consumer has taken every
  /// earlier event by then), lost in space without. Frames keep their spots until this is called.
  void identifySpots(const SkyReference& sky, const Scenario& sc, const IdentifierOptions& opt,
                     const AttitudePriorSource* prior);
  /// The spot identifier, once a frame with spots came (nullptr before).
  const StarIdentifier* identifier() const { return spots_ ? spots_->identifier() : nullptr; }

 private:
  ImuSequencer::Hooks imuHooks();
  void onFrame(link::Frame& f);
  /// Counts a frame that screen() refused, with a warning for the first ten.
  void rejectFrame(const link::Frame& f, const std::string& why);
  /// A STAR_LIST or STAR_ATTITUDE frame: its time on the engine's clock (through TAI for a star
  /// source of its own), then queued for the IMU, or counted stale or unsynced.
  void onStarFrame(const link::Frame& f, const link::Verdict& v);
  /// A STAR_DEFINE frame: its stars to the star references.
  void onStarDefine(const link::StarDefine& sd);
  /// A SIM_TRUTH frame, queued for the IMU as the star frames are.
  void onTruth(const link::Frame& f, const link::Verdict& v);
  /// A DEVICE_STATUS frame of source: its temperature range, a warning on health bits.
  void onDeviceStatus(std::uint8_t source, const link::DeviceStatus& st);
  /// A DEVICE_INFO frame of source: the device's identity, named when it changes.
  void onDeviceInfo(std::uint8_t source, const link::DeviceInfo& di);
  /// Refuses what no device sends (times beyond +-126 years, non-finite or absurd values): a
  /// reason to drop the whole frame, or "" after removing the bad samples or stars (counted).
  std::string screen(link::Frame& f);
  void releaseSample(const ImuEvent& e);
  void releaseDue(std::int64_t upTo_ns);
  void emitStars(const StarQueue::Stars& p);
  void status(StatusEvent::Severity sev, const std::string& code, const std::string& text);
  nlohmann::json timeSyncJson() const;

  LiveOptions opt_;
  std::unique_ptr<StarReferenceProvider> refs_;
  SourceClocks sources_;  // each source's clock against TAI
  StreamClocks streams_;  // engine time of each stream
  link::FrameDecoder dec_;
  link::LinkHealth health_;
  std::vector<link::Frame> decoded_;
  std::int64_t rx_ = 0;
  double nextVel_ = 0.0;
  std::optional<std::int64_t> engToTai_;  // TAI - engine ns of the last star frame with TAI
  StarQueue queue_;                       // star frames and truth waiting for the IMU
  std::deque<Event> out_;
  LiveCounters c_;
  ImuSequencer seq_;  // IMU reorder buffer, sample times, gap bridging, the latency delay
  std::set<std::pair<int, std::int64_t>> unknownNamed_;  // unknown (code, id) already named
  bool noTaiWarned_ = false;
  bool finished_ = false, simulated_ = false;
  std::string deviceName_, deviceFw_;
  std::optional<SpotIdentification> spots_;
  std::map<std::uint8_t, Device> devices_;
};

}  // namespace starcal::live
