// SPDX-License-Identifier: GPL-3.0-or-later
// The operator's view (issue 12): after a paper-group1 run the result banner and page 1 of the
// PDF certificate show the verdict and alpha +- U (k = 2) of that run, rounded to U; page 1 is
// read back with pdftotext (poppler-utils).
#include <QProcess>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include <qcustomplot.h>
#include "gui/exports.h"
#include "gui/mainwindow.h"
#include "gui/panels.h"
#include "plotstyle.h"
#include "timeplot.h"
#include "units.h"

using namespace starcal;
using namespace starcal::gui;

namespace {

QString minus(const std::string& s) {
  QString q = QString::fromStdString(s);
  if (q.startsWith(QLatin1Char('-'))) q.replace(0, 1, QChar(0x2212));
  return q;
}

QString pdfPageText(const QString& pdf, int page) {
  QProcess p;
  p.start(QStringLiteral("pdftotext"),
          {QStringLiteral("-f"), QString::number(page), QStringLiteral("-l"), QString::number(page),
           QStringLiteral("-enc"), QStringLiteral("UTF-8"), pdf, QStringLiteral("-")});
  if (!p.waitForFinished(60000) || p.exitCode() != 0) return QStringLiteral("pdftotext failed: ") + p.errorString();
  // The PDF's text uses typographic ligatures (fi, fl); compare plain letters.
  return QString::fromUtf8(p.readAllStandardOutput())
      .replace(QChar(0xFB01), QStringLiteral("fi"))
      .replace(QChar(0xFB02), QStringLiteral("fl"));
}

}  // namespace

class TstGuiCertificate : public QObject {
  Q_OBJECT
 private slots:
  /// The banner has room for one reason: it says how many other warnings (or worse) the tooltip
  /// holds, so that a second one (an unknown IMU clock rate behind "weakly observable") is seen.
  void bannerCountsTheOtherWarnings() {
    ResultBanner b;
    b.resize(900, b.height());
    RunResult r;
    r.finalSigma = StateVec::Constant(1e-6);
    RunOutcome o;
    o.verdict.status = Verdict::Status::Pass;
    using S = VerdictReason::Severity;
    o.verdict.reasons = {VerdictReason{"first_warning", S::Warning, "the first one", {}, {}},
                         VerdictReason{"note", S::Info, "an info", {}, {}}};
    b.setOutcome(r, o);
    QVERIFY2(b.text().contains(QStringLiteral("the first one")) && !b.text().contains(QStringLiteral("more")),
             qPrintable(b.text()));
    o.verdict.reasons.push_back(VerdictReason{"second_warning", S::Warning, "the second one", {}, {}});
    b.setOutcome(r, o);
    QVERIFY2(b.text().contains(QStringLiteral("(+1 more, in the tooltip)")), qPrintable(b.text()));
    QVERIFY(b.findChildren<QLabel*>().size() > 0);
    bool tip = false;
    for (QLabel* l : b.findChildren<QLabel*>()) tip = tip || l->toolTip().contains(QStringLiteral("the second one"));
    QVERIFY(tip);
  }
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void paperGroup1BannerAndCertificate() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    MainWindow w;
    w.setQuiet(true);
    w.resize(1600, 1000);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.loadPreset(QStringLiteral("paper-group1")));
    w.setRunSpeed(0.0);
    QSignalSpy finished(&w, &MainWindow::runFinished);
    w.startRun();
    QVERIFY(finished.wait(240000));
    const RunResultPtr r = w.sessionController()->lastResult();
    QVERIFY(r);
    const RunOutcome& o = w.lastOutcome();
    // The verdict of the CLI for this run: PASS (docs/verdict.md), the tolerance met.
    QCOMPARE(verdictStatusText(o.verdict.status), QStringLiteral("PASS"));
    QVERIFY(std::any_of(o.verdict.reasons.begin(), o.verdict.reasons.end(),
                        [](const VerdictReason& x) { return x.code == "tolerance_met"; }));
    QCOMPARE(o.alphaTolerance, r->scenario.alphaTolerance);

    // Expected texts: alpha rounded to U, and U.
    QStringList values, us;
    for (int i = kAlpha; i < kAlpha + 3; ++i) {
      const double est = r->finalEst[i] / units::kArcsec, U = kCoverageFactor * r->finalSigma[i] / units::kArcsec;
      values << minus(roundedToUncertainty(est, U));
      us << QString::number(U, 'f', uncertaintyDecimals(U));
      QVERIFY2(U < 10.0 && U > 0.1, qPrintable(us.last()));
    }
    const QString banner = w.resultBanner()->text();
    QVERIFY2(banner.startsWith(QStringLiteral("PASS\n")), qPrintable(banner));
    for (int i = 0; i < 3; ++i) {
      QVERIFY2(banner.contains(QStringLiteral("%1 = %2″").arg(stateLabel(kAlpha + i), values[i])), qPrintable(banner));
      QVERIFY2(banner.contains(QStringLiteral("± %1″").arg(us[i])), qPrintable(banner));
    }
    QVERIFY2(banner.contains(QStringLiteral("k = 2")), qPrintable(banner));

    const QString pdf = dir.filePath(QStringLiteral("certificate.pdf"));
    QString err;
    QVERIFY2(w.exportReport(pdf, &err), qPrintable(err));
    const QString page1 = pdfPageText(pdf, 1);
    QVERIFY2(page1.contains(QStringLiteral("Calibration certificate")), qPrintable(page1));
    QVERIFY2(page1.contains(QStringLiteral("Verdict:")) && page1.contains(QStringLiteral("PASS")), qPrintable(page1));
    QVERIFY2(page1.contains(QStringLiteral("k = 2")), qPrintable(page1));
    for (int i = 0; i < 3; ++i) {
      QVERIFY2(page1.contains(values[i] + QStringLiteral("″")), qPrintable(values[i] + QStringLiteral("\n") + page1));
      QVERIFY2(page1.contains(QStringLiteral("± ") + us[i] + QStringLiteral("″")),
               qPrintable(us[i] + QStringLiteral("\n") + page1));
    }
    // A simulation: the data source says so, with its seed; the settings are in the appendix, not on page 1.
    QVERIFY2(page1.contains(QStringLiteral("simulation, seed")), qPrintable(page1));
    QVERIFY2(!page1.contains(QStringLiteral("Gyro ARW")), qPrintable(page1));
    // Pages: 1 certificate, plots two to a page, then the details and the appendix.
    const QString all = pdfPageText(pdf, 2) + pdfPageText(pdf, 3);
    QVERIFY2(!all.contains(QStringLiteral("Calibration certificate")), qPrintable(all));

    // The converged view: the alpha plot shows the last part of the run, and its +-3 sigma band
    // fills at least 30 % of the value axis (the full view: the initial 3 sigma of 600-3600").
    TimePlot* alpha = w.timePlots()[4];
    double fullMax = 0;
    for (int k = 0; k < 3; ++k) fullMax = std::max(fullMax, alpha->bandFraction(k));
    w.convergedBox()->setChecked(true);
    QCoreApplication::processEvents();
    QVERIFY(alpha->convergedView());
    QVERIFY2(alpha->plot()->xAxis->range().lower > 50.0,
             qPrintable(QString::number(alpha->plot()->xAxis->range().lower)));
    QVERIFY(std::abs(alpha->plot()->xAxis->range().upper - r->endTime) < 1.0);
    double convMax = 0;
    QString fr;
    for (int k = 0; k < 3; ++k) {
      convMax = std::max(convMax, alpha->bandFraction(k));
      fr += QStringLiteral(" %1").arg(alpha->bandFraction(k), 0, 'f', 3);
    }
    qInfo("alpha band fraction of the plot height: full view max %.3f, converged view%s (from t = %.0f s)", fullMax,
          qPrintable(fr), alpha->plot()->xAxis->range().lower);
    QVERIFY2(convMax >= 0.30, qPrintable(fr));
    // The band is drawn inside the value range (not clipped).
    QVERIFY(alpha->plot()->yAxis->range().size() >= 6.0 * r->finalSigma[kAlpha + 2] / units::kArcsec);
  }

  void estimateViewWithoutTruth() {
    // Rows without truth (a replay of real data): the estimate with its +-3 sigma band, and no
    // legend entry or axis label mentions truth or error.
    TimePlot p(kAlpha);
    p.resize(600, 300);
    p.show();
    std::vector<HistoryRow> rows(50);
    for (int i = 0; i < 50; ++i) {
      rows[i].t = i;
      rows[i].est = StateVec::Constant(1e-4);
      rows[i].sigma = StateVec::Constant(1e-5 * (1 + 50 - i));
      rows[i].truth = StateVec::Constant(std::numeric_limits<double>::quiet_NaN());
    }
    p.setRows(rows);
    QVERIFY(!p.hasTruth());
    QVERIFY(p.shownMode() == TimePlot::Mode::Estimate);
    p.setMode(TimePlot::Mode::EstimateTruth);  // asked for, not available
    QVERIFY(p.shownMode() == TimePlot::Mode::Estimate);
    QCustomPlot* pl = p.plot();
    for (int i = 0; i < pl->legend->itemCount(); ++i) {
      auto* it = qobject_cast<QCPPlottableLegendItem*>(pl->legend->item(i));
      QVERIFY(it);
      QVERIFY2(!it->plottable()->name().contains(QStringLiteral("truth")) &&
                   !it->plottable()->name().contains(QStringLiteral("error")),
               qPrintable(it->plottable()->name()));
    }
    QVERIFY(pl->yAxis->label().startsWith(QStringLiteral("estimate")));
    // The band: estimate +- 3 sigma at the last row.
    const double est = 1e-4 / units::kArcsec, sg = 1e-5 * 2 / units::kArcsec;
    QCPGraph* up = pl->graph(1);
    QVERIFY(std::abs((up->data()->constEnd() - 1)->value - (est + 3 * sg)) < 1e-9);
    QVERIFY(p.bandFraction(0) > 0);
    // A click on a legend entry hides its series; another shows it again.
    pl->replot(QCustomPlot::rpImmediateRefresh);
    QCPAbstractLegendItem* first = pl->legend->item(0);
    const QPoint at = first->rect().center();
    QVERIFY(pl->graph(0)->visible());
    QTest::mouseClick(pl, Qt::LeftButton, Qt::NoModifier, at);
    QVERIFY(!pl->graph(0)->visible());
    QTest::mouseClick(pl, Qt::LeftButton, Qt::NoModifier, at);
    QVERIFY(pl->graph(0)->visible());
    // The legend sits outside the axes: above the axis rect.
    QVERIFY(first->rect().bottom() <= pl->axisRect()->rect().top());
  }
};

QTEST_MAIN(TstGuiCertificate)
#include "tst_guicertificate.moc"
