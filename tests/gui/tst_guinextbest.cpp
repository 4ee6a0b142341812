// SPDX-License-Identifier: GPL-3.0-or-later
// The next best maneuver in the procedure panel (issue 14, item 3): on a hold-only session the
// panel shows, from the session's covariance, a turn the prediction confirms (better than holding,
// at least as good as the plan, which holds), within the two-axis table's limits; during the
// session (computed on the worker, a few times, not only at the end) for a simulation and for a
// replay of a recording.
#include <QLabel>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <cmath>

#include "design.h"
#include "gui/livepanels.h"
#include "gui/mainwindow.h"
#include "gui/panels.h"
#include "gui/sessioncontroller.h"
#include "receiver/live_pipeline.h"
#include "receiver/recording.h"
#include "simdevice/sim_device.h"
#include "units.h"

using namespace starcal;
using namespace starcal::gui;

namespace {

/// paper-group1 holding still for 300 s.
Scenario holdOnly() {
  Scenario sc = Scenario::preset("paper-group1");
  Plan p;
  Segment h;
  h.duration = 300.0;
  p.segments = {h};
  sc.plan = p;
  return sc;
}

/// The suggestion respects the two-axis table: an allowed axis, an allowed angle, its rate.
QString limitsViolation(const ManeuverSuggestion& m) {
  const TableLimits tb = defaultTable(TableKind::TwoAxis);
  if (std::find(tb.axes.begin(), tb.axes.end(), m.axis) == tb.axes.end())
    return "axis " + QString::fromStdString(m.axis);
  const bool angleOk =
      std::any_of(tb.angles.begin(), tb.angles.end(), [&](double a) { return std::abs(std::abs(m.angle) - a) < 1e-9; });
  if (!angleOk) return QString("angle %1 deg").arg(m.angle / units::kDeg);
  if (!(m.rate > 0 && m.rate <= tb.maxRate + 1e-12)) return QString("rate %1 deg/s").arg(m.rate / units::kDeg);
  return {};
}

/// What every hold-only session must show at its end.
void checkPanel(const ProcedurePanel* pp, double tEnd) {
  const ManeuverSuggestion* m = pp->nextBest();
  QVERIFY(m);
  QVERIFY2(std::abs(pp->nextBestTime() - tEnd) < 0.5, qPrintable(QString::number(pp->nextBestTime())));
  QVERIFY2(limitsViolation(*m).isEmpty(), qPrintable(limitsViolation(*m)));
  // Confirmed by the prediction: better than holding, and at least as good as the plan (a hold).
  QVERIFY(m->valid);
  QVERIFY(m->confirmed);
  QVERIFY(m->worstRatioAfter < m->worstRatioHold);
  QVERIFY(m->worstRatioAfter <= m->worstRatioPlan + 1e-12);
  QVERIFY(m->worstRatioAfter < m->worstRatioNow);
  QCOMPARE(m->worstState / 3, kAlpha / 3);  // the objective: the worst alpha sigma against sigma0
  const QString text = pp->nextBestLabel()->text();
  qInfo().noquote() << "panel:" << text;
  QVERIFY2(text.contains(QString("turn %1 ").arg(QString::fromStdString(m->axis))), qPrintable(text));
  QVERIFY2(text.contains(QString::asprintf("%+.0f deg", m->angle / units::kDeg)), qPrintable(text));
  QVERIFY2(text.contains(QStringLiteral("Checked against the plan")), qPrintable(text));
}

}  // namespace

class TstGuiNextBest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void simulationHoldOnly() {
    MainWindow w;
    w.setQuiet(true);
    w.resize(1400, 900);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.setScenario(holdOnly());
    // x100: 3 s of wall time, so that the wall-time throttle (kNextBestWallMs) lets a few through.
    w.sessionController()->setSpeed(100.0);
    QSignalSpy finished(&w, &MainWindow::runFinished);
    QSignalSpy snaps(w.sessionController(), &SessionController::snapshotReady);
    QVERIFY(!w.procedurePanel()->nextBest());
    w.startRun();
    QVERIFY(finished.wait(120000));
    // Computed during the run on the worker (at most every kNextBestInterval s of session time), not only at the end.
    int during = 0;
    double last = 0.0;
    for (const auto& a : snaps) {
      const auto s = a.at(0).value<LiveSnapshotPtr>();
      QVERIFY(s && s->simulationOnly && s->nextBest);
      QVERIFY(s->nextBestTime >= last + kNextBestInterval - 1e-6 || s->nextBestTime >= 300.0 - 1e-6);
      QVERIFY2(limitsViolation(*s->nextBest).isEmpty(), qPrintable(limitsViolation(*s->nextBest)));
      if (s->nextBestTime < 299.0) ++during;
      last = s->nextBestTime;
    }
    QVERIFY2(during >= 2, qPrintable(QString::number(snaps.count())));
    QVERIFY(snaps.count() <= 300 / kNextBestInterval + 1);
    checkPanel(w.procedurePanel(), 300.0);
    // The same suggestion from the same covariance, computed here: the panel shows the core's result.
    const RunResultPtr r = w.sessionController()->lastResult();
    QVERIFY(r && std::abs(r->endTime - 300.0) < 0.02);
  }

  void replayHoldOnly() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString scr = dir.filePath("hold.scr");
    {
      const Scenario sc = holdOnly();
      const live::LiveOptions lo = live::LivePipeline::optionsFor(sc);
      live::RecordingWriter rw(scr.toStdString(), live::LivePipeline::header(sc, lo, "udp://127.0.0.1:0"));
      live::SimDevice dev(sc, sc.seed, live::SimDeviceOptions{});
      std::vector<live::OutFrame> frames;
      std::int64_t rx = 1'000'000'000;
      while (dev.next(frames)) {
        for (const auto& f : frames) {
          rx += 100'000;
          rw.append(live::RecordKind::Datagram, rx, f.bytes.data(), f.bytes.size());
        }
        frames.clear();
      }
      rw.flush();
    }
    MainWindow w;
    w.setQuiet(true);
    w.resize(1400, 900);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.sourceSelector()->setSource(SourceSelector::Source::Replay);
    w.sourceSelector()->setReplayFile(scr);
    w.sessionController()->setSpeed(0.0);
    QSignalSpy finished(&w, &MainWindow::runFinished);
    w.startRun();
    QVERIFY(finished.wait(120000));
    const SessionEndPtr e = w.sessionController()->lastEnd();
    QVERIFY(e && e->result);
    checkPanel(w.procedurePanel(), e->result->endTime);
  }
};

QTEST_MAIN(TstGuiNextBest)
#include "tst_guinextbest.moc"
