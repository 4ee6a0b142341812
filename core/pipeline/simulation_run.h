// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file simulation_run.h
/// One simulated calibration run through the engine: SimulationSource -> EngineFeeder -> RunRecorder,
/// stepped by the caller or run to the end (runSimulation).
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>

#include "run_result.h"

namespace starcal {

struct RunOptions {
  double historyInterval = 1.0;  ///< s between stored history rows (0 = none kept)
  std::size_t maxHistoryRows = 20000;
  bool keepInnovations = true;
  /// Called about every 1 % of the run with the fraction done; may be empty.
  std::function<void(double)> progress;
  /// Called for every history row as it is produced (live plots); may be empty.
  std::function<void(const HistoryRow&)> onRow;
  /// Called for every star update as it is made; may be empty.
  std::function<void(const InnovationRow&)> onInnovation;
  const std::atomic<bool>* cancel = nullptr;
  /// Mechanize the samples two at a time where nothing comes between them (the 1st and 2nd, 3rd
  /// and 4th, ... sample: EngineFeeder::onImuPair, docs/algorithm.md "Sample pairs"). Off: one
  /// at a time, as a receiver of the same events does (the same numbers bit for bit).
  bool pairSamples = true;
  /// With pairSamples: the samples between two events (a star frame, a velocity reference, a
  /// history row) go to the engine as one run (EngineFeeder::onImuBlock): blocks in the holds,
  /// pairs in the turns (CalibrationEngine::addImuBlock, docs/algorithm.md "Sample blocks"). Off:
  /// pairs only. Block boundaries depend on the data and the history interval only, not on how
  /// the run is stepped.
  bool blockSamples = true;
};

class CalibrationEngine;
class Simulator;

/// A simulated run that the caller advances in steps (a GUI paces it, pauses it, or lets it run):
/// the same loop as runSimulation. It is the one pipeline of every source, with the simulation as
/// the source: SimulationSource -> EngineFeeder (with its coarse alignment when the scenario says
/// "from_data") -> RunRecorder, plus what only a simulation has: the truth of every row and the
/// least-squares baseline. Not copyable; not thread-safe (one thread drives it).
class SimulationRun {
 public:
  SimulationRun(const Scenario& sc, std::uint64_t seed, const RunOptions& opt = {});
  ~SimulationRun();
  SimulationRun(const SimulationRun&) = delete;
  SimulationRun& operator=(const SimulationRun&) = delete;
  /// Advances by at least n IMU samples, or to the end: more when the n-th is inside a pair or a
  /// block (RunOptions::pairSamples, blockSamples: up to the next star frame, velocity reference or
  /// history row). False once the plan is over.
  bool step(std::int64_t n);
  double time() const;      ///< s, time of the last sample
  double duration() const;  ///< s, length of the plan
  std::int64_t samplesDone() const;
  std::int64_t sampleCount() const;
  HistoryRow current() const;  ///< estimate, truth and sigma now
  const CalibrationEngine& engine() const;
  const Simulator& simulator() const;
  /// The result so far (call once, at the end or when stopping).
  RunResult finish(bool cancelled = false);

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

/// Runs the scenario's simulation with the given seed (a SimulationRun driven to the end).
RunResult runSimulation(const Scenario& sc, std::uint64_t seed, const RunOptions& opt = {});

}  // namespace starcal
