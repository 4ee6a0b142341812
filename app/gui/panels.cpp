// SPDX-License-Identifier: GPL-3.0-or-later
#include "panels.h"

#include <algorithm>
#include <fstream>
#include <limits>

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QFileDialog>
#include <QFileInfo>
#include <QFontMetrics>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QStyle>
#include <QTableWidget>
#include <QVBoxLayout>

#include "error.h"
#include "observabilityplot.h"
#include "plotstyle.h"
#include "states.h"
#include "units.h"

namespace starcal::gui {

namespace {

QTableWidgetItem* cell(const QString& text, bool right = true) {
  auto* it = new QTableWidgetItem(text);
  it->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
  if (right) it->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return it;
}

QString fmt(double v, int prec = 4) { return std::isfinite(v) ? QString::number(v, 'g', prec) : QStringLiteral("—"); }

void compactTable(QTableWidget* t) {
  t->verticalHeader()->setVisible(false);
  t->verticalHeader()->setDefaultSectionSize(t->fontMetrics().height() + 6);
  t->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
  t->horizontalHeader()->setStretchLastSection(true);
  t->setEditTriggers(QAbstractItemView::NoEditTriggers);
  t->setAlternatingRowColors(true);
}

}  // namespace

ObservabilityPanel::ObservabilityPanel(QWidget* parent) : QWidget(parent) {
  plot_ = new ObservabilityPlot(this);
  buildTargetTable();
  checks_ = new QListWidget(this);
  checks_->setObjectName(QStringLiteral("plan-checks"));
  checks_->setWordWrap(true);
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  buildWhatIf();
  layOut();
  setFailed(tr("No analysis yet."));
  refreshTargets();
}

void ObservabilityPanel::buildTargetTable() {
  table_ = new QTableWidget(kNumStates, ColCount, this);
  table_->setObjectName(QStringLiteral("predicted-sigma"));
  table_->setHorizontalHeaderLabels(
      {tr("State"), tr("Unit"), tr("Predicted σ"), tr("Degree"), tr("Target σ"), tr("Meets"), tr("What-if σ")});
  compactTable(table_);
  table_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                          QAbstractItemView::AnyKeyPressed);
  table_->horizontalHeaderItem(ColTarget)->setToolTip(
      tr("Your 1σ target for the state (double click to edit, empty = none); kept in the scenario"));
  for (int i = 0; i < kNumStates; ++i) {
    table_->setItem(i, ColState, cell(stateLabel(i), false));
    table_->setItem(i, ColUnit, cell(stateUnitLabel(i), false));
    for (int c = ColSigma; c < ColCount; ++c) table_->setItem(i, c, cell(QStringLiteral("—")));
    table_->item(i, ColTarget)->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsEditable);
  }
  // The velocity errors are navigation states nobody sets a target for: hidden, so that α fits.
  for (int i = kDv; i < kDv + 3; ++i) table_->setRowHidden(i, true);
  table_->resizeColumnsToContents();
  connect(table_, &QTableWidget::itemChanged, this, &ObservabilityPanel::editTarget);
}

void ObservabilityPanel::editTarget(QTableWidgetItem* it) {
  if (updating_ || it->column() != ColTarget) return;
  const int i = it->row();
  const QString text = it->text().trimmed().replace(QChar(0x2212), QLatin1Char('-'));
  bool ok = true;
  const double v = text.isEmpty() || text == QStringLiteral("—") ? 0.0 : text.toDouble(&ok);
  if (!ok || !(v >= 0) || !std::isfinite(v)) {
    whatIfStatus_->setText(
        tr("<span style='color:#b00000'>Target of %1: expected a 1σ value ≥ 0 in %2, got “%3”</span>")
            .arg(stateLabel(i), stateUnitLabel(i), text.toHtmlEscaped()));
  } else {
    targets_[i] = v / stateScale(i);
    emit targetsChanged();
  }
  refreshTargets();
}

void ObservabilityPanel::buildWhatIf() {
  // What-if: the final sigma with each segment removed, or with another plan.
  whatIf_ = new WhatIfController(this);
  compare_ = new QComboBox(this);
  compare_->setObjectName(QStringLiteral("whatif-compare"));
  compare_->addItem(tr("nothing"));
  compare_->addItem(tr("without the selected segment"));
  compare_->addItem(tr("the saved version"));
  compare_->addItem(tr("a plan file…"));
  compare_->setToolTip(tr("What the What-if σ column shows"));
  segments_ = new QTableWidget(0, 4, this);
  segments_->setObjectName(QStringLiteral("whatif-segments"));
  segments_->setHorizontalHeaderLabels({tr("#"), tr("Segment"), tr("Time"), tr("Without it")});
  segments_->horizontalHeaderItem(3)->setToolTip(
      tr("The state whose predicted final σ grows most when the segment is left out (ε, ∇, α), and by how much"));
  compactTable(segments_);
  segments_->setSelectionBehavior(QAbstractItemView::SelectRows);
  segments_->setSelectionMode(QAbstractItemView::SingleSelection);
  connect(segments_, &QTableWidget::itemSelectionChanged, this, [this] {
    const auto sel = segments_->selectionModel()->selectedRows();
    if (!sel.isEmpty() && !updating_) compareWithoutSegment(sel.first().row());
  });
  connect(compare_, &QComboBox::activated, this, &ObservabilityPanel::chooseComparison);
  connect(whatIf_, &WhatIfController::ready, this, [this](const WhatIfPtr&) { refreshWhatIf(); });
  connect(whatIf_, &WhatIfController::failed, this, [this](const QString& m) {
    whatIfStatus_->setText(tr("<span style='color:#b00000'>What-if: %1</span>").arg(m.toHtmlEscaped()));
  });
  whatIfStatus_ = new QLabel(this);
  whatIfStatus_->setObjectName(QStringLiteral("whatif-status"));
  whatIfStatus_->setWordWrap(true);
}

void ObservabilityPanel::chooseComparison(int idx) {
  if (idx == CompareFile) {
    const QString f = QFileDialog::getOpenFileName(this, tr("Compare with a plan"), QString(),
                                                   tr("Plans and scenarios (*.json);;All files (*)"));
    QString err;
    if (f.isEmpty() || !setCompareFile(f, &err)) {
      if (!err.isEmpty()) whatIfStatus_->setText(tr("<span style='color:#b00000'>%1</span>").arg(err.toHtmlEscaped()));
      compare_->setCurrentIndex(comparePlan_ ? CompareFile : CompareNone);
    }
    return;
  }
  if (idx == CompareSaved) {
    QString err;
    if (savedFile_.isEmpty() || !setCompareFile(savedFile_, &err)) {
      whatIfStatus_->setText(savedFile_.isEmpty()
                                 ? tr("The scenario has not been saved yet: nothing to compare with.")
                                 : tr("<span style='color:#b00000'>%1</span>").arg(err.toHtmlEscaped()));
      compare_->setCurrentIndex(CompareNone);
      refreshWhatIf();
      return;
    }
    compare_->setCurrentIndex(CompareSaved);
    return;
  }
  if (idx == CompareSegment && compareSegment_ < 0 && segments_->rowCount() > 0) {
    compareWithoutSegment(0);
    return;
  }
  refreshWhatIf();
}

void ObservabilityPanel::layOut() {
  auto* top = new QWidget(this);
  auto* tl = new QVBoxLayout(top);
  tl->setContentsMargins(0, 0, 0, 0);
  tl->addWidget(new QLabel(tr("<b>Predicted final σ</b> (covariance only)"), top));
  tl->addWidget(table_, 1);
  auto* mid = new QWidget(this);
  auto* ml = new QVBoxLayout(mid);
  ml->setContentsMargins(0, 0, 0, 0);
  auto* row = new QHBoxLayout;
  row->addWidget(new QLabel(tr("<b>What-if</b>: compare with"), mid));
  row->addWidget(compare_, 1);
  ml->addLayout(row);
  ml->addWidget(whatIfStatus_);
  ml->addWidget(segments_, 1);
  auto* bottom = new QWidget(this);
  auto* bl = new QVBoxLayout(bottom);
  bl->setContentsMargins(0, 0, 0, 0);
  bl->addWidget(new QLabel(tr("<b>Plan checks</b>"), bottom));
  bl->addWidget(checks_, 1);
  // Small minimum heights: the tab must fit a 1366x740 window with the docks beside it.
  for (QAbstractScrollArea* a :
       {static_cast<QAbstractScrollArea*>(table_), static_cast<QAbstractScrollArea*>(segments_),
        static_cast<QAbstractScrollArea*>(checks_)})
    a->setMinimumHeight(3 * fontMetrics().height());
  whatIfStatus_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  auto* right = new QSplitter(Qt::Vertical, this);
  right->setChildrenCollapsible(false);
  right->addWidget(top);
  right->addWidget(mid);
  right->addWidget(bottom);
  right->setStretchFactor(0, 3);
  right->setStretchFactor(1, 2);
  right->setStretchFactor(2, 2);
  auto* split = new QSplitter(Qt::Horizontal, this);
  split->addWidget(plot_);
  split->addWidget(right);
  split->setStretchFactor(0, 1);
  split->setStretchFactor(1, 1);
  auto* lay = new QVBoxLayout(this);
  lay->addWidget(status_);
  lay->addWidget(split, 1);
}

void ObservabilityPanel::setTargets(const StateVec& t) {
  targets_ = t;
  refreshTargets();
}

void ObservabilityPanel::setAlphaTolerance(double rad) {
  alphaTolerance_ = rad;
  refreshTargets();
}

double ObservabilityPanel::effectiveTarget(int i) const {
  if (targets_[i] > 0) return targets_[i];
  if (i >= kAlpha && alphaTolerance_ > 0) return alphaTolerance_ / 2.0;
  return 0.0;
}

void ObservabilityPanel::refreshTargets() {
  updating_ = true;
  const QColor text = palette().color(QPalette::Text);
  for (int i = 0; i < kNumStates; ++i) {
    QTableWidgetItem* t = table_->item(i, ColTarget);
    const double eff = effectiveTarget(i);
    if (targets_[i] > 0) {
      t->setText(fmt(targets_[i] * stateScale(i)));
      t->setForeground(text);
      t->setToolTip(tr("Your target (double click to edit, empty = none)"));
    } else if (eff > 0) {
      t->setText(fmt(eff * stateScale(i)));
      t->setForeground(QColor(120, 120, 120));
      t->setToolTip(tr("From the tolerance: U = 2σ ≤ %1″ (double click to set a target of its own)")
                        .arg(alphaTolerance_ / units::kArcsec, 0, 'g', 4));
    } else {
      t->setText(QString());
      t->setToolTip(tr("No target (double click to set one)"));
    }
    QTableWidgetItem* m = table_->item(i, ColMeets);
    if (eff > 0 && predicted_[i] > 0) {
      const bool ok = predicted_[i] <= eff;
      m->setText(ok ? tr("✓ yes")
                    : tr("✗ %1× over").arg(predicted_[i] / eff, 0, 'f', predicted_[i] / eff < 10 ? 1 : 0));
      m->setForeground(ok ? QColor(0, 120, 0) : QColor(190, 0, 0));
    } else {
      m->setText(QString());
    }
  }
  updating_ = false;
}

bool ObservabilityPanel::setCompareFile(const QString& path, QString* error) {
  try {
    std::ifstream in(path.toStdString());
    if (!in) throw InputError(path.toStdString() + ": cannot be opened");
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(in);
    } catch (const std::exception& e) {
      throw InputError(path.toStdString() + ": not JSON (" + e.what() + ")");
    }
    // A scenario carries its plan under "plan" (or names a plan_file); a plan file has "segments".
    Plan p = j.is_object() && j.contains("segments") ? Plan::fromJson(j, path.toStdString())
                                                     : Scenario::load(path.toStdString()).plan;
    comparePlan_ = p;
    compareFile_ = path;
    compare_->setCurrentIndex(path == savedFile_ ? CompareSaved : CompareFile);
    requestWhatIf();
    refreshWhatIf();
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
}

void ObservabilityPanel::setSavedFile(const QString& path) {
  savedFile_ = path;
  compare_->setItemData(CompareSaved, path.isEmpty() ? tr("The scenario has not been saved yet") : path,
                        Qt::ToolTipRole);
  // The saved version changed under the comparison: read it again.
  if (compare_->currentIndex() == CompareSaved && !path.isEmpty()) setCompareFile(path);
}

void ObservabilityPanel::compareWithoutSegment(int row) {
  compareSegment_ = row;
  compare_->setCurrentIndex(CompareSegment);
  if (row >= 0 && row < segments_->rowCount() && segments_->currentRow() != row) {
    updating_ = true;
    segments_->selectRow(row);
    updating_ = false;
  }
  refreshWhatIf();
}

void ObservabilityPanel::analyzeWhatIf(const Scenario& sc) {
  scenario_ = sc;
  haveScenario_ = true;
  requestWhatIf();
}

void ObservabilityPanel::requestWhatIf() {
  if (!haveScenario_) return;
  whatIfStatus_->setText(tr("Predicting the plan without each segment…"));
  const bool other =
      comparePlan_ && (compare_->currentIndex() == CompareSaved || compare_->currentIndex() == CompareFile);
  whatIf_->request(scenario_, other ? comparePlan_ : std::nullopt, QFileInfo(compareFile_).fileName().toStdString());
}

namespace {
QString segmentSummary(const Segment& s) {
  if (!s.label.empty()) return QString::fromStdString(s.label);
  switch (s.type) {
    case SegmentType::Hold: return QObject::tr("hold");
    case SegmentType::Rotate: {
      const double ang = s.angle ? *s.angle : (s.duration ? *s.duration * s.rate : 0.0);
      return QObject::tr("rotate %1 %2°").arg(QString::fromStdString(s.axisName)).arg(ang / units::kDeg, 0, 'f', 0);
    }
    case SegmentType::RotateTo: return QObject::tr("rotate to attitude");
    case SegmentType::PointAt: return QObject::tr("point at %1").arg(QString::fromStdString(s.star));
  }
  return QString();
}
}  // namespace

void ObservabilityPanel::refreshWhatIf() {
  const WhatIfPtr w = whatIf_->last();
  updating_ = true;
  const int keepRow = compareSegment_;
  if (!w) {
    segments_->setRowCount(0);
  } else {
    const Plan plan = haveScenario_ ? scenario_.plan : Plan();
    segments_->setRowCount(static_cast<int>(w->without.size()));
    for (int k = 0; k < static_cast<int>(w->without.size()); ++k) {
      const WhatIfReport::Removal& r = w->without[static_cast<std::size_t>(k)];
      segments_->setItem(k, 0, cell(QString::number(k + 1)));
      segments_->setItem(
          k, 1, cell(k < static_cast<int>(plan.segments.size()) ? segmentSummary(plan.segments[k]) : QString(), false));
      segments_->setItem(k, 2, cell(tr("%1 s").arg(r.duration, 0, 'f', 0)));
      QTableWidgetItem* g = cell(QString(), false);
      if (!r.valid) {
        g->setText(tr("not a plan: %1").arg(QString::fromStdString(r.error)));
      } else {
        double ratio = 0.0;
        const int worst = worstGrowth(w->base, r.sigma, &ratio);
        if (worst >= 0) {
          g->setText(tr("%1 σ ×%2").arg(stateLabel(worst)).arg(ratio, 0, 'f', ratio < 10 ? 2 : 0));
          // A segment that earns its time makes something worse when removed.
          g->setForeground(ratio > 1.5 ? QColor(190, 0, 0) : ratio > 1.1 ? QColor(160, 100, 0) : QColor(110, 110, 110));
        }
        int missed = 0;
        for (int i = 0; i < kNumStates; ++i)
          if (effectiveTarget(i) > 0 && predicted_[i] <= effectiveTarget(i) && r.sigma[i] > effectiveTarget(i))
            ++missed;
        if (missed) g->setText(g->text() + tr(", misses %n target(s)", "", missed));
      }
      segments_->setItem(k, 3, g);
    }
    segments_->resizeColumnsToContents();
    if (keepRow >= 0 && keepRow < segments_->rowCount() && compare_->currentIndex() == CompareSegment)
      segments_->selectRow(keepRow);
  }
  // The What-if column.
  const int mode = compare_->currentIndex();
  StateVec other = StateVec::Constant(std::numeric_limits<double>::quiet_NaN());
  QString header = tr("What-if σ"), status;
  if (!w) {
    status = haveScenario_ ? tr("Predicting the plan without each segment…") : QString();
  } else if (mode == CompareSegment && keepRow >= 0 && keepRow < static_cast<int>(w->without.size())) {
    const WhatIfReport::Removal& r = w->without[static_cast<std::size_t>(keepRow)];
    header = tr("σ without seg. %1").arg(keepRow + 1);
    if (r.valid) other = r.sigma;
    status = r.valid ? tr("Without segment %1 the plan is %2 s shorter (%3 s).")
                           .arg(keepRow + 1)
                           .arg(r.duration, 0, 'f', 0)
                           .arg(w->baseDuration - r.duration, 0, 'f', 0)
                     : tr("Without segment %1: %2").arg(keepRow + 1).arg(QString::fromStdString(r.error));
  } else if ((mode == CompareSaved || mode == CompareFile) && w->hasOther) {
    header = mode == CompareSaved ? tr("σ saved version") : tr("σ %1").arg(QString::fromStdString(w->otherName));
    if (w->otherError.empty()) {
      other = w->other;
      status = tr("%1: %2 s, this plan %3 s.")
                   .arg(QString::fromStdString(w->otherName))
                   .arg(w->otherDuration, 0, 'f', 0)
                   .arg(w->baseDuration, 0, 'f', 0);
    } else {
      status = tr("<span style='color:#b00000'>%1</span>").arg(QString::fromStdString(w->otherError).toHtmlEscaped());
    }
  } else if (mode == CompareSaved || mode == CompareFile) {
    status = tr("Predicting the other plan…");
  } else {
    status = tr("Select a segment to see every state without it; red: the plan loses most without the segment.");
  }
  table_->horizontalHeaderItem(ColCompare)->setText(header);
  for (int i = 0; i < kNumStates; ++i) {
    QTableWidgetItem* c = table_->item(i, ColCompare);
    if (!std::isfinite(other[i]) || !(w && w->base[i] > 0)) {
      c->setText(QStringLiteral("—"));
      c->setForeground(palette().color(QPalette::Text));
      continue;
    }
    const double ratio = other[i] / w->base[i];
    c->setText(tr("%1 (×%2)").arg(fmt(other[i] * stateScale(i))).arg(ratio, 0, 'f', ratio < 10 ? 2 : 0));
    c->setForeground(ratio > 1.1   ? QColor(190, 0, 0)
                     : ratio < 0.9 ? QColor(0, 120, 0)
                                   : palette().color(QPalette::Text));
  }
  table_->resizeColumnsToContents();
  whatIfStatus_->setText(status);
  updating_ = false;
}

void ObservabilityPanel::setComputing() { status_->setText(tr("Analysing the plan…")); }

void ObservabilityPanel::setFailed(const QString& why) {
  status_->setText(tr("<span style='color:#b00000'>Observability: %1</span>").arg(why.toHtmlEscaped()));
}

std::vector<PlanCheck> sortedChecks(const std::vector<PlanCheck>& checks) {
  auto rank = [](const PlanCheck& c) { return c.severity == "error" ? 0 : c.severity == "warning" ? 1 : 2; };
  std::vector<PlanCheck> out = checks;
  std::stable_sort(out.begin(), out.end(), [&](const PlanCheck& a, const PlanCheck& b) { return rank(a) < rank(b); });
  return out;
}

QString withStateSymbols(QString text) {
  for (int i = 0; i < kNumStates; ++i) text.replace(QString::fromStdString(std::string(kStateNames[i])), stateLabel(i));
  return text;
}

namespace {

/// The sentence of a core message in the UI language: src (a QT_TRANSLATE_NOOP template of the
/// English sentence with %1.. for args) translated and filled in; empty when the UI speaks the
/// source language (the core's own sentence is then shown) or args are too few.
QString localized(const char* ctx, const char* src, const std::vector<std::string>& args, std::size_t first = 0,
                  std::size_t count = std::string::npos) {
  const QString t = QCoreApplication::translate(ctx, src);
  if (t == QLatin1String(src)) return QString();
  int needed = 0;
  for (int k = 1; k <= 9; ++k)
    if (t.contains(QStringLiteral("%%1").arg(k))) needed = k;
  const std::size_t have = std::min(count, args.size() > first ? args.size() - first : 0);
  if (static_cast<std::size_t>(needed) > have) return QString();
  QString out = t;
  for (int k = 0; k < needed; ++k) out = out.arg(QString::fromStdString(args[first + static_cast<std::size_t>(k)]));
  return withStateSymbols(out);
}

/// A weak direction (WeakDirection::args at args[first..]) in the UI language.
QString localizedWeak(const std::vector<int>& states, const std::vector<std::string>& args, std::size_t first) {
  if (args.size() < first + 2 || states.empty()) return QString();
  const std::string& kind = args[first];
  const QString sep = QCoreApplication::translate("PlanCheck", ", ");
  QStringList names;
  for (int st : states) names << stateLabel(st);
  QString t;
  if (kind == "weak")
    t = QCoreApplication::translate("PlanCheck", "%1 is weakly observable: its uncertainty falls only by a factor %2");
  else if (kind == "sum" && names.size() == 2)
    t = QCoreApplication::translate("PlanCheck",
                                    "%1 and %2 move together: only their sum is seen (correlation eigenvalue %3)");
  else if (kind == "difference" && names.size() == 2)
    t = QCoreApplication::translate(
        "PlanCheck", "%1 and %2 move together: only their difference is seen (correlation eigenvalue %3)");
  else
    t = QCoreApplication::translate("PlanCheck",
                                    "%1 move together: only a combination of them is seen (correlation eigenvalue %2)");
  if (kind == "weak") return t.arg(names.front(), QString::fromStdString(args[first + 1]));
  if (names.size() == 2 && (kind == "sum" || kind == "difference"))
    return t.arg(names[0], names[1], QString::fromStdString(args[first + 1]));
  return t.arg(names.join(sep), QString::fromStdString(args[first + 1]));
}

/// A check's message and fix in the UI language; false when the UI speaks English or the check is
/// not known here (the core's sentences are then shown).
bool localizedCheck(const PlanCheck& c, QString* message, QString* fix) {
  const auto& a = c.args;
  QString m, f;
  auto fixOf = [&](const char* src) { return localized("PlanCheck", src, a); };
  const std::string& k = c.code;
  if (k == "star_on_boresight" || k == "stars_near_boresight") {
    m = localized(
        "PlanCheck",
        QT_TRANSLATE_NOOP("PlanCheck",
                          "alpha_z ends %1 times less certain than alpha_x/alpha_y (%2 arcsec): the stars lie %3 "
                          "arcsec from the boresight on average, so a turn about the boresight hardly moves them."),
        a);
    f = fixOf(QT_TRANSLATE_NOOP(
        "PlanCheck", "Choose stars well off the boresight (a few tenths of the field or more), or use a wider field."));
  } else if (k == "narrow_field") {
    m = localized(
        "PlanCheck",
        QT_TRANSLATE_NOOP("PlanCheck",
                          "alpha_z ends %1 times less certain than alpha_x/alpha_y (%2 arcsec): the stars lie "
                          "%3 arcsec from the boresight on average (%4 of the half field): as far off as the "
                          "%5 deg field allows, so a turn about the boresight moves them little."),
        a);
    f = fixOf(QT_TRANSLATE_NOOP("PlanCheck",
                                "Use a wider field: alpha_z's lever arm is the stars' offset from the boresight."));
  } else if (k == "single_rotation_axis" && !a.empty()) {
    const QString w = localizedWeak(c.states, a, 1);
    const QString lead = a[0] == "none"
                             ? QCoreApplication::translate("PlanCheck", "The plan has no rotation")
                             : QCoreApplication::translate("PlanCheck", "Every rotation turns about one axis");
    if (!w.isEmpty())
      m = localized("PlanCheck", QT_TRANSLATE_NOOP("PlanCheck", "%1: %2."), {lead.toStdString(), w.toStdString()});
    f = a[0] == "none"
            ? fixOf(QT_TRANSLATE_NOOP("PlanCheck",
                                      "Add rotations about two different axes (for example heading 90 deg, then roll "
                                      "45 deg at 15 deg/s), each followed by a dwell."))
            : fixOf(QT_TRANSLATE_NOOP("PlanCheck",
                                      "Add a rotation about a second axis (for example roll 45 deg at 15 deg/s) after "
                                      "the first one."));
  } else if (k == "few_star_sightings" && !a.empty()) {
    const QString w = a.size() > 1 ? localizedWeak(c.states, a, 1) : QString();
    m = a.size() > 1 ? localized("PlanCheck", QT_TRANSLATE_NOOP("PlanCheck", "Only %1 distinct star(s) seen: %2."),
                                 {a[0], w.toStdString()})
                     : localized("PlanCheck",
                                 QT_TRANSLATE_NOOP("PlanCheck", "Only %1 distinct star(s) seen in the whole plan."), a);
    f = fixOf(QT_TRANSLATE_NOOP("PlanCheck", "Sight at least three different stars, at different attitudes."));
  } else if (k == "weakly_observable_state") {
    const QString w = localizedWeak(c.states, a, 0);
    if (!w.isEmpty())
      m = localized("PlanCheck", QT_TRANSLATE_NOOP("PlanCheck", "%1 over this plan."), {w.toStdString()});
    f = fixOf(QT_TRANSLATE_NOOP(
        "PlanCheck",
        "Expected for gyro drift under angle random walk (see docs); a longer plan reduces it as 1/sqrt(T)."));
  } else if (k == "weak_direction") {
    const QString w = localizedWeak(c.states, a, 0);
    if (!w.isEmpty()) m = localized("PlanCheck", QT_TRANSLATE_NOOP("PlanCheck", "%1."), {w.toStdString()});
    f = fixOf(QT_TRANSLATE_NOOP(
        "PlanCheck", "Lengthen the plan, or dwell at a new attitude reached by a rotation about another axis."));
  } else if (k == "dwell_no_information") {
    m = localized("PlanCheck",
                  QT_TRANSLATE_NOOP("PlanCheck", "The dwell of segment %1 (%2 s) reduces no uncertainty by even 1 %."),
                  a);
    f = fixOf(QT_TRANSLATE_NOOP("PlanCheck",
                                "Shorten it, or move it to an attitude reached by a rotation about a new axis."));
  } else if (k == "rotation_loses_star") {
    m = localized("PlanCheck",
                  QT_TRANSLATE_NOOP("PlanCheck",
                                    "Segment %1 sweeps the boresight at %2 deg/s: a star crosses the %3 deg field in "
                                    "%4 s, faster than the %5 s frame period, so no star is tracked during the turn."),
                  a);
    f = localized(
        "PlanCheck",
        QT_TRANSLATE_NOOP("PlanCheck",
                          "Turn slower than %1 deg/s to keep tracking, or accept re-acquisition after the turn."),
        a, 5);
  } else if (k == "plan_too_short") {
    m = localized("PlanCheck", QT_TRANSLATE_NOOP("PlanCheck", "%1 reaches %2 %3 (1 sigma), not the requested %4."), a);
    f = localized(
        "PlanCheck",
        QT_TRANSLATE_NOOP(
            "PlanCheck",
            "For a noise-limited state, about %1 s of plan would be needed (%2x longer), or better stars/sensors."),
        a, 4);
  } else if (k == "few_catalog_stars") {
    m = a.size() >= 8 && a[5] != "0"
            ? localized("PlanCheck",
                        QT_TRANSLATE_NOOP(
                            "PlanCheck",
                            "The %1 deg field holds %2 stars brighter than V %3 on average (%4 catalogue stars, %5 per "
                            "square degree): most pointings see no star; %6 of %7 dwells see no star (segment %8)."),
                        a)
            : localized(
                  "PlanCheck",
                  QT_TRANSLATE_NOOP(
                      "PlanCheck",
                      "The %1 deg field holds %2 stars brighter than V %3 on average (%4 catalogue stars, %5 per "
                      "square degree): most pointings see no star; every dwell of the plan sees at least one star."),
                  a, 0, 5);
    f = fixOf(QT_TRANSLATE_NOOP("PlanCheck",
                                "Use a deeper catalogue (kstars-data's stars.dat, about 126,000 stars to V 9, or "
                                "stellarium-data's Hipparcos/Tycho files) with a matching magnitude limit, or point_at "
                                "segments that aim the boresight at bright stars."));
  } else if (k == "state_not_improved") {
    m = localized("PlanCheck",
                  QT_TRANSLATE_NOOP("PlanCheck", "%1 ends with almost its initial uncertainty (degree %2)."), a);
    f = fixOf(QT_TRANSLATE_NOOP("PlanCheck", "See the weak directions: the plan does not excite this state."));
  }
  if (m.isEmpty()) return false;
  *message = m;
  *fix = f.isEmpty() ? withStateSymbols(QString::fromStdString(c.fix)) : f;
  return true;
}

}  // namespace

QString checkDisplayText(const PlanCheck& c) {
  QString message, fix;
  if (!localizedCheck(c, &message, &fix)) {
    message = withStateSymbols(QString::fromStdString(c.message));
    fix = withStateSymbols(QString::fromStdString(c.fix));
  }
  QString text = message;
  if (!fix.isEmpty()) text += QStringLiteral("\n→ ") + fix;
  // Checks whose sentence names the segment itself need no prefix.
  if (c.segment >= 0 && c.code != "rotation_loses_star" && c.code != "dwell_no_information")
    text = QObject::tr("Segment %1: ").arg(c.segment + 1) + text;
  return text;
}

void ObservabilityPanel::setReport(const ObservabilityReport& r, const std::vector<SegmentSpan>& spans,
                                   const QStringList& names) {
  plot_->setReport(r, spans, names);
  updating_ = true;
  for (int i = 0; i < kNumStates; ++i) {
    const double sig = r.finalSigma[i] * stateScale(i);
    table_->item(i, ColSigma)->setText(r.finalSigma[i] > 0 ? fmt(sig) : QStringLiteral("—"));
    table_->item(i, ColDegree)->setText(r.finalDegree[i] > 0 ? fmt(r.finalDegree[i], 3) : QStringLiteral("—"));
  }
  updating_ = false;
  predicted_ = r.finalSigma;
  refreshTargets();
  table_->resizeColumnsToContents();
  checks_->clear();
  // Worst first: what to change comes before what is merely noted (the core's order: severity, then
  // how much each cause explains).
  for (const PlanCheck& c : sortedChecks(r.checks)) {
    QString text = checkDisplayText(c);
    // How much the check explains: its cause removed, predicted (the order's reason).
    if (c.improvedState >= 0)
      text += QStringLiteral("\n") + tr("Without this cause: %1 %2 → %3 %4 (×%5)")
                                         .arg(stateLabel(c.improvedState),
                                              fmt(r.finalSigma[c.improvedState] * stateScale(c.improvedState)),
                                              fmt(c.sigmaIfFixed * stateScale(c.improvedState)),
                                              stateUnitLabel(c.improvedState), fmt(c.improvement, 3));
    auto* it = new QListWidgetItem(text, checks_);
    const QStyle::StandardPixmap icon = c.severity == "error"     ? QStyle::SP_MessageBoxCritical
                                        : c.severity == "warning" ? QStyle::SP_MessageBoxWarning
                                                                  : QStyle::SP_MessageBoxInformation;
    it->setIcon(style()->standardIcon(icon));
    it->setToolTip(QString::fromStdString(c.code));
  }
  if (r.checks.empty()) new QListWidgetItem(tr("No findings."), checks_);
  status_->setText(tr("Rank %1 of 15 at the end of the plan (%2 s), %3 weak direction(s).")
                       .arg(r.finalRank)
                       .arg(r.duration, 0, 'f', 0)
                       .arg(r.finalWeak.size()));
}

FinalTable::FinalTable(QWidget* parent) : QWidget(parent) {
  caption_ = new QLabel(tr("<b>Final estimates</b>"), this);
  // Fixed size (the width follows the widget in resizeEvent) and opaque: a new text then neither
  // re-lays out the window (the tab widget repaints whole on a layout request) nor repaints the
  // widgets under the label.
  caption_->setFixedHeight(caption_->sizeHint().height());
  caption_->setAutoFillBackground(true);
  table_ = new QTableWidget(kNumStates, 6, this);
  table_->setObjectName(QStringLiteral("final-estimates"));
  table_->setHorizontalHeaderLabels({tr("State"), tr("Estimate"), tr("Truth"), tr("Error"), tr("σ"), tr("Unit")});
  compactTable(table_);
  for (int i = 0; i < kNumStates; ++i) {
    const int r = rowOf(i);
    table_->setItem(r, 0, cell(stateLabel(i), false));
    for (int c = 1; c < 5; ++c) table_->setItem(r, c, cell(QString()));
    table_->setItem(r, 5, cell(stateUnitLabel(i), false));
    for (int c = 1; c < 5; ++c) table_->item(r, c)->setText(QStringLiteral("-0.00000000"));  // width of a value
  }
  table_->resizeColumnsToContents();
  // phi and dV (navigation errors, not calibration results) are folded away.
  nav_ = new QCheckBox(tr("show φ, δV"), this);
  nav_->setObjectName(QStringLiteral("final-show-navigation"));
  nav_->setToolTip(tr("The attitude and velocity errors: navigation states, not calibration results"));
  connect(nav_, &QCheckBox::toggled, this, [this](bool on) {
    for (int i = kPhi; i < kEps; ++i) table_->setRowHidden(rowOf(i), !on);
  });
  for (int i = kPhi; i < kEps; ++i) table_->setRowHidden(rowOf(i), true);
  clear();
  auto* lay = new QVBoxLayout(this);
  lay->setContentsMargins(0, 0, 0, 0);
  auto* top = new QHBoxLayout;
  top->addWidget(caption_, 1);
  top->addWidget(nav_);
  lay->addLayout(top);
  lay->addWidget(table_);
}

int FinalTable::rowOf(int state) {
  // alpha first (the result), then eps, nabla, then phi and dV.
  if (state >= kAlpha) return state - kAlpha;
  if (state >= kEps) return state - kEps + 3;
  return state + 9;
}

void FinalTable::resizeEvent(QResizeEvent* e) {
  QWidget::resizeEvent(e);
  caption_->setFixedWidth(std::max(0, width() - nav_->sizeHint().width() - 8));
}

void FinalTable::setRow(const HistoryRow& row) {
  // Live updates at most 4 times a second: 60 cell texts per update are not free. The last row
  // asked for is shown when the interval is over; setResult() and clear() drop it.
  live_.call([this, row] { apply(row); });
}

void FinalTable::apply(const HistoryRow& row) {
  // No setUpdatesEnabled(false/true) around this: re-enabling updates repaints the whole table
  // with its frame and scroll bars, and, the table's frame not being opaque, the tab widget and
  // window under it. Qt's raster engine hands fills that tall to its thread pool, and on a busy
  // machine those hand-offs held the event loop for up to 150 ms. A cell's new text repaints the
  // cell only (the viewport is opaque).
  for (int i = 0; i < kNumStates; ++i) {
    const int r = rowOf(i);
    const double k = stateScale(i);
    const double err = row.est[i] - row.truth[i];
    // Values to the decimal place of sigma/10; sigma to two significant digits.
    const double sg = row.sigma[i] * k;
    const int d = uncertaintyDecimals(sg);
    auto val = [&](double v) {
      if (!std::isfinite(v)) return QStringLiteral("—");
      QString s = QString::number(v, 'f', d);
      if (s.startsWith(QLatin1Char('-'))) s.replace(0, 1, QChar(0x2212));
      return s;
    };
    table_->item(r, 1)->setText(val(row.est[i] * k));
    table_->item(r, 2)->setText(val(row.truth[i] * k));
    table_->item(r, 3)->setText(val(err * k));
    table_->item(r, 4)->setText(sg > 0 && std::isfinite(sg) ? QString::number(sg, 'f', d) : QStringLiteral("—"));
    // Errors beyond 3 sigma stand out.
    table_->item(r, 3)->setForeground(std::abs(err) > 3 * row.sigma[i] ? QColor(190, 0, 0)
                                                                       : palette().color(QPalette::Text));
  }
  // The time goes into the caption (fixed height, so a new text never moves the table), not the
  // header: a header text of another width resizes the section and repaints the whole table.
  caption_->setText(tr("<b>Estimates at t = %1 s</b>").arg(row.t, 0, 'f', 0));
}

void FinalTable::setResult(const RunResult& r) {
  HistoryRow row;
  row.t = r.endTime;
  row.est = r.finalEst;
  row.truth = r.finalTruth;
  row.sigma = r.finalSigma;
  live_.reset();
  apply(row);
  table_->resizeColumnsToContents();
  caption_->setText(r.cancelled ? tr("<b>Estimates when stopped at t = %1 s</b>").arg(r.endTime, 0, 'f', 0)
                                : tr("<b>Final estimates (t = %1 s)</b>").arg(r.endTime, 0, 'f', 0));
}

void FinalTable::clear() {
  live_.reset();
  for (int i = 0; i < kNumStates; ++i)
    for (int c = 1; c < 5; ++c) table_->item(rowOf(i), c)->setText(QString());
  caption_->setText(tr("<b>Final estimates</b>"));
}

RunOutcome runOutcome(RunOutcome::Source source, const SessionJudgement& j,
                      std::shared_ptr<const UncertaintyBudget> budget) {
  using nlohmann::json;
  RunOutcome o;
  o.source = source;
  o.verdict = j.verdict;
  o.alphaTolerance = j.alphaTolerance;
  o.budget = std::move(budget);
  o.summary = j.summary;
  const json& summary = j.summary;
  if (!summary.is_object()) return o;
  o.hasTruth = source == RunOutcome::Source::Simulation || summary.contains("truth_time_s");
  const json link = summary.value("link", json::object());
  if (link.contains("device") && link["device"].is_object()) {
    o.deviceName = QString::fromStdString(link["device"].value("name", std::string()));
    o.deviceFirmware = QString::fromStdString(link["device"].value("firmware", std::string()));
    o.deviceSimulated = link["device"].value("simulated", false);
  }
  if (link.contains("totals") && link["totals"].is_object()) {
    const json& t = link["totals"];
    auto c = [&](const char* k) {
      return QString::number(t.value(k, json(0)).is_number() ? t.value(k, 0.0) : 0.0, 'f', 0);
    };
    o.linkFaults =
        QObject::tr("%1 frames; %2 CRC failures, %3 gaps, %4 lost, %5 late, %6 duplicates, %7 clock jumps")
            .arg(c("frames"), c("crc_failures"), c("gaps"), c("lost"), c("late"), c("duplicates"), c("clock_jumps"));
  }
  o.endReason = QString::fromStdString(summary.value("end_reason", std::string()));
  return o;
}

RunOutcome runOutcome(const RunResult& r, RunOutcome::Source source) {
  SessionEnd end;
  end.result = r;
  return runOutcome(source, judgeSession(std::move(end)));
}

QString verdictStatusText(Verdict::Status s) {
  switch (s) {
    case Verdict::Status::Pass: return QObject::tr("PASS");
    case Verdict::Status::Fail: return QObject::tr("FAIL");
    case Verdict::Status::Inconclusive: return QObject::tr("INCONCLUSIVE");
  }
  return {};
}

QString verdictReasonText(const VerdictReason& r) {
  static const char* const kTitles[][2] = {
      {"no_stars_used", QT_TRANSLATE_NOOP("Verdict", "No star used")},
      {"stars_used_fraction_low", QT_TRANSLATE_NOOP("Verdict", "Too few stars used")},
      {"stars_rejected", QT_TRANSLATE_NOOP("Verdict", "Stars rejected")},
      {"nis_too_large", QT_TRANSLATE_NOOP("Verdict", "Innovations too large (NIS)")},
      {"nis_too_small", QT_TRANSLATE_NOOP("Verdict", "Innovations too small (NIS): sigmas pessimistic")},
      {"nis_consistent", QT_TRANSLATE_NOOP("Verdict", "Innovations consistent (NIS)")},
      {"nis_not_tested", QT_TRANSLATE_NOOP("Verdict", "NIS not tested")},
      {"rejected_run_long", QT_TRANSLATE_NOOP("Verdict", "Long run of rejected stars")},
      {"target_not_reached", QT_TRANSLATE_NOOP("Verdict", "Sigma target not reached")},
      {"targets_reached", QT_TRANSLATE_NOOP("Verdict", "Sigma targets reached")},
      {"not_observable", QT_TRANSLATE_NOOP("Verdict", "Installation error not determined")},
      {"weakly_observable", QT_TRANSLATE_NOOP("Verdict", "Weakly observable states")},
      {"observable", QT_TRANSLATE_NOOP("Verdict", "Every calibrated state observable")},
      {"observability_not_checked", QT_TRANSLATE_NOOP("Verdict", "Observability not checked")},
      {"clock_residual_high", QT_TRANSLATE_NOOP("Verdict", "Clock fit residual high")},
      {"imu_clock_rate_partial", QT_TRANSLATE_NOOP("Verdict", "IMU clock rate not applied to every sample")},
      {"imu_clock_rate_unknown", QT_TRANSLATE_NOOP("Verdict", "IMU clock rate unknown")},
      {"imu_clock_rate_stated", QT_TRANSLATE_NOOP("Verdict", "IMU clock rate as stated")},
      {"run_stopped", QT_TRANSLATE_NOOP("Verdict", "Run stopped")},
      {"plan_incomplete", QT_TRANSLATE_NOOP("Verdict", "Plan incomplete")},
      {"tolerance_not_met", QT_TRANSLATE_NOOP("Verdict", "Tolerance not met")},
      {"tolerance_met", QT_TRANSLATE_NOOP("Verdict", "Tolerance met")},
      {"velocity_nis_too_large", QT_TRANSLATE_NOOP("Verdict", "Velocity residuals too large (zero-velocity NIS)")},
      {"velocity_nis_small", QT_TRANSLATE_NOOP("Verdict", "Velocity residuals small (zero-velocity NIS)")},
      {"velocity_nis_consistent", QT_TRANSLATE_NOOP("Verdict", "Velocity residuals consistent (zero-velocity NIS)")},
      {"velocity_nis_not_tested", QT_TRANSLATE_NOOP("Verdict", "Zero-velocity NIS not tested")},
      {"imu_samples_faulty", QT_TRANSLATE_NOOP("Verdict", "IMU samples flagged faulty")},
      {"alignment_tilt_far", QT_TRANSLATE_NOOP("Verdict", "IMU tilt far from the stated attitude")},
      {"installation_outside_prior", QT_TRANSLATE_NOOP("Verdict", "Installation far outside its prior")},
      {"time_offset_beyond_prior", QT_TRANSLATE_NOOP("Verdict", "Star-IMU time offset beyond its prior")},
      {"time_offset_not_checked", QT_TRANSLATE_NOOP("Verdict", "Star-IMU time offset not determined")},
      {"budget_not_computed", QT_TRANSLATE_NOOP("Verdict", "Uncertainty budget not computed")},
      {"filter_sigma_too_small", QT_TRANSLATE_NOOP("Verdict", "Filter sigma too small (Monte Carlo check)")},
      {"noise_understated", QT_TRANSLATE_NOOP("Verdict", "Noise understated: sigmas too small")},
      {"noise_overstated", QT_TRANSLATE_NOOP("Verdict", "Noise overstated: sigmas pessimistic")},
      {"noise_consistent", QT_TRANSLATE_NOOP("Verdict", "Noise as stated")},
      {"noise_not_checked", QT_TRANSLATE_NOOP("Verdict", "Noise not checked")},
  };
  QString title = QString::fromStdString(r.code);
  for (const auto& t : kTitles)
    if (r.code == t[0]) title = QCoreApplication::translate("Verdict", t[1]);
  const QString msg = verdictMessageText(r);
  return title + QCoreApplication::translate("Verdict", ": ") + msg;
}

namespace {
/// A verdict reason whose sentence is one translated text over its arguments (or a range of them).
struct VerdictText {
  const char* code;
  std::size_t minArgs;  ///< fewer arguments: the core's English sentence
  const char* text;
  std::size_t first = 0, count = std::string::npos;
};
const VerdictText kVerdictTexts[] = {
    {"plan_incomplete", 0, QT_TRANSLATE_NOOP("Verdict", "the data end at %1 s, the plan at %2 s")},
    {"stars_used_fraction_low", 0,
     QT_TRANSLATE_NOOP("Verdict", "%1 % of the star updates rejected (%2 of %3): fewer than %4 % used")},
    {"stars_rejected", 0, QT_TRANSLATE_NOOP("Verdict", "%1 % of the star updates rejected (%2 of %3)")},
    {"nis_not_tested", 0,
     QT_TRANSLATE_NOOP(
         "Verdict", "%1 accepted star updates after the first %2 star frames: too few for a NIS test (at least %3)")},
    {"rejected_run_long", 0,
     QT_TRANSLATE_NOOP("Verdict",
                       "%1 consecutive star updates rejected over %2 star frames from t = %3 s (limit %4 frames)")},
    {"target_not_reached", 0, QT_TRANSLATE_NOOP("Verdict", "final sigma above the target: %1")},
    {"targets_reached", 0, QT_TRANSLATE_NOOP("Verdict", "every requested sigma target was reached")},
    {"observability_not_checked", 0,
     QT_TRANSLATE_NOOP("Verdict", "no initial sigma: the shrinking of the sigmas was not checked")},
    {"not_observable", 0,
     QT_TRANSLATE_NOOP("Verdict",
                       "sigma shrank only %1-fold from its initial value (at least %2-fold expected; the plan or "
                       "the star data did not make these states observable)")},
    {"weakly_observable", 0, QT_TRANSLATE_NOOP("Verdict", "sigma shrank less than %1-fold from its initial value: %2")},
    {"observable", 0,
     QT_TRANSLATE_NOOP("Verdict",
                       "every alpha sigma shrank at least %1-fold, every eps and nabla sigma at least %2-fold")},
    {"budget_not_computed", 1,
     QT_TRANSLATE_NOOP("Verdict",
                       "the uncertainty budget could not be computed (%1): U is the filter's 2 sigma alone, "
                       "without the inputs it takes as exact")},
    {"filter_sigma_too_small", 3,
     QT_TRANSLATE_NOOP("Verdict",
                       "the Monte Carlo check of this plan (%1 runs) found the filter's sigma too small: NEES %2 "
                       "above %3 (the band of the nine states); the budget scales those sigmas by sqrt(NEES)")},
    {"imu_clock_rate_partial", 5,
     QT_TRANSLATE_NOOP("Verdict",
                       "%1 % of the IMU samples kept their interval on the IMU clock, which runs %2 ppm against "
                       "TAI: the accelerometer bias may be off by up to %3 ug, more than %4 sigma (%5 ug)")},
    {"imu_clock_rate_unknown", 4,
     QT_TRANSLATE_NOOP("Verdict",
                       "the IMU clock is not related to TAI (no TIME_SYNC) and its rate was not stated: nabla "
                       "includes the clock's rate error, %1 ug per ppm (a %2 ppm crystal: %3 ug; nabla sigma %4 "
                       "ug). A PPS/TIME_SYNC link or the stated rate (--imu-clock-ppm) removes it")},
    {"velocity_nis_not_tested", 2,
     QT_TRANSLATE_NOOP("Verdict", "%1 zero-velocity updates: too few for a NIS test (at least %2)")},
    {"alignment_tilt_far", 0,
     QT_TRANSLATE_NOOP("Verdict",
                       "the alignment found the IMU %1 deg from the vertical the scenario states (pitch %2, roll %3 "
                       "deg stated; pitch %4, roll %5 deg found; limit %6 deg): the axis maps (--imu-axes, "
                       "--star-axes) are the likely cause, or the scenario's initial attitude")},
    {"installation_outside_prior", 0,
     QT_TRANSLATE_NOOP("Verdict",
                       "the installation estimate is far outside its stated prior (more than %1 sigma): %2: the "
                       "axis maps (--imu-axes, --star-axes) are the likely cause, or the stated installation "
                       "prior is too small")},
    {"time_offset_not_checked", 0,
     QT_TRANSLATE_NOOP("Verdict",
                       "the star-IMU time offset was not determined (%1 +- %2 ms against a prior of %3 ms): no star "
                       "was seen while the body turned, so an offset beyond the prior would go unseen")},
    {"imu_clock_rate_stated", 1,
     QT_TRANSLATE_NOOP("Verdict",
                       "the IMU sample intervals were corrected by the stated clock rate of %1 ppm "
                       "(no TIME_SYNC: not measured)")},
    {"noise_consistent", 2,
     QT_TRANSLATE_NOOP("Verdict",
                       "the scenario's noise is within %1x of what the static data show: %2 (stated / "
                       "data)")},
    {"noise_not_checked", 2,
     QT_TRANSLATE_NOOP("Verdict", "too little static data to check %1 (%2 s of static IMU data)")},
};

/// A verdict reason's arguments in the UI language: L(text, first, count).
struct VerdictArgs {
  const std::vector<std::string>& a;
  QString operator()(const char* src, std::size_t first = 0, std::size_t count = std::string::npos) const {
    return localized("Verdict", src, a, first, count);
  }
};

QString runStoppedText(const VerdictArgs& L) {
  if (L.a.empty()) return {};
  return L.a[0].empty() ? L(QT_TRANSLATE_NOOP("Verdict", "the run was stopped before its end"))
                        : L(QT_TRANSLATE_NOOP("Verdict", "the run was stopped before its end (%1)"));
}

QString noStarsText(const VerdictArgs& L) {
  return L.a.empty() ? L(QT_TRANSLATE_NOOP("Verdict", "no star update was made: nothing calibrated alpha"))
                     : L(QT_TRANSLATE_NOOP("Verdict", "all %1 star updates were rejected by the innovation gate"));
}

/// nis_too_large, nis_too_small, nis_consistent (8 arguments).
QString starNisText(const std::string& k, const VerdictArgs& L) {
  const auto& a = L.a;
  if (a.size() < 8) return {};
  QString m = L(QT_TRANSLATE_NOOP("Verdict",
                                  "NIS mean %1 per degree of freedom over %2 accepted star updates, %3 % interval [%4, "
                                  "%5]"),
                0, 5);
  if (m.isEmpty()) return m;
  if (!a[5].empty()) m += L(QT_TRANSLATE_NOOP("Verdict", " (chi-square truncated at the gate %1)"), 5, 1);
  if (!a[6].empty())
    m += L(QT_TRANSLATE_NOOP("Verdict", "; the %1 updates of the first %2 star frames left out (filter start-up)"), 6,
           2);
  if (k == "nis_too_large")
    m += L(QT_TRANSLATE_NOOP(
        "Verdict", ": the innovations are larger than the filter expects (R or Q too small, or a model error)"));
  if (k == "nis_too_small")
    m += L(QT_TRANSLATE_NOOP("Verdict",
                             ": the innovations are smaller than the filter expects (R too large or covariance "
                             "inflated: the sigmas are pessimistic)"));
  return m;
}

/// tolerance_not_met, tolerance_met: by the decision rule the budget applied.
QString toleranceText(const std::string& k, const VerdictArgs& L) {
  const auto& a = L.a;
  if (k == "tolerance_not_met") {
    const std::string rule = a.size() >= 5 ? a[4] : std::string();
    return rule == "guard_band"
               ? L(QT_TRANSLATE_NOOP("Verdict",
                                     "alpha has not converged to the tolerance U <= %1\" (k = 2, uncertainty budget, "
                                     "guard band %3\": U <= %4\"): %2"))
           : rule == "simple_acceptance"
               ? L(QT_TRANSLATE_NOOP("Verdict",
                                     "alpha has not converged to the tolerance U <= %1\" (k = 2, uncertainty budget, "
                                     "simple acceptance): %2"))
               : L(QT_TRANSLATE_NOOP("Verdict", "alpha has not converged to the tolerance U <= %1\" (k = 2): %2"), 0,
                   2);
  }
  const std::string rule = a.size() >= 4 ? a[3] : std::string();
  return rule == "guard_band"
             ? L(QT_TRANSLATE_NOOP("Verdict",
                                   "every alpha axis converged to U <= %1\" (k = 2, uncertainty budget, guard band "
                                   "%2\": U <= %3\")"))
         : rule == "simple_acceptance"
             ? L(QT_TRANSLATE_NOOP(
                   "Verdict", "every alpha axis converged to U <= %1\" (k = 2, uncertainty budget, simple acceptance)"))
             : L(QT_TRANSLATE_NOOP("Verdict", "every alpha axis converged to U <= %1\" (k = 2)"), 0, 1);
}

QString clockResidualText(const VerdictArgs& L) {
  if (L.a.size() < 4) return {};
  return L.a[3] == "fail"
             ? L(QT_TRANSLATE_NOOP("Verdict",
                                   "clock fit of %1: rms residual %2 us above %3 us: star times are not trustworthy"))
             : L(QT_TRANSLATE_NOOP("Verdict", "clock fit of %1: rms residual %2 us above %3 us"));
}

/// velocity_nis_too_large (per window, 7 arguments, or whole run, 5), velocity_nis_small,
/// velocity_nis_consistent.
QString velocityNisText(const std::string& k, const VerdictArgs& L) {
  const auto& a = L.a;
  const char* const kLarger = QT_TRANSLATE_NOOP("Verdict",
                                                ": the velocity residuals are larger than the filter expects (an "
                                                "accelerometer scale or axis error, a moving base, or "
                                                "zero_velocity.sigma_m_s too small)");
  QString m;
  if (k == "velocity_nis_too_large" && a.size() >= 7) {
    m = L(
        QT_TRANSLATE_NOOP("Verdict",
                          "zero-velocity NIS mean %1 per degree of freedom over the %2 updates from t = %3 s to %4 s, "
                          "above %5 (the %6 % bound over %7 windows of %2 updates)"));
    if (!m.isEmpty()) m += L(kLarger);
    return m;
  }
  if (a.size() < 5) return m;
  m = L(QT_TRANSLATE_NOOP("Verdict",
                          "zero-velocity NIS mean %1 per degree of freedom over %2 updates, %3 % interval [%4, %5]"));
  if (!m.isEmpty() && k == "velocity_nis_too_large") m += L(kLarger);
  if (!m.isEmpty() && k == "velocity_nis_small")
    m += L(QT_TRANSLATE_NOOP("Verdict",
                             ": smaller than zero_velocity.sigma_m_s implies (an upper bound: the reference is exact "
                             "on a static base)"));
  return m;
}

QString faultySamplesText(const VerdictArgs& L) {
  if (L.a.size() < 5) return {};
  QString m = L(QT_TRANSLATE_NOOP("Verdict",
                                  "%1 of %2 IMU samples (%3 %) flagged GYRO_FAULT, ACCEL_FAULT or saturated by the "
                                  "sensor were used"),
                0, 3);
  if (!m.isEmpty() && L.a[4] == "fail")
    m += L(QT_TRANSLATE_NOOP("Verdict", ": more than %1 %, the estimate cannot be trusted"), 3, 1);
  return m;
}

/// time_offset_beyond_prior: the offset changed, lay at the search's edge, was found, or disagrees.
QString timeOffsetText(const VerdictArgs& L) {
  const auto& a = L.a;
  if (a.empty()) return {};
  if (a[0] == "changed")
    return L(
        QT_TRANSLATE_NOOP("Verdict",
                          "the star frames of the turn at t = %1-%2 s say the star times are %3 ms off the IMU's, but "
                          "the time-offset state had settled at %4 +- %5 ms: the offset changed (a star clock "
                          "drifting against the IMU's?), the star times are not trustworthy; relate the clocks "
                          "(TIME_SYNC)"),
        1);
  if (a[0] == "edge")
    return L(QT_TRANSLATE_NOOP("Verdict",
                               "the star frames of the turn at t = %1-%2 s fit best with star times %3 ms off the "
                               "IMU's, the end of the range searched (+-%4 ms): the star-IMU time offset lies beyond "
                               "it and was not found; relate the clocks (TIME_SYNC, or the star log's "
                               "--star-offset-ms)"),
             1);
  if (a[0] == "found")
    return L(QT_TRANSLATE_NOOP("Verdict",
                               "the star times are %1 ms off the IMU's (search after the turn at t = %2-%3 s), beyond "
                               "the time-offset state's prior of %4 ms; the state restarted there and ended at %5 +- "
                               "%6 ms (the stars of that turn were lost: relate the clocks, TIME_SYNC or the star "
                               "log's --star-offset-ms)"),
             1);
  return L(QT_TRANSLATE_NOOP("Verdict",
                             "the star times are %1 ms off the IMU's (search after the turn at t = %2-%3 s), beyond "
                             "the time-offset state's prior of %4 ms; the state restarted there but ended at %5 +- "
                             "%6 ms, which disagrees: the star times are not trustworthy"),
           1);
}

/// noise_understated, noise_overstated (core/noise/noise_check.h: term, key, stated, data, axes,
/// ratio, unit, source, seconds), with the core's words in its arguments translated.
QString noiseText(const std::string& k, const std::vector<std::string>& a) {
  if (a.size() < 9) return {};
  std::vector<std::string> t = a;
  if (t[0] == "star noise") t[0] = QCoreApplication::translate("Verdict", "star noise").toStdString();
  if (t[4] == " (x, y, z)") t[4] = QCoreApplication::translate("Verdict", " (x, y, z)").toStdString();
  if (t[7].rfind("the gyro increments", 0) == 0)
    t[7] = QCoreApplication::translate("Verdict", "the gyro increments (1-s blocks)").toStdString();
  else if (t[7].rfind("the velocity innovations", 0) == 0)
    t[7] = QCoreApplication::translate("Verdict", "the velocity innovations (between zero-velocity updates)")
               .toStdString();
  else if (t[7].rfind("the star residuals", 0) == 0)
    t[7] = QCoreApplication::translate("Verdict",
                                       "the star residuals (about each static stretch's best-fitting "
                                       "attitude)")
               .toStdString();
  return k == "noise_understated"
             ? localized("Verdict",
                         QT_TRANSLATE_NOOP("Verdict",
                                           "%1 (%2): the scenario states %3 %7, the data show %4 %7%5, %6x more, from "
                                           "%8 of %9 s of static segments: the filter's sigmas are too small; set %2 "
                                           "to the data's value"),
                         t)
             : localized("Verdict",
                         QT_TRANSLATE_NOOP("Verdict",
                                           "%1 (%2): the scenario states %3 %7, the data show %4 %7%5, %6x less, from "
                                           "%8 of %9 s of static segments: the filter's sigmas are pessimistic; set %2 "
                                           "to the data's value"),
                         t);
}
}  // namespace

QString verdictMessageText(const VerdictReason& r) {
  const std::string& k = r.code;
  const VerdictArgs L{r.args};
  QString m;
  if (k == "run_stopped")
    m = runStoppedText(L);
  else if (k == "no_stars_used")
    m = noStarsText(L);
  else if (k == "nis_too_large" || k == "nis_too_small" || k == "nis_consistent")
    m = starNisText(k, L);
  else if (k == "tolerance_not_met" || k == "tolerance_met")
    m = toleranceText(k, L);
  else if (k == "clock_residual_high")
    m = clockResidualText(L);
  else if (k == "velocity_nis_too_large" || k == "velocity_nis_small" || k == "velocity_nis_consistent")
    m = velocityNisText(k, L);
  else if (k == "imu_samples_faulty")
    m = faultySamplesText(L);
  else if (k == "time_offset_beyond_prior")
    m = timeOffsetText(L);
  else if (k == "noise_understated" || k == "noise_overstated")
    m = noiseText(k, r.args);
  else
    for (const VerdictText& t : kVerdictTexts)
      if (k == t.code) {
        if (r.args.size() >= t.minArgs) m = L(t.text, t.first, t.count);
        break;
      }
  return m.isEmpty() ? withStateSymbols(QString::fromStdString(r.message)) : m;
}

namespace {
QString signedText(const std::string& s) {
  QString q = QString::fromStdString(s);
  if (q.startsWith(QLatin1Char('-'))) q.replace(0, 1, QChar(0x2212));  // minus sign
  return q;
}
}  // namespace

QStringList resultBannerTexts(const RunResult& r, const RunOutcome& o) {
  QStringList out;
  QStringList over;
  const UncertaintyBudget* b = o.budget && o.budget->computed ? o.budget.get() : nullptr;
  const double accept = b ? std::min(o.alphaTolerance, b->acceptance) : o.alphaTolerance;
  for (int i = 0; i < 3; ++i) {
    const int k = kAlpha + i;
    const double est = r.finalEst[k] / units::kArcsec, U = expandedUncertainty(r, k, b) / units::kArcsec;
    const int d = uncertaintyDecimals(U);
    out << QStringLiteral("%1 = %2″ (%3′) ± %4″")
               .arg(stateLabel(k), signedText(roundedToUncertainty(est, U)),
                    signedText(roundedToUncertainty(est / 60.0, U / 60.0)), QString::number(U, 'f', d));
    if (o.alphaTolerance > 0 && !(U * units::kArcsec <= accept))
      over << QStringLiteral("%1 U = %2″").arg(stateLabel(k), QString::number(U, 'f', d));
  }
  const QString tol = QString::number(o.alphaTolerance / units::kArcsec, 'g', 4);
  QString rule;
  if (b && b->rule == DecisionRule::GuardBand)
    rule = QObject::tr(", guard band %1″: U ≤ %2″")
               .arg(QString::number(b->guardBand / units::kArcsec, 'g', 4),
                    QString::number(accept / units::kArcsec, 'g', 4));
  out << (over.isEmpty() ? QObject::tr("Tolerance U ≤ %1″ (k = 2%2): met").arg(tol, rule)
                         : QObject::tr("Tolerance U ≤ %1″ (k = 2%2): not met (%3)")
                               .arg(tol, rule, over.join(QStringLiteral(", "))));
  QString v = QObject::tr("Verdict: %1").arg(verdictStatusText(o.verdict.status));
  if (const VerdictReason* first = firstVerdictReason(o.verdict))
    v += QStringLiteral(" — ") + verdictReasonText(*first);
  out << v;
  return out;
}

QStringList resultNoteTexts(const RunOutcome& o) {
  QStringList out;
  if (o.verdict.status == Verdict::Status::Pass) {
    for (const VerdictReason& x : o.verdict.reasons)
      if (x.code == "weakly_observable" && x.args.size() >= 2) {
        QStringList names;
        for (const std::string& st : x.states) names << stateLabel(stateIndex(st));
        out << QObject::tr("Not calibrated by this run: %1: σ shrank less than %2-fold (%3)")
                   .arg(names.join(QStringLiteral(", ")), QString::fromStdString(x.args[0]),
                        withStateSymbols(QString::fromStdString(x.args[1])));
      }
  } else if (o.verdict.status == Verdict::Status::Inconclusive && !o.nextStep.isEmpty()) {
    out << QObject::tr("Next step: %1").arg(o.nextStep);
  }
  return out;
}

QString nextStepText(const ManeuverSuggestion& m) {
  const QString worst = m.worstState >= 0 ? stateLabel(m.worstState) : QObject::tr("state");
  if (!m.valid)
    return QObject::tr("no turn beats holding now (worst %1 σ/σ0 %2): extend the holds or the plan")
        .arg(worst, QString::number(m.worstRatioNow, 'g', 3));
  return QObject::tr("turn about %1 by %2° at %3°/s, then hold %4 s: worst %5 σ/σ0 %6 → %7")
      .arg(QString::fromStdString(m.axis), QString::asprintf("%+.0f", m.angle / units::kDeg),
           QString::number(m.rate / units::kDeg, 'f', 0), QString::number(m.dwell, 'f', 0), worst,
           QString::number(m.worstRatioNow, 'g', 3), QString::number(m.worstRatioAfter, 'g', 3));
}

QStringList resultReasonTexts(const RunOutcome& o) {
  QStringList out;
  for (const VerdictReason& x : o.verdict.reasons) out << verdictReasonText(x);
  return out + resultNoteTexts(o);
}

ResultBanner::ResultBanner(QWidget* parent) : QFrame(parent) {
  setObjectName(QStringLiteral("result-banner"));
  setFrameShape(QFrame::StyledPanel);
  // Top row: the verdict, alpha +- U, the tolerance; under it, across the whole width, every
  // reason (a laptop screen keeps them to a line or two each).
  auto* v = new QVBoxLayout(this);
  v->setContentsMargins(6, 3, 6, 3);
  v->setSpacing(2);
  auto* h = new QHBoxLayout;
  h->setSpacing(12);
  v->addLayout(h);
  status_ = new QLabel(this);
  status_->setObjectName(QStringLiteral("result-verdict"));
  status_->setAlignment(Qt::AlignCenter);
  QFont big = status_->font();
  big.setPointSizeF(big.pointSizeF() * 1.35);
  big.setBold(true);
  status_->setFont(big);
  status_->setMinimumWidth(QFontMetrics(big).horizontalAdvance(QStringLiteral("INCONCLUSIVE")) + 16);
  h->addWidget(status_);
  auto* alphaBox = new QVBoxLayout;
  alphaBox->setSpacing(0);
  QFont mono = font();
  mono.setBold(true);
  for (QLabel*& a : alpha_) {
    a = new QLabel(this);
    a->setFont(mono);
    a->setTextInteractionFlags(Qt::TextSelectableByMouse);
    alphaBox->addWidget(a);
  }
  h->addLayout(alphaBox);
  tolerance_ = new QLabel(this);
  tolerance_->setWordWrap(true);
  tolerance_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  tolerance_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  h->addWidget(tolerance_, 1);
  // Every reason, each on its own wrapped line: the whole verdict is readable on a screenshot.
  reason_ = new QLabel(this);
  reason_->setObjectName(QStringLiteral("result-reasons"));
  reason_->setTextFormat(Qt::PlainText);
  reason_->setWordWrap(true);
  reason_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  reason_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  reason_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  reason_->setVisible(false);
  v->addWidget(reason_);
  minHeight_ = 3 * fontMetrics().lineSpacing() + 14;
  setFixedHeight(minHeight_);
  clear();
}

void ResultBanner::clear(bool running) {
  status_->setText(running ? tr("running…") : tr("no result"));
  status_->setStyleSheet(QStringLiteral("QLabel{color:palette(mid);}"));
  alpha_[0]->setText(running ? tr("The result appears when the run ends.") : tr("Start a run (F5) to calibrate."));
  alpha_[1]->clear();
  alpha_[2]->clear();
  tolerance_->clear();
  reason_->clear();
  reason_->setVisible(false);
  minHeight_ = 3 * fontMetrics().lineSpacing() + 14;  // the font may have changed (presentation mode)
  setFixedHeight(minHeight_);
}

void ResultBanner::setOutcome(const RunResult& r, const RunOutcome& o) {
  const QStringList t = resultBannerTexts(r, o);
  status_->setText(verdictStatusText(o.verdict.status));
  const char* bg = o.verdict.status == Verdict::Status::Pass   ? "#1e7b34"
                   : o.verdict.status == Verdict::Status::Fail ? "#b3261e"
                                                               : "#a05a00";
  status_->setStyleSheet(
      QStringLiteral("QLabel{background:%1;color:white;border-radius:4px;padding:2px 8px;}").arg(QLatin1String(bg)));
  const bool budget = o.budget && o.budget->computed;
  for (int i = 0; i < 3; ++i)
    alpha_[i]->setText(t[i] +
                       (i == 0 ? (budget ? tr("   (U, k = 2, uncertainty budget)") : tr("   (U, k = 2)")) : QString()));
  tolerance_->setText(t[3]);
  // Every reason in full (worst first), the Info ones by their title; then what a PASS did not
  // calibrate or the next step of an INCONCLUSIVE run. Nothing is left to a tooltip.
  QStringList lines, infos;
  for (const VerdictReason& x : o.verdict.reasons) {
    if (x.severity == VerdictReason::Severity::Info)
      infos << verdictReasonText(x).section(QCoreApplication::translate("Verdict", ": "), 0, 0);
    else
      lines << QStringLiteral("• ") + verdictReasonText(x);
  }
  for (const QString& n : resultNoteTexts(o)) lines << QStringLiteral("→ ") + n;
  if (!infos.isEmpty()) lines << tr("Also: %1").arg(infos.join(QStringLiteral(" · ")));
  reason_->setText(lines.join(QLatin1Char('\n')));
  reason_->setVisible(true);
  fitHeight();
}

void ResultBanner::fitHeight() {
  // The reasons wrap at the banner's width: the banner is as tall as they need under its top row,
  // set once per result and on a resize, never while a run goes.
  if (!reason_->isVisible() && reason_->text().isEmpty()) return;
  minHeight_ = 3 * fontMetrics().lineSpacing() + 14;  // the font may have changed (presentation mode)
  const int w = std::max(200, width() - 14);
  const int top = std::max(3 * alpha_[0]->fontMetrics().lineSpacing(), status_->sizeHint().height());
  const int h = std::max(minHeight_, top + reason_->heightForWidth(w) + 14);
  if (h != height()) setFixedHeight(h);
}

void ResultBanner::resizeEvent(QResizeEvent* e) {
  QFrame::resizeEvent(e);
  if (!reason_->text().isEmpty()) fitHeight();
}

QString ResultBanner::text() const {
  return QStringList{status_->text(),   alpha_[0]->text(),  alpha_[1]->text(),
                     alpha_[2]->text(), tolerance_->text(), reason_->text()}
      .join(QLatin1Char('\n'));
}

RunPanel::RunPanel(QWidget* parent) : QWidget(parent) {
  start_ = new QPushButton(style()->standardIcon(QStyle::SP_MediaPlay), tr("Start"), this);
  start_->setObjectName(QStringLiteral("run-start"));
  pause_ = new QPushButton(style()->standardIcon(QStyle::SP_MediaPause), tr("Pause"), this);
  stop_ = new QPushButton(style()->standardIcon(QStyle::SP_MediaStop), tr("Stop"), this);
  speed_ = new QComboBox(this);
  speed_->setObjectName(QStringLiteral("run-speed"));
  for (double x : {1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1000.0})
    speed_->addItem(QStringLiteral("×%1").arg(x), x);
  speed_->addItem(tr("as fast as possible"), 0.0);
  speed_->setCurrentIndex(speed_->count() - 1);
  seed_ = new QSpinBox(this);
  seed_->setRange(0, std::numeric_limits<int>::max());
  seed_->setValue(1);
  bar_ = new QProgressBar(this);
  bar_->setRange(0, 1000);
  bar_->setFormat(QStringLiteral("%p %"));
  // A flat chunk: the Fusion style draws the chunk's stripes with many lines, which Qt's raster
  // engine splits across its thread pool; on a busy machine each hand-off can hold the event loop.
  bar_->setStyleSheet(
      QStringLiteral("QProgressBar { border: 1px solid palette(mid); border-radius: 3px; text-align: center; }"
                     "QProgressBar::chunk { background-color: palette(highlight); border-radius: 2px; }"));
  info_ = new QLabel(tr("Idle"), this);
  info_->setWordWrap(true);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(start_);
  buttons->addWidget(pause_);
  buttons->addWidget(stop_);
  auto* form = form_ = new QFormLayout;
  form->addRow(tr("Source"), new QLabel(tr("simulation"), this));
  form->addRow(tr("Speed"), speed_);
  form->addRow(tr("Seed"), seed_);
  auto* lay = new QVBoxLayout(this);
  lay->addLayout(buttons);
  lay->addLayout(form);
  lay->addWidget(bar_);
  lay->addWidget(info_);
  lay->addStretch(1);
  // Texts that change with the run state must not change size hints: a new hint re-lays out the
  // window, resizes every plot and so redraws them all at once.
  const int w = std::max(pause_->fontMetrics().horizontalAdvance(tr("Resume")),
                         pause_->fontMetrics().horizontalAdvance(tr("Pause")));
  pause_->setMinimumWidth(w + pause_->iconSize().width() + 24);
  info_->setWordWrap(false);
  {
    const QFontMetrics fm = info_->fontMetrics();
    int iw = 0;
    for (const QString& t : {tr("Idle"), tr("Paused"), tr("Running")}) iw = std::max(iw, fm.horizontalAdvance(t));
    info_->setFixedSize(iw + 8, fm.height() + 4);  // fixed: a new text posts no layout request
  }
  connect(start_, &QPushButton::clicked, this, &RunPanel::startClicked);
  connect(pause_, &QPushButton::clicked, this, &RunPanel::pauseClicked);
  connect(stop_, &QPushButton::clicked, this, &RunPanel::stopClicked);
  connect(speed_, &QComboBox::currentIndexChanged, this, [this] { emit speedChanged(speed()); });
  setRunning(false, false);
}

double RunPanel::speed() const { return speed_->currentData().toDouble(); }
void RunPanel::setSpeed(double x) {
  const int i = speed_->findData(x);
  if (i >= 0) speed_->setCurrentIndex(i);
}
quint64 RunPanel::seed() const { return static_cast<quint64>(seed_->value()); }
void RunPanel::setSeed(quint64 s) { seed_->setValue(static_cast<int>(std::min<quint64>(s, INT32_MAX))); }

void RunPanel::setSourceWidget(QWidget* w) {
  QLayoutItem* old = form_->itemAt(0, QFormLayout::FieldRole);
  if (old && old->widget()) {
    QWidget* label = old->widget();
    form_->removeWidget(label);
    delete label;
  }
  w->setParent(this);
  form_->setWidget(0, QFormLayout::FieldRole, w);
}

void RunPanel::setPauseAvailable(bool available, const QString& why) {
  pauseAvailable_ = available;
  pause_->setToolTip(available ? QString() : why);
  pause_->setEnabled(running_ && pauseAvailable_);
}

void RunPanel::setRunning(bool running, bool paused) {
  running_ = running;
  start_->setEnabled(!running);
  pause_->setEnabled(running && pauseAvailable_);
  // setIcon re-lays out the button (and the window) even for the same icon: only on a change.
  const QString pauseText = paused ? tr("Resume") : tr("Pause");
  if (pause_->text() != pauseText) {
    pause_->setText(pauseText);
    pause_->setIcon(style()->standardIcon(paused ? QStyle::SP_MediaPlay : QStyle::SP_MediaPause));
  }
  stop_->setEnabled(running);
  seed_->setEnabled(!running);
  info_->setText(!running ? tr("Idle") : paused ? tr("Paused") : tr("Running"));
}

void RunPanel::setProgress(double fraction, double simTime, double duration, double secondsLeft) {
  // Value and text at most 4 times a second, and always at the end: QProgressBar::setValue
  // repaints synchronously, and under load one such repaint was seen to hold the event loop 65 ms.
  const auto show = [=, this] {
    bar_->setValue(static_cast<int>(std::lround(std::clamp(fraction, 0.0, 1.0) * 1000)));
    QString left = secondsLeft < 0 ? tr("—") : secondsLeft < 1 ? tr("< 1 s") : tr("%1 s").arg(secondsLeft, 0, 'f', 0);
    // In the bar's format (repaints only), not a label (a label's new text re-lays out the window).
    bar_->setFormat(
        tr("%p % — t = %1 / %2 s, time left %3").arg(simTime, 0, 'f', 0).arg(duration, 0, 'f', 0).arg(left));
  };
  if (fraction < 1.0)
    textClock_.call(show);
  else
    textClock_.now(show);
}

}  // namespace starcal::gui
