// SPDX-License-Identifier: GPL-3.0-or-later
#include "mainwindow.h"

#include <QShowEvent>
#include <QThread>

#include <QScreen>

#include "json_util.h"
#include "receiver/recording.h"

#include <QTimer>
#include <algorithm>

#include <qcustomplot.h>
#include <QActionGroup>
#include <QApplication>
#include <QCheckBox>
#include <QCloseEvent>
#include <QComboBox>
#include <QCryptographicHash>
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMetaMethod>
#include <QMimeData>
#include <QSettings>
#include <QSignalBlocker>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <QToolBar>
#include <QVBoxLayout>
#include <nlohmann/json.hpp>

#include "designdialog.h"
#include "error.h"
#include "exports.h"
#include "i18n.h"
#include "innovationplot.h"
#include "livepanels.h"
#include "montecarlowindow.h"
#include "noisedialog.h"
#include "observabilityplot.h"
#include "panels.h"
#include "planeditor.h"
#include "planmodel.h"
#include "plantimeline.h"
#include "plotstyle.h"
#include "scenarioform.h"
#include "sky/pointing.h"
#include "skypanel.h"
#include "starfieldview.h"
#include "timeplot.h"

namespace starcal::gui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setObjectName(QStringLiteral("main-window"));
  session_ = new SessionController(this);
  obs_ = new ObservabilityController(this);
  statusRun_ = new QLabel(tr("Idle"), this);
  // Fixed size: its text changes during a run and must not re-lay out the window each time.
  statusRun_->setFixedSize(statusRun_->fontMetrics().horizontalAdvance(QStringLiteral("M")) * 22,
                           statusRun_->fontMetrics().height() + 4);
  statusBar()->addPermanentWidget(statusRun_);
  buildCentral();
  buildDocks();
  buildLiveDocks();
  buildMenus();
  setAcceptDrops(true);

  connect(obs_, &ObservabilityController::computing, obsPanel_, &ObservabilityPanel::setComputing);
  connect(obs_, &ObservabilityController::failed, obsPanel_, &ObservabilityPanel::setFailed);
  connect(obs_, &ObservabilityController::requested, obsPanel_, &ObservabilityPanel::analyzeWhatIf);
  connect(obsPanel_, &ObservabilityPanel::targetsChanged, this, &MainWindow::scenarioEdited);
  connect(obs_, &ObservabilityController::reportReady, this, [this](const ObservabilityPtr& r) {
    obsPanel_->setAlphaTolerance(form_->scenario().alphaTolerance);
    const std::vector<SegmentSpan> spans = planEditor_->model()->spans();
    obsPanel_->setReport(*r, spans, segmentNames(planEditor_->model()->plan(), spans));
    const std::vector<PlanCheck> checks = sortedChecks(r->checks);
    if (checks.empty())
      planEditor_->setWorstCheck(QString(), QString());
    else
      planEditor_->setWorstCheck(QString::fromStdString(checks.front().severity),
                                 checkDisplayText(checks.front()).replace(QLatin1Char('\n'), QLatin1Char(' ')));
  });
  connect(planEditor_, &PlanEditor::planEdited, this, &MainWindow::scenarioEdited);
  connect(form_, &ScenarioForm::scenarioChanged, this, &MainWindow::scenarioEdited);
  connect(form_, &ScenarioForm::changeRefused, this,
          [this](const QString& m) { report(tr("Refused: %1").arg(m), true); });
  connect(form_, &ScenarioForm::presetRequested, this, [this](const QString& name) {
    if (maybeSave()) loadPreset(name);
  });

  planEditor_->model()->setResolver([this](const Plan& p) {
    Scenario sc = form_->scenario();
    sc.plan = p;
    sky::resolvePointing(sc);
    return sc.plan;
  });
  setScenario(Scenario::preset("paper-group1"));
  restoreSettings();
}

MainWindow::~MainWindow() {
  // A device-log import cannot be cancelled: the window waits for it (it only writes its files).
  importThread_.quit();
  importThread_.wait();
}

void MainWindow::buildCentral() {
  tabs_ = new QTabWidget(this);
  tabs_->setObjectName(QStringLiteral("central-tabs"));
  auto* est = new QWidget(tabs_);
  auto* estLay = new QVBoxLayout(est);
  estLay->setContentsMargins(2, 2, 2, 2);
  estLay->setSpacing(2);
  // The view of the five time plots: with truth, four views; without, the estimate with its band.
  auto* viewRow = new QHBoxLayout;
  viewRow->setContentsMargins(2, 0, 2, 0);
  viewBox_ = new QComboBox(est);
  viewBox_->setObjectName(QStringLiteral("plot-view"));
  viewBox_->addItem(tr("Error ±3σ"), static_cast<int>(TimePlot::Mode::Error));
  viewBox_->addItem(tr("Estimate vs truth"), static_cast<int>(TimePlot::Mode::EstimateTruth));
  viewBox_->addItem(tr("Error / σ"), static_cast<int>(TimePlot::Mode::Normalized));
  viewBox_->addItem(tr("log |error| with σ"), static_cast<int>(TimePlot::Mode::LogError));
  convergedBox_ = new QCheckBox(tr("Converged view"), est);
  convergedBox_->setObjectName(QStringLiteral("plot-converged"));
  convergedBox_->setToolTip(tr("The last part of the run, from where every σ came within 1.5 times its final value"));
  // Short enough for a 1366 px window; the whole sentence is the tooltip.
  viewHint_ = new QLabel(
      tr("Wheel: zoom t · Ctrl+wheel: zoom y · Shift+drag: box · double click: fit · click legend: hide"), est);
  viewHint_->setToolTip(
      tr("Wheel: time zoom · Ctrl+wheel: value zoom · Shift+drag: box zoom · double click: fit · "
         "click a legend entry: hide it"));
  viewHint_->setStyleSheet(QStringLiteral("color:palette(mid)"));
  viewHint_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  viewRow->addWidget(new QLabel(tr("View:"), est));
  viewRow->addWidget(viewBox_);
  viewRow->addWidget(convergedBox_);
  viewRow->addSpacing(12);
  viewRow->addWidget(viewHint_, 1);
  estLay->addLayout(viewRow);
  connect(viewBox_, &QComboBox::currentIndexChanged, this, &MainWindow::applyPlotView);
  connect(convergedBox_, &QCheckBox::toggled, this, &MainWindow::applyPlotView);
  auto* grid = new QGridLayout;
  estLay->addLayout(grid, 1);
  grid->setContentsMargins(0, 0, 0, 0);
  grid->setSpacing(4);
  std::vector<QCustomPlot*> linked;
  for (int g = 0; g < 5; ++g) {
    auto* p = new TimePlot(3 * g, est);
    timePlots_ << p;
    linked.push_back(p->plot());
    grid->addWidget(p, g / 2, g % 2);
  }
  final_ = new FinalTable(est);
  grid->addWidget(final_, 2, 1);
  for (int r = 0; r < 3; ++r) grid->setRowStretch(r, 1);
  grid->setColumnStretch(0, 1);
  grid->setColumnStretch(1, 1);
  tabs_->addTab(est, tr("Estimation"));

  auto* innovTab = new QSplitter(Qt::Horizontal, tabs_);
  innov_ = new InnovationPlot(innovTab);
  starField_ = new StarFieldView(innovTab);
  innovTab->addWidget(innov_);
  innovTab->addWidget(starField_);
  innovTab->setStretchFactor(0, 3);
  innovTab->setStretchFactor(1, 2);
  tabs_->addTab(innovTab, tr("Innovations && stars"));
  linked.push_back(innov_->plot());
  linkTimeAxes(linked);

  obsPanel_ = new ObservabilityPanel(tabs_);
  tabs_->addTab(obsPanel_, tr("Observability"));
  skyPanel_ = new SkyPanel(tabs_);
  tabs_->addTab(skyPanel_, tr("Sky"));
  // The sky is computed when its tab is shown (about 50 ms), not on every keystroke elsewhere.
  connect(tabs_, &QTabWidget::currentChanged, this, [this] {
    if (tabs_->currentWidget() == skyPanel_ && skyDirty_) refreshSky();
  });
  // The result banner above the tabs.
  auto* central = new QWidget(this);
  auto* cv = new QVBoxLayout(central);
  cv->setContentsMargins(0, 0, 0, 0);
  cv->setSpacing(2);
  cv->addWidget(buildLessonBar(central));
  banner_ = new ResultBanner(central);
  cv->addWidget(banner_);
  cv->addWidget(tabs_, 1);
  setCentralWidget(central);
  for (QCustomPlot* p : allPlots()) attachPlotMenu(p);
}

void MainWindow::buildDocks() {
  runPanel_ = new RunPanel(this);
  runDock_ = new QDockWidget(tr("Run"), this);
  runDock_->setObjectName(QStringLiteral("dock-run"));
  runDock_->setWidget(runPanel_);
  addDockWidget(Qt::LeftDockWidgetArea, runDock_);
  connect(runPanel_, &RunPanel::startClicked, this, &MainWindow::startRun);
  connect(runPanel_, &RunPanel::pauseClicked, this, &MainWindow::togglePause);
  connect(runPanel_, &RunPanel::stopClicked, this, &MainWindow::stopRun);
  connect(runPanel_, &RunPanel::speedChanged, session_, &SessionController::setSpeed);
  session_->setSpeed(runPanel_->speed());

  form_ = new ScenarioForm(this);
  scenarioDock_ = new QDockWidget(tr("Scenario"), this);
  scenarioDock_->setObjectName(QStringLiteral("dock-scenario"));
  scenarioDock_->setWidget(form_);
  addDockWidget(Qt::LeftDockWidgetArea, scenarioDock_);

  planEditor_ = new PlanEditor(this);
  planDock_ = new QDockWidget(tr("Plan"), this);
  planDock_->setObjectName(QStringLiteral("dock-plan"));
  planDock_->setWidget(planEditor_);
  addDockWidget(Qt::BottomDockWidgetArea, planDock_);
  attachPlotMenu(planEditor_->timeline()->plot());
  resizeDocks({runDock_, scenarioDock_}, {200, 300}, Qt::Vertical);
  resizeDocks({runDock_}, {430}, Qt::Horizontal);
  resizeDocks({planDock_}, {250}, Qt::Vertical);
}

void MainWindow::buildMenus() {
  buildFileMenu();
  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  edit->addAction(planEditor_->undoAction());
  edit->addAction(planEditor_->redoAction());
  buildRunMenu();
  buildViewMenu();
  buildLessonsMenu();
  buildSettingsMenu();
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About StarCal"), this, [this] {
    QMessageBox::about(this, tr("About StarCal"),
                       tr("<b>StarCal</b> %1<br>Calibration of a strapdown INS with a star sensor: the 15-state "
                          "Kalman filter of Xu et al. (2022).")
                           .arg(QCoreApplication::applicationVersion()));
  });

  auto* tb = addToolBar(tr("Run"));
  tb->setObjectName(QStringLiteral("toolbar-run"));
  tb->addAction(startAct_);
  tb->addAction(pauseAct_);
  tb->addAction(stopAct_);
  tb->addSeparator();
  tb->addAction(estimateAct_);
  updateRecentMenu();
  onRunState();
}

/// New from preset, open, recent, save, export, quit.
void MainWindow::buildFileMenu() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QMenu* presets = file->addMenu(tr("New from &preset"));
  for (const std::string& n : Scenario::presetNames()) {
    const QString name = QString::fromStdString(n);
    QAction* a = presets->addAction(name, this, [this, name] {
      if (maybeSave()) loadPreset(name);
    });
    a->setToolTip(QString::fromStdString(Scenario::presetDescription(n)));
  }
  file->addAction(tr("&Open…"), QKeySequence::Open, this, [this] {
    if (!maybeSave()) return;
    const QString dir = QSettings().value("files/lastDir").toString();
    const QString p = QFileDialog::getOpenFileName(this, tr("Open scenario or plan"), dir,
                                                   tr("JSON files (*.json);;StarCal recordings (*.scr)"));
    if (!p.isEmpty()) openFile(p);
  });
  recentMenu_ = file->addMenu(tr("Open &recent"));
  file->addAction(tr("&Save scenario"), QKeySequence::Save, this, [this] {
    if (currentFile_.isEmpty()) {
      const QString p = QFileDialog::getSaveFileName(this, tr("Save scenario"), QStringLiteral("scenario.json"),
                                                     tr("JSON files (*.json)"));
      if (!p.isEmpty()) saveScenario(p);
    } else {
      saveScenario(currentFile_);
    }
  });
  file->addAction(tr("Save scenario &as…"), QKeySequence::SaveAs, this, [this] {
    const QString p = QFileDialog::getSaveFileName(this, tr("Save scenario"), currentFile_, tr("JSON files (*.json)"));
    if (!p.isEmpty()) saveScenario(p);
  });
  file->addAction(tr("Save &plan as…"), this, [this] {
    const QString p =
        QFileDialog::getSaveFileName(this, tr("Save plan"), QStringLiteral("plan.json"), tr("JSON files (*.json)"));
    if (!p.isEmpty()) savePlan(p);
  });
  file->addSeparator();
  buildExportMenu(file);
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
}

/// File > Export: the report, the time series and every plot.
void MainWindow::buildExportMenu(QMenu* file) {
  QMenu* exp = file->addMenu(tr("&Export"));
  exp->addAction(tr("Calibration &report (PDF)…"), QKeySequence::Print, this, [this] {
    const QString p = QFileDialog::getSaveFileName(this, tr("Calibration report"), QStringLiteral("report.pdf"),
                                                   tr("PDF files (*.pdf)"));
    QString err;
    if (!p.isEmpty() && !exportReport(p, &err)) report(err, true);
  });
  exp->addAction(tr("Time series (&CSV)…"), this, [this] {
    const QString p = QFileDialog::getSaveFileName(this, tr("Time series"), QStringLiteral("timeseries.csv"),
                                                   tr("CSV files (*.csv)"));
    QString err;
    if (!p.isEmpty() && !exportTimeseries(p, &err)) report(err, true);
  });
  exp->addAction(tr("All &plots (PNG, PDF, SVG)…"), this, [this] {
    const QString d = QFileDialog::getExistingDirectory(this, tr("Folder for the plots"));
    QString err;
    if (!d.isEmpty()) {
      const QStringList files = exportAllPlots(d, &err);
      report(err.isEmpty() ? tr("%n file(s) written to %1", nullptr, files.size()).arg(d) : err, !err.isEmpty());
    }
  });
}

/// Start, pause, stop; Monte Carlo, plan design and IMU noise.
void MainWindow::buildRunMenu() {
  QMenu* runMenu = menuBar()->addMenu(tr("&Run"));
  startAct_ = runMenu->addAction(tr("&Start"), QKeySequence(Qt::Key_F5), this, &MainWindow::startRun);
  pauseAct_ = runMenu->addAction(tr("&Pause / resume"), QKeySequence(Qt::Key_F6), this, &MainWindow::togglePause);
  stopAct_ = runMenu->addAction(tr("S&top"), QKeySequence(Qt::SHIFT | Qt::Key_F5), this, &MainWindow::stopRun);
  runMenu->addSeparator();
  runMenu->addAction(tr("&Monte Carlo…"), QKeySequence(Qt::CTRL | Qt::Key_M), this, &MainWindow::showMonteCarlo);
  runMenu->addAction(tr("&Design plan…"), this, [this] {
    // The plan optimizer (docs/design.md); its plan replaces the editor's as one undoable step.
    auto* d = new DesignDialog(
        scenario(), [this](const Plan& p) { planEditor_->model()->changePlan(p, tr("Design plan")); }, this);
    d->setAttribute(Qt::WA_DeleteOnClose);
    d->show();
  });
  runMenu->addAction(tr("&IMU noise…"), this, [this] { showNoiseDialog(); });
}

/// Estimate vs truth, the converged view, the docks.
void MainWindow::buildViewMenu() {
  QMenu* view = menuBar()->addMenu(tr("&View"));
  estimateAct_ = view->addAction(tr("&Estimate vs truth (instead of error ±3σ)"));
  estimateAct_->setCheckable(true);
  estimateAct_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_T));
  connect(estimateAct_, &QAction::toggled, this, [this](bool on) {
    const int want = on ? 1 : 0;
    if ((viewBox_->currentIndex() == 1) != on) viewBox_->setCurrentIndex(want);
  });
  QAction* convAct = view->addAction(tr("&Converged view"));
  convAct->setCheckable(true);
  convAct->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_K));
  connect(convAct, &QAction::toggled, convergedBox_, &QCheckBox::setChecked);
  connect(convergedBox_, &QCheckBox::toggled, convAct, &QAction::setChecked);
  view->addSeparator();
  for (QDockWidget* d : {runDock_, scenarioDock_, planDock_}) view->addAction(d->toggleViewAction());
  for (QDockWidget* d : liveDocks_) view->addAction(d->toggleViewAction());
  view->addSeparator();
  presentationAct_ = view->addAction(tr("&Presentation mode"));
  presentationAct_->setCheckable(true);
  presentationAct_->setShortcut(QKeySequence(Qt::Key_F11));
  connect(presentationAct_, &QAction::toggled, this, &MainWindow::setPresentationMode);
}

/// The language, saved for the next start or applied by rebuilding the window.
void MainWindow::buildSettingsMenu() {
  QMenu* settings = menuBar()->addMenu(tr("&Settings"));
  QMenu* lang = settings->addMenu(tr("&Language"));
  auto* group = new QActionGroup(this);
  const QString current = preferredLanguage();
  for (const auto& [code, name] : {std::pair{QStringLiteral("en"), QStringLiteral("English")},
                                   std::pair{QStringLiteral("zh_CN"), QStringLiteral("简体中文")}}) {
    QAction* a = lang->addAction(name);
    a->setCheckable(true);
    a->setChecked(code == current);
    group->addAction(a);
    connect(a, &QAction::triggered, this, [this, code = code] {
      saveLanguage(code);
      if (!isSignalConnected(QMetaMethod::fromSignal(&MainWindow::languageChangeRequested)))
        report(tr("The language changes at the next start."), false);
      else if (busy())
        report(tr("The language changes when this run has ended and the window is rebuilt, or at the next start."),
               false);
      else
        emit languageChangeRequested(code);  // the window is rebuilt in the new language
    });
  }
}

void MainWindow::restoreSettings() {
  QSettings s;
  if (!restoreGeometry(s.value("window/geometry").toByteArray())) resize(1600, 1000);
  restoreState(s.value("window/state").toByteArray());
  runPanel_->setSpeed(s.value("run/speed", 0.0).toDouble());
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (!maybeSave()) {
    e->ignore();
    return;
  }
  session_->stop();
  saveSettings();
  if (mc_) mc_->close();
  e->accept();
}

void MainWindow::setRunSpeed(double x) {
  runPanel_->setSpeed(x);
  session_->setSpeed(x);
}

void MainWindow::saveSettings() {
  QSettings s;
  s.setValue("window/geometry", saveGeometry());
  s.setValue("window/state", presentation_ ? normalLayout_ : saveState());  // not the docks presentation hid
  s.setValue("run/speed", runPanel_->speed());
}

MainWindow::Handover MainWindow::handover() const {
  return Handover{scenario(),
                  currentFile_,
                  modified_,
                  lastRun_,
                  outcome_,
                  static_cast<int>(source_->source()),
                  source_->replayFile(),
                  source_->deviceLogs()};
}

void MainWindow::takeOver(const Handover& h) {
  setScenario(h.scenario);
  currentFile_ = h.file;
  modified_ = h.modified;
  updateTitle();
  if (!h.replayFile.isEmpty()) source_->setReplayFile(h.replayFile);
  source_->setDeviceLogs(h.logs);
  source_->setSource(static_cast<SourceSelector::Source>(h.source));
  if (h.lastRun) {
    lastRun_ = h.lastRun;
    innov_->setInnovations(h.lastRun->innovations);
    starField_->setInnovations(h.lastRun->innovations);
    showResult(*h.lastRun);
    outcome_ = h.outcome;
    banner_->setOutcome(*h.lastRun, outcome_);  // in this window's language
  }
}

bool MainWindow::maybeSave() {
  if (!modified_ || quiet_) return true;
  const auto b = QMessageBox::question(this, tr("Unsaved changes"), tr("The scenario has changes. Discard them?"),
                                       QMessageBox::Discard | QMessageBox::Cancel);
  return b == QMessageBox::Discard;
}

Scenario MainWindow::scenario() const {
  Scenario sc = form_->scenario();
  sc.plan = planEditor_->plan();
  sc.sigmaTarget = obsPanel_->targets();
  return sc;
}

Scenario MainWindow::bestScenario() const {
  try {
    return runnableScenario();
  } catch (const std::exception&) {
    return scenario();  // the run will name the problem
  }
}

Scenario MainWindow::runnableScenario() const {
  Scenario sc = scenario();
  const bool pointing = std::any_of(sc.plan.segments.begin(), sc.plan.segments.end(),
                                    [](const Segment& s) { return s.type == SegmentType::PointAt; });
  if (pointing) sky::resolvePointing(sc);  // throws InputError naming the star
  return sc;
}

void MainWindow::setScenario(const Scenario& sc) {
  markSkyDirty();
  form_->setScenario(sc);
  planEditor_->setPlan(sc.plan);
  obsPanel_->setTargets(sc.sigmaTarget);
  runPanel_->setSeed(sc.seed);
  if (mc_) mc_->setScenario(sc);
  modified_ = false;
  updateTitle();
  try {
    obs_->request(runnableScenario());
  } catch (const std::exception& e) {
    obsPanel_->setFailed(QString::fromStdString(e.what()));
  }
}

bool MainWindow::loadPreset(const QString& name, QString* error) {
  try {
    setScenario(Scenario::preset(name.toStdString()));
    currentFile_.clear();
    updateTitle();
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    report(QString::fromStdString(e.what()), true);
    return false;
  }
}

namespace {
/// A plan file (its segments at the top) rather than a scenario (which may hold a plan).
bool isPlanJson(const nlohmann::json& j) {
  return j.is_object() && j.contains("segments") && !j.contains("imu") && !j.contains("plan");
}
}  // namespace

bool MainWindow::openRecording(const QString& path, QString* error) {
  Scenario sc;
  try {
    const live::RecordingReader rd(path.toStdString());
    const nlohmann::json& h = rd.header();
    if (!h.is_object() || !h.contains("scenario"))
      throw InputError(path.toStdString() + ": the recording header holds no scenario");
    sc = Scenario::fromJson(h.at("scenario"), path.toStdString() + ": header.scenario");
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    report(QString::fromStdString(e.what()), true);
    return false;
  }
  recordingOpened_ = QFileInfo(path).absoluteFilePath();
  source_->setSource(SourceSelector::Source::Replay);
  source_->setReplayFile(path);
  addRecent(path);
  if (!maybeSave()) {
    report(tr("%1: the scenario being edited is kept; the replay runs the recording's own scenario (%2)")
               .arg(QFileInfo(path).fileName(), QString::fromStdString(sc.name)),
           false);
    return true;
  }
  setScenario(sc);
  currentFile_.clear();
  updateTitle();
  report(tr("Recording %1 opened: its scenario %2 (%n plan segments) is in the plan editor", nullptr,
            static_cast<int>(sc.plan.segments.size()))
             .arg(QFileInfo(path).fileName(), QString::fromStdString(sc.name)),
         false);
  return true;
}

bool MainWindow::openFile(const QString& path, QString* error) {
  if (path.endsWith(QLatin1String(".scr"), Qt::CaseInsensitive)) return openRecording(path, error);
  try {
    // The core's reader: its errors name the file, line and column.
    const nlohmann::json j = jsonu::readFile(path.toStdString());
    if (isPlanJson(j)) {
      planEditor_->setPlan(Plan::load(path.toStdString()));
      report(tr("Plan loaded from %1").arg(path), false);
    } else {
      setScenario(Scenario::load(path.toStdString()));
      currentFile_ = path;
      report(tr("Scenario loaded from %1").arg(path), false);
    }
    addRecent(path);
    QSettings().setValue("files/lastDir", QFileInfo(path).absolutePath());
    updateTitle();
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    report(QString::fromStdString(e.what()), true);
    return false;
  }
}

bool MainWindow::saveScenario(const QString& path, QString* error) {
  QString err;
  bool ok = false;
  try {
    const Scenario sc = scenario();
    sc.validate();
    ok = saveFileAtomic(path, QByteArray::fromStdString(sc.toJson().dump(2) + "\n"), &err);
  } catch (const std::exception& e) {
    err = QString::fromStdString(e.what());
  }
  if (!ok) {
    if (error) *error = err;
    report(err, true);
    return false;
  }
  currentFile_ = path;
  modified_ = false;
  addRecent(path);
  updateTitle();
  report(tr("Saved %1").arg(path), false);
  return true;
}

bool MainWindow::savePlan(const QString& path, QString* error) {
  QString err;
  bool ok = false;
  try {
    planEditor_->plan().validate();
    ok = saveFileAtomic(path, QByteArray::fromStdString(planEditor_->plan().toJson().dump(2) + "\n"), &err);
  } catch (const std::exception& e) {
    err = QString::fromStdString(e.what());
  }
  if (!ok) {
    if (error) *error = err;
    report(err, true);
  }
  return ok;
}

void MainWindow::refreshSky() {
  skyDirty_ = false;
  skyPanel_->showScenario(scenario());
}

void MainWindow::markSkyDirty() {
  skyDirty_ = true;
  if (tabs_->currentWidget() == skyPanel_)
    QTimer::singleShot(300, this, [this] {
      if (skyDirty_) refreshSky();
    });
}

void MainWindow::scenarioEdited() {
  markSkyDirty();
  modified_ = true;
  updateTitle();
  if (mc_) mc_->setScenario(bestScenario());
  if (planEditor_->model()->isValid()) {
    try {
      obs_->request(runnableScenario());
    } catch (const std::exception& e) {
      obsPanel_->setFailed(QString::fromStdString(e.what()));
    }
  } else
    obsPanel_->setFailed(tr("the plan is invalid: %1").arg(planEditor_->model()->validationError()));
}

void MainWindow::updateTitle() {
  const QString name =
      currentFile_.isEmpty() ? QString::fromStdString(form_->scenario().name) : QFileInfo(currentFile_).fileName();
  setWindowTitle(QStringLiteral("%1%2 — StarCal").arg(name, modified_ ? QStringLiteral(" *") : QString()));
  if (!modified_) obsPanel_->setSavedFile(currentFile_);  // just saved or loaded: what-if's "saved version"
}

void MainWindow::addRecent(const QString& path) {
  QSettings s;
  QStringList r = s.value("files/recent").toStringList();
  const QString abs = QFileInfo(path).absoluteFilePath();
  r.removeAll(abs);
  r.prepend(abs);
  while (r.size() > 8) r.removeLast();
  s.setValue("files/recent", r);
  updateRecentMenu();
}

void MainWindow::updateRecentMenu() {
  recentMenu_->clear();
  const QStringList r = QSettings().value("files/recent").toStringList();
  for (const QString& p : r)
    recentMenu_->addAction(QFileInfo(p).fileName(), this, [this, p] { openFile(p); })->setToolTip(p);
  recentMenu_->setEnabled(!r.isEmpty());
}

void MainWindow::report(const QString& message, bool error) {
  statusBar()->showMessage(message, error ? 15000 : 5000);
  if (error && quiet_)
    qWarning("starcal: %s", qPrintable(message));
  else if (error && isVisible())
    QMessageBox::warning(this, tr("StarCal"), message);
}

void MainWindow::showEvent(QShowEvent* e) {
  QMainWindow::showEvent(e);
  if (shownOnce_) return;
  shownOnce_ = true;
  const int h = screen() ? std::min(height(), screen()->availableGeometry().height()) : height();
  if (h < 900 && !planDock_->isHidden() && !planDock_->isFloating()) {
    resizeDocks({planDock_}, {planDock_->minimumSizeHint().height()}, Qt::Vertical);
    // The layout set the window's minimum from the docks' sizes at show (784 px at 1366x740,
    // more than the screen): take the layout's minimum now that the Plan dock is small.
    QTimer::singleShot(0, this, [this] { setMinimumSize(layout()->minimumSize()); });
  }
}

void MainWindow::startRun() {
  if (busy()) return;
  SessionRequest req;
  QString err;
  if (!sessionRequest(&req, &err)) {
    if (err.isEmpty()) return;  // a device-log import runs first; the start follows it
    if (source_->source() == SourceSelector::Source::Live) linkPanel_->showError(err);
    report(tr("Cannot start: %1").arg(err), true);
    return;
  }
  healthPanel_->clear();
  procedurePanel_->clear();
  session_->start(req);  // started() resets the plots for the session's scenario
}

void MainWindow::resetPlots(const Scenario& sc) {
  const std::vector<SegmentSpan> spans = Trajectory(sc.plan).spans();
  const double dur = spans.empty() ? 1.0 : spans.back().end;
  for (TimePlot* p : timePlots_) {
    p->clear();
    p->setSpans(spans);
    p->setTimeRange(0, dur);
  }
  innov_->clear();
  innov_->setSpans(spans);
  innov_->setGate(sc.filter.gateChi2);
  innov_->setTimeRange(0, dur);
  starField_->clear();
  starField_->setField(sc.star.fieldX, sc.star.fieldY);
  final_->clear();
  banner_->clear(true);
}

void MainWindow::togglePause() {
  if (session_->state() == SessionController::State::Running)
    session_->pause();
  else if (session_->state() == SessionController::State::Paused)
    session_->resume();
}

void MainWindow::stopRun() { session_->stop(); }

void MainWindow::applyPlotView() {
  const auto m = static_cast<TimePlot::Mode>(viewBox_->currentData().toInt());
  if (estimateAct_ && estimateAct_->isChecked() != (m == TimePlot::Mode::EstimateTruth)) {
    const QSignalBlocker block(estimateAct_);
    estimateAct_->setChecked(m == TimePlot::Mode::EstimateTruth);
  }
  // The time axes are linked: the alpha plot, set last, decides the converged view's time range.
  for (TimePlot* p : timePlots_) {
    p->setMode(m);
    p->setConvergedView(convergedBox_->isChecked());
  }
}

void MainWindow::onBatch(const RunBatchPtr& b) {
  for (TimePlot* p : timePlots_) p->appendRows(b->rows);
  innov_->appendInnovations(b->innovations);
  starField_->appendInnovations(b->innovations);
  if (!b->rows.empty()) final_->setRow(b->rows.back());
}

void MainWindow::showResult(const RunResult& r) {
  for (TimePlot* p : timePlots_)
    if (p->pointCount() != static_cast<int>(r.history.size())) p->setRows(r.history);
  final_->setResult(r);
  // Data without truth have one view: the estimate with its band.
  const bool truth = timePlots_.isEmpty() || timePlots_.first()->hasTruth();
  viewBox_->setEnabled(truth);
  viewBox_->setToolTip(truth ? QString() : tr("The data have no truth: the estimate is drawn with its ±3σ band"));
  if (convergedBox_->isChecked()) applyPlotView();
}

void MainWindow::onFinished(const SessionEndPtr& e) {
  const RunResultPtr& r = e->result;
  lastRun_ = r;  // a simulation, a replay or a live session: what the exports write
  showResult(*r);
  // The verdict as the CLI gives it: the worker judged the session (core/judge.h).
  const bool sim = e->mode == SessionRequest::Mode::Simulation;
  const bool replay = e->mode == SessionRequest::Mode::Replay;
  const RunOutcome::Source source = sim      ? RunOutcome::Source::Simulation
                                    : replay ? RunOutcome::Source::Replay
                                             : RunOutcome::Source::Live;
  outcome_ = e->judgement ? runOutcome(source, *e->judgement, e->budget) : runOutcome(*r, source);
  if (e->nextBest) outcome_.nextStep = nextStepText(*e->nextBest);
  if (replay) {
    outcome_.sourceFile = QFileInfo(source_->replayFile()).absoluteFilePath();
    QFile f(outcome_.sourceFile);
    QCryptographicHash sha(QCryptographicHash::Sha256);
    if (f.open(QIODevice::ReadOnly) && sha.addData(&f))
      outcome_.sourceSha256 = QString::fromLatin1(sha.result().toHex());
    outcome_.importedFrom = importedLogs_;
  } else if (!sim) {
    outcome_.linkUrl = linkPanel_->url();
  }
  if (!sim && outcome_.endReason.isEmpty()) outcome_.endReason = e->reason;
  banner_->setOutcome(*r, outcome_);
  const QString verdict = verdictStatusText(outcome_.verdict.status);
  QString what;
  if (sim)
    what = r->cancelled ? tr("Run stopped at t = %1 s: %2").arg(r->endTime, 0, 'f', 0).arg(verdict)
                        : tr("Run finished: %1 s, %2 stars used, %3 rejected: %4")
                              .arg(r->endTime, 0, 'f', 0)
                              .arg(r->counters.starsUsed)
                              .arg(r->counters.starsRejected)
                              .arg(verdict);
  else
    what = (e->sessionStopped ? tr("Session stopped: %1") : tr("Session ended: %1")).arg(e->reason) +
           QStringLiteral(": ") + verdict;
  report(what, e->sessionStopped);  // the banner shows a FAIL; no message box
  emit runFinished();
}

void MainWindow::onRunState() {
  const auto s = session_->state();
  const bool running = busy();  // a session, or the device-log import that precedes one
  runPanel_->setRunning(running, s == SessionController::State::Paused);
  // The plan dock folds away during a run so that the plots keep their height (1366x740: the
  // dock took half of it); it comes back when the run ends.
  if (running && planDock_->isVisible() && !planDock_->isFloating()) {
    planDock_->hide();
    planDockFolded_ = true;
  } else if (!running && planDockFolded_) {
    // Back after the run when the window has room for it and the plots; on a laptop screen the
    // plots (the result) keep the room and View > Plan brings the dock back.
    planDockFolded_ = false;
    if (height() >= 900) planDock_->show();
  }
  startAct_->setEnabled(!running);
  pauseAct_->setEnabled(running);
  stopAct_->setEnabled(running);
  statusRun_->setText(importing_                              ? tr("Importing")
                      : s == SessionController::State::Idle   ? tr("Idle")
                      : s == SessionController::State::Paused ? tr("Paused")
                                                              : tr("Running"));
  updateLiveControls();
}

NoiseDialog* MainWindow::showNoiseDialog() {
  auto* d = new NoiseDialog([this] { return scenario(); },
                            [this](const Scenario& fitted) {
                              planEditor_->model()->undoStack()->push(new UseNoiseCommand(
                                  form_, fitted.imu, [this] { scenarioEdited(); }, tr("Use IMU noise figures")));
                            },
                            this);
  d->setAttribute(Qt::WA_DeleteOnClose);
  d->show();
  return d;
}

MonteCarloWindow* MainWindow::monteCarloWindow() {
  if (!mc_) {
    mc_ = new MonteCarloWindow(this);
    mc_->setScenario(bestScenario());
  }
  return mc_;
}

void MainWindow::showMonteCarlo() {
  MonteCarloWindow* w = monteCarloWindow();
  w->show();
  w->raise();
  w->activateWindow();
}

QList<QCustomPlot*> MainWindow::allPlots() const {
  QList<QCustomPlot*> out;
  for (TimePlot* p : timePlots_) out << p->plot();
  out << innov_->plot() << starField_->plot() << obsPanel_->plot()->plot();
  if (planEditor_) out << planEditor_->timeline()->plot();
  return out;
}

void MainWindow::attachPlotMenu(QCustomPlot* plot) {
  plot->setContextMenuPolicy(Qt::CustomContextMenu);
  connect(plot, &QWidget::customContextMenuRequested, this, [this, plot](const QPoint& pos) {
    QMenu menu(plot);
    menu.addAction(tr("Export plot…"), this, [this, plot] { exportPlotInteractive(plot); });
    menu.addAction(tr("Fit data"), plot, [plot] {
      plot->rescaleAxes(true);
      plot->replot(QCustomPlot::rpQueuedReplot);
    });
    menu.exec(plot->mapToGlobal(pos));
  });
}

void MainWindow::exportPlotInteractive(QCustomPlot* plot) {
  const QString p = QFileDialog::getSaveFileName(this, tr("Export plot"), plot->objectName() + QStringLiteral(".png"),
                                                 tr("PNG image (*.png);;PDF document (*.pdf);;SVG drawing (*.svg)"));
  QString err;
  if (!p.isEmpty() && !exportPlot(plot, p, 0, 0, &err)) report(err, true);
}

bool MainWindow::exportTimeseries(const QString& path, QString* error) {
  const RunResultPtr r = lastRun_ ? lastRun_ : session_->lastResult();
  if (!r) {
    if (error) *error = tr("no run to export yet");
    return false;
  }
  return writeTimeseriesCsv(path, *r, error);
}

bool MainWindow::exportReport(const QString& path, QString* error) {
  ReportInput in;
  in.scenario = scenario();
  const RunResultPtr r = lastRun_ ? lastRun_ : session_->lastResult();
  RunOutcome outcome;
  if (r) {
    in.run = r.get();
    in.scenario = r->scenario;
    outcome = r == lastRun_ ? outcome_ : runOutcome(*r, RunOutcome::Source::Simulation);
    in.outcome = &outcome;
  }
  // The operator: Settings "report/operator", else the login name.
  in.operatorName = QSettings().value(QStringLiteral("report/operator")).toString();
  if (in.operatorName.isEmpty()) in.operatorName = QString::fromLocal8Bit(qgetenv("USER"));
  // The observability analysis of the scenario the certificate is about (the run's), never of
  // another one: the last one when it is of that scenario, else computed here and now (it is not
  // left out because the background analysis has not finished; issue 22, item 5). Figure 7 is
  // drawn from the same analysis.
  ObservabilityPtr o = obs_->lastFor(in.scenario);
  if (!o) {
    QApplication::setOverrideCursor(Qt::WaitCursor);
    try {
      o = ObservabilityController::analyzeNow(in.scenario);
    } catch (const std::exception& e) {
      in.observabilityError = QString::fromStdString(e.what());
    }
    QApplication::restoreOverrideCursor();
  }
  in.observability = o.get();
  for (TimePlot* p : timePlots_) in.plots << p->plot();
  in.plots << innov_->plot();
  ObservabilityPlot figure;
  if (o) {
    figure.resize(obsPanel_->plot()->size().expandedTo(QSize(760, 420)));
    figure.setGroup(obsPanel_->plot()->group());
    std::vector<SegmentSpan> spans;
    try {
      spans = Trajectory(in.scenario.plan).spans();
    } catch (const std::exception&) {
    }
    figure.setReport(*o, spans);
    in.plots << figure.plot();
  }
  return writeReportPdf(path, in, error);
}

QStringList MainWindow::exportAllPlots(const QString& dir, QString* error) {
  QStringList out;
  for (QCustomPlot* p : allPlots()) {
    for (const char* ext : {"png", "pdf", "svg"}) {
      const QString f = QDir(dir).filePath(p->objectName() + QLatin1Char('.') + QLatin1String(ext));
      const int w = p->width() > 50 ? p->width() : 900, h = p->height() > 50 ? p->height() : 500;
      if (exportPlot(p, f, w, h, error))
        out << f;
      else
        return out;
    }
  }
  return out;
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e) {
  for (const QUrl& u : e->mimeData()->urls())
    if (u.isLocalFile() && u.toLocalFile().endsWith(QLatin1String(".json"), Qt::CaseInsensitive)) {
      e->acceptProposedAction();
      return;
    }
}

void MainWindow::dropEvent(QDropEvent* e) {
  QStringList files;
  for (const QUrl& u : e->mimeData()->urls())
    if (u.isLocalFile() && u.toLocalFile().endsWith(QLatin1String(".json"), Qt::CaseInsensitive))
      files << u.toLocalFile();
  if (files.isEmpty()) return;
  e->acceptProposedAction();
  // Dropped files replace the scenario or its plan: unsaved edits are asked about first. A
  // scenario and a plan dropped together load in that order, so the plan is the one kept.
  if (!maybeSave()) return;
  std::stable_partition(files.begin(), files.end(), [](const QString& f) {
    try {
      return !isPlanJson(jsonu::readFile(f.toStdString()));
    } catch (const std::exception&) {
      return true;  // openFile reports it
    }
  });
  for (const QString& f : files) openFile(f);
}

void followLanguageChanges(MainWindow* w, bool deleteWhenReplaced, const std::function<void(MainWindow*)>& newWindow) {
  QObject::connect(w, &MainWindow::languageChangeRequested, w, [w, deleteWhenReplaced, newWindow](const QString& code) {
    // Queued: the old window's menu action is still being delivered.
    QTimer::singleShot(0, qApp, [w, deleteWhenReplaced, newWindow, code] {
      const MainWindow::Handover h = w->handover();
      w->saveSettings();
      installLanguage(code);
      auto* next = new MainWindow;
      next->setAttribute(Qt::WA_DeleteOnClose);
      next->takeOver(h);
      followLanguageChanges(next, true, newWindow);
      next->show();
      w->hide();
      if (deleteWhenReplaced) w->deleteLater();
      if (newWindow) newWindow(next);
    });
  });
}

}  // namespace starcal::gui
