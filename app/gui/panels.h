// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file panels.h
/// Small compositions for the main window: the observability panel (degree plot, predicted
/// sigma per state, plan checks), the final-estimates table and the run-control panel.
#include <QElapsedTimer>
#include <QFrame>
#include <QWidget>

#include <nlohmann/json.hpp>

#include "observabilitycontroller.h"
#include "session.h"
#include "uithrottle.h"
#include "verdict.h"

class QTableWidget;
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
struct RunOutcome {
  enum class Source { Simulation, Replay, Live };
  Source source = Source::Simulation;
  Verdict verdict;
  double alphaTolerance = 0.0;  ///< rad, U (k = 2); the scenario's verdict.alpha_tolerance_arcsec
  bool hasTruth = true;         ///< simulation, or a replay/live feed that sent the truth
  QString sourceFile;           ///< replay: the recording
  QString sourceSha256;         ///< replay: SHA-256 of the recording (hex)
  QString linkUrl;              ///< live: the link
  QString deviceName, deviceFirmware;  ///< DEVICE_INFO ("" when none)
  bool deviceSimulated = false;        ///< DEVICE_INFO says a simulated device
  QString linkFaults;           ///< one line of link counters (replay, live)
  QString endReason;            ///< why a replay or live session ended
};

/// The verdict of r as starcal-cli computes it: star statistics from r's innovation rows, the
/// tolerance from r.scenario, and, from a live or replay summary JSON (SessionEnd::summaryJson), the
/// clock fits' residuals and the stop reason.
RunOutcome runOutcome(const RunResult& r, RunOutcome::Source source, const nlohmann::json& summary = nlohmann::json());
/// "PASS", "FAIL", "INCONCLUSIVE" in the UI language.
QString verdictStatusText(Verdict::Status s);
/// A reason in the UI language: its title for the code, then the core's message (numbers).
QString verdictReasonText(const VerdictReason& r);
/// The banner's three alpha lines ("αx = −26.4″ (−0.440′) ± 3.1″"), the tolerance line and the
/// verdict line with its first reason, in the UI language; the same numbers as the CLI's banner
/// (resultBannerLines).
QStringList resultBannerTexts(const RunResult& r, const RunOutcome& o);

/// The result at a glance, above the tabs: the verdict, alpha +- U (k = 2) in arcsec and arcmin,
/// the tolerance and the verdict's first reason. Fixed height (it never re-lays out the window).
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

 private:
  QLabel *status_, *alpha_[3], *tolerance_, *reason_;
};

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
