// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file designdialog.h
/// "Design plan...": the plan optimizer of core/design.h on a worker thread, with progress and
/// cancel; the result (or the refusal) is shown, and "Load into plan editor" hands the plan to
/// the caller (the main window makes it one undoable step of the plan editor).
#include <atomic>
#include <functional>
#include <memory>

#include <QDialog>
#include <QThread>

#include "design.h"
#include "scenario.h"

class QLineEdit;
class QComboBox;
class QDoubleSpinBox;
class QProgressBar;
class QPlainTextEdit;
class QPushButton;
class QLabel;

namespace starcal::gui {

/// The search on the dialog's worker thread (the worker-object pattern, as every long job of the
/// workbench): run() is invoked there, reports progress and its end by queued signals.
class DesignWorker : public QObject {
  Q_OBJECT
 public:
  void run(const Scenario& sc, DesignOptions opt);

 signals:
  void progressed(double fraction, QString what);
  void finished(std::shared_ptr<starcal::DesignResult> result, QString error);
};

class DesignDialog : public QDialog {
  Q_OBJECT
 public:
  /// sc: the scenario to design for (its site, time, sensor, noise, initial attitude).
  /// load: called on the GUI thread with the designed plan.
  DesignDialog(const Scenario& sc, std::function<void(const Plan&)> load, QWidget* parent = nullptr);
  ~DesignDialog() override;
  /// The last result (for tests and the scripted mode).
  const DesignResult* result() const { return result_.get(); }
  /// Starts the search with the current fields (as the Design button does).
  void startDesign();
  bool running() const { return running_; }

 signals:
  void finished(bool reached);

 private:
  void applyDefaults();
  void done(std::shared_ptr<DesignResult> r, QString error);
  Scenario sc_;
  std::function<void(const Plan&)> load_;
  QLineEdit *target_, *axes_;
  QComboBox* table_;
  QDoubleSpinBox *rate_, *accel_, *settle_, *duration_;
  QProgressBar* progress_;
  QLabel* status_;
  QPlainTextEdit* text_;
  QPushButton *designBtn_, *cancelBtn_, *loadBtn_;
  QThread thread_;
  DesignWorker* worker_;  ///< lives on thread_, deleted when it finishes
  bool running_ = false;
  std::atomic<bool> cancel_{false};
  std::shared_ptr<DesignResult> result_;
};

}  // namespace starcal::gui
Q_DECLARE_METATYPE(std::shared_ptr<starcal::DesignResult>)
