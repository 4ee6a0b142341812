// SPDX-License-Identifier: GPL-3.0-or-later
#include "gui_scripted.h"

#include <cstdio>
#include <memory>

#include <qcustomplot.h>
#include <QApplication>
#include <QBuffer>
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QScrollArea>
#include <QTabWidget>
#include <QTimer>

#include "allanplot.h"
#include "cli/cli_exit.h"  // the exit codes of every StarCal program (README "Exit codes")
#include "exports.h"
#include "livepanels.h"
#include "mainwindow.h"
#include "montecarlowindow.h"
#include "noisedialog.h"
#include "planeditor.h"
#include "scenarioform.h"
#include "sessioncontroller.h"

namespace starcal::gui {

using cli::kExitBadInput;
using cli::kExitInternal;

namespace {

void replotAll(MainWindow& w) {
  for (QCustomPlot* p : w.allPlots())
    if (p->isVisible() && p->width() > 0 && p->height() > 0) p->replot(QCustomPlot::rpImmediateRefresh);
}

bool saveShot(QWidget* w, const QString& path) {
  const QString dir = QFileInfo(path).absolutePath();
  QDir().mkpath(dir);
  // Encoded in memory (the format from the suffix, PNG without one), then written by the checked
  // atomic writer: a full disk or a device path is said, never a truncated image behind "saved".
  QByteArray png;
  QBuffer buf(&png);
  buf.open(QIODevice::WriteOnly);
  const QString suffix = QFileInfo(path).suffix().toLower();
  QString err;
  bool ok = w->grab().save(&buf, suffix.isEmpty() ? "PNG" : suffix.toLatin1().constData());
  if (!ok) err = QStringLiteral("%1: cannot encode the image as \"%2\"").arg(path, suffix);
  ok = ok && saveFileAtomic(path, png, &err);
  if (ok)
    std::fprintf(stderr, "starcal: saved %s\n", qPrintable(path));
  else
    std::fprintf(stderr, "starcal: could not save %s: %s\n", qPrintable(path), qPrintable(err));
  return ok;
}

/// The scripted steps on one window, in order: run, screenshots, report, noise dialog or Monte
/// Carlo, quit. Lives until the event loop ends.
class ScriptedSession {
 public:
  ScriptedSession(MainWindow& w, const ScriptedSteps& steps) : w_(w), steps_(steps) {}
  /// Starts the run (or, without one, the steps after it) from the event loop.
  void start();
  int exitCode() const { return exitCode_; }

 private:
  /// The session's failures end the program; a live or replay session says where it listens.
  void reportSessionStart();
  /// --midrun-screenshot: the window when the run is half done (and the Link-health dock).
  void shootMidrun();
  /// After the run: waits for the replots and a pending observability analysis, then saves.
  void finish();
  void afterRun();
  void shootTabs();
  void shootForm();
  void writeCsvAndReport();
  /// The IMU noise dialog on its log, saved once its analysis is done; then quits.
  void analyseNoise();
  /// A Monte Carlo of the scenario, its window saved when it is done; then quits.
  void runMonteCarlo();
  void quitIfAsked() {
    if (steps_.quitAfter) QApplication::exit(exitCode_);
  }

  MainWindow& w_;
  const ScriptedSteps steps_;
  int exitCode_ = 0;
};

void ScriptedSession::start() {
  if (!steps_.run) {
    QTimer::singleShot(300, &w_, [this] { finish(); });
    return;
  }
  QObject::connect(&w_, &MainWindow::runFinished, &w_, [this] { QTimer::singleShot(150, &w_, [this] { finish(); }); });
  w_.setRunSpeed(steps_.speed);
  reportSessionStart();
  if (steps_.midShot) shootMidrun();
  QTimer::singleShot(0, &w_, [this] {
    w_.startRun();
    if (!w_.busy()) {  // refused
      std::fprintf(stderr, "starcal: the run could not start\n");
      QApplication::exit(kExitBadInput);
    }
  });
}

void ScriptedSession::reportSessionStart() {
  QObject::connect(w_.sessionController(), &SessionController::failed, &w_, [](const QString& m) {
    std::fprintf(stderr, "starcal: the session could not start: %s\n", qPrintable(m));
    QApplication::exit(kExitBadInput);
  });
  QObject::connect(&w_, &MainWindow::startRefused, &w_, [](const QString& m) {
    std::fprintf(stderr, "starcal: the run could not start: %s\n", qPrintable(m));
    QApplication::exit(kExitBadInput);
  });
  QObject::connect(w_.sessionController(), &SessionController::started, &w_,
                   [this](const std::shared_ptr<const Scenario>&, const QString& where) {
                     if (w_.sessionController()->mode() != SessionController::Mode::Simulation)
                       std::fprintf(stderr, "starcal: %s\n", qPrintable(where));
                   });
}

void ScriptedSession::shootMidrun() {
  auto midrun = [this, done = std::make_shared<bool>(false)](double fraction, double, double) {
    if (*done || fraction < 0.5) return;
    *done = true;
    // A moment for the snapshot that follows this batch and the throttled labels to land.
    QTimer::singleShot(400, &w_, [this] {
      replotAll(w_);
      if (!saveShot(&w_, *steps_.midShot)) exitCode_ = kExitBadInput;
      if (w_.sourceSelector()->source() == SourceSelector::Source::Simulation) return;
      w_.liveDocks().value(2)->raise();  // Link health
      QCoreApplication::processEvents();
      const QFileInfo fi(*steps_.midShot);
      if (!saveShot(&w_, fi.dir().filePath(fi.completeBaseName() + QStringLiteral("-health.") + fi.suffix())))
        exitCode_ = kExitBadInput;
      w_.liveDocks().value(1)->raise();  // Procedure
    });
  };
  QObject::connect(w_.sessionController(), &SessionController::progress, &w_, midrun);
}

void ScriptedSession::finish() {
  // Let the coalesced replots and a pending observability analysis land first.
  auto* wait = new QTimer(&w_);
  auto* started = new QElapsedTimer;
  started->start();
  QObject::connect(wait, &QTimer::timeout, &w_, [this, wait, started] {
    // The what-if table follows the analysis (the Observability tab shows both).
    if ((w_.observability()->busy() || w_.observabilityPanel()->whatIf()->busy()) && started->elapsed() < 20000) return;
    wait->stop();
    delete started;
    afterRun();
  });
  wait->start(100);
}

void ScriptedSession::afterRun() {
  replotAll(w_);
  if (!steps_.shot.isEmpty() && !saveShot(&w_, steps_.shot)) exitCode_ = kExitBadInput;
  if (!steps_.shot.isEmpty() && steps_.allTabs) shootTabs();
  if (steps_.planShot) {
    w_.planEditor()->resize(1100, 560);
    if (!saveShot(w_.planEditor(), *steps_.planShot)) exitCode_ = kExitBadInput;
  }
  if (steps_.formShot) shootForm();
  writeCsvAndReport();
  if (steps_.noiseLog) return analyseNoise();
  if (steps_.mcShot) return runMonteCarlo();
  quitIfAsked();
}

/// shot-tab2.png ... for the tabs after the first; back to the first.
void ScriptedSession::shootTabs() {
  const QFileInfo fi(steps_.shot);
  for (int t = 1; t < w_.tabs()->count(); ++t) {
    w_.tabs()->setCurrentIndex(t);
    QCoreApplication::processEvents();
    replotAll(w_);
    const QString p =
        fi.dir().filePath(QStringLiteral("%1-tab%2.%3").arg(fi.completeBaseName()).arg(t + 1).arg(fi.suffix()));
    if (!saveShot(&w_, p)) exitCode_ = kExitBadInput;
  }
  w_.tabs()->setCurrentIndex(0);
}

/// The form's contents at their full height, as if the dock were tall enough.
void ScriptedSession::shootForm() {
  QWidget* inner = w_.scenarioForm()->findChild<QScrollArea*>()->widget();
  const QSize keep = inner->size();
  inner->resize(std::max(keep.width(), 460), inner->sizeHint().height());
  if (!saveShot(inner, *steps_.formShot)) exitCode_ = kExitBadInput;
  inner->resize(keep);
}

void ScriptedSession::writeCsvAndReport() {
  QString err;
  if (steps_.csv && !w_.exportTimeseries(*steps_.csv, &err)) {
    std::fprintf(stderr, "starcal: %s\n", qPrintable(err));
    exitCode_ = kExitBadInput;
  }
  if (steps_.report) {
    if (w_.exportReport(*steps_.report, &err))
      std::fprintf(stderr, "starcal: saved %s\n", qPrintable(*steps_.report));
    else {
      std::fprintf(stderr, "starcal: %s\n", qPrintable(err));
      exitCode_ = kExitBadInput;
    }
  }
}

void ScriptedSession::analyseNoise() {
  // The IMU noise dialog at the window's size, on its log.
  NoiseDialog* d = w_.showNoiseDialog();
  d->resize(steps_.size);
  d->setFile(*steps_.noiseLog);
  QObject::connect(d, &NoiseDialog::finished, &w_, [this, d](bool ok) {
    if (!ok) {
      std::fprintf(stderr, "starcal: the IMU noise analysis failed\n");
      exitCode_ = kExitBadInput;
    }
    QTimer::singleShot(300, &w_, [this, d] {
      d->resize(steps_.size);
      QCoreApplication::processEvents();
      d->gyroPlot()->plot()->replot(QCustomPlot::rpImmediateRefresh);
      d->accelPlot()->plot()->replot(QCustomPlot::rpImmediateRefresh);
      if (steps_.noiseShot && !saveShot(d, *steps_.noiseShot)) exitCode_ = kExitInternal;
      quitIfAsked();
    });
  });
  d->start();
}

void ScriptedSession::runMonteCarlo() {
  MonteCarloWindow* mc = w_.monteCarloWindow();
  mc->setRuns(steps_.mcRuns);
  mc->show();
  QObject::connect(mc, &MonteCarloWindow::finished, &w_, [this, mc] {
    QTimer::singleShot(200, &w_, [this, mc] {
      mc->histogram()->replot(QCustomPlot::rpImmediateRefresh);
      if (!saveShot(mc, *steps_.mcShot)) exitCode_ = kExitBadInput;
      quitIfAsked();
    });
  });
  mc->start();
}

}  // namespace

int runScripted(MainWindow& w, const ScriptedSteps& steps) {
  ScriptedSession session(w, steps);
  session.start();
  return QApplication::exec();
}

}  // namespace starcal::gui
