// SPDX-License-Identifier: GPL-3.0-or-later
// `starcal-cli compensate`: a calibration summary's IMU model (eps, nabla, Kg, Ka) applied to a
// device IMU log, written in the log's own layout (docs/formats.md, "Compensating a device log").
#include <cstdio>

#include "cli_args.h"
#include "cli_commands.h"
#include "cli_options.h"
#include "error.h"
#include "logs/imu_compensate.h"
#include "logs/log_reader.h"

namespace starcal::cli {

int cmdCompensate(const std::vector<std::string>& args) {
  const Args a = argsFor(compensateCommand(), args);
  if (!a.has("--imu") || !a.has("--calibration") || !a.has("--out"))
    throw UsageError("compensate: --imu LOG, --calibration summary.json and --out LOG2 are required");
  live::ImuLogOptions lo;
  lo.format = a.get("--imu-format", "auto");
  lo.columns = a.get("--imu-columns");
  if (a.has("--imu-axes")) lo.axes = live::parseAxisMap(a.get("--imu-axes"), "--imu-axes");
  const live::ImuCalibration cal = live::readImuCalibration(a.get("--calibration"));
  const live::CompensateReport r = live::compensateImuLog(a.get("--imu"), lo, cal, a.get("--out"));
  if (!a.has("--quiet"))
    std::fprintf(stderr, "compensate: %llu lines, %llu samples corrected (%s: %s%s)\n",
                 static_cast<unsigned long long>(r.lines), static_cast<unsigned long long>(r.samples), r.format.c_str(),
                 r.layout.c_str(), r.rates ? ", rates" : "");
  std::printf("wrote %s\n", a.get("--out").c_str());
  return 0;
}

}  // namespace starcal::cli
