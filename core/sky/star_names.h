// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file star_names.h
/// Names an operator knows a bright star by: the IAU (WGSN) proper name of the brightest stars of
/// the bundled Yale BSC5 (Vega, Arcturus, ...), and the Bayer designation written with Greek
/// letters ("3 Alp Lyr" -> "α Lyr"). A compiled-in table of 64 stars (V < 2.25), keyed by BSC
/// id ("HR7001"); strings are UTF-8.
#include <string>
#include <string_view>

namespace starcal::sky {

/// "Vega" for "HR7001" (ignoring case and spaces: "hr 7001"); "" when the table has none.
std::string properName(std::string_view id);
/// The BSC id of a proper name ("vega", ignoring case and spaces), or "".
std::string idOfProperName(std::string_view name);
/// A BSC name field ("3 Alp Lyr", "Alp1 Cen", "33 Psc") with the Bayer letter in Greek: "α Lyr",
/// "α¹ Cen"; a Flamsteed-only name stays ("33 Psc"); "" stays "".
std::string greekDesignation(std::string_view bscName);
/// What to show for a star: "Vega (α Lyr, HR 7001)", "α Cas (HR 168)" when it has no proper name,
/// "HR 5958" when it has neither. bscName: the catalogue's name field; "" = take it from the
/// table (proper-named stars only). A non-HR id is shown as it is.
std::string starDisplayName(std::string_view id, std::string_view bscName = {});

}  // namespace starcal::sky
