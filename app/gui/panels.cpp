// SPDX-License-Identifier: GPL-3.0-or-later
#include "panels.h"

#include <algorithm>

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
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

#include "observabilityplot.h"
#include "units.h"
#include "plotstyle.h"
#include "states.h"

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
  table_ = new QTableWidget(kNumStates, 4, this);
  table_->setObjectName(QStringLiteral("predicted-sigma"));
  table_->setHorizontalHeaderLabels({tr("State"), tr("Unit"), tr("Predicted σ"), tr("Degree")});
  compactTable(table_);
  for (int i = 0; i < kNumStates; ++i) {
    table_->setItem(i, 0, cell(stateLabel(i), false));
    table_->setItem(i, 1, cell(stateUnitLabel(i), false));
    table_->setItem(i, 2, cell(QStringLiteral("—")));
    table_->setItem(i, 3, cell(QStringLiteral("—")));
  }
  table_->resizeColumnsToContents();
  checks_ = new QListWidget(this);
  checks_->setObjectName(QStringLiteral("plan-checks"));
  checks_->setWordWrap(true);
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  auto* right = new QWidget(this);
  auto* rl = new QVBoxLayout(right);
  rl->setContentsMargins(0, 0, 0, 0);
  rl->addWidget(new QLabel(tr("<b>Predicted final σ</b> (covariance only)"), right));
  rl->addWidget(table_, 3);
  rl->addWidget(new QLabel(tr("<b>Plan checks</b>"), right));
  rl->addWidget(checks_, 2);
  auto* split = new QSplitter(Qt::Horizontal, this);
  split->addWidget(plot_);
  split->addWidget(right);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 2);
  auto* lay = new QVBoxLayout(this);
  lay->addWidget(status_);
  lay->addWidget(split, 1);
  setFailed(tr("No analysis yet."));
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

QString checkDisplayText(const PlanCheck& c) {
  QString text = withStateSymbols(QString::fromStdString(c.message));
  if (!c.fix.empty()) text += QStringLiteral("\n→ ") + withStateSymbols(QString::fromStdString(c.fix));
  if (c.segment >= 0) text = QObject::tr("Segment %1: ").arg(c.segment + 1) + text;
  return text;
}

void ObservabilityPanel::setReport(const ObservabilityReport& r, const std::vector<SegmentSpan>& spans) {
  plot_->setReport(r, spans);
  for (int i = 0; i < kNumStates; ++i) {
    const double sig = r.finalSigma[i] * stateScale(i);
    table_->item(i, 2)->setText(r.finalSigma[i] > 0 ? fmt(sig) : QStringLiteral("—"));
    table_->item(i, 3)->setText(r.finalDegree[i] > 0 ? fmt(r.finalDegree[i], 3) : QStringLiteral("—"));
  }
  table_->resizeColumnsToContents();
  checks_->clear();
  // Worst first: what to change comes before what is merely noted.
  for (const PlanCheck& c : sortedChecks(r.checks)) {
    auto* it = new QListWidgetItem(checkDisplayText(c), checks_);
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
    table_->item(r, 3)->setForeground(std::abs(err) > 3 * row.sigma[i] ? QColor(190, 0, 0) : palette().color(QPalette::Text));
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

RunOutcome runOutcome(const RunResult& r, RunOutcome::Source source, const nlohmann::json& summary) {
  using nlohmann::json;
  RunOutcome o;
  o.source = source;
  o.alphaTolerance = r.scenario.alphaTolerance;
  VerdictOptions vo;
  vo.alphaTolerance = o.alphaTolerance;
  vo.stars = StarUpdateStats::of(r.innovations, r.scenario.filter.gateChi2);
  if (summary.is_object()) {
    o.hasTruth = summary.contains("truth_time_s");
    const json link = summary.value("link", json::object());
    if (link.contains("time_sync") && link["time_sync"].contains("sources") && link["time_sync"]["sources"].is_array())
      for (const json& e : link["time_sync"]["sources"]) {
        if (!e.value("fitted", false) || e.value("pairs_in_fit", 0) < 3 || !e.contains("residual_rms_ns")) continue;
        vo.clock.push_back({"source " + e.value("source", json(0)).dump(), e["residual_rms_ns"].get<double>()});
      }
    if (link.contains("stopped") && link["stopped"].is_string()) vo.stopReason = link["stopped"].get<std::string>();
    if (link.contains("device") && link["device"].is_object()) {
      o.deviceName = QString::fromStdString(link["device"].value("name", std::string()));
      o.deviceFirmware = QString::fromStdString(link["device"].value("firmware", std::string()));
      o.deviceSimulated = link["device"].value("simulated", false);
    }
    if (link.contains("totals") && link["totals"].is_object()) {
      const json& t = link["totals"];
      auto c = [&](const char* k) { return QString::number(t.value(k, json(0)).is_number() ? t.value(k, 0.0) : 0.0, 'f', 0); };
      o.linkFaults = QObject::tr("%1 frames; %2 CRC failures, %3 gaps, %4 lost, %5 late, %6 duplicates, %7 clock jumps")
                         .arg(c("frames"), c("crc_failures"), c("gaps"), c("lost"), c("late"), c("duplicates"), c("clock_jumps"));
    }
    o.endReason = QString::fromStdString(summary.value("end_reason", std::string()));
    // The initial sigma of a session starts at its alignment, not at t = 0: the summary's
    // observability degrees are sigma0 / sigma (EngineFeeder::summaryJson), as the CLI judges them.
    if (summary.contains("observability") && summary["observability"].is_object()) {
      StateVec s0 = StateVec::Zero();
      bool all = true;
      for (int i = 0; i < kNumStates; ++i) {
        const json& e = summary["observability"].value(std::string(kStateNames[i]), json());
        if (!e.is_object() || !e.contains("degree") || !e["degree"].is_number()) all = false;
        else s0[i] = e["degree"].get<double>() * r.finalSigma[i];
      }
      if (all) vo.sigma0 = s0;
    }
  }
  o.verdict = computeVerdict(r, vo);
  return o;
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
      {"run_stopped", QT_TRANSLATE_NOOP("Verdict", "Run stopped")},
      {"plan_incomplete", QT_TRANSLATE_NOOP("Verdict", "Plan incomplete")},
      {"tolerance_not_met", QT_TRANSLATE_NOOP("Verdict", "Tolerance not met")},
      {"tolerance_met", QT_TRANSLATE_NOOP("Verdict", "Tolerance met")},
  };
  QString title = QString::fromStdString(r.code);
  for (const auto& t : kTitles)
    if (r.code == t[0]) title = QCoreApplication::translate("Verdict", t[1]);
  return title + QStringLiteral(": ") + withStateSymbols(QString::fromStdString(r.message));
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
  for (int i = 0; i < 3; ++i) {
    const int k = kAlpha + i;
    const double est = r.finalEst[k] / units::kArcsec, U = kCoverageFactor * r.finalSigma[k] / units::kArcsec;
    const int d = uncertaintyDecimals(U);
    out << QStringLiteral("%1 = %2″ (%3′) ± %4″")
               .arg(stateLabel(k), signedText(roundedToUncertainty(est, U)), signedText(roundedToUncertainty(est / 60.0, U / 60.0)),
                    QString::number(U, 'f', d));
    if (o.alphaTolerance > 0 && !(U * units::kArcsec <= o.alphaTolerance))
      over << QStringLiteral("%1 U = %2″").arg(stateLabel(k), QString::number(U, 'f', d));
  }
  const QString tol = QString::number(o.alphaTolerance / units::kArcsec, 'g', 4);
  out << (over.isEmpty() ? QObject::tr("Tolerance U ≤ %1″ (k = 2): met").arg(tol)
                         : QObject::tr("Tolerance U ≤ %1″ (k = 2): not met (%2)").arg(tol, over.join(QStringLiteral(", "))));
  QString v = QObject::tr("Verdict: %1").arg(verdictStatusText(o.verdict.status));
  if (const VerdictReason* first = firstVerdictReason(o.verdict)) v += QStringLiteral(" — ") + verdictReasonText(*first);
  out << v;
  return out;
}

ResultBanner::ResultBanner(QWidget* parent) : QFrame(parent) {
  setObjectName(QStringLiteral("result-banner"));
  setFrameShape(QFrame::StyledPanel);
  auto* h = new QHBoxLayout(this);
  h->setContentsMargins(6, 3, 6, 3);
  h->setSpacing(12);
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
  auto* right = new QVBoxLayout;
  right->setSpacing(0);
  tolerance_ = new QLabel(this);
  reason_ = new QLabel(this);
  reason_->setWordWrap(true);
  reason_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  reason_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  right->addWidget(tolerance_);
  right->addWidget(reason_, 1);
  h->addLayout(right, 1);
  setFixedHeight(3 * fontMetrics().lineSpacing() + 14);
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
  reason_->setToolTip(QString());
}

void ResultBanner::setOutcome(const RunResult& r, const RunOutcome& o) {
  const QStringList t = resultBannerTexts(r, o);
  status_->setText(verdictStatusText(o.verdict.status));
  const char* bg = o.verdict.status == Verdict::Status::Pass   ? "#1e7b34"
                   : o.verdict.status == Verdict::Status::Fail ? "#b3261e"
                                                               : "#a05a00";
  status_->setStyleSheet(QStringLiteral("QLabel{background:%1;color:white;border-radius:4px;padding:2px 8px;}").arg(QLatin1String(bg)));
  for (int i = 0; i < 3; ++i) alpha_[i]->setText(t[i] + (i == 0 ? tr("   (U, k = 2)") : QString()));
  tolerance_->setText(t[3]);
  const VerdictReason* first = firstVerdictReason(o.verdict);
  // Two lines at most: the whole reason and every other one are in the tooltip.
  QString why = first ? verdictReasonText(*first) : QString();
  const int room = std::max(200, 2 * reason_->width() - 40);
  why = reason_->fontMetrics().elidedText(why, Qt::ElideRight, room);
  reason_->setText(why);
  QStringList all;
  for (const auto& x : o.verdict.reasons) all << QStringLiteral("• ") + verdictReasonText(x);
  reason_->setToolTip(all.join(QLatin1Char('\n')));
}

QString ResultBanner::text() const {
  return QStringList{status_->text(), alpha_[0]->text(), alpha_[1]->text(), alpha_[2]->text(), tolerance_->text(), reason_->text()}
      .join(QLatin1Char('\n'));
}

RunPanel::RunPanel(QWidget* parent) : QWidget(parent) {
  start_ = new QPushButton(style()->standardIcon(QStyle::SP_MediaPlay), tr("Start"), this);
  start_->setObjectName(QStringLiteral("run-start"));
  pause_ = new QPushButton(style()->standardIcon(QStyle::SP_MediaPause), tr("Pause"), this);
  stop_ = new QPushButton(style()->standardIcon(QStyle::SP_MediaStop), tr("Stop"), this);
  speed_ = new QComboBox(this);
  speed_->setObjectName(QStringLiteral("run-speed"));
  for (double x : {1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1000.0}) speed_->addItem(QStringLiteral("×%1").arg(x), x);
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
  bar_->setStyleSheet(QStringLiteral("QProgressBar { border: 1px solid palette(mid); border-radius: 3px; text-align: center; }"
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
  const int w = std::max(pause_->fontMetrics().horizontalAdvance(tr("Resume")), pause_->fontMetrics().horizontalAdvance(tr("Pause")));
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
    bar_->setFormat(tr("%p % — t = %1 / %2 s, time left %3").arg(simTime, 0, 'f', 0).arg(duration, 0, 'f', 0).arg(left));
  };
  if (fraction < 1.0)
    textClock_.call(show);
  else
    textClock_.now(show);
}

}  // namespace starcal::gui
