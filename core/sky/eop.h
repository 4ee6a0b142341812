// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file eop.h
/// Earth orientation parameters (UT1-UTC and polar motion) from IERS Bulletin A, as the
/// IERS Rapid Service/Prediction Centre distributes it in the fixed-column file
/// finals2000A.data (also finals2000A.daily / .all; same columns, IAU 2000 nutation).
///
/// Columns used (1-based, inclusive; readme.finals2000A):
///   1-2 year (2 digits), 3-4 month, 5-6 day, 8-15 MJD (UTC, F8.2),
///   17 flag I (IERS) / P (prediction) for polar motion,
///   19-27 Bulletin A PM-x (arcsec, F9.6), 38-46 PM-y (arcsec, F9.6),
///   58 flag I / P for UT1-UTC, 59-68 Bulletin A UT1-UTC (s, F10.7).
/// Other columns (errors, LOD, nutation offsets, Bulletin B) are ignored. Rows whose
/// Bulletin A polar motion or UT1-UTC is blank (the far future at the end of the file) are
/// skipped; the table covers the rows that have both.
///
/// Interpolation is linear in MJD. UT1-UTC jumps by 1 s at a leap second, so UT1-TAI (smooth)
/// is interpolated and TAI-UTC (ERFA's eraDat) put back at the requested date.
#include <istream>
#include <string>
#include <vector>

namespace starcal::sky {

/// Earth orientation at one instant.
struct EarthOrientation {
  double dut1 = 0.0;  ///< UT1-UTC, s
  double xp = 0.0;    ///< polar motion x, rad
  double yp = 0.0;    ///< polar motion y, rad
};

/// One row of the table (or an interpolated value).
struct EopRow {
  double mjd = 0.0;        ///< MJD in UTC
  EarthOrientation eo;     ///< values at mjd
  bool predicted = false;  ///< true if either quantity is a prediction ('P')
};

class EopTable {
 public:
  /// Parses finals2000A-format text. Throws InputError naming file, line and field; rows must
  /// have increasing MJD; a file without any usable row is an error.
  static EopTable parseFinals2000A(std::istream& in, const std::string& sourceName);
  static EopTable readFinals2000A(const std::string& path);

  /// Values at mjdUtc, linearly interpolated between the two neighbouring rows. Throws
  /// InputError when mjdUtc is outside [firstMjd, lastMjd] (naming the date and the file's span)
  /// or between two rows more than 5 days apart.
  EopRow at(double mjdUtc) const;

  double firstMjd() const { return rows_.front().mjd; }
  double lastMjd() const { return rows_.back().mjd; }
  const std::vector<EopRow>& rows() const { return rows_; }
  const std::string& source() const { return source_; }

 private:
  std::string source_;
  std::vector<EopRow> rows_;
};

}  // namespace starcal::sky
