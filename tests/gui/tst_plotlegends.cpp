// SPDX-License-Identifier: GPL-3.0-or-later
// Legends outside the data (issue 28 item 2): after a short run and a small Monte Carlo, every
// legend of every plot of the window (the five time plots, innovations and NIS, the star field,
// the observability degree, the plan timeline) and of the Monte Carlo histogram lies outside
// every axis rect of its plot and inside the plot, at the laptop size and a large one.
#include <qcustomplot.h>
#include <QSignalSpy>
#include <QtTest>

#include "gui/i18n.h"
#include "gui/mainwindow.h"
#include "gui/montecarlowindow.h"
#include "gui/observabilitycontroller.h"
#include "gui/panels.h"
#include "gui/sessioncontroller.h"
#include "gui_test_util.h"
#include "innovationplot.h"
#include "observabilityplot.h"
#include "plotstyle.h"

using namespace starcal;
using namespace starcal::gui;

namespace {

/// The legends of plot: its own and any other laid out in it (the NIS legend), with items.
QList<QCPLegend*> legendsOf(QCustomPlot* plot) {
  QList<QCPLegend*> v;
  for (QCPLayoutElement* e : plot->plotLayout()->elements(true))
    if (auto* l = qobject_cast<QCPLegend*>(e); l && l->visible() && l->itemCount() > 0) v << l;
  return v;
}

/// "" when every legend of plot is outside every axis rect and inside the plot, else what is not.
QString legendProblems(QCustomPlot* plot) {
  plot->replot(QCustomPlot::rpImmediateRefresh);  // lays the plot out at its size
  QString bad;
  const QList<QCPLegend*> legends = legendsOf(plot);
  if (legends.isEmpty()) return QStringLiteral("%1: no legend with entries").arg(plot->objectName());
  for (QCPLegend* l : legends) {
    const QRect lr = l->outerRect();
    for (QCPAxisRect* ar : plot->axisRects())
      if (lr.intersects(ar->rect()))
        bad += QStringLiteral("%1: legend (%2,%3 %4x%5) covers the data area (%6,%7 %8x%9); ")
                   .arg(plot->objectName())
                   .arg(lr.x())
                   .arg(lr.y())
                   .arg(lr.width())
                   .arg(lr.height())
                   .arg(ar->rect().x())
                   .arg(ar->rect().y())
                   .arg(ar->rect().width())
                   .arg(ar->rect().height());
    // One pixel of slack: the layout rounds its rows, and the last row may end on the edge.
    if (!plot->rect().adjusted(-1, -1, 1, 1).contains(lr))
      bad += QStringLiteral("%1: legend (%2,%3 %4x%5) cut by the plot's edge (%6x%7); ")
                 .arg(plot->objectName())
                 .arg(lr.x())
                 .arg(lr.y())
                 .arg(lr.width())
                 .arg(lr.height())
                 .arg(plot->width())
                 .arg(plot->height());
  }
  return bad;
}

}  // namespace

class TstPlotLegends : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QVERIFY(installLanguage("en"));
  }

  void everyLegendOutsideTheData_data() {
    QTest::addColumn<QSize>("size");
    QTest::newRow("1366x740") << QSize(1366, 740);
    QTest::newRow("1920x1080") << QSize(1920, 1080);
  }
  void everyLegendOutsideTheData() {
    QFETCH(QSize, size);
    MainWindow w;
    w.setQuiet(true);
    w.resize(size);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.setScenario(test::shortScenario());
    QTRY_VERIFY_WITH_TIMEOUT(!w.observability()->busy() && w.observability()->last(), 30000);
    // Every visible plot on every tab, before the run (the plan dock folds while a run goes on a
    // short window) and after it (the innovations and the star field have their data).
    QString bad;
    int checked = 0;
    auto checkShownPlots = [&](bool recheck) {
      for (int t = 0; t < w.tabs()->count(); ++t) {
        w.tabs()->setCurrentIndex(t);
        QCoreApplication::processEvents();
        for (QCustomPlot* p : w.allPlots())
          if (p->isVisible() && p->width() > 0 && p->height() > 0 &&
              (recheck || !p->property("legend-checked").toBool())) {
            bad += legendProblems(p);
            if (!p->property("legend-checked").toBool()) ++checked;
            p->setProperty("legend-checked", true);
          }
      }
    };
    checkShownPlots(false);
    w.sessionController()->setSpeed(0.0);
    QSignalSpy finished(&w, &MainWindow::runFinished);
    w.startRun();
    QVERIFY(finished.wait(60000));
    QTRY_VERIFY_WITH_TIMEOUT(!w.observability()->busy() && w.observability()->last(), 30000);
    checkShownPlots(true);
    // Five time plots, innovations (with NIS), star field, observability, plan timeline.
    QString unseen;
    for (QCustomPlot* p : w.allPlots())
      if (!p->property("legend-checked").toBool())
        unseen += QStringLiteral("%1 (%2x%3, %4) ")
                      .arg(p->objectName())
                      .arg(p->width())
                      .arg(p->height())
                      .arg(p->isVisible() ? "shown" : "hidden");
    QVERIFY2(checked == 9, qPrintable("not shown: " + unseen));
    MonteCarloWindow* mc = w.monteCarloWindow();
    mc->setRuns(4);
    mc->show();
    QSignalSpy mcDone(mc, &MonteCarloWindow::finished);
    mc->start();
    QVERIFY(mcDone.wait(120000));
    QCoreApplication::processEvents();
    bad += legendProblems(mc->histogram());
    QVERIFY2(bad.isEmpty(), qPrintable(bad));
    // The innovation plot has two legends (innovations, NIS), both checked above.
    QCOMPARE(legendsOf(w.innovationPlot()->plot()).size(), 2);
  }

  void segmentMarkersCarryTheTurnsNames() {
    // paper-group1: heading +90 deg, roll +45 deg, roll -45 deg on the observability plot, each at
    // its turn's start; the holds between them unnamed.
    MainWindow w;
    w.setQuiet(true);
    w.show();
    w.loadPreset(QStringLiteral("paper-group1"));
    QTRY_VERIFY_WITH_TIMEOUT(!w.observability()->busy() && w.observability()->last(), 30000);
    QCustomPlot* p = w.observabilityPanel()->plot()->plot();
    QStringList names;
    QList<double> at;
    for (int i = 0; i < p->itemCount(); ++i)
      if (p->item(i)->objectName() == QLatin1String("segment-name")) {
        auto* t = qobject_cast<QCPItemText*>(p->item(i));
        if (!t) QFAIL("a segment name that is not a text item");
        names << t->text();
        at << t->position->coords().x();
      }
    QCOMPARE(names, QStringList({"heading +90 deg", "roll +45 deg", "roll -45 deg"}));
    QCOMPARE(at, QList<double>({300.0, 500.0, 800.0}));
    // Unlabelled turns are named by axis and angle.
    Plan plan;
    Segment h, r;
    h.duration = 10;
    r.type = SegmentType::Rotate;
    r.axisName = "y";
    r.axis = Vec3::UnitY();
    r.rate = -0.25;
    r.duration = 1;
    plan.segments = {h, r, h};
    QCOMPARE(segmentNames(plan, Trajectory(plan).spans()),
             QStringList({QString(), QString::fromUtf8("y -14°"), QString()}));
  }
};

QTEST_MAIN(TstPlotLegends)
#include "tst_plotlegends.moc"
