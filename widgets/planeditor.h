// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file planeditor.h
/// Plan editor: the segment table (PlanModel) with add, duplicate, remove, reorder and
/// undo/redo, the initial attitude, the validation message, and the plan timeline.
#include <QWidget>

#include "plan.h"

class QTableView;
class QLabel;
class QDoubleSpinBox;
class QToolBar;
class QAction;
class QSplitter;

namespace starcal::gui {

class PlanModel;
class PlanTimeline;

class PlanEditor : public QWidget {
  Q_OBJECT
 public:
  explicit PlanEditor(QWidget* parent = nullptr);
  PlanModel* model() const { return model_; }
  QTableView* view() const { return view_; }
  PlanTimeline* timeline() const { return timeline_; }
  QAction* undoAction() const { return undoAct_; }
  QAction* redoAction() const { return redoAct_; }
  /// Loads a plan (clears the undo history).
  void setPlan(const Plan& p);
  const Plan& plan() const;
  int currentRow() const;
  /// The worst plan check of the observability analysis ("error", "warning", "info" or "" for
  /// none), repeated in the status line; a valid plan with an error check is not shown green.
  void setWorstCheck(const QString& severity, const QString& text);

 signals:
  /// After every change (valid or not); check model()->isValid().
  void planEdited();

 private:
  void resizeEvent(QResizeEvent* e) override;
  void refresh();
  void addSegment(int type);
  PlanModel* model_;
  QTableView* view_;
  PlanTimeline* timeline_;
  QLabel* status_;
  QSplitter* split_;
  QDoubleSpinBox* init_[3];
  QAction *undoAct_, *redoAct_;
  bool syncing_ = false;
  QString worstSeverity_, worstText_;
  void showStatus();
};

}  // namespace starcal::gui
