// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file exports.h
/// Files the workbench writes: time series CSV, Monte Carlo CSV and the calibration report
/// PDF. Written atomically (QSaveFile); a failure returns false with the reason.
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
  const ObservabilityReport* observability = nullptr;
  QList<QCustomPlot*> plots;  ///< rendered into the report
  QString operatorName;       ///< who ran the calibration ("" = not given)
};
/// The calibration certificate (docs/gui.md, "The certificate"): page 1 holds what was
/// calibrated, when, where and by whom, alpha +- U (k = 2) rounded to U, the tolerance, the
/// verdict with its reasons, the data source (file and SHA-256 for a replay, link faults) and
/// the software version and commit. The plots follow, two to a page, drawn as vectors at the
/// text width; then every state, the plan checks and, for simulations only, an appendix with
/// the simulation settings.
bool writeReportPdf(const QString& path, const ReportInput& in, QString* error);
/// The certificate's page 1 as HTML.
QString certificateHtml(const ReportInput& in);
/// The report as HTML (what the PDF shows; plot images referenced as plotN.png).
QString reportHtml(const ReportInput& in);
/// "0.1.0 (commit abc1234)": the version and the git commit this build was configured from.
QString softwareVersion();

}  // namespace starcal::gui
