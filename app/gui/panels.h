// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file panels.h
/// Small compositions for the main window: the observability panel (degree plot, predicted
/// sigma per state, plan checks), the final-estimates table and the run-control panel.
#include <QElapsedTimer>
#include <QWidget>

#include "observabilitycontroller.h"
#include "session.h"

class QTableWidget;
class QListWidget;
class QLabel;
class QPushButton;
class QComboBox;
class QProgressBar;
class QSpinBox;
class QFormLayout;

namespace starcal::gui {

class ObservabilityPlot;

class ObservabilityPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ObservabilityPanel(QWidget* parent = nullptr);
  void setReport(const ObservabilityReport& r, const std::vector<SegmentSpan>& spans);
  void setComputing();
  void setFailed(const QString& why);
  ObservabilityPlot* plot() const { return plot_; }
  QTableWidget* table() const { return table_; }
  QListWidget* checks() const { return checks_; }

 private:
  ObservabilityPlot* plot_;
  QTableWidget* table_;
  QListWidget* checks_;
  QLabel* status_;
};

/// Final estimate, truth, error and sigma per state, in reporting units.
class FinalTable : public QWidget {
  Q_OBJECT
 public:
  explicit FinalTable(QWidget* parent = nullptr);
  void setResult(const RunResult& r);
  /// Live: the last history row of a run in progress.
  void setRow(const HistoryRow& row);
  void clear();
  QTableWidget* table() const { return table_; }

 protected:
  void resizeEvent(QResizeEvent* e) override;

 private:
  void apply(const HistoryRow& row);
  QTableWidget* table_;
  QLabel* caption_;
  QElapsedTimer live_;
};

/// Start / pause / resume / stop, speed, seed, progress with time left.
class RunPanel : public QWidget {
  Q_OBJECT
 public:
  explicit RunPanel(QWidget* parent = nullptr);
  /// x real time, 0 = as fast as possible.
  double speed() const;
  void setSpeed(double x);
  quint64 seed() const;
  void setSeed(quint64 s);
  void setRunning(bool running, bool paused);
  void setProgress(double fraction, double simTime, double duration, double secondsLeft);
  /// Replaces the "Source: simulation" text by a selector (the live panels' SourceSelector).
  void setSourceWidget(QWidget* w);
  /// Pause is not offered for some sources (a live device does not wait): disabled, with why.
  void setPauseAvailable(bool available, const QString& why);
  QPushButton* startButton() const { return start_; }
  QPushButton* pauseButton() const { return pause_; }
  QPushButton* stopButton() const { return stop_; }
  QComboBox* speedBox() const { return speed_; }

 signals:
  void startClicked();
  void pauseClicked();
  void stopClicked();
  void speedChanged(double x);

 private:
  QPushButton *start_, *pause_, *stop_;
  QComboBox* speed_;
  QSpinBox* seed_;
  QProgressBar* bar_;
  QLabel* info_;
  QElapsedTimer textClock_;
  QFormLayout* form_ = nullptr;
  bool pauseAvailable_ = true, running_ = false;
};

}  // namespace starcal::gui
