// SPDX-License-Identifier: GPL-3.0-or-later
// Hostile input, second audit (issue 23): nothing lost, nothing destroyed, nothing poisoned.
// One test (or more) per numbered item of the issue; each failed on the code before its fix (the
// failures are in docs/history.md, "Issue 23, the second audit"). The command-line cases (full
// disk per output option, signals, exit codes) are in tst_hostile_cli.cpp.
#include <QTemporaryDir>
#include <QtTest>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <thread>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "error.h"
#include "hostile_test_util.h"
#include "json_util.h"
#include "judge.h"
#include "link/link_codec.h"
#include "link/link_crc.h"
#include "link/link_decoder.h"
#include "logs/log_reader.h"
#include "output_file.h"
#include "pipeline/engine_feeder.h"
#include "plan.h"
#include "receiver/live_pipeline.h"
#include "receiver/live_session.h"
#include "receiver/recording.h"
#include "scenario.h"
#include "simdevice/sim_device.h"
#include "units.h"
#include "verdict.h"

using namespace starcal;
using namespace starcal::live;
using nlohmann::json;
namespace lk = starcal::link;

namespace {

using testutil::allFinite;
using testutil::inputErrorOf;
using testutil::readAll;
using testutil::writeText;
Scenario shortScenario(double seconds) { return testutil::holdScenario(seconds); }

/// Every frame the simulated device sends for sc, decoded.
std::vector<lk::Frame> deviceFrames(const Scenario& sc, const SimDeviceOptions& o = {}) {
  SimDevice dev(sc, sc.seed, o);
  std::vector<OutFrame> out;
  std::vector<lk::Frame> frames;
  lk::FrameDecoder dec;
  while (dev.next(out)) {
    for (const auto& f : out) {
      dec.feed(f.bytes.data(), f.bytes.size());
      lk::Frame fr;
      while (dec.poll(fr)) frames.push_back(fr);
    }
    out.clear();
  }
  return frames;
}

/// The frames re-encoded (mutate may change each, i = its index) into a LivePipeline built for sc,
/// as a stream of 1 ms chunks of 20 frames; finished. onInnovation feeds stars.
std::unique_ptr<LivePipeline> replayFrames(const Scenario& sc, std::vector<lk::Frame> frames,
                                           const std::function<void(lk::Frame&, std::size_t)>& mutate = {},
                                           StarUpdateStats* stars = nullptr) {
  PipelineOptions po;
  po.historyInterval = 0;
  po.keepInnovations = false;
  if (stars) po.onInnovation = [stars](const InnovationRow& r) { stars->add(r); };
  auto pipe = std::make_unique<LivePipeline>(LivePipeline::header(sc, LivePipeline::optionsFor(sc), "test"), po);
  if (stars) *stars = StarUpdateStats(pipe->scenario().filter.gateChi2);
  std::vector<std::uint8_t> buf;
  std::int64_t rx = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (mutate) mutate(frames[i], i);
    try {
      lk::appendFrame(buf, frames[i].header, frames[i].message);
    } catch (const InputError&) {
      // Not representable on the wire (a count beyond the format): nothing a device could send.
    }
    if (i % 20 == 19 || i + 1 == frames.size()) {
      rx += 1'000'000;
      pipe->apply(RecordKind::Stream, rx, buf.data(), buf.size());
      buf.clear();
    }
  }
  pipe->finish();
  return pipe;
}

/// The verdict of a finished pipeline as `starcal-cli replay` computes it.
Verdict verdictOf(LivePipeline& p, const StarUpdateStats& stars) {
  SessionEnd end = p.end();
  end.stars = stars;
  return judgeSession(std::move(end)).verdict;
}

const VerdictReason* reason(const Verdict& v, const std::string& code) {
  for (const auto& r : v.reasons)
    if (r.code == code) return &r;
  return nullptr;
}

std::uint64_t peakRssKb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<std::uint64_t>(u.ru_maxrss);
}

/// Bytes this process has read through read(2) so far (Linux /proc/self/io "rchar"); 0 if unknown.
std::uint64_t bytesRead() {
  std::ifstream in("/proc/self/io");
  std::string k;
  std::uint64_t v = 0;
  while (in >> k >> v)
    if (k == "rchar:") return v;
  return 0;
}

/// Reads a FIFO to its end on a thread; joined when destroyed, even if nobody wrote (the writer
/// then failed): the FIFO is then opened for writing once the reader waits in its open (a
/// non-blocking open for writing succeeds only then), which lets it return and read the end.
struct FifoReader {
  std::string path, got;
  std::atomic<bool> done{false};
  std::thread t;
  explicit FifoReader(std::string p)
      : path(std::move(p)), t([this] {
          got = readAll(path);
          done = true;
        }) {}
  ~FifoReader() { finish(); }
  const std::string& finish() {
    for (int k = 0; k < 500 && !done; ++k) {
      const int fd = ::open(path.c_str(), O_WRONLY | O_NONBLOCK);
      if (fd >= 0) {
        ::close(fd);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    if (t.joinable()) t.join();
    return got;
  }
};

/// A 20 s IMU log (increments, 100 Hz) of a static IMU; lines replaced by edit(line index, text).
std::string imuLog(int samples = 2000, const std::function<std::string(int, std::string)>& edit = {}) {
  std::string s = "t[s] dtheta_x[rad] dtheta_y[rad] dtheta_z[rad] dv_x[m/s] dv_y[m/s] dv_z[m/s]\n";
  char buf[200];
  for (int k = 1; k <= samples; ++k) {
    std::snprintf(buf, sizeof buf, "%.2f 1e-7 2e-7 7e-7 1e-5 2e-5 0.0980665\n", 1000.0 + k * 0.01);
    s += edit ? edit(k, buf) : std::string(buf);
  }
  return s;
}
std::string starLog(int frames = 20, double t0 = 1000.0) {
  std::string s = "t[s] code id u_x u_y u_z sigma[arcsec]\n";
  char buf[200];
  for (int k = 1; k <= frames; ++k) {
    std::snprintf(buf, sizeof buf, "%.2f 0 0 0 0 1 3\n", t0 + k);
    s += buf;
  }
  return s;
}

}  // namespace

class TestHostile2 : public QObject {
  Q_OBJECT

  int tried_ = 0, handled_ = 0;
  void refused(const char* cls, const std::function<void()>& f, const QStringList& expect) {
    ++tried_;
    const QString m = inputErrorOf(f);
    bool ok = !m.isEmpty();
    for (const QString& w : expect) ok = ok && m.contains(w);
    if (ok) ++handled_;
    QVERIFY2(ok,
             qPrintable(QString("%1: expected an InputError naming %2, got \"%3\"").arg(cls, expect.join(", "), m)));
  }

 private slots:
  void cleanupTestCase() {
    io::failWritesAfter(-1);
    qInfo("bad inputs tried %d, handled well %d", tried_, handled_);
  }

  // --- 1. A full disk: every write checked ------------------------------------------------------
  void recordingWriterChecksEveryWriteAndSaysWhatWasKept() {
    QTemporaryDir d;
    const std::string path = d.filePath("full.rec").toStdString();
    const json header = {{"schema_version", 1}};
    const std::uint64_t headerBytes = 16 + header.dump().size() + 4;
    io::failWritesAfter(static_cast<std::int64_t>(headerBytes + 5000));  // a disk with 5000 bytes left
    RecordingWriter w(path, header);
    int appended = 0;
    for (int i = 0; i < 200 && !w.failed(); ++i, ++appended) {
      std::vector<std::uint8_t> b(100, static_cast<std::uint8_t>(i));
      w.append(RecordKind::Stream, 1000 * (i + 1), b.data(), b.size());
      w.flush();
    }
    io::failWritesAfter(-1);
    QVERIFY(w.failed());
    QVERIFY(!w.close());
    const QString e = QString::fromStdString(w.error());
    QVERIFY2(e.contains("full.rec") && e.contains("No space left on device"), qPrintable(e));
    // 5000 bytes of 120-byte records: 41 whole ones on disk, the 42nd cut.
    QCOMPARE(w.keptBytes(), headerBytes + 5000);
    QCOMPARE(w.keptRecords(), std::uint64_t(5000 / 120));
    QCOMPARE(static_cast<std::uint64_t>(std::filesystem::file_size(path)), headerBytes + 5000);
    QVERIFY(appended < 200);
    RecordingReader rd(path);
    Record r;
    std::uint64_t n = 0;
    while (rd.next(r)) ++n;
    QCOMPARE(n, w.keptRecords());
    QVERIFY(rd.truncated() && !rd.closed());
  }

  void pipelineStopsWhereItsRecordingFailsUnlessToldToGoOn() {
    const Scenario sc = shortScenario(30.0);
    const std::vector<lk::Frame> frames = deviceFrames(sc);
    for (const bool goOn : {false, true}) {
      QTemporaryDir d;
      PipelineOptions po;
      po.continueWithoutRecording = goOn;
      LivePipeline p(LivePipeline::header(sc, LivePipeline::optionsFor(sc), "test"), po);
      io::failWritesAfter(50'000);  // about a third of the session's bytes
      p.record(d.filePath("r.rec").toStdString());
      std::vector<std::uint8_t> buf;
      std::int64_t rx = 0;
      for (const lk::Frame& f : frames) {
        buf.clear();
        lk::appendFrame(buf, f.header, f.message);
        p.apply(RecordKind::Datagram, rx += 100'000, buf.data(), buf.size());
      }
      p.finish();
      io::failWritesAfter(-1);
      QVERIFY(p.recording()->failed());
      QVERIFY2(QString::fromStdString(p.recordingError()).contains("No space left"),
               qPrintable(QString::fromStdString(p.recordingError())));
      QCOMPARE(p.recordingStopped(), !goOn);
      const double t = p.session().imuTime();
      if (goOn)
        QVERIFY2(t > 29.0, qPrintable(QString::number(t)));  // calibrated to the end without the recording
      else
        QVERIFY2(t < 15.0, qPrintable(QString::number(t)));  // stopped where the disk filled up
    }
  }

  void devFullFailsLoudlyAndStaysADevice() {
    if (!QFileInfo::exists("/dev/full")) QSKIP("no /dev/full");
    refused("--json /dev/full", [] { jsonu::writeFileAtomic("/dev/full", "{}\n"); }, {"/dev/full", "No space left"});
    struct stat st {};
    QVERIFY(::stat("/dev/full", &st) == 0 && S_ISCHR(st.st_mode));
    RecordingWriter w("/dev/full", json{{"schema_version", 1}});
    QVERIFY(w.failed());  // the header's flush
    QVERIFY(w.error().find("No space left") != std::string::npos);
  }

  // --- 2. Outputs never replace devices, FIFOs or symlinks ----------------------------------------
  void atomicWriterFollowsSymlinksAndWritesDevicesInPlace() {
    QTemporaryDir d;
    const std::string target = writeText(d, "target.json", "old\n");
    const std::string link = d.filePath("link.json").toStdString();
    QVERIFY(::symlink("target.json", link.c_str()) == 0);
    jsonu::writeFileAtomic(link, "new\n");
    struct stat st {};
    QVERIFY(::lstat(link.c_str(), &st) == 0 && S_ISLNK(st.st_mode));  // still the link
    QCOMPARE(readAll(target), std::string("new\n"));                  // its target replaced
    // A dangling symlink: its target is created.
    const std::string dang = d.filePath("dangling.json").toStdString();
    QVERIFY(::symlink("made.json", dang.c_str()) == 0);
    jsonu::writeFileAtomic(dang, "made\n");
    QVERIFY(::lstat(dang.c_str(), &st) == 0 && S_ISLNK(st.st_mode));
    QCOMPARE(readAll(d.filePath("made.json").toStdString()), std::string("made\n"));
    // A FIFO is written in place (a reader on the other end), never replaced by a file.
    const std::string fifo = d.filePath("pipe").toStdString();
    QVERIFY(::mkfifo(fifo.c_str(), 0600) == 0);
    {
      FifoReader reader(fifo);
      jsonu::writeFileAtomic(fifo, "through the pipe\n");
      QCOMPARE(reader.finish(), std::string("through the pipe\n"));
    }
    QVERIFY(::lstat(fifo.c_str(), &st) == 0 && S_ISFIFO(st.st_mode));
    // A character device (a private /dev/null when root may make one, else /dev/null itself).
    std::string dev = "/dev/null";
    if (::geteuid() == 0) {
      dev = d.filePath("null").toStdString();
      QVERIFY(::mknod(dev.c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0);
    }
    jsonu::writeFileAtomic(dev, "{}\n");
    QVERIFY(::lstat(dev.c_str(), &st) == 0 && S_ISCHR(st.st_mode));
    QVERIFY(!QFileInfo::exists(QString::fromStdString(dev) + ".tmp~"));
    // A directory or a socket is refused naming it.
    ++tried_;
    refused("directory", [&] { jsonu::writeFileAtomic(d.path().toStdString(), "x"); }, {"is a directory"});
    --tried_;
  }

  void recordingFollowsSymlinksAndNeverOverwrites() {
    QTemporaryDir d;
    const std::string link = d.filePath("rec-link").toStdString();
    QVERIFY(::symlink("rec-target.scr", link.c_str()) == 0);
    { RecordingWriter w(link, json{{"schema_version", 1}}); }
    struct stat st {};
    QVERIFY(::lstat(link.c_str(), &st) == 0 && S_ISLNK(st.st_mode));
    QVERIFY(QFileInfo(d.filePath("rec-target.scr")).size() > 16);
    refused("recording over a file", [&] { RecordingWriter w(link, json::object()); }, {"exists already"});
    const std::string fifo = d.filePath("rec-pipe").toStdString();
    QVERIFY(::mkfifo(fifo.c_str(), 0600) == 0);
    {
      FifoReader reader(fifo);
      try {
        RecordingWriter w(fifo, json{{"schema_version", 1}});
      } catch (const InputError& e) {
        QFAIL(e.what());
      }
      const std::string got = reader.finish();
      QVERIFY(got.size() > 16 && got.compare(0, 8, "STARCALR") == 0);
    }
    QVERIFY(::lstat(fifo.c_str(), &st) == 0 && S_ISFIFO(st.st_mode));
  }

  // --- 3. One STAR_ATTITUDE frame must not poison the estimates -----------------------------------
  void extremeAttitudeCovarianceIsRejectedAndCounted() {
    // One frame of 952 with a covariance of diag 1e308 made 9 of 15 estimates null and the next
    // 475 attitude updates rejected.
    Scenario sc = shortScenario(0);
    sc.star.starsPerFrame = 3;  // an attitude needs two stars or more
    SimDeviceOptions o;
    o.starOutput = StarOutput::Attitude;
    const std::vector<lk::Frame> frames = deviceFrames(sc, o);
    for (const double v : {1e308, 1e-300}) {
      int seen = 0;
      auto pipe = replayFrames(sc, frames, [&](lk::Frame& f, std::size_t) {
        if (auto* a = std::get_if<lk::StarAttitude>(&f.message); a && ++seen == 400) a->cov = {v, 0, 0, v, 0, v};
      });
      const RunResult r = pipe->feeder().result();
      QVERIFY2(allFinite(r.finalEst) && allFinite(r.finalSigma), qPrintable(QString::number(v)));
      const json j = pipe->session().linkJson();
      QVERIFY2(j["session"]["attitude_cov_out_of_range"] == 1, j["session"].dump().c_str());
      QVERIFY2(r.counters.attitudesRejected < 5, qPrintable(QString::number(r.counters.attitudesRejected)));
    }
  }

  void extremeStarSigmaIsRejectedAndCounted() {
    const Scenario sc = shortScenario(120.0);
    int n = 0;
    auto pipe = replayFrames(sc, deviceFrames(sc), [&](lk::Frame& f, std::size_t) {
      if (auto* l = std::get_if<lk::StarList>(&f.message); l && !l->stars.empty() && ++n % 10 == 0)
        l->stars[0].sigma_rad = n % 20 == 0 ? 1e-30f : 3e38f;
    });
    const json j = pipe->session().linkJson();
    QVERIFY2(j["session"].value("star_sigma_out_of_range", 0) >= 10, j["session"].dump().c_str());
    QVERIFY(allFinite(pipe->feeder().result().finalEst));
  }

  void extremeValuesInEveryNumericFieldOfEveryFrameType() {
    // Every numeric field of every frame type set to extreme but finite values (in several frames
    // of a short session, star vectors and attitude output): the session never throws, the
    // estimate and its sigma stay finite, the link summary is valid JSON.
    Scenario sc = shortScenario(20.0);
    sc.star.starsPerFrame = 3;  // attitude output needs two stars or more
    SimDeviceOptions att;
    att.starOutput = StarOutput::Attitude;
    const std::vector<lk::Frame> vec = deviceFrames(sc), atf = deviceFrames(sc, att);
    QVERIFY(std::count_if(atf.begin(), atf.end(),
                          [](const lk::Frame& f) { return std::holds_alternative<lk::StarAttitude>(f.message); }) > 15);
    const double D = std::numeric_limits<double>::max(), dn = std::numeric_limits<double>::denorm_min();
    const std::vector<double> dbl = {D, -D, 1e-308, dn, -0.0, 1e154};
    const float F = std::numeric_limits<float>::max();
    const std::vector<double> flt = {F, -F, std::numeric_limits<float>::min(), std::numeric_limits<float>::denorm_min(),
                                     -0.0};
    const std::vector<double> i64 = {9.2e18, -9.2e18, 0};
    const std::vector<double> uns = {0, 4294967295.0};
    using Set = std::function<void(lk::Frame&, double)>;
    struct Field {
      std::string name;
      const std::vector<double>* values;
      Set set;
      bool attitude = false;  // only in the attitude-output session
    };
    auto imu = [](const std::function<void(lk::ImuSample&, double)>& f) -> Set {
      return [f](lk::Frame& fr, double v) {
        if (auto* b = std::get_if<lk::ImuBatch>(&fr.message))
          for (auto& s : b->samples) f(s, v);
      };
    };
    auto star = [](const std::function<void(lk::StarObs&, double)>& f) -> Set {
      return [f](lk::Frame& fr, double v) {
        if (auto* l = std::get_if<lk::StarList>(&fr.message))
          for (auto& s : l->stars) f(s, v);
      };
    };
    auto u32 = [](double v) { return static_cast<std::uint32_t>(v); };
    auto i64v = [](double v) { return static_cast<std::int64_t>(v); };
    std::vector<Field> fields = {
        {"header.tov_ns", &i64, [&](lk::Frame& f, double v) { f.header.tov_ns = i64v(v); }},
        {"imu.sample_period_ns", &uns,
         [&](lk::Frame& f, double v) {
           if (auto* b = std::get_if<lk::ImuBatch>(&f.message)) b->sample_period_ns = u32(v);
         }},
        {"imu.tov_ns", &i64, imu([&](lk::ImuSample& s, double v) { s.tov_ns = i64v(v); })},
        {"imu.dtheta.x", &dbl, imu([](lk::ImuSample& s, double v) { s.dtheta_m.x() = v; })},
        {"imu.dvel.z", &dbl, imu([](lk::ImuSample& s, double v) { s.dvel_m.z() = v; })},
        {"imu.status", &uns, imu([&](lk::ImuSample& s, double v) { s.status = u32(v); })},
        {"stars.frame_counter", &uns,
         [&](lk::Frame& f, double v) {
           if (auto* l = std::get_if<lk::StarList>(&f.message)) l->frame_counter = u32(v);
         }},
        {"stars.exposure_mid_ns", &i64,
         [&](lk::Frame& f, double v) {
           if (auto* l = std::get_if<lk::StarList>(&f.message)) l->exposure_mid_ns = i64v(v);
         }},
        {"stars.exposure_ns", &uns,
         [&](lk::Frame& f, double v) {
           if (auto* l = std::get_if<lk::StarList>(&f.message)) l->exposure_ns = u32(v);
         }},
        {"star.catalogue_id", &uns, star([&](lk::StarObs& s, double v) { s.catalogue_id = u32(v); })},
        {"star.u_s.x", &dbl, star([](lk::StarObs& s, double v) { s.u_s.x() = v; })},
        {"star.u_s.z", &dbl, star([](lk::StarObs& s, double v) { s.u_s.z() = v; })},
        {"star.magnitude", &flt, star([](lk::StarObs& s, double v) { s.magnitude = static_cast<float>(v); })},
        {"star.sigma_rad", &flt, star([](lk::StarObs& s, double v) { s.sigma_rad = static_cast<float>(v); })},
        {"time_sync.device_ns", &i64,
         [&](lk::Frame& f, double v) {
           if (auto* t = std::get_if<lk::TimeSync>(&f.message)) t->device_ns = i64v(v);
         }},
        {"time_sync.tai_ns", &i64,
         [&](lk::Frame& f, double v) {
           if (auto* t = std::get_if<lk::TimeSync>(&f.message)) t->tai_ns = i64v(v);
         }},
        {"time_sync.accuracy_ns", &uns,
         [&](lk::Frame& f, double v) {
           if (auto* t = std::get_if<lk::TimeSync>(&f.message)) t->accuracy_ns = u32(v);
         }},
        {"time_sync.pps_counter", &uns,
         [&](lk::Frame& f, double v) {
           if (auto* t = std::get_if<lk::TimeSync>(&f.message)) t->pps_counter = u32(v);
         }},
        {"status.health", &uns,
         [&](lk::Frame& f, double v) {
           if (auto* s = std::get_if<lk::DeviceStatus>(&f.message)) s->health = u32(v);
         }},
        {"status.temperature", &flt,
         [&](lk::Frame& f, double v) {
           if (auto* s = std::get_if<lk::DeviceStatus>(&f.message)) s->temperature_degC = static_cast<float>(v);
         }},
        {"info.serial", &uns,
         [&](lk::Frame& f, double v) {
           if (auto* s = std::get_if<lk::DeviceInfo>(&f.message)) s->serial_number = u32(v);
         }},
        {"truth.q.w", &dbl,
         [](lk::Frame& f, double v) {
           if (auto* t = std::get_if<lk::SimTruth>(&f.message)) t->q_n_m.w() = v;
         }},
        {"truth.gyro_bias.x", &dbl,
         [](lk::Frame& f, double v) {
           if (auto* t = std::get_if<lk::SimTruth>(&f.message)) t->gyro_bias_m.x() = v;
         }},
        {"truth.accel_bias.z", &dbl,
         [](lk::Frame& f, double v) {
           if (auto* t = std::get_if<lk::SimTruth>(&f.message)) t->accel_bias_m.z() = v;
         }},
        {"truth.install.y", &dbl,
         [](lk::Frame& f, double v) {
           if (auto* t = std::get_if<lk::SimTruth>(&f.message)) t->install_alpha.y() = v;
         }},
        {"define.id", &uns,
         [&](lk::Frame& f, double v) {
           if (auto* s = std::get_if<lk::StarDefine>(&f.message))
             for (auto& x : s->stars) x.id = u32(v);
         }},
        {"define.r_i.y", &dbl,
         [](lk::Frame& f, double v) {
           if (auto* s = std::get_if<lk::StarDefine>(&f.message))
             for (auto& x : s->stars) x.r_i.y() = v;
         }},
    };
    for (int k = 0; k < 4; ++k)
      fields.push_back({std::string("attitude.q.") + "wxyz"[k], &dbl,
                        [k](lk::Frame& f, double v) {
                          if (auto* a = std::get_if<lk::StarAttitude>(&f.message)) a->q_c_s.coeffs()[(k + 3) % 4] = v;
                        },
                        true});
    for (int k = 0; k < 6; ++k)
      fields.push_back({"attitude.cov[" + std::to_string(k) + "]", &dbl,
                        [k](lk::Frame& f, double v) {
                          if (auto* a = std::get_if<lk::StarAttitude>(&f.message))
                            a->cov[static_cast<std::size_t>(k)] = v;
                        },
                        true});
    fields.push_back({"attitude.exposure_mid_ns", &i64,
                      [&](lk::Frame& f, double v) {
                        if (auto* a = std::get_if<lk::StarAttitude>(&f.message)) a->exposure_mid_ns = i64v(v);
                      },
                      true});
    fields.push_back({"attitude.frame", &uns,
                      [&](lk::Frame& f, double v) {
                        if (auto* a = std::get_if<lk::StarAttitude>(&f.message))
                          a->frame = static_cast<std::uint8_t>(u32(v) & 0xff);
                      },
                      true});
    fields.push_back({"attitude.stars_used", &uns,
                      [&](lk::Frame& f, double v) {
                        if (auto* a = std::get_if<lk::StarAttitude>(&f.message))
                          a->stars_used = static_cast<std::uint16_t>(u32(v) & 0xffff);
                      },
                      true});
    int cases = 0;
    for (const Field& fd : fields) {
      for (const double v : *fd.values) {
        ++cases;
        std::map<int, int> perType;
        auto pipe = replayFrames(sc, fd.attitude ? atf : vec, [&](lk::Frame& f, std::size_t) {
          if (++perType[f.header.type] % 5 == 2) fd.set(f, v);  // every fifth frame of each type
        });
        const RunResult r = pipe->feeder().result();
        QVERIFY2(allFinite(r.finalEst) && allFinite(r.finalSigma),
                 qPrintable(QString("%1 = %2").arg(QString::fromStdString(fd.name)).arg(v)));
        QVERIFY(!pipe->session().linkJson().dump().empty());
      }
    }
    qInfo("extreme values: %d cases over %zu fields, every estimate finite", cases, fields.size());
  }

  // --- 4. Wrong data must not end in PASS -------------------------------------------------------
  void accelerometerScaleErrorFailsOnTheZeroVelocityNis() {
    // 300 ppm of accelerometer scale error gave nabla_z 307 ug against a truth of 30 (810 sigma)
    // with PASS: the verdict judged the star residuals only.
    const Scenario sc = shortScenario(0);
    const std::vector<lk::Frame> frames = deviceFrames(sc);
    StarUpdateStats stars;
    auto good = replayFrames(sc, frames, {}, &stars);
    const Verdict vg = verdictOf(*good, stars);
    QVERIFY2(!reason(vg, "velocity_nis_too_large"), verdictLine(vg).c_str());
    QVERIFY2(vg.status != Verdict::Status::Fail, verdictLine(vg).c_str());
    auto bad = replayFrames(
        sc, frames,
        [](lk::Frame& f, std::size_t) {
          if (auto* b = std::get_if<lk::ImuBatch>(&f.message))
            for (auto& s : b->samples) s.dvel_m.z() *= 1.0 + 300e-6;  // the z accelerometer's scale
        },
        &stars);
    const Verdict vb = verdictOf(*bad, stars);
    const RunResult rb = bad->feeder().result();
    qInfo("300 ppm on z: nabla_z %.1f ug against a truth of %.1f ug, sigma %.2f ug; %s",
          rb.finalEst[kNabla + 2] / units::kMicroG, rb.finalTruth[kNabla + 2] / units::kMicroG,
          rb.finalSigma[kNabla + 2] / units::kMicroG, verdictLine(vb).c_str());
    for (const auto& x : vb.reasons) qInfo("  %s: %s", x.code.c_str(), x.message.c_str());
    QCOMPARE(vb.status, Verdict::Status::Fail);
    QVERIFY2(reason(vb, "velocity_nis_too_large"), verdictLine(vb).c_str());
    // The sensitivity, measured (docs/results.md): the largest window's NIS per dof by scale error on z.
    for (const double ppm : {30.0, 100.0, 200.0}) {
      StarUpdateStats st;
      auto p = replayFrames(
          sc, frames,
          [ppm](lk::Frame& f, std::size_t) {
            if (auto* b = std::get_if<lk::ImuBatch>(&f.message))
              for (auto& s : b->samples) s.dvel_m.z() *= 1.0 + ppm * 1e-6;
          },
          &st);
      const RunResult rp = p->feeder().result();
      qInfo("%.0f ppm on z: largest window NIS %.3f per dof, run %.3f; nabla_z %.1f ug (truth %.1f); %s", ppm,
            rp.counters.velocityNisWindowMax / (3.0 * kVelocityNisWindow),
            rp.counters.velocityNisSum / (3.0 * rp.counters.velocityUpdates), rp.finalEst[kNabla + 2] / units::kMicroG,
            rp.finalTruth[kNabla + 2] / units::kMicroG, verdictStatusName(verdictOf(*p, st).status));
    }
    qInfo("good: %s", reason(vg, "velocity_nis_small")        ? reason(vg, "velocity_nis_small")->message.c_str()
                      : reason(vg, "velocity_nis_consistent") ? reason(vg, "velocity_nis_consistent")->message.c_str()
                                                              : "-");
    qInfo("300 ppm: %s", reason(vb, "velocity_nis_too_large")->message.c_str());
  }

  void faultFlaggedImuSamplesWarnThenFail() {
    const Scenario sc = shortScenario(120.0);
    const std::vector<lk::Frame> frames = deviceFrames(sc);
    for (const int every : {2000, 1}) {  // 6 of 12 000 samples (0.05 %), then all
      StarUpdateStats stars;
      int n = 0;
      auto pipe = replayFrames(
          sc, frames,
          [&](lk::Frame& f, std::size_t) {
            if (auto* b = std::get_if<lk::ImuBatch>(&f.message))
              for (auto& s : b->samples)
                if (++n % every == 0) s.status = n % 2 ? lk::imu_status::kGyroFault : lk::imu_status::kAccelFault;
          },
          &stars);
      const Verdict v = verdictOf(*pipe, stars);
      const VerdictReason* x = reason(v, "imu_samples_faulty");
      QVERIFY2(x, verdictLine(v).c_str());
      QCOMPARE(x->severity, every == 1 ? VerdictReason::Severity::Fail : VerdictReason::Severity::Warning);
      if (every == 1) QCOMPARE(v.status, Verdict::Status::Fail);
    }
  }

  // --- 5. Log times: no signed overflow -----------------------------------------------------------
  void logTimesBeyondTheRangeAreNamedNotWrapped() {
    QTemporaryDir d;
    const Scenario sc = shortScenario(20.0);
    auto importLogsOf = [&](const std::string& imu, const std::string& stars, const std::string& sync = {},
                            std::int64_t offsetNs = 0) {
      ImportOptions o;
      o.imuFile = writeText(d, "imu.txt", imu);
      o.starFile = writeText(d, "stars.txt", stars);
      if (!sync.empty()) o.syncFile = writeText(d, "sync.txt", sync);
      o.starOffsetNs = offsetNs;
      (void)importLogs(o, sc);
    };
    // A 30-digit time (the i128 product overflowed).
    refused("30-digit time",
            [&] {
              importLogsOf(imuLog(2000,
                                  [](int k, std::string l) {
                                    return k == 7 ? "123456789012345678901234567890" + l.substr(7) : l;
                                  }),
                           starLog());
            },
            {"imu.txt:8:", "beyond"});
    // Samples spanning more than the int64 range (their difference overflowed).
    refused("samples spanning 2^64 ns",
            [&] {
              importLogsOf(imuLog(2000, [](int k, std::string l) { return k == 1 ? "-9000000000" + l.substr(7) : l; }),
                           starLog());
            },
            {"imu.txt:2:", "beyond"});
    // gps[s] near 2^63 (plus the GPS-TAI offset overflowed).
    refused("gps near 2^63",
            [&] { importLogsOf(imuLog(), starLog(), "device[s] gps[s]\n1001 9223372036\n1002 9223372037\n"); },
            {"sync.txt:2:", "beyond"});
    // A star time plus --star-offset-ms beyond the range.
    refused("star time + offset",
            [&] {
              importLogsOf(imuLog(), "t[s] code id u_x u_y u_z sigma[arcsec]\n3999999999 0 0 0 0 1 3\n", {},
                           1'000'000'000'000'000LL);
            },
            {"stars.txt:2", "--star-offset-ms"});
    // Extreme clock pairs of a star clock of its own: ordering keys saturate, no overflow.
    const QString m = inputErrorOf([&] {
      importLogsOf(imuLog(), starLog(20, -3'999'999'000.0),
                   "device[s] tai[s] clock\n-3999999999 3999999999 stars\n1001 3999999990 imu\n1002 3999999991 imu\n");
    });
    ++tried_;
    ++handled_;  // imports or refuses: either is fine, an overflow is not (the sanitizer build aborts on one)
    Q_UNUSED(m);
    // Lax numbers: "999e" and "1001.01e0junk" were accepted as times.
    refused("999e",
            [&] {
              importLogsOf(imuLog(2000, [](int k, std::string l) { return k == 3 ? "999e" + l.substr(7) : l; }),
                           starLog());
            },
            {"imu.txt:4:", "999e"});
    refused("1e0junk",
            [&] {
              importLogsOf(
                  imuLog(2000, [](int k, std::string l) { return k == 3 ? "1001.01e0junk" + l.substr(7) : l; }),
                  starLog());
            },
            {"imu.txt:4:", "junk"});
    // An accelerometer of 1e308 g became inf after the unit scaling and was imported.
    refused("1e308 g",
            [&] {
              importLogsOf(
                  "t[s] gyro_x[rad/s] gyro_y[rad/s] gyro_z[rad/s] accel_x[g] accel_y[g] accel_z[g]\n1000.01 0 0 0 "
                  "0 0 1\n1000.02 0 0 0 0 0 1e308\n1000.03 0 0 0 0 0 1\n",
                  starLog());
            },
            {"imu.txt:3:", "1e308"});
  }

  // --- 6. The recording header is protected -------------------------------------------------------
  void recordingHeaderIsProtectedAndChecked() {
    QTemporaryDir d;
    const Scenario sc = shortScenario(10.0);
    const std::string path = d.filePath("h.rec").toStdString();
    {
      RecordingWriter w(path, LivePipeline::header(sc, LivePipeline::optionsFor(sc), "test"));
      std::vector<std::uint8_t> b(50, 1);
      w.append(RecordKind::Stream, 1000, b.data(), b.size());
    }
    const std::string bytes = readAll(path);
    // One digit of the header changed (the epoch, a noise value): refused, not replayed with
    // another scenario (8 of 25 such flips gave exit 0, PASS and another result).
    const std::size_t at = bytes.find("zero_velocity");
    QVERIFY(at != std::string::npos);
    std::string flipped = bytes;
    const std::size_t digit = flipped.find_first_of("0123456789", at);
    flipped[digit] = flipped[digit] == '9' ? '8' : static_cast<char>(flipped[digit] + 1);
    const std::string bad = writeText(d, "flip.rec", flipped);
    refused("header digit", [&] { RecordingReader r(bad); }, {"flip.rec", "header", "CRC"});
    // An unknown header key, a wrong format string.
    json h = LivePipeline::header(sc, LivePipeline::optionsFor(sc), "test");
    h["secret_override"] = 1;
    refused("unknown header key", [&] { LivePipeline p(h); }, {"recording header.secret_override"});
    h.erase("secret_override");
    h["format"] = "something-else";
    refused("wrong format", [&] { LivePipeline p(h); }, {"recording header.format"});
    // The previous version (no header CRC) still replays, with a note.
    RecordingReader v1(STARCAL_SOURCE_DIR "/tests/fuzz/corpus/recording/short-hold.rec");
    QCOMPARE(v1.formatVersion(), std::uint32_t(1));
    QVERIFY(!v1.notes().empty() && v1.notes()[0].find("version 1") != std::string::npos);
    LivePipeline p(v1.header());
    Record r;
    std::uint64_t n = 0;
    while (v1.next(r)) {
      p.apply(r);
      ++n;
    }
    p.finish();
    QVERIFY2(n > 20 && p.session().imuTime() > 3.0,
             qPrintable(QString("%1 records, %2 s").arg(n).arg(p.session().imuTime())));
  }

  void recordingSaysWhetherItWasClosed() {
    QTemporaryDir d;
    const std::string path = d.filePath("c.rec").toStdString();
    {
      RecordingWriter w(path, json{{"schema_version", 1}});
      std::vector<std::uint8_t> b(30, 2);
      for (int i = 0; i < 5; ++i) w.append(RecordKind::Stream, 1'000'000'000LL * (i + 1), b.data(), b.size());
    }
    {
      RecordingReader rd(path);
      Record r;
      int n = 0;
      while (rd.next(r)) ++n;
      QCOMPARE(n, 5);
      QVERIFY(rd.closed() && !rd.truncated());
      QCOMPARE(rd.lastRxNs() - rd.firstRxNs(), std::int64_t(4'000'000'000));
    }
    // Killed (no end record, the last record whole): replays, and says it is not closed.
    const std::string bytes = readAll(path);
    const std::string killed = writeText(d, "killed.rec", bytes.substr(0, bytes.size() - 20));
    RecordingReader rd(killed);
    Record r;
    int n = 0;
    while (rd.next(r)) ++n;
    QCOMPARE(n, 5);
    QVERIFY(!rd.closed() && !rd.truncated() && rd.corruptions().empty());
  }

  // --- 7. The corruption scanner is linear --------------------------------------------------------
  void corruptionScanReadsEachByteABoundedNumberOfTimes() {
    // A body of many good-looking heads with long lengths: the scanner read each one's L bytes
    // (a 32 MB body took over 180 s). Now one pass: bytes read stay a small multiple of the file.
    if (bytesRead() == 0) QSKIP("no /proc/self/io");
    QTemporaryDir d;
    const std::string path = d.filePath("crafted.rec").toStdString();
    { RecordingWriter w(path, json{{"schema_version", 1}}); }
    std::string body;
    const std::size_t size = 2 << 20;
    body.reserve(size);
    while (body.size() < size) {
      const std::uint32_t len = 1u << 20;  // 1 MiB records that never check out
      const char head[8] = {1,
                            0,
                            0,
                            0,
                            static_cast<char>(len & 0xff),
                            static_cast<char>((len >> 8) & 0xff),
                            static_cast<char>((len >> 16) & 0xff),
                            0};
      body.append(head, 8);
      body.append(56, '\x55');
    }
    std::string file = readAll(path);
    // The body follows the header (16 bytes, the JSON, its CRC from version 2), not the end record.
    auto le32 = [&](std::size_t at) {
      std::uint32_t v = 0;
      for (int i = 0; i < 4; ++i) v |= std::uint32_t(static_cast<std::uint8_t>(file[at + i])) << (8 * i);
      return v;
    };
    file.resize(16 + le32(12) + (le32(8) >= 2 ? 4 : 0));
    file += body;
    writeText(d, "crafted.rec", file);
    const std::uint64_t before = bytesRead();
    RecordingReader rd(path);
    Record r;
    while (rd.next(r)) {
    }
    const std::uint64_t read = bytesRead() - before;
    QCOMPARE(rd.corruptions().size(), std::size_t(1));
    QVERIFY2(read < 4 * file.size(), qPrintable(QString("%1 bytes read for a file of %2").arg(read).arg(file.size())));
  }

  // --- 8. Memory on big or endless logs -----------------------------------------------------------
  void hugeLineIsRefusedNamingTheLineWithoutHoldingIt() {
    // A 2 GB sparse file took 2 min 16 s and 16.8 GB before "has no data"; this one is 256 MB.
    QTemporaryDir d;
    const std::string big = d.filePath("sparse.txt").toStdString();
    {
      const int fd = ::open(big.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      QVERIFY(fd >= 0 && ::ftruncate(fd, 256ll << 20) == 0);
      ::close(fd);
    }
    const std::uint64_t rss0 = peakRssKb();
    ImportOptions o;
    o.imuFile = big;
    o.starFile = writeText(d, "stars.txt", starLog());
    refused("sparse IMU log", [&] { (void)importLogs(o, shortScenario(20.0)); }, {"sparse.txt:1:", "longer than"});
    const std::uint64_t grew = peakRssKb() - rss0;
    QVERIFY2(grew < 64 * 1024, qPrintable(QString("peak RSS grew by %1 kB").arg(grew)));
  }

  void endlessRandomStarLogIsRefusedNamingTheLine() {
    // /dev/urandom as the star log ended in "internal error: std::bad_alloc".
    if (!QFileInfo::exists("/dev/urandom")) QSKIP("no /dev/urandom");
    QTemporaryDir d;
    ImportOptions o;
    o.imuFile = writeText(d, "imu.txt", imuLog());
    o.starFile = "/dev/urandom";
    const QString m = inputErrorOf([&] { (void)importLogs(o, shortScenario(20.0)); });
    ++tried_;
    const bool ok = m.contains("/dev/urandom:");
    handled_ += ok;
    QVERIFY2(ok, qPrintable(m));
  }

  void logLimitsAndOddFilesAreNamed() {
    QTemporaryDir d;
    ImportOptions o;
    o.imuFile = writeText(d, "imu.txt", imuLog());
    // A directory as a log was "has no data".
    o.starFile = d.path().toStdString();
    refused("directory as log", [&] { (void)importLogs(o, shortScenario(20.0)); }, {"is a directory"});
    // More than 1724 stars in one frame: named with the file and line.
    std::string many = "t[s] code id u_x u_y u_z sigma[arcsec]\n";
    for (int k = 0; k < 1800; ++k) many += "1001.00 0 0 0 0 1 3\n";
    o.starFile = writeText(d, "many.txt", many);
    refused("1725 stars", [&] { (void)importLogs(o, shortScenario(20.0)); }, {"many.txt:1726:", "1724"});
    // A UTF-8 BOM is accepted (editors write one).
    o.starFile = writeText(d, "bom.txt", "\xEF\xBB\xBF" + starLog());
    ImportedSession s;
    const QString bom = inputErrorOf([&] { s = importLogs(o, shortScenario(20.0)); });
    QVERIFY2(bom.isEmpty(), qPrintable(bom));
    QCOMPARE(s.summary.starFrames, std::uint64_t(20));
  }

  // --- 9. The plan size is bounded ----------------------------------------------------------------
  void planSizeIsBounded() {
    // A plan of 1.5 M segments (50 MB) took 477 s and 2.6 GB.
    json segs = json::array();
    for (std::size_t k = 0; k <= Plan::kMaxSegments; ++k) segs.push_back({{"type", "hold"}, {"duration_s", 0.01}});
    const json j = {{"segments", segs}};
    refused("too many segments", [&] { (void)Plan::fromJson(j, "plan"); },
            {"plan.segments", QString::number(Plan::kMaxSegments)});
  }
};

QTEST_GUILESS_MAIN(TestHostile2)
#include "tst_hostile2.moc"
