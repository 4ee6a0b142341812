// SPDX-License-Identifier: GPL-3.0-or-later
#include "designdialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

#include "error.h"
#include "units.h"

namespace starcal::gui {

DesignDialog::DesignDialog(const Scenario& sc, std::function<void(const Plan&)> load, QWidget* parent)
    : QDialog(parent), sc_(sc), load_(std::move(load)) {
  setWindowTitle(tr("Design plan"));
  auto* form = new QFormLayout;
  target_ = new QLineEdit(QStringLiteral("alpha=1,1,3"));
  target_->setToolTip(tr("1-sigma to reach, display units: alpha=1,1,3[,eps=...,nabla=...] or alpha_z=3"));
  form->addRow(tr("Target"), target_);
  table_ = new QComboBox;
  table_->addItems({QStringLiteral("two-axis"), QStringLiteral("three-axis"), QStringLiteral("manual")});
  form->addRow(tr("Table"), table_);
  axes_ = new QLineEdit;
  form->addRow(tr("Axes"), axes_);
  auto spin = [](double lo, double hi, int dec, const QString& suffix) {
    auto* s = new QDoubleSpinBox;
    s->setRange(lo, hi);
    s->setDecimals(dec);
    s->setSuffix(suffix);
    return s;
  };
  rate_ = spin(0.1, 1000, 1, tr(" deg/s"));
  accel_ = spin(0, 1000, 1, tr(" deg/s²"));
  accel_->setSpecialValueText(tr("none"));
  settle_ = spin(0, 3600, 0, tr(" s"));
  duration_ = spin(10, 36000, 0, tr(" s"));
  form->addRow(tr("Max rate"), rate_);
  form->addRow(tr("Max acceleration"), accel_);
  form->addRow(tr("Settle"), settle_);
  form->addRow(tr("Max duration"), duration_);
  progress_ = new QProgressBar;
  progress_->setRange(0, 1000);
  status_ = new QLabel;
  text_ = new QPlainTextEdit;
  text_->setReadOnly(true);
  text_->setMinimumSize(560, 240);
  auto* buttons = new QDialogButtonBox;
  designBtn_ = buttons->addButton(tr("&Design"), QDialogButtonBox::ActionRole);
  cancelBtn_ = buttons->addButton(tr("&Cancel search"), QDialogButtonBox::ActionRole);
  loadBtn_ = buttons->addButton(tr("&Load into plan editor"), QDialogButtonBox::AcceptRole);
  buttons->addButton(QDialogButtonBox::Close);
  cancelBtn_->setEnabled(false);
  loadBtn_->setEnabled(false);
  auto* lay = new QVBoxLayout(this);
  lay->addLayout(form);
  lay->addWidget(progress_);
  lay->addWidget(status_);
  lay->addWidget(text_, 1);
  lay->addWidget(buttons);
  connect(table_, &QComboBox::currentIndexChanged, this, [this] { applyDefaults(); });
  connect(designBtn_, &QPushButton::clicked, this, &DesignDialog::startDesign);
  connect(cancelBtn_, &QPushButton::clicked, this, [this] { cancel_ = true; });
  qRegisterMetaType<std::shared_ptr<starcal::DesignResult>>();
  worker_ = new DesignWorker;
  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
  connect(worker_, &DesignWorker::progressed, this, [this](double f, const QString& w) {
    progress_->setValue(static_cast<int>(1000 * f));
    status_->setText(w);
  });
  connect(worker_, &DesignWorker::finished, this, &DesignDialog::done);
  thread_.setObjectName(QStringLiteral("design"));
  thread_.start();
  connect(loadBtn_, &QPushButton::clicked, this, [this] {
    if (result_ && load_) load_(result_->plan);
    accept();
  });
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  applyDefaults();
}

DesignDialog::~DesignDialog() {
  cancel_ = true;
  thread_.quit();
  thread_.wait();
}

void DesignDialog::applyDefaults() {
  const TableLimits t = defaultTable(parseTableKind(table_->currentText().toStdString()));
  QString ax;
  for (const auto& a : t.axes) ax += (ax.isEmpty() ? "" : ",") + QString::fromStdString(a);
  axes_->setText(ax);
  rate_->setValue(t.maxRate / units::kDeg);
  accel_->setValue(t.maxAccel ? *t.maxAccel / units::kDeg : 0.0);
  settle_->setValue(t.settle);
  duration_->setValue(t.maxDuration);
}

void DesignDialog::startDesign() {
  if (running_) return;
  DesignOptions opt;
  try {
    opt.target = parseDesignTargets(target_->text().toStdString());
    opt.table = defaultTable(parseTableKind(table_->currentText().toStdString()));
    opt.table.axes.clear();
    for (const QString& a : axes_->text().split(',', Qt::SkipEmptyParts))
      opt.table.axes.push_back(a.trimmed().toStdString());
    opt.table.maxRate = rate_->value() * units::kDeg;
    if (accel_->value() > 0)
      opt.table.maxAccel = accel_->value() * units::kDeg;
    else
      opt.table.maxAccel.reset();
    opt.table.settle = settle_->value();
    opt.table.maxDuration = duration_->value();
    validateTable(opt.table);
  } catch (const InputError& e) {
    status_->setText(QString::fromStdString(e.what()));
    return;
  }
  cancel_ = false;
  opt.cancel = &cancel_;
  designBtn_->setEnabled(false);
  cancelBtn_->setEnabled(true);
  loadBtn_->setEnabled(false);
  text_->clear();
  running_ = true;
  const Scenario sc = sc_;
  DesignWorker* w = worker_;
  QMetaObject::invokeMethod(
      worker_, [w, sc, opt] { w->run(sc, opt); }, Qt::QueuedConnection);
}

void DesignWorker::run(const Scenario& sc, DesignOptions opt) {
  opt.progress = [this](double f, const std::string& what) { emit progressed(f, QString::fromStdString(what)); };
  std::shared_ptr<DesignResult> r;
  QString err;
  try {
    r = std::make_shared<DesignResult>(designPlan(sc, opt));
  } catch (const std::exception& e) {
    err = QString::fromStdString(e.what());
  }
  emit finished(r, err);
}

void DesignDialog::done(std::shared_ptr<DesignResult> r, QString error) {
  running_ = false;
  designBtn_->setEnabled(true);
  cancelBtn_->setEnabled(false);
  if (!r) {
    status_->setText(tr("Design failed: %1").arg(error));
    emit finished(false);
    return;
  }
  result_ = r;
  QString t;
  if (r->cancelled) t += tr("Search cancelled.\n");
  if (r->reached)
    t += tr("Reached: a %1 s plan (the paper plan takes %2 s), %3 predictions in %4 s.\n")
             .arg(r->duration, 0, 'f', 0)
             .arg(r->paperDuration, 0, 'f', 0)
             .arg(r->evaluations)
             .arg(r->searchSeconds, 0, 'f', 1);
  else
    t += tr("Not reached within the limits:\n%1\nBest plan found: %2 s.\n")
             .arg(QString::fromStdString(r->refusal))
             .arg(r->duration, 0, 'f', 0);
  for (const DesignSegmentNote& n : r->notes)
    t += QStringLiteral("%1  end %2 s  %3\n")
             .arg(n.segment + 1, 2)
             .arg(n.end, 7, 'f', 1)
             .arg(QString::fromStdString(n.text));
  t += tr("\nstate      target    designed  paper plan\n");
  for (int i = 0; i < kNumStates; ++i) {
    if (i >= kDv && i < kEps) continue;
    const double k = stateScale(i);
    t += QStringLiteral("%1 %2 %3 %4 %5\n")
             .arg(QString::fromUtf8(kStateNames[i].data(), static_cast<int>(kStateNames[i].size())), -9)
             .arg(r->target[i] > 0 ? QString::number(r->target[i] * k, 'g', 4) : QStringLiteral("-"), 9)
             .arg(r->sigma[i] * k, 10, 'g', 4)
             .arg(r->paperSigma[i] * k, 11, 'g', 4)
             .arg(QString::fromUtf8(stateUnit(i).data(), static_cast<int>(stateUnit(i).size())));
  }
  text_->setPlainText(t);
  progress_->setValue(1000);
  status_->setText(r->reached ? tr("Reached") : tr("Not reached"));
  loadBtn_->setEnabled(true);
  emit finished(r->reached);
}

}  // namespace starcal::gui
