// SPDX-License-Identifier: GPL-3.0-or-later
#include "timeplot.h"

#include <QVBoxLayout>
#include <qcustomplot.h>

#include "plotstyle.h"
#include "states.h"

namespace starcal::gui {

TimePlot::TimePlot(int firstState, QWidget* parent) : QWidget(parent), first_(firstState) {
  plot_ = new QCustomPlot(this);
  plot_->setObjectName(QStringLiteral("timeplot-%1").arg(firstState));
  auto* lay = new QVBoxLayout(this);
  lay->setContentsMargins(0, 0, 0, 0);
  lay->addWidget(plot_);
  stylePlot(plot_);
  replot_ = new ReplotCoalescer(plot_);

  plot_->plotLayout()->insertRow(0);
  auto* titleEl = new QCPTextElement(plot_, groupTitle(first_), QFont(font().family(), font().pointSize(), QFont::Bold));
  plot_->plotLayout()->addElement(0, 0, titleEl);
  plot_->xAxis->setLabel(tr("time [s]"));

  for (int k = 0; k < 3; ++k) {
    const QColor c = axisColor(k);
    const QString name = stateLabel(first_ + k);
    err_[k] = plot_->addGraph();
    err_[k]->setPen(QPen(c, 1));
    err_[k]->setName(tr("%1 error").arg(name));
    up_[k] = plot_->addGraph();
    lo_[k] = plot_->addGraph();
    // Solid, lighter envelope: dashed polylines are slow to draw and clutter with three states.
    QPen envelope(c.lighter(150), 1);
    up_[k]->setPen(envelope);
    lo_[k]->setPen(envelope);
    up_[k]->setName(tr("±3σ %1").arg(name));
    tru_[k] = plot_->addGraph();  // under the estimate
    tru_[k]->setPen(QPen(c.lighter(130), 1, Qt::DashLine));  // only drawn in estimate-vs-truth mode
    tru_[k]->setName(tr("%1 truth").arg(name));
    est_[k] = plot_->addGraph();
    est_[k]->setPen(QPen(c.darker(120), 1));
    est_[k]->setName(tr("%1 estimate").arg(name));
  }
  plot_->legend->setVisible(true);
  plot_->legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
  plot_->legend->setWrap(3);
  plot_->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);

  readout_ = new QCPItemText(plot_);
  readout_->setPositionAlignment(Qt::AlignLeft | Qt::AlignTop);
  readout_->position->setType(QCPItemPosition::ptAxisRectRatio);
  readout_->position->setCoords(0.01, 0.02);
  readout_->setPadding(QMargins(3, 2, 3, 2));
  readout_->setBrush(QColor(255, 255, 255, 210));
  readout_->setFont(plot_->legend->font());
  readout_->setVisible(false);
  cursor_ = new QCPItemStraightLine(plot_);
  cursor_->setPen(QPen(QColor(90, 90, 90), 0, Qt::DotLine));
  cursor_->setVisible(false);

  connect(plot_, &QCustomPlot::mouseMove, this, [this](QMouseEvent* e) {
    const double t = plot_->xAxis->pixelToCoord(e->position().x());
    updateReadout(t);
    emit cursorMoved(t);
  });
  connect(plot_, &QCustomPlot::mouseWheel, this, [this] { userZoomed_ = true; });
  connect(plot_, &QCustomPlot::mousePress, this, [this] { userZoomed_ = true; });
  connect(plot_, &QCustomPlot::mouseDoubleClick, this, [this] { userZoomed_ = false; });
  applyMode();
}

QString TimePlot::title() const { return groupTitle(first_); }

void TimePlot::setMode(Mode m) {
  if (m == mode_) return;
  mode_ = m;
  applyMode();
}

void TimePlot::applyMode() {
  const bool errMode = mode_ == Mode::Error;
  plot_->legend->clearItems();
  for (int k = 0; k < 3; ++k) {
    err_[k]->setVisible(errMode);
    up_[k]->setVisible(errMode);
    lo_[k]->setVisible(errMode);
    est_[k]->setVisible(!errMode);
    tru_[k]->setVisible(!errMode);
  }
  for (int k = 0; k < 3; ++k) (errMode ? err_[k] : est_[k])->addToLegend();
  for (int k = 0; k < 3; ++k) (errMode ? up_[k] : tru_[k])->addToLegend();
  const QString unit = stateUnitLabel(first_);
  plot_->yAxis->setLabel(errMode ? tr("error [%1]").arg(unit) : tr("value [%1]").arg(unit));
  rescaleValues();
  replot_->flush();
}

void TimePlot::setSpans(const std::vector<SegmentSpan>& spans) {
  markSegments(plot_, spans);
  replot_->request();
}

void TimePlot::setTimeRange(double t0, double t1) {
  userZoomed_ = false;
  plot_->xAxis->setRange(t0, t1 > t0 ? t1 : t0 + 1.0);
  replot_->request();
}

void TimePlot::clear() {
  for (int k = 0; k < 3; ++k)
    for (QCPGraph* g : {err_[k], up_[k], lo_[k], est_[k], tru_[k]}) g->data()->clear();
  readout_->setVisible(false);
  cursor_->setVisible(false);
  replot_->request();
}

void TimePlot::appendRows(const std::vector<HistoryRow>& rows) {
  if (rows.empty()) return;
  const int n = static_cast<int>(rows.size());
  QVector<double> t(n), v(n);
  for (int i = 0; i < n; ++i) t[i] = rows[i].t;
  for (int k = 0; k < 3; ++k) {
    const int s = first_ + k;
    const double sc = stateScale(s);
    auto fill = [&](QCPGraph* g, auto f) {
      for (int i = 0; i < n; ++i) v[i] = plotSafe(f(rows[i]) * sc);
      g->addData(t, v, true);
    };
    fill(err_[k], [s](const HistoryRow& r) { return r.est[s] - r.truth[s]; });
    fill(up_[k], [s](const HistoryRow& r) { return 3.0 * r.sigma[s]; });
    fill(lo_[k], [s](const HistoryRow& r) { return -3.0 * r.sigma[s]; });
    fill(est_[k], [s](const HistoryRow& r) { return r.est[s]; });
    fill(tru_[k], [s](const HistoryRow& r) { return r.truth[s]; });
  }
  if (!userZoomed_) {
    const double tEnd = rows.back().t;
    if (tEnd > plot_->xAxis->range().upper) plot_->xAxis->setRangeUpper(tEnd);
    rescaleValues();
  }
  replot_->request();
}

void TimePlot::setRows(const std::vector<HistoryRow>& rows) {
  clear();
  appendRows(rows);
  if (!rows.empty() && !userZoomed_) plot_->xAxis->setRange(rows.front().t, std::max(rows.back().t, rows.front().t + 1));
  replot_->request();
}

int TimePlot::pointCount() const { return err_[0]->data()->size(); }

void TimePlot::rescaleValues() {
  // The envelope starts wide (P0) and shrinks by orders of magnitude; fit the visible curves,
  // ignoring the first 2 % of the time axis so the initial sigma does not flatten the rest.
  const QCPRange xr = plot_->xAxis->range();
  const double from = xr.lower + 0.02 * xr.size();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (int k = 0; k < 3; ++k) {
    for (QCPGraph* g : {err_[k], up_[k], lo_[k], est_[k], tru_[k]}) {
      if (!g->visible()) continue;
      for (auto it = g->data()->findBegin(from, false); it != g->data()->constEnd(); ++it) {
        if (it->key > xr.upper) break;
        if (!std::isfinite(it->value)) continue;
        lo = std::min(lo, it->value);
        hi = std::max(hi, it->value);
      }
    }
  }
  if (!std::isfinite(lo)) return;
  const double pad = std::max(1e-12, 0.08 * (hi - lo));
  if (hi - lo < 1e-12) plot_->yAxis->setRange(lo - 1, hi + 1);
  else plot_->yAxis->setRange(lo - pad, hi + pad);
}

void TimePlot::updateReadout(double t) {
  if (pointCount() == 0) return;
  const bool errMode = mode_ == Mode::Error;
  QString text = tr("t = %1 s").arg(t, 0, 'f', 1);
  for (int k = 0; k < 3; ++k) {
    QCPGraph* g = errMode ? err_[k] : est_[k];
    auto it = g->data()->findBegin(t, true);
    if (it == g->data()->constEnd()) continue;
    QString line = QStringLiteral("\n%1 %2").arg(stateLabel(first_ + k)).arg(it->value, 0, 'g', 4);
    if (errMode) {
      auto s = up_[k]->data()->findBegin(t, true);
      if (s != up_[k]->data()->constEnd()) line += QStringLiteral("  (3σ %1)").arg(s->value, 0, 'g', 3);
    } else {
      auto s = tru_[k]->data()->findBegin(t, true);
      if (s != tru_[k]->data()->constEnd()) line += tr("  (truth %1)").arg(s->value, 0, 'g', 4);
    }
    text += line;
  }
  text += QStringLiteral("  %1").arg(stateUnitLabel(first_));
  readout_->setText(text);
  readout_->setVisible(true);
  cursor_->point1->setCoords(t, 0);
  cursor_->point2->setCoords(t, 1);
  cursor_->setVisible(true);
  replot_->request();
}

}  // namespace starcal::gui
