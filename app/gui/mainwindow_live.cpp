// SPDX-License-Identifier: GPL-3.0-or-later
// MainWindow, the sources part: the source selector in the run panel, the Link, Procedure and
// Link-health docks, and the wiring of the one SessionController that runs every source
// (simulation, replay, live link). The rest of the window (plots, final table, progress) does not
// care which source runs: the controller sends the same RunBatch and SessionEnd for all.
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QCryptographicHash>
#include <QDir>
#include <QDockWidget>
#include <QFileInfo>
#include <QLabel>
#include <QScrollArea>
#include <QStatusBar>
#include <QThread>

#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "error.h"
#include "json_util.h"
#include "livepanels.h"
#include "logs/log_reader.h"
#include "mainwindow.h"
#include "panels.h"
#include "sessioncontroller.h"

namespace starcal::gui {

namespace {
/// The panel in a scroll area: tabbed docks take the largest minimum height of their tabs,
/// and these panels must not make the window taller than the screen.
QScrollArea* scrolled(QWidget* panel, QWidget* parent) {
  auto* a = new QScrollArea(parent);
  a->setWidget(panel);
  a->setWidgetResizable(true);
  a->setFrameShape(QFrame::NoFrame);
  a->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  return a;
}
/// The import's options: the three files, the IMU log's format and the axis maps (a bad map
/// throws, named "IMU axes" or "Star axes").
live::ImportOptions importOptions(const SourceSelector::DeviceLogs& d) {
  live::ImportOptions o;
  o.imuFile = d.imu.toStdString();
  o.starFile = d.stars.toStdString();
  o.syncFile = d.sync.toStdString();
  o.imu.format = d.imuFormat.toStdString();
  if (!d.imuAxes.isEmpty()) o.imu.axes = live::parseAxisMap(d.imuAxes.toStdString(), "IMU axes");
  if (!d.starAxes.isEmpty()) o.stars.axes = live::parseAxisMap(d.starAxes.toStdString(), "Star axes");
  return o;
}

/// The recording the logs are imported into, named by a SHA-256 of everything that goes into it
/// (the three files' bytes, the layout and axis options, the receiver's scenario sc and this
/// program's version): the same logs started again replay the recording made the first time, so
/// a repeated Start neither waits for the import nor writes another copy. A sidecar
/// "<recording>.json", written after the recording is complete, holds the import's counts and
/// marks it usable.
QString importedRecordingPath(const SourceSelector::DeviceLogs& d, const Scenario& sc) {
  QCryptographicHash h(QCryptographicHash::Sha256);
  for (const QString& f : {d.imu, d.stars, d.sync}) {
    h.addData(f.isEmpty() ? QByteArray("-") : QByteArray("+"));
    if (f.isEmpty()) continue;
    QFile file(f);
    if (!file.open(QIODevice::ReadOnly) || !h.addData(&file)) throw InputError(f.toStdString() + ": cannot be read");
    h.addData(QByteArray::number(file.size()));
  }
  for (const QString& t : {d.imuFormat, d.imuAxes, d.starAxes, QCoreApplication::applicationVersion()})
    h.addData((t + QChar(0)).toUtf8());
  h.addData(QByteArray::fromStdString(sc.toJson().dump()));
  return QFileInfo(LinkSettingsPanel::defaultRecordPath()).absolutePath() +
         QStringLiteral("/import-%1-%2.scr")
             .arg(QFileInfo(d.imu).completeBaseName(), QString::fromLatin1(h.result().toHex().left(16)));
}

/// The counts of a finished import from its sidecar; none when the recording or the sidecar is
/// missing or the sidecar is damaged (then the logs are imported again).
std::optional<live::ImportSummary> finishedImport(const QString& out, const QString& sidecar) {
  if (!QFileInfo::exists(out) || !QFileInfo::exists(sidecar)) return std::nullopt;
  try {
    const nlohmann::json j = jsonu::readFile(sidecar.toStdString());
    live::ImportSummary r;
    r.imuSamples = j.at("imu_samples").get<std::uint64_t>();
    r.starFrames = j.at("star_frames").get<std::uint64_t>();
    r.attitudes = j.at("attitudes").get<std::uint64_t>();
    return r;
  } catch (const std::exception&) {
    return std::nullopt;  // a damaged sidecar: import again
  }
}

/// The import itself (on the import worker's thread): the recording out, then its sidecar; ""
/// or why it failed (neither file is left then).
QString importToRecording(const live::ImportOptions& o, const Scenario& sc, const QString& out, const QString& sidecar,
                          const SourceSelector::DeviceLogs& d) {
  try {
    const live::ImportSummary r = live::importLogsToRecording(o, sc, out.toStdString());
    const nlohmann::json j = {{"imu_samples", r.imuSamples},       {"star_frames", r.starFrames},
                              {"attitudes", r.attitudes},          {"imu_log", d.imu.toStdString()},
                              {"star_log", d.stars.toStdString()}, {"sync_log", d.sync.toStdString()}};
    jsonu::writeFileAtomic(sidecar.toStdString(), j.dump(2) + "\n");
    return QString();
  } catch (const std::exception& e) {
    QFile::remove(out);
    QFile::remove(sidecar);
    return QString::fromStdString(e.what());
  }
}

}  // namespace

bool MainWindow::busy() const { return importing_ || session_->state() != SessionController::State::Idle; }

ImportWorker* MainWindow::importWorker() {
  if (importWorker_) return importWorker_;
  // The worker-object pattern, as every long job of the workbench: the import runs on its own
  // thread, started once, and says when it is done by a queued signal.
  importWorker_ = new ImportWorker;
  importWorker_->moveToThread(&importThread_);
  connect(&importThread_, &QThread::finished, importWorker_, &QObject::deleteLater);
  connect(importWorker_, &ImportWorker::finished, this, [this](const QString& failure) {
    importing_ = false;
    onRunState();
    if (!failure.isEmpty()) {
      const QString why = tr("Device log: %1").arg(failure);
      report(tr("Cannot start: %1").arg(why), true);
      emit startRefused(why);
      return;
    }
    justImported_ = true;
    startRun();
    justImported_ = false;
  });
  importThread_.setObjectName(QStringLiteral("import"));
  importThread_.start();
  return importWorker_;
}

void MainWindow::buildLiveDocks() {
  source_ = new SourceSelector(this);
  runPanel_->setSourceWidget(source_);

  linkPanel_ = new LinkSettingsPanel(this);
  auto* linkDock = new QDockWidget(tr("Link"), this);
  linkDock->setObjectName(QStringLiteral("dock-link"));
  linkDock->setWidget(scrolled(linkPanel_, linkDock));
  addDockWidget(Qt::LeftDockWidgetArea, linkDock);
  tabifyDockWidget(scenarioDock_, linkDock);
  scenarioDock_->raise();

  procedurePanel_ = new ProcedurePanel(this);
  auto* procDock = new QDockWidget(tr("Procedure"), this);
  procDock->setObjectName(QStringLiteral("dock-procedure"));
  procDock->setWidget(scrolled(procedurePanel_, procDock));
  healthPanel_ = new HealthPanel(this);
  auto* healthDock = new QDockWidget(tr("Link health"), this);
  healthDock->setObjectName(QStringLiteral("dock-health"));
  healthDock->setWidget(scrolled(healthPanel_, healthDock));
  // Tabbed with the scenario under the run panel: the plots keep their width, and during a
  // session (when the scenario and link cannot be edited) the procedure takes that place.
  addDockWidget(Qt::LeftDockWidgetArea, procDock);
  addDockWidget(Qt::LeftDockWidgetArea, healthDock);
  tabifyDockWidget(linkDock, procDock);
  tabifyDockWidget(procDock, healthDock);
  scenarioDock_->raise();
  liveDocks_ = {linkDock, procDock, healthDock};

  connect(source_, &SourceSelector::sourceChanged, this, [this, linkDock, procDock](SourceSelector::Source s) {
    if (s == SourceSelector::Source::Live)
      linkDock->raise();
    else if (s == SourceSelector::Source::Replay || s == SourceSelector::Source::DeviceLog)
      procDock->raise();
    else
      scenarioDock_->raise();
    updateLiveControls();
  });
  connect(session_, &SessionController::started, this,
          [this, procDock](std::shared_ptr<const Scenario> sc, const QString& where) {
            resetPlots(*sc);
            if (session_->mode() == SessionController::Mode::Simulation) return;
            procDock->raise();
            report(session_->isReplay() ? tr("Replaying %1 (scenario %2)").arg(where, QString::fromStdString(sc->name))
                                        : tr("Listening on %1").arg(where),
                   false);
          });
  connect(source_, &SourceSelector::recordingChosen, this, [this](const QString& p) { openRecording(p); });
  connect(session_, &SessionController::batchReady, this, &MainWindow::onBatch);
  connect(session_, &SessionController::snapshotReady, this, [this](LiveSnapshotPtr s) {
    if (!s->simulationOnly) healthPanel_->setSnapshot(s);  // a simulation has no link
    procedurePanel_->setSnapshot(s);
  });
  connect(session_, &SessionController::progress, this, [this](double f, double t, double left) {
    runPanel_->setProgress(f, t, session_->planDuration(), left);
    const auto show = [this, f, left] {
      if (session_->state() == SessionController::State::Running)
        statusRun_->setText(left >= 0 ? tr("Running: %1 %, %2 s left").arg(std::lround(100 * f)).arg(left, 0, 'f', 0)
                                      : tr("Running: %1 %").arg(std::lround(100 * f)));
    };
    if (f < 1.0)
      statusThrottle_.call(show);
    else
      statusThrottle_.now(show);
  });
  connect(session_, &SessionController::stateChanged, this, &MainWindow::onRunState);
  connect(session_, &SessionController::budgetStarted, this, [this] {
    statusRun_->setText(tr("Uncertainty budget…"));
    report(tr("The data ended: computing the uncertainty budget (twin runs of the plan and a Monte Carlo check)…"),
           false);
  });
  connect(session_, &SessionController::failed, this, [this](const QString& m) {
    // mode() is still the previous session's when the request was refused before it started.
    if (source_->source() == SourceSelector::Source::Live) linkPanel_->showError(m);
    report(tr("Cannot start: %1").arg(m), true);
  });
  connect(session_, &SessionController::finished, this, [this](SessionEndPtr e) {
    if (const LiveSnapshotPtr s = session_->lastSnapshot(); s && e->mode != SessionController::Mode::Simulation) {
      auto last = std::make_shared<LiveSnapshot>(*s);
      last->messages.clear();  // already shown
      healthPanel_->setSnapshot(last, true);
      procedurePanel_->setSnapshot(last, true);
    }
    onFinished(e);
  });
}

bool MainWindow::sessionRequest(SessionRequest* req, QString* error) {
  importedLogs_.clear();
  switch (source_->source()) {
    case SourceSelector::Source::DeviceLog: return deviceLogRequest(req, error);
    case SourceSelector::Source::Replay:
      // A recording typed in or set from outside: its scenario is offered once, as when opened.
      if (!source_->replayFile().isEmpty() && QFileInfo(source_->replayFile()).absoluteFilePath() != recordingOpened_ &&
          QFileInfo::exists(source_->replayFile()))
        openRecording(source_->replayFile());
      req->mode = SessionRequest::Mode::Replay;
      req->replayPath = source_->replayFile();  // at the run panel's speed (SessionController::setSpeed)
      return true;
    case SourceSelector::Source::Live:
      if (const QString err = linkPanel_->validationError(); !err.isEmpty()) {
        *error = err;
        return false;
      }
      req->mode = SessionRequest::Mode::Live;
      req->url = linkPanel_->url();
      req->recordPath = linkPanel_->recordPath();
      req->idleTimeout = linkPanel_->idleTimeout();
      // No seed: the receiver takes star references from the sky and aligns from the data.
      break;
    case SourceSelector::Source::Simulation:
      req->mode = SessionRequest::Mode::Simulation;
      req->seed = runPanel_->seed();
      break;
  }
  try {
    req->scenario = runnableScenario();
  } catch (const std::exception& e) {
    *error = QString::fromStdString(e.what());
    return false;
  }
  return true;
}

bool MainWindow::deviceLogRequest(SessionRequest* req, QString* error) {
  // The logs become a recording (as `starcal-cli import`), which then replays like any other:
  // one pipeline for every source. The receiver's scenario is the one in the window.
  const SourceSelector::DeviceLogs d = source_->deviceLogs();
  if (d.imu.isEmpty() || d.stars.isEmpty()) {
    *error = tr("Device log: choose the IMU log and the star log");
    return false;
  }
  try {
    const live::ImportOptions o = importOptions(d);
    const Scenario sc = runnableScenario();
    const QString out = importedRecordingPath(d, sc);
    const QString sidecar = out + QStringLiteral(".json");
    const std::optional<live::ImportSummary> m = finishedImport(out, sidecar);
    if (!m) {
      // The import runs on a worker thread (an hour of 100 Hz IMU rows takes seconds): the
      // window stays live and says so; when the recording and its sidecar are written, Start
      // runs again and finds them. A failure comes back as a refusal naming file:line:column.
      QDir().mkpath(QFileInfo(out).absolutePath());
      QFile::remove(sidecar);
      QFile::remove(out);  // an import that did not finish
      importing_ = true;
      ImportWorker* w = importWorker();
      QMetaObject::invokeMethod(
          w, [w, o, sc, out, sidecar, d] { emit w->finished(importToRecording(o, sc, out, sidecar, d)); },
          Qt::QueuedConnection);
      onRunState();
      report(tr("Importing the device logs %1 and %2…").arg(QFileInfo(d.imu).fileName(), QFileInfo(d.stars).fileName()),
             false);
      return false;  // with no error: the start follows the import
    }
    importedLogs_ = tr("IMU log %1, star log %2%3 (%4 IMU samples, %5 star frames, %6 attitude records)")
                        .arg(d.imu, d.stars, d.sync.isEmpty() ? QString() : tr(", clock pairs %1").arg(d.sync))
                        .arg(m->imuSamples)
                        .arg(m->starFrames)
                        .arg(m->attitudes);
    source_->setReplayFile(out);
    req->mode = SessionRequest::Mode::Replay;
    req->replayPath = out;
    report(justImported_ ? tr("Device logs imported: %1").arg(importedLogs_)
                         : tr("Device logs unchanged since their import: replaying %1 (%2)")
                               .arg(QFileInfo(out).fileName(), importedLogs_),
           false);
  } catch (const std::exception& e) {
    *error = tr("Device log: %1").arg(QString::fromStdString(e.what()));
    return false;
  }
  return true;
}

void MainWindow::updateLiveControls() {
  if (!session_ || !source_) return;
  const bool liveLink = busy() ? session_->isLive() : source_->source() == SourceSelector::Source::Live;
  const QString why = tr("A live device does not wait: pause is not available for a live link (Stop ends the session)");
  runPanel_->setPauseAvailable(!liveLink, why);
  if (pauseAct_) {
    if (liveLink) pauseAct_->setEnabled(false);
    pauseAct_->setToolTip(liveLink ? why : QString());
  }
  runPanel_->speedBox()->setEnabled(!liveLink);
  runPanel_->speedBox()->setToolTip(liveLink ? tr("A live session runs at the device's pace") : QString());
  source_->setEnabled(!busy());
  linkPanel_->setEnabled(!busy());
}

}  // namespace starcal::gui
