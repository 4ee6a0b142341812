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
#include <ctime>
#include <memory>
#include <vector>

#include <qcustomplot.h>
#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QMap>
#include <QPaintEvent>
#include <QPointer>
#include <QSignalSpy>
#include <QTabWidget>
#include <QThread>
#include <QTimer>

#include "gui/mainwindow.h"
#include "planeditor.h"

using namespace starcal::gui;

namespace {

double threadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

/// One clock for the probe and the event log (ns since the program started).
QElapsedTimer& benchClock() {
  static QElapsedTimer c = [] {
    QElapsedTimer t;
    t.start();
    return t;
  }();
  return c;
}

/// Longest single event deliveries (where a stall comes from), via QApplication::notify.
class TimingApp : public QApplication {
 public:
  using QApplication::QApplication;
  struct Slow {
    double ms;
    double cpuMs;  ///< CPU time of the GUI thread during the delivery: ms - cpuMs is time descheduled
    int type;
    int depth;
    QString receiver;
  };
  std::vector<Slow> slow;  ///< GUI-thread deliveries over 8 ms, innermost first within a nest
  int depth = 0;
  QMap<QString, int> layoutRequests;  ///< LayoutRequest deliveries per receiver (what re-lays out during a run)
  QMap<QString, int> paints;          ///< Paint deliveries per receiver (with STARCAL_BENCH_TRACE)
  struct Logged {
    qint64 startNs;
    double ms, cpuMs;
    int type;
    QString receiver;
  };
  std::vector<Logged> log;  ///< top-level GUI-thread deliveries over 0.5 ms (with STARCAL_BENCH_TRACE)
  bool logging = qEnvironmentVariableIsSet("STARCAL_BENCH_TRACE");
  /// The longest top-level GUI-thread event delivery since the last reset: our own work.
  double maxDeliveryMs = 0, maxDeliveryCpuMs = 0;
  QString maxDeliveryWhat;
  void resetDeliveries() {
    maxDeliveryMs = maxDeliveryCpuMs = 0;
    maxDeliveryWhat.clear();
  }
  bool notify(QObject* r, QEvent* e) override {
    if (QThread::currentThread() != thread()) return QApplication::notify(r, e);
    if (e->type() == QEvent::Paint && logging) {
      QString key = QString::fromLatin1(r->metaObject()->className()) + "/" + r->objectName();
      if (qobject_cast<QTabWidget*>(r)) {
        const QRect b = static_cast<QPaintEvent*>(e)->region().boundingRect();
        key += QStringLiteral(" [%1x%2+%3+%4]").arg(b.width()).arg(b.height()).arg(b.x()).arg(b.y());
      }
      ++paints[key];
    }
    if (e->type() == QEvent::LayoutRequest)
      ++layoutRequests[QString::fromLatin1(r->metaObject()->className()) + "/" + r->objectName()];
    QElapsedTimer t;
    t.start();
    const qint64 startNs = benchClock().nsecsElapsed();
    const double cpu0 = threadCpuMs();
    const int type = e->type();
    // The receiver can be gone after its delivery (a DeferredDelete, a window closed by it):
    // its name is read only through a guard.
    const QPointer<QObject> guard(r);
    ++depth;
    const bool res = QApplication::notify(r, e);
    --depth;
    const auto name = [&guard] {
      return guard ? QString::fromLatin1(guard->metaObject()->className()) + "/" + guard->objectName()
                   : QStringLiteral("(deleted by its event)");
    };
    const double ms = t.nsecsElapsed() * 1e-6;
    if (depth == 0 && ms > maxDeliveryMs) {
      maxDeliveryMs = ms;
      maxDeliveryCpuMs = threadCpuMs() - cpu0;
      maxDeliveryWhat = QStringLiteral("type %1 to %2").arg(type).arg(name());
    }
    if (logging && depth == 0 && ms > 0.5 && log.size() < 200000)
      log.push_back({startNs, ms, threadCpuMs() - cpu0, type, name()});
    if (ms > 8.0 && slow.size() < 2000) slow.push_back({ms, threadCpuMs() - cpu0, type, depth, name()});
    return res;
  }
};

struct Probe {
  QElapsedTimer clock;
  qint64 last = 0, maxGapNs = 0;
  double lastCpu = 0, maxGapCpuMs = 0;  ///< GUI-thread CPU time spent inside the longest gap
  double maxGapAtMs = 0;                ///< when the longest gap ended (bench clock, ms)
  qint64 maxGapEndNs = 0;
  qint64 maxBusyGapNs = 0;  ///< longest gap in which the GUI thread was on the CPU at least half the time (our work)
  QTimer timer;
  explicit Probe(int intervalMs) {
    timer.setTimerType(Qt::PreciseTimer);
    timer.setInterval(intervalMs);
    QObject::connect(&timer, &QTimer::timeout, [this] {
      const qint64 now = benchClock().nsecsElapsed();
      const double cpu = threadCpuMs();
      if ((cpu - lastCpu) * 1e6 >= 0.5 * (now - last)) maxBusyGapNs = std::max(maxBusyGapNs, now - last);
      if (now - last > maxGapNs) {
        maxGapNs = now - last;
        maxGapCpuMs = cpu - lastCpu;
        maxGapAtMs = now * 1e-6;
        maxGapEndNs = now;
      }
      last = now;
      lastCpu = cpu;
    });
  }
  void start() {
    clock.start();
    last = benchClock().nsecsElapsed();
    maxGapNs = 0;
    lastCpu = threadCpuMs();
    maxGapCpuMs = 0;
    maxBusyGapNs = 0;
    timer.start();
  }
  double stallMs() const { return std::max(0.0, maxGapNs * 1e-6 - timer.interval()); }
  double busyStallMs() const { return std::max(0.0, maxBusyGapNs * 1e-6 - timer.interval()); }
};

double runOnce(MainWindow& w, double speed, double* wallMs, double* stallCpuMs, double* busyStallMs = nullptr) {
  QSignalSpy finished(&w, &MainWindow::runFinished);
  w.sessionController()->setSpeed(speed);
  Probe probe(2);
  probe.start();
  QElapsedTimer wall;
  wall.start();
  const double startCpu = threadCpuMs();
  QElapsedTimer startClock;
  startClock.start();
  w.startRun();
  if (qEnvironmentVariableIsSet("STARCAL_BENCH_TRACE"))
    std::printf("  startRun(): %.1f ms (%.1f ms CPU)\n", startClock.nsecsElapsed() * 1e-6, threadCpuMs() - startCpu);
  finished.wait(120000);
  // Include the coalesced replots that follow the last batch.
  QElapsedTimer tail;
  tail.start();
  while (tail.elapsed() < 150) QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
  probe.timer.stop();
  *wallMs = static_cast<double>(wall.elapsed());
  *stallCpuMs = probe.maxGapCpuMs;
  if (busyStallMs) *busyStallMs = probe.busyStallMs();
  if (qEnvironmentVariableIsSet("STARCAL_BENCH_TRACE")) {
    auto* app = static_cast<TimingApp*>(qApp);
    const qint64 end = probe.maxGapEndNs, begin = end - probe.maxGapNs;
    std::printf("  longest gap: %.1f ms; the GUI thread's deliveries over 0.5 ms inside it:\n", probe.maxGapNs * 1e-6);
    for (const auto& l : app->log)
      if (l.startNs + static_cast<qint64>(l.ms * 1e6) >= begin && l.startNs <= end)
        std::printf("    +%.1f ms: %.1f ms (%.1f CPU) type %d %s\n", (l.startNs - begin) * 1e-6, l.ms, l.cpuMs, l.type,
                    qPrintable(l.receiver));
    app->log.clear();
  }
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

  if (qEnvironmentVariableIsSet("STARCAL_BENCH_TRACE"))
    for (QCustomPlot* p : w.allPlots())
      std::printf("  %s: opaque paint %d, autofill %d\n", qPrintable(p->objectName()),
                  p->testAttribute(Qt::WA_OpaquePaintEvent), p->autoFillBackground());
  // Slow replots (CPU ms of the GUI thread), to attribute stalls to a plot.
  struct SlowReplot {
    QString plot;
    double cpuMs;
    int points;
    QString ranges;
  };
  std::vector<SlowReplot> slowReplots;
  auto countPoints = [](QCustomPlot* p) {
    int points = 0;
    for (int g = 0; g < p->plottableCount(); ++g) {
      if (auto* gr = qobject_cast<QCPGraph*>(p->plottable(g)))
        points += gr->dataCount();
      else if (auto* c = qobject_cast<QCPCurve*>(p->plottable(g)))
        points += c->dataCount();
    }
    return points;
  };
  auto replotStart = std::make_shared<double>(0.0);
  for (QCustomPlot* p : w.allPlots()) {
    QObject::connect(p, &QCustomPlot::beforeReplot, p, [replotStart] { *replotStart = threadCpuMs(); });
    QObject::connect(p, &QCustomPlot::afterReplot, p, [&, p, replotStart] {
      const double ms = threadCpuMs() - *replotStart;
      if (ms > 8.0 && slowReplots.size() < 1000)
        slowReplots.push_back({p->objectName(), ms, countPoints(p),
                               QStringLiteral("x [%1, %2] y [%3, %4]")
                                   .arg(p->xAxis->range().lower)
                                   .arg(p->xAxis->range().upper)
                                   .arg(p->yAxis->range().lower)
                                   .arg(p->yAxis->range().upper)});
    });
  }

  // Control: the same probe in this process's event loop with nothing to do, for 3 s. On a shared
  // or virtual machine an idle loop stalls too (the thread is not scheduled, or the vCPU is
  // stolen); that part of a stall is the machine's, not the GUI's.
  double control = 0;
  {
    Probe probe(2);
    probe.start();
    QEventLoop loop;
    QTimer::singleShot(3000, &loop, &QEventLoop::quit);
    loop.exec();
    probe.timer.stop();
    control = probe.stallMs();
    std::printf("control: idle event loop, 3 s: max stall %.1f ms\n", control);
  }

  bool ok = true;
  double worst = 0;
  {
    // One warm-up run, not counted: the first run of a session pays one-time costs (glyph and
    // layout caches of every plot, the first observability analysis). It is printed all the same.
    double wallMs = 0, cpuMs = 0;
    const double stall = runOnce(w, 0.0, &wallMs, &cpuMs);
    std::printf("warm-up run (not judged): wall %.0f ms, max event-loop stall %.1f ms\n", wallMs, stall);
    app.slow.clear();
    app.resetDeliveries();
  }
  std::size_t traced = 0;
  double worstBusy = 0;
  for (double speed : {0.0, 1000.0}) {
    for (int k = 0; k < (speed == 0.0 ? runs : 1); ++k) {
      double wallMs = 0, cpuMs = 0, busy = 0;
      const double stall = runOnce(w, speed, &wallMs, &cpuMs, &busy);
      worst = std::max(worst, stall);
      worstBusy = std::max(worstBusy, busy);
      if (qEnvironmentVariableIsSet("STARCAL_BENCH_TRACE"))  // nests of slow events, innermost first
        for (std::size_t i = traced; i < app.slow.size(); ++i)
          std::printf("  trace: %*s%.1f ms (%.1f ms CPU) type %d %s\n", 2 * app.slow[i].depth, "", app.slow[i].ms,
                      app.slow[i].cpuMs, app.slow[i].type, qPrintable(app.slow[i].receiver));
      traced = app.slow.size();
      if (qEnvironmentVariableIsSet("STARCAL_BENCH_TRACE"))
        for (auto it = app.layoutRequests.cbegin(); it != app.layoutRequests.cend(); ++it)
          std::printf("  layout requests: %d to %s\n", it.value(), qPrintable(it.key()));
      app.layoutRequests.clear();
      if (qEnvironmentVariableIsSet("STARCAL_BENCH_TRACE"))
        for (auto it = app.paints.cbegin(); it != app.paints.cend(); ++it)
          std::printf("  paints: %d to %s\n", it.value(), qPrintable(it.key()));
      app.paints.clear();
      std::printf(
          "stall probe: paper-group1 at %s, run %d: wall %.0f ms, max event-loop stall %.1f ms "
          "(GUI thread on CPU %.1f ms of it)\n",
          speed == 0.0 ? "full speed" : "x1000", k + 1, wallMs, stall, cpuMs);
    }
  }
  std::sort(app.slow.begin(), app.slow.end(), [](const auto& a, const auto& b) { return a.ms > b.ms; });
  for (std::size_t i = 0; i < std::min<std::size_t>(6, app.slow.size()); ++i)
    std::printf("  slow GUI-thread event: %.1f ms (%.1f ms CPU), type %d, depth %d, to %s\n", app.slow[i].ms,
                app.slow[i].cpuMs, app.slow[i].type, app.slow[i].depth, qPrintable(app.slow[i].receiver));

  std::sort(slowReplots.begin(), slowReplots.end(), [](const auto& a, const auto& b) { return a.cpuMs > b.cpuMs; });
  for (std::size_t i = 0; i < std::min<std::size_t>(6, slowReplots.size()); ++i)
    std::printf("  slow replot: %s, %.1f ms CPU, %d points, %s\n", qPrintable(slowReplots[i].plot),
                slowReplots[i].cpuMs, slowReplots[i].points, qPrintable(slowReplots[i].ranges));
  // Verdict. The probe's wall-clock stall is the measure. Where it exceeds the limit, the stall is
  // the GUI's unless both hold: no single GUI-thread event delivery (our code) took over 50 ms,
  // and the idle control stalled over 50 ms as well (the machine does it to an idle loop).
  const double ownMs = app.maxDeliveryMs;
  std::printf("max stall %.1f ms; longest GUI-thread event delivery %.1f ms (%.1f ms CPU, %s); idle control %.1f ms\n",
              worst, ownMs, app.maxDeliveryCpuMs, qPrintable(app.maxDeliveryWhat), control);
  std::printf("max stall with the GUI thread busy (on the CPU at least half of the gap): %.1f ms\n", worstBusy);
  const bool stallOk = worst <= 50.0;
  const bool machine = !stallOk && ownMs <= 50.0 && control > 50.0;
  ok = ok && (stallOk || machine);
  if (stallOk)
    std::printf("event-loop stall %.1f ms (limit 50 ms): PASS\n", worst);
  else if (machine)
    std::printf(
        "event-loop stall %.1f ms (limit 50 ms): over the limit, but not the GUI's: its longest event took %.1f ms, "
        "and "
        "an idle loop on this machine stalled %.1f ms. PASS (machine)\n",
        worst, ownMs, control);
  else
    std::printf("event-loop stall %.1f ms (limit 50 ms): FAIL\n", worst);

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
      if (auto* gr = qobject_cast<QCPGraph*>(p->plottable(g)))
        points += gr->dataCount();
      else if (auto* c = qobject_cast<QCPCurve*>(p->plottable(g)))
        points += c->dataCount();
    }
    std::printf("replot %-22s %4dx%-4d %6d points: median %.2f ms, max %.2f ms\n", qPrintable(p->objectName()),
                p->width(), p->height(), points, ms[ms.size() / 2], ms.back());
    slowest = std::max(slowest, ms[ms.size() / 2]);
  }
  tabs->setCurrentIndex(0);
  const bool replotOk = slowest <= 20.0;
  ok = ok && replotOk;
  std::printf("slowest replot median %.2f ms (limit 20 ms): %s\n", slowest, replotOk ? "PASS" : "FAIL");
  return ok ? 0 : 1;
}
