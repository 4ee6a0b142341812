// SPDX-License-Identifier: GPL-3.0-or-later
// Hostile input through starcal-cli (issue 13): exit 2 for bad options, 3 for bad files naming
// file:line or the record and byte offset, never 1 ("internal error"), never a hang; the main
// job's output carries no progress garbage when stderr is not a terminal. Issue 23: a full disk
// is an error for every output option (exit 3, what was kept said), no output path replaces a
// device, a FIFO or a symlink, signals end a live session with exit 130 and its summary.
#include <QDir>
#include <QProcess>
#include <QProcessEnvironment>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTcpSocket>
#include <QTemporaryDir>
#include <QtTest>

#include <csignal>
#include <fstream>

#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "cli_test_util.h"
#include "hostile_test_util.h"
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

/// starcal-cli with extra environment variables ("NAME=value").
Out cliEnv(const QStringList& args, const QStringList& env, int timeoutMs = 120000) {
  QProcess p;
  QProcessEnvironment e = QProcessEnvironment::systemEnvironment();
  for (const QString& kv : env) e.insert(kv.section('=', 0, 0), kv.section('=', 1));
  p.setProcessEnvironment(e);
  p.start(kCli, args);
  if (!p.waitForFinished(timeoutMs)) {
    p.kill();
    p.waitForFinished();
    return {-2, {}, QStringLiteral("timed out")};
  }
  return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, QString::fromUtf8(p.readAllStandardOutput()),
          QString::fromUtf8(p.readAllStandardError())};
}

const QString kSimDevice = QStringLiteral(STARCAL_BINARY_DIR "/app/starcal-simdevice");

/// Starts `starcal-cli live` (on an ephemeral UDP port) and returns the URL it listens on.
QString startLive(QProcess& p, const QStringList& args, const QStringList& env = {}) {
  QProcessEnvironment e = QProcessEnvironment::systemEnvironment();
  for (const QString& kv : env) e.insert(kv.section('=', 0, 0), kv.section('=', 1));
  p.setProcessEnvironment(e);
  p.start(kCli, QStringList{"live", "--listen", "udp://127.0.0.1:0", "--preset", "paper-group1"} + args);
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
  return {};
}
void feed(const QString& url, const QString& speed = "200", int timeoutMs = 120000) {
  QProcess dev;
  dev.start(kSimDevice, {"--preset", "paper-group1", "--to", url, "--speed", speed});
  dev.waitForFinished(timeoutMs);
}

/// Whether path is still what it was: a symlink, a character device or a FIFO.
bool isLink(const QString& p) {
  struct stat st {};
  return ::lstat(p.toLocal8Bit().constData(), &st) == 0 && S_ISLNK(st.st_mode);
}
bool isCharDevice(const QString& p) {
  struct stat st {};
  return ::lstat(p.toLocal8Bit().constData(), &st) == 0 && S_ISCHR(st.st_mode);
}
bool isFifo(const QString& p) {
  struct stat st {};
  return ::lstat(p.toLocal8Bit().constData(), &st) == 0 && S_ISFIFO(st.st_mode);
}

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
  const Scenario sc = testutil::holdScenario(seconds);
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

  // --- Issue 23, item 1: a full disk ----------------------------------------------------------
  void fullDiskIsAnErrorForEveryOutputOption() {
    // Before: `import --out` and `calibrate --out` exited 0 with 256 KB of 6.8 MB written, `live
    // --record` with PASS and a summary claiming every byte. Now every write is checked: exit 3,
    // the file and "No space left on device" named, no partial file where the inputs remain.
    // The full disk is injected (STARCAL_TEST_WRITE_LIMIT, core/output_file.h): 2000 bytes fit.
    QTemporaryDir d;
    const QString rec = d.filePath("in.rec");
    writeRecording(rec, 30.0);
    const QString logs = d.filePath("logs");
    QDir().mkpath(logs);
    {
      // Device logs of the same 30 s (import of the recording's frames is not needed: replay a
      // recording written to logs by the simulator would be long; the fuzz corpus logs are short).
      QFile::copy(STARCAL_SOURCE_DIR "/tests/fuzz/corpus/logs/increments-spots-sync.txt", d.filePath("src.txt"));
      std::ifstream in(d.filePath("src.txt").toStdString(), std::ios::binary);
      std::string all((std::istreambuf_iterator<char>(in)), {});
      all.erase(0, 1);  // the fuzz target's selector byte
      const auto a = all.find("%%%%\n"), b = all.find("%%%%\n", a + 5);
      writeFile(logs + "/imu.txt", all.substr(0, a));
      writeFile(logs + "/stars.txt", all.substr(a + 5, b - a - 5));
      writeFile(logs + "/sync.txt", all.substr(b + 5));
    }
    const QStringList logArgs = {"--imu",  logs + "/imu.txt",  "--stars",  logs + "/stars.txt",
                                 "--sync", logs + "/sync.txt", "--preset", "sky-wide",
                                 "--quiet"};
    const QStringList full = {"STARCAL_TEST_WRITE_LIMIT=2000"};
    struct Case {
      const char* what;
      QStringList args;
      QString file;  // the output that must not be left half-written
    };
    const QList<Case> cases = {
        {"run --json",
         {"run", "--preset", "paper-group1", "--quiet", "--json", d.filePath("r.json")},
         d.filePath("r.json")},
        {"run --out",
         {"run", "--preset", "paper-group1", "--quiet", "--out", d.filePath("o")},
         d.filePath("o/timeseries.csv")},
        {"scenario --out",
         {"scenario", "--preset", "paper-group1", "--out", d.filePath("s.json")},
         d.filePath("s.json")},
        {"montecarlo --csv",
         {"montecarlo", "--preset", "paper-group1", "--runs", "1", "--quiet", "--csv", d.filePath("m.csv"), "--json",
          d.filePath("m.json")},
         d.filePath("m.json")},
        {"replay --json", {"replay", rec, "--quiet", "--json", d.filePath("rp.json")}, d.filePath("rp.json")},
        {"import --out", QStringList{"import", "--out", d.filePath("i.scr")} + logArgs, d.filePath("i.scr")},
        {"calibrate --out", QStringList{"calibrate", "--out", d.filePath("c.scr")} + logArgs, d.filePath("c.scr")},
        {"calibrate --json", QStringList{"calibrate", "--json", d.filePath("c.json")} + logArgs, d.filePath("c.json")},
    };
    for (const Case& c : cases) {
      const Out o = cliEnv(c.args, full);
      expect(o, 3, {"No space left on device"}, c.what);
      QVERIFY2(!QFileInfo::exists(c.file), qPrintable(QString("%1: %2 left behind").arg(c.what, c.file)));
      QVERIFY2(QDir(QFileInfo(c.file).absolutePath()).entryList({"*.tmp~"}, QDir::Files).isEmpty(), c.what);
    }
    // live --record: stops where the disk filled up, exit 3, the summary says what was kept.
    {
      QProcess live;
      const QString url =
          startLive(live, {"--record", d.filePath("l.scr"), "--json", d.filePath("l.json"), "--idle", "3", "--quiet"},
                    {"STARCAL_TEST_WRITE_LIMIT=300000:l.scr"});
      QVERIFY(!url.isEmpty());
      feed(url);
      QVERIFY(live.waitForFinished(60000));
      const QString err = QString::fromUtf8(live.readAllStandardError());
      expect({live.exitCode(), {}, err}, 3, {"l.scr", "No space left on device", "records kept"}, "live --record");
      const json s = testutil::readJson(d.filePath("l.json"));
      QVERIFY2(s.is_object() && s["recording"]["error"].is_string(), s.dump().c_str());
      QVERIFY(s["recording"]["kept_file_bytes"].get<double>() <= 300000);
      QVERIFY(s["recording"]["kept_records"].get<double>() < s["recording"]["records"].get<double>() + 1);
      QCOMPARE(QString::fromStdString(s["verdict"]["status"].get<std::string>()), QString("INCONCLUSIVE"));
      // What was kept replays (a cut recording, said).
      const Out r = cli({"replay", d.filePath("l.scr"), "--quiet"});
      QVERIFY2(r.code == 0 || r.code == 5, qPrintable(r.err));
      QVERIFY2(r.err.contains("incomplete"), qPrintable(r.err));
    }
    // ... and goes on only when asked to, saying so.
    {
      QProcess live;
      const QString url = startLive(live,
                                    {"--record", d.filePath("l2.scr"), "--json", d.filePath("l2.json"), "--idle", "3",
                                     "--quiet", "--continue-without-recording"},
                                    {"STARCAL_TEST_WRITE_LIMIT=300000:l2.scr"});
      QVERIFY(!url.isEmpty());
      feed(url);
      QVERIFY(live.waitForFinished(60000));
      const QString err = QString::fromUtf8(live.readAllStandardError());
      QVERIFY2(live.exitCode() == 0 || live.exitCode() == 5, qPrintable(err));
      QVERIFY2(err.contains("calibrating on without the recording"), qPrintable(err));
      const json s = testutil::readJson(d.filePath("l2.json"));
      QVERIFY2(s.is_object() && s["recording"]["error"].is_string(), s.dump().c_str());
      QVERIFY(s["end_s"].get<double>() > 999.0);
    }
    // /dev/full where it exists, and a real small file system where the machine allows one.
    if (QFileInfo::exists("/dev/full")) {
      expect(cli(QStringList{"import", "--out", "/dev/full"} + logArgs), 3, {"/dev/full", "No space left"},
             "import --out /dev/full");
      QVERIFY(isCharDevice("/dev/full"));
    }
    QDir().mkpath(d.filePath("tmpfs"));
    const Out tmpfs = sh(QString("command -v unshare >/dev/null && unshare -rm sh -c 'mount -t tmpfs -o size=8k "
                                 "tmpfs %1 && %2 import --out %1/t.scr %3; echo rc=$?; ls %1'")
                             .arg(d.filePath("tmpfs"), kCli, logArgs.join(' ')));
    if (tmpfs.out.contains("rc=")) {
      QVERIFY2(tmpfs.out.contains("rc=3") && tmpfs.err.contains("No space left on device"),
               qPrintable(tmpfs.out + tmpfs.err));
      QVERIFY2(!tmpfs.out.contains("t.scr"), qPrintable(tmpfs.out));  // removed, not left half-written
    } else {
      qInfo("no private tmpfs here (unshare -rm refused): the injected full disk above covers it");
    }
  }

  // --- Issue 23, item 2: devices, FIFOs, symlinks ---------------------------------------------
  void outputPathsNeverReplaceDevicesFifosOrSymlinks() {
    // As root, `run --json /dev/full` replaced /dev/full with a JSON file. Here on private nodes:
    // a character device (made when root may, else /dev/null), a FIFO (with a reader) and a
    // symlink, for every output option of starcal-cli and starcal-simdevice.
    QTemporaryDir d;
    QString dev = "/dev/null";
    if (::geteuid() == 0) {
      dev = d.filePath("null");
      QVERIFY(::mknod(dev.toLocal8Bit().constData(), S_IFCHR | 0666, makedev(1, 3)) == 0);
    }
    const QString rec = d.filePath("in.rec");
    writeRecording(rec, 20.0);
    struct Option {
      const char* what;
      std::function<QStringList(const QString&)> args;
    };
    const QList<Option> options = {
        {"run --json",
         [](const QString& f) { return QStringList{"run", "--preset", "paper-group1", "--quiet", "--json", f}; }},
        {"scenario --out",
         [](const QString& f) {
           return QStringList{"scenario", "--preset", "paper-group1", "--out", f};
         }},
        {"montecarlo --csv",
         [](const QString& f) {
           return QStringList{"montecarlo", "--preset", "paper-group1", "--runs", "1", "--quiet", "--csv", f};
         }},
        {"observability --json",
         [](const QString& f) {
           return QStringList{"observability", "--preset", "paper-group1", "--json", f};
         }},
        {"replay --json",
         [&](const QString& f) {
           return QStringList{"replay", rec, "--quiet", "--json", f};
         }},
    };
    for (const Option& o : options) {
      // Character device: written in place, still a device.
      const Out a = cli(o.args(dev));
      QVERIFY2(a.code == 0 && isCharDevice(dev), qPrintable(QString("%1 %2: %3").arg(o.what, dev, a.err)));
      // Symlink to a file: the target is replaced, the link stays.
      const QString target = d.filePath(QString("target-%1").arg(o.what).replace(' ', '_'));
      writeFile(target, "old");
      const QString link = target + ".link";
      QVERIFY(::symlink(target.toLocal8Bit().constData(), link.toLocal8Bit().constData()) == 0);
      const Out b = cli(o.args(link));
      QVERIFY2(b.code == 0 && isLink(link) && QFileInfo(target).size() > 3,
               qPrintable(QString("%1 %2: %3").arg(o.what, link, b.err)));
      // FIFO: written in place (a reader copies it), still a FIFO.
      const QString fifo = target + ".fifo";
      QVERIFY(::mkfifo(fifo.toLocal8Bit().constData(), 0600) == 0);
      QProcess reader;
      reader.start("/bin/sh", {"-c", QString("cat '%1' > '%1.copy'").arg(fifo)});
      QVERIFY(reader.waitForStarted());
      const Out c = cli(o.args(fifo));
      reader.waitForFinished(30000);
      QVERIFY2(c.code == 0 && isFifo(fifo) && QFileInfo(fifo + ".copy").size() > 3,
               qPrintable(QString("%1 %2: %3").arg(o.what, fifo, c.err)));
    }
    // A directory, a socket-like non-file: refused naming it.
    expect(cli({"run", "--preset", "paper-group1", "--quiet", "--json", d.path()}), 3, {"is a directory"},
           "--json DIR");
    // --record and import --out: a symlink to a new file creates it; a device is written in place.
    const QString recLink = d.filePath("rec.link");
    QVERIFY(::symlink(d.filePath("rec-target.scr").toLocal8Bit().constData(), recLink.toLocal8Bit().constData()) == 0);
    QProcess live;
    const QString url = startLive(live, {"--record", recLink, "--idle", "2", "--quiet"});
    QVERIFY(!url.isEmpty());
    feed(url);
    QVERIFY(live.waitForFinished(60000));
    QVERIFY2(live.exitCode() == 0 || live.exitCode() == 5, live.readAllStandardError().constData());
    QVERIFY(isLink(recLink) && QFileInfo(d.filePath("rec-target.scr")).size() > 100000);
    QProcess live2;
    const QString url2 = startLive(live2, {"--record", dev, "--idle", "2", "--quiet"});
    QVERIFY(!url2.isEmpty());
    feed(url2);
    QVERIFY(live2.waitForFinished(60000));
    QVERIFY2(isCharDevice(dev), "live --record replaced the device");
    // starcal-simdevice --report.
    QProcess sd;
    sd.start(kSimDevice, {"--preset", "paper-group1", "--to", "udp://127.0.0.1:9", "--report", dev});
    QVERIFY(sd.waitForFinished(60000));
    QVERIFY2(sd.exitCode() == 0 && isCharDevice(dev), sd.readAllStandardError().constData());
  }

  // --- Issue 23, low items ------------------------------------------------------------------------
  void signalsEndALiveSessionWithItsSummaryAndExit130() {
    // SIGINT and SIGTERM exited 0; SIGHUP left no summary and a recording ending in a partial record.
    for (const int sig : {SIGHUP, SIGTERM, SIGINT}) {
      QTemporaryDir d;
      QProcess live;
      const QString url =
          startLive(live, {"--record", d.filePath("s.scr"), "--json", d.filePath("s.json"), "--idle", "30", "--quiet"});
      QVERIFY(!url.isEmpty());
      QProcess dev;
      dev.start(kSimDevice, {"--preset", "paper-group1", "--to", url, "--speed", "100"});
      QTest::qWait(2500);
      ::kill(static_cast<pid_t>(live.processId()), sig);
      QVERIFY(live.waitForFinished(30000));
      dev.kill();
      dev.waitForFinished();
      const QString err = QString::fromUtf8(live.readAllStandardError());
      const char* name = sig == SIGHUP ? "SIGHUP" : sig == SIGTERM ? "SIGTERM" : "SIGINT";
      expect({live.exitStatus() == QProcess::NormalExit ? live.exitCode() : -1, {}, err}, 130, {name}, name);
      const json s = testutil::readJson(d.filePath("s.json"));
      QVERIFY2(s.is_object(), "no summary written");
      QCOMPARE(QString::fromStdString(s.value("signal", "")), QString(name));
      QCOMPARE(QString::fromStdString(s["verdict"].value("status", "")), QString("INCONCLUSIVE"));
      const Out r = cli({"replay", d.filePath("s.scr"), "--quiet", "--json", d.filePath("r.json")});
      QVERIFY2(r.code == 0 || r.code == 5, qPrintable(r.err));
      QVERIFY2(!r.err.contains("partial record") && !r.err.contains("incomplete"), qPrintable(r.err));
      QCOMPARE(testutil::readJson(d.filePath("r.json"))["recording"].value("closed", false), true);
    }
  }

  void killedRecordingReplaysWithAWarningAndItsTime() {
    QTemporaryDir d;
    QProcess live;
    const QString url = startLive(live, {"--record", d.filePath("k.scr"), "--idle", "30", "--quiet"});
    QVERIFY(!url.isEmpty());
    QProcess dev;
    dev.start(kSimDevice, {"--preset", "paper-group1", "--to", url, "--speed", "100"});
    QTest::qWait(2500);
    ::kill(static_cast<pid_t>(live.processId()), SIGKILL);
    live.waitForFinished(10000);
    dev.kill();
    dev.waitForFinished();
    const Out r = cli({"replay", d.filePath("k.scr"), "--quiet", "--json", d.filePath("k.json")});
    QVERIFY2(r.code == 0 || r.code == 5, qPrintable(r.err));
    QVERIFY2(r.err.contains("incomplete") && r.err.contains("s of IMU data"), qPrintable(r.err));
    QCOMPARE(testutil::readJson(d.filePath("k.json"))["recording"].value("closed", true), false);
  }

  void workbenchOutputsOnAFullDiskDevicesAndSymlinks() {
    // The workbench's --screenshot, --report and --csv (scripted, offscreen): a truncated PDF on a
    // full disk was "saved" with exit 0; the PNG writer gave exit 1. Now the checked writer of
    // every output: exit 3 and nothing left on a full disk, devices written in place, links kept.
    const QString gui = QStringLiteral(STARCAL_BINARY_DIR "/app/starcal");
    if (!QFileInfo::exists(gui)) QSKIP("the workbench is not built here (STARCAL_BUILD_GUI=OFF)");
    QTemporaryDir d;
    auto runGui = [&](const QString& shot, const QString& report, const QString& csv, const QStringList& env) {
      QProcess p;
      QProcessEnvironment e = QProcessEnvironment::systemEnvironment();
      e.insert("QT_QPA_PLATFORM", "offscreen");
      for (const QString& kv : env) e.insert(kv.section('=', 0, 0), kv.section('=', 1));
      p.setProcessEnvironment(e);
      p.start(gui,
              {"--preset", "paper-group1", "--run", "--screenshot", shot, "--report", report, "--csv", csv, "--quit"});
      if (!p.waitForFinished(300000)) {
        p.kill();
        p.waitForFinished();
        return Out{-2, {}, "timed out"};
      }
      return Out{p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1,
                 QString::fromUtf8(p.readAllStandardOutput()), QString::fromUtf8(p.readAllStandardError())};
    };
    // A full disk (injected, for the files under full/).
    QDir().mkpath(d.filePath("full"));
    const Out f = runGui(d.filePath("full/s.png"), d.filePath("full/r.pdf"), d.filePath("full/t.csv"),
                         {"STARCAL_TEST_WRITE_LIMIT=1000:/full/"});
    expect(f, 3, {"No space left on device"}, "starcal on a full disk");
    QVERIFY2(QDir(d.filePath("full")).entryList(QDir::Files).isEmpty(),
             qPrintable(QDir(d.filePath("full")).entryList(QDir::Files).join(", ")));
    // Symlinks: the targets are written, the links stay.
    QStringList links;
    for (const char* n : {"s.png", "r.pdf", "t.csv"}) {
      writeFile(d.filePath(QString("target-") + n), "old");
      const QString l = d.filePath(QString("link-") + n);
      QVERIFY(::symlink(d.filePath(QString("target-") + n).toLocal8Bit().constData(), l.toLocal8Bit().constData()) ==
              0);
      links << l;
    }
    const Out l = runGui(links[0], links[1], links[2], {});
    QVERIFY2(l.code == 0 || l.code == 5, qPrintable(l.err.right(600)));
    for (int k = 0; k < 3; ++k) {
      QVERIFY(isLink(links[k]));
      QVERIFY(QFileInfo(QFileInfo(links[k]).symLinkTarget()).size() > 100);
    }
    // A character device: written in place.
    QString dev = "/dev/null";
    if (::geteuid() == 0) {
      dev = d.filePath("null");
      QVERIFY(::mknod(dev.toLocal8Bit().constData(), S_IFCHR | 0666, makedev(1, 3)) == 0);
    }
    const Out c = runGui(dev, dev, dev, {});
    QVERIFY2((c.code == 0 || c.code == 5) && isCharDevice(dev), qPrintable(c.err.right(600)));
  }

  void commandLineOddsAreRefusedEarly() {
    QTemporaryDir d;
    // A stray argument was accepted.
    expect(cli({"run", "--preset", "paper-group1", "extra"}), 2, {"unexpected argument 'extra'"}, "run extra");
    // A bad --target of calibrate was checked only after the whole calibration.
    expect(cli({"calibrate", "--imu", d.filePath("none.txt"), "--stars", d.filePath("none.txt"), "--preset",
                "paper-group1", "--target", "bogus=1"}),
           2, {"--target"}, "calibrate --target bogus");
    // A directory as a log was "has no data".
    expect(cli({"import", "--imu", d.path(), "--stars", d.path(), "--preset", "paper-group1", "--out",
                d.filePath("x.scr")}),
           3, {"is a directory"}, "directory as log");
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
