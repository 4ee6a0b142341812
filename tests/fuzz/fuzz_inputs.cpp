// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz targets for the parsers beyond the frame decoder (issue 13, item 4). One source, four
// targets chosen at compile time (STARCAL_FUZZ_TARGET):
//   1 scenario   bytes -> jsonu::parse -> Scenario::fromJson and Plan::fromJson; a scenario that
//                loads must round-trip (toJson -> fromJson gives the same JSON).
//   2 recording  bytes -> a file -> RecordingReader (every record, corruption accounting) ->
//                LivePipeline from its header (when the header is a valid one) fed the records.
//                A version-2 file whose header CRC fails is also tried with the CRC repaired, so
//                that mutations of the header JSON reach the header's checks (issue 23).
//   3 session    bytes -> LiveSession as stream chunks and datagrams (sizes and receive times
//                taken from the input) -> EngineFeeder; every event the session emits must be
//                finite, its engine time must not go backwards, and the estimate must stay finite.
//                Bit 1 of the first byte repairs the CRCs of every frame found first, so that
//                mutated bodies (extreme STAR_ATTITUDE covariances and quaternions, issue 23)
//                reach the session instead of the decoder's CRC check.
//   4 logs       bytes -> three device-log files (IMU, star, clock pairs: the parts between lines
//                "%%%%") -> importLogs with the IMU format and star axis map the first byte chooses;
//                a session that imports must have its counts right, records in time order, and
//                replay through a LivePipeline from its header to a finite estimate.
// Allowed failures: InputError (bad input, named). Anything else (another exception, a crash, a
// sanitizer report, a failed check) is a finding.
//
// libFuzzer (clang): the same LLVMFuzzerTestOneInput. Standalone (g++, what CTest and .ci/run
// run): fuzz_<target> [--seconds S] [--seed N] CORPUS_DIR... replays every file of the corpus
// directories, then mutates random corpus entries (bit flips, byte edits, cuts, splices,
// repeats, extreme numbers in JSON) until the time is up; fuzz_<target> FILE... replays files.
// On a crash the input is written to fuzz_<target>_crash.bin in the working directory.
#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "error.h"
#include "json_util.h"
#include "link/link_crc.h"
#include "link/link_protocol.h"
#include "logs/log_reader.h"
#include "pipeline/engine_feeder.h"
#include "plan.h"
#include "receiver/live_pipeline.h"
#include "receiver/live_session.h"
#include "receiver/recording.h"
#include "scenario.h"
#include "simdevice/sim_device.h"
#include "simulator.h"
#include "sky/pointing.h"
#include "stars/star_reference.h"

#ifndef STARCAL_FUZZ_TARGET
#define STARCAL_FUZZ_TARGET 1
#endif

using namespace starcal;
using nlohmann::json;

namespace {

[[noreturn]] void failed(const char* what) {
  std::fprintf(stderr, "fuzz: check failed: %s\n", what);
  std::abort();
}
#define FUZZ_CHECK(cond, what) \
  do {                         \
    if (!(cond)) failed(what); \
  } while (0)

/// A preset with its plan replaced by one 4 s hold: the seed corpora's short sessions.
[[maybe_unused]] Scenario shortHold(const char* preset) {
  Scenario sc = Scenario::preset(preset);
  Segment h;
  h.type = SegmentType::Hold;
  h.duration = 4.0;
  Plan p;
  p.segments = {h};
  sc.plan = p;
  return sc;
}

#if STARCAL_FUZZ_TARGET == 1
const char* kName = "fuzz_scenario";
void runOne(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  json j;
  try {
    j = jsonu::parse(text, "fuzz");
  } catch (const InputError&) {
    return;
  }
  try {
    (void)Plan::fromJson(j, "plan");
  } catch (const InputError&) {
  }
  Scenario s;
  try {
    s = Scenario::fromJson(j, "scenario", ".");
  } catch (const InputError&) {
    return;
  }
  // A scenario that loads saves to JSON that loads to the same scenario.
  const json a = s.toJson();
  Scenario b;
  try {
    b = Scenario::fromJson(a, "scenario", ".");
  } catch (const InputError& e) {
    std::fprintf(stderr, "fuzz: a loaded scenario does not reload: %s\n", e.what());
    failed("round trip");
  }
  FUZZ_CHECK(b.toJson() == a, "toJson -> fromJson -> toJson changed the scenario");
}
#elif STARCAL_FUZZ_TARGET == 2
const char* kName = "fuzz_recording";
void runFile(const std::uint8_t* data, std::size_t size);
std::uint32_t le32(const std::uint8_t* p) {
  return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24;
}
void runOne(const std::uint8_t* data, std::size_t size) {
  runFile(data, size);
  // A version-2 header protects its JSON with a CRC: repaired, the mutated JSON reaches the checks.
  if (size < 20 || std::memcmp(data, "STARCALR", 8) != 0 || le32(data + 8) != 2) return;
  const std::uint64_t hl = le32(data + 12);
  if (16 + hl + 4 > size) return;
  std::vector<std::uint8_t> fixed(data, data + size);
  const std::uint32_t crc = link::crc32Ieee(fixed.data() + 16, hl, link::crc32Ieee(fixed.data(), 16));
  if (crc == le32(data + 16 + hl)) return;
  for (int i = 0; i < 4; ++i) fixed[16 + hl + i] = static_cast<std::uint8_t>(crc >> (8 * i));
  runFile(fixed.data(), fixed.size());
}
void runFile(const std::uint8_t* data, std::size_t size) {
  static const std::string path =
      (std::filesystem::temp_directory_path() / ("starcal_fuzz_recording_" + std::to_string(::getpid()) + ".rec"))
          .string();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  std::unique_ptr<live::RecordingReader> rd;
  try {
    rd = std::make_unique<live::RecordingReader>(path);
  } catch (const InputError&) {
    return;
  }
  std::unique_ptr<live::LivePipeline> pipe;
  try {
    pipe = std::make_unique<live::LivePipeline>(rd->header());
  } catch (const InputError&) {
  }
  live::Record r;
  std::uint64_t n = 0, bytes = 0;
  while (rd->next(r)) {
    ++n;
    bytes += 20 + r.bytes.size();
    FUZZ_CHECK(static_cast<int>(r.kind) >= 1 && static_cast<int>(r.kind) <= 4, "record kind");
    if (pipe) pipe->apply(r);
  }
  FUZZ_CHECK(n == rd->records(), "record count");
  std::uint64_t skipped = 0;
  for (const auto& c : rd->corruptions()) {
    FUZZ_CHECK(c.offset + c.skipped <= size, "corruption beyond the file");
    skipped += c.skipped;
  }
  FUZZ_CHECK(bytes + skipped <= size, "records and skipped bytes exceed the file");
  if (pipe) {
    pipe->finish();
    const RunResult res = pipe->feeder().result();
    for (int i = 0; i < kNumStates; ++i) FUZZ_CHECK(std::isfinite(res.finalEst[i]), "estimate not finite");
    (void)pipe->session().linkJson().dump();
  }
}
#elif STARCAL_FUZZ_TARGET == 4
const char* kName = "fuzz_logs";
/// The scenario the corpus was written for: sky-wide (catalogue stars, identification of spots)
/// with a 4 s hold.
Scenario logsScenario() {
  Scenario sc = shortHold("sky-wide");
  sc.star.starsPerFrame = 8;
  return sc;
}
void runOne(const std::uint8_t* data, std::size_t size) {
  static const Scenario sc = logsScenario();
  static const std::string base =
      (std::filesystem::temp_directory_path() / ("starcal_fuzz_logs_" + std::to_string(::getpid()))).string();
  static const char* formats[] = {"auto", "starcal", "kf-gins", "psins"};
  static const char* axes[] = {"", "frd", "y,x,-z"};
  const std::uint8_t sel = size > 0 ? data[0] : 0;
  const std::string text(reinterpret_cast<const char*>(data) + (size > 0 ? 1 : 0), size > 0 ? size - 1 : 0);
  std::vector<std::string> parts;
  for (std::size_t at = 0;;) {
    const std::size_t cut = text.find("\n%%%%\n", at);
    parts.push_back(text.substr(at, cut == std::string::npos ? std::string::npos : cut + 1 - at));
    if (cut == std::string::npos || parts.size() == 3) break;
    at = cut + 6;
  }
  live::ImportOptions o;
  const char* names[] = {"imu.txt", "stars.txt", "sync.txt"};
  std::string* files[] = {&o.imuFile, &o.starFile, &o.syncFile};
  for (std::size_t i = 0; i < 3; ++i) {
    if (i >= parts.size()) break;
    *files[i] = base + "_" + names[i];
    std::ofstream(*files[i], std::ios::binary | std::ios::trunc) << parts[i];
  }
  o.imu.format = formats[sel % 4];
  try {
    if (const char* a = axes[(sel / 4) % 3]; *a) o.stars.axes = live::parseAxisMap(a, "star axes");
  } catch (const InputError&) {
    failed("a valid axis map refused");
  }
  live::ImportedSession is;
  try {
    is = live::importLogs(o, sc);
  } catch (const InputError& e) {
    if (std::getenv("STARCAL_FUZZ_VERBOSE")) std::fprintf(stderr, "fuzz: refused: %s\n", e.what());
    return;
  }
  if (std::getenv("STARCAL_FUZZ_VERBOSE"))
    std::fprintf(stderr, "fuzz: imported %llu IMU samples, %llu star frames, %llu attitudes\n",
                 static_cast<unsigned long long>(is.summary.imuSamples),
                 static_cast<unsigned long long>(is.summary.starFrames),
                 static_cast<unsigned long long>(is.summary.attitudes));
  FUZZ_CHECK(is.summary.imuSamples > 0, "a session without IMU samples imported");
  FUZZ_CHECK(is.summary.frames >= is.records.size(), "more records than frames");
  for (std::size_t i = 1; i < is.records.size(); ++i)
    FUZZ_CHECK(is.records[i].rx_ns >= is.records[i - 1].rx_ns, "records out of time order");
  std::unique_ptr<live::LivePipeline> pipe;
  try {
    pipe = std::make_unique<live::LivePipeline>(is.header);
  } catch (const InputError& e) {
    std::fprintf(stderr, "fuzz: an imported session's header is refused: %s\n", e.what());
    failed("imported header");
  }
  for (const live::Record& r : is.records) pipe->apply(r);
  pipe->finish();
  const RunResult res = pipe->feeder().result();
  for (int i = 0; i < kNumStates; ++i) FUZZ_CHECK(std::isfinite(res.finalEst[i]), "estimate not finite");
  (void)pipe->session().linkJson().dump();
}
#else
const char* kName = "fuzz_session";
struct Checker : live::EventSink {
  live::EngineFeeder* feeder = nullptr;
  double lastT = -1e300;
  void onEvent(const live::Event& ev) override {
    if (const auto* e = std::get_if<live::ImuEvent>(&ev)) {
      FUZZ_CHECK(std::isfinite(e->sample.t) && std::isfinite(e->sample.dt) && e->sample.dtheta.allFinite() &&
                     e->sample.dvel.allFinite(),
                 "IMU event not finite");
      FUZZ_CHECK(e->sample.t >= lastT, "engine time went backwards");
      lastT = e->sample.t;
    } else if (const auto* s = std::get_if<live::StarEvent>(&ev)) {
      FUZZ_CHECK(std::isfinite(s->frame.t), "star time not finite");
      for (const auto& m : s->frame.stars)
        FUZZ_CHECK(m.r_s.allFinite() && m.r_n.allFinite() && std::isfinite(m.sigmaX) && m.sigmaX > 0,
                   "star not finite");
    }
    feeder->onEvent(ev);
  }
};
/// Every place that starts with the sync word and a header gets its header CRC and, when its
/// payload fits, its payload CRC recomputed (what a device would send with those bytes).
void repairFrameCrcs(std::vector<std::uint8_t>& b) {
  for (std::size_t at = 0; at + link::kHeaderSize <= b.size(); ++at) {
    if (b[at] != link::kSync0 || b[at + 1] != link::kSync1) continue;
    const std::uint16_t c16 = link::crc16CcittFalse(b.data() + at, link::kHeaderCrcOffset);
    b[at + 24] = static_cast<std::uint8_t>(c16);
    b[at + 25] = static_cast<std::uint8_t>(c16 >> 8);
    const std::uint32_t len = std::uint32_t(b[at + 12]) | std::uint32_t(b[at + 13]) << 8 |
                              std::uint32_t(b[at + 14]) << 16 | std::uint32_t(b[at + 15]) << 24;
    const std::size_t body = link::kHeaderSize + len;
    if (len > link::kMaxPayload || at + body + 4 > b.size()) continue;
    const std::uint32_t c32 = link::crc32Ieee(b.data() + at, body);
    for (int i = 0; i < 4; ++i) b[at + body + i] = static_cast<std::uint8_t>(c32 >> (8 * i));
  }
}
void runOne(const std::uint8_t* data, std::size_t size) {
  static const Scenario sc = [] {
    Scenario s = sky::resolvedPointing(Scenario::preset("paper-group1"));
    return s;
  }();
  live::LiveOptions lo = live::LivePipeline::optionsFor(sc);
  auto feeder = live::EngineFeeder::receiver(sc);
  auto skyRef = std::make_unique<live::SkyReference>(sc);
  const live::SkyReference& sky = *skyRef;
  live::LiveSession session(lo, std::move(skyRef));
  session.identifySpots(sky, sc, {}, feeder.get());
  Checker chk;
  chk.feeder = feeder.get();
  // The first byte chooses datagrams or a stream, and (bit 1) repairing every frame's CRCs; then
  // chunks: u16 length, u8 rx step (ms).
  const bool datagrams = size > 0 && (data[0] & 1);
  std::vector<std::uint8_t> repaired;
  if (size > 0 && (data[0] & 2)) {
    repaired.assign(data, data + size);
    repairFrameCrcs(repaired);
    data = repaired.data();
  }
  std::size_t at = size > 0 ? 1 : 0;
  std::int64_t rx = 1'000'000'000;
  while (at < size) {
    const std::size_t want =
        at + 3 <= size ? (static_cast<std::size_t>(data[at]) | (data[at + 1] << 8)) % 4096 + 1 : size - at;
    rx += (at + 2 < size ? data[at + 2] : 1) * 1'000'000LL;
    at = std::min(size, at + 3);
    const std::size_t n = std::min(want, size - at);
    if (datagrams)
      session.feedDatagram(data + at, n, rx);
    else
      session.feedStream(data + at, n, rx);
    at += n;
    session.tick(rx + 20'000'000);
    live::drain(session, chk);
  }
  session.endOfStream(rx);
  session.finish();
  live::drain(session, chk);
  const RunResult r = feeder->result();
  for (int i = 0; i < kNumStates; ++i) FUZZ_CHECK(std::isfinite(r.finalEst[i]), "estimate not finite");
  (void)session.linkJson().dump();
}
#endif

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  runOne(data, size);
  return 0;
}

#ifdef STARCAL_FUZZ_STANDALONE
namespace {
/// Writes the seed corpus of this target into dir (tests/fuzz/corpus/<target>, kept in the repo).
void writeCorpus(const std::string& dir) {
  std::filesystem::create_directories(dir);
  auto put = [&](const std::string& name, const std::string& bytes) {
    std::ofstream(std::filesystem::path(dir) / name, std::ios::binary) << bytes;
  };
  Scenario sc = shortHold("paper-group1");
#if STARCAL_FUZZ_TARGET == 1
  for (const auto& n : Scenario::presetNames()) put(n + ".json", Scenario::preset(n).toJson().dump(1));
  put("short-hold.json", sc.toJson().dump(1));
  put("plan-only.json", Plan::paperDefault().toJson().dump(1));
  put("overrides.json",
      R"({"preset": "paper-group2", "imu": {"gyro_bias_deg_h": [0.01, 0.02, 0.03]}, "filter": {"p0": {"phi_arcsec": 60}, "r": {"star_noise_arcsec_3sigma": 6}}, "sky": {"pressure_hpa": 900}, "epoch_utc": "2025-06-15T14:00Z"})");
#elif STARCAL_FUZZ_TARGET == 4
  // A short sky-wide session as logs (the formats of docs/formats.md): increments with a header,
  // the same as rates, KF-GINS without a header, spots and identified stars, attitude records,
  // clock pairs. First byte: IMU format (low 2 bits) and star axis map (next).
  (void)sc;
  const Scenario ls = logsScenario();
  Simulator sim(ls, 3);
  std::string inc = "t[s] dtheta_x[rad] dtheta_y[rad] dtheta_z[rad] dv_x[m/s] dv_y[m/s] dv_z[m/s]\n";
  std::string rates = "t[ms] gyro_x[deg/s] gyro_y[deg/s] gyro_z[deg/s] accel_x[m/s^2] accel_y[m/s^2] accel_z[m/s^2]\n";
  std::string kf, spots = "t[s] code id u_x u_y u_z sigma[arcsec]\n",
                  att = "t[s] q_w q_x q_y q_z sigma_x[arcsec] sigma_y[arcsec] sigma_z[arcsec] frame stars\n";
  std::string sync = "device[s] tai[s] accuracy[ns] clock\n";
  ImuSample smp;
  char buf[320];
  while (sim.next(smp)) {
    std::snprintf(buf, sizeof buf, "%.2f %.12g %.12g %.12g %.12g %.12g %.12g\n", smp.t, smp.dtheta.x(), smp.dtheta.y(),
                  smp.dtheta.z(), smp.dvel.x(), smp.dvel.y(), smp.dvel.z());
    inc += buf;
    const double k = 1.0 / smp.dt, d = 180.0 / 3.141592653589793;
    std::snprintf(buf, sizeof buf, "%.0f %.9g %.9g %.9g %.9g %.9g %.9g\n", smp.t * 1e3, smp.dtheta.x() * k * d,
                  smp.dtheta.y() * k * d, smp.dtheta.z() * k * d, smp.dvel.x() * k, smp.dvel.y() * k, smp.dvel.z() * k);
    rates += buf;
    std::snprintf(buf, sizeof buf, "%.2f %.12g %.12g %.12g %.12g %.12g %.12g\n", 200000.0 + smp.t, smp.dtheta.y(),
                  smp.dtheta.x(), -smp.dtheta.z(), smp.dvel.y(), smp.dvel.x(), -smp.dvel.z());
    kf += buf;
    if (!sim.starFrameDue()) continue;
    const StarFrame f = sim.starFrame();
    for (const StarMeasurement& m : f.stars) {
      std::snprintf(buf, sizeof buf, "%.2f 0 0 %.12g %.12g %.12g 1\n", f.t, m.r_s.x(), m.r_s.y(), m.r_s.z());
      spots += buf;
    }
    std::snprintf(buf, sizeof buf, "%.2f 0.5 0.5 0.5 0.5 1 1 8 gcrs %zu\n", f.t, f.stars.size());
    att += buf;
    std::snprintf(buf, sizeof buf, "%.2f %.3f 1000 both\n", f.t, 1.75e9 + f.t);
    sync += buf;
  }
  const std::string sep = "%%%%\n";
  put("increments-spots.txt", std::string(1, '\0') + inc + sep + spots);
  put("increments-spots-sync.txt", std::string(1, '\0') + inc + sep + spots + sep + sync);
  put("rates-spots.txt", std::string(1, '\1') + rates + sep + spots);
  put("kfgins-spots.txt", std::string(1, '\2') + kf + sep + spots);
  put("increments-attitude-frd.txt", std::string(1, '\4') + inc + sep + att);
  put("increments-stars-columns.txt",
      std::string(1, '\0') + inc + sep + "t[s] code id u_x u_y u_z sigma[arcsec] mag\n1.00 2 7001 0 0 1 1 0.03\n");
#else
  live::SimDevice dev(sc, sc.seed);
  std::vector<live::OutFrame> frames;
#if STARCAL_FUZZ_TARGET == 2
  // short-hold.rec is the version-1 recording written before issue 23 (kept: it must still
  // replay); this writes the current version.
  (void)put;
  const std::string path = (std::filesystem::path(dir) / "short-hold-v2.rec").string();
  std::filesystem::remove(path);
  live::RecordingWriter w(path,
                          live::LivePipeline::header(sc, live::LivePipeline::optionsFor(sc), "udp://127.0.0.1:0"));
  std::int64_t rx = 1'000'000'000;
  while (dev.next(frames)) {
    for (const auto& f : frames) w.append(live::RecordKind::Datagram, rx += 1'000'000, f.bytes.data(), f.bytes.size());
    frames.clear();
  }
  w.append(live::RecordKind::Tick, rx + 1'000'000, nullptr, 0);
  w.flush();
#else
  std::string stream(1, '\0'), grams(1, '\1');
  while (dev.next(frames)) {
    for (const auto& f : frames) {
      const std::size_t n = std::min<std::size_t>(f.bytes.size(), 4096);
      const char head[3] = {static_cast<char>((n - 1) & 0xff), static_cast<char>((n - 1) >> 8), 1};
      for (std::string* o : {&stream, &grams}) {
        o->append(head, 3);
        o->append(reinterpret_cast<const char*>(f.bytes.data()), n);
      }
    }
    frames.clear();
  }
  put("short-hold-stream.bin", stream);
  put("short-hold-datagrams.bin", grams);
  // Attitude output (STAR_ATTITUDE), with CRC repair on (bit 1), once as sent and once with
  // extreme covariances and quaternions in some frames (issue 23: one such frame poisoned the run).
  live::SimDeviceOptions ao;
  ao.starOutput = live::StarOutput::Attitude;
  Scenario asc = sc;
  asc.star.starsPerFrame = 3;  // an attitude needs two stars or more
  live::SimDevice adev(asc, asc.seed, ao);
  std::string att(1, '\2'), extreme(1, '\2');
  const double kExtreme[] = {1e308, -1e308, 1e-308, 4.9e-324, 0.0, 1.7976931348623157e308, 1e154, -0.0};
  int na = 0;
  while (adev.next(frames)) {
    for (const auto& f : frames) {
      std::vector<std::uint8_t> b = f.bytes;
      for (std::string* o : {&att, &extreme}) {
        if (o == &extreme && b.size() > 26 && b[4] == static_cast<std::uint8_t>(link::MsgType::StarAttitude)) {
          // Payload: counter u32, exposure i64, exposure u32, frame u8, flags u8, stars u16, q 4 f64, cov 6 f64.
          const double v = kExtreme[na++ % 8];
          const std::size_t field = 20 + 8 * static_cast<std::size_t>(na % 10);
          if (26 + field + 8 <= b.size() - 4) std::memcpy(b.data() + 26 + field, &v, 8);
        }
        const std::size_t n = std::min<std::size_t>(b.size(), 4096);
        const char head[3] = {static_cast<char>((n - 1) & 0xff), static_cast<char>((n - 1) >> 8), 1};
        o->append(head, 3);
        o->append(reinterpret_cast<const char*>(b.data()), n);
      }
    }
    frames.clear();
  }
  put("short-hold-attitude-repair.bin", att);
  put("short-hold-attitude-extreme.bin", extreme);
#endif
#endif
}

const std::vector<std::uint8_t>* g_current = nullptr;
extern "C" void onCrash(int sig) {
  if (g_current) {
    const std::string f = std::string(kName) + "_crash.bin";
    if (FILE* out = std::fopen(f.c_str(), "wb")) {
      std::fwrite(g_current->data(), 1, g_current->size(), out);
      std::fclose(out);
    }
  }
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

std::vector<std::uint8_t> readBytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// One mutation of buf (the corpus gives the structure, these break it).
void mutate(std::mt19937_64& rng, std::vector<std::uint8_t>& buf,
            const std::vector<std::vector<std::uint8_t>>& corpus) {
  auto below = [&](std::size_t n) { return n == 0 ? std::size_t(0) : static_cast<std::size_t>(rng() % n); };
  static const char* extremes[] = {
      "1e309",      "-1e309", "1e308", "-1e308", "1e-300", "0",  "-0",  "4294967297",          "18446744073709551616",
      "-1",         "null",   "true",  "\"\"",   "[]",     "{}", "nan", "9223372036854775807", "\"\\u0000\"",
      "\"\\ud800\""};
  switch (below(9)) {
    case 7: {  // an extreme binary number (little-endian f64 or f32) at any offset
      if (buf.size() < 8) break;
      static const double xd[] = {1e308, -1e308, 1.7976931348623157e308, 1e-308, 4.9e-324, -0.0, 1e154, -1e154};
      static const float xf[] = {3.4028235e38f, -3.4028235e38f, 1.1754944e-38f, 1.4e-45f, -0.0f, 1e19f};
      const std::size_t at = below(buf.size() - 7);
      if (below(2)) {
        const double v = xd[below(std::size(xd))];
        std::memcpy(buf.data() + at, &v, 8);
      } else {
        const float v = xf[below(std::size(xf))];
        std::memcpy(buf.data() + at, &v, 4);
      }
      break;
    }
    case 0:  // bit flips
      for (std::size_t k = 0, n = 1 + below(4); k < n && !buf.empty(); ++k) buf[below(buf.size())] ^= 1u << below(8);
      break;
    case 1:  // random bytes overwrite
      for (std::size_t k = 0, n = 1 + below(8); k < n && !buf.empty(); ++k)
        buf[below(buf.size())] = static_cast<std::uint8_t>(rng());
      break;
    case 2:  // cut
      if (!buf.empty()) buf.resize(below(buf.size()));
      break;
    case 3: {  // delete a range
      if (buf.empty()) break;
      const std::size_t a = below(buf.size()), n = std::min(buf.size() - a, 1 + below(64));
      buf.erase(buf.begin() + static_cast<std::ptrdiff_t>(a), buf.begin() + static_cast<std::ptrdiff_t>(a + n));
      break;
    }
    case 4: {  // repeat a range
      if (buf.empty()) break;
      const std::size_t a = below(buf.size()), n = std::min(buf.size() - a, 1 + below(256));
      std::vector<std::uint8_t> r(buf.begin() + static_cast<std::ptrdiff_t>(a),
                                  buf.begin() + static_cast<std::ptrdiff_t>(a + n));
      buf.insert(buf.begin() + static_cast<std::ptrdiff_t>(a), r.begin(), r.end());
      break;
    }
    case 5: {  // splice with another corpus entry
      const auto& o = corpus[below(corpus.size())];
      if (o.empty()) break;
      const std::size_t a = below(buf.size() + 1), b = below(o.size());
      buf.resize(a);
      buf.insert(buf.end(), o.begin() + static_cast<std::ptrdiff_t>(b), o.end());
      break;
    }
    case 6: {  // replace a number (or a JSON token) by an extreme value
      std::vector<std::size_t> digits;
      for (std::size_t i = 0; i < buf.size(); ++i)
        if (buf[i] >= '0' && buf[i] <= '9' && (i == 0 || !(buf[i - 1] >= '0' && buf[i - 1] <= '9')))
          digits.push_back(i);
      if (digits.empty()) break;
      const std::size_t a = digits[below(digits.size())];
      std::size_t e = a;
      while (e < buf.size() && ((buf[e] >= '0' && buf[e] <= '9') || buf[e] == '.' || buf[e] == 'e' || buf[e] == '-'))
        ++e;
      const std::string x = extremes[below(std::size(extremes))];
      buf.erase(buf.begin() + static_cast<std::ptrdiff_t>(a), buf.begin() + static_cast<std::ptrdiff_t>(e));
      buf.insert(buf.begin() + static_cast<std::ptrdiff_t>(a), x.begin(), x.end());
      break;
    }
    default: {  // insert random bytes
      const std::size_t a = below(buf.size() + 1), n = 1 + below(16);
      std::vector<std::uint8_t> r(n);
      for (auto& c : r) c = static_cast<std::uint8_t>(rng());
      buf.insert(buf.begin() + static_cast<std::ptrdiff_t>(a), r.begin(), r.end());
      break;
    }
  }
  if (buf.size() > (1u << 20)) buf.resize(1u << 20);
}
}  // namespace

int main(int argc, char** argv) {
  double seconds = 10.0;
  std::uint64_t seed = 1;
  std::vector<std::string> paths;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--seconds" && i + 1 < argc)
      seconds = std::atof(argv[++i]);
    else if (a == "--seed" && i + 1 < argc)
      seed = std::strtoull(argv[++i], nullptr, 10);
    else if (a == "--write-corpus" && i + 1 < argc) {
      writeCorpus(argv[++i]);
      return 0;
    } else if (a.rfind("--", 0) == 0) {
      std::fprintf(stderr, "usage: %s [--seconds S] [--seed N] CORPUS_DIR... | FILE... | --write-corpus DIR\n", kName);
      return 2;
    } else
      paths.push_back(a);
  }
  std::signal(SIGABRT, onCrash);
  std::signal(SIGSEGV, onCrash);
  std::signal(SIGBUS, onCrash);
  std::signal(SIGFPE, onCrash);
  std::vector<std::vector<std::uint8_t>> corpus;
  bool dirs = false;
  for (const std::string& p : paths) {
    std::error_code ec;
    if (std::filesystem::is_directory(p, ec)) {
      dirs = true;
      std::vector<std::filesystem::path> files;
      for (const auto& e : std::filesystem::directory_iterator(p)) files.push_back(e.path());
      std::sort(files.begin(), files.end());
      for (const auto& f : files) corpus.push_back(readBytes(f));
    } else {
      corpus.push_back(readBytes(p));
    }
  }
  if (corpus.empty()) corpus.push_back({});
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  for (const auto& c : corpus) {  // the corpus itself first
    g_current = &c;
    LLVMFuzzerTestOneInput(c.data(), c.size());
  }
  std::uint64_t iters = corpus.size();
  if (dirs) {
    const auto deadline = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
    std::mt19937_64 rng(seed);
    std::vector<std::uint8_t> buf;
    g_current = &buf;
    while (Clock::now() < deadline) {
      buf = corpus[rng() % corpus.size()];
      for (std::size_t k = 0, n = 1 + rng() % 3; k < n; ++k) mutate(rng, buf, corpus);
      LLVMFuzzerTestOneInput(buf.data(), buf.size());
      ++iters;
    }
  }
  const double dt = std::chrono::duration<double>(Clock::now() - t0).count();
  std::printf("%s: seed %llu, %zu corpus files, %llu inputs in %.1f s (%.0f inputs/s), all checks passed\n", kName,
              static_cast<unsigned long long>(seed), corpus.size(), static_cast<unsigned long long>(iters), dt,
              iters / dt);
  return 0;
}
#endif
