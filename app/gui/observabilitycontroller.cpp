// SPDX-License-Identifier: GPL-3.0-or-later
#include "observabilitycontroller.h"

namespace starcal::gui {

void ObservabilityWorker::analyze(int generation, const Scenario& sc) {
#ifdef STARCAL_HAVE_OBSERVABILITY
  try {
    ObservabilityOptions opt;
    opt.stepInterval = sc.filter.covarianceInterval;
    auto r = std::make_shared<ObservabilityReport>(analyzeObservability(sc, opt));
    emit done(generation, r);
  } catch (const std::exception& e) {
    emit failed(generation, QString::fromStdString(e.what()));
  }
#else
  (void)sc;
  emit failed(generation, tr("the observability analysis is not part of this build of the core"));
#endif
}

bool ObservabilityController::available() {
#ifdef STARCAL_HAVE_OBSERVABILITY
  return true;
#else
  return false;
#endif
}

ObservabilityController::ObservabilityController(QObject* parent, int debounceMs)
    : QObject(parent), worker_(new ObservabilityWorker) {
  qRegisterMetaType<ObservabilityPtr>();
  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
  debounce_.setObjectName(QStringLiteral("observability-debounce"));
  debounce_.setSingleShot(true);
  debounce_.setInterval(debounceMs);
  connect(&debounce_, &QTimer::timeout, this, &ObservabilityController::launch);
  connect(worker_, &ObservabilityWorker::done, this, [this](int gen, ObservabilityPtr r) {
    running_ = false;
    if (gen == generation_ && !havePending_) {
      last_ = r;
      emit reportReady(r);
    }
    if (havePending_ && !debounce_.isActive()) launch();
  });
  connect(worker_, &ObservabilityWorker::failed, this, [this](int gen, const QString& m) {
    running_ = false;
    if (gen == generation_ && !havePending_) emit failed(m);
    if (havePending_ && !debounce_.isActive()) launch();
  });
  thread_.setObjectName(QStringLiteral("starcal-observability"));
  thread_.start(QThread::LowPriority);
}

ObservabilityController::~ObservabilityController() {
  thread_.quit();
  thread_.wait();
}

void ObservabilityController::request(const Scenario& sc) {
  pending_ = sc;
  havePending_ = true;
  debounce_.start();
}

void ObservabilityController::launch() {
  if (!havePending_ || running_) return;
  havePending_ = false;
  running_ = true;
  const int gen = ++generation_;
  emit computing();
  ObservabilityWorker* w = worker_;
  const Scenario sc = pending_;
  QMetaObject::invokeMethod(w, [w, gen, sc] { w->analyze(gen, sc); }, Qt::QueuedConnection);
}

}  // namespace starcal::gui
