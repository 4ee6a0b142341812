// SPDX-License-Identifier: GPL-3.0-or-later
#include "scenario.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <erfa.h>

#include "json_util.h"
#include "options.h"
#include "sky/observe.h"
#include "sky/sky_clock.h"
#include "units.h"

namespace starcal {

using nlohmann::json;
using namespace units;

void parseUtc(const std::string& iso, double& jd1, double& jd2, const std::string& field) {
  // One UTC parser for the whole program (sky::parseUtcIso8601): the scenario, the sky command
  // and the simulated device accept the same texts.
  try {
    const sky::UtcTime t = sky::parseUtcIso8601(iso);
    jd1 = t.jd1;
    jd2 = t.jd2;
  } catch (const InputError& e) {
    throw InputError(field + ": expected a UTC time: " + e.what());
  }
}

unsigned ModelChoice::terms() const {
  unsigned t = 0;
  if (model == ImuModel::ScaleMisalignment) t |= model_term::kScaleMisalignment;
  return t;
}

double earthAngleAtEpoch(const std::string& epochUtc) {
  // A pure function of the string, and its IAU 2006/2000A nutation series costs more than a
  // third of a million instructions: every simulator (each prediction of a design search, each
  // Monte Carlo run) asks it for the same epoch, so the last answer is kept (per thread).
  thread_local std::string lastEpoch;
  thread_local double lastAngle = 0.0;
  thread_local bool haveLast = false;
  if (haveLast && epochUtc == lastEpoch) return lastAngle;
  const sky::SkyClock clock(epochUtc);
  double t1, t2;
  clock.tt(0.0, t1, t2);
  lastAngle = eraGst06a(clock.utc1(), clock.utc2(), t1, t2);
  lastEpoch = epochUtc;
  haveLast = true;
  return lastAngle;
}

namespace {

using Schema = opt::Schema<Scenario>;
// NOLINTNEXTLINE(bugprone-macro-parentheses): member is a member name, it cannot be parenthesised
#define SC_REF(T, member) [](Scenario& s) -> T& { return s.member; }

bool writesSky(const Scenario& s) {
  return s.star.mode == StarMode::Catalog ||
         std::any_of(s.plan.segments.begin(), s.plan.segments.end(),
                     [](const Segment& g) { return g.type == SegmentType::PointAt; });
}

Scenario defaults() {
  Scenario s = Scenario::preset("paper-group1");
  s.name = "custom";
  s.description.clear();
  return s;
}

/// N numbers in one key: a number (all N) or an array of N, in unit u (the whole IMU model's
/// matrices and lever arms). get/set: the N values in SI; optional fields have their own has/clear.
template <int N>
using Values = std::array<double, N>;
template <int N>
struct ArrayKey {
  std::function<Values<N>(const Scenario&)> get;
  std::function<void(Scenario&, const Values<N>&)> set;
  std::function<bool(const Scenario&)> has;  ///< optional keys: whether set (empty: always)
  std::function<void(Scenario&)> clear;      ///< optional keys: unset
};
template <int N>
opt::Field<Scenario>& arrayKey(Schema& d, const std::string& key, const ArrayKey<N>& k, const opt::Unit& u,
                               const opt::Range& r, const std::string& help, const std::string& why) {
  const std::string shape = "a number or " + std::to_string(N) + " numbers in " + u.name;
  auto toJson = [u](double v) { return u.out != 0.0 ? v * u.out : u.div * v / u.scale; };
  opt::Field<Scenario>& f = d.custom(
      key, opt::Kind::Custom, help,
      [k, u, shape](Scenario& s, const json& o, const std::string& leaf, const std::string& p,
                    const opt::Field<Scenario>&) {
        const json& v = o.at(leaf);
        Values<N> a{};
        if (v.is_number()) {
          a.fill(jsonu::number(o, leaf.c_str(), p));
        } else if (v.is_array() && v.size() == static_cast<std::size_t>(N) &&
                   std::all_of(v.begin(), v.end(), [](const json& x) { return x.is_number(); })) {
          for (int i = 0; i < N; ++i) a[static_cast<std::size_t>(i)] = v[static_cast<std::size_t>(i)].get<double>();
        } else {
          jsonu::fail(p + "." + leaf, shape, &v);
        }
        for (double& x : a) x = x / u.div * u.scale;
        k.set(s, a);
      },
      [k, toJson](const Scenario& s) -> std::optional<json> {
        if (k.has && !k.has(s)) return std::nullopt;
        const Values<N> a = k.get(s);
        json j = json::array();
        for (double x : a) j.push_back(toJson(x));
        return j;
      },
      [k](const Scenario& a, const Scenario& b) {
        const bool ha = !k.has || k.has(a), hb = !k.has || k.has(b);
        if (ha != hb) return false;
        if (!ha) return true;
        const Values<N> x = k.get(a), y = k.get(b);
        for (int i = 0; i < N; ++i)
          if (!opt::detail::near(x[static_cast<std::size_t>(i)], y[static_cast<std::size_t>(i)])) return false;
        return true;
      });
  f.unit = u;
  f.range = r;
  f.optional = static_cast<bool>(k.has);
  f.expected = why;
  f.check = [k, u, r](const Scenario& s) -> int {
    if (k.has && !k.has(s)) return 0;
    const double lo = r.lo / u.div * u.scale, hi = r.hi / u.div * u.scale;
    int worst = 0;
    for (double x : k.get(s)) {
      const int sd = opt::detail::side(x, lo, hi, r);
      if (sd < 0) return -1;
      worst = std::max(worst, sd);
    }
    return worst;
  };
  // A value inside the range unlike the default, and bad ones (a wrong shape, beyond the range).
  json sample = json::array();
  for (int i = 0; i < N; ++i) {
    const double lo = std::isfinite(r.lo) ? r.lo : -1.0, hi = std::isfinite(r.hi) ? r.hi : 1.0;
    sample.push_back(lo + (0.37 + 0.01 * i) * (hi - lo));
  }
  f.testValue(sample);
  std::vector<json> bad{"x", json::array({1.0, 2.0})};
  if (std::isfinite(r.hi)) bad.push_back(r.hi + std::max(1.0, r.hi - r.lo));
  if (std::isfinite(r.lo)) bad.push_back(r.lo - std::max(1.0, r.hi - r.lo));
  f.testBad(bad);
  return f;
}

/// The truth arrays of the whole IMU model (ImuErrors), with their element order in JSON.
ArrayKey<3> diagonalKey(Mat3 ImuErrors::*m) {
  return {[m](const Scenario& s) {
            return Values<3>{(s.imu.errors.*m)(0, 0), (s.imu.errors.*m)(1, 1), (s.imu.errors.*m)(2, 2)};
          },
          [m](Scenario& s, const Values<3>& a) {
            for (int i = 0; i < 3; ++i) (s.imu.errors.*m)(i, i) = a[static_cast<std::size_t>(i)];
          },
          {},
          {}};
}
template <int N>
ArrayKey<N> entriesKey(Mat3 ImuErrors::*m, std::array<std::pair<int, int>, N> at) {
  return {[m, at](const Scenario& s) {
            Values<N> a{};
            for (int i = 0; i < N; ++i) a[static_cast<std::size_t>(i)] = (s.imu.errors.*m)(at[i].first, at[i].second);
            return a;
          },
          [m, at](Scenario& s, const Values<N>& a) {
            for (int i = 0; i < N; ++i) (s.imu.errors.*m)(at[i].first, at[i].second) = a[static_cast<std::size_t>(i)];
          },
          {},
          {}};
}
template <int N>
ArrayKey<N> optionalKey(std::optional<Eigen::Matrix<double, N, 1>> FilterTuning::*m) {
  return {[m](const Scenario& s) {
            Values<N> a{};
            for (int i = 0; i < N; ++i) a[static_cast<std::size_t>(i)] = (*(s.filter.*m))[i];
            return a;
          },
          [m](Scenario& s, const Values<N>& a) {
            Eigen::Matrix<double, N, 1> v;
            for (int i = 0; i < N; ++i) v[i] = a[static_cast<std::size_t>(i)];
            s.filter.*m = v;
          },
          [m](const Scenario& s) { return (s.filter.*m).has_value(); }, [m](Scenario& s) { (s.filter.*m).reset(); }};
}
bool anyEntryNonZero(const Mat3& m, std::initializer_list<std::pair<int, int>> at) {
  for (const auto& [i, j] : at)
    if (m(i, j) != 0.0) return true;
  return false;
}

Schema declare() {
  using opt::closed;
  using opt::open;
  using opt::openHi;
  using opt::openLo;
  using opt::Unit;
  const Unit deg{"deg", kDeg}, arcsec{"arcsec", kArcsec}, arcmin{"arcmin", kArcmin}, s_{"s"}, none{""};
  const Unit arcsec3{"arcsec (3 sigma)", kArcsec, 3.0};
  Schema d(defaults);
  // Declared in the order of the format (unknown-key messages list the keys in this order).
  d.extraKey("schema_version");
  d.string("name", SC_REF(std::string, name), "scenario name");
  d.string("description", SC_REF(std::string, description), "one-line description").writtenIf([](const Scenario& s) {
    return !s.description.empty();
  });
  d.extraKey("preset");
  d.number("site.lon_deg", SC_REF(double, site.lon), deg, closed(-360, 360), "site longitude, east positive")
      .why("a longitude in [-360, 360] deg");
  d.number("site.lat_deg", SC_REF(double, site.lat), deg, closed(-90, 90), "site latitude (|lat| <= 89 deg)")
      .why("a latitude in [-90, 90] deg")
      .also([](const Scenario& s) {
        return std::abs(s.site.lat) > 89.0 * kDeg ? "the ENU mechanization needs |latitude| <= 89 deg" : "";
      })
      .testBad({95.0, 89.5, "x"});
  d.number("site.height_m", SC_REF(double, site.height), Unit{"m"}, open(-1000, 20000), "site height")
      .why("a height between -1000 and 20000 m");
  d.string("epoch_utc", SC_REF(std::string, epochUtc), "UTC at t = 0, ISO 8601")
      .testValue("2024-03-01T12:30:00Z")
      .testBad({"2025-13-40T99:00:00Z", 5});
  d.integer<std::uint64_t>("seed", SC_REF(std::uint64_t, seed), opt::atLeast(0), "", "random seed");
  d.enumeration<TruthMode>("truth_mode", SC_REF(TruthMode, truth),
                           {{TruthMode::Fixed, "fixed"}, {TruthMode::Drawn, "drawn"}},
                           "constant errors exactly as stated, or drawn per run");
  d.enumeration<ImuModel>("model", SC_REF(ImuModel, model.model),
                          {{ImuModel::Paper, "paper"}, {ImuModel::ScaleMisalignment, "scale_misalignment"}},
                          "the states estimated: the paper's 15, or + gyro and accelerometer scale factors and "
                          "misalignments (Kg, Ka)")
      .writtenIf([](const Scenario& s) { return s.model.model != ImuModel::Paper; });
  d.number("imu.rate_hz", SC_REF(double, imu.rateHz), Unit{"Hz"}, closed(1, 10000), "IMU sample rate")
      .why("1 to 10000 Hz");
  d.vec3("imu.gyro_bias_deg_h", SC_REF(Vec3, imu.gyroBias), Unit{"deg/h", kDegPerHour}, closed(-3600, 3600),
         "gyro bias (b frame)")
      .why("values within +-3600 deg/h (1 deg/s)");
  d.vec3("imu.arw_deg_sqrt_h", SC_REF(Vec3, imu.arw), Unit{"deg/sqrt(h)", kDegPerSqrtHour}, closed(0, 10),
         "gyro angle random walk")
      .why("values within 10 deg/sqrt(h)")
      .whyLow("non-negative values");
  d.vec3("imu.accel_bias_ug", SC_REF(Vec3, imu.accelBias), Unit{"ug", kMicroG}, closed(-1e5, 1e5),
         "accelerometer bias (b frame)")
      .why("values within +-1e5 ug (0.1 g)");
  d.vec3("imu.vrw_ug_sqrt_hz", SC_REF(Vec3, imu.vrw), Unit{"ug/sqrt(Hz)", kMicroGPerSqrtHz}, closed(0, 1e5),
         "accelerometer velocity random walk")
      .why("values within 1e5 ug/sqrt(Hz)")
      .whyLow("non-negative values");
  // Bias instability and rate random walk (issue 25): simulated only, off (0) by default, and
  // written only when on, so that the presets' JSON and their runs stay as they were.
  auto nonZero = [](const Vec3& v) { return (v.array() != 0.0).any(); };
  d.vec3("imu.gyro_bias_instability_deg_h", SC_REF(Vec3, imu.gyroBiasInstability), Unit{"deg/h", kDegPerHour},
         closed(0, 3600), "gyro bias instability B (Allan floor 0.664 B), simulated")
      .why("values within 3600 deg/h")
      .whyLow("non-negative values")
      .writtenIf([nonZero](const Scenario& s) { return nonZero(s.imu.gyroBiasInstability); });
  d.vec3("imu.accel_bias_instability_ug", SC_REF(Vec3, imu.accelBiasInstability), Unit{"ug", kMicroG}, closed(0, 1e5),
         "accelerometer bias instability B (Allan floor 0.664 B), simulated")
      .why("values within 1e5 ug")
      .whyLow("non-negative values")
      .writtenIf([nonZero](const Scenario& s) { return nonZero(s.imu.accelBiasInstability); });
  d.vec3("imu.gyro_rrw_deg_h_sqrt_h", SC_REF(Vec3, imu.gyroRrw), Unit{"deg/h/sqrt(h)", kDegPerHour / 60.0},
         closed(0, 1e4), "gyro rate random walk K (Allan +1/2 line at tau = 3 s), simulated")
      .why("values within 1e4 deg/h/sqrt(h)")
      .whyLow("non-negative values")
      .writtenIf([nonZero](const Scenario& s) { return nonZero(s.imu.gyroRrw); });
  d.vec3("imu.accel_rrw_ug_sqrt_h", SC_REF(Vec3, imu.accelRrw), Unit{"ug/sqrt(h)", kMicroG / 60.0}, closed(0, 1e6),
         "accelerometer bias random walk K (Allan +1/2 line at tau = 3 s), simulated")
      .why("values within 1e6 ug/sqrt(h)")
      .whyLow("non-negative values")
      .writtenIf([nonZero](const Scenario& s) { return nonZero(s.imu.accelRrw); });
  {
    auto& f = d.pair("imu.bias_instability_tau_s", SC_REF(double, imu.biasInstabilityTauMin),
                     SC_REF(double, imu.biasInstabilityTauMax), s_, open(0, 1e7), "[min, max] in s",
                     "correlation times of the Gauss-Markov processes of the bias instability", false);
    f.why("times in (0, 1e7) s");
    f.also([](const Scenario& s) {
       return s.imu.biasInstabilityTauMin < s.imu.biasInstabilityTauMax ? ""
                                                                        : "expected min < max (the floor spans them)";
     }).writtenIf([](const Scenario& s) { return s.imu.coloredNoise(); });
    f.testValue(json::array({2.0, 5000.0}));
  }
  {
    // The whole IMU model's errors (core/imu_model.h), written only when not zero.
    const Unit ppm{"ppm", 1e-6};
    using P = std::pair<int, int>;
    const std::array<P, 6> gyroMis{P{0, 1}, P{0, 2}, P{1, 0}, P{1, 2}, P{2, 0}, P{2, 1}};
    const std::array<P, 3> accelMis{P{1, 0}, P{2, 0}, P{2, 1}};
    arrayKey<3>(d, "imu.gyro_scale_ppm", diagonalKey(&ImuErrors::Kg), ppm, closed(-1e5, 1e5),
                "gyro scale factor errors x y z (Kg diagonal)", "values within +-1e5 ppm")
        .writtenIf([](const Scenario& s) {
          return anyEntryNonZero(s.imu.errors.Kg, {{0, 0}, {1, 1}, {2, 2}});
        });
    arrayKey<6>(d, "imu.gyro_misalignment_arcsec", entriesKey<6>(&ImuErrors::Kg, gyroMis), arcsec, closed(-3600, 3600),
                "gyro misalignments Kg_xy Kg_xz Kg_yx Kg_yz Kg_zx Kg_zy", "values within +-3600 arcsec")
        .writtenIf([](const Scenario& s) {
          return anyEntryNonZero(s.imu.errors.Kg, {{0, 1}, {0, 2}, {1, 0}, {1, 2}, {2, 0}, {2, 1}});
        });
    arrayKey<3>(d, "imu.accel_scale_ppm", diagonalKey(&ImuErrors::Ka), ppm, closed(-1e5, 1e5),
                "accelerometer scale factor errors x y z (Ka diagonal)", "values within +-1e5 ppm")
        .writtenIf([](const Scenario& s) {
          return anyEntryNonZero(s.imu.errors.Ka, {{0, 0}, {1, 1}, {2, 2}});
        });
    arrayKey<3>(d, "imu.accel_misalignment_arcsec", entriesKey<3>(&ImuErrors::Ka, accelMis), arcsec,
                closed(-3600, 3600), "accelerometer misalignments Ka_yx Ka_zx Ka_zy (Ka is lower triangular)",
                "values within +-3600 arcsec")
        .writtenIf([](const Scenario& s) {
          return anyEntryNonZero(s.imu.errors.Ka, {{1, 0}, {2, 0}, {2, 1}});
        });
  }
  {
    auto& f = d.pair("star_sensor.field_deg", SC_REF(double, star.fieldX), SC_REF(double, star.fieldY), deg,
                     openHi(0.01, 60), "a number or [width, height] in deg", "full field, width and height");
    f.check = nullptr;  // width and height have their own messages
    f.also([](const Scenario& s) -> std::string {
      if (!(s.star.fieldX >= 0.01 * kDeg && s.star.fieldX < 60 * kDeg)) return "expected a width in [0.01, 60) deg";
      if (!(s.star.fieldY >= 0.01 * kDeg && s.star.fieldY < 60 * kDeg)) return "expected a height in [0.01, 60) deg";
      return "";
    });
  }
  {
    auto& f = d.number("star_sensor.rate_hz", SC_REF(double, star.rateHz), Unit{"Hz"}, closed(0.001, 10000),
                       "star sensor frame rate (at most imu.rate_hz)");
    f.check = nullptr;  // the upper bound is the IMU rate
    f.also([](const Scenario& s) {
      return !(s.star.rateHz >= 0.001 && s.star.rateHz <= s.imu.rateHz) ? "expected a rate in [0.001, imu.rate_hz] Hz"
                                                                        : "";
    });
  }
  d.number("star_sensor.change_interval_s", SC_REF(double, star.changeInterval), s_, openLo(0, 1e6),
           "a new synthetic star at least this often")
      .why("an interval in (0, 1e6] s");
  d.vec3("star_sensor.installation_error_arcmin", SC_REF(Vec3, star.installation), arcmin, closed(-1200, 1200),
         "installation error alpha (eq. (1))")
      .why("angles below 1200 arcmin (20 deg)");
  d.pair("star_sensor.noise_arcsec_3sigma", SC_REF(double, star.noiseX), SC_REF(double, star.noiseY), arcsec3,
         open(0, 10800), "a number or [x, y] in arcsec (3 sigma)", "star sensor noise about the cross axes")
      .why("a positive noise below 3600 arcsec");
  d.enumeration<StarMode>(
      "star_sensor.mode", SC_REF(StarMode, star.mode),
      {{StarMode::Synthetic, "synthetic"}, {StarMode::Boresight, "boresight"}, {StarMode::Catalog, "catalog"}},
      "synthetic stars, stars near the boresight, or catalogue stars");
  {
    auto& f = d.number("star_sensor.boresight_radius_arcsec", SC_REF(double, star.boresightRadius), arcsec,
                       openHi(0, 108000), "boresight mode: stars within this radius (inside the field)");
    f.check = nullptr;  // checked in boresight mode only, against the field
    f.also([](const Scenario& s) {
       return s.star.mode == StarMode::Boresight &&
                      !(s.star.boresightRadius >= 0 &&
                        s.star.boresightRadius < 0.5 * std::min(s.star.fieldX, s.star.fieldY))
                  ? "expected a radius inside the field"
                  : "";
     }).writtenIf([](const Scenario& s) { return s.star.mode == StarMode::Boresight; });
    f.testValue(3600.0);
  }
  d.integer<int>("star_sensor.stars_per_frame", SC_REF(int, star.starsPerFrame), closed(1, 50), "",
                 "stars reported per frame")
      .why("1 to 50");
  d.string("star_sensor.catalog", SC_REF(std::string, star.catalog),
           "catalogue file (relative to the scenario file), or \"bundled\"")
      .writtenIf(writesSky)
      .testValue(kBundledCatalog);
  {
    auto& f = d.number("star_sensor.magnitude_limit", SC_REF(double, star.magnitudeLimit), Unit{"V mag"},
                       opt::below(30), "catalog mode: faintest V the sensor detects");
    f.check = nullptr;  // catalog mode only
    f.also([](const Scenario& s) {
       return s.star.mode == StarMode::Catalog && !(std::isfinite(s.star.magnitudeLimit) && s.star.magnitudeLimit < 30)
                  ? "expected a finite V magnitude"
                  : "";
     }).writtenIf([](const Scenario& s) { return s.star.mode == StarMode::Catalog; });
  }
  d.vec3("initial_misalignment_deg", SC_REF(Vec3, misalignment), deg, closed(-5, 5),
         "initial attitude error phi (E, N, U)")
      .why("angles below 5 deg (the error model is linear)");
  d.number("zero_velocity.interval_s", SC_REF(double, zeroVelocityInterval), s_, openLo(0, 3600),
           "time between zero-velocity references")
      .why("an interval in (0, 3600] s");
  d.number("zero_velocity.sigma_m_s", SC_REF(double, zeroVelocitySigma), Unit{"m/s"}, openLo(0, 10),
           "zero-velocity reference noise (simulated and assumed)")
      .why("a sigma in (0, 10] m/s");
  d.enumeration<MeasurementModel>(
      "filter.measurement_model", SC_REF(MeasurementModel, filter.model),
      {{MeasurementModel::Relinearized, "relinearized"}, {MeasurementModel::PaperLinear, "paper_linear"}},
      "star measurement model");
  d.boolean("filter.paper_printed_m1_sign", SC_REF(bool, filter.paperPrintedM1Sign),
            "use the sign of M1 as printed in the paper")
      .writtenIf([](const Scenario& s) { return s.filter.paperPrintedM1Sign; });
  const char* pos = "positive 1-sigma values (a zero sigma would fix the state)";
  d.optVec3("filter.p0.phi_arcsec", SC_REF(std::optional<Vec3>, filter.p0Phi), arcsec, openLo(0, 36000),
            "P0 1-sigma of phi; unset = matched to the truth")
      .why("1-sigma values up to 36000 arcsec (10 deg)")
      .whyLow(pos);
  d.optVec3("filter.p0.dv_m_s", SC_REF(std::optional<Vec3>, filter.p0Dv), Unit{"m/s"}, openLo(0, 100),
            "P0 1-sigma of dv; unset = matched to the truth")
      .why("1-sigma values up to 100 m/s")
      .whyLow(pos);
  d.optVec3("filter.p0.eps_deg_h", SC_REF(std::optional<Vec3>, filter.p0Eps), Unit{"deg/h", kDegPerHour},
            openLo(0, 3600), "P0 1-sigma of the gyro bias; unset = matched to the truth")
      .why("1-sigma values up to 3600 deg/h")
      .whyLow(pos);
  d.optVec3("filter.p0.nabla_ug", SC_REF(std::optional<Vec3>, filter.p0Nabla), Unit{"ug", kMicroG}, openLo(0, 1e5),
            "P0 1-sigma of the accelerometer bias; unset = matched to the truth")
      .why("1-sigma values up to 1e5 ug")
      .whyLow(pos);
  d.optVec3("filter.p0.alpha_arcsec", SC_REF(std::optional<Vec3>, filter.p0Alpha), arcsec, openLo(0, 72000),
            "P0 1-sigma of alpha; unset = matched to the truth")
      .why("1-sigma values up to 72000 arcsec (20 deg)")
      .whyLow(pos);
  {
    const Unit ppm{"ppm", 1e-6};
    const std::string unset = "; unset = the stated error, or a typical one (docs/formats.md)";
    d.optVec3("filter.p0.gyro_scale_ppm", SC_REF(std::optional<Vec3>, filter.p0GyroScale), ppm, openLo(0, 1e5),
              "P0 1-sigma of Kg_xx Kg_yy Kg_zz" + unset)
        .why("1-sigma values up to 1e5 ppm")
        .whyLow(pos);
    arrayKey<6>(d, "filter.p0.gyro_misalignment_arcsec", optionalKey<6>(&FilterTuning::p0GyroMisalignment), arcsec,
                openLo(0, 3600), "P0 1-sigma of Kg_xy Kg_xz Kg_yx Kg_yz Kg_zx Kg_zy" + unset,
                "positive 1-sigma values up to 3600 arcsec");
    d.optVec3("filter.p0.accel_scale_ppm", SC_REF(std::optional<Vec3>, filter.p0AccelScale), ppm, openLo(0, 1e5),
              "P0 1-sigma of Ka_xx Ka_yy Ka_zz" + unset)
        .why("1-sigma values up to 1e5 ppm")
        .whyLow(pos);
    d.optVec3("filter.p0.accel_misalignment_arcsec", SC_REF(std::optional<Vec3>, filter.p0AccelMisalignment), arcsec,
              openLo(0, 3600), "P0 1-sigma of Ka_yx Ka_zx Ka_zy" + unset)
        .why("1-sigma values up to 3600 arcsec")
        .whyLow(pos);
  }
  d.optVec3("filter.q.arw_deg_sqrt_h", SC_REF(std::optional<Vec3>, filter.arw), Unit{"deg/sqrt(h)", kDegPerSqrtHour},
            closed(0, 10), "Q: gyro ARW; unset = the simulated IMU noise")
      .why("values within 10 deg/sqrt(h)")
      .whyLow("non-negative values");
  d.optVec3("filter.q.vrw_ug_sqrt_hz", SC_REF(std::optional<Vec3>, filter.vrw), Unit{"ug/sqrt(Hz)", kMicroGPerSqrtHz},
            closed(0, 1e5), "Q: accelerometer VRW; unset = the simulated IMU noise")
      .why("values within 1e5 ug/sqrt(Hz)")
      .whyLow("non-negative values");
  d.optNumber("filter.r.star_noise_arcsec_3sigma", SC_REF(std::optional<double>, filter.starNoise), arcsec3,
              open(0, 10800), "R: star noise; unset = the simulated sensor noise")
      .why("a positive noise below 3600 arcsec");
  d.number("filter.covariance_interval_s", SC_REF(double, filter.covarianceInterval), s_, openLo(0, 10),
           "interval of the recorded covariance")
      .why("an interval in (0, 10] s");
  d.number("filter.gate_chi2", SC_REF(double, filter.gateChi2), none, closed(0, 1e6),
           "star innovation gate (2 dof); 0 = off")
      .why("0 (off) or a threshold up to 1e6");
  d.optBoolean("filter.time_offset_state", SC_REF(std::optional<bool>, filter.timeOffsetState),
               "the star-time offset state; unset = on for real data, off for simulations");
  d.number("filter.time_offset_sigma_ms", SC_REF(double, filter.timeOffsetSigma), Unit{"ms", 1e-3, 1.0, 1e3},
           openLo(0, 10000), "initial 1-sigma of the time offset")
      .why("a 1-sigma in (0, 10000] ms")
      .writtenIf([](const Scenario& s) { return s.filter.timeOffsetSigma != 0.05; });
  d.extraKey("plan");
  d.extraKey("plan_file");
  d.number("sky.elevation_mask_deg", SC_REF(double, sky.elevationMask), deg, closed(-10, 89),
           "minimum observed elevation")
      .why("-10 to 89 deg")
      .writtenIf(writesSky);
  d.number("sky.sun_exclusion_deg", SC_REF(double, sky.sunExclusion), deg, closed(0, 180), "minimum star-Sun angle")
      .why("0 to 180 deg")
      .writtenIf(writesSky);
  d.number("sky.moon_exclusion_deg", SC_REF(double, sky.moonExclusion), deg, closed(0, 180), "minimum star-Moon angle")
      .why("0 to 180 deg")
      .writtenIf(writesSky);
  d.optNumber("sky.sun_max_elevation_deg", SC_REF(std::optional<double>, sky.sunMaxElevation), deg, closed(-90, 90),
              "no stars while the Sun is above this; unset = the sensor sees by day")
      .why("-90 to 90 deg")
      .writtenIf(writesSky);
  {
    // The range of a pressure that refracts (starcal-cli sky --pressure reads it from here).
    const opt::Range refracting = closed(500, 1100);
    auto& f = d.number("sky.pressure_hpa", SC_REF(double, sky.pressureHpa), Unit{"hPa"}, refracting,
                       "pressure for refraction; 0 = no refraction");
    f.check = nullptr;  // 0, or the range
    f.also([refracting](const Scenario& s) {
       const double p = s.sky.pressureHpa;
       return !(p == 0 || (p >= refracting.lo && p <= refracting.hi))
                  ? "expected 0 (no refraction) or " + opt::rangeText(refracting) + " hPa"
                  : std::string();
     }).writtenIf(writesSky);
    f.testValue(800.0).testBad({1200.0, 300.0, -1.0, "x"});
  }
  d.number("sky.temperature_c", SC_REF(double, sky.temperatureC), Unit{"C"}, closed(-60, 60), "air temperature")
      .why("-60 to 60 C")
      .writtenIf(writesSky);
  d.number("sky.humidity", SC_REF(double, sky.humidity), none, closed(0, 1), "relative humidity")
      .why("a fraction 0 to 1")
      .writtenIf(writesSky);
  d.number("sky.wavelength_um", SC_REF(double, sky.wavelengthUm), Unit{"um"}, closed(0.3, 20),
           "effective wavelength for refraction")
      .why("0.3 to 20 um")
      .writtenIf(writesSky);
  d.number("sky.ut1_utc_s", SC_REF(double, sky.ut1MinusUtc), s_, closed(-0.9, 0.9), "UT1 - UTC (ignored with eop_file)")
      .why("-0.9 to 0.9 s")
      .writtenIf(writesSky);
  d.pair("sky.polar_motion_arcsec", SC_REF(double, sky.polarX), SC_REF(double, sky.polarY), arcsec, closed(-2, 2),
         "[xp, yp] in arcsec", "polar motion [xp, yp] (ignored with eop_file)", false)
      .why("values within 2 arcsec")
      .writtenIf(writesSky);
  d.string("sky.eop_file", SC_REF(std::string, sky.eopFile),
           "IERS finals2000A file (relative to the scenario file); empty = the values above")
      .writtenIf([](const Scenario& s) { return writesSky(s) && !s.sky.eopFile.empty(); })
      .testValue("/nonexistent/finals2000A.data");
  d.number("sky.refresh_interval_s", SC_REF(double, sky.refreshInterval), s_, openLo(0, 45),
           "simulated time between full ERFA contexts")
      .why("an interval in (0, 45] s (star directions then stay within 1 mas)")
      .writtenIf(writesSky);
  d.boolean("lsq_baseline", SC_REF(bool, lsqBaseline), "also run the least-squares estimate of alpha (group 6)")
      .writtenIf([](const Scenario& s) { return s.lsqBaseline; });
  d.enumeration<AlignmentMode>("alignment", SC_REF(AlignmentMode, alignment),
                               {{AlignmentMode::Given, "given"}, {AlignmentMode::FromData, "from_data"}},
                               "initial attitude: the truth perturbed by phi0, or coarse alignment from the data")
      .writtenIf([](const Scenario& s) { return s.alignment == AlignmentMode::FromData; });
  d.enumeration<StarVectors>("device.star_vectors", SC_REF(StarVectors, starVectors),
                             {{StarVectors::Observed, "observed"},
                              {StarVectors::Astrometric, "astrometric"},
                              {StarVectors::Geometric, "geometric"}},
                             "what the tracker's u_s already contains")
      .writtenIf([](const Scenario& s) { return s.starVectors != StarVectors::Observed; });
  d.number("verdict.alpha_tolerance_arcsec", SC_REF(double, alphaTolerance), arcsec, openLo(0, 3600),
           "tolerance on alpha: converged when U = 2 sigma is at most this on every axis")
      .why("a tolerance (U, k = 2) in (0, 3600] arcsec")
      .writtenIf(
          [](const Scenario& s) { return s.alphaTolerance != Scenario::kDefaultAlphaToleranceArcsec * kArcsec; });
  d.custom(
       "verdict.sigma_targets", opt::Kind::Custom,
       "requested final 1-sigma per state, reporting units ({\"alpha_z\": 3, ...}); 0 = none",
       [](Scenario& s, const json& o, const std::string& leaf, const std::string& p, const opt::Field<Scenario>&) {
         const std::string pt = p + "." + leaf;
         const json& t = jsonu::object(o.at(leaf), pt);
         for (auto it = t.begin(); it != t.end(); ++it) {
           const int k = stateIndex(it.key());
           if (k < 0)
             throw InputError(pt + "." + it.key() + ": unknown state (expected a name such as alpha_z or eps_x)");
           const double v = jsonu::numberOr(t, it.key().c_str(), pt, 0.0);
           if (!(v >= 0) || !std::isfinite(v))
             throw InputError(pt + "." + it.key() + ": expected a 1-sigma target >= 0 in " + std::string(stateUnit(k)));
           s.sigmaTarget[k] = v / stateScale(k);
         }
       },
       [](const Scenario& s) -> std::optional<json> {
         if (!(s.sigmaTarget.array() > 0).any()) return std::nullopt;
         json t = json::object();
         for (int k = 0; k < kNumStates; ++k)
           if (s.sigmaTarget[k] > 0) t[std::string(kStateNames[k])] = s.sigmaTarget[k] * stateScale(k);
         return t;
       },
       [](const Scenario& a, const Scenario& b) {
         for (int k = 0; k < kNumStates; ++k)
           if (std::abs(a.sigmaTarget[k] - b.sigmaTarget[k]) > 1e-15 * std::abs(a.sigmaTarget[k])) return false;
         return true;
       })
      .testValue(json{{"alpha_z", 3.0}, {"eps_x", 0.01}})
      .testBad({json{{"alpha_z", -1.0}}, json{{"alpha_q", 1.0}}, json{{"alpha_z", "x"}}, 5});
  d.enumeration<DecisionRule>(
       "verdict.decision_rule", SC_REF(DecisionRule, decisionRule),
       {{DecisionRule::SimpleAcceptance, "simple_acceptance"}, {DecisionRule::GuardBand, "guard_band"}},
       "how the tolerance is decided on the budget's U (ILAC-G8)")
      .writtenIf([](const Scenario& s) { return s.decisionRule != DecisionRule::SimpleAcceptance; });
  d.number("verdict.guard_band_arcsec", SC_REF(double, guardBand), arcsec, openHi(0, 3600),
           "guard band: with guard_band, U must be at most the tolerance minus this")
      .why("a guard band in [0, 3600) arcsec, below the tolerance")
      .also([](const Scenario& s) {
        return s.decisionRule == DecisionRule::GuardBand && !(s.guardBand < s.alphaTolerance)
                   ? "expected a guard band below verdict.alpha_tolerance_arcsec"
                   : "";
      })
      .writtenIf([](const Scenario& s) { return s.guardBand != 0.0; })
      .testValue(5.0);
  // What was calibrated, as the certificate names it.
  const auto item = [&d](const char* key, CalibrationItem Scenario::*m, const char* what) {
    const std::string k(key);
    d.string(
         k + ".model", [m](Scenario& s) -> std::string& { return (s.*m).model; }, std::string("model of the ") + what)
        .writtenIf([m](const Scenario& s) { return !(s.*m).model.empty(); });
    d.string(
         k + ".serial", [m](Scenario& s) -> std::string& { return (s.*m).serial; },
         std::string("serial number of the ") + what)
        .writtenIf([m](const Scenario& s) { return !(s.*m).serial.empty(); });
  };
  item("items.imu", &Scenario::imuItem, "IMU");
  item("items.star_sensor", &Scenario::starSensorItem, "star sensor");
  item("items.table", &Scenario::tableItem, "turntable");
  // The uncertainty budget's inputs (core/uncertainty_budget.h).
  const InputUncertainties u0;
  d.optNumber("uncertainty.catalog_position_arcsec", SC_REF(std::optional<double>, uncertainty.catalogPosition), arcsec,
              closed(0, 3600),
              "catalogue position of each star, 1-sigma per axis; unset = 0 for synthetic stars, 0.4 for a catalogue")
      .why("a 1-sigma in [0, 3600] arcsec");
  d.number("uncertainty.time_offset_ms", SC_REF(double, uncertainty.timeOffset), Unit{"ms", 1e-3, 1.0, 1e3},
           closed(0, 10000), "star minus IMU time, 1-sigma, when the time-offset state is off")
      .why("a 1-sigma in [0, 10000] ms")
      .writtenIf([u0](const Scenario& s) { return s.uncertainty.timeOffset != u0.timeOffset; });
  d.optNumber("uncertainty.time_reference_ms", SC_REF(std::optional<double>, uncertainty.timeReference),
              Unit{"ms", 1e-3, 1.0, 1e3}, closed(0, 1e6),
              "absolute time of the data (UTC), 1-sigma; unset = TIME_SYNC's stated accuracy, 1000 without it, 1 for a "
              "simulation")
      .why("a 1-sigma in [0, 1e6] ms");
  d.number("uncertainty.refraction_fraction", SC_REF(double, uncertainty.refraction), none, closed(0, 1),
           "relative 1-sigma of the refraction the model applies")
      .why("a fraction 0 to 1")
      .writtenIf([u0](const Scenario& s) { return s.uncertainty.refraction != u0.refraction; });
  d.number("uncertainty.sensor_scale_ppm", SC_REF(double, uncertainty.sensorScale), Unit{"ppm", 1e-6, 1.0, 1e6},
           closed(0, 1e5), "star sensor plate scale (focal length), relative 1-sigma")
      .why("a 1-sigma in [0, 1e5] ppm")
      .writtenIf([u0](const Scenario& s) { return s.uncertainty.sensorScale != u0.sensorScale; });
  d.number("uncertainty.latitude_arcsec", SC_REF(double, uncertainty.latitude), arcsec, closed(0, 3600),
           "site latitude with the deflection of the vertical, 1-sigma")
      .why("a 1-sigma in [0, 3600] arcsec")
      .writtenIf([u0](const Scenario& s) { return s.uncertainty.latitude != u0.latitude; });
  d.number("uncertainty.longitude_arcsec", SC_REF(double, uncertainty.longitude), arcsec, closed(0, 3600),
           "site longitude with the deflection of the vertical, 1-sigma")
      .why("a 1-sigma in [0, 3600] arcsec")
      .writtenIf([u0](const Scenario& s) { return s.uncertainty.longitude != u0.longitude; });
  d.number("uncertainty.height_m", SC_REF(double, uncertainty.height), Unit{"m"}, closed(0, 10000),
           "site height, 1-sigma")
      .why("a 1-sigma in [0, 10000] m")
      .writtenIf([u0](const Scenario& s) { return s.uncertainty.height != u0.height; });
  d.number("uncertainty.gravity_ug", SC_REF(double, uncertainty.gravity), Unit{"ug", kMicroG}, closed(0, 1e5),
           "local gravity against the normal gravity the filter uses, 1-sigma")
      .why("a 1-sigma in [0, 1e5] ug")
      .writtenIf([u0](const Scenario& s) { return s.uncertainty.gravity != u0.gravity; });
  d.custom(
       "table", opt::Kind::Custom,
       "the motion table: axes (outermost first: imu_axis, channel, name), max_rate_deg_s, max_accel_deg_s2, "
       "position_range_deg, settle_s, accuracy_arcsec (docs/table.md)",
       [](Scenario& s, const json& o, const std::string& leaf, const std::string& p, const opt::Field<Scenario>&) {
         s.table = table::TableConfig::fromJson(o.at(leaf), p + "." + leaf);
       },
       [](const Scenario& s) -> std::optional<json> {
         if (!s.table) return std::nullopt;
         return s.table->toJson();
       },
       [](const Scenario& a, const Scenario& b) {
         return a.table.has_value() == b.table.has_value() && (!a.table || *a.table == *b.table);
       })
      .testValue(json{{"axes", json::array({json{{"imu_axis", "z"}, {"name", "outer"}}, json{{"imu_axis", "-x"}}})},
                      {"max_rate_deg_s", 12.5},
                      {"settle_s", 1.5}})
      .testBad({json{{"axes", json::array()}}, json{{"settle_s", -1.0}}, json{{"bogus", 1}},
                json{{"axes", json::array({json{{"imu_axis", "q"}}})}}, 5});
  return d;
}
#undef SC_REF

}  // namespace

const opt::Schema<Scenario>& Scenario::schema() {
  static const Schema s = declare();
  return s;
}

std::string Scenario::print() const { return schema().print(*this, "scenario"); }

void Scenario::validate() const {
  schema().validate(*this, "scenario");
  double u1, u2;
  parseUtc(epochUtc, u1, u2, "scenario.epoch_utc");
  try {
    plan.validate();
  } catch (const InputError& e) {
    throw InputError(std::string("scenario.") + e.what());
  }
}

Scenario Scenario::fromJson(const json& j, const std::string& w, const std::string& baseDir) {
  using namespace jsonu;
  object(j, w);
  const auto ver = uintOr(j, "schema_version", w, 1);
  if (ver != 1) throw InputError(w + ".schema_version: expected 1, got " + std::to_string(ver));
  // A scenario may start from a preset and override fields; without one, missing fields take
  // the values of paper-group1.
  Scenario s = has(j, "preset") ? preset(string(j, "preset", w)) : defaults();
  // Every declared key (core/options.h, declare() above).
  schema().read(s, j, w);
  // Paths relative to the scenario file, like plan_file.
  if (has(j, "star_sensor") && has(j.at("star_sensor"), "catalog")) {
    const std::string c = s.star.catalog;
    if (!c.empty() && c != kBundledCatalog && std::filesystem::path(c).is_relative())
      s.star.catalog = (std::filesystem::path(baseDir) / c).lexically_normal().string();
  }
  if (has(j, "sky") && has(j.at("sky"), "eop_file")) {
    std::filesystem::path ef = s.sky.eopFile;
    if (!ef.empty() && ef.is_relative()) ef = std::filesystem::path(baseDir) / ef;
    s.sky.eopFile = ef.lexically_normal().string();
  }
  if (has(j, "plan") && has(j, "plan_file")) throw InputError(w + ": give plan or plan_file, not both");
  if (has(j, "plan")) s.plan = Plan::fromJson(j.at("plan"), w + ".plan");
  if (has(j, "plan_file")) {
    std::filesystem::path pf = string(j, "plan_file", w);
    if (pf.is_relative()) pf = std::filesystem::path(baseDir) / pf;
    s.plan = Plan::load(pf.string());
  }
  s.validate();
  return s;
}

json Scenario::toJson() const {
  json j = schema().write(*this);
  j["schema_version"] = 1;
  j["plan"] = plan.toJson();
  return j;
}

Scenario Scenario::load(const std::string& path) {
  const json j = jsonu::readFile(path);
  const std::string base = std::filesystem::path(path).parent_path().string();
  try {
    return fromJson(j, "scenario", base.empty() ? "." : base);
  } catch (const InputError& e) {
    const std::string m = e.what();
    if (m.rfind(path, 0) == 0) throw;
    throw InputError(path + ": " + m);
  }
}

void Scenario::save(const std::string& path) const { jsonu::writeFileAtomic(path, toJson().dump(2) + "\n"); }

std::vector<std::string> Scenario::presetNames() {
  return {"paper-group1", "paper-group2", "paper-group3", "paper-group4",    "paper-group5",
          "paper-group6", "sky-wide",     "sky-narrow",   "imu-19-position", "imu-hand-mount"};
}

std::string Scenario::presetDescription(const std::string& n) {
  if (n == "paper-group1") return "wide 10x10 deg field, a new random star every 15 s (Table 1, group 1)";
  if (n == "paper-group2") return "narrow 1x1 deg field, stars off the boresight (group 2)";
  if (n == "paper-group3") return "narrow 1x1 deg field, star within 10 arcsec of the boresight (group 3)";
  if (n == "paper-group4") return "group 1 with gyro bias 0.003 deg/h and ARW 0.0005 deg/sqrt(h) (group 4)";
  if (n == "paper-group5") return "group 1 with star noise 15 arcsec (3 sigma) (group 5)";
  if (n == "paper-group6") return "group 1 plus the least-squares estimate of alpha (group 6 reference method)";
  if (n == "sky-wide")
    return "real sky: bundled V<=6.5 catalogue, 10x10 deg field, 3 brightest stars per frame, 2025-06-15 14:00 UTC at "
           "the paper site, dwells pointed at Vega, Arcturus, Alioth and Rasalhague";
  if (n == "sky-narrow")
    return "real sky: bundled V<=6.5 catalogue, 1x1 deg field, brightest star in the field, 2025-06-15 14:00 UTC at "
           "the "
           "paper site, 60 s dwells pointed at bright stars (a zenith dwell first: empty frames)";
  if (n == "imu-19-position")
    return "whole IMU model (scale_misalignment): PSINS-style 19 positions on a two-axis table, 18 turns of 90 deg "
           "at 9 deg/s (stars tracked through them), 40 s dwells, group 1 sensors";
  if (n == "imu-hand-mount")
    return "whole IMU model (scale_misalignment): a hand-turned mount, 6 turns of 90 or 180 deg at 10 deg/s, 120 s "
           "dwells, group 1 sensors";
  return "";
}

Scenario Scenario::preset(const std::string& n) {
  Scenario s;
  s.name = n;
  s.description = presetDescription(n);
  // Section 3: 108.9 E, 34.2 N, 400 m; initial attitude (0, 0, 0); 100 Hz; 1 Hz; 1000 s.
  s.site = Site{108.9 * kDeg, 34.2 * kDeg, 400.0};
  s.imu.rateHz = 100.0;
  // Table 1, group 1. Read as: gyro bias 0.01 deg/h; ARW 0.005 deg/sqrt(h) (printed "deg/h^-1");
  // accelerometer bias 50 ug; VRW 10 ug/sqrt(Hz) (printed "ug*sqrt(s)"); star sensor 3" (3 sigma);
  // installation error (10, 10, 20) arcmin (printed as degrees); misalignment (0.01, 0.01, 0.05) deg.
  s.imu.gyroBias = Vec3::Constant(0.01 * kDegPerHour);
  s.imu.arw = Vec3::Constant(0.005 * kDegPerSqrtHour);
  s.imu.accelBias = Vec3::Constant(50.0 * kMicroG);
  s.imu.vrw = Vec3::Constant(10.0 * kMicroGPerSqrtHz);
  s.star.fieldX = s.star.fieldY = 10.0 * kDeg;
  s.star.rateHz = 1.0;
  s.star.changeInterval = 15.0;
  s.star.installation = Vec3(10.0, 10.0, 20.0) * kArcmin;
  s.star.noiseX = s.star.noiseY = 1.0 * kArcsec;
  s.star.mode = StarMode::Synthetic;
  s.misalignment = Vec3(0.01, 0.01, 0.05) * kDeg;
  s.plan = Plan::paperDefault();
  if (n == "paper-group1") {
  } else if (n == "paper-group2") {
    s.star.fieldX = s.star.fieldY = 1.0 * kDeg;
  } else if (n == "paper-group3") {
    s.star.fieldX = s.star.fieldY = 1.0 * kDeg;
    s.star.mode = StarMode::Boresight;
    s.star.boresightRadius = 10.0 * kArcsec;
  } else if (n == "paper-group4") {
    s.imu.gyroBias = Vec3::Constant(0.003 * kDegPerHour);
    s.imu.arw = Vec3::Constant(0.0005 * kDegPerSqrtHour);
  } else if (n == "paper-group5") {
    s.star.noiseX = s.star.noiseY = 5.0 * kArcsec;
  } else if (n == "paper-group6") {
    s.lsqBaseline = true;
  } else if (n == "sky-wide" || n == "sky-narrow") {
    // Catalogue stars at a real epoch: everything else as group 1. Full ERFA model, no
    // refraction (the simulated sensor and the filter use the same r_n, so refraction would only
    // move the stars), Sun and Moon below the horizon at 14:00 UTC (22:00 local time).
    const bool wide = n == "sky-wide";
    s.star.mode = StarMode::Catalog;
    s.star.catalog = kBundledCatalog;
    s.star.magnitudeLimit = 6.5;
    s.star.fieldX = s.star.fieldY = (wide ? 10.0 : 1.0) * kDeg;
    s.star.starsPerFrame = wide ? 3 : 1;
    s.epochUtc = "2025-06-15T14:00:00Z";
    // Stars high in the sky at that epoch (starcal-cli sky --utc 2025-06-15T14:00:00Z):
    // Arcturus HR5340 az 210 el 73, Vega HR7001 az 67 el 45, Alioth HR4905 az 326 el 61,
    // Rasalhague HR6556 az 110 el 47, Alkaid HR5191 az 327 el 71, Alphecca HR5793 az 126 el 78.
    auto hold = [](double d) {
      Segment g;
      g.type = SegmentType::Hold;
      g.duration = d;
      return g;
    };
    auto point = [](const char* star, double rateDeg, double accelDeg) {
      Segment g;
      g.type = SegmentType::PointAt;
      g.star = star;
      g.maxRate = rateDeg * kDeg;
      g.maxAccel = accelDeg * kDeg;
      return g;
    };
    Plan p;
    if (wide) {
      // Vega first: a first turn of 45 deg separates phi_U from alpha_z at once. (Starting with
      // the 17 deg turn to Arcturus leaves 3 of 30 Monte Carlo runs with an 80" phi_U/alpha_z
      // error at a 5" sigma: the filter's multi-star update after a small first turn; see
      // docs/astrometry.md.)
      p.segments = {hold(100.0), point("HR7001", 5.0, 2.0), hold(200.0), point("HR5340", 5.0, 2.0),
                    hold(200.0), point("HR4905", 5.0, 2.0), hold(200.0), point("HR6556", 5.0, 2.0),
                    hold(200.0)};
    } else {
      // A narrow field loses its star within a minute or two as the sky turns (15"/s), so the
      // plan re-points every 60 s.
      p.segments = {hold(60.0)};
      for (const char* star : {"HR5340", "HR7001", "HR4905", "HR6556", "HR5191", "HR5793", "HR5340", "HR7001", "HR4905",
                               "HR6556", "HR5191", "HR5793"}) {
        p.segments.push_back(point(star, 5.0, 2.0));
        p.segments.push_back(hold(60.0));
      }
    }
    s.plan = p;
  } else if (n == "imu-19-position" || n == "imu-hand-mount") {
    // The whole IMU model (docs/observability.md, "Which motion shows which IMU term"): every body
    // axis turned about (Kg's columns) and pointed up and down (Ka's), the turns measured by the
    // stars before and after them. Group 1's sensors and synthetic star field (docs/results.md).
    s.model.model = ImuModel::ScaleMisalignment;
    // A stated IMU (the simulator's truth; the filter's initial sigma is each error's magnitude):
    // scale factors 60 to 200 ppm, misalignments 20 to 50 arcsec.
    s.imu.errors.Kg << 100e-6, 30 * kArcsec, -20 * kArcsec, 40 * kArcsec, -200e-6, 25 * kArcsec, -35 * kArcsec,
        50 * kArcsec, 150e-6;
    s.imu.errors.Ka << 80e-6, 0.0, 0.0, 30 * kArcsec, -120e-6, 0.0, -40 * kArcsec, 25 * kArcsec, 60e-6;
    const bool table = n == "imu-19-position";
    const double rate = (table ? 9.0 : 10.0) * kDeg, dwell = table ? 40.0 : 120.0;
    std::vector<std::pair<const char*, double>> turns;  // body axis, deg
    if (table) {
      // PSINS' 19-position scheme turns the IMU through 90 deg steps about each axis so that each
      // axis points up and down; here 4 turns about x, y and z each (each axis's gravity through
      // +1, 0, -1, 0 g and 360 deg about it), then x +90, 4 turns about the now horizontal z (gravity
      // along x and y both ways) and x -90 back: 18 turns, 19 positions. 9 deg/s keeps a star in
      // the 10 deg field from frame to frame (checkFastRotations).
      for (const char* a : {"x", "y", "z"})
        for (int k = 0; k < 4; ++k) turns.emplace_back(a, 90.0);
      turns.emplace_back("x", 90.0);
      for (int k = 0; k < 4; ++k) turns.emplace_back("z", 90.0);
      turns.emplace_back("x", -90.0);
    } else {
      // A fixture turned by hand about its faces: half turns about z, x and z, a quarter about y,
      // a half about z, a quarter about x.
      turns = {{"z", 180.0}, {"x", 180.0}, {"z", 180.0}, {"y", 90.0}, {"z", 180.0}, {"x", 90.0}};
    }
    Plan p;
    Segment h;
    h.type = SegmentType::Hold;
    h.duration = dwell;
    p.segments.push_back(h);
    for (const auto& [axis, deg] : turns) {
      Segment r;
      r.type = SegmentType::Rotate;
      r.axisName = axis;
      r.axis = axis[0] == 'x' ? Vec3::UnitX() : axis[0] == 'y' ? Vec3::UnitY() : Vec3::UnitZ();
      r.rate = std::copysign(rate, deg);
      r.duration = std::abs(deg) * kDeg / rate;
      r.label = std::string(axis) + (deg > 0 ? " +" : " ") + std::to_string(static_cast<int>(deg)) + " deg";
      p.segments.push_back(r);
      p.segments.push_back(h);
    }
    s.plan = p;
  } else {
    std::string list;
    for (const auto& p : presetNames()) list += (list.empty() ? "" : ", ") + p;
    throw InputError("unknown preset \"" + n + "\" (expected one of: " + list + ")");
  }
  return s;
}

}  // namespace starcal
