// SPDX-License-Identifier: GPL-3.0-or-later
#include "sky/star_names.h"

#include <cctype>
#include <vector>

namespace starcal::sky {

namespace {

struct Named {
  const char* id;
  const char* proper;
  const char* bsc;  ///< the BSC5 name field
};

// IAU WGSN names of the BSC5 stars brighter than V 2.25 that have one (bsc5.csv ids and names).
constexpr Named kNames[] = {
    {"HR2491", "Sirius", "9 Alp CMa"},      {"HR2326", "Canopus", "Alp Car"},
    {"HR5340", "Arcturus", "16 Alp Boo"},   {"HR5459", "Rigil Kentaurus", "Alp1 Cen"},
    {"HR7001", "Vega", "3 Alp Lyr"},        {"HR1708", "Capella", "13 Alp Aur"},
    {"HR1713", "Rigel", "19 Bet Ori"},      {"HR2943", "Procyon", "10 Alp CMi"},
    {"HR472", "Achernar", "Alp Eri"},       {"HR2061", "Betelgeuse", "58 Alp Ori"},
    {"HR5267", "Hadar", "Bet Cen"},         {"HR7557", "Altair", "53 Alp Aql"},
    {"HR1457", "Aldebaran", "87 Alp Tau"},  {"HR6134", "Antares", "21 Alp Sco"},
    {"HR5056", "Spica", "67 Alp Vir"},      {"HR2990", "Pollux", "78 Bet Gem"},
    {"HR8728", "Fomalhaut", "24 Alp PsA"},  {"HR4853", "Mimosa", "Bet Cru"},
    {"HR7924", "Deneb", "50 Alp Cyg"},      {"HR4730", "Acrux", "Alp1 Cru"},
    {"HR3982", "Regulus", "32 Alp Leo"},    {"HR2618", "Adhara", "21 Eps CMa"},
    {"HR4763", "Gacrux", "Gam Cru"},        {"HR6527", "Shaula", "35 Lam Sco"},
    {"HR1790", "Bellatrix", "24 Gam Ori"},  {"HR1791", "Elnath", "112 Bet Tau"},
    {"HR3685", "Miaplacidus", "Bet Car"},   {"HR1903", "Alnilam", "46 Eps Ori"},
    {"HR8425", "Alnair", "Alp Gru"},        {"HR4905", "Alioth", "77 Eps UMa"},
    {"HR1017", "Mirfak", "33 Alp Per"},     {"HR4301", "Dubhe", "50 Alp UMa"},
    {"HR2693", "Wezen", "25 Del CMa"},      {"HR6879", "Kaus Australis", "20 Eps Sgr"},
    {"HR3307", "Avior", "Eps Car"},         {"HR5191", "Alkaid", "85 Eta UMa"},
    {"HR6553", "Sargas", "The Sco"},        {"HR2088", "Menkalinan", "34 Bet Aur"},
    {"HR6217", "Atria", "Alp TrA"},         {"HR2421", "Alhena", "24 Gam Gem"},
    {"HR7790", "Peacock", "Alp Pav"},       {"HR2294", "Mirzam", "2 Bet CMa"},
    {"HR2891", "Castor", "66 Alp Gem"},     {"HR3748", "Alphard", "30 Alp Hya"},
    {"HR617", "Hamal", "13 Alp Ari"},       {"HR424", "Polaris", "1 Alp UMi"},
    {"HR7121", "Nunki", "34 Sig Sgr"},      {"HR188", "Diphda", "16 Bet Cet"},
    {"HR1948", "Alnitak", "50 Zet Ori"},    {"HR15", "Alpheratz", "21 Alp And"},
    {"HR337", "Mirach", "43 Bet And"},      {"HR2004", "Saiph", "53 Kap Ori"},
    {"HR5288", "Menkent", "5 The Cen"},     {"HR5563", "Kochab", "7 Bet UMi"},
    {"HR6556", "Rasalhague", "55 Alp Oph"}, {"HR936", "Algol", "26 Bet Per"},
    {"HR4534", "Denebola", "94 Bet Leo"},   {"HR7796", "Sadr", "37 Gam Cyg"},
    {"HR3634", "Suhail", "Lam Vel"},        {"HR168", "Schedar", "18 Alp Cas"},
    {"HR1852", "Mintaka", "34 Del Ori"},    {"HR5793", "Alphecca", "5 Alp CrB"},
    {"HR6705", "Eltanin", "33 Gam Dra"},    {"HR8636", "Tiaki", "Bet Gru"},
};

std::string key(std::string_view s) {
  std::string k;
  for (char c : s)
    if (!std::isspace(static_cast<unsigned char>(c)))
      k += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return k;
}

const Named* byId(std::string_view id) {
  const std::string k = key(id);
  for (const Named& n : kNames)
    if (key(n.id) == k) return &n;
  return nullptr;
}

}  // namespace

std::string properName(std::string_view id) {
  const Named* n = byId(id);
  return n ? n->proper : "";
}

std::string idOfProperName(std::string_view name) {
  const std::string k = key(name);
  if (k.empty()) return "";
  for (const Named& n : kNames)
    if (key(n.proper) == k) return n.id;
  return "";
}

std::string greekDesignation(std::string_view bscName) {
  static constexpr const char* kGreek[][2] = {
      {"Alp", "α"}, {"Bet", "β"}, {"Gam", "γ"}, {"Del", "δ"}, {"Eps", "ε"}, {"Zet", "ζ"}, {"Eta", "η"}, {"The", "θ"},
      {"Iot", "ι"}, {"Kap", "κ"}, {"Lam", "λ"}, {"Mu", "μ"},  {"Nu", "ν"},  {"Xi", "ξ"},  {"Omi", "ο"}, {"Pi", "π"},
      {"Rho", "ρ"}, {"Sig", "σ"}, {"Tau", "τ"}, {"Ups", "υ"}, {"Phi", "φ"}, {"Chi", "χ"}, {"Psi", "ψ"}, {"Ome", "ω"}};
  static constexpr const char* kSup[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  // Tokens: [Flamsteed number] [Bayer letter[digit]] constellation.
  std::string s(bscName);
  std::vector<std::string> tok;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && s[i] == ' ') ++i;
    std::size_t j = i;
    while (j < s.size() && s[j] != ' ') ++j;
    if (j > i) tok.push_back(s.substr(i, j - i));
    i = j;
  }
  if (tok.empty()) return "";
  for (std::size_t t = 0; t + 1 < tok.size(); ++t) {
    std::string letter = tok[t], sup;
    while (!letter.empty() && std::isdigit(static_cast<unsigned char>(letter.back()))) {
      sup = kSup[letter.back() - '0'] + sup;
      letter.pop_back();
    }
    for (const auto& g : kGreek)
      if (letter == g[0]) return std::string(g[1]) + sup + " " + tok[t + 1];
  }
  return s.substr(s.find_first_not_of(' ') == std::string::npos ? 0 : s.find_first_not_of(' '));
}

std::string starDisplayName(std::string_view id, std::string_view bscName) {
  const Named* n = byId(id);
  const std::string designation = greekDesignation(bscName.empty() && n ? std::string_view(n->bsc) : bscName);
  std::string idText(id);
  if (idText.size() > 2 && (idText[0] == 'H' || idText[0] == 'h') && (idText[1] == 'R' || idText[1] == 'r') &&
      std::isdigit(static_cast<unsigned char>(idText[2])))
    idText = "HR " + idText.substr(2);
  if (n) return std::string(n->proper) + " (" + (designation.empty() ? "" : designation + ", ") + idText + ")";
  if (!designation.empty()) return designation + " (" + idText + ")";
  return idText;
}

}  // namespace starcal::sky
