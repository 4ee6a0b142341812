// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file json_util.h
/// Field access that names the path of a bad value: "scenario.imu.gyro_bias_deg_h: expected
/// a number, got string". Used by every JSON reader in the core.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "error.h"

namespace starcal::jsonu {

using nlohmann::json;

[[noreturn]] void fail(const std::string& path, const std::string& expected, const json* got = nullptr);
std::string typeName(const json& j);

const json& object(const json& j, const std::string& path);
bool has(const json& obj, const char* key);
double number(const json& obj, const char* key, const std::string& path);
double numberOr(const json& obj, const char* key, const std::string& path, double dflt);
std::optional<double> optNumber(const json& obj, const char* key, const std::string& path);
std::string string(const json& obj, const char* key, const std::string& path);
std::string stringOr(const json& obj, const char* key, const std::string& path, const std::string& dflt);
bool boolOr(const json& obj, const char* key, const std::string& path, bool dflt);
std::uint64_t uintOr(const json& obj, const char* key, const std::string& path, std::uint64_t dflt);
/// A number (same value on all three axes) or an array of three numbers.
std::array<double, 3> vec3(const json& obj, const char* key, const std::string& path);
std::array<double, 3> vec3Or(const json& obj, const char* key, const std::string& path, std::array<double, 3> dflt);
/// Rejects keys not in the list, so a typo never passes silently.
void onlyKeys(const json& obj, const std::vector<std::string>& keys, const std::string& path);
/// Deepest nesting of arrays and objects parse() accepts (a scenario needs 5).
inline constexpr int kMaxDepth = 64;
/// Parses text as JSON, refusing nesting deeper than kMaxDepth, duplicate keys and numbers
/// beyond double range; every error is an InputError naming where (a file name), line and column.
json parse(const std::string& text, const std::string& where);
/// Largest JSON file readFile() reads (a scenario with a plan of Plan::kMaxSegments is about 1 MiB).
inline constexpr std::size_t kMaxFileBytes = std::size_t(16) << 20;
/// Reads and parses a JSON file (parse()); errors name the file, line and column. Refuses a file
/// larger than kMaxFileBytes (naming it) without holding more than that.
json readFile(const std::string& path);
/// A short, printable description of a value for an error message: at most maxLen characters,
/// nested values summarised (never a recursive dump of untrusted input).
std::string brief(const json& j, std::size_t maxLen = 40);
/// Text from outside (a device, a path) made safe for a terminal and for JSON: valid UTF-8 is
/// kept, control characters and invalid bytes become \xNN, at most maxLen bytes.
std::string printable(const std::string& s, std::size_t maxLen = 256);
/// Writes atomically (temporary file, then rename); a device or FIFO in place, a symlink's target
/// replaced, never the link (io::writeFileAtomic, output_file.h).
void writeFileAtomic(const std::string& path, const std::string& text);

}  // namespace starcal::jsonu
