// SPDX-License-Identifier: GPL-3.0-or-later
// starcal-cli design end to end (exit codes, JSON, refusal text, usage errors naming the option),
// and the next best maneuver in a replay's summary and printout.
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <nlohmann/json.hpp>

#include "cli_test_util.h"
#include "receiver/live_pipeline.h"
#include "receiver/recording.h"
#include "scenario.h"
#include "simdevice/sim_device.h"

using nlohmann::json;

namespace {
using starcal::testutil::cli;
using starcal::testutil::Out;
using starcal::testutil::readJson;
using starcal::testutil::writeRecording;
}  // namespace

class TstCliDesign : public QObject {
  Q_OBJECT
 private slots:
  void designReaches() {
    QTemporaryDir dir;
    const Out o =
        cli({"design", "--preset", "paper-group1", "--target", "alpha=3,3,6", "--table", "manual", "--max-rate", "4",
             "--settle", "30", "--max-duration", "600", "--json", dir.filePath("d.json"), "--quiet"});
    QCOMPARE(o.code, 0);
    QVERIFY2(o.out.contains("REACHED"), qPrintable(o.out));
    const json j = readJson(dir.filePath("d.json"));
    QCOMPARE(j["reached"].get<bool>(), true);
    QVERIFY(j["duration_s"].get<double>() <= 600.0);
    QCOMPARE(j["table"]["kind"].get<std::string>(), std::string("manual"));
    QCOMPARE(j["table"]["max_rate_deg_s"].get<double>(), 4.0);
    for (const auto& s : j["plan"]["segments"])
      if (s["type"] == "rotate") QVERIFY(std::abs(s["rate_deg_s"].get<double>()) <= 4.0);
    for (const char* k : {"predicted_sigma", "segments", "paper_plan", "comparison", "evaluations"})
      QVERIFY2(j.contains(k), k);
    QVERIFY(j["predicted_sigma"]["alpha_z"].get<double>() <= 6.0);
    // The plan part is a plan file the other commands take.
    QFile f(dir.filePath("plan.json"));
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(QByteArray::fromStdString(j["plan"].dump()));
    f.close();
    const Out r = cli({"observability", "--preset", "paper-group1", "--plan", dir.filePath("plan.json")});
    QCOMPARE(r.code, 0);
    // --out writes that plan file itself (issue 22): the same plan, taken by run --plan.
    const Out w =
        cli({"design", "--preset", "paper-group1", "--target", "alpha=3,3,6", "--table", "manual", "--max-rate", "4",
             "--settle", "30", "--max-duration", "600", "--out", dir.filePath("designed.plan.json"), "--quiet"});
    QCOMPARE(w.code, 0);
    const json p = readJson(dir.filePath("designed.plan.json"));
    QCOMPARE(p, j["plan"]);
    const Out o2 = cli({"observability", "--preset", "paper-group1", "--plan", dir.filePath("designed.plan.json")});
    QCOMPARE(o2.code, 0);
  }
  void designRefuses() {
    QTemporaryDir dir;
    const Out o = cli({"design", "--preset", "paper-group3", "--target", "alpha_z=3", "--table", "two-axis",
                       "--max-duration", "300", "--json", dir.filePath("r.json"), "--quiet"});
    QCOMPARE(o.code, 6);
    QVERIFY2(o.out.contains("NOT REACHED") && o.out.contains("alpha_z: best") && o.out.contains("boresight"),
             qPrintable(o.out));
    const json j = readJson(dir.filePath("r.json"));
    QCOMPARE(j["reached"].get<bool>(), false);
    QCOMPARE(j["unreached"][0].get<std::string>(), std::string("alpha_z"));
    QVERIFY(j["refusal"].is_string());
  }
  void designUsage() {
    const Out t = cli({"design", "--preset", "paper-group1", "--target", "alpha=1", "--table", "four-axis"});
    QCOMPARE(t.code, 2);
    QVERIFY2(t.err.contains("--table"), qPrintable(t.err));
    const Out a = cli({"design", "--preset", "paper-group1", "--target", "alpha=1", "--axes", "z,q"});
    QCOMPARE(a.code, 2);
    QVERIFY2(a.err.contains("--axes"), qPrintable(a.err));
    const Out g = cli({"design", "--preset", "paper-group1", "--target", "alpha=1,2"});
    QCOMPARE(g.code, 2);
    QVERIFY2(g.err.contains("--target"), qPrintable(g.err));
    const Out n = cli({"design", "--preset", "paper-group1"});
    QCOMPARE(n.code, 2);
    QVERIFY2(n.err.contains("--target"), qPrintable(n.err));
    const Out r = cli({"design", "--preset", "paper-group1", "--target", "alpha=1", "--max-rate", "-3"});
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains("--max-rate"), qPrintable(r.err));
    const Out m = cli({"design", "--preset", "paper-group1", "--target", "alpha=1", "--margin", "-0.1"});
    QCOMPARE(m.code, 2);
    QVERIFY2(m.err.contains("--margin"), qPrintable(m.err));
  }
  void replayNextBestManeuver() {
    // A hold-only recording: the summary suggests a turn, within the default two-axis table.
    QTemporaryDir dir;
    writeRecording(dir.filePath("h.scr"),
                   R"({"preset": "paper-group1", "plan": {"segments": [{"type": "hold", "duration_s": 150}]}})");
    const Out o = cli({"replay", dir.filePath("h.scr"), "--json", dir.filePath("h.json")});
    QCOMPARE(o.code, 0);
    QVERIFY2(o.out.contains("next best maneuver: turn "), qPrintable(o.out));
    const json nb = readJson(dir.filePath("h.json"))["next_best_maneuver"];
    QVERIFY2(nb.is_object(), qPrintable(QString::fromStdString(nb.dump())));
    QCOMPARE(nb["valid"].get<bool>(), true);
    QCOMPARE(nb["confirmed"].get<bool>(), true);
    QVERIFY(nb["rate_deg_s"].get<double>() <= 15.0);
    QVERIFY(std::abs(nb["angle_deg"].get<double>()) <= 180.0);
    const std::string ax = nb["axis"].get<std::string>();
    QVERIFY(ax == "z" || ax == "y");
    QVERIFY(nb["worst_ratio_after"].get<double>() < nb["worst_ratio_hold"].get<double>());
  }
};

QTEST_GUILESS_MAIN(TstCliDesign)
#include "tst_cli_design.moc"
