// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file observabilitycontroller.h
/// Recomputes analyzeObservability() in the background whenever the plan or scenario changes:
/// requests are debounced, run one at a time on a worker thread, and a result that an edit has
/// made stale is dropped.
#include <memory>

#include <QObject>
#include <QThread>
#include <QTimer>

#include "observability.h"

namespace starcal::gui {

using ObservabilityPtr = std::shared_ptr<const ObservabilityReport>;

class ObservabilityWorker : public QObject {
  Q_OBJECT
 public slots:
  void analyze(int generation, const starcal::Scenario& sc);
 signals:
  void done(int generation, starcal::gui::ObservabilityPtr report);
  void failed(int generation, const QString& message);
};

class ObservabilityController : public QObject {
  Q_OBJECT
 public:
  explicit ObservabilityController(QObject* parent = nullptr, int debounceMs = 400);
  ~ObservabilityController() override;
  /// True when the core was built with the analysis.
  static bool available();
  bool busy() const { return running_; }
  ObservabilityPtr last() const { return last_; }

 public slots:
  /// Schedules an analysis of sc (the newest request wins).
  void request(const starcal::Scenario& sc);

 signals:
  void computing();
  void reportReady(starcal::gui::ObservabilityPtr report);
  void failed(const QString& message);

 private:
  void launch();
  QThread thread_;
  ObservabilityWorker* worker_;
  QTimer debounce_;
  Scenario pending_;
  bool havePending_ = false, running_ = false;
  int generation_ = 0;
  ObservabilityPtr last_;
};

}  // namespace starcal::gui

Q_DECLARE_METATYPE(starcal::gui::ObservabilityPtr)
