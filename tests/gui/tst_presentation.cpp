// SPDX-License-Identifier: GPL-3.0-or-later
// View > Presentation mode (issue 28 item 6): text of at least 18 pt in the window and in every
// plot, data lines of at least 3 px (also for curves rebuilt while it is on), one state group on
// the Observability plot, the docks and toolbars hidden; off gives back the docks, the fonts and
// the pens.
#include <qcustomplot.h>
#include <QAction>
#include <QDockWidget>
#include <QLabel>
#include <QTableWidget>
#include <QToolBar>
#include <QtTest>

#include "gui/i18n.h"
#include "gui/mainwindow.h"
#include "gui/observabilitycontroller.h"
#include "gui/panels.h"
#include "observabilityplot.h"
#include "presentation.h"
#include "states.h"
#include "timeplot.h"

using namespace starcal;
using namespace starcal::gui;

namespace {

/// The smallest font and the thinnest data line of plot after a replot (pt, px).
void plotExtremes(QCustomPlot* plot, double* minFont, double* minPen) {
  plot->replot(QCustomPlot::rpImmediateRefresh);
  *minFont = 1e9;
  *minPen = 1e9;
  for (QCPAxisRect* r : plot->axisRects())
    for (QCPAxis* a : r->axes())
      if (a->visible()) *minFont = std::min({*minFont, a->tickLabelFont().pointSizeF(), a->labelFont().pointSizeF()});
  for (QCPLayoutElement* e : plot->plotLayout()->elements(true)) {
    if (auto* l = qobject_cast<QCPLegend*>(e); l && l->visible())
      for (int i = 0; i < l->itemCount(); ++i) *minFont = std::min(*minFont, l->item(i)->font().pointSizeF());
    if (auto* t = qobject_cast<QCPTextElement*>(e); t && !t->text().isEmpty())
      *minFont = std::min(*minFont, t->font().pointSizeF());
  }
  for (int i = 0; i < plot->plottableCount(); ++i) {
    const QPen p = plot->plottable(i)->pen();
    if (p.style() != Qt::NoPen) *minPen = std::min(*minPen, p.widthF());
  }
}

}  // namespace

class TstPresentation : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QVERIFY(installLanguage("en"));
  }

  void largeTextThickLinesNoDocks() {
    MainWindow w;
    w.setQuiet(true);
    w.resize(1920, 1080);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QTRY_VERIFY_WITH_TIMEOUT(!w.observability()->busy() && w.observability()->last(), 30000);
    w.observabilityPanel()->plot()->setGroup(-1);  // all states
    double normalFont = 0, normalPen = 0;
    plotExtremes(w.timePlots().first()->plot(), &normalFont, &normalPen);
    QVERIFY2(normalFont < 18.0 && normalPen < 3.0, "the normal view is already the presentation's");
    int docksShown = 0;
    for (QDockWidget* d : w.findChildren<QDockWidget*>()) docksShown += d->isVisible();
    QVERIFY(docksShown > 0);

    // On, through the View menu's action.
    QAction* act = w.presentationAction();
    QVERIFY(act && act->isCheckable());
    act->trigger();
    QVERIFY(w.presentationMode());
    QCoreApplication::processEvents();
    for (QDockWidget* d : w.findChildren<QDockWidget*>()) QVERIFY2(!d->isVisible(), qPrintable(d->objectName()));
    for (QToolBar* t : w.findChildren<QToolBar*>()) QVERIFY(!t->isVisible());
    QVERIFY(QFontInfo(w.font()).pointSizeF() >= 18.0);
    // Text widgets inherit it: the tab bar, the observability table, the banner.
    QVERIFY(QFontInfo(w.tabs()->tabBar()->font()).pointSizeF() >= 18.0);
    QVERIFY(QFontInfo(w.observabilityPanel()->table()->font()).pointSizeF() >= 18.0);
    QCOMPARE(w.observabilityPanel()->plot()->group(), int(kAlpha));  // one group, not all fifteen
    // The Estimation tab shows one group's plot (alpha's), alone.
    int timePlotsShown = 0;
    for (TimePlot* p : w.timePlots()) timePlotsShown += !p->isHidden();
    QCOMPARE(timePlotsShown, 1);
    QVERIFY(!w.timePlots().at(4)->isHidden());
    // Table rows and the banner grow with the font: no clipped text.
    QTableWidget* table = w.observabilityPanel()->table();
    QVERIFY(table->rowHeight(0) >= table->fontMetrics().height());
    QVERIFY(w.resultBanner()->height() >= 3 * w.resultBanner()->fontMetrics().lineSpacing());
    for (int t = 0; t < w.tabs()->count(); ++t) {
      w.tabs()->setCurrentIndex(t);
      QCoreApplication::processEvents();
      for (QCustomPlot* p : w.allPlots()) {
        if (!p->isVisible() || p->width() == 0) continue;
        double f = 0, pen = 0;
        plotExtremes(p, &f, &pen);
        QVERIFY2(f >= 18.0, qPrintable(QStringLiteral("%1: a %2 pt font").arg(p->objectName()).arg(f)));
        if (p->plottableCount() > 0)
          QVERIFY2(pen >= 3.0, qPrintable(QStringLiteral("%1: a %2 px line").arg(p->objectName()).arg(pen)));
      }
    }
    // Curves rebuilt while it is on (another group) follow it.
    w.observabilityPanel()->plot()->setGroup(kEps);
    double f = 0, pen = 0;
    plotExtremes(w.observabilityPanel()->plot()->plot(), &f, &pen);
    QVERIFY(f >= 18.0 && pen >= 3.0);

    // Off: docks, fonts and pens come back.
    act->trigger();
    QVERIFY(!w.presentationMode());
    QCoreApplication::processEvents();
    int docksBack = 0;
    for (QDockWidget* d : w.findChildren<QDockWidget*>()) docksBack += d->isVisible();
    QCOMPARE(docksBack, docksShown);
    QVERIFY(QFontInfo(w.font()).pointSizeF() < 18.0);
    for (TimePlot* p : w.timePlots()) QVERIFY(!p->isHidden());
    double backFont = 0, backPen = 0;
    plotExtremes(w.timePlots().first()->plot(), &backFont, &backPen);
    QCOMPARE(backFont, normalFont);
    QCOMPARE(backPen, normalPen);
    QVERIFY(!presentationStyle());
  }
};

QTEST_MAIN(TstPresentation)
#include "tst_presentation.moc"
