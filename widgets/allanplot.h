// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file allanplot.h
/// The Allan deviation of three channels (one sensor triad: x, y, z) on log-log axes: each
/// point with its confidence interval as an error bar, the fitted model as a thin line and each
/// fitted term over the taus where it dominates as a dashed slope (from a noise::ChannelCurve,
/// core/noise/noise_fit.h). Values are shown in a display unit (deg/h, ug, ...): scale times SI.
#include <array>

#include <QWidget>

#include "noise/noise_fit.h"

class QCustomPlot;

namespace starcal::gui {

class AllanPlot : public QWidget {
  Q_OBJECT
 public:
  explicit AllanPlot(QWidget* parent = nullptr);
  /// title: the plot's heading; unit: the y unit shown; scale: display = scale * SI; names:
  /// the channels' legend names.
  void setCurves(const QString& title, const QString& unit, double scale, const std::array<QString, 3>& names,
                 const std::array<const noise::ChannelCurve*, 3>& curves);
  void clear();
  QCustomPlot* plot() const { return plot_; }
  /// Points drawn (tests).
  int pointCount() const;

 private:
  QCustomPlot* plot_;
};

}  // namespace starcal::gui
