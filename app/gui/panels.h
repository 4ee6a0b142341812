// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file panels.h
/// Small compositions for the main window: the observability panel (degree plot, predicted
/// sigma per state, plan checks), the final-estimates table and the run-control panel.
#include <memory>

#include <QElapsedTimer>
#include <QFrame>
#include <QWidget>

#include <nlohmann/json.hpp>

#include "design.h"
#include "judge.h"
#include "observabilitycontroller.h"
#include "run_result.h"
#include "uithrottle.h"
#include "uncertainty_budget.h"
#include "verdict.h"

class QTableWidget;
class QTableWidgetItem;
class QCheckBox;
class QListWidget;
class QLabel;
class QPushButton;
class QComboBox;
class QProgressBar;
class QSpinBox;
class QFormLayout;

namespace starcal::gui {

class ObservabilityPlot;

/// Plan checks sorted by severity (error, warning, info), stable within each.
std::vector<PlanCheck> sortedChecks(const std::vector<PlanCheck>& checks);
/// A check's message and fix for display: state names in the window's symbols (alpha_x -> αx).
QString checkDisplayText(const PlanCheck& c);
/// Text with every state name (alpha_x, phi_E, ...) written as the window writes it (αx, φE).
QString withStateSymbols(QString text);

/// What the window, the banner and the certificate know about a finished run beyond its
/// RunResult: the verdict (computed here, as the CLI does), the tolerance, and the source.
// bugprone-exception-escape: the implicit special members, through the noexcept move of the nlohmann::json
// member (library code clang-tidy 14 cannot prove non-throwing); reported for any change of panels.cpp.
struct RunOutcome {  // NOLINT(bugprone-exception-escape)
  enum class Source { Simulation, Replay, Live };
  Source source = Source::Simulation;
  Verdict verdict;
  double alphaTolerance = 0.0;         ///< rad, U (k = 2); the scenario's verdict.alpha_tolerance_arcsec
  bool hasTruth = true;                ///< simulation, or a replay/live feed that sent the truth
  QString sourceFile;                  ///< replay: the recording
  QString importedFrom;                ///< replay of device logs: the logs it was imported from ("" = a recording)
  QString sourceSha256;                ///< replay: SHA-256 of the recording (hex)
  QString linkUrl;                     ///< live: the link
  QString deviceName, deviceFirmware;  ///< DEVICE_INFO ("" when none)
  bool deviceSimulated = false;        ///< DEVICE_INFO says a simulated device
  QString linkFaults;                  ///< one line of link counters (replay, live)
  QString endReason;                   ///< why a replay or live session ended
  /// The uncertainty budget the verdict and the banner's U use (null: the filter's 2 sigma).
  std::shared_ptr<const UncertaintyBudget> budget;
  /// The next step of an INCONCLUSIVE run: the next best maneuver's sentence ("" = none).
  QString nextStep;
  /// The session's summary JSON (SessionEnd::summaryJson): its link section (devices, clock fits,
  /// temperatures) and traceability go on the certificate. Null before a run.
  nlohmann::json summary;
};

/// The outcome of a session from its judgement (core/judge.h, SessionEnd::judgement): the typed
/// verdict and tolerance as judgeSession gave them, and from its summary the device, the link's
/// counters and the end reason; with the budget the verdict used.
RunOutcome runOutcome(RunOutcome::Source source, const SessionJudgement& j,
                      std::shared_ptr<const UncertaintyBudget> budget = nullptr);
/// r judged alone, as `starcal-cli run` judges a simulation (no summary, no budget).
RunOutcome runOutcome(const RunResult& r, RunOutcome::Source source);
/// "PASS", "FAIL", "INCONCLUSIVE" in the UI language.
QString verdictStatusText(Verdict::Status s);
/// A reason in the UI language: its title for the code, then the core's message (numbers).
QString verdictReasonText(const VerdictReason& r);
/// The reason's sentence alone in the UI language (from its code and args; the core's English
/// sentence when the UI speaks English or the code is not known here).
QString verdictMessageText(const VerdictReason& r);
/// The banner's three alpha lines ("αx = −26.4″ (−0.440′) ± 3.1″"), the tolerance line and the
/// verdict line with its first reason, in the UI language; the same numbers as the CLI's banner
/// (resultBannerLines, the budget's U when there is one).
QStringList resultBannerTexts(const RunResult& r, const RunOutcome& o);
/// Every reason of the verdict in the UI language, worst first, one entry each (the window and
/// the certificate show all of them), then on PASS what the run did not calibrate and on
/// INCONCLUSIVE the next step (resultBannerNotes).
QStringList resultReasonTexts(const RunOutcome& o);
/// The banner's note lines alone (not calibrated / next step), in the UI language.
QStringList resultNoteTexts(const RunOutcome& o);
/// The next best maneuver as the banner's next step, in the UI language ("turn about z by +90°
/// at 15°/s, then hold 60 s: worst αz σ/σ0 0.61 → 0.040"; without a turn that beats holding:
/// keep holding or extend the plan).
QString nextStepText(const ManeuverSuggestion& m);

/// The result at a glance, above the tabs: the verdict, alpha +- U (k = 2) in arcsec and arcmin,
/// the tolerance, every reason of the verdict and, on PASS, what was not calibrated or, on
/// INCONCLUSIVE, the next step: all of it readable in the window and on a screenshot (no
/// tooltip). Its height follows its text when a result is set or the window is resized, never
/// during a run.
class ResultBanner : public QFrame {
  Q_OBJECT
 public:
  explicit ResultBanner(QWidget* parent = nullptr);
  void setOutcome(const RunResult& r, const RunOutcome& o);
  /// No result: before any run, or while one runs (running = true).
  void clear(bool running = false);
  QLabel* statusLabel() const { return status_; }
  /// Every line as plain text (tests).
  QString text() const;

 protected:
  void resizeEvent(QResizeEvent* e) override;

 private:
  void fitHeight();
  QLabel *status_, *alpha_[3], *tolerance_, *reason_;
  int minHeight_ = 0;
};

/// The Observability tab: the degree plot; per state the predicted final sigma, the operator's
/// target (editable, kept in the scenario) and whether the plan meets it, and a what-if column;
/// the what-if of every segment (the final sigma without it); and the plan checks.
class ObservabilityPanel : public QWidget {
  Q_OBJECT
 public:
  /// Columns of table().
  enum Column { ColState, ColUnit, ColSigma, ColDegree, ColTarget, ColMeets, ColCompare, ColCount };
  /// Items of compareBox().
  enum Compare { CompareNone, CompareSegment, CompareSaved, CompareFile };
  explicit ObservabilityPanel(QWidget* parent = nullptr);
  /// names: each segment's name for the degree plot's markers (segmentNames).
  void setReport(const ObservabilityReport& r, const std::vector<SegmentSpan>& spans, const QStringList& names = {});
  void setComputing();
  void setFailed(const QString& why);
  ObservabilityPlot* plot() const { return plot_; }
  QTableWidget* table() const { return table_; }
  QListWidget* checks() const { return checks_; }
  /// One row per plan segment: its time and what the plan loses without it.
  QTableWidget* whatIfTable() const { return segments_; }
  QComboBox* compareBox() const { return compare_; }
  QLabel* whatIfStatus() const { return whatIfStatus_; }
  WhatIfController* whatIf() const { return whatIf_; }

  /// The operator's 1-sigma targets, SI (0 = none), as the scenario keeps them.
  StateVec targets() const { return targets_; }
  void setTargets(const StateVec& t);
  /// alpha without a target of its own is held to the tolerance: sigma <= U / 2 (k = 2).
  void setAlphaTolerance(double rad);
  /// The target the Meets column uses for state i (the implied alpha one included), SI.
  double effectiveTarget(int i) const;
  /// The file "Saved version" compares with (a scenario or plan JSON), "" = none.
  void setSavedFile(const QString& path);
  /// Compare with a plan (a plan or scenario JSON file); false with error when it cannot be read.
  bool setCompareFile(const QString& path, QString* error = nullptr);
  /// Compare with the plan without segment row (0-based).
  void compareWithoutSegment(int row);

 public slots:
  /// The scenario being analysed (runnable): the what-if follows it.
  void analyzeWhatIf(const starcal::Scenario& sc);

 signals:
  /// The operator edited a target.
  void targetsChanged();

 private:
  /// The predicted sigma per state with the operator's targets (editable).
  void buildTargetTable();
  /// A target edited in the table: kept, or refused with the reason below the what-if box.
  void editTarget(QTableWidgetItem* it);
  /// The what-if box, its segment table and their controller.
  void buildWhatIf();
  /// The what-if box's choice: nothing, without a segment, the saved version or a plan file.
  void chooseComparison(int idx);
  /// The plot on the left; the table, the what-if and the plan checks on the right.
  void layOut();
  void refreshTargets();
  void refreshWhatIf();
  void requestWhatIf();
  ObservabilityPlot* plot_;
  QTableWidget* table_;
  QListWidget* checks_;
  QTableWidget* segments_;
  QComboBox* compare_;
  QLabel* status_;
  QLabel* whatIfStatus_;
  WhatIfController* whatIf_;
  StateVec targets_ = StateVec::Zero();
  StateVec predicted_ = StateVec::Zero();
  double alphaTolerance_ = 0.0;
  bool updating_ = false;
  Scenario scenario_;
  bool haveScenario_ = false;
  QString savedFile_, compareFile_;
  std::optional<Plan> comparePlan_;
  int compareSegment_ = -1;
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
  /// The table row of state i: alpha first, then eps, nabla, phi and dV (folded away).
  static int rowOf(int state);

 protected:
  void resizeEvent(QResizeEvent* e) override;

 private:
  void apply(const HistoryRow& row);
  QTableWidget* table_;
  QCheckBox* nav_;
  QLabel* caption_;
  UiThrottle live_{250, this};  ///< live rows at most 4 times a second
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
  UiThrottle textClock_{250, this};  ///< the bar's value and text at most 4 times a second
  QFormLayout* form_ = nullptr;
  bool pauseAvailable_ = true, running_ = false;
};

}  // namespace starcal::gui
