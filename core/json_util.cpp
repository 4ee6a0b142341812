// SPDX-License-Identifier: GPL-3.0-or-later
#include "json_util.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace starcal::jsonu {

std::string typeName(const json& j) { return j.type_name(); }

void fail(const std::string& path, const std::string& expected, const json* got) {
  std::string msg = path + ": expected " + expected;
  if (got) {
    std::string dump = got->dump();
    if (dump.size() > 40) dump = dump.substr(0, 37) + "...";
    msg += ", got " + typeName(*got) + " " + dump;
  }
  throw InputError(msg);
}

const json& object(const json& j, const std::string& path) {
  if (!j.is_object()) fail(path, "an object", &j);
  return j;
}

bool has(const json& obj, const char* key) { return obj.is_object() && obj.contains(key) && !obj.at(key).is_null(); }

static double asNumber(const json& v, const std::string& p) {
  if (!v.is_number()) fail(p, "a number", &v);
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail(p, "a finite number", &v);
  return d;
}

double number(const json& obj, const char* key, const std::string& path) {
  const std::string p = path + "." + key;
  if (!has(obj, key)) fail(p, "a number (field is missing)");
  return asNumber(obj.at(key), p);
}

double numberOr(const json& obj, const char* key, const std::string& path, double dflt) {
  if (!has(obj, key)) return dflt;
  return asNumber(obj.at(key), path + "." + key);
}

std::optional<double> optNumber(const json& obj, const char* key, const std::string& path) {
  if (!has(obj, key)) return std::nullopt;
  return asNumber(obj.at(key), path + "." + key);
}

std::string string(const json& obj, const char* key, const std::string& path) {
  const std::string p = path + "." + key;
  if (!has(obj, key)) fail(p, "a string (field is missing)");
  const json& v = obj.at(key);
  if (!v.is_string()) fail(p, "a string", &v);
  return v.get<std::string>();
}

std::string stringOr(const json& obj, const char* key, const std::string& path, const std::string& dflt) {
  if (!has(obj, key)) return dflt;
  return string(obj, key, path);
}

bool boolOr(const json& obj, const char* key, const std::string& path, bool dflt) {
  if (!has(obj, key)) return dflt;
  const json& v = obj.at(key);
  if (!v.is_boolean()) fail(path + "." + key, "true or false", &v);
  return v.get<bool>();
}

std::uint64_t uintOr(const json& obj, const char* key, const std::string& path, std::uint64_t dflt) {
  if (!has(obj, key)) return dflt;
  const json& v = obj.at(key);
  if (!v.is_number_integer() || (v.is_number_integer() && !v.is_number_unsigned() && v.get<long long>() < 0))
    fail(path + "." + key, "a non-negative integer", &v);
  return v.get<std::uint64_t>();
}

std::array<double, 3> vec3(const json& obj, const char* key, const std::string& path) {
  const std::string p = path + "." + key;
  if (!has(obj, key)) fail(p, "a number or an array of 3 numbers (field is missing)");
  const json& v = obj.at(key);
  if (v.is_number()) {
    const double d = asNumber(v, p);
    return {d, d, d};
  }
  if (!v.is_array() || v.size() != 3) fail(p, "a number or an array of 3 numbers", &v);
  return {asNumber(v[0], p + "[0]"), asNumber(v[1], p + "[1]"), asNumber(v[2], p + "[2]")};
}

std::array<double, 3> vec3Or(const json& obj, const char* key, const std::string& path, std::array<double, 3> dflt) {
  if (!has(obj, key)) return dflt;
  return vec3(obj, key, path);
}

void onlyKeys(const json& obj, const std::vector<std::string>& keys, const std::string& path) {
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    bool ok = false;
    for (const auto& k : keys) ok = ok || (k == it.key());
    if (!ok) {
      std::string list;
      for (const auto& k : keys) list += (list.empty() ? "" : ", ") + k;
      throw InputError(path + "." + it.key() + ": unknown field (expected one of: " + list + ")");
    }
  }
}

json readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file for reading");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    // Translate the byte offset into line and column.
    std::size_t off = e.byte > 0 ? e.byte - 1 : 0;
    if (off > text.size()) off = text.size();
    int line = 1, col = 1;
    for (std::size_t i = 0; i < off; ++i) {
      if (text[i] == '\n') { ++line; col = 1; } else { ++col; }
    }
    std::string what = e.what();
    const auto pos = what.find("syntax error");
    if (pos != std::string::npos) what = what.substr(pos);
    throw InputError(path + ":" + std::to_string(line) + ":" + std::to_string(col) + ": invalid JSON: " + what);
  }
}

void writeFileAtomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp~";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path + ": cannot open for writing");
    out << text;
    out.flush();
    if (!out) throw InputError(path + ": write failed");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw InputError(path + ": cannot replace file (rename failed)");
  }
}

}  // namespace starcal::jsonu
