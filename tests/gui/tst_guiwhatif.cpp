// SPDX-License-Identifier: GPL-3.0-or-later
// The Observability tab's target column and what-if (issue 12, item 5): the final sigma of
// paper-group1 without each segment against an independent prediction of the same plan written
// out by hand; the heading turn earns its time, the last hold hardly does; targets are kept in the
// scenario and judged; a plan file is compared.
#include <qcustomplot.h>
#include <QComboBox>
#include <QLabel>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

#include "gui/i18n.h"
#include "gui/mainwindow.h"
#include "gui/observabilitycontroller.h"
#include "gui/panels.h"
#include "innovationplot.h"
#include "observability.h"
#include "plotstyle.h"
#include "scenario.h"
#include "units.h"

using namespace starcal;
using namespace starcal::gui;

namespace {

Segment hold(double d) {
  Segment s;
  s.duration = d;
  return s;
}
Segment turn(const char* axis, double rateDeg, double d) {
  Segment s;
  s.type = SegmentType::Rotate;
  s.axisName = axis;
  s.axis = axis[0] == 'z' ? Vec3::UnitZ() : axis[0] == 'y' ? Vec3::UnitY() : Vec3::UnitX();
  s.rate = rateDeg * units::kDeg;
  s.duration = d;
  return s;
}

StateVec predict(const Scenario& sc) {
  ObservabilityOptions opt;
  opt.stepInterval = sc.filter.covarianceInterval;
  opt.runChecks = false;
  return analyzeObservability(sc, opt).finalSigma;
}

}  // namespace

class TstGuiWhatIf : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void withoutEachSegmentMatchesHandWrittenPlans() {
    if (!ObservabilityController::available()) QSKIP("core built without the observability analysis");
    const Scenario sc = Scenario::preset("paper-group1");
    // hold to 300, heading +90 (6 s), hold to 500, roll +45 (3 s), hold to 800, roll -45 (3 s), hold to 1000
    QCOMPARE(sc.plan.segments.size(), std::size_t(7));
    const WhatIfReport w = computeWhatIf(sc);
    QCOMPARE(w.without.size(), std::size_t(7));
    QCOMPARE(w.baseDuration, 1000.0);
    const StateVec b0 = predict(sc);
    for (int k = 0; k < kNumStates; ++k) QCOMPARE(w.base[k], b0[k]);
    // Without the heading turn: the later holds keep their lengths (194 s, 297 s, 197 s).
    Scenario noTurn = sc;
    noTurn.plan.segments = {hold(300), hold(194), turn("y", 15, 3), hold(297), turn("y", -15, 3), hold(197)};
    const StateVec a = predict(noTurn);

    QVERIFY(w.without[1].valid);
    QCOMPARE(w.without[1].duration, 6.0);
    for (int k = 0; k < kNumStates; ++k)
      QVERIFY2(std::abs(w.without[1].sigma[k] / a[k] - 1) < 1e-9,
               qPrintable(QStringLiteral("%1: %2 vs %3").arg(k).arg(w.without[1].sigma[k]).arg(a[k])));
    // Without the last hold (197 s): the plan ends at 803 s.
    Scenario noLast = sc;
    noLast.plan.segments = {hold(300), turn("z", 15, 6), hold(194), turn("y", 15, 3), hold(297), turn("y", -15, 3)};
    const StateVec b = predict(noLast);
    for (int k = 0; k < kNumStates; ++k) QVERIFY(std::abs(w.without[6].sigma[k] / b[k] - 1) < 1e-9);
    // The heading turn earns its time: alpha_x grows about 4-fold without it. The last hold does
    // not change any installation sigma by more than a third.
    double turnRatio = 0, holdRatio = 0;
    const int worstTurn = worstGrowth(w.base, w.without[1].sigma, &turnRatio);
    worstGrowth(w.base, w.without[6].sigma, &holdRatio);
    qInfo("without the heading turn: %s x%.3f; without the last hold: x%.3f", kStateNames[worstTurn].data(), turnRatio,
          holdRatio);
    QVERIFY(turnRatio > 3.0);
    QVERIFY(w.without[1].sigma[kAlpha] > 3.0 * w.base[kAlpha]);
    for (int k = kAlpha; k < kNumStates; ++k) QVERIFY(w.without[6].sigma[k] < 1.34 * w.base[k]);
    QVERIFY(holdRatio < turnRatio / 2);
  }

  void innovationOutlierDoesNotScaleThePlot() {
    // 400 accepted innovations of about 1" and one of 72": the y range follows the 1" ones, the
    // outlier is drawn at the edge.
    InnovationPlot p;
    std::vector<InnovationRow> rows;
    for (int i = 0; i < 400; ++i) {
      InnovationRow r;
      r.t = 20.0 + i;
      r.innovX = std::sin(0.7 * i) * units::kArcsec;
      r.innovY = std::cos(1.3 * i) * units::kArcsec;
      r.nis = 1.0;
      r.dof = 2;
      r.accepted = true;
      rows.push_back(r);
    }
    rows[200].innovX = 72.0 * units::kArcsec;
    p.setInnovations(rows);
    qInfo("innovation y range +-%.2f arcsec, %d clipped", p.innovationRange(), p.clippedCount());
    QVERIFY(p.innovationRange() > 1.0 && p.innovationRange() < 3.0);
    QCOMPARE(p.clippedCount(), 1);
    QVERIFY(std::abs(p.plot()->yAxis->range().upper - p.innovationRange()) < 1e-9);
  }

  void panelShowsWhatIfAndTargets() {
    if (!ObservabilityController::available()) QSKIP("core built without the observability analysis");
    if (qEnvironmentVariableIsSet("STARCAL_SHOTS_LANG")) installLanguage(qEnvironmentVariable("STARCAL_SHOTS_LANG"));
    MainWindow win;
    win.setQuiet(true);
    win.resize(1600, 1000);
    win.show();
    QVERIFY(QTest::qWaitForWindowExposed(&win));
    ObservabilityPanel* p = win.observabilityPanel();
    QSignalSpy ready(p->whatIf(), &WhatIfController::ready);
    win.setScenario(Scenario::preset("paper-group1"));
    QTRY_VERIFY_WITH_TIMEOUT(ready.count() >= 1 && !p->whatIf()->busy(), 30000);
    QTRY_VERIFY_WITH_TIMEOUT(win.observability()->last() && !win.observability()->busy(), 30000);
    const WhatIfPtr w = p->whatIf()->last();
    QVERIFY(w);

    // Screenshots on demand (STARCAL_SHOTS=dir, STARCAL_SHOTS_LANG=zh_CN): the what-if of the turn.
    if (qEnvironmentVariableIsSet("STARCAL_SHOTS")) {
      p->compareWithoutSegment(1);
      win.tabs()->setCurrentWidget(p);
      for (QSize sz : {QSize(1600, 1000), QSize(1366, 740)}) {
        win.resize(sz);
        QTest::qWait(300);
        win.grab().save(QStringLiteral("%1/whatif-%2-%3x%4.png")
                            .arg(qEnvironmentVariable("STARCAL_SHOTS"),
                                 qEnvironmentVariable("STARCAL_SHOTS_LANG", QStringLiteral("en")))
                            .arg(sz.width())
                            .arg(sz.height()));
      }
    }
    QTableWidget* seg = p->whatIfTable();
    QCOMPARE(seg->rowCount(), 7);
    double r1 = 0;
    const int worst = worstGrowth(w->base, w->without[1].sigma, &r1);
    QVERIFY(seg->item(1, 3)->text().contains(stateLabel(worst)));
    QVERIFY(seg->item(1, 3)->text().contains(QString::number(r1, 'f', 2)));
    QCOMPARE(seg->item(1, 2)->text(), QStringLiteral("6 s"));
    // Selecting the turn's row fills the What-if column with every state without it.
    p->compareWithoutSegment(1);
    QCOMPARE(p->compareBox()->currentIndex(), int(ObservabilityPanel::CompareSegment));
    QTableWidget* t = p->table();
    QVERIFY(t->horizontalHeaderItem(ObservabilityPanel::ColCompare)->text().contains(QStringLiteral("2")));
    const double ax = w->without[1].sigma[kAlpha] * stateScale(kAlpha);
    QVERIFY2(t->item(kAlpha, ObservabilityPanel::ColCompare)->text().startsWith(QString::number(ax, 'g', 4)),
             qPrintable(t->item(kAlpha, ObservabilityPanel::ColCompare)->text()));

    // Targets: alpha without one is held to the tolerance (U = 2 sigma <= 10" -> sigma <= 5").
    QVERIFY(t->item(kAlpha + 2, ObservabilityPanel::ColMeets)->text().contains(QChar(0x2713)));
    QCOMPARE(p->effectiveTarget(kAlpha + 2), 5.0 * units::kArcsec);
    // A target of 0.5" on alpha_z (predicted about 1.3"): kept in the scenario, not met.
    QSignalSpy again(win.observability(), &ObservabilityController::reportReady);
    t->item(kAlpha + 2, ObservabilityPanel::ColTarget)->setText(QStringLiteral("0.5"));
    QVERIFY(std::abs(win.scenario().sigmaTarget[kAlpha + 2] - 0.5 * units::kArcsec) < 1e-15);
    QVERIFY(t->item(kAlpha + 2, ObservabilityPanel::ColMeets)->text().contains(QChar(0x2717)));
    const Scenario round = Scenario::fromJson(win.scenario().toJson());
    QVERIFY(std::abs(round.sigmaTarget[kAlpha + 2] - 0.5 * units::kArcsec) < 1e-15);
    QCOMPARE(round.sigmaTarget[kAlpha], 0.0);
    // ... and the analysis checks the plan against it.
    QVERIFY(again.wait(30000));
    const ObservabilityPtr o = win.observability()->last();
    QVERIFY(
        std::any_of(o->checks.begin(), o->checks.end(), [](const PlanCheck& c) { return c.code == "plan_too_short"; }));
    // A bad target is refused with its reason, the target kept.
    t->item(kAlpha + 2, ObservabilityPanel::ColTarget)->setText(QStringLiteral("abc"));
    QVERIFY(p->whatIfStatus()->text().contains(QStringLiteral("abc")));
    QVERIFY(std::abs(win.scenario().sigmaTarget[kAlpha + 2] - 0.5 * units::kArcsec) < 1e-15);

    // Compare with a plan file: the hold-only plan loses alpha.
    QTemporaryDir dir;
    Plan holdOnly;
    holdOnly.segments = {hold(1000)};
    const QString f = dir.filePath(QStringLiteral("hold.json"));
    holdOnly.save(f.toStdString());
    QSignalSpy ready2(p->whatIf(), &WhatIfController::ready);
    QString err;
    QVERIFY2(p->setCompareFile(f, &err), qPrintable(err));
    QVERIFY(ready2.wait(30000));
    const WhatIfPtr w2 = p->whatIf()->last();
    QVERIFY(w2->hasOther && w2->otherError.empty());
    QVERIFY(w2->other[kAlpha + 2] > 20 * w2->base[kAlpha + 2]);
    QVERIFY(t->horizontalHeaderItem(ObservabilityPanel::ColCompare)->text().contains(QStringLiteral("hold.json")));
    QVERIFY(t->item(kAlpha + 2, ObservabilityPanel::ColCompare)
                ->text()
                .startsWith(QString::number(w2->other[kAlpha + 2] * stateScale(kAlpha + 2), 'g', 4)));
    // A file that is not a plan is named in the error.
    const QString bad = dir.filePath(QStringLiteral("bad.json"));
    QFile b(bad);
    QVERIFY(b.open(QIODevice::WriteOnly));
    b.write("{\"segments\": 3}");
    b.close();
    QVERIFY(!p->setCompareFile(bad, &err));
    QVERIFY2(err.contains(QStringLiteral("bad.json")) && err.contains(QStringLiteral("segments")), qPrintable(err));
  }
};

QTEST_MAIN(TstGuiWhatIf)
#include "tst_guiwhatif.moc"
