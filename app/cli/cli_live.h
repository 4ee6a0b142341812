// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file cli_live.h
/// `starcal-cli live` and `starcal-cli replay` (docs/live.md). Exit codes: 0 success,
/// 2 usage error, 3 bad input, 4 the session stopped with a reason (still summarised), 5 the
/// verdict is FAIL (README, "Exit codes").
#include <string>
#include <vector>

namespace starcal::cli {
/// live --listen URL (--preset NAME | --scenario FILE) [--plan FILE] [--seed N] [--record FILE]
///      [--duration S] [--idle S] [--json FILE] [--max-bridge N] [--reorder-ms MS] [--quiet]
///      [--no-star-time-mapping]
int runLiveCommand(const std::vector<std::string>& args);
/// replay FILE [--json FILE] [--quiet]
int runReplayCommand(const std::vector<std::string>& args);
}  // namespace starcal::cli
