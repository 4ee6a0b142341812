// SPDX-License-Identifier: GPL-3.0-or-later
// The simulated device as an imperfect, independent rig (core/live/sim_device.h): attitude
// offset, plan jitter, star latency, a drifting IMU clock, another start UTC, its own seed, and
// what a receiver needs without a shared seed: HR numbers for catalogue stars, STAR_DEFINE for
// synthetic ones.
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <fstream>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "link/link_decoder.h"
#include "simdevice/sim_device.h"
#include "sky/catalog_source.h"
#include "units.h"

using namespace starcal;
using namespace starcal::live;
namespace lk = starcal::link;

namespace {

Scenario preset(const char* name) { return Scenario::fromJson(Scenario::preset(name).toJson(), "scenario"); }

/// paper-group1 with a 40 s plan: hold, a heading turn, hold, a roll turn, hold.
Scenario shortGroup1() {
  Scenario sc = preset("paper-group1");
  Plan p;
  auto hold = [](double until) {
    Segment s;
    s.type = SegmentType::Hold;
    s.until = until;
    return s;
  };
  auto rot = [](const Vec3& axis, const char* name, double rateDeg, double seconds) {
    Segment s;
    s.type = SegmentType::Rotate;
    s.axis = axis;
    s.axisName = name;
    s.rate = rateDeg * units::kDeg;
    s.duration = seconds;
    return s;
  };
  p.segments = {hold(12), rot(Vec3::UnitZ(), "z", 15, 6), hold(25), rot(Vec3::UnitY(), "y", 15, 3), hold(40)};
  sc.plan = p;
  return sc;
}

/// A plan with a rotate_to (trapezoidal) and rotations given by angle and by duration.
Plan mixedPlan() {
  Plan p;
  p.initialAttitude = Euler{1.0 * units::kDeg, -2.0 * units::kDeg, 30.0 * units::kDeg};
  Segment h;
  h.type = SegmentType::Hold;
  h.until = 20.0;
  Segment to;
  to.type = SegmentType::RotateTo;
  to.target = Euler{10.0 * units::kDeg, 5.0 * units::kDeg, 80.0 * units::kDeg};
  to.maxRate = 5.0 * units::kDeg;
  to.maxAccel = 2.0 * units::kDeg;
  Segment h2;
  h2.type = SegmentType::Hold;
  h2.until = 60.0;
  Segment r;
  r.type = SegmentType::Rotate;
  r.axis = Vec3::UnitX();
  r.axisName = "x";
  r.rate = -10.0 * units::kDeg;
  r.angle = -20.0 * units::kDeg;
  Segment h3;
  h3.type = SegmentType::Hold;
  h3.duration = 30.0;
  Segment r2 = r;
  r2.angle.reset();
  r2.duration = 4.0;
  r2.rate = 12.0 * units::kDeg;
  Segment h4;
  h4.type = SegmentType::Hold;
  h4.until = 150.0;
  p.segments = {h, to, h2, r, h3, r2, h4};
  p.validate();
  return p;
}

struct Got {
  std::vector<lk::Frame> frames;
  std::vector<double> t;  ///< OutFrame::t of each
};

/// Runs the device (no faults) and decodes every frame in wire order; stop(frames) ends early.
Got collect(SimDevice& dev, const std::function<bool(const Got&)>& stop = {}) {
  Got g;
  std::vector<OutFrame> out;
  lk::FrameDecoder d;
  while (dev.next(out)) {
    for (const OutFrame& f : out) {
      d.feed(f.bytes.data(), f.bytes.size());
      d.finish();
      lk::Frame fr;
      while (d.poll(fr)) {
        g.frames.push_back(fr);
        g.t.push_back(f.t);
      }
    }
    out.clear();
    if (stop && stop(g)) break;
  }
  return g;
}

template <class T>
std::size_t countOf(const Got& g) {
  std::size_t n = 0;
  for (const auto& f : g.frames) n += std::holds_alternative<T>(f.message);
  return n;
}

double angleBetween(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

}  // namespace

class TstSimDevice : public QObject {
  Q_OBJECT

 private slots:
  void attitudeOffsetChangesFirstTruthByTheOffset() {
    const Scenario sc = shortGroup1();
    auto firstTruth = [&](const RigOptions& rig) {
      SimDeviceOptions o;
      o.rig = rig;
      SimDevice dev(sc, 5, o);
      const Got g = collect(dev, [](const Got& x) { return countOf<lk::SimTruth>(x) > 0; });
      for (const auto& f : g.frames)
        if (const auto* tr = std::get_if<lk::SimTruth>(&f.message)) return tr->q_n_m.toRotationMatrix().eval();
      return Mat3::Identity().eval();
    };
    RigOptions rig;
    rig.attitudeOffset = Euler{0.1 * units::kDeg, -0.05 * units::kDeg, 0.3 * units::kDeg};
    const Euler e0 = dcmToEuler(firstTruth({}));
    const Euler e1 = dcmToEuler(firstTruth(rig));
    QVERIFY(std::abs(e1.pitch - e0.pitch - rig.attitudeOffset.pitch) < 1e-12);
    QVERIFY(std::abs(e1.roll - e0.roll - rig.attitudeOffset.roll) < 1e-12);
    QVERIFY(std::abs(e1.yaw - e0.yaw - rig.attitudeOffset.yaw) < 1e-12);
    // And the nominal first truth is the plan's initial attitude.
    QVERIFY(std::abs(e0.yaw - sc.plan.initialAttitude.yaw) < 1e-12);
  }

  void attitudeOffsetCarriesThroughRotateTo() {
    // The rig performs the planned body turns from its wrong start: the whole attitude history,
    // rotate_to targets included, is rotated by D = C(true start) C(nominal start)^T.
    Scenario sc = shortGroup1();
    sc.plan = mixedPlan();
    RigOptions rig;
    rig.attitudeOffset = Euler{0.2 * units::kDeg, 0.1 * units::kDeg, -0.4 * units::kDeg};
    const Scenario dev = rigScenario(sc, rig, 3);
    const Trajectory nom(sc.plan), got(dev.plan);
    QVERIFY(std::abs(nom.duration() - got.duration()) < 1e-9);
    const Mat3 D = got.attitude(0.0) * nom.attitude(0.0).transpose();
    for (double t : {0.0, 10.0, 25.0, 45.0, 61.0, 100.0, 149.9}) {
      const double err = dcmToRotvec(got.attitude(t) * (D * nom.attitude(t)).transpose()).norm();
      QVERIFY2(err < 1e-9, qPrintable(QString("t %1: %2 rad").arg(t).arg(err)));
    }
    QVERIFY(dcmToRotvec(D).norm() > 1e-3);
  }

  void planJitterWithinBoundsAndReproducible() {
    Scenario sc = shortGroup1();
    sc.plan = mixedPlan();
    RigOptions rig;
    rig.jitterAngle = 0.5 * units::kDeg;
    rig.jitterStart = 2.0;
    const Trajectory nom(sc.plan);
    auto spansOf = [&](std::uint64_t seed) { return Trajectory(rigScenario(sc, rig, seed).plan).spans(); };
    const auto a = spansOf(11), a2 = spansOf(11), b = spansOf(12);
    QCOMPARE(a.size(), nom.spans().size());
    int changedAngle = 0, changedStart = 0, differs = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      const SegmentSpan& n = nom.spans()[i];
      QCOMPARE(a[i].angle, a2[i].angle);  // same seed: same rig
      QCOMPARE(a[i].start, a2[i].start);
      if (sc.plan.segments[i].type == SegmentType::Hold) {
        QVERIFY(a[i].end - a[i].start >= 0.5 * (n.end - n.start) - 1e-9);
        continue;
      }
      const double dAngle = std::abs(a[i].angle) - std::abs(n.angle);
      QVERIFY2(std::abs(dAngle) <= rig.jitterAngle + 1e-9,
               qPrintable(QString("segment %1: %2 deg").arg(i).arg(dAngle / units::kDeg)));
      QVERIFY2(std::abs(a[i].start - n.start) <= rig.jitterStart + 1e-9, qPrintable(QString("segment %1").arg(i)));
      QVERIFY(a[i].angle * n.angle > 0);  // same direction
      changedAngle += std::abs(dAngle) > 1e-6;
      changedStart += std::abs(a[i].start - n.start) > 1e-6;
      differs += std::abs(a[i].angle - b[i].angle) > 1e-9 || std::abs(a[i].start - b[i].start) > 1e-9;
    }
    QCOMPARE(changedAngle, 3);
    QCOMPARE(changedStart, 3);
    QCOMPARE(differs, 3);  // another seed: another rig
    // Planned ends of the holds stay: total duration kept.
    QVERIFY(std::abs(Trajectory(rigScenario(sc, rig, 11).plan).duration() - nom.duration()) < 1e-9);
    // The paper's plan keeps its ordering and length too.
    const Scenario g1 = preset("paper-group1");
    const Trajectory gn(g1.plan), gj(rigScenario(g1, rig, 99).plan);
    QVERIFY(std::abs(gn.duration() - gj.duration()) < 1e-9);
    for (std::size_t i = 1; i < gj.spans().size(); ++i) QVERIFY(gj.spans()[i].start >= gj.spans()[i - 1].start);
    // The device's truth follows the jittered plan; no jitter: the scenario's plan unchanged.
    SimDeviceOptions o;
    o.rig = rig;
    SimDevice dev(sc, 11, o);
    QCOMPARE(dev.simulator().trajectory().spans()[1].angle, a[1].angle);
    const Scenario same = rigScenario(sc, RigOptions{}, 11);
    QVERIFY(same.plan.toJson() == sc.plan.toJson());
  }

  void starLatencyPutsListsAfterTheImuFrameAtTovPlusLatency() {
    const Scenario sc = shortGroup1();
    SimDeviceOptions o;
    o.starLatency = 0.35;
    SimDevice dev(sc, 5, o);
    const Got g = collect(dev);
    std::int64_t lastImuTov = std::numeric_limits<std::int64_t>::min();
    std::size_t lists = 0;
    double prevT = -1;
    for (std::size_t i = 0; i < g.frames.size(); ++i) {
      QVERIFY(g.t[i] >= prevT - 1e-12);  // pacing times never go back
      prevT = g.t[i];
      const lk::Frame& f = g.frames[i];
      if (const auto* b = std::get_if<lk::ImuBatch>(&f.message)) lastImuTov = b->samples.back().tov_ns;
      if (const auto* sl = std::get_if<lk::StarList>(&f.message)) {
        ++lists;
        QCOMPARE(f.header.tov_ns, sl->exposure_mid_ns);
        QCOMPARE(sl->exposure_mid_ns % 1'000'000'000, std::int64_t(0));  // tov unchanged: the 1 Hz grid
        if (sl->exposure_mid_ns + 350'000'000 <= std::llround(dev.duration() * 1e9)) {
          // Right after the IMU frame that ends with the sample at tov + 350 ms.
          QCOMPARE(lastImuTov, sl->exposure_mid_ns + 350'000'000);
          QVERIFY(std::abs(g.t[i] - (sl->exposure_mid_ns * 1e-9 + 0.35)) < 1e-6);
        }
      }
    }
    QCOMPARE(lists, std::size_t(40));
    // No latency: straight after the IMU frame ending at tov.
    SimDevice now(sc, 5, {});
    const Got g0 = collect(now, [](const Got& x) { return countOf<lk::StarList>(x) >= 3; });
    for (std::size_t i = 0; i < g0.frames.size(); ++i)
      if (const auto* sl = std::get_if<lk::StarList>(&g0.frames[i].message)) {
        std::int64_t imu = -1;
        for (std::size_t k = 0; k < i; ++k)
          if (const auto* b = std::get_if<lk::ImuBatch>(&g0.frames[k].message)) imu = b->samples.back().tov_ns;
        QCOMPARE(imu, sl->exposure_mid_ns);
      }
  }

  void imuClockPpmStretchesImuTimes() {
    const Scenario sc = shortGroup1();
    SimDeviceOptions o;
    o.imuClockPpm = 100.0;
    o.timeSyncJitterNs = 0.0;
    SimDevice dev(sc, 5, o);
    const Got g = collect(dev);
    std::vector<std::int64_t> tovs;
    std::size_t syncs = 0;
    std::int64_t tai0 = 0, dev0 = 0;
    for (const auto& f : g.frames) {
      if (f.header.source_id == 1) QCOMPARE(f.header.time_base, lk::time_base::kDevice);
      if (const auto* b = std::get_if<lk::ImuBatch>(&f.message)) {
        QCOMPARE(b->sample_period_ns, std::uint32_t(10'000'000));  // nominal
        for (const auto& s : b->samples) tovs.push_back(s.tov_ns);
      }
      if (const auto* ts = std::get_if<lk::TimeSync>(&f.message)) {
        // device = (1 + 1e-4) t at each PPS edge t (TAI - TAI at t = 0).
        ++syncs;
        if (syncs > 1) {
          if (syncs == 2) {
            tai0 = ts->tai_ns;
            dev0 = ts->device_ns;
          } else {
            const double dt = static_cast<double>(ts->tai_ns - tai0);
            QVERIFY(std::abs(static_cast<double>(ts->device_ns - dev0) - dt * (1 + 1e-4)) <= 2.0);
          }
        }
      }
    }
    QCOMPARE(tovs.size(), std::size_t(4000));
    QCOMPARE(tovs.front(), std::int64_t(10'001'000));
    for (std::size_t i = 1; i < tovs.size(); ++i)
      QVERIFY2(std::llabs(tovs[i] - tovs[i - 1] - 10'001'000) <= 1, qPrintable(QString("sample %1").arg(i)));
    QVERIFY(syncs >= 39);
    // The increments are those of the true 10 ms: the same as without the drift.
    SimDevice plain(sc, 5, {});
    const Got p = collect(plain, [](const Got& x) { return countOf<lk::ImuBatch>(x) >= 5; });
    const auto& b0 = std::get<lk::ImuBatch>(std::find_if(p.frames.begin(), p.frames.end(), [](const lk::Frame& f) {
                                              return std::holds_alternative<lk::ImuBatch>(f.message);
                                            })->message);
    const auto& b1 = std::get<lk::ImuBatch>(std::find_if(g.frames.begin(), g.frames.end(), [](const lk::Frame& f) {
                                              return std::holds_alternative<lk::ImuBatch>(f.message);
                                            })->message);
    QCOMPARE(b0.samples.size(), b1.samples.size());
    for (std::size_t k = 0; k < b0.samples.size(); ++k)
      QVERIFY2(b0.samples[k].dtheta_m == b1.samples[k].dtheta_m && b0.samples[k].dvel_m == b1.samples[k].dvel_m,
               qPrintable(QString("sample %1: %2 %3")
                              .arg(k)
                              .arg(b0.samples[k].dtheta_m.x(), 0, 'g', 17)
                              .arg(b1.samples[k].dtheta_m.x(), 0, 'g', 17)));
    for (const auto& f : p.frames)
      if (f.header.source_id == 1) QCOMPARE(f.header.time_base, lk::time_base::kSimulation);
  }

  void catalogueStarsCarryHrNumbers() {
    Scenario sc = preset("sky-wide");
    SimDevice dev(sc, 5, {});
    const Got g = collect(dev, [](const Got& x) { return countOf<lk::StarList>(x) >= 5; });
    const auto cat = sky::sharedCatalog(sc.star.catalog);
    // An independent catalogue source for the device's sky, to check each star's identity by
    // its direction.
    const auto src = sky::makeCatalogStarSource(dev.simulator().scenario());
    lk::SimTruth truth;
    std::size_t stars = 0, notRow = 0;
    for (std::size_t i = 0; i < g.frames.size(); ++i) {
      const lk::Frame& f = g.frames[i];
      if (const auto* tr = std::get_if<lk::SimTruth>(&f.message)) truth = *tr;
      const auto* sl = std::get_if<lk::StarList>(&f.message);
      if (!sl) continue;
      // The truth with this frame comes right after it: find it.
      for (std::size_t k = i + 1; k < g.frames.size(); ++k)
        if (const auto* tr = std::get_if<lk::SimTruth>(&g.frames[k].message)) {
          QCOMPARE(g.frames[k].header.tov_ns, f.header.tov_ns);
          truth = *tr;
          break;
        }
      const double t = f.header.tov_ns * 1e-9;
      const Mat3 C_n_s = truth.q_n_m.toRotationMatrix() * installationDcm(truth.install_alpha);
      const auto field = src->starsInField(t, C_n_s);
      for (const lk::StarObs& o : sl->stars) {
        ++stars;
        QCOMPARE(int(o.catalogue), int(lk::catalogue::kBsc));
        const std::string hr = "HR" + std::to_string(o.catalogue_id);
        const sky::CatalogStar* cs = cat->find(hr);
        QVERIFY2(cs && cs->id == hr, hr.c_str());
        const std::size_t row = static_cast<std::size_t>(cs - cat->stars.data());
        notRow += row + 1 != o.catalogue_id;
        bool found = false;
        for (const sky::FieldStar& fs : field)
          if (fs.star->id == hr) {
            found = true;
            QVERIFY2(angleBetween(fs.r_s, o.u_s) < 1e-4, hr.c_str());  // its direction, to the noise
          }
        QVERIFY2(found, hr.c_str());
      }
    }
    QVERIFY(stars >= 10);
    QCOMPARE(notRow, stars);  // real HR numbers, not row numbers
    QCOMPARE(countOf<lk::StarDefine>(g), std::size_t(0));
  }

  void userCatalogueStarsAreDeviceCatalogueRows() {
    // A catalogue whose ids are not HR<n>: code 255 with the row + 1.
    QTemporaryDir dir;
    const std::string path = (dir.path() + "/mine.csv").toStdString();
    {
      std::ifstream in(sky::resolveCatalogPath(kBundledCatalog));
      std::ofstream out(path);
      std::string line;
      bool header = false;
      while (std::getline(in, line)) {
        if (!header || line.empty() || line[0] == '#') {
          header = header || line.rfind("id,", 0) == 0;
          out << line << "\n";
          continue;
        }
        out << "S" << line.substr(2) << "\n";  // HR123,... -> S123,...
      }
    }
    Scenario sc = preset("sky-wide");
    sc.star.catalog = path;
    sc.plan = shortGroup1().plan;  // sky-wide points at HR stars by name
    SimDevice dev(sc, 5, {});
    const Got g = collect(dev, [](const Got& x) { return countOf<lk::StarList>(x) >= 3; });
    const auto cat = sky::sharedCatalog(path);
    std::size_t stars = 0;
    for (const auto& f : g.frames)
      if (const auto* sl = std::get_if<lk::StarList>(&f.message))
        for (const lk::StarObs& o : sl->stars) {
          ++stars;
          QCOMPARE(int(o.catalogue), int(lk::catalogue::kDevice));
          QVERIFY(o.catalogue_id >= 1 && o.catalogue_id <= cat->size());
          QCOMPARE(cat->stars[o.catalogue_id - 1].id.substr(0, 1), std::string("S"));
        }
    QVERIFY(stars > 0);
  }

  void syntheticStarsAreDefinedBeforeUse() {
    const Scenario sc = shortGroup1();
    for (const double latency : {0.0, 1.5, -1.0}) {
      SimDeviceOptions o;
      o.starLatency = std::max(latency, 0.0);
      const bool ownClock = latency < 0;  // the star sensor as a source of its own
      o.starClock.separate = ownClock;
      o.starClock.offset = 12.5;
      SimDevice dev(sc, 5, o);
      const Got g = collect(dev);
      // The simulator the device runs, mirrored: same rig, same seed, same star frames.
      Simulator mirror(dev.simulator().scenario(), 5);
      std::vector<StarFrame> truthFrames;
      ImuSample s;
      while (mirror.next(s))
        if (mirror.starFrameDue()) truthFrames.push_back(mirror.starFrame());
      std::map<std::uint32_t, Vec3> defined;
      std::size_t lists = 0, stars = 0, defs = 0, repeats = 0;
      for (const auto& f : g.frames) {
        if (const auto* d = std::get_if<lk::StarDefine>(&f.message)) {
          // From the star lists' source, on their clock.
          QCOMPARE(f.header.source_id, std::uint8_t(ownClock ? 2 : 1));
          QCOMPARE(f.header.time_base, ownClock ? lk::time_base::kDevice : lk::time_base::kSimulation);
          for (const auto& def : d->stars) {
            QVERIFY(std::abs(def.r_i.norm() - 1.0) < 1e-12);
            if (defined.count(def.id)) {
              // Announced again (every 10 s): the same direction.
              QVERIFY((defined[def.id] - def.r_i).norm() < 1e-15);
              ++repeats;
              continue;
            }
            defined[def.id] = def.r_i;
            ++defs;
          }
        }
        if (const auto* sl = std::get_if<lk::StarList>(&f.message)) {
          QVERIFY(lists < truthFrames.size());
          const StarFrame& tf = truthFrames[lists++];
          QCOMPARE(sl->stars.size(), tf.stars.size());
          for (std::size_t k = 0; k < sl->stars.size(); ++k) {
            const lk::StarObs& ob = sl->stars[k];
            ++stars;
            QCOMPARE(int(ob.catalogue), int(lk::catalogue::kDefined));
            QVERIFY2(defined.count(ob.catalogue_id), "star used before its STAR_DEFINE");
            QCOMPARE(std::int64_t(ob.catalogue_id), tf.stars[k].id);
            const Vec3 r_n = mirror.C_n_i(tf.t) * defined[ob.catalogue_id];
            QVERIFY2((r_n - tf.stars[k].r_n).norm() < 1e-12,
                     qPrintable(QString::number((r_n - tf.stars[k].r_n).norm())));
          }
        }
      }
      QCOMPARE(lists, std::size_t(40));
      QVERIFY(stars >= 40);
      QVERIFY(defs >= 3);  // a new star at least every 15 s
      QCOMPARE(dev.injected().starDefinitions, std::uint64_t(defs));
      QVERIFY(repeats >= 3);  // at 10, 20, 30 s
    }
  }

  void startUtcMovesSkyAndTai() {
    const Scenario sc = shortGroup1();
    SimDeviceOptions o;
    o.rig.startUtc = "2025-06-15T20:00:00Z";  // 6 h after the scenario's epoch
    SimDevice a(sc, 5, {}), b(sc, 5, o);
    QCOMPARE(b.simulator().scenario().epochUtc, std::string("2025-06-15T20:00:00Z"));
    auto firstSync = [](SimDevice& d) {
      const Got g = collect(d, [](const Got& x) { return countOf<lk::TimeSync>(x) > 0; });
      for (const auto& f : g.frames)
        if (const auto* ts = std::get_if<lk::TimeSync>(&f.message)) return ts->tai_ns;
      return std::int64_t(0);
    };
    const std::int64_t dt = firstSync(b) - firstSync(a);
    QVERIFY(std::llabs(dt - 6LL * 3600 * 1'000'000'000) < 1'000'000);
    // The sky turned by 6 h of Earth rotation.
    const double turned = dcmToRotvec(b.simulator().C_n_i(0) * a.simulator().C_n_i(0).transpose()).norm();
    QVERIFY(std::abs(turned - std::fmod(wgs84::kWie * 6 * 3600, 2 * units::kPi)) < 1e-3 ||
            std::abs(turned - (2 * units::kPi - std::fmod(wgs84::kWie * 6 * 3600, 2 * units::kPi))) < 1e-3);
    SimDeviceOptions bad;
    bad.rig.startUtc = "2025-13-01T00:00:00Z";
    QVERIFY_THROWS_EXCEPTION(InputError, SimDevice(sc, 5, bad));
  }

  void deviceSeedIsItsOwn() {
    // The device's truth (drawn) and stars follow its seed.
    Scenario sc = shortGroup1();
    sc.truth = TruthMode::Drawn;
    SimDevice a(sc, kDefaultDeviceSeed, {}), b(sc, kDefaultDeviceSeed, {}), c(sc, sc.seed, {});
    QVERIFY(a.simulator().truth().gyroBias == b.simulator().truth().gyroBias);
    QVERIFY(a.simulator().truth().gyroBias != c.simulator().truth().gyroBias);
    const nlohmann::json j = a.truthJson();
    QCOMPARE(j["seed"].get<std::uint64_t>(), kDefaultDeviceSeed);
    QCOMPARE(j["gyro_bias_rad_s"][0].get<double>(), a.simulator().truth().gyroBias.x());
    QCOMPARE(j["rotations"].size(), std::size_t(2));
    QVERIFY(j.contains("accel_bias_ug") && j.contains("install_alpha_arcsec") && j.contains("initial_attitude_deg"));
  }
};

QTEST_GUILESS_MAIN(TstSimDevice)
#include "tst_sim_device.moc"
