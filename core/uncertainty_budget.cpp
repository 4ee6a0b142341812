// SPDX-License-Identifier: GPL-3.0-or-later
#include "uncertainty_budget.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <mutex>
#include <thread>

#include <erfa.h>
#include <erfaextra.h>
#include <nlohmann/json.hpp>

#include "chi2.h"
#include "earth.h"
#include "pipeline/engine_feeder.h"
#include "pipeline/simulation_source.h"
#include "simulator.h"
#include "sky/catalog.h"
#include "sky/catalog_source.h"
#include "units.h"

namespace starcal {

using nlohmann::json;
using namespace units;

namespace {

template <typename... A>
std::string fmt(const char* f, A... a) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a...);
  return buf;
}

/// The inputs a twin can be given off.
enum class Input {
  None,
  Latitude,
  Longitude,
  Height,
  Gravity,
  Refraction,
  Scale,
  Timing,    ///< star time minus IMU time, constant
  Rounding,  ///< each frame's time rounded to the IMU sample: uniform over h per frame
  Jitter,    ///< each frame's time off by N(0, h^2) (clock-fit residuals)
  Clock,     ///< the absolute time of the data: the sky turned by the Earth rate times h
  Catalogue
};

/// The stars of the run itself: at each twin frame, the stars the run updated with since the
/// previous frame, where the run's sensor saw them (r_s), placed in the twin's sky from the twin's
/// true attitude. The twin's sensor then sees them at the same places in its field.
class RecordedStars : public StarSource {
 public:
  RecordedStars(std::shared_ptr<const std::vector<InnovationRow>> rows, double halfPeriod)
      : rows_(std::move(rows)), half_(halfPeriod) {}
  void observe(double t, const Mat3& C_n_s, const Mat3&, Rng&, std::vector<SkyStar>& out) override {
    out.clear();
    const std::vector<InnovationRow>& r = *rows_;
    while (next_ < r.size() && r[next_].t <= t + half_) {
      if (r[next_].star >= 0) out.push_back({r[next_].star, (C_n_s * r[next_].r_s).normalized()});
      ++next_;
    }
  }

 private:
  std::shared_ptr<const std::vector<InnovationRow>> rows_;
  double half_;
  std::size_t next_ = 0;
};

/// The noise-free twin of a run and how to run its receiver with one input off.
struct Twin {
  Scenario world;                     ///< what the twin simulates: the run's scenario without noise
  bool fromData = false;              ///< the receiver aligns from its data
  double sigmaX = 0.0, sigmaY = 0.0;  ///< the star noise the run's filter assumed (R), rad
  double endTime = 0.0;               ///< s: the run's end
  double refA = 0.0, refB = 0.0;      ///< ERFA refraction constants of the scenario's weather (0: none)
  std::uint64_t seed = 1;             ///< the draws of the random terms
  std::uint64_t worldSeed = 1;        ///< the simulator's (a simulated run's own: the same stars)
  /// The run's star updates when complete (the twin sees the run's stars), else null.
  std::shared_ptr<const std::vector<InnovationRow>> stars;

  Scenario noisy;  ///< the run's scenario with its noise: the Monte Carlo check's world

  struct Out {
    StateVec x = StateVec::Zero();
    StateVec sigma = StateVec::Zero(), truth = StateVec::Zero();  ///< (Monte Carlo runs)
    std::uint64_t rejected = 0, used = 0;
  };

  /// The twin's final estimate with input `in` off by h (its unit: rad, m, m/s^2, s, a fraction)
  /// on the receiver's side; draw: the catalogue draw. mcSeed > 0: a Monte Carlo run instead, the
  /// run's scenario with its noise (seed mcSeed), nothing off.
  Out run(Input in, double h, std::uint64_t draw, std::uint64_t mcSeed = 0) const {
    const bool mc = mcSeed > 0;
    live::SimulationSource src(mc ? noisy : world, mc ? mcSeed : worldSeed, live::SampleGrouping::Single,
                               stars ? std::make_unique<RecordedStars>(stars, 0.25 / world.star.rateHz) : nullptr);
    const Simulator& sim = src.simulator();
    Scenario rx = sim.scenario();
    Site site = rx.site;
    switch (in) {
      case Input::Latitude: site.lat += h; break;
      case Input::Longitude: site.lon += h; break;
      case Input::Height: site.height += h; break;
      case Input::Gravity: {
        // The engine's gravity is the normal gravity at the site's height: a local gravity off by
        // h is the height whose normal gravity is off by h (the radii of curvature then change by
        // 1e-6 relative, nothing on a static base).
        Site up = site;
        up.height += 1.0;
        const double dgdh = normalGravity(up) - normalGravity(site);
        site.height += h / dgdh;
        break;
      }
      default: break;
    }
    rx.site = site;
    EngineConfig cfg = fromData ? engineConfigFor(rx, Mat3::Identity()) : sim.engineConfig();
    cfg.site = site;
    live::FeederOptions fo;
    fo.alignFromData = fromData;
    live::EngineFeeder feeder(cfg, rx, 1, fo);
    // The receiver's n frame: its references are the Earth-fixed directions in its own ENU. A
    // clock off by h sees the sky the Earth has turned by w_ie h: the references of a site that
    // far east.
    Site turned = site;
    if (in == Input::Clock) turned.lon += wgs84::kWie * h;
    const Mat3 R_site = dcmNE(turned) * dcmNE(sim.scenario().site).transpose();
    const Mat3 C_s_m = installationDcm(sim.truth().installation).transpose();
    constexpr std::size_t kMax = 1000;
    std::vector<ImuSample> block(kMax);
    std::vector<live::Event> after;
    Vec3 rate = Vec3::Zero();  // w_im in m of the last sample, rad/s
    for (;;) {
      after.clear();
      std::size_t n = 0;
      bool past = false;
      while (n < kMax && src.nextImu(block[n], after)) {
        if (block[n].t > endTime + 0.5 * block[n].dt) {
          past = true;
          after.clear();
          break;
        }
        ++n;
        if (!after.empty()) break;
      }
      if (n > 0) {
        feeder.onImuBlock(block.data(), n);
        rate = block[n - 1].dtheta / block[n - 1].dt;
      }
      for (live::Event& e : after) {
        if (mc) {
          feeder.onEvent(e);  // the simulated noise and sigmas as the run had them
          continue;
        }
        if (auto* st = std::get_if<live::StarEvent>(&e)) {
          double hf = h;
          if (in == Input::Rounding || in == Input::Jitter) {
            // The frame's instant off by its own draw: rounded to the nearest IMU sample, U(-h/2,
            // h/2) (h: the IMU period), or a clock fit's residual, N(0, h^2).
            Rng g(Rng::deriveSeed(Rng::deriveSeed(seed, (in == Input::Rounding ? 2000 : 3000) + draw),
                                  static_cast<std::uint64_t>(std::llround(st->frame.t * 1e3))));
            hf = in == Input::Rounding ? h * (g.uniform() - 0.5) : h * g.normal();
          }
          const bool timing = in == Input::Rounding || in == Input::Jitter;
          for (StarMeasurement& m : st->frame.stars) {
            m.sigmaX = sigmaX;
            m.sigmaY = sigmaY;
            perturb(timing ? Input::Timing : in, hf, draw, m, R_site, C_s_m, rate);
          }
        } else if (auto* v = std::get_if<live::VelocityEvent>(&e)) {
          v->v_ref = Vec3::Zero();  // the static base, without the reference's noise
        }
        feeder.onEvent(e);
      }
      if (n == 0 || past) break;
    }
    Out o;
    const Estimate e = feeder.engine().estimate();
    o.x = e.x;
    o.sigma = e.sigma;
    o.truth.segment<3>(kEps) = sim.truth().gyroBias;
    o.truth.segment<3>(kNabla) = sim.truth().accelBias;
    o.truth.segment<3>(kAlpha) = sim.truth().installation;
    o.rejected = feeder.engine().counters().starsRejected;
    o.used = feeder.engine().counters().starsUsed;
    return o;
  }

  void perturb(Input in, double h, std::uint64_t draw, StarMeasurement& m, const Mat3& R_site, const Mat3& C_s_m,
               const Vec3& rate) const {
    switch (in) {
      case Input::Latitude:
      case Input::Longitude:
      case Input::Clock: m.r_n = (R_site * m.r_n).normalized(); break;
      case Input::Refraction: {
        // The model's refraction off by the fraction h: the reference is raised by h R(z) more
        // (R = A tan z + B tan^3 z, eraRefco's constants for the scenario's weather).
        const double cz = std::clamp(m.r_n.z(), -1.0, 1.0);
        const double z = std::acos(cz);
        if (z > 85.0 * kDeg || !(refA != 0.0 || refB != 0.0)) break;
        const double tz = std::tan(z);
        const double d = h * (refA * tz + refB * tz * tz * tz);
        Vec3 up = Vec3::UnitZ() - cz * m.r_n;
        if (up.norm() < 1e-9) break;  // at the zenith refraction is 0
        up.normalize();
        m.r_n = (std::cos(d) * m.r_n + std::sin(d) * up).normalized();
        break;
      }
      case Input::Scale: {
        // Plate scale (focal length) off by h: tan of the off-axis angle scaled by 1 + h.
        const Vec3 r = m.r_s;
        m.r_s = Vec3((1.0 + h) * r.x(), (1.0 + h) * r.y(), r.z()).normalized();
        break;
      }
      case Input::Timing: {
        // The frame stamped h late: its vector is the sensor's view at t - h, C_s_i(t - h) r_i =
        // (I + h [w_is^s x]) C_s_i(t) r_i to first order, w_is^s = C_s_m w_im^m.
        const Vec3 w_s = C_s_m * rate;
        m.r_s = (m.r_s + h * w_s.cross(m.r_s)).normalized();
        break;
      }
      case Input::Catalogue: {
        // Each star's catalogue position off by its own draw, N(0, h^2) per tangent axis.
        Rng g(Rng::deriveSeed(Rng::deriveSeed(seed, 1000 + draw), static_cast<std::uint64_t>(m.id)));
        const double a = g.normal(), b = g.normal();
        const Eigen::Matrix<double, 2, 3> E = tangentBasis(m.r_n);
        m.r_n = (m.r_n + h * (a * E.row(0).transpose() + b * E.row(1).transpose())).normalized();
        break;
      }
      default: break;
    }
  }
};

/// Runs jobs on `threads` threads (each job writes only its own result).
void parallel(std::vector<std::function<void()>>& jobs, int threads, const std::atomic<bool>* cancel) {
  std::atomic<std::size_t> next{0};
  std::mutex errMutex;
  std::exception_ptr err;
  auto worker = [&] {
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= jobs.size()) return;
      if (cancel && cancel->load()) return;
      try {
        jobs[i]();
      } catch (...) {
        std::lock_guard<std::mutex> l(errMutex);
        if (!err) err = std::current_exception();
      }
    }
  };
  const int n = std::max(1, std::min<int>(threads, static_cast<int>(jobs.size())));
  std::vector<std::thread> pool;
  for (int k = 1; k < n; ++k) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (err) std::rethrow_exception(err);
}

std::string arcsecText(double rad) { return fmt("%.3g\"", rad / kArcsec); }

}  // namespace

void addLinkBudgetInputs(BudgetInputs& in, const json& link) {
  if (!link.is_object() || !link.contains("time_sync") || !link["time_sync"].is_object()) return;
  const json& ts = link["time_sync"];
  if (!ts.contains("sources") || !ts["sources"].is_array()) return;
  for (const json& e : ts["sources"]) {
    if (!e.is_object() || !e.value("fitted", false) || !e.contains("residual_rms_ns") ||
        !e["residual_rms_ns"].is_number())
      continue;
    BudgetInputs::Clock c;
    c.source = "source " + e.value("source", json(0)).dump();
    c.residualRms = e["residual_rms_ns"].get<double>() * 1e-9;
    if (e.contains("accuracy_ns") && e["accuracy_ns"].is_number()) c.accuracy = e["accuracy_ns"].get<double>() * 1e-9;
    if (e.contains("reference") && e["reference"].is_string()) c.reference = e["reference"].get<std::string>();
    in.clocks.push_back(c);
  }
}

json traceabilityJson(const Scenario& sc, const json& link, std::optional<bool> catalogueStars) {
  json j;
  const bool catalogue = catalogueStars ? *catalogueStars : sc.star.mode == StarMode::Catalog;
  const bool defined = catalogueStars && !*catalogueStars && link.is_object();
  json cat = nullptr;
  if (catalogue) {
    cat = json::object();
    try {
      const std::string path = sky::resolveCatalogPath(sc.star.catalog);
      cat["file"] = path;
      // The file's own description: its leading comment lines (the bundled one names its source).
      std::FILE* f = std::fopen(path.c_str(), "r");
      std::string desc;
      if (f) {
        char line[512];
        for (int k = 0; k < 5 && std::fgets(line, sizeof line, f); ++k) {
          std::string l(line);
          if (l.empty() || l[0] != '#') break;
          while (!l.empty() && (l.back() == '\n' || l.back() == '\r')) l.pop_back();
          desc += (desc.empty() ? "" : " ") + l.substr(l.size() > 1 && l[1] == ' ' ? 2 : 1);
        }
        std::fclose(f);
      }
      cat["description"] = desc;
      cat["stars"] = sky::sharedCatalog(sc.star.catalog)->size();
    } catch (const std::exception& e) {
      cat["error"] = e.what();
    }
  }
  j["star_references"] = {{"source", catalogue ? "catalogue"
                                     : defined ? "sent by the device (STAR_DEFINE)"
                                               : "synthetic"},
                          {"catalogue", cat},
                          {"star_vectors", sc.starVectors == StarVectors::Observed      ? "observed"
                                           : sc.starVectors == StarVectors::Astrometric ? "astrometric"
                                                                                        : "geometric"}};
  j["erfa"] = eraVersion();
  if (!sc.sky.eopFile.empty())
    j["eop"] = {{"file", sc.sky.eopFile}};
  else
    j["eop"] = {{"ut1_utc_s", sc.sky.ut1MinusUtc},
                {"polar_motion_arcsec", {sc.sky.polarX / kArcsec, sc.sky.polarY / kArcsec}}};
  json t = nullptr;
  if (link.is_object() && link.contains("time_sync") && link["time_sync"].is_object()) {
    const json& ts = link["time_sync"];
    t = {{"mode", ts.value("mode", std::string())}, {"sources", json::array()}};
    if (ts.contains("sources") && ts["sources"].is_array())
      for (const json& e : ts["sources"])
        if (e.is_object())
          t["sources"].push_back({{"source", e.value("source", json(nullptr))},
                                  {"reference", e.value("reference", json(nullptr))},
                                  {"pairs_in_fit", e.value("pairs_in_fit", json(nullptr))},
                                  {"fitted", e.value("fitted", false)},
                                  {"residual_rms_ns", e.value("residual_rms_ns", json(nullptr))},
                                  {"accuracy_ns", e.value("accuracy_ns", json(nullptr))}});
  }
  j["time"] = t;
  return j;
}

namespace {

/// The budget before any twin: its coverage factor, the run's sigma and the decision rule of the
/// run's scenario.
UncertaintyBudget budgetFrame(const RunResult& r) {
  UncertaintyBudget b;
  b.coverageFactor = kCoverageFactor;
  b.filterSigma = r.finalSigma;
  const Scenario& sc = r.scenario;
  b.rule = sc.decisionRule;
  b.tolerance = sc.alphaTolerance;
  b.guardBand = sc.decisionRule == DecisionRule::GuardBand ? sc.guardBand : 0.0;
  b.acceptance = b.tolerance - b.guardBand;
  return b;
}

/// The run's filter as it was tuned, stated explicitly so that the twin's world can lose its
/// noise without the filter noticing.
Scenario filterAsTuned(const Scenario& sc, const BudgetInputs& in) {
  Scenario mc = sc;
  mc.truth = TruthMode::Fixed;
  const StateVec p0 = initialSigma(sc);
  mc.filter.p0Phi = p0.segment<3>(kPhi);
  mc.filter.p0Dv = p0.segment<3>(kDv);
  mc.filter.p0Eps = p0.segment<3>(kEps);
  mc.filter.p0Nabla = p0.segment<3>(kNabla);
  mc.filter.p0Alpha = p0.segment<3>(kAlpha);
  if (!mc.filter.arw) mc.filter.arw = sc.imu.arw;
  if (!mc.filter.vrw) mc.filter.vrw = sc.imu.vrw;
  mc.filter.timeOffsetState =
      in.receiver ? sc.filter.timeOffsetState.value_or(true) : sc.filter.timeOffsetState.value_or(false);
  if (in.receiver) mc.alignment = AlignmentMode::FromData;
  return mc;
}

/// The noise-free twin of the run, its filter tuned as mc (filterAsTuned), its world mc without
/// noise.
Twin makeTwin(const RunResult& r, const Scenario& mc, const BudgetOptions& opt) {
  const Scenario& sc = r.scenario;
  Twin tw;
  tw.noisy = mc;
  tw.world = mc;
  tw.world.imu.arw = Vec3::Zero();
  tw.world.imu.vrw = Vec3::Zero();
  tw.world.star.noiseX = tw.world.star.noiseY = 1e-12;  // the simulator needs a positive noise
  tw.fromData = mc.alignment == AlignmentMode::FromData;
  tw.sigmaX = sc.filter.starNoise ? *sc.filter.starNoise : sc.star.noiseX;
  tw.sigmaY = sc.filter.starNoise ? *sc.filter.starNoise : sc.star.noiseY;
  tw.endTime = r.endTime > 0 ? r.endTime : 1e300;
  tw.seed = opt.seed;
  if (sc.sky.pressureHpa > 0)
    eraRefco(sc.sky.pressureHpa, sc.sky.temperatureC, sc.sky.humidity, sc.sky.wavelengthUm, &tw.refA, &tw.refB);
  return tw;
}

/// The twin's stars: the run's own when its star updates are all there (a receiver's real
/// stars, at the places its sensor saw them); a simulation without them replays its seed's.
/// Returns what the budget says of them (twin_stars).
std::string chooseTwinStars(const RunResult& r, const BudgetInputs& in, Twin& tw) {
  std::uint64_t rows = 0, updates = r.counters.starsUsed + r.counters.starsRejected;
  for (const InnovationRow& ir : r.innovations) rows += ir.star >= 0;
  if (rows > 0 && rows == updates) {
    // With the stars its coarse alignment took before the first update: without them the twin
    // aligned later and otherwise (from one star where the run had two), and the Monte Carlo
    // checked that alignment instead of the run's.
    auto v = std::make_shared<std::vector<InnovationRow>>();
    for (const InnovationRow& ir : r.alignmentStars)
      if (ir.star >= 0) v->push_back(ir);
    const std::size_t aligning = v->size();
    for (const InnovationRow& ir : r.innovations)
      if (ir.star >= 0) v->push_back(ir);
    std::stable_sort(v->begin(), v->end(), [](const InnovationRow& a, const InnovationRow& c) { return a.t < c.t; });
    tw.stars = v;
    std::string text = fmt("the run's own %llu star updates", static_cast<unsigned long long>(rows));
    if (aligning > 0) text += fmt(" and the %zu stars its alignment took", aligning);
    return text;
  }
  if (!in.receiver) {
    tw.worldSeed = r.seed;
    return fmt("the simulation's stars (seed %llu)", static_cast<unsigned long long>(r.seed));
  }
  return fmt("the scenario's star model (%llu of the run's %llu star updates were kept)",
             static_cast<unsigned long long>(rows), static_cast<unsigned long long>(updates));
}

/// How a term's twins are run: its input off by h (h = 0: the term is not evaluated).
struct TermPlan {
  Input input;
  double h;
};

/// The budget's terms, in the order of the table, and the twin runs each asks for.
struct TermTable {
  std::vector<BudgetTerm>& terms;
  std::vector<TermPlan> plans;

  /// Appends a term of standard uncertainty uu, its twins off by uu.
  BudgetTerm& add(const char* code, const char* name, double uu, std::string uText, std::string source, Input input) {
    BudgetTerm t;
    t.code = code;
    t.name = name;
    t.u = uu;
    t.uText = std::move(uText);
    t.source = std::move(source);
    terms.push_back(t);
    plans.push_back({input, uu});
    return terms.back();
  }
};

/// The catalogue position of the stars: the stated one, else the bundled catalogue's, else none
/// (synthetic stars).
void catalogPositionTerm(TermTable& table, const InputUncertainties& u, bool catalogue, int catalogDraws) {
  const double cu =
      u.catalogPosition ? *u.catalogPosition : (catalogue ? InputUncertainties::kCatalogPositionArcsec * kArcsec : 0.0);
  BudgetTerm& t = table.add("catalog_position", "catalogue position of the stars", cu, arcsecText(cu) + " per axis",
                            u.catalogPosition ? "scenario uncertainty.catalog_position_arcsec"
                            : catalogue       ? "bundled BSC5 (RA to 0.1 s, Dec to 1\")"
                                              : "synthetic stars (exact directions)",
                            Input::Catalogue);
  t.method = cu > 0 ? fmt("%d draws", std::max(1, catalogDraws)) : "not applicable";
}

/// The time offset star minus IMU: held by the time-offset state when it is on, else the stated
/// uncertainty.
void timeOffsetTerm(TermTable& table, const InputUncertainties& u, bool offsetState, const BudgetInputs& in) {
  BudgetTerm& t =
      table.add("time_offset", "time offset star minus IMU", offsetState ? 0.0 : u.timeOffset,
                offsetState ? std::string("estimated") : fmt("%.3g ms", u.timeOffset * 1e3),
                offsetState ? "the time-offset state" : "scenario uncertainty.time_offset_ms", Input::Timing);
  if (offsetState) {
    t.method = "held by the filter";
    t.note = in.timeOffset && in.timeOffsetSigma
                 ? fmt("estimated %+.3g ms +- %.3g ms (in the filter's sigma)", *in.timeOffset * 1e3,
                       *in.timeOffsetSigma * 1e3)
                 : std::string("estimated by the time-offset state (in the filter's sigma)");
    table.plans.back().h = 0.0;
  } else {
    t.method = "central difference";
  }
}

/// The absolute time of the data (their UTC against the sky): the stated one, else the
/// accuracy TIME_SYNC states, else a receiver's hand-set epoch or a simulation's clock.
void timeReferenceTerm(TermTable& table, const InputUncertainties& u, const BudgetInputs& in) {
  double acc = 0.0;
  bool stated = false;
  for (const BudgetInputs::Clock& c : in.clocks)
    if (c.accuracy) {
      acc = std::max(acc, *c.accuracy);
      stated = true;
    }
  double uu = 0.0;
  std::string src;
  if (u.timeReference) {
    uu = *u.timeReference;
    src = "scenario uncertainty.time_reference_ms";
  } else if (!in.clocks.empty()) {
    uu = stated ? acc : 1e-6;
    src = stated ? "the accuracy TIME_SYNC states" : "TIME_SYNC without a stated accuracy: 1 us assumed";
  } else if (in.receiver) {
    uu = 1.0;
    src = "no TIME_SYNC: the scenario's epoch_utc, set by hand (1 s assumed)";
  } else {
    uu = 1e-3;
    src = "a simulation: a rig's computer clock (1 ms assumed)";
  }
  BudgetTerm& t =
      table.add("time_reference", "time reference (UTC of the data)", uu, fmt("%.3g ms", uu * 1e3), src, Input::Clock);
  t.method = uu > 0 ? "central difference" : "not applicable";
  t.note = "the sky turned by the Earth rate times the error (15\" per second)";
}

/// The clock fits map each source's times onto TAI; their residuals are a time error of
/// every frame of its own (a constant error is the time offset's or the reference's).
void clockFitsTerm(TermTable& table, const BudgetInputs& in, int catalogDraws) {
  double v = 0.0;
  std::string src;
  for (const BudgetInputs::Clock& c : in.clocks) {
    v += c.residualRms * c.residualRms;
    src += fmt("%sclock fit of %s: rms %.3g us", src.empty() ? "" : "; ", c.source.c_str(), c.residualRms * 1e6);
    if (!c.reference.empty()) src += " (" + c.reference + ")";
  }
  const double uu = std::sqrt(v);
  BudgetTerm& t = table.add("clock_fits", "clock fits of the time tags", uu, fmt("%.3g ms", uu * 1e3),
                            src.empty() ? std::string("no clock fit (no TIME_SYNC)") : src, Input::Jitter);
  t.method = uu > 0 ? fmt("%d draws", std::max(1, catalogDraws)) : "not applicable";
}

/// Without the time-offset state the engine takes a star frame at the IMU sample nearest to
/// its time (StarQueue): the instant is off by up to half a sample period, a uniform error of
/// its own in every frame (simulated frames lie on the IMU grid; a tracker's do not). With the
/// state on, the frame's time within the sample is part of the measurement model.
void timeRoundingTerm(TermTable& table, const Scenario& sc, bool offsetState, int catalogDraws) {
  const double period = 1.0 / sc.imu.rateHz;
  BudgetTerm& t = table.add("time_rounding", "star time rounded to the IMU sample", offsetState ? 0.0 : period,
                            fmt("%.3g ms", period * 1e3 / std::sqrt(12.0)),
                            fmt("uniform over the IMU period %.3g ms", period * 1e3), Input::Rounding);
  t.u = period / std::sqrt(12.0);
  if (offsetState) {
    t.method = "held by the filter";
    t.note = "the time-offset model uses the frame's time within the IMU sample";
  } else {
    t.method = fmt("%d draws", std::max(1, catalogDraws));
  }
}

/// The refraction model off by the stated fraction (not applicable without refraction).
void refractionTerm(TermTable& table, const Scenario& sc, const Twin& tw) {
  const InputUncertainties& u = sc.uncertainty;
  const bool refr = tw.refA != 0.0 || tw.refB != 0.0;
  BudgetTerm& t =
      table.add("refraction", "refraction model", refr ? u.refraction : 0.0, fmt("%.3g %%", u.refraction * 100),
                "scenario uncertainty.refraction_fraction", Input::Refraction);
  t.method = refr && u.refraction > 0 ? "central difference" : "not applicable";
  if (refr)
    t.note = fmt("refraction %.1f\" at 45 deg elevation (%.0f hPa, %.0f C)", tw.refA / kArcsec + tw.refB / kArcsec,
                 sc.sky.pressureHpa, sc.sky.temperatureC);
  else
    t.note =
        "no refraction in the model (sky.pressure_hpa 0): right only for a sensor outside the atmosphere or data "
        "corrected for it";
  if (!refr) table.plans.back().h = 0.0;
}

/// A term evaluated by a central difference when its stated uncertainty is not 0.
void centralDifferenceTerm(TermTable& table, const char* code, const char* name, double uu, std::string uText,
                           std::string source, Input input) {
  BudgetTerm& t = table.add(code, name, uu, std::move(uText), std::move(source), input);
  t.method = uu > 0 ? "central difference" : "not applicable";
}

/// The terms, in the order of the table; returns the twin runs they ask for.
std::vector<TermPlan> listTerms(std::vector<BudgetTerm>& terms, const Scenario& sc, const BudgetInputs& in,
                                const BudgetOptions& opt, const Twin& tw, bool offsetState, bool catalogue) {
  const InputUncertainties& u = sc.uncertainty;
  TermTable table{terms, {}};
  catalogPositionTerm(table, u, catalogue, opt.catalogDraws);
  timeOffsetTerm(table, u, offsetState, in);
  timeReferenceTerm(table, u, in);
  clockFitsTerm(table, in, opt.catalogDraws);
  timeRoundingTerm(table, sc, offsetState, opt.catalogDraws);
  refractionTerm(table, sc, tw);
  centralDifferenceTerm(table, "sensor_scale", "star sensor calibration (plate scale)", u.sensorScale,
                        fmt("%.3g ppm", u.sensorScale * 1e6), "scenario uncertainty.sensor_scale_ppm", Input::Scale);
  centralDifferenceTerm(table, "latitude", "site latitude", u.latitude, arcsecText(u.latitude),
                        "scenario uncertainty.latitude_arcsec", Input::Latitude);
  centralDifferenceTerm(table, "longitude", "site longitude", u.longitude, arcsecText(u.longitude),
                        "scenario uncertainty.longitude_arcsec", Input::Longitude);
  centralDifferenceTerm(table, "height", "site height", u.height, fmt("%.3g m", u.height),
                        "scenario uncertainty.height_m", Input::Height);
  centralDifferenceTerm(table, "gravity", "local gravity", u.gravity, fmt("%.3g ug", u.gravity / kMicroG),
                        "scenario uncertainty.gravity_ug", Input::Gravity);
  return table.plans;
}

/// A term evaluated by draws (a random error of its own in every frame), not by -u and +u.
bool drawnTerm(Input input) { return input == Input::Catalogue || input == Input::Rounding || input == Input::Jitter; }

/// The twins of the terms: the unperturbed one, then -u and +u per systematic term, and the
/// draws of the random ones.
struct TermTwins {
  Twin::Out base;
  std::vector<Twin::Out> minus, plus;
  std::vector<std::vector<Twin::Out>> draws;
};

/// Runs the twins the terms ask for on `threads` threads.
TermTwins runTermTwins(const Twin& tw, const std::vector<TermPlan>& plans, const BudgetOptions& opt, int threads) {
  TermTwins o;
  o.minus.resize(plans.size());
  o.plus.resize(plans.size());
  o.draws.resize(plans.size());
  std::vector<std::function<void()>> jobs;
  jobs.push_back([&] { o.base = tw.run(Input::None, 0.0, 0); });
  for (std::size_t k = 0; k < plans.size(); ++k) {
    const TermPlan p = plans[k];
    if (!(p.h > 0)) continue;
    if (drawnTerm(p.input)) {
      o.draws[k].resize(static_cast<std::size_t>(std::max(1, opt.catalogDraws)));
      for (std::size_t d = 0; d < o.draws[k].size(); ++d)
        jobs.push_back([&, k, d, p] { o.draws[k][d] = tw.run(p.input, p.h, d); });
    } else {
      jobs.push_back([&, k, p] { o.minus[k] = tw.run(p.input, -p.h, 0); });
      jobs.push_back([&, k, p] { o.plus[k] = tw.run(p.input, p.h, 0); });
    }
  }
  parallel(jobs, threads, opt.cancel);
  if (opt.cancel && opt.cancel->load()) throw std::runtime_error("cancelled");
  return o;
}

/// A drawn term's contribution: the rms of the draws' shifts from the unperturbed twin.
void drawnContribution(BudgetTerm& t, const std::vector<Twin::Out>& draws, const Twin::Out& base) {
  StateVec ss = StateVec::Zero();
  for (const Twin::Out& o : draws) ss += (o.x - base.x).cwiseAbs2();
  t.contribution = (ss / static_cast<double>(draws.size())).cwiseSqrt();
  t.note = fmt("rms over %zu draws (this row is known to about +-%.0f %%)", draws.size(),
               100.0 / std::sqrt(2.0 * static_cast<double>(draws.size())));
}

/// A systematic term's contribution: half the difference of the responses to +u and -u, and
/// whether the response is nonlinear (the two differ in size, or more stars were rejected).
void centralDifferenceContribution(BudgetTerm& t, const Twin::Out& plus, const Twin::Out& minus, const Twin::Out& base,
                                   const StateVec& finalSigma) {
  const StateVec dp = plus.x - base.x, dm = minus.x - base.x;
  t.shiftPlus = dp;
  t.contribution = (0.5 * (dp - dm)).cwiseAbs();
  for (int i = kEps; i < kNumStates; ++i) {
    const double lin = 0.5 * std::abs(dp[i] - dm[i]), bend = 0.5 * std::abs(dp[i] + dm[i]);
    if (bend > 0.2 * lin && bend > 0.1 * finalSigma[i]) t.nonlinear = true;
  }
  const long long extra =
      static_cast<long long>(std::max(plus.rejected, minus.rejected)) - static_cast<long long>(base.rejected);
  if (extra > 0) {
    t.nonlinear = true;
    t.note += (t.note.empty() ? "" : "; ") + fmt("%lld more stars rejected off by u", extra);
  }
  if (t.nonlinear && t.note.find("nonlinear") == std::string::npos)
    t.note += (t.note.empty() ? "" : "; ") + std::string("nonlinear: the responses to -u and +u differ");
}

/// Each evaluated term's contribution from its twins.
void evaluateTerms(std::vector<BudgetTerm>& terms, const std::vector<TermPlan>& plans, const TermTwins& twins,
                   const StateVec& finalSigma) {
  for (std::size_t k = 0; k < terms.size(); ++k) {
    BudgetTerm& t = terms[k];
    const TermPlan p = plans[k];
    if (!(p.h > 0)) continue;
    t.evaluated = true;
    if (drawnTerm(p.input))
      drawnContribution(t, twins.draws[k], twins.base);
    else
      centralDifferenceContribution(t, twins.plus[k], twins.minus[k], twins.base, finalSigma);
  }
}

/// The Monte Carlo check of the filter's sigma for this plan: the twin with the run's noise, its
/// stars and alignment, one seed a run; the NEES of the calibrated states (their truth is
/// constant: eps, nabla, alpha). A state above the band has its sigma scaled by sqrt(NEES).
void monteCarloCheck(UncertaintyBudget& b, const Twin& tw, const RunResult& r, const BudgetOptions& opt, int threads) {
  b.monteCarloRuns = std::max(0, opt.monteCarloRuns);
  b.filterU1 = r.finalSigma;
  for (auto& c : b.neesConsistent) c = true;
  if (b.monteCarloRuns <= 0) return;
  std::vector<Twin::Out> runs(static_cast<std::size_t>(b.monteCarloRuns));
  std::vector<std::function<void()>> mcJobs;
  for (std::size_t k = 0; k < runs.size(); ++k)
    mcJobs.push_back([&, k] { runs[k] = tw.run(Input::None, 0.0, 0, Rng::deriveSeed(opt.seed, 500 + k) | 1u); });
  parallel(mcJobs, threads, opt.cancel);
  if (opt.cancel && opt.cancel->load()) throw std::runtime_error("cancelled");
  StateVec neesSum = StateVec::Zero();
  for (const Twin::Out& o : runs)
    for (int i = kEps; i < kNumStates; ++i)
      if (o.sigma[i] > 0) neesSum[i] += std::pow((o.x[i] - o.truth[i]) / o.sigma[i], 2);
  // The band holds the NEES of all nine calibrated states with 95 % together (Bonferroni:
  // 0.05 / 9 per state, two-sided): a per-state 95 % band flags one of nine consistent states
  // about one run in three.
  const double n = b.monteCarloRuns, tail = 0.05 / 9.0 / 2.0;
  b.neesLow = chi2Quantile(tail, n) / n;
  b.neesHigh = chi2Quantile(1.0 - tail, n) / n;
  for (int i = kEps; i < kNumStates; ++i) {
    b.nees[i] = neesSum[i] / n;
    b.neesConsistent[i] = b.nees[i] <= b.neesHigh;
    if (!b.neesConsistent[i]) b.filterU1[i] = r.finalSigma[i] * std::sqrt(b.nees[i]);
  }
}

/// Combination, and what the run calibrated; alpha's conformity to the tolerance.
void combine(UncertaintyBudget& b, const RunResult& r, const BudgetInputs& in, const BudgetOptions& opt) {
  std::optional<StateVec> s0 = in.sigma0;
  if (!s0 && !r.history.empty() && r.history.front().t == 0.0) s0 = r.history.front().sigma;
  for (int i = 0; i < kNumStates; ++i) {
    double v = b.filterU1[i] * b.filterU1[i];
    for (const BudgetTerm& t : b.terms) v += t.contribution[i] * t.contribution[i];
    b.combined[i] = std::sqrt(v);
    b.expanded[i] = b.coverageFactor * b.combined[i];
    b.degree[i] = s0 && r.finalSigma[i] > 0 ? (*s0)[i] / r.finalSigma[i] : 0.0;
    b.calibrated[i] = i >= kAlpha || (i >= kEps && (!s0 || b.degree[i] >= opt.calibratedFactor));
  }
  b.conforms = b.tolerance > 0;
  for (int a = 0; a < 3; ++a) {
    b.alphaConforms[a] = b.tolerance > 0 && b.expanded[kAlpha + a] <= b.acceptance;
    b.conforms = b.conforms && b.alphaConforms[a];
  }
}

}  // namespace

UncertaintyBudget computeUncertaintyBudget(const RunResult& r, const BudgetInputs& in, const BudgetOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  UncertaintyBudget b = budgetFrame(r);
  const int threads =
      opt.threads > 0 ? opt.threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  try {
    const Scenario& sc = r.scenario;
    const Scenario mc = filterAsTuned(sc, in);
    Twin tw = makeTwin(r, mc, opt);
    b.twinEndTime = r.endTime;
    b.twinStars = chooseTwinStars(r, in, tw);
    const bool offsetState = *mc.filter.timeOffsetState;
    const bool catalogue = in.catalogueStars ? *in.catalogueStars : sc.star.mode == StarMode::Catalog;
    const std::vector<TermPlan> plans = listTerms(b.terms, sc, in, opt, tw, offsetState, catalogue);
    evaluateTerms(b.terms, plans, runTermTwins(tw, plans, opt, threads), r.finalSigma);
    monteCarloCheck(b, tw, r, opt, threads);
    combine(b, r, in, opt);
    b.computed = true;
  } catch (const std::exception& e) {
    b.computed = false;
    b.error = e.what();
  }
  b.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return b;
}

namespace {
json perState(const StateVec& v, int from = kEps) {
  json o = json::object();
  for (int i = from; i < kNumStates; ++i) o[std::string(kStateNames[i])] = v[i] * stateScale(i);
  return o;
}
json perStateRaw(const StateVec& v) {
  json o = json::object();
  for (int i = kEps; i < kNumStates; ++i) o[std::string(kStateNames[i])] = v[i];
  return o;
}
const char* ruleName(DecisionRule r) { return r == DecisionRule::GuardBand ? "guard_band" : "simple_acceptance"; }
}  // namespace

json uncertaintyBudgetJson(const UncertaintyBudget& b) {
  json j = {{"computed", b.computed}};
  if (!b.computed) {
    j["error"] = b.error;
    return j;
  }
  j["method"] =
      "one input at a time off by -u and +u on the receiver side of a noise-free twin of the run (its plan, site, "
      "epoch, star sensor, tuning and alignment), the filter run again; contribution = half the difference of the "
      "final estimates; the catalogue term as the rms over random draws";
  j["coverage_factor"] = b.coverageFactor;
  j["twin_end_s"] = b.twinEndTime;
  j["twin_stars"] = b.twinStars;
  json terms = json::array();
  for (const BudgetTerm& t : b.terms)
    terms.push_back({{"code", t.code},
                     {"name", t.name},
                     {"u", t.uText},
                     {"source", t.source},
                     {"method", t.method},
                     {"evaluated", t.evaluated},
                     {"nonlinear", t.nonlinear},
                     {"note", t.note},
                     {"contribution", perState(t.contribution)}});
  j["terms"] = terms;
  j["filter"] = {{"sigma", perState(b.filterSigma)}, {"u", perState(b.filterU1)}};
  json comb = json::object();
  for (int i = kEps; i < kNumStates; ++i) {
    json e = {{"u", b.combined[i] * stateScale(i)},
              {"U", b.expanded[i] * stateScale(i)},
              {"unit", std::string(stateUnit(i))},
              {"calibrated", b.calibrated[i]},
              {"degree", b.degree[i]}};
    comb[std::string(kStateNames[i])] = e;
  }
  j["combined"] = comb;
  json cons = json::object();
  for (int i = kEps; i < kNumStates; ++i) cons[std::string(kStateNames[i])] = b.neesConsistent[i];
  j["monte_carlo"] = {{"runs", b.monteCarloRuns},
                      {"nees", b.monteCarloRuns > 0 ? perStateRaw(b.nees) : json(nullptr)},
                      {"band", {b.neesLow, b.neesHigh}},
                      {"consistent", cons}};
  json axes = json::object();
  for (int a = 0; a < 3; ++a) axes[std::string(kStateNames[kAlpha + a])] = b.alphaConforms[a];
  j["decision"] = {{"rule", ruleName(b.rule)},
                   {"tolerance_arcsec", b.tolerance / kArcsec},
                   {"guard_band_arcsec", b.guardBand / kArcsec},
                   {"acceptance_arcsec", b.acceptance / kArcsec},
                   {"alpha", axes},
                   {"conforms", b.conforms}};
  j["wall_s"] = b.wallSeconds;
  return j;
}

std::string uncertaintyBudgetTable(const UncertaintyBudget& b) {
  if (!b.computed) return "uncertainty budget: not computed (" + b.error + ")\n";
  std::string out = fmt("uncertainty budget (standard uncertainties; U = %g u_c):\n", b.coverageFactor);
  out += fmt("  %-38s %-16s %9s %9s %9s  [arcsec]\n", "term", "u", "alpha_x", "alpha_y", "alpha_z");
  auto row = [&](const std::string& name, const std::string& u, const StateVec& v, const std::string& tail) {
    out += fmt("  %-38s %-16s %9.3g %9.3g %9.3g", name.c_str(), u.c_str(), v[kAlpha] / kArcsec, v[kAlpha + 1] / kArcsec,
               v[kAlpha + 2] / kArcsec);
    out += tail.empty() ? "\n" : "  " + tail + "\n";
  };
  row("filter", "sigma", b.filterU1, b.filterU1 == b.filterSigma ? "" : "(scaled by sqrt(NEES))");
  for (const BudgetTerm& t : b.terms) {
    if (!t.evaluated) {
      out += fmt("  %-38s %-16s %9s %9s %9s  %s\n", t.name.c_str(), t.uText.c_str(), "-", "-", "-",
                 (t.method + (t.note.empty() ? "" : ": " + t.note)).c_str());
      continue;
    }
    row(t.name, t.uText, t.contribution, t.nonlinear ? t.note : "");
  }
  row("combined u_c", "", b.combined, "");
  row(fmt("U (k = %g)", b.coverageFactor), "", b.expanded, "");
  if (b.monteCarloRuns > 0) {
    bool ok = true;
    for (int i = kEps; i < kNumStates; ++i) ok = ok && b.neesConsistent[i];
    out += fmt(
        "  Monte Carlo check, %d runs of this plan: NEES alpha %.2f %.2f %.2f, band [%.2f, %.2f] (95 %% for the nine "
        "states together): %s\n",
        b.monteCarloRuns, b.nees[kAlpha], b.nees[kAlpha + 1], b.nees[kAlpha + 2], b.neesLow, b.neesHigh,
        ok ? "consistent" : "some sigma too small (scaled)");
  }
  for (int i = kEps; i < kAlpha; ++i) {
    const std::string name(kStateNames[i]);
    if (!b.calibrated[i])
      out += fmt("  %-8s not calibrated by this run (sigma shrank %.2f-fold)\n", name.c_str(), b.degree[i]);
    else
      out +=
          fmt("  %-8s U = %.2g %s\n", name.c_str(), b.expanded[i] * stateScale(i), std::string(stateUnit(i)).c_str());
  }
  if (b.tolerance > 0) {
    std::string over;
    for (int a = 0; a < 3; ++a)
      if (!b.alphaConforms[a])
        over += fmt("%s%s U = %.2g\"", over.empty() ? "" : ", ", std::string(kStateNames[kAlpha + a]).c_str(),
                    b.expanded[kAlpha + a] / kArcsec);
    out +=
        fmt("  decision rule %s: U <= %g\"%s: %s\n", ruleName(b.rule), b.acceptance / kArcsec,
            b.guardBand > 0
                ? fmt(" (tolerance %g\" minus guard band %g\")", b.tolerance / kArcsec, b.guardBand / kArcsec).c_str()
                : "",
            b.conforms ? "met" : ("not met: " + over).c_str());
  }
  return out;
}

}  // namespace starcal
