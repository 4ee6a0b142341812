// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file noisedialog.h
/// Run > "IMU noise...": the IMU's noise from a static log (core/noise/imu_noise.h, issue 25). A
/// worker object on a QThread reads and analyses the log (any layout `import` reads, or a
/// recording) with progress and cancel; the dialog draws the Allan deviation of the gyros and
/// the accelerometers on log-log axes with error bars and the fitted slopes (AllanPlot), lists
/// the fitted terms (or "not seen") and the warnings, and "Use in scenario" hands the fitted
/// figures to the caller, which makes them one undoable step of the scenario form
/// (UseNoiseCommand).
#include <atomic>
#include <functional>
#include <memory>

#include <QDialog>
#include <QThread>
#include <QUndoCommand>

#include "noise/imu_noise.h"
#include "scenario.h"

class QComboBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace starcal::gui {

class AllanPlot;
class ScenarioForm;

using NoiseReportPtr = std::shared_ptr<const noise::NoiseReport>;

/// Reads and analyses a log on the dialog's worker thread (worker-object pattern).
class NoiseWorker : public QObject {
  Q_OBJECT
 public:
  explicit NoiseWorker(const std::atomic<bool>* cancel) : cancel_(cancel) {}
 public slots:
  /// format, columns, axes: as `starcal-cli noise --imu-format/--imu-columns/--imu-axes`.
  void analyze(const QString& path, const QString& format, const QString& columns, const QString& axes);
 signals:
  void progress(double fraction);
  /// The report, or null and the error.
  void finished(starcal::gui::NoiseReportPtr report, const QString& error);

 private:
  const std::atomic<bool>* cancel_;
};

/// The noise keys of the scenario form replaced by the fitted ones, as one undo step. Only the
/// six keys withFittedNoise fills change; the rest of the form stays as it is then.
class UseNoiseCommand : public QUndoCommand {
 public:
  /// changed: called after each redo and undo (the window marks the scenario modified).
  UseNoiseCommand(ScenarioForm* form, const ImuConfig& fitted, std::function<void()> changed, const QString& text);
  void redo() override;
  void undo() override;

 private:
  void apply(const ImuConfig& c);
  ScenarioForm* form_;
  ImuConfig before_, after_;
  std::function<void()> changed_;
};

class NoiseDialog : public QDialog {
  Q_OBJECT
 public:
  /// current: the scenario to put the figures into (read when "Use in scenario" is pressed);
  /// use: called with the fitted scenario.
  NoiseDialog(std::function<Scenario()> current, std::function<void(const Scenario&)> use, QWidget* parent = nullptr);
  ~NoiseDialog() override;
  void setFile(const QString& path);
  void setAxes(const QString& map);
  /// Starts the analysis with the current fields (as the Analyse button does).
  void start();
  bool running() const { return running_; }
  const noise::NoiseReport* report() const { return report_.get(); }
  QTableWidget* table() const { return table_; }
  AllanPlot* gyroPlot() const { return gyroPlot_; }
  AllanPlot* accelPlot() const { return accelPlot_; }
  QPushButton* useButton() const { return useBtn_; }
  /// Presses "Use in scenario" (tests, the scripted mode).
  void useInScenario();

 signals:
  void finished(bool ok);
  void analyzeRequested(const QString& path, const QString& format, const QString& columns, const QString& axes);

 private:
  void done(NoiseReportPtr r, const QString& error);
  void showReport();
  void fitTable();
  QLineEdit *file_, *columns_, *axes_;
  QComboBox* format_;
  QProgressBar* progress_;
  QLabel* status_;
  AllanPlot *gyroPlot_, *accelPlot_;
  QTableWidget* table_;
  QPlainTextEdit* warnings_;
  QPushButton *analyzeBtn_, *cancelBtn_, *useBtn_, *saveBtn_;
  std::function<Scenario()> current_;
  std::function<void(const Scenario&)> use_;
  QThread thread_;
  std::atomic<bool> cancel_{false};
  bool running_ = false;
  NoiseReportPtr report_;
};

}  // namespace starcal::gui
