// SPDX-License-Identifier: GPL-3.0-or-later
// The session judged once (issue 24, item 1): the same data through every entry point give the
// same verdict and the same summary, field by field.
//   - a device on a link: starcal-simdevice -> `starcal-cli live --record R1`, `replay R1`, and the
//     workbench replaying R1;
//   - device logs: `calibrate --out R2` (the recording of the logs' session), `replay R2`, and the
//     workbench replaying R2;
//   - a simulation: `starcal-cli run` and the workbench's simulation of the same scenario and seed.
// Within each group the summaries must agree in every field but the few that describe the
// invocation (listed in kInvocationKeys, each with its reason). Across the groups the data differ
// (a simulation has the truth from t = 0; a link has clocks), and the verdicts must still be made
// by the same rules: the same status and reasons where the data agree.
#include <QProcess>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTcpSocket>
#include <QTemporaryDir>
#include <QtTest>

#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "cli/cli_import.h"
#include "cli/cli_live.h"
#include "gui/livepanels.h"
#include "gui/mainwindow.h"
#include "gui/sessioncontroller.h"
#include "gui_test_util.h"
#include "simulator.h"

using namespace starcal;
using namespace starcal::gui;
using nlohmann::json;

namespace {
const QString kBin = QStringLiteral(STARCAL_BINARY_DIR "/app/");

/// Keys that describe the invocation, not the session's data or its judgement.
const std::set<std::string> kInvocationKeys = {
    "wall_s",                // the wall time the command took
    "chunk_latency_ms",      // a live link's read latencies (wall clock)
    "max_chunk_latency_ms",  // live: the largest of them
    "signal",                // live: the signal that ended the command (none here)
    "end_reason",            // the workbench's words for why the data ended
    "messages",              // the CLI's counts of the messages it printed (a terminal's concern)
    "recording",             // which file was written, by whom
    "import",                // calibrate: the logs' import report (its recording holds the records)
};

/// Every path where a and b differ ("" when they agree), skipping kInvocationKeys.
void diffJson(const json& a, const json& b, const std::string& path, std::vector<std::string>& out) {
  if (a.is_object() && b.is_object()) {
    for (const auto& [k, v] : a.items()) {
      if (kInvocationKeys.count(k)) continue;
      if (!b.contains(k))
        out.push_back(path + "/" + k + ": only in the first");
      else
        diffJson(v, b.at(k), path + "/" + k, out);
    }
    for (const auto& [k, v] : b.items())
      if (!kInvocationKeys.count(k) && !a.contains(k)) out.push_back(path + "/" + k + ": only in the second");
    return;
  }
  if (a.is_array() && b.is_array() && a.size() == b.size()) {
    for (std::size_t i = 0; i < a.size(); ++i) diffJson(a[i], b[i], path + "/" + std::to_string(i), out);
    return;
  }
  if (a != b) out.push_back(path + ": " + a.dump().substr(0, 200) + " vs " + b.dump().substr(0, 200));
}

QString differences(const json& a, const json& b) {
  std::vector<std::string> d;
  diffJson(a, b, "", d);
  QString s;
  for (std::size_t i = 0; i < d.size() && i < 20; ++i) s += QString::fromStdString(d[i]) + "\n";
  if (d.size() > 20) s += QString("... %1 differences in all").arg(d.size());
  return s;
}

json readJson(const QString& f) {
  std::ifstream in(f.toStdString());
  return in ? json::parse(in) : json();
}

/// A plan of 200 s with turns about two axes: every state observable, a verdict that says so.
Scenario scenario() {
  Scenario sc = Scenario::preset("paper-group1");
  Plan p;
  auto hold = [](double d) {
    Segment s;
    s.duration = d;
    return s;
  };
  auto turn = [](const char* axis, const Vec3& a) {
    Segment s;
    s.type = SegmentType::Rotate;
    s.axisName = axis;
    s.axis = a;
    s.rate = 10 * units::kDeg;
    s.duration = 9.0;
    return s;
  };
  p.segments = {hold(30), turn("z", Vec3::UnitZ()), hold(40), turn("x", Vec3::UnitX()),
                hold(40), turn("z", Vec3::UnitZ()), hold(40)};
  sc.plan = p;
  return sc;
}

/// The workbench's judgement of the source the selector is set to: its summary.
json workbench(MainWindow& w) {
  QSignalSpy finished(&w, &MainWindow::runFinished);
  w.sessionController()->setSpeed(0.0);
  w.startRun();
  if (!finished.wait(120000)) return json();
  const SessionEndPtr e = w.sessionController()->lastEnd();
  if (!e || !e->judgement) return json();
  // The outcome the window shows is the judgement's, not a verdict of its own.
  if (w.lastOutcome().verdict.status != e->judgement->verdict.status) return json();
  // As a file holds it (a NaN is written as null).
  return json::parse(e->judgement->summary.dump());
}

/// The workbench replaying the recording: its judged summary (null when the window did not come up).
json replayInWorkbench(const QString& recording) {
  MainWindow w;
  w.setQuiet(true);
  w.resize(1500, 950);
  w.show();
  if (!QTest::qWaitForWindowExposed(&w)) return json();
  w.sourceSelector()->setSource(SourceSelector::Source::Replay);
  w.sourceSelector()->setReplayFile(recording);
  return workbench(w);
}

int finish(QProcess& p, int ms = 120000) {
  p.waitForFinished(ms);
  return p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
}
}  // namespace

class TstGuiJudge : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  QString scenarioFile_;
  Scenario sc_ = scenario();
  json replayLink_, replayLogs_, run_;

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    scenarioFile_ = dir_.filePath("scenario.json");
    std::ofstream(scenarioFile_.toStdString()) << sc_.toJson().dump(2);
  }

  void deviceOnALinkLiveReplayAndWorkbenchAgree() {
    const QString rec = dir_.filePath("link.scr"), live = dir_.filePath("live.json"),
                  rep = dir_.filePath("replay.json");
    QProcess lp;
    lp.start(kBin + "starcal-cli", {"live", "--listen", "tcp://127.0.0.1:0?listen=1", "--scenario", scenarioFile_,
                                    "--record", rec, "--json", live, "--quiet"});
    QString err, url;
    QElapsedTimer t;
    t.start();
    while (url.isEmpty() && t.elapsed() < 20000 && lp.state() != QProcess::NotRunning) {
      lp.waitForReadyRead(200);
      err += QString::fromUtf8(lp.readAllStandardError());
      url = QRegularExpression("listening on (\\S+)").match(err).captured(1);
    }
    QVERIFY2(!url.isEmpty(), qPrintable(err));
    const QString port = QRegularExpression(":(\\d+)").match(url).captured(1);
    QProcess dev;
    dev.start(kBin + "starcal-simdevice",
              {"--scenario", scenarioFile_, "--to", "tcp://127.0.0.1:" + port, "--speed", "0"});
    QCOMPARE(finish(dev), 0);
    const int liveExit = finish(lp);
    QVERIFY2(liveExit == 0 || liveExit == 5, qPrintable(QString::fromUtf8(lp.readAllStandardError())));
    const int replayExit = cli::runReplayCommand({rec.toStdString(), "--json", rep.toStdString(), "--quiet"});
    QCOMPARE(replayExit, liveExit);
    const json l = readJson(live), r = readJson(rep);
    QVERIFY(r.contains("verdict") && r.contains("result") && r.contains("next_best_maneuver"));
    QVERIFY(r.at("counters").at("stars_used").get<int>() >= 100);
    QVERIFY2(differences(l, r).isEmpty(), qPrintable("live vs replay:\n" + differences(l, r)));

    const json g = replayInWorkbench(rec);
    QVERIFY(g.is_object());
    QVERIFY2(differences(r, g).isEmpty(), qPrintable("replay vs workbench:\n" + differences(r, g)));
    replayLink_ = r;
  }

  void deviceLogsCalibrateReplayAndWorkbenchAgree() {
    // The logs of the same plan on the catalogue sky, written from the simulator: an IMU table in
    // StarCal's axes (the KF-GINS layout, its axis map replaced by rfu) and a star table of
    // unidentified spots (lost in space needs a few a frame).
    Scenario sc = Scenario::preset("sky-wide");
    sc.plan = sc_.plan;
    sc.star.starsPerFrame = 8;
    const QString scFile = dir_.filePath("sky-wide.json");
    std::ofstream(scFile.toStdString()) << sc.toJson().dump(2);
    const QString ip = dir_.filePath("imu.txt"), sp = dir_.filePath("stars.txt");
    QVERIFY(test::writeSimulatedLogs(sc, sc.seed, ip.toStdString(), sp.toStdString()) >= 150);
    const QString rec = dir_.filePath("logs.scr"), cal = dir_.filePath("calibrate.json"),
                  rep = dir_.filePath("replay-logs.json");
    int calExit = -1;
    try {
      calExit =
          cli::cmdCalibrate({"--imu", ip.toStdString(), "--imu-axes", "rfu", "--stars", sp.toStdString(), "--scenario",
                             scFile.toStdString(), "--out", rec.toStdString(), "--json", cal.toStdString(), "--quiet"});
    } catch (const std::exception& e) {
      QFAIL(e.what());
    }
    QVERIFY(calExit == 0 || calExit == 5);
    QCOMPARE(cli::runReplayCommand({rec.toStdString(), "--json", rep.toStdString(), "--quiet"}), calExit);
    const json c = readJson(cal), r = readJson(rep);
    QVERIFY(c.contains("verdict") && c.contains("result"));
    QVERIFY2(c.at("counters").at("stars_used").get<int>() >= 100, qPrintable(QString::fromStdString(c.dump())));
    QVERIFY2(differences(c, r).isEmpty(), qPrintable("calibrate vs replay:\n" + differences(c, r)));

    const json g = replayInWorkbench(rec);
    QVERIFY(g.is_object());
    QVERIFY2(differences(r, g).isEmpty(), qPrintable("replay vs workbench:\n" + differences(r, g)));
    replayLogs_ = r;
  }

  void simulationRunAndWorkbenchAgree() {
    const QString out = dir_.filePath("run.json");
    QProcess p;
    p.start(kBin + "starcal-cli", {"run", "--scenario", scenarioFile_, "--json", out, "--quiet"});
    const int runExit = finish(p);
    QVERIFY2(runExit == 0 || runExit == 5, qPrintable(QString::fromUtf8(p.readAllStandardError())));
    const json r = readJson(out);
    QVERIFY(r.contains("verdict") && r.contains("next_best_maneuver"));

    MainWindow w;
    w.setQuiet(true);
    w.setScenario(sc_);
    w.resize(1500, 950);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.sourceSelector()->setSource(SourceSelector::Source::Simulation);
    const json g = workbench(w);
    QVERIFY(g.is_object());
    QVERIFY2(differences(r, g).isEmpty(), qPrintable("run vs workbench:\n" + differences(r, g)));
    run_ = r;
  }

  void sameSectionsFromEverySource() {
    if (run_.is_null() || replayLink_.is_null() || replayLogs_.is_null()) QSKIP("an earlier case failed");
    // Across the sources the data differ (a simulation starts from the truth at t = 0, a link and
    // logs align from the data, the logs are of the catalogue sky), so the numbers differ; the
    // judged sections are the same, with the same fields.
    auto keys = [](const json& o) {
      QStringList k;
      for (const auto& [name, v] : o.items()) k << QString::fromStdString(name);
      return k.join(',');
    };
    for (const json* s : {&replayLink_, &replayLogs_}) {
      for (const char* k : {"verdict", "result", "uncertainty_budget", "traceability", "final", "counters"}) {
        QVERIFY2(s->contains(k) && run_.contains(k), k);
        if (std::string(k) != "traceability" && std::string(k) != "uncertainty_budget")
          QCOMPARE(keys(s->at(k)), keys(run_.at(k)));
      }
      QVERIFY(s->at("next_best_maneuver").is_object() || s->at("next_best_maneuver").is_null());
    }
  }
};

QTEST_MAIN(TstGuiJudge)
#include "tst_guijudge.moc"
