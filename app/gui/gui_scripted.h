// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file gui_scripted.h
/// The workbench's scripted mode (starcal --run/--screenshot/--report/--quit, and what it does
/// without a display): run the session once, then save what the command line asks for, in
/// order (screenshots, plan and form, time series CSV, report, the IMU noise dialog or a Monte
/// Carlo), then quit. gui_main.cpp reads the command line into ScriptedSteps.
#include <optional>

#include <QSize>
#include <QString>

namespace starcal::gui {

class MainWindow;

/// What the scripted mode does; an unset step is not done.
struct ScriptedSteps {
  bool run = false;                  ///< --run (and without a display): start the session once the window is up
  double speed = 0.0;                ///< --speed: x real time, 0 = as fast as possible
  bool quitAfter = false;            ///< --quit (and without a display): exit when the steps are done
  QSize size;                        ///< the window size asked for (--size): the noise dialog's too
  QString shot;                      ///< --screenshot ("" = none)
  bool allTabs = false;              ///< --all-tabs: also shot-tab2.png ... for the other tabs
  std::optional<QString> midShot;    ///< --midrun-screenshot (half way through the run)
  std::optional<QString> planShot;   ///< --plan-screenshot
  std::optional<QString> formShot;   ///< --form-screenshot
  std::optional<QString> csv;        ///< --csv
  std::optional<QString> report;     ///< --report
  std::optional<QString> noiseLog;   ///< --noise-log: open Run > IMU noise... on this log
  std::optional<QString> noiseShot;  ///< --noise-screenshot
  std::optional<QString> mcShot;     ///< --montecarlo-screenshot: run a Monte Carlo, save its window
  int mcRuns = 50;                   ///< --montecarlo-runs
};

/// Does the steps on the window w (shown, at its size) in its event loop and returns the exit
/// code (cli/cli_exit.h): 0; kExitBadInput when the run could not start or a file could not be
/// written; kExitInternal when the noise dialog's screenshot could not be.
int runScripted(MainWindow& w, const ScriptedSteps& steps);

}  // namespace starcal::gui
