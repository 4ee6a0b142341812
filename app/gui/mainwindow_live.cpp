// SPDX-License-Identifier: GPL-3.0-or-later
// MainWindow, live calibration part (issue #5): the source selector in the run panel, the
// Link, Procedure and Link-health docks, and the LiveController that runs replays and live
// sessions. The rest of the window (plots, final table, progress) is shared with simulations:
// the controller sends the same RunBatch and RunResult.
#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QStatusBar>
#include <QLabel>
#include <QScrollArea>

#include "livecontroller.h"
#include "livepanels.h"
#include "mainwindow.h"
#include "panels.h"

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
}  // namespace

bool MainWindow::busy() const {
  return run_->state() != RunController::State::Idle || live_->state() != LiveController::State::Idle;
}

void MainWindow::buildLiveDocks() {
  live_ = new LiveController(this);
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
    if (s == SourceSelector::Source::Live) linkDock->raise();
    else if (s == SourceSelector::Source::Replay) procDock->raise();
    else scenarioDock_->raise();
    updateLiveControls();
  });
  connect(runPanel_, &RunPanel::speedChanged, live_, &LiveController::setSpeed);
  live_->setSpeed(runPanel_->speed());

  connect(live_, &LiveController::started, this, [this, procDock](std::shared_ptr<const Scenario> sc, const QString& where) {
    resetPlots(*sc);
    procDock->raise();
    report(live_->isReplay() ? tr("Replaying %1 (scenario %2)").arg(where, QString::fromStdString(sc->name))
                             : tr("Listening on %1").arg(where),
           false);
  });
  connect(live_, &LiveController::batchReady, this, &MainWindow::onBatch);
  connect(live_, &LiveController::snapshotReady, this, [this](LiveSnapshotPtr s) {
    healthPanel_->setSnapshot(s);
    procedurePanel_->setSnapshot(s);
  });
  connect(live_, &LiveController::progress, this, [this](double f, double t, double left) {
    runPanel_->setProgress(f, t, live_->planDuration(), left);
  });
  connect(live_, &LiveController::stateChanged, this, &MainWindow::onRunState);
  connect(live_, &LiveController::failed, this, [this](const QString& m) {
    if (source_->source() == SourceSelector::Source::Live) linkPanel_->showError(m);
    report(tr("Cannot start: %1").arg(m), true);
  });
  connect(live_, &LiveController::finished, this, [this](LiveEndPtr e) {
    if (const LiveSnapshotPtr s = live_->lastSnapshot()) {
      auto last = std::make_shared<LiveSnapshot>(*s);
      last->messages.clear();  // already shown
      healthPanel_->setSnapshot(last, true);
      procedurePanel_->setSnapshot(last, true);
    }
    onFinished(e->result);
    report(e->sessionStopped ? tr("Session stopped: %1").arg(e->reason) : tr("Session ended: %1").arg(e->reason), e->sessionStopped);
  });
}

void MainWindow::startLive() {
  LiveRequest req;
  if (source_->source() == SourceSelector::Source::Replay) {
    req.mode = LiveRequest::Mode::Replay;
    req.replayPath = source_->replayFile();  // at the run panel's speed (LiveController::setSpeed)
  } else {
    const QString err = linkPanel_->validationError();
    if (!err.isEmpty()) {
      linkPanel_->showError(err);
      report(tr("Cannot start: %1").arg(err), true);
      return;
    }
    req.mode = LiveRequest::Mode::Live;
    req.url = linkPanel_->url();
    req.recordPath = linkPanel_->recordPath();
    req.idleTimeout = linkPanel_->idleTimeout();
    try {
      req.scenario = runnableScenario();
    } catch (const std::exception& e) {
      report(tr("Cannot start: %1").arg(QString::fromStdString(e.what())), true);
      return;
    }
    // No seed: the receiver takes star references from the sky and aligns from the data.
  }
  healthPanel_->clear();
  procedurePanel_->clear();
  live_->start(req);
}

void MainWindow::updateLiveControls() {
  if (!live_ || !source_) return;
  const bool liveLink = live_->state() != LiveController::State::Idle ? !live_->isReplay()
                                                                      : source_->source() == SourceSelector::Source::Live;
  const QString why = tr("A live device does not wait: pause is not available for a live link (Stop ends the session)");
  runPanel_->setPauseAvailable(!liveLink, why);
  if (pauseAct_) {
    if (liveLink) pauseAct_->setEnabled(false);
    pauseAct_->setToolTip(liveLink ? why : QString());
  }
  runPanel_->speedBox()->setEnabled(!liveLink);
  runPanel_->speedBox()->setToolTip(liveLink ? tr("A live session runs at the device's pace") : QString());
  source_->setEnabled(!busy());
  linkPanel_->setEnabled(live_->state() == LiveController::State::Idle);
}

}  // namespace starcal::gui
