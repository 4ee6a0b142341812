// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file cli_import.h
/// `starcal-cli import` and `starcal-cli calibrate`: device logs (docs/formats.md, "Device logs").
/// Exit codes as `replay`: 0, 2 usage, 3 bad input (file:line:column), 4 stopped, 5 verdict FAIL.
#include <string>
#include <vector>

namespace starcal::cli {
/// import --imu F --stars F [--sync F] (--scenario F | --preset NAME) --out session.scr [layout options]
int cmdImport(const std::vector<std::string>& args);
/// calibrate --imu F --stars F [--sync F] (--scenario F | --preset NAME) [--out F] [--json F] [--target ...]
int cmdCalibrate(const std::vector<std::string>& args);
}  // namespace starcal::cli
