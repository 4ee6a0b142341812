// SPDX-License-Identifier: GPL-3.0-or-later
// `starcal-cli sky` end to end through runSkyCommand: exit codes, text and JSON output.
#include <QTemporaryDir>
#include <QtTest>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/cli_sky.h"
#include "error.h"
#include "scenario.h"
#include "sky_test_util.h"

using nlohmann::json;
using namespace skytest;

namespace {

struct Run {
  int code = -1;
  std::string out, err;
};

Run sky(std::vector<std::string> args) {
  std::ostringstream o, e;
  Run r;
  r.code = starcal::cli::runSkyCommand(args, o, e, bundledPath());
  r.out = o.str();
  r.err = e.str();
  return r;
}

const std::vector<std::string> kVega = {"--site", "108.9,34.2,400", "--utc", "2025-06-15T14:00:00Z",
                                        "--star", "HR7001"};

std::vector<std::string> operator+(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

json readJson(const std::string& path) {
  std::ifstream in(path);
  return json::parse(in);
}

}  // namespace

class TestSkyCli : public QObject {
  Q_OBJECT
 private slots:
  void vegaJson() {
    QTemporaryDir dir;
    const std::string p = dir.path().toStdString() + "/vega.json";
    const Run r = sky(std::vector<std::string>{"sky"} + kVega + std::vector<std::string>{"--json", p});
    QVERIFY2(r.code == 0, r.err.c_str());
    QVERIFY2(r.out.find("66.958") != std::string::npos, r.out.c_str());
    const json j = readJson(p);
    for (const char* k : {"star", "azimuth_deg", "elevation_deg", "enu"}) QVERIFY2(j.contains(k), k);
    QCOMPARE(j["star"].get<std::string>(), std::string("HR7001"));
    QCOMPARE_LE(std::abs(j["azimuth_deg"].get<double>() - 66.9584), 1e-4);
    QCOMPARE_LE(std::abs(j["elevation_deg"].get<double>() - 45.1088), 1e-4);
    QCOMPARE(j["enu"].size(), std::size_t(3));
    QVERIFY(!j["refraction"].get<bool>());
  }

  void vegaRefracted() {
    const Run r = sky(kVega + std::vector<std::string>{"--pressure", "966", "--temperature", "20", "--humidity", "0.5",
                                                       "--wavelength", "0.7", "--json", "-"});
    QVERIFY2(r.code == 0, r.err.c_str());
    const json j = json::parse(r.out.substr(r.out.find('{')));
    QCOMPARE_LE(std::abs(j["elevation_deg"].get<double>() - 45.1235), 1e-4);
    QVERIFY(j["refraction"].get<bool>());
  }

  void usageErrors() {
    const std::vector<std::vector<std::string>> cases = {
        {},
        {"--utc", "2025-06-15T14:00:00Z"},
        kVega + std::vector<std::string>{"--bogus", "1"},
        {"--site", "108.9,34.2", "--utc", "2025-06-15T14:00:00Z"},
        {"--site", "a,b,c", "--utc", "2025-06-15T14:00:00Z"},
        kVega + std::vector<std::string>{"--pressure", "966"},
        kVega + std::vector<std::string>{"--temperature", "20"},
        kVega + std::vector<std::string>{"--boresight", "10,20"},
        kVega + std::vector<std::string>{"--field-deg", "1,1", "--boresight", "10,20"},
        {"--site", "108.9,34.2,400", "--utc", "2025-06-15T14:00:00Z", "--field-deg", "1"},
        {"--site", "108.9,34.2,400", "--utc", "2025-06-15T14:00:00Z", "--count", "0"},
        kVega + std::vector<std::string>{"--json"},
        kVega + std::vector<std::string>{"--eop", "x", "--dut1", "0.1"},
    };
    for (const auto& c : cases) {
      const Run r = sky(c);
      std::string joined;
      for (const auto& a : c) joined += a + " ";
      QVERIFY2(r.code == 2, qPrintable(QString::fromStdString(joined + "-> " + std::to_string(r.code) + " " + r.err)));
      QVERIFY2(r.err.find("usage:") != std::string::npos, r.err.c_str());
    }
    QCOMPARE(sky({"--help"}).code, 0);
  }

  void badInput() {
    QTemporaryDir dir;
    const std::string bad = dir.path().toStdString() + "/bad.csv";
    std::ofstream(bad) << "id,ra_deg,dec_deg,pmra_mas_yr,pmdec_mas_yr,parallax_mas,rv_km_s,vmag\nS1,10,abc,0,0,0,0,5\n";
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
        {{"--site", "108.9,34.2,400", "--utc", "2025-06-15T14:00:00Z", "--star", "HR99999"}, "HR99999"},
        {{"--site", "108.9,95,400", "--utc", "2025-06-15T14:00:00Z", "--star", "HR7001"}, "latitude"},
        {{"--site", "108.9,34.2,400", "--utc", "2025-13-40T14:00:00Z", "--star", "HR7001"}, "2025-13-40"},
        {kVega + std::vector<std::string>{"--catalog", "/nonexistent/cat.csv"}, "/nonexistent/cat.csv"},
        {kVega + std::vector<std::string>{"--catalog", bad}, "bad.csv:2:"},
        {kVega + std::vector<std::string>{"--eop", dataPath("finals2000A_sample.data"), "--utc", "x"}, ""},
        {{"--site", "108.9,34.2,400", "--utc", "2025-07-15T14:00:00Z", "--star", "HR7001", "--eop",
          dataPath("finals2000A_sample.data")},
         "outside"},
        {kVega + std::vector<std::string>{"--pressure", "96.6", "--temperature", "20"}, "pressure"},
        {kVega + std::vector<std::string>{"--dut1", "1.5"}, "UT1-UTC"},
    };
    for (const auto& [args, needle] : cases) {
      const Run r = sky(args);
      if (needle.empty()) {  // --utc twice: a usage error
        QCOMPARE(r.code, 2);
        continue;
      }
      QVERIFY2(r.code == 3, qPrintable(QString::fromStdString(needle + " -> " + std::to_string(r.code) + " " + r.err)));
      QVERIFY2(r.err.find(needle) != std::string::npos, r.err.c_str());
    }
  }

  void eopFile() {
    const Run r = sky({"--site", "108.9,34.2,400", "--utc", "2025-06-15T14:00:00Z", "--star", "HR7001", "--eop",
                       dataPath("finals2000A_sample.data"), "--json", "-"});
    QVERIFY2(r.code == 0, r.err.c_str());
    QVERIFY2(r.out.find("Bulletin A") != std::string::npos, r.out.c_str());
    const json j = json::parse(r.out.substr(r.out.find('{')));
    QCOMPARE_LE(std::abs(j["ut1_utc_s"].get<double>() - (0.045 - 0.001 * 14.0 / 24.0)), 1e-9);
    // UT1-UTC of 0.0442 s moves the star by about 0.66" in the direction of the Earth's rotation.
    QVERIFY(std::abs(j["azimuth_deg"].get<double>() - 66.9584) < 1e-3);
  }

  void fieldOnStar() {
    const Run r = sky(kVega + std::vector<std::string>{"--field-deg", "1,1", "--json", "-"});
    QVERIFY2(r.code == 0, r.err.c_str());
    const json j = json::parse(r.out.substr(r.out.find('{')));
    QVERIFY(j["ok"].get<bool>());
    QCOMPARE(j["stars"][0]["star"].get<std::string>(), std::string("HR7001"));
    for (const char* k : {"azimuth_deg", "elevation_deg", "enu", "sensor", "vmag"})
      QVERIFY2(j["stars"][0].contains(k), k);
    QCOMPARE_LE(std::abs(j["stars"][0]["sensor"][2].get<double>() - 1.0), 1e-12);
  }

  void emptyFieldSuggests() {
    // A 1x1 deg field at azimuth 200, elevation 60 at the Vega epoch holds no V <= 6.5 star
    // (checked: the catalogue predicts 0.2 stars per such field).
    const Run r = sky({"--site", "108.9,34.2,400", "--utc", "2025-06-15T14:00:00Z", "--field-deg", "1,1", "--boresight",
                       "200,60", "--min-stars", "3", "--json", "-"});
    QVERIFY2(r.code == 0, r.err.c_str());
    const json j = json::parse(r.out.substr(r.out.find('{')));
    QVERIFY(!j["ok"].get<bool>());
    QCOMPARE(j["needed"].get<int>(), 3);
    QVERIFY(j["suggestion"].get<std::string>().find("kstars-data") != std::string::npos);
    QVERIFY2(r.out.find("suggestion:") != std::string::npos, r.out.c_str());
  }

  void scenarioAndSkyAgreeOnSiteAndTime() {
    // The sky command's site and UTC ranges are the scenario's (cli_sky_options.h reads the
    // declared ranges of site.lon_deg, site.lat_deg and site.height_m; both parse UTC with
    // sky::parseUtcIso8601): each value is accepted by both or refused by both, and a refusal
    // names the option or the key. Before, sky accepted heights of -1000 m and 20000 to 1e5 m.
    // The one intended difference: the scenario also needs |latitude| <= 89 deg for its ENU
    // mechanization; the sky command observes from any latitude.
    auto scenarioRefusal = [](const json& patch) -> std::string {
      try {
        starcal::Scenario::fromJson(patch).validate();
        return "";
      } catch (const starcal::InputError& e) {
        return e.what();
      }
    };
    int cases = 0, refused = 0;
    auto agree = [&](const json& patch, const std::vector<std::string>& skyArgs, const std::string& key,
                     const std::string& option) {
      const std::string sc = scenarioRefusal(patch);
      const Run r = sky(skyArgs);
      const std::string what = patch.dump() + ": scenario " + (sc.empty() ? "accepts" : sc) + "; sky exit " +
                               std::to_string(r.code) + " " + r.err;
      QVERIFY2((r.code == 0) == sc.empty(), what.c_str());
      if (!sc.empty()) {
        QVERIFY2(r.code == 3 && r.err.find(option) != std::string::npos, what.c_str());
        QVERIFY2(sc.find(key) != std::string::npos, what.c_str());
        ++refused;
      }
      ++cases;
    };
    const std::string utc = "2025-06-15T14:00:00Z";
    const std::vector<std::array<double, 3>> sites = {
        {108.9, 34.2, 400},    {-360, 34.2, 400},    {360, -60, 400},      {-360.001, 34.2, 400},
        {360.5, 34.2, 400},    {1e308, 34.2, 400},   {-1e308, 34.2, 400},  {108.9, 89, 400},
        {108.9, -89, 400},     {108.9, 90.5, 400},   {108.9, 95, 400},     {108.9, -1e308, 400},
        {108.9, 34.2, -999.9}, {108.9, 34.2, 19999}, {108.9, 34.2, -1000}, {108.9, 34.2, 20000},
        {108.9, 34.2, 50000},  {108.9, 34.2, 1e5},   {108.9, 34.2, 1e308}, {108.9, 34.2, -1e308}};
    for (const auto& s : sites) {
      char site[128];
      std::snprintf(site, sizeof site, "%.17g,%.17g,%.17g", s[0], s[1], s[2]);
      agree(json{{"site", {{"lon_deg", s[0]}, {"lat_deg", s[1]}, {"height_m", s[2]}}}},
            {"--site", site, "--utc", utc, "--star", "HR7001"}, "scenario.site.", "--site");
    }
    for (const char* t :
         {"2025-06-15T14:00:00Z", "2025-06-15T14:00Z", "2025-06-15", "1960-01-01T00:00:00Z", "2199-12-31T23:59:59Z",
          "1959-12-31T23:59:59Z", "2200-01-01T00:00:00Z", "1000-01-01T00:00:00Z", "9999-01-01T00:00:00Z",
          "2025-13-40T00:00:00Z", "2025-06-15T14:00:00+01:00"})
      agree(json{{"epoch_utc", t}}, {"--site", "108.9,34.2,400", "--utc", t, "--star", "HR7001"}, "scenario.epoch_utc",
            std::string("UTC '") + t + "'");
    qInfo("%d site and UTC values: %d refused by both, %d accepted by both", cases, refused, cases - refused);
    // The intended difference: a polar site.
    QVERIFY(scenarioRefusal(json{{"site", {{"lat_deg", 89.5}}}}).find("mechanization") != std::string::npos);
    QCOMPARE(sky({"--site", "108.9,89.5,400", "--utc", utc, "--star", "HR7001"}).code, 0);
  }

  void skyWideList() {
    const Run r = sky({"--site", "108.9,34.2,400", "--utc", "2025-06-15T14:00:00Z", "--count", "5", "--json", "-"});
    QVERIFY2(r.code == 0, r.err.c_str());
    const json j = json::parse(r.out.substr(r.out.find('{')));
    QCOMPARE(j["stars"].size(), std::size_t(5));
    QVERIFY(j["visible_count"].get<int>() > 1000);
    QVERIFY(j.contains("sun_enu") && j.contains("moon_enu"));
  }
};

QTEST_GUILESS_MAIN(TestSkyCli)
#include "tst_sky_cli.moc"
