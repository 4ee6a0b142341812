// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file text_fields.h
/// Internal helpers of the sky readers: strict number parsing of fixed-column and CSV fields
/// with errors that name the file, the line, the field and what was expected.
#include <charconv>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>

#include "error.h"

namespace starcal::sky::detail {

inline std::string_view trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

/// Where a field sits, for messages: "file:12: field 'RA seconds' (columns 80-83)".
struct FieldRef {
  const std::string& file;
  std::size_t line;
  std::string_view field;
  int col1 = 0;  ///< 1-based first column, 0 for delimited formats
  int col2 = 0;
};

[[noreturn]] inline void fieldError(const FieldRef& f, const std::string& expected, std::string_view got) {
  std::string msg = f.file + ":" + std::to_string(f.line) + ": field '" + std::string(f.field) + "'";
  if (f.col1 > 0) msg += " (columns " + std::to_string(f.col1) + "-" + std::to_string(f.col2) + ")";
  msg += ": expected " + expected + ", got '" + std::string(got) + "'";
  throw InputError(msg);
}

/// Parses a whole (trimmed) field as a number; a leading '+' is allowed, as are ".5" and "-.5".
/// Empty fields give nullopt; anything else that is not entirely a finite number throws.
inline std::optional<double> parseNumber(std::string_view raw, const FieldRef& f, const std::string& expected) {
  std::string_view s = trim(raw);
  if (s.empty()) return std::nullopt;
  std::string_view body = s;
  if (body.front() == '+') body.remove_prefix(1);
  if (body.empty() || body.front() == '+' || body.front() == ' ') fieldError(f, expected, s);
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(body.data(), body.data() + body.size(), v, std::chars_format::fixed);
  if (ec != std::errc() || ptr != body.data() + body.size() || !std::isfinite(v)) fieldError(f, expected, s);
  return v;
}

inline double requireNumber(std::string_view raw, const FieldRef& f, const std::string& expected) {
  const auto v = parseNumber(raw, f, expected);
  if (!v) fieldError(f, expected, trim(raw));
  return *v;
}

inline double numberOr(std::string_view raw, const FieldRef& f, const std::string& expected, double dflt) {
  const auto v = parseNumber(raw, f, expected);
  return v ? *v : dflt;
}

/// Columns a..b (1-based, inclusive) of a line already padded to at least b characters.
inline std::string_view cols(const std::string& padded, int a, int b) {
  return std::string_view(padded).substr(static_cast<std::size_t>(a - 1), static_cast<std::size_t>(b - a + 1));
}

}  // namespace starcal::sky::detail
