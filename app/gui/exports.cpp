// SPDX-License-Identifier: GPL-3.0-or-later
#include "exports.h"

#include <cstdio>

#include <QDateTime>
#include <QFile>
#include <QFileInfo>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSaveFile>
#include <QTextDocument>
#include <qcustomplot.h>

#include "planmodel.h"
#include "plotstyle.h"
#include "states.h"
#include "units.h"

namespace starcal::gui {

bool saveFileAtomic(const QString& path, const QByteArray& data, QString* error) {
  QSaveFile f(path);
  if (!f.open(QIODevice::WriteOnly) || f.write(data) != data.size() || !f.commit()) {
    if (error) *error = QObject::tr("%1: %2").arg(path, f.errorString());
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
QString v3(const Vec3& v, double scale) { return QStringLiteral("%1, %2, %3").arg(n(v.x() / scale), n(v.y() / scale), n(v.z() / scale)); }

}  // namespace

QString reportHtml(const ReportInput& in) {
  using namespace units;
  const Scenario& s = in.scenario;
  QString h;
  h += QStringLiteral("<html><head><style>body{font-family:sans-serif;font-size:9pt} td,th{padding:2px 6px}"
                      " th{background:#e8e8f0} h1{font-size:16pt} h2{font-size:12pt;margin-top:14px}</style></head><body>");
  h += QObject::tr("<h1>StarCal calibration report</h1><p>Scenario <b>%1</b> — %2<br>Generated %3</p>")
           .arg(esc(s.name), esc(s.description), QDateTime::currentDateTimeUtc().toString(Qt::ISODate));
  h += QObject::tr("<h2>Scenario</h2>");
  h += QStringLiteral("<table border='1' cellspacing='0'>");
  auto row = [&](const QString& k, const QString& v) { h += QStringLiteral("<tr><td>%1</td><td>%2</td></tr>").arg(k, v); };
  row(QObject::tr("Site (lon, lat, height)"), QStringLiteral("%1°, %2°, %3 m").arg(n(s.site.lon / kDeg), n(s.site.lat / kDeg), n(s.site.height)));
  row(QObject::tr("Epoch (UTC)"), esc(s.epochUtc));
  row(QObject::tr("Seed"), QString::number(in.run ? in.run->seed : s.seed));
  row(QObject::tr("IMU rate"), QStringLiteral("%1 Hz").arg(n(s.imu.rateHz)));
  row(QObject::tr("Gyro bias"), v3(s.imu.gyroBias, kDegPerHour) + QStringLiteral(" °/h"));
  row(QObject::tr("Gyro ARW"), v3(s.imu.arw, kDegPerSqrtHour) + QStringLiteral(" °/√h"));
  row(QObject::tr("Accelerometer bias"), v3(s.imu.accelBias, kMicroG) + QStringLiteral(" µg"));
  row(QObject::tr("Accelerometer VRW"), v3(s.imu.vrw, kMicroGPerSqrtHz) + QStringLiteral(" µg/√Hz"));
  row(QObject::tr("Star sensor field"), QStringLiteral("%1° × %2°, %3 Hz").arg(n(s.star.fieldX / kDeg), n(s.star.fieldY / kDeg), n(s.star.rateHz)));
  row(QObject::tr("Star noise (3σ)"), QStringLiteral("%1″, %2″").arg(n(3 * s.star.noiseX / kArcsec), n(3 * s.star.noiseY / kArcsec)));
  row(QObject::tr("Installation error α"), v3(s.star.installation, kArcmin) + QStringLiteral(" ′"));
  row(QObject::tr("Initial misalignment"), v3(s.misalignment, kDeg) + QStringLiteral(" °"));
  h += QStringLiteral("</table>");

  h += QObject::tr("<h2>Plan</h2>");
  h += QStringLiteral("<table border='1' cellspacing='0'><tr><th>#</th><th>%1</th><th>%2</th><th>%3</th><th>%4</th><th>%5</th><th>%6</th></tr>")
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
                  g.type == SegmentType::Rotate ? n(g.rate / kDeg) : g.type == SegmentType::RotateTo ? n(g.maxRate / kDeg) : QString(),
                  hasSpan ? n(spans[i].start, 6) : QString(), hasSpan ? n(spans[i].end, 6) : QString(), esc(g.label));
  }
  h += QStringLiteral("</table>");

  if (in.run) {
    const RunResult& r = *in.run;
    h += QObject::tr("<h2>Final estimates (t = %1 s%2)</h2>").arg(n(r.endTime)).arg(r.cancelled ? QObject::tr(", stopped") : QString());
    h += QStringLiteral("<table border='1' cellspacing='0'><tr><th>%1</th><th>%2</th><th>%3</th><th>%4</th><th>%5</th><th>%6</th></tr>")
             .arg(QObject::tr("State"), QObject::tr("Estimate"), QObject::tr("Truth"), QObject::tr("Error"), QObject::tr("σ"), QObject::tr("Unit"));
    for (int i = 0; i < kNumStates; ++i) {
      const double k = stateScale(i);
      const double err = r.finalEst[i] - r.finalTruth[i];
      const bool bad = std::abs(err) > 3 * r.finalSigma[i];
      h += QStringLiteral("<tr><td>%1</td><td align='right'>%2</td><td align='right'>%3</td><td align='right'%7>%4</td><td align='right'>%5</td><td>%6</td></tr>")
               .arg(stateLabel(i), n(r.finalEst[i] * k), n(r.finalTruth[i] * k), n(err * k), n(r.finalSigma[i] * k), stateUnitLabel(i),
                    bad ? QStringLiteral(" style='color:#b00000'") : QString());
    }
    h += QStringLiteral("</table>");
    h += QObject::tr("<p>Stars used %1, rejected %2, velocity updates %3.</p>")
             .arg(r.counters.starsUsed).arg(r.counters.starsRejected).arg(r.counters.velocityUpdates);
    if (r.lsq)
      h += QObject::tr("<p>Least-squares α baseline: %1 arcsec (%2 stars).</p>").arg(v3(r.lsq->alpha, kArcsec)).arg(r.lsq->stars);
  } else {
    h += QObject::tr("<h2>Final estimates</h2><p>No run yet.</p>");
  }

  h += QObject::tr("<h2>Plan checks</h2>");
  if (!in.observability) {
    h += QObject::tr("<p>No observability analysis available.</p>");
  } else if (in.observability->checks.empty()) {
    h += QObject::tr("<p>No findings. Final rank %1 of 15.</p>").arg(in.observability->finalRank);
  } else {
    h += QStringLiteral("<ul>");
    for (const PlanCheck& c : in.observability->checks)
      h += QStringLiteral("<li><b>%1</b>: %2 %3</li>").arg(esc(c.severity), esc(c.message), esc(c.fix));
    h += QStringLiteral("</ul>");
  }
  if (!in.plots.isEmpty()) {
    h += QObject::tr("<h2>Plots</h2>");
    for (int i = 0; i < in.plots.size(); ++i) h += QStringLiteral("<p><img src='plot%1.png' width='640'></p>").arg(i);
  }
  h += QStringLiteral("</body></html>");
  return h;
}

bool writeReportPdf(const QString& path, const ReportInput& in, QString* error) {
  QTextDocument doc;
  for (int i = 0; i < in.plots.size(); ++i) {
    const QImage img = in.plots[i]->toPixmap(1200, 560, 1.0).toImage();
    doc.addResource(QTextDocument::ImageResource, QUrl(QStringLiteral("plot%1.png").arg(i)), img);
  }
  doc.setHtml(reportHtml(in));
  // QPdfWriter writes straight to the path; write to a temporary then rename (atomic).
  const QString tmp = path + QStringLiteral(".part");
  {
    QPdfWriter pdf(tmp);
    pdf.setPageSize(QPageSize(QPageSize::A4));
    pdf.setPageMargins(QMarginsF(15, 15, 15, 15), QPageLayout::Millimeter);
    pdf.setResolution(150);
    pdf.setTitle(QObject::tr("StarCal calibration report"));
    pdf.setCreator(QStringLiteral("StarCal"));
    doc.print(&pdf);
  }
  if (QFileInfo(tmp).size() == 0 || std::rename(QFile::encodeName(tmp).constData(), QFile::encodeName(path).constData()) != 0) {
    QFile::remove(tmp);
    if (error) *error = QObject::tr("%1: could not write the report").arg(path);
    return false;
  }
  return true;
}

}  // namespace starcal::gui
