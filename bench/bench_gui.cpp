// SPDX-License-Identifier: GPL-3.0-or-later
// GUI benchmark (offscreen):
//  1. Event-loop stall probe: a 2 ms timer records the longest gap between its ticks while the
//     paper plan (paper-group1, 1000 s) runs as fast as possible and at x1000, with the window
//     shown and the live plots updating. Pass: max stall <= 50 ms.
//  2. Replot: each plot of the window holding the full 1000 s history is replotted
//     (rpImmediateRefresh) 15 times; pass: the median of the slowest plot <= 20 ms.
// Exit code 0 when both pass, 1 otherwise. Usage: bench_gui [--runs N]
#include <algorithm>
#include <cstdio>
#include <vector>

#include <QApplication>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTimer>
#include <qcustomplot.h>

#include "mainwindow.h"
#include "planeditor.h"

using namespace starcal::gui;

namespace {

/// Longest single event deliveries (where a stall comes from), via QApplication::notify.
class TimingApp : public QApplication {
 public:
  using QApplication::QApplication;
  struct Slow {
    double ms;
    int type;
    QString receiver;
  };
  std::vector<Slow> slow;
  bool notify(QObject* r, QEvent* e) override {
    QElapsedTimer t;
    t.start();
    const int type = e->type();
    const bool res = QApplication::notify(r, e);
    const double ms = t.nsecsElapsed() * 1e-6;
    if (ms > 8.0 && slow.size() < 2000)
      slow.push_back({ms, type, QString::fromLatin1(r->metaObject()->className()) + "/" + r->objectName()});
    return res;
  }
};

struct Probe {
  QElapsedTimer clock;
  qint64 last = 0, maxGapNs = 0;
  QTimer timer;
  explicit Probe(int intervalMs) {
    timer.setTimerType(Qt::PreciseTimer);
    timer.setInterval(intervalMs);
    QObject::connect(&timer, &QTimer::timeout, [this] {
      const qint64 now = clock.nsecsElapsed();
      maxGapNs = std::max(maxGapNs, now - last);
      last = now;
    });
  }
  void start() {
    clock.start();
    last = 0;
    maxGapNs = 0;
    timer.start();
  }
  double stallMs() const { return std::max(0.0, maxGapNs * 1e-6 - timer.interval()); }
};

double runOnce(MainWindow& w, double speed, double* wallMs) {
  QSignalSpy finished(&w, &MainWindow::runFinished);
  w.runController()->setSpeed(speed);
  Probe probe(2);
  probe.start();
  QElapsedTimer wall;
  wall.start();
  w.startRun();
  finished.wait(120000);
  // Include the coalesced replots that follow the last batch.
  QElapsedTimer tail;
  tail.start();
  while (tail.elapsed() < 150) QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
  probe.timer.stop();
  *wallMs = static_cast<double>(wall.elapsed());
  return probe.stallMs();
}

}  // namespace

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  TimingApp app(argc, argv);
  QApplication::setOrganizationName("StarCal-bench");
  QStandardPaths::setTestModeEnabled(true);
  int runs = 3;
  for (int i = 1; i + 1 < argc; ++i)
    if (QByteArray(argv[i]) == "--runs") runs = std::max(1, atoi(argv[i + 1]));

  MainWindow w;
  w.setQuiet(true);
  w.resize(1600, 1000);
  w.show();
  QString err;
  w.loadPreset("paper-group1", &err);
  QElapsedTimer settle;
  settle.start();
  while (settle.elapsed() < 300) QCoreApplication::processEvents(QEventLoop::AllEvents, 10);

  bool ok = true;
  double worst = 0;
  {
    // One warm-up run, not counted: the first run of a session pays one-time costs (glyph and
    // layout caches of every plot, the first observability analysis). It is printed all the same.
    double wallMs = 0;
    const double stall = runOnce(w, 0.0, &wallMs);
    std::printf("warm-up run (not judged): wall %.0f ms, max event-loop stall %.1f ms\n", wallMs, stall);
    app.slow.clear();
  }
  for (double speed : {0.0, 1000.0}) {
    for (int k = 0; k < (speed == 0.0 ? runs : 1); ++k) {
      double wallMs = 0;
      const double stall = runOnce(w, speed, &wallMs);
      worst = std::max(worst, stall);
      std::printf("stall probe: paper-group1 at %s, run %d: wall %.0f ms, max event-loop stall %.1f ms\n",
                  speed == 0.0 ? "full speed" : "x1000", k + 1, wallMs, stall);
    }
  }
  std::sort(app.slow.begin(), app.slow.end(), [](const auto& a, const auto& b) { return a.ms > b.ms; });
  for (std::size_t i = 0; i < std::min<std::size_t>(6, app.slow.size()); ++i)
    std::printf("  slow event: %.1f ms, type %d, to %s\n", app.slow[i].ms, app.slow[i].type, qPrintable(app.slow[i].receiver));
  const bool stallOk = worst <= 50.0;
  ok = ok && stallOk;
  std::printf("max stall %.1f ms (limit 50 ms): %s\n", worst, stallOk ? "PASS" : "FAIL");

  // Replot with the full history, each plot shown (tabs switched so it has its real size).
  double slowest = 0;
  QTabWidget* tabs = w.tabs();
  for (QCustomPlot* p : w.allPlots()) {
    for (int t = 0; t < tabs->count(); ++t)
      if (tabs->widget(t)->isAncestorOf(p)) tabs->setCurrentIndex(t);
    QCoreApplication::processEvents();
    p->replot(QCustomPlot::rpImmediateRefresh);  // warm up (layout, label cache)
    std::vector<double> ms;
    for (int i = 0; i < 15; ++i) {
      QElapsedTimer t;
      t.start();
      p->replot(QCustomPlot::rpImmediateRefresh);
      ms.push_back(t.nsecsElapsed() * 1e-6);
    }
    std::sort(ms.begin(), ms.end());
    int points = 0;
    for (int g = 0; g < p->plottableCount(); ++g) {
      if (auto* gr = qobject_cast<QCPGraph*>(p->plottable(g))) points += gr->dataCount();
      else if (auto* c = qobject_cast<QCPCurve*>(p->plottable(g))) points += c->dataCount();
    }
    std::printf("replot %-22s %4dx%-4d %6d points: median %.2f ms, max %.2f ms\n", qPrintable(p->objectName()), p->width(),
                p->height(), points, ms[ms.size() / 2], ms.back());
    slowest = std::max(slowest, ms[ms.size() / 2]);
  }
  tabs->setCurrentIndex(0);
  const bool replotOk = slowest <= 20.0;
  ok = ok && replotOk;
  std::printf("slowest replot median %.2f ms (limit 20 ms): %s\n", slowest, replotOk ? "PASS" : "FAIL");
  return ok ? 0 : 1;
}
