// SPDX-License-Identifier: GPL-3.0-or-later
#include "innovationplot.h"

#include <algorithm>
#include <cmath>

#include <qcustomplot.h>
#include <QVBoxLayout>

#include "plotstyle.h"
#include "units.h"

namespace starcal::gui {

InnovationPlot::InnovationPlot(QWidget* parent) : QWidget(parent) {
  plot_ = new QCustomPlot(this);
  plot_->setObjectName(QStringLiteral("innovation-plot"));
  auto* lay = new QVBoxLayout(this);
  lay->setContentsMargins(0, 0, 0, 0);
  lay->addWidget(plot_);
  stylePlot(plot_);
  replot_ = new ReplotCoalescer(plot_);
  plot_->plotLayout()->insertRow(0);
  plot_->plotLayout()->addElement(
      0, 0, new QCPTextElement(plot_, tr("Star innovations"), QFont(font().family(), font().pointSize(), QFont::Bold)));
  QCPAxisRect* top = plot_->axisRect();
  top->axis(QCPAxis::atLeft)->setLabel(tr("innovation [arcsec]"));
  nisRect_ = new QCPAxisRect(plot_);
  plot_->plotLayout()->addElement(2, 0, nisRect_);
  nisRect_->axis(QCPAxis::atBottom)->setLabel(tr("time [s]"));
  nisRect_->axis(QCPAxis::atLeft)->setLabel(tr("NIS [-]"));
  nisRect_->setRangeDrag(Qt::Horizontal | Qt::Vertical);
  nisRect_->setRangeZoom(Qt::Horizontal);
  auto* group = new QCPMarginGroup(plot_);
  top->setMarginGroup(QCP::msLeft | QCP::msRight, group);
  nisRect_->setMarginGroup(QCP::msLeft | QCP::msRight, group);
  connect(top->axis(QCPAxis::atBottom), qOverload<const QCPRange&>(&QCPAxis::rangeChanged),
          nisRect_->axis(QCPAxis::atBottom), qOverload<const QCPRange&>(&QCPAxis::setRange));
  connect(nisRect_->axis(QCPAxis::atBottom), qOverload<const QCPRange&>(&QCPAxis::rangeChanged),
          top->axis(QCPAxis::atBottom), qOverload<const QCPRange&>(&QCPAxis::setRange));
  for (QCPAxis* a : nisRect_->axes()) {
    a->setTickLabelFont(plot_->xAxis->tickLabelFont());
    a->setLabelFont(plot_->xAxis->labelFont());
    a->grid()->setSubGridVisible(false);
  }

  auto dots = [](QColor c) { return QCPScatterStyle(QCPScatterStyle::ssDisc, c, c, 3); };
  ix_ = plot_->addGraph(top->axis(QCPAxis::atBottom), top->axis(QCPAxis::atLeft));
  ix_->setName(tr("x (accepted)"));
  ix_->setLineStyle(QCPGraph::lsNone);
  ix_->setScatterStyle(dots(axisColor(0)));
  iy_ = plot_->addGraph(top->axis(QCPAxis::atBottom), top->axis(QCPAxis::atLeft));
  iy_->setName(tr("y (accepted)"));
  iy_->setLineStyle(QCPGraph::lsNone);
  iy_->setScatterStyle(dots(axisColor(2)));
  clipped_ = plot_->addGraph(top->axis(QCPAxis::atBottom), top->axis(QCPAxis::atLeft));
  clipped_->setName(tr("beyond the range"));
  clipped_->setLineStyle(QCPGraph::lsNone);
  clipped_->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssTriangle, QColor(200, 60, 0), QColor(200, 60, 0), 6));
  nisOk_ = plot_->addGraph(nisRect_->axis(QCPAxis::atBottom), nisRect_->axis(QCPAxis::atLeft));
  nisOk_->setName(tr("NIS accepted"));
  nisOk_->setLineStyle(QCPGraph::lsNone);
  nisOk_->setScatterStyle(dots(QColor(40, 40, 40)));
  nisBad_ = plot_->addGraph(nisRect_->axis(QCPAxis::atBottom), nisRect_->axis(QCPAxis::atLeft));
  nisBad_->setName(tr("NIS rejected"));
  nisBad_->setLineStyle(QCPGraph::lsNone);
  nisBad_->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCross, QColor(220, 30, 30), 6));
  nisOk_->removeFromLegend();
  nisBad_->removeFromLegend();
  plot_->legend->setVisible(true);
  plot_->legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
  plot_->legend->setWrap(2);
  placeLegendOutside(plot_, plot_->legend, top);

  auto* nisLegend = new QCPLegend;
  nisRect_->insetLayout()->addElement(nisLegend, Qt::AlignTop | Qt::AlignRight);
  nisLegend->setLayer("legend");
  nisLegend->setFont(plot_->legend->font());
  nisLegend->setBrush(plot_->legend->brush());
  nisLegend->setIconSize(18, 8);
  nisLegend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
  nisLegend->setWrap(2);
  nisOk_->addToLegend(nisLegend);
  nisBad_->addToLegend(nisLegend);
  placeLegendOutside(plot_, nisLegend, nisRect_);

  bound_ = new QCPItemStraightLine(plot_);
  bound_->setClipAxisRect(nisRect_);
  for (auto* p : {bound_->point1, bound_->point2})
    p->setAxes(nisRect_->axis(QCPAxis::atBottom), nisRect_->axis(QCPAxis::atLeft));
  bound_->point1->setCoords(0, 5.991);  // chi-square 95 %, 2 dof
  bound_->point2->setCoords(1, 5.991);
  bound_->setPen(QPen(QColor(40, 120, 40), 1, Qt::DashLine));
  gate_ = new QCPItemStraightLine(plot_);
  gate_->setClipAxisRect(nisRect_);
  for (auto* p : {gate_->point1, gate_->point2})
    p->setAxes(nisRect_->axis(QCPAxis::atBottom), nisRect_->axis(QCPAxis::atLeft));
  gate_->setPen(QPen(QColor(220, 30, 30), 1, Qt::DashLine));
  setGate(25.0);
  nisRect_->axis(QCPAxis::atLeft)->setRange(0, 10);
}

void InnovationPlot::setGate(double chi2) {
  gate_->setVisible(chi2 > 0);
  gate_->point1->setCoords(0, chi2);
  gate_->point2->setCoords(1, chi2);
  replot_->request();
}

void InnovationPlot::setSpans(const std::vector<SegmentSpan>& spans) {
  markSegments(plot_, spans);
  // markSegments draws on the default axes; the lower rect gets its own copies.
  for (int i = 0; i < plot_->itemCount(); ++i) {
    auto* l = qobject_cast<QCPItemStraightLine*>(plot_->item(i));
    if (l && l->objectName() == QLatin1String("segment-boundary")) l->setClipAxisRect(plot_->axisRect());
  }
  QPen pen(QColor(120, 120, 120), 0, Qt::DashLine);
  for (std::size_t k = 0; k + 1 < spans.size(); ++k) {
    auto* line = new QCPItemStraightLine(plot_);
    line->setObjectName(QStringLiteral("segment-boundary"));
    line->setPen(pen);
    line->setClipAxisRect(nisRect_);
    for (auto* p : {line->point1, line->point2})
      p->setAxes(nisRect_->axis(QCPAxis::atBottom), nisRect_->axis(QCPAxis::atLeft));
    line->point1->setCoords(spans[k].end, 0);
    line->point2->setCoords(spans[k].end, 1);
  }
  replot_->request();
}

void InnovationPlot::setTimeRange(double t0, double t1) {
  plot_->xAxis->setRange(t0, t1 > t0 ? t1 : t0 + 1);
  replot_->request();
}

void InnovationPlot::clear() {
  for (QCPGraph* g : {ix_, iy_, nisOk_, nisBad_, clipped_}) g->data()->clear();
  maxNis_ = 1.0;
  maxInnov_ = maxEarly_ = 0.0;
  range_ = 1.0;
  late_.clear();
  replot_->request();
}

void InnovationPlot::appendInnovations(const std::vector<InnovationRow>& rows) {
  if (rows.empty()) return;
  QVector<double> t, x, y, to, no, tb, nb;
  t.reserve(static_cast<int>(rows.size()));
  for (const InnovationRow& r : rows) {
    const double nis = plotSafe(r.nis);
    if (r.accepted) {
      t << r.t;
      x << plotSafe(r.innovX / units::kArcsec);
      y << plotSafe(r.innovY / units::kArcsec);
      to << r.t;
      no << nis;
      // The first frames carry the whole installation error (up to degrees): scale to the rest.
      double& m = r.t > 10.0 ? maxInnov_ : maxEarly_;
      if (std::isfinite(x.back()) && std::isfinite(y.back())) {
        m = std::max({m, std::abs(x.back()), std::abs(y.back())});
        if (r.t > 10.0) {
          late_.push_back({r.t, x.back()});
          late_.push_back({r.t, y.back()});
        }
      }
    } else {
      tb << r.t;
      nb << nis;
    }
    if (std::isfinite(nis)) maxNis_ = std::max(maxNis_, nis);
  }
  ix_->addData(t, x, true);
  iy_->addData(t, y, true);
  nisOk_->addData(to, no, true);
  nisBad_->addData(tb, nb, true);
  if (rows.back().t > plot_->xAxis->range().upper) plot_->xAxis->setRangeUpper(rows.back().t);
  updateInnovationRange();
  const double g = gate_->visible() ? gate_->point1->value() : 0.0;
  double up = std::max(10.0, 1.1 * maxNis_);
  if (g > 0) up = std::max(10.0, std::min(up, 2.0 * g));
  nisRect_->axis(QCPAxis::atLeft)->setRange(0, up);
  replot_->request();
}

void InnovationPlot::setInnovations(const std::vector<InnovationRow>& rows) {
  clear();
  appendInnovations(rows);
  if (!rows.empty()) plot_->xAxis->setRange(0, std::max(1.0, rows.back().t));
}

void InnovationPlot::updateInnovationRange() {
  double m = 0.0;
  if (late_.size() >= 20) {
    // 1.5 x the 99th percentile of |component|: a consistent filter's innovations (2.6 sigma at
    // 99 %) fill the plot, a single 72" outlier among 1" ones does not.
    scratch_.resize(late_.size());
    for (std::size_t i = 0; i < late_.size(); ++i) scratch_[i] = std::abs(late_[i].v);
    const auto k = static_cast<std::ptrdiff_t>(0.99 * static_cast<double>(scratch_.size() - 1));
    std::nth_element(scratch_.begin(), scratch_.begin() + k, scratch_.end());
    m = std::min(maxInnov_, 1.5 * scratch_[static_cast<std::size_t>(k)]);
  } else {
    m = maxInnov_ > 0.0 ? maxInnov_ : std::max(1.0, maxEarly_);
  }
  if (!(m > 0.0)) m = 1.0;
  range_ = 1.1 * m;
  plot_->yAxis->setRange(-range_, range_);
  // Points beyond the range: drawn at its edge as triangles.
  QVector<double> ct, cv;
  const double edge = 0.97 * range_;
  for (const Point& p : late_)
    if (std::abs(p.v) > range_) {
      ct << p.t;
      cv << (p.v > 0 ? edge : -edge);
    }
  clipped_->setData(ct, cv, true);
}

double InnovationPlot::innovationRange() const { return range_; }

int InnovationPlot::clippedCount() const { return clipped_->data()->size(); }

int InnovationPlot::pointCount() const { return nisOk_->data()->size() + nisBad_->data()->size(); }

}  // namespace starcal::gui
