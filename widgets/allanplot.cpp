// SPDX-License-Identifier: GPL-3.0-or-later
#include "allanplot.h"

#include <qcustomplot.h>
#include <QVBoxLayout>

#include <cmath>

#include "plotstyle.h"

namespace starcal::gui {

AllanPlot::AllanPlot(QWidget* parent) : QWidget(parent) {
  plot_ = new QCustomPlot(this);
  plot_->setObjectName(QStringLiteral("allan-plot"));
  auto* lay = new QVBoxLayout(this);
  lay->setContentsMargins(0, 0, 0, 0);
  lay->addWidget(plot_);
  stylePlot(plot_);
  plot_->plotLayout()->insertRow(0);
  plot_->plotLayout()->addElement(
      0, 0, new QCPTextElement(plot_, QString(), QFont(font().family(), font().pointSize(), QFont::Bold)));
  for (QCPAxis* a : {plot_->xAxis, plot_->yAxis}) {
    a->setScaleType(QCPAxis::stLogarithmic);
    a->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
    a->setNumberFormat("eb");
    a->setNumberPrecision(0);
  }
  plot_->xAxis->setLabel(tr("τ [s]"));
  plot_->legend->setVisible(true);
  plot_->legend->setRowSpacing(3);  // CJK names are taller than the legend font's line
  plot_->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);
  // Both axes zoom and pan (stylePlot sets the time axis only).
  plot_->axisRect()->setRangeDrag(Qt::Horizontal | Qt::Vertical);
  plot_->axisRect()->setRangeZoom(Qt::Horizontal | Qt::Vertical);
}

void AllanPlot::clear() {
  plot_->clearPlottables();
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

int AllanPlot::pointCount() const {
  int n = 0;
  for (int i = 0; i < plot_->graphCount(); ++i)
    if (plot_->graph(i)->lineStyle() == QCPGraph::lsNone) n += plot_->graph(i)->data()->size();
  return n;
}

void AllanPlot::setCurves(const QString& title, const QString& unit, double scale, const std::array<QString, 3>& names,
                          const std::array<const noise::ChannelCurve*, 3>& curves) {
  plot_->clearPlottables();
  if (auto* t = qobject_cast<QCPTextElement*>(plot_->plotLayout()->element(0, 0))) t->setText(title);
  plot_->yAxis->setLabel(tr("Allan deviation [%1]").arg(unit));
  double ylo = INFINITY, yhi = 0, xlo = INFINITY, xhi = 0;
  for (int k = 0; k < 3; ++k) {
    const noise::ChannelCurve* c = curves[static_cast<std::size_t>(k)];
    if (!c || c->points.empty()) continue;
    const QColor col = axisColor(k);
    // The points and their intervals.
    QCPGraph* g = plot_->addGraph();
    g->setName(names[static_cast<std::size_t>(k)]);
    g->setLineStyle(QCPGraph::lsNone);
    g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, col, col, 4));
    auto* bars = new QCPErrorBars(plot_->xAxis, plot_->yAxis);
    bars->removeFromLegend();
    bars->setDataPlottable(g);
    bars->setPen(QPen(col, 1));
    QVector<double> x, y, lo, hi, my;
    for (std::size_t i = 0; i < c->points.size(); ++i) {
      const noise::AllanPoint& p = c->points[i];
      if (!(p.adev > 0)) continue;
      const double v = p.adev * scale;
      x << p.tau;
      y << v;
      lo << plotSafe(v - p.lo * scale);
      hi << plotSafe(p.hi * scale - v);
      my << (i < c->fit.model.size() && c->fit.model[i] > 0 ? std::sqrt(c->fit.model[i]) * scale
                                                            : std::numeric_limits<double>::quiet_NaN());
      ylo = std::min(ylo, p.lo * scale > 0 ? p.lo * scale : v);
      yhi = std::max(yhi, p.hi * scale);
      xlo = std::min(xlo, p.tau);
      xhi = std::max(xhi, p.tau);
    }
    g->setData(x, y, true);
    bars->setData(lo, hi);
    // The fitted model.
    if (!c->fit.model.empty()) {
      QCPGraph* m = plot_->addGraph();
      m->removeFromLegend();
      m->setPen(QPen(col, 1));
      m->setData(x, my, true);
    }
    // Each seen term over its tau range: its own slope.
    for (const noise::TermFit& t : c->fit.terms) {
      if (!t.seen || !(t.tauHi > 0)) continue;
      QCPGraph* s = plot_->addGraph();
      s->removeFromLegend();
      s->setPen(QPen(col, 1.5, Qt::DashLine));
      QVector<double> sx, sy;
      const double a = t.tauLo / 1.5, b = t.tauHi * 1.5;
      for (int j = 0; j <= 8; ++j) {
        const double tau = a * std::pow(b / a, j / 8.0);
        sx << tau;
        sy << t.value * std::sqrt(noise::termBasis(t.term, tau)) * scale;
      }
      s->setData(sx, sy, true);
    }
  }
  if (xhi > 0) {
    plot_->xAxis->setRange(xlo / 1.5, xhi * 1.5);
    plot_->yAxis->setRange(ylo / 2.0, yhi * 2.0);
  }
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

}  // namespace starcal::gui
