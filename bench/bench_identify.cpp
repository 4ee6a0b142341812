// SPDX-License-Identifier: GPL-3.0-or-later
// Lost-in-space identification speed (issue 11 target: <= 50 ms per frame): 10x10 deg field,
// bundled catalogue, 1" noise, 2 false spots per frame, random attitudes above 17.5 deg elevation
// (the whole field above 10 deg). Reports the index build time and the per-frame time of lost in
// space and of tracking (thread CPU time: the machine is shared). Exits 1 when the p99 of lost in
// space exceeds 50 ms. Run: ctest -L bench -V -R bench_identify, or directly.
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "sky/catalog_source.h"
#include "sky/visibility.h"
#include "stars/star_identifier.h"

using namespace starcal;
using namespace starcal::live;

namespace {
double cpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}
constexpr double kAs = 4.84813681109536e-6, kD = 0.017453292519943295;
double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}
}  // namespace

int main() {
  Scenario sc = Scenario::preset("sky-wide");
  sc.star.fieldX = sc.star.fieldY = 10.0 * kD;
  StarIdentifier id(sc);
  sky::CatalogStarSource src(sky::sharedCatalog(sc.star.catalog), sky::catalogSourceConfig(sc));
  double t0 = cpuMs();
  const std::size_t pairs = id.indexPairs();
  const double buildMs = cpuMs() - t0;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> uaz(0, 360), uel(17.5, 90), uroll(0, 360),
      uf(-std::tan(5 * kD), std::tan(5 * kD)), um(3, 7);
  std::normal_distribution<double> g;
  std::vector<double> lis, trk;
  int solved = 0, frames = 0;
  while (frames < 500) {
    const Mat3 C = sky::boresightAttitude(uaz(rng) * kD, uel(rng) * kD, uroll(rng) * kD);
    std::vector<Spot> spots;
    for (const auto& f : src.starsInField(0.0, C)) {
      const Vec3 e1 = f.r_s.cross(Vec3::UnitX()).normalized(), e2 = f.r_s.cross(e1);
      spots.push_back({(f.r_s + kAs * (g(rng) * e1 + g(rng) * e2)).normalized(), kAs, f.star->vmag + 0.2 * g(rng), 0});
    }
    if (spots.size() < 3) continue;
    for (int k = 0; k < 2; ++k) spots.push_back({Vec3(uf(rng), uf(rng), 1.0).normalized(), kAs, um(rng), 0});
    std::shuffle(spots.begin(), spots.end(), rng);
    ++frames;
    t0 = cpuMs();
    const auto r = id.lostInSpace(FrameTime{0.0, std::nullopt}, spots);
    lis.push_back(cpuMs() - t0);
    solved += r.solved;
    AttitudePrior p;
    p.C_n_s = C;
    p.P_delta = Mat3::Identity() * (30 * kAs) * (30 * kAs);
    t0 = cpuMs();
    id.identify(FrameTime{0.0, std::nullopt}, spots, &p);
    trk.push_back(cpuMs() - t0);
  }
  std::printf("index: %zu pairs (field diagonal 14.1 deg), built in %.1f ms\n", pairs, buildMs);
  std::printf(
      "lost in space, %d frames (%d solved): mean %.2f ms, p50 %.2f, p99 %.2f, max %.2f ms per frame\n", frames, solved,
      [&] {
        double s = 0;
        for (double x : lis) s += x;
        return s / lis.size();
      }(),
      quantile(lis, 0.5), quantile(lis, 0.99), *std::max_element(lis.begin(), lis.end()));
  std::printf("tracking: p50 %.2f, p99 %.2f, max %.2f ms per frame\n", quantile(trk, 0.5), quantile(trk, 0.99),
              *std::max_element(trk.begin(), trk.end()));
  const bool ok = quantile(lis, 0.99) <= 50.0;
  std::printf("%s: lost in space p99 %.2f ms (target <= 50 ms)\n", ok ? "PASS" : "FAIL", quantile(lis, 0.99));
  return ok ? 0 : 1;
}
