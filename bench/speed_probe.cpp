// SPDX-License-Identifier: GPL-3.0-or-later
// Speed probe for bench/speed_ratio.sh: "speed_probe run N" runs the 1000 s paper-group1 simulation N
// times, "speed_probe predict N" the observability prediction of the paper plan N times. It uses
// only runSimulation and analyzeObservability with their default options, which older checkouts
// have too, so the same source builds against the code of any commit and the two are timed alike.
#include <cstdlib>
#include <string>

#include "observability.h"
// Builds against the core of any commit: session.h until issue 24, pipeline/simulation_run.h after.
#if __has_include("pipeline/simulation_run.h")
#include "pipeline/simulation_run.h"
#else
#include "session.h"
#endif

int main(int argc, char** argv) {
  if (argc != 3) return 2;
  const std::string what = argv[1];
  const int n = std::atoi(argv[2]);
  const starcal::Scenario g1 = starcal::Scenario::preset("paper-group1");
  double sink = 0.0;  // keeps the results alive
  for (int i = 0; i < n; ++i) {
    if (what == "run")
      sink += starcal::runSimulation(g1, 1).finalEst[0];
    else if (what == "predict")
      sink += starcal::analyzeObservability(g1).finalSigma[0];
    else
      return 2;
  }
  return sink == 12345.0 ? 3 : 0;
}
