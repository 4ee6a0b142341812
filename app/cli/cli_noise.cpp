// SPDX-License-Identifier: GPL-3.0-or-later
// `starcal-cli noise`: the IMU's noise from a static log (issue 25; docs/formats.md "IMU noise",
// docs/algorithm.md "IMU noise from its own data"): the Allan deviation of the six channels, the
// five fitted terms, the warnings, and the figures put into a scenario.
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "cli_args.h"
#include "cli_commands.h"
#include "cli_options.h"
#include "cli_progress.h"
#include "cli_scenario.h"
#include "error.h"
#include "json_util.h"
#include "logs/log_reader.h"
#include "noise/imu_noise.h"

namespace starcal::cli {

int cmdNoise(const std::vector<std::string>& args) {
  const Args a = argsFor(noiseCommand(), args);
  if (a.positional().size() != 1) throw UsageError("noise: expected one IMU log or recording FILE");
  const std::string file = a.positional()[0];
  live::ImuLogOptions lo;
  lo.format = a.get("--imu-format", "auto");
  lo.columns = a.get("--imu-columns");
  if (a.has("--imu-axes")) lo.axes = live::parseAxisMap(a.get("--imu-axes"), "--imu-axes");
  // The base scenario of --write-scenario, read before the analysis so that a bad one fails fast.
  Scenario base;
  bool haveBase = false;
  if (a.has("--write-scenario")) {
    if (a.has("--preset") || a.has("--scenario")) {
      base = loadScenarioArgs(a);
    } else if (std::filesystem::exists(a.get("--write-scenario"))) {
      base = Scenario::load(a.get("--write-scenario"));
    } else {
      base = Scenario::preset("paper-group1");
      base.name = "custom";
      base.description.clear();
    }
    haveBase = true;
  } else if (a.has("--preset") || a.has("--scenario") || a.has("--plan")) {
    throw UsageError("noise: --preset, --scenario and --plan name the scenario of --write-scenario FILE");
  }
  noise::NoiseOptions no;
  no.perDecade = static_cast<int>(a.integer("--per-decade", 10));
  ProgressLine prog(a.has("--quiet"));
  no.progress = [&](double f) { prog(f, "read and analysed"); };
  const noise::NoiseReport r = noise::analyzeImuFile(file, lo, no);
  prog(1.0);
  std::printf("%s", noise::noiseTable(r).c_str());
  if (a.has("--json")) jsonu::writeFileAtomic(a.get("--json"), noise::noiseJson(r).dump(2) + "\n");
  if (a.has("--csv")) jsonu::writeFileAtomic(a.get("--csv"), noise::noiseCsv(r));
  if (haveBase) {
    std::vector<std::string> notes;
    const Scenario out = noise::withFittedNoise(base, r, &notes);
    out.save(a.get("--write-scenario"));
    std::printf("wrote %s:\n", a.get("--write-scenario").c_str());
    for (const std::string& n : notes) std::printf("  %s\n", n.c_str());
  }
  return 0;
}

}  // namespace starcal::cli
