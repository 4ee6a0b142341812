// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file livepanels.h
/// The workbench's live-calibration panels (issue #5): the source selector of the run panel
/// (simulation, replay of a recording, live link), the link settings (validated with the
/// core's LinkUrl parser), the link-health table and the procedure panel (step, countdown,
/// instruction, step checks, observability status, operator messages).
#include <QElapsedTimer>
#include <QWidget>

#include "sessioncontroller.h"
#include "uithrottle.h"

class QComboBox;
class QDialog;
class QFormLayout;
class QLineEdit;
class QLabel;
class QCheckBox;
class QDoubleSpinBox;
class QListWidget;
class QTableWidget;
class QPushButton;
class QStackedWidget;
class QTimer;

namespace starcal::gui {

/// Simulation | Replay (with its file) | Live link | Device log (IMU and star logs, docs/formats.md).
class SourceSelector : public QWidget {
  Q_OBJECT
 public:
  enum class Source { Simulation = 0, Replay = 1, Live = 2, DeviceLog = 3 };
  /// The files and layout options of a device-log source (as `starcal-cli import`).
  struct DeviceLogs {
    QString imu, stars, sync;                    ///< sync: clock pairs, may be empty
    QString imuFormat = QStringLiteral("auto");  ///< auto | starcal | kf-gins | psins
    QString imuAxes, starAxes;                   ///< axis maps ("" = the layout's own / identity)
  };
  explicit SourceSelector(QWidget* parent = nullptr);
  Source source() const;
  void setSource(Source s);
  QString replayFile() const;
  void setReplayFile(const QString& path);
  DeviceLogs deviceLogs() const;
  void setDeviceLogs(const DeviceLogs& d);
  QComboBox* combo() const { return combo_; }
  /// The one-line summary of the chosen logs (shown with the Device log source) and the dialog.
  QLabel* logSummary() const { return logSummary_; }
  QDialog* logDialog() const { return logDialog_; }
  /// Opens the device-log dialog (modal); Cancel keeps the previous choice.
  void chooseLogs();

 signals:
  void sourceChanged(starcal::gui::SourceSelector::Source s);
  /// The operator chose a recording to replay (Browse, or the file name edited): the window loads
  /// the scenario in its header (MainWindow::openRecording).
  void recordingChosen(const QString& path);

 private:
  void buildSourceBox();
  QPushButton* buildReplayRow();
  QPushButton* buildLogRow();
  void buildLogDialog();
  void addLogFile(QFormLayout* form, QLineEdit*& edit, const char* name, const QString& label,
                  const QString& placeholder, const QString& caption);
  void connectSourceChoice(QPushButton* browse);
  QComboBox* combo_;
  QWidget* replayRow_;
  QLineEdit* file_;
  void updateLogSummary();
  QWidget* logRow_;
  QLabel* logSummary_;
  QDialog* logDialog_;
  QLineEdit *imuLog_, *starLog_, *syncLog_, *imuAxes_, *starAxes_;
  QComboBox* imuFormat_;
};

/// Transport, address, serial settings, recording and idle timeout of a live session.
class LinkSettingsPanel : public QWidget {
  Q_OBJECT
 public:
  enum class Transport { Udp = 0, TcpClient = 1, TcpListen = 2, Serial = 3 };
  explicit LinkSettingsPanel(QWidget* parent = nullptr);
  /// The link address the fields make (udp://127.0.0.1:5600, serial:///dev/ttyUSB0?baud=...).
  QString url() const;
  /// Fills the fields from an address; false (and the reason shown) when it does not parse.
  bool setUrl(const QString& url);
  /// Why the settings cannot start a session ("" = they can). Also shown in the panel.
  QString validationError() const;
  /// The recording to write, "" = do not record.
  QString recordPath() const;
  void setRecordPath(const QString& path);
  void setRecording(bool on);
  double idleTimeout() const;
  void setIdleTimeout(double s);
  /// A timestamped file under the application data directory.
  static QString defaultRecordPath();
  /// Shows an error from outside (e.g. the port could not be bound).
  void showError(const QString& message);
  QLabel* errorLabel() const { return error_; }
  QComboBox* transport() const { return transport_; }
  QLineEdit* hostEdit() const { return host_; }
  QLineEdit* portEdit() const { return port_; }

 signals:
  void changed();

 private:
  void refresh();
  QComboBox* transport_;
  QLineEdit *host_, *port_, *device_, *record_;
  QComboBox* baud_;
  QCheckBox* recordOn_;
  QDoubleSpinBox* idle_;
  QLabel *address_, *error_;
  QWidget *netRows_, *serialRows_;
  QString external_;
};

/// Decoder and session counters, per-stream rates and faults; warnings coloured.
class HealthPanel : public QWidget {
  Q_OBJECT
 public:
  explicit HealthPanel(QWidget* parent = nullptr);
  /// force: update now (else at most 4 times a second; the latest one is always shown).
  void setSnapshot(const LiveSnapshotPtr& s, bool force = false);
  void clear();
  QTableWidget* table() const { return table_; }
  QTableWidget* streams() const { return streams_; }
  /// The value cell of a counter row by its key (e.g. "frames"), for tests.
  QString value(const QString& key) const;

 private:
  void setRow(const QString& key, const QString& value, int level = 0);
  void apply(const LiveSnapshot& s);
  QTableWidget* table_;
  QTableWidget* streams_;
  QLabel* caption_;
  UiThrottle throttle_{250, this};  ///< at most 4 updates a second: 40 cell texts per update are not free
};

/// Step N of M, countdown, instruction, next step, finished step checks, observability, messages.
class ProcedurePanel : public QWidget {
  Q_OBJECT
 public:
  explicit ProcedurePanel(QWidget* parent = nullptr);
  /// Messages and step checks are added at once; the labels follow at most 10 times a
  /// second (the latest snapshot is always shown). force: labels now.
  void setSnapshot(const LiveSnapshotPtr& s, bool force = false);
  void clear();
  QLabel* stepLabel() const { return step_; }
  QLabel* countdownLabel() const { return countdown_; }
  QLabel* instructionLabel() const { return instruction_; }
  QLabel* nextLabel() const { return next_; }
  QListWidget* checks() const { return checks_; }
  QListWidget* observability() const { return obs_; }
  QListWidget* messages() const { return messages_; }
  /// Highest step index shown so far in this session (-1 none).
  int highestStep() const { return highest_; }
  /// The next best maneuver shown (null: none yet), its session time, and its label.
  const ManeuverSuggestion* nextBest() const { return nextBest_.get(); }
  double nextBestTime() const { return nextBestTime_; }
  QLabel* nextBestLabel() const { return nextBestLabel_; }
  /// The suggestion worded in the UI's language: the turn, the predicted gain, the check against
  /// the plan and the table limits it respects.
  static QString nextBestText(const ManeuverSuggestion& m, double t);

 public:
  /// The instruction, step check and observability line of the core, worded in the UI's language
  /// from their parts (the core's own English texts go to the CLI and the JSON summary).
  static QString instructionText(const live::GuidanceStep& st);
  static QString checkText(const live::StepCheck& c, const live::GuidanceStep* st);
  static QString observabilityText(const ObservabilityStatus& o);

 private:
  void apply(const LiveSnapshot& s);
  void showNextBest(const LiveSnapshot& s);
  QLabel *step_, *countdown_, *instruction_, *next_, *nextBestLabel_;
  std::shared_ptr<const ManeuverSuggestion> nextBest_;
  double nextBestTime_ = -1.0;
  QListWidget *checks_, *obs_, *messages_;
  UiThrottle throttle_{100, this};  ///< the labels follow at most 10 times a second
  int highest_ = -1;
  std::size_t checksShown_ = 0;
};

}  // namespace starcal::gui
