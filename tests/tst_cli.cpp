// SPDX-License-Identifier: GPL-3.0-or-later
// starcal-cli end to end: exit codes, files, JSON layouts, error messages.
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <nlohmann/json.hpp>

#include "cli_test_util.h"
#include "receiver/live_pipeline.h"
#include "receiver/recording.h"
#include "scenario.h"
#include "simdevice/sim_device.h"
#include "verdict.h"

using nlohmann::json;

namespace {
using starcal::testutil::cli;
using starcal::testutil::Out;
using starcal::testutil::readJson;
using starcal::testutil::writeRecording;
const char* kStates[] = {"phi_E", "phi_N",   "phi_U",   "dV_E",    "dV_N",    "dV_U",    "eps_x",  "eps_y",
                         "eps_z", "nabla_x", "nabla_y", "nabla_z", "alpha_x", "alpha_y", "alpha_z"};
}  // namespace

class TstCli : public QObject {
  Q_OBJECT
 private slots:
  void presets() {
    const Out o = cli({"presets"});
    QCOMPARE(o.code, 0);
    for (int g = 1; g <= 6; ++g) QVERIFY(o.out.contains(QString("paper-group%1").arg(g)));
  }
  void runWritesTimeseriesAndSummary() {
    QTemporaryDir dir;
    const Out o = cli({"run", "--preset", "paper-group1", "--seed", "5", "--out", dir.path(), "--json",
                       dir.filePath("s.json"), "--decimate", "10"});
    QCOMPARE(o.code, 0);
    QVERIFY(!o.err.contains('\r'));  // progress in whole lines when stderr is not a terminal (issue 13)
    const json s = readJson(dir.filePath("s.json"));
    for (const char* n : kStates) {
      QVERIFY2(s["final"].contains(n), n);
      for (const char* k : {"estimate", "truth", "error", "sigma", "unit"}) QVERIFY(s["final"][n].contains(k));
    }
    QCOMPARE(QString::fromStdString(s["final"]["alpha_z"]["unit"].get<std::string>()), QString("arcsec"));
    QCOMPARE(QString::fromStdString(s["final"]["eps_x"]["unit"].get<std::string>()), QString("deg/h"));
    QVERIFY(std::abs(s["final"]["alpha_x"]["truth"].get<double>() - 600.0) < 1e-9);
    QFile csv(dir.filePath("timeseries.csv"));
    QVERIFY(csv.open(QIODevice::ReadOnly));
    const QStringList lines = QString::fromUtf8(csv.readAll()).split('\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 1 + 101);  // header, t = 0, 10, ..., 1000
    QVERIFY(lines[0].startsWith("time_s,segment,phi_E,phi_E_truth,phi_E_sigma"));
    QCOMPARE(lines[1].split(',').size(), 2 + 45);
    QVERIFY(QFile::exists(dir.filePath("summary.json")));
    // Same seed, same numbers.
    const Out o2 =
        cli({"run", "--preset", "paper-group1", "--seed", "5", "--json", dir.filePath("s2.json"), "--quiet"});
    QCOMPARE(o2.code, 0);
    QCOMPARE(readJson(dir.filePath("s2.json"))["final"].dump(), s["final"].dump());
  }
  void runVerdict() {
    // The paper's plan: PASS (exit 0), with the weakly observable drifts named in a warning; the
    // summary carries the verdict and the CLI prints it.
    QTemporaryDir dir;
    const Out o = cli({"run", "--preset", "paper-group1", "--json", dir.filePath("v.json"), "--quiet"});
    QCOMPARE(o.code, 0);
    QVERIFY2(o.out.contains("verdict: PASS - weakly_observable"), qPrintable(o.out));
    const json v = readJson(dir.filePath("v.json"))["verdict"];
    QCOMPARE(QString::fromStdString(v["status"].get<std::string>()), QString("PASS"));
    for (const auto& r : v["reasons"])
      for (const char* k : {"code", "severity", "message", "states"}) QVERIFY2(r.contains(k), k);
    // The result banner (the window's and the certificate's): alpha rounded to U (k = 2), the
    // tolerance of the scenario (default 10"), the same numbers as the summary's "result".
    const json res = readJson(dir.filePath("v.json"))["result"];
    QCOMPARE(res["coverage_factor"].get<double>(), 2.0);
    QCOMPARE(res["alpha_tolerance_arcsec"].get<double>(), 10.0);
    QVERIFY(res["converged"].get<bool>());
    QVERIFY2(o.out.contains("result:\n  alpha_x = "), qPrintable(o.out));
    QVERIFY2(o.out.contains("tolerance U <= 10\" (k = 2): met"), qPrintable(o.out));
    for (int i = 0; i < 3; ++i) {
      const double a = res["alpha_arcsec"][i].get<double>(), u = res["u_arcsec"][i].get<double>();
      const QString line =
          QString::fromStdString(std::string("alpha_") + "xyz"[i] + " = " + starcal::roundedToUncertainty(a, u) + "\"");
      QVERIFY2(o.out.contains(line), qPrintable(line + "\n" + o.out));
      QVERIFY2(u > 0.1 && u < 10, qPrintable(QString::number(u)));
    }
    // A tolerance the run does not meet (scenario key verdict.alpha_tolerance_arcsec): INCONCLUSIVE.
    {
      QFile f(dir.filePath("tight.json"));
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write(R"({"preset": "paper-group1", "verdict": {"alpha_tolerance_arcsec": 0.5}})");
    }
    const Out tight = cli({"run", "--scenario", dir.filePath("tight.json"), "--quiet"});
    QCOMPARE(tight.code, 0);
    QVERIFY2(tight.out.contains("verdict: INCONCLUSIVE - tolerance_not_met"), qPrintable(tight.out));
    QVERIFY2(tight.out.contains("tolerance U <= 0.5\" (k = 2): not met"), qPrintable(tight.out));
    // Targets of an installation calibration: PASS, exit 0.
    const Out t = cli({"run", "--preset", "paper-group1", "--target", "alpha_x=1,alpha_y=0.5,alpha_z=2", "--json",
                       dir.filePath("t.json"), "--quiet"});
    QCOMPARE(t.code, 0);
    QVERIFY2(t.out.contains("verdict: PASS"), qPrintable(t.out));
    QCOMPARE(QString::fromStdString(readJson(dir.filePath("t.json"))["verdict"]["status"].get<std::string>()),
             QString("PASS"));
    // A target not reached: INCONCLUSIVE naming the state, still exit 0.
    const Out n = cli(
        {"run", "--preset", "paper-group1", "--target", "alpha_z=0.1", "--json", dir.filePath("n.json"), "--quiet"});
    QCOMPARE(n.code, 0);
    const json nv = readJson(dir.filePath("n.json"))["verdict"];
    QCOMPARE(QString::fromStdString(nv["reasons"][0]["code"].get<std::string>()), QString("target_not_reached"));
    QCOMPARE(QString::fromStdString(nv["reasons"][0]["states"][0].get<std::string>()), QString("alpha_z"));
    QCOMPARE(cli({"run", "--preset", "paper-group1", "--target", "alpha_q=1", "--quiet"}).code, 2);
  }
  void runFailExits5() {
    // The filter assumes 0.3 arcsec (3 sigma) star noise where the simulated sensor has 3: the
    // innovations are about 10 times larger than the filter expects. Honestly wrong: FAIL, exit 5.
    QTemporaryDir dir;
    QFile f(dir.filePath("understated.json"));
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(R"({"preset": "paper-group1", "filter": {"r": {"star_noise_arcsec_3sigma": 0.3}}})");
    f.close();
    const Out o =
        cli({"run", "--scenario", dir.filePath("understated.json"), "--json", dir.filePath("f.json"), "--quiet"});
    QCOMPARE(o.code, 5);
    QVERIFY2(o.out.contains("verdict: FAIL") && o.out.contains("nis_too_large"), qPrintable(o.out));
    const json v = readJson(dir.filePath("f.json"))["verdict"];
    QCOMPARE(QString::fromStdString(v["status"].get<std::string>()), QString("FAIL"));
    QCOMPARE(QString::fromStdString(v["reasons"][0]["severity"].get<std::string>()), QString("fail"));
  }
  void replayVerdict() {
    // replay: the verdict in its JSON and on stdout, --target, and exit 5 on FAIL.
    QTemporaryDir dir;
    const char* shortPlan = R"("plan": {"segments": [{"type": "hold", "duration_s": 40}, {"type": "rotate", "axis": "z",
                              "rate_deg_s": 15, "duration_s": 6}, {"type": "hold", "until_s": 120}]})";
    writeRecording(dir.filePath("ok.scr"), (std::string(R"({"preset": "paper-group1", )") + shortPlan + "}").c_str());
    const Out o = cli(
        {"replay", dir.filePath("ok.scr"), "--json", dir.filePath("ok.json"), "--target", "alpha_z=0.01", "--quiet"});
    QCOMPARE(o.code, 0);
    QVERIFY2(o.out.contains("verdict: INCONCLUSIVE - target_not_reached"), qPrintable(o.out));
    const json v = readJson(dir.filePath("ok.json"))["verdict"];
    QCOMPARE(QString::fromStdString(v["reasons"][0]["states"][0].get<std::string>()), QString("alpha_z"));
    // 120 s, aligned at about 16 s, alpha_z still at 500": the NIS is judged (small while the
    // installation is uncertain: a warning) either way.
    bool nis = false;
    for (const auto& r : v["reasons"]) nis = nis || r["code"] == "nis_consistent" || r["code"] == "nis_too_small";
    QVERIFY2(nis, qPrintable(QString::fromStdString(v.dump(1))));
    QCOMPARE(cli({"replay", dir.filePath("ok.scr"), "--target", "alpha_q=1"}).code, 2);
    // The receiver assumes 0.3 arcsec star noise (3 sigma) for a 3 arcsec sensor: FAIL, exit 5.
    // The paper's plan: over a short plan the installation is still uncertain (the filter's
    // second-order R term dominates), so the understated R shows only once alpha converges.
    writeRecording(dir.filePath("bad.scr"),
                   R"({"preset": "paper-group1", "filter": {"r": {"star_noise_arcsec_3sigma": 0.3}}})");
    const Out b = cli({"replay", dir.filePath("bad.scr"), "--json", dir.filePath("bad.json"), "--quiet"});
    QCOMPARE(b.code, 5);
    QVERIFY2(b.out.contains("verdict: FAIL"), qPrintable(b.out));
    QCOMPARE(QString::fromStdString(readJson(dir.filePath("bad.json"))["verdict"]["status"].get<std::string>()),
             QString("FAIL"));
  }
  void monteCarloJson() {
    QTemporaryDir dir;
    const Out o = cli({"montecarlo", "--preset", "paper-group4", "--runs", "8", "--threads", "2", "--json",
                       dir.filePath("m.json"), "--csv", dir.filePath("m.csv")});
    QCOMPARE(o.code, 0);
    QVERIFY(o.out.contains("mean") && o.out.contains("std") && o.out.contains("NEES"));
    const json m = readJson(dir.filePath("m.json"));
    QCOMPARE(m["runs"].get<int>(), 8);
    for (const char* n : kStates)
      for (const char* k : {"mean", "std", "rms", "mean_sigma", "nees", "within_3sigma", "unit"})
        QVERIFY(m["states"][n].contains(k));
  }
  void observabilityJson() {
    QTemporaryDir dir;
    const Out o = cli({"observability", "--preset", "paper-group3", "--json", dir.filePath("o.json")});
    QCOMPARE(o.code, 0);
    QVERIFY(o.out.contains("star_on_boresight"));
    const json j = readJson(dir.filePath("o.json"));
    QCOMPARE(int(j["segments"].size()), 7);
    for (const char* k : {"end_s", "rank", "sigma", "degree", "weak_directions"}) QVERIFY(j["segments"][0].contains(k));
    QVERIFY(j["final"].contains("sigma") && j["final"].contains("degree"));
    bool found = false;
    for (const auto& c : j["checks"]) found = found || c["code"] == "star_on_boresight";
    QVERIFY(found);
  }
  void observabilityWhatIf() {
    // Removing the first roll of the paper's plan: alpha_z gets worse, and the table says so.
    const Out o = cli({"observability", "--preset", "paper-group1", "--without-segment", "4"});
    QCOMPARE(o.code, 0);
    QVERIFY(o.out.contains("what-if: without segment 4"));
    const QStringList lines = o.out.split('\n');
    bool found = false;
    for (const QString& l : lines) {
      const QStringList f = l.simplified().split(' ');
      if (f.size() >= 4 && f[0] == "alpha_z") {
        found = true;
        QVERIFY2(f[3].toDouble() > 1.1, qPrintable(l));
      }
    }
    QVERIFY(found);
    QCOMPARE(cli({"observability", "--preset", "paper-group1", "--without-segment", "99"}).code, 2);
    QCOMPARE(cli({"observability", "--preset", "paper-group1", "--target", "alpha_q=1"}).code, 2);
    const Out t = cli({"observability", "--preset", "paper-group1", "--target", "alpha_z=0.5"});
    QCOMPARE(t.code, 0);
    QVERIFY(t.out.contains("plan_too_short"));
  }
  void starsPerDwellNarrowField() {
    // A 1x1 deg field with the bundled V<=6.5 catalogue finds few stars, and StarCal says what to do.
    QTemporaryDir dir;
    QFile f(dir.filePath("narrow.json"));
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(R"({"preset":"paper-group2","star_sensor":{"mode":"catalog","catalog":"bundled"}})");
    f.close();
    const Out o = cli({"stars", "--scenario", dir.filePath("narrow.json"), "--json", dir.filePath("s.json")});
    QCOMPARE(o.code, 0);
    QVERIFY(o.out.contains("suggestion:") && o.out.contains("deeper catalogue"));
    const json j = readJson(dir.filePath("s.json"));
    QVERIFY(j["availability"]["few"].get<bool>());
    QVERIFY(j["availability"]["expected_in_field"].get<double>() < 1.0);
    const Out w = cli({"stars", "--preset", "sky-wide"});
    QCOMPARE(w.code, 0);
    QVERIFY(w.out.contains("HR"));
  }
  void usageErrorsExit2() {
    QCOMPARE(cli({}).code, 2);
    QCOMPARE(cli({"fly"}).code, 2);
    QCOMPARE(cli({"run"}).code, 2);
    QCOMPARE(cli({"run", "--preset", "paper-group1", "--scenario", "x.json"}).code, 2);
    QCOMPARE(cli({"montecarlo", "--preset", "paper-group1"}).code, 2);
    const Out o = cli({"montecarlo", "--preset", "paper-group1", "--runs", "many"});
    QCOMPARE(o.code, 2);
    QVERIFY(o.err.contains("--runs: expected an integer"));
    QCOMPARE(cli({"run", "--preset", "paper-group1", "--bogus"}).code, 2);
  }
  void badInputExit3() {
    QTemporaryDir dir;
    const Out a = cli({"run", "--preset", "nope"});
    QCOMPARE(a.code, 3);
    QVERIFY(a.err.contains("unknown preset"));
    QFile f(dir.filePath("bad.json"));
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("{\"preset\": \"paper-group1\",\n \"imu\": {\"rate_hz\": -5}}\n");
    f.close();
    const Out b = cli({"run", "--scenario", dir.filePath("bad.json")});
    QCOMPARE(b.code, 3);
    QVERIFY2(b.err.contains("bad.json") && b.err.contains("imu.rate_hz"), qPrintable(b.err));
    const Out c = cli({"run", "--scenario", dir.filePath("missing.json")});
    QCOMPARE(c.code, 3);
    QVERIFY(c.err.contains("missing.json: cannot open"));
    QFile p(dir.filePath("plan.json"));
    QVERIFY(p.open(QIODevice::WriteOnly));
    p.write("{\"segments\": [ {\"type\": \"rotate\", \"axis\": \"q\"} ]}");
    p.close();
    const Out d = cli({"run", "--preset", "paper-group1", "--plan", dir.filePath("plan.json")});
    QCOMPARE(d.code, 3);
    QVERIFY2(d.err.contains("plan.json") && d.err.contains("segments[0].axis"), qPrintable(d.err));
  }
};

QTEST_GUILESS_MAIN(TstCli)
#include "tst_cli.moc"
