// SPDX-License-Identifier: GPL-3.0-or-later
#include "scenario.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <erfa.h>

#include "json_util.h"
#include "sky/observe.h"
#include "units.h"

namespace starcal {

using nlohmann::json;
using namespace units;

namespace {

std::array<double, 3> arr(const Vec3& v, double scale) { return {v.x() / scale, v.y() / scale, v.z() / scale}; }
Vec3 vec(const std::array<double, 3>& a, double scale) { return Vec3(a[0], a[1], a[2]) * scale; }

const char* truthName(TruthMode m) { return m == TruthMode::Fixed ? "fixed" : "drawn"; }
const char* modeName(StarMode m) {
  switch (m) {
    case StarMode::Synthetic: return "synthetic";
    case StarMode::Boresight: return "boresight";
    case StarMode::Catalog: return "catalog";
  }
  return "?";
}
const char* modelName(MeasurementModel m) {
  return m == MeasurementModel::Relinearized ? "relinearized" : "paper_linear";
}

}  // namespace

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

double earthAngleAtEpoch(const std::string& epochUtc) {
  double u1, u2;
  parseUtc(epochUtc, u1, u2, "scenario.epoch_utc");
  double a1, a2, t1, t2;
  eraUtctai(u1, u2, &a1, &a2);
  eraTaitt(a1, a2, &t1, &t2);
  return eraGst06a(u1, u2, t1, t2);
}

void Scenario::validate() const {
  auto bad = [](const std::string& f, const std::string& why) { throw InputError("scenario." + f + ": " + why); };
  auto nonneg = [&](const Vec3& v, const char* f) {
    for (int i = 0; i < 3; ++i)
      if (!std::isfinite(v[i]) || v[i] < 0) bad(f, "expected non-negative values");
  };
  if (!(site.lat >= -M_PI / 2 && site.lat <= M_PI / 2)) bad("site.lat_deg", "expected a latitude in [-90, 90] deg");
  if (std::abs(site.lat) > 89.0 * kDeg) bad("site.lat_deg", "the ENU mechanization needs |latitude| <= 89 deg");
  if (!(site.lon >= -360 * kDeg && site.lon <= 360 * kDeg))
    bad("site.lon_deg", "expected a longitude in [-360, 360] deg");
  if (!(site.height > -1000 && site.height < 20000))
    bad("site.height_m", "expected a height between -1000 and 20000 m");
  if (!(imu.rateHz >= 1 && imu.rateHz <= 10000)) bad("imu.rate_hz", "expected 1 to 10000 Hz");
  nonneg(imu.arw, "imu.arw_deg_sqrt_h");
  nonneg(imu.vrw, "imu.vrw_ug_sqrt_hz");
  // Upper bounds: beyond them no IMU, and the filter's arithmetic overflows to NaN tables.
  auto atMost = [&](const Vec3& v, double hi, const char* f, const char* range) {
    if (!v.allFinite() || v.cwiseAbs().maxCoeff() > hi) bad(f, std::string("expected values within ") + range);
  };
  atMost(imu.gyroBias, 3600 * kDegPerHour, "imu.gyro_bias_deg_h", "+-3600 deg/h (1 deg/s)");
  atMost(imu.arw, 10 * kDegPerSqrtHour, "imu.arw_deg_sqrt_h", "10 deg/sqrt(h)");
  atMost(imu.accelBias, 1e5 * kMicroG, "imu.accel_bias_ug", "+-1e5 ug (0.1 g)");
  atMost(imu.vrw, 1e5 * kMicroGPerSqrtHz, "imu.vrw_ug_sqrt_hz", "1e5 ug/sqrt(Hz)");
  if (!(star.fieldX >= 0.01 * kDeg && star.fieldX < 60 * kDeg))
    bad("star_sensor.field_deg", "expected a width in [0.01, 60) deg");
  if (!(star.fieldY >= 0.01 * kDeg && star.fieldY < 60 * kDeg))
    bad("star_sensor.field_deg", "expected a height in [0.01, 60) deg");
  if (!(star.rateHz >= 0.001 && star.rateHz <= imu.rateHz))
    bad("star_sensor.rate_hz", "expected a rate in [0.001, imu.rate_hz] Hz");
  if (!(star.changeInterval > 0 && star.changeInterval <= 1e6))
    bad("star_sensor.change_interval_s", "expected an interval in (0, 1e6] s");
  if (!(star.noiseX > 0 && star.noiseY > 0 && star.noiseX < 3600 * kArcsec && star.noiseY < 3600 * kArcsec))
    bad("star_sensor.noise_arcsec_3sigma", "expected a positive noise below 3600 arcsec");
  if (star.installation.cwiseAbs().maxCoeff() > 20 * kDeg || !star.installation.allFinite())
    bad("star_sensor.installation_error_arcmin", "expected angles below 1200 arcmin (20 deg)");
  if (star.mode == StarMode::Boresight &&
      !(star.boresightRadius >= 0 && star.boresightRadius < 0.5 * std::min(star.fieldX, star.fieldY)))
    bad("star_sensor.boresight_radius_arcsec", "expected a radius inside the field");
  if (star.starsPerFrame < 1 || star.starsPerFrame > 50) bad("star_sensor.stars_per_frame", "expected 1 to 50");
  if (!(alphaTolerance > 0 && alphaTolerance <= 3600 * kArcsec))
    bad("verdict.alpha_tolerance_arcsec", "expected a tolerance (U, k = 2) in (0, 3600] arcsec");
  if (!sigmaTarget.allFinite() || (sigmaTarget.array() < 0).any())
    bad("verdict.sigma_targets", "expected 1-sigma targets >= 0");
  if (!misalignment.allFinite() || misalignment.cwiseAbs().maxCoeff() > 5 * kDeg)
    bad("initial_misalignment_deg", "expected angles below 5 deg (the error model is linear)");
  if (!(zeroVelocityInterval > 0 && zeroVelocityInterval <= 3600))
    bad("zero_velocity.interval_s", "expected an interval in (0, 3600] s");
  if (!(zeroVelocitySigma > 0 && zeroVelocitySigma <= 10))
    bad("zero_velocity.sigma_m_s", "expected a sigma in (0, 10] m/s");
  if (!(filter.covarianceInterval > 0 && filter.covarianceInterval <= 10))
    bad("filter.covariance_interval_s", "expected an interval in (0, 10] s");
  if (!(filter.gateChi2 >= 0 && filter.gateChi2 <= 1e6))
    bad("filter.gate_chi2", "expected 0 (off) or a threshold up to 1e6");
  if (!(filter.timeOffsetSigma > 0 && filter.timeOffsetSigma <= 10))
    bad("filter.time_offset_sigma_ms", "expected a 1-sigma in (0, 10000] ms");
  auto positive = [&](const std::optional<Vec3>& v, double hi, const char* f, const char* range) {
    if (v && !(v->allFinite() && v->minCoeff() > 0))
      bad(f, "expected positive 1-sigma values (a zero sigma would fix the state)");
    if (v && v->maxCoeff() > hi) bad(f, std::string("expected 1-sigma values up to ") + range);
  };
  positive(filter.p0Phi, 36000 * kArcsec, "filter.p0.phi_arcsec", "36000 arcsec (10 deg)");
  positive(filter.p0Dv, 100.0, "filter.p0.dv_m_s", "100 m/s");
  positive(filter.p0Eps, 3600 * kDegPerHour, "filter.p0.eps_deg_h", "3600 deg/h");
  positive(filter.p0Nabla, 1e5 * kMicroG, "filter.p0.nabla_ug", "1e5 ug");
  positive(filter.p0Alpha, 72000 * kArcsec, "filter.p0.alpha_arcsec", "72000 arcsec (20 deg)");
  if (filter.arw) {
    nonneg(*filter.arw, "filter.q.arw_deg_sqrt_h");
    atMost(*filter.arw, 10 * kDegPerSqrtHour, "filter.q.arw_deg_sqrt_h", "10 deg/sqrt(h)");
  }
  if (filter.vrw) {
    nonneg(*filter.vrw, "filter.q.vrw_ug_sqrt_hz");
    atMost(*filter.vrw, 1e5 * kMicroGPerSqrtHz, "filter.q.vrw_ug_sqrt_hz", "1e5 ug/sqrt(Hz)");
  }
  if (filter.starNoise && !(*filter.starNoise > 0 && *filter.starNoise < 3600 * kArcsec))
    bad("filter.r.star_noise_arcsec_3sigma", "expected a positive noise below 3600 arcsec");
  if (!(sky.elevationMask >= -10 * kDeg && sky.elevationMask <= 89 * kDeg))
    bad("sky.elevation_mask_deg", "expected -10 to 89 deg");
  if (!(sky.sunExclusion >= 0 && sky.sunExclusion <= 180 * kDeg)) bad("sky.sun_exclusion_deg", "expected 0 to 180 deg");
  if (!(sky.moonExclusion >= 0 && sky.moonExclusion <= 180 * kDeg))
    bad("sky.moon_exclusion_deg", "expected 0 to 180 deg");
  if (sky.sunMaxElevation && !(std::abs(*sky.sunMaxElevation) <= 90 * kDeg))
    bad("sky.sun_max_elevation_deg", "expected -90 to 90 deg");
  if (!(sky.pressureHpa == 0 || (sky.pressureHpa >= 500 && sky.pressureHpa <= 1100)))
    bad("sky.pressure_hpa", "expected 0 (no refraction) or 500 to 1100 hPa");
  if (!(sky.temperatureC >= -60 && sky.temperatureC <= 60)) bad("sky.temperature_c", "expected -60 to 60 C");
  if (!(sky.humidity >= 0 && sky.humidity <= 1)) bad("sky.humidity", "expected a fraction 0 to 1");
  if (!(sky.wavelengthUm >= 0.3 && sky.wavelengthUm <= 20)) bad("sky.wavelength_um", "expected 0.3 to 20 um");
  if (!(std::abs(sky.ut1MinusUtc) <= 0.9)) bad("sky.ut1_utc_s", "expected -0.9 to 0.9 s");
  if (!(std::abs(sky.polarX) <= 2 * kArcsec && std::abs(sky.polarY) <= 2 * kArcsec))
    bad("sky.polar_motion_arcsec", "expected values within 2 arcsec");
  if (!(sky.refreshInterval > 0 && sky.refreshInterval <= 45))
    bad("sky.refresh_interval_s", "expected an interval in (0, 45] s (star directions then stay within 1 mas)");
  if (star.mode == StarMode::Catalog && !(std::isfinite(star.magnitudeLimit) && star.magnitudeLimit < 30))
    bad("star_sensor.magnitude_limit", "expected a finite V magnitude");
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
  onlyKeys(j,
           {"schema_version",
            "name",
            "description",
            "preset",
            "site",
            "epoch_utc",
            "seed",
            "truth_mode",
            "imu",
            "star_sensor",
            "initial_misalignment_deg",
            "zero_velocity",
            "filter",
            "plan",
            "plan_file",
            "sky",
            "lsq_baseline",
            "alignment",
            "device",
            "verdict"},
           w);
  const auto ver = uintOr(j, "schema_version", w, 1);
  if (ver != 1) throw InputError(w + ".schema_version: expected 1, got " + std::to_string(ver));
  // A scenario may start from a preset and override fields; without one, missing fields take
  // the values of paper-group1.
  Scenario s = preset(has(j, "preset") ? string(j, "preset", w) : std::string("paper-group1"));
  if (!has(j, "preset")) {
    s.name = "custom";
    s.description.clear();
  }
  s.name = stringOr(j, "name", w, s.name);
  s.description = stringOr(j, "description", w, s.description);
  if (has(j, "site")) {
    const json& o = object(j.at("site"), w + ".site");
    const std::string p = w + ".site";
    onlyKeys(o, {"lon_deg", "lat_deg", "height_m"}, p);
    s.site.lon = numberOr(o, "lon_deg", p, s.site.lon / kDeg) * kDeg;
    s.site.lat = numberOr(o, "lat_deg", p, s.site.lat / kDeg) * kDeg;
    s.site.height = numberOr(o, "height_m", p, s.site.height);
  }
  s.epochUtc = stringOr(j, "epoch_utc", w, s.epochUtc);
  s.seed = uintOr(j, "seed", w, s.seed);
  if (has(j, "truth_mode")) {
    const std::string m = string(j, "truth_mode", w);
    if (m == "fixed")
      s.truth = TruthMode::Fixed;
    else if (m == "drawn")
      s.truth = TruthMode::Drawn;
    else
      fail(w + ".truth_mode", "\"fixed\" or \"drawn\"", &j.at("truth_mode"));
  }
  if (has(j, "imu")) {
    const std::string p = w + ".imu";
    const json& o = object(j.at("imu"), p);
    onlyKeys(o, {"rate_hz", "gyro_bias_deg_h", "arw_deg_sqrt_h", "accel_bias_ug", "vrw_ug_sqrt_hz"}, p);
    s.imu.rateHz = numberOr(o, "rate_hz", p, s.imu.rateHz);
    s.imu.gyroBias = vec(vec3Or(o, "gyro_bias_deg_h", p, arr(s.imu.gyroBias, kDegPerHour)), kDegPerHour);
    s.imu.arw = vec(vec3Or(o, "arw_deg_sqrt_h", p, arr(s.imu.arw, kDegPerSqrtHour)), kDegPerSqrtHour);
    s.imu.accelBias = vec(vec3Or(o, "accel_bias_ug", p, arr(s.imu.accelBias, kMicroG)), kMicroG);
    s.imu.vrw = vec(vec3Or(o, "vrw_ug_sqrt_hz", p, arr(s.imu.vrw, kMicroGPerSqrtHz)), kMicroGPerSqrtHz);
  }
  if (has(j, "star_sensor")) {
    const std::string p = w + ".star_sensor";
    const json& o = object(j.at("star_sensor"), p);
    onlyKeys(o,
             {"field_deg", "rate_hz", "change_interval_s", "installation_error_arcmin", "noise_arcsec_3sigma", "mode",
              "boresight_radius_arcsec", "stars_per_frame", "catalog", "magnitude_limit"},
             p);
    if (has(o, "field_deg")) {
      const json& f = o.at("field_deg");
      if (f.is_number())
        s.star.fieldX = s.star.fieldY = number(o, "field_deg", p) * kDeg;
      else if (f.is_array() && f.size() == 2 && f[0].is_number() && f[1].is_number()) {
        s.star.fieldX = f[0].get<double>() * kDeg;
        s.star.fieldY = f[1].get<double>() * kDeg;
      } else
        fail(p + ".field_deg", "a number or [width, height] in deg", &f);
    }
    s.star.rateHz = numberOr(o, "rate_hz", p, s.star.rateHz);
    s.star.changeInterval = numberOr(o, "change_interval_s", p, s.star.changeInterval);
    s.star.installation = vec(vec3Or(o, "installation_error_arcmin", p, arr(s.star.installation, kArcmin)), kArcmin);
    if (has(o, "noise_arcsec_3sigma")) {
      const json& f = o.at("noise_arcsec_3sigma");
      if (f.is_number())
        s.star.noiseX = s.star.noiseY = number(o, "noise_arcsec_3sigma", p) / 3.0 * kArcsec;
      else if (f.is_array() && f.size() == 2 && f[0].is_number() && f[1].is_number()) {
        s.star.noiseX = f[0].get<double>() / 3.0 * kArcsec;
        s.star.noiseY = f[1].get<double>() / 3.0 * kArcsec;
      } else
        fail(p + ".noise_arcsec_3sigma", "a number or [x, y] in arcsec (3 sigma)", &f);
    }
    if (has(o, "mode")) {
      const std::string m = string(o, "mode", p);
      if (m == "synthetic")
        s.star.mode = StarMode::Synthetic;
      else if (m == "boresight")
        s.star.mode = StarMode::Boresight;
      else if (m == "catalog")
        s.star.mode = StarMode::Catalog;
      else
        fail(p + ".mode", "\"synthetic\", \"boresight\" or \"catalog\"", &o.at("mode"));
    }
    s.star.boresightRadius = numberOr(o, "boresight_radius_arcsec", p, s.star.boresightRadius / kArcsec) * kArcsec;
    const std::uint64_t spf = uintOr(o, "stars_per_frame", p, static_cast<std::uint64_t>(s.star.starsPerFrame));
    if (spf < 1 || spf > 50) fail(p + ".stars_per_frame", "1 to 50", &o.at("stars_per_frame"));
    s.star.starsPerFrame = static_cast<int>(spf);
    if (has(o, "catalog")) {
      // A relative catalogue path is relative to the scenario file, like plan_file.
      std::string c = string(o, "catalog", p);
      if (!c.empty() && c != kBundledCatalog && std::filesystem::path(c).is_relative())
        c = (std::filesystem::path(baseDir) / c).lexically_normal().string();
      s.star.catalog = c;
    }
    s.star.magnitudeLimit = numberOr(o, "magnitude_limit", p, s.star.magnitudeLimit);
  }
  if (has(j, "alignment")) {
    const std::string a = string(j, "alignment", w);
    if (a == "given")
      s.alignment = AlignmentMode::Given;
    else if (a == "from_data")
      s.alignment = AlignmentMode::FromData;
    else
      fail(w + ".alignment", "\"given\" or \"from_data\"", &j.at("alignment"));
  }
  if (has(j, "device")) {
    const std::string p = w + ".device";
    const json& o = object(j.at("device"), p);
    onlyKeys(o, {"star_vectors"}, p);
    if (has(o, "star_vectors")) {
      const std::string v = string(o, "star_vectors", p);
      if (v == "observed")
        s.starVectors = StarVectors::Observed;
      else if (v == "astrometric")
        s.starVectors = StarVectors::Astrometric;
      else if (v == "geometric")
        s.starVectors = StarVectors::Geometric;
      else
        fail(p + ".star_vectors", "\"observed\", \"astrometric\" or \"geometric\"", &o.at("star_vectors"));
    }
  }
  if (has(j, "initial_misalignment_deg")) s.misalignment = vec(vec3(j, "initial_misalignment_deg", w), kDeg);
  if (has(j, "zero_velocity")) {
    const std::string p = w + ".zero_velocity";
    const json& o = object(j.at("zero_velocity"), p);
    onlyKeys(o, {"interval_s", "sigma_m_s"}, p);
    s.zeroVelocityInterval = numberOr(o, "interval_s", p, s.zeroVelocityInterval);
    s.zeroVelocitySigma = numberOr(o, "sigma_m_s", p, s.zeroVelocitySigma);
  }
  if (has(j, "filter")) {
    const std::string p = w + ".filter";
    const json& o = object(j.at("filter"), p);
    onlyKeys(o,
             {"measurement_model", "paper_printed_m1_sign", "p0", "q", "r", "covariance_interval_s", "gate_chi2",
              "time_offset_state", "time_offset_sigma_ms"},
             p);
    if (has(o, "measurement_model")) {
      const std::string m = string(o, "measurement_model", p);
      if (m == "relinearized")
        s.filter.model = MeasurementModel::Relinearized;
      else if (m == "paper_linear")
        s.filter.model = MeasurementModel::PaperLinear;
      else
        fail(p + ".measurement_model", "\"relinearized\" or \"paper_linear\"", &o.at("measurement_model"));
    }
    s.filter.paperPrintedM1Sign = boolOr(o, "paper_printed_m1_sign", p, s.filter.paperPrintedM1Sign);
    s.filter.covarianceInterval = numberOr(o, "covariance_interval_s", p, s.filter.covarianceInterval);
    s.filter.gateChi2 = numberOr(o, "gate_chi2", p, s.filter.gateChi2);
    if (has(o, "time_offset_state")) s.filter.timeOffsetState = boolOr(o, "time_offset_state", p, false);
    s.filter.timeOffsetSigma = numberOr(o, "time_offset_sigma_ms", p, s.filter.timeOffsetSigma * 1e3) * 1e-3;
    if (has(o, "p0")) {
      const std::string pp = p + ".p0";
      const json& q = object(o.at("p0"), pp);
      onlyKeys(q, {"phi_arcsec", "dv_m_s", "eps_deg_h", "nabla_ug", "alpha_arcsec"}, pp);
      if (has(q, "phi_arcsec")) s.filter.p0Phi = vec(vec3(q, "phi_arcsec", pp), kArcsec);
      if (has(q, "dv_m_s")) s.filter.p0Dv = vec(vec3(q, "dv_m_s", pp), 1.0);
      if (has(q, "eps_deg_h")) s.filter.p0Eps = vec(vec3(q, "eps_deg_h", pp), kDegPerHour);
      if (has(q, "nabla_ug")) s.filter.p0Nabla = vec(vec3(q, "nabla_ug", pp), kMicroG);
      if (has(q, "alpha_arcsec")) s.filter.p0Alpha = vec(vec3(q, "alpha_arcsec", pp), kArcsec);
    }
    if (has(o, "q")) {
      const std::string pp = p + ".q";
      const json& q = object(o.at("q"), pp);
      onlyKeys(q, {"arw_deg_sqrt_h", "vrw_ug_sqrt_hz"}, pp);
      if (has(q, "arw_deg_sqrt_h")) s.filter.arw = vec(vec3(q, "arw_deg_sqrt_h", pp), kDegPerSqrtHour);
      if (has(q, "vrw_ug_sqrt_hz")) s.filter.vrw = vec(vec3(q, "vrw_ug_sqrt_hz", pp), kMicroGPerSqrtHz);
    }
    if (has(o, "r")) {
      const std::string pp = p + ".r";
      const json& q = object(o.at("r"), pp);
      onlyKeys(q, {"star_noise_arcsec_3sigma"}, pp);
      if (has(q, "star_noise_arcsec_3sigma"))
        s.filter.starNoise = number(q, "star_noise_arcsec_3sigma", pp) / 3.0 * kArcsec;
    }
  }
  if (has(j, "plan") && has(j, "plan_file")) throw InputError(w + ": give plan or plan_file, not both");
  if (has(j, "plan")) s.plan = Plan::fromJson(j.at("plan"), w + ".plan");
  if (has(j, "plan_file")) {
    std::filesystem::path pf = string(j, "plan_file", w);
    if (pf.is_relative()) pf = std::filesystem::path(baseDir) / pf;
    s.plan = Plan::load(pf.string());
  }
  if (has(j, "sky")) {
    const std::string p = w + ".sky";
    const json& o = object(j.at("sky"), p);
    onlyKeys(o,
             {"elevation_mask_deg", "sun_exclusion_deg", "moon_exclusion_deg", "sun_max_elevation_deg", "pressure_hpa",
              "temperature_c", "humidity", "wavelength_um", "ut1_utc_s", "polar_motion_arcsec", "eop_file",
              "refresh_interval_s"},
             p);
    SkyConfig& k = s.sky;
    k.elevationMask = numberOr(o, "elevation_mask_deg", p, k.elevationMask / kDeg) * kDeg;
    k.sunExclusion = numberOr(o, "sun_exclusion_deg", p, k.sunExclusion / kDeg) * kDeg;
    k.moonExclusion = numberOr(o, "moon_exclusion_deg", p, k.moonExclusion / kDeg) * kDeg;
    if (auto v = optNumber(o, "sun_max_elevation_deg", p)) k.sunMaxElevation = *v * kDeg;
    k.pressureHpa = numberOr(o, "pressure_hpa", p, k.pressureHpa);
    k.temperatureC = numberOr(o, "temperature_c", p, k.temperatureC);
    k.humidity = numberOr(o, "humidity", p, k.humidity);
    k.wavelengthUm = numberOr(o, "wavelength_um", p, k.wavelengthUm);
    k.ut1MinusUtc = numberOr(o, "ut1_utc_s", p, k.ut1MinusUtc);
    if (has(o, "polar_motion_arcsec")) {
      const json& pm = o.at("polar_motion_arcsec");
      if (!(pm.is_array() && pm.size() == 2 && pm[0].is_number() && pm[1].is_number()))
        fail(p + ".polar_motion_arcsec", "[xp, yp] in arcsec", &pm);
      k.polarX = pm[0].get<double>() * kArcsec;
      k.polarY = pm[1].get<double>() * kArcsec;
    }
    if (has(o, "eop_file")) {
      std::filesystem::path ef = string(o, "eop_file", p);
      if (!ef.empty() && ef.is_relative()) ef = std::filesystem::path(baseDir) / ef;
      k.eopFile = ef.lexically_normal().string();
    }
    k.refreshInterval = numberOr(o, "refresh_interval_s", p, k.refreshInterval);
  }
  s.lsqBaseline = boolOr(j, "lsq_baseline", w, s.lsqBaseline);
  if (has(j, "verdict")) {
    const std::string p = w + ".verdict";
    const json& o = j.at("verdict");
    object(o, p);
    onlyKeys(o, {"alpha_tolerance_arcsec", "sigma_targets"}, p);
    s.alphaTolerance = numberOr(o, "alpha_tolerance_arcsec", p, s.alphaTolerance / kArcsec) * kArcsec;
    if (has(o, "sigma_targets")) {
      const std::string pt = p + ".sigma_targets";
      const json& t = o.at("sigma_targets");
      object(t, pt);
      for (auto it = t.begin(); it != t.end(); ++it) {
        const int k = stateIndex(it.key());
        if (k < 0) throw InputError(pt + "." + it.key() + ": unknown state (expected a name such as alpha_z or eps_x)");
        const double v = numberOr(t, it.key().c_str(), pt, 0.0);
        if (!(v >= 0) || !std::isfinite(v))
          throw InputError(pt + "." + it.key() + ": expected a 1-sigma target >= 0 in " + std::string(stateUnit(k)));
        s.sigmaTarget[k] = v / stateScale(k);
      }
    }
  }
  s.validate();
  return s;
}

json Scenario::toJson() const {
  json j;
  j["schema_version"] = 1;
  j["name"] = name;
  if (!description.empty()) j["description"] = description;
  j["site"] = {{"lon_deg", site.lon / kDeg}, {"lat_deg", site.lat / kDeg}, {"height_m", site.height}};
  j["epoch_utc"] = epochUtc;
  j["seed"] = seed;
  j["truth_mode"] = truthName(truth);
  j["imu"] = {{"rate_hz", imu.rateHz},
              {"gyro_bias_deg_h", arr(imu.gyroBias, kDegPerHour)},
              {"arw_deg_sqrt_h", arr(imu.arw, kDegPerSqrtHour)},
              {"accel_bias_ug", arr(imu.accelBias, kMicroG)},
              {"vrw_ug_sqrt_hz", arr(imu.vrw, kMicroGPerSqrtHz)}};
  json st = {{"field_deg", {star.fieldX / kDeg, star.fieldY / kDeg}},
             {"rate_hz", star.rateHz},
             {"change_interval_s", star.changeInterval},
             {"installation_error_arcmin", arr(star.installation, kArcmin)},
             {"noise_arcsec_3sigma", {3.0 * star.noiseX / kArcsec, 3.0 * star.noiseY / kArcsec}},
             {"mode", modeName(star.mode)},
             {"stars_per_frame", star.starsPerFrame}};
  if (star.mode == StarMode::Boresight) st["boresight_radius_arcsec"] = star.boresightRadius / kArcsec;
  if (star.mode == StarMode::Catalog) {
    st["catalog"] = star.catalog;
    st["magnitude_limit"] = star.magnitudeLimit;
  }
  j["star_sensor"] = st;
  j["initial_misalignment_deg"] = arr(misalignment, kDeg);
  if (alignment == AlignmentMode::FromData) j["alignment"] = "from_data";
  if (starVectors != StarVectors::Observed)
    j["device"] = {{"star_vectors", starVectors == StarVectors::Geometric ? "geometric" : "astrometric"}};
  j["zero_velocity"] = {{"interval_s", zeroVelocityInterval}, {"sigma_m_s", zeroVelocitySigma}};
  json f = {{"measurement_model", modelName(filter.model)},
            {"covariance_interval_s", filter.covarianceInterval},
            {"gate_chi2", filter.gateChi2}};
  if (filter.paperPrintedM1Sign) f["paper_printed_m1_sign"] = true;
  if (filter.timeOffsetState) f["time_offset_state"] = *filter.timeOffsetState;
  if (filter.timeOffsetSigma != 0.05) f["time_offset_sigma_ms"] = filter.timeOffsetSigma * 1e3;
  json p0 = json::object();
  if (filter.p0Phi) p0["phi_arcsec"] = arr(*filter.p0Phi, kArcsec);
  if (filter.p0Dv) p0["dv_m_s"] = arr(*filter.p0Dv, 1.0);
  if (filter.p0Eps) p0["eps_deg_h"] = arr(*filter.p0Eps, kDegPerHour);
  if (filter.p0Nabla) p0["nabla_ug"] = arr(*filter.p0Nabla, kMicroG);
  if (filter.p0Alpha) p0["alpha_arcsec"] = arr(*filter.p0Alpha, kArcsec);
  if (!p0.empty()) f["p0"] = p0;
  json q = json::object();
  if (filter.arw) q["arw_deg_sqrt_h"] = arr(*filter.arw, kDegPerSqrtHour);
  if (filter.vrw) q["vrw_ug_sqrt_hz"] = arr(*filter.vrw, kMicroGPerSqrtHz);
  if (!q.empty()) f["q"] = q;
  if (filter.starNoise) f["r"] = {{"star_noise_arcsec_3sigma", 3.0 * *filter.starNoise / kArcsec}};
  j["filter"] = f;
  j["plan"] = plan.toJson();
  const bool pointing = std::any_of(plan.segments.begin(), plan.segments.end(),
                                    [](const Segment& g) { return g.type == SegmentType::PointAt; });
  if (star.mode == StarMode::Catalog || pointing) {
    if (star.mode != StarMode::Catalog) j["star_sensor"]["catalog"] = star.catalog;
    json k = {{"elevation_mask_deg", sky.elevationMask / kDeg},
              {"sun_exclusion_deg", sky.sunExclusion / kDeg},
              {"moon_exclusion_deg", sky.moonExclusion / kDeg},
              {"pressure_hpa", sky.pressureHpa},
              {"temperature_c", sky.temperatureC},
              {"humidity", sky.humidity},
              {"wavelength_um", sky.wavelengthUm},
              {"ut1_utc_s", sky.ut1MinusUtc},
              {"polar_motion_arcsec", {sky.polarX / kArcsec, sky.polarY / kArcsec}},
              {"refresh_interval_s", sky.refreshInterval}};
    if (sky.sunMaxElevation) k["sun_max_elevation_deg"] = *sky.sunMaxElevation / kDeg;
    if (!sky.eopFile.empty()) k["eop_file"] = sky.eopFile;
    j["sky"] = k;
  }
  if (lsqBaseline) j["lsq_baseline"] = true;
  // Like the other optional keys, the default stays out of the JSON.
  if (alphaTolerance != kDefaultAlphaToleranceArcsec * kArcsec)
    j["verdict"] = {{"alpha_tolerance_arcsec", alphaTolerance / kArcsec}};
  if ((sigmaTarget.array() > 0).any()) {
    json t = json::object();
    for (int k = 0; k < kNumStates; ++k)
      if (sigmaTarget[k] > 0) t[std::string(kStateNames[k])] = sigmaTarget[k] * stateScale(k);
    j["verdict"]["sigma_targets"] = t;
  }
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
  return {"paper-group1", "paper-group2", "paper-group3", "paper-group4",
          "paper-group5", "paper-group6", "sky-wide",     "sky-narrow"};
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
  } else {
    std::string list;
    for (const auto& p : presetNames()) list += (list.empty() ? "" : ", ") + p;
    throw InputError("unknown preset \"" + n + "\" (expected one of: " + list + ")");
  }
  return s;
}

}  // namespace starcal
