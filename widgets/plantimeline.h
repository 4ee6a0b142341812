// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file plantimeline.h
/// Pitch, roll and yaw (deg) of a plan against time, from its exact Trajectory, with segment
/// boundaries and the selected segment shaded.
#include <QWidget>

#include "plan.h"

class QCustomPlot;
class QCPItemRect;

namespace starcal::gui {

class ReplotCoalescer;

class PlanTimeline : public QWidget {
  Q_OBJECT
 public:
  explicit PlanTimeline(QWidget* parent = nullptr);
  /// Shows the plan; an invalid plan clears the curves and shows reason.
  void setPlan(const Plan& plan);
  void highlightSegment(int segment);
  int pointCount() const;
  QCustomPlot* plot() const { return plot_; }

 private:
  QCustomPlot* plot_;
  ReplotCoalescer* replot_;
  QCPItemRect* highlight_;
  std::vector<SegmentSpan> spans_;
};

}  // namespace starcal::gui
