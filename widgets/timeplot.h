// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file timeplot.h
/// Time plot of a group of three states (phi, dV, eps, nabla or alpha) from a run's history:
/// estimation error with its +/-3 sigma envelope, or estimate against truth. Units on the
/// axes (reporting units), segment boundaries, zoom and pan, a cursor readout.
#include <vector>

#include <QWidget>

#include "session.h"

class QCustomPlot;
class QCPGraph;
class QCPItemText;
class QCPItemStraightLine;

namespace starcal::gui {

class ReplotCoalescer;

class TimePlot : public QWidget {
  Q_OBJECT
 public:
  enum class Mode { Error, EstimateTruth };

  /// firstState: 0 (phi), 3 (dV), 6 (eps), 9 (nabla) or 12 (alpha).
  explicit TimePlot(int firstState, QWidget* parent = nullptr);

  int firstState() const { return first_; }
  Mode mode() const { return mode_; }
  void setMode(Mode m);
  /// Segment boundaries to mark.
  void setSpans(const std::vector<SegmentSpan>& spans);
  /// The time axis shown while a run fills the plot.
  void setTimeRange(double t0, double t1);

  void clear();
  /// Appends rows (time-ordered, after the ones already shown) and requests a coalesced replot.
  void appendRows(const std::vector<HistoryRow>& rows);
  /// Replaces the data with a whole history.
  void setRows(const std::vector<HistoryRow>& rows);

  /// Points held per curve.
  int pointCount() const;
  QCustomPlot* plot() const { return plot_; }
  QString title() const;

 signals:
  /// The cursor readout moved to time t (s).
  void cursorMoved(double t);

 private:
  void applyMode();
  void updateReadout(double t);
  void rescaleValues();

  int first_;
  Mode mode_ = Mode::Error;
  QCustomPlot* plot_;
  ReplotCoalescer* replot_;
  QCPGraph *err_[3], *up_[3], *lo_[3], *est_[3], *tru_[3];
  QCPItemText* readout_;
  QCPItemStraightLine* cursor_;
  bool userZoomed_ = false;
};

}  // namespace starcal::gui
