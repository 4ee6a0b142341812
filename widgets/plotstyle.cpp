// SPDX-License-Identifier: GPL-3.0-or-later
#include "plotstyle.h"

#include <deque>

#include <qcustomplot.h>
#include <QFileInfo>
#include <QPainter>
#include <QSvgGenerator>

#include "plan.h"
#include "presentation.h"
#include "states.h"
#include "units.h"

namespace starcal::gui {

QColor axisColor(int k) {
  static const QColor c[3] = {QColor(0xd6, 0x27, 0x28), QColor(0x2c, 0xa0, 0x2c), QColor(0x1f, 0x77, 0xb4)};
  return c[((k % 3) + 3) % 3];
}

QString stateLabel(int i) {
  static const char* const base[5] = {"φ", "δV", "ε", "∇", "α"};
  static const char* const sub[2][3] = {{"E", "N", "U"}, {"x", "y", "z"}};
  if (i < 0 || i >= kNumStates) return QString();
  const int g = i / 3, k = i % 3;
  return QString::fromUtf8(base[g]) + QString::fromLatin1(sub[g < 2 ? 0 : 1][k]);
}

QString stateUnitLabel(int i) {
  const std::string_view u = stateUnit(i);
  if (u == "ug") return QString::fromUtf8("µg");  // files say "ug"; the screen can say µg
  return QString::fromUtf8(std::string(u).c_str());
}

QString groupTitle(int first) {
  switch (first / 3) {
    case 0: return QObject::tr("Attitude error φ");
    case 1: return QObject::tr("Velocity error δV");
    case 2: return QObject::tr("Gyro drift ε");
    case 3: return QObject::tr("Accelerometer bias ∇");
    case 4: return QObject::tr("Installation error α");
  }
  return QString();
}

namespace {

/// QCustomPlot::resizeEvent replots at once into paint buffers of the new size; at zero width or
/// height those are null pixmaps and every layer prints "QPainter::begin: Paint device returned
/// engine == 0" and "QCPLayer::drawToPaintBuffer() paint buffer returned inactive painter". That
/// happens when QWidget::grab() sends the pending resize of a tab page that was never shown (a
/// QStackedLayout sizes only the current page, so the page is still 100x30 and its splitter gives
/// the plot 0 px) and when a splitter pane is collapsed. An empty plot has nothing to draw: the
/// resize is not passed on, and the next resize to a real size sets the viewport and replots.
class EmptyResizeGuard : public QObject {
 public:
  explicit EmptyResizeGuard(QCustomPlot* plot) : QObject(plot) { plot->installEventFilter(this); }
  bool eventFilter(QObject* o, QEvent* e) override {
    return o == parent() && e->type() == QEvent::Resize && static_cast<QResizeEvent*>(e)->size().isEmpty();
  }
};

}  // namespace

void stylePlot(QCustomPlot* plot) {
  new EmptyResizeGuard(plot);
  // The presentation mode's fonts and pens, taken at every replot (presentation.h).
  QObject::connect(plot, &QCustomPlot::beforeReplot, plot, [plot] { applyPresentationStyle(plot); });
  plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  plot->axisRect()->setRangeDrag(Qt::Horizontal | Qt::Vertical);
  plot->axisRect()->setRangeZoom(Qt::Horizontal);
  plot->setNoAntialiasingOnDrag(true);
  // Antialiased polylines cost ~10x in the raster engine; data lines are drawn aliased.
  plot->setNotAntialiasedElements(QCP::aePlottables | QCP::aeItems | QCP::aeGrid | QCP::aeSubGrid | QCP::aeAxes |
                                  QCP::aeZeroLine | QCP::aeFills);
  plot->setPlottingHint(QCP::phCacheLabels, true);
  plot->setPlottingHint(QCP::phFastPolylines, true);
  QFont f = plot->font();
  f.setPointSizeF(std::max(7.0, f.pointSizeF() - 1));
  for (QCPAxis* a : {plot->xAxis, plot->yAxis}) {
    a->setTickLabelFont(f);
    a->setLabelFont(f);
    a->grid()->setSubGridVisible(false);
  }
  plot->legend->setFont(f);
  plot->legend->setBrush(QColor(255, 255, 255, 200));
  plot->legend->setRowSpacing(-3);
  plot->legend->setIconSize(18, 8);
  // Double click fits the data.
  QObject::connect(plot, &QCustomPlot::mouseDoubleClick, plot, [plot](QMouseEvent*) {
    plot->rescaleAxes(true);
    plot->replot(QCustomPlot::rpQueuedReplot);
  });
}

namespace {

/// Draws due plots one per event-loop pass, so a burst of requests (a batch touches every plot)
/// never blocks the loop for more than one replot.
class ReplotScheduler : public QObject {
 public:
  static ReplotScheduler& instance() {
    static ReplotScheduler* s = new ReplotScheduler;  // lives as long as the application
    return *s;
  }
  void enqueue(QCustomPlot* p) {
    for (const auto& q : queue_)
      if (q == p) return;
    queue_.push_back(p);
    if (!timer_.isActive()) timer_.start();
  }

 private:
  ReplotScheduler() {
    timer_.setObjectName(QStringLiteral("replot-scheduler"));
    timer_.setSingleShot(true);
    timer_.setInterval(0);
    QObject::connect(&timer_, &QTimer::timeout, this, [this] {
      while (!queue_.empty()) {
        QPointer<QCustomPlot> p = queue_.front();
        queue_.pop_front();
        if (!p || p->width() <= 0 || p->height() <= 0) continue;  // resizing replots it anyway
        p->replot(QCustomPlot::rpQueuedRefresh);                  // draws now, blits with the next paint
        break;
      }
      if (!queue_.empty()) timer_.start();
    });
  }
  std::deque<QPointer<QCustomPlot>> queue_;
  QTimer timer_;
};

}  // namespace

ReplotCoalescer::ReplotCoalescer(QCustomPlot* plot, int intervalMs) : QObject(plot), plot_(plot) {
  timer_.setObjectName(QStringLiteral("replot-coalescer"));
  timer_.setSingleShot(true);
  timer_.setInterval(intervalMs);
  connect(&timer_, &QTimer::timeout, this, [this] {
    if (!plot_) return;
    // A plot on a hidden tab is not drawn; it is replotted when it is shown.
    if (!plot_->isVisible()) {
      dirty_ = true;
      return;
    }
    dirty_ = false;
    ReplotScheduler::instance().enqueue(plot_);
  });
  plot->installEventFilter(this);
}

bool ReplotCoalescer::eventFilter(QObject* o, QEvent* e) {
  if (o == plot_ && e->type() == QEvent::Show && dirty_) {
    dirty_ = false;
    ReplotScheduler::instance().enqueue(plot_);
  }
  return false;
}

void ReplotCoalescer::request() {
  if (!timer_.isActive()) timer_.start();
}

void ReplotCoalescer::flush() {
  timer_.stop();
  if (!plot_) return;
  if (!plot_->isVisible()) {
    dirty_ = true;
    return;
  }
  ReplotScheduler::instance().enqueue(plot_);
}

void linkTimeAxes(const std::vector<QCustomPlot*>& plots) {
  for (QCustomPlot* a : plots)
    for (QCustomPlot* b : plots) {
      if (a == b) continue;
      QObject::connect(a->xAxis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), b, [b](const QCPRange& r) {
        const QCPRange cur = b->xAxis->range();
        if (cur.lower == r.lower && cur.upper == r.upper) return;
        b->xAxis->setRange(r);
        // Through the scheduler (one plot per event-loop pass): a growing run extends the time
        // range with every batch, and replotting all linked plots in one pass stalled the event
        // loop by 40-110 ms.
        ReplotScheduler::instance().enqueue(b);
      });
    }
}

void placeLegendOutside(QCustomPlot* plot, QCPLegend* legend, QCPAxisRect* rect, LegendSide side) {
  if (rect->insetLayout()->take(legend)) rect->insetLayout()->simplify();
  QCPLayoutGrid* grid = plot->plotLayout();
  int row = -1, col = -1;
  for (int r = 0; r < grid->rowCount() && row < 0; ++r)
    for (int c = 0; c < grid->columnCount(); ++c)
      if (grid->element(r, c) == rect) {
        row = r;
        col = c;
        break;
      }
  if (row < 0) return;  // not a cell of the plot layout: left where it is
  // The legend and a stretching filler share a cell: the legend keeps its minimum size. The cell
  // shares rect's margins (a margin group) on the sides along rect, so the legend starts where
  // the axes do.
  auto* holder = new QCPLayoutGrid;
  holder->setMargins(QMargins(0, 0, 0, 0));
  const QCP::MarginSides along = side == LegendSide::Below ? QCP::msLeft | QCP::msRight : QCP::msTop | QCP::msBottom;
  const QCP::MarginSide first = side == LegendSide::Below ? QCP::msLeft : QCP::msTop;
  QCPMarginGroup* group = rect->marginGroup(first);
  if (!group) {
    group = new QCPMarginGroup(plot);
    rect->setMarginGroup(along, group);
  }
  holder->setAutoMargins(along);
  holder->setMarginGroup(along, group);
  if (side == LegendSide::Below) {
    grid->insertRow(row + 1);
    grid->addElement(row + 1, col, holder);
    grid->setRowStretchFactor(row + 1, 0.001);
    holder->addElement(0, 0, legend);
    holder->addElement(0, 1, new QCPLayoutElement(plot));
    holder->setColumnStretchFactor(0, 0.001);
    holder->setColumnStretchFactor(1, 1);
  } else {
    grid->insertColumn(col + 1);
    grid->addElement(row, col + 1, holder);
    grid->setColumnStretchFactor(col + 1, 0.001);
    holder->addElement(0, 0, legend);
    holder->addElement(1, 0, new QCPLayoutElement(plot));
    holder->setRowStretchFactor(0, 0.001);
    holder->setRowStretchFactor(1, 1);
  }
  legend->setMargins(QMargins(4, 2, 4, 2));
}

void markSegments(QCustomPlot* plot, const std::vector<SegmentSpan>& spans, const QStringList& names) {
  for (int i = plot->itemCount() - 1; i >= 0; --i)
    if (plot->item(i)->objectName() == QLatin1String("segment-boundary") ||
        plot->item(i)->objectName() == QLatin1String("segment-name"))
      plot->removeItem(i);
  QFont small = plot->xAxis->tickLabelFont();
  for (std::size_t k = 0; k < spans.size() && k < std::size_t(names.size()); ++k) {
    if (names[int(k)].isEmpty()) continue;
    // Down the marker, just right of it, from the top of the axis rect.
    auto* t = new QCPItemText(plot);
    t->setObjectName(QStringLiteral("segment-name"));
    t->setText(names[int(k)]);
    t->setFont(small);
    t->setColor(QColor(90, 90, 90));
    t->setSelectable(false);
    t->setLayer(plot->layer("grid") ? "grid" : "main");
    t->setClipToAxisRect(true);
    t->position->setTypeX(QCPItemPosition::ptPlotCoords);
    t->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
    t->position->setCoords(spans[k].start, 0.0);
    t->setRotation(90);
    t->setPositionAlignment(Qt::AlignLeft | Qt::AlignBottom);
    t->setPadding(QMargins(4, 0, 0, 2));
  }
  QPen pen(QColor(120, 120, 120), 0, Qt::DashLine);
  for (std::size_t k = 0; k + 1 < spans.size(); ++k) {
    auto* line = new QCPItemStraightLine(plot);
    line->setObjectName(QStringLiteral("segment-boundary"));
    line->setPen(pen);
    line->setSelectable(false);
    line->setLayer(plot->layer("grid") ? "grid" : "main");
    line->point1->setCoords(spans[k].end, 0);
    line->point2->setCoords(spans[k].end, 1);
  }
}

QStringList segmentNames(const Plan& plan, const std::vector<SegmentSpan>& spans) {
  QStringList names;
  for (std::size_t k = 0; k < plan.segments.size(); ++k) {
    const Segment& s = plan.segments[k];
    if (s.type == SegmentType::Hold) {
      names << QString();
    } else if (!s.label.empty()) {
      names << QString::fromStdString(s.label);
    } else if (s.type == SegmentType::PointAt) {
      names << QStringLiteral("→ %1").arg(QString::fromStdString(s.star));
    } else {
      const double deg = k < spans.size() ? spans[k].angle / units::kDeg : 0.0;
      const QString axis =
          s.type == SegmentType::Rotate && !s.axisName.empty() ? QString::fromStdString(s.axisName) : QString();
      names << QStringLiteral("%1 %2%3°").arg(axis).arg(deg >= 0 ? "+" : "").arg(deg, 0, 'f', 0).trimmed();
    }
  }
  return names;
}

bool exportPlot(QCustomPlot* plot, const QString& path, int width, int height, QString* error) {
  const QString suffix = QFileInfo(path).suffix().toLower();
  const int w = width > 0 ? width : plot->width();
  const int h = height > 0 ? height : plot->height();
  bool ok = false;
  if (suffix == "png") {
    ok = plot->savePng(path, w, h, 1.0, -1, 96);
  } else if (suffix == "pdf") {
    ok = plot->savePdf(path, w, h, QCP::epNoCosmetic);
  } else if (suffix == "svg") {
    QSvgGenerator gen;
    gen.setFileName(path);
    gen.setSize(QSize(w, h));
    gen.setViewBox(QRect(0, 0, w, h));
    gen.setTitle(plot->objectName());
    QCPPainter painter;
    if (painter.begin(&gen)) {
      plot->toPainter(&painter, w, h);
      painter.end();
      ok = QFileInfo(path).size() > 0;
    }
  } else {
    if (error) *error = QObject::tr("%1: unknown format \"%2\" (expected png, pdf or svg)").arg(path, suffix);
    return false;
  }
  if (!ok && error) *error = QObject::tr("%1: could not write the file").arg(path);
  return ok;
}

}  // namespace starcal::gui
