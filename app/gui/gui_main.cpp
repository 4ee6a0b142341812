// SPDX-License-Identifier: GPL-3.0-or-later
// starcal: the workbench. Interactive by default; scripted with --run/--screenshot/--report/--quit:
//   starcal --preset paper-group1 --run --screenshot main.png --report report.pdf --quit
// --replay FILE or --listen URL make the run a replay of a recording or a live session:
//   starcal --replay s.scr --speed 50 --run --midrun-screenshot mid.png --screenshot end.png --quit
// Without a display (no DISPLAY, no WAYLAND_DISPLAY, no -platform and no QT_QPA_PLATFORM) it
// switches itself to the offscreen platform and to the scripted mode (see scriptedFallback()).
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <qcustomplot.h>
#include <QApplication>
#include <QBuffer>
#include <QCommandLineParser>
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QScrollArea>
#include <QSettings>
#include <QTabWidget>
#include <QTimer>

#include "allanplot.h"
#include "cli/cli_exit.h"  // the exit codes of every StarCal program (README "Exit codes")
#include "exports.h"
#include "i18n.h"
#include "livepanels.h"
#include "mainwindow.h"
#include "montecarlowindow.h"
#include "noisedialog.h"
#include "planeditor.h"
#include "scenarioform.h"
#include "sessioncontroller.h"

using namespace starcal::gui;
using starcal::cli::kExitBadInput;
using starcal::cli::kExitInternal;
using starcal::cli::kExitUsage;

namespace {

bool hasEnv(const char* n) {
  const char* v = std::getenv(n);
  return v && *v;
}

/// True when Qt would have nowhere to draw: no X11 or Wayland display, no -platform argument and
/// no QT_QPA_PLATFORM. Then the program uses the offscreen platform and the scripted mode.
bool noDisplay(int argc, char** argv) {
  if (hasEnv("DISPLAY") || hasEnv("WAYLAND_DISPLAY") || hasEnv("QT_QPA_PLATFORM")) return false;
  for (int i = 1; i < argc; ++i)
    if (!std::strcmp(argv[i], "-platform") || !std::strcmp(argv[i], "--platform") ||
        !std::strncmp(argv[i], "-platform=", 10))
      return false;
  return true;
}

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

}  // namespace

int main(int argc, char** argv) {
  starcal::cli::applyTestWriteLimit();  // the disk-full test seam (core/output_file.h)
  const bool headless = noDisplay(argc, argv);
  if (headless) qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  QApplication::setApplicationName(QStringLiteral("StarCal"));
  QApplication::setOrganizationName(QStringLiteral("StarCal"));
  QApplication::setApplicationVersion(QStringLiteral(STARCAL_VERSION));

  QCommandLineParser cl;
  cl.setApplicationDescription(QStringLiteral("StarCal workbench: SINS/star-sensor calibration"));
  cl.addHelpOption();
  cl.addVersionOption();
  QCommandLineOption preset("preset", "Start from the built-in scenario NAME.", "NAME");
  QCommandLineOption scenarioOpt("scenario", "Open a scenario (or plan) JSON file.", "FILE");
  QCommandLineOption runOpt("run", "Run the scenario once the window is up.");
  QCommandLineOption shot("screenshot", "After the run, save a PNG of the main window.", "FILE");
  QCommandLineOption reportOpt("report", "After the run, write the calibration report PDF.", "FILE");
  QCommandLineOption csvOpt("csv", "After the run, write the time series CSV.", "FILE");
  QCommandLineOption quitOpt("quit", "Exit when the scripted steps are done.");
  QCommandLineOption speedOpt("speed", "Run speed in x real time; 0 = as fast as possible (scripted default).", "X");
  QCommandLineOption seedOpt("seed", "Seed of the run.", "N");
  QCommandLineOption langOpt("lang", "Language for this session: en or zh_CN.", "LANG");
  QCommandLineOption planShot("plan-screenshot", "Also save a PNG of the plan editor.", "FILE");
  QCommandLineOption formShot("form-screenshot", "Also save a PNG of the whole scenario form (unscrolled).", "FILE");
  QCommandLineOption mcShot("montecarlo-screenshot", "Also run a Monte Carlo and save a PNG of its window.", "FILE");
  QCommandLineOption allTabs("all-tabs", "With --screenshot, also save FILE-tab2.png ... for the other tabs.");
  QCommandLineOption mcRuns("montecarlo-runs", "Runs for --montecarlo-screenshot (default 50).", "N");
  QCommandLineOption replayOpt("replay", "Source: replay the recording FILE (.scr) instead of simulating.", "FILE");
  QCommandLineOption listenOpt("listen",
                               "Source: a live session on the link URL (udp://HOST:PORT, tcp://HOST:PORT[?listen=1], "
                               "serial://DEVICE?baud=N) with the scenario and seed given.",
                               "URL");
  QCommandLineOption idleOpt(
      "idle",
      QStringLiteral("Live: end after S seconds without data (default %1).").arg(starcal::app::kDefaultIdleTimeoutS),
      "S");
  QCommandLineOption recordOpt("record", "Live: record the session to FILE (scripted default: no recording).", "FILE");
  QCommandLineOption sizeOpt("size", "Scripted mode: the window size WxH (default 1600x1000).", "WxH");
  QCommandLineOption operatorOpt("operator", "The operator named on the certificate (saved in the settings).", "NAME");
  QCommandLineOption midShot("midrun-screenshot",
                             "Also save a PNG of the window when the run is half done "
                             "(with a replay or live source also FILE-health.png with the Link-health dock raised).",
                             "FILE");
  QCommandLineOption imuLogOpt("imu-log", "Source: device logs (docs/formats.md), the IMU log FILE; with --star-log.",
                               "FILE");
  QCommandLineOption starLogOpt("star-log", "Device logs: the star log FILE (stars, spots or attitude records).",
                                "FILE");
  QCommandLineOption syncLogOpt("sync-log", "Device logs: the clock pairs FILE (optional).", "FILE");
  QCommandLineOption imuAxesOpt("imu-axes", "Device logs: the IMU's axis map (rfu, frd, y,x,-z, ...).", "MAP");
  QCommandLineOption starAxesOpt("star-axes", "Device logs: the star sensor's axis map.", "MAP");
  QCommandLineOption noiseLogOpt("noise-log", "Open Run > IMU noise... on the static log FILE and analyse it.", "FILE");
  QCommandLineOption noiseShot("noise-screenshot", "With --noise-log: save a PNG of the IMU noise dialog (at --size).",
                               "FILE");
  cl.addOptions({preset,     scenarioOpt, runOpt,      shot,        reportOpt, csvOpt,      quitOpt,   speedOpt,
                 seedOpt,    langOpt,     planShot,    formShot,    mcShot,    mcRuns,      allTabs,   replayOpt,
                 listenOpt,  idleOpt,     recordOpt,   midShot,     sizeOpt,   operatorOpt, imuLogOpt, starLogOpt,
                 syncLogOpt, imuAxesOpt,  starAxesOpt, noiseLogOpt, noiseShot});
  cl.addPositionalArgument("file", "Scenario or plan JSON file to open.", "[file]");
  cl.process(app);

  const QString lang = cl.isSet(langOpt) ? cl.value(langOpt) : preferredLanguage();
  if (!installLanguage(lang) && lang != QLatin1String("en"))
    std::fprintf(stderr, "starcal: no translation for \"%s\"\n", qPrintable(lang));

  bool scripted = cl.isSet(runOpt) || cl.isSet(shot) || cl.isSet(formShot) || cl.isSet(planShot) ||
                  cl.isSet(reportOpt) || cl.isSet(quitOpt) || cl.isSet(csvOpt) || cl.isSet(noiseShot);
  QString shotPath = cl.value(shot);
  if (headless) {
    // No display: do what the scripted mode would do with defaults, then exit.
    scripted = true;
    if (shotPath.isEmpty()) shotPath = QStringLiteral("starcal-screenshot.png");
    std::fprintf(stderr,
                 "starcal: no display (DISPLAY/WAYLAND_DISPLAY unset): running %s headless on the offscreen "
                 "platform, screenshot %s\n",
                 cl.isSet(preset) ? qPrintable(cl.value(preset)) : "paper-group1", qPrintable(shotPath));
  }
  const bool doRun = cl.isSet(runOpt) || headless;
  const bool quitAfter = cl.isSet(quitOpt) || headless;

  MainWindow w;
  w.setQuiet(scripted);
  QSize requestedSize(1600, 1000);
  if (scripted) {
    QSize size(1600, 1000);
    if (cl.isSet(sizeOpt)) {
      const QStringList wh = cl.value(sizeOpt).split(QLatin1Char('x'));
      const int sw = wh.value(0).toInt(), sh = wh.value(1).toInt();
      if (wh.size() != 2 || sw < 200 || sh < 200) {
        std::fprintf(stderr, "starcal: --size: expected WxH such as 1366x740, got \"%s\"\n",
                     qPrintable(cl.value(sizeOpt)));
        return kExitUsage;
      }
      size = QSize(sw, sh);
    }
    w.resize(size);
    requestedSize = size;
  }
  if (cl.isSet(operatorOpt)) QSettings().setValue(QStringLiteral("report/operator"), cl.value(operatorOpt));
  QString err;
  if (cl.isSet(preset) && !w.loadPreset(cl.value(preset), &err)) {
    std::fprintf(stderr, "starcal: %s\n", qPrintable(err));
    return kExitBadInput;
  }
  QString file = cl.value(scenarioOpt);
  if (file.isEmpty() && !cl.positionalArguments().isEmpty()) file = cl.positionalArguments().first();
  if (!file.isEmpty() && !w.openFile(file, &err)) {
    std::fprintf(stderr, "starcal: %s\n", qPrintable(err));
    if (scripted) return kExitBadInput;
  }
  if (cl.isSet(seedOpt)) {
    starcal::Scenario sc = w.scenario();
    sc.seed = cl.value(seedOpt).toULongLong();
    w.setScenario(sc);
  }
  if (int(cl.isSet(replayOpt)) + int(cl.isSet(listenOpt)) + int(cl.isSet(imuLogOpt) || cl.isSet(starLogOpt)) > 1) {
    std::fprintf(stderr, "starcal: give one source: --replay, --listen or --imu-log with --star-log\n");
    return kExitUsage;
  }
  if (cl.isSet(imuLogOpt) != cl.isSet(starLogOpt)) {
    std::fprintf(stderr, "starcal: device logs need both --imu-log FILE and --star-log FILE\n");
    return kExitUsage;
  }
  if (cl.isSet(imuLogOpt)) {
    SourceSelector::DeviceLogs d;
    d.imu = cl.value(imuLogOpt);
    d.stars = cl.value(starLogOpt);
    d.sync = cl.value(syncLogOpt);
    d.imuAxes = cl.value(imuAxesOpt);
    d.starAxes = cl.value(starAxesOpt);
    w.sourceSelector()->setDeviceLogs(d);
    w.sourceSelector()->setSource(SourceSelector::Source::DeviceLog);
  }
  if (cl.isSet(replayOpt) && !w.openRecording(cl.value(replayOpt), &err)) {
    // Not a recording: the replay's start names the problem (SessionController::validate).
    w.sourceSelector()->setSource(SourceSelector::Source::Replay);
    w.sourceSelector()->setReplayFile(cl.value(replayOpt));
  }
  if (cl.isSet(listenOpt)) {
    w.sourceSelector()->setSource(SourceSelector::Source::Live);
    if (!w.linkSettings()->setUrl(cl.value(listenOpt))) {
      std::fprintf(stderr, "starcal: %s\n", qPrintable(w.linkSettings()->errorLabel()->text()));
      return kExitBadInput;
    }
    w.linkSettings()->setRecording(cl.isSet(recordOpt) || !scripted);
    if (cl.isSet(recordOpt)) w.linkSettings()->setRecordPath(cl.value(recordOpt));
    if (cl.isSet(idleOpt)) w.linkSettings()->setIdleTimeout(cl.value(idleOpt).toDouble());
  }
  w.show();
  if (scripted) {  // the window's first layout may have grown it (MainWindow::showEvent): the size asked for
    QCoreApplication::processEvents();
    w.resize(requestedSize);
  }
  if (!scripted) {
    followLanguageChanges(&w);  // Settings > Language rebuilds the window in that language
    return app.exec();
  }

  // Scripted steps, in order: run, screenshots, report, Monte Carlo, quit.
  int exitCode = 0;
  auto finish = [&] {
    // Let the coalesced replots and a pending observability analysis land first.
    auto* wait = new QTimer(&w);
    auto* started = new QElapsedTimer;
    started->start();
    QObject::connect(wait, &QTimer::timeout, &w, [&, wait, started] {
      if (w.observability()->busy() && started->elapsed() < 20000) return;
      wait->stop();
      delete started;
      replotAll(w);
      if (!shotPath.isEmpty() && !saveShot(&w, shotPath)) exitCode = kExitBadInput;
      if (!shotPath.isEmpty() && cl.isSet(allTabs)) {
        const QFileInfo fi(shotPath);
        for (int t = 1; t < w.tabs()->count(); ++t) {
          w.tabs()->setCurrentIndex(t);
          QCoreApplication::processEvents();
          replotAll(w);
          const QString p =
              fi.dir().filePath(QStringLiteral("%1-tab%2.%3").arg(fi.completeBaseName()).arg(t + 1).arg(fi.suffix()));
          if (!saveShot(&w, p)) exitCode = kExitBadInput;
        }
        w.tabs()->setCurrentIndex(0);
      }
      if (cl.isSet(planShot)) {
        w.planEditor()->resize(1100, 560);
        if (!saveShot(w.planEditor(), cl.value(planShot))) exitCode = kExitBadInput;
      }
      if (cl.isSet(formShot)) {
        // The form's contents at their full height, as if the dock were tall enough.
        QWidget* inner = w.scenarioForm()->findChild<QScrollArea*>()->widget();
        const QSize keep = inner->size();
        inner->resize(std::max(keep.width(), 460), inner->sizeHint().height());
        if (!saveShot(inner, cl.value(formShot))) exitCode = kExitBadInput;
        inner->resize(keep);
      }
      if (cl.isSet(csvOpt) && !w.exportTimeseries(cl.value(csvOpt), &err)) {
        std::fprintf(stderr, "starcal: %s\n", qPrintable(err));
        exitCode = kExitBadInput;
      }
      if (cl.isSet(reportOpt)) {
        if (w.exportReport(cl.value(reportOpt), &err))
          std::fprintf(stderr, "starcal: saved %s\n", qPrintable(cl.value(reportOpt)));
        else {
          std::fprintf(stderr, "starcal: %s\n", qPrintable(err));
          exitCode = kExitBadInput;
        }
      }
      if (cl.isSet(noiseLogOpt)) {
        // The IMU noise dialog at the window's size, on its log; saved once its analysis is done.
        NoiseDialog* d = w.showNoiseDialog();
        d->resize(requestedSize);
        d->setFile(cl.value(noiseLogOpt));
        QObject::connect(d, &NoiseDialog::finished, &w, [&, d](bool ok) {
          if (!ok) {
            std::fprintf(stderr, "starcal: the IMU noise analysis failed\n");
            exitCode = kExitBadInput;
          }
          QTimer::singleShot(300, &w, [&, d] {
            d->resize(requestedSize);
            QCoreApplication::processEvents();
            d->gyroPlot()->plot()->replot(QCustomPlot::rpImmediateRefresh);
            d->accelPlot()->plot()->replot(QCustomPlot::rpImmediateRefresh);
            if (cl.isSet(noiseShot) && !saveShot(d, cl.value(noiseShot))) exitCode = kExitInternal;
            if (quitAfter) QApplication::exit(exitCode);
          });
        });
        d->start();
        return;
      }
      if (cl.isSet(mcShot)) {
        MonteCarloWindow* mc = w.monteCarloWindow();
        mc->setRuns(cl.isSet(mcRuns) ? cl.value(mcRuns).toInt() : 50);
        mc->show();
        QObject::connect(mc, &MonteCarloWindow::finished, &w, [&, mc] {
          QTimer::singleShot(200, &w, [&, mc] {
            mc->histogram()->replot(QCustomPlot::rpImmediateRefresh);
            if (!saveShot(mc, cl.value(mcShot))) exitCode = kExitBadInput;
            if (quitAfter) QApplication::exit(exitCode);
          });
        });
        mc->start();
        return;
      }
      if (quitAfter) QApplication::exit(exitCode);
    });
    wait->start(100);
  };
  if (doRun) {
    QObject::connect(&w, &MainWindow::runFinished, &w, [&] { QTimer::singleShot(150, &w, finish); });
    w.setRunSpeed(cl.isSet(speedOpt) ? cl.value(speedOpt).toDouble() : 0.0);
    QObject::connect(w.sessionController(), &SessionController::failed, &w, [](const QString& m) {
      std::fprintf(stderr, "starcal: the session could not start: %s\n", qPrintable(m));
      QApplication::exit(kExitBadInput);
    });
    QObject::connect(&w, &MainWindow::startRefused, &w, [](const QString& m) {
      std::fprintf(stderr, "starcal: the run could not start: %s\n", qPrintable(m));
      QApplication::exit(kExitBadInput);
    });
    QObject::connect(w.sessionController(), &SessionController::started, &w,
                     [&w](std::shared_ptr<const starcal::Scenario>, const QString& where) {
                       if (w.sessionController()->mode() != SessionController::Mode::Simulation)
                         std::fprintf(stderr, "starcal: %s\n", qPrintable(where));
                     });
    if (cl.isSet(midShot)) {
      auto midrun = [&, done = std::make_shared<bool>(false)](double fraction, double, double) {
        if (*done || fraction < 0.5) return;
        *done = true;
        // A moment for the snapshot that follows this batch and the throttled labels to land.
        QTimer::singleShot(400, &w, [&] {
          replotAll(w);
          if (!saveShot(&w, cl.value(midShot))) exitCode = kExitBadInput;
          if (w.sourceSelector()->source() == SourceSelector::Source::Simulation) return;
          w.liveDocks().value(2)->raise();  // Link health
          QCoreApplication::processEvents();
          const QFileInfo fi(cl.value(midShot));
          if (!saveShot(&w, fi.dir().filePath(fi.completeBaseName() + QStringLiteral("-health.") + fi.suffix())))
            exitCode = kExitBadInput;
          w.liveDocks().value(1)->raise();  // Procedure
        });
      };
      QObject::connect(w.sessionController(), &SessionController::progress, &w, midrun);
    }
    QTimer::singleShot(0, &w, [&] {
      w.startRun();
      if (!w.busy()) {  // refused
        std::fprintf(stderr, "starcal: the run could not start\n");
        QApplication::exit(kExitBadInput);
      }
    });
  } else {
    QTimer::singleShot(300, &w, finish);
  }
  return app.exec();
}
