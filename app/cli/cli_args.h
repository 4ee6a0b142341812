// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Option parsing for starcal-cli: --name VALUE and --flag, with usage errors that name the
// option. Each command declares its options once (OptionSpec: name, value kind, unit, range,
// default, help line); parsing, the range checks and the command's --help text come from that.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "error.h"
#include "verdict.h"

namespace starcal::cli {

/// The whole of text is one decimal integer (no sign but '-', no spaces, no trailing text).
inline bool parseInteger(const std::string& text, long long& x) {
  const char* b = text.data();
  const char* e = b + text.size();
  const auto r = std::from_chars(b, e, x);
  return !text.empty() && r.ec == std::errc() && r.ptr == e;
}

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// `starcal-cli CMD --help`: thrown by Args with the command's option listing (runMapped prints
/// it on stdout and exits 0).
struct HelpRequested {
  std::string text;
};

/// One option of a command, declared once.
struct OptionSpec {
  /// Reals: comma-separated numbers ("--site LON,LAT,H"), each declared in parts.
  enum class Kind { Flag, Text, Integer, Real, Reals };
  std::string name;  ///< "--runs"; a part of Reals: its label ("latitude")
  Kind kind = Kind::Text;
  std::string metavar;  ///< "N", "FILE", "S"
  std::string unit;     ///< "s", "ms", "" (none)
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool loOpen = false, hiOpen = false;
  /// The "expected ..." text of a range error (Reals: of a wrong shape); "" = generated.
  std::string expected;
  std::string dflt;  ///< the default, as shown in the help ("" = none)
  std::string help;
  std::vector<OptionSpec> parts;  ///< Reals: the numbers in order (each a Real)
  /// A number outside its range is bad input (InputError, exit 3) rather than a usage error
  /// (exit 2): the sky command's physical values. Not a number is always a usage error.
  bool rangeIsBadInput = false;

  static std::string num(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.10g", v);
    return b;
  }
  /// The accepted range from lo, hi and unit: "0 to 1e7 s", "[0.01, 60) deg", "at least 1".
  std::string rangeText() const {
    auto num = [this](double v) {
      if (kind != Kind::Integer) return OptionSpec::num(v);
      char b[32];
      std::snprintf(b, sizeof b, "%.0f", v);
      return std::string(b);
    };
    std::string t;
    if (std::isfinite(lo) && std::isfinite(hi))
      t = loOpen || hiOpen ? std::string(loOpen ? "(" : "[") + num(lo) + ", " + num(hi) + (hiOpen ? ")" : "]")
                           : num(lo) + " to " + num(hi);
    else if (std::isfinite(lo))
      t = (loOpen ? "above " : "at least ") + num(lo);
    else if (std::isfinite(hi))
      t = (hiOpen ? "below " : "at most ") + num(hi);
    else
      return std::string(kind == Kind::Integer ? "an integer" : "a finite number") +
             (unit.empty() ? "" : " in " + unit);
    return unit.empty() ? t : t + " " + unit;
  }
  /// What a range error says is expected (Reals: the shape, "LON,LAT,H (deg, deg, m)").
  std::string expectedText() const {
    if (!expected.empty()) return expected;
    if (kind == Kind::Reals) {
      std::string units;
      for (const auto& p : parts) units += (units.empty() ? "" : ", ") + (p.unit.empty() ? "number" : p.unit);
      return metavar + " (" + units + ")";
    }
    return rangeText();
  }
  /// In range (NaN and infinities never are).
  bool contains(double x) const {
    return std::isfinite(x) && !(std::isfinite(lo) && (loOpen ? x <= lo : x < lo)) &&
           !(std::isfinite(hi) && (hiOpen ? x >= hi : x > hi));
  }
};
using OptionSpecs = std::vector<OptionSpec>;

inline OptionSpec flagOpt(std::string name, std::string help) {
  OptionSpec o;
  o.name = std::move(name);
  o.kind = OptionSpec::Kind::Flag;
  o.help = std::move(help);
  return o;
}
inline OptionSpec textOpt(std::string name, std::string metavar, std::string help, std::string dflt = "") {
  OptionSpec o;
  o.name = std::move(name);
  o.metavar = std::move(metavar);
  o.help = std::move(help);
  o.dflt = std::move(dflt);
  return o;
}
inline OptionSpec intOpt(std::string name, std::string metavar, double lo, double hi, std::string dflt,
                         std::string help) {
  OptionSpec o;
  o.name = std::move(name);
  o.kind = OptionSpec::Kind::Integer;
  o.metavar = std::move(metavar);
  o.lo = lo;
  o.hi = hi;
  o.dflt = std::move(dflt);
  o.help = std::move(help);
  return o;
}
/// A number in unit; lo..hi inclusive (NaN never passes); expected: the range error's text.
inline OptionSpec realOpt(std::string name, std::string metavar, std::string unit, double lo, double hi,
                          std::string dflt, std::string help, std::string expected = "") {
  OptionSpec o;
  o.name = std::move(name);
  o.kind = OptionSpec::Kind::Real;
  o.metavar = std::move(metavar);
  o.unit = std::move(unit);
  o.lo = lo;
  o.hi = hi;
  o.dflt = std::move(dflt);
  o.help = std::move(help);
  o.expected = std::move(expected);
  return o;
}
/// One number of a Reals option: label ("latitude"), unit, range lo..hi (inclusive unless open).
inline OptionSpec part(std::string label, std::string unit, double lo, double hi, bool loOpen = false,
                       bool hiOpen = false) {
  OptionSpec o = realOpt(std::move(label), "", std::move(unit), lo, hi, "", "");
  o.loOpen = loOpen;
  o.hiOpen = hiOpen;
  o.expected = o.name + " " + o.rangeText();
  return o;
}
/// Comma-separated numbers, exactly parts.size() of them ("--site LON,LAT,H"); shape: the text
/// of a wrong shape ("" = metavar and units).
inline OptionSpec realsOpt(std::string name, std::string metavar, std::vector<OptionSpec> parts, std::string dflt,
                           std::string help, std::string shape = "") {
  OptionSpec o;
  o.name = std::move(name);
  o.kind = OptionSpec::Kind::Reals;
  o.metavar = std::move(metavar);
  o.parts = std::move(parts);
  o.dflt = std::move(dflt);
  o.help = std::move(help);
  o.expected = std::move(shape);
  return o;
}
/// o, with a finite value out of its range refused as bad input (exit 3) instead of a usage error.
inline OptionSpec rangeIsBadInput(OptionSpec o) {
  o.rangeIsBadInput = true;
  for (auto& p : o.parts) p.rangeIsBadInput = true;
  return o;
}
inline OptionSpecs operator+(OptionSpecs a, const OptionSpecs& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

/// The --help text of a command: usage line, then one line per option (unit, range, default).
inline std::string optionsHelp(const std::string& usage, const OptionSpecs& specs) {
  std::string out = usage + "\noptions:\n";
  std::size_t w = 0;
  std::vector<std::string> heads;
  for (const auto& o : specs) {
    heads.push_back(o.name + (o.metavar.empty() ? "" : " " + o.metavar));
    w = std::max(w, heads.back().size());
  }
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const OptionSpec& o = specs[i];
    std::string line = "  " + heads[i] + std::string(w - heads[i].size() + 2, ' ') + o.help;
    std::string extra;
    if (o.kind == OptionSpec::Kind::Integer || o.kind == OptionSpec::Kind::Real) extra = o.expectedText();
    for (const auto& p : o.parts) extra += (extra.empty() ? "" : "; ") + p.expectedText();
    if (!o.dflt.empty()) extra += (extra.empty() ? "" : "; ") + std::string("default ") + o.dflt;
    if (!extra.empty()) line += " (" + extra + ")";
    out += line + "\n";
  }
  out += "  --help" + std::string(w > 4 ? w - 4 : 2, ' ') + "this text\n";
  return out;
}

class Args {
 public:
  /// specs: the command's declared options (the value kinds and ranges are checked here, for
  /// every option given); usage: the first line of its --help text.
  Args(const std::vector<std::string>& argv, const OptionSpecs& specs, const std::string& usage = "") : specs_(specs) {
    std::set<std::string> valued, flags;
    for (const auto& o : specs) (o.kind == OptionSpec::Kind::Flag ? flags : valued).insert(o.name);
    for (const auto& a : argv)
      if (a == "--help") throw HelpRequested{optionsHelp(usage, specs)};
    parse(argv, valued, flags);
    for (const auto& o : specs) {
      if (!values_.count(o.name)) continue;
      if (o.kind == OptionSpec::Kind::Integer) integer(o.name, 0);
      if (o.kind == OptionSpec::Kind::Real) real(o.name, 0.0);
      if (o.kind == OptionSpec::Kind::Reals) reals(o.name);
    }
  }
  /// The declared option name, or nullptr.
  const OptionSpec* spec(const std::string& n) const {
    for (const auto& o : specs_)
      if (o.name == n) return &o;
    return nullptr;
  }
  /// The value of a declared integer option, range-checked (its default when not given).
  long long integer(const std::string& n, long long dflt) const {
    const OptionSpec* o = spec(n);
    if (!o) return integer(n, dflt, std::numeric_limits<long long>::min(), std::numeric_limits<long long>::max());
    const long long lo = std::isfinite(o->lo) ? static_cast<long long>(o->lo) : std::numeric_limits<long long>::min();
    const long long hi = std::isfinite(o->hi) ? static_cast<long long>(o->hi) : std::numeric_limits<long long>::max();
    if (!values_.count(n)) return dflt;
    const long long x = integer(n, dflt, std::numeric_limits<long long>::min(), std::numeric_limits<long long>::max());
    if (x < lo || x > hi) {
      if (o->expected.empty() && o->unit.empty())
        throw UsageError(n + ": expected " + std::to_string(lo) + " to " + std::to_string(hi) + ", got " +
                         values_.at(n));
      throw UsageError(n + ": expected " + o->expectedText() + ", got " + values_.at(n));
    }
    return x;
  }
  /// The value of a declared number option, range-checked (NaN never passes); dflt when not given.
  double real(const std::string& n, double dflt) const {
    const double x = parseReal(n, dflt);
    const OptionSpec* o = spec(n);
    if (!o || !values_.count(n)) return x;
    checkRange(n, *o, x, values_.at(n));
    return x;
  }
  /// The numbers of a declared Reals option, each range-checked (empty when not given). A wrong
  /// count or a non-number: "NAME: expected LON,LAT,H (deg, deg, m), got '...'".
  std::vector<double> reals(const std::string& n) const {
    std::vector<double> out;
    const OptionSpec* o = spec(n);
    if (!o || !values_.count(n)) return out;
    const std::string& v = values_.at(n);
    const auto shape = [&] { return UsageError(n + ": expected " + o->expectedText() + ", got '" + v + "'"); };
    std::vector<std::string> items;
    for (std::size_t start = 0;;) {
      const auto c = v.find(',', start);
      items.push_back(v.substr(start, c == std::string::npos ? std::string::npos : c - start));
      if (c == std::string::npos) break;
      start = c + 1;
    }
    if (items.size() != o->parts.size()) throw shape();
    for (std::size_t k = 0; k < items.size(); ++k) {
      std::string t = items[k];
      while (!t.empty() && t.back() == ' ') t.pop_back();
      while (!t.empty() && t.front() == ' ') t.erase(t.begin());
      double x = 0;
      if (!parseNumber(t, x) || !std::isfinite(x)) throw shape();
      checkRange(n, o->parts[k], x, t);
      out.push_back(x);
    }
    return out;
  }

  /// valued: options that take a value; flags: options without. positional: the rest.
  Args(const std::vector<std::string>& argv, const std::set<std::string>& valued, const std::set<std::string>& flags) {
    parse(argv, valued, flags);
  }

 private:
  void parse(const std::vector<std::string>& argv, const std::set<std::string>& valued,
             const std::set<std::string>& flags) {
    for (std::size_t i = 0; i < argv.size(); ++i) {
      const std::string& a = argv[i];
      if (a.rfind("--", 0) == 0) {
        std::string name = a, value;
        const auto eq = a.find('=');
        bool hasValue = false;
        if (eq != std::string::npos) {
          name = a.substr(0, eq);
          value = a.substr(eq + 1);
          hasValue = true;
        }
        if (valued.count(name)) {
          if (!hasValue) {
            if (i + 1 >= argv.size()) throw UsageError(name + ": expected a value");
            value = argv[++i];
          }
          if (values_.count(name)) throw UsageError(name + ": given more than once");
          values_[name] = value;
        } else if (flags.count(name)) {
          if (hasValue) throw UsageError(name + ": takes no value");
          flags_.insert(name);
        } else {
          throw UsageError("unknown option " + name);
        }
      } else {
        positional_.push_back(a);
      }
    }
  }

 public:
  bool has(const std::string& n) const { return values_.count(n) || flags_.count(n); }
  std::string get(const std::string& n, const std::string& dflt = "") const {
    auto it = values_.find(n);
    return it == values_.end() ? dflt : it->second;
  }
  long long integer(const std::string& n, long long dflt, long long lo, long long hi) const {
    if (!values_.count(n)) return dflt;
    const std::string& v = values_.at(n);
    std::size_t pos = 0;
    long long x = 0;
    try {
      x = std::stoll(v, &pos);
    } catch (...) {
      pos = 0;
    }
    if (pos != v.size() || v.empty()) throw UsageError(n + ": expected an integer, got \"" + v + "\"");
    if (x < lo || x > hi)
      throw UsageError(n + ": expected " + std::to_string(lo) + " to " + std::to_string(hi) + ", got " + v);
    return x;
  }
  double parseReal(const std::string& n, double dflt) const {
    if (!values_.count(n)) return dflt;
    const std::string& v = values_.at(n);
    double x = 0;
    if (!parseNumber(v, x)) throw UsageError(n + ": expected a number, got \"" + v + "\"");
    return x;
  }
  const std::vector<std::string>& positional() const { return positional_; }

 private:
  /// The whole of v is one number (std::stod: may be nan or inf; beyond double range it is not).
  static bool parseNumber(const std::string& v, double& x) {
    std::size_t pos = 0;
    try {
      x = std::stod(v, &pos);
    } catch (...) {
      return false;
    }
    return !v.empty() && pos == v.size();
  }
  /// x (given as text) within o's range, else "NAME: expected <range>, got text": a usage
  /// error, or bad input for o.rangeIsBadInput (a non-finite value is always a usage error).
  static void checkRange(const std::string& n, const OptionSpec& o, double x, const std::string& text) {
    if (o.contains(x)) return;
    const std::string m = n + ": expected " + o.expectedText() + ", got " + text;
    if (o.rangeIsBadInput && std::isfinite(x)) throw InputError(m);
    throw UsageError(m);
  }

  OptionSpecs specs_;
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
  std::vector<std::string> positional_;
};

/// A command (or a program) and its options, declared once: `CMD --help`, the parsing and the
/// program's list of commands come from it.
struct CommandSpec {
  std::string name;     ///< "run"
  std::string summary;  ///< one line for the program's list of commands
  std::string usage;    ///< the first line(s) of `CMD --help` and of a usage error
  OptionSpecs options;
  std::size_t maxPositional = 0;  ///< arguments that are not options (replay: its FILE); more is a usage error
};

/// Args for a declared command; a stray argument (beyond maxPositional) is a usage error.
inline Args argsFor(const CommandSpec& c, const std::vector<std::string>& argv) {
  Args a(argv, c.options, c.usage);
  if (a.positional().size() > c.maxPositional)
    throw UsageError(c.name + ": unexpected argument '" + a.positional()[c.maxPositional] + "'");
  return a;
}

/// --target NAME=VALUE[,NAME=VALUE...] in reporting units (observability, run, live, replay):
/// SI sigma targets, 0 where none; a bad spec is a usage error.
inline StateVec sigmaTargetsArg(const Args& a) {
  if (!a.has("--target")) return StateVec::Zero();
  try {
    return parseSigmaTargets(a.get("--target"));
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
}

}  // namespace starcal::cli
