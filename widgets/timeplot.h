// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file timeplot.h
/// Time plot of a group of three states (phi, dV, eps, nabla or alpha) from a run's history, in
/// one of several views: error with its +/-3 sigma envelope, estimate against truth, error/sigma,
/// log |error| with sigma, or (data without truth) the estimate with its +/-3 sigma band. Units on
/// the axes (reporting units), segment boundaries, a cursor readout in the axis label.
///
/// Navigation (RTKPLOT / PlotJuggler style): wheel zooms time, Ctrl+wheel zooms values,
/// Shift+drag zooms to a box, drag pans time (Ctrl+drag pans values), double click fits the data
/// after the start-up. The value axis refits to the visible time range until the operator zooms
/// it. The converged view shows the last part of the run, from the time the sigmas came within
/// 1.5 times their final value, at a scale that shows it. The legend sits in the title row,
/// outside the axes; clicking an entry hides or shows that series.
#include <vector>

#include <QWidget>

#include "run_result.h"

class QCustomPlot;
class QCPGraph;
class QCPTextElement;
class QCPItemStraightLine;
class QCPAbstractLegendItem;

namespace starcal::gui {

class ReplotCoalescer;

class TimePlot : public QWidget {
  Q_OBJECT
 public:
  /// Error: est - truth with +/-3 sigma. EstimateTruth: est and truth. Normalized: error / sigma
  /// with the +/-3 lines. LogError: |error| with sigma and 3 sigma on a log axis. Estimate: est
  /// with est +/- 3 sigma (the only view of data without truth).
  enum class Mode { Error, EstimateTruth, Normalized, LogError, Estimate };

  /// firstState: 0 (phi), 3 (dV), 6 (eps), 9 (nabla) or 12 (alpha).
  explicit TimePlot(int firstState, QWidget* parent = nullptr);

  int firstState() const { return first_; }
  /// The mode asked for; the view shown is Estimate whenever the data have no truth.
  Mode mode() const { return mode_; }
  Mode shownMode() const;
  void setMode(Mode m);
  /// False once rows without truth (NaN) arrive; cleared by clear().
  bool hasTruth() const { return hasTruth_; }
  /// The last part of the run at a scale that shows it (see the file comment).
  void setConvergedView(bool on);
  bool convergedView() const { return converged_; }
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
  /// Height of state k's +/-3 sigma band at the last row as a fraction of the value axis range
  /// (Error and Estimate views; 0 otherwise or without data).
  double bandFraction(int k) const;
  /// Fits the value axis to the visible time range (also done on every time-axis change until
  /// the operator zooms the values).
  void fitValues();

 signals:
  /// The cursor readout moved to time t (s).
  void cursorMoved(double t);

 protected:
  bool eventFilter(QObject* o, QEvent* e) override;

 private:
  void applyMode();
  void fillGraphs(const std::vector<HistoryRow>& rows, std::size_t from);
  void updateReadout(double t);
  void rescaleValues();
  void applyConvergedRange();
  void legendClicked(QCPAbstractLegendItem* item);
  void updateVisibility();

  int first_;
  Mode mode_ = Mode::Error;
  QCustomPlot* plot_;
  ReplotCoalescer* replot_;
  /// Per state k: the main curve (error, estimate, error/sigma or |error|), the envelope
  /// (upper, lower) and the truth.
  QCPGraph *main_[3], *up_[3], *lo_[3], *tru_[3];
  bool hiddenMain_[3] = {false, false, false}, hiddenEnv_[3] = {false, false, false};
  QCPTextElement* title_;
  QCPItemStraightLine* cursor_;
  std::vector<HistoryRow> rows_;  ///< the data, to rebuild the curves of another view
  bool hasTruth_ = true;
  bool userZoomed_ = false;  ///< the operator moved the time axis
  bool userY_ = false;       ///< the operator zoomed or panned the value axis
  bool converged_ = false;
  bool settingRange_ = false;
};

}  // namespace starcal::gui
