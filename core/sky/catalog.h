// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file catalog.h
/// Star catalogues: one in-memory type and readers for the formats StarCal knows.
///
/// Every position is ICRS (J2000 equinox) at epoch J2000.0. Units inside the catalogue are the
/// ones ERFA's eraAtciq wants, so a star can be handed to it as it is:
///   ra, dec      rad
///   pmRa         dRA/dt in rad/yr (the catalogues' pmRA*cos(Dec) divided by cos(Dec))
///   pmDec        dDec/dt in rad/yr
///   parallax     arcsec (0 = unknown or negligible; a negative measured parallax, as BSC5 and
///                Hipparcos list for distant stars, is read as 0: eraAtciq needs a distance)
///   rv           radial velocity, km/s, positive receding (0 = unknown)
///
/// Formats (docs/astrometry.md describes them in full):
///   - Yale Bright Star Catalogue 5th rev. ed., fixed columns (readBsc5); ids "HR<n>".
///   - StarCal star CSV (readStarCsv), for bundled and user catalogues; ids as written.
///   - KStars' ASCII stars.dat from Debian's kstars-data (readKstarsStars); ids "KS<line>".
/// Every reader throws starcal::InputError naming the file, the line, the field (and its columns
/// for fixed-column formats) and what was expected.
#include <cstddef>
#include <istream>
#include <string>
#include <string_view>
#include <vector>

namespace starcal::sky {

/// One star, ICRS J2000, in the units listed in the file comment.
struct CatalogStar {
  std::string id;         ///< unique within a catalogue: "HR7001", "HIP91262", "KS5"
  std::string name;       ///< Bayer/Flamsteed or proper name, may be empty: "3 Alp Lyr"
  double ra = 0.0;        ///< right ascension, rad, [0, 2 pi)
  double dec = 0.0;       ///< declination, rad, [-pi/2, pi/2]
  double pmRa = 0.0;      ///< dRA/dt, rad/yr (not times cos Dec)
  double pmDec = 0.0;     ///< dDec/dt, rad/yr
  double parallax = 0.0;  ///< arcsec
  double rv = 0.0;        ///< km/s, positive receding
  double vmag = 0.0;      ///< visual magnitude
};

/// A list of stars with where they came from.
struct StarCatalog {
  std::string source;  ///< file path (or the name given to a stream reader)
  std::string format;  ///< "bsc5", "csv" or "kstars"
  std::vector<CatalogStar> stars;

  std::size_t size() const { return stars.size(); }
  /// Finds a star by id, ignoring case and spaces ("HR 7001" == "hr7001"); failing that by
  /// name, ignoring case and spaces ("alp lyr" finds "3 Alp Lyr", "vega" finds "Vega").
  /// nullptr if absent. Linear search.
  const CatalogStar* find(std::string_view idOrName) const;
  /// Faintest magnitude in the catalogue (-inf when empty).
  double faintestMagnitude() const;
  /// The stars with vmag <= vmax, same source and format.
  StarCatalog brighterThan(double vmax) const;
};

/// Yale BSC5 fixed-column format (/work/shared/catalog/README.md; CDS V/50 byte-by-byte
/// description). Short lines are padded with blanks; blank parallax, proper motion or radial
/// velocity mean 0; HR number, RA, Dec and V are required. Blank lines are skipped.
StarCatalog readBsc5(const std::string& path);
StarCatalog readBsc5(std::istream& in, const std::string& sourceName);

/// StarCal star CSV. First non-comment line is the header
///   id,ra_deg,dec_deg,pmra_mas_yr,pmdec_mas_yr,parallax_mas,rv_km_s,vmag
/// optionally followed by ",name". Lines starting with '#' (after blanks) and blank lines are
/// comments. ra_deg in [0, 360), dec_deg in [-90, 90], pmra_mas_yr is pmRA*cos(Dec) in mas/yr,
/// parallax in mas (negative values are read as 0). pmra, pmdec, parallax and rv may be empty (= 0); id, ra, dec and
/// vmag are required; ids must be unique. Fields are trimmed; no quoting (names hold no commas).
StarCatalog readStarCsv(const std::string& path);
StarCatalog readStarCsv(std::istream& in, const std::string& sourceName);
/// Writes the CSV format above (with the name column); each line of headerComment is written
/// as a '#' comment. readStarCsv(writeStarCsv(c)) reproduces c to the printed precision
/// (1e-9 deg, 1e-3 mas/yr, 1e-3 mas).
void writeStarCsv(std::ostream& out, const StarCatalog& catalog, const std::string& headerComment = {});

/// Where Debian's kstars-data installs its ASCII catalogue (about 126,000 stars to V 9).
inline constexpr const char* kKstarsStarsPath = "/usr/share/kstars/stars.dat";
/// KStars stars.dat (ASCII, Hipparcos/Tycho, J2000 positions at epoch J2000). Columns, 1-based,
/// as determined from the installed file (kstars-data 3.6.2) and checked against BSC5 and
/// Hipparcos for Vega and Sirius:
///   1-9 RA hhmmss.ss, 11-19 Dec sddmmss.s, 21-29 pmRA*cos(Dec) mas/yr, 30-38 pmDec mas/yr,
///   39-45 parallax mas, 47-51 V mag, 52-56 B-V, 57-58 spectral type, 60 multiplicity,
///   61-72 optional variability, then optionally ", genetive name[, long name]".
/// The file carries no catalogue numbers: ids are "KS<line number>", the name is the long name
/// if any, else the genetive name. No radial velocities (rv = 0). '#' lines are comments.
/// GPL data (C) Jason Harris 2003, derived from Hipparcos/Tycho (public domain).
StarCatalog readKstarsStars(const std::string& path = kKstarsStarsPath);
StarCatalog readKstarsStars(std::istream& in, const std::string& sourceName);

/// Reads any of the three formats, telling them apart by content: a CSV header line starting
/// with "id,", a KStars data line (hhmmss.ss sddmmss.s), else BSC5 (HR number in columns 1-4).
StarCatalog readCatalog(const std::string& path);

/// Path of the bundled catalogue under a source tree: <sourceDir>/resources/catalog/bsc5.csv.
std::string bundledCatalogPath(const std::string& sourceDir);
/// Loads the bundled catalogue (V <= 6.5 stars of BSC5, 8404 stars) from the given path; the
/// error for a missing file says how to regenerate it (tools/make_bsc5_csv.py).
StarCatalog loadBundledCatalog(const std::string& path);

}  // namespace starcal::sky
