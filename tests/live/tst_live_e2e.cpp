// SPDX-License-Identifier: GPL-3.0-or-later
// End to end over loopback (127.0.0.1 only): starcal-simdevice -> `live` (TCP, UDP, a serial
// pseudo-terminal), recordings replayed bit for bit, a receiver killed mid-session.
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include <csignal>

#include <nlohmann/json.hpp>

using nlohmann::json;

namespace {
const QString kBin = QStringLiteral(STARCAL_BINARY_DIR "/app/");

/// `starcal-cli live` once cli_main.cpp dispatches it, else the equivalent starcal-live.
QString liveCli() {
  static QString exe = [] {
    QProcess p;
    p.start(kBin + "starcal-cli", {"replay"});
    p.waitForFinished(10000);
    const bool dispatches = !QString::fromUtf8(p.readAllStandardError()).contains("unknown command");
    return dispatches ? kBin + "starcal-cli" : kBin + "starcal-live";
  }();
  return exe;
}

json readJson(const QString& f) {
  QFile file(f);
  if (!file.open(QIODevice::ReadOnly)) return json();
  return json::parse(file.readAll().toStdString());
}

/// Starts `live` and waits for its "listening on URL" line; returns the URL.
QString startLive(QProcess& p, const QStringList& args) {
  p.start(liveCli(), QStringList{"live"} + args);
  QString err;
  QElapsedTimer t;
  t.start();
  while (t.elapsed() < 20000) {
    p.waitForReadyRead(200);
    err += QString::fromUtf8(p.readAllStandardError());
    const auto m = QRegularExpression("listening on (\\S+)").match(err);
    if (m.hasMatch()) return m.captured(1);
    if (p.state() == QProcess::NotRunning) break;
  }
  qWarning() << "live did not start:" << err;
  return {};
}

QString port(const QString& url) { return QRegularExpression(":(\\d+)").match(url).captured(1); }

json simdevice(const QStringList& args, int timeoutMs = 120000) {
  QProcess p;
  p.start(kBin + "starcal-simdevice", args);
  p.waitForFinished(timeoutMs);
  const QString out = QString::fromUtf8(p.readAllStandardOutput());
  const QStringList lines = out.split('\n', Qt::SkipEmptyParts);
  if (lines.isEmpty()) return json();
  try {
    return json::parse(lines.last().toStdString());
  } catch (...) {
    return json();
  }
}

QString within3Sigma(const json& s) {
  QString bad;
  for (const auto& [k, v] : s["final"].items()) {
    if (k.rfind("dV", 0) == 0) continue;
    const double e = std::abs(v["error"].get<double>()), sg = v["sigma"].get<double>();
    if (!(e <= 3 * sg)) bad += QString("%1: %2 > 3 x %3; ").arg(k.c_str()).arg(e).arg(sg);
  }
  return bad;
}

int finish(QProcess& p, int ms = 60000) {
  p.waitForFinished(ms);
  return p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
}
}  // namespace

class TstLiveE2e : public QObject {
  Q_OBJECT
 private slots:
  void tcpLiveConvergesAndReplaysBitForBit() {
    QTemporaryDir d;
    QProcess live;
    const QString url =
        startLive(live, {"--listen", "tcp://127.0.0.1:0?listen=1", "--preset", "paper-group1", "--record",
                         d.filePath("r.scr"), "--json", d.filePath("live.json"), "--quiet"});
    QVERIFY(!url.isEmpty());
    const json rep = simdevice({"--preset", "paper-group1", "--to", "tcp://127.0.0.1:" + port(url), "--speed", "0"});
    QCOMPARE(rep["injected"]["dropped"].get<int>(), 0);
    QCOMPARE(finish(live), 0);
    const json s = readJson(d.filePath("live.json"));
    QVERIFY2(within3Sigma(s).isEmpty(), qPrintable(within3Sigma(s)));
    QCOMPARE(s["link"]["session"]["imu_samples"].get<int>(), 100000);
    QCOMPARE(s["link"]["decoder"]["crc_failures"].get<int>(), 0);
    QProcess rp;
    rp.start(liveCli(), {"replay", d.filePath("r.scr"), "--json", d.filePath("replay.json"), "--quiet"});
    QCOMPARE(finish(rp), 0);
    const json r = readJson(d.filePath("replay.json"));
    QCOMPARE(QString::fromStdString(r["final"].dump()), QString::fromStdString(s["final"].dump()));
    QCOMPARE(QString::fromStdString(r["link"].dump()), QString::fromStdString(s["link"].dump()));
  }

  void udpAllFaultsCounted() {
    QTemporaryDir d;
    QProcess live;
    const QString url = startLive(live, {"--listen", "udp://127.0.0.1:0", "--preset", "paper-group1", "--idle", "1.5",
                                         "--json", d.filePath("live.json"), "--quiet"});
    QVERIFY(!url.isEmpty());
    const json rep = simdevice({"--preset", "paper-group1", "--to", "udp://127.0.0.1:" + port(url), "--speed", "250",
                                "--drop", "0.002", "--duplicate", "0.01", "--reorder", "0.01", "--corrupt", "0.002",
                                "--bad-stars", "0.05", "--clock-jump", "2.5"});
    QCOMPARE(finish(live), 0);
    const json s = readJson(d.filePath("live.json"));
    const json& in = rep["injected"];
    const json& L = s["link"];
    QCOMPARE(L["session"]["duplicates_dropped"].get<int>(), in["duplicated"].get<int>());
    QCOMPARE(L["totals"]["late"].get<int>(), in["reordered"].get<int>());
    QCOMPARE(L["totals"]["lost"].get<int>(), in["dropped"].get<int>() + in["corrupted"].get<int>());
    QVERIFY(L["decoder"]["crc_failures"].get<int>() >= in["corrupted"].get<int>());
    QCOMPARE(L["totals"]["time_discontinuities"].get<int>(),
             7);  // imu, stars, truth, status, info, time sync, star define
    // Bad stars before the engine starts are left out by the alignment (its outliers).
    QVERIFY(s["counters"]["stars_rejected"].get<int>() + s["alignment"]["outliers"].get<int>() + 2 >=
            in["bad_stars"].get<int>());
    QVERIFY2(within3Sigma(s).isEmpty(), qPrintable(within3Sigma(s)));
  }

  void starSensorOnItsOwnClockOverTcp() {
    // starcal-simdevice --star-clock-offset/--star-clock-drift: the star sensor is source 2 on its
    // own clock; the receiver maps its times through TAI (docs/live.md, "Clocks").
    QTemporaryDir d;
    QProcess live;
    const QString url = startLive(live, {"--listen", "tcp://127.0.0.1:0?listen=1", "--preset", "paper-group1", "--json",
                                         d.filePath("live.json"), "--quiet"});
    QVERIFY(!url.isEmpty());
    simdevice({"--preset", "paper-group1", "--to", "tcp://127.0.0.1:" + port(url), "--speed", "0",
               "--star-clock-offset", "0.5", "--star-clock-drift", "20"});
    QCOMPARE(finish(live), 0);
    const json s = readJson(d.filePath("live.json"));
    const json& ts = s["link"]["time_sync"];
    QCOMPARE(ts["mode"].get<std::string>(), std::string("tai"));
    QCOMPARE(ts["sources"].size(), std::size_t(2));
    QCOMPARE(ts["star_frames_mapped"].get<int>(), s["link"]["session"]["star_frames"].get<int>());
    QVERIFY2(within3Sigma(s).isEmpty(), qPrintable(within3Sigma(s)));
  }

  void killedReceiverReplaysUpToTheKill() {
    QTemporaryDir d;
    QProcess live;
    const QString url = startLive(live, {"--listen", "tcp://127.0.0.1:0?listen=1", "--preset", "paper-group1",
                                         "--record", d.filePath("r.scr"), "--quiet"});
    QVERIFY(!url.isEmpty());
    QProcess dev;
    dev.start(kBin + "starcal-simdevice",
              {"--preset", "paper-group1", "--to", "tcp://127.0.0.1:" + port(url), "--speed", "300"});
    QTest::qWait(1800);
    ::kill(static_cast<pid_t>(live.processId()), SIGKILL);
    live.waitForFinished(5000);
    dev.waitForFinished(10000);
    QProcess rp;
    rp.start(liveCli(), {"replay", d.filePath("r.scr"), "--json", d.filePath("replay.json"), "--quiet"});
    QCOMPARE(finish(rp), 0);
    const json r = readJson(d.filePath("replay.json"));
    const double end = r["end_s"].get<double>();
    QVERIFY2(end > 100.0 && end < 1000.0, qPrintable(QString::number(end)));
  }

  void serialPseudoTerminal() {
    QTemporaryDir d;
    QProcess dev;
    dev.start(kBin + "starcal-simdevice", {"--preset", "paper-group1", "--to", "serial://pty", "--speed", "0"});
    QVERIFY(dev.waitForReadyRead(10000));
    const QString line = QString::fromUtf8(dev.readLine()).trimmed();
    QVERIFY2(line.startsWith("pty /dev/"), qPrintable(line));
    const QString tty = line.mid(4);
    QProcess live;
    QVERIFY(!startLive(live, {"--listen", "serial://" + tty + "?baud=921600", "--preset", "paper-group1", "--idle",
                              "1.0", "--json", d.filePath("live.json"), "--quiet"})
                 .isEmpty());
    dev.waitForFinished(60000);
    finish(live);
    const json s = readJson(d.filePath("live.json"));
    QCOMPARE(s["link"]["session"]["imu_samples"].get<int>(), 100000);
    QVERIFY2(within3Sigma(s).isEmpty(), qPrintable(within3Sigma(s)));
  }
};

QTEST_GUILESS_MAIN(TstLiveE2e)
#include "tst_live_e2e.moc"
