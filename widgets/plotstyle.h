// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file plotstyle.h
/// Shared look and behaviour of StarCal's QCustomPlot plots: axis colours, interactions,
/// coalesced replots (at most one per 40 ms), linked time axes, segment-boundary markers,
/// and rendering a plot to PNG, PDF or SVG.
#include <cmath>
#include <limits>

#include <QColor>
#include <QObject>
#include <QPointer>
#include <QString>
#include <QStringList>
#include <QTimer>
#include <vector>

class QCustomPlot;
class QCPAxis;
class QCPAxisRect;
class QCPLegend;

namespace starcal {
struct SegmentSpan;
class Plan;
}  // namespace starcal

namespace starcal::gui {

/// Short display name of state i ("φE", "δVN", "εx", "∇y", "αz").
QString stateLabel(int i);
/// Reporting unit of state i as shown on axes.
QString stateUnitLabel(int i);
/// Title of the group of three states starting at first (0, 3, 6, 9, 12).
QString groupTitle(int first);

/// Colour of component k (0 = x/E, 1 = y/N, 2 = z/U).
QColor axisColor(int k);
/// Fonts, margins, interactions (drag and wheel zoom on the time axis, double click to fit).
void stylePlot(QCustomPlot* plot);

/// Where placeLegendOutside puts a legend: in a row below its axis rect, or a column to its right.
enum class LegendSide { Below, Right };
/// Moves legend out of rect's inset layout (where it covers data) into the plot layout next to
/// rect, at its minimum size, aligned to rect's left (Below) or top (Right) edge (issue 28).
void placeLegendOutside(QCustomPlot* plot, QCPLegend* legend, QCPAxisRect* rect, LegendSide side = LegendSide::Below);

/// Coalesces replot requests: request() many times, one queued replot at most every interval ms.
class ReplotCoalescer : public QObject {
  Q_OBJECT
 public:
  explicit ReplotCoalescer(QCustomPlot* plot, int intervalMs = 40);
  void request();
  /// Replots now (queued) and cancels a pending request.
  void flush();

 protected:
  bool eventFilter(QObject* o, QEvent* e) override;

 private:
  bool dirty_ = false;
  QPointer<QCustomPlot> plot_;
  QTimer timer_;
};

/// Keeps the x (time) ranges of plots equal: panning or zooming one moves the others.
void linkTimeAxes(const std::vector<QCustomPlot*>& plots);

/// Draws a dashed vertical line at each segment boundary (removes the previous ones, which it
/// recognises by their object name). names (optional, one per span): a non-empty name is written
/// down the marker where its segment starts.
void markSegments(QCustomPlot* plot, const std::vector<SegmentSpan>& spans, const QStringList& names = {});
/// The names markSegments writes for plan's segments: a turn's label, or its axis and angle
/// ("z +90°"; a rotate_to its angle, "+60°"; "→ HR7001"); holds are left unnamed (the gaps
/// between the turns).
QStringList segmentNames(const Plan& plan, const std::vector<SegmentSpan>& spans);

/// Writes the plot to path, format from the suffix: .png, .pdf or .svg. width/height 0 = as shown.
/// Returns false and sets *error on failure.
bool exportPlot(QCustomPlot* plot, const QString& path, int width = 0, int height = 0, QString* error = nullptr);

/// Replaces +/-Inf with NaN (a gap): QCustomPlot 2.1 misbehaves with Inf.
inline double plotSafe(double v) { return std::isfinite(v) ? v : std::numeric_limits<double>::quiet_NaN(); }

}  // namespace starcal::gui
