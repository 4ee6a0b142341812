// SPDX-License-Identifier: GPL-3.0-or-later
// MainWindow, the teaching part (issue 28): the Lessons menu, the lesson bar above the tabs (the
// step's title and sentence, Previous / Next / End), and openLesson(), which loads a step's plan,
// lets the prediction run and shows the Observability tab's plot of the step's state group (item
// 5; the lessons themselves are in lessons.cpp); and the presentation mode (item 6).
#include <qcustomplot.h>
#include <QAction>
#include <QDockWidget>
#include <QFrame>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMenuBar>
#include <QTableView>
#include <QToolBar>
#include <QToolButton>
#include <QVBoxLayout>

#include "lessons.h"
#include "mainwindow.h"
#include "montecarlowindow.h"
#include "observabilityplot.h"
#include "panels.h"
#include "presentation.h"
#include "states.h"
#include "timeplot.h"

namespace starcal::gui {

QWidget* MainWindow::buildLessonBar(QWidget* parent) {
  auto* bar = new QFrame(parent);
  bar->setObjectName(QStringLiteral("lesson-bar"));
  bar->setFrameShape(QFrame::StyledPanel);
  // A pale background that reads as a note in light and dark themes alike (the text keeps the palette's).
  bar->setAutoFillBackground(true);
  QPalette pal = bar->palette();
  pal.setColor(QPalette::Window,
               pal.color(QPalette::Window).value() > 128 ? QColor(255, 248, 220) : QColor(60, 52, 30));
  bar->setPalette(pal);
  lessonTitle_ = new QLabel(bar);
  lessonTitle_->setObjectName(QStringLiteral("lesson-title"));
  QFont bold = lessonTitle_->font();
  bold.setBold(true);
  lessonTitle_->setFont(bold);
  lessonText_ = new QLabel(bar);
  lessonText_->setObjectName(QStringLiteral("lesson-text"));
  lessonText_->setWordWrap(true);
  lessonText_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  auto* text = new QVBoxLayout;
  text->setSpacing(2);
  text->addWidget(lessonTitle_);
  text->addWidget(lessonText_);
  auto* lay = new QHBoxLayout(bar);
  lay->setContentsMargins(8, 4, 8, 4);
  lay->addLayout(text, 1);
  lessonPrevAct_ = new QAction(tr("◀ &Previous step"), this);
  lessonPrevAct_->setShortcut(QKeySequence(Qt::ALT | Qt::Key_Left));
  connect(lessonPrevAct_, &QAction::triggered, this, [this] { openLesson(lesson_, lessonStep_ - 1); });
  lessonNextAct_ = new QAction(tr("&Next step ▶"), this);
  lessonNextAct_->setShortcut(QKeySequence(Qt::ALT | Qt::Key_Right));
  connect(lessonNextAct_, &QAction::triggered, this, [this] { openLesson(lesson_, lessonStep_ + 1); });
  lessonEndAct_ = new QAction(tr("&End lesson"), this);
  connect(lessonEndAct_, &QAction::triggered, this, &MainWindow::endLesson);
  for (QAction* a : {lessonPrevAct_, lessonNextAct_, lessonEndAct_}) {
    auto* b = new QToolButton(bar);
    b->setDefaultAction(a);
    b->setToolButtonStyle(Qt::ToolButtonTextOnly);
    lay->addWidget(b, 0, Qt::AlignVCenter);
  }
  lessonBar_ = bar;
  bar->hide();
  updateLessonActions();
  return bar;
}

void MainWindow::buildLessonsMenu() {
  QMenu* menu = menuBar()->addMenu(tr("&Lessons"));
  const std::vector<Lesson> all = lessons();
  for (std::size_t i = 0; i < all.size(); ++i) {
    QAction* a = menu->addAction(tr("&%1. %2").arg(i + 1).arg(all[i].title), this, [this, n = int(i) + 1] {
      if (maybeSave()) openLesson(n, 1);
    });
    a->setToolTip(tr("%n step(s)", nullptr, int(all[i].steps.size())));
  }
  menu->addSeparator();
  menu->addAction(lessonPrevAct_);
  menu->addAction(lessonNextAct_);
  menu->addAction(lessonEndAct_);
}

bool MainWindow::openLesson(int lesson, int step, QString* error) {
  const std::vector<Lesson> all = lessons();
  auto fail = [&](const QString& why) {
    if (error) *error = why;
    report(why, true);
    return false;
  };
  if (lesson < 1 || lesson > int(all.size()))
    return fail(tr("No lesson %1: the lessons are 1 to %2").arg(lesson).arg(all.size()));
  const Lesson& l = all[std::size_t(lesson - 1)];
  if (step < 1 || step > int(l.steps.size()))
    return fail(tr("Lesson %1 has no step %2: its steps are 1 to %3").arg(lesson).arg(step).arg(l.steps.size()));
  const LessonStep& s = l.steps[std::size_t(step - 1)];
  Scenario sc;
  try {
    sc = s.scenario();
  } catch (const std::exception& e) {
    return fail(tr("Lesson %1, step %2: %3").arg(lesson).arg(step).arg(QString::fromStdString(e.what())));
  }
  setScenario(sc);  // runs the prediction
  currentFile_.clear();
  updateTitle();
  lesson_ = lesson;
  lessonStep_ = step;
  lessonTitle_->setText(
      tr("Lesson %1: %2 · step %3 of %4: %5").arg(lesson).arg(l.title).arg(step).arg(l.steps.size()).arg(s.title));
  lessonText_->setText(s.text);
  lessonBar_->show();
  tabs_->setCurrentWidget(obsPanel_);
  obsPanel_->plot()->setGroup(s.group);
  updateLessonActions();
  return true;
}

void MainWindow::endLesson() {
  lesson_ = lessonStep_ = 0;
  lessonBar_->hide();
  updateLessonActions();
}

void MainWindow::updateLessonActions() {
  const int steps = lesson_ > 0 ? int(lessons()[std::size_t(lesson_ - 1)].steps.size()) : 0;
  lessonPrevAct_->setEnabled(lesson_ > 0 && lessonStep_ > 1);
  lessonNextAct_->setEnabled(lesson_ > 0 && lessonStep_ < steps);
  lessonEndAct_->setEnabled(lesson_ > 0);
}

void MainWindow::setPresentationMode(bool on) {
  if (on == presentation_) return;
  presentation_ = on;
  if (presentationAct_->isChecked() != on) presentationAct_->setChecked(on);
  setPresentationStyle(on);
  ObservabilityPlot* obsPlot = obsPanel_->plot();
  if (on) {
    normalLayout_ = saveState();
    for (QDockWidget* d : findChildren<QDockWidget*>(Qt::FindDirectChildrenOnly)) d->hide();
    for (QToolBar* t : findChildren<QToolBar*>(Qt::FindDirectChildrenOnly)) t->hide();
    QFont f = font();
    f.setPointSizeF(kPresentationFontPt);
    setFont(f);
    // One plot per state group: the degree plot leaves "All states" for alpha.
    normalObsGroup_ = obsPlot->group();
    if (normalObsGroup_ < 0) obsPlot->setGroup(kAlpha);
    // The Estimation tab: the plot of the Observability plot's group alone, over the whole tab
    // (five plots and the table at 20 pt leave no room for data).
    const int shown = obsPlot->group() / 3;
    for (int g = 0; g < timePlots_.size(); ++g) timePlots_[g]->setVisible(g == shown);
    final_->hide();
    // The grid (buildCentral: plot g at row g / 2, column g % 2) gives the shown plot's row and
    // column all the stretch.
    if (auto* grid = timePlots_[0]->parentWidget()->findChild<QGridLayout*>()) {
      for (int r = 0; r < grid->rowCount(); ++r) grid->setRowStretch(r, r == shown / 2 ? 1 : 0);
      for (int c = 0; c < grid->columnCount(); ++c) grid->setColumnStretch(c, c == shown % 2 ? 1 : 0);
    }
  } else {
    for (TimePlot* p : timePlots_) p->show();
    final_->show();
    if (auto* grid = timePlots_[0]->parentWidget()->findChild<QGridLayout*>()) {
      for (int r = 0; r < grid->rowCount(); ++r) grid->setRowStretch(r, 1);
      for (int c = 0; c < grid->columnCount(); ++c) grid->setColumnStretch(c, 1);
    }
    setFont(QFont());
    restoreState(normalLayout_);
    if (normalObsGroup_ < 0) obsPlot->setGroup(-1);
  }
  // Rows as tall as the font, the banner refitted to it.
  for (QTableView* t : findChildren<QTableView*>()) {
    QHeaderView* v = t->verticalHeader();
    if (on) {
      v->setProperty("normal-row-height", v->defaultSectionSize());
      v->setDefaultSectionSize(t->fontMetrics().height() + 6);
    } else if (v->property("normal-row-height").isValid()) {
      v->setDefaultSectionSize(v->property("normal-row-height").toInt());
      v->setProperty("normal-row-height", QVariant());
    }
  }
  if (busy())
    banner_->clear(true);
  else if (lastRun_)
    banner_->setOutcome(*lastRun_, outcome_);
  else
    banner_->clear();
  for (QCustomPlot* p : allPlots()) p->replot(QCustomPlot::rpQueuedReplot);
  if (mc_) mc_->histogram()->replot(QCustomPlot::rpQueuedReplot);
}

}  // namespace starcal::gui
