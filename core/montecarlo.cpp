// SPDX-License-Identifier: GPL-3.0-or-later
#include "montecarlo.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <thread>

#include <nlohmann/json.hpp>

#include "pipeline/simulation_run.h"
#include "random.h"
#include "units.h"

namespace starcal {

using nlohmann::json;

namespace {
StateStats stats(const std::vector<double>& e, const std::vector<double>& s) {
  StateStats st;
  const double n = static_cast<double>(e.size());
  if (e.empty()) return st;
  double m = 0, ms = 0, ss = 0, nees = 0, in3 = 0;
  for (std::size_t i = 0; i < e.size(); ++i) {
    m += e[i];
    ms += e[i] * e[i];
    ss += s[i];
    if (s[i] > 0) {
      nees += (e[i] / s[i]) * (e[i] / s[i]);
      in3 += std::abs(e[i]) <= 3.0 * s[i];
    }
  }
  st.mean = m / n;
  st.rms = std::sqrt(ms / n);
  double var = 0;
  for (double x : e) var += (x - st.mean) * (x - st.mean);
  st.std = e.size() > 1 ? std::sqrt(var / (n - 1)) : 0.0;
  st.meanSigma = ss / n;
  st.nees = nees / n;
  st.within3Sigma = in3 / n;
  return st;
}
}  // namespace

MonteCarloResult runMonteCarlo(const Scenario& sc, const MonteCarloOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  MonteCarloResult r;
  r.scenario = sc.name;
  r.runs = opt.runs;
  r.threads = std::max(1, opt.threads);
  r.seed = opt.seed;
  std::vector<Eigen::VectorXd> err(opt.runs), sig(opt.runs);
  std::vector<StateLayout> layouts(opt.runs);
  std::vector<Vec3> lsqErr(opt.runs);
  std::vector<char> done(opt.runs, 0);
  std::atomic<int> next{0}, finished{0};
  std::mutex progressMutex;
  RunOptions ro;
  ro.historyInterval = 0;
  ro.keepInnovations = false;
  ro.cancel = opt.cancel;
  auto worker = [&]() {
    for (;;) {
      const int i = next.fetch_add(1);
      if (i >= opt.runs) return;
      if (opt.cancel && opt.cancel->load()) return;
      const std::uint64_t seed = Rng::deriveSeed(opt.seed, static_cast<std::uint64_t>(i));
      Scenario sci = sc;
      if (opt.randomHeading) {
        Rng h(Rng::deriveSeed(seed, 99));
        sci.plan.initialAttitude.yaw = h.uniform(-units::kPi, units::kPi);
      }
      const RunResult rr = runSimulation(sci, seed, ro);
      if (rr.cancelled) return;
      err[i] = rr.finalEst - rr.finalTruth;
      sig[i] = rr.finalSigma;
      layouts[i] = rr.layout;
      if (rr.lsq) lsqErr[i] = rr.lsq->alpha - rr.finalTruth.segment<3>(kAlpha);
      done[i] = 1;
      const int f = finished.fetch_add(1) + 1;
      if (opt.progress) {
        std::lock_guard<std::mutex> lock(progressMutex);
        opt.progress(f, opt.runs);
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < r.threads; ++t) pool.emplace_back(worker);
  for (auto& th : pool) th.join();
  for (int i = 0; i < opt.runs; ++i) {
    if (!done[i]) {
      r.cancelled = true;
      continue;
    }
    r.errors.push_back(err[i]);
    r.sigmas.push_back(sig[i]);
  }
  r.runs = static_cast<int>(r.errors.size());
  for (int i = 0; i < opt.runs; ++i)
    if (done[i]) {
      r.layout = layouts[i];
      break;
    }
  r.states.assign(static_cast<std::size_t>(r.layout.size()), StateStats{});
  for (int k = 0; k < r.layout.size(); ++k) {
    std::vector<double> e, s;
    for (std::size_t i = 0; i < r.errors.size(); ++i) {
      e.push_back(r.errors[i][k]);
      s.push_back(r.sigmas[i][k]);
    }
    r.states[static_cast<std::size_t>(k)] = stats(e, s);
  }
  if (sc.lsqBaseline) {
    std::array<StateStats, 3> l;
    for (int k = 0; k < 3; ++k) {
      std::vector<double> e, s;
      for (int i = 0; i < opt.runs; ++i)
        if (done[i]) {
          e.push_back(lsqErr[i][k]);
          s.push_back(0.0);
        }
      l[k] = stats(e, s);
    }
    r.lsq = l;
  }
  r.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

json monteCarloJson(const MonteCarloResult& r) {
  json st = json::object();
  const StateLayout& L = r.layout;
  for (int i = 0; i < L.size(); ++i) {
    const double k = L.scale(i);
    const StateStats& s = r.states[static_cast<std::size_t>(i)];
    st[std::string(L.name(i))] = {{"mean", s.mean * k},
                                       {"std", s.std * k},
                                       {"rms", s.rms * k},
                                       {"mean_sigma", s.meanSigma * k},
                                       {"nees", s.nees},
                                       {"within_3sigma", s.within3Sigma},
                                       {"unit", std::string(L.unit(i))}};
  }
  json j = {{"schema_version", 1}, {"scenario", r.scenario},   {"runs", r.runs}, {"threads", r.threads},
            {"seed", r.seed},      {"cancelled", r.cancelled}, {"states", st},   {"wall_s", r.wallSeconds}};
  if (r.lsq) {
    json l = json::object();
    const char* names[3] = {"alpha_x", "alpha_y", "alpha_z"};
    for (int i = 0; i < 3; ++i) {
      const double k = 1.0 / units::kArcsec;
      l[names[i]] = {{"mean", (*r.lsq)[i].mean * k},
                     {"std", (*r.lsq)[i].std * k},
                     {"rms", (*r.lsq)[i].rms * k},
                     {"unit", "arcsec"}};
    }
    j["lsq"] = l;
  } else {
    j["lsq"] = nullptr;
  }
  return j;
}

std::string monteCarloTable(const MonteCarloResult& r) {
  // Columns as in Table 2: alpha (arcsec), eps (deg/h), nabla (ug); then phi (arcsec) as an extra.
  // The states beyond the paper's 15 (the whole IMU model) follow in tables of 12 columns.
  const StateLayout& L = r.layout;
  std::vector<std::vector<int>> tables = {{kAlpha, kAlpha + 1, kAlpha + 2, kEps, kEps + 1, kEps + 2, kNabla,
                                           kNabla + 1, kNabla + 2, kPhi, kPhi + 1, kPhi + 2}};
  for (int i = kNumStates; i < L.size(); ++i) {
    if ((i - kNumStates) % 12 == 0) tables.emplace_back();
    tables.back().push_back(i);
  }
  std::string out;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s: %d runs (seed %llu)\n", r.scenario.c_str(), r.runs,
                static_cast<unsigned long long>(r.seed));
  out += buf;
  if (r.states.size() < static_cast<std::size_t>(L.size())) return out;
  for (const std::vector<int>& order : tables) {
    std::snprintf(buf, sizeof buf, "%-13s", "");
    out += buf;
    for (int i : order) {
      std::snprintf(buf, sizeof buf, " %11s", std::string(L.name(i)).c_str());
      out += buf;
    }
    out += "\n";
    std::snprintf(buf, sizeof buf, "%-13s", "unit");
    out += buf;
    for (int i : order) {
      std::snprintf(buf, sizeof buf, " %11s", std::string(L.unit(i)).c_str());
      out += buf;
    }
    out += "\n";
    auto row = [&](const char* name, auto get) {
      std::snprintf(buf, sizeof buf, "%-13s", name);
      out += buf;
      for (int i : order) {
        std::snprintf(buf, sizeof buf, " %11.4g", get(static_cast<std::size_t>(i)));
        out += buf;
      }
      out += "\n";
    };
    row("mean", [&](std::size_t i) { return r.states[i].mean * L.scale(static_cast<int>(i)); });
    row("std", [&](std::size_t i) { return r.states[i].std * L.scale(static_cast<int>(i)); });
    row("filter sigma", [&](std::size_t i) { return r.states[i].meanSigma * L.scale(static_cast<int>(i)); });
    row("NEES", [&](std::size_t i) { return r.states[i].nees; });
    row("in 3 sigma", [&](std::size_t i) { return r.states[i].within3Sigma; });
  }
  if (r.lsq) {
    std::snprintf(buf, sizeof buf, "least squares (alpha only, arcsec): mean %.3g %.3g %.3g, std %.3g %.3g %.3g\n",
                  (*r.lsq)[0].mean / units::kArcsec, (*r.lsq)[1].mean / units::kArcsec,
                  (*r.lsq)[2].mean / units::kArcsec, (*r.lsq)[0].std / units::kArcsec, (*r.lsq)[1].std / units::kArcsec,
                  (*r.lsq)[2].std / units::kArcsec);
    out += buf;
  }
  return out;
}

}  // namespace starcal
