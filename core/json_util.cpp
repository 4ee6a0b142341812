// SPDX-License-Identifier: GPL-3.0-or-later
#include "json_util.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unordered_set>

#include "output_file.h"

namespace starcal::jsonu {

std::string typeName(const json& j) { return j.type_name(); }

void fail(const std::string& path, const std::string& expected, const json* got) {
  std::string msg = path + ": expected " + expected;
  if (got) msg += ", got " + typeName(*got) + " " + brief(*got);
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

namespace {

std::string lineCol(const std::string& text, std::size_t off) {
  if (off > text.size()) off = text.size();
  int line = 1, col = 1;
  for (std::size_t i = 0; i < off; ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return std::to_string(line) + ":" + std::to_string(col);
}

/// Raised by the parser callback; carries the message and where to look for the position.
struct Refused {
  std::string why;
  std::string key;  // a duplicate key: its second occurrence is the place
};

/// Offset of the bracket that opens level depth + 1 (outside strings), or npos.
std::size_t tooDeepAt(const std::string& text, int depth) {
  int d = 0;
  bool str = false, esc = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (str) {
      if (esc)
        esc = false;
      else if (c == '\\')
        esc = true;
      else if (c == '"')
        str = false;
    } else if (c == '"') {
      str = true;
    } else if (c == '[' || c == '{') {
      if (++d > depth) return i;
    } else if (c == ']' || c == '}') {
      --d;
    }
  }
  return std::string::npos;
}

}  // namespace

/// The checks of parse() as a SAX pass that builds nothing: the depth, and a key given twice in one
/// object (a hash set per open object). The library's callback parser, which made these checks
/// before, scans the parent of every closed object for discarded values: quadratic in the length
/// of an array of objects (a plan of 80 000 segments took 9 s to parse, 450 000 would take minutes).
struct Checker {
  std::vector<std::unordered_set<std::string>> keys;  // per open object or array
  int depth = 0;
  bool null() { return true; }
  bool boolean(bool) { return true; }
  bool number_integer(json::number_integer_t) { return true; }
  bool number_unsigned(json::number_unsigned_t) { return true; }
  bool number_float(json::number_float_t, const json::string_t&) { return true; }
  bool string(json::string_t&) { return true; }
  bool binary(json::binary_t&) { return true; }
  bool start_object(std::size_t) { return open(); }
  bool end_object() { return close(); }
  bool start_array(std::size_t) { return open(); }
  bool end_array() { return close(); }
  bool key(json::string_t& k) {
    if (!keys.empty() && !keys.back().insert(k).second)
      throw Refused{"key \"" + printable(k, 40) + "\" given twice in one object", k};
    return true;
  }
  template <class Exception>
  bool parse_error(std::size_t, const std::string&, const Exception& ex) {
    throw ex;  // handled as the DOM parser's errors are (below)
  }
  bool open() {
    if (++depth > kMaxDepth) throw Refused{"values nested deeper than " + std::to_string(kMaxDepth) + " levels", ""};
    keys.emplace_back();
    return true;
  }
  bool close() {
    --depth;
    if (!keys.empty()) keys.pop_back();
    return true;
  }
};

json parse(const std::string& text, const std::string& where) {
  // First the checks (depth: the library's dump, copy and comparison recurse, so a 100k-deep
  // value would overflow the stack; a key given twice: the library keeps the last silently), in
  // one linear pass; then the value.
  try {
    Checker checker;
    json::sax_parse(text, &checker);
    return json::parse(text);
  } catch (const json::parse_error& e) {
    std::string what = e.what();
    const auto pos = what.find("syntax error");
    if (pos != std::string::npos) what = what.substr(pos);
    throw InputError(where + ":" + lineCol(text, e.byte > 0 ? e.byte - 1 : 0) + ": invalid JSON: " + what);
  } catch (const Refused& r) {
    // The callback does not know the offset: find the place in the text.
    std::size_t off = std::string::npos;
    if (r.key.empty()) {
      off = tooDeepAt(text, kMaxDepth);
    } else {
      const std::string quoted = json(r.key).dump();
      off = text.find(quoted);
      if (off != std::string::npos) off = text.find(quoted, off + 1);
    }
    throw InputError(where + (off == std::string::npos ? "" : ":" + lineCol(text, off)) + ": invalid JSON: " + r.why);
  } catch (const json::out_of_range& e) {
    // "number overflow parsing '1e309'": find the number for its line and column.
    std::string what = e.what();
    std::string at;
    const auto q1 = what.find('\''), q2 = what.rfind('\'');
    if (q1 != std::string::npos && q2 > q1) {
      const std::string num = what.substr(q1 + 1, q2 - q1 - 1);
      const auto off = text.find(num);
      if (off != std::string::npos) at = ":" + lineCol(text, off);
      what = "the number " + printable(num, 40) + " is beyond the range of a double";
    }
    throw InputError(where + at + ": invalid JSON: " + what);
  } catch (const json::exception& e) {
    throw InputError(where + ": invalid JSON: " + e.what());
  }
}

json readFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a directory, expected a JSON file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file for reading");
  // Read at most the limit (and one byte more to tell): a huge or endless file is refused, not held.
  std::string text;
  std::vector<char> buf(1 << 16);
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    text.append(buf.data(), static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxFileBytes)
      throw InputError(path + ": larger than " + std::to_string(kMaxFileBytes >> 20) +
                       " MiB, the limit of a scenario or plan file (docs/formats.md, \"Limits\")");
  }
  if (in.bad()) throw InputError(path + ": read failed");
  return parse(text, path);
}

std::string brief(const json& j, std::size_t maxLen) {
  std::string out;
  switch (j.type()) {
    case json::value_t::object: out = "{...} (" + std::to_string(j.size()) + " keys)"; break;
    case json::value_t::array: out = "[...] (" + std::to_string(j.size()) + " elements)"; break;
    case json::value_t::string: out = "\"" + printable(j.get_ref<const std::string&>(), maxLen) + "\""; break;
    default: out = j.dump(); break;  // a scalar: no recursion
  }
  if (out.size() > maxLen) out = out.substr(0, maxLen - 3) + "...";
  return out;
}

std::string printable(const std::string& s, std::size_t maxLen) {
  std::string out;
  const auto* p = reinterpret_cast<const unsigned char*>(s.data());
  const std::size_t n = s.size();
  auto hex = [&](unsigned char c) {
    static const char* d = "0123456789abcdef";
    out += "\\x";
    out += d[c >> 4];
    out += d[c & 15];
  };
  std::size_t i = 0;
  while (i < n && out.size() < maxLen) {
    const unsigned char c = p[i];
    if (c < 0x20 || c == 0x7f) {
      hex(c);
      ++i;
      continue;
    }
    if (c < 0x80) {
      out += static_cast<char>(c);
      ++i;
      continue;
    }
    // A well-formed UTF-8 sequence (no overlongs, no surrogates, at most U+10FFFF), else \xNN.
    int len = 0;
    std::uint32_t cp = 0;
    if ((c & 0xe0) == 0xc0)
      len = 2, cp = c & 0x1f;
    else if ((c & 0xf0) == 0xe0)
      len = 3, cp = c & 0x0f;
    else if ((c & 0xf8) == 0xf0)
      len = 4, cp = c & 0x07;
    bool ok = len > 0 && i + static_cast<std::size_t>(len) <= n;
    for (int k = 1; ok && k < len; ++k) {
      if ((p[i + k] & 0xc0) != 0x80)
        ok = false;
      else
        cp = (cp << 6) | (p[i + k] & 0x3f);
    }
    if (ok) {
      const std::uint32_t minCp = len == 2 ? 0x80 : len == 3 ? 0x800 : 0x10000;
      ok = cp >= minCp && cp <= 0x10ffff && !(cp >= 0xd800 && cp <= 0xdfff) && !(cp >= 0x80 && cp < 0xa0);
    }
    if (!ok) {
      hex(c);
      ++i;
      continue;
    }
    out.append(s, i, static_cast<std::size_t>(len));
    i += static_cast<std::size_t>(len);
  }
  if (i < n) out += "...";
  return out;
}

void writeFileAtomic(const std::string& path, const std::string& text) { io::writeFileAtomic(path, text); }

}  // namespace starcal::jsonu
