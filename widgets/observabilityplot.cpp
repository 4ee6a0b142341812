// SPDX-License-Identifier: GPL-3.0-or-later
#include "observabilityplot.h"

#include <qcustomplot.h>
#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>

#include "plotstyle.h"

namespace starcal::gui {

ObservabilityPlot::ObservabilityPlot(QWidget* parent) : QWidget(parent) {
  plot_ = new QCustomPlot(this);
  plot_->setObjectName(QStringLiteral("observability-plot"));
  groupBox_ = new QComboBox(this);
  groupBox_->addItem(tr("All states"), -1);
  for (int g = 0; g < 5; ++g) groupBox_->addItem(groupTitle(3 * g), 3 * g);
  auto* top = new QHBoxLayout;
  top->addWidget(new QLabel(tr("Show:"), this));
  top->addWidget(groupBox_);
  top->addStretch(1);
  auto* lay = new QVBoxLayout(this);
  lay->setContentsMargins(0, 0, 0, 0);
  lay->addLayout(top);
  lay->addWidget(plot_, 1);
  stylePlot(plot_);
  replot_ = new ReplotCoalescer(plot_);
  plot_->plotLayout()->insertRow(0);
  plot_->plotLayout()->addElement(0, 0,
                                  new QCPTextElement(plot_, tr("Predicted observability degree"),
                                                     QFont(font().family(), font().pointSize(), QFont::Bold)));
  plot_->xAxis->setLabel(tr("time [s]"));
  plot_->yAxis->setLabel(tr("degree √(P0/P) [-]"));
  plot_->yAxis->setScaleType(QCPAxis::stLogarithmic);
  plot_->yAxis->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
  plot_->yAxis->setNumberFormat("eb");
  plot_->yAxis->setNumberPrecision(0);
  plot_->legend->setVisible(true);
  plot_->legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
  plot_->legend->setWrap(5);
  placeLegendOutside(plot_, plot_->legend, plot_->axisRect());
  plot_->installEventFilter(this);
  connect(groupBox_, &QComboBox::currentIndexChanged, this, [this](int i) {
    group_ = groupBox_->itemData(i).toInt();
    rebuild();
  });
}

void ObservabilityPlot::setReport(const ObservabilityReport& r, const std::vector<SegmentSpan>& spans,
                                  const QStringList& names) {
  report_ = r;
  markSegments(plot_, spans, names);
  rebuild();
}

void ObservabilityPlot::setGroup(int first) {
  const int idx = groupBox_->findData(first);
  if (idx >= 0) groupBox_->setCurrentIndex(idx);
}

int ObservabilityPlot::pointCount() const { return plot_->graphCount() ? plot_->graph(0)->data()->size() : 0; }

void ObservabilityPlot::rebuild() {
  plot_->clearGraphs();
  const int from = group_ < 0 ? 0 : group_, to = group_ < 0 ? kNumStates : group_ + 3;
  const int n = static_cast<int>(report_.curve.size());
  QVector<double> t(n), v(n);
  for (int i = 0; i < n; ++i) t[i] = report_.curve[i].t;
  for (int s = from; s < to; ++s) {
    QCPGraph* g = plot_->addGraph();
    // All states: one colour per group; one group: the axis colours. The component (x, y, z) is
    // also the line style (solid, dashed, dotted), so the three states of a group differ by more
    // than a shade, and in print.
    static const QColor groupColors[5] = {QColor(200, 30, 30), QColor(230, 130, 0), QColor(20, 140, 40),
                                          QColor(30, 80, 210), QColor(140, 40, 170)};
    static const Qt::PenStyle styles[3] = {Qt::SolidLine, Qt::DashLine, Qt::DotLine};
    const QColor col = group_ < 0 ? groupColors[s / 3] : axisColor(s % 3);
    g->setPen(QPen(col, 1.5, styles[s % 3]));
    g->setName(stateLabel(s));
    for (int i = 0; i < n; ++i) {
      const double d = report_.curve[i].degree[s];
      v[i] = d > 0 ? plotSafe(d) : std::numeric_limits<double>::quiet_NaN();
    }
    g->addData(t, v, true);
  }
  plot_->rescaleAxes();
  QCPRange yr = plot_->yAxis->range();
  plot_->yAxis->setRange(std::max(0.5, yr.lower * 0.8), std::max(10.0, yr.upper * 1.5));
  if (n == 0) plot_->xAxis->setRange(0, std::max(1.0, report_.duration));
  fitLegend();
  replot_->flush();
}

bool ObservabilityPlot::eventFilter(QObject* o, QEvent* e) {
  if (o == plot_ && e->type() == QEvent::Resize) fitLegend();  // the plot replots itself after this
  return QWidget::eventFilter(o, e);
}

void ObservabilityPlot::fitLegend() {
  // The axis rect's width as the plot lays it out: the widget less the axis margins of the last
  // layout (they change little with the width).
  const QMargins m = plot_->axisRect()->margins();
  const int avail = plot_->width() - m.left() - m.right() - 8;
  for (const int columns : {5, 3, 1}) {
    plot_->legend->setWrap(columns);
    plot_->legend->setFillOrder(QCPLayoutGrid::foColumnsFirst, true);
    if (plot_->legend->minimumOuterSizeHint().width() <= avail) break;
  }
}

}  // namespace starcal::gui
