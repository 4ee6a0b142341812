// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file live_feeder.h
/// EngineFeeder: the EventSink that drives a CalibrationEngine from any DataSource, tracks the
/// simulation truth when there is one, runs the operator guidance, and produces the run
/// summary in the core layout (runSummaryJson) plus a "link" section.
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "alignment.h"
#include "engine.h"
#include "guidance/guidance.h"
#include "noise/noise_check.h"
#include "pipeline/events.h"
#include "run_result.h"
#include "scenario.h"
#include "stars/star_identifier.h"

namespace starcal::live {

struct FeederOptions {
  /// Rate uncertainty assumed at least while a gap is bridged by interpolated rates, rad/s: the
  /// attitude covariance grows by (this floor * gap length)^2 per axis, plus v v^T along the rate
  /// change across the gap (v = ImuEvent::rateSigma integrated over the gap, turned to n).
  double bridgeRateSigma = 0.001 * 0.017453292519943295;
  double observabilityInterval = 60.0;  ///< s of engine time between observability messages (0 = never)
  bool guidance = true;
  /// Start from a coarse alignment of the data (core/alignment.h) instead of the configured
  /// C_n_m0 and P0: the only way for data that do not come from StarCal's own simulation. The
  /// engine starts at the star frame that completes the alignment; events before it only align.
  bool alignFromData = false;
  AlignmentOptions alignment{};
  std::size_t maxMessages = 10000;  ///< messages kept for takeMessages()
  /// Called after every star update with the frame and the engine's answer per star (the
  /// innovations a live plot shows); may be empty.
  std::function<void(const StarFrame&, const std::vector<UpdateInfo>&)> onStarUpdate{};
  /// Unidentified spots (StarEvent::spots) are identified against the scenario's catalogue
  /// (star_identifier.h): tracking from the current attitude and installation once aligned, lost
  /// in space before and after a loss.
  IdentifierOptions identifier{};
};

/// What an IMU gap of T s bridged by interpolated rates leaves in the error state (phi, dV; 6x6):
/// Se the covariance of the made-up rotation's error at the end of the gap (n), f_n the specific
/// force. J Se J^T with J = [I; (T/2) [f x]], plus (T^2/60) [f x] Se [f x]^T on dV.
Eigen::Matrix<double, 6, 6> bridgedGapCovariance(const Mat3& Se, double T, const Vec3& f_n);

class EngineFeeder : public EventSink {
 public:
  /// sc: the resolved scenario (Simulator::scenario()), for the plan and the summary.
  EngineFeeder(const EngineConfig& cfg, const Scenario& sc, std::uint64_t seed, FeederOptions opt = {});

  /// The feeder of a receiver of data that StarCal did not simulate (live, replay, files): no
  /// truth, no seed, no plan attitude; it aligns from the data (opt.alignFromData is forced).
  /// sc: the scenario with point_at resolved (sky::resolvedPointing).
  static std::unique_ptr<EngineFeeder> receiver(const Scenario& sc, FeederOptions opt = {});

  void onEvent(const Event& e) override;
  /// Two consecutive IMU samples with nothing between them: CalibrationEngine::addImuPair when
  /// the engine runs (aligned) with no guidance, no observability messages and no bridged
  /// samples; otherwise onEvent(a) then onEvent(b).
  void onImuPair(const ImuEvent& a, const ImuEvent& b);
  /// Consecutive IMU samples with nothing between them (unflagged: straight from a simulation):
  /// CalibrationEngine::addImuBlock when nothing needs them one at a time (the coarse alignment,
  /// guidance, observability messages, a bridged gap), otherwise onEvent for each.
  void onImuBlock(const ImuSample* s, std::size_t n);

  const CalibrationEngine& engine() const { return *engine_; }
  /// False while a data alignment waits for its static data and stars.
  bool aligned() const { return !aligner_; }
  /// Sigma at the start of the engine (after the alignment when there is one).
  const StateVec& sigma0() const { return sigma0_; }
  const std::optional<AlignmentResult>& alignment() const { return alignment_; }
  bool hasTruth() const { return truth_.has_value(); }
  const std::optional<TruthEvent>& truth() const { return truth_; }
  const Guidance* guidance() const { return guidance_ ? &*guidance_ : nullptr; }
  /// Operator messages since the last call (status events passed through, step checks,
  /// observability status), oldest first.
  std::vector<StatusEvent> takeMessages();
  std::uint64_t bridgedSamples() const { return bridged_; }
  std::uint64_t stepWarnings() const { return stepWarnings_; }
  /// The spot identifier, once a frame with spots came (nullptr before).
  const StarIdentifier* identifier() const { return identifier_.get(); }
  /// What the data so far show of the noise (every sample, star and velocity update goes to a
  /// noise::NoiseMonitor; RunResult::noise, the verdict's noise check).
  noise::NoiseEvidence noiseEvidence() const { return noise_.evidence(); }

  /// Final estimate against the truth (truth zero when there was none).
  RunResult result() const;
  /// runSummaryJson(result()) with "truth" and "error" null when there was no truth, plus
  /// "link" = link, "guidance" (step checks) and "observability" (per state degree).
  nlohmann::json summaryJson(const nlohmann::json& link) const;

 private:
  void message(StatusEvent::Severity s, const std::string& code, const std::string& text);
  void inflateForGap();
  /// While aligning: feeds the aligner; true when the event is consumed.
  bool aligning(const Event& ev);
  /// The star event with its spots identified and added to its stars.
  StarEvent identifySpots(const StarEvent& st);
  std::unique_ptr<StarIdentifier> identifier_;
  std::optional<CalibrationEngine> engine_;
  std::optional<CoarseAligner> aligner_;
  std::optional<AlignmentResult> alignment_;
  double lastWaitMessage_ = -1e300;
  double lastT_ = 0.0;  // s, time of the latest IMU sample seen (aligning or not)
  Scenario sc_;
  std::uint64_t seed_;
  FeederOptions opt_;
  StateVec sigma0_;
  std::optional<TruthEvent> truth_;
  std::optional<Guidance> guidance_;
  std::deque<StatusEvent> messages_;
  double bridgedTime_ = 0.0;
  Vec3 bridgedAngle_ = Vec3::Zero();  // rad in m, 1-sigma of the gap's made-up rotation (along the rate change)
  std::uint64_t bridged_ = 0, stepWarnings_ = 0;
  double nextObs_ = 0.0;
  noise::NoiseMonitor noise_;
};

}  // namespace starcal::live
