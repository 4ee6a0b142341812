// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file simdevice_options.h
/// The options of starcal-simdevice, declared once with the starcal-cli facility (OptionSpec,
/// Args, cli_args.h): kind, unit, range, default and help line. Args parses and range-checks
/// them (a bad value: exit 2 naming the option), and `starcal-simdevice --help` prints them.
/// The defaults shown are those of live::SimDeviceOptions.
#include "cli/cli_args.h"
#include "cli/cli_scenario.h"
#include "simdevice/sim_device.h"

namespace starcal::cli {

inline CommandSpec simDeviceCommand() {
  const live::SimDeviceOptions d;
  const auto prob = [](const char* name, const char* what) {
    return realOpt(name, "P", "", 0, 1, "0", what, "a probability 0 to 1");
  };
  return {
      "starcal-simdevice", "plays a scenario as live-link frames over UDP, TCP or a serial line, with faults injected",
      "usage: starcal-simdevice (--preset NAME | --scenario FILE) --to URL [options]\n"
      "  The report (injected fault counts, the device's truth) goes to stdout as one JSON line.",
      scenarioOptionSpecs(false) +
          OptionSpecs{
              textOpt("--to", "URL",
                      "udp://HOST:PORT, tcp://HOST:PORT[?listen=1], serial:///dev/ttyS0, serial://pty (required)"),
              realOpt("--speed", "N", "", 0, kInfinity, "0", "N times real time; 0 = as fast as the link allows"),
              intOpt("--seed", "N", 0, 4611686018427387904.0, std::to_string(live::kDefaultDeviceSeed),
                     "the device's own seed (truth draws, noise, stars, jitter), never the receiver's"),
              prob("--drop", "fraction of frames lost"),
              prob("--duplicate", "fraction of frames sent twice"),
              prob("--reorder", "fraction of frames sent after the next one"),
              prob("--corrupt", "fraction of frames with one bit flipped (never in the sync word)"),
              realOpt("--clock-jump", "SECONDS", "s", -1e6, 1e6, "",
                      "step the device clock by this once, mid-run (TIME_DISCONTINUITY)"),
              prob("--bad-stars", "fraction of star lists with one star 0.5 deg off (misidentified)"),
              textOpt("--mirror-axis", "x|y|z", "every star vector with this axis mirrored (a wiring or sign slip)"),
              intOpt("--batch", "N", 1, 50, std::to_string(d.batch), "IMU samples per frame"),
              intOpt("--fault-seed", "N", 0, 4611686018427387904.0, std::to_string(d.faults.seed),
                     "seed of the injected faults"),
              flagOpt("--no-truth", "send no TRUTH frames"),
              textOpt("--report", "FILE", "also write the report JSON there"),
              realOpt("--star-clock-offset", "SECONDS", "s", -1e6, 1e6, "0",
                      "the star sensor on its own clock (source --star-source): this offset"),
              realOpt("--star-clock-drift", "PPM", "ppm", -1e4, 1e4, "0",
                      "the star sensor's clock: offset + (1 + drift) x simulation time"),
              intOpt("--star-source", "ID", 0, 255, std::to_string(d.starClock.starSourceId),
                     "the star sensor's source id on its own clock (not the IMU's 1)"),
              flagOpt("--no-time-sync", "no TIME_SYNC frames (default: one per source at every whole TAI second)"),
              realsOpt("--attitude-offset", "P,R,Y",
                       {part("a pitch", "deg", -180, 180), part("a roll", "deg", -180, 180),
                        part("a yaw", "deg", -180, 180)},
                       "0,0,0", "true initial attitude = the plan's + pitch, roll, yaw",
                       "P,R,Y: pitch, roll and yaw offsets in degrees, e.g. 0.1,-0.05,0.3"),
              realsOpt("--plan-jitter", "DEG,S", {part("an angle", "deg", 0, 180), part("a start error", "s", 0, 1e5)},
                       "0,0", "each rotation turns up to DEG deg more or less and starts up to S s early or late",
                       "DEG,S: the largest angle error in degrees and start error in seconds, e.g. 0.5,2"),
              realOpt("--star-latency", "MS", "ms", 0, 60000, "0",
                      "star lists go on the wire MS ms (simulation time) after their time of validity"),
              realOpt("--imu-clock-ppm", "PPM", "ppm", -1e4, 1e4, "0",
                      "the IMU source's clock runs PPM ppm fast (time base DEVICE when not 0)"),
              textOpt("--start-utc", "ISO", "the device's sky and TAI run from this UTC (YYYY-MM-DDTHH:MM:SS[.fff]Z)",
                      "the scenario's epoch"),
              textOpt("--star-output", "vectors|attitude",
                      "star lists, or STAR_ATTITUDE frames solved from the frame's stars (fewer than 2: none)",
                      "vectors"),
              realOpt("--star-time-offset", "MS", "ms", -10000, 10000, "0",
                      "star times of validity read MS ms later than the stars were seen (IMU clock)"),
              realOpt("--star-max-rate", "DEG_S", "deg/s", 0, 1000, "0",
                      "star lists with no star while the body turns faster than this (the tracker loses its "
                      "smeared stars); 0 = no limit")}};
}

}  // namespace starcal::cli
