// SPDX-License-Identifier: GPL-3.0-or-later
#include "table/table_config.h"

#include <cmath>
#include <set>

#include <nlohmann/json.hpp>

#include "error.h"
#include "json_util.h"
#include "plan.h"
#include "units.h"

namespace starcal::table {

using nlohmann::json;
using units::kArcsec;
using units::kDeg;

namespace {

bool parseAxisName(const std::string& s, Vec3& e) {
  std::string t = s;
  double sign = 1.0;
  if (!t.empty() && (t[0] == '+' || t[0] == '-')) {
    sign = t[0] == '-' ? -1.0 : 1.0;
    t = t.substr(1);
  }
  if (t == "x")
    e = sign * Vec3::UnitX();
  else if (t == "y")
    e = sign * Vec3::UnitY();
  else if (t == "z")
    e = sign * Vec3::UnitZ();
  else
    return false;
  return true;
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

}  // namespace

TableConfig TableConfig::defaults() {
  TableConfig c;
  c.settle = 2.0;
  c.accuracy = 2.0 * kArcsec;
  const char* names[2] = {"outer", "inner"};
  const char* axes[2] = {"z", "y"};
  for (int i = 0; i < 2; ++i) {
    TableAxisConfig a;
    a.name = names[i];
    a.channel = i + 1;
    parseAxisName(axes[i], a.imuAxis);
    a.imuAxisName = axes[i];
    a.maxRate = 20.0 * kDeg;
    a.maxAccel = 20.0 * kDeg;
    a.posMin = -360.0 * kDeg;
    a.posMax = 360.0 * kDeg;
    c.axes.push_back(a);
  }
  return c;
}

TableConfig TableConfig::fromJson(const json& j, const std::string& w) {
  jsonu::object(j, w);
  jsonu::onlyKeys(
      j, {"axes", "max_rate_deg_s", "max_accel_deg_s2", "position_range_deg", "settle_s", "accuracy_arcsec"}, w);
  TableConfig c;
  const TableConfig d = defaults();
  c.settle = jsonu::numberOr(j, "settle_s", w, d.settle);
  c.accuracy = jsonu::numberOr(j, "accuracy_arcsec", w, d.accuracy / kArcsec) * kArcsec;
  const double rate = jsonu::numberOr(j, "max_rate_deg_s", w, d.axes[0].maxRate / kDeg) * kDeg;
  const double accel = jsonu::numberOr(j, "max_accel_deg_s2", w, d.axes[0].maxAccel / kDeg) * kDeg;
  auto range = [](const json& o, const std::string& p, double lo, double hi, double& a, double& b) {
    if (!jsonu::has(o, "position_range_deg")) {
      a = lo;
      b = hi;
      return;
    }
    const json& v = o.at("position_range_deg");
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
      jsonu::fail(p + ".position_range_deg", "[lowest, highest] in deg", &v);
    a = v[0].get<double>() * kDeg;
    b = v[1].get<double>() * kDeg;
  };
  double lo = 0, hi = 0;
  range(j, w, d.axes[0].posMin, d.axes[0].posMax, lo, hi);
  if (!jsonu::has(j, "axes")) {
    c.axes = d.axes;
    for (auto& a : c.axes) {
      a.maxRate = rate;
      a.maxAccel = accel;
      a.posMin = lo;
      a.posMax = hi;
    }
  } else {
    const json& ax = j.at("axes");
    if (!ax.is_array()) jsonu::fail(w + ".axes", "an array of 1 to 3 axes, outermost first", &ax);
    for (std::size_t i = 0; i < ax.size(); ++i) {
      const std::string p = w + ".axes[" + std::to_string(i) + "]";
      const json& o = jsonu::object(ax[i], p);
      jsonu::onlyKeys(o, {"name", "channel", "imu_axis", "max_rate_deg_s", "max_accel_deg_s2", "position_range_deg"},
                      p);
      TableAxisConfig a;
      a.name = jsonu::stringOr(o, "name", p, "axis " + std::to_string(i + 1));
      const double ch = jsonu::numberOr(o, "channel", p, static_cast<double>(i + 1));
      if (!(ch >= 1 && ch <= 16 && ch == std::floor(ch)))
        jsonu::fail(p + ".channel", "an axis number 1 to 16", &o.at("channel"));
      a.channel = static_cast<int>(ch);
      if (!jsonu::has(o, "imu_axis"))
        jsonu::fail(p + ".imu_axis", "\"x\", \"y\", \"z\" or with a sign, \"-z\" (field is missing)");
      a.imuAxisName = jsonu::string(o, "imu_axis", p);
      if (!parseAxisName(a.imuAxisName, a.imuAxis))
        jsonu::fail(p + ".imu_axis", "\"x\", \"y\", \"z\" or with a sign, \"-z\"", &o.at("imu_axis"));
      a.maxRate = jsonu::numberOr(o, "max_rate_deg_s", p, rate / kDeg) * kDeg;
      a.maxAccel = jsonu::numberOr(o, "max_accel_deg_s2", p, accel / kDeg) * kDeg;
      range(o, p, lo, hi, a.posMin, a.posMax);
      c.axes.push_back(a);
    }
  }
  c.validate(w);
  return c;
}

void TableConfig::validate(const std::string& w) const {
  if (axes.empty() || axes.size() > 3)
    throw InputError(w + ".axes: expected 1 to 3 axes, outermost first, got " + std::to_string(axes.size()));
  if (!(std::isfinite(settle) && settle >= 0 && settle <= 600))
    throw InputError(w + ".settle_s: expected a settle time 0 to 600 s");
  if (!(std::isfinite(accuracy) && accuracy > 0 && accuracy <= 3600 * kArcsec))
    throw InputError(w + ".accuracy_arcsec: expected a position accuracy in (0, 3600] arcsec");
  std::set<int> channels;
  for (std::size_t i = 0; i < axes.size(); ++i) {
    const TableAxisConfig& a = axes[i];
    const std::string p = w + ".axes[" + std::to_string(i) + "]";
    if (!channels.insert(a.channel).second)
      throw InputError(p + ".channel: axis number " + std::to_string(a.channel) + " used twice");
    if (!(std::isfinite(a.maxRate) && a.maxRate >= 1e-3 * kDeg && a.maxRate <= 1000 * kDeg))
      throw InputError(p + ".max_rate_deg_s: expected a rate limit from 0.001 to 1000 deg/s");
    if (!(std::isfinite(a.maxAccel) && a.maxAccel >= 1e-3 * kDeg && a.maxAccel <= 1e5 * kDeg))
      throw InputError(p + ".max_accel_deg_s2: expected an acceleration limit from 0.001 to 100000 deg/s^2");
    if (!(std::isfinite(a.posMin) && std::isfinite(a.posMax) && a.posMin < a.posMax &&
          std::abs(a.posMin) <= 1e6 * kDeg && std::abs(a.posMax) <= 1e6 * kDeg))
      throw InputError(p + ".position_range_deg: expected [lowest, highest] with lowest < highest, within +-1e6 deg");
    if (!(a.posMin <= 0.0 && a.posMax >= 0.0))
      throw InputError(p + ".position_range_deg: expected a range that holds the home position 0 (got [" +
                       num(a.posMin / kDeg) + ", " + num(a.posMax / kDeg) + "] deg)");
    if (i > 0 && std::abs(a.imuAxis.dot(axes[i - 1].imuAxis)) > 0.5)
      throw InputError(p + ".imu_axis: parallel to the axis outside it (" + axes[i - 1].imuAxisName +
                       "): a gimbal's neighbouring axes must differ");
  }
}

json TableConfig::toJson() const {
  json ax = json::array();
  for (const auto& a : axes)
    ax.push_back({{"name", a.name},
                  {"channel", a.channel},
                  {"imu_axis", a.imuAxisName},
                  {"max_rate_deg_s", a.maxRate / kDeg},
                  {"max_accel_deg_s2", a.maxAccel / kDeg},
                  {"position_range_deg", json::array({a.posMin / kDeg, a.posMax / kDeg})}});
  return {{"axes", ax}, {"settle_s", settle}, {"accuracy_arcsec", accuracy / kArcsec}};
}

bool TableConfig::operator==(const TableConfig& o) const {
  auto near = [](double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(a)); };
  if (axes.size() != o.axes.size() || !near(settle, o.settle) || !near(accuracy, o.accuracy)) return false;
  for (std::size_t i = 0; i < axes.size(); ++i) {
    const auto &a = axes[i], &b = o.axes[i];
    if (a.name != b.name || a.channel != b.channel || a.imuAxisName != b.imuAxisName || !near(a.maxRate, b.maxRate) ||
        !near(a.maxAccel, b.maxAccel) || !near(a.posMin, b.posMin) || !near(a.posMax, b.posMax))
      return false;
  }
  return true;
}

Mat3 TableConfig::attitude(const Mat3& C_home, const std::vector<double>& angles) const {
  Mat3 C = C_home;
  for (std::size_t i = 0; i < axes.size(); ++i) C = C * axisAngle(axes[i].imuAxis, i < angles.size() ? angles[i] : 0.0);
  return C;
}

Vec3 TableConfig::bodyAxis(std::size_t i, const std::vector<double>& angles) const {
  Mat3 inner = Mat3::Identity();
  for (std::size_t k = i + 1; k < axes.size(); ++k)
    inner = inner * axisAngle(axes[k].imuAxis, k < angles.size() ? angles[k] : 0.0);
  return inner.transpose() * axes[i].imuAxis;
}

std::string TableConfig::axisLabel(std::size_t i) const {
  if (i >= axes.size()) return "axis ?";
  const std::string n = "axis " + std::to_string(axes[i].channel);
  return axes[i].name.empty() || axes[i].name == n ? n : n + " (" + axes[i].name + ")";
}

}  // namespace starcal::table
