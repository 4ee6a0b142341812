// SPDX-License-Identifier: GPL-3.0-or-later
#include "plantimeline.h"

#include <cmath>

#include <qcustomplot.h>
#include <QVBoxLayout>

#include "plotstyle.h"
#include "units.h"

namespace starcal::gui {

PlanTimeline::PlanTimeline(QWidget* parent) : QWidget(parent) {
  plot_ = new QCustomPlot(this);
  plot_->setObjectName(QStringLiteral("plan-timeline"));
  auto* lay = new QVBoxLayout(this);
  lay->setContentsMargins(0, 0, 0, 0);
  lay->addWidget(plot_);
  stylePlot(plot_);
  replot_ = new ReplotCoalescer(plot_);
  plot_->xAxis->setLabel(tr("time [s]"));
  plot_->yAxis->setLabel(tr("attitude [°]"));
  const QString names[3] = {tr("pitch"), tr("roll"), tr("yaw")};
  for (int k = 0; k < 3; ++k) {
    QCPGraph* g = plot_->addGraph();
    g->setPen(QPen(axisColor(k), 1));
    g->setName(names[k]);
  }
  plot_->legend->setVisible(true);
  // One column to the right of the (short) timeline: the legend never covers the curves.
  plot_->legend->setFillOrder(QCPLayoutGrid::foRowsFirst);
  plot_->legend->setWrap(3);
  placeLegendOutside(plot_, plot_->legend, plot_->axisRect(), LegendSide::Right);
  highlight_ = new QCPItemRect(plot_);
  highlight_->setPen(Qt::NoPen);
  highlight_->setBrush(QColor(255, 200, 0, 60));
  highlight_->topLeft->setTypeY(QCPItemPosition::ptAxisRectRatio);
  highlight_->bottomRight->setTypeY(QCPItemPosition::ptAxisRectRatio);
  highlight_->setVisible(false);
}

void PlanTimeline::setPlan(const Plan& plan) {
  for (int k = 0; k < 3; ++k) plot_->graph(k)->data()->clear();
  spans_.clear();
  try {
    Trajectory traj(plan);
    spans_ = traj.spans();
    QVector<double> t, v[3];
    double prevYaw = 0, unwrap = 0;
    bool first = true;
    auto sample = [&](double tt) {
      const Euler e = dcmToEuler(traj.attitude(tt));
      double yaw = e.yaw / units::kDeg;
      if (!first) {
        while (yaw + unwrap - prevYaw > 180) unwrap -= 360;
        while (yaw + unwrap - prevYaw < -180) unwrap += 360;
      }
      first = false;
      prevYaw = yaw + unwrap;
      t << tt;
      v[0] << e.pitch / units::kDeg;
      v[1] << e.roll / units::kDeg;
      v[2] << prevYaw;
    };
    for (const SegmentSpan& s : spans_) {
      const bool moving = s.peakRate != 0.0 || s.angle != 0.0;
      const int n = moving ? 60 : 1;
      for (int i = 0; i < n; ++i) sample(s.start + (s.end - s.start) * i / n);
    }
    sample(std::nextafter(traj.duration(), 0.0));
    for (int k = 0; k < 3; ++k) plot_->graph(k)->addData(t, v[k], true);
    plot_->rescaleAxes();
    const QCPRange yr = plot_->yAxis->range();
    plot_->yAxis->setRange(std::min(-10.0, yr.lower - 10), std::max(10.0, yr.upper + 25));
  } catch (const std::exception&) {
    // The plan editor shows the reason; the timeline just goes blank.
  }
  markSegments(plot_, spans_);
  highlight_->setVisible(false);
  replot_->request();
}

void PlanTimeline::highlightSegment(int segment) {
  if (segment < 0 || segment >= static_cast<int>(spans_.size())) {
    highlight_->setVisible(false);
  } else {
    highlight_->topLeft->setCoords(spans_[segment].start, 0);
    highlight_->bottomRight->setCoords(spans_[segment].end, 1);
    highlight_->setVisible(true);
  }
  replot_->request();
}

int PlanTimeline::pointCount() const { return plot_->graph(0)->data()->size(); }

}  // namespace starcal::gui
