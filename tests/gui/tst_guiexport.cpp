// SPDX-License-Identifier: GPL-3.0-or-later
// Exports: every plot to a loadable PNG and non-empty PDF and SVG; time series CSV; the
// calibration report PDF; Monte Carlo table, histogram and CSV.
#include <qcustomplot.h>
#include <QFile>
#include <QImage>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

#include "gui/exports.h"
#include "gui/mainwindow.h"
#include "gui/montecarlowindow.h"
#include "plotstyle.h"
#include "timeplot.h"
#include "verdict.h"

using namespace starcal;
using namespace starcal::gui;

namespace {

QByteArray head(const QString& path, int n) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.read(n) : QByteArray();
}

Scenario shortScenario() {
  Scenario sc = Scenario::preset("paper-group1");
  Plan p;
  Segment h1, r, h2;
  h1.duration = 15.0;
  r.type = SegmentType::Rotate;
  r.axisName = "y";
  r.axis = Vec3::UnitY();
  r.rate = 0.2617993877991494;  // 15 deg/s
  r.duration = 3.0;
  h2.until = 40.0;
  p.segments = {h1, r, h2};
  sc.plan = p;
  return sc;
}

}  // namespace

class TstGuiExport : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void plotsAndReport() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    MainWindow w;
    w.setQuiet(true);
    w.resize(1400, 900);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.setScenario(shortScenario());
    QSignalSpy finished(&w, &MainWindow::runFinished);
    w.sessionController()->setSpeed(0.0);
    w.startRun();
    QVERIFY(finished.wait(60000));

    QCustomPlot* plot = w.timePlots()[0]->plot();
    const QString png = dir.filePath("phi.png"), pdf = dir.filePath("phi.pdf"), svg = dir.filePath("phi.svg");
    QString err;
    QVERIFY2(exportPlot(plot, png, 800, 400, &err), qPrintable(err));
    QVERIFY2(exportPlot(plot, pdf, 800, 400, &err), qPrintable(err));
    QVERIFY2(exportPlot(plot, svg, 800, 400, &err), qPrintable(err));
    QImage img(png);
    QVERIFY(!img.isNull());
    QCOMPARE(img.size(), QSize(800, 400));
    QVERIFY(QFileInfo(pdf).size() > 1000);
    QCOMPARE(head(pdf, 5), QByteArray("%PDF-"));
    QVERIFY(QFileInfo(svg).size() > 1000);
    QVERIFY(head(svg, 400).contains("<svg"));
    QVERIFY(!exportPlot(plot, dir.filePath("phi.bmpx"), 0, 0, &err));
    QVERIFY(err.contains("bmpx"));

    err.clear();
    const QStringList all = w.exportAllPlots(dir.path(), &err);
    QVERIFY2(err.isEmpty(), qPrintable(err));
    QCOMPARE(all.size(), 3 * w.allPlots().size());
    for (const QString& f : all)
      if (f.endsWith(".png")) QVERIFY2(!QImage(f).isNull(), qPrintable(f));

    const QString csv = dir.filePath("ts.csv");
    QVERIFY2(w.exportTimeseries(csv, &err), qPrintable(err));
    QVERIFY(head(csv, 200).startsWith("time_s,segment,phi_E,phi_E_truth,phi_E_sigma"));

    const QString report = dir.filePath("report.pdf");
    QVERIFY2(w.exportReport(report, &err), qPrintable(err));
    QCOMPARE(head(report, 5), QByteArray("%PDF-"));
    QVERIFY(QFileInfo(report).size() > 20000);  // text plus the plot images
    QVERIFY(!QFile::exists(report + ".part"));
    ReportInput in;
    in.scenario = w.scenario();
    in.run = w.sessionController()->lastResult().get();
    const QString html = reportHtml(in);
    QVERIFY(html.contains("arcsec"));
    // The "Every state" table carries this run's numbers: each state's estimate (to the decimal
    // place of sigma/10) and sigma (2 significant digits, trailing zeros kept: "3.0", never "3" for
    // 3.02), alpha first, then eps, nabla, and phi, dV in their appendix.
    // A report of another run, of the truth, or with the columns swapped fails.
    const RunResult& r = *in.run;
    int at = html.indexOf(QStringLiteral("<h2>Every state"));
    QVERIFY2(at >= 0, "no \"Every state\" table in the report");
    std::vector<int> order;
    for (int i = kAlpha; i < kAlpha + 3; ++i) order.push_back(i);
    for (int i = kEps; i < kAlpha; ++i) order.push_back(i);
    for (int i = 0; i < kEps; ++i) order.push_back(i);
    for (int i : order) {
      const double k = stateScale(i), sg = r.finalSigma[i] * k;
      // An exact zero (phi and dV after feedback) is "0", not "0.00000".
      QString est =
          r.finalEst[i] == 0.0 ? QStringLiteral("0") : QString::number(r.finalEst[i] * k, 'f', uncertaintyDecimals(sg));
      if (est.startsWith(QLatin1Char('-'))) est.replace(0, 1, QChar(0x2212));
      const QString sig = QString::number(sg, 'f', uncertaintyDecimals(sg));
      const int e = html.indexOf(">" + est + "<", at);
      QVERIFY2(e > at,
               qPrintable(QString("state %1: estimate %2 not in the report after offset %3").arg(i).arg(est).arg(at)));
      const int g = html.indexOf(">" + sig + "<", e);
      QVERIFY2(g > e, qPrintable(QString("state %1: sigma %2 not after its estimate").arg(i).arg(sig)));
      at = g;
    }
    QVERIFY(html.contains(QString::number(in.run->seed)));
  }

  void monteCarloWindow() {
    QTemporaryDir dir;
    MonteCarloWindow mc;
    mc.setScenario(shortScenario());
    mc.setRuns(12);
    mc.setThreads(2);
    mc.show();
    QSignalSpy done(&mc, &MonteCarloWindow::finished);
    mc.start();
    QVERIFY(done.wait(120000));
    QVERIFY(mc.result());
    QCOMPARE(static_cast<int>(mc.result()->errors.size()), 12);
    // alpha first, as the final estimates table (issue 28: it was listed last).
    QCOMPARE(MonteCarloWindow::rowOf(kAlpha), 0);
    QCOMPARE(mc.table()->item(0, 0)->text(), stateLabel(kAlpha));
    QCOMPARE(mc.table()->item(3, 0)->text(), stateLabel(kEps));
    QVERIFY(!mc.table()->item(0, 2)->text().isEmpty());  // alpha_x mean error
    QVERIFY(!mc.table()->item(0, 6)->text().isEmpty());  // NEES
    // Digits the 12 runs support: the std ends at the first digit of its standard error
    // (std / sqrt(22), about 21 %): one or two significant digits, and it rounds the std.
    for (int i : {int(kAlpha), kAlpha + 2, int(kEps), int(kNabla)}) {
      const StateStats& st = mc.result()->states[static_cast<std::size_t>(i)];
      const double k = stateScale(i), se = st.std * k / std::sqrt(22.0);
      const QString t = mc.table()->item(MonteCarloWindow::rowOf(i), 3)->text();
      bool ok = false;
      const double shown = t.toDouble(&ok);
      QVERIFY2(ok && std::abs(shown - st.std * k) <= se, qPrintable(t));
      QString digits = t;
      digits.remove(QLatin1Char('.'));
      while (digits.startsWith(QLatin1Char('0'))) digits.remove(0, 1);
      if (se < 1.0) QVERIFY2(digits.size() <= 2, qPrintable(t));
    }
    QCOMPARE(MonteCarloWindow::statisticText(0.01975, 0.002), QString("0.020"));
    QCOMPARE(MonteCarloWindow::statisticText(1.432e-05, 2e-6), QString("0.000014"));
    QCOMPARE(MonteCarloWindow::statisticText(-0.001, 0.05), QString("0.00"));
    QVERIFY(mc.histogram()->plottableCount() >= 1);
    const QString csv = dir.filePath("mc.csv");
    QString err;
    QVERIFY2(writeMonteCarloCsv(csv, *mc.result(), &err), qPrintable(err));
    QFile f(csv);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = f.readAll().trimmed().split('\n');
    QCOMPARE(lines.size(), 13);
    QVERIFY(lines[0].startsWith("run,phi_E_error_arcsec,phi_E_sigma_arcsec"));
  }
};

QTEST_MAIN(TstGuiExport)
#include "tst_guiexport.moc"
