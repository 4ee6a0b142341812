// SPDX-License-Identifier: GPL-3.0-or-later
// `starcal-cli sky` end to end through runSkyCommand: exit codes, text and JSON output.
#include <QTemporaryDir>
#include <QtTest>

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_sky.h"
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
