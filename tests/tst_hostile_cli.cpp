// SPDX-License-Identifier: GPL-3.0-or-later
// Hostile input through starcal-cli (issue 13): exit 2 for bad options, 3 for bad files naming
// file:line or the record and byte offset, never 1 ("internal error"), never a hang; the main
// job's output carries no progress garbage when stderr is not a terminal.
#include <QProcess>
#include <QStandardPaths>
#include <QTcpSocket>
#include <QTemporaryDir>
#include <QtTest>

#include <fstream>

#include <nlohmann/json.hpp>

#include "cli_test_util.h"
#include "link/link_codec.h"
#include "link/link_decoder.h"
#include "receiver/live_pipeline.h"
#include "receiver/recording.h"
#include "scenario.h"
#include "simdevice/sim_device.h"

using nlohmann::json;
using namespace starcal;
namespace lk = starcal::link;

namespace {
using testutil::Out;
const QString kCli = testutil::cliPath();
/// Hostile input must be handled quickly: 2 min before it counts as a hang.
Out cli(const QStringList& args, int timeoutMs = 120000) { return testutil::cli(args, timeoutMs); }

Out sh(const QString& script) {
  QProcess p;
  p.start("/bin/sh", {"-c", script});
  p.waitForFinished(120000);
  return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, QString::fromUtf8(p.readAllStandardOutput()),
          QString::fromUtf8(p.readAllStandardError())};
}
void writeFile(const QString& path, const std::string& text) {
  std::ofstream(path.toStdString(), std::ios::binary) << text;
}

/// A recording of paper-group1 with a plan of `seconds`; mutate may change each frame.
void writeRecording(const QString& path, double seconds, const std::function<void(lk::Frame&)>& mutate = {}) {
  Scenario sc = Scenario::preset("paper-group1");
  Plan p;
  Segment h;
  h.type = SegmentType::Hold;
  h.duration = seconds;
  p.segments = {h};
  sc.plan = p;
  live::RecordingWriter w(path.toStdString(),
                          live::LivePipeline::header(sc, live::LivePipeline::optionsFor(sc), "udp://127.0.0.1:0"));
  live::SimDevice dev(sc, sc.seed);
  std::vector<live::OutFrame> frames;
  lk::FrameDecoder dec;
  std::int64_t rx = 1'000'000'000;
  while (dev.next(frames)) {
    for (const auto& f : frames) {
      if (!mutate) {
        w.append(live::RecordKind::Datagram, rx += 100'000, f.bytes.data(), f.bytes.size());
        continue;
      }
      dec.feed(f.bytes.data(), f.bytes.size());
      lk::Frame fr;
      while (dec.poll(fr)) {
        mutate(fr);
        const auto b = lk::encodeFrame(fr.header, fr.message);
        w.append(live::RecordKind::Datagram, rx += 100'000, b.data(), b.size());
      }
    }
    frames.clear();
  }
  w.flush();
}
}  // namespace

class TstHostileCli : public QObject {
  Q_OBJECT
  int tried_ = 0, handled_ = 0;
  /// Exit code code and every word of expect in stderr.
  void expect(const Out& o, int code, const QStringList& words, const char* what) {
    ++tried_;
    bool ok = o.code == code;
    for (const QString& w : words) ok = ok && o.err.contains(w);
    if (ok) ++handled_;
    QVERIFY2(ok, qPrintable(QString("%1: expected exit %2 naming %3; got %4: %5")
                                .arg(what)
                                .arg(code)
                                .arg(words.join(", "))
                                .arg(o.code)
                                .arg(o.err.left(600))));
  }

 private slots:
  void cleanupTestCase() { qInfo("bad CLI inputs tried %d, handled well %d", tried_, handled_); }

  void badScenarioFilesExit3NamingFileAndLine() {
    QTemporaryDir d;
    const QString deep = d.filePath("deep.json"), big = d.filePath("big.json"), dup = d.filePath("dup.json");
    writeFile(deep, "{\"site\":\n" + std::string(100000, '[') + std::string(100000, ']') + "}");
    writeFile(big, "{\n\"imu\": {\"gyro_bias_deg_h\": 1e309}}");
    writeFile(dup, "{\"seed\": 1, \"seed\": 2}");
    expect(cli({"run", "--scenario", deep, "--quiet"}), 3, {deep + ":2:", "nested deeper"}, "deep scenario");
    expect(cli({"observability", "--scenario", big}), 3, {big + ":2:", "1e309"}, "1e309");
    expect(cli({"scenario", "--scenario", dup}), 3, {dup + ":1:", "twice"}, "duplicate key");
    expect(cli({"scenario", "--scenario", d.path()}), 3, {"is a directory"}, "directory");
    const QString hold = d.filePath("hold.json");
    writeFile(hold, R"({"plan": {"segments": [{"type": "hold", "duration_s": 1e9}]}})");
    expect(cli({"observability", "--scenario", hold}), 3, {"1 day"}, "1e9 s hold");
    const QString tiny = d.filePath("tiny.json");
    writeFile(tiny, R"({"plan": {"segments": [{"type": "hold", "duration_s": 1e-300}]}})");
    expect(cli({"run", "--scenario", tiny, "--quiet"}), 3, {"duration_s"}, "1e-300 s hold");
    const QString bias = d.filePath("bias.json");
    writeFile(bias, R"({"imu": {"gyro_bias_deg_h": 1e308}})");
    expect(cli({"run", "--scenario", bias, "--quiet"}), 3, {"imu.gyro_bias_deg_h"}, "1e308 bias");
  }

  void liveOptionsRefused() {
    const QStringList base = {"live", "--listen", "udp://127.0.0.1:0", "--preset", "paper-group1"};
    expect(cli(base + QStringList{"--duration", "nan"}), 2, {"--duration"}, "--duration nan");
    expect(cli(base + QStringList{"--duration", "-3"}), 2, {"--duration"}, "--duration -3");
    expect(cli(base + QStringList{"--idle", "1e300"}), 2, {"--idle"}, "--idle 1e300");
    expect(cli(base + QStringList{"--reorder-ms", "nan"}), 2, {"--reorder-ms"}, "--reorder-ms nan");
    expect(cli(base + QStringList{"--reorder-ms", "-1"}), 2, {"--reorder-ms"}, "--reorder-ms -1");
  }

  void idleEndsASilentLinkAndASilentTcpClient() {
    // Before: the idle time counted only after the first byte, so nothing ever ended these.
    Out o = cli({"live", "--listen", "udp://localhost:0", "--preset", "paper-group1", "--idle", "1"}, 30000);
    QVERIFY2(o.code != -2 && o.err.contains("no data for the idle time"), qPrintable(o.err));
    QVERIFY2(o.err.contains("listening on udp://127.0.0.1:"), qPrintable(o.err));  // "localhost" accepted
    QProcess p;
    p.start(kCli, {"live", "--listen", "tcp://127.0.0.1:0?listen=1", "--preset", "paper-group1", "--idle", "2"});
    QVERIFY(p.waitForStarted());
    QString err;
    for (int i = 0; i < 100 && !err.contains("listening on"); ++i) {
      p.waitForReadyRead(100);
      err += QString::fromUtf8(p.readAllStandardError());
    }
    const QRegularExpressionMatch m = QRegularExpression(":(\\d+)\\?listen").match(err);
    QVERIFY2(m.hasMatch(), qPrintable(err));
    QTcpSocket s;
    s.connectToHost("127.0.0.1", quint16(m.captured(1).toUInt()));
    QVERIFY(s.waitForConnected(5000));
    QElapsedTimer t;
    t.start();
    QVERIFY2(p.waitForFinished(20000), "a silent TCP client held the session");
    err += QString::fromUtf8(p.readAllStandardError());
    QVERIFY2(err.contains("no data for the idle time"), qPrintable(err));
  }

  void replayCorruptionExit3WithOffsetTruncationExit0() {
    QTemporaryDir d;
    const QString rec = d.filePath("s.rec");
    writeRecording(rec, 60.0);
    std::string bytes;
    {
      std::ifstream in(rec.toStdString(), std::ios::binary);
      bytes.assign(std::istreambuf_iterator<char>(in), {});
    }
    // One flipped bit in the middle: the replay goes on past it and exits 3 naming the record.
    std::string flipped = bytes;
    flipped[bytes.size() / 2] ^= 0x04;
    const QString bad = d.filePath("flip.rec"), js = d.filePath("flip.json");
    writeFile(bad, flipped);
    const Out o = cli({"replay", bad, "--json", js, "--quiet"});
    expect(o, 3, {"record", "byte offset", "resumed"}, "flipped bit");
    std::ifstream jin(js.toStdString());
    const json j = json::parse(jin);
    QCOMPARE(j["recording"]["corrupt_records"].size(), std::size_t(1));
    QVERIFY(j["recording"]["records"].get<int>() > 100);  // before: the replay stopped at the flip
    // Cut: exit 0 (or a verdict), said.
    const QString cut = d.filePath("cut.rec");
    writeFile(cut, bytes.substr(0, bytes.size() - 7));
    const Out c = cli({"replay", cut, "--quiet"});
    QVERIFY2(c.code == 0 || c.code == 5, qPrintable(c.err));
    QVERIFY2(c.err.contains("partial record at byte offset"), qPrintable(c.err));
    // A header without a scenario, a directory: exit 3, no internal error.
    live::RecordingWriter(d.filePath("nosc.rec").toStdString(), json{{"schema_version", 1}});
    expect(cli({"replay", d.filePath("nosc.rec")}), 3, {"scenario"}, "header without scenario");
    expect(cli({"replay", d.path()}), 3, {"is a directory"}, "directory recording");
  }

  void hostileDeviceInfoAndNonUtf8RecordPath() {
    QTemporaryDir d;
    const QString rec = d.filePath("info.rec");
    writeRecording(rec, 20.0, [](lk::Frame& f) {
      if (auto* di = std::get_if<lk::DeviceInfo>(&f.message)) di->name = "x\x1b]0;pwned\x07\xff";
    });
    QProcess p;
    p.start(kCli, {"replay", rec, "--json", d.filePath("info.json")});
    p.waitForFinished(60000);
    const QByteArray err = p.readAllStandardError(), out = p.readAllStandardOutput();
    QVERIFY2(p.exitCode() == 0 || p.exitCode() == 5, err.constData());
    QVERIFY2(!err.contains('\x1b') && !out.contains('\x1b'), "raw ESC reached the terminal");
    QVERIFY(QFile::exists(d.filePath("info.json")));
    // A --record path that is not UTF-8: the session summary is written, exit is not 1.
    const Out o = sh(QString("cd '%1' && '%2' live --listen udp://127.0.0.1:0 --preset paper-group1 --idle 1 --quiet "
                             "--record \"$(printf 'r\\377.rec')\" --json out.json; echo \"rc=$?\"; test -f out.json && "
                             "echo json; rm -f r*.rec")
                         .arg(d.path(), kCli));
    QVERIFY2(o.out.contains("json") && !o.out.contains("rc=1"), qPrintable(o.out + o.err));
  }

  void progressIsWholeLinesWhenNotATerminal() {
    // stderr of QProcess is a pipe: before, "\r  1.0 %...\r100.0 %" went into it on one line.
    // Now: whole lines, one per 10 %, rising, the last 100 %; no carriage return.
    const Out o = cli({"run", "--preset", "paper-group1"});
    QCOMPARE(o.code, 0);
    QVERIFY2(!o.err.contains('\r'), qPrintable(o.err.left(200)));
    QStringList pct;
    for (const QString& l : o.err.split('\n', Qt::SkipEmptyParts))
      if (l.contains('%')) pct << l.trimmed();
    QCOMPARE(pct.size(), 10);
    for (int k = 0; k < 10; ++k) QCOMPARE(pct[k], QString("%1 %").arg(10.0 * (k + 1), 0, 'f', 1));
    const Out m = cli({"montecarlo", "--preset", "paper-group1", "--runs", "2", "--threads", "1"});
    QCOMPARE(m.code, 0);
    QVERIFY2(!m.err.contains('\r'), qPrintable(m.err.left(200)));
    QVERIFY2(m.err.contains("100.0 % 2 / 2 runs\n"), qPrintable(m.err.left(400)));
    const Out q = cli({"run", "--preset", "paper-group1", "--quiet"});
    QVERIFY2(!q.err.contains('%'), qPrintable(q.err.left(200)));
  }

  void progressRewritesOneLineOnATerminal() {
    if (QStandardPaths::findExecutable("script").isEmpty()) QSKIP("no script(1) to give the CLI a terminal");
    const Out o = sh(QString("script -qec \"'%1' run --preset paper-group1\" /dev/null").arg(kCli));
    QCOMPARE(o.code, 0);
    QVERIFY2(o.out.contains("\r100.0 %"), qPrintable(o.out.left(400)));
    QVERIFY2(!o.out.contains("\n 10.0 %"), qPrintable(o.out.left(400)));  // not the whole-line form
  }
};

QTEST_GUILESS_MAIN(TstHostileCli)
#include "tst_hostile_cli.moc"
