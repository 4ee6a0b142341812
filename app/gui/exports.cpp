// SPDX-License-Identifier: GPL-3.0-or-later
#include "exports.h"

#include <cmath>
#include <cstdio>

#include <qcustomplot.h>
#include <QAbstractTextDocumentLayout>
#include <QBuffer>
#include <QCoreApplication>
#include <QCryptographicHash>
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
QString minus(std::string s) {
  QString q = QString::fromStdString(s);
  if (q.startsWith(QLatin1Char('-'))) q.replace(0, 1, QChar(0x2212));
  return q;
}
/// v to the decimal place of sigma/10 (issue 12: the table shows what sigma allows).
QString toSigma(double v, double sigma) {
  if (!std::isfinite(v)) return QStringLiteral("—");
  if (v == 0.0) return QStringLiteral("0");  // exactly (phi and dV after feedback), not "0.00000"
  QString s = QString::number(v, 'f', uncertaintyDecimals(sigma));
  if (s.startsWith(QLatin1Char('-'))) s.replace(0, 1, QChar(0x2212));
  return s;
}
/// An uncertainty to two significant digits, trailing zeros kept (3.0, 0.031, 194).
QString unc(double U) {
  if (!std::isfinite(U)) return QStringLiteral("—");
  return QString::number(U, 'f', uncertaintyDecimals(U));
}
/// A budget entry to the decimals of its column's u_c: "< 0.01" below what they show (never
/// "0.00000").
QString part(double x, double uc) {
  const int d = uncertaintyDecimals(uc);
  const double least = 0.5 * std::pow(10.0, -d);
  if (!(x >= least)) return QStringLiteral("< ") + QString::number(std::pow(10.0, -d), 'f', d);
  return QString::number(x, 'f', d);
}

const char* kStyle =
    "<style>body{font-family:sans-serif;font-size:9pt} td,th{padding:2px 5px} th{background:#e8e8f0;text-align:left}"
    " h1{font-size:16pt;margin-bottom:0} h2{font-size:11pt;margin-top:10px;margin-bottom:3px} "
    ".small{font-size:8pt;color:#444} .sim{color:#b3261e;font-weight:bold}"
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

/// A budget term's name and method in the UI language (by code; the core's English otherwise).
QString termName(const BudgetTerm& t) {
  static const char* const kNames[][2] = {
      {"catalog_position", QT_TRANSLATE_NOOP("Budget", "catalogue position of the stars")},
      {"time_offset", QT_TRANSLATE_NOOP("Budget", "time offset star minus IMU")},
      {"time_reference", QT_TRANSLATE_NOOP("Budget", "time reference (UTC of the data)")},
      {"clock_fits", QT_TRANSLATE_NOOP("Budget", "clock fits of the time tags")},
      {"time_rounding", QT_TRANSLATE_NOOP("Budget", "star time rounded to the IMU sample")},
      {"refraction", QT_TRANSLATE_NOOP("Budget", "refraction model")},
      {"sensor_scale", QT_TRANSLATE_NOOP("Budget", "star sensor calibration (plate scale)")},
      {"latitude", QT_TRANSLATE_NOOP("Budget", "site latitude")},
      {"longitude", QT_TRANSLATE_NOOP("Budget", "site longitude")},
      {"height", QT_TRANSLATE_NOOP("Budget", "site height")},
      {"gravity", QT_TRANSLATE_NOOP("Budget", "local gravity")},
  };
  for (const auto& n : kNames)
    if (t.code == n[0]) return QCoreApplication::translate("Budget", n[1]).toHtmlEscaped();
  return QString::fromStdString(t.name).toHtmlEscaped();
}
QString termMethod(const BudgetTerm& t) {
  if (t.method == "held by the filter") return QCoreApplication::translate("Budget", "held by the filter");
  if (t.method == "not applicable") return QCoreApplication::translate("Budget", "not applicable");
  if (t.method == "central difference") return QCoreApplication::translate("Budget", "central difference");
  return QString::fromStdString(t.method).toHtmlEscaped();
}

using nlohmann::json;

/// The link section of the run's summary (null: none).
json linkOf(const RunOutcome& o) {
  return o.summary.is_object() && o.summary.contains("link") && o.summary["link"].is_object() ? o.summary["link"]
                                                                                              : json();
}

QString jstr(const json& o, const char* k) {
  return o.is_object() && o.contains(k) && o[k].is_string() ? QString::fromStdString(o[k].get<std::string>())
                                                            : QString();
}

/// "IMU", "star sensor", ... of a DEVICE_INFO kind.
bool kindIs(const json& d, bool starSensor) {
  const std::string k = d.value("kind", std::string());
  return k == "combined" || k == "simulator" || (starSensor ? k == "star_sensor" : k == "imu");
}

/// An item calibrated: from DEVICE_INFO when a device of that kind named itself, else from the
/// scenario's items, with where each came from.
QString itemText(const RunOutcome& o, const CalibrationItem& fromScenario, const char* scenarioKey, int which) {
  const bool sim = o.source == RunOutcome::Source::Simulation;
  QStringList parts;
  const json link = linkOf(o);
  if (which < 2 && link.contains("devices") && link["devices"].is_array()) {
    for (const json& d : link["devices"]) {
      if (!d.is_object() || d.value("name", json()).is_null() || !kindIs(d, which == 1)) continue;
      const QString serial = d["serial"].is_number() ? QString::number(d["serial"].get<std::uint64_t>()) : QString();
      QString where = o.source == RunOutcome::Source::Replay
                          ? QObject::tr("DEVICE_INFO of source %1 in the recording").arg(d.value("source", 0))
                          : QObject::tr("DEVICE_INFO of source %1 on the link").arg(d.value("source", 0));
      parts << QObject::tr("%1, serial %2, firmware %3 (%4)")
                   .arg(jstr(d, "name").toHtmlEscaped(),
                        serial.isEmpty() || serial == QLatin1String("0") ? QObject::tr("0 (not set)") : serial,
                        jstr(d, "firmware").isEmpty() ? QObject::tr("not sent") : jstr(d, "firmware").toHtmlEscaped(),
                        where);
      if (!fromScenario.serial.empty() && QString::fromStdString(fromScenario.serial) != serial)
        parts << QObject::tr("<b>the scenario's %1.serial says %2</b>")
                     .arg(QLatin1String(scenarioKey), esc(fromScenario.serial));
    }
  }
  if (parts.isEmpty() && (!fromScenario.model.empty() || !fromScenario.serial.empty()))
    parts << QObject::tr("%1, serial %2 (scenario %3)")
                 .arg(fromScenario.model.empty() ? QObject::tr("model not stated") : esc(fromScenario.model),
                      fromScenario.serial.empty() ? QObject::tr("not stated") : esc(fromScenario.serial),
                      QLatin1String(scenarioKey));
  if (parts.isEmpty())
    parts << (sim ? QObject::tr("simulated")
                  : QObject::tr("not identified (no DEVICE_INFO, no scenario %1)").arg(QLatin1String(scenarioKey)));
  else if (sim)
    parts.prepend(QObject::tr("simulated:"));
  return parts.join(QStringLiteral("; "));
}

QString temperatureText(const RunOutcome& o) {
  if (o.source == RunOutcome::Source::Simulation) return QObject::tr("not applicable (simulation)");
  const json link = linkOf(o);
  QStringList t;
  if (link.contains("devices") && link["devices"].is_array())
    for (const json& d : link["devices"]) {
      if (!d.is_object() || !d.contains("temperature_c") || !d["temperature_c"].is_object()) continue;
      const json& c = d["temperature_c"];
      const QString who = jstr(d, "name").isEmpty() ? QObject::tr("source %1").arg(d.value("source", 0))
                                                    : jstr(d, "name").toHtmlEscaped();
      t << QObject::tr("%1: mean %2 °C (%3 to %4 °C, %5 reports)")
               .arg(who, QString::number(c.value("mean", 0.0), 'f', 1), QString::number(c.value("min", 0.0), 'f', 1),
                    QString::number(c.value("max", 0.0), 'f', 1))
               .arg(c.value("reports", 0));
    }
  return t.isEmpty() ? QObject::tr("not reported by the device (no DEVICE_STATUS temperature)")
                     : t.join(QStringLiteral("; "));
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

QString certificateNumber(const ReportInput& in) {
  const QDateTime at = in.issued.isValid() ? in.issued : QDateTime::currentDateTimeUtc();
  const RunOutcome o = outcomeFor(in);
  QCryptographicHash h(QCryptographicHash::Sha256);
  h.addData(QByteArray::fromStdString(in.scenario.toJson().dump()));
  if (in.run)
    h.addData(QByteArray(reinterpret_cast<const char*>(in.run->finalEst.data()),
                         static_cast<qsizetype>(sizeof(double) * kNumStates)));
  h.addData(o.sourceSha256.toUtf8() + o.linkUrl.toUtf8());
  h.addData(at.toUTC().toString(Qt::ISODateWithMs).toUtf8());
  const bool sim = o.source == RunOutcome::Source::Simulation || o.deviceSimulated;
  return QStringLiteral("%1-%2-%3")
      .arg(sim ? QStringLiteral("SIM") : QStringLiteral("SC"), at.toUTC().toString(QStringLiteral("yyyyMMdd")),
           QString::fromLatin1(h.result().toHex().left(8)).toUpper());
}

namespace {

/// The certificate's sections, written one after the other into one HTML text (certificateBody):
/// what every section reads (the scenario, the outcome, the budget when it was computed and the
/// traceability) is taken once here.
class CertificateWriter {
 public:
  explicit CertificateWriter(const ReportInput& in)
      : in_(in),
        s_(in.scenario),
        o_(outcomeFor(in)),
        sim_(o_.source == RunOutcome::Source::Simulation),
        b_(o_.budget && o_.budget->computed ? o_.budget.get() : nullptr),
        trace_(traceOf(o_, s_)) {}

  /// The title (a simulation says it is not a certificate), the number and the date of issue.
  void heading(const QString& number);
  /// 1: the IMU, the star sensor and the turntable, and the quantity measured.
  void itemsCalibrated();
  /// 2: alpha +- U, eps and nabla, the statement on the tolerance and the verdict.
  void results();
  /// 3: place, time, temperature, atmosphere, operator.
  void conditions();
  /// 4: the paper's method and StarCal's departures from it.
  void method();
  /// 5: the uncertainty budget and its Monte Carlo check.
  void uncertaintyBudget();
  /// 6: star references, astrometry, Earth orientation, time source.
  void traceability();
  /// 7: where the data came from, the link, the truth, the software.
  void data();
  /// 8: the signature lines; closes the document.
  void signatures();
  const QString& html() const { return h_; }

 private:
  void openTable() { h_ += QStringLiteral("<table border='1' cellspacing='0' width='100%'>"); }
  void row(const QString& k, const QString& v) {
    h_ += QStringLiteral("<tr><th width='26%'>%1</th><td>%2</td></tr>").arg(k, v);
  }
  void alphaTable(const RunResult& r);
  void epsNablaTable(const RunResult& r);
  void uncertaintyNote();
  void toleranceStatement(const RunResult& r);
  void verdictAndReasons();
  void counters(const RunResult& r);
  /// One row of the budget table: name, u, the three alpha contributions, the source of u.
  void budgetRow(const QString& name, const QString& u, const QString& src, const StateVec& v, bool bold = false);
  void budgetTerms();
  void monteCarloCheck();
  /// The traceability of the run: the summary's, or the scenario's and the link's.
  static json traceOf(const RunOutcome& o, const Scenario& s);
  static QString starReferencesText(const json& trace);
  static QString earthOrientationText(const json& trace);
  QString timeSourceText(const json& trace) const;

  const ReportInput& in_;
  const Scenario& s_;
  const RunOutcome o_;
  const bool sim_;
  const UncertaintyBudget* const b_;  ///< null: not computed
  const json trace_;
  QString h_;
};

void CertificateWriter::heading(const QString& number) {
  const QDateTime issued = in_.issued.isValid() ? in_.issued : QDateTime::currentDateTimeUtc();
  h_ += QStringLiteral("<html><head>") + QLatin1String(kStyle) + QStringLiteral("</head><body>");
  if (sim_)
    h_ += QObject::tr(
        "<h1>Simulation report</h1><p class='sim'>SIMULATION: the data were simulated by StarCal. This is not a "
        "calibration certificate; it shows what the plan and the stated uncertainties give.</p>");
  else if (o_.deviceSimulated)
    h_ += QObject::tr(
        "<h1>Simulation report</h1><p class='sim'>SIMULATION: the device marks its data as simulated (the SIMULATED "
        "flag of its frames). This is not a calibration certificate.</p>");
  else
    h_ += QObject::tr("<h1>Calibration certificate</h1>");
  h_ += QObject::tr(
      "<p class='small'>StarCal: installation error of a star sensor on a strapdown inertial navigation system "
      "(SINS), with the gyro drifts and accelerometer biases of its IMU</p>");
  openTable();
  row(sim_ || o_.deviceSimulated ? QObject::tr("Report No.") : QObject::tr("Certificate No."),
      QStringLiteral("<b>%1</b>").arg(number));
  row(QObject::tr("Date of issue"), issued.toUTC().toString(QStringLiteral("yyyy-MM-dd HH:mm 'UTC'")));
  h_ += QStringLiteral("</table>");
}

void CertificateWriter::itemsCalibrated() {
  h_ += QObject::tr("<h2>1 Items calibrated</h2>");
  openTable();
  row(QObject::tr("IMU"), itemText(o_, s_.imuItem, "items.imu", 0));
  row(QObject::tr("Star sensor"), itemText(o_, s_.starSensorItem, "items.star_sensor", 1));
  row(QObject::tr("Turntable"), itemText(o_, s_.tableItem, "items.table", 2));
  row(QObject::tr("Quantity"),
      QObject::tr("installation error α of the star sensor (body frame, eq. (1) of the method); gyro drifts ε and "
                  "accelerometer biases ∇ of the IMU"));
  h_ += QStringLiteral("</table>");
}

void CertificateWriter::results() {
  // Results, first.
  if (!in_.run) {
    h_ += QObject::tr("<h2>2 Results</h2><p>No run yet.</p>");
    return;
  }
  const RunResult& r = *in_.run;
  h_ += QObject::tr("<h2>2 Results (t = %1 s%2)</h2>")
            .arg(QString::number(r.endTime, 'f', 1))
            .arg(r.cancelled ? QObject::tr(", stopped") : QString());
  alphaTable(r);
  epsNablaTable(r);
  uncertaintyNote();
  toleranceStatement(r);
  verdictAndReasons();
  counters(r);
}

/// alpha in arcsec and arcmin with its U (the budget's, else the filter's 2 sigma) and the filter's 2 sigma.
void CertificateWriter::alphaTable(const RunResult& r) {
  using namespace units;
  h_ += QStringLiteral(
            "<table border='1' cellspacing='0'><tr><th>%1</th><th>%2</th><th>%3</th><th>%4</th><th>%5</th></tr>")
            .arg(QObject::tr("State"), QObject::tr("Estimate [arcsec]"), QObject::tr("Estimate [arcmin]"),
                 b_ ? QObject::tr("U (k = 2), budget [arcsec]") : QObject::tr("U (k = 2) [arcsec]"),
                 QObject::tr("filter's 2σ [arcsec]"));
  for (int i = kAlpha; i < kAlpha + 3; ++i) {
    const double est = r.finalEst[i] / kArcsec, U = expandedUncertainty(r, i, b_) / kArcsec;
    const double Uf = kCoverageFactor * r.finalSigma[i] / kArcsec;
    h_ += QStringLiteral(
              "<tr><td><b>%1</b></td><td align='right'><b>%2″</b></td><td align='right'>%3′</td><td "
              "align='right'><b>± %4″</b></td><td align='right'>%5″</td></tr>")
              .arg(stateLabel(i), minus(roundedToUncertainty(est, U)),
                   minus(roundedToUncertainty(est / 60.0, U / 60.0)), unc(U), unc(Uf));
  }
  h_ += QStringLiteral("</table>");
}

/// eps and nabla: U, or not calibrated by this run.
void CertificateWriter::epsNablaTable(const RunResult& r) {
  h_ += QStringLiteral("<p></p><table border='1' cellspacing='0'><tr><th>%1</th><th>%2</th><th>%3</th><th>%4</th></tr>")
            .arg(QObject::tr("State"), QObject::tr("Estimate"), QObject::tr("U (k = 2)"), QObject::tr("Unit"));
  for (int i = kEps; i < kAlpha; ++i) {
    const double k = stateScale(i);
    const double U = expandedUncertainty(r, i, b_) * k;
    const bool cal = b_ ? b_->calibrated[i] : true;
    const double degree = b_ ? b_->degree[i] : 0.0;
    h_ += QStringLiteral("<tr><td>%1</td>").arg(stateLabel(i));
    if (cal)
      h_ += QStringLiteral("<td align='right'>%1</td><td align='right'>± %2</td>")
                .arg(minus(roundedToUncertainty(r.finalEst[i] * k, U)), unc(U));
    else
      h_ += QObject::tr(
                "<td colspan='2'>not calibrated by this run (σ shrank only %1-fold, at least 2-fold "
                "expected)</td>")
                .arg(QString::number(degree, 'f', 2));
    h_ += QStringLiteral("<td>%1</td></tr>").arg(stateUnitLabel(i));
  }
  h_ += QStringLiteral("</table>");
}

/// What U is: from the budget, or the filter's 2 sigma and why there is no budget.
void CertificateWriter::uncertaintyNote() {
  h_ += b_ ? QObject::tr(
                 "<p class='small'>U is the expanded uncertainty with coverage factor k = 2 (about 95 % for a "
                 "normal error), from the uncertainty budget of section 5: the filter's σ and every input it "
                 "takes as exact. Each value is rounded to the last digit of its U.</p>")
           : QObject::tr(
                 "<p class='small'>U = 2σ of the filter's covariance (k = 2): <b>the uncertainty budget was not "
                 "computed</b> (%1), so U leaves out the inputs the filter takes as exact.</p>")
                 .arg(o_.budget ? QString::fromStdString(o_.budget->error).toHtmlEscaped()
                                : QObject::tr("the session was stopped or the budget skipped"));
}

/// Statement on the tolerance, with its decision rule.
void CertificateWriter::toleranceStatement(const RunResult& r) {
  using namespace units;
  const QStringList banner = resultBannerTexts(r, o_);
  QString rule;
  if (!b_)
    rule = QObject::tr("on the filter's 2σ (no budget)");
  else if (b_->rule == DecisionRule::GuardBand)
    rule = QObject::tr("guard band (ILAC-G8:09/2019 4.2.2): accepted when U ≤ %1″ − %2″ = %3″")
               .arg(QString::number(b_->tolerance / kArcsec, 'g', 4), QString::number(b_->guardBand / kArcsec, 'g', 4),
                    QString::number(b_->acceptance / kArcsec, 'g', 4));
  else
    rule = QObject::tr("simple acceptance (ILAC-G8:09/2019 4.2.1, shared risk): accepted when U ≤ %1″")
               .arg(QString::number(s_.alphaTolerance / kArcsec, 'g', 4));
  h_ += QObject::tr("<p><b>%1</b><br>Decision rule: %2 (scenario verdict.decision_rule).</p>")
            .arg(banner.value(3).toHtmlEscaped(), rule);
}

/// The verdict with every reason and the banner's notes.
void CertificateWriter::verdictAndReasons() {
  h_ += QStringLiteral("<h2>%1 <span class='%2'>%3</span></h2>")
            .arg(QObject::tr("Verdict:"), verdictClass(o_.verdict.status), verdictStatusText(o_.verdict.status));
  h_ += QStringLiteral("<ul>");
  for (const VerdictReason& x : o_.verdict.reasons)
    h_ += QStringLiteral("<li>[%1] %2</li>").arg(severityText(x.severity), verdictReasonText(x).toHtmlEscaped());
  for (const QString& note : resultNoteTexts(o_)) h_ += QStringLiteral("<li><b>%1</b></li>").arg(note.toHtmlEscaped());
  h_ += QStringLiteral("</ul>");
}

/// Stars, velocity updates and tracker attitudes used and rejected.
void CertificateWriter::counters(const RunResult& r) {
  h_ += QObject::tr("<p class='small'>Stars used %1, rejected %2; velocity updates %3.</p>")
            .arg(r.counters.starsUsed)
            .arg(r.counters.starsRejected)
            .arg(r.counters.velocityUpdates);
  if (r.counters.attitudesUsed + r.counters.attitudesRejected > 0)
    h_ += QObject::tr("<p class='small'>Tracker attitudes used %1, rejected %2.</p>")
              .arg(r.counters.attitudesUsed)
              .arg(r.counters.attitudesRejected);
}

void CertificateWriter::conditions() {
  using namespace units;
  h_ += QObject::tr("<h2>3 Conditions</h2>");
  openTable();
  row(QObject::tr("Place"),
      QObject::tr("longitude %1°, latitude %2°, height %3 m (WGS-84)")
          .arg(QString::number(s_.site.lon / kDeg, 'f', 5), QString::number(s_.site.lat / kDeg, 'f', 5),
               QString::number(s_.site.height, 'f', 1)));
  row(QObject::tr("Time"),
      QObject::tr("data from %1 (scenario epoch_utc), %2 s of data")
          .arg(esc(s_.epochUtc), in_.run ? QString::number(in_.run->endTime, 'f', 1) : QStringLiteral("—")));
  row(QObject::tr("Temperature"), temperatureText(o_));
  row(QObject::tr("Atmosphere (model)"),
      s_.sky.pressureHpa > 0
          ? QObject::tr("%1 hPa, %2 °C, relative humidity %3, %4 µm (refraction)")
                .arg(QString::number(s_.sky.pressureHpa, 'f', 1), QString::number(s_.sky.temperatureC, 'f', 1),
                     QString::number(s_.sky.humidity, 'f', 2), QString::number(s_.sky.wavelengthUm, 'f', 2))
          : QObject::tr("no refraction modelled (sky.pressure_hpa 0)"));
  row(QObject::tr("Operator"),
      in_.operatorName.isEmpty() ? QObject::tr("not given") : in_.operatorName.toHtmlEscaped());
  h_ += QStringLiteral("</table>");
}

void CertificateWriter::method() {
  h_ += QObject::tr("<h2>4 Method</h2>");
  std::vector<SegmentSpan> spans;
  try {
    spans = Trajectory(s_.plan).spans();
  } catch (const std::exception&) {
  }
  h_ +=
      QObject::tr(
          "<p>Kalman-filter calibration on a static base after Xu Zhihao et al., \"SINS/CNS fast calibration method "
          "based on global observability analysis\", Infrared and Laser Engineering, 2022: the SINS attitude and "
          "velocity errors, the gyro drifts, the accelerometer biases and the installation error α (15 states) are "
          "estimated from the star vectors of the star sensor and zero-velocity references while the table holds and "
          "turns through the plan (%1 segments, %2 s; the plan is in appendix A). StarCal's departures from the paper "
          "(docs/algorithm.md): the sign of M1 follows eq. (1) (the printed one converges to −α); the star innovation "
          "has two components in the plane normal to the star and the update is relinearised and iterated; the star "
          "references are the observed places of the catalogue (ERFA, IAU 2006/2000A) instead of the paper's eq. (6); "
          "%3; %4.</p>")
          .arg(s_.plan.segments.size())
          .arg(spans.empty() ? QStringLiteral("—") : QString::number(spans.back().end, 'f', 0))
          .arg(sim_ && s_.alignment == AlignmentMode::Given ? QObject::tr("the initial attitude is the paper's φ0")
                                                            : QObject::tr("the initial attitude comes from a coarse "
                                                                          "alignment of the data"))
          .arg(b_ && std::any_of(b_->terms.begin(), b_->terms.end(),
                                 [](const BudgetTerm& t) {
                                   return t.code == "time_offset" && t.method == "held by the filter";
                                 })
                   ? QObject::tr("a 16th state estimates the time offset between the star sensor and the IMU")
                   : QObject::tr("the time offset between the star sensor and the IMU is not estimated (it is a "
                                 "term of the budget)"));
}

void CertificateWriter::uncertaintyBudget() {
  h_ += QObject::tr("<h2>5 Uncertainty budget (standard uncertainties, arcsec)</h2>");
  if (!b_) {
    h_ += QObject::tr("<p><b>Not computed</b>: %1.</p>")
              .arg(o_.budget ? QString::fromStdString(o_.budget->error).toHtmlEscaped()
                             : QObject::tr("the session was stopped, or the budget was not asked for"));
    return;
  }
  h_ += QStringLiteral(
            "<table border='1' cellspacing='0' width='100%'><tr><th width='24%'>%1</th><th width='9%'>%2</th>"
            "<th width='8%'>%3</th><th width='8%'>%4</th><th width='8%'>%5</th><th>%6</th></tr>")
            .arg(QObject::tr("Term"), QObject::tr("u"), stateLabel(kAlpha), stateLabel(kAlpha + 1),
                 stateLabel(kAlpha + 2), QObject::tr("Source of u, notes"));
  budgetTerms();
  h_ += QStringLiteral("</table>");
  h_ += QObject::tr(
            "<p class='small'>Sensitivities: each input off by −u and +u on the receiver side of a noise-free twin of "
            "this run (its plan, site, epoch, star sensor, tuning and alignment; stars: %1), the filter run again to "
            "t = %2 s; a term's contribution is half the difference of the two final estimates (a central "
            "difference). Random inputs (catalogue positions, the rounding of star times) by random draws. "
            "Uncorrelated terms, combined as the root sum of squares (GUM).</p>")
            .arg(esc(b_->twinStars), QString::number(b_->twinEndTime, 'f', 0));
  if (b_->monteCarloRuns > 0) monteCarloCheck();
}

void CertificateWriter::budgetRow(const QString& name, const QString& u, const QString& src, const StateVec& v,
                                  bool bold) {
  using namespace units;
  QString cells;
  for (int a = kAlpha; a < kAlpha + 3; ++a) {
    const QString x = part(v[a] / kArcsec, b_->combined[a] / kArcsec).toHtmlEscaped();
    cells += QStringLiteral("<td align='right'>%1</td>").arg(bold ? QStringLiteral("<b>%1</b>").arg(x) : x);
  }
  h_ += QStringLiteral("<tr><td>%1</td><td>%2</td>%3<td class='small'>%4</td></tr>").arg(name, u, cells, src);
}

/// The filter's sigma, every term (one not evaluated without numbers), u_c and U.
void CertificateWriter::budgetTerms() {
  bool scaled = false;
  for (int a = kEps; a < kNumStates; ++a) scaled = scaled || !b_->neesConsistent[a];
  budgetRow(QObject::tr("filter (its σ)"), QString(),
            scaled ? QObject::tr("the run's covariance, scaled by √NEES where the Monte Carlo check found it too small")
                   : QObject::tr("the run's covariance"),
            b_->filterU1);
  for (const BudgetTerm& t : b_->terms) {
    const QString src = esc(t.source + (t.note.empty() ? std::string() : "; " + t.note));
    if (!t.evaluated) {
      h_ += QStringLiteral(
                "<tr><td>%1</td><td>%2</td><td colspan='3' align='center'>—</td><td class='small'>%3</td></tr>")
                .arg(termName(t), esc(t.uText),
                     termMethod(t) + (t.note.empty() ? QString() : QStringLiteral(": ") + esc(t.note)));
      continue;
    }
    budgetRow(termName(t) + (t.nonlinear ? QObject::tr(" (nonlinear)") : QString()), esc(t.uText), src, t.contribution);
  }
  budgetRow(QObject::tr("<b>combined u<sub>c</sub></b>"), QString(), QObject::tr("root sum of squares"), b_->combined,
            true);
  budgetRow(QObject::tr("<b>U (k = 2)</b>"), QString(), QString(), b_->expanded, true);
}

/// The NEES of the Monte Carlo check of the filter's sigma, against its band.
void CertificateWriter::monteCarloCheck() {
  bool ok = true;
  for (int a = kEps; a < kNumStates; ++a) ok = ok && b_->neesConsistent[a];
  h_ += QObject::tr(
            "<p>Check of the filter's σ for this plan: %1 Monte Carlo runs, NEES %2 %3, %4 %5, %6 %7 (1 when σ is "
            "right; band [%8, %9] for the nine calibrated states together): <b>%10</b>.</p>")
            .arg(b_->monteCarloRuns)
            .arg(stateLabel(kAlpha), QString::number(b_->nees[kAlpha], 'f', 2), stateLabel(kAlpha + 1),
                 QString::number(b_->nees[kAlpha + 1], 'f', 2), stateLabel(kAlpha + 2),
                 QString::number(b_->nees[kAlpha + 2], 'f', 2), QString::number(b_->neesLow, 'f', 2),
                 QString::number(b_->neesHigh, 'f', 2))
            .arg(ok ? QObject::tr("consistent") : QObject::tr("σ too small for some states (scaled above)"));
}

json CertificateWriter::traceOf(const RunOutcome& o, const Scenario& s) {
  return o.summary.is_object() && o.summary.contains("traceability") ? o.summary["traceability"]
                                                                     : traceabilityJson(s, linkOf(o), std::nullopt);
}

void CertificateWriter::traceability() {
  h_ += QObject::tr("<h2>6 Traceability</h2>");
  openTable();
  row(QObject::tr("Star references"), starReferencesText(trace_));
  row(QObject::tr("Astrometry"), QObject::tr("ERFA %1 (IAU SOFA algorithms)").arg(jstr(trace_, "erfa")));
  row(QObject::tr("Earth orientation"), earthOrientationText(trace_));
  row(QObject::tr("Time source"), timeSourceText(trace_));
  h_ += QStringLiteral("</table>");
}

/// The catalogue (or the synthetic stars) and what the tracker's vectors contain.
QString CertificateWriter::starReferencesText(const json& trace) {
  const json& sr = trace.value("star_references", json::object());
  QString refs = jstr(sr, "source");
  if (sr.contains("catalogue") && sr["catalogue"].is_object()) {
    const json& c = sr["catalogue"];
    refs = QObject::tr("catalogue: %1 (%2 stars; file %3)")
               .arg(jstr(c, "description").toHtmlEscaped(), QString::number(c.value("stars", 0)),
                    jstr(c, "file").toHtmlEscaped());
    if (c.contains("error")) refs += QStringLiteral(" — ") + jstr(c, "error").toHtmlEscaped();
  } else if (refs == QLatin1String("synthetic")) {
    refs = QObject::tr("synthetic stars of the simulation (exact directions)");
  }
  return refs + QObject::tr("; tracker vectors %1 (device.star_vectors)").arg(jstr(sr, "star_vectors"));
}

/// The IERS file, or the UT1 - UTC and polar motion stated.
QString CertificateWriter::earthOrientationText(const json& trace) {
  const json& e = trace.value("eop", json::object());
  return e.contains("file")
             ? QObject::tr("IERS file %1").arg(jstr(e, "file").toHtmlEscaped())
             : QObject::tr("UT1 − UTC %1 s, polar motion %2″, %3″ (stated, no IERS file)")
                   .arg(QString::number(e.value("ut1_utc_s", 0.0), 'f', 4),
                        QString::number(e.value("polar_motion_arcsec", json::array({0.0, 0.0}))[0].get<double>(), 'f',
                                        3),
                        QString::number(e.value("polar_motion_arcsec", json::array({0.0, 0.0}))[1].get<double>(), 'f',
                                        3));
}

/// The clock the star and IMU times were put on: the simulation's, one clock, or TIME_SYNC's fits.
QString CertificateWriter::timeSourceText(const json& trace) const {
  const json t = trace.value("time", json());
  if (sim_) return QObject::tr("simulation time (exact)");
  if (!t.is_object() || !t.contains("sources") || t["sources"].empty())
    return QObject::tr("no TIME_SYNC: star and IMU times taken as one clock");
  QStringList l;
  for (const json& c : t["sources"]) {
    const QString ref = c.value("reference", json()).is_string() ? jstr(c, "reference") : QObject::tr("unknown");
    if (!c.value("fitted", false)) {
      l << QObject::tr("source %1: %2, not fitted").arg(c.value("source", json(0)).dump().c_str(), ref);
      continue;
    }
    l << QObject::tr("source %1: %2, fit of %3 pairs, rms residual %4 µs%5")
             .arg(QString::fromStdString(c.value("source", json(0)).dump()), ref,
                  QString::fromStdString(c.value("pairs_in_fit", json(0)).dump()),
                  QString::number(c.value("residual_rms_ns", 0.0) * 1e-3, 'g', 3),
                  c.value("accuracy_ns", json()).is_number()
                      ? QObject::tr(", stated accuracy %1 µs")
                            .arg(QString::number(c["accuracy_ns"].get<double>() * 1e-3, 'g', 3))
                      : QString());
  }
  return QObject::tr("TIME_SYNC to TAI (%1): %2").arg(jstr(t, "mode"), l.join(QStringLiteral("; ")));
}

void CertificateWriter::data() {
  h_ += QObject::tr("<h2>7 Data</h2>");
  openTable();
  switch (o_.source) {
    case RunOutcome::Source::Simulation:
      row(QObject::tr("Source"),
          QObject::tr("simulation, seed %1 (settings in appendix C)").arg(in_.run ? in_.run->seed : s_.seed));
      break;
    case RunOutcome::Source::Replay:
      row(QObject::tr("Source"), o_.importedFrom.isEmpty() ? QObject::tr("replay of a recording")
                                                           : QObject::tr("device logs, imported into a recording"));
      if (!o_.importedFrom.isEmpty()) row(QObject::tr("Logs"), o_.importedFrom.toHtmlEscaped());
      row(QObject::tr("File"), o_.sourceFile.toHtmlEscaped());
      row(QObject::tr("SHA-256"),
          QStringLiteral("<span style='font-family:monospace;font-size:7pt;white-space:nowrap'>%1</span>")
              .arg(o_.sourceSha256.isEmpty() ? QObject::tr("not computed") : o_.sourceSha256));
      break;
    case RunOutcome::Source::Live:
      row(QObject::tr("Source"), QObject::tr("live link %1").arg(o_.linkUrl.toHtmlEscaped()));
      break;
  }
  if (!sim_) {
    row(QObject::tr("Link"), o_.linkFaults.isEmpty() ? QObject::tr("no link counters") : o_.linkFaults.toHtmlEscaped());
    if (!o_.endReason.isEmpty()) row(QObject::tr("End"), o_.endReason.toHtmlEscaped());
    row(QObject::tr("Truth"),
        o_.hasTruth ? QObject::tr("sent by the device (errors in appendix B)") : QObject::tr("unknown (real data)"));
  }
  row(QObject::tr("Software"), QObject::tr("StarCal %1, Qt %2, ERFA %3")
                                   .arg(softwareVersion(), QString::fromLatin1(qVersion()), jstr(trace_, "erfa")));
  h_ += QStringLiteral("</table>");
}

void CertificateWriter::signatures() {
  h_ += QObject::tr("<h2>8 Signatures</h2>");
  h_ += QStringLiteral("<table cellspacing='0' width='100%'><tr><td width='50%'>%1</td><td>%2</td></tr>")
            .arg(QObject::tr("Performed by: %1")
                     .arg(in_.operatorName.isEmpty() ? QString() : in_.operatorName.toHtmlEscaped()),
                 QObject::tr("Approved by:"));
  h_ += QStringLiteral(
            "<tr><td><br><br>________________________________<br>%1</td><td><br><br>________________________________"
            "<br>%1</td></tr></table>")
            .arg(QObject::tr("signature and date"));
  h_ += QStringLiteral("</body></html>");
}

/// The certificate's body; number: its certificate number.
QString certificateBody(const ReportInput& in, const QString& number) {
  CertificateWriter c(in);
  c.heading(number);
  c.itemsCalibrated();
  c.results();
  c.conditions();
  c.method();
  c.uncertaintyBudget();
  c.traceability();
  c.data();
  c.signatures();
  return c.html();
}

QString detailsHtml(const ReportInput& in) {
  using namespace units;
  const Scenario& s = in.scenario;
  const RunOutcome o = outcomeFor(in);
  const bool sim = o.source == RunOutcome::Source::Simulation;
  QString h = QStringLiteral("<html><head>") + QLatin1String(kStyle) + QStringLiteral("</head><body>");
  const bool truth = in.run && (sim || o.hasTruth);
  auto stateTable = [&](const std::vector<int>& order) {
    const RunResult& r = *in.run;
    h += QStringLiteral("<table border='1' cellspacing='0'><tr><th>%1</th><th>%2</th>")
             .arg(QObject::tr("State"), QObject::tr("Estimate"));
    if (truth) h += QStringLiteral("<th>%1</th><th>%2</th>").arg(QObject::tr("Truth"), QObject::tr("Error"));
    h += QStringLiteral("<th>%1</th><th>%2</th></tr>").arg(QObject::tr("σ"), QObject::tr("Unit"));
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
      h += QStringLiteral("<td align='right'>%1</td><td>%2</td></tr>").arg(unc(sg), stateUnitLabel(i));
    }
    h += QStringLiteral("</table>");
  };
  if (in.run) {
    h += QObject::tr("<h2>Every state (t = %1 s)</h2>").arg(QString::number(in.run->endTime, 'f', 1));
    std::vector<int> order;
    for (int i = kAlpha; i < kAlpha + 3; ++i) order.push_back(i);
    for (int i = kEps; i < kAlpha; ++i) order.push_back(i);
    stateTable(order);
    if (in.run->lsq)
      h += QObject::tr("<p>Least-squares α baseline: %1 arcsec (%2 stars).</p>")
               .arg(v3(in.run->lsq->alpha, kArcsec))
               .arg(in.run->lsq->stars);
  }

  h += QObject::tr("<h2>Appendix A: plan checks and plan</h2>");
  if (!in.observability) {
    h += QObject::tr("<p>No observability analysis: %1.</p>")
             .arg(in.observabilityError.isEmpty() ? QObject::tr("none was computed")
                                                  : in.observabilityError.toHtmlEscaped());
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
                  hasSpan ? QString::number(spans[i].start, 'f', 2) : QString(),
                  hasSpan ? QString::number(spans[i].end, 'f', 2) : QString(), esc(g.label));
  }
  h += QStringLiteral("</table>");

  if (in.run) {
    h += QObject::tr("<h2>Appendix B: navigation errors φ and δV</h2>");
    std::vector<int> order;
    for (int i = 0; i < kEps; ++i) order.push_back(i);
    stateTable(order);
  }

  if (sim) {
    h += QObject::tr("<h2>Appendix C: simulation settings</h2>");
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

QString certificateHtml(const ReportInput& in) { return certificateBody(in, certificateNumber(in)); }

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

/// The band at the top and the bottom of every page: the number, "page n of N" and, for a
/// simulation, SIMULATION.
struct PageFrame {
  QString number;
  bool simulation = false;
  int total = 1;
  double band = 0;  ///< device units, the height of each band
  void draw(QPainter& p, const QRectF& full, int page) const {
    p.save();
    QFont f = p.font();
    f.setPointSizeF(8);
    p.setFont(f);
    p.setPen(QColor(0x44, 0x44, 0x44));
    const QRectF top(full.left(), full.top(), full.width(), band * 0.8);
    const QRectF bottom(full.left(), full.bottom() - band * 0.8, full.width(), band * 0.8);
    const QString kind = simulation ? QObject::tr("Simulation report No. %1").arg(number)
                                    : QObject::tr("Calibration certificate No. %1").arg(number);
    p.drawText(top, Qt::AlignLeft | Qt::AlignVCenter, QStringLiteral("StarCal — ") + kind);
    p.drawText(bottom, Qt::AlignLeft | Qt::AlignVCenter, kind);
    p.drawText(bottom, Qt::AlignRight | Qt::AlignVCenter, QObject::tr("Page %1 of %2").arg(page).arg(total));
    if (simulation) {
      QFont b = f;
      b.setBold(true);
      b.setPointSizeF(10);
      p.setFont(b);
      p.setPen(QColor(0xb3, 0x26, 0x1e));
      p.drawText(top, Qt::AlignRight | Qt::AlignVCenter, QObject::tr("SIMULATION"));
      p.drawText(bottom, Qt::AlignHCenter | Qt::AlignVCenter, QObject::tr("SIMULATION"));
    }
    p.setPen(QColor(0xaa, 0xaa, 0xaa));
    p.drawLine(QPointF(top.left(), top.bottom()), QPointF(top.right(), top.bottom()));
    p.drawLine(QPointF(bottom.left(), bottom.top()), QPointF(bottom.right(), bottom.top()));
    p.restore();
  }
};

/// Draws doc over its pages, starting on the current page (a new one first when newPageFirst),
/// each page framed; page: the number of the page drawn last, advanced.
void drawPaged(QPainter& p, QPdfWriter& pdf, QTextDocument& doc, const QRectF& full, const QRectF& body,
               const PageFrame& frame, int& page, bool newPageFirst) {
  const int pages = doc.pageCount();
  for (int k = 0; k < pages; ++k) {
    if (newPageFirst || k > 0) pdf.newPage();
    ++page;
    frame.draw(p, full, page);
    p.save();
    p.translate(body.left(), body.top() - k * body.height());
    // The layout keeps every line on one page; a line that ends on the page's edge would still be
    // drawn (clipped) on the next page and read twice from the PDF: the clip stays 2 px inside.
    doc.drawContents(&p, QRectF(0, k * body.height() + 2, body.width(), body.height() - 4));
    p.restore();
  }
}

}  // namespace

bool writeReportPdf(const QString& path, const ReportInput& inIn, QString* error) {
  ReportInput in = inIn;
  if (!in.issued.isValid()) in.issued = QDateTime::currentDateTimeUtc();
  const RunOutcome o = outcomeFor(in);
  PageFrame frame;
  frame.number = certificateNumber(in);
  frame.simulation = o.source == RunOutcome::Source::Simulation || o.deviceSimulated;
  // Rendered into memory, then written by the checked atomic writer (saveFileAtomic): a full
  // disk or a device path never leaves a truncated PDF behind a "saved".
  QBuffer out;
  out.open(QIODevice::WriteOnly);
  {
    QPdfWriter pdf(&out);
    pdf.setPageSize(QPageSize(QPageSize::A4));
    pdf.setPageMargins(QMarginsF(15, 12, 15, 12), QPageLayout::Millimeter);
    pdf.setResolution(300);
    pdf.setTitle(frame.simulation ? QObject::tr("StarCal simulation report %1").arg(frame.number)
                                  : QObject::tr("StarCal calibration certificate %1").arg(frame.number));
    pdf.setCreator(QStringLiteral("StarCal ") + softwareVersion());
    QPainter p;
    if (!p.begin(&pdf)) {
      if (error) *error = QObject::tr("%1: could not write the report").arg(path);
      return false;
    }
    p.setRenderHint(QPainter::SmoothPixmapTransform);
    const QRectF full(QPointF(0, 0), QSizeF(pdf.width(), pdf.height()));
    frame.band = pdf.resolution() * 7.0 / 25.4;  // 7 mm
    const QRectF body(0, frame.band, full.width(), full.height() - 2 * frame.band);

    QTextDocument cert, details;
    for (QTextDocument* d : {&cert, &details}) {
      d->documentLayout()->setPaintDevice(&pdf);
      d->setPageSize(body.size());
    }
    cert.setHtml(certificateBody(in, frame.number));
    details.setHtml(detailsHtml(in));
    const int plotPages = (static_cast<int>(in.plots.size()) + 1) / 2;
    frame.total = cert.pageCount() + plotPages + details.pageCount();
    int page = 0;
    drawPaged(p, pdf, cert, full, body, frame, page, false);

    // The plots, two to a page, scaled to the text width and rendered at print resolution: each
    // is laid out at kPlotW x kPlotH logical pixels (the fonts and margins QCustomPlot computes
    // for its on-screen metrics, so nothing is cut off) and rendered kScale times finer, about
    // 370 dpi at the 180 mm text width, where its 8 pt screen text prints at about 7 pt.
    constexpr int kPlotW = 760, kPlotH = 420;
    constexpr double kScale = 3.5;
    const double gap = body.height() * 0.02, capH = body.height() * 0.03;
    const double slotH = (body.height() - gap) / 2.0;
    const double drawW = std::min(body.width(), (slotH - capH) * kPlotW / kPlotH), drawH = drawW * kPlotH / kPlotW;
    QFont capFont = p.font();
    capFont.setPointSizeF(9);
    for (int i = 0; i < in.plots.size(); ++i) {
      QCustomPlot* plot = in.plots[i];
      if (i % 2 == 0) {
        pdf.newPage();
        frame.draw(p, full, ++page);
      }
      const double y0 = body.top() + (i % 2) * (slotH + gap);
      p.setFont(capFont);
      p.setPen(Qt::black);
      p.drawText(QRectF(0, y0, body.width(), capH), Qt::AlignLeft | Qt::AlignVCenter, plotCaption(i, plot));
      const QImage img = plot->toPixmap(kPlotW, kPlotH, kScale).toImage();
      p.drawImage(QRectF(0, y0 + capH, drawW, drawH), img);
    }

    // Every state, the appendices.
    drawPaged(p, pdf, details, full, body, frame, page, true);
    p.end();
  }
  if (out.data().isEmpty()) {
    if (error) *error = QObject::tr("%1: could not write the report").arg(path);
    return false;
  }
  return saveFileAtomic(path, out.data(), error);
}

}  // namespace starcal::gui
