// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file exports.h
/// Files the workbench writes: time series CSV, Monte Carlo CSV and the calibration report
/// PDF. Written atomically (QSaveFile); a failure returns false with the reason.
#include <QList>
#include <QString>

#include "montecarlo.h"
#include "observability.h"
#include "session.h"

class QCustomPlot;

namespace starcal::gui {

bool saveFileAtomic(const QString& path, const QByteArray& data, QString* error);
bool writeTimeseriesCsv(const QString& path, const RunResult& r, QString* error);
/// Per-run final errors (reporting units) followed by nothing else; the summary is in the table.
bool writeMonteCarloCsv(const QString& path, const MonteCarloResult& r, QString* error);

struct ReportInput {
  Scenario scenario;
  const RunResult* run = nullptr;                  ///< may be null (no run yet)
  const ObservabilityReport* observability = nullptr;
  QList<QCustomPlot*> plots;                       ///< rendered into the report
};
/// The calibration report: scenario, plan, final estimates with sigma, plan checks, plots.
bool writeReportPdf(const QString& path, const ReportInput& in, QString* error);
/// The report as HTML (what the PDF shows; plot images referenced as plotN.png).
QString reportHtml(const ReportInput& in);

}  // namespace starcal::gui
