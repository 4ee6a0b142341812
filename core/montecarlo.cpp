// SPDX-License-Identifier: GPL-3.0-or-later
#include "montecarlo.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <thread>

#include <nlohmann/json.hpp>

#include "error.h"
#include "json_util.h"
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
  if (opt.shardCount < 1 || opt.shard < 1 || opt.shard > opt.shardCount)
    throw InputError("--shard: expected K/N with 1 <= K <= N");
  MonteCarloResult r;
  r.scenario = sc.name;
  r.totalRuns = opt.runs;
  r.shard = opt.shard;
  r.shardCount = opt.shardCount;
  r.threads = std::max(1, opt.threads);
  r.seed = opt.seed;
  // This shard's runs: every shardCount-th from shard - 1, each with its seed of the whole run.
  std::vector<int> mine;
  for (int i = opt.shard - 1; i < opt.runs; i += opt.shardCount) mine.push_back(i);
  const int n = static_cast<int>(mine.size());
  std::vector<StateVec> err(n), sig(n);
  std::vector<Vec3> lsqErr(n, Vec3::Zero());
  std::vector<char> done(n, 0);
  std::atomic<int> next{0}, finished{0};
  std::mutex progressMutex;
  RunOptions ro;
  ro.historyInterval = 0;
  ro.keepInnovations = false;
  ro.cancel = opt.cancel;
  auto worker = [&]() {
    for (;;) {
      const int j = next.fetch_add(1);
      if (j >= n) return;
      if (opt.cancel && opt.cancel->load()) return;
      const std::uint64_t seed = Rng::deriveSeed(opt.seed, static_cast<std::uint64_t>(mine[j]));
      Scenario sci = sc;
      if (opt.randomHeading) {
        Rng h(Rng::deriveSeed(seed, 99));
        sci.plan.initialAttitude.yaw = h.uniform(-units::kPi, units::kPi);
      }
      const RunResult rr = runSimulation(sci, seed, ro);
      if (rr.cancelled) return;
      err[j] = rr.finalEst - rr.finalTruth;
      sig[j] = rr.finalSigma;
      if (rr.lsq) lsqErr[j] = rr.lsq->alpha - rr.finalTruth.segment<3>(kAlpha);
      done[j] = 1;
      const int f = finished.fetch_add(1) + 1;
      if (opt.progress) {
        std::lock_guard<std::mutex> lock(progressMutex);
        opt.progress(f, n);
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < r.threads; ++t) pool.emplace_back(worker);
  for (auto& th : pool) th.join();
  for (int j = 0; j < n; ++j) {
    if (!done[j]) {
      r.cancelled = true;
      continue;
    }
    r.runIndex.push_back(mine[j]);
    r.errors.push_back(err[j]);
    r.sigmas.push_back(sig[j]);
    if (sc.lsqBaseline) r.lsqErrors.push_back(lsqErr[j]);
  }
  computeMonteCarloStats(r, sc.lsqBaseline);
  r.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

void computeMonteCarloStats(MonteCarloResult& r, bool lsq) {
  r.runs = static_cast<int>(r.errors.size());
  for (int k = 0; k < kNumStates; ++k) {
    std::vector<double> e, s;
    for (std::size_t i = 0; i < r.errors.size(); ++i) {
      e.push_back(r.errors[i][k]);
      s.push_back(r.sigmas[i][k]);
    }
    r.states[k] = stats(e, s);
  }
  r.lsq.reset();
  if (lsq) {
    std::array<StateStats, 3> l;
    for (int k = 0; k < 3; ++k) {
      std::vector<double> e, s;
      for (const Vec3& v : r.lsqErrors) {
        e.push_back(v[k]);
        s.push_back(0.0);
      }
      l[k] = stats(e, s);
    }
    r.lsq = l;
  }
}

MonteCarloResult mergeMonteCarlo(const std::vector<MonteCarloResult>& shards, const std::vector<std::string>& names) {
  if (shards.empty()) throw InputError("montecarlo merge: no shard given");
  const MonteCarloResult& a = shards.front();
  auto name = [&](std::size_t i) { return i < names.size() ? names[i] : "shard " + std::to_string(i + 1); };
  std::vector<int> seen(static_cast<std::size_t>(a.shardCount) + 1, -1);
  for (std::size_t i = 0; i < shards.size(); ++i) {
    const MonteCarloResult& s = shards[i];
    if (s.scenario != a.scenario || s.seed != a.seed || s.totalRuns != a.totalRuns || s.shardCount != a.shardCount ||
        s.lsq.has_value() != a.lsq.has_value())
      throw InputError(name(i) + ": not a shard of the same Monte Carlo as " + name(0) +
                       " (scenario, seed, runs, shard count and baseline must agree)");
    if (s.cancelled) throw InputError(name(i) + ": this shard was cancelled; run it again");
    if (s.shard < 1 || s.shard > a.shardCount) throw InputError(name(i) + ": shard number out of range");
    if (seen[static_cast<std::size_t>(s.shard)] >= 0)
      throw InputError(name(i) + ": shard " + std::to_string(s.shard) + " given twice (also " +
                       name(static_cast<std::size_t>(seen[static_cast<std::size_t>(s.shard)])) + ")");
    seen[static_cast<std::size_t>(s.shard)] = static_cast<int>(i);
  }
  for (int k = 1; k <= a.shardCount; ++k)
    if (seen[static_cast<std::size_t>(k)] < 0)
      throw InputError("montecarlo merge: shard " + std::to_string(k) + " of " + std::to_string(a.shardCount) +
                       " is missing");
  struct Row {
    int run;
    const MonteCarloResult* s;
    std::size_t i;
  };
  std::vector<Row> rows;
  for (const MonteCarloResult& s : shards)
    for (std::size_t i = 0; i < s.errors.size(); ++i) rows.push_back({s.runIndex[i], &s, i});
  std::sort(rows.begin(), rows.end(), [](const Row& x, const Row& y) { return x.run < y.run; });
  MonteCarloResult m;
  m.scenario = a.scenario;
  m.seed = a.seed;
  m.totalRuns = a.totalRuns;
  m.threads = 0;
  for (const MonteCarloResult& s : shards) {
    m.threads = std::max(m.threads, s.threads);
    m.wallSeconds += s.wallSeconds;
  }
  for (const Row& r : rows) {
    if (!m.runIndex.empty() && m.runIndex.back() == r.run)
      throw InputError("montecarlo merge: run " + std::to_string(r.run) + " appears in two shards");
    m.runIndex.push_back(r.run);
    m.errors.push_back(r.s->errors[r.i]);
    m.sigmas.push_back(r.s->sigmas[r.i]);
    if (a.lsq) m.lsqErrors.push_back(r.s->lsqErrors[r.i]);
  }
  if (static_cast<int>(m.errors.size()) != a.totalRuns)
    throw InputError("montecarlo merge: the shards hold " + std::to_string(m.errors.size()) + " runs, not the " +
                     std::to_string(a.totalRuns) + " of the Monte Carlo");
  computeMonteCarloStats(m, a.lsq.has_value());
  return m;
}

json monteCarloJson(const MonteCarloResult& r) {
  json st = json::object();
  for (int i = 0; i < kNumStates; ++i) {
    const double k = stateScale(i);
    const StateStats& s = r.states[i];
    st[std::string(kStateNames[i])] = {{"mean", s.mean * k},
                                       {"std", s.std * k},
                                       {"rms", s.rms * k},
                                       {"mean_sigma", s.meanSigma * k},
                                       {"nees", s.nees},
                                       {"within_3sigma", s.within3Sigma},
                                       {"unit", std::string(stateUnit(i))}};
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

json monteCarloShardJson(const MonteCarloResult& r) {
  json j = monteCarloJson(r);
  j["shard"] = {{"index", r.shard}, {"count", r.shardCount}, {"total_runs", r.totalRuns}};
  json rows = json::array();
  auto arr = [](const auto& v) {
    json a = json::array();
    for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
    return a;
  };
  for (std::size_t i = 0; i < r.errors.size(); ++i)
    rows.push_back({{"run", r.runIndex[i]},
                    {"error", arr(r.errors[i])},
                    {"sigma", arr(r.sigmas[i])},
                    {"lsq_error", r.lsq ? arr(r.lsqErrors[i]) : json(nullptr)}});
  j["run_results"] = rows;
  return j;
}

MonteCarloResult monteCarloFromShardJson(const json& j, const std::string& where) {
  jsonu::object(j, where);
  if (!j.contains("shard") || !j["shard"].is_object() || !j.contains("run_results") || !j["run_results"].is_array())
    throw InputError(where +
                     ": not a Monte Carlo shard (run `starcal-cli montecarlo --shard K/N --json FILE`): "
                     "\"shard\" and \"run_results\" are missing");
  auto integer = [&](const json& o, const char* k, const std::string& at) {
    if (!o.contains(k) || !o[k].is_number_integer()) throw InputError(at + "." + k + ": expected an integer");
    return o[k].get<long long>();
  };
  MonteCarloResult r;
  r.scenario = j.value("scenario", std::string());
  if (!j.contains("seed") || !j["seed"].is_number_unsigned()) throw InputError(where + ".seed: expected an integer");
  r.seed = j["seed"].get<std::uint64_t>();
  r.threads = static_cast<int>(integer(j, "threads", where));
  r.cancelled = j.value("cancelled", false);
  r.wallSeconds = j.value("wall_s", 0.0);
  const json& sh = j["shard"];
  r.shard = static_cast<int>(integer(sh, "index", where + ".shard"));
  r.shardCount = static_cast<int>(integer(sh, "count", where + ".shard"));
  r.totalRuns = static_cast<int>(integer(sh, "total_runs", where + ".shard"));
  if (r.shardCount < 1 || r.totalRuns < 0) throw InputError(where + ".shard: expected count >= 1, total_runs >= 0");
  const bool lsq = !j["lsq"].is_null();
  const json& rows = j["run_results"];
  auto vec = [&](const json& a, int n, const std::string& at) {
    if (!a.is_array() || static_cast<int>(a.size()) != n)
      throw InputError(at + ": expected " + std::to_string(n) + " numbers");
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) {
      if (!a[static_cast<std::size_t>(i)].is_number()) throw InputError(at + ": expected numbers");
      v[i] = a[static_cast<std::size_t>(i)].get<double>();
    }
    return v;
  };
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string at = where + ".run_results[" + std::to_string(i) + "]";
    const json& row = rows[i];
    jsonu::object(row, at);
    const int run = static_cast<int>(integer(row, "run", at));
    if (run < 0 || run >= r.totalRuns || run % r.shardCount != r.shard - 1)
      throw InputError(at + ".run: " + std::to_string(run) + " is not a run of shard " + std::to_string(r.shard) + "/" +
                       std::to_string(r.shardCount));
    if (!r.runIndex.empty() && run <= r.runIndex.back()) throw InputError(at + ".run: expected increasing run numbers");
    r.runIndex.push_back(run);
    r.errors.push_back(StateVec(vec(row.value("error", json()), kNumStates, at + ".error")));
    r.sigmas.push_back(StateVec(vec(row.value("sigma", json()), kNumStates, at + ".sigma")));
    if (lsq) r.lsqErrors.push_back(Vec3(vec(row.value("lsq_error", json()), 3, at + ".lsq_error")));
  }
  computeMonteCarloStats(r, lsq);
  return r;
}

std::string monteCarloTable(const MonteCarloResult& r) {
  // Columns as in Table 2: alpha (arcsec), eps (deg/h), nabla (ug); then phi (arcsec) as an extra.
  const int order[] = {kAlpha, kAlpha + 1, kAlpha + 2, kEps, kEps + 1, kEps + 2,
                       kNabla, kNabla + 1, kNabla + 2, kPhi, kPhi + 1, kPhi + 2};
  std::string out;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s: %d runs (seed %llu)\n", r.scenario.c_str(), r.runs,
                static_cast<unsigned long long>(r.seed));
  out += buf;
  std::snprintf(buf, sizeof buf, "%-13s", "");
  out += buf;
  for (int i : order) {
    std::snprintf(buf, sizeof buf, " %11s", std::string(kStateNames[i]).c_str());
    out += buf;
  }
  out += "\n";
  std::snprintf(buf, sizeof buf, "%-13s", "unit");
  out += buf;
  for (int i : order) {
    std::snprintf(buf, sizeof buf, " %11s", std::string(stateUnit(i)).c_str());
    out += buf;
  }
  out += "\n";
  auto row = [&](const char* name, auto get) {
    std::snprintf(buf, sizeof buf, "%-13s", name);
    out += buf;
    for (int i : order) {
      std::snprintf(buf, sizeof buf, " %11.4g", get(i));
      out += buf;
    }
    out += "\n";
  };
  row("mean", [&](int i) { return r.states[i].mean * stateScale(i); });
  row("std", [&](int i) { return r.states[i].std * stateScale(i); });
  row("filter sigma", [&](int i) { return r.states[i].meanSigma * stateScale(i); });
  row("NEES", [&](int i) { return r.states[i].nees; });
  row("in 3 sigma", [&](int i) { return r.states[i].within3Sigma; });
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
