// SPDX-License-Identifier: GPL-3.0-or-later
// Live calibration in the workbench (issue #5), offscreen:
//  (a) a recording made here (simulated device with faults -> RecordingWriter) replayed through
//      the GUI's SessionController gives the same final estimate as `starcal-cli replay`, bit for bit;
//  (b) a live UDP loopback: simulated-device frames sent from this thread to the controller's
//      socket; the health table counts what was sent, the procedure panel goes through every
//      step, the plots fill;
//  (c) bad link settings (port, TCP client without a port, a host that is no address, a port
//      in use) show the reason and start nothing.
#include <qcustomplot.h>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTableWidget>
#include <QTcpSocket>
#include <QTemporaryDir>
#include <QUdpSocket>
#include <QtTest>

#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "cli/cli_live.h"
#include "gui/i18n.h"
#include "gui/livepanels.h"
#include "gui/mainwindow.h"
#include "gui/panels.h"
#include "gui/sessioncontroller.h"
#include "gui_test_util.h"
#include "guidance/guidance.h"
#include "innovationplot.h"
#include "link/link_protocol.h"
#include "logs/log_reader.h"
#include "plotstyle.h"
#include "receiver/live_pipeline.h"
#include "receiver/recording.h"
#include "simdevice/sim_device.h"
#include "simulator.h"
#include "states.h"
#include "timeplot.h"
#include "units.h"

using namespace starcal;
using namespace starcal::gui;

namespace {

using test::shortScenario;

/// Plays the simulated device into a recording, one datagram per frame, 0.1 ms apart; frames
/// for which skip() is true are left out.
live::InjectedFaults writeRecording(const QString& path, const Scenario& sc, const live::SimDeviceOptions& o,
                                    const std::function<bool(const live::OutFrame&)>& skip = {}) {
  const live::LiveOptions lo = live::LivePipeline::optionsFor(sc);
  live::RecordingWriter w(path.toStdString(), live::LivePipeline::header(sc, lo, "udp://127.0.0.1:0"));
  live::SimDevice dev(sc, sc.seed, o);
  std::vector<live::OutFrame> frames;
  std::int64_t rx = 1'000'000'000;
  while (dev.next(frames)) {
    for (const auto& f : frames) {
      rx += 100'000;
      if (!skip || !skip(f)) w.append(live::RecordKind::Datagram, rx, f.bytes.data(), f.bytes.size());
    }
    frames.clear();
  }
  w.flush();
  return dev.injected();
}

}  // namespace

class TstGuiLive : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void replayMatchesHeadlessBitForBit() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString scr = dir.filePath("s.scr"), js = dir.filePath("replay.json");
    live::SimDeviceOptions o;
    o.faults.drop = 0.003;
    o.faults.duplicate = 0.01;
    o.faults.reorder = 0.01;
    o.faults.corrupt = 0.003;
    const live::InjectedFaults inj = writeRecording(scr, shortScenario(), o);
    QVERIFY(inj.dropped > 0 && inj.duplicated > 0 && inj.reordered > 0);

    // The headless path: `starcal-cli replay FILE --json FILE`.
    QCOMPARE(cli::runReplayCommand({scr.toStdString(), "--json", js.toStdString(), "--quiet"}), 0);
    std::ifstream in(js.toStdString());
    const nlohmann::json headless = nlohmann::json::parse(in);

    MainWindow w;
    w.setQuiet(true);
    w.resize(1500, 950);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.sourceSelector()->setSource(SourceSelector::Source::Replay);
    w.sourceSelector()->setReplayFile(scr);
    w.sessionController()->setSpeed(0.0);
    QSignalSpy finished(&w, &MainWindow::runFinished);
    w.startRun();
    QCOMPARE(w.sessionController()->state(), SessionController::State::Running);
    QVERIFY(finished.wait(30000));
    const SessionEndPtr e = w.sessionController()->lastEnd();
    QVERIFY(e && e->result);
    QVERIFY(!e->sessionStopped);
    QCOMPARE(e->reason, QString("end of the recording"));
    const RunResult& r = *e->result;
    for (int i = 0; i < kNumStates; ++i) {
      const auto& h = headless.at("final").at(std::string(kStateNames[i]));
      const double k = stateScale(i);
      // Exact: the same doubles, scaled by the same factor (JSON doubles round-trip).
      QVERIFY2(r.finalEst[i] * k == h.at("estimate").get<double>(), kStateNames[i].data());
      QVERIFY2(r.finalSigma[i] * k == h.at("sigma").get<double>(), kStateNames[i].data());
      QVERIFY2(r.finalTruth[i] * k == h.at("truth").get<double>(), kStateNames[i].data());
    }
    QCOMPARE(r.counters.starsUsed, headless.at("counters").at("stars_used").get<std::uint64_t>());
    const nlohmann::json gui = nlohmann::json::parse(e->summaryJson.toStdString());
    QCOMPARE(gui.at("link").dump(), headless.at("link").dump());
    QCOMPARE(gui.at("final").dump(), headless.at("final").dump());
    // The plots and the final table show the replay.
    QVERIFY(r.history.size() >= 40);  // 60 s, the engine starting at the alignment (16 s)
    for (TimePlot* p : w.timePlots()) QCOMPARE(p->pointCount(), static_cast<int>(r.history.size()));
    QCOMPARE(w.innovationPlot()->pointCount(), static_cast<int>(r.innovations.size()));
    QVERIFY(r.innovations.size() >= 40);  // one star a frame from the alignment (16 s) on
    // With truth on the link, every row has it; the error of the last row is est - truth.
    QVERIFY(std::isfinite(r.history.back().truth[kAlpha + 2]));
    auto* table = w.findChild<QTableWidget*>(QStringLiteral("final-estimates"));
    QVERIFY(table && !table->item(FinalTable::rowOf(kAlpha), 1)->text().isEmpty());
    // Health shows the faults the device injected.
    HealthPanel* hp = w.healthPanel();
    QCOMPARE(hp->value("duplicates"), QString::number(inj.duplicated));
    QVERIFY(hp->value("crc") != QStringLiteral("0 / 0"));
    QCOMPARE(w.procedurePanel()->checks()->count(), 3);
  }

  void replayStopsOnALargeGap() {
    // 2 s of IMU frames missing (200 samples > the bridge limit of 50): the session stops itself.
    QTemporaryDir dir;
    const QString scr = dir.filePath("gap.scr");
    writeRecording(scr, shortScenario(), {}, [](const live::OutFrame& f) {
      return f.type == std::uint8_t(link::MsgType::ImuIncrements) && f.t > 30.0 && f.t <= 32.0;
    });
    MainWindow w;
    w.setQuiet(true);
    w.sourceSelector()->setSource(SourceSelector::Source::Replay);
    w.sourceSelector()->setReplayFile(scr);
    QSignalSpy finished(&w, &MainWindow::runFinished);
    w.startRun();
    QVERIFY(finished.wait(30000));
    const SessionEndPtr e = w.sessionController()->lastEnd();
    QVERIFY(e->sessionStopped);
    QVERIFY2(e->reason.startsWith("session stopped: IMU gap of"), qPrintable(e->reason));
    QVERIFY2(e->result->cancelled, "a stopped session is not a finished one");
    QVERIFY2(e->result->endTime < 31.0, qPrintable(QString::number(e->result->endTime)));
    bool shown = false;
    QListWidget* msgs = w.procedurePanel()->messages();
    for (int i = 0; i < msgs->count(); ++i) shown |= msgs->item(i)->text().contains("exceeds the bridge limit");
    QVERIFY(shown);
  }

  void liveTcpListenEndsWhenTheDeviceCloses() {
    const Scenario sc = shortScenario();
    MainWindow w;
    w.setQuiet(true);
    w.setScenario(sc);
    w.sourceSelector()->setSource(SourceSelector::Source::Live);
    QVERIFY(w.linkSettings()->setUrl("tcp://127.0.0.1:0?listen=1"));
    QCOMPARE(w.linkSettings()->transport()->currentIndex(), int(LinkSettingsPanel::Transport::TcpListen));
    w.linkSettings()->setRecording(false);
    w.linkSettings()->setIdleTimeout(0.0);  // only the link closing ends it
    QSignalSpy started(w.sessionController(), &SessionController::started);
    QSignalSpy finished(&w, &MainWindow::runFinished);
    w.startRun();
    QVERIFY(started.wait(10000));
    const QString where = started.at(0).at(1).toString();
    QVERIFY2(where.startsWith("tcp://127.0.0.1:") && where.endsWith("?listen=1"), qPrintable(where));
    QTcpSocket dev;
    dev.connectToHost(QHostAddress::LocalHost, quint16(where.section(':', -1).section('?', 0, 0).toInt()));
    QVERIFY(dev.waitForConnected(5000));
    live::SimDevice sim(sc, sc.seed);
    std::vector<live::OutFrame> frames;
    std::uint64_t sent = 0;
    while (sim.next(frames)) {
      for (const auto& f : frames) dev.write(reinterpret_cast<const char*>(f.bytes.data()), qint64(f.bytes.size()));
      sent += frames.size();
      frames.clear();
      if (dev.bytesToWrite() > (1 << 16)) dev.waitForBytesWritten(1000);
    }
    while (dev.bytesToWrite() > 0 && dev.waitForBytesWritten(1000)) {
    }
    dev.disconnectFromHost();
    QVERIFY(finished.wait(20000));
    const SessionEndPtr e = w.sessionController()->lastEnd();
    QCOMPARE(e->reason, QString("the device closed the TCP connection"));
    QCOMPARE(w.healthPanel()->value("frames"), QString::number(sent));
    QVERIFY(std::abs(e->result->endTime - 60.0) < 0.05);
  }

  void liveUdpLoopback() {
    const Scenario sc = shortScenario();
    MainWindow w;
    w.setQuiet(true);
    w.resize(1500, 950);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.setScenario(sc);
    QTemporaryDir dir;
    const QString scr = dir.filePath("live.scr");
    w.sourceSelector()->setSource(SourceSelector::Source::Live);
    QVERIFY(w.linkSettings()->setUrl("udp://127.0.0.1:0"));
    w.linkSettings()->setRecordPath(scr);
    w.linkSettings()->setIdleTimeout(1.0);
    QVERIFY2(w.linkSettings()->validationError().isEmpty(), qPrintable(w.linkSettings()->validationError()));
    // A device does not wait: no pause for a live link.
    QVERIFY(!w.findChild<RunPanel*>()->pauseButton()->toolTip().isEmpty());
    QSignalSpy started(w.sessionController(), &SessionController::started);
    QSignalSpy snaps(w.sessionController(), &SessionController::snapshotReady);
    QSignalSpy finished(&w, &MainWindow::runFinished);
    w.startRun();
    QVERIFY(started.wait(10000));
    QVERIFY(!w.findChild<RunPanel*>()->pauseButton()->isEnabled());
    const QString where = started.at(0).at(1).toString();
    const int port = where.section(':', -1).toInt();
    QVERIFY2(where.startsWith("udp://127.0.0.1:") && port > 0, qPrintable(where));

    // The device: frames as datagrams at 40x real time (60 s in 1.5 s).
    live::SimDevice dev(sc, sc.seed);
    QUdpSocket tx;
    std::vector<live::OutFrame> frames;
    std::map<std::uint8_t, std::uint64_t> sentByType;
    std::uint64_t sent = 0;
    QElapsedTimer clock;
    clock.start();
    while (dev.next(frames)) {
      for (const auto& f : frames) {
        QCOMPARE(tx.writeDatagram(reinterpret_cast<const char*>(f.bytes.data()), qint64(f.bytes.size()),
                                  QHostAddress::LocalHost, quint16(port)),
                 qint64(f.bytes.size()));
        ++sentByType[f.type];
        ++sent;
      }
      if (frames.empty()) continue;  // a step may produce no frame (drops): back() would be undefined
      const double ahead = frames.back().t / 40.0 - clock.nsecsElapsed() * 1e-9;
      frames.clear();
      if (ahead > 0.002) QTest::qWait(int(ahead * 1000));
    }
    QCOMPARE(sent, dev.injected().sent);
    QVERIFY(finished.wait(20000));  // the idle timeout ends it
    const SessionEndPtr e = w.sessionController()->lastEnd();
    QVERIFY(e);
    QCOMPARE(e->reason, QString("no data for the idle time"));

    // Health: the frame counts the device sent.
    HealthPanel* hp = w.healthPanel();
    QCOMPARE(hp->value("frames"), QString::number(sent));
    QCOMPARE(hp->value("lost"), QString("0 (0)"));
    QCOMPARE(hp->value("crc"), QString("0 / 0"));
    QTableWidget* st = hp->streams();
    bool imuSeen = false;
    for (int r = 0; r < st->rowCount(); ++r)
      if (st->item(r, 0)->text() == "IMU") {
        imuSeen = true;
        QCOMPARE(st->item(r, 1)->text(), QString::number(sentByType[std::uint8_t(link::MsgType::ImuIncrements)]));
      }
    QVERIFY(imuSeen);
    QVERIFY(hp->value("recording").contains("records"));
    QVERIFY(QFileInfo(scr).size() > 1000);

    // Procedure: every step was current at some snapshot, and all three were checked.
    std::set<int> steps;
    for (const auto& args : snaps) steps.insert(args.at(0).value<LiveSnapshotPtr>()->guidance.step);
    QVERIFY(steps.count(0) && steps.count(1) && steps.count(2));
    ProcedurePanel* pp = w.procedurePanel();
    QCOMPARE(pp->highestStep(), 2);
    QCOMPARE(pp->checks()->count(), 3);
    QVERIFY(pp->stepLabel()->text().contains("3"));
    QVERIFY(pp->observability()->count() >= 1);
    QVERIFY(pp->messages()->count() >= 1);

    // Plots hold the live estimates.
    const RunResult& r = *e->result;
    QVERIFY(r.history.size() >= 40);  // the engine starts at the alignment (16 s)
    for (TimePlot* p : w.timePlots()) QVERIFY(p->pointCount() >= 40);
    QVERIFY(w.innovationPlot()->pointCount() >= 40);
    QVERIFY(std::abs(r.endTime - 60.0) < 0.05);
    QCOMPARE(w.sessionController()->state(), SessionController::State::Idle);
  }

  void guidanceWordedInTheUiLanguage() {
    // In English the panel's words are the core's (so the two cannot drift apart); in Chinese
    // they are translated, numbers and plan labels kept.
    QVERIFY(installLanguage("en"));
    Plan plan = Plan::paperDefault();
    Segment slew;
    slew.type = SegmentType::RotateTo;
    slew.target = Euler{10 * units::kDeg, 20 * units::kDeg, 30 * units::kDeg};
    slew.maxRate = 5 * units::kDeg;
    plan.segments.push_back(slew);
    Segment unlabelled;
    unlabelled.type = SegmentType::Rotate;
    unlabelled.axisName = "x";
    unlabelled.axis = Vec3::UnitX();
    unlabelled.rate = -10 * units::kDeg;
    unlabelled.angle = -30 * units::kDeg;
    plan.segments.push_back(unlabelled);
    live::Guidance g(plan);
    QCOMPARE(static_cast<int>(g.steps().size()), 9);
    for (const live::GuidanceStep& st : g.steps())
      QCOMPARE(ProcedurePanel::instructionText(st), QString::fromStdString(st.instruction));
    // Checks: drive the gyros through the plan, the second rotation only half way, so one fails.
    const double dt = 0.01;
    Trajectory traj(plan);
    const long steps = std::lround((traj.duration() + 2.0) / dt);
    for (long k = 1; k <= steps; ++k) {
      const double t = static_cast<double>(k) * dt;
      Vec3 w = traj.bodyRate(std::min(t - 0.5 * dt, traj.duration()));
      if (t > 500 && t < 504) w *= 0.5;
      g.onImu(t, w * dt, dt);
    }
    QCOMPARE(static_cast<int>(g.checks().size()), 9);
    int failed = 0;
    for (const live::StepCheck& c : g.checks()) {
      QCOMPARE(ProcedurePanel::checkText(c, &g.steps()[c.step]), QString::fromStdString(c.text));
      failed += c.ok ? 0 : 1;
    }
    QVERIFY(failed >= 1);
    StateVec s0 = StateVec::Constant(1.0), s1 = StateVec::Constant(1.0);
    s1.head<10>().setConstant(0.1);
    for (const ObservabilityStatus& o : observabilityStatus(s0, s1)) {
      // the same words; the GUI names the state with its symbol (phi_E -> φE)
      QString core = QString::fromStdString(o.text);
      core.replace(QString::fromUtf8(kStateNames[o.state].data(), static_cast<int>(kStateNames[o.state].size())),
                   stateLabel(o.state));
      QCOMPARE(ProcedurePanel::observabilityText(o), core);
    }
    // Chinese
    QVERIFY(installLanguage("zh_CN"));
    const QString hold = ProcedurePanel::instructionText(g.steps()[0]);
    QVERIFY2(hold.contains(QStringLiteral("300")) && hold != QString::fromStdString(g.steps()[0].instruction),
             qPrintable(hold));
    const QString rot = ProcedurePanel::instructionText(g.steps()[8]);
    QVERIFY2(rot.contains(QStringLiteral("-30")) && !rot.contains(QStringLiteral("rotate")), qPrintable(rot));
    QVERIFY(!g.checks()[3].ok);  // the roll done at half rate
    const QString warn = ProcedurePanel::checkText(g.checks()[3], &g.steps()[3]);
    QVERIFY2(!warn.contains(QStringLiteral("WARNING")) && warn.contains(QString::fromUtf8("警告")), qPrintable(warn));
    const auto obs = observabilityStatus(s0, s1);
    const QString az = ProcedurePanel::observabilityText(obs[kAlpha + 2]);
    QVERIFY2(!az.contains(QStringLiteral("not observable")), qPrintable(az));
    QVERIFY(installLanguage("en"));
  }

  void deviceLogSource() {
    // Logs written from a simulation of a short sky-wide session: an IMU table and a star table of
    // unidentified spots. The "Device log..." source imports them and runs the replay pipeline:
    // the same summary as importLogs applied to a pipeline here, and the certificate names the logs.
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    Scenario sc = Scenario::preset("sky-wide");
    sc.plan = shortScenario().plan;
    sc.star.starsPerFrame = 8;  // lost in space needs a few stars a frame
    const QString ip = dir.filePath("imu.txt"), sp = dir.filePath("stars.txt"), bad = dir.filePath("bad.txt");
    QVERIFY(test::writeSimulatedLogs(sc, 7, ip.toStdString(), sp.toStdString()) >= 50);
    const std::string stars = [&] {
      std::ifstream in(sp.toStdString());
      return std::string(std::istreambuf_iterator<char>(in), {});
    }();
    std::ofstream(bad.toStdString()) << "t[s] code id u_x u_y u_z sigma[arcsec]\n1.0 0 0 0 0 x 1\n";

    // Imports of earlier runs of this test (the same logs: the simulation is seeded) would be reused.
    QDir earlier(QFileInfo(LinkSettingsPanel::defaultRecordPath()).absolutePath());
    for (const QString& f : earlier.entryList({QStringLiteral("import-imu-*")}, QDir::Files)) earlier.remove(f);

    MainWindow w;
    w.setQuiet(true);
    w.setScenario(sc);
    w.resize(1500, 950);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    SourceSelector* src = w.sourceSelector();
    src->setSource(SourceSelector::Source::DeviceLog);
    QVERIFY(src->logSummary()->isVisible());
    QCOMPARE(src->logSummary()->text(), QString("no logs chosen"));
    // A bad star log: refused, naming file:line:column; nothing starts.
    QSignalSpy finished(&w, &MainWindow::runFinished);
    QSignalSpy refused(&w, &MainWindow::startRefused);
    src->setDeviceLogs({ip, bad, {}, QStringLiteral("auto"), {}, {}});
    w.startRun();
    // The import runs on a worker: the window is busy (Start disabled) until it fails.
    QVERIFY(w.busy());
    QVERIFY(refused.wait(30000));
    QVERIFY(!w.busy());
    QCOMPARE(w.sessionController()->state(), SessionController::State::Idle);
    QVERIFY2(refused.at(0).at(0).toString().contains("bad.txt:2:13: expected u_z"),
             qPrintable(refused.at(0).at(0).toString()));
    const QString msg = w.statusBar()->currentMessage();
    QVERIFY2(msg.contains("bad.txt:2:13: expected u_z"), qPrintable(msg));
    QCOMPARE(finished.count(), 0);
    // The good logs run to the end.
    src->setDeviceLogs({ip, sp, {}, QStringLiteral("auto"), {}, {}});
    QCOMPARE(src->logSummary()->text(), QString("imu.txt + stars.txt"));
    if (const QByteArray shots = qgetenv("STARCAL_SHOT_DIR"); !shots.isEmpty()) {  // for looking at it
      src->logDialog()->show();
      QVERIFY(QTest::qWaitForWindowExposed(src->logDialog()));
      src->logDialog()->grab().save(QString::fromLocal8Bit(shots) + "/device-log-dialog.png");
      src->logDialog()->hide();
    }
    w.sessionController()->setSpeed(0.0);
    w.startRun();
    QVERIFY(w.busy());
    QVERIFY2(w.statusBar()->currentMessage().contains("Importing the device logs imu.txt and stars.txt"),
             qPrintable(w.statusBar()->currentMessage()));
    QVERIFY(finished.wait(60000));
    QCOMPARE(refused.count(), 1);
    const SessionEndPtr e = w.sessionController()->lastEnd();
    QVERIFY(e && e->result);
    QCOMPARE(e->reason, QString("end of the recording"));
    const nlohmann::json gui = nlohmann::json::parse(e->summaryJson.toStdString());
    QCOMPARE(gui.at("link").at("session").at("imu_samples").get<int>(), int(Simulator(sc, 7).sampleCount()));
    QVERIFY(gui.at("counters").at("stars_used").get<int>() >= 40);
    // The same logs through importLogs and a pipeline here: the same final estimate.
    live::ImportOptions o;
    o.imuFile = ip.toStdString();
    o.starFile = sp.toStdString();
    const live::ImportedSession is = live::importLogs(o, w.runnableScenario());
    live::LivePipeline pipe(is.header);
    for (const live::Record& r : is.records) pipe.apply(r);
    pipe.finish();
    QCOMPARE(gui.at("final").dump(), pipe.summaryJson().at("final").dump());
    // The outcome names the logs, and the recording made from them.
    QVERIFY2(w.lastOutcome().importedFrom.contains(ip) && w.lastOutcome().importedFrom.contains(sp),
             qPrintable(w.lastOutcome().importedFrom));
    QCOMPARE(w.lastOutcome().sourceFile, QFileInfo(src->replayFile()).absoluteFilePath());
    QVERIFY(!w.lastOutcome().sourceSha256.isEmpty());
    QVERIFY(QFileInfo::exists(src->replayFile()));
    QCOMPARE(src->source(), SourceSelector::Source::DeviceLog);
    // Started again with the same logs: the recording made the first time replays (no second
    // import, no second copy on disk) and gives the same final estimate.
    const QString first = src->replayFile();
    const QDir imports = QFileInfo(first).absoluteDir();
    const QStringList filter{QStringLiteral("import-imu-*.scr")};
    const qsizetype copies = imports.entryList(filter, QDir::Files).size();
    const QDateTime written = QFileInfo(first).lastModified();
    w.startRun();
    QCOMPARE(w.sessionController()->state(), SessionController::State::Running);
    QVERIFY2(w.statusBar()->currentMessage().contains("unchanged since their import"),
             qPrintable(w.statusBar()->currentMessage()));
    QVERIFY(finished.wait(60000));
    QCOMPARE(src->replayFile(), first);
    QCOMPARE(imports.entryList(filter, QDir::Files).size(), copies);
    QCOMPARE(QFileInfo(first).lastModified(), written);
    const nlohmann::json again = nlohmann::json::parse(w.sessionController()->lastEnd()->summaryJson.toStdString());
    QCOMPARE(again.at("final").dump(), gui.at("final").dump());
    // A changed log is imported anew, into a recording of its own.
    std::ofstream(sp.toStdString()) << stars.substr(0, stars.rfind('\n', stars.size() - 2) + 1);
    QSignalSpy messages(w.statusBar(), &QStatusBar::messageChanged);
    w.startRun();
    QVERIFY(w.busy());
    QVERIFY(finished.wait(60000));
    bool imported = false;
    for (const QList<QVariant>& m : messages)
      imported = imported || m.at(0).toString().contains("Device logs imported");
    QVERIFY(imported);
    QVERIFY(src->replayFile() != first);
    QCOMPARE(imports.entryList(filter, QDir::Files).size(), copies + 1);
  }

  void badLinkSettingsRefused() {
    MainWindow w;
    w.setQuiet(true);
    w.setScenario(shortScenario());
    w.sourceSelector()->setSource(SourceSelector::Source::Live);
    LinkSettingsPanel* ls = w.linkSettings();
    QSignalSpy started(w.sessionController(), &SessionController::started);

    ls->setRecording(false);
    ls->transport()->setCurrentIndex(int(LinkSettingsPanel::Transport::Udp));
    ls->portEdit()->setText("70000");
    QVERIFY2(ls->errorLabel()->text().contains("port must be an integer 0..65535"),
             qPrintable(ls->errorLabel()->text()));
    w.startRun();
    QCOMPARE(w.sessionController()->state(), SessionController::State::Idle);

    ls->portEdit()->setText("abc");
    QVERIFY(ls->errorLabel()->text().contains("port must be an integer"));
    ls->transport()->setCurrentIndex(int(LinkSettingsPanel::Transport::TcpClient));
    ls->portEdit()->setText("0");
    QVERIFY2(ls->errorLabel()->text().contains("TCP client needs"), qPrintable(ls->errorLabel()->text()));
    w.startRun();
    QCOMPARE(w.sessionController()->state(), SessionController::State::Idle);

    // Errors found when opening the link come back from the worker and are shown too.
    QSignalSpy failed(w.sessionController(), &SessionController::failed);
    ls->transport()->setCurrentIndex(int(LinkSettingsPanel::Transport::Udp));
    ls->hostEdit()->setText("999.1.1.1");
    ls->portEdit()->setText("5600");
    QVERIFY(ls->errorLabel()->text().isEmpty());
    w.startRun();
    QVERIFY(failed.wait(5000));
    QVERIFY2(ls->errorLabel()->text().contains("not an address"), qPrintable(ls->errorLabel()->text()));
    QCOMPARE(w.sessionController()->state(), SessionController::State::Idle);

    QUdpSocket busy;
    QVERIFY(busy.bind(QHostAddress::LocalHost, 0, QUdpSocket::DontShareAddress));
    ls->hostEdit()->setText("127.0.0.1");
    ls->portEdit()->setText(QString::number(busy.localPort()));
    w.startRun();
    QVERIFY(failed.wait(5000));
    QVERIFY2(ls->errorLabel()->text().contains("cannot bind"), qPrintable(ls->errorLabel()->text()));
    QCOMPARE(started.count(), 0);

    // A replay of a file that is not there.
    w.sourceSelector()->setSource(SourceSelector::Source::Replay);
    w.sourceSelector()->setReplayFile("/nonexistent/x.scr");
    const int before = failed.count();
    w.startRun();  // refused before the worker sees it: failed() comes at once
    QCOMPARE(failed.count(), before + 1);
    QVERIFY(failed.last().at(0).toString().contains("does not exist"));
    QCOMPARE(started.count(), 0);
  }
};

QTEST_MAIN(TstGuiLive)
#include "tst_guilive.moc"
