// SPDX-License-Identifier: GPL-3.0-or-later
// starcal-live: `live` and `replay` on their own, the same code as `starcal-cli live|replay`
// (for builds whose starcal-cli does not dispatch them yet, and for the tests).
#include <cstdio>
#include <string>
#include <vector>

#include "cli_args.h"
#include "cli_exit.h"
#include "cli_live.h"
#include "error.h"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  const char* usage =
      "usage: starcal-live live --listen URL (--preset NAME | --scenario FILE) [...]\n"
      "       starcal-live replay FILE [--json FILE]\n";
  if (args.empty()) {
    std::fputs(usage, stderr);
    return 2;
  }
  const std::string cmd = args[0];
  args.erase(args.begin());
  return starcal::cli::runMapped("starcal-live", usage, [&]() -> int {
    if (cmd == "live") return starcal::cli::runLiveCommand(args);
    if (cmd == "replay") return starcal::cli::runReplayCommand(args);
    throw starcal::cli::UsageError("unknown command \"" + cmd + "\"");
  });
}
