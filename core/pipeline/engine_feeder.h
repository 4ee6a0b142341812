// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file engine_feeder.h
/// EngineFeeder: the one driver of the CalibrationEngine, for every source (pipeline/pipeline.h).
/// Three jobs: the coarse alignment from the data when asked (core/alignment.h), bridging IMU gaps
/// (the covariance a bridged gap leaves), and handing samples, star frames and velocity references
/// to the engine. Operator guidance, observability messages, spot identification, the truth and the
/// summary JSON live elsewhere (guidance/, stars/, pipeline/pipeline.h, receiver/live_pipeline.h).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "alignment.h"
#include "engine.h"
#include "pipeline/events.h"
#include "run_result.h"
#include "scenario.h"
#include "time_offset_search.h"

namespace starcal::live {

struct FeederOptions {
  /// Rate uncertainty assumed at least while a gap is bridged by interpolated rates, rad/s: the
  /// attitude covariance grows by (this floor * gap length)^2 per axis, plus v v^T along the rate
  /// change across the gap (v = ImuEvent::rateSigma integrated over the gap, turned to n).
  double bridgeRateSigma = 0.001 * 0.017453292519943295;
  /// Start from a coarse alignment of the data (core/alignment.h) instead of the configured
  /// C_n_m0 and P0: the only way for data that do not come from StarCal's own simulation. The
  /// engine starts at the star frame that completes the alignment; events before it only align.
  bool alignFromData = false;
  AlignmentOptions alignment{};
};

/// What an IMU gap of T s bridged by interpolated rates leaves in the error state (phi, dV; 6x6):
/// Se the covariance of the made-up rotation's error at the end of the gap (n), f_n the specific
/// force. J Se J^T with J = [I; (T/2) [f x]], plus (T^2/60) [f x] Se [f x]^T on dV.
Eigen::Matrix<double, 6, 6> bridgedGapCovariance(const Mat3& Se, double T, const Vec3& f_n);

class EngineFeeder : public EventSink, public AttitudePriorSource {
 public:
  /// sc: the resolved scenario (Simulator::scenario()), for the result. log: where the feeder's
  /// operator messages go (aligning, aligned, status events passed through); null: dropped.
  EngineFeeder(const EngineConfig& cfg, const Scenario& sc, std::uint64_t seed, FeederOptions opt = {},
               MessageLog* log = nullptr);

  /// The feeder of a receiver of data that StarCal did not simulate (live, replay, files): no
  /// truth, no seed, no plan attitude; it aligns from the data (opt.alignFromData is forced) and
  /// estimates the star-minus-IMU time offset unless the scenario says otherwise.
  /// sc: the scenario with point_at resolved (sky::resolvedPointing).
  static std::unique_ptr<EngineFeeder> receiver(const Scenario& sc, FeederOptions opt = {}, MessageLog* log = nullptr);

  void onEvent(const Event& e) override;
  /// Two consecutive unflagged IMU samples with nothing between them: CalibrationEngine::addImuPair
  /// when the engine runs (aligned) and no gap is being bridged; otherwise onEvent(a), onEvent(b).
  void onImuPair(const ImuEvent& a, const ImuEvent& b);
  /// Consecutive unflagged IMU samples with nothing between them (straight from a simulation):
  /// CalibrationEngine::addImuBlock when aligned and no gap is being bridged, else onEvent for each.
  void onImuBlock(const ImuSample* s, std::size_t n);

  const CalibrationEngine& engine() const { return *engine_; }
  /// False while a data alignment waits for its static data and stars.
  bool aligned() const { return !aligner_; }
  /// While aligning: the aligner's mean static rate (Earth rate and drift), rad/s in m, at the last
  /// IMU sample the aligner took (the guidance takes it out before checking the plan).
  const std::optional<Vec3>& aligningRate() const { return aligningRate_; }
  /// Sigma at the start of the engine (after the alignment when there is one).
  const StateVec& sigma0() const { return sigma0_; }
  const std::optional<AlignmentResult>& alignment() const { return alignment_; }
  bool alignsFromData() const { return opt_.alignFromData; }
  std::uint64_t bridgedSamples() const { return bridged_; }
  /// Whether the last star event was an engine update (not consumed by the alignment), and the
  /// engine's answer per star (and attitude) of it.
  bool tookStarUpdate() const { return tookStars_; }
  const std::vector<UpdateInfo>& lastStarUpdate() const { return *lastInfos_; }
  /// The attitude prior a spot identifier tracks with (stars/star_identifier.h), none while aligning.
  std::optional<AttitudePrior> attitudePrior() const override;

  /// The final estimate (truth zero: the truth is the pipeline's), counters and alignment.
  RunResult result() const;

 private:
  void message(StatusEvent::Severity s, const std::string& code, const std::string& text);
  void inflateForGap();
  /// While aligning: feeds the aligner; true when the event is consumed.
  bool aligning(const Event& ev);
  /// With the time-offset state: the search for an offset beyond its prior after every turn.
  void searchTimeOffset(const ImuSample& s, bool bridged);
  std::optional<CalibrationEngine> engine_;
  std::optional<TimeOffsetSearch> offsetSearch_;
  std::vector<TimeOffsetFinding> offsetFindings_;
  std::optional<CoarseAligner> aligner_;
  std::optional<AlignmentResult> alignment_;
  static constexpr std::size_t kMaxAlignmentStars = 20000;
  std::vector<InnovationRow> alignmentStars_;  // RunResult::alignmentStars (at most kMaxAlignmentStars + a frame)
  std::optional<Vec3> aligningRate_;
  double lastWaitMessage_ = -1e300;
  double lastT_ = 0.0;  // s, time of the latest IMU sample seen (aligning or not)
  Scenario sc_;
  std::uint64_t seed_;
  FeederOptions opt_;
  MessageLog* log_;
  StateVec sigma0_;
  double bridgedTime_ = 0.0;
  Vec3 bridgedAngle_ = Vec3::Zero();  // rad in m, 1-sigma of the gap's made-up rotation (along the rate change)
  std::uint64_t bridged_ = 0;
  bool tookStars_ = false;
  const std::vector<UpdateInfo>* lastInfos_ = &kNoInfos;
  static const std::vector<UpdateInfo> kNoInfos;
  std::uint64_t emptyStarFrames_ = 0;  // star frames with no star, spot or attitude
};

}  // namespace starcal::live
