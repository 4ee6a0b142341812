// SPDX-License-Identifier: GPL-3.0-or-later
#include "table/acutrol_codec.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "units.h"

namespace starcal::table {

namespace {

using units::kDeg;

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

/// The header tree of the commands the codec and the simulated table know.
struct Node {
  const char* name;
  std::vector<Node> kids;
};

const Node& tree() {
  static const Node root{"",
                         {{"demand", {{"position", {}}, {"delta", {}}, {"rate", {}}}},
                          {"mode", {{"position", {}}, {"rate", {}}, {"off", {}}}},
                          {"read", {{"position", {}}, {"rate", {}}, {"acceleration", {}}}},
                          {"limit", {{"rate", {}}, {"acceleration", {}}, {"absolute", {}}}},
                          {"interlock", {{"open", {}}, {"close", {}}, {"reset", {}}}},
                          {"utility", {{"lockout", {}}}}}};
  return root;
}

/// The child of n whose name starts with token (case-insensitive, unambiguous), or null; ambiguous
/// set when more than one does.
const Node* child(const Node& n, const std::string& token, bool& ambiguous) {
  ambiguous = false;
  const std::string t = lower(token);
  const Node* hit = nullptr;
  for (const Node& k : n.kids) {
    const std::string name = k.name;
    if (name == t) return &k;
    if (!t.empty() && name.rfind(t, 0) == 0) {
      if (hit) ambiguous = true;
      hit = &k;
    }
  }
  return ambiguous ? nullptr : hit;
}

const Node* nodeAt(const std::vector<std::string>& path) {
  const Node* n = &tree();
  for (const auto& p : path) {
    bool amb = false;
    n = child(*n, p, amb);
    if (!n) return nullptr;
  }
  return n;
}

bool parseNumber(const std::string& s, double& v) {
  const std::string t = trim(s);
  if (t.empty()) return false;
  char* end = nullptr;
  v = std::strtod(t.c_str(), &end);
  return end && *end == '\0' && std::isfinite(v);
}

TableReply refusedOr(const std::string& line, const char* what) {
  TableReply r;
  const std::string t = trim(line);
  if (t.rfind("ERR", 0) == 0) {
    r.refused = true;
    r.text = t;
  } else {
    r.text = std::string("expected ") + what + ", got \"" + t.substr(0, 120) + "\"";
  }
  return r;
}

Interlock interlockFrom(const std::string& s) {
  const std::string t = lower(trim(s));
  if (t == "closed" || t == "close") return Interlock::Closed;
  if (t == "open") return Interlock::Open;
  if (t == "fault") return Interlock::Fault;
  return Interlock::Unknown;
}

AxisMode modeFrom(const std::string& s) {
  const std::string t = lower(trim(s));
  if (t.empty()) return AxisMode::Unknown;
  if (std::string("position").rfind(t, 0) == 0) return AxisMode::Position;
  if (std::string("rate").rfind(t, 0) == 0) return AxisMode::Rate;
  if (t == "off") return AxisMode::Off;
  return AxisMode::Unknown;
}

const char* modeArg(AxisMode m) {
  switch (m) {
    case AxisMode::Position: return "pos";
    case AxisMode::Rate: return "rate";
    default: return "off";
  }
}

}  // namespace

std::string acutrolNumber(double v) {
  if (!std::isfinite(v)) v = 0.0;
  char b[40];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

std::string acutrolError(int code, const std::string& text) {
  std::string t = text;
  std::replace(t.begin(), t.end(), '"', '\'');
  std::replace(t.begin(), t.end(), '\n', ' ');
  std::replace(t.begin(), t.end(), '\r', ' ');
  return "ERR " + std::to_string(code) + ",\"" + t + "\"";
}

std::string AcutrolCodec::encode(const TableRequest& r) const {
  const std::string ax = std::to_string(r.axis);
  using K = TableRequest::Kind;
  switch (r.kind) {
    case K::Identify: return "*idn?";
    case K::QueryLimits: return ":limit:absolute? " + ax;
    case K::SetLimits: {
      const char* m = r.mode == AxisMode::Rate ? "rate" : "pos";
      return std::string(":lim:rate ") + m + "," + ax + "," + acutrolNumber(r.value / kDeg) + ";:lim:acc " + m + "," +
             ax + "," + acutrolNumber(r.value2 / kDeg);
    }
    case K::SetMode:
      if (r.mode == AxisMode::Off) return ":mode:off " + ax;
      return ":mode " + ax + "," + modeArg(r.mode);
    case K::QueryMode: return ":mode? " + ax;
    case K::DemandPosition: return ":dem:pos " + ax + "," + acutrolNumber(r.value / kDeg);
    case K::DemandDelta: return ":dem:delta " + ax + "," + acutrolNumber(r.value / kDeg);
    case K::DemandRate: return ":dem:rate " + ax + "," + acutrolNumber(r.value / kDeg);
    case K::InterlockClose: return ":int:close " + ax;
    case K::InterlockOpen: return ":int:open " + ax;
    case K::InterlockReset: return ":int:reset " + ax;
    case K::Lockout: return std::string(":utility:lockout ") + (r.value != 0.0 ? "on" : "off");
    case K::Poll: {
      std::string s;
      for (int a : r.axes) s += ":read:pos? " + std::to_string(a) + ";rate? " + std::to_string(a) + ";";
      for (int a : r.axes) s += ":interlock? " + std::to_string(a) + ";";
      return s + "*stb?";
    }
    case K::Stop: return ":mode " + ax + ",rate;:dem:rate " + ax + ",0";
  }
  return "";
}

TableReply AcutrolCodec::decode(const TableRequest& rq, const std::string& lineIn) const {
  const std::string line = trim(lineIn);
  using K = TableRequest::Kind;
  TableReply r;
  if (line.rfind("ERR", 0) == 0) return refusedOr(line, "");
  switch (rq.kind) {
    case K::Identify:
      if (line.empty()) return refusedOr(line, "an identification string");
      r.ok = true;
      r.identity = line.substr(0, 200);
      return r;
    case K::QueryLimits: {
      const auto f = split(line, ',');
      double v[6];
      if (f.size() != 6) return refusedOr(line, "6 limits (rate, acc, jerk, pos_lo, pos_hi, vtrip)");
      for (int i = 0; i < 6; ++i)
        if (!parseNumber(f[static_cast<std::size_t>(i)], v[i]))
          return refusedOr(line, "6 numbers (rate, acc, jerk, pos_lo, pos_hi, vtrip)");
      AxisLimitsReading l;
      l.rate = v[0] * kDeg;
      l.accel = v[1] * kDeg;
      l.jerk = v[2] * kDeg;
      l.posLo = v[3] * kDeg;
      l.posHi = v[4] * kDeg;
      l.rateTrip = v[5] * kDeg;
      r.ok = true;
      r.limits = l;
      return r;
    }
    case K::QueryMode:
      r.mode = modeFrom(line);
      if (r.mode == AxisMode::Unknown) return refusedOr(line, "Position, Rate or Off");
      r.ok = true;
      return r;
    case K::Poll: {
      const auto f = split(line, ';');
      const std::size_t n = rq.axes.size();
      if (f.size() != 3 * n + 1) return refusedOr(line, std::to_string(3 * n + 1).append(" answers").c_str());
      TableReading rd;
      rd.axes.resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        double p = 0, w = 0;
        if (!parseNumber(f[2 * i], p) || !parseNumber(f[2 * i + 1], w))
          return refusedOr(line, "position and rate numbers for every axis");
        rd.axes[i].position = p * kDeg;
        rd.axes[i].rate = w * kDeg;
        rd.axes[i].interlock = interlockFrom(f[2 * n + i]);
      }
      double st = 0;
      if (!parseNumber(f[3 * n], st) || st < 0 || st > 255 || st != std::floor(st))
        return refusedOr(line, "a status byte 0..255 last");
      rd.status = static_cast<std::uint8_t>(st);
      rd.fault = (rd.status & 1u) != 0;
      rd.remote = (rd.status & 4u) != 0;
      r.ok = true;
      r.reading = rd;
      return r;
    }
    default:
      if (line == "OK" || line == "ok") {
        r.ok = true;
        return r;
      }
      return refusedOr(line, "OK");
  }
}

AcutrolLine parseAcutrolLine(const std::string& line) {
  AcutrolLine out;
  std::vector<std::string> prev;  // resolved path of the command before
  for (const std::string& raw : split(line, ';')) {
    const std::string part = trim(raw);
    if (part.empty()) continue;
    AcutrolCommand c;
    c.text = part.substr(0, 120);
    std::size_t sp = 0;
    while (sp < part.size() && !std::isspace(static_cast<unsigned char>(part[sp]))) ++sp;
    std::string header = part.substr(0, sp);
    const std::string rest = trim(part.substr(sp));
    if (!rest.empty())
      for (const auto& a : split(rest, ',')) c.args.push_back(trim(a));
    if (!header.empty() && header.back() == '?') {
      c.query = true;
      header.pop_back();
    }
    if (header.empty()) {
      out.error = AcutrolParseError{-102, "syntax error: \"" + c.text + "\""};
      return out;
    }
    if (header[0] == '*') {
      c.path = {lower(header)};
      out.commands.push_back(std::move(c));
      prev.clear();
      continue;
    }
    const bool absolute = header[0] == ':';
    std::vector<std::string> base;
    if (!absolute && !prev.empty()) base.assign(prev.begin(), prev.end() - 1);
    const auto tokens = split(absolute ? header.substr(1) : header, ':');
    const Node* n = nodeAt(base);
    std::vector<std::string> path = base;
    for (const auto& t : tokens) {
      bool amb = false;
      const Node* k = n ? child(*n, t, amb) : nullptr;
      if (!k) {
        out.error = AcutrolParseError{-113, std::string(amb ? "ambiguous header" : "undefined header") + " \"" +
                                                header + "\" in \"" + c.text + "\""};
        return out;
      }
      n = k;
      path.push_back(k->name);
    }
    if (n && !n->kids.empty() && path.size() == 1 && path[0] != "mode" && path[0] != "interlock") {
      out.error = AcutrolParseError{-113, "incomplete header \"" + header + "\""};
      return out;
    }
    c.path = path;
    if (!c.path.empty() && c.path[0] == "read") c.query = true;
    prev = path;
    out.commands.push_back(std::move(c));
  }
  return out;
}

}  // namespace starcal::table
