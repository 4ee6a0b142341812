// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <string>
#include <vector>

namespace starcal::cli {
int cmdObservability(const std::vector<std::string>& args);
int cmdStars(const std::vector<std::string>& args);
int cmdDesign(const std::vector<std::string>& args);
int cmdNoise(const std::vector<std::string>& args);
/// compensate --imu LOG --calibration summary.json --out LOG2 (docs/formats.md, "Compensating a device log")
int cmdCompensate(const std::vector<std::string>& args);

}  // namespace starcal::cli
