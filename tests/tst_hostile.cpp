// SPDX-License-Identifier: GPL-3.0-or-later
// Hostile input (issue 13): every bad scenario, plan, recording and live frame of the robustness
// audit ends in an InputError naming the file, line or field, or is refused, counted and said by
// the receiver. Never a crash, never a silent result. Each case failed before its fix.
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>

#include <nlohmann/json.hpp>

#include "error.h"
#include "hostile_test_util.h"
#include "json_util.h"
#include "link/link_codec.h"
#include "link/link_decoder.h"
#include "pipeline/engine_feeder.h"
#include "receiver/live_pipeline.h"
#include "receiver/live_session.h"
#include "receiver/recording.h"
#include "scenario.h"
#include "simdevice/sim_device.h"
#include "sky/pointing.h"
#include "stars/star_reference.h"

using namespace starcal;
using namespace starcal::live;
using nlohmann::json;
namespace lk = starcal::link;

namespace {

using testutil::allFinite;
using testutil::inputErrorOf;
using testutil::writeText;

/// Plays paper-group1's simulated device into a LivePipeline, every frame passed through
/// mutate (which may change its header and message) and re-encoded. Returns the pipeline, finished.
std::unique_ptr<LivePipeline> playMutated(const std::function<void(lk::Frame&, std::size_t)>& mutate,
                                          double planSeconds = 0.0) {
  const Scenario sc = testutil::holdScenario(planSeconds);
  auto pipe = std::make_unique<LivePipeline>(LivePipeline::header(sc, LivePipeline::optionsFor(sc), "test"));
  SimDevice dev(sc, sc.seed, SimDeviceOptions{});
  std::vector<OutFrame> frames;
  std::vector<std::uint8_t> buf;
  lk::FrameDecoder dec;
  std::int64_t rx = 0;
  std::size_t index = 0;
  while (dev.next(frames)) {
    buf.clear();
    for (const auto& of : frames) {
      dec.feed(of.bytes.data(), of.bytes.size());
      lk::Frame f;
      while (dec.poll(f)) {
        mutate(f, index++);
        lk::appendFrame(buf, f.header, f.message);
      }
    }
    frames.clear();
    rx += 1'000'000;
    pipe->apply(RecordKind::Stream, rx, buf.data(), buf.size());
  }
  pipe->finish();
  return pipe;
}

}  // namespace

class TestHostile : public QObject {
  Q_OBJECT

  int tried_ = 0, handled_ = 0;
  /// One bad input: it must give an InputError whose message contains every word of expect.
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
  void cleanupTestCase() { qInfo("bad inputs tried %d, handled well %d", tried_, handled_); }

  // --- JSON --------------------------------------------------------------------------------
  void deepNestingIsRefusedNotASegfault() {
    // 100k levels: the parser refuses past kMaxDepth, naming file:line:col.
    QTemporaryDir d;
    const std::string deep = std::string(100000, '[') + std::string(100000, ']');
    const std::string path = writeText(d, "deep.json", "{\n  \"site\": " + deep + "\n}\n");
    refused("scenario", [&] { Scenario::load(path); }, {QString::fromStdString(path) + ":2:", "nested deeper"});
    // The same value built in memory (a GUI or a test can): the error message does not dump it.
    json v = json::array();
    for (int i = 0; i < 100000; ++i) v = json::array({std::move(v)});
    json sc = {{"site", std::move(v)}};
    refused("scenario", [&] { Scenario::fromJson(sc); }, {"scenario.site", "expected an object", "[...]"});
  }

  void numberBeyondDoubleNamesFileAndLine() {
    QTemporaryDir d;
    const std::string path = writeText(d, "big.json", "{\n  \"seed\": 1,\n  \"site\": {\"lon_deg\": 1e309}\n}\n");
    refused("scenario", [&] { Scenario::load(path); },
            {QString::fromStdString(path) + ":3:", "1e309", "range of a double"});
  }

  void duplicateKeysAndDirectories() {
    QTemporaryDir d;
    const std::string path = writeText(d, "dup.json", "{\"seed\": 1,\n \"seed\": 2}\n");
    refused("scenario", [&] { Scenario::load(path); }, {QString::fromStdString(path) + ":2:", "\"seed\" given twice"});
    refused("scenario", [&] { Scenario::load(d.path().toStdString()); }, {"is a directory"});
  }

  void printableEscapesControlAndInvalidUtf8() {
    QCOMPARE(jsonu::printable("ok \xc3\xa9"), std::string("ok \xc3\xa9"));  // valid UTF-8 kept
    QCOMPARE(jsonu::printable("\x1b[2J\xff\xfe"), std::string("\\x1b[2J\\xff\\xfe"));
    QCOMPARE(jsonu::printable("\xc0\xaf"), std::string("\\xc0\\xaf"));  // overlong
    QCOMPARE(jsonu::printable(std::string(300, 'a'), 10), std::string(10, 'a') + "...");
    // The result always dumps as JSON (the library throws on invalid UTF-8).
    QVERIFY(!json(jsonu::printable("\xff\x80name")).dump().empty());
  }

  // --- Scenario ----------------------------------------------------------------------------
  void scenarioValuesOutOfRange_data() {
    QTest::addColumn<QString>("patch");
    QTest::addColumn<QString>("field");
    const char* rows[][2] = {
        {R"({"imu": {"gyro_bias_deg_h": 1e308}})", "imu.gyro_bias_deg_h"},
        {R"({"imu": {"arw_deg_sqrt_h": 1e308}})", "imu.arw_deg_sqrt_h"},
        {R"({"imu": {"accel_bias_ug": -1e308}})", "imu.accel_bias_ug"},
        {R"({"imu": {"vrw_ug_sqrt_hz": 1e308}})", "imu.vrw_ug_sqrt_hz"},
        {R"({"star_sensor": {"noise_arcsec_3sigma": 1e308}})", "star_sensor.noise_arcsec_3sigma"},
        {R"({"star_sensor": {"rate_hz": 1e-300}})", "star_sensor.rate_hz"},
        {R"({"star_sensor": {"field_deg": 1e-300}})", "star_sensor.field_deg"},
        {R"({"star_sensor": {"stars_per_frame": 4294967297}})", "star_sensor.stars_per_frame"},
        {R"({"star_sensor": {"change_interval_s": 1e308}})", "star_sensor.change_interval_s"},
        {R"({"filter": {"p0": {"phi_arcsec": 1e308}}})", "filter.p0.phi_arcsec"},
        {R"({"filter": {"p0": {"dv_m_s": 1e308}}})", "filter.p0.dv_m_s"},
        {R"({"filter": {"p0": {"eps_deg_h": 1e308}}})", "filter.p0.eps_deg_h"},
        {R"({"filter": {"p0": {"nabla_ug": 1e308}}})", "filter.p0.nabla_ug"},
        {R"({"filter": {"p0": {"alpha_arcsec": 1e308}}})", "filter.p0.alpha_arcsec"},
        {R"({"filter": {"q": {"arw_deg_sqrt_h": 1e308}}})", "filter.q.arw_deg_sqrt_h"},
        {R"({"filter": {"q": {"vrw_ug_sqrt_hz": 1e308}}})", "filter.q.vrw_ug_sqrt_hz"},
        {R"({"filter": {"gate_chi2": 1e308}})", "filter.gate_chi2"},
        {R"({"zero_velocity": {"sigma_m_s": 1e308}})", "zero_velocity.sigma_m_s"},
        {R"({"zero_velocity": {"interval_s": 1e308}})", "zero_velocity.interval_s"},
        {R"({"site": {"lon_deg": 1e308}})", "site.lon_deg"},
        {R"({"epoch_utc": "1000-01-01T00:00:00Z"})", "epoch_utc"},
        {R"({"epoch_utc": "9999-01-01T00:00:00Z"})", "epoch_utc"},
        {R"({"plan": {"segments": [{"type": "hold", "duration_s": 1e308}]}})", "plan"},
        {R"({"plan": {"segments": [{"type": "hold", "duration_s": 1e-300}]}})", "segments[0]"},
        {R"({"plan": {"segments": [{"type": "hold", "duration_s": 1e9}]}})", "plan"},
        {R"({"plan": {"segments": [{"type": "rotate", "axis": "z", "rate_deg_s": 1e-300, "angle_deg": 90}]}})",
         "rate_deg_s"},
        {R"({"plan": {"segments": [{"type": "rotate", "axis": "z", "rate_deg_s": 1e-300, "duration_s": 10}]}})",
         "rate_deg_s"},
        {R"({"plan": {"segments": [{"type": "rotate_to", "attitude_deg": [0, 0, 90], "max_rate_deg_s": 1e-300}]}})",
         "max_rate_deg_s"},
        {R"({"plan": {"segments": [{"type": "rotate_to", "attitude_deg": [0, 400, 0], "max_rate_deg_s": 5}]}})",
         "roll"},
        {R"({"plan": {"segments": [{"type": "rotate_to", "attitude_deg": [0, 0, 1000], "max_rate_deg_s": 5}]}})",
         "yaw"},
        {R"({"plan": {"initial_attitude_deg": [0, 0, 1e6], "segments": [{"type": "hold", "duration_s": 10}]}})", "yaw"},
    };
    for (const auto& r : rows) QTest::newRow(r[1]) << QString(r[0]) << QString(r[1]);
  }
  void scenarioValuesOutOfRange() {
    QFETCH(QString, patch);
    QFETCH(QString, field);
    const json j = json::parse(patch.toStdString());
    refused("scenario", [&] { Scenario::fromJson(j); }, {field});
  }

  void scenarioAcceptsTheSkysUtcForms() {
    // One UTC parser: the sky command's forms are the scenario's.
    json j = {{"epoch_utc", "2025-06-15T14:00Z"}};
    const Scenario s = Scenario::fromJson(j);
    QCOMPARE(s.epochUtc, std::string("2025-06-15T14:00Z"));
  }

  // --- Live options and recording headers ------------------------------------------------
  void liveOptionsRoundTripAndRanges() {
    LiveOptions o;
    o.timeSync.unknownAccuracyNs = 2.5e5;
    o.timeSync.restartAfterOutliers = 7;
    o.timeSync.priorDriftPpm = 55.0;
    o.maxBridgeSamples = 17;
    const LiveOptions b = LiveOptions::fromJson(o.toJson());
    QCOMPARE(b.timeSync.unknownAccuracyNs, 2.5e5);  // were dropped: a replay used the defaults
    QCOMPARE(b.timeSync.restartAfterOutliers, 7);
    QCOMPARE(b.timeSync.priorDriftPpm, 55.0);
    QCOMPARE(b.maxBridgeSamples, 17);
    const char* bad[][2] = {{R"({"max_bridge_samples": "x"})", "live_options.max_bridge_samples"},
                            {R"({"max_bridge_samples": -5})", "live_options.max_bridge_samples"},
                            {R"({"reorder_window_ms": 1e300})", "live_options.reorder_window_ms"},
                            {R"({"max_star_latency_s": -1})", "live_options.max_star_latency_s"},
                            {R"({"zero_velocity_sigma_m_s": 0})", "live_options.zero_velocity_sigma_m_s"},
                            {R"({"time_sync_window": 0})", "live_options.time_sync_window"},
                            {R"({"star_noise_rad": 5})", "live_options.star_noise_rad"},
                            {R"({"no_such_option": 1})", "live_options.no_such_option"},
                            {R"([1, 2])", "live_options"}};
    for (const auto& r : bad) {
      const json j = json::parse(r[0]);
      refused("recording header", [&] { LiveOptions::fromJson(j); }, {r[1]});
    }
  }

  void recordingHeaderWithoutScenarioOrWrongTypes() {
    refused("recording header", [] { LivePipeline p(json::object()); }, {"scenario"});
    refused("recording header",
            [] {
              LivePipeline p(json{{"scenario", 5}});
            },
            {"recording.scenario", "expected an object"});
    refused("recording header", [] { LivePipeline p(json::array()); }, {"recording header"});
    const Scenario sc = Scenario::preset("paper-group1");
    json h = LivePipeline::header(sc, LiveOptions{}, "test");
    h["live_options"] = "fast";
    refused("recording header", [&] { LivePipeline p(h); }, {"recording.live_options"});
  }

  // --- Recordings: corruption against truncation -----------------------------------------
  void recordingCorruptionResumesTruncationDoesNot() {
    QTemporaryDir d;
    const std::string path = d.filePath("r.rec").toStdString();
    std::vector<std::uint64_t> offsets;  // byte offset of each record
    {
      RecordingWriter w(path, json{{"x", 1}});
      std::uint64_t off = 16 + json{{"x", 1}}.dump().size() + 4;  // + the header's CRC (format version 2)
      for (int i = 0; i < 20; ++i) {
        std::vector<std::uint8_t> b(100 + i, static_cast<std::uint8_t>(i));
        offsets.push_back(off);
        w.append(RecordKind::Stream, 1000 * (i + 1), b.data(), b.size());
        off += 16 + b.size() + 4;
      }
    }
    std::string bytes;
    {
      std::ifstream in(path, std::ios::binary);
      bytes.assign(std::istreambuf_iterator<char>(in), {});
    }
    auto readAll = [](const std::string& p, std::vector<std::int64_t>& rx) {
      auto rd = std::make_unique<RecordingReader>(p);
      Record r;
      while (rd->next(r)) rx.push_back(r.rx_ns);
      return rd;
    };
    // One flipped bit in the payload of record 8 (1-based): 19 records, corruption named.
    {
      std::string b = bytes;
      b[offsets[7] + 16 + 5] ^= 0x10;
      const std::string p = writeText(d, "flip.rec", b);
      std::vector<std::int64_t> rx;
      auto rd = readAll(p, rx);
      QCOMPARE(rx.size(), std::size_t(19));
      QVERIFY(!rd->truncated());
      QCOMPARE(rd->corruptions().size(), std::size_t(1));
      QCOMPARE(rd->corruptions()[0].record, std::uint64_t(8));
      QCOMPARE(rd->corruptions()[0].offset, offsets[7]);
      QCOMPARE(rd->corruptions()[0].offset + rd->corruptions()[0].skipped, offsets[8]);
      QCOMPARE(rx[7], std::int64_t(9000));  // resumed at record 9
      const QString m = QString::fromStdString(rd->describe(rd->corruptions()[0]));
      QVERIFY2(m.contains("record 8") && m.contains("byte offset " + QString::number(offsets[7])) && m.contains("CRC"),
               qPrintable(m));
    }
    // A flipped bit in the length field of record 3: corruption (good records follow), not truncation.
    {
      std::string b = bytes;
      b[offsets[2] + 6] ^= 0x01;  // length += 65536: runs past the end
      const std::string p = writeText(d, "len.rec", b);
      std::vector<std::int64_t> rx;
      auto rd = readAll(p, rx);
      QCOMPARE(rx.size(), std::size_t(19));
      QVERIFY(!rd->truncated());
      QCOMPARE(rd->corruptions().size(), std::size_t(1));
      QCOMPARE(rd->corruptions()[0].record, std::uint64_t(3));
    }
    // Cut inside record 15: truncation, 14 records, no corruption.
    {
      const std::string p = writeText(d, "cut.rec", bytes.substr(0, offsets[14] + 30));
      std::vector<std::int64_t> rx;
      auto rd = readAll(p, rx);
      QCOMPARE(rx.size(), std::size_t(14));
      QVERIFY(rd->truncated());
      QCOMPARE(rd->truncatedAt(), offsets[14]);
      QVERIFY(rd->corruptions().empty());
    }
    // Garbage header JSON types: named.
    refused("recording", [&] { RecordingReader r(d.path().toStdString()); }, {"is a directory"});
  }

  // --- Live traffic ------------------------------------------------------------------------
  void nanImuSampleIsRejectedNotPoisoning() {
    // One NaN in one IMU sample made every estimate null (and the run "observable").
    auto pipe = playMutated(
        [](lk::Frame& f, std::size_t) {
          static int imuFrames = 0;
          if (auto* b = std::get_if<lk::ImuBatch>(&f.message); b && ++imuFrames == 500 && !b->samples.empty())
            b->samples[0].dtheta_m.x() = std::numeric_limits<double>::quiet_NaN();
        },
        120.0);
    const auto& c = pipe->session().counters();
    QCOMPARE(c.imu_samples_rejected, std::uint64_t(1));
    QCOMPARE(c.imu_gaps_bridged, std::uint64_t(1));  // the sample is then missing: bridged
    const RunResult r = pipe->feeder().result();
    QVERIFY(allFinite(r.finalEst));
    QVERIFY(allFinite(r.finalSigma));
    // Said to the operator.
    const json j = pipe->session().linkJson();
    QCOMPARE(j["session"]["imu_samples_rejected"].get<int>(), 1);
  }

  void absurdTimestampsAreRejectedWithoutOverflow() {
    // INT64 extremes in headers, samples and TIME_SYNC (undefined behaviour before: the
    // sanitizer build aborted, the normal build wrapped).
    auto pipe = playMutated(
        [](lk::Frame& f, std::size_t i) {
          if (i % 97 == 5) f.header.tov_ns = std::numeric_limits<std::int64_t>::max();
          if (i % 89 == 7) f.header.tov_ns = std::numeric_limits<std::int64_t>::min();
          if (auto* b = std::get_if<lk::ImuBatch>(&f.message); b && i % 101 == 3 && !b->samples.empty())
            b->samples.back().tov_ns = std::numeric_limits<std::int64_t>::min() + 1;
          if (auto* t = std::get_if<lk::TimeSync>(&f.message); t && i % 3 == 0)
            t->tai_ns = std::numeric_limits<std::int64_t>::max();
        },
        60.0);
    const auto& c = pipe->session().counters();
    QVERIFY(c.frames_rejected > 0);
    QVERIFY(c.imu_samples_rejected > 0);
    QVERIFY(allFinite(pipe->feeder().result().finalEst));
  }

  void timeSyncExtremesSaturate() {
    ClockFit fit;
    lk::TimeSync a;
    a.device_ns = -kMaxAbsTimeNs;
    a.tai_ns = kMaxAbsTimeNs;
    a.accuracy_ns = 100;
    fit.add(a);
    lk::TimeSync b = a;
    b.device_ns = kMaxAbsTimeNs;
    b.tai_ns = -kMaxAbsTimeNs;
    fit.add(b);
    // No overflow: the mapping stays within the accepted range.
    const std::int64_t t = fit.toTai(kMaxAbsTimeNs);
    QVERIFY(t >= -kMaxAbsTimeNs && t <= kMaxAbsTimeNs);
    const std::int64_t u = fit.toDevice(-kMaxAbsTimeNs);
    QVERIFY(u >= -kMaxAbsTimeNs && u <= kMaxAbsTimeNs);
  }

  void deviceInfoNotUtf8IsEscaped() {
    // The session ended in "internal error" (the summary JSON could not be written) and the raw
    // bytes, ESC sequences included, went to the terminal.
    auto pipe = playMutated(
        [](lk::Frame& f, std::size_t) {
          if (auto* di = std::get_if<lk::DeviceInfo>(&f.message)) {
            di->name = "cam\x1b[31m\xff\xfe";
            di->firmware_version = "\xc3(";
          }
        },
        20.0);
    QCOMPARE(pipe->session().deviceName(), std::string("cam\\x1b[31m\\xff\\xfe"));
    QCOMPARE(pipe->session().deviceFirmware(), std::string("\\xc3("));
    const std::string dump = pipe->session().linkJson().dump();  // threw type_error 316 before
    QVERIFY(dump.find("cam") != std::string::npos);
  }

  void badStarsAreDroppedAndCounted() {
    auto pipe = playMutated(
        [](lk::Frame& f, std::size_t) {
          if (auto* l = std::get_if<lk::StarList>(&f.message); l && !l->stars.empty()) {
            static int n = 0;
            if (++n % 5 == 0)
              l->stars[0].u_s = Vec3(std::nan(""), 0, 1);
            else if (n % 7 == 0)
              l->stars[0].sigma_rad = std::numeric_limits<float>::infinity();
          }
        },
        120.0);
    const auto& c = pipe->session().counters();
    QVERIFY(c.stars_rejected >= 20);
    QVERIFY(allFinite(pipe->feeder().result().finalEst));
  }
};

QTEST_GUILESS_MAIN(TestHostile)
#include "tst_hostile.moc"
