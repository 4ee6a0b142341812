// SPDX-License-Identifier: GPL-3.0-or-later
// Issue 22, item 4: opening a recording in the workbench loads the scenario of its header into
// the plan editor, the Observability tab (and its plan checks) and the Sky tab, asking first when
// the scenario being edited has unsaved changes; the certificate of the replay then agrees with
// itself: its plan table and its plan checks are the recording's (Figure 7 is drawn from the same
// analysis). Before, the window kept showing paper-group1 while the replay ran another plan.
#include <QApplication>
#include <QLabel>
#include <QListWidget>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

#include <set>

#include "../cli_test_util.h"
#include "gui/livepanels.h"
#include "gui/mainwindow.h"
#include "gui/panels.h"
#include "gui/skypanel.h"
#include "gui_test_util.h"
#include "observability.h"
#include "planeditor.h"
#include "receiver/live_pipeline.h"
#include "receiver/recording.h"
#include "scenarioform.h"
#include "simdevice/sim_device.h"
#include "sky/pointing.h"
#include "units.h"

using namespace starcal;
using namespace starcal::gui;

namespace {

/// A session unlike paper-group1: 140 s, five segments, two turns about other axes, its own name.
Scenario recordedScenario() {
  Scenario sc = test::shortScenario();
  sc.name = "recorded-session";
  Segment y, h3;
  y.type = SegmentType::Rotate;
  y.axisName = "x";
  y.axis = Vec3::UnitX();
  y.rate = 10 * units::kDeg;
  y.duration = 4.0;
  y.label = "tilt x +40 deg";
  h3.until = 140.0;
  sc.plan.segments.push_back(y);
  sc.plan.segments.push_back(h3);
  return Scenario::fromJson(sc.toJson(), "scenario");
}

/// The recording of the simulated device playing sc (testutil::writeRecording, tests/cli_test_util.h).
void writeRecording(const QString& path, const Scenario& sc) {
  testutil::writeRecording(path, sc.toJson().dump().c_str());
}

QString pdfText(const QString& pdf) {
  QProcess p;
  p.start(QStringLiteral("pdftotext"), {QStringLiteral("-enc"), QStringLiteral("UTF-8"), pdf, QStringLiteral("-")});
  if (!p.waitForFinished(60000) || p.exitCode() != 0) return QStringLiteral("pdftotext failed");
  return QString::fromUtf8(p.readAllStandardOutput())
      .replace(QChar(0xFB01), QStringLiteral("fi"))
      .replace(QChar(0xFB02), QStringLiteral("fl"));
}

QStringList checkTexts(const std::vector<PlanCheck>& checks) {
  QStringList out;
  for (const PlanCheck& c : sortedChecks(checks))
    out << checkDisplayText(c).replace(QLatin1Char('\n'), QLatin1Char(' ')).left(40);
  return out;
}

}  // namespace

class TstGuiReplayPlan : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void replayShowsTheRecordingsPlan() {
    QTemporaryDir dir;
    const QString scr = dir.filePath(QStringLiteral("session.scr"));
    const Scenario rec = recordedScenario();
    writeRecording(scr, rec);
    MainWindow w;
    w.setQuiet(true);
    w.resize(1600, 1000);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QCOMPARE(w.planEditor()->plan().segments.size(), Scenario::preset("paper-group1").plan.segments.size());
    // Chosen in the run panel's source selector (Browse or the file name typed in).
    emit w.sourceSelector()->recordingChosen(scr);
    QCOMPARE(w.sourceSelector()->source(), SourceSelector::Source::Replay);
    QCOMPARE(w.sourceSelector()->replayFile(), scr);
    QCOMPARE(QString::fromStdString(w.scenario().name), QString("recorded-session"));
    QCOMPARE(w.planEditor()->plan().segments.size(), rec.plan.segments.size());
    QCOMPARE(QString::fromStdString(w.planEditor()->plan().segments[3].label), QString("tilt x +40 deg"));
    // The Observability tab and its checks: the recording's plan.
    const Scenario resolved = sky::resolvedPointing(rec);
    const ObservabilityReport expected = analyzeObservability(resolved, [&] {
      ObservabilityOptions o;
      o.stepInterval = resolved.filter.covarianceInterval;
      o.target = resolved.sigmaTarget;
      return o;
    }());
    QTRY_VERIFY_WITH_TIMEOUT(w.observability()->lastFor(w.runnableScenario()) != nullptr, 60000);
    QCOMPARE(w.observability()->last()->duration, expected.duration);
    QStringList shown;
    for (int i = 0; i < w.observabilityPanel()->checks()->count(); ++i)
      shown << w.observabilityPanel()->checks()->item(i)->text().replace(QLatin1Char('\n'), QLatin1Char(' ')).left(40);
    QCOMPARE(shown, checkTexts(expected.checks));
    // The Sky tab: the stars of the recording's dwells (segments 1, 3 and 5; paper-group1 dwells in
    // 1, 3, 5 and 7).
    w.tabs()->setCurrentWidget(w.skyPanel());
    const auto dwellSegments = [&w] {
      std::set<QString> seg;
      QTableWidget* t = w.skyPanel()->dwellTable();
      for (int r = 0; r < t->rowCount(); ++r) seg.insert(t->item(r, 0)->text());
      return seg;
    };
    QTRY_VERIFY_WITH_TIMEOUT(dwellSegments() == (std::set<QString>{"1", "3", "5"}), 10000);

    // The replay and its certificate: the plan table and the plan checks are the recording's.
    w.setRunSpeed(0.0);
    QSignalSpy finished(&w, &MainWindow::runFinished);
    w.startRun();
    QVERIFY(finished.wait(240000));
    QCOMPARE(w.lastOutcome().source, RunOutcome::Source::Replay);
    QCOMPARE(w.sessionController()->lastResult()->scenario.plan.segments.size(), rec.plan.segments.size());
    const QString pdf = dir.filePath(QStringLiteral("replay.pdf"));
    QString err;
    QVERIFY2(w.exportReport(pdf, &err), qPrintable(err));
    const QString text = pdfText(pdf).simplified();
    QVERIFY2(text.contains(QStringLiteral("tilt x +40 deg")), qPrintable(text));
    QVERIFY2(!text.contains(QStringLiteral("roll +45 deg")), qPrintable(text));  // paper-group1's plan
    QVERIFY2(!text.contains(QStringLiteral("No observability analysis")), qPrintable(text));
    for (const QString& c : checkTexts(expected.checks))
      QVERIFY2(text.contains(c.simplified().left(30)), qPrintable(c + "\n" + text));
    // The plan the paper group's analysis would have warned about is absent.
    const ObservabilityReport paper = analyzeObservability(Scenario::preset("paper-group1"));
    for (const QString& c : checkTexts(paper.checks))
      if (!checkTexts(expected.checks).contains(c)) QVERIFY2(!text.contains(c.simplified().left(30)), qPrintable(c));
  }

  /// The scripted workbench (`starcal --replay FILE --run --report PDF --quit`, the way the issue
  /// found it): the certificate of the replay has the recording's plan and the plan checks of the
  /// recording's analysis, not paper-group1's. STARCAL_GUI_BINARY runs another build's starcal.
  void scriptedReplayCertificate() {
    QTemporaryDir dir;
    const QString scr = dir.filePath(QStringLiteral("session.scr"));
    const Scenario rec = recordedScenario();
    writeRecording(scr, rec);
    const QString pdf = dir.filePath(QStringLiteral("replay.pdf"));
    const QByteArray other = qgetenv("STARCAL_GUI_BINARY");
    QProcess p;
    p.setWorkingDirectory(dir.path());
    p.start(other.isEmpty() ? QStringLiteral(STARCAL_BINARY_DIR "/app/starcal") : QString::fromLocal8Bit(other),
            {QStringLiteral("-platform"), QStringLiteral("offscreen"), QStringLiteral("--replay"), scr,
             QStringLiteral("--run"), QStringLiteral("--report"), pdf, QStringLiteral("--quit")});
    QVERIFY(p.waitForFinished(240000));
    QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
    const QString text = pdfText(pdf).simplified();
    QVERIFY2(text.contains(QStringLiteral("tilt x +40 deg")), qPrintable(text));
    QVERIFY2(!text.contains(QStringLiteral("No observability analysis")), qPrintable(text));
    const Scenario resolved = sky::resolvedPointing(rec);
    ObservabilityOptions o;
    o.stepInterval = resolved.filter.covarianceInterval;
    o.target = resolved.sigmaTarget;
    const QStringList expected = checkTexts(analyzeObservability(resolved, o).checks);
    for (const QString& c : expected) QVERIFY2(text.contains(c.simplified().left(30)), qPrintable(c + "\n" + text));
    for (const QString& c : checkTexts(analyzeObservability(Scenario::preset("paper-group1")).checks))
      if (!expected.contains(c)) QVERIFY2(!text.contains(c.simplified().left(30)), qPrintable(c + "\n" + text));
  }

  /// Unsaved edits are asked about: Cancel keeps them (the replay still runs the recording's
  /// scenario), Discard loads the recording's.
  void unsavedEditsAreAskedAbout() {
    QTemporaryDir dir;
    const QString scr = dir.filePath(QStringLiteral("session.scr"));
    writeRecording(scr, recordedScenario());
    MainWindow w;  // not quiet: it asks
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    emit w.scenarioForm()->scenarioChanged();  // an edit: the window title gets its "*"
    QVERIFY(w.windowTitle().contains(QLatin1Char('*')));
    const std::size_t before = w.planEditor()->plan().segments.size();
    auto answer = [](QMessageBox::StandardButton b) {
      QTimer::singleShot(200, [b] {
        auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
        QVERIFY(box);
        box->button(b)->click();
      });
    };
    answer(QMessageBox::Cancel);
    QVERIFY(w.openRecording(scr));
    QCOMPARE(w.planEditor()->plan().segments.size(), before);
    QCOMPARE(w.sourceSelector()->source(), SourceSelector::Source::Replay);
    answer(QMessageBox::Discard);
    QVERIFY(w.openRecording(scr));
    QCOMPARE(w.planEditor()->plan().segments.size(), recordedScenario().plan.segments.size());
    QVERIFY(!w.windowTitle().contains(QLatin1Char('*')));
    // A file that is not a recording: refused with the reason, nothing replaced.
    const QString bad = dir.filePath(QStringLiteral("bad.scr"));
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("not a recording");
    f.close();
    w.setQuiet(true);
    QString err;
    QVERIFY(!w.openRecording(bad, &err));
    QVERIFY2(err.contains(QStringLiteral("bad.scr")), qPrintable(err));
  }
};

QTEST_MAIN(TstGuiReplayPlan)
#include "tst_guireplayplan.moc"
