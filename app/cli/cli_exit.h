// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file cli_exit.h
/// The one mapping from errors to exit codes of the command-line programs (starcal-cli,
/// starcal-live, starcal-simdevice; README "Exit codes"): 0 success, 1 internal error, 2 usage
/// error, 3 bad input (also: an output that could not be written), 4 live session stopped, 5
/// verdict FAIL, 130 interrupted by SIGINT, SIGTERM or SIGHUP (the last three are returned by the
/// commands themselves). Messages are made printable: they may quote a path or a device string.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <utility>

#include "cli_args.h"
#include "error.h"
#include "json_util.h"
#include "judge.h"
#include "output_file.h"

namespace starcal::cli {

enum ExitCode : int {
  kExitOk = 0,
  kExitInternal = 1,
  kExitUsage = 2,
  kExitBadInput = 3,
  kExitStopped = 4,
  kExitVerdictFail = 5,
  kExitInterrupted = 130,  ///< SIGINT, SIGTERM or SIGHUP (128 + SIGINT, what a shell shows for Ctrl-C)
};

/// The exit code of a judged session (core/judge.h), the one place of this rule: 4 when the
/// source stopped the session with a reason (it takes precedence), 5 when the verdict is FAIL, else 0.
inline int exitCodeFor(const SessionJudgement& j) {
  switch (j.outcome) {
    case SessionJudgement::Outcome::Stopped: return kExitStopped;
    case SessionJudgement::Outcome::Failed: return kExitVerdictFail;
    case SessionJudgement::Outcome::Ok: break;
  }
  return kExitOk;
}

/// The disk-full test seam (core/output_file.h): STARCAL_TEST_WRITE_LIMIT=N[:TEXT] makes every
/// output of the program (whose path contains TEXT) fail like a full disk once N bytes were
/// written. For the tests only (docs/README.md).
inline void applyTestWriteLimit() {
  const char* v = std::getenv("STARCAL_TEST_WRITE_LIMIT");
  if (!v || !*v) return;
  const std::string s(v);
  const auto colon = s.find(':');
  io::failWritesAfter(std::strtoll(s.substr(0, colon).c_str(), nullptr, 10),
                      colon == std::string::npos ? std::string() : s.substr(colon + 1));
}

/// Runs body() and maps what it throws: UsageError -> 2 (the message, then usage), InputError
/// -> 3, any other exception -> 1. prog names the program in the messages; print(text) writes
/// them (whole lines).
template <class Print, class F>
int runMappedTo(Print&& print, const char* prog, const char* usage, F&& body) {
  applyTestWriteLimit();
  try {
    return body();
  } catch (const HelpRequested& h) {
    std::fputs(h.text.c_str(), stdout);
    return kExitOk;
  } catch (const UsageError& e) {
    print(std::string(prog) + ": " + jsonu::printable(e.what(), 4096) + "\n" + usage);
    return kExitUsage;
  } catch (const InputError& e) {
    print(std::string(prog) + ": error: " + jsonu::printable(e.what(), 4096) + "\n");
    return kExitBadInput;
  } catch (const std::exception& e) {
    print(std::string(prog) + ": internal error: " + jsonu::printable(e.what(), 4096) + "\n");
    return kExitInternal;
  }
}

/// runMappedTo with the messages on stderr.
template <class F>
int runMapped(const char* prog, const char* usage, F&& body) {
  return runMappedTo([](const std::string& s) { std::fputs(s.c_str(), stderr); }, prog, usage, std::forward<F>(body));
}

}  // namespace starcal::cli
