// SPDX-License-Identifier: GPL-3.0-or-later
#include "observabilitycontroller.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "error.h"
#include "sky/pointing.h"

namespace starcal::gui {

WhatIfReport computeWhatIf(const Scenario& sc, const std::optional<Plan>& other, const std::string& otherName) {
  WhatIfReport w;
  ObservabilityOptions opt;
  opt.stepInterval = sc.filter.covarianceInterval;
  opt.historyInterval = 0.0;
  opt.runChecks = false;
  opt.segmentDetails = false;
  const ObservabilityReport base = analyzeObservability(sc, opt);
  w.base = base.finalSigma;
  w.baseDuration = base.duration;
  // As starcal-cli observability --without-segment: holds as durations, so that removing a
  // segment gives back its time and does not move the later absolute hold ends.
  const Plan plan = sc.plan.withDurations();
  const Trajectory traj(plan);
  for (std::size_t k = 0; k < plan.segments.size(); ++k) {
    WhatIfReport::Removal r;
    r.segment = static_cast<int>(k);
    if (k < traj.spans().size()) r.duration = traj.spans()[k].end - traj.spans()[k].start;
    Scenario s2 = sc;
    s2.plan = plan;
    s2.plan.segments.erase(s2.plan.segments.begin() + static_cast<std::ptrdiff_t>(k));
    try {
      if (s2.plan.segments.empty()) throw InputError("the plan would have no segment left");
      s2.plan.validate();
      r.sigma = analyzeObservability(s2, opt).finalSigma;
      r.valid = true;
    } catch (const std::exception& e) {
      r.error = e.what();
    }
    w.without.push_back(r);
  }
  if (other) {
    w.hasOther = true;
    w.otherName = otherName;
    try {
      Scenario s2 = sc;
      s2.plan = *other;
      s2.plan.validate();
      sky::resolvePointing(s2);
      const ObservabilityReport b = analyzeObservability(s2, opt);
      w.other = b.finalSigma;
      w.otherDuration = b.duration;
    } catch (const std::exception& e) {
      w.otherError = e.what();
    }
  }
  return w;
}

int worstGrowth(const StateVec& base, const StateVec& without, double* ratio) {
  int worst = -1;
  double best = 0.0;
  for (int k = kEps; k < kNumStates; ++k) {
    if (!(base[k] > 0) || !std::isfinite(without[k])) continue;
    const double q = without[k] / base[k];
    if (worst < 0 || q > best) {
      worst = k;
      best = q;
    }
  }
  if (ratio) *ratio = best;
  return worst;
}

WhatIfController::WhatIfController(QObject* parent, int debounceMs) : QObject(parent), worker_(new QObject) {
  qRegisterMetaType<WhatIfPtr>();
  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
  debounce_.setSingleShot(true);
  debounce_.setInterval(debounceMs);
  connect(&debounce_, &QTimer::timeout, this, &WhatIfController::launch);
  thread_.setObjectName(QStringLiteral("starcal-whatif"));
  thread_.start(QThread::LowPriority);
}

WhatIfController::~WhatIfController() {
  thread_.quit();
  thread_.wait();
}

void WhatIfController::request(const Scenario& sc, const std::optional<Plan>& other, const std::string& otherName) {
  pending_ = sc;
  other_ = other;
  otherName_ = otherName;
  havePending_ = true;
  debounce_.start();
}

void WhatIfController::launch() {
  if (!havePending_ || running_) return;
  havePending_ = false;
  running_ = true;
  const int gen = ++generation_;
  const Scenario sc = pending_;
  const std::optional<Plan> other = other_;
  const std::string name = otherName_;
  // The destructor waits for the thread, so ctl outlives the job; the reply is an event posted to
  // ctl, dropped if ctl is deleted before it is delivered.
  WhatIfController* ctl = this;
  QMetaObject::invokeMethod(
      worker_,
      [ctl, gen, sc, other, name] {
        WhatIfPtr r;
        QString err;
        try {
          r = std::make_shared<WhatIfReport>(computeWhatIf(sc, other, name));
        } catch (const std::exception& e) {
          err = QString::fromStdString(e.what());
        }
        QMetaObject::invokeMethod(
            ctl,
            [ctl, gen, r, err] {
              ctl->running_ = false;
              if (gen == ctl->generation_ && !ctl->havePending_) {
                if (r) {
                  ctl->last_ = r;
                  emit ctl->ready(r);
                } else {
                  emit ctl->failed(err);
                }
              }
              if (ctl->havePending_ && !ctl->debounce_.isActive()) ctl->launch();
            },
            Qt::QueuedConnection);
      },
      Qt::QueuedConnection);
}

ObservabilityPtr ObservabilityController::analyzeNow(const Scenario& sc) {
  ObservabilityOptions opt;
  opt.stepInterval = sc.filter.covarianceInterval;
  opt.target = sc.sigmaTarget;
  return std::make_shared<ObservabilityReport>(analyzeObservability(sc, opt));
}

ObservabilityPtr ObservabilityController::lastFor(const Scenario& sc) const {
  if (!last_ || lastJson_.empty()) return nullptr;
  return sc.toJson().dump() == lastJson_ ? last_ : nullptr;
}

void ObservabilityWorker::analyze(int generation, const Scenario& sc) {
  try {
    emit done(generation, ObservabilityController::analyzeNow(sc));
  } catch (const std::exception& e) {
    emit failed(generation, QString::fromStdString(e.what()));
  }
}

bool ObservabilityController::available() { return true; }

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
      lastJson_ = runningJson_;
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
  emit requested(sc);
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
  runningJson_ = sc.toJson().dump();
  QMetaObject::invokeMethod(
      w, [w, gen, sc] { w->analyze(gen, sc); }, Qt::QueuedConnection);
}

}  // namespace starcal::gui
