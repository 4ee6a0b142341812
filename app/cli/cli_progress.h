// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file cli_progress.h
/// The one progress reporter of the command-line programs (run, montecarlo, design). On a
/// terminal one line is rewritten in place with "\r" (at most every 200 ms, and at the end); into
/// a file or a pipe it prints whole lines, one each time another 10 % is done, so a log never
/// collects every update on one line (" 1.0 %100.0 %").
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

namespace starcal::cli {

class ProgressLine {
 public:
  /// quiet: print nothing. tty: rewrite in place; by default whether stderr is a terminal.
  explicit ProgressLine(bool quiet, bool tty = isatty(fileno(stderr)) != 0) : quiet_(quiet), tty_(tty) {}

  /// frac in [0, 1] (clamped; NaN counts as 0); what: a short text after the percentage.
  void operator()(double frac, const std::string& what = {}) {
    if (quiet_ || done_) return;
    frac = frac >= 0.0 ? (frac <= 1.0 ? frac : 1.0) : 0.0;
    const bool end = frac >= 1.0;
    if (tty_) {
      const auto now = std::chrono::steady_clock::now();
      if (!end && started_ && now - last_ < std::chrono::milliseconds(200)) return;
      started_ = true;
      last_ = now;
      std::fprintf(stderr, "\r%5.1f %% %-40s", 100.0 * frac, what.c_str());
      if (end) std::fprintf(stderr, "\n");
    } else {
      const int decile = static_cast<int>(frac * 10.0 + 1e-9);
      if (decile <= lastDecile_) return;
      lastDecile_ = decile;
      std::fprintf(stderr, "%5.1f %%%s%s\n", 10.0 * decile, what.empty() ? "" : " ", what.c_str());
    }
    done_ = end;
    std::fflush(stderr);
  }

 private:
  bool quiet_, tty_;
  bool started_ = false, done_ = false;
  int lastDecile_ = 0;  // the first line says 10 %
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace starcal::cli
