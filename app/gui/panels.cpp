// SPDX-License-Identifier: GPL-3.0-or-later
#include "panels.h"

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QStyle>
#include <QTableWidget>
#include <QVBoxLayout>

#include "observabilityplot.h"
#include "plotstyle.h"
#include "states.h"

namespace starcal::gui {

namespace {

QTableWidgetItem* cell(const QString& text, bool right = true) {
  auto* it = new QTableWidgetItem(text);
  it->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
  if (right) it->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return it;
}

QString fmt(double v, int prec = 4) { return std::isfinite(v) ? QString::number(v, 'g', prec) : QStringLiteral("—"); }

void compactTable(QTableWidget* t) {
  t->verticalHeader()->setVisible(false);
  t->verticalHeader()->setDefaultSectionSize(t->fontMetrics().height() + 6);
  t->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
  t->horizontalHeader()->setStretchLastSection(true);
  t->setEditTriggers(QAbstractItemView::NoEditTriggers);
  t->setAlternatingRowColors(true);
}

}  // namespace

ObservabilityPanel::ObservabilityPanel(QWidget* parent) : QWidget(parent) {
  plot_ = new ObservabilityPlot(this);
  table_ = new QTableWidget(kNumStates, 4, this);
  table_->setObjectName(QStringLiteral("predicted-sigma"));
  table_->setHorizontalHeaderLabels({tr("State"), tr("Unit"), tr("Predicted σ"), tr("Degree")});
  compactTable(table_);
  for (int i = 0; i < kNumStates; ++i) {
    table_->setItem(i, 0, cell(stateLabel(i), false));
    table_->setItem(i, 1, cell(stateUnitLabel(i), false));
    table_->setItem(i, 2, cell(QStringLiteral("—")));
    table_->setItem(i, 3, cell(QStringLiteral("—")));
  }
  table_->resizeColumnsToContents();
  checks_ = new QListWidget(this);
  checks_->setObjectName(QStringLiteral("plan-checks"));
  checks_->setWordWrap(true);
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  auto* right = new QWidget(this);
  auto* rl = new QVBoxLayout(right);
  rl->setContentsMargins(0, 0, 0, 0);
  rl->addWidget(new QLabel(tr("<b>Predicted final σ</b> (covariance only)"), right));
  rl->addWidget(table_, 3);
  rl->addWidget(new QLabel(tr("<b>Plan checks</b>"), right));
  rl->addWidget(checks_, 2);
  auto* split = new QSplitter(Qt::Horizontal, this);
  split->addWidget(plot_);
  split->addWidget(right);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 2);
  auto* lay = new QVBoxLayout(this);
  lay->addWidget(status_);
  lay->addWidget(split, 1);
  setFailed(tr("No analysis yet."));
}

void ObservabilityPanel::setComputing() { status_->setText(tr("Analysing the plan…")); }

void ObservabilityPanel::setFailed(const QString& why) {
  status_->setText(tr("<span style='color:#b00000'>Observability: %1</span>").arg(why.toHtmlEscaped()));
}

void ObservabilityPanel::setReport(const ObservabilityReport& r, const std::vector<SegmentSpan>& spans) {
  plot_->setReport(r, spans);
  for (int i = 0; i < kNumStates; ++i) {
    const double sig = r.finalSigma[i] * stateScale(i);
    table_->item(i, 2)->setText(r.finalSigma[i] > 0 ? fmt(sig) : QStringLiteral("—"));
    table_->item(i, 3)->setText(r.finalDegree[i] > 0 ? fmt(r.finalDegree[i], 3) : QStringLiteral("—"));
  }
  table_->resizeColumnsToContents();
  checks_->clear();
  for (const PlanCheck& c : r.checks) {
    QString text = QString::fromStdString(c.message);
    if (!c.fix.empty()) text += QStringLiteral("\n→ ") + QString::fromStdString(c.fix);
    if (c.segment >= 0) text = tr("Segment %1: ").arg(c.segment + 1) + text;
    auto* it = new QListWidgetItem(text, checks_);
    const QStyle::StandardPixmap icon = c.severity == "error"     ? QStyle::SP_MessageBoxCritical
                                        : c.severity == "warning" ? QStyle::SP_MessageBoxWarning
                                                                  : QStyle::SP_MessageBoxInformation;
    it->setIcon(style()->standardIcon(icon));
    it->setToolTip(QString::fromStdString(c.code));
  }
  if (r.checks.empty()) new QListWidgetItem(tr("No findings."), checks_);
  status_->setText(tr("Rank %1 of 15 at the end of the plan (%2 s), %3 weak direction(s).")
                       .arg(r.finalRank)
                       .arg(r.duration, 0, 'f', 0)
                       .arg(r.finalWeak.size()));
}

FinalTable::FinalTable(QWidget* parent) : QWidget(parent) {
  caption_ = new QLabel(tr("<b>Final estimates</b>"), this);
  // Fixed size (the width follows the widget in resizeEvent) and opaque: a new text then neither
  // re-lays out the window (the tab widget repaints whole on a layout request) nor repaints the
  // widgets under the label.
  caption_->setFixedHeight(caption_->sizeHint().height());
  caption_->setAutoFillBackground(true);
  table_ = new QTableWidget(kNumStates, 6, this);
  table_->setObjectName(QStringLiteral("final-estimates"));
  table_->setHorizontalHeaderLabels({tr("State"), tr("Estimate"), tr("Truth"), tr("Error"), tr("σ"), tr("Unit")});
  compactTable(table_);
  for (int i = 0; i < kNumStates; ++i) {
    table_->setItem(i, 0, cell(stateLabel(i), false));
    for (int c = 1; c < 5; ++c) table_->setItem(i, c, cell(QString()));
    table_->setItem(i, 5, cell(stateUnitLabel(i), false));
    for (int c = 1; c < 5; ++c) table_->item(i, c)->setText(QStringLiteral("-0.00000000"));  // width of a value
  }
  table_->resizeColumnsToContents();
  clear();
  auto* lay = new QVBoxLayout(this);
  lay->setContentsMargins(0, 0, 0, 0);
  lay->addWidget(caption_);
  lay->addWidget(table_);
}

void FinalTable::resizeEvent(QResizeEvent* e) {
  QWidget::resizeEvent(e);
  caption_->setFixedWidth(width());
}

void FinalTable::setRow(const HistoryRow& row) {
  // Live updates at most 4 times a second: 60 cell texts per update are not free.
  if (live_.isValid() && live_.elapsed() < 250) return;
  live_.start();
  apply(row);
}

void FinalTable::apply(const HistoryRow& row) {
  // No setUpdatesEnabled(false/true) around this: re-enabling updates repaints the whole table
  // with its frame and scroll bars, and, the table's frame not being opaque, the tab widget and
  // window under it. Qt's raster engine hands fills that tall to its thread pool, and on a busy
  // machine those hand-offs held the event loop for up to 150 ms. A cell's new text repaints the
  // cell only (the viewport is opaque).
  for (int i = 0; i < kNumStates; ++i) {
    const double k = stateScale(i);
    const double err = row.est[i] - row.truth[i];
    table_->item(i, 1)->setText(fmt(row.est[i] * k));
    table_->item(i, 2)->setText(fmt(row.truth[i] * k));
    table_->item(i, 3)->setText(fmt(err * k));
    table_->item(i, 4)->setText(fmt(row.sigma[i] * k));
    // Errors beyond 3 sigma stand out.
    table_->item(i, 3)->setForeground(std::abs(err) > 3 * row.sigma[i] ? QColor(190, 0, 0) : palette().color(QPalette::Text));
  }
  // The time goes into the caption (fixed height, so a new text never moves the table), not the
  // header: a header text of another width resizes the section and repaints the whole table.
  caption_->setText(tr("<b>Estimates at t = %1 s</b>").arg(row.t, 0, 'f', 0));
}

void FinalTable::setResult(const RunResult& r) {
  HistoryRow row;
  row.t = r.endTime;
  row.est = r.finalEst;
  row.truth = r.finalTruth;
  row.sigma = r.finalSigma;
  apply(row);
  live_.invalidate();
  table_->resizeColumnsToContents();
  caption_->setText(r.cancelled ? tr("<b>Estimates when stopped at t = %1 s</b>").arg(r.endTime, 0, 'f', 0)
                                : tr("<b>Final estimates (t = %1 s)</b>").arg(r.endTime, 0, 'f', 0));
}

void FinalTable::clear() {
  for (int i = 0; i < kNumStates; ++i)
    for (int c = 1; c < 5; ++c) table_->item(i, c)->setText(QString());
  caption_->setText(tr("<b>Final estimates</b>"));
}

RunPanel::RunPanel(QWidget* parent) : QWidget(parent) {
  start_ = new QPushButton(style()->standardIcon(QStyle::SP_MediaPlay), tr("Start"), this);
  start_->setObjectName(QStringLiteral("run-start"));
  pause_ = new QPushButton(style()->standardIcon(QStyle::SP_MediaPause), tr("Pause"), this);
  stop_ = new QPushButton(style()->standardIcon(QStyle::SP_MediaStop), tr("Stop"), this);
  speed_ = new QComboBox(this);
  speed_->setObjectName(QStringLiteral("run-speed"));
  for (double x : {1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1000.0}) speed_->addItem(QStringLiteral("×%1").arg(x), x);
  speed_->addItem(tr("as fast as possible"), 0.0);
  speed_->setCurrentIndex(speed_->count() - 1);
  seed_ = new QSpinBox(this);
  seed_->setRange(0, std::numeric_limits<int>::max());
  seed_->setValue(1);
  bar_ = new QProgressBar(this);
  bar_->setRange(0, 1000);
  bar_->setFormat(QStringLiteral("%p %"));
  // A flat chunk: the Fusion style draws the chunk's stripes with many lines, which Qt's raster
  // engine splits across its thread pool; on a busy machine each hand-off can hold the event loop.
  bar_->setStyleSheet(QStringLiteral("QProgressBar { border: 1px solid palette(mid); border-radius: 3px; text-align: center; }"
                                     "QProgressBar::chunk { background-color: palette(highlight); border-radius: 2px; }"));
  info_ = new QLabel(tr("Idle"), this);
  info_->setWordWrap(true);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(start_);
  buttons->addWidget(pause_);
  buttons->addWidget(stop_);
  auto* form = form_ = new QFormLayout;
  form->addRow(tr("Source"), new QLabel(tr("simulation"), this));
  form->addRow(tr("Speed"), speed_);
  form->addRow(tr("Seed"), seed_);
  auto* lay = new QVBoxLayout(this);
  lay->addLayout(buttons);
  lay->addLayout(form);
  lay->addWidget(bar_);
  lay->addWidget(info_);
  lay->addStretch(1);
  // Texts that change with the run state must not change size hints: a new hint re-lays out the
  // window, resizes every plot and so redraws them all at once.
  const int w = std::max(pause_->fontMetrics().horizontalAdvance(tr("Resume")), pause_->fontMetrics().horizontalAdvance(tr("Pause")));
  pause_->setMinimumWidth(w + pause_->iconSize().width() + 24);
  info_->setWordWrap(false);
  {
    const QFontMetrics fm = info_->fontMetrics();
    int iw = 0;
    for (const QString& t : {tr("Idle"), tr("Paused"), tr("Running")}) iw = std::max(iw, fm.horizontalAdvance(t));
    info_->setFixedSize(iw + 8, fm.height() + 4);  // fixed: a new text posts no layout request
  }
  connect(start_, &QPushButton::clicked, this, &RunPanel::startClicked);
  connect(pause_, &QPushButton::clicked, this, &RunPanel::pauseClicked);
  connect(stop_, &QPushButton::clicked, this, &RunPanel::stopClicked);
  connect(speed_, &QComboBox::currentIndexChanged, this, [this] { emit speedChanged(speed()); });
  setRunning(false, false);
}

double RunPanel::speed() const { return speed_->currentData().toDouble(); }
void RunPanel::setSpeed(double x) {
  const int i = speed_->findData(x);
  if (i >= 0) speed_->setCurrentIndex(i);
}
quint64 RunPanel::seed() const { return static_cast<quint64>(seed_->value()); }
void RunPanel::setSeed(quint64 s) { seed_->setValue(static_cast<int>(std::min<quint64>(s, INT32_MAX))); }

void RunPanel::setSourceWidget(QWidget* w) {
  QLayoutItem* old = form_->itemAt(0, QFormLayout::FieldRole);
  if (old && old->widget()) {
    QWidget* label = old->widget();
    form_->removeWidget(label);
    delete label;
  }
  w->setParent(this);
  form_->setWidget(0, QFormLayout::FieldRole, w);
}

void RunPanel::setPauseAvailable(bool available, const QString& why) {
  pauseAvailable_ = available;
  pause_->setToolTip(available ? QString() : why);
  pause_->setEnabled(running_ && pauseAvailable_);
}

void RunPanel::setRunning(bool running, bool paused) {
  running_ = running;
  start_->setEnabled(!running);
  pause_->setEnabled(running && pauseAvailable_);
  // setIcon re-lays out the button (and the window) even for the same icon: only on a change.
  const QString pauseText = paused ? tr("Resume") : tr("Pause");
  if (pause_->text() != pauseText) {
    pause_->setText(pauseText);
    pause_->setIcon(style()->standardIcon(paused ? QStyle::SP_MediaPlay : QStyle::SP_MediaPause));
  }
  stop_->setEnabled(running);
  seed_->setEnabled(!running);
  info_->setText(!running ? tr("Idle") : paused ? tr("Paused") : tr("Running"));
}

void RunPanel::setProgress(double fraction, double simTime, double duration, double secondsLeft) {
  // Value and text at most 4 times a second, and always at the end: QProgressBar::setValue
  // repaints synchronously, and under load one such repaint was seen to hold the event loop 65 ms.
  if (fraction < 1.0 && textClock_.isValid() && textClock_.elapsed() < 250) return;
  textClock_.start();
  bar_->setValue(static_cast<int>(std::lround(std::clamp(fraction, 0.0, 1.0) * 1000)));
  QString left = secondsLeft < 0 ? tr("—") : secondsLeft < 1 ? tr("< 1 s") : tr("%1 s").arg(secondsLeft, 0, 'f', 0);
  // In the bar's format (repaints only), not a label (a label's new text re-lays out the window).
  bar_->setFormat(tr("%p % — t = %1 / %2 s, time left %3").arg(simTime, 0, 'f', 0).arg(duration, 0, 'f', 0).arg(left));
}

}  // namespace starcal::gui
