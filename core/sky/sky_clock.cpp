// SPDX-License-Identifier: GPL-3.0-or-later
#include "sky/sky_clock.h"

#include <cmath>

#include <erfa.h>

#include "error.h"
#include "sky/observe.h"

namespace starcal::sky {

SkyClock::SkyClock(const std::string& epochUtc, const std::string& field) {
  try {
    const UtcTime u = parseUtcIso8601(epochUtc);
    utc1_ = u.jd1;
    utc2_ = u.jd2;
  } catch (const InputError& e) {
    throw InputError(field + ": expected a UTC time: " + e.what());  // as parseUtc (scenario.h) says it
  }
  eraUtctai(utc1_, utc2_, &tai1_, &tai2_);
}

void SkyClock::utc(double t, double& d1, double& d2) const { eraTaiutc(tai1_, tai2_ + t / 86400.0, &d1, &d2); }

void SkyClock::tt(double t, double& d1, double& d2) const { eraTaitt(tai1_, tai2_ + t / 86400.0, &d1, &d2); }

std::int64_t SkyClock::epochTaiNs() const { return taiNsFromUtcJd(utc1_, utc2_); }

std::int64_t taiNsFromUtcJd(double utc1, double utc2) {
  double t1 = 0, t2 = 0;
  eraUtctai(utc1, utc2, &t1, &t2);
  // Whole days and fractions separately: (t1 - 2440587.5) + t2 in one double loses 0.3 us.
  const double d = t1 - 2440587.5, fd = std::floor(d), ft = std::floor(t2);
  const double frac = (d - fd) + (t2 - ft);
  const std::int64_t us = static_cast<std::int64_t>(fd + ft) * 86'400'000'000LL + std::llround(frac * 86'400'000'000.0);
  return us * 1000;
}

}  // namespace starcal::sky
