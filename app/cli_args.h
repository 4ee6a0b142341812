// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Minimal option parsing for starcal-cli: --name VALUE and --flag, with usage errors that
// name the option.
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "error.h"
#include "verdict.h"

namespace starcal::cli {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Args {
 public:
  /// valued: options that take a value; flags: options without. positional: the rest.
  Args(const std::vector<std::string>& argv, const std::set<std::string>& valued, const std::set<std::string>& flags) {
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
  double real(const std::string& n, double dflt) const {
    if (!values_.count(n)) return dflt;
    const std::string& v = values_.at(n);
    std::size_t pos = 0;
    double x = 0;
    try {
      x = std::stod(v, &pos);
    } catch (...) {
      pos = 0;
    }
    if (pos != v.size() || v.empty()) throw UsageError(n + ": expected a number, got \"" + v + "\"");
    return x;
  }
  const std::vector<std::string>& positional() const { return positional_; }

 private:
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
  std::vector<std::string> positional_;
};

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
