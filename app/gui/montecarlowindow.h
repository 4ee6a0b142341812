// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file montecarlowindow.h
/// Monte Carlo window: runs, threads and seed; progress and cancel; a table laid out like the
/// paper's Table 2 (mean and standard deviation of the final error, the filter's mean sigma and
/// NEES beside each state); histograms of the final errors; CSV export. runMonteCarlo() runs on
/// a worker QThread (it spreads the runs over its own threads).
#include <atomic>
#include <memory>

#include <QThread>
#include <QWidget>

#include "montecarlo.h"

class QSpinBox;
class QPushButton;
class QProgressBar;
class QTableWidget;
class QComboBox;
class QHBoxLayout;
class QLabel;
class QCustomPlot;

namespace starcal::gui {

using MonteCarloPtr = std::shared_ptr<const MonteCarloResult>;

class MonteCarloWorker : public QObject {
  Q_OBJECT
 public:
  std::atomic<bool> cancel{false};
 public slots:
  void run(const starcal::Scenario& sc, int runs, int threads, quint64 seed);
 signals:
  void progress(int done, int total);
  void finished(starcal::gui::MonteCarloPtr r);
  void failed(const QString& message);
};

class MonteCarloWindow : public QWidget {
  Q_OBJECT
 public:
  explicit MonteCarloWindow(QWidget* parent = nullptr);
  ~MonteCarloWindow() override;
  void setScenario(const Scenario& sc);
  void setRuns(int runs);
  void setThreads(int threads);
  MonteCarloPtr result() const { return result_; }
  QTableWidget* table() const { return table_; }
  /// The table row of state i: alpha first (the result), then eps, nabla, phi and dV, as the
  /// final estimates table.
  static int rowOf(int state);
  /// A Monte Carlo statistic to the digit its standard error allows: the value rounded at the
  /// first significant digit of se (50 runs: a std to about 10 %, "0.020", not "0.01975").
  static QString statisticText(double value, double se);
  QCustomPlot* histogram() const { return hist_; }
  bool running() const { return running_; }

 public slots:
  void start();
  void cancel();
  void exportCsv();

 signals:
  void finished();

 private:
  /// The worker on its own thread.
  void startWorker();
  /// The scenario, runs, threads, seed, the buttons and the progress bar: the three rows.
  QList<QHBoxLayout*> buildControls();
  /// The statistics per state.
  void buildTable();
  /// The histogram of the final error of one state, with its choice of state.
  QWidget* buildHistogram();
  /// The buttons, the state of the histogram and the worker's progress, result and failure.
  void connectControls();
  void showResult(const MonteCarloResult& r);
  void showHistogram(int state);
  QThread thread_;
  MonteCarloWorker* worker_;
  Scenario sc_;
  MonteCarloPtr result_;
  bool running_ = false;
  QLabel* scenarioLabel_;
  QSpinBox *runs_, *threads_, *seed_;
  QPushButton *start_, *cancel_, *export_;
  QProgressBar* bar_;
  QLabel* status_;
  QTableWidget* table_;
  QComboBox* histState_;
  QCustomPlot* hist_;
};

}  // namespace starcal::gui

Q_DECLARE_METATYPE(starcal::gui::MonteCarloPtr)
