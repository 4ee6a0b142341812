// SPDX-License-Identifier: GPL-3.0-or-later
// The operator's view (issue 12): after a paper-group1 run the result banner and page 1 of the
// PDF certificate show the verdict and alpha +- U (k = 2) of that run, rounded to U; page 1 is
// read back with pdftotext (poppler-utils).
#include <QProcess>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTcpSocket>
#include <QTemporaryDir>
#include <QtTest>

#include <qcustomplot.h>
#include "design.h"
#include "gui/exports.h"
#include "gui/livepanels.h"
#include "gui/mainwindow.h"
#include "gui/observabilitycontroller.h"
#include "gui/panels.h"
#include "gui/sessioncontroller.h"
#include "gui_test_util.h"
#include "plotstyle.h"
#include "simdevice/sim_device.h"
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

/// The text of one page (0: every page).
QString pdfPageText(const QString& pdf, int page) {
  QProcess p;
  QStringList args;
  if (page > 0) args << QStringLiteral("-f") << QString::number(page) << QStringLiteral("-l") << QString::number(page);
  args << QStringLiteral("-enc") << QStringLiteral("UTF-8") << pdf << QStringLiteral("-");
  p.start(QStringLiteral("pdftotext"), args);
  if (!p.waitForFinished(60000) || p.exitCode() != 0) return QStringLiteral("pdftotext failed: ") + p.errorString();
  // The PDF's text uses typographic ligatures (fi, fl); compare plain letters.
  return QString::fromUtf8(p.readAllStandardOutput())
      .replace(QChar(0xFB01), QStringLiteral("fi"))
      .replace(QChar(0xFB02), QStringLiteral("fl"));
}

int pdfPages(const QString& pdf) {
  QProcess p;
  p.start(QStringLiteral("pdfinfo"), {pdf});
  if (!p.waitForFinished(60000)) return -1;
  const QRegularExpressionMatch m =
      QRegularExpression(QStringLiteral("Pages:\\s+(\\d+)")).match(QString::fromUtf8(p.readAllStandardOutput()));
  return m.hasMatch() ? m.captured(1).toInt() : -1;
}

}  // namespace

class TstGuiCertificate : public QObject {
  Q_OBJECT
 private slots:
  /// Every reason of the verdict is readable in the banner itself (a screenshot or a printout
  /// shows it; nothing is left to a tooltip); a PASS says what the run did not calibrate, an
  /// INCONCLUSIVE run the next step; the not_observable title is not repeated by its sentence.
  void bannerShowsEveryReason() {
    ResultBanner b;
    b.resize(900, b.height());
    b.show();
    RunResult r;
    r.finalSigma = StateVec::Constant(1e-6);
    RunOutcome o;
    o.verdict.status = Verdict::Status::Pass;
    using S = VerdictReason::Severity;
    o.verdict.reasons = {
        VerdictReason{"first_warning", S::Warning, "the first one", {}, {}},
        VerdictReason{"second_warning",
                      S::Warning,
                      "the second one, a long sentence that needs more than one line of the banner to be read to its "
                      "end, with every word of it there and no ellipsis in place of the rest of it",
                      {},
                      {}},
        VerdictReason{"weakly_observable",
                      S::Warning,
                      "sigma shrank less than 2-fold: eps_x 1.44-fold",
                      {"eps_x"},
                      {"2", "eps_x 1.44"}},
        VerdictReason{"note", S::Info, "an info", {}, {}}};
    const int h0 = b.height();
    b.setOutcome(r, o);
    const QString t = b.text();
    QVERIFY2(t.contains(QStringLiteral("the first one")), qPrintable(t));
    QVERIFY2(t.contains(QStringLiteral("no ellipsis in place of the rest of it")), qPrintable(t));
    QVERIFY2(!t.contains(QChar(0x2026)), qPrintable(t));  // nothing elided
    QVERIFY2(t.contains(QStringLiteral("Not calibrated by this run: εx")), qPrintable(t));
    QVERIFY2(t.contains(QStringLiteral("note")), qPrintable(t));  // the Info one, by its title
    for (QLabel* l : b.findChildren<QLabel*>()) QVERIFY2(l->toolTip().isEmpty(), qPrintable(l->toolTip()));
    QVERIFY2(b.height() > h0, "the banner grows to show every reason");
    // Every line fits in the height the banner took.
    QLabel* reasons = b.findChild<QLabel*>(QStringLiteral("result-reasons"));
    QVERIFY(reasons);
    QCoreApplication::processEvents();
    QVERIFY2(reasons->heightForWidth(reasons->width()) <= reasons->height() + 2,
             qPrintable(QString("%1 > %2").arg(reasons->heightForWidth(reasons->width())).arg(reasons->height())));
    // INCONCLUSIVE: the next step.
    o.verdict.status = Verdict::Status::Inconclusive;
    o.verdict.reasons = {VerdictReason{"not_observable",
                                       S::Inconclusive,
                                       "sigma shrank only alpha_z 8.5-fold from its initial value (at least 20-fold "
                                       "expected; the plan or the star data did not make these states observable)",
                                       {"alpha_z"},
                                       {"alpha_z 8.5", "20"}}};
    ManeuverSuggestion m;
    m.valid = true;
    m.axis = "y";
    m.angle = 90 * units::kDeg;
    m.rate = 10 * units::kDeg;
    m.dwell = 60;
    m.worstState = kAlpha + 2;
    m.worstRatioNow = 0.12;
    m.worstRatioAfter = 0.01;
    o.nextStep = nextStepText(m);
    b.setOutcome(r, o);
    QVERIFY2(b.text().contains(QStringLiteral("Next step: turn about y by +90° at 10°/s, then hold 60 s")),
             qPrintable(b.text()));
    QVERIFY2(!b.text().contains(QStringLiteral("the installation error is not determined")), qPrintable(b.text()));
    QVERIFY2(b.text().contains(QStringLiteral("Installation error not determined: sigma shrank only αz 8.5-fold")),
             qPrintable(b.text()));
    b.clear();
    QCOMPARE(b.height(), h0);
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

    // The uncertainty budget was computed on the worker; U is its.
    QVERIFY(o.budget && o.budget->computed);
    // Expected texts: alpha rounded to U, and U.
    QStringList values, us;
    for (int i = kAlpha; i < kAlpha + 3; ++i) {
      const double est = r->finalEst[i] / units::kArcsec,
                   U = expandedUncertainty(*r, i, o.budget.get()) / units::kArcsec;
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
    // A simulation is not titled a calibration certificate, and says so.
    QVERIFY2(!page1.contains(QStringLiteral("Calibration certificate")), qPrintable(page1));
    QVERIFY2(page1.contains(QStringLiteral("Simulation report")) &&
                 page1.contains(QStringLiteral("not a calibration certificate")),
             qPrintable(page1));
    QVERIFY2(page1.contains(QStringLiteral("Verdict:")) && page1.contains(QStringLiteral("PASS")), qPrintable(page1));
    // Not calibrated by this run: the gyro drifts of the paper plan.
    QVERIFY2(page1.contains(QStringLiteral("not calibrated by this run")), qPrintable(page1));
    QVERIFY2(page1.contains(QStringLiteral("k = 2")), qPrintable(page1));
    for (int i = 0; i < 3; ++i) {
      QVERIFY2(page1.contains(values[i] + QStringLiteral("″")), qPrintable(values[i] + QStringLiteral("\n") + page1));
      QVERIFY2(page1.contains(QStringLiteral("± ") + us[i] + QStringLiteral("″")),
               qPrintable(us[i] + QStringLiteral("\n") + page1));
    }
    // A simulation: the data source says so, with its seed; the settings are in the appendix, not on page 1.
    QVERIFY2(pdfPageText(pdf, 0).contains(QStringLiteral("simulation, seed")), qPrintable(pdfPageText(pdf, 0)));
    QVERIFY2(!page1.contains(QStringLiteral("Gyro ARW")), qPrintable(page1));
    // Every page: SIMULATION, the report's number and "Page n of N".
    const int pages = pdfPages(pdf);
    QVERIFY(pages >= 5);
    for (int k = 1; k <= pages; ++k) {
      const QString t = pdfPageText(pdf, k);
      QVERIFY2(t.contains(QStringLiteral("SIMULATION")), qPrintable(QString::number(k) + "\n" + t));
      QVERIFY2(t.contains(QStringLiteral("Page %1 of %2").arg(k).arg(pages)),
               qPrintable(QString::number(k) + "\n" + t));
      QVERIFY2(QRegularExpression(QStringLiteral("Simulation report No\\. SIM-\\d{8}-[0-9A-F]{8}")).match(t).hasMatch(),
               qPrintable(t));
    }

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

  /// Issue 22, item 5: the certificate waits for the observability analysis of the scenario it is
  /// about. Asked for right after the scenario changed (the background analysis still debounced),
  /// it used to say "No observability analysis available" and leave out Figure 7 (2 of 8
  /// scripted runs); now it has the plan checks of that scenario and the figure.
  void certificateWaitsForTheAnalysis() {
    QTemporaryDir dir;
    MainWindow w;
    w.setQuiet(true);
    w.resize(1366, 740);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    const Scenario sc = test::shortScenario();
    w.setScenario(sc);  // the analysis of sc is requested, debounced: not done yet
    QVERIFY(w.observability()->busy());
    QVERIFY(!w.observability()->lastFor(w.runnableScenario()));
    const QString pdf = dir.filePath(QStringLiteral("now.pdf"));
    QString err;
    QVERIFY2(w.exportReport(pdf, &err), qPrintable(err));
    const QString text = pdfPageText(pdf, 0).simplified();
    QVERIFY2(!text.contains(QStringLiteral("No observability analysis")), qPrintable(text));
    const ObservabilityReport expected = *ObservabilityController::analyzeNow(w.runnableScenario());
    QVERIFY(!expected.checks.empty());
    for (const PlanCheck& c : expected.checks)
      QVERIFY2(text.contains(checkDisplayText(c).replace(QLatin1Char('\n'), QLatin1Char(' ')).simplified().left(30)),
               qPrintable(QString::fromStdString(c.message) + "\n" + text));
    // The figures: five time plots, the innovations and the observability degree (Figure 7).
    QVERIFY2(text.contains(QStringLiteral("Figure 7")), qPrintable(text));
  }

  /// The certificate of a live session whose devices name themselves (DEVICE_INFO: an IMU and a
  /// star sensor with serial numbers), read back with pdftotext: its number and "page n of N" on
  /// every page, the serials and where they came from, the conditions (the devices' temperature),
  /// the traceability (star references, ERFA, the TIME_SYNC clock fits), the uncertainty budget
  /// table with its Monte Carlo check, the decision rule and the signature lines. The device is
  /// StarCal's simulator (its frames carry SIMULATED): every page says SIMULATION.
  void liveCertificateWithDeviceInfo() {
    QTemporaryDir dir;
    Scenario sc = test::shortScenario();
    sc.tableItem = {"ACT-2 two-axis table", "T-0815"};
    MainWindow w;
    w.setQuiet(true);
    w.resize(1600, 1000);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.setScenario(sc);
    w.sourceSelector()->setSource(SourceSelector::Source::Live);
    QVERIFY(w.linkSettings()->setUrl("tcp://127.0.0.1:0?listen=1"));
    w.linkSettings()->setRecording(false);
    w.linkSettings()->setIdleTimeout(0.0);
    QSignalSpy started(w.sessionController(), &SessionController::started);
    QSignalSpy finished(&w, &MainWindow::runFinished);
    w.startRun();
    QVERIFY(started.wait(10000));
    const QString where = started.at(0).at(1).toString();
    QTcpSocket dev;
    dev.connectToHost(QHostAddress::LocalHost, quint16(where.section(':', -1).section('?', 0, 0).toInt()));
    QVERIFY(dev.waitForConnected(5000));
    live::SimDeviceOptions o;
    o.identity = {1, 42017, "XKF-IMU 1000", "2.3.1"};
    o.starIdentity = live::DeviceIdentity{2, 770213, "AST-301 tracker", "5.0"};
    live::SimDevice sim(sc, 5, o);
    std::vector<live::OutFrame> frames;
    while (sim.next(frames)) {
      for (const auto& f : frames) dev.write(reinterpret_cast<const char*>(f.bytes.data()), qint64(f.bytes.size()));
      frames.clear();
      if (dev.bytesToWrite() > (1 << 16)) dev.waitForBytesWritten(1000);
    }
    while (dev.bytesToWrite() > 0 && dev.waitForBytesWritten(1000)) {
    }
    dev.disconnectFromHost();
    QVERIFY(finished.wait(120000));
    const RunOutcome& out = w.lastOutcome();
    QCOMPARE(out.source, RunOutcome::Source::Live);
    QVERIFY(out.budget && out.budget->computed);
    const QString pdf = dir.filePath(QStringLiteral("live.pdf"));
    QString err;
    QVERIFY2(w.exportReport(pdf, &err), qPrintable(err));
    // STARCAL_KEEP_CERTIFICATE=FILE keeps the PDF (its pages were looked at as images).
    if (const QByteArray keep = qgetenv("STARCAL_KEEP_CERTIFICATE"); !keep.isEmpty()) {
      QFile::remove(QString::fromLocal8Bit(keep));
      QFile::copy(pdf, QString::fromLocal8Bit(keep));
    }
    const int pages = pdfPages(pdf);
    QVERIFY(pages >= 5);
    QString number;
    for (int k = 1; k <= pages; ++k) {
      const QString t = pdfPageText(pdf, k);
      const QRegularExpressionMatch m =
          QRegularExpression(QStringLiteral("report No\\. (SIM-\\d{8}-[0-9A-F]{8})")).match(t);
      QVERIFY2(m.hasMatch(), qPrintable(QString::number(k) + "\n" + t));
      if (number.isEmpty()) number = m.captured(1);
      QCOMPARE(m.captured(1), number);  // one number on every page
      QVERIFY2(t.contains(QStringLiteral("Page %1 of %2").arg(k).arg(pages)), qPrintable(t));
      QVERIFY2(t.contains(QStringLiteral("SIMULATION")), qPrintable(t));
    }
    const QString text = pdfPageText(pdf, 0).simplified();
    qInfo("certificate %s, %d pages", qPrintable(number), pages);
    // Items calibrated: the serials from DEVICE_INFO and where they came from; the table from the scenario.
    for (const char* want : {"XKF-IMU 1000, serial 42017, firmware 2.3.1 (DEVICE_INFO of source 1 on the link)",
                             "AST-301 tracker, serial 770213, firmware 5.0 (DEVICE_INFO of source 2 on the link)",
                             "ACT-2 two-axis table, serial T-0815 (scenario items.table)"})
      QVERIFY2(text.contains(QString::fromUtf8(want)), qPrintable(QString::fromUtf8(want) + "\n" + text));
    // Conditions: the temperature the devices reported.
    QVERIFY2(text.contains(QStringLiteral("XKF-IMU 1000: mean 25.0 °C")), qPrintable(text));
    // Traceability.
    for (const char* want : {"6 Traceability", "sent by the device (STAR_DEFINE)", "ERFA 2.0", "TIME_SYNC to TAI",
                             "rms residual", "Earth orientation"})
      QVERIFY2(text.contains(QString::fromUtf8(want)), qPrintable(QString::fromUtf8(want) + "\n" + text));
    // The budget table, its Monte Carlo check and the decision rule.
    for (const char* want :
         {"5 Uncertainty budget", "site latitude", "local gravity", "time reference (UTC of the data)",
          "clock fits of the time tags", "combined uc", "U (k = 2)", "Monte Carlo runs, NEES",
          "Decision rule: simple acceptance", "Xu Zhihao et al.", "Performed by:", "Approved by:"})
      QVERIFY2(text.contains(QString::fromUtf8(want)), qPrintable(QString::fromUtf8(want) + "\n" + text));
    // Results first, phi and dV in an appendix.
    QVERIFY(text.indexOf(QStringLiteral("2 Results")) < text.indexOf(QStringLiteral("Appendix B: navigation errors")));
    QVERIFY(!text.contains(QStringLiteral("0.00000")));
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
