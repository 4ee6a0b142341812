// SPDX-License-Identifier: GPL-3.0-or-later
#include "livepanels.h"

#include <cmath>

#include <QCheckBox>
#include <QComboBox>
#include <QDateTime>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QStandardPaths>
#include <QStyle>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

#include "link/link_protocol.h"
#include "link/link_url.h"
#include "live/live_link.h"
#include "plotstyle.h"
#include "states.h"
#include "uithrottle.h"
#include "units.h"

namespace starcal::gui {

namespace {

const QColor kWarnBg(255, 222, 150);
const QColor kErrorBg(255, 185, 185);

QTableWidgetItem* cell(const QString& text, bool right) {
  auto* it = new QTableWidgetItem(text);
  it->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
  if (right) it->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return it;
}

void compact(QTableWidget* t) {
  t->verticalHeader()->setVisible(false);
  t->verticalHeader()->setDefaultSectionSize(t->fontMetrics().height() + 6);
  t->horizontalHeader()->setStretchLastSection(true);
  t->setEditTriggers(QAbstractItemView::NoEditTriggers);
  t->setSelectionMode(QAbstractItemView::NoSelection);
  t->setWordWrap(false);
}

/// A label whose new texts never change the window layout (see RunPanel).
QLabel* steadyLabel(QWidget* parent, int lines, double scale = 1.0, bool bold = false) {
  auto* l = new QLabel(parent);
  QFont f = l->font();
  if (scale != 1.0) f.setPointSizeF(f.pointSizeF() * scale);
  f.setBold(bold);
  l->setFont(f);
  l->setWordWrap(lines > 1);
  l->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
  l->setFixedHeight(QFontMetrics(f).lineSpacing() * lines + 6);
  l->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  return l;
}

QString u64(std::uint64_t v) { return QString::number(static_cast<qulonglong>(v)); }

QString streamName(std::uint8_t type) {
  switch (static_cast<link::MsgType>(type)) {
    case link::MsgType::ImuIncrements: return QObject::tr("IMU");
    case link::MsgType::StarList: return QObject::tr("Stars");
    case link::MsgType::TimeSync: return QObject::tr("Time sync");
    case link::MsgType::DeviceStatus: return QObject::tr("Status");
    case link::MsgType::DeviceInfo: return QObject::tr("Info");
    case link::MsgType::SimTruth: return QObject::tr("Truth");
    case link::MsgType::StarDefine: return QObject::tr("Star definitions");
    case link::MsgType::StarAttitude: return QObject::tr("Star attitude");
  }
  return QObject::tr("type 0x%1").arg(type, 2, 16, QLatin1Char('0'));
}

}  // namespace

// ---------------------------------------------------------------------------------------------
SourceSelector::SourceSelector(QWidget* parent) : QWidget(parent) {
  buildSourceBox();
  QPushButton* browse = buildReplayRow();
  auto* lay = new QVBoxLayout(this);
  lay->setContentsMargins(0, 0, 0, 0);
  lay->addWidget(combo_);
  lay->addWidget(replayRow_);
  replayRow_->setVisible(false);
  // Device logs: the IMU and star logs (and clock pairs), their layout and axis maps, chosen in a
  // dialog; the run panel shows one line (the dock stays small on a laptop screen).
  QPushButton* choose = buildLogRow();
  buildLogDialog();
  lay->addWidget(logRow_);
  logRow_->setVisible(false);
  updateLogSummary();
  connect(choose, &QPushButton::clicked, this, &SourceSelector::chooseLogs);
  connectSourceChoice(browse);
}

/// The sources the Start button runs.
void SourceSelector::buildSourceBox() {
  combo_ = new QComboBox(this);
  combo_->setObjectName(QStringLiteral("run-source"));
  combo_->addItem(tr("Simulation"));
  combo_->addItem(tr("Replay of a recording"));
  combo_->addItem(tr("Live link"));
  combo_->addItem(tr("Device log…"));
  combo_->setToolTip(
      tr("What the Start button runs: the scenario's simulation, a recorded session (.scr), "
         "a device on the link set in the Link dock, or an IMU log and a star log from files"));
}

/// The recording's file and its Browse button (returned).
QPushButton* SourceSelector::buildReplayRow() {
  replayRow_ = new QWidget(this);
  file_ = new QLineEdit(replayRow_);
  file_->setObjectName(QStringLiteral("replay-file"));
  file_->setPlaceholderText(tr("recording.scr"));
  auto* browse = new QPushButton(tr("Browse…"), replayRow_);
  auto* rl = new QHBoxLayout(replayRow_);
  rl->setContentsMargins(0, 0, 0, 0);
  rl->addWidget(file_, 1);
  rl->addWidget(browse);
  return browse;
}

/// The one line of the chosen logs and its Logs... button (returned).
QPushButton* SourceSelector::buildLogRow() {
  logRow_ = new QWidget(this);
  logSummary_ = new QLabel(logRow_);
  logSummary_->setObjectName(QStringLiteral("log-summary"));
  logSummary_->setTextFormat(Qt::PlainText);
  logSummary_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  auto* choose = new QPushButton(tr("Logs…"), logRow_);
  choose->setObjectName(QStringLiteral("log-choose"));
  auto* lr = new QHBoxLayout(logRow_);
  lr->setContentsMargins(0, 0, 0, 0);
  lr->addWidget(logSummary_, 1);
  lr->addWidget(choose);
  return choose;
}

/// The dialog of the device logs: the three files, the IMU's format, the two axis maps.
void SourceSelector::buildLogDialog() {
  logDialog_ = new QDialog(this);
  logDialog_->setObjectName(QStringLiteral("device-log-dialog"));
  logDialog_->setWindowTitle(tr("Device logs"));
  auto* dl = new QVBoxLayout(logDialog_);
  auto* intro = new QLabel(tr("An IMU log and a star log (stars, unidentified spots or tracker attitudes) as text "
                              "tables (docs/formats.md, \"Device logs\"), with optional clock pairs. They are imported "
                              "into a recording, which then runs like a replay."),
                           logDialog_);
  intro->setWordWrap(true);
  dl->addWidget(intro);
  auto* form = new QFormLayout;
  dl->addLayout(form);
  addLogFile(form, imuLog_, "log-imu", tr("IMU log"), tr("imu.txt"), tr("IMU log"));
  addLogFile(form, starLog_, "log-stars", tr("Star log"), tr("stars.txt (stars, spots or attitudes)"), tr("Star log"));
  addLogFile(form, syncLog_, "log-sync", tr("Clock pairs"), tr("optional"), tr("Clock pairs"));
  imuFormat_ = new QComboBox(logDialog_);
  imuFormat_->setObjectName(QStringLiteral("log-imu-format"));
  for (const char* f : {"auto", "starcal", "kf-gins", "psins"}) imuFormat_->addItem(QString::fromLatin1(f));
  imuFormat_->setToolTip(tr("auto: the file's header line, else a 7-column KF-GINS or PSINS file"));
  form->addRow(tr("IMU format"), imuFormat_);
  imuAxes_ = new QLineEdit(logDialog_);
  imuAxes_->setObjectName(QStringLiteral("log-imu-axes"));
  imuAxes_->setPlaceholderText(tr("the layout's own (KF-GINS: frd)"));
  imuAxes_->setToolTip(
      tr("From the IMU's axes to StarCal's m (right-forward-up): rfu, frd, ned, flu, a signed "
         "permutation such as y,x,-z, or nine numbers"));
  form->addRow(tr("IMU axes"), imuAxes_);
  starAxes_ = new QLineEdit(logDialog_);
  starAxes_->setObjectName(QStringLiteral("log-star-axes"));
  starAxes_->setPlaceholderText(tr("rfu (as the sensor frame s)"));
  starAxes_->setToolTip(tr("From the star sensor's axes to StarCal's s, as for the IMU"));
  form->addRow(tr("Star axes"), starAxes_);
  auto* bb = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, logDialog_);
  dl->addWidget(bb);
  connect(bb, &QDialogButtonBox::accepted, logDialog_, &QDialog::accept);
  connect(bb, &QDialogButtonBox::rejected, logDialog_, &QDialog::reject);
}

/// A file of the dialog: its line edit (named name) and a Browse button.
void SourceSelector::addLogFile(QFormLayout* form, QLineEdit*& edit, const char* name, const QString& label,
                                const QString& placeholder, const QString& caption) {
  auto* row = new QWidget(logDialog_);
  edit = new QLineEdit(row);
  edit->setObjectName(QString::fromLatin1(name));
  edit->setPlaceholderText(placeholder);
  edit->setMinimumWidth(360);
  auto* b = new QPushButton(tr("Browse…"), row);
  auto* h = new QHBoxLayout(row);
  h->setContentsMargins(0, 0, 0, 0);
  h->addWidget(edit, 1);
  h->addWidget(b);
  form->addRow(label, row);
  QLineEdit* e = edit;
  connect(b, &QPushButton::clicked, this, [this, e, caption] {
    const QString p = QFileDialog::getOpenFileName(logDialog_, caption, QFileInfo(e->text()).absolutePath(),
                                                   tr("Logs (*.txt *.csv *.log *.dat);;All files (*)"));
    if (!p.isEmpty()) e->setText(p);
  });
}

/// The choice of a source, of a recording (Browse or typed) and of device logs.
void SourceSelector::connectSourceChoice(QPushButton* browse) {
  // Choosing "Device log..." by hand with no logs yet opens the dialog (the ellipsis says so).
  connect(combo_, &QComboBox::activated, this, [this](int i) {
    if (i == static_cast<int>(Source::DeviceLog) && imuLog_->text().trimmed().isEmpty()) chooseLogs();
  });
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString dir = file_->text().isEmpty() ? LinkSettingsPanel::defaultRecordPath() : file_->text();
    const QString p = QFileDialog::getOpenFileName(this, tr("Replay a recording"), QFileInfo(dir).absolutePath(),
                                                   tr("StarCal recordings (*.scr);;All files (*)"));
    if (p.isEmpty()) return;
    file_->setText(p);
    emit recordingChosen(p);
  });
  connect(file_, &QLineEdit::editingFinished, this, [this] {
    if (file_->isModified() && !replayFile().isEmpty()) {
      file_->setModified(false);
      emit recordingChosen(replayFile());
    }
  });
  connect(combo_, &QComboBox::currentIndexChanged, this, [this](int i) {
    replayRow_->setVisible(i == static_cast<int>(Source::Replay));
    logRow_->setVisible(i == static_cast<int>(Source::DeviceLog));
    emit sourceChanged(static_cast<Source>(i));
  });
}

SourceSelector::Source SourceSelector::source() const { return static_cast<Source>(combo_->currentIndex()); }
void SourceSelector::setSource(Source s) { combo_->setCurrentIndex(static_cast<int>(s)); }
QString SourceSelector::replayFile() const { return file_->text().trimmed(); }
void SourceSelector::setReplayFile(const QString& path) { file_->setText(path); }

SourceSelector::DeviceLogs SourceSelector::deviceLogs() const {
  DeviceLogs d;
  d.imu = imuLog_->text().trimmed();
  d.stars = starLog_->text().trimmed();
  d.sync = syncLog_->text().trimmed();
  d.imuFormat = imuFormat_->currentText();
  d.imuAxes = imuAxes_->text().trimmed();
  d.starAxes = starAxes_->text().trimmed();
  return d;
}

void SourceSelector::setDeviceLogs(const DeviceLogs& d) {
  imuLog_->setText(d.imu);
  starLog_->setText(d.stars);
  syncLog_->setText(d.sync);
  const int k = imuFormat_->findText(d.imuFormat);
  imuFormat_->setCurrentIndex(k < 0 ? 0 : k);
  imuAxes_->setText(d.imuAxes);
  starAxes_->setText(d.starAxes);
  updateLogSummary();
}

void SourceSelector::chooseLogs() {
  const DeviceLogs before = deviceLogs();
  if (logDialog_->exec() != QDialog::Accepted) setDeviceLogs(before);
  updateLogSummary();
}

void SourceSelector::updateLogSummary() {
  const DeviceLogs d = deviceLogs();
  if (d.imu.isEmpty() && d.stars.isEmpty()) {
    logSummary_->setText(tr("no logs chosen"));
    logSummary_->setToolTip(QString());
    return;
  }
  QString t = QFileInfo(d.imu).fileName() + QStringLiteral(" + ") + QFileInfo(d.stars).fileName();
  if (!d.sync.isEmpty()) t += QStringLiteral(" + ") + QFileInfo(d.sync).fileName();
  logSummary_->setText(t);
  logSummary_->setToolTip(tr("IMU log %1\nStar log %2\nClock pairs %3\nIMU format %4, IMU axes %5, star axes %6")
                              .arg(d.imu, d.stars, d.sync.isEmpty() ? tr("none") : d.sync, d.imuFormat,
                                   d.imuAxes.isEmpty() ? tr("the layout's") : d.imuAxes,
                                   d.starAxes.isEmpty() ? QStringLiteral("rfu") : d.starAxes));
}

// ---------------------------------------------------------------------------------------------
LinkSettingsPanel::LinkSettingsPanel(QWidget* parent) : QWidget(parent) {
  transport_ = new QComboBox(this);
  transport_->setObjectName(QStringLiteral("link-transport"));
  transport_->addItem(tr("UDP (receive datagrams)"));
  transport_->addItem(tr("TCP client (connect to the device)"));
  transport_->addItem(tr("TCP listen (the device connects)"));
  transport_->addItem(tr("Serial port"));
  host_ = new QLineEdit(QStringLiteral("127.0.0.1"), this);
  host_->setObjectName(QStringLiteral("link-host"));
  host_->setToolTip(
      tr("UDP and TCP listen: the local address to bind (127.0.0.1 = this computer only; "
         "0.0.0.0 accepts every network). TCP client: the device's address."));
  port_ = new QLineEdit(QStringLiteral("5600"), this);
  port_->setObjectName(QStringLiteral("link-port"));
  port_->setToolTip(tr("0..65535; 0 lets a listener pick a free port (shown once it listens)"));
  device_ = new QLineEdit(QStringLiteral("/dev/ttyUSB0"), this);
  device_->setObjectName(QStringLiteral("link-device"));
  baud_ = new QComboBox(this);
  baud_->setObjectName(QStringLiteral("link-baud"));
  baud_->setEditable(true);
  for (int b : {9600, 115200, 230400, 460800, 921600, 1000000, 2000000, 3000000}) baud_->addItem(QString::number(b));
  baud_->setCurrentText(QStringLiteral("921600"));
  recordOn_ = new QCheckBox(tr("Record to"), this);
  recordOn_->setObjectName(QStringLiteral("link-record-on"));
  recordOn_->setChecked(true);
  record_ = new QLineEdit(this);
  record_->setObjectName(QStringLiteral("link-record"));
  record_->setPlaceholderText(
      tr("a new timestamped file under %1")
          .arg(QDir::toNativeSeparators(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
                                        QStringLiteral("/recordings"))));
  record_->setToolTip(
      tr("A new file (an existing one is never overwritten); empty = a timestamped file in the "
         "application's recordings folder"));
  auto* browse = new QPushButton(tr("…"), this);
  browse->setToolTip(tr("Choose the recording file"));
  idle_ = new QDoubleSpinBox(this);
  idle_->setObjectName(QStringLiteral("link-idle"));
  idle_->setRange(0, 86400);
  idle_->setDecimals(1);
  idle_->setValue(app::kDefaultIdleTimeoutS);
  idle_->setSuffix(tr(" s"));
  idle_->setSpecialValueText(tr("never"));
  idle_->setToolTip(tr("The session ends after this long without data (counted from the first data)"));
  address_ = steadyLabel(this, 1);
  address_->setObjectName(QStringLiteral("link-address"));
  address_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  error_ = steadyLabel(this, 3);
  error_->setObjectName(QStringLiteral("link-error"));
  error_->setStyleSheet(QStringLiteral("color: #b00000"));

  netRows_ = new QWidget(this);
  auto* nf = new QFormLayout(netRows_);
  nf->setContentsMargins(0, 0, 0, 0);
  nf->addRow(tr("Host"), host_);
  nf->addRow(tr("Port"), port_);
  serialRows_ = new QWidget(this);
  auto* sf = new QFormLayout(serialRows_);
  sf->setContentsMargins(0, 0, 0, 0);
  sf->addRow(tr("Device"), device_);
  sf->addRow(tr("Baud rate"), baud_);
  auto* recRow = new QHBoxLayout;
  recRow->addWidget(record_, 1);
  recRow->addWidget(browse);
  auto* form = new QFormLayout;
  form->addRow(tr("Transport"), transport_);
  auto* lay = new QVBoxLayout(this);
  lay->addLayout(form);
  lay->addWidget(netRows_);
  lay->addWidget(serialRows_);
  auto* form2 = new QFormLayout;
  form2->addRow(recordOn_, recRow);
  form2->addRow(tr("Idle timeout"), idle_);
  form2->addRow(tr("Address"), address_);
  lay->addLayout(form2);
  lay->addWidget(error_);
  lay->addStretch(1);

  connect(browse, &QPushButton::clicked, this, [this] {
    const QString p =
        QFileDialog::getSaveFileName(this, tr("Record the session to"), recordPath(), tr("StarCal recordings (*.scr)"),
                                     nullptr, QFileDialog::DontConfirmOverwrite);
    if (!p.isEmpty()) record_->setText(p);
  });
  auto edited = [this] {
    external_.clear();
    refresh();
    emit changed();
  };
  connect(transport_, &QComboBox::currentIndexChanged, this, edited);
  for (QLineEdit* e : {host_, port_, device_, record_}) connect(e, &QLineEdit::textChanged, this, edited);
  connect(baud_, &QComboBox::currentTextChanged, this, edited);
  connect(recordOn_, &QCheckBox::toggled, this, [this, edited] {
    record_->setEnabled(recordOn_->isChecked());
    edited();
  });
  connect(idle_, &QDoubleSpinBox::valueChanged, this, edited);
  refresh();
}

QString LinkSettingsPanel::url() const {
  const auto t = static_cast<Transport>(transport_->currentIndex());
  if (t == Transport::Serial)
    return QStringLiteral("serial://%1?baud=%2").arg(device_->text().trimmed(), baud_->currentText().trimmed());
  QString host = host_->text().trimmed();
  if (host.contains(QLatin1Char(':')) && !host.startsWith(QLatin1Char('[')))
    host = QLatin1Char('[') + host + QLatin1Char(']');
  const QString u =
      QStringLiteral("%1://%2:%3")
          .arg(t == Transport::Udp ? QStringLiteral("udp") : QStringLiteral("tcp"), host, port_->text().trimmed());
  return t == Transport::TcpListen ? u + QStringLiteral("?listen=1") : u;
}

bool LinkSettingsPanel::setUrl(const QString& text) {
  link::LinkUrl u;
  try {
    u = link::parseLinkUrl(text.toStdString());
  } catch (const std::exception& e) {
    showError(QString::fromStdString(e.what()));
    return false;
  }
  const QSignalBlocker b(this);
  if (u.scheme == link::LinkUrl::Scheme::Serial) {
    transport_->setCurrentIndex(static_cast<int>(Transport::Serial));
    device_->setText(QString::fromStdString(u.device));
    baud_->setCurrentText(QString::number(u.baud));
  } else {
    transport_->setCurrentIndex(static_cast<int>(u.scheme == link::LinkUrl::Scheme::Udp ? Transport::Udp
                                                 : u.listen                             ? Transport::TcpListen
                                                                                        : Transport::TcpClient));
    host_->setText(QString::fromStdString(u.host));
    port_->setText(QString::number(u.port));
  }
  external_.clear();
  refresh();
  return true;
}

QString LinkSettingsPanel::validationError() const {
  // (The default recording path is always new; the scenario is checked when the session starts.)
  QString err = SessionController::validateLink(url(), idleTimeout(),
                                                recordOn_->isChecked() ? record_->text().trimmed() : QString());
  if (err.isEmpty() && static_cast<Transport>(transport_->currentIndex()) != Transport::Serial &&
      host_->text().trimmed().isEmpty())
    err = tr("give a host address");
  return err;
}

void LinkSettingsPanel::refresh() {
  const bool serial = static_cast<Transport>(transport_->currentIndex()) == Transport::Serial;
  netRows_->setVisible(!serial);
  serialRows_->setVisible(serial);
  address_->setText(url());
  const QString err = external_.isEmpty() ? validationError() : external_;
  error_->setText(err);
  port_->setStyleSheet(err.contains(QLatin1String("port")) ? QStringLiteral("background: #ffd0d0") : QString());
}

void LinkSettingsPanel::showError(const QString& message) {
  external_ = message;
  error_->setText(message);
  error_->setToolTip(message);
}

QString LinkSettingsPanel::recordPath() const {
  if (!recordOn_->isChecked()) return {};
  const QString p = record_->text().trimmed();
  return p.isEmpty() ? defaultRecordPath() : p;
}

void LinkSettingsPanel::setRecordPath(const QString& path) { record_->setText(path); }
void LinkSettingsPanel::setRecording(bool on) { recordOn_->setChecked(on); }
double LinkSettingsPanel::idleTimeout() const { return idle_->value(); }
void LinkSettingsPanel::setIdleTimeout(double s) { idle_->setValue(s); }

QString LinkSettingsPanel::defaultRecordPath() {
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/recordings");
  return dir + QStringLiteral("/session-%1.scr")
                   .arg(QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss")));
}

// ---------------------------------------------------------------------------------------------
HealthPanel::HealthPanel(QWidget* parent) : QWidget(parent) {
  caption_ = steadyLabel(this, 1, 1.0, true);
  table_ = new QTableWidget(0, 2, this);
  table_->setObjectName(QStringLiteral("live-health"));
  table_->setHorizontalHeaderLabels({tr("Counter"), tr("Value")});
  compact(table_);
  const std::pair<const char*, QString> rows[] = {
      {"link", tr("Link")},
      {"device", tr("Device")},
      {"frames", tr("Frames decoded")},
      {"imu", tr("IMU frames / samples")},
      {"stars", tr("Star frames / used / stale")},
      {"stars_used", tr("Stars used / gated")},
      {"truth", tr("Truth frames")},
      {"lost", tr("Frames lost (gaps)")},
      {"duplicates", tr("Duplicates dropped")},
      {"late", tr("Late used / discarded")},
      {"crc", tr("CRC failures (hdr / payload)")},
      {"skipped", tr("Bytes skipped")},
      {"clock", tr("Clock steps")},
      {"bridged", tr("IMU gaps bridged")},
      {"faults", tr("Device faults")},
      {"latency", tr("Latency p50/p99/max")},
      {"last_data", tr("Last data")},
      {"recording", tr("Recorded")},
  };
  for (const auto& [key, label] : rows) {
    const int r = table_->rowCount();
    table_->insertRow(r);
    auto* it = cell(label, false);
    it->setData(Qt::UserRole, QString::fromLatin1(key));
    table_->setItem(r, 0, it);
    table_->setItem(r, 1, cell(QStringLiteral("—"), true));
  }
  table_->resizeColumnToContents(0);
  streams_ = new QTableWidget(0, 7, this);
  streams_->setObjectName(QStringLiteral("live-streams"));
  streams_->setHorizontalHeaderLabels(
      {tr("Stream"), tr("Frames"), tr("Hz"), tr("Lost"), tr("Late"), tr("Dup."), tr("Clock")});
  streams_->horizontalHeaderItem(2)->setToolTip(tr("Frame rate in the device's time over the last second"));
  streams_->horizontalHeaderItem(3)->setToolTip(tr("Frames missing now (gaps minus late arrivals)"));
  streams_->horizontalHeaderItem(6)->setToolTip(
      tr("Clock steps: backwards, jumps, announced discontinuities, time-base changes"));
  compact(streams_);
  streams_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->setMinimumHeight(60);
  streams_->setMinimumHeight(60);
  auto* lay = new QVBoxLayout(this);
  lay->addWidget(caption_);
  lay->addWidget(table_, 3);
  lay->addWidget(new QLabel(tr("<b>Streams</b>"), this));
  lay->addWidget(streams_, 1);
  clear();
}

void HealthPanel::clear() {
  for (int r = 0; r < table_->rowCount(); ++r) {
    table_->item(r, 1)->setText(QStringLiteral("—"));
    table_->item(r, 1)->setBackground(QBrush());
    table_->item(r, 0)->setBackground(QBrush());
  }
  streams_->setRowCount(0);
  caption_->setText(tr("No live session yet"));
  throttle_.reset();
}

void HealthPanel::setRow(const QString& key, const QString& value, int level) {
  for (int r = 0; r < table_->rowCount(); ++r) {
    if (table_->item(r, 0)->data(Qt::UserRole).toString() != key) continue;
    table_->item(r, 1)->setText(value);
    table_->item(r, 1)->setToolTip(value);
    const QBrush bg = level >= 2 ? QBrush(kErrorBg) : level == 1 ? QBrush(kWarnBg) : QBrush();
    table_->item(r, 0)->setBackground(bg);
    table_->item(r, 1)->setBackground(bg);
    return;
  }
}

QString HealthPanel::value(const QString& key) const {
  for (int r = 0; r < table_->rowCount(); ++r)
    if (table_->item(r, 0)->data(Qt::UserRole).toString() == key) return table_->item(r, 1)->text();
  return {};
}

void HealthPanel::setSnapshot(const LiveSnapshotPtr& sp, bool force) {
  if (!sp) return;
  // At most 4 updates a second: 40 cell texts per update are not free (see FinalTable). A
  // throttled snapshot is shown when the interval is over, so the table never stays behind.
  const auto show = [this, sp] { apply(*sp); };
  if (force)
    throttle_.now(show);
  else
    throttle_.call(show);
}

void HealthPanel::apply(const LiveSnapshot& s) {
  const auto& c = s.session;
  const auto& d = s.decoder;
  std::uint64_t lost = 0, gaps = 0;
  for (const auto& [k, st] : s.streams) {
    lost += st.lost;
    gaps += st.gaps;
  }
  table_->setUpdatesEnabled(false);
  caption_->setText(s.replay ? tr("Replay, t = %1 s").arg(s.engineTime, 0, 'f', 1)
                             : tr("Live, t = %1 s").arg(s.engineTime, 0, 'f', 1));
  setRow(QStringLiteral("link"), s.where);
  QString dev = s.device.empty() ? tr("(no DEVICE_INFO yet)") : QString::fromStdString(s.device);
  if (!s.firmware.empty()) dev += QStringLiteral(" ") + QString::fromStdString(s.firmware);
  if (s.simulated) dev += tr(" (simulated, truth %1)").arg(s.hasTruth ? tr("on") : tr("off"));
  setRow(QStringLiteral("device"), dev);
  setRow(QStringLiteral("frames"), u64(c.frames));
  setRow(QStringLiteral("imu"), QStringLiteral("%1 / %2").arg(u64(c.imu_frames), u64(c.imu_samples)));
  setRow(QStringLiteral("stars"),
         QStringLiteral("%1 / %2 / %3").arg(u64(c.star_frames), u64(c.star_frames_used), u64(c.star_frames_stale)),
         c.star_frames_stale ? 1 : 0);
  setRow(QStringLiteral("stars_used"),
         QStringLiteral("%1 / %2").arg(u64(s.engine.starsUsed), u64(s.engine.starsRejected)),
         s.engine.starsRejected ? 1 : 0);
  setRow(QStringLiteral("truth"), u64(c.truth_frames));
  setRow(QStringLiteral("lost"), QStringLiteral("%1 (%2)").arg(u64(lost), u64(gaps)), lost ? 2 : gaps ? 1 : 0);
  setRow(QStringLiteral("duplicates"), u64(c.duplicates_dropped), c.duplicates_dropped ? 1 : 0);
  setRow(QStringLiteral("late"), QStringLiteral("%1 / %2").arg(u64(c.imu_late_used), u64(c.imu_late_discarded)),
         c.imu_late_discarded ? 2
         : c.imu_late_used    ? 1
                              : 0);
  setRow(QStringLiteral("crc"), QStringLiteral("%1 / %2").arg(u64(d.bad_header_crc), u64(d.bad_payload_crc)),
         d.crcFailures() ? 2 : 0);
  setRow(QStringLiteral("skipped"), u64(d.bytes_skipped), d.bytes_skipped ? 1 : 0);
  setRow(QStringLiteral("clock"), u64(c.time_base_splits), c.time_base_splits ? 2 : 0);
  setRow(QStringLiteral("bridged"), QStringLiteral("%1 (%2)").arg(u64(c.imu_gaps_bridged), u64(c.imu_samples_bridged)),
         c.imu_gaps_bridged ? 1 : 0);
  setRow(QStringLiteral("faults"), u64(c.imu_device_faults), c.imu_device_faults ? 1 : 0);
  setRow(QStringLiteral("latency"),
         s.replay || s.chunks == 0 ? QStringLiteral("—")
                                   : tr("%1 / %2 / %3 ms")
                                         .arg(s.latencyP50Ms, 0, 'f', 2)
                                         .arg(s.latencyP99Ms, 0, 'f', 2)
                                         .arg(s.latencyMaxMs, 0, 'f', 1),
         s.latencyP99Ms > 20 ? 1 : 0);
  setRow(QStringLiteral("last_data"),
         s.lastDataAge < 0 ? QStringLiteral("—") : tr("%1 s ago").arg(s.lastDataAge, 0, 'f', 1),
         s.lastDataAge > 2 ? 1 : 0);
  setRow(QStringLiteral("recording"), s.recordedRecords
                                          ? tr("%1 records, %2 MB")
                                                .arg(u64(s.recordedRecords))
                                                .arg(static_cast<double>(s.recordedBytes) / 1e6, 0, 'f', 2)
                                          : QStringLiteral("—"));
  table_->setUpdatesEnabled(true);

  streams_->setUpdatesEnabled(false);
  streams_->setRowCount(static_cast<int>(s.streams.size()));
  int r = 0;
  for (const auto& [k, st] : s.streams) {
    const std::uint64_t clock = st.clock_backwards + st.clock_jumps + st.time_discontinuities + st.time_base_changes;
    const QString vals[7] = {
        streamName(k.type) + (k.source_id != 1 ? QStringLiteral(" #%1").arg(k.source_id) : QString()),
        u64(st.frames),
        QString::number(st.rate_hz, 'f', 1),
        u64(st.lost),
        u64(st.late),
        u64(st.duplicates),
        u64(clock)};
    const int levels[7] = {
        0, 0, 0, st.lost ? 2 : st.gaps ? 1 : 0, st.late ? 1 : 0, st.duplicates ? 1 : 0, clock ? 2 : 0};
    for (int col = 0; col < 7; ++col) {
      QTableWidgetItem* it = streams_->item(r, col);
      if (!it) streams_->setItem(r, col, it = cell(QString(), col > 0));
      it->setText(vals[col]);
      it->setBackground(levels[col] >= 2 ? QBrush(kErrorBg) : levels[col] == 1 ? QBrush(kWarnBg) : QBrush());
    }
    streams_->item(r, 3)->setToolTip(
        tr("%n gap(s)", nullptr, static_cast<int>(std::min<std::uint64_t>(st.gaps, INT32_MAX))));
    ++r;
  }
  streams_->setUpdatesEnabled(true);
}

// ---------------------------------------------------------------------------------------------
ProcedurePanel::ProcedurePanel(QWidget* parent) : QWidget(parent) {
  step_ = steadyLabel(this, 1, 1.15, true);
  step_->setObjectName(QStringLiteral("procedure-step"));
  countdown_ = steadyLabel(this, 1, 3.0, true);
  countdown_->setObjectName(QStringLiteral("procedure-countdown"));
  countdown_->setAlignment(Qt::AlignCenter);
  instruction_ = steadyLabel(this, 2, 1.3, true);
  instruction_->setObjectName(QStringLiteral("procedure-instruction"));
  instruction_->setAlignment(Qt::AlignCenter);
  next_ = steadyLabel(this, 2);
  next_->setObjectName(QStringLiteral("procedure-next"));
  checks_ = new QListWidget(this);
  checks_->setObjectName(QStringLiteral("procedure-checks"));
  checks_->setWordWrap(true);
  obs_ = new QListWidget(this);
  obs_->setObjectName(QStringLiteral("procedure-observability"));
  obs_->setWordWrap(true);
  messages_ = new QListWidget(this);
  messages_->setObjectName(QStringLiteral("procedure-messages"));
  messages_->setWordWrap(true);
  nextBestLabel_ = new QLabel(this);
  nextBestLabel_->setObjectName(QStringLiteral("procedure-next-best"));
  nextBestLabel_->setWordWrap(true);
  nextBestLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  for (QListWidget* l : {checks_, obs_, messages_}) l->setMinimumHeight(48);
  auto* lay = new QVBoxLayout(this);
  lay->addWidget(step_);
  lay->addWidget(countdown_);
  lay->addWidget(instruction_);
  lay->addWidget(next_);
  lay->addWidget(new QLabel(tr("<b>Step checks</b> (from the gyros)"), this));
  lay->addWidget(checks_, 2);
  lay->addWidget(new QLabel(tr("<b>Observability now</b>"), this));
  lay->addWidget(obs_, 2);
  lay->addWidget(new QLabel(tr("<b>Next best maneuver</b> (from the covariance now)"), this));
  lay->addWidget(nextBestLabel_);
  lay->addWidget(new QLabel(tr("<b>Messages</b>"), this));
  lay->addWidget(messages_, 2);
  clear();
}

void ProcedurePanel::clear() {
  step_->setText(tr("No live session"));
  countdown_->setText(QStringLiteral("—"));
  instruction_->setText(tr("Start a replay or a live session to be guided through the plan."));
  next_->clear();
  checks_->clear();
  obs_->clear();
  messages_->clear();
  highest_ = -1;
  checksShown_ = 0;
  nextBest_.reset();
  nextBestTime_ = -1.0;
  nextBestLabel_->setText(
      tr("None yet: it follows the session's covariance, every %1 s of session time.").arg(kNextBestInterval));
  throttle_.reset();
}

void ProcedurePanel::setSnapshot(const LiveSnapshotPtr& sp, bool force) {
  if (!sp) return;
  const LiveSnapshot& s = *sp;
  if (s.simulationOnly) {  // a simulation: no guidance, only the suggestion
    showNextBest(s);
    return;
  }
  // Messages and checks are never dropped; the labels follow at most 10 times a second.
  for (const live::StatusEvent& m : s.messages) {
    auto* it = new QListWidgetItem(QStringLiteral("[%1 s] %2").arg(m.t, 0, 'f', 1).arg(QString::fromStdString(m.text)),
                                   messages_);
    it->setToolTip(QString::fromStdString(m.code));
    if (m.severity == live::StatusEvent::Severity::Warning) it->setBackground(kWarnBg);
    if (m.severity == live::StatusEvent::Severity::Error) it->setBackground(kErrorBg);
  }
  while (messages_->count() > 500) delete messages_->takeItem(0);
  if (!s.messages.empty()) messages_->scrollToBottom();
  for (; checksShown_ < s.checks.size(); ++checksShown_) {
    const live::StepCheck& c = s.checks[checksShown_];
    const live::GuidanceStep* st =
        c.step >= 0 && c.step < static_cast<int>(s.steps.size()) ? &s.steps[c.step] : nullptr;
    auto* it = new QListWidgetItem(checkText(c, st), checks_);
    it->setToolTip(QString::fromStdString(c.text));
    it->setIcon(style()->standardIcon(c.ok ? QStyle::SP_DialogApplyButton : QStyle::SP_MessageBoxWarning));
    if (!c.ok) it->setBackground(kWarnBg);
    checks_->scrollToBottom();
  }
  const auto show = [this, sp] { apply(*sp); };
  if (force)
    throttle_.now(show);
  else
    throttle_.call(show);
}

QString ProcedurePanel::instructionText(const live::GuidanceStep& st) {
  const double deg = 1.0 / units::kDeg;
  const QString label = QString::fromStdString(st.label);
  switch (st.kind) {
    case live::GuidanceStep::Kind::Hold: return tr("hold still for %1 s").arg(st.end - st.start, 0, 'f', 0);
    case live::GuidanceStep::Kind::Rotate: {
      const QString axis = st.axisName == "z"   ? tr("heading")
                           : st.axisName == "y" ? tr("roll")
                           : st.axisName == "x" ? tr("pitch")
                                                : tr("the plan axis");
      const QString what =
          !label.isEmpty() ? label : tr("%1 %2 deg").arg(axis).arg(QString::asprintf("%+.0f", st.angle * deg));
      return tr("rotate %1 at %2 deg/s now").arg(what).arg(std::abs(st.rate) * deg, 0, 'f', 0);
    }
    case live::GuidanceStep::Kind::Slew: {
      QString t = tr("turn to pitch %1, roll %2, heading %3 deg at up to %4 deg/s now")
                      .arg(st.endAttitude.pitch * deg, 0, 'f', 1)
                      .arg(st.endAttitude.roll * deg, 0, 'f', 1)
                      .arg(st.endAttitude.yaw * deg, 0, 'f', 1)
                      .arg(std::abs(st.rate) * deg, 0, 'f', 0);
      if (!label.isEmpty()) t += QStringLiteral(" (%1)").arg(label);
      return t;
    }
  }
  return QString::fromStdString(st.instruction);
}

QString ProcedurePanel::checkText(const live::StepCheck& c, const live::GuidanceStep* st) {
  const double deg = 1.0 / units::kDeg;
  if (!st) return QString::fromStdString(c.text);
  // What a step does (the core's whatText): "heading +90 deg" or its label, "turn to ...".
  auto what = [&](const live::GuidanceStep& s) -> QString {
    const QString label = QString::fromStdString(s.label);
    switch (s.kind) {
      case live::GuidanceStep::Kind::Hold: return tr("hold still");
      case live::GuidanceStep::Kind::Rotate: {
        if (!label.isEmpty()) return label;
        const QString axis = s.axisName == "z"   ? tr("heading")
                             : s.axisName == "y" ? tr("roll")
                             : s.axisName == "x" ? tr("pitch")
                                                 : tr("the plan axis");
        return tr("%1 %2 deg").arg(axis).arg(QString::asprintf("%+.0f", s.angle * deg));
      }
      case live::GuidanceStep::Kind::Slew: {
        QString t = tr("turn to pitch %1, roll %2, heading %3 deg")
                        .arg(s.endAttitude.pitch * deg, 0, 'f', 1)
                        .arg(s.endAttitude.roll * deg, 0, 'f', 1)
                        .arg(s.endAttitude.yaw * deg, 0, 'f', 1);
        if (!label.isEmpty()) t += QStringLiteral(" (%1)").arg(label);
        return t;
      }
    }
    return QString::fromStdString(s.instruction);
  };
  if (c.unexpected) {
    Vec3 u = c.rotation.norm() > 0 ? Vec3(c.rotation.normalized()) : Vec3::UnitZ();
    for (int j = 0; j < 3; ++j) u[j] = std::round(u[j] * 100.0) / 100.0 + 0.0;
    return tr("step %1: unexpected turn of %2 deg about body (%3, %4, %5), peak %6 deg/s")
               .arg(c.step + 1)
               .arg(c.angleMeasured * deg, 0, 'f', 2)
               .arg(u.x(), 0, 'f', 2)
               .arg(u.y(), 0, 'f', 2)
               .arg(u.z(), 0, 'f', 2)
               .arg(c.peakRate * deg, 0, 'f', 1) +
           tr(" - WARNING: it matches no step of the plan; expected: %1")
               .arg(st->rotation ? what(*st) : tr("hold still"));
  }
  if (c.skipped) {
    if (!st->rotation)
      return tr("step %1 (hold): skipped (the turn seen matches step %2)").arg(c.step + 1).arg(c.seenStep + 1);
    return tr("step %1 (rotation): not seen").arg(c.step + 1) +
           tr(" - WARNING: skipped: expected %1; the turn seen (%2 deg) matches step %3")
               .arg(what(*st))
               .arg(c.rotation.norm() * deg, 0, 'f', 2)
               .arg(c.seenStep + 1);
  }
  if (!st->rotation) {
    QString t = tr("step %1 (hold): %2 deg turned").arg(c.step + 1).arg(c.angleMeasured * deg, 0, 'f', 3);
    if (c.moved) t += tr(" - WARNING: the IMU moved during a hold (limit %1 deg)").arg(c.holdLimit * deg, 0, 'f', 2);
    return t;
  }
  QString t = tr("step %1 (rotation): %2 deg, axis error %3 deg, peak %4 deg/s")
                  .arg(c.step + 1)
                  .arg(c.angleMeasured * deg, 0, 'f', 2)
                  .arg(c.axisErrorAngle * deg, 0, 'f', 1)
                  .arg(c.peakRate * deg, 0, 'f', 1);
  // When it started against when it was due (from the detected progress, not the plan's clock).
  if (std::abs(c.timingOffset) < 0.05)
    t += tr(", started on time");
  else if (c.timingOffset > 0)
    t += tr(", started %1 s late").arg(c.timingOffset, 0, 'f', 1);
  else
    t += tr(", started %1 s early").arg(-c.timingOffset, 0, 'f', 1);
  QStringList warn;
  if (c.angleOff)
    warn << tr("angle %1 deg instead of %2 deg")
                .arg(c.angleMeasured * deg, 0, 'f', 2)
                .arg(c.anglePlanned * deg, 0, 'f', 2);
  if (c.axisOff) warn << tr("axis off by %1 deg (or the wrong sense)").arg(c.axisErrorAngle * deg, 0, 'f', 1);
  if (c.rateOff)
    warn << tr("peak rate %1 deg/s instead of %2 deg/s")
                .arg(c.peakRate * deg, 0, 'f', 1)
                .arg(c.ratePlanned * deg, 0, 'f', 1);
  if (!warn.isEmpty()) t += tr(" - WARNING: not done as planned: %1").arg(warn.join(QStringLiteral("; ")));
  return t;
}

QString ProcedurePanel::observabilityText(const ObservabilityStatus& o) {
  const QString name = stateLabel(o.state);
  if (o.observable) return tr("%1 observable (sigma reduced %2-fold)").arg(name).arg(o.degree, 0, 'f', 1);
  QString hint;
  if (o.state == kAlpha + 2 || o.state == kPhi + 2)
    hint = tr("rotate about a second axis");
  else if (o.state >= kAlpha)
    hint = tr("wait for more star frames");
  else if (o.state >= kEps && o.state < kNabla)
    hint = tr("hold still longer, then rotate heading");
  else if (o.state >= kNabla && o.state < kAlpha)
    hint = tr("tilt (roll) the IMU to separate it from the attitude error");
  else
    hint = tr("keep the session running");
  return tr("%1 not observable yet: %2").arg(name, hint);
}

QString ProcedurePanel::nextBestText(const ManeuverSuggestion& m, double t) {
  const double deg = 1.0 / units::kDeg;
  const QString state = m.worstState >= 0 ? QString::fromLatin1(kStateNames[m.worstState].data(),
                                                                static_cast<int>(kStateNames[m.worstState].size()))
                                          : QStringLiteral("?");
  QStringList lines;
  lines << tr("At %1 s: turn %2 %3 deg at %4 deg/s, then hold %5 s.")
               .arg(t, 0, 'f', 0)
               .arg(QString::fromStdString(m.axis))
               .arg(QString::asprintf("%+.0f", m.angle * deg))
               .arg(m.rate * deg, 0, 'f', 0)
               .arg(m.dwell, 0, 'f', 0);
  lines << tr("Predicted worst %1 sigma / initial sigma: %2 now, %3 after it (following the plan: %4, holding: %5).")
               .arg(state)
               .arg(m.worstRatioNow, 0, 'g', 3)
               .arg(m.worstRatioAfter, 0, 'g', 3)
               .arg(m.worstRatioPlan, 0, 'g', 3)
               .arg(m.worstRatioHold, 0, 'g', 3);
  if (!m.valid)
    lines << tr("No turn beats holding now: keep to the plan.");
  else if (m.confirmed)
    lines << tr("Checked against the plan: the prediction after it is at least as good as following the plan.");
  else
    lines << tr("Following the plan does better over the same time: keep to the plan.");
  const TableLimits tb = defaultTable(TableKind::TwoAxis);
  QStringList axes;
  for (const std::string& a : tb.axes) axes << QString::fromStdString(a);
  lines << tr("Table limits: axes %1, at most %2 deg/s.")
               .arg(axes.join(QStringLiteral(", ")))
               .arg(tb.maxRate * deg, 0, 'f', 0);
  return lines.join(QLatin1Char('\n'));
}

void ProcedurePanel::showNextBest(const LiveSnapshot& s) {
  if (!s.nextBest || (nextBest_ == s.nextBest && nextBestTime_ == s.nextBestTime)) return;
  nextBest_ = s.nextBest;
  nextBestTime_ = s.nextBestTime;
  nextBestLabel_->setText(nextBestText(*nextBest_, nextBestTime_));
  nextBestLabel_->setToolTip(QString::fromStdString(nextBest_->text));
}

void ProcedurePanel::apply(const LiveSnapshot& s) {
  showNextBest(s);
  if (!s.hasGuidance || s.guidance.stepCount == 0) {
    step_->setText(tr("No guidance (the plan has no steps)"));
  } else {
    const live::GuidanceState& g = s.guidance;
    const bool over = s.duration > 0 && s.engineTime >= s.duration - 1e-6;
    highest_ = std::max(highest_, g.step);
    if (g.step < 0) {
      step_->setText(tr("Waiting for data: %1 steps").arg(g.stepCount));
      countdown_->setText(QStringLiteral("—"));
      instruction_->setText(s.steps.empty() ? QString() : instructionText(s.steps.front()));
    } else if (over) {
      step_->setText(tr("Step %1 of %2: plan complete").arg(g.stepCount).arg(g.stepCount));
      countdown_->setText(QStringLiteral("0 s"));
      instruction_->setText(tr("Plan done: hold still"));
    } else {
      step_->setText(tr("Step %1 of %2").arg(g.step + 1).arg(g.stepCount));
      countdown_->setText(tr("%1 s").arg(std::ceil(std::max(0.0, g.remaining)), 0, 'f', 0));
      QString text = g.step < static_cast<int>(s.steps.size()) ? instructionText(s.steps[g.step])
                                                               : QString::fromStdString(g.instruction);
      // A slew's target is absolute (the plan's, or the sky's for point_at); the table stands at
      // whatever heading the room gives: say where the IMU stands now and what is left to turn.
      if (g.hasAttitude && g.step < static_cast<int>(s.steps.size()) &&
          s.steps[g.step].kind == live::GuidanceStep::Kind::Slew) {
        const double deg = 1.0 / units::kDeg;
        const double dyaw = std::remainder(s.steps[g.step].endAttitude.yaw - g.attitude.yaw, 2.0 * units::kPi);
        text += tr(" (now pitch %1, roll %2, heading %3 deg: heading %4 deg to go)")
                    .arg(g.attitude.pitch * deg, 0, 'f', 1)
                    .arg(g.attitude.roll * deg, 0, 'f', 1)
                    .arg(g.attitude.yaw * deg, 0, 'f', 1)
                    .arg(QString::asprintf("%+.1f", dyaw * deg));
      }
      instruction_->setText(text);
    }
    const bool rotating = g.step >= 0 && g.step < static_cast<int>(s.steps.size()) && s.steps[g.step].rotation && !over;
    instruction_->setStyleSheet(rotating ? QStringLiteral("color: #0040c0") : QString());
    const int ni = g.step + 1;
    next_->setText(g.next.empty() || over || ni >= static_cast<int>(s.steps.size())
                       ? tr("Next: end of the plan")
                       : tr("Next: %1").arg(instructionText(s.steps[ni])));
  }
  // Observability: the bias and installation states that are not observable yet, with what to do.
  QStringList lines;
  for (const ObservabilityStatus& o : s.observability)
    if (!o.observable && o.state >= kEps) lines << observabilityText(o);
  if (lines.isEmpty()) lines << tr("All bias and installation states are observable.");
  bool same = obs_->count() == lines.size();
  for (int i = 0; same && i < lines.size(); ++i) same = obs_->item(i)->text() == lines[i];
  if (!same) {
    obs_->clear();
    obs_->addItems(lines);
  }
}

}  // namespace starcal::gui
