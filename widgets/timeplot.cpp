// SPDX-License-Identifier: GPL-3.0-or-later
#include "timeplot.h"

#include <qcustomplot.h>
#include <QEvent>
#include <QTimer>
#include <QVBoxLayout>

#include "plotstyle.h"
#include "states.h"

namespace starcal::gui {

namespace {
/// The converged view starts where every sigma of the group is within this factor of its final value.
constexpr double kConvergedSigmaFactor = 1.5;
/// ... and shows at least this fraction of the run.
constexpr double kConvergedMinFraction = 0.1;
}  // namespace

TimePlot::TimePlot(int firstState, QWidget* parent) : QWidget(parent), first_(firstState) {
  plot_ = new QCustomPlot(this);
  plot_->setObjectName(QStringLiteral("timeplot-%1").arg(firstState));
  auto* lay = new QVBoxLayout(this);
  lay->setContentsMargins(0, 0, 0, 0);
  lay->addWidget(plot_);
  stylePlot(plot_);
  replot_ = new ReplotCoalescer(plot_);
  plot_->axisRect()->setRangeDrag(Qt::Horizontal);
  plot_->axisRect()->setRangeZoom(Qt::Horizontal);

  for (int k = 0; k < 3; ++k) {
    const QColor c = axisColor(k);
    main_[k] = plot_->addGraph();  // graph(0) is the first state's main curve
    main_[k]->setPen(QPen(c, 1));
    up_[k] = plot_->addGraph();
    lo_[k] = plot_->addGraph();
    // Solid, lighter envelope: dashed polylines are slow to draw and clutter with three states.
    QPen envelope(c.lighter(150), 1);
    up_[k]->setPen(envelope);
    lo_[k]->setPen(envelope);
    tru_[k] = plot_->addGraph();
    tru_[k]->setPen(QPen(c.lighter(130), 1, Qt::DashLine));  // only drawn in estimate-vs-truth mode
    lo_[k]->removeFromLegend();
  }
  // Title and legend share the row above the axes: the legend never covers data.
  plot_->plotLayout()->insertRow(0);
  auto* top = new QCPLayoutGrid;
  plot_->plotLayout()->addElement(0, 0, top);
  plot_->plotLayout()->setRowStretchFactor(0, 0.001);
  title_ = new QCPTextElement(plot_, groupTitle(first_), QFont(font().family(), font().pointSize(), QFont::Bold));
  top->addElement(0, 0, title_);
  plot_->axisRect()->insetLayout()->take(plot_->legend);
  plot_->axisRect()->insetLayout()->simplify();
  top->addElement(0, 1, plot_->legend);
  top->setColumnStretchFactor(0, 1);
  top->setColumnStretchFactor(1, 0.001);
  top->setMargins(QMargins(0, 0, 0, 0));
  plot_->legend->setVisible(true);
  plot_->legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
  plot_->legend->setWrap(3);
  plot_->legend->setBorderPen(Qt::NoPen);
  plot_->legend->setMargins(QMargins(2, 0, 2, 0));
  plot_->legend->setSelectableParts(QCPLegend::spNone);
  plot_->xAxis->setLabel(tr("time [s]"));

  cursor_ = new QCPItemStraightLine(plot_);
  cursor_->setPen(QPen(QColor(90, 90, 90), 0, Qt::DotLine));
  cursor_->setVisible(false);
  plot_->installEventFilter(this);

  connect(plot_, &QCustomPlot::mouseMove, this, [this](QMouseEvent* e) {
    const double t = plot_->xAxis->pixelToCoord(e->position().x());
    updateReadout(t);
    emit cursorMoved(t);
  });
  connect(plot_, &QCustomPlot::mouseWheel, this, [this](QWheelEvent* e) {
    // Ctrl+wheel zooms the values, the wheel zooms time.
    const bool y = e->modifiers() & Qt::ControlModifier;
    plot_->axisRect()->setRangeZoom(y ? Qt::Vertical : Qt::Horizontal);
    (y ? userY_ : userZoomed_) = true;
  });
  connect(plot_, &QCustomPlot::mousePress, this, [this](QMouseEvent* e) {
    if (!plot_->axisRect()->rect().contains(e->position().toPoint())) return;
    if (e->modifiers() & Qt::ShiftModifier) {  // box zoom
      plot_->setSelectionRectMode(QCP::srmZoom);
      userZoomed_ = userY_ = true;
    } else if (e->modifiers() & Qt::ControlModifier) {
      plot_->axisRect()->setRangeDrag(Qt::Vertical);
      userY_ = true;
    } else {
      plot_->axisRect()->setRangeDrag(Qt::Horizontal);
      userZoomed_ = true;
    }
  });
  connect(plot_, &QCustomPlot::mouseRelease, this, [this] {
    // After QCustomPlot has finished the box (it reads the mode when the box ends).
    QTimer::singleShot(0, this, [this] { plot_->setSelectionRectMode(QCP::srmNone); });
  });
  connect(plot_, &QCustomPlot::mouseDoubleClick, this, [this] {
    // Fit: the data's time range and the values after the start-up (stylePlot's fit includes t = 0).
    userZoomed_ = userY_ = false;
    converged_ = false;
    if (!rows_.empty()) {
      settingRange_ = true;
      plot_->xAxis->setRange(rows_.front().t, std::max(rows_.back().t, rows_.front().t + 1));
      settingRange_ = false;
    }
    rescaleValues();
    replot_->request();
  });
  connect(plot_, &QCustomPlot::legendClick, this,
          [this](QCPLegend*, QCPAbstractLegendItem* item, QMouseEvent*) { legendClicked(item); });
  // The values refit to the visible time range (a pan, a zoom, a linked plot) until zoomed by hand.
  connect(plot_->xAxis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), this, [this] {
    if (!userY_ && !settingRange_) rescaleValues();
  });
  applyMode();
}

QString TimePlot::title() const { return groupTitle(first_); }

TimePlot::Mode TimePlot::shownMode() const { return hasTruth_ ? mode_ : Mode::Estimate; }

void TimePlot::setMode(Mode m) {
  if (m == mode_) return;
  mode_ = m;
  applyMode();
}

void TimePlot::applyMode() {
  const Mode m = shownMode();
  const QString unit = stateUnitLabel(first_);
  for (int k = 0; k < 3; ++k) {
    const QString name = stateLabel(first_ + k);
    switch (m) {
      case Mode::Error:
        main_[k]->setName(tr("%1 error").arg(name));
        up_[k]->setName(tr("±3σ %1").arg(name));
        break;
      case Mode::EstimateTruth: main_[k]->setName(tr("%1 estimate").arg(name)); break;
      case Mode::Normalized:
        main_[k]->setName(tr("%1 error/σ").arg(name));
        up_[k]->setName(tr("±3 (%1)").arg(name));
        break;
      case Mode::LogError:
        main_[k]->setName(tr("|%1 error|").arg(name));
        up_[k]->setName(tr("3σ %1").arg(name));
        break;
      case Mode::Estimate:
        main_[k]->setName(tr("%1 estimate").arg(name));
        up_[k]->setName(tr("±3σ %1").arg(name));
        break;
    }
    tru_[k]->setName(tr("%1 truth").arg(name));
  }
  plot_->legend->clearItems();
  for (int k = 0; k < 3; ++k) main_[k]->addToLegend();
  for (int k = 0; k < 3; ++k) (m == Mode::EstimateTruth ? tru_[k] : up_[k])->addToLegend();
  switch (m) {
    case Mode::Error: plot_->yAxis->setLabel(tr("error [%1]").arg(unit)); break;
    case Mode::EstimateTruth: plot_->yAxis->setLabel(tr("value [%1]").arg(unit)); break;
    case Mode::Normalized: plot_->yAxis->setLabel(tr("error / σ")); break;
    case Mode::LogError: plot_->yAxis->setLabel(tr("|error|, σ [%1]").arg(unit)); break;
    case Mode::Estimate: plot_->yAxis->setLabel(tr("estimate [%1]").arg(unit)); break;
  }
  const bool log = m == Mode::LogError;
  if (log != (plot_->yAxis->scaleType() == QCPAxis::stLogarithmic)) {
    plot_->yAxis->setScaleType(log ? QCPAxis::stLogarithmic : QCPAxis::stLinear);
    if (log)
      plot_->yAxis->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
    else
      plot_->yAxis->setTicker(QSharedPointer<QCPAxisTicker>(new QCPAxisTicker));
  }
  for (int k = 0; k < 3; ++k)
    for (QCPGraph* g : {main_[k], up_[k], lo_[k], tru_[k]}) g->data()->clear();
  fillGraphs(rows_, 0);
  updateVisibility();
  userY_ = false;
  if (converged_)
    applyConvergedRange();
  else
    rescaleValues();
  replot_->flush();
}

void TimePlot::updateVisibility() {
  const Mode m = shownMode();
  const bool env = m != Mode::EstimateTruth;
  for (int k = 0; k < 3; ++k) {
    main_[k]->setVisible(!hiddenMain_[k]);
    up_[k]->setVisible(env && !hiddenEnv_[k]);
    lo_[k]->setVisible(env && m != Mode::LogError && !hiddenEnv_[k]);
    tru_[k]->setVisible(!env && !hiddenEnv_[k]);
  }
  for (int i = 0; i < plot_->legend->itemCount(); ++i) {
    auto* it = qobject_cast<QCPPlottableLegendItem*>(plot_->legend->item(i));
    if (it) it->setTextColor(it->plottable()->visible() ? Qt::black : QColor(160, 160, 160));
  }
}

void TimePlot::legendClicked(QCPAbstractLegendItem* item) {
  auto* pi = qobject_cast<QCPPlottableLegendItem*>(item);
  if (!pi) return;
  for (int k = 0; k < 3; ++k) {
    if (pi->plottable() == main_[k])
      hiddenMain_[k] = !hiddenMain_[k];
    else if (pi->plottable() == up_[k] || pi->plottable() == tru_[k])
      hiddenEnv_[k] = !hiddenEnv_[k];
  }
  updateVisibility();
  if (!userY_) rescaleValues();
  replot_->request();
}

void TimePlot::setConvergedView(bool on) {
  converged_ = on;
  if (on)
    applyConvergedRange();
  else if (!rows_.empty()) {
    userZoomed_ = userY_ = false;
    settingRange_ = true;
    plot_->xAxis->setRange(rows_.front().t, std::max(rows_.back().t, rows_.front().t + 1));
    settingRange_ = false;
    rescaleValues();
  }
  replot_->request();
}

void TimePlot::applyConvergedRange() {
  if (rows_.size() < 2) return;
  const HistoryRow& last = rows_.back();
  const double t0 = rows_.front().t, t1 = last.t;
  // Walk back while every sigma of the group stays within the factor of its final value.
  std::size_t i = rows_.size() - 1;
  while (i > 0) {
    bool within = true;
    for (int k = 0; k < 3; ++k) {
      const int s = first_ + k;
      if (!(rows_[i - 1].sigma[s] <= kConvergedSigmaFactor * last.sigma[s])) within = false;
    }
    if (!within) break;
    --i;
  }
  double from = std::min(rows_[i].t, t1 - kConvergedMinFraction * (t1 - t0));
  from = std::max(from, t0);
  userZoomed_ = true;  // appended rows do not reset the time axis
  userY_ = false;
  settingRange_ = true;
  plot_->xAxis->setRange(from, std::max(t1, from + 1e-3));
  settingRange_ = false;
  rescaleValues();
}

void TimePlot::setSpans(const std::vector<SegmentSpan>& spans) {
  markSegments(plot_, spans);
  replot_->request();
}

void TimePlot::setTimeRange(double t0, double t1) {
  userZoomed_ = false;
  userY_ = false;
  plot_->xAxis->setRange(t0, t1 > t0 ? t1 : t0 + 1.0);
  replot_->request();
}

void TimePlot::clear() {
  for (int k = 0; k < 3; ++k)
    for (QCPGraph* g : {main_[k], up_[k], lo_[k], tru_[k]}) g->data()->clear();
  rows_.clear();
  cursor_->setVisible(false);
  plot_->xAxis->setLabel(tr("time [s]"));
  if (!hasTruth_) {
    hasTruth_ = true;
    applyMode();
  }
  replot_->request();
}

void TimePlot::fillGraphs(const std::vector<HistoryRow>& rows, std::size_t from) {
  if (from >= rows.size()) return;
  const int n = static_cast<int>(rows.size() - from);
  QVector<double> t(n), v(n);
  for (int i = 0; i < n; ++i) t[i] = rows[from + i].t;
  const Mode m = shownMode();
  for (int k = 0; k < 3; ++k) {
    const int s = first_ + k;
    const double sc = stateScale(s);
    auto fill = [&](QCPGraph* g, auto f) {
      for (int i = 0; i < n; ++i) v[i] = plotSafe(f(rows[from + i]));
      g->addData(t, v, true);
    };
    switch (m) {
      case Mode::Error:
        fill(main_[k], [&](const HistoryRow& r) { return (r.est[s] - r.truth[s]) * sc; });
        fill(up_[k], [&](const HistoryRow& r) { return 3.0 * r.sigma[s] * sc; });
        fill(lo_[k], [&](const HistoryRow& r) { return -3.0 * r.sigma[s] * sc; });
        break;
      case Mode::EstimateTruth:
        fill(main_[k], [&](const HistoryRow& r) { return r.est[s] * sc; });
        fill(tru_[k], [&](const HistoryRow& r) { return r.truth[s] * sc; });
        break;
      case Mode::Normalized:
        fill(main_[k],
             [&](const HistoryRow& r) { return r.sigma[s] > 0 ? (r.est[s] - r.truth[s]) / r.sigma[s] : NAN; });
        fill(up_[k], [](const HistoryRow&) { return 3.0; });
        fill(lo_[k], [](const HistoryRow&) { return -3.0; });
        break;
      case Mode::LogError:
        fill(main_[k], [&](const HistoryRow& r) {
          const double e = std::abs(r.est[s] - r.truth[s]) * sc;
          return e > 0 ? e : NAN;
        });
        fill(up_[k], [&](const HistoryRow& r) { return 3.0 * r.sigma[s] * sc; });
        break;
      case Mode::Estimate:
        fill(main_[k], [&](const HistoryRow& r) { return r.est[s] * sc; });
        fill(up_[k], [&](const HistoryRow& r) { return (r.est[s] + 3.0 * r.sigma[s]) * sc; });
        fill(lo_[k], [&](const HistoryRow& r) { return (r.est[s] - 3.0 * r.sigma[s]) * sc; });
        break;
    }
  }
}

void TimePlot::appendRows(const std::vector<HistoryRow>& rows) {
  if (rows.empty()) return;
  // Data without truth (a replay or live feed that sends none) carry NaN truth: the estimate
  // with its band is then the only view, and nothing mentions truth.
  if (hasTruth_ && !std::isfinite(rows.front().truth[first_])) {
    hasTruth_ = false;
    rows_.insert(rows_.end(), rows.begin(), rows.end());
    applyMode();
  } else {
    const std::size_t from = rows_.size();
    rows_.insert(rows_.end(), rows.begin(), rows.end());
    fillGraphs(rows_, from);
  }
  if (converged_) {
    applyConvergedRange();
  } else if (!userZoomed_) {
    const double tEnd = rows.back().t;
    if (tEnd > plot_->xAxis->range().upper) {
      settingRange_ = true;
      plot_->xAxis->setRangeUpper(tEnd);
      settingRange_ = false;
    }
    if (!userY_) rescaleValues();
  } else if (!userY_) {
    rescaleValues();
  }
  replot_->request();
}

void TimePlot::setRows(const std::vector<HistoryRow>& rows) {
  clear();
  appendRows(rows);
  if (!rows.empty() && !userZoomed_ && !converged_) {
    settingRange_ = true;
    plot_->xAxis->setRange(rows.front().t, std::max(rows.back().t, rows.front().t + 1));
    settingRange_ = false;
    rescaleValues();
  }
  replot_->request();
}

int TimePlot::pointCount() const { return static_cast<int>(rows_.size()); }

void TimePlot::fitValues() {
  userY_ = false;
  rescaleValues();
  replot_->request();
}

void TimePlot::rescaleValues() {
  // The envelope starts wide (P0) and shrinks by orders of magnitude: fit the visible curves,
  // ignoring the first 2 % of the run when the view starts at its beginning, so the initial
  // sigma does not flatten the rest.
  const QCPRange xr = plot_->xAxis->range();
  double from = xr.lower;
  if (!rows_.empty()) {
    const double t0 = rows_.front().t, t1 = rows_.back().t;
    if (xr.lower <= t0 + 0.02 * (t1 - t0)) from = std::max(from, t0 + 0.02 * std::max(t1 - t0, xr.size()));
  }
  const bool log = plot_->yAxis->scaleType() == QCPAxis::stLogarithmic;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (int k = 0; k < 3; ++k) {
    for (QCPGraph* g : {main_[k], up_[k], lo_[k], tru_[k]}) {
      if (!g->visible()) continue;
      for (auto it = g->data()->findBegin(from, false); it != g->data()->constEnd(); ++it) {
        if (it->key > xr.upper) break;
        if (!std::isfinite(it->value) || (log && !(it->value > 0))) continue;
        lo = std::min(lo, it->value);
        hi = std::max(hi, it->value);
      }
    }
  }
  if (!std::isfinite(lo)) return;
  if (log) {
    plot_->yAxis->setRange(lo / 1.5, hi * 1.5);
    return;
  }
  const double pad = std::max(1e-12, 0.08 * (hi - lo));
  if (hi - lo < 1e-12)
    plot_->yAxis->setRange(lo - 1, hi + 1);
  else
    plot_->yAxis->setRange(lo - pad, hi + pad);
}

double TimePlot::bandFraction(int k) const {
  const Mode m = shownMode();
  if (rows_.empty() || k < 0 || k > 2 || (m != Mode::Error && m != Mode::Estimate)) return 0.0;
  const double band = 6.0 * rows_.back().sigma[first_ + k] * stateScale(first_ + k);
  const double h = plot_->yAxis->range().size();
  return h > 0 ? band / h : 0.0;
}

bool TimePlot::eventFilter(QObject* o, QEvent* e) {
  if (o == plot_ && e->type() == QEvent::Leave && cursor_->visible()) {
    cursor_->setVisible(false);
    plot_->xAxis->setLabel(tr("time [s]"));
    replot_->request();
  }
  return QWidget::eventFilter(o, e);
}

void TimePlot::updateReadout(double t) {
  if (rows_.empty()) return;
  // The readout goes in the time axis' label: it never covers a trace.
  const Mode m = shownMode();
  QString text = tr("t = %1 s").arg(t, 0, 'f', 1);
  for (int k = 0; k < 3; ++k) {
    auto it = main_[k]->data()->findBegin(t, true);
    if (it == main_[k]->data()->constEnd()) continue;
    QString line = QStringLiteral("   %1 %2").arg(stateLabel(first_ + k)).arg(it->value, 0, 'g', 4);
    if (m == Mode::Error || m == Mode::Estimate || m == Mode::LogError) {
      auto s =
          std::lower_bound(rows_.begin(), rows_.end(), it->key, [](const HistoryRow& r, double x) { return r.t < x; });
      if (s != rows_.end())
        line += QStringLiteral(" (3σ %1)").arg(3.0 * s->sigma[first_ + k] * stateScale(first_ + k), 0, 'g', 3);
    } else if (m == Mode::EstimateTruth) {
      auto s = tru_[k]->data()->findBegin(t, true);
      if (s != tru_[k]->data()->constEnd()) line += tr(" (truth %1)").arg(s->value, 0, 'g', 4);
    }
    text += line;
  }
  if (m != Mode::Normalized) text += QStringLiteral("  %1").arg(stateUnitLabel(first_));
  plot_->xAxis->setLabel(text);
  cursor_->point1->setCoords(t, 0);
  cursor_->point2->setCoords(t, 1);
  cursor_->setVisible(true);
  replot_->request();
}

}  // namespace starcal::gui
