// SPDX-License-Identifier: GPL-3.0-or-later
#include "montecarlowindow.h"

#include <qcustomplot.h>
#include <QComboBox>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <mutex>

#include "exports.h"
#include "plotstyle.h"
#include "states.h"
#include "verdict.h"

namespace starcal::gui {

void MonteCarloWorker::run(const Scenario& sc, int runs, int threads, quint64 seed) {
  try {
    MonteCarloOptions opt;
    opt.runs = runs;
    opt.threads = threads;
    opt.seed = seed;
    opt.cancel = &cancel;
    // Called from the engine's threads (serialised): signal at most every 40 ms.
    QElapsedTimer clock;
    clock.start();
    qint64 last = -1000;
    opt.progress = [&](int done, int total) {
      const qint64 now = clock.elapsed();
      if (now - last >= 40 || done == total) {
        last = now;
        emit progress(done, total);
      }
    };
    auto r = std::make_shared<MonteCarloResult>(runMonteCarlo(sc, opt));
    emit finished(r);
  } catch (const std::exception& e) {
    emit failed(QString::fromStdString(e.what()));
  }
}

MonteCarloWindow::MonteCarloWindow(QWidget* parent) : QWidget(parent, Qt::Window), worker_(new MonteCarloWorker) {
  setObjectName(QStringLiteral("monte-carlo"));
  setWindowTitle(tr("StarCal — Monte Carlo"));
  qRegisterMetaType<MonteCarloPtr>();
  startWorker();
  const QList<QHBoxLayout*> controls = buildControls();
  buildTable();
  QWidget* histBox = buildHistogram();
  auto* split = new QSplitter(Qt::Vertical, this);
  split->addWidget(table_);
  split->addWidget(histBox);
  split->setStretchFactor(0, 5);
  split->setStretchFactor(1, 3);
  auto* lay = new QVBoxLayout(this);
  for (QHBoxLayout* row : controls) lay->addLayout(row);
  lay->addWidget(status_);
  lay->addWidget(split, 1);
  connectControls();
  cancel_->setEnabled(false);
  export_->setEnabled(false);
  setScenario(Scenario::preset("paper-group1"));
  resize(920, 820);
}

void MonteCarloWindow::startWorker() {
  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
  thread_.setObjectName(QStringLiteral("starcal-montecarlo"));
  thread_.start();
}

QList<QHBoxLayout*> MonteCarloWindow::buildControls() {
  scenarioLabel_ = new QLabel(this);
  runs_ = new QSpinBox(this);
  runs_->setRange(2, 100000);
  runs_->setValue(100);
  threads_ = new QSpinBox(this);
  threads_->setRange(1, std::max(1, QThread::idealThreadCount() * 2));
  threads_->setValue(std::max(1, QThread::idealThreadCount()));
  seed_ = new QSpinBox(this);
  seed_->setRange(0, std::numeric_limits<int>::max());
  seed_->setValue(1);
  start_ = new QPushButton(tr("Run"), this);
  start_->setObjectName(QStringLiteral("mc-start"));
  cancel_ = new QPushButton(tr("Cancel"), this);
  export_ = new QPushButton(tr("Export CSV…"), this);
  bar_ = new QProgressBar(this);
  status_ = new QLabel(this);
  auto* form = new QHBoxLayout;
  form->addWidget(new QLabel(tr("Scenario"), this));
  form->addWidget(scenarioLabel_, 1);
  auto* params = new QHBoxLayout;
  params->addWidget(new QLabel(tr("Runs"), this));
  params->addWidget(runs_);
  params->addSpacing(12);
  params->addWidget(new QLabel(tr("Threads"), this));
  params->addWidget(threads_);
  params->addSpacing(12);
  params->addWidget(new QLabel(tr("Seed"), this));
  params->addWidget(seed_);
  params->addStretch(1);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(start_);
  buttons->addWidget(cancel_);
  buttons->addWidget(export_);
  buttons->addWidget(bar_, 1);
  return {form, params, buttons};
}

void MonteCarloWindow::buildTable() {
  table_ = new QTableWidget(kNumStates, 8, this);
  table_->setObjectName(QStringLiteral("mc-table"));
  table_->setHorizontalHeaderLabels(
      {tr("State"), tr("Unit"), tr("Mean error"), tr("Std"), tr("RMS"), tr("Filter σ"), tr("NEES"), tr("Within 3σ")});
  table_->verticalHeader()->setVisible(false);
  table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setAlternatingRowColors(true);
  for (int i = 0; i < kNumStates; ++i)
    for (int c = 0; c < 8; ++c) {
      auto* it = new QTableWidgetItem(c == 0 ? stateLabel(i) : c == 1 ? stateUnitLabel(i) : QString());
      it->setTextAlignment(c < 2 ? (Qt::AlignLeft | Qt::AlignVCenter) : (Qt::AlignRight | Qt::AlignVCenter));
      table_->setItem(rowOf(i), c, it);
    }
  table_->setToolTip(tr("NEES: mean of error²/σ² over the runs (1 when the filter's σ is right)."));
}

QWidget* MonteCarloWindow::buildHistogram() {
  histState_ = new QComboBox(this);
  for (int r = 0; r < kNumStates; ++r)
    for (int i = 0; i < kNumStates; ++i)
      if (rowOf(i) == r) histState_->addItem(QStringLiteral("%1 [%2]").arg(stateLabel(i), stateUnitLabel(i)), i);
  histState_->setCurrentIndex(rowOf(kAlpha));
  hist_ = new QCustomPlot(this);
  hist_->setObjectName(QStringLiteral("mc-histogram"));
  stylePlot(hist_);
  placeLegendOutside(hist_, hist_->legend, hist_->axisRect());
  hist_->setMinimumHeight(220);
  auto* histTop = new QHBoxLayout;
  histTop->addWidget(new QLabel(tr("Histogram of the final error of"), this));
  histTop->addWidget(histState_);
  histTop->addStretch(1);
  auto* histBox = new QWidget(this);
  auto* hl = new QVBoxLayout(histBox);
  hl->setContentsMargins(0, 0, 0, 0);
  hl->addLayout(histTop);
  hl->addWidget(hist_, 1);
  return histBox;
}

void MonteCarloWindow::connectControls() {
  connect(start_, &QPushButton::clicked, this, &MonteCarloWindow::start);
  connect(cancel_, &QPushButton::clicked, this, &MonteCarloWindow::cancel);
  connect(export_, &QPushButton::clicked, this, &MonteCarloWindow::exportCsv);
  connect(histState_, &QComboBox::currentIndexChanged, this,
          [this](int i) { showHistogram(histState_->itemData(i).toInt()); });
  connect(worker_, &MonteCarloWorker::progress, this, [this](int done, int total) {
    bar_->setMaximum(total);
    bar_->setValue(done);
    status_->setText(tr("%1 of %2 runs").arg(done).arg(total));
  });
  connect(worker_, &MonteCarloWorker::finished, this, [this](const MonteCarloPtr& r) {
    running_ = false;
    result_ = r;
    showResult(*r);
    start_->setEnabled(true);
    cancel_->setEnabled(false);
    export_->setEnabled(!r->errors.empty());
    emit finished();
  });
  connect(worker_, &MonteCarloWorker::failed, this, [this](const QString& m) {
    running_ = false;
    start_->setEnabled(true);
    cancel_->setEnabled(false);
    status_->setText(tr("<span style='color:#b00000'>Failed: %1</span>").arg(m.toHtmlEscaped()));
    emit finished();
  });
}

MonteCarloWindow::~MonteCarloWindow() {
  worker_->cancel = true;
  thread_.quit();
  thread_.wait();
}

void MonteCarloWindow::setScenario(const Scenario& sc) {
  sc_ = sc;
  scenarioLabel_->setText(
      QStringLiteral("%1 — %2").arg(QString::fromStdString(sc.name), QString::fromStdString(sc.description)));
  seed_->setValue(static_cast<int>(std::min<std::uint64_t>(sc.seed, INT32_MAX)));
}

void MonteCarloWindow::setRuns(int runs) { runs_->setValue(runs); }
void MonteCarloWindow::setThreads(int threads) { threads_->setValue(threads); }

void MonteCarloWindow::start() {
  if (running_) return;
  running_ = true;
  worker_->cancel = false;
  start_->setEnabled(false);
  cancel_->setEnabled(true);
  export_->setEnabled(false);
  bar_->setRange(0, runs_->value());
  bar_->setValue(0);
  status_->setText(tr("Running…"));
  MonteCarloWorker* w = worker_;
  const Scenario sc = sc_;
  const int runs = runs_->value(), threads = threads_->value();
  const quint64 seed = static_cast<quint64>(seed_->value());
  QMetaObject::invokeMethod(
      w, [w, sc, runs, threads, seed] { w->run(sc, runs, threads, seed); }, Qt::QueuedConnection);
}

void MonteCarloWindow::cancel() { worker_->cancel = true; }

int MonteCarloWindow::rowOf(int state) {
  if (state >= kAlpha) return state - kAlpha;
  if (state >= kEps) return state - kEps + 3;
  return state + 9;
}

QString MonteCarloWindow::statisticText(double value, double se) {
  if (!std::isfinite(value)) return QStringLiteral("—");
  if (!(se > 0) || !std::isfinite(se)) return QString::number(value, 'g', 4);  // one run: no spread known
  const int d = std::clamp(-static_cast<int>(std::floor(std::log10(se))), 0, 15);
  QString t = QString::number(value, 'f', d);
  if (t.startsWith(QLatin1Char('-')) && QString::number(0.0, 'f', d) == t.mid(1)) t.remove(0, 1);  // no "-0.00"
  return t;
}

void MonteCarloWindow::showResult(const MonteCarloResult& r) {
  // NEES of one state over N runs: N x NEES is chi-square with N degrees of freedom for a filter
  // whose sigma is right, so its 95 % band is [chi2(0.025, N), chi2(0.975, N)] / N (50 runs:
  // [0.65, 1.43]). A state outside it is flagged.
  const int n = static_cast<int>(r.errors.size());
  const double bandLo = n > 0 ? chi2Quantile(0.025, n) / n : 0.0, bandHi = n > 0 ? chi2Quantile(0.975, n) / n : 0.0;
  int outside = 0;
  for (int i = 0; i < kNumStates; ++i) {
    const StateStats& s = r.states[static_cast<std::size_t>(i)];
    const double k = stateScale(i);
    const int row = rowOf(i);
    // Digits the runs support: the mean to its standard error std / sqrt(n), std and RMS to theirs,
    // about value / sqrt(2 (n - 1)); the filter's sigma (an average of the filter's own numbers, not a
    // sample statistic) to two significant digits; NEES to 0.01 (its band's digits); the fraction
    // within 3 sigma in whole per cent (one run of 50 is 2 %).
    const double seMean = n >= 2 ? s.std * k / std::sqrt(static_cast<double>(n)) : 0.0;
    const double seStd = n >= 2 ? 1.0 / std::sqrt(2.0 * (n - 1)) : 0.0;
    table_->item(row, 2)->setText(statisticText(s.mean * k, seMean));
    table_->item(row, 3)->setText(statisticText(s.std * k, s.std * k * seStd));
    table_->item(row, 4)->setText(statisticText(s.rms * k, s.rms * k * seStd));
    const double sg = s.meanSigma * k;
    table_->item(row, 5)->setText(sg > 0 && std::isfinite(sg) ? QString::number(sg, 'f', uncertaintyDecimals(sg))
                                                              : QString::number(sg, 'g', 4));
    table_->item(row, 6)->setText(QString::number(s.nees, 'f', 2));
    table_->item(row, 7)->setText(QString::number(100.0 * s.within3Sigma, 'f', 0) + QStringLiteral(" %"));
    // Outside the band: the filter's sigma does not describe its error.
    const bool off = n >= 2 && (s.nees > bandHi || s.nees < bandLo);
    outside += off ? 1 : 0;
    table_->item(row, 6)->setForeground(off ? QColor(190, 0, 0) : palette().color(QPalette::Text));
    table_->item(row, 6)->setToolTip(
        off ? tr("outside the 95 % band [%1, %2] for %3 runs").arg(bandLo, 0, 'f', 2).arg(bandHi, 0, 'f', 2).arg(n)
            : QString());
  }
  table_->horizontalHeaderItem(6)->setText(n >= 2 ? tr("NEES [%1, %2]").arg(bandLo, 0, 'f', 2).arg(bandHi, 0, 'f', 2)
                                                  : tr("NEES"));
  status_->setText((r.cancelled ? tr("Cancelled after %1 runs") : tr("%1 runs")).arg(r.errors.size()) +
                   tr(", %1 thread(s), %2 s").arg(r.threads).arg(r.wallSeconds, 0, 'f', 1) +
                   (n >= 2 ? tr("; NEES 95 % band [%1, %2]: %3 state(s) outside")
                                 .arg(bandLo, 0, 'f', 2)
                                 .arg(bandHi, 0, 'f', 2)
                                 .arg(outside)
                           : QString()));
  showHistogram(histState_->currentData().toInt());
}

void MonteCarloWindow::showHistogram(int state) {
  hist_->clearPlottables();
  hist_->xAxis->setLabel(tr("final error %1 [%2]").arg(stateLabel(state), stateUnitLabel(state)));
  hist_->yAxis->setLabel(tr("runs"));
  if (!result_ || result_->errors.empty()) {
    hist_->replot(QCustomPlot::rpQueuedReplot);
    return;
  }
  const double k = stateScale(state);
  std::vector<double> e;
  for (const StateVec& v : result_->errors)
    if (std::isfinite(v[state])) e.push_back(v[state] * k);
  if (e.empty()) return;
  const auto [mn, mx] = std::minmax_element(e.begin(), e.end());
  const int bins = std::clamp(static_cast<int>(std::sqrt(static_cast<double>(e.size()))), 5, 60);
  const double lo = *mn, hi = *mx > *mn ? *mx : *mn + 1e-12;
  const double w = (hi - lo) / bins;
  QVector<double> keys(bins), counts(bins, 0.0);
  for (int b = 0; b < bins; ++b) keys[b] = lo + (b + 0.5) * w;
  for (double x : e) counts[std::clamp(static_cast<int>((x - lo) / w), 0, bins - 1)] += 1;
  auto* bars = new QCPBars(hist_->xAxis, hist_->yAxis);
  bars->setWidth(w * 0.95);
  bars->setData(keys, counts, true);
  bars->setBrush(QColor(31, 119, 180, 160));
  bars->setPen(QPen(QColor(31, 119, 180)));
  bars->setName(tr("runs"));
  // Normal density with the filter's mean sigma, scaled to counts.
  const double sigma = result_->states[static_cast<std::size_t>(state)].meanSigma * k;
  if (sigma > 0 && std::isfinite(sigma)) {
    QCPGraph* g = hist_->addGraph();
    g->setPen(QPen(QColor(214, 39, 40), 1.5));
    g->setName(tr("N(0, filter σ²)"));
    const double mean = 0.0, span = std::max(hi - lo, 8 * sigma), c = 0.5 * (hi + lo);
    QVector<double> x(200), y(200);
    for (int i = 0; i < 200; ++i) {
      x[i] = c - 0.5 * span + span * i / 199.0;
      const double z = (x[i] - mean) / sigma;
      y[i] = e.size() * w * std::exp(-0.5 * z * z) / (sigma * std::sqrt(2 * M_PI));
    }
    g->setData(x, y, true);
  }
  hist_->legend->setVisible(true);
  hist_->rescaleAxes();
  hist_->yAxis->setRangeLower(0);
  hist_->yAxis->setRangeUpper(hist_->yAxis->range().upper * 1.15);
  // Counts are whole runs: ticks on integers only.
  QSharedPointer<QCPAxisTickerFixed> whole(new QCPAxisTickerFixed);
  whole->setTickStep(1.0);
  whole->setScaleStrategy(QCPAxisTickerFixed::ssMultiples);
  hist_->yAxis->setTicker(whole);
  hist_->replot(QCustomPlot::rpQueuedReplot);
}

void MonteCarloWindow::exportCsv() {
  if (!result_) return;
  const QString path = QFileDialog::getSaveFileName(this, tr("Export Monte Carlo runs"),
                                                    QStringLiteral("montecarlo.csv"), tr("CSV files (*.csv)"));
  if (path.isEmpty()) return;
  QString err;
  if (!writeMonteCarloCsv(path, *result_, &err)) QMessageBox::warning(this, tr("Export failed"), err);
}

}  // namespace starcal::gui
