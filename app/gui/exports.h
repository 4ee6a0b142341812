// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file exports.h
/// Files the workbench writes: time series CSV, Monte Carlo CSV and the calibration report
/// PDF. Written atomically (QSaveFile); a failure returns false with the reason.
#include <QDateTime>
#include <QList>
#include <QString>

#include "montecarlo.h"
#include "observability.h"
#include "panels.h"
#include "run_result.h"

class QCustomPlot;

namespace starcal::gui {

bool saveFileAtomic(const QString& path, const QByteArray& data, QString* error);
bool writeTimeseriesCsv(const QString& path, const RunResult& r, QString* error);
/// Per-run final errors (reporting units) followed by nothing else; the summary is in the table.
bool writeMonteCarloCsv(const QString& path, const MonteCarloResult& r, QString* error);

struct ReportInput {
  Scenario scenario;
  const RunResult* run = nullptr;       ///< may be null (no run yet)
  const RunOutcome* outcome = nullptr;  ///< verdict and source of run; null: computed as for a simulation
  /// The observability analysis of `scenario` (the certificate's plan checks and Figure 7).
  const ObservabilityReport* observability = nullptr;
  QString observabilityError;  ///< why there is none ("" = not computed)
  QList<QCustomPlot*> plots;   ///< rendered into the report
  QString operatorName;        ///< who ran the calibration ("" = not given)
  QDateTime issued;            ///< date of issue (invalid: now)
};
/// The certificate number: "SC-yyyyMMdd-XXXXXXXX" (a simulation: "SIM-..."), the date of issue
/// and the first 8 hex digits of a SHA-256 over the scenario, the result, the source and the time
/// of issue: two certificates of different runs or issued at different times never share one.
QString certificateNumber(const ReportInput& in);
/// The calibration certificate (docs/gui.md, "The certificate"), modelled on ISO/IEC 17025 7.8:
/// its number and "page n of N" on every page (a simulation: marked SIMULATION on every page and
/// titled a simulation report, not a certificate); the items calibrated (model and serial from
/// DEVICE_INFO or the scenario, and where they came from), the results first (alpha +- U (k = 2)
/// from the uncertainty budget, eps and nabla with U or "not calibrated by this run"), the
/// statement on the tolerance with its decision rule, the verdict with every reason; the
/// conditions (place, time, duration, temperature), the method (Xu et al. 2022 and StarCal's
/// departures), the uncertainty budget with its Monte Carlo check, the traceability (catalogue,
/// ERFA, EOP, time source and clock fits), the data (the recording's SHA-256 on one line),
/// signature lines. Then the plots, two to a page; then the appendices: plan checks and plan,
/// phi and dV, and for simulations the simulation settings. Values to the digit of their U.
bool writeReportPdf(const QString& path, const ReportInput& in, QString* error);
/// The certificate's first part (up to the signatures) as HTML.
QString certificateHtml(const ReportInput& in);
/// The report as HTML (what the PDF shows; plot images referenced as plotN.png).
QString reportHtml(const ReportInput& in);
/// "0.1.0 (commit abc1234)": the version and the git commit this build was configured from.
QString softwareVersion();

}  // namespace starcal::gui
