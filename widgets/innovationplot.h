// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file innovationplot.h
/// Star innovations over time: tangent-plane components (arcsec) above, the normalised
/// innovation squared (NIS) below with its 95 % chi-square bound and the gate; rejected stars in red.
#include <vector>

#include <QWidget>

#include "session.h"

class QCustomPlot;
class QCPAxisRect;
class QCPGraph;
class QCPItemStraightLine;

namespace starcal::gui {

class ReplotCoalescer;

class InnovationPlot : public QWidget {
  Q_OBJECT
 public:
  explicit InnovationPlot(QWidget* parent = nullptr);
  void clear();
  void appendInnovations(const std::vector<InnovationRow>& rows);
  void setInnovations(const std::vector<InnovationRow>& rows);
  /// Gate threshold (chi-square, 2 dof); 0 hides the line.
  void setGate(double chi2);
  void setSpans(const std::vector<SegmentSpan>& spans);
  void setTimeRange(double t0, double t1);
  int pointCount() const;
  QCustomPlot* plot() const { return plot_; }

 private:
  QCustomPlot* plot_;
  ReplotCoalescer* replot_;
  QCPAxisRect* nisRect_;
  QCPGraph *ix_, *iy_, *nisOk_, *nisBad_;
  QCPItemStraightLine *bound_, *gate_;
  double maxNis_ = 1.0, maxInnov_ = 0.0, maxEarly_ = 0.0;
};

}  // namespace starcal::gui
