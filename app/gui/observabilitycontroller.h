// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file observabilitycontroller.h
/// Recomputes analyzeObservability() in the background whenever the plan or scenario changes:
/// requests are debounced, run one at a time on a worker thread, and a result that an edit has
/// made stale is dropped.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <QObject>
#include <QThread>
#include <QTimer>

#include "observability.h"

namespace starcal::gui {

using ObservabilityPtr = std::shared_ptr<const ObservabilityReport>;

/// What-if of a plan (the covariance-only prediction, no checks): the predicted final 1-sigma of
/// the plan, of the plan with each segment removed in turn (holds taken as durations, so that a
/// removed segment gives back its time), and of another plan in the same scenario.
struct WhatIfReport {
  StateVec base = StateVec::Zero();  ///< SI
  double baseDuration = 0.0;         ///< s
  struct Removal {
    int segment = 0;        ///< 0-based index in the plan
    double duration = 0.0;  ///< s the segment takes
    bool valid = false;     ///< false: the plan without it is not a plan (error says why)
    std::string error;
    StateVec sigma = StateVec::Zero();
  };
  std::vector<Removal> without;
  bool hasOther = false;
  std::string otherName, otherError;  ///< otherError non-empty: the other plan could not be analysed
  StateVec other = StateVec::Zero();
  double otherDuration = 0.0;
};
using WhatIfPtr = std::shared_ptr<const WhatIfReport>;

/// sc: a runnable scenario (point_at resolved). other: a plan to compare with (its point_at
/// segments are resolved in sc's sky). Throws only when sc itself cannot be analysed.
WhatIfReport computeWhatIf(const Scenario& sc, const std::optional<Plan>& other = std::nullopt,
                           const std::string& otherName = std::string());
/// The state whose final sigma grows most without the removal (eps, nabla, alpha only), and the
/// ratio sigma_without / sigma_plan; -1 when nothing is known.
int worstGrowth(const StateVec& base, const StateVec& without, double* ratio);

class ObservabilityWorker : public QObject {
  Q_OBJECT
 public slots:
  void analyze(int generation, const starcal::Scenario& sc);
 signals:
  void done(int generation, starcal::gui::ObservabilityPtr report);
  void failed(int generation, const QString& message);
};

/// Runs computeWhatIf on its own thread, debounced, the newest request winning.
class WhatIfController : public QObject {
  Q_OBJECT
 public:
  explicit WhatIfController(QObject* parent = nullptr, int debounceMs = 600);
  ~WhatIfController() override;
  bool busy() const { return running_ || havePending_; }
  WhatIfPtr last() const { return last_; }
  void request(const Scenario& sc, const std::optional<Plan>& other, const std::string& otherName);
 signals:
  void ready(starcal::gui::WhatIfPtr report);
  void failed(const QString& message);

 private:
  void launch();
  QThread thread_;
  QObject* worker_;
  QTimer debounce_;
  Scenario pending_;
  std::optional<Plan> other_;
  std::string otherName_;
  bool havePending_ = false, running_ = false;
  int generation_ = 0;
  WhatIfPtr last_;
};

class ObservabilityController : public QObject {
  Q_OBJECT
 public:
  explicit ObservabilityController(QObject* parent = nullptr, int debounceMs = 400);
  ~ObservabilityController() override;
  /// True when the core was built with the analysis.
  static bool available();
  /// An analysis runs, or a request waits for its debounce.
  bool busy() const { return running_ || havePending_; }
  ObservabilityPtr last() const { return last_; }
  /// The last report when it is of sc (the same scenario JSON), else null.
  ObservabilityPtr lastFor(const Scenario& sc) const;
  /// The analysis of sc as the worker computes it, here and now (a certificate waits for it).
  /// Throws what analyzeObservability throws.
  static ObservabilityPtr analyzeNow(const Scenario& sc);

 public slots:
  /// Schedules an analysis of sc (the newest request wins).
  void request(const starcal::Scenario& sc);

 signals:
  void computing();
  void reportReady(starcal::gui::ObservabilityPtr report);
  void failed(const QString& message);
  /// Every accepted request, with its scenario (the what-if follows the same edits).
  void requested(const starcal::Scenario& sc);

 private:
  void launch();
  QThread thread_;
  ObservabilityWorker* worker_;
  QTimer debounce_;
  Scenario pending_;
  bool havePending_ = false, running_ = false;
  int generation_ = 0;
  ObservabilityPtr last_;
  std::string runningJson_, lastJson_;  ///< the scenarios (JSON) of the running and the last analysis
};

}  // namespace starcal::gui

Q_DECLARE_METATYPE(starcal::gui::ObservabilityPtr)
Q_DECLARE_METATYPE(starcal::gui::WhatIfPtr)
