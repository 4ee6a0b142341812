// SPDX-License-Identifier: GPL-3.0-or-later
// A short plan run end to end through the main window (worker thread, batches, plots), waited
// for with QSignalSpy; pause/resume/stop at a paced speed; the observability panel updating
// after a plan edit.
#include <qcustomplot.h>
#include <QMimeData>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <nlohmann/json.hpp>

#include "gui/mainwindow.h"
#include "gui/panels.h"
#include "gui_test_util.h"
#include "innovationplot.h"
#include "observabilityplot.h"
#include "planeditor.h"
#include "planmodel.h"
#include "starfieldview.h"
#include "timeplot.h"
#include "units.h"

using namespace starcal;
using namespace starcal::gui;

namespace {

using test::shortScenario;

}  // namespace

class TstGuiRun : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void shortRunFillsPlots() {
    MainWindow w;
    w.setQuiet(true);
    w.resize(1400, 900);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.setScenario(shortScenario());
    QCOMPARE(w.planEditor()->model()->duration(), 60.0);
    w.sessionController()->setSpeed(0.0);
    QSignalSpy finished(&w, &MainWindow::runFinished);
    QSignalSpy batches(w.sessionController(), &SessionController::batchReady);
    w.startRun();
    QVERIFY(w.sessionController()->state() != SessionController::State::Idle);
    QVERIFY(finished.wait(60000));
    const RunResultPtr r = w.sessionController()->lastResult();
    QVERIFY(r);
    QVERIFY(!r->cancelled);
    QVERIFY(std::abs(r->endTime - 60.0) < 0.02);
    QVERIFY(batches.count() >= 1);
    QVERIFY(r->history.size() >= 60);
    for (TimePlot* p : w.timePlots()) {
      QCOMPARE(p->pointCount(), static_cast<int>(r->history.size()));
      // Error curve equals est - truth in reporting units at the last row.
      const double expect = (r->history.back().est[p->firstState()] - r->history.back().truth[p->firstState()]) *
                            stateScale(p->firstState());
      const double shown = (p->plot()->graph(0)->data()->constEnd() - 1)->value;
      QVERIFY2(std::abs(shown - expect) <= 1e-9 * std::max(1.0, std::abs(expect)), qPrintable(p->title()));
    }
    QCOMPARE(w.innovationPlot()->pointCount(), static_cast<int>(r->innovations.size()));
    QVERIFY(r->innovations.size() >= 55);       // 1 Hz star frames
    QVERIFY(w.starField()->trackCount() >= 4);  // a new star at least every 15 s
    QVERIFY(w.starField()->pointCount() > 0);
    auto* table = w.findChild<QTableWidget*>(QStringLiteral("final-estimates"));
    QVERIFY(table);
    QVERIFY(!table->item(FinalTable::rowOf(kAlpha), 1)->text().isEmpty());
    // Time axes are linked: zooming one plot moves the others.
    w.timePlots()[0]->plot()->xAxis->setRange(10, 30);
    QCOMPARE(w.timePlots()[3]->plot()->xAxis->range().lower, 10.0);
    QCOMPARE(w.innovationPlot()->plot()->xAxis->range().upper, 30.0);
    // Switching to estimate vs truth keeps the data.
    w.timePlots()[4]->setMode(TimePlot::Mode::EstimateTruth);
    QCOMPARE(w.timePlots()[4]->pointCount(), static_cast<int>(r->history.size()));
  }

  void pauseResumeStop() {
    MainWindow w;
    w.setQuiet(true);
    w.setScenario(shortScenario());
    w.sessionController()->setSpeed(20.0);  // 60 s of plan in 3 s
    QSignalSpy finished(&w, &MainWindow::runFinished);
    QSignalSpy progress(w.sessionController(), &SessionController::progress);
    w.startRun();
    QTRY_VERIFY_WITH_TIMEOUT(progress.count() >= 3, 10000);
    w.togglePause();
    QCOMPARE(w.sessionController()->state(), SessionController::State::Paused);
    QTest::qWait(100);
    const int before = progress.count();
    QTest::qWait(300);
    QVERIFY(progress.count() - before <= 1);  // nothing moves while paused
    w.togglePause();
    QCOMPARE(w.sessionController()->state(), SessionController::State::Running);
    QTRY_VERIFY_WITH_TIMEOUT(progress.count() > before + 2, 10000);
    w.stopRun();
    QVERIFY(finished.wait(10000));
    const RunResultPtr r = w.sessionController()->lastResult();
    QVERIFY(r->cancelled);
    QVERIFY(r->endTime < 60.0);
    QCOMPARE(w.sessionController()->state(), SessionController::State::Idle);
  }

  void dragAndDropFiles() {
    MainWindow w;
    w.setQuiet(true);
    w.resize(1200, 800);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    auto write = [&](const QString& name, const QByteArray& text) {
      QFile f(dir.filePath(name));
      if (!f.open(QIODevice::WriteOnly)) return QString();
      f.write(text);
      return f.fileName();
    };
    Scenario g3 = Scenario::preset("paper-group3");
    const QString scenarioFile = write("g3.json", QByteArray::fromStdString(g3.toJson().dump(2)));
    const QString planFile = write("short-plan.json", QByteArray::fromStdString(shortScenario().plan.toJson().dump(2)));
    const QString notes = write("notes.txt", "not a plan");
    const QString broken = write("broken.json", "{\n  \"imu\": {\n    \"rate_hz\": ,\n  }\n}\n");
    auto mime = [](const QStringList& files) {
      auto* m = new QMimeData;
      QList<QUrl> urls;
      for (const QString& f : files) urls << QUrl::fromLocalFile(f);
      m->setUrls(urls);
      return m;
    };
    auto enterAccepted = [&](const QStringList& files) {
      std::unique_ptr<QMimeData> m(mime(files));
      QDragEnterEvent e(QPoint(50, 50), Qt::CopyAction, m.get(), Qt::LeftButton, Qt::NoModifier);
      QCoreApplication::sendEvent(&w, &e);
      return e.isAccepted();
    };
    auto drop = [&](const QStringList& files) {
      // As a real drag: Qt delivers the drop to the widget that accepted the drag's entry.
      QVERIFY(enterAccepted(files));
      std::unique_ptr<QMimeData> m(mime(files));
      QDropEvent e(QPointF(50, 50), Qt::CopyAction, m.get(), Qt::LeftButton, Qt::NoModifier);
      QCoreApplication::sendEvent(&w, &e);
    };
    QVERIFY(!enterAccepted({notes}));  // only JSON files are taken
    QVERIFY(enterAccepted({scenarioFile}));
    // A plan and a scenario dropped together: the scenario first, then its plan replaced.
    drop({planFile, scenarioFile});
    QCOMPARE(w.scenario().star.mode, StarMode::Boresight);  // group 3: the star on the boresight
    QCOMPARE(w.planEditor()->model()->duration(), 60.0);
    // A broken file: nothing changes, and the message names the file and the line.
    const std::string before = w.scenario().toJson().dump();
    drop({broken});
    QCOMPARE(w.scenario().toJson().dump(), before);
    const QString msg = w.statusBar()->currentMessage();
    QVERIFY2(msg.contains(QStringLiteral("broken.json:3:")), qPrintable(msg));
  }

  void observabilityFollowsPlanEdits() {
    if (!ObservabilityController::available()) QSKIP("core built without the observability analysis");
    MainWindow w;
    w.setQuiet(true);
    QSignalSpy ready(w.observability(), &ObservabilityController::reportReady);
    w.setScenario(shortScenario());
    QVERIFY(ready.wait(60000));
    // A burst of edits gives one more analysis, not one per edit (debounced).
    ready.clear();
    PlanModel* m = w.planEditor()->model();
    for (int i = 0; i < 5; ++i) m->setData(m->index(2, PlanModel::ColUntil), QString::number(70 + 10 * i));
    QVERIFY(ready.wait(60000));
    QTest::qWait(800);
    QCOMPARE(ready.count(), 1);
    const ObservabilityPtr o = w.observability()->last();
    QVERIFY(o);
    QVERIFY(std::abs(o->duration - 110.0) < 1e-6);
    auto* table = w.findChild<QTableWidget*>(QStringLiteral("predicted-sigma"));
    QVERIFY(table);
    QVERIFY(table->item(12, 2)->text() != QStringLiteral("—"));
  }

  void starFieldKeepsTheNewestTracks() {
    // Lost-in-space sessions see many stars: beyond kMaxTracks the track seen longest ago goes.
    // Stars arriving in falling key order made the new track the map's first entry, which was
    // evicted at once and then dereferenced (a crash replaying device logs with spots).
    StarFieldView v;
    std::vector<InnovationRow> rows;
    const int n = StarFieldView::kMaxTracks + 40;
    for (int i = 0; i < n; ++i) {
      InnovationRow r;
      r.t = i;
      r.star = n - i;  // falling keys
      r.r_s = Vec3(0.01 * (i % 7), -0.01 * (i % 5), 1.0).normalized();
      rows.push_back(r);
      if (rows.size() == 8 || i == n - 1) {
        v.appendInnovations(rows);
        rows.clear();
      }
    }
    QCOMPARE(v.trackCount(), StarFieldView::kMaxTracks);
    QCOMPARE(v.pointCount(), StarFieldView::kMaxTracks);
    // A star seen again keeps its track; the others age out first.
    InnovationRow again;
    again.t = n;
    again.star = 1;  // the last one added
    v.appendInnovations({again});
    QCOMPARE(v.trackCount(), StarFieldView::kMaxTracks);
    QCOMPARE(v.pointCount(), StarFieldView::kMaxTracks + 1);
  }

  void observabilityLegendFitsTheWidth() {
    // All fifteen states: five columns (three rows) where they fit, otherwise a row per group of
    // x, y, z (a laptop-size window gives the plot about 330 px); the legend stays inside the axes.
    if (!ObservabilityController::available()) QSKIP("core built without the observability analysis");
    ObservabilityPlot p;
    p.setReport(analyzeObservability(Scenario::preset("paper-group1")));
    for (const auto& [width, rows] : {std::pair{1000, 3}, std::pair{330, 5}, std::pair{1000, 3}}) {
      p.resize(width, 470);
      p.show();
      QVERIFY(QTest::qWaitForWindowExposed(&p));
      p.plot()->replot();
      const QRect legend = p.plot()->legend->outerRect(), axes = p.plot()->axisRect()->rect();
      QCOMPARE(p.plot()->legend->rowCount(), rows);
      QVERIFY2(legend.left() >= axes.left() && legend.right() <= axes.right(),
               qPrintable(QString("width %1: legend x %2..%3, axes x %4..%5")
                              .arg(width)
                              .arg(legend.left())
                              .arg(legend.right())
                              .arg(axes.left())
                              .arg(axes.right())));
    }
  }
};

QTEST_MAIN(TstGuiRun)
#include "tst_guirun.moc"
