// SPDX-License-Identifier: GPL-3.0-or-later
#include "starfieldview.h"

#include <cmath>

#include <qcustomplot.h>
#include <QVBoxLayout>

#include "plotstyle.h"
#include "units.h"

namespace starcal::gui {

StarFieldView::StarFieldView(QWidget* parent) : QWidget(parent) {
  plot_ = new QCustomPlot(this);
  plot_->setObjectName(QStringLiteral("star-field"));
  auto* lay = new QVBoxLayout(this);
  lay->setContentsMargins(0, 0, 0, 0);
  lay->addWidget(plot_);
  stylePlot(plot_);
  plot_->axisRect()->setRangeZoom(Qt::Horizontal | Qt::Vertical);
  replot_ = new ReplotCoalescer(plot_);
  plot_->plotLayout()->insertRow(0);
  plot_->plotLayout()->addElement(
      0, 0,
      new QCPTextElement(plot_, tr("Star sensor field"), QFont(font().family(), font().pointSize(), QFont::Bold)));
  plot_->xAxis->setLabel(tr("s-x angle [deg]"));
  plot_->yAxis->setLabel(tr("s-y angle [deg]"));
  fieldRect_ = new QCPItemRect(plot_);
  fieldRect_->setPen(QPen(QColor(60, 60, 60), 1.5));
  fieldRect_->setBrush(QColor(245, 247, 252));
  fieldRect_->setLayer("background");
  newest_ = new QCPCurve(plot_->xAxis, plot_->yAxis);
  newest_->setLineStyle(QCPCurve::lsNone);
  newest_->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, QColor(250, 180, 0), QColor(250, 180, 0), 8));
  newest_->setName(tr("current star"));
  plot_->legend->setVisible(true);
  placeLegendOutside(plot_, plot_->legend, plot_->axisRect());
  setField(10 * units::kDeg, 10 * units::kDeg);
}

void StarFieldView::setField(double fx, double fy) {
  halfX_ = 0.5 * fx / units::kDeg;
  halfY_ = 0.5 * fy / units::kDeg;
  fieldRect_->topLeft->setCoords(-halfX_, halfY_);
  fieldRect_->bottomRight->setCoords(halfX_, -halfY_);
  fitAspect();
  replot_->request();
}

void StarFieldView::fitAspect() {
  const double mx = 1.15 * halfX_, my = 1.15 * halfY_;
  plot_->xAxis->setRange(-mx, mx);
  plot_->yAxis->setRange(-my, my);
  const QRect r = plot_->axisRect()->rect();
  if (r.width() > 10 && r.height() > 10) {
    // Equal scales: widen whichever axis has room to spare.
    const double sx = r.width() / (2 * mx), sy = r.height() / (2 * my);
    if (sx > sy)
      plot_->xAxis->setScaleRatio(plot_->yAxis, 1.0);
    else
      plot_->yAxis->setScaleRatio(plot_->xAxis, 1.0);
  }
}

void StarFieldView::resizeEvent(QResizeEvent* e) {
  QWidget::resizeEvent(e);
  plot_->replot(QCustomPlot::rpImmediateRefresh);  // lay out so the axis rect has its size
  fitAspect();
  replot_->request();
}

void StarFieldView::clear() {
  for (auto& [id, c] : tracks_) plot_->removePlottable(c);
  tracks_.clear();
  last_.clear();
  newest_->data()->clear();
  replot_->request();
}

void StarFieldView::appendInnovations(const std::vector<InnovationRow>& rows) {
  if (rows.empty()) return;
  static const QColor palette[] = {QColor(31, 119, 180),  QColor(255, 127, 14),  QColor(44, 160, 44),
                                   QColor(214, 39, 40),   QColor(148, 103, 189), QColor(140, 86, 75),
                                   QColor(227, 119, 194), QColor(23, 190, 207)};
  const double tLast = rows.back().t;
  for (const InnovationRow& r : rows) {
    if (!(r.r_s.z() > 0)) continue;
    const double x = std::atan2(r.r_s.x(), r.r_s.z()) / units::kDeg;
    const double y = std::atan2(r.r_s.y(), r.r_s.z()) / units::kDeg;
    if (!std::isfinite(x) || !std::isfinite(y)) continue;
    auto it = tracks_.find(r.star);
    if (it == tracks_.end()) {
      auto* c = new QCPCurve(plot_->xAxis, plot_->yAxis);
      const QColor col = palette[colorIndex_++ % 8];
      c->setPen(QPen(col, 1.2));
      c->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, col, col, 2.5));
      c->removeFromLegend();
      it = tracks_.emplace(r.star, c).first;
      // Too many tracks: the one seen longest ago goes, never the one just made (tracks_ is
      // ordered by star key, so its first entry can be the new star: evicting it crashed).
      while (static_cast<int>(tracks_.size()) > kMaxTracks) {
        auto oldest = tracks_.end();
        double oldestT = std::numeric_limits<double>::infinity();
        for (auto t = tracks_.begin(); t != tracks_.end(); ++t) {
          if (t->first == r.star) continue;
          const auto l = last_.find(t->first);
          const double seen = l == last_.end() ? -std::numeric_limits<double>::infinity() : l->second.t;
          if (oldest == tracks_.end() || seen < oldestT) {
            oldest = t;
            oldestT = seen;
          }
        }
        plot_->removePlottable(oldest->second);
        last_.erase(oldest->first);
        tracks_.erase(oldest);
      }
    }
    if (auto l = last_.find(r.star); l != last_.end()) {
      const double jump = std::hypot(x - l->second.x, y - l->second.y);
      if (r.t - l->second.t > 5.0 || jump > 0.5 * std::max(halfX_, halfY_))
        it->second->addData(std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN());
    }
    last_[r.star] = Last{r.t, x, y};
    it->second->addData(x, y);
  }
  // Newest positions: stars measured in the last frame.
  newest_->data()->clear();
  for (auto r = rows.rbegin(); r != rows.rend() && r->t == tLast; ++r)
    if (r->r_s.z() > 0)
      newest_->addData(std::atan2(r->r_s.x(), r->r_s.z()) / units::kDeg,
                       std::atan2(r->r_s.y(), r->r_s.z()) / units::kDeg);
  replot_->request();
}

void StarFieldView::setInnovations(const std::vector<InnovationRow>& rows) {
  clear();
  appendInnovations(rows);
}

int StarFieldView::pointCount() const {
  int n = 0;
  for (const auto& [id, c] : tracks_)
    for (auto it = c->data()->constBegin(); it != c->data()->constEnd(); ++it) n += std::isfinite(it->key) ? 1 : 0;
  return n;
}

}  // namespace starcal::gui
