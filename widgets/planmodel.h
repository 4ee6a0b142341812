// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file planmodel.h
/// Table model of a maneuver plan: one row per segment (type, axis, rate, duration, angle,
/// until, label) plus the start, end and end attitude computed from the Trajectory's spans.
/// Every edit goes through a QUndoStack (snapshot commands: plans are small). Plan::validate()
/// runs after every change; its message and the segment it names are exposed for display.
#include <functional>
#include <vector>

#include <QAbstractTableModel>
#include <QStyledItemDelegate>

#include "plan.h"

class QUndoStack;

namespace starcal::gui {

class PlanModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  enum Column {
    ColType,
    ColAxis,
    ColRate,
    ColDuration,
    ColAngle,
    ColUntil,
    ColLabel,
    ColStart,
    ColEnd,
    ColAttitude,
    ColCount
  };

  explicit PlanModel(QObject* parent = nullptr);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation o, int role = Qt::DisplayRole) const override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;
  bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;

  const Plan& plan() const { return plan_; }
  /// The plan with point_at segments resolved (the plan itself without a resolver or on failure).
  Plan resolvedPlan() const {
    if (!resolver_) return plan_;
    try {
      return resolver_(plan_);
    } catch (const std::exception&) {
      return plan_;
    }
  }
  /// Replaces the plan (a file was opened): clears the undo history.
  void setPlan(const Plan& p);
  /// Replaces the plan as one undoable step named text.
  void changePlan(const Plan& p, const QString& text);

  void insertSegment(int row, const Segment& s);
  void duplicateSegment(int row);
  void removeSegment(int row);
  /// Moves a segment one place up (-1) or down (+1).
  void moveSegment(int row, int delta);
  void setInitialAttitude(const Euler& e);

  QUndoStack* undoStack() const { return undo_; }
  bool isValid() const { return error_.isEmpty(); }
  /// Plan::validate()'s message, empty when valid.
  QString validationError() const { return error_; }
  /// Segment named by the error, or -1.
  int errorRow() const { return errorRow_; }
  /// Spans of the compiled plan (empty when invalid).
  const std::vector<SegmentSpan>& spans() const { return spans_; }
  double duration() const { return spans_.empty() ? 0.0 : spans_.back().end; }
  /// Reason the last setData() refused a value, empty when accepted.
  QString lastEditError() const { return editError_; }

  /// Turns point_at segments into rotate_to (they need the sky: site, epoch, catalogue) before
  /// the plan is compiled for display. Without one, a plan with point_at shows as invalid.
  void setResolver(std::function<Plan(const Plan&)> r) {
    resolver_ = std::move(r);
    revalidate();
  }

  /// Used by the undo commands.
  void applyPlan(const Plan& p);

 signals:
  void planChanged();
  void editRefused(const QString& reason);

 private:
  void revalidate();
  /// Says why an edit is refused (lastEditError, editRefused); returns "" (nothing changed).
  QString refuse(const QString& why);
  /// The edit of cell (row, column) of segment s from its text: the undo step's name, or ""
  /// when the edit changes nothing or is refused.
  QString editCell(Segment& s, int row, int column, const QString& str);
  /// A new type: a segment of that type with the old label and its type's defaults (a hold
  /// lasts as long as the row did).
  QString editType(Segment& s, int row, const QString& str);
  QString editRate(Segment& s, const QString& str);
  /// "HR7001", "Vega", "HR7001, roll 30", "Vega roll -15".
  QString editTargetStar(Segment& s, const QString& str);
  /// Pitch, roll, yaw in deg.
  QString editTargetAttitude(Segment& s, const QString& str);
  Plan plan_;
  std::vector<SegmentSpan> spans_;
  QString error_, editError_;
  int errorRow_ = -1;
  std::function<Plan(const Plan&)> resolver_;
  QUndoStack* undo_;
};

/// Combo boxes for the type and axis columns, line edits elsewhere.
class PlanDelegate : public QStyledItemDelegate {
  Q_OBJECT
 public:
  using QStyledItemDelegate::QStyledItemDelegate;
  QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem& option, const QModelIndex& index) const override;
  void setEditorData(QWidget* editor, const QModelIndex& index) const override;
  void setModelData(QWidget* editor, QAbstractItemModel* model, const QModelIndex& index) const override;
};

/// Display name and JSON name of segment types.
QString segmentTypeLabel(SegmentType t);

}  // namespace starcal::gui
