// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file cli_sky.h
/// `starcal-cli sky`: observed star places, Sun and Moon, and the stars in a sensor's field,
/// from the command line. The computing is in core/sky; this file only parses options and prints.
#include <ostream>
#include <string>
#include <vector>

namespace starcal::cli {

/// Runs `starcal-cli sky`. args are the words after "sky" (a leading "sky" is skipped too).
/// Its options (angles in deg, as typed by a person) are declared in cli_sky_options.h, with
/// the scenario's ranges; `--help` prints them (to out, exit 0).
/// Exit codes: 0 ok, 1 internal error, 2 usage error, 3 bad input (file, value, unknown star).
/// Errors go to err, results to out.
int runSkyCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err,
                  const std::string& defaultCatalogPath);

/// The bundled catalogue: sky::resolveCatalogPath("bundled") (an installed tree's own copy, then
/// this source tree), else <source dir>/resources/catalog/bsc5.csv (STARCAL_SKY_DEFAULT_CATALOG of
/// app/sky.cmake), else "resources/catalog/bsc5.csv".
std::string defaultSkyCatalogPath();

}  // namespace starcal::cli
