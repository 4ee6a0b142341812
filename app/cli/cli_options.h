// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file cli_options.h
/// The commands of starcal-cli and their options, declared once: name, one-line summary, usage,
/// and per option its value kind, unit, range, default and help line (OptionSpec, cli_args.h).
/// Args parses and range-checks from these lists, `starcal-cli CMD --help` prints them, and the
/// program's usage lists allCommands(). The sky command's list is in cli_sky_options.h (its
/// library has no Qt), its ranges read from the scenario's declaration.
#include <algorithm>
#include <string>
#include <vector>

#include "cli_args.h"
#include "cli_scenario.h"
#include "cli_sky_options.h"
#include "live/live_link.h"
#include "receiver/live_options.h"

namespace starcal::cli {

inline OptionSpec targetOption() {
  return textOpt("--target", "NAME=VALUE,...",
                 "requested final 1-sigma per state in reporting units (alpha_z=3,eps_x=0.01)",
                 "the scenario's verdict.sigma_targets");
}
inline OptionSpec quietOption() { return flagOpt("--quiet", "no progress line"); }
/// The uncertainty budget of a calibration (core/uncertainty_budget.h; docs/algorithm.md).
inline OptionSpecs budgetOptionSpecs() {
  return OptionSpecs{flagOpt("--no-budget",
                             "skip the uncertainty budget (its twin runs and Monte Carlo check); the tolerance is "
                             "then judged on the filter's 2 sigma"),
                     intOpt("--budget-runs", "N", 0, 100000, "50",
                            "Monte Carlo runs of the budget's check of the filter's sigma; 0 = no check")};
}

inline CommandSpec scenarioCommand() {
  return {
      "scenario", "print or save the resolved scenario JSON; --print-options: every option key",
      "usage: starcal-cli scenario (--preset NAME | --scenario FILE) [options]",
      scenarioOptionSpecs() + OptionSpecs{textOpt("--out", "FILE", "save the resolved scenario JSON there", "print it"),
                                          flagOpt("--print-options",
                                                  "list every scenario and live option key: unit, range, "
                                                  "default, value")}};
}

inline CommandSpec runCommand() {
  return {"run", "one simulated calibration, with its verdict",
          "usage: starcal-cli run (--preset NAME | --scenario FILE) [options]",
          scenarioOptionSpecs() +
              OptionSpecs{textOpt("--out", "DIR", "write DIR/timeseries.csv and DIR/summary.json"),
                          textOpt("--json", "FILE", "write the run summary JSON"),
                          realOpt("--decimate", "S", "s", 0, kInfinity, "1", "time series interval",
                                  "a positive interval in s"),
                          targetOption(), quietOption()} +
              budgetOptionSpecs()};
}

inline CommandSpec monteCarloCommand() {
  return {"montecarlo", "Monte Carlo runs: the statistics of Table 2",
          "usage: starcal-cli montecarlo (--preset NAME | --scenario FILE) --runs N [options]",
          scenarioOptionSpecs() + OptionSpecs{intOpt("--runs", "N", 1, 1000000, "", "number of runs (required)"),
                                              intOpt("--threads", "K", 1, 256, "hardware threads", "worker threads"),
                                              textOpt("--json", "FILE", "write the statistics JSON"),
                                              textOpt("--csv", "FILE", "write per-run errors and sigmas"),
                                              textOpt("--shard", "K/N",
                                                      "run shard K of N (1 <= K <= N; K = slurm: "
                                                      "$SLURM_ARRAY_TASK_ID); --json then writes the shard for "
                                                      "`montecarlo merge`"),
                                              quietOption()}};
}

/// `starcal-cli montecarlo merge SHARD.json ...`: the shards of one Monte Carlo combined.
inline CommandSpec monteCarloMergeCommand() {
  return {"montecarlo merge", "combine Monte Carlo shards into the result of one run",
          "usage: starcal-cli montecarlo merge SHARD.json... [--json FILE] [--csv FILE]",
          OptionSpecs{textOpt("--json", "FILE", "write the statistics JSON"),
                      textOpt("--csv", "FILE", "write per-run errors and sigmas"), quietOption()},
          100000};  // the shard files
}

inline CommandSpec observabilityCommand() {
  return {"observability", "predicted sigma, rank, weak directions, checks, what-if",
          "usage: starcal-cli observability (--preset NAME | --scenario FILE) [options]",
          scenarioOptionSpecs() +
              OptionSpecs{textOpt("--json", "FILE", "write the report JSON"), targetOption(),
                          textOpt("--compare-plan", "FILE", "what-if: the same scenario with this plan"),
                          intOpt("--without-segment", "N", 1, 1e15, "",
                                 "what-if: the plan without segment N (1 to the number of segments)")}};
}

inline CommandSpec starsCommand() {
  return {"stars", "catalogue stars seen during each dwell",
          "usage: starcal-cli stars (--preset NAME | --scenario FILE) [options]",
          scenarioOptionSpecs() + OptionSpecs{textOpt("--json", "FILE", "write the stars per dwell JSON")}};
}

inline CommandSpec designCommand() {
  return {"design", "the shortest plan that reaches the targets (exit 6: none)",
          "usage: starcal-cli design (--preset NAME | --scenario FILE) --target alpha=1,1,3 [options]",
          scenarioOptionSpecs() +
              OptionSpecs{
                  textOpt("--json", "FILE", "write the design JSON"),
                  textOpt("--out", "PLAN.json",
                          "write the plan file (run, observability, live --plan and the workbench take it; the best "
                          "plan found when none reaches the target)"),
                  textOpt("--target", "GROUP=S,...",
                          "1-sigma to reach: alpha, eps, nabla, phi in display units (required)"),
                  textOpt("--table", "KIND", "two-axis | three-axis | manual", "two-axis"),
                  textOpt("--axes", "LIST", "turn axes, e.g. z,y", "the table's"),
                  realOpt("--max-rate", "DEG_S", "deg/s", -kInfinity, kInfinity, "the table's", "turn rate limit"),
                  realOpt("--max-accel", "DEG_S2", "deg/s^2", -kInfinity, kInfinity, "the table's",
                          "turn acceleration limit"),
                  realOpt("--settle", "S", "s", -kInfinity, kInfinity, "the table's", "settling after a turn"),
                  realOpt("--max-duration", "S", "s", -kInfinity, kInfinity, "the table's", "longest plan considered"),
                  realOpt("--margin", "F", "", -kInfinity, kInfinity, "0.15",
                          "fraction the sigma must beat the target by, in [0, 0.9)"),
                  quietOption()}};
}

inline CommandSpec liveCommand() {
  return {"live", "calibrate from a live link (udp://, tcp://, serial://)",
          "usage: starcal-cli live --listen URL [--preset NAME | --scenario FILE] [options]",
          OptionSpecs{textOpt("--listen", "URL",
                              "udp://:5600, tcp://HOST:PORT[?listen=1], serial:///dev/ttyUSB0 "
                              "(required)")} +
              scenarioOptionSpecs() +
              OptionSpecs{textOpt("--record", "FILE", "record the session (replay FILE)"),
                          realOpt("--duration", "S", "s", 0, 1e7, "0", "end after S s of data; 0 = no limit",
                                  "0 (no limit) to 1e7 s"),
                          realOpt("--idle", "S", "s", 0, 1e6, OptionSpec::num(app::kDefaultIdleTimeoutS),
                                  "end after S s without data; 0 = never", "0 (no limit) to 1e6 s"),
                          textOpt("--json", "FILE", "write the session summary JSON"),
                          intOpt("--max-bridge", "N", 0, 1000000, std::to_string(live::LiveOptions().maxBridgeSamples),
                                 "longest IMU gap bridged, samples (live_options.max_bridge_samples)"),
                          realOpt("--reorder-ms", "MS", "ms", 0, 10000,
                                  OptionSpec::num(static_cast<double>(live::LiveOptions().reorderWindowNs) * 1e-6),
                                  "IMU reorder window (live_options.reorder_window_ms)"),
                          realOpt("--imu-clock-ppm", "PPM", "ppm", -10000, 10000, "unknown",
                                  "the IMU clock's known rate error, + = fast, used without TIME_SYNC "
                                  "(live_options.imu_clock_ppm)",
                                  "-10000 to 10000 ppm"),
                          targetOption(), quietOption(),
                          flagOpt("--no-star-time-mapping",
                                  "take star and IMU times as one clock (live_options.map_star_times false)"),
                          flagOpt("--continue-without-recording",
                                  "when a write of --record fails (a full disk), go on calibrating without it "
                                  "(default: the session stops there, exit 3)")} +
              budgetOptionSpecs()};
}

inline CommandSpec replayCommand() {
  return {"replay", "replay a recording through the same pipeline", "usage: starcal-cli replay FILE [options]",
          OptionSpecs{textOpt("--json", "FILE", "write the session summary JSON"), targetOption(), quietOption()} +
              budgetOptionSpecs(),
          1};
}

/// import and calibrate: device logs (docs/formats.md "Device logs").
inline OptionSpecs logOptionSpecs() {
  return OptionSpecs{textOpt("--imu", "FILE", "IMU log (required)"),
                     textOpt("--stars", "FILE", "star frame log (required)"),
                     textOpt("--sync", "FILE", "clock pair log")} +
         scenarioOptionSpecs(false) +
         OptionSpecs{textOpt("--imu-format", "FMT", "auto | starcal | kf-gins | psins", "auto"),
                     textOpt("--imu-columns", "MAP", "IMU column layout"),
                     textOpt("--imu-axes", "MAP", "IMU axis map"),
                     textOpt("--star-columns", "MAP", "star column layout"),
                     textOpt("--star-axes", "MAP", "star axis map"),
                     realOpt("--star-offset-ms", "MS", "ms", -1e9, 1e9, "0", "added to the star times"),
                     textOpt("--json", "FILE", "write the summary JSON"),
                     quietOption()};
}
inline CommandSpec importCommand() {
  return {"import", "device logs to a recording (docs/formats.md)",
          "usage: starcal-cli import --imu F --stars F (--scenario F | --preset NAME) --out session.scr",
          logOptionSpecs() + OptionSpecs{textOpt("--out", "FILE", "the recording to write (required)")}};
}
inline CommandSpec calibrateCommand() {
  return {"calibrate", "calibrate from device logs directly",
          "usage: starcal-cli calibrate --imu F --stars F (--scenario F | --preset NAME) [options]",
          logOptionSpecs() + OptionSpecs{textOpt("--out", "FILE", "also write the recording"), targetOption()} +
              budgetOptionSpecs()};
}

/// noise: the IMU's noise from a static log (docs/formats.md "IMU noise").
inline CommandSpec noiseCommand() {
  return {
      "noise", "the IMU's noise from a static log: Allan deviation and fitted terms",
      "usage: starcal-cli noise FILE [--imu-format FMT] [--imu-axes MAP] [--json F] [--csv F] "
      "[--write-scenario F]",
      OptionSpecs{textOpt("--imu-format", "FMT", "auto | starcal | kf-gins | psins (a text log)", "auto"),
                  textOpt("--imu-columns", "MAP", "IMU column layout"), textOpt("--imu-axes", "MAP", "IMU axis map"),
                  intOpt("--per-decade", "N", 1, 100, "10", "averaging times per decade"),
                  textOpt("--json", "FILE", "write the curves, terms and warnings as JSON"),
                  textOpt("--csv", "FILE", "write the Allan deviation curves"),
                  textOpt("--write-scenario", "FILE",
                          "put the fitted figures into this scenario's IMU noise keys (created from the "
                          "defaults, or from --preset / --scenario, when it does not exist)")} +
          scenarioOptionSpecs(false) + OptionSpecs{quietOption()},
      1};  // the log or recording FILE
}

/// compensate: a calibration summary's IMU model applied to a device IMU log (docs/formats.md).
inline CommandSpec compensateCommand() {
  return {
      "compensate", "apply a calibration's eps, nabla, Kg, Ka to a device IMU log, same layout",
      "usage: starcal-cli compensate --imu LOG --calibration summary.json --out LOG2 [--imu-format FMT] "
      "[--imu-columns MAP] [--imu-axes MAP]",
      OptionSpecs{textOpt("--imu", "FILE", "IMU log (required)"),
                  textOpt("--calibration", "FILE",
                          "calibration summary JSON of model scale_misalignment (run --json, calibrate --json; "
                          "required)"),
                  textOpt("--out", "FILE", "the compensated log to write, a new file (required)"),
                  textOpt("--imu-format", "FMT", "auto | starcal | kf-gins | psins", "auto"),
                  textOpt("--imu-columns", "MAP", "IMU column layout"), textOpt("--imu-axes", "MAP", "IMU axis map"),
                  flagOpt("--quiet", "no summary line (lines, samples, layout) on stderr")}};
}

inline CommandSpec presetsCommand() {
  return {"presets", "list the built-in scenarios", "usage: starcal-cli presets", {}};
}

/// Every command, in the order of the program's usage; starcal-cli runs only the commands
/// listed here (cli_main.cpp), so none can be missing from its usage (tests walk them too).
inline std::vector<CommandSpec> allCommands() {
  return {presetsCommand(),    runCommand(),    monteCarloCommand(), observabilityCommand(),
          scenarioCommand(),   starsCommand(),  designCommand(),     liveCommand(),
          replayCommand(),     importCommand(), calibrateCommand(),  noiseCommand(),
          compensateCommand(), skyCommand()};
}

/// `starcal-cli` (no command) and `starcal-cli --help`: every command with its one line.
inline std::string programUsage() {
  std::string out = "usage: starcal-cli <command> [options]\ncommands:\n";
  std::size_t w = 0;
  for (const auto& c : allCommands()) w = std::max(w, c.name.size());
  for (const auto& c : allCommands()) out += "  " + c.name + std::string(w - c.name.size() + 2, ' ') + c.summary + "\n";
  out +=
      "starcal-cli CMD --help: the options of CMD with their units, ranges and defaults\n"
      "run, live, replay and calibrate end with a verdict (PASS, FAIL, INCONCLUSIVE); FAIL exits 5\n"
      "exit codes: 0 success, 1 internal error, 2 usage error, 3 bad input, 4 live session stopped, 5 verdict "
      "FAIL\n";
  return out;
}

}  // namespace starcal::cli
