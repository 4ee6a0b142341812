// SPDX-License-Identifier: GPL-3.0-or-later
#include "earth.h"

#include <cmath>

namespace starcal {

double normalGravity(const Site& site) {
  using namespace wgs84;
  const double s2 = std::sin(site.lat) * std::sin(site.lat);
  const double ge = 9.7803253359;
  const double k = 0.00193185265241;
  const double g0 = ge * (1.0 + k * s2) / std::sqrt(1.0 - kE2 * s2);
  const double b = kA * (1.0 - kF);
  const double m = kWie * kWie * kA * kA * b / kGM;
  const double h = site.height;
  return g0 * (1.0 - 2.0 / kA * (1.0 + kF + m - 2.0 * kF * s2) * h + 3.0 * h * h / (kA * kA));
}

Vec3 gravityN(const Site& site) { return Vec3(0.0, 0.0, -normalGravity(site)); }

Vec3 earthRateN(const Site& site) {
  return Vec3(0.0, wgs84::kWie * std::cos(site.lat), wgs84::kWie * std::sin(site.lat));
}

double radiusMeridian(double lat) {
  const double s2 = std::sin(lat) * std::sin(lat);
  return wgs84::kA * (1.0 - wgs84::kE2) / std::pow(1.0 - wgs84::kE2 * s2, 1.5);
}

double radiusPrimeVertical(double lat) {
  const double s2 = std::sin(lat) * std::sin(lat);
  return wgs84::kA / std::sqrt(1.0 - wgs84::kE2 * s2);
}

Mat3 dcmNE(const Site& site) {
  const double sl = std::sin(site.lon), cl = std::cos(site.lon);
  const double sL = std::sin(site.lat), cL = std::cos(site.lat);
  Mat3 m;
  m << -sl, cl, 0.0, -sL * cl, -sL * sl, cL, cL * cl, cL * sl, sL;
  return m;
}

Mat3 dcmEI(double A) { return rotZ(A).transpose(); }

}  // namespace starcal
