// SPDX-License-Identifier: GPL-3.0-or-later
#include "design.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <set>

#include <nlohmann/json.hpp>

#include "error.h"
#include "simulator.h"
#include "sky/pointing.h"
#include "units.h"

namespace starcal {

using nlohmann::json;
using units::kDeg;

namespace {

constexpr int kSearchSeeds = 4;  // star sequences per candidate in the search (synthetic stars)
constexpr int kFinalSeeds = 8;   // and for the final prediction

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}
std::string stateName(const StateLayout& L, int i) { return std::string(L.name(i)); }
std::string display(const StateLayout& L, int i, double si) {
  return fmt("%.3g", si * L.scale(i)) + " " + std::string(L.unit(i));
}

Vec3 axisVector(const std::string& a) {
  if (a == "x") return Vec3::UnitX();
  if (a == "y") return Vec3::UnitY();
  return Vec3::UnitZ();
}

/// One stage of a candidate plan: a turn (axis < 0: none) and the dwell after it.
struct Stage {
  int axis = -1;
  double angle = 0.0;  // rad, signed
  double dwell = 0.0;  // s
};

Segment holdSeg(double d, const std::string& label) {
  Segment s;
  s.type = SegmentType::Hold;
  s.duration = d;
  s.label = label;
  return s;
}

/// The plan of a stage list, starting at C0 (body axes of the table = the IMU's m axes).
Plan buildPlan(const Euler& initial, const std::vector<Stage>& stages, const TableLimits& tb) {
  Plan p;
  p.initialAttitude = initial;
  Mat3 C = eulerToDcm(initial);
  for (std::size_t k = 0; k < stages.size(); ++k) {
    const Stage& st = stages[k];
    if (st.axis >= 0 && st.angle != 0.0) {
      const std::string& an = tb.axes[static_cast<std::size_t>(st.axis)];
      const std::string label = "turn " + an + " " + fmt("%+.0f", st.angle / kDeg) + " deg";
      Segment s;
      if (!tb.maxAccel) {
        s.type = SegmentType::Rotate;
        s.axisName = an;
        s.axis = axisVector(an);
        s.rate = st.angle > 0 ? tb.maxRate : -tb.maxRate;
        s.angle = st.angle;
      } else {
        // Trapezoidal profile: rotate_to the attitude one body-axis turn away (the turn is
        // about that axis, the shortest way for |angle| <= 180 deg).
        C = C * axisAngle(axisVector(an), st.angle);
        s.type = SegmentType::RotateTo;
        s.target = dcmToEuler(C);
        s.maxRate = tb.maxRate;
        s.maxAccel = tb.maxAccel;
      }
      if (!tb.maxAccel) C = C * axisAngle(axisVector(an), st.angle);
      s.label = label;
      p.segments.push_back(s);
    }
    if (st.dwell > 0) p.segments.push_back(holdSeg(st.dwell, k == 0 ? "initial dwell" : "dwell"));
  }
  return p;
}

double turnTime(double angle, const TableLimits& tb) {
  const double th = std::abs(angle);
  if (!tb.maxAccel) return th / tb.maxRate;
  const double w = tb.maxRate, a = *tb.maxAccel;
  return th >= w * w / a ? th / w + w / a : 2.0 * std::sqrt(th / a);
}

double planDuration(const std::vector<Stage>& st, const TableLimits& tb) {
  double d = 0;
  for (const Stage& s : st) d += s.dwell + (s.axis >= 0 ? turnTime(s.angle, tb) : 0.0);
  return d;
}

/// Lowest boresight elevation (m-frame z, the nominal sensor axis) over the dwells, rad.
double boresightElevation(const Euler& initial, const std::vector<Stage>& st, const TableLimits& tb) {
  Mat3 C = eulerToDcm(initial);
  double lo = 10.0;
  for (const Stage& s : st) {
    if (s.axis >= 0) C = C * axisAngle(axisVector(tb.axes[static_cast<std::size_t>(s.axis)]), s.angle);
    lo = std::min(lo, std::asin(std::clamp((C * Vec3::UnitZ()).z(), -1.0, 1.0)));
  }
  return lo;
}

int turnCount(const std::vector<Stage>& st) {
  int n = 0;
  for (const Stage& s : st) n += s.axis >= 0;
  return n;
}

/// max_i sigma_i / target_i over the targeted states (sigma over layout L, targets by global id).
double worstRatio(const Eigen::VectorXd& sigma, const GlobalStateVec& target, const StateLayout& L,
                  int* worst = nullptr) {
  double w = 0.0;
  for (int i = 0; i < L.size(); ++i) {
    const double t = target[L.id(i)];
    if (t <= 0) continue;
    const double r = sigma[i] / t;
    if (r > w) {
      w = r;
      if (worst) *worst = i;
    }
  }
  return w;
}

/// The prediction of a candidate plan. Synthetic stars are random: a plan tuned to one draw
/// of the star sequence is lucky, not good (the Monte Carlo runs each draw their own). So a
/// candidate is predicted for `seeds` star sequences and its sigma is the RMS over them, which
/// is what the spread of the errors over runs follows. A catalogue's sky is one sequence.
struct Evaluator {
  Scenario sc;
  int seeds = 1;
  int count = 0;
  ObservabilityReport operator()(const Plan& p, bool details = false, int nSeeds = 0) {
    Scenario s = sc;
    s.plan = p;
    ObservabilityOptions o;
    o.historyInterval = 0.0;
    o.runChecks = false;
    o.segmentDetails = details;
    const int n = nSeeds > 0 ? nSeeds : seeds;
    ObservabilityReport first;
    Eigen::VectorXd var;
    std::vector<Eigen::VectorXd> segVar;
    for (int k = 0; k < n; ++k) {
      s.seed = sc.seed + static_cast<std::uint64_t>(k);
      ObservabilityReport r = analyzeObservability(s, o);
      ++count;
      if (var.size() == 0) var = Eigen::VectorXd::Zero(r.finalSigma.size());
      var += r.finalSigma.cwiseProduct(r.finalSigma);
      if (segVar.empty()) segVar.assign(r.segments.size(), Eigen::VectorXd::Zero(r.finalSigma.size()));
      for (std::size_t i = 0; i < r.segments.size() && i < segVar.size(); ++i)
        segVar[i] += r.segments[i].sigma.cwiseProduct(r.segments[i].sigma);
      if (k == 0) first = std::move(r);
    }
    first.finalSigma = (var / n).cwiseSqrt();
    for (std::size_t i = 0; i < first.segments.size() && i < segVar.size(); ++i)
      first.segments[i].sigma = (segVar[i] / n).cwiseSqrt();
    return first;
  }
};

}  // namespace

TableLimits defaultTable(TableKind kind) {
  TableLimits t;
  t.kind = kind;
  t.maxDuration = 1000.0;
  switch (kind) {
    case TableKind::TwoAxis:
      t.axes = {"z", "y"};
      t.maxRate = 15.0 * kDeg;
      t.maxTurns = 12;
      t.angles = {45.0 * kDeg, 90.0 * kDeg, 135.0 * kDeg, 180.0 * kDeg};
      break;
    case TableKind::ThreeAxis:
      t.axes = {"x", "y", "z"};
      t.maxRate = 15.0 * kDeg;
      t.maxTurns = 12;
      t.angles = {45.0 * kDeg, 90.0 * kDeg, 135.0 * kDeg, 180.0 * kDeg};
      break;
    case TableKind::Manual:
      // What a person turns by hand: a few quarter and half turns, slowly, each followed by a long
      // settle before the data count.
      t.axes = {"z", "y"};
      t.maxRate = 5.0 * kDeg;
      t.settle = 60.0;
      t.maxTurns = 4;
      t.angles = {45.0 * kDeg, 90.0 * kDeg, 180.0 * kDeg};
      break;
  }
  return t;
}

TableKind parseTableKind(const std::string& s, const std::string& field) {
  if (s == "two-axis") return TableKind::TwoAxis;
  if (s == "three-axis") return TableKind::ThreeAxis;
  if (s == "manual") return TableKind::Manual;
  throw InputError(field + ": expected two-axis, three-axis or manual, got \"" + s + "\"");
}

const char* tableKindName(TableKind k) {
  return k == TableKind::TwoAxis ? "two-axis" : k == TableKind::ThreeAxis ? "three-axis" : "manual";
}

void validateTable(const TableLimits& t) {
  if (t.axes.empty()) throw InputError("--axes: expected at least one of x, y, z");
  std::set<std::string> seen;
  for (const auto& a : t.axes) {
    if (a != "x" && a != "y" && a != "z") throw InputError("--axes: expected x, y or z, got \"" + a + "\"");
    if (!seen.insert(a).second) throw InputError("--axes: axis " + a + " given twice");
  }
  if (t.kind == TableKind::TwoAxis && t.axes.size() > 2)
    throw InputError("--axes: a two-axis table turns about at most two axes");
  if (!(std::isfinite(t.maxRate) && t.maxRate > 0 && t.maxRate <= 1000.0 * kDeg))
    throw InputError("--max-rate: expected a rate in (0, 1000] deg/s");
  if (t.maxAccel && !(std::isfinite(*t.maxAccel) && *t.maxAccel > 0))
    throw InputError("--max-accel: expected a positive acceleration in deg/s^2");
  if (!(std::isfinite(t.settle) && t.settle >= 0 && t.settle <= 3600))
    throw InputError("--settle: expected 0 to 3600 s");
  if (!(std::isfinite(t.maxDuration) && t.maxDuration >= 10 && t.maxDuration <= 36000))
    throw InputError("--max-duration: expected 10 to 36000 s");
  if (t.angles.empty()) throw InputError("table: no candidate turn angle");
}

namespace {
/// The groups of the target syntax, by global id (states.h).
struct TargetGroup {
  const char* name;
  std::vector<int> ids;
};
const std::vector<TargetGroup>& targetGroups() {
  static const std::vector<TargetGroup> g = [] {
    auto range = [](int from, int n) {
      std::vector<int> v;
      for (int i = 0; i < n; ++i) v.push_back(from + i);
      return v;
    };
    const int kg = kGlobalKg, ka = kGlobalKa;
    return std::vector<TargetGroup>{
        {"alpha", range(kAlpha, 3)},
        {"eps", range(kEps, 3)},
        {"nabla", range(kNabla, 3)},
        {"phi", range(kPhi, 3)},
        {"kg", range(kg, 9)},
        {"kg_scale", {kg, kg + 4, kg + 8}},
        {"kg_misalignment", {kg + 1, kg + 2, kg + 3, kg + 5, kg + 6, kg + 7}},
        {"ka", range(ka, 6)},
        {"ka_scale", {ka, ka + 2, ka + 5}},
        {"ka_misalignment", {ka + 1, ka + 3, ka + 4}},
        {"gsens", range(kGlobalGsens, 9)},
        {"lever", range(kGlobalLever, 6)},
    };
  }();
  return g;
}
}  // namespace

GlobalStateVec parseDesignTargets(const std::string& spec, const std::string& field) {
  GlobalStateVec t = GlobalStateVec::Zero();
  // Split at commas; an item NAME=V starts a group (alpha, eps, nabla, phi: 1 or 3 values x y z;
  // kg, ka, ...: 1 or all of theirs) or names one state (alpha_z=3); a bare number continues the
  // open group. A value is in the state's display unit, or carries its unit: "5ppm", "3arcsec"
  // (Kg and Ka take either, both being dimensionless: 1 arcsec = 4.85 ppm).
  std::vector<std::string> items;
  std::size_t pos = 0;
  while (true) {
    const std::size_t c = spec.find(',', pos);
    items.push_back(spec.substr(pos, c == std::string::npos ? std::string::npos : c - pos));
    if (c == std::string::npos) break;
    pos = c + 1;
  }
  auto number = [&](const std::string& s, const std::string& item, int gid) {
    double x = -1;
    std::string unit;
    try {
      std::size_t used = 0;
      x = std::stod(s, &used);
      unit = s.substr(used);
    } catch (...) {
      x = -1;
    }
    if (!(x > 0) || !std::isfinite(x))
      throw InputError(field + ": expected a positive sigma in display units, got \"" + item + "\"");
    const StateInfo& si = kAllStates[static_cast<std::size_t>(gid)];
    if (unit.empty() || unit == si.unit) return x / si.scale;
    const bool dimensionless = si.unit == "ppm" || (si.unit == "arcsec" && (si.group == "Kg" || si.group == "Ka"));
    if (dimensionless && unit == "ppm") return x * 1e-6;
    if (dimensionless && (unit == "arcsec" || unit == "as" || unit == "\"")) return x * units::kArcsec;
    throw InputError(field + ": " + std::string(si.name) + " takes a sigma in " + std::string(si.unit) +
                     (dimensionless ? " (or ppm, arcsec)" : "") + ", got \"" + item + "\"");
  };
  const TargetGroup* group = nullptr;
  int filled = 0;
  auto closeGroup = [&]() {
    if (!group) return;
    const std::size_t n = group->ids.size();
    if (filled == 1) {
      // One value for the whole group, each state in its own unit ("kg=5ppm": 5 ppm = 1.03").
      for (std::size_t k = 1; k < n; ++k) t[group->ids[k]] = t[group->ids[0]];
    } else if (filled != static_cast<int>(n)) {
      throw InputError(field + ": " + group->name + " takes 1 or " + std::to_string(n) + " values" +
                       (n == 3 ? " (x, y, z)" : "") + ", got " + std::to_string(filled));
    }
    group = nullptr;
  };
  for (const std::string& it : items) {
    const std::size_t eq = it.find('=');
    if (eq == std::string::npos) {
      if (!group || filled >= static_cast<int>(group->ids.size()))
        throw InputError(field + ": expected NAME=VALUE (alpha=1,1,3 or alpha_z=3), got \"" + it + "\"");
      const int g = group->ids[static_cast<std::size_t>(filled)];
      t[g] = number(it, it, g);
      ++filled;
      continue;
    }
    closeGroup();
    const std::string name = it.substr(0, eq), val = it.substr(eq + 1);
    for (const TargetGroup& g : targetGroups())
      if (name == g.name) group = &g;
    if (group) {
      filled = 0;
      t[group->ids[0]] = number(val, it, group->ids[0]);
      filled = 1;
      continue;
    }
    const int k = globalStateIndex(name);
    if (k < 0 || (k >= kDv && k < kEps))
      throw InputError(field + ": unknown state \"" + name +
                       "\" (expected alpha, eps, nabla, phi, kg, kg_scale, kg_misalignment, ka, ka_scale, "
                       "ka_misalignment, gsens, lever or a state such as alpha_z, Kg_zz, time_skew)");
    t[k] = number(val, it, k);
  }
  closeGroup();
  if ((t.array() <= 0).all()) throw InputError(field + ": no target given");
  return t;
}

DesignResult designPlan(const Scenario& scIn, const DesignOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  const TableLimits& tb = opt.table;
  validateTable(tb);
  if ((opt.target.array() <= 0).all()) throw InputError("--target: no target given");
  if (!(opt.margin >= 0.0 && opt.margin < 0.9)) throw InputError("--margin: expected a fraction in [0, 0.9)");
  DesignResult res;
  res.table = tb;
  res.target = opt.target;
  res.margin = opt.margin;
  // The states the scenario's model estimates: a target for another is refused here.
  const StateLayout L = stateLayoutFor(scIn, false);
  res.layout = L;
  for (int g = 0; g < kMaxStates; ++g)
    if (opt.target[g] > 0 && L.position(g) < 0)
      throw InputError("--target: the scenario's model (" + L.modelName() + ") does not estimate " +
                       std::string(kAllStates[static_cast<std::size_t>(g)].name) +
                       " (set \"model\": \"scale_misalignment\" and the terms it needs, docs/formats.md)");
  // What the search aims at: the target less the design margin (docs/design.md, "The margin").
  const GlobalStateVec aim = opt.target * (1.0 - opt.margin);
  res.designTarget = aim;
  Evaluator eval{scIn};
  const bool randomStars = scIn.star.mode != StarMode::Catalog;
  eval.seeds = randomStars ? kSearchSeeds : 1;
  eval.sc.plan = sky::resolvedPointing(scIn).plan;  // the initial attitude only
  const Euler initial = eval.sc.plan.initialAttitude;
  const bool catalog = scIn.star.mode == StarMode::Catalog;
  auto progress = [&](double f, const std::string& s) {
    if (opt.progress) opt.progress(std::clamp(f, 0.0, 1.0), s);
  };
  auto cancelled = [&] { return opt.cancel && opt.cancel->load(std::memory_order_relaxed); };

  // The paper plan in the same scenario, for the comparison (RMS over the final star sequences).
  {
    progress(0.0, "paper plan");
    const ObservabilityReport pr = eval(Plan::paperDefault(), false, randomStars ? kFinalSeeds : 1);
    res.paperSigma = pr.finalSigma;
    res.paperDuration = pr.duration;
  }

  // ---- Beam search over stages. ----
  const double minDwell = std::max(tb.settle, 1.0);
  const double quantum = std::max({tb.settle, 20.0, tb.maxDuration / 50.0});
  struct Cand {
    std::vector<Stage> stages;
    double score = 1e300;
    double duration = 0.0;
  };
  auto score = [&](const std::vector<Stage>& st) {
    Cand c;
    c.stages = st;
    c.duration = planDuration(st, tb);
    c.score = worstRatio(eval(buildPlan(initial, st, tb)).finalSigma, aim, L);
    return c;
  };
  std::vector<Cand> beam = {score({Stage{-1, 0.0, quantum}})};
  std::optional<Cand> bestReach;
  Cand bestAny = beam[0];
  while (!beam.empty() && !cancelled()) {
    std::vector<Cand> next;
    std::set<std::vector<double>> seen;
    double minDur = 1e300;
    for (const Cand& b : beam) minDur = std::min(minDur, b.duration);
    progress(0.05 + 0.75 * minDur / tb.maxDuration, "searching: " + fmt("%.0f", minDur) + " s plans");
    for (const Cand& b : beam) {
      std::vector<std::vector<Stage>> kids;
      // Dwell longer where the plan is.
      {
        auto s = b.stages;
        s.back().dwell += quantum;
        kids.push_back(s);
      }
      if (turnCount(b.stages) < tb.maxTurns)
        for (int a = 0; a < static_cast<int>(tb.axes.size()); ++a)
          for (double ang : tb.angles)
            for (double sgn : {1.0, -1.0}) {
              auto s = b.stages;
              s.push_back(Stage{a, sgn * ang, quantum});
              kids.push_back(s);
            }
      for (auto& s : kids) {
        if (planDuration(s, tb) > tb.maxDuration + 1e-9) continue;
        // Synthetic stars are drawn wherever the sensor looks; no sensor sees stars through the
        // ground, so keep the boresight 10 deg above the horizon. A catalogue's real sky applies
        // its own elevation mask (no star below it is ever in the field).
        if (!catalog && boresightElevation(initial, s, tb) < 10.0 * kDeg) continue;
        std::vector<double> key;
        for (const Stage& x : s) key.insert(key.end(), {double(x.axis), x.angle, x.dwell});
        if (!seen.insert(key).second) continue;
        Cand c = score(s);
        if (c.score < bestAny.score) bestAny = c;
        if (c.score <= 1.0) {
          if (!bestReach || c.duration < bestReach->duration) bestReach = c;
        } else {
          next.push_back(std::move(c));
        }
      }
      if (cancelled()) break;
    }
    // Keep the best few; stop when every open plan is already longer than a reaching one.
    std::sort(next.begin(), next.end(), [](const Cand& x, const Cand& y) {
      return x.score != y.score ? x.score < y.score : x.duration < y.duration;
    });
    if (bestReach)
      next.erase(std::remove_if(next.begin(), next.end(),
                                [&](const Cand& c) { return c.duration + quantum >= bestReach->duration; }),
                 next.end());
    if (static_cast<int>(next.size()) > opt.beamWidth) next.resize(static_cast<std::size_t>(opt.beamWidth));
    beam = std::move(next);
  }
  res.cancelled = cancelled();

  std::vector<Stage> best;
  if (bestReach) {
    // ---- Local refinement: shorten each dwell, drop turns, while the prediction still reaches. ----
    progress(0.85, "refining");
    best = bestReach->stages;
    auto reaches = [&](const std::vector<Stage>& s) {
      if (!catalog && boresightElevation(initial, s, tb) < 10.0 * kDeg) return false;
      return score(s).score <= 1.0;
    };
    for (int pass = 0; pass < 2 && !cancelled(); ++pass) {
      // Drop a turn (its dwell goes to the stage before).
      for (std::size_t k = best.size(); k-- > 1;) {
        auto s = best;
        s[k - 1].dwell += s[k].dwell;
        s.erase(s.begin() + static_cast<long>(k));
        if (reaches(s)) best = s;
      }
      for (std::size_t k = best.size(); k-- > 0;) {
        double lo = minDwell, hi = best[k].dwell;
        auto s = best;
        s[k].dwell = lo;
        if (reaches(s)) {
          best = s;
          continue;
        }
        while (hi - lo > 1.0) {
          const double mid = std::floor(0.5 * (lo + hi));
          s[k].dwell = mid;
          if (reaches(s))
            hi = mid;
          else
            lo = mid;
          if (mid <= lo && mid >= hi) break;
        }
        best[k].dwell = hi;
      }
    }
    res.reached = true;
  } else {
    // Not reached: the best plan found, its last dwell stretched to the longest plan allowed.
    best = bestAny.stages;
    best.back().dwell += std::max(0.0, tb.maxDuration - planDuration(best, tb));
  }

  // ---- The result, with the details of the final prediction. ----
  progress(0.95, "final prediction");
  const int finalSeeds = randomStars ? kFinalSeeds : 1;
  if (res.reached) {
    // The final check over more star sequences; a plan that misses by a little there gets its
    // last dwell lengthened (bisection on whole seconds) until it reaches, within the limits.
    auto ratioOf = [&](const std::vector<Stage>& st) {
      return worstRatio(eval(buildPlan(initial, st, tb), false, finalSeeds).finalSigma, aim, L);
    };
    if (ratioOf(best) > 1.0) {
      const double room = tb.maxDuration - planDuration(best, tb);
      auto s = best;
      s.back().dwell += room;
      if (room <= 0 || ratioOf(s) > 1.0) {
        best = s;
        res.reached = false;
      } else {
        double lo = best.back().dwell, hi = s.back().dwell;
        while (hi - lo > 1.0) {
          const double mid = std::floor(0.5 * (lo + hi));
          if (mid <= lo) break;
          s.back().dwell = mid;
          if (ratioOf(s) <= 1.0)
            hi = mid;
          else
            lo = mid;
        }
        best.back().dwell = hi;
      }
    }
  }
  res.plan = buildPlan(initial, best, tb);
  const ObservabilityReport rep = eval(res.plan, true, finalSeeds);
  res.sigma = rep.finalSigma;
  res.duration = rep.duration;
  res.worstRatio = worstRatio(res.sigma, opt.target, L);
  res.reached = res.reached && worstRatio(res.sigma, aim, L) <= 1.0;
  Eigen::VectorXd before(L.size());
  before.head<kNumStates>() = initialSigma(eval.sc);
  if (L.extras() > 0) before.tail(L.extras()) = initialSigmaExtra(eval.sc, L);
  int prevStars = 0;
  for (const SegmentObservability& so : rep.segments) {
    DesignSegmentNote n;
    n.segment = so.segment;
    n.end = so.end;
    n.worstRatioAfter = worstRatio(so.sigma, opt.target, L);
    n.stars = so.starSightings - prevStars;
    prevStars = so.starSightings;
    const Segment& seg = res.plan.segments[static_cast<std::size_t>(so.segment)];
    // The states whose sigma falls most over the segment (targeted ones first).
    std::vector<std::pair<double, int>> gains;
    for (int i = 0; i < L.size(); ++i) {
      if (i >= kDv && i < kEps) continue;
      const double g = before[i] > 0 ? 1.0 - so.sigma[i] / before[i] : 0.0;
      gains.push_back({(opt.target[L.id(i)] > 0 ? 1.0 : 0.5) * g, i});
    }
    std::sort(gains.rbegin(), gains.rend());
    std::string what;
    for (int k = 0; k < 3 && k < static_cast<int>(gains.size()); ++k) {
      const int i = gains[static_cast<std::size_t>(k)].second;
      if (gains[static_cast<std::size_t>(k)].first < 0.01) break;
      what += (what.empty() ? "" : ", ") + stateName(L, i) + " " + display(L, i, before[i]) + " -> " +
              display(L, i, so.sigma[i]);
    }
    if (seg.type == SegmentType::Hold)
      n.text = "dwell " + fmt("%.0f", *seg.duration) + " s, " + std::to_string(n.stars) +
               " star sightings: " + (what.empty() ? "adds little (kept for the settle)" : what);
    else
      n.text =
          seg.label + " (" +
          fmt("%.1f", so.end - (so.segment > 0 ? rep.segments[static_cast<std::size_t>(so.segment - 1)].end : 0.0)) +
          " s): new attitude for the stars" + (what.empty() ? "" : ": " + what) +
          "; it separates the states the next dwell then reduces";
    res.notes.push_back(n);
    before = so.sigma;
  }
  for (int i = 0; i < L.size(); ++i)
    if (aim[L.id(i)] > 0 && res.sigma[i] > aim[L.id(i)]) res.unreached.push_back(i);
  if (!res.unreached.empty()) {
    // Why: the analysis' checks on the best plan that name the state.
    Scenario s = eval.sc;
    s.plan = res.plan;
    ObservabilityOptions o;
    o.historyInterval = 0;
    o.target = opt.target;
    const ObservabilityReport full = analyzeObservability(s, o);
    std::string refusal;
    for (int k : res.unreached) {
      std::string why;
      for (const PlanCheck& c : full.checks) {
        if (std::find(c.states.begin(), c.states.end(), k) == c.states.end()) continue;
        if (c.code == "plan_too_short" && !why.empty()) continue;
        why += (why.empty() ? "" : " ") + c.message;
        if (c.code == "plan_too_short") why += " " + c.fix;
      }
      if (k == kAlpha + 2 && std::min(s.star.fieldX, s.star.fieldY) <= 2.0 * kDeg &&
          why.find("boresight") == std::string::npos)
        why = "alpha_z needs a star off the boresight: a " +
              fmt("%.1f", std::min(s.star.fieldX, s.star.fieldY) / kDeg) + " deg field keeps every star within " +
              fmt("%.2f", 0.5 * std::min(s.star.fieldX, s.star.fieldY) / kDeg) +
              " deg of it, so a turn about the boresight hardly moves the star. " + why;
      if (turnCount(best) >= tb.maxTurns) why += " The table allows at most " + std::to_string(tb.maxTurns) + " turns.";
      const std::string r =
          stateName(L, k) + ": best " + display(L, k, res.sigma[k]) + " (target " +
          display(L, k, opt.target[L.id(k)]) +
          (opt.margin > 0 ? ", designed for " + display(L, k, aim[L.id(k)]) + " with the " +
                                fmt("%.0f", 100 * opt.margin) + " % margin"
                          : std::string()) +
          ") within " + fmt("%.0f", tb.maxDuration) + " s on a " + tableKindName(tb.kind) + " table. " + why;
      res.reasons.push_back(r);
      refusal += (refusal.empty() ? "" : "\n") + r;
    }
    res.refusal = refusal;
    res.reached = false;
  }
  res.evaluations = eval.count;
  res.searchSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  progress(1.0, res.reached ? "reached" : "not reached");
  return res;
}

json designJson(const DesignResult& r) {
  const StateLayout& L = r.layout;
  auto states = [&](const Eigen::VectorXd& v) {
    json o = json::object();
    for (int i = 0; i < L.size() && i < v.size(); ++i)
      if (i < kDv || i >= kEps) o[stateName(L, i)] = v[i] * L.scale(i);
    return o;
  };
  json tgt = json::object();
  for (int i = 0; i < L.size(); ++i)
    if (r.target[L.id(i)] > 0) tgt[stateName(L, i)] = r.target[L.id(i)] * L.scale(i);
  json dtgt = json::object();
  for (int i = 0; i < L.size(); ++i)
    if (r.designTarget[L.id(i)] > 0) dtgt[stateName(L, i)] = r.designTarget[L.id(i)] * L.scale(i);
  json notes = json::array();
  for (const auto& n : r.notes)
    notes.push_back({{"segment", n.segment},
                     {"end_s", n.end},
                     {"worst_ratio", n.worstRatioAfter},
                     {"stars", n.stars},
                     {"why", n.text}});
  json cmp = json::array();
  for (int i = 0; i < L.size() && i < r.sigma.size() && i < r.paperSigma.size(); ++i) {
    if (i >= kDv && i < kEps) continue;
    cmp.push_back({{"state", stateName(L, i)},
                   {"designed", r.sigma[i] * L.scale(i)},
                   {"paper", r.paperSigma[i] * L.scale(i)},
                   {"ratio", r.paperSigma[i] > 0 ? r.sigma[i] / r.paperSigma[i] : 0.0},
                   {"unit", std::string(L.unit(i))}});
  }
  json unreached = json::array();
  for (int k : r.unreached) unreached.push_back(stateName(L, k));
  json axes = json::array();
  for (const auto& a : r.table.axes) axes.push_back(a);
  json units = json::object();
  for (int i = 0; i < L.size(); ++i) units[stateName(L, i)] = std::string(L.unit(i));
  return {{"schema_version", 1},
          {"reached", r.reached},
          {"cancelled", r.cancelled},
          {"table",
           {{"kind", tableKindName(r.table.kind)},
            {"axes", axes},
            {"max_rate_deg_s", r.table.maxRate / kDeg},
            {"max_accel_deg_s2", r.table.maxAccel ? json(*r.table.maxAccel / kDeg) : json(nullptr)},
            {"settle_s", r.table.settle},
            {"max_duration_s", r.table.maxDuration},
            {"max_turns", r.table.maxTurns}}},
          {"target", tgt},
          {"margin", r.margin},
          {"design_target", dtgt},
          {"plan", r.plan.toJson()},
          {"duration_s", r.duration},
          {"predicted_sigma", states(r.sigma)},
          {"worst_ratio", r.worstRatio},
          {"segments", notes},
          {"paper_plan", {{"duration_s", r.paperDuration}, {"sigma", states(r.paperSigma)}}},
          {"comparison", cmp},
          {"refusal", r.refusal.empty() ? json(nullptr) : json(r.refusal)},
          {"unreached", unreached},
          {"reasons", r.reasons},
          {"evaluations", r.evaluations},
          {"search_s", r.searchSeconds},
          {"units", units}};
}

// ---------------------------------------------------------------------------------------
// Next best maneuver.

namespace {

/// The plan from time t over `horizon` seconds, started at attitude C (truncating the segment
/// in progress and the last one).
Plan planWindow(const Plan& plan, double t, double horizon, const Euler& start) {
  Plan out;
  out.initialAttitude = start;
  const Plan p = plan.withDurations();
  double t0 = 0.0, left = horizon;
  for (const Segment& s : p.segments) {
    if (left <= 1e-9) break;
    double d = 0.0;
    if (s.type == SegmentType::Hold)
      d = *s.duration;
    else if (s.type == SegmentType::Rotate)
      d = s.duration ? *s.duration : *s.angle / s.rate;
    else
      d = 0.0;  // rotate_to: kept whole below
    const double a = std::max(t0, t), b = t0 + d;
    if (s.type == SegmentType::RotateTo) {
      if (t0 >= t) out.segments.push_back(s);
      t0 = b;
      continue;
    }
    t0 = b;
    if (b <= a + 1e-9) continue;
    const double take = std::min(b - a, left);
    Segment c = s;
    c.until.reset();
    c.angle.reset();
    c.duration = take;
    out.segments.push_back(c);
    left -= take;
  }
  if (left > 1e-9) out.segments.push_back(holdSeg(left, "hold"));
  return out;
}

}  // namespace

ManeuverSuggestion nextBestManeuver(const Scenario& scIn, double t, const Mat3& C_n_m, const Eigen::MatrixXd& P,
                                    const StateLayout& L, const GlobalStateVec& targetIn, const TableLimits& tb,
                                    const Plan* plan) {
  validateTable(tb);
  ManeuverSuggestion best;
  best.layout = L;
  Scenario sc = sky::resolvedPointing(scIn);
  if (stateLayoutFor(sc, L.timeOffset() >= 0) != L || P.rows() != L.size() || P.cols() != L.size())
    throw InputError("nextBestManeuver: the covariance (" + std::to_string(P.rows()) + " states, " + L.describe() +
                     ") is not over the scenario's layout (" + stateLayoutFor(sc, L.timeOffset() >= 0).describe() +
                     ")");
  Eigen::VectorXd sigma0(L.size());
  sigma0.head<kNumStates>() = initialSigma(sc);
  if (L.extras() > 0) sigma0.tail(L.extras()) = initialSigmaExtra(sc, L);
  GlobalStateVec target = targetIn;
  if ((target.array() <= 0).all()) target.segment<3>(kAlpha) = sigma0.segment<3>(kAlpha);
  const Eigen::VectorXd sigmaNow = P.diagonal().cwiseMax(0.0).cwiseSqrt();
  best.worstRatioNow = worstRatio(sigmaNow, target, L, &best.worstState);
  const Euler start = dcmToEuler(C_n_m);
  const double dwell = std::max(tb.settle, 60.0);
  auto predict = [&](const Plan& p) {
    Scenario s = sc;
    s.plan = p;
    ObservabilityOptions o;
    o.historyInterval = 0;
    o.runChecks = false;
    o.segmentDetails = false;
    o.initialP = P;
    o.sigma0 = sigma0;
    o.timeOffset = L.timeOffset() >= 0;
    return analyzeObservability(s, o).finalSigma;
  };
  double bestAfter = 1e300;
  for (std::size_t a = 0; a < tb.axes.size(); ++a)
    for (double ang : tb.angles)
      for (double sgn : {1.0, -1.0}) {
        const double angle = sgn * std::min(ang, units::kPi);
        if (sc.star.mode != StarMode::Catalog &&
            (C_n_m * axisAngle(axisVector(tb.axes[a]), angle) * Vec3::UnitZ()).z() < std::sin(10.0 * kDeg))
          continue;  // the boresight would look below 10 deg elevation (see designPlan)
        const Plan p = buildPlan(start, {Stage{-1, 0.0, 0.0}, Stage{static_cast<int>(a), angle, dwell}}, tb);
        const Eigen::VectorXd s = predict(p);
        const double w = worstRatio(s, target, L);
        if (w < bestAfter - 1e-12) {
          bestAfter = w;
          best.axis = tb.axes[a];
          best.angle = angle;
          best.sigmaAfter = s;
        }
      }
  best.rate = tb.maxRate;
  best.dwell = dwell;
  best.horizon = turnTime(best.angle, tb) + dwell;
  best.worstRatioAfter = bestAfter;
  {
    Plan h;
    h.initialAttitude = start;
    h.segments = {holdSeg(best.horizon, "hold")};
    best.worstRatioHold = worstRatio(predict(h), target, L);
  }
  if (plan && !plan->segments.empty()) {
    best.sigmaPlan = predict(planWindow(*plan, t, best.horizon, start));
  } else {
    Plan h;
    h.initialAttitude = start;
    h.segments = {holdSeg(best.horizon, "hold")};
    best.sigmaPlan = predict(h);
  }
  best.worstRatioPlan = worstRatio(best.sigmaPlan, target, L);
  best.confirmed = best.worstRatioAfter <= best.worstRatioPlan + 1e-12;
  best.valid = best.worstRatioAfter < best.worstRatioHold;
  const int w = best.worstState;
  const bool rel = (targetIn.array() <= 0).all();
  best.text = "next best maneuver: turn " + best.axis + " " + fmt("%+.0f", best.angle / kDeg) + " deg at " +
              fmt("%.0f", best.rate / kDeg) + " deg/s, then dwell " + fmt("%.0f", dwell) + " s: worst " +
              (w >= 0 ? stateName(L, w) : std::string("state")) + (rel ? " sigma/sigma0 " : " sigma/target ") +
              fmt("%.3g", best.worstRatioNow) + " -> " + fmt("%.3g", best.worstRatioAfter) +
              " (following the plan: " + fmt("%.3g", best.worstRatioPlan) +
              ", holding: " + fmt("%.3g", best.worstRatioHold) + ")" + (best.valid ? "" : "; no turn beats holding");
  return best;
}

json maneuverJson(const ManeuverSuggestion& s) {
  json after = json::object(), planned = json::object();
  const StateLayout& L = s.layout;
  for (int i = 0; i < L.size() && i < s.sigmaAfter.size() && i < s.sigmaPlan.size(); ++i) {
    if (i >= kDv && i < kEps) continue;
    after[stateName(L, i)] = s.sigmaAfter[i] * L.scale(i);
    planned[stateName(L, i)] = s.sigmaPlan[i] * L.scale(i);
  }
  return {{"valid", s.valid},
          {"axis", s.axis},
          {"angle_deg", s.angle / kDeg},
          {"rate_deg_s", s.rate / kDeg},
          {"dwell_s", s.dwell},
          {"horizon_s", s.horizon},
          {"worst_state", s.worstState >= 0 ? json(stateName(L, s.worstState)) : json(nullptr)},
          {"worst_ratio_now", s.worstRatioNow},
          {"worst_ratio_after", s.worstRatioAfter},
          {"worst_ratio_plan", s.worstRatioPlan},
          {"worst_ratio_hold", s.worstRatioHold},
          {"confirmed", s.confirmed},
          {"sigma_after", after},
          {"sigma_plan", planned},
          {"text", s.text}};
}

}  // namespace starcal
