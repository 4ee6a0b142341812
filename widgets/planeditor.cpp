// SPDX-License-Identifier: GPL-3.0-or-later
#include "planeditor.h"

#include <QAction>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QResizeEvent>
#include <QSplitter>
#include <QTableView>
#include <QToolBar>
#include <QUndoStack>
#include <QVBoxLayout>

#include "planmodel.h"
#include "plantimeline.h"
#include "units.h"

namespace starcal::gui {

using units::kDeg;

PlanEditor::PlanEditor(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("plan-editor"));
  model_ = new PlanModel(this);
  auto* bar = new QToolBar(this);
  bar->setToolButtonStyle(Qt::ToolButtonTextOnly);
  bar->addAction(tr("+ Hold"), this, [this] { addSegment(0); })
      ->setToolTip(tr("Add a hold after the selected segment"));
  bar->addAction(tr("+ Rotate"), this, [this] { addSegment(1); })->setToolTip(tr("Add a rotation about a body axis"));
  bar->addAction(tr("+ Rotate to"), this, [this] { addSegment(2); })->setToolTip(tr("Add a slew to a target attitude"));
  bar->addAction(tr("+ Point at"), this, [this] { addSegment(3); })
      ->setToolTip(tr("Add a slew that puts the boresight on a catalogue star (needs the site, epoch and catalogue)"));
  bar->addSeparator();
  QAction* dup = bar->addAction(tr("Duplicate"), this, [this] { model_->duplicateSegment(currentRow()); });
  dup->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_D));
  dup->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  QAction* rem = bar->addAction(tr("Remove"), this, [this] { model_->removeSegment(currentRow()); });
  rem->setShortcut(QKeySequence::Delete);
  rem->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  bar->addAction(tr("Up"), this,
                 [this] {
                   const int r = currentRow();
                   model_->moveSegment(r, -1);
                   if (r > 0) view_->selectRow(r - 1);
                 })
      ->setToolTip(tr("Move the selected segment up"));
  bar->addAction(tr("Down"), this,
                 [this] {
                   const int r = currentRow();
                   model_->moveSegment(r, +1);
                   if (r + 1 < model_->rowCount()) view_->selectRow(r + 1);
                 })
      ->setToolTip(tr("Move the selected segment down"));
  bar->addSeparator();
  undoAct_ = model_->undoStack()->createUndoAction(this, tr("Undo"));
  redoAct_ = model_->undoStack()->createRedoAction(this, tr("Redo"));
  undoAct_->setShortcut(QKeySequence::Undo);
  redoAct_->setShortcut(QKeySequence::Redo);
  bar->addAction(undoAct_);
  bar->addAction(redoAct_);
  addActions({dup, rem});

  auto* initRow = new QHBoxLayout;
  initRow->addWidget(new QLabel(tr("Initial attitude:"), this));
  const QString names[3] = {tr("pitch"), tr("roll"), tr("yaw")};
  for (int k = 0; k < 3; ++k) {
    init_[k] = new QDoubleSpinBox(this);
    init_[k]->setRange(k == 0 ? -90 : -180, k == 0 ? 90 : 180);
    init_[k]->setDecimals(3);
    init_[k]->setSuffix(QStringLiteral(" °"));
    init_[k]->setKeyboardTracking(false);
    init_[k]->setToolTip(names[k]);
    initRow->addWidget(new QLabel(names[k], this));
    initRow->addWidget(init_[k]);
    connect(init_[k], &QDoubleSpinBox::valueChanged, this, [this] {
      if (syncing_) return;
      model_->setInitialAttitude(Euler{init_[0]->value() * kDeg, init_[1]->value() * kDeg, init_[2]->value() * kDeg});
    });
  }
  initRow->addStretch(1);

  view_ = new QTableView(this);
  view_->setModel(model_);
  view_->setItemDelegate(new PlanDelegate(view_));
  view_->setSelectionBehavior(QAbstractItemView::SelectRows);
  view_->setSelectionMode(QAbstractItemView::SingleSelection);
  view_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                         QAbstractItemView::AnyKeyPressed);
  view_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  view_->horizontalHeader()->setStretchLastSection(false);
  view_->horizontalHeader()->setSectionResizeMode(PlanModel::ColLabel, QHeaderView::Stretch);
  view_->verticalHeader()->setDefaultSectionSize(view_->fontMetrics().height() + 8);
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  status_->setObjectName(QStringLiteral("plan-status"));
  timeline_ = new PlanTimeline(this);
  timeline_->setMinimumHeight(140);

  auto* split = split_ = new QSplitter(Qt::Vertical, this);
  auto* top = new QWidget(split);
  auto* tl = new QVBoxLayout(top);
  tl->setContentsMargins(0, 0, 0, 0);
  tl->addLayout(initRow);
  tl->addWidget(view_, 1);
  tl->addWidget(status_);
  split->addWidget(top);
  split->addWidget(timeline_);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 2);
  auto* lay = new QVBoxLayout(this);
  lay->setContentsMargins(2, 2, 2, 2);
  lay->addWidget(bar);
  lay->addWidget(split, 1);

  connect(model_, &PlanModel::planChanged, this, [this] {
    refresh();
    emit planEdited();
  });
  connect(model_, &PlanModel::editRefused, this, [this](const QString& why) {
    status_->setText(tr("<span style='color:#b00000'>Refused: %1</span>").arg(why.toHtmlEscaped()));
  });
  connect(view_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
          [this](const QModelIndex& cur) { timeline_->highlightSegment(cur.row()); });
  refresh();
}

void PlanEditor::resizeEvent(QResizeEvent* e) {
  QWidget::resizeEvent(e);
  // Wide and short (a bottom dock): table and timeline side by side; otherwise stacked.
  const Qt::Orientation o = width() > 2.2 * height() ? Qt::Horizontal : Qt::Vertical;
  if (split_->orientation() != o) {
    split_->setOrientation(o);
    split_->setSizes(o == Qt::Horizontal ? QList<int>{width() * 3 / 5, width() * 2 / 5}
                                         : QList<int>{height() * 3 / 5, height() * 2 / 5});
  }
}

const Plan& PlanEditor::plan() const { return model_->plan(); }

void PlanEditor::setPlan(const Plan& p) { model_->setPlan(p); }

int PlanEditor::currentRow() const {
  const QModelIndex i = view_->currentIndex();
  return i.isValid() ? i.row() : model_->rowCount() - 1;
}

void PlanEditor::addSegment(int type) {
  Segment s;
  if (type == 0) {
    s.type = SegmentType::Hold;
    s.duration = 60.0;
  } else if (type == 1) {
    s.type = SegmentType::Rotate;
    s.axisName = "z";
    s.axis = Vec3::UnitZ();
    s.rate = 15.0 * kDeg;
    s.angle = 90.0 * kDeg;
  } else if (type == 2) {
    s.type = SegmentType::RotateTo;
    s.maxRate = 10.0 * kDeg;
    s.maxAccel = 5.0 * kDeg;
  } else {
    s.type = SegmentType::PointAt;
    s.maxRate = 10.0 * kDeg;
    s.maxAccel = 5.0 * kDeg;
    s.star = "HR7001";  // Vega; the plan status says when it is not up at the site and epoch
  }
  const int row = currentRow() + 1;
  model_->insertSegment(row, s);
  view_->selectRow(row);
}

void PlanEditor::refresh() {
  syncing_ = true;
  const Euler& e = model_->plan().initialAttitude;
  init_[0]->setValue(e.pitch / kDeg);
  init_[1]->setValue(e.roll / kDeg);
  init_[2]->setValue(e.yaw / kDeg);
  syncing_ = false;
  showStatus();
  timeline_->setPlan(model_->resolvedPlan());
}

void PlanEditor::setWorstCheck(const QString& severity, const QString& text) {
  worstSeverity_ = severity;
  worstText_ = text;
  showStatus();
}

void PlanEditor::showStatus() {
  if (!model_->isValid()) {
    status_->setText(
        tr("<span style='color:#b00000'>Invalid plan: %1</span>").arg(model_->validationError().toHtmlEscaped()));
    return;
  }
  // Green only when no error or warning check stands. With an error the plan runs but cannot
  // calibrate: it is not called valid next to the error.
  const bool error = worstSeverity_ == QLatin1String("error"), warning = worstSeverity_ == QLatin1String("warning");
  const QString valid =
      error ? tr("Plan: %n segment(s), %1 s.", nullptr, model_->rowCount()).arg(model_->duration(), 0, 'f', 1)
            : tr("Valid plan: %n segment(s), %1 s.", nullptr, model_->rowCount()).arg(model_->duration(), 0, 'f', 1);
  const char* colour = error ? "#b00000" : warning ? "#8a5a00" : "#006000";
  QString html = QStringLiteral("<span style='color:%1'>%2</span>").arg(QLatin1String(colour), valid.toHtmlEscaped());
  if ((error || warning) && !worstText_.isEmpty())
    html += QStringLiteral(" <span style='color:%1'>%2 %3</span>")
                .arg(QLatin1String(colour), error ? tr("Error:") : tr("Warning:"), worstText_.toHtmlEscaped());
  status_->setText(html);
}

}  // namespace starcal::gui
