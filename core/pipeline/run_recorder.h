// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file run_recorder.h
/// The one recorder of a run, whatever its source: bounded history rows and innovation rows.
#include <cstddef>
#include <functional>
#include <limits>
#include <vector>

#include "run_result.h"

namespace starcal {

/// A history with a hard bound: when it would exceed maxRows it drops every other row and
/// doubles its interval, so a 10-hour session keeps a fixed memory.
template <typename Row>
class DecimatedHistory {
 public:
  DecimatedHistory(double interval = 1.0, std::size_t maxRows = 20000) : interval_(interval), max_(maxRows) {}
  bool due(double t) const { return rows_.empty() || t >= next_ - 1e-9; }
  /// The time from which due(t) is true.
  double dueAt() const { return rows_.empty() ? -std::numeric_limits<double>::infinity() : next_ - 1e-9; }
  void push(const Row& r) {
    rows_.push_back(r);
    next_ = r.t + interval_;
    if (rows_.size() > max_) {
      std::vector<Row> half;
      half.reserve(rows_.size() / 2 + 1);
      for (std::size_t i = 0; i < rows_.size(); i += 2) half.push_back(rows_[i]);
      rows_.swap(half);
      interval_ *= 2.0;
    }
  }
  const std::vector<Row>& rows() const { return rows_; }
  double interval() const { return interval_; }

 private:
  double interval_;
  std::size_t max_;
  double next_ = 0.0;
  std::vector<Row> rows_;
};

/// The one recorder of a run, whatever its source: history rows and one innovation row per
/// star update, each bounded (DecimatedHistory), each also handed to a callback as it comes.
class RunRecorder {
 public:
  RunRecorder(double historyInterval, std::size_t maxRows, bool keepInnovations,
              std::function<void(const HistoryRow&)> onRow = {},
              std::function<void(const InnovationRow&)> onInnovation = {})
      : hist_(historyInterval > 0 ? historyInterval : 1e300, maxRows),
        innov_(0.0, maxRows),
        keepRows_(historyInterval > 0),
        keepInnov_(keepInnovations),
        onRow_(std::move(onRow)),
        onInnov_(std::move(onInnovation)) {}
  bool keepsRows() const { return keepRows_; }
  /// Whether a history row is due at engine time t.
  bool due(double t) const { return keepRows_ && hist_.due(t); }
  /// The engine time from which a row is due (+inf when no rows are kept).
  double dueAt() const { return keepRows_ ? hist_.dueAt() : std::numeric_limits<double>::infinity(); }
  double interval() const { return hist_.interval(); }
  void row(const HistoryRow& r) {
    if (!keepRows_) return;
    hist_.push(r);
    if (onRow_) onRow_(r);
  }
  /// The engine's answer to a star frame, one row per star.
  void stars(const StarFrame& f, const std::vector<UpdateInfo>& infos) {
    if (!keepInnov_ && !onInnov_) return;
    for (std::size_t i = 0; i < infos.size() && i < f.stars.size(); ++i) {
      const InnovationRow ir = InnovationRow::of(f.t, f.stars[i], infos[i]);
      if (keepInnov_) innov_.push(ir);
      if (onInnov_) onInnov_(ir);
    }
    if (f.attitude && infos.size() > f.stars.size()) {
      // The attitude measurement: star id -1, 3 dof, the boresight as its direction.
      StarMeasurement bore;
      bore.id = -1;
      const InnovationRow ir = InnovationRow::of(f.t, bore, infos[f.stars.size()]);
      if (keepInnov_) innov_.push(ir);
      if (onInnov_) onInnov_(ir);
    }
  }
  const std::vector<HistoryRow>& history() const { return hist_.rows(); }
  const std::vector<InnovationRow>& innovations() const { return innov_.rows(); }

 private:
  DecimatedHistory<HistoryRow> hist_;
  DecimatedHistory<InnovationRow> innov_;
  bool keepRows_, keepInnov_;
  std::function<void(const HistoryRow&)> onRow_;
  std::function<void(const InnovationRow&)> onInnov_;
};

}  // namespace starcal
