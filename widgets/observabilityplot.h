// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file observabilityplot.h
/// Covariance observability degree d_i(t) = sqrt(P0_ii / P_ii(t)) over time (log scale), for one
/// group of three states or all fifteen, from an ObservabilityReport.
#include <QStringList>
#include <QWidget>

#include "observability.h"

class QCustomPlot;
class QComboBox;

namespace starcal::gui {

class ReplotCoalescer;

class ObservabilityPlot : public QWidget {
  Q_OBJECT
 public:
  explicit ObservabilityPlot(QWidget* parent = nullptr);
  /// names: each segment's name for its marker (segmentNames), or none.
  void setReport(const ObservabilityReport& r, const std::vector<SegmentSpan>& spans = {},
                 const QStringList& names = {});
  /// -1 = all states, otherwise the first state of a group (0, 3, ..., 12).
  void setGroup(int first);
  int group() const { return group_; }
  int pointCount() const;
  QCustomPlot* plot() const { return plot_; }

 protected:
  bool eventFilter(QObject* o, QEvent* e) override;

 private:
  void rebuild();
  /// Columns of the legend: 5 (three rows), or 3 (a row per group of x, y, z) or 1 when the plot
  /// is too narrow for the legend (a laptop-size window).
  void fitLegend();
  QCustomPlot* plot_;
  QComboBox* groupBox_;
  ReplotCoalescer* replot_;
  ObservabilityReport report_;
  int group_ = -1;
};

}  // namespace starcal::gui
