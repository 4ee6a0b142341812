// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <string>
#include <vector>

namespace starcal::cli {
int cmdObservability(const std::vector<std::string>& args);
int cmdStars(const std::vector<std::string>& args);
int cmdDesign(const std::vector<std::string>& args);
int cmdNoise(const std::vector<std::string>& args);

}  // namespace starcal::cli
