// SPDX-License-Identifier: GPL-3.0-or-later
// starcal: the workbench. Interactive by default; scripted with --run/--screenshot/--report/--quit:
//   starcal --preset paper-group1 --run --screenshot main.png --report report.pdf --quit
// --replay FILE or --listen URL make the run a replay of a recording or a live session:
//   starcal --replay s.scr --speed 50 --run --midrun-screenshot mid.png --screenshot end.png --quit
// Without a display (no DISPLAY, no WAYLAND_DISPLAY, no -platform and no QT_QPA_PLATFORM) it
// switches itself to the offscreen platform and to the scripted mode. The scripted steps are in
// gui_scripted.cpp; this file reads the command line and sets up the window.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>

#include <QApplication>
#include <QCommandLineParser>
#include <QLabel>
#include <QSettings>

#include "cli/cli_exit.h"  // the exit codes of every StarCal program (README "Exit codes")
#include "gui_scripted.h"
#include "i18n.h"
#include "lessons.h"
#include "livepanels.h"
#include "mainwindow.h"
#include "sessioncontroller.h"

using namespace starcal::gui;
using starcal::cli::kExitBadInput;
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

/// The workbench's command line, in the order starcal --help lists it.
struct CommandLine {
  QCommandLineParser parser;
  QCommandLineOption preset{"preset", "Start from the built-in scenario NAME.", "NAME"};
  QCommandLineOption scenarioOpt{"scenario", "Open a scenario (or plan) JSON file.", "FILE"};
  QCommandLineOption runOpt{"run", "Run the scenario once the window is up."};
  QCommandLineOption shot{"screenshot", "After the run, save a PNG of the main window.", "FILE"};
  QCommandLineOption reportOpt{"report", "After the run, write the calibration report PDF.", "FILE"};
  QCommandLineOption csvOpt{"csv", "After the run, write the time series CSV.", "FILE"};
  QCommandLineOption quitOpt{"quit", "Exit when the scripted steps are done."};
  QCommandLineOption speedOpt{"speed", "Run speed in x real time; 0 = as fast as possible (scripted default).", "X"};
  QCommandLineOption seedOpt{"seed", "Seed of the run.", "N"};
  QCommandLineOption langOpt{"lang", "Language for this session: en or zh_CN.", "LANG"};
  QCommandLineOption planShot{"plan-screenshot", "Also save a PNG of the plan editor.", "FILE"};
  QCommandLineOption formShot{"form-screenshot", "Also save a PNG of the whole scenario form (unscrolled).", "FILE"};
  QCommandLineOption mcShot{"montecarlo-screenshot", "Also run a Monte Carlo and save a PNG of its window.", "FILE"};
  QCommandLineOption allTabs{"all-tabs", "With --screenshot, also save FILE-tab2.png ... for the other tabs."};
  QCommandLineOption mcRuns{"montecarlo-runs", "Runs for --montecarlo-screenshot (default 50).", "N"};
  QCommandLineOption replayOpt{"replay", "Source: replay the recording FILE (.scr) instead of simulating.", "FILE"};
  QCommandLineOption listenOpt{"listen",
                               "Source: a live session on the link URL (udp://HOST:PORT, tcp://HOST:PORT[?listen=1], "
                               "serial://DEVICE?baud=N) with the scenario and seed given.",
                               "URL"};
  QCommandLineOption idleOpt{
      "idle",
      QStringLiteral("Live: end after S seconds without data (default %1).").arg(starcal::app::kDefaultIdleTimeoutS),
      "S"};
  QCommandLineOption recordOpt{"record", "Live: record the session to FILE (scripted default: no recording).", "FILE"};
  QCommandLineOption sizeOpt{"size", "Scripted mode: the window size WxH (default 1600x1000).", "WxH"};
  QCommandLineOption operatorOpt{"operator", "The operator named on the certificate (saved in the settings).", "NAME"};
  QCommandLineOption midShot{"midrun-screenshot",
                             "Also save a PNG of the window when the run is half done "
                             "(with a replay or live source also FILE-health.png with the Link-health dock raised).",
                             "FILE"};
  QCommandLineOption imuLogOpt{"imu-log", "Source: device logs (docs/formats.md), the IMU log FILE; with --star-log.",
                               "FILE"};
  QCommandLineOption starLogOpt{"star-log", "Device logs: the star log FILE (stars, spots or attitude records).",
                                "FILE"};
  QCommandLineOption syncLogOpt{"sync-log", "Device logs: the clock pairs FILE (optional).", "FILE"};
  QCommandLineOption imuAxesOpt{"imu-axes", "Device logs: the IMU's axis map (rfu, frd, y,x,-z, ...).", "MAP"};
  QCommandLineOption starAxesOpt{"star-axes", "Device logs: the star sensor's axis map.", "MAP"};
  QCommandLineOption noiseLogOpt{"noise-log", "Open Run > IMU noise... on the static log FILE and analyse it.", "FILE"};
  QCommandLineOption noiseShot{"noise-screenshot", "With --noise-log: save a PNG of the IMU noise dialog (at --size).",
                               "FILE"};
  QCommandLineOption lessonOpt{"lesson",
                               "Open lesson N of the Lessons menu at its first step (or --step K), instead of a "
                               "preset or file. The lessons:\n" +
                                   lessonListText().trimmed(),
                               "N"};
  QCommandLineOption stepOpt{"step", "With --lesson: open step K (default 1).", "K"};
  QCommandLineOption presentationOpt{"presentation",
                                     "Presentation mode (View menu): large text, thick lines, the docks hidden."};

  CommandLine() {
    parser.setApplicationDescription(QStringLiteral("StarCal workbench: SINS/star-sensor calibration"));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addOptions({preset,      scenarioOpt, runOpt,     shot,           reportOpt,  csvOpt,      quitOpt,
                       speedOpt,    seedOpt,     langOpt,    planShot,       formShot,   mcShot,      mcRuns,
                       allTabs,     replayOpt,   listenOpt,  idleOpt,        recordOpt,  midShot,     sizeOpt,
                       operatorOpt, imuLogOpt,   starLogOpt, syncLogOpt,     imuAxesOpt, starAxesOpt, noiseLogOpt,
                       noiseShot,   lessonOpt,   stepOpt,    presentationOpt});
    parser.addPositionalArgument("file", "Scenario or plan JSON file to open.", "[file]");
  }
  bool isSet(const QCommandLineOption& o) const { return parser.isSet(o); }
  QString value(const QCommandLineOption& o) const { return parser.value(o); }
  std::optional<QString> ifSet(const QCommandLineOption& o) const {
    return isSet(o) ? std::optional<QString>(value(o)) : std::nullopt;
  }
  /// A step of the scripted mode asked for (else the window is interactive).
  bool scripted() const {
    return isSet(runOpt) || isSet(shot) || isSet(formShot) || isSet(planShot) || isSet(reportOpt) || isSet(quitOpt) ||
           isSet(csvOpt) || isSet(noiseShot);
  }
};

/// --lang, or the language of the settings (or the system's).
void installRequestedLanguage(const CommandLine& cl) {
  const QString lang = cl.isSet(cl.langOpt) ? cl.value(cl.langOpt) : preferredLanguage();
  if (!installLanguage(lang) && lang != QLatin1String("en"))
    std::fprintf(stderr, "starcal: no translation for \"%s\"\n", qPrintable(lang));
}

/// The scripted window's size: --size WxH, else 1600x1000; nullopt (said) when --size is not one.
std::optional<QSize> scriptedSize(const CommandLine& cl) {
  if (!cl.isSet(cl.sizeOpt)) return QSize(1600, 1000);
  const QStringList wh = cl.value(cl.sizeOpt).split(QLatin1Char('x'));
  const int sw = wh.value(0).toInt(), sh = wh.value(1).toInt();
  if (wh.size() != 2 || sw < 200 || sh < 200) {
    std::fprintf(stderr, "starcal: --size: expected WxH such as 1366x740, got \"%s\"\n",
                 qPrintable(cl.value(cl.sizeOpt)));
    return std::nullopt;
  }
  return QSize(sw, sh);
}

/// The operator, the preset, the scenario file and the seed of the command line; an exit code
/// when the program must stop (the reason said).
std::optional<int> openScenario(MainWindow& w, const CommandLine& cl, bool scripted) {
  if (cl.isSet(cl.operatorOpt)) QSettings().setValue(QStringLiteral("report/operator"), cl.value(cl.operatorOpt));
  QString err;
  if (cl.isSet(cl.preset) && !w.loadPreset(cl.value(cl.preset), &err)) {
    std::fprintf(stderr, "starcal: %s\n", qPrintable(err));
    return kExitBadInput;
  }
  QString file = cl.value(cl.scenarioOpt);
  if (file.isEmpty() && !cl.parser.positionalArguments().isEmpty()) file = cl.parser.positionalArguments().first();
  if (!file.isEmpty() && !w.openFile(file, &err)) {
    std::fprintf(stderr, "starcal: %s\n", qPrintable(err));
    if (scripted) return kExitBadInput;
  }
  if (cl.isSet(cl.stepOpt) && !cl.isSet(cl.lessonOpt)) {
    std::fprintf(stderr, "starcal: --step needs --lesson N\n");
    return kExitUsage;
  }
  if (cl.isSet(cl.lessonOpt)) {
    bool okN = false, okK = true;
    const int n = cl.value(cl.lessonOpt).toInt(&okN);
    const int k = cl.isSet(cl.stepOpt) ? cl.value(cl.stepOpt).toInt(&okK) : 1;
    if (!okN || !okK) {
      std::fprintf(stderr, "starcal: --lesson N and --step K: expected whole numbers, got \"%s\" and \"%s\"\n",
                   qPrintable(cl.value(cl.lessonOpt)), qPrintable(cl.value(cl.stepOpt)));
      return kExitUsage;
    }
    if (!w.openLesson(n, k, &err)) {
      std::fprintf(stderr, "starcal: --lesson: %s\n", qPrintable(err));
      return kExitUsage;
    }
  }
  if (cl.isSet(cl.seedOpt)) {
    starcal::Scenario sc = w.scenario();
    sc.seed = cl.value(cl.seedOpt).toULongLong();
    w.setScenario(sc);
  }
  return std::nullopt;
}

/// The source of the session: a recording, a live link or device logs (one of them at most); an
/// exit code when the program must stop (the reason said).
std::optional<int> chooseSource(MainWindow& w, const CommandLine& cl, bool scripted) {
  if (int(cl.isSet(cl.replayOpt)) + int(cl.isSet(cl.listenOpt)) +
          int(cl.isSet(cl.imuLogOpt) || cl.isSet(cl.starLogOpt)) >
      1) {
    std::fprintf(stderr, "starcal: give one source: --replay, --listen or --imu-log with --star-log\n");
    return kExitUsage;
  }
  if (cl.isSet(cl.imuLogOpt) != cl.isSet(cl.starLogOpt)) {
    std::fprintf(stderr, "starcal: device logs need both --imu-log FILE and --star-log FILE\n");
    return kExitUsage;
  }
  if (cl.isSet(cl.imuLogOpt)) {
    SourceSelector::DeviceLogs d;
    d.imu = cl.value(cl.imuLogOpt);
    d.stars = cl.value(cl.starLogOpt);
    d.sync = cl.value(cl.syncLogOpt);
    d.imuAxes = cl.value(cl.imuAxesOpt);
    d.starAxes = cl.value(cl.starAxesOpt);
    w.sourceSelector()->setDeviceLogs(d);
    w.sourceSelector()->setSource(SourceSelector::Source::DeviceLog);
  }
  QString err;
  if (cl.isSet(cl.replayOpt) && !w.openRecording(cl.value(cl.replayOpt), &err)) {
    // Not a recording: the replay's start names the problem (SessionController::validate).
    w.sourceSelector()->setSource(SourceSelector::Source::Replay);
    w.sourceSelector()->setReplayFile(cl.value(cl.replayOpt));
  }
  if (cl.isSet(cl.listenOpt)) {
    w.sourceSelector()->setSource(SourceSelector::Source::Live);
    if (!w.linkSettings()->setUrl(cl.value(cl.listenOpt))) {
      std::fprintf(stderr, "starcal: %s\n", qPrintable(w.linkSettings()->errorLabel()->text()));
      return kExitBadInput;
    }
    w.linkSettings()->setRecording(cl.isSet(cl.recordOpt) || !scripted);
    if (cl.isSet(cl.recordOpt)) w.linkSettings()->setRecordPath(cl.value(cl.recordOpt));
    if (cl.isSet(cl.idleOpt)) w.linkSettings()->setIdleTimeout(cl.value(cl.idleOpt).toDouble());
  }
  return std::nullopt;
}

/// The scripted steps of the command line (without a display: run, screenshot shotPath, quit).
ScriptedSteps scriptedSteps(const CommandLine& cl, bool headless, const QString& shotPath, QSize size) {
  ScriptedSteps s;
  s.run = cl.isSet(cl.runOpt) || headless;
  s.speed = cl.isSet(cl.speedOpt) ? cl.value(cl.speedOpt).toDouble() : 0.0;
  s.quitAfter = cl.isSet(cl.quitOpt) || headless;
  s.size = size;
  s.shot = shotPath;
  s.allTabs = cl.isSet(cl.allTabs);
  s.midShot = cl.ifSet(cl.midShot);
  s.planShot = cl.ifSet(cl.planShot);
  s.formShot = cl.ifSet(cl.formShot);
  s.csv = cl.ifSet(cl.csvOpt);
  s.report = cl.ifSet(cl.reportOpt);
  s.noiseLog = cl.ifSet(cl.noiseLogOpt);
  s.noiseShot = cl.ifSet(cl.noiseShot);
  s.mcShot = cl.ifSet(cl.mcShot);
  s.mcRuns = cl.isSet(cl.mcRuns) ? cl.value(cl.mcRuns).toInt() : 50;
  return s;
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
  CommandLine cl;
  cl.parser.process(app);
  installRequestedLanguage(cl);

  const bool scripted = cl.scripted() || headless;
  QString shotPath = cl.value(cl.shot);
  if (headless) {
    // No display: do what the scripted mode would do with defaults, then exit.
    if (shotPath.isEmpty()) shotPath = QStringLiteral("starcal-screenshot.png");
    std::fprintf(stderr,
                 "starcal: no display (DISPLAY/WAYLAND_DISPLAY unset): running %s headless on the offscreen "
                 "platform, screenshot %s\n",
                 cl.isSet(cl.preset) ? qPrintable(cl.value(cl.preset)) : "paper-group1", qPrintable(shotPath));
  }

  MainWindow w;
  w.setQuiet(scripted);
  QSize requestedSize(1600, 1000);
  if (scripted) {
    const std::optional<QSize> size = scriptedSize(cl);
    if (!size) return kExitUsage;
    w.resize(*size);
    requestedSize = *size;
  }
  if (const std::optional<int> stop = openScenario(w, cl, scripted)) return *stop;
  if (const std::optional<int> stop = chooseSource(w, cl, scripted)) return *stop;
  if (cl.isSet(cl.presentationOpt)) w.setPresentationMode(true);
  w.show();
  if (!scripted) {
    followLanguageChanges(&w);  // Settings > Language rebuilds the window in that language
    return app.exec();
  }
  // The window's first layout may have grown it (MainWindow::showEvent): the size asked for.
  QCoreApplication::processEvents();
  w.resize(requestedSize);
  return runScripted(w, scriptedSteps(cl, headless, shotPath, requestedSize));
}
