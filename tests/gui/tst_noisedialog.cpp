// SPDX-License-Identifier: GPL-3.0-or-later
// The "IMU noise..." dialog (issue 25): the analysis runs on the dialog's worker thread (the GUI
// thread keeps delivering events, progress arrives), can be cancelled, the plots carry the six
// curves with their error bars, the table the fitted terms, and "Use in scenario" is one
// undoable step of the window's Edit menu that changes only the IMU noise keys of the form.
#include <qcustomplot.h>
#include <QAction>
#include <QProgressBar>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QUndoStack>
#include <QtTest>

#include "allanplot.h"
#include "mainwindow.h"
#include "noise/imu_noise.h"
#include "noisedialog.h"
#include "planeditor.h"
#include "planmodel.h"
#include "scenarioform.h"
#include "simulator.h"
#include "units.h"

using namespace starcal;
using namespace starcal::units;

namespace {
/// A static log written from the simulator: white noise, and a gyro rate random walk.
QString writeLog(const QTemporaryDir& dir, double seconds, double rateHz) {
  Scenario sc = noise::staticLogScenario(Scenario::preset("paper-group1"), seconds, rateHz);
  sc.imu.arw = Vec3(0.02, 0.03, 0.04) * kDegPerSqrtHour;
  sc.imu.vrw = Vec3(20, 25, 30) * kMicroGPerSqrtHz;
  sc.imu.gyroRrw = Vec3::Constant(60.0 * kDegPerHour / 60.0);
  Simulator sim(sc, 5);
  const QString path = dir.filePath(QStringLiteral("static.txt"));
  std::FILE* f = std::fopen(path.toLocal8Bit().constData(), "w");
  std::fprintf(f, "t[s] dtheta_x[rad] dtheta_y[rad] dtheta_z[rad] dv_x[m/s] dv_y[m/s] dv_z[m/s]\n");
  ImuSample s;
  while (sim.next(s))
    std::fprintf(f, "%.6f %.12e %.12e %.12e %.12e %.12e %.12e\n", s.t, s.dtheta.x(), s.dtheta.y(), s.dtheta.z(),
                 s.dvel.x(), s.dvel.y(), s.dvel.z());
  std::fclose(f);
  return path;
}
}  // namespace

class TstNoiseDialog : public QObject {
  Q_OBJECT
 private slots:
  void analyseUseAndUndo() {
    QTemporaryDir dir;
    const QString log = writeLog(dir, 1800.0, 50.0);
    gui::MainWindow w;
    w.loadPreset(QStringLiteral("paper-group1"));
    w.show();
    const Scenario before = w.scenarioForm()->scenario();
    gui::NoiseDialog* d = w.showNoiseDialog();
    d->setFile(log);
    int ticks = 0;
    QTimer probe;
    connect(&probe, &QTimer::timeout, [&] { ++ticks; });
    probe.start(5);
    QSignalSpy spy(d, &gui::NoiseDialog::finished);
    d->start();
    QVERIFY(d->running());
    QVERIFY(spy.wait(60000));
    QCOMPARE(spy.at(0).at(0).toBool(), true);
    QVERIFY2(ticks > 0, "the GUI thread was blocked during the analysis");
    QCOMPARE(d->findChildren<QProgressBar*>()[0]->value(), 1000);
    QVERIFY(d->report());
    // The plots: three curves each, every point with its error bar.
    const int points = static_cast<int>(d->report()->channels[0].curve.points.size());
    QVERIFY(points > 20);
    QCOMPARE(d->gyroPlot()->pointCount(), 3 * points);
    QVERIFY(d->accelPlot()->pointCount() > 0);
    int bars = 0;
    for (int i = 0; i < d->gyroPlot()->plot()->plottableCount(); ++i)
      bars += qobject_cast<QCPErrorBars*>(d->gyroPlot()->plot()->plottable(i)) != nullptr;
    QCOMPARE(bars, 3);
    // The table: white noise seen on every channel, quantization not.
    for (int c = 0; c < 6; ++c) {
      QVERIFY(d->table()->item(c, 1)->text().contains(QStringLiteral("±")));
      QVERIFY(d->table()->item(c, 0)->text().startsWith(QStringLiteral("not seen")));
    }
    // Use in scenario: the form's ARW and VRW become the fitted ones; Edit > Undo takes them back.
    QVERIFY(d->useButton()->isEnabled());
    d->useInScenario();
    const Scenario after = w.scenarioForm()->scenario();
    for (int a = 0; a < 3; ++a)
      QVERIFY(std::abs(after.imu.arw[a] / d->report()->channels[a].curve.fit.terms[1].value - 1.0) < 1e-12);
    QVERIFY(std::abs(after.imu.arw.x() / (0.02 * kDegPerSqrtHour) - 1.0) < 0.05);
    QVERIFY(after.imu.gyroBias == before.imu.gyroBias);  // nothing but the noise keys
    QVERIFY(after.star.installation == before.star.installation);
    QUndoStack* undo = w.planEditor()->model()->undoStack();
    QVERIFY(undo->canUndo());
    QVERIFY(undo->undoText().contains(QStringLiteral("noise")));
    w.planEditor()->undoAction()->trigger();
    QVERIFY(w.scenarioForm()->scenario().imu.arw == before.imu.arw);
    QVERIFY(w.scenarioForm()->scenario().imu.vrw == before.imu.vrw);
    w.planEditor()->redoAction()->trigger();
    QVERIFY(w.scenarioForm()->scenario().imu.arw == after.imu.arw);
    d->close();
  }

  void cancelAndBadFile() {
    QTemporaryDir dir;
    const QString log = writeLog(dir, 7200.0, 100.0);
    gui::NoiseDialog d([] { return Scenario::preset("paper-group1"); }, [](const Scenario&) {});
    d.show();
    d.setFile(log);
    QSignalSpy spy(&d, &gui::NoiseDialog::finished);
    d.start();
    // Cancel as soon as the first progress arrives.
    QProgressBar* bar = d.findChildren<QProgressBar*>()[0];
    QTRY_VERIFY_WITH_TIMEOUT(bar->value() > 0 || spy.count() > 0, 30000);
    for (QPushButton* b : d.findChildren<QPushButton*>())
      if (b->text().contains(QStringLiteral("Cancel"))) b->click();
    QVERIFY(spy.count() > 0 || spy.wait(30000));
    QCOMPARE(spy.at(0).at(0).toBool(), false);
    QVERIFY(!d.report());
    // A file that is not a log: the error names it, the dialog stays usable.
    const QString bad = dir.filePath(QStringLiteral("bad.txt"));
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("t[s] dtheta_x[rad]\n1 x\n");
    f.close();
    d.setFile(bad);
    spy.clear();
    d.start();
    QVERIFY(spy.wait(30000));
    QCOMPARE(spy.at(0).at(0).toBool(), false);
    bool named = false;
    for (QLabel* l : d.findChildren<QLabel*>()) named |= l->text().contains(QStringLiteral("bad.txt"));
    QVERIFY(named);
  }
};

QTEST_MAIN(TstNoiseDialog)
#include "tst_noisedialog.moc"
