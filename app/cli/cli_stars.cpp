// SPDX-License-Identifier: GPL-3.0-or-later
// starcal-cli stars: the catalogue stars the sensor sees during each dwell of a plan, and whether
// the catalogue can feed the field at all.
#include <cstdio>

#include <nlohmann/json.hpp>

#include "cli_args.h"
#include "cli_commands.h"
#include "cli_options.h"
#include "cli_scenario.h"
#include "json_util.h"
#include "scenario.h"
#include "sky/pointing.h"
#include "units.h"

namespace starcal::cli {

int cmdStars(const std::vector<std::string>& args) {
  const Args a = argsFor(starsCommand(), args);
  const Scenario sc = loadScenarioArgs(a);
  const std::vector<sky::DwellStars> dwells = sky::starsPerDwell(sc);
  const sky::StarAvailability av = sky::assessStarAvailability(sc);
  nlohmann::json jd = nlohmann::json::array();
  std::printf("stars per dwell of %s (field %.1f x %.1f deg, boresight m-z)\n", sc.name.c_str(),
              sc.star.fieldX / units::kDeg, sc.star.fieldY / units::kDeg);
  for (const auto& d : dwells) {
    std::printf("segment %d, %.0f-%.0f s: %zu star(s)\n", d.segment + 1, d.start, d.end, d.stars.size());
    nlohmann::json js = nlohmann::json::array();
    for (const auto& s : d.stars) {
      std::printf("  %-10s %-12s V %5.2f  %6.3f deg off boresight  in view %3.0f %%\n", s.id.c_str(), s.name.c_str(),
                  s.vmag, s.offset / units::kDeg, 100 * s.visibleFraction);
      js.push_back({{"id", s.id},
                    {"name", s.name},
                    {"vmag", s.vmag},
                    {"offset_deg", s.offset / units::kDeg},
                    {"visible_fraction", s.visibleFraction}});
    }
    jd.push_back({{"segment", d.segment}, {"start_s", d.start}, {"end_s", d.end}, {"stars", js}});
  }
  if (av.catalogMode || !dwells.empty()) {
    std::printf("%s\n", av.message.c_str());
    if (!av.suggestion.empty()) std::printf("suggestion: %s\n", av.suggestion.c_str());
  }
  if (a.has("--json")) {
    nlohmann::json j = {{"schema_version", 1},
                        {"scenario", sc.name},
                        {"dwells", jd},
                        {"availability",
                         {{"ok", av.ok},
                          {"few", av.few},
                          {"expected_in_field", av.expectedInField},
                          {"catalog_stars", av.catalogStars},
                          {"per_square_degree", av.perSquareDegree},
                          {"empty_dwells", av.emptyDwells},
                          {"message", av.message},
                          {"suggestion", av.suggestion}}}};
    jsonu::writeFileAtomic(a.get("--json"), j.dump(2) + "\n");
  }
  return 0;
}

}  // namespace starcal::cli
