// SPDX-License-Identifier: GPL-3.0-or-later
// Temporary: commands not yet built report that plainly (exit 2).
#include "cli_args.h"
#include "cli_commands.h"

namespace starcal::cli {
int cmdSky(const std::vector<std::string>&) { throw UsageError("sky: not built yet"); }
}  // namespace starcal::cli
