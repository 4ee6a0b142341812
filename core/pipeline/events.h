// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file live_events.h
/// The one data-source interface of StarCal: a time-ordered stream of events that feeds the
/// calibration engine, whatever produces it (a simulation, a recording, a live link).
///
/// Producers implement DataSource (pull: next() until it returns false). The consumer is an
/// EventSink (push: onEvent()). EngineFeeder (live_feeder.h) is the sink that drives a
/// CalibrationEngine; SimulationSource (simulation_source.h) and LiveSession (live_session.h)
/// are the sources. Events come in the order the engine must see them: an IMU sample, then the
/// star frame and velocity reference that fall on it, then the next sample. Times are engine
/// seconds (SI throughout).
#include <cstdint>
#include <deque>
#include <iterator>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "engine.h"

namespace starcal::live {

/// ImuEvent::flags bits.
namespace imu_flag {
inline constexpr std::uint32_t kBridged = 1u << 0;          ///< made up over a gap (rates interpolated across it)
inline constexpr std::uint32_t kAssumedInterval = 1u << 1;  ///< dt is the nominal period (first sample, after a split)
inline constexpr std::uint32_t kDeviceFault = 1u << 2;      ///< the device flagged the sample (status bits)
}  // namespace imu_flag

struct ImuEvent {
  ImuSample sample;         ///< t, dt in s; increments in rad and m/s, frame m
  std::uint32_t flags = 0;  ///< imu_flag bits
  /// kBridged samples: 1-sigma of the made-up rate as a vector in m, rad/s (the rate change
  /// across the gap over sqrt(12)): the error lies along the change (a turn starting or ending
  /// inside the gap), and one gap's samples share it.
  Vec3 rateSigma = Vec3::Zero();
};
/// A star spot that the sender did not identify (catalogue code 0): identified by the receiver
/// (star_identifier.h) before the engine sees it.
struct Spot {
  Vec3 u_s = Vec3::UnitZ();  ///< unit line of sight, frame s
  double sigma = 0.0;        ///< rad, 1-sigma per axis (0 = unknown)
  double magnitude = 0.0;    ///< visual magnitude (instrumental), NaN when unknown
  std::int64_t track = 0;    ///< the sender's track id (its catalogue_id field), 0 = none
};
struct StarEvent {
  StarFrame frame;                    ///< measured r_s with their reference directions r_n at frame.t
  std::vector<Spot> spots;            ///< unidentified spots of the same exposure (kept once identified)
  std::optional<std::int64_t> taiNs;  ///< TAI of frame.t when the source's clock is related to TAI
};
struct VelocityEvent {
  double t = 0.0;             ///< s
  Vec3 v_ref = Vec3::Zero();  ///< m/s, n frame (zero on a static base)
  double sigma = 1e-3;        ///< m/s, 1-sigma per axis
};
/// Simulation truth (only from simulated sources).
struct TruthEvent {
  double t = 0.0;
  Mat3 C_n_m = Mat3::Identity();     ///< true attitude at t
  Vec3 gyroBias = Vec3::Zero();      ///< rad/s
  Vec3 accelBias = Vec3::Zero();     ///< m/s^2
  Vec3 installation = Vec3::Zero();  ///< alpha, rad
  /// The whole IMU model's truth (a simulation knows it; null from a link, whose SIM_TRUTH has none).
  std::shared_ptr<const ImuErrors> imu;
};
/// Something the operator should see: gaps, splits, warnings, the stop reason.
struct StatusEvent {
  enum class Severity { Info, Warning, Error };
  double t = 0.0;
  Severity severity = Severity::Info;
  std::string code;  ///< stable key, e.g. "imu_gap_bridged", "clock_step", "stopped"
  std::string text;  ///< one line for the operator
};

using Event = std::variant<ImuEvent, StarEvent, VelocityEvent, TruthEvent, StatusEvent>;

/// How a source may hand over consecutive IMU samples at once (SimulationSource; docs/algorithm.md,
/// "Sample pairs" and "Sample blocks").
enum class SampleGrouping { Single, Pair, Block };

/// What DataSource::nextBatch hands over: consecutive unflagged IMU samples with nothing between
/// them (possibly none), then the events after the last one, in order.
struct EventBatch {
  std::vector<ImuSample> samples;
  SampleGrouping grouping = SampleGrouping::Single;  ///< how the samples were grouped (Pair: two)
  std::vector<Event> events;
  /// Every event of the batch's last sample is in (a simulation knows it; a stream does not).
  bool sampleEnd = false;
};

/// What the consumer tells a source about the next batch.
struct BatchHints {
  bool group = false;  ///< samples may come grouped (the engine runs and no one watches every sample)
  /// Engine time at or after which a history row is due: a group ends with the sample that reaches it.
  double rowDueAt = std::numeric_limits<double>::infinity();
};

/// The truth of a simulated source at the time of its latest event.
class TruthSource {
 public:
  virtual ~TruthSource() = default;
  virtual TruthEvent truthNow() const = 0;
};

/// The attitude of the sensor and its uncertainty that a spot identifier tracks with (stars/): the
/// engine's, read by the source side at the time of a star frame.
struct AttitudePrior {
  Mat3 C_n_s = Mat3::Identity();
  Mat3 P_delta = Mat3::Zero();  ///< covariance of the rotation error of predicted directions in s, rad^2
};
class AttitudePriorSource {
 public:
  virtual ~AttitudePriorSource() = default;
  /// None while the engine has no attitude yet (aligning).
  virtual std::optional<AttitudePrior> attitudePrior() const = 0;
};

/// The operator messages of a session, oldest first, bounded (the oldest are dropped).
class MessageLog {
 public:
  explicit MessageLog(std::size_t max = 10000) : max_(max) {}
  void add(StatusEvent e) {
    q_.push_back(std::move(e));
    while (q_.size() > max_) q_.pop_front();
  }
  /// The messages since the last call.
  std::vector<StatusEvent> take() {
    std::vector<StatusEvent> v(std::make_move_iterator(q_.begin()), std::make_move_iterator(q_.end()));
    q_.clear();
    return v;
  }

 private:
  std::size_t max_;
  std::deque<StatusEvent> q_;
};

/// A producer of time-ordered events.
class DataSource {
 public:
  virtual ~DataSource() = default;
  /// The next event; false when none is available now (a live source may have more later)
  /// or the source has ended (see ended()).
  virtual bool next(Event& out) = 0;
  virtual bool ended() const = 0;
  /// The next events as a batch (EventBatch). The default hands over one event of next(); a
  /// simulation groups samples (SimulationSource).
  virtual bool nextBatch(EventBatch& out, const BatchHints& hints) {
    (void)hints;
    out.samples.clear();
    out.events.clear();
    out.grouping = SampleGrouping::Single;
    out.sampleEnd = false;
    Event e;
    if (!next(e)) return false;
    out.events.push_back(std::move(e));
    return true;
  }
};

/// A consumer of events.
class EventSink {
 public:
  virtual ~EventSink() = default;
  virtual void onEvent(const Event& e) = 0;
};

/// Moves every available event from src to sink; returns how many.
inline std::size_t drain(DataSource& src, EventSink& sink) {
  std::size_t n = 0;
  Event e;
  while (src.next(e)) {
    sink.onEvent(e);
    ++n;
  }
  return n;
}

const char* severityName(StatusEvent::Severity s);

}  // namespace starcal::live
