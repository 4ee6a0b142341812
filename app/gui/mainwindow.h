// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file mainwindow.h
/// The workbench window: a composition of the widgets in widgets/ and the controllers here.
/// Central tabs: estimation plots, innovations and star field, observability. Docks: run
/// control, scenario form, plan editor. Menus with the standard shortcuts, recent files, drag
/// and drop of scenario and plan JSON files, layout and geometry kept in QSettings.
#include <functional>

#include <QElapsedTimer>
#include <QList>
#include <QMainWindow>
#include <QPointer>
#include <QThread>

#include "livepanels.h"
#include "observabilitycontroller.h"
#include "panels.h"
#include "scenario.h"
#include "sessioncontroller.h"

class QCustomPlot;
class QMenu;
class QAction;
class QTabWidget;
class QDockWidget;
class QLabel;
class QComboBox;
class QCheckBox;

namespace starcal::gui {

/// The device-log import of the Device log source on its worker thread (MainWindow::importWorker):
/// a job is invoked there and ends with finished (the failure, empty when it succeeded).
class ImportWorker : public QObject {
  Q_OBJECT
 signals:
  void finished(QString failure);
};

class TimePlot;
class InnovationPlot;
class StarFieldView;
class PlanEditor;
class ScenarioForm;
class ObservabilityPanel;
class SkyPanel;
class FinalTable;
class NoiseDialog;
class RunPanel;
class ResultBanner;
class MonteCarloWindow;
class SourceSelector;
class LinkSettingsPanel;
class HealthPanel;
class ProcedurePanel;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  /// The scenario being edited, with the plan from the plan editor.
  Scenario scenario() const;
  void setScenario(const Scenario& sc);
  /// scenario() with point_at segments resolved against the sky (what a run and the analysis use).
  Scenario runnableScenario() const;
  /// runnableScenario(), or scenario() when a point_at cannot be resolved.
  Scenario bestScenario() const;
  /// Loads a preset by name; false (and *error) for an unknown name.
  bool loadPreset(const QString& name, QString* error = nullptr);
  /// Opens a scenario or plan JSON file (told apart by their keys), or a recording (.scr: openRecording).
  bool openFile(const QString& path, QString* error = nullptr);
  /// Opens a recording for replay: the source becomes that replay, and the scenario in the
  /// recording's header replaces the one being edited (after asking about unsaved edits), so that
  /// the plan editor, the Observability tab, the plan checks and the Sky tab show the session's
  /// plan. False (and *error) when the file is not a recording; a declined question keeps the edits.
  bool openRecording(const QString& path, QString* error = nullptr);
  bool saveScenario(const QString& path, QString* error = nullptr);
  bool savePlan(const QString& path, QString* error = nullptr);

  bool exportTimeseries(const QString& path, QString* error = nullptr);
  bool exportReport(const QString& path, QString* error = nullptr);
  /// Every plot as PNG, PDF and SVG into dir; returns the files written.
  QStringList exportAllPlots(const QString& dir, QString* error = nullptr);

  /// Runs every source: simulation, replay and live link.
  SessionController* sessionController() const { return session_; }
  ObservabilityController* observability() const { return obs_; }
  PlanEditor* planEditor() const { return planEditor_; }
  ScenarioForm* scenarioForm() const { return form_; }
  const QList<TimePlot*>& timePlots() const { return timePlots_; }
  InnovationPlot* innovationPlot() const { return innov_; }
  StarFieldView* starField() const { return starField_; }
  ObservabilityPanel* observabilityPanel() const { return obsPanel_; }
  SkyPanel* skyPanel() const { return skyPanel_; }
  MonteCarloWindow* monteCarloWindow();
  /// Run > IMU noise...: opens the dialog (deleted when closed); "Use in scenario" there is one
  /// step of the Edit menu's undo history.
  NoiseDialog* showNoiseDialog();
  /// The result banner above the tabs, and what it shows (valid after a run).
  ResultBanner* resultBanner() const { return banner_; }
  /// The Estimation tab's view selector (TimePlot::Mode order) and converged-view switch.
  QComboBox* plotViewBox() const { return viewBox_; }
  QCheckBox* convergedBox() const { return convergedBox_; }
  const RunOutcome& lastOutcome() const { return outcome_; }
  // Live calibration (mainwindow_live.cpp)
  SourceSelector* sourceSelector() const { return source_; }
  LinkSettingsPanel* linkSettings() const { return linkPanel_; }
  HealthPanel* healthPanel() const { return healthPanel_; }
  ProcedurePanel* procedurePanel() const { return procedurePanel_; }
  /// The Link, Procedure and Link-health docks.
  const QList<QDockWidget*>& liveDocks() const { return liveDocks_; }
  /// True while a simulation, a replay or a live session runs.
  bool busy() const;
  QTabWidget* tabs() const { return tabs_; }
  /// Every plot in the window (time plots, innovations, star field, observability, timeline).
  QList<QCustomPlot*> allPlots() const;
  /// Suppresses message boxes (scripted mode, tests): errors go to the status bar and stderr.
  void setQuiet(bool q) { quiet_ = q; }
  // Lessons (mainwindow_lessons.cpp, lessons.h)
  /// Opens step of lesson (both 1-based): its plan replaces the scenario (without asking about
  /// unsaved edits: the menu asks first), the prediction runs, the Observability tab shows the
  /// step's state group and the lesson bar its sentence. False (and *error) for a lesson or step
  /// that does not exist, or a plan that cannot be built.
  bool openLesson(int lesson, int step, QString* error = nullptr);
  /// Hides the lesson bar (the scenario stays).
  void endLesson();
  /// The lesson and step open (1-based), 0 when none is.
  int lessonNumber() const { return lesson_; }
  int lessonStep() const { return lessonStep_; }
  /// The lesson bar above the tabs and its sentence.
  QWidget* lessonBar() const { return lessonBar_; }
  QLabel* lessonText() const { return lessonText_; }
  /// View > Presentation mode (F11, starcal --presentation): text of at least 20 pt, plots with
  /// data lines of 3 px and high contrast (widgets/presentation.h), the Observability plot on one
  /// state group (alpha when it showed all states), the docks and toolbars hidden; off gives back
  /// the layout, the fonts and the pens.
  void setPresentationMode(bool on);
  bool presentationMode() const { return presentation_; }
  QAction* presentationAction() const { return presentationAct_; }

 public slots:
  void startRun();
  void togglePause();
  void stopRun();
  void showMonteCarlo();

 signals:
  void runFinished();
  /// Start was refused after the fact: the device-log import on its worker failed (the status
  /// line has the message too). Refusals found at once leave busy() false instead.
  void startRefused(const QString& why);
  /// The operator chose another language in Settings (saved already). The application answers by
  /// rebuilding the window in that language (gui_main.cpp); with nobody connected it applies at
  /// the next start.
  void languageChangeRequested(const QString& code);

 public:
  /// What a rebuilt window takes over from this one: the scenario being edited, its file and
  /// modified state, and the last run (plots, final table, exports).
  struct Handover {
    Scenario scenario;
    QString file;
    bool modified = false;
    RunResultPtr lastRun;
    RunOutcome outcome;               ///< of lastRun
    int source = 0;                   ///< SourceSelector::Source of the run panel
    QString replayFile;               ///< the replay source's file
    SourceSelector::DeviceLogs logs;  ///< the device-log source's files and options
  };
  Handover handover() const;
  void takeOver(const Handover& h);
  /// Run speed for every source, x real time (0 = as fast as possible); the run panel shows it
  /// when it is one of its choices.
  void setRunSpeed(double x);
  /// Writes geometry, dock layout and speed to QSettings (also done on close).
  void saveSettings();

 protected:
  void closeEvent(QCloseEvent* e) override;
  /// First show on a short window (below 900 px): the Plan dock starts at its minimum height, so
  /// the window fits a laptop screen (1366x740) and the plots keep the rest.
  void showEvent(QShowEvent* e) override;
  void dragEnterEvent(QDragEnterEvent* e) override;
  void dropEvent(QDropEvent* e) override;

 private:
  void buildCentral();
  void buildDocks();
  void buildMenus();
  void buildFileMenu();
  void buildExportMenu(QMenu* file);
  void buildRunMenu();
  void buildViewMenu();
  void buildSettingsMenu();
  void buildLessonsMenu();
  /// The lesson bar (hidden until a lesson opens), placed above the result banner.
  QWidget* buildLessonBar(QWidget* parent);
  /// Clears the plots and sets their spans and time range for a run of sc.
  void resetPlots(const Scenario& sc);
  // Live calibration (mainwindow_live.cpp): source selector, link, health and procedure docks.
  void buildLiveDocks();
  /// The request for the chosen source (false and *error when it cannot start).
  bool sessionRequest(SessionRequest* req, QString* error);
  /// Device logs: the recording they were imported into, or (false, no error) its import started.
  bool deviceLogRequest(SessionRequest* req, QString* error);
  void updateLiveControls();
  void restoreSettings();
  void scenarioEdited();
  void onBatch(const RunBatchPtr& b);
  void onFinished(const SessionEndPtr& e);
  /// The plots and the final table of a finished run.
  void showResult(const RunResult& r);
  void onRunState();
  void addRecent(const QString& path);
  void updateRecentMenu();
  void updateTitle();
  void report(const QString& message, bool error);
  void exportPlotInteractive(QCustomPlot* plot);
  void attachPlotMenu(QCustomPlot* plot);
  bool maybeSave();

  SessionController* session_ = nullptr;
  ObservabilityController* obs_ = nullptr;
  QTabWidget* tabs_ = nullptr;
  QList<TimePlot*> timePlots_;
  InnovationPlot* innov_ = nullptr;
  StarFieldView* starField_ = nullptr;
  ObservabilityPanel* obsPanel_ = nullptr;
  SkyPanel* skyPanel_ = nullptr;
  bool skyDirty_ = true;
  void refreshSky();
  void markSkyDirty();
  FinalTable* final_ = nullptr;
  PlanEditor* planEditor_ = nullptr;
  ScenarioForm* form_ = nullptr;
  RunPanel* runPanel_ = nullptr;
  QDockWidget *runDock_ = nullptr, *scenarioDock_ = nullptr, *planDock_ = nullptr;
  QPointer<MonteCarloWindow> mc_;
  SourceSelector* source_ = nullptr;
  LinkSettingsPanel* linkPanel_ = nullptr;
  HealthPanel* healthPanel_ = nullptr;
  ProcedurePanel* procedurePanel_ = nullptr;
  QList<QDockWidget*> liveDocks_;
  RunResultPtr lastRun_;  ///< the last finished run of any source
  ResultBanner* banner_ = nullptr;
  QComboBox* viewBox_ = nullptr;
  QCheckBox* convergedBox_ = nullptr;
  QLabel* viewHint_ = nullptr;
  void applyPlotView();
  RunOutcome outcome_;       ///< of lastRun_: verdict, tolerance, source (banner, certificate)
  QString importedLogs_;     ///< the device logs the replay was imported from ("" = a recording)
  QString recordingOpened_;  ///< the recording whose scenario openRecording last offered (absolute)
  /// Device-log imports run on importThread_ (started on the first import); importing_ while one runs.
  ImportWorker* importWorker();
  QThread importThread_;
  ImportWorker* importWorker_ = nullptr;
  bool importing_ = false;
  bool justImported_ = false;  ///< the Start that follows an import (its status line)
  /// The plan dock folds away while a run goes (the plots keep their height on a laptop screen).
  bool planDockFolded_ = false;
  bool shownOnce_ = false;
  QMenu* recentMenu_ = nullptr;
  QAction *startAct_ = nullptr, *pauseAct_ = nullptr, *stopAct_ = nullptr, *estimateAct_ = nullptr;
  QLabel* statusRun_ = nullptr;
  UiThrottle statusThrottle_{250, this};  ///< the status-bar progress text changes at most 4 times a second
  QString currentFile_;
  bool modified_ = false, quiet_ = false;
  QWidget* lessonBar_ = nullptr;
  QLabel *lessonTitle_ = nullptr, *lessonText_ = nullptr;
  QAction *lessonPrevAct_ = nullptr, *lessonNextAct_ = nullptr, *lessonEndAct_ = nullptr;
  int lesson_ = 0, lessonStep_ = 0;
  void updateLessonActions();
  QAction* presentationAct_ = nullptr;
  bool presentation_ = false;
  QByteArray normalLayout_;  ///< the docks and toolbars before presentation mode
  int normalObsGroup_ = -1;  ///< the Observability plot's group before presentation mode
};

/// Makes a language change in w's Settings rebuild the window in that language: a new window
/// takes over w's state (MainWindow::Handover) and layout, and w is hidden; it is deleted too
/// when deleteWhenReplaced (a window on the heap). Windows built this way follow in turn.
/// Returns through newWindow (may be null) each window it builds, for tests.
void followLanguageChanges(MainWindow* w, bool deleteWhenReplaced = false,
                           const std::function<void(MainWindow*)>& newWindow = {});

}  // namespace starcal::gui
