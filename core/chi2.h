// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file chi2.h
/// Chi-square helpers of the verdict, the uncertainty budget and the noise intervals (exposed for
/// tests): the regularized lower incomplete gamma P(a, x), the chi-square CDF, the standard normal
/// quantile and the Wilson-Hilferty chi-square quantile; and the coverage factor of every U.

namespace starcal {

/// Coverage factor of the expanded uncertainty U = k sigma in every result StarCal reports.
inline constexpr double kCoverageFactor = 2.0;

double regularizedGammaP(double a, double x);
double chi2Cdf(double x, double dof);
double normalQuantile(double p);
double chi2Quantile(double p, double dof);

}  // namespace starcal
