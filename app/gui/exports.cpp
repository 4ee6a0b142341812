// SPDX-License-Identifier: GPL-3.0-or-later
#include "exports.h"

#include <cstdio>

#include <qcustomplot.h>
#include <QAbstractTextDocumentLayout>
#include <QBuffer>
#include <QDateTime>
#include <QFile>
#include <QFileInfo>
#include <QLibraryInfo>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSaveFile>
#include <QTextDocument>

#include "error.h"
#include "output_file.h"
#include "planmodel.h"
#include "plotstyle.h"
#include "states.h"
#include "units.h"

namespace starcal::gui {

bool saveFileAtomic(const QString& path, const QByteArray& data, QString* error) {
  // The core's writer (core/output_file.h): every write checked, a device or FIFO written in
  // place, a symlink's target replaced, never the link, the old file kept on any failure.
  try {
    io::writeFileAtomic(QFile::encodeName(path).toStdString(), data.toStdString());
  } catch (const InputError& e) {
    if (error) *error = QString::fromLocal8Bit(e.what());
    return false;
  }
  return true;
}

bool writeTimeseriesCsv(const QString& path, const RunResult& r, QString* error) {
  return saveFileAtomic(path, QByteArray::fromStdString(timeseriesCsv(r)), error);
}

bool writeMonteCarloCsv(const QString& path, const MonteCarloResult& r, QString* error) {
  QByteArray out = "run";
  for (int i = 0; i < kNumStates; ++i) {
    const QByteArray n = QByteArray::fromStdString(std::string(kStateNames[i]));
    const QByteArray u = QByteArray::fromStdString(std::string(stateUnit(i)));
    out += "," + n + "_error_" + u + "," + n + "_sigma_" + u;
  }
  out += "\n";
  for (std::size_t k = 0; k < r.errors.size(); ++k) {
    out += QByteArray::number(static_cast<qulonglong>(k));
    for (int i = 0; i < kNumStates; ++i) {
      out += "," + QByteArray::number(r.errors[k][i] * stateScale(i), 'g', 9);
      out += "," + QByteArray::number(k < r.sigmas.size() ? r.sigmas[k][i] * stateScale(i) : 0.0, 'g', 9);
    }
    out += "\n";
  }
  return saveFileAtomic(path, out, error);
}

namespace {

QString n(double v, int p = 5) { return std::isfinite(v) ? QString::number(v, 'g', p) : QStringLiteral("—"); }
QString esc(const std::string& s) { return QString::fromStdString(s).toHtmlEscaped(); }
QString v3(const Vec3& v, double scale) {
  return QStringLiteral("%1, %2, %3").arg(n(v.x() / scale), n(v.y() / scale), n(v.z() / scale));
}
/// v to the decimal place of sigma/10 (issue 12: the table shows what sigma allows).
QString toSigma(double v, double sigma) {
  if (!std::isfinite(v)) return QStringLiteral("—");
  QString s = QString::number(v, 'f', uncertaintyDecimals(sigma));
  if (s.startsWith(QLatin1Char('-'))) s.replace(0, 1, QChar(0x2212));
  return s;
}
QString minus(std::string s) {
  QString q = QString::fromStdString(s);
  if (q.startsWith(QLatin1Char('-'))) q.replace(0, 1, QChar(0x2212));
  return q;
}

const char* kStyle =
    "<style>body{font-family:sans-serif;font-size:9pt} td,th{padding:2px 6px} th{background:#e8e8f0;text-align:left}"
    " h1{font-size:17pt;margin-bottom:0} h2{font-size:12pt;margin-top:12px;margin-bottom:4px} "
    ".small{font-size:8pt;color:#444}"
    " .pass{color:#1e7b34} .fail{color:#b3261e} .inconclusive{color:#a05a00}</style>";

RunOutcome outcomeFor(const ReportInput& in) {
  if (in.outcome) return *in.outcome;
  return in.run ? runOutcome(*in.run, RunOutcome::Source::Simulation) : RunOutcome{};
}

QString verdictClass(Verdict::Status s) {
  return s == Verdict::Status::Pass   ? QStringLiteral("pass")
         : s == Verdict::Status::Fail ? QStringLiteral("fail")
                                      : QStringLiteral("inconclusive");
}

QString severityText(VerdictReason::Severity s) {
  switch (s) {
    case VerdictReason::Severity::Fail: return QObject::tr("fail");
    case VerdictReason::Severity::Inconclusive: return QObject::tr("inconclusive");
    case VerdictReason::Severity::Warning: return QObject::tr("warning");
    case VerdictReason::Severity::Info: return QObject::tr("info");
  }
  return {};
}

}  // namespace

QString softwareVersion() {
#ifdef STARCAL_VERSION
  const QString v = QStringLiteral(STARCAL_VERSION);
#else
  const QString v = QStringLiteral("?");
#endif
#ifdef STARCAL_GIT_COMMIT
  const QString c = QStringLiteral(STARCAL_GIT_COMMIT);
#else
  const QString c;
#endif
  return c.isEmpty() ? v : QObject::tr("%1 (commit %2)").arg(v, c);
}

QString certificateHtml(const ReportInput& in) {
  using namespace units;
  const Scenario& s = in.scenario;
  const RunOutcome o = outcomeFor(in);
  const bool sim = o.source == RunOutcome::Source::Simulation;
  QString h;
  h += QStringLiteral("<html><head>") + QLatin1String(kStyle) + QStringLiteral("</head><body>");
  h += QObject::tr(
      "<h1>Calibration certificate</h1><p class='small'>StarCal calibration report: installation of a star sensor "
      "on a strapdown inertial navigation system (SINS)</p>");
  h += QStringLiteral("<table border='1' cellspacing='0' width='100%'>");
  auto row = [&](const QString& k, const QString& v) {
    h += QStringLiteral("<tr><th width='28%'>%1</th><td>%2</td></tr>").arg(k, v);
  };
  QString item;
  if (sim) {
    item = QObject::tr("Simulation (scenario %1)").arg(esc(s.name));
  } else {
    const QString name =
        o.deviceName.isEmpty() ? QObject::tr("device not identified (no DEVICE_INFO)") : o.deviceName.toHtmlEscaped();
    item = QObject::tr("%1; serial: %2; firmware: %3%4")
               .arg(name, QObject::tr("not sent"),
                    o.deviceFirmware.isEmpty() ? QObject::tr("not sent") : o.deviceFirmware.toHtmlEscaped(),
                    o.deviceSimulated ? QObject::tr(" (a simulated device)") : QString());
  }
  row(QObject::tr("Item calibrated"), item);
  row(QObject::tr("Quantity"),
      QObject::tr("installation error α of the star sensor (body frame), with the gyro drifts and "
                  "accelerometer biases of the IMU"));
  row(QObject::tr("Date"),
      QObject::tr("report %1; data epoch %2")
          .arg(QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyy-MM-dd HH:mm 'UTC'")), esc(s.epochUtc)));
  row(QObject::tr("Place"),
      QObject::tr("longitude %1°, latitude %2°, height %3 m")
          .arg(QString::number(s.site.lon / kDeg, 'f', 4), QString::number(s.site.lat / kDeg, 'f', 4),
               QString::number(s.site.height, 'f', 0)));
  row(QObject::tr("Operator"), in.operatorName.isEmpty() ? QObject::tr("not given") : in.operatorName.toHtmlEscaped());
  h += QStringLiteral("</table>");

  if (!in.run) {
    h += QObject::tr("<h2>Result</h2><p>No run yet.</p>");
  } else {
    const RunResult& r = *in.run;
    h += QObject::tr("<h2>Result (t = %1 s%2)</h2>")
             .arg(n(r.endTime))
             .arg(r.cancelled ? QObject::tr(", stopped") : QString());
    h += QStringLiteral("<table border='1' cellspacing='0'><tr><th>%1</th><th>%2</th><th>%3</th><th>%4</th></tr>")
             .arg(QObject::tr("State"), QObject::tr("Estimate [arcsec]"), QObject::tr("Estimate [arcmin]"),
                  QObject::tr("U (k = 2) [arcsec]"));
    for (int i = kAlpha; i < kAlpha + 3; ++i) {
      const double est = r.finalEst[i] / kArcsec, U = kCoverageFactor * r.finalSigma[i] / kArcsec;
      h += QStringLiteral(
               "<tr><td><b>%1</b></td><td align='right'><b>%2″</b></td><td align='right'>%3′</td><td "
               "align='right'><b>± %4″</b></td></tr>")
               .arg(stateLabel(i), minus(roundedToUncertainty(est, U)),
                    minus(roundedToUncertainty(est / 60.0, U / 60.0)), QString::number(U, 'f', uncertaintyDecimals(U)));
    }
    h += QStringLiteral("</table>");
    h += QObject::tr(
        "<p class='small'>U is the expanded uncertainty with coverage factor k = 2 (U = 2σ of the filter's "
        "covariance, about 95 % for a normal error); each value is rounded to the last digit of its U.</p>");
    const QStringList banner = resultBannerTexts(r, o);
    h += QStringLiteral("<p><b>%1</b></p>").arg(banner.value(3).toHtmlEscaped());
    h += QStringLiteral("<h2>%1 <span class='%2'>%3</span></h2>")
             .arg(QObject::tr("Verdict:"), verdictClass(o.verdict.status), verdictStatusText(o.verdict.status));
    h += QStringLiteral("<ul>");
    int shown = 0;
    for (const VerdictReason& x : o.verdict.reasons) {
      if (x.severity == VerdictReason::Severity::Info && shown > 0) continue;
      h += QStringLiteral("<li>[%1] %2</li>").arg(severityText(x.severity), verdictReasonText(x).toHtmlEscaped());
      ++shown;
    }
    h += QStringLiteral("</ul>");
    h += QObject::tr("<p class='small'>Stars used %1, rejected %2; velocity updates %3.</p>")
             .arg(r.counters.starsUsed)
             .arg(r.counters.starsRejected)
             .arg(r.counters.velocityUpdates);
    if (r.counters.attitudesUsed + r.counters.attitudesRejected > 0)
      h += QObject::tr("<p class='small'>Tracker attitudes used %1, rejected %2.</p>")
               .arg(r.counters.attitudesUsed)
               .arg(r.counters.attitudesRejected);
  }

  h += QObject::tr("<h2>Data source</h2>");
  h += QStringLiteral("<table border='1' cellspacing='0' width='100%'>");
  switch (o.source) {
    case RunOutcome::Source::Simulation:
      row(QObject::tr("Source"),
          QObject::tr("simulation, seed %1 (settings in the appendix)").arg(in.run ? in.run->seed : s.seed));
      break;
    case RunOutcome::Source::Replay:
      row(QObject::tr("Source"), o.importedFrom.isEmpty() ? QObject::tr("replay of a recording")
                                                          : QObject::tr("device logs, imported into a recording"));
      if (!o.importedFrom.isEmpty()) row(QObject::tr("Logs"), o.importedFrom.toHtmlEscaped());
      row(QObject::tr("File"), o.sourceFile.toHtmlEscaped());
      row(QObject::tr("SHA-256"), QStringLiteral("<span style='font-family:monospace'>%1</span>")
                                      .arg(o.sourceSha256.isEmpty() ? QObject::tr("not computed") : o.sourceSha256));
      break;
    case RunOutcome::Source::Live:
      row(QObject::tr("Source"), QObject::tr("live link %1").arg(o.linkUrl.toHtmlEscaped()));
      break;
  }
  if (!sim) {
    row(QObject::tr("Link"), o.linkFaults.isEmpty() ? QObject::tr("no link counters") : o.linkFaults.toHtmlEscaped());
    if (!o.endReason.isEmpty()) row(QObject::tr("End"), o.endReason.toHtmlEscaped());
    row(QObject::tr("Truth"),
        o.hasTruth ? QObject::tr("sent by the device (errors in the tables)") : QObject::tr("unknown (real data)"));
  }
  row(QObject::tr("Software"),
      QObject::tr("StarCal %1, Qt %2").arg(softwareVersion(), QString::fromLatin1(qVersion())));
  h += QStringLiteral("</table></body></html>");
  return h;
}

namespace {

QString detailsHtml(const ReportInput& in) {
  using namespace units;
  const Scenario& s = in.scenario;
  const RunOutcome o = outcomeFor(in);
  const bool sim = o.source == RunOutcome::Source::Simulation;
  QString h = QStringLiteral("<html><head>") + QLatin1String(kStyle) + QStringLiteral("</head><body>");
  if (in.run) {
    const RunResult& r = *in.run;
    const bool truth = sim || o.hasTruth;
    h += QObject::tr("<h2>Every state (t = %1 s)</h2>").arg(n(r.endTime));
    h += QStringLiteral("<table border='1' cellspacing='0'><tr><th>%1</th><th>%2</th>")
             .arg(QObject::tr("State"), QObject::tr("Estimate"));
    if (truth) h += QStringLiteral("<th>%1</th><th>%2</th>").arg(QObject::tr("Truth"), QObject::tr("Error"));
    h += QStringLiteral("<th>%1</th><th>%2</th></tr>").arg(QObject::tr("σ"), QObject::tr("Unit"));
    // alpha first: the result; phi and dV are navigation errors, listed last.
    std::vector<int> order;
    for (int i = kAlpha; i < kAlpha + 3; ++i) order.push_back(i);
    for (int i = kEps; i < kAlpha; ++i) order.push_back(i);
    for (int i = 0; i < kEps; ++i) order.push_back(i);
    for (int i : order) {
      const double k = stateScale(i), sg = r.finalSigma[i] * k;
      const double err = r.finalEst[i] - r.finalTruth[i];
      const bool bad = truth && std::abs(err) > 3 * r.finalSigma[i];
      h +=
          QStringLiteral("<tr><td>%1</td><td align='right'>%2</td>").arg(stateLabel(i), toSigma(r.finalEst[i] * k, sg));
      if (truth)
        h += QStringLiteral("<td align='right'>%1</td><td align='right'%3>%2</td>")
                 .arg(toSigma(r.finalTruth[i] * k, sg), toSigma(err * k, sg),
                      bad ? QStringLiteral(" style='color:#b00000'") : QString());
      h += QStringLiteral("<td align='right'>%1</td><td>%2</td></tr>").arg(n(sg, 2), stateUnitLabel(i));
    }
    h += QStringLiteral("</table>");
    if (r.lsq)
      h += QObject::tr("<p>Least-squares α baseline: %1 arcsec (%2 stars).</p>")
               .arg(v3(r.lsq->alpha, kArcsec))
               .arg(r.lsq->stars);
  }

  h += QObject::tr("<h2>Plan checks</h2>");
  if (!in.observability) {
    h += QObject::tr("<p>No observability analysis available.</p>");
  } else if (in.observability->checks.empty()) {
    h += QObject::tr("<p>No findings. Final rank %1 of 15.</p>").arg(in.observability->finalRank);
  } else {
    h += QStringLiteral("<ul>");
    for (const PlanCheck& c : sortedChecks(in.observability->checks)) {
      const QString sev = c.severity == "error"     ? QObject::tr("error")
                          : c.severity == "warning" ? QObject::tr("warning")
                                                    : QObject::tr("info");
      h += QStringLiteral("<li><b>%1</b>: %2</li>")
               .arg(sev, checkDisplayText(c).toHtmlEscaped().replace(QLatin1Char('\n'), QStringLiteral(" ")));
    }
    h += QStringLiteral("</ul>");
  }

  h += QObject::tr("<h2>Plan</h2>");
  h += QStringLiteral(
           "<table border='1' "
           "cellspacing='0'><tr><th>#</th><th>%1</th><th>%2</th><th>%3</th><th>%4</th><th>%5</th><th>%6</th></tr>")
           .arg(QObject::tr("Type"), QObject::tr("Axis"), QObject::tr("Rate [°/s]"), QObject::tr("Start [s]"),
                QObject::tr("End [s]"), QObject::tr("Label"));
  std::vector<SegmentSpan> spans;
  try {
    spans = Trajectory(s.plan).spans();
  } catch (const std::exception&) {
  }
  for (std::size_t i = 0; i < s.plan.segments.size(); ++i) {
    const Segment& g = s.plan.segments[i];
    const bool hasSpan = i < spans.size();
    h += QStringLiteral("<tr><td>%1</td><td>%2</td><td>%3</td><td>%4</td><td>%5</td><td>%6</td><td>%7</td></tr>")
             .arg(i + 1)
             .arg(segmentTypeLabel(g.type), g.type == SegmentType::Rotate ? esc(g.axisName) : QString(),
                  g.type == SegmentType::Rotate     ? n(g.rate / kDeg)
                  : g.type == SegmentType::RotateTo ? n(g.maxRate / kDeg)
                                                    : QString(),
                  hasSpan ? n(spans[i].start, 6) : QString(), hasSpan ? n(spans[i].end, 6) : QString(), esc(g.label));
  }
  h += QStringLiteral("</table>");

  if (sim) {
    h += QObject::tr("<h2>Appendix: simulation settings</h2>");
    h += QStringLiteral("<table border='1' cellspacing='0'>");
    auto row = [&](const QString& k, const QString& v) {
      h += QStringLiteral("<tr><td>%1</td><td>%2</td></tr>").arg(k, v);
    };
    row(QObject::tr("Scenario"), esc(s.name) + QStringLiteral(" — ") + esc(s.description));
    row(QObject::tr("Seed"), QString::number(in.run ? in.run->seed : s.seed));
    row(QObject::tr("IMU rate"), QStringLiteral("%1 Hz").arg(n(s.imu.rateHz)));
    row(QObject::tr("Gyro bias"), v3(s.imu.gyroBias, kDegPerHour) + QStringLiteral(" °/h"));
    row(QObject::tr("Gyro ARW"), v3(s.imu.arw, kDegPerSqrtHour) + QStringLiteral(" °/√h"));
    row(QObject::tr("Accelerometer bias"), v3(s.imu.accelBias, kMicroG) + QStringLiteral(" µg"));
    row(QObject::tr("Accelerometer VRW"), v3(s.imu.vrw, kMicroGPerSqrtHz) + QStringLiteral(" µg/√Hz"));
    row(QObject::tr("Star sensor field"),
        QStringLiteral("%1° × %2°, %3 Hz").arg(n(s.star.fieldX / kDeg), n(s.star.fieldY / kDeg), n(s.star.rateHz)));
    row(QObject::tr("Star noise (3σ)"),
        QStringLiteral("%1″, %2″").arg(n(3 * s.star.noiseX / kArcsec), n(3 * s.star.noiseY / kArcsec)));
    row(QObject::tr("Installation error α (truth)"), v3(s.star.installation, kArcmin) + QStringLiteral(" ′"));
    row(QObject::tr("Initial misalignment"), v3(s.misalignment, kDeg) + QStringLiteral(" °"));
    h += QStringLiteral("</table>");
  }
  h += QStringLiteral("</body></html>");
  return h;
}

QString plotCaption(int i, QCustomPlot* p) {
  const QString t = p->property("reportTitle").toString();
  return t.isEmpty() ? QObject::tr("Figure %1").arg(i + 1) : QObject::tr("Figure %1: %2").arg(i + 1).arg(t);
}

}  // namespace

QString reportHtml(const ReportInput& in) {
  QString h = certificateHtml(in);
  h.chop(QStringLiteral("</body></html>").size());
  if (!in.plots.isEmpty()) {
    h += QObject::tr("<h2>Plots</h2>");
    for (int i = 0; i < in.plots.size(); ++i) h += QStringLiteral("<p><img src='plot%1.png' width='640'></p>").arg(i);
  }
  QString d = detailsHtml(in);
  d = d.mid(d.indexOf(QStringLiteral("<body>")) + 6);
  return h + d;
}

namespace {

/// Draws doc over as many pages as it needs, starting on the current page.
void drawPaged(QPainter& p, QPdfWriter& pdf, QTextDocument& doc, const QRectF& page, bool newPageFirst) {
  doc.documentLayout()->setPaintDevice(&pdf);
  doc.setPageSize(page.size());
  const int pages = doc.pageCount();
  for (int k = 0; k < pages; ++k) {
    if (newPageFirst || k > 0) pdf.newPage();
    p.save();
    p.translate(0, -k * page.height());
    doc.drawContents(&p, QRectF(0, k * page.height(), page.width(), page.height()));
    p.restore();
  }
}

}  // namespace

bool writeReportPdf(const QString& path, const ReportInput& in, QString* error) {
  // Rendered into memory, then written by the checked atomic writer (saveFileAtomic): a full
  // disk or a device path never leaves a truncated PDF behind a "saved".
  QBuffer out;
  out.open(QIODevice::WriteOnly);
  {
    QPdfWriter pdf(&out);
    pdf.setPageSize(QPageSize(QPageSize::A4));
    pdf.setPageMargins(QMarginsF(15, 15, 15, 15), QPageLayout::Millimeter);
    pdf.setResolution(300);
    pdf.setTitle(QObject::tr("StarCal calibration certificate"));
    pdf.setCreator(QStringLiteral("StarCal ") + softwareVersion());
    QPainter p;
    if (!p.begin(&pdf)) {
      if (error) *error = QObject::tr("%1: could not write the report").arg(path);
      return false;
    }
    p.setRenderHint(QPainter::SmoothPixmapTransform);
    const QRectF page(QPointF(0, 0), QSizeF(pdf.width(), pdf.height()));

    // Page 1: the certificate.
    QTextDocument cert;
    cert.setHtml(certificateHtml(in));
    drawPaged(p, pdf, cert, page, false);

    // The plots, two to a page, scaled to the text width and rendered at print resolution: each
    // is laid out at kPlotW x kPlotH logical pixels (the fonts and margins QCustomPlot computes
    // for its on-screen metrics, so nothing is cut off) and rendered kScale times finer, about
    // 370 dpi at the 180 mm text width, where its 8 pt screen text prints at about 7 pt.
    constexpr int kPlotW = 760, kPlotH = 420;
    constexpr double kScale = 3.5;
    const double gap = page.height() * 0.02, capH = page.height() * 0.03;
    const double slotH = (page.height() - gap) / 2.0;
    const double drawW = std::min(page.width(), (slotH - capH) * kPlotW / kPlotH), drawH = drawW * kPlotH / kPlotW;
    QFont capFont = p.font();
    capFont.setPointSizeF(9);
    for (int i = 0; i < in.plots.size(); ++i) {
      QCustomPlot* plot = in.plots[i];
      if (i % 2 == 0) pdf.newPage();
      const double y0 = (i % 2) * (slotH + gap);
      p.setFont(capFont);
      p.setPen(Qt::black);
      p.drawText(QRectF(0, y0, page.width(), capH), Qt::AlignLeft | Qt::AlignVCenter, plotCaption(i, plot));
      const QImage img = plot->toPixmap(kPlotW, kPlotH, kScale).toImage();
      p.drawImage(QRectF(0, y0 + capH, drawW, drawH), img);
    }

    // Every state, plan checks, plan; the simulation appendix.
    QTextDocument details;
    details.setHtml(detailsHtml(in));
    drawPaged(p, pdf, details, page, true);
    p.end();
  }
  if (out.data().isEmpty()) {
    if (error) *error = QObject::tr("%1: could not write the report").arg(path);
    return false;
  }
  return saveFileAtomic(path, out.data(), error);
}

}  // namespace starcal::gui
