// SPDX-License-Identifier: GPL-3.0-or-later
#include "noisedialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSaveFile>
#include <QSettings>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include <array>
#include <cstring>

#include <nlohmann/json.hpp>

#include "allanplot.h"
#include "error.h"
#include "logs/log_reader.h"
#include "scenarioform.h"
#include "units.h"

namespace starcal::gui {

using noise::Term;

namespace {

/// The display unit of the core (ASCII) as the window shows it.
QString prettyUnit(const char* u) {
  static const char* const map[][2] = {
      {"deg/sqrt(h)", "°/√h"},
      {"ug/sqrt(Hz)", "µg/√Hz"},
      {"deg/h/sqrt(h)", "°/h/√h"},
      {"ug/sqrt(h)", "µg/√h"},
      {"deg/h/h", "°/h²"},
      {"ug/h", "µg/h"},
      {"deg/h", "°/h"},
      {"ug", "µg"},
      {"arcsec", "″"},
      {"mm/s", "mm/s"},
  };
  for (const auto& m : map)
    if (std::strcmp(u, m[0]) == 0) return QString::fromUtf8(m[1]);
  return QString::fromUtf8(u);
}

QString termTitle(Term t) {
  switch (t) {
    case Term::Quantization: return NoiseDialog::tr("Quantization");
    case Term::White: return NoiseDialog::tr("White noise (ARW / VRW)");
    case Term::BiasInstability: return NoiseDialog::tr("Bias instability");
    case Term::RateRandomWalk: return NoiseDialog::tr("Rate random walk");
    case Term::RateRamp: return NoiseDialog::tr("Rate ramp");
  }
  return {};
}

QString channelTitle(int c) {
  static const char* axes[3] = {"x", "y", "z"};
  return c < 3 ? NoiseDialog::tr("gyro %1").arg(QLatin1String(axes[c]))
               : NoiseDialog::tr("accel %1").arg(QLatin1String(axes[c - 3]));
}

/// Why a term was not seen (the core's phrase), in the UI language.
QString whyText(const std::string& why) {
  if (why.rfind("never the largest", 0) == 0) return NoiseDialog::tr("never the largest term");
  if (why.rfind("not in the fit", 0) == 0) return NoiseDialog::tr("not in the fit (its best value is 0)");
  if (why.rfind("the largest term at one tau", 0) == 0) return NoiseDialog::tr("the largest term at one τ only");
  if (why.rfind("only ", 0) == 0) {
    const double z = QString::fromStdString(why.substr(5)).section(QLatin1Char(' '), 0, 0).toDouble();
    return NoiseDialog::tr("only %1 σ above 0").arg(z, 0, 'f', 1);
  }
  if (why.rfind("too few points", 0) == 0) return NoiseDialog::tr("too few points to fit");
  return QString::fromStdString(why);
}

QString warningTitle(const std::string& code) {
  if (code == "too_short_bias_instability") return NoiseDialog::tr("Too short for the bias instability");
  if (code == "not_static") return NoiseDialog::tr("Not static");
  if (code == "vibration") return NoiseDialog::tr("Vibration");
  if (code == "gaps") return NoiseDialog::tr("Gaps");
  if (code == "clock_jumps") return NoiseDialog::tr("Clock jumps");
  if (code == "imu_sources") return NoiseDialog::tr("Other IMU sources");
  if (code == "damaged") return NoiseDialog::tr("Damaged recording");
  return QString::fromStdString(code);
}

}  // namespace

void NoiseWorker::analyze(const QString& path, const QString& format, const QString& columns, const QString& axes) {
  try {
    live::ImuLogOptions lo;
    lo.format = format.toStdString();
    lo.columns = columns.trimmed().toStdString();
    if (!axes.trimmed().isEmpty()) lo.axes = live::parseAxisMap(axes.trimmed().toStdString(), "axes");
    noise::NoiseOptions no;
    no.cancel = cancel_;
    no.progress = [this](double f) { emit progress(f); };  // every 1 %: at most 100 signals
    auto r = std::make_shared<noise::NoiseReport>(noise::analyzeImuFile(path.toStdString(), lo, no));
    emit finished(r, QString());
  } catch (const std::exception& e) {
    emit finished(nullptr, QString::fromStdString(e.what()));
  }
}

UseNoiseCommand::UseNoiseCommand(ScenarioForm* form, const ImuConfig& fitted, std::function<void()> changed,
                                 const QString& text)
    : QUndoCommand(text), form_(form), before_(form->scenario().imu), after_(fitted), changed_(std::move(changed)) {}

void UseNoiseCommand::apply(const ImuConfig& c) {
  Scenario s = form_->scenario();
  s.imu.arw = c.arw;
  s.imu.vrw = c.vrw;
  s.imu.gyroBiasInstability = c.gyroBiasInstability;
  s.imu.accelBiasInstability = c.accelBiasInstability;
  s.imu.gyroRrw = c.gyroRrw;
  s.imu.accelRrw = c.accelRrw;
  form_->setScenario(s);
  if (changed_) changed_();
}
void UseNoiseCommand::redo() { apply(after_); }
void UseNoiseCommand::undo() { apply(before_); }

NoiseDialog::NoiseDialog(std::function<Scenario()> current, std::function<void(const Scenario&)> use, QWidget* parent)
    : QDialog(parent), current_(std::move(current)), use_(std::move(use)) {
  setWindowTitle(tr("IMU noise"));
  qRegisterMetaType<NoiseReportPtr>("starcal::gui::NoiseReportPtr");
  // The log and how to read it.
  file_ = new QLineEdit;
  file_->setPlaceholderText(tr("a static IMU log (text, any layout import reads) or a recording (.scr)"));
  auto* browse = new QPushButton(tr("&Browse…"));
  format_ = new QComboBox;
  format_->addItems(
      {QStringLiteral("auto"), QStringLiteral("starcal"), QStringLiteral("kf-gins"), QStringLiteral("psins")});
  axes_ = new QLineEdit;
  axes_->setPlaceholderText(tr("the layout's"));
  axes_->setToolTip(tr("axis map: rfu, frd, flu, a signed permutation such as y,x,-z, or 9 numbers"));
  columns_ = new QLineEdit;
  columns_->setPlaceholderText(tr("the file's header"));
  columns_->setToolTip(tr("column map: a header line for a file without one, e.g. t[s] gyro_x[deg/s] ..."));
  analyzeBtn_ = new QPushButton(tr("&Analyse"));
  cancelBtn_ = new QPushButton(tr("&Cancel"));
  cancelBtn_->setEnabled(false);
  auto* top = new QHBoxLayout;
  top->addWidget(new QLabel(tr("Log")));
  top->addWidget(file_, 3);
  top->addWidget(browse);
  top->addWidget(new QLabel(tr("Format")));
  top->addWidget(format_);
  top->addWidget(new QLabel(tr("Axes")));
  top->addWidget(axes_, 1);
  top->addWidget(new QLabel(tr("Columns")));
  top->addWidget(columns_, 1);
  top->addWidget(analyzeBtn_);
  top->addWidget(cancelBtn_);
  progress_ = new QProgressBar;
  progress_->setRange(0, 1000);
  progress_->setTextVisible(false);
  progress_->setMaximumHeight(12);
  status_ =
      new QLabel(tr("Open a static log: at least an hour for the white noise, several for the bias "
                    "instability."));
  status_->setWordWrap(true);
  // The curves.
  gyroPlot_ = new AllanPlot;
  accelPlot_ = new AllanPlot;
  auto* plots = new QSplitter(Qt::Horizontal);
  plots->addWidget(gyroPlot_);
  plots->addWidget(accelPlot_);
  // The terms: a row per channel, a column per term.
  table_ = new QTableWidget(noise::kChannels, noise::kTerms);
  for (int j = 0; j < noise::kTerms; ++j)
    table_->setHorizontalHeaderItem(j, new QTableWidgetItem(termTitle(static_cast<Term>(j))));
  for (int c = 0; c < noise::kChannels; ++c) table_->setVerticalHeaderItem(c, new QTableWidgetItem(channelTitle(c)));
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table_->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);
  warnings_ = new QPlainTextEdit;
  warnings_->setReadOnly(true);
  warnings_->setMaximumHeight(4 * fontMetrics().lineSpacing() + 12);
  warnings_->setPlaceholderText(tr("Warnings about the log appear here."));
  for (int c = 0; c < noise::kChannels; ++c)
    for (int j = 0; j < noise::kTerms; ++j) table_->setItem(c, j, new QTableWidgetItem(QStringLiteral("-")));
  table_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  table_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  auto* buttons = new QDialogButtonBox;
  useBtn_ = buttons->addButton(tr("&Use in scenario"), QDialogButtonBox::ActionRole);
  useBtn_->setToolTip(
      tr("put the terms seen on all three axes into the scenario's IMU noise keys (Edit > Undo "
         "takes them back)"));
  saveBtn_ = buttons->addButton(tr("&Save JSON…"), QDialogButtonBox::ActionRole);
  buttons->addButton(QDialogButtonBox::Close);
  useBtn_->setEnabled(false);
  saveBtn_->setEnabled(false);
  auto* lay = new QVBoxLayout(this);
  lay->addLayout(top);
  lay->addWidget(progress_);
  lay->addWidget(status_);
  lay->addWidget(plots, 1);
  lay->addWidget(table_);
  lay->addWidget(warnings_);
  lay->addWidget(buttons);

  // The worker lives on the dialog's thread until the dialog goes (the destructor cancels and waits).
  auto* worker = new NoiseWorker(&cancel_);
  worker->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker, &QObject::deleteLater);
  connect(this, &NoiseDialog::analyzeRequested, worker, &NoiseWorker::analyze);
  connect(worker, &NoiseWorker::progress, this, [this](double f) { progress_->setValue(static_cast<int>(1000 * f)); });
  connect(worker, &NoiseWorker::finished, this, &NoiseDialog::done);
  thread_.setObjectName(QStringLiteral("starcal-noise"));
  thread_.start();

  connect(browse, &QPushButton::clicked, this, [this] {
    const QString dir = QSettings().value(QStringLiteral("files/lastNoiseDir")).toString();
    const QString p = QFileDialog::getOpenFileName(this, tr("Static IMU log"), dir,
                                                   tr("IMU logs and recordings (*.txt *.csv *.dat *.imu *.scr);;All "
                                                      "files (*)"));
    if (p.isEmpty()) return;
    QSettings().setValue(QStringLiteral("files/lastNoiseDir"), QFileInfo(p).absolutePath());
    setFile(p);
    start();
  });
  connect(analyzeBtn_, &QPushButton::clicked, this, &NoiseDialog::start);
  connect(cancelBtn_, &QPushButton::clicked, this, [this] { cancel_ = true; });
  connect(useBtn_, &QPushButton::clicked, this, &NoiseDialog::useInScenario);
  connect(saveBtn_, &QPushButton::clicked, this, [this] {
    if (!report_) return;
    const QString p = QFileDialog::getSaveFileName(this, tr("Save the noise report"), QStringLiteral("noise.json"),
                                                   tr("JSON files (*.json)"));
    if (p.isEmpty()) return;
    QSaveFile f(p);
    const std::string text = noise::noiseJson(*report_).dump(2) + "\n";
    if (!f.open(QIODevice::WriteOnly) || f.write(text.data(), static_cast<qint64>(text.size())) < 0 || !f.commit())
      status_->setText(tr("Could not write %1: %2").arg(p, f.errorString()));
  });
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  fitTable();
  resize(1200, 760);
}

void NoiseDialog::fitTable() {
  // Six rows, no more: the plots take the rest of the height.
  table_->resizeRowsToContents();
  table_->setFixedHeight(table_->horizontalHeader()->sizeHint().height() + table_->verticalHeader()->length() +
                         2 * table_->frameWidth());
}

NoiseDialog::~NoiseDialog() {
  cancel_ = true;
  thread_.quit();
  thread_.wait();
}

void NoiseDialog::setFile(const QString& path) { file_->setText(path); }
void NoiseDialog::setAxes(const QString& map) { axes_->setText(map); }

void NoiseDialog::start() {
  if (running_) return;
  const QString path = file_->text().trimmed();
  if (path.isEmpty()) {
    status_->setText(tr("Choose a log first."));
    return;
  }
  cancel_ = false;
  running_ = true;
  analyzeBtn_->setEnabled(false);
  cancelBtn_->setEnabled(true);
  useBtn_->setEnabled(false);
  progress_->setValue(0);
  status_->setText(tr("Reading and analysing %1…").arg(QFileInfo(path).fileName()));
  emit analyzeRequested(path, format_->currentText(), columns_->text(), axes_->text());
}

void NoiseDialog::done(NoiseReportPtr r, const QString& error) {
  running_ = false;
  analyzeBtn_->setEnabled(true);
  cancelBtn_->setEnabled(false);
  if (!r) {
    status_->setText(tr("The log could not be analysed: %1").arg(error));
    emit finished(false);
    return;
  }
  if (r->cancelled) {
    status_->setText(tr("Cancelled."));
    progress_->setValue(0);
    emit finished(false);
    return;
  }
  report_ = r;
  progress_->setValue(1000);
  showReport();
  emit finished(true);
}

void NoiseDialog::showReport() {
  const noise::NoiseReport& r = *report_;
  status_->setText(tr("%1: %2 samples at %3 ms over %4 h (%5), τ from %6 s to %7 s")
                       .arg(QFileInfo(QString::fromStdString(r.file)).fileName())
                       .arg(r.samples)
                       .arg(r.periodS * 1e3, 0, 'g', 4)
                       .arg(r.durationS / 3600.0, 0, 'f', 2)
                       .arg(QString::fromStdString(r.format))
                       .arg(r.periodS, 0, 'g', 3)
                       .arg(r.maxTauS, 0, 'g', 4));
  const std::array<QString, 3> gyroNames{channelTitle(0), channelTitle(1), channelTitle(2)},
      accelNames{channelTitle(3), channelTitle(4), channelTitle(5)};
  gyroPlot_->setCurves(tr("Gyroscopes"), prettyUnit("deg/h"), 1.0 / units::kDegPerHour, gyroNames,
                       {&r.channels[0].curve, &r.channels[1].curve, &r.channels[2].curve});
  accelPlot_->setCurves(tr("Accelerometers"), prettyUnit("ug"), 1.0 / units::kMicroG, accelNames,
                        {&r.channels[3].curve, &r.channels[4].curve, &r.channels[5].curve});
  int seenAll = 0;
  for (int c = 0; c < noise::kChannels; ++c) {
    for (const noise::TermFit& t : r.channels[c].curve.fit.terms) {
      const noise::TermUnit u = noise::termUnit(t.term, noise::isGyro(c));
      QString text, tip;
      if (t.seen) {
        text = QStringLiteral("%1 ± %2 %3")
                   .arg(t.value * u.perSi, 0, 'g', 4)
                   .arg(t.sigma * u.perSi, 0, 'g', 2)
                   .arg(prettyUnit(u.display));
        tip = tr("%1 %2 (SI); the largest term for τ from %3 s to %4 s")
                  .arg(t.value, 0, 'g', 5)
                  .arg(QString::fromUtf8(u.si))
                  .arg(t.tauLo, 0, 'g', 3)
                  .arg(t.tauHi, 0, 'g', 4);
        if (t.term == Term::White && !noise::isGyro(c)) tip += tr("; %1 m/s/√h").arg(t.value * 60.0, 0, 'g', 4);
      } else {
        text = t.bound > 0 ? tr("not seen (< %1 %2)").arg(t.bound * u.perSi, 0, 'g', 3).arg(prettyUnit(u.display))
                           : tr("not seen");
        tip = whyText(t.why);
      }
      auto* item = new QTableWidgetItem(text);
      item->setToolTip(tip);
      if (!t.seen) item->setForeground(palette().color(QPalette::Disabled, QPalette::Text));
      table_->setItem(c, static_cast<int>(t.term), item);
    }
  }
  // "Use in scenario" when at least one key would be written.
  std::vector<std::string> notes;
  try {
    noise::withFittedNoise(current_ ? current_() : Scenario(), r, &notes);
    for (const std::string& n : notes) seenAll += n.find(" = [") != std::string::npos;
  } catch (const std::exception&) {
    seenAll = 0;
  }
  fitTable();
  useBtn_->setEnabled(seenAll > 0 && use_);
  saveBtn_->setEnabled(true);
  QString w;
  for (const noise::NoiseWarning& x : r.warnings)
    w += QStringLiteral("• ") + warningTitle(x.code) + tr(": ") + QString::fromStdString(x.message) + QLatin1Char('\n');
  warnings_->setPlainText(w.isEmpty() ? tr("No warnings: the log looks static, without gaps or clock jumps.") : w);
}

void NoiseDialog::useInScenario() {
  if (!report_ || !use_ || !current_) return;
  std::vector<std::string> notes;
  try {
    const Scenario s = noise::withFittedNoise(current_(), *report_, &notes);
    use_(s);
  } catch (const std::exception& e) {
    status_->setText(tr("Not used: %1").arg(QString::fromStdString(e.what())));
    return;
  }
  int written = 0;
  for (const std::string& n : notes) written += n.find(" = [") != std::string::npos;
  status_->setText(tr("%n scenario key(s) set from the fit (Edit > Undo takes them back).", nullptr, written));
}

}  // namespace starcal::gui
