// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file innovationplot.h
/// Star innovations over time: tangent-plane components (arcsec) above, the normalised
/// innovation squared (NIS) below with its 95 % chi-square bound and the gate; rejected stars in red.
#include <vector>

#include <QWidget>

#include "run_result.h"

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
  /// Accepted innovation components drawn at the edge of the y range (beyond it).
  int clippedCount() const;
  /// Half the y range of the innovations, arcsec: 1.5 times the 99th percentile of the accepted
  /// components after the first 10 s, so that a single outlier does not scale the plot.
  double innovationRange() const;
  QCustomPlot* plot() const { return plot_; }

 private:
  QCustomPlot* plot_;
  ReplotCoalescer* replot_;
  QCPAxisRect* nisRect_;
  void updateInnovationRange();
  QCPGraph *ix_, *iy_, *nisOk_, *nisBad_, *clipped_;
  QCPItemStraightLine *bound_, *gate_;
  double maxNis_ = 1.0, maxInnov_ = 0.0, maxEarly_ = 0.0, range_ = 1.0;
  struct Point {
    double t, v;
  };
  std::vector<Point> late_;  ///< accepted components after the first 10 s, arcsec
  std::vector<double> scratch_;
};

}  // namespace starcal::gui
