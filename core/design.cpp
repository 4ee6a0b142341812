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
std::string stateName(int i) { return std::string(kStateNames[i]); }
std::string display(int i, double si) { return fmt("%.3g", si * stateScale(i)) + " " + std::string(stateUnit(i)); }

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

/// max_i sigma_i / target_i over the targeted states.
double worstRatio(const StateVec& sigma, const StateVec& target, int* worst = nullptr) {
  double w = 0.0;
  for (int i = 0; i < kNumStates; ++i) {
    if (target[i] <= 0) continue;
    const double r = sigma[i] / target[i];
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
    StateVec var = StateVec::Zero();
    std::vector<StateVec> segVar;
    for (int k = 0; k < n; ++k) {
      s.seed = sc.seed + static_cast<std::uint64_t>(k);
      ObservabilityReport r = analyzeObservability(s, o);
      ++count;
      var += r.finalSigma.cwiseProduct(r.finalSigma);
      if (segVar.empty()) segVar.assign(r.segments.size(), StateVec::Zero());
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

StateVec parseDesignTargets(const std::string& spec, const std::string& field) {
  StateVec t = StateVec::Zero();
  // Split at commas; an item NAME=V starts a group (alpha, eps, nabla, phi: up to 3 values x y z)
  // or names one state (alpha_z=3); a bare number continues the open group.
  std::vector<std::string> items;
  std::size_t pos = 0;
  while (true) {
    const std::size_t c = spec.find(',', pos);
    items.push_back(spec.substr(pos, c == std::string::npos ? std::string::npos : c - pos));
    if (c == std::string::npos) break;
    pos = c + 1;
  }
  auto number = [&](const std::string& s, const std::string& item) {
    double x = -1;
    try {
      std::size_t used = 0;
      x = std::stod(s, &used);
      if (used != s.size()) x = -1;
    } catch (...) {
      x = -1;
    }
    if (!(x > 0) || !std::isfinite(x))
      throw InputError(field + ": expected a positive sigma in display units, got \"" + item + "\"");
    return x;
  };
  int group = -1, filled = 0;
  auto closeGroup = [&]() {
    if (group < 0) return;
    if (filled == 1)
      for (int k = 1; k < 3; ++k) t[group + k] = t[group];
    else if (filled != 3)
      throw InputError(field + ": " +
                       std::string(group == kAlpha   ? "alpha"
                                   : group == kEps   ? "eps"
                                   : group == kNabla ? "nabla"
                                                     : "phi") +
                       " takes 1 or 3 values (x, y, z), got " + std::to_string(filled));
    group = -1;
  };
  for (const std::string& it : items) {
    const std::size_t eq = it.find('=');
    if (eq == std::string::npos) {
      if (group < 0 || filled >= 3)
        throw InputError(field + ": expected NAME=VALUE (alpha=1,1,3 or alpha_z=3), got \"" + it + "\"");
      t[group + filled] = number(it, it) / stateScale(group + filled);
      ++filled;
      continue;
    }
    closeGroup();
    const std::string name = it.substr(0, eq), val = it.substr(eq + 1);
    int g = -1;
    if (name == "alpha")
      g = kAlpha;
    else if (name == "eps")
      g = kEps;
    else if (name == "nabla")
      g = kNabla;
    else if (name == "phi")
      g = kPhi;
    if (g >= 0) {
      group = g;
      filled = 0;
      t[g] = number(val, it) / stateScale(g);
      filled = 1;
      continue;
    }
    const int k = stateIndex(name);
    if (k < 0 || (k >= kDv && k < kEps))
      throw InputError(field + ": unknown state \"" + name +
                       "\" (expected alpha, eps, nabla, phi or a state such as alpha_z)");
    t[k] = number(val, it) / stateScale(k);
  }
  closeGroup();
  if ((t.array() <= 0).all()) throw InputError(field + ": no target given");
  return t;
}

namespace {

/// The search behind designPlan (docs/design.md): a beam search over stages, a local refinement of
/// the plan that reaches, the final check over more star sequences, and the notes and reasons of
/// the result. One object a search; its steps read top to bottom in run().
class PlanSearch {
 public:
  PlanSearch(const Scenario& scIn, const DesignOptions& opt);
  DesignResult run();

 private:
  struct Cand {
    std::vector<Stage> stages;
    double score = 1e300;
    double duration = 0.0;
  };
  void progress(double f, const std::string& s) const {
    if (opt_.progress) opt_.progress(std::clamp(f, 0.0, 1.0), s);
  }
  bool cancelled() const { return opt_.cancel && opt_.cancel->load(std::memory_order_relaxed); }
  Cand score(const std::vector<Stage>& st) {
    Cand c;
    c.stages = st;
    c.duration = planDuration(st, tb_);
    c.score = worstRatio(eval_(buildPlan(initial_, st, tb_)).finalSigma, aim_);
    return c;
  }
  /// The plan of the paper in the same scenario, for the comparison.
  void paperPlan();
  /// The beam search; sets bestReach_ (the shortest plan that reaches) and bestAny_.
  void beamSearch();
  /// Shortens each dwell and drops turns while the prediction still reaches.
  std::vector<Stage> refine(std::vector<Stage> best);
  /// The final check over more star sequences: lengthens the last dwell where it misses by a little.
  void finalCheck(std::vector<Stage>& best);
  /// What each segment of the final plan does.
  void segmentNotes(const ObservabilityReport& rep);
  /// Why the states that do not reach their target do not.
  void explainUnreached(const std::vector<Stage>& best);

  const DesignOptions& opt_;
  const TableLimits& tb_;
  DesignResult res_;
  StateVec aim_;
  Evaluator eval_;
  bool randomStars_, catalog_;
  Euler initial_;
  double minDwell_, quantum_;
  std::optional<Cand> bestReach_;
  Cand bestAny_;
};

PlanSearch::PlanSearch(const Scenario& scIn, const DesignOptions& opt)
    : opt_(opt),
      tb_(opt.table),
      eval_{scIn},
      randomStars_(scIn.star.mode != StarMode::Catalog),
      catalog_(scIn.star.mode == StarMode::Catalog) {
  validateTable(tb_);
  if ((opt.target.array() <= 0).all()) throw InputError("--target: no target given");
  if (!(opt.margin >= 0.0 && opt.margin < 0.9)) throw InputError("--margin: expected a fraction in [0, 0.9)");
  res_.table = tb_;
  res_.target = opt.target;
  res_.margin = opt.margin;
  // What the search aims at: the target less the design margin (docs/design.md, "The margin").
  aim_ = opt.target * (1.0 - opt.margin);
  res_.designTarget = aim_;
  eval_.seeds = randomStars_ ? kSearchSeeds : 1;
  eval_.sc.plan = sky::resolvedPointing(scIn).plan;  // the initial_ attitude only
  initial_ = eval_.sc.plan.initialAttitude;
  minDwell_ = std::max(tb_.settle, 1.0);
  quantum_ = std::max({tb_.settle, 20.0, tb_.maxDuration / 50.0});
}

void PlanSearch::paperPlan() {
  progress(0.0, "paper plan");
  const ObservabilityReport pr = eval_(Plan::paperDefault(), false, randomStars_ ? kFinalSeeds : 1);
  res_.paperSigma = pr.finalSigma;
  res_.paperDuration = pr.duration;
}

void PlanSearch::beamSearch() {
  std::vector<Cand> beam = {score({Stage{-1, 0.0, quantum_}})};
  bestAny_ = beam[0];
  while (!beam.empty() && !cancelled()) {
    std::vector<Cand> next;
    std::set<std::vector<double>> seen;
    double minDur = 1e300;
    for (const Cand& b : beam) minDur = std::min(minDur, b.duration);
    progress(0.05 + 0.75 * minDur / tb_.maxDuration, "searching: " + fmt("%.0f", minDur) + " s plans");
    for (const Cand& b : beam) {
      std::vector<std::vector<Stage>> kids;
      // Dwell longer where the plan is.
      {
        auto s = b.stages;
        s.back().dwell += quantum_;
        kids.push_back(s);
      }
      if (turnCount(b.stages) < tb_.maxTurns)
        for (int a = 0; a < static_cast<int>(tb_.axes.size()); ++a)
          for (double ang : tb_.angles)
            for (double sgn : {1.0, -1.0}) {
              auto s = b.stages;
              s.push_back(Stage{a, sgn * ang, quantum_});
              kids.push_back(s);
            }
      for (auto& s : kids) {
        if (planDuration(s, tb_) > tb_.maxDuration + 1e-9) continue;
        // Synthetic stars are drawn wherever the sensor looks; no sensor sees stars through the
        // ground, so keep the boresight 10 deg above the horizon. A catalogue's real sky applies
        // its own elevation mask (no star below it is ever in the field).
        if (!catalog_ && boresightElevation(initial_, s, tb_) < 10.0 * kDeg) continue;
        std::vector<double> key;
        for (const Stage& x : s) key.insert(key.end(), {double(x.axis), x.angle, x.dwell});
        if (!seen.insert(key).second) continue;
        Cand c = score(s);
        if (c.score < bestAny_.score) bestAny_ = c;
        if (c.score <= 1.0) {
          if (!bestReach_ || c.duration < bestReach_->duration) bestReach_ = c;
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
    if (bestReach_)
      next.erase(std::remove_if(next.begin(), next.end(),
                                [&](const Cand& c) { return c.duration + quantum_ >= bestReach_->duration; }),
                 next.end());
    if (static_cast<int>(next.size()) > opt_.beamWidth) next.resize(static_cast<std::size_t>(opt_.beamWidth));
    beam = std::move(next);
  }
}

std::vector<Stage> PlanSearch::refine(std::vector<Stage> best) {
  auto reaches = [&](const std::vector<Stage>& s) {
    if (!catalog_ && boresightElevation(initial_, s, tb_) < 10.0 * kDeg) return false;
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
      double lo = minDwell_, hi = best[k].dwell;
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
  return best;
}

void PlanSearch::finalCheck(std::vector<Stage>& best) {
  const int finalSeeds = randomStars_ ? kFinalSeeds : 1;
  // The final check over more star sequences; a plan that misses by a little there gets its
  // last dwell lengthened (bisection on whole seconds) until it reaches, within the limits.
  auto ratioOf = [&](const std::vector<Stage>& st) {
    return worstRatio(eval_(buildPlan(initial_, st, tb_), false, finalSeeds).finalSigma, aim_);
  };
  if (ratioOf(best) > 1.0) {
    const double room = tb_.maxDuration - planDuration(best, tb_);
    auto s = best;
    s.back().dwell += room;
    if (room <= 0 || ratioOf(s) > 1.0) {
      best = s;
      res_.reached = false;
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

void PlanSearch::segmentNotes(const ObservabilityReport& rep) {
  StateVec before = initialSigma(eval_.sc);
  int prevStars = 0;
  for (const SegmentObservability& so : rep.segments) {
    DesignSegmentNote n;
    n.segment = so.segment;
    n.end = so.end;
    n.worstRatioAfter = worstRatio(so.sigma, opt_.target);
    n.stars = so.starSightings - prevStars;
    prevStars = so.starSightings;
    const Segment& seg = res_.plan.segments[static_cast<std::size_t>(so.segment)];
    // The states whose sigma falls most over the segment (targeted ones first).
    std::vector<std::pair<double, int>> gains;
    for (int i = 0; i < kNumStates; ++i) {
      if (i >= kDv && i < kEps) continue;
      const double g = before[i] > 0 ? 1.0 - so.sigma[i] / before[i] : 0.0;
      gains.push_back({(opt_.target[i] > 0 ? 1.0 : 0.5) * g, i});
    }
    std::sort(gains.rbegin(), gains.rend());
    std::string what;
    for (int k = 0; k < 3 && k < static_cast<int>(gains.size()); ++k) {
      const int i = gains[static_cast<std::size_t>(k)].second;
      if (gains[static_cast<std::size_t>(k)].first < 0.01) break;
      what +=
          (what.empty() ? "" : ", ") + stateName(i) + " " + display(i, before[i]) + " -> " + display(i, so.sigma[i]);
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
    res_.notes.push_back(n);
    before = so.sigma;
  }
}

void PlanSearch::explainUnreached(const std::vector<Stage>& best) {
  // Why: the analysis' checks on the best plan that name the state.
  Scenario s = eval_.sc;
  s.plan = res_.plan;
  ObservabilityOptions o;
  o.historyInterval = 0;
  o.target = opt_.target;
  const ObservabilityReport full = analyzeObservability(s, o);
  std::string refusal;
  for (int k : res_.unreached) {
    std::string why;
    for (const PlanCheck& c : full.checks) {
      if (std::find(c.states.begin(), c.states.end(), k) == c.states.end()) continue;
      if (c.code == "plan_too_short" && !why.empty()) continue;
      why += (why.empty() ? "" : " ") + c.message;
      if (c.code == "plan_too_short") why += " " + c.fix;
    }
    if (k == kAlpha + 2 && std::min(s.star.fieldX, s.star.fieldY) <= 2.0 * kDeg &&
        why.find("boresight") == std::string::npos)
      why = "alpha_z needs a star off the boresight: a " + fmt("%.1f", std::min(s.star.fieldX, s.star.fieldY) / kDeg) +
            " deg field keeps every star within " + fmt("%.2f", 0.5 * std::min(s.star.fieldX, s.star.fieldY) / kDeg) +
            " deg of it, so a turn about the boresight hardly moves the star. " + why;
    if (turnCount(best) >= tb_.maxTurns) why += " The table allows at most " + std::to_string(tb_.maxTurns) + " turns.";
    const std::string r =
        stateName(k) + ": best " + display(k, res_.sigma[k]) + " (target " + display(k, opt_.target[k]) +
        (opt_.margin > 0
             ? ", designed for " + display(k, aim_[k]) + " with the " + fmt("%.0f", 100 * opt_.margin) + " % margin"
             : std::string()) +
        ") within " + fmt("%.0f", tb_.maxDuration) + " s on a " + tableKindName(tb_.kind) + " table. " + why;
    res_.reasons.push_back(r);
    refusal += (refusal.empty() ? "" : "\n") + r;
  }
  res_.refusal = refusal;
  res_.reached = false;
}

DesignResult PlanSearch::run() {
  const auto t0 = std::chrono::steady_clock::now();
  paperPlan();
  beamSearch();
  res_.cancelled = cancelled();
  std::vector<Stage> best;
  if (bestReach_) {
    progress(0.85, "refining");
    best = refine(bestReach_->stages);
    res_.reached = true;
  } else {
    // Not reached: the best plan found, its last dwell stretched to the longest plan allowed.
    best = bestAny_.stages;
    best.back().dwell += std::max(0.0, tb_.maxDuration - planDuration(best, tb_));
  }
  // ---- The result, with the details of the final prediction. ----
  progress(0.95, "final prediction");
  if (res_.reached) finalCheck(best);
  res_.plan = buildPlan(initial_, best, tb_);
  const ObservabilityReport rep = eval_(res_.plan, true, randomStars_ ? kFinalSeeds : 1);
  res_.sigma = rep.finalSigma;
  res_.duration = rep.duration;
  res_.worstRatio = worstRatio(res_.sigma, opt_.target);
  res_.reached = res_.reached && worstRatio(res_.sigma, aim_) <= 1.0;
  segmentNotes(rep);
  for (int i = 0; i < kNumStates; ++i)
    if (aim_[i] > 0 && res_.sigma[i] > aim_[i]) res_.unreached.push_back(i);
  if (!res_.unreached.empty()) explainUnreached(best);
  res_.evaluations = eval_.count;
  res_.searchSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  progress(1.0, res_.reached ? "reached" : "not reached");
  return std::move(res_);
}

}  // namespace

DesignResult designPlan(const Scenario& scIn, const DesignOptions& opt) { return PlanSearch(scIn, opt).run(); }

json designJson(const DesignResult& r) {
  auto states = [](const StateVec& v) {
    json o = json::object();
    for (int i = 0; i < kNumStates; ++i)
      if (i < kDv || i >= kEps) o[stateName(i)] = v[i] * stateScale(i);
    return o;
  };
  json tgt = json::object();
  for (int i = 0; i < kNumStates; ++i)
    if (r.target[i] > 0) tgt[stateName(i)] = r.target[i] * stateScale(i);
  json dtgt = json::object();
  for (int i = 0; i < kNumStates; ++i)
    if (r.designTarget[i] > 0) dtgt[stateName(i)] = r.designTarget[i] * stateScale(i);
  json notes = json::array();
  for (const auto& n : r.notes)
    notes.push_back({{"segment", n.segment},
                     {"end_s", n.end},
                     {"worst_ratio", n.worstRatioAfter},
                     {"stars", n.stars},
                     {"why", n.text}});
  json cmp = json::array();
  for (int i = 0; i < kNumStates; ++i) {
    if (i >= kDv && i < kEps) continue;
    cmp.push_back({{"state", stateName(i)},
                   {"designed", r.sigma[i] * stateScale(i)},
                   {"paper", r.paperSigma[i] * stateScale(i)},
                   {"ratio", r.paperSigma[i] > 0 ? r.sigma[i] / r.paperSigma[i] : 0.0},
                   {"unit", std::string(stateUnit(i))}});
  }
  json unreached = json::array();
  for (int k : r.unreached) unreached.push_back(stateName(k));
  json axes = json::array();
  for (const auto& a : r.table.axes) axes.push_back(a);
  json units = json::object();
  for (int i = 0; i < kNumStates; ++i) units[stateName(i)] = std::string(stateUnit(i));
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

ManeuverSuggestion nextBestManeuver(const Scenario& scIn, double t, const Mat3& C_n_m, const StateMat& P,
                                    const StateVec& targetIn, const TableLimits& tb, const Plan* plan) {
  validateTable(tb);
  ManeuverSuggestion best;
  Scenario sc = sky::resolvedPointing(scIn);
  const StateVec sigma0 = initialSigma(sc);
  StateVec target = targetIn;
  if ((target.array() <= 0).all()) target.segment<3>(kAlpha) = sigma0.segment<3>(kAlpha);
  const StateVec sigmaNow = P.diagonal().cwiseMax(0.0).cwiseSqrt();
  best.worstRatioNow = worstRatio(sigmaNow, target, &best.worstState);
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
        const StateVec s = predict(p);
        const double w = worstRatio(s, target);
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
    best.worstRatioHold = worstRatio(predict(h), target);
  }
  if (plan && !plan->segments.empty()) {
    best.sigmaPlan = predict(planWindow(*plan, t, best.horizon, start));
  } else {
    Plan h;
    h.initialAttitude = start;
    h.segments = {holdSeg(best.horizon, "hold")};
    best.sigmaPlan = predict(h);
  }
  best.worstRatioPlan = worstRatio(best.sigmaPlan, target);
  best.confirmed = best.worstRatioAfter <= best.worstRatioPlan + 1e-12;
  best.valid = best.worstRatioAfter < best.worstRatioHold;
  const int w = best.worstState;
  const bool rel = (targetIn.array() <= 0).all();
  best.text = "next best maneuver: turn " + best.axis + " " + fmt("%+.0f", best.angle / kDeg) + " deg at " +
              fmt("%.0f", best.rate / kDeg) + " deg/s, then dwell " + fmt("%.0f", dwell) + " s: worst " +
              (w >= 0 ? stateName(w) : std::string("state")) + (rel ? " sigma/sigma0 " : " sigma/target ") +
              fmt("%.3g", best.worstRatioNow) + " -> " + fmt("%.3g", best.worstRatioAfter) +
              " (following the plan: " + fmt("%.3g", best.worstRatioPlan) +
              ", holding: " + fmt("%.3g", best.worstRatioHold) + ")" + (best.valid ? "" : "; no turn beats holding");
  return best;
}

json maneuverJson(const ManeuverSuggestion& s) {
  json after = json::object(), planned = json::object();
  for (int i = 0; i < kNumStates; ++i) {
    if (i >= kDv && i < kEps) continue;
    after[stateName(i)] = s.sigmaAfter[i] * stateScale(i);
    planned[stateName(i)] = s.sigmaPlan[i] * stateScale(i);
  }
  return {{"valid", s.valid},
          {"axis", s.axis},
          {"angle_deg", s.angle / kDeg},
          {"rate_deg_s", s.rate / kDeg},
          {"dwell_s", s.dwell},
          {"horizon_s", s.horizon},
          {"worst_state", s.worstState >= 0 ? json(stateName(s.worstState)) : json(nullptr)},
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
