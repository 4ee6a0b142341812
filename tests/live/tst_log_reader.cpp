// SPDX-License-Identifier: GPL-3.0-or-later
// Device logs (issue 11, item 1): the documented text formats, the KF-GINS and PSINS files with no
// editing, rates integrated to increments, the column map, axis maps, clock pairs, errors that
// name file:line:column and the field, and logs -> recording -> the same pipeline as replay.
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <fstream>

#include "error.h"
#include "logs/log_reader.h"
#include "receiver/live_pipeline.h"
#include "receiver/recording.h"

using namespace starcal;
using namespace starcal::live;

namespace {
std::string write(const QTemporaryDir& d, const std::string& name, const std::string& text) {
  const std::string p = d.filePath(QString::fromStdString(name)).toStdString();
  std::ofstream(p) << text;
  return p;
}

/// The message of the InputError fn throws ("" when it does not).
template <class F>
std::string errorOf(F fn) {
  try {
    fn();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

class TstLogReader : public QObject {
  Q_OBJECT
 private slots:
  void kfGinsWithoutEditing();
  void psinsCsvWithoutEditing();
  void headerRatesAndUnits();
  void columnMap();
  void axisMaps();
  void starLog();
  void attitudeLog();
  void clockLog();
  void errorsNameFileLineColumn();
  void importReplays();
  void weekRolloverAndEmptyFrames();
};

void TstLogReader::kfGinsWithoutEditing() {
  QTemporaryDir d;
  // KF-GINS: GPS seconds of week, dtheta (rad), dv (m/s), forward-right-down.
  const std::string p = write(d, "imu.txt",
                              "356000.010  1.0e-6  2.0e-6  3.0e-6  0.001  0.002 -0.098\n"
                              "356000.020  1.0e-6  2.0e-6  3.0e-6  0.001  0.002 -0.098\n"
                              "356000.030  1.0e-6  2.0e-6  3.0e-6  0.001  0.002 -0.098\n");
  const ImuLog log = readImuLog(p);
  QCOMPARE(log.format, std::string("kf-gins"));
  QCOMPARE(log.samples.size(), std::size_t(3));
  QCOMPARE(log.samples[0].t_ns, 356000010000000LL);  // exact
  QCOMPARE(log.periodNs, 10000000LL);
  // FRD -> m (right, forward, up): m = (dev_y, dev_x, -dev_z).
  QVERIFY((log.samples[1].dtheta - Vec3(2e-6, 1e-6, -3e-6)).norm() < 1e-18);
  QVERIFY((log.samples[1].dvel - Vec3(0.002, 0.001, 0.098)).norm() < 1e-15);
}

void TstLogReader::psinsCsvWithoutEditing() {
  QTemporaryDir d;
  const std::string p = write(d, "imu.csv",
                              "1e-6,2e-6,3e-6,0.001,0.002,0.098,0.01\n"
                              "1e-6,2e-6,3e-6,0.001,0.002,0.098,0.02\n"
                              "1e-6,2e-6,3e-6,0.001,0.002,0.098,0.03\n");
  const ImuLog log = readImuLog(p);
  QCOMPARE(log.format, std::string("psins"));
  QCOMPARE(log.samples[2].t_ns, 30000000LL);
  QVERIFY((log.samples[0].dtheta - Vec3(1e-6, 2e-6, 3e-6)).norm() < 1e-18);  // right-forward-up: identity
}

void TstLogReader::headerRatesAndUnits() {
  QTemporaryDir d;
  const std::string p =
      write(d, "imu.txt",
            "# a comment\n"
            "t[ms] gyro_x[deg/s] gyro_y[deg/s] gyro_z[deg/s] accel_x[g] accel_y[g] accel_z[g] status\n"
            "10 1 0 0 0 0 1 0\n"
            "20 3 0 0 0 0 1 0\n"
            "30 3 0 0 0 0 1 4\n");
  const ImuLog log = readImuLog(p);
  QVERIFY(log.rates);
  const double kD = 0.017453292519943295;
  // Trapezoid: (1 + 3) / 2 deg/s over 10 ms; the first sample over one period at its own rate.
  QVERIFY(std::abs(log.samples[0].dtheta.x() - 1 * kD * 0.01) < 1e-15);
  QVERIFY(std::abs(log.samples[1].dtheta.x() - 2 * kD * 0.01) < 1e-15);
  QVERIFY(std::abs(log.samples[2].dvel.z() - 9.80665 * 0.01) < 1e-14);
  QCOMPARE(log.samples[2].status, 4u);
}

void TstLogReader::columnMap() {
  QTemporaryDir d;
  // A vendor layout with its own header and a counter column.
  const std::string p = write(d, "vendor.csv",
                              "counter;time_us;wx;wy;wz;ax;ay;az\n"
                              "1;1000000;0.1;0;0;0;0;9.8\n"
                              "2;1010000;0.1;0;0;0;0;9.8\n");
  ImuLogOptions o;
  o.columns = "skip t[us] gyro_x[rad/s] gyro_y[rad/s] gyro_z[rad/s] accel_x[m/s^2] accel_y[m/s^2] accel_z[m/s^2]";
  const ImuLog log = readImuLog(p, o);
  QCOMPARE(log.samples.size(), std::size_t(2));
  QCOMPARE(log.samples[1].t_ns, 1010000000LL);
  QVERIFY(std::abs(log.samples[1].dtheta.x() - 0.001) < 1e-15);
}

void TstLogReader::axisMaps() {
  const Mat3 frd = parseAxisMap("frd", "--imu-axes");
  QVERIFY((frd * Vec3(1, 2, 3) - Vec3(2, 1, -3)).norm() < 1e-15);
  QVERIFY((parseAxisMap("y,x,-z", "a") - frd).norm() < 1e-15);
  QVERIFY((parseAxisMap("0,1,0, 1,0,0, 0,0,-1", "a") - frd).norm() < 1e-15);
  QVERIFY((parseAxisMap("flu", "a") * Vec3(1, 2, 3) - Vec3(-2, 1, 3)).norm() < 1e-15);
  QVERIFY(errorOf([] { parseAxisMap("x,y,-z", "--imu-axes"); }).find("mirror") != std::string::npos);
  QVERIFY(errorOf([] { parseAxisMap("x,x,z", "--imu-axes"); }).find("not a rotation") != std::string::npos);
  QVERIFY(errorOf([] { parseAxisMap("x,q,z", "--imu-axes"); }).find("--imu-axes") != std::string::npos);
}

void TstLogReader::starLog() {
  QTemporaryDir d;
  const std::string p = write(d, "stars.txt",
                              "t[s] code id u_x u_y u_z sigma[arcsec] mag\n"
                              "1.5 hr 5435 0 0 1 2 3.1\n"
                              "1.5 0 0 0.6 0 0.8 1 -\n"
                              "2.5 3 123-4567-1 0 0.6 0.8 1 5\n"
                              "3.5 - - - - - - -\n");
  StarLogOptions o;
  o.axes = parseAxisMap("x,-y,-z", "--star-axes");
  const StarLog log = readStarLog(p, o);
  QCOMPARE(log.frames.size(), std::size_t(3));
  QCOMPARE(log.frames[0].stars.size(), std::size_t(2));
  QCOMPARE(log.frames[0].stars[0].code, std::uint8_t(2));
  QCOMPARE(log.frames[0].stars[0].id, 5435u);
  QVERIFY((log.frames[0].stars[0].u_s - Vec3(0, 0, -1)).norm() < 1e-15);
  QVERIFY(std::abs(log.frames[0].stars[0].sigma - 2 * 4.84813681109536e-6) < 1e-18);
  QVERIFY(std::isnan(log.frames[0].stars[1].magnitude));
  QCOMPARE(log.frames[1].stars[0].id, 12345671u);
  QVERIFY(log.frames[2].stars.empty());
  QCOMPARE(log.spots, 1u);
  QCOMPARE(log.stars, 2u);
}

void TstLogReader::attitudeLog() {
  QTemporaryDir d;
  // C_c_dev a 90 deg turn about z: q = (cos 45, 0, 0, sin 45); the tracker's axes frd against s.
  const double h = std::sqrt(0.5);
  char buf[600];
  std::snprintf(buf, sizeof buf,
                "# an attitude-output tracker\n"
                "t[ms] q_w q_x q_y q_z c_xx[arcsec2] c_xy[arcsec2] c_xz[arcsec2] c_yy[arcsec2] c_yz[arcsec2] "
                "c_zz[arcsec2] frame stars\n"
                "1000 %.12f 0 0 %.12f 1 0.5 0 4 0 100 gcrs 7\n"
                "2000 %.12f 0 0 %.12f 1 0.5 0 4 0 100 simple-inertial 0\n",
                h, h, h, h);
  StarLogOptions o;
  o.axes = parseAxisMap("frd", "--star-axes");
  const StarLog log = readStarLog(write(d, "att.txt", buf), o);
  QVERIFY(log.frames.empty());
  QCOMPARE(log.attitudes.size(), std::size_t(2));
  const LogAttitude& a = log.attitudes[0];
  QCOMPARE(a.t_ns, std::int64_t(1'000'000'000));
  QCOMPARE(a.frame, std::uint8_t(1));
  QCOMPARE(a.stars, std::uint16_t(7));
  QCOMPARE(log.attitudes[1].frame, std::uint8_t(0));
  // C_c_s = C_c_dev C_dev_s with v_s = A v_dev (A = frd: y, x, -z).
  const Mat3 A = *o.axes;
  const Mat3 C_c_dev = Quat(h, 0, 0, h).toRotationMatrix();
  QVERIFY((a.q_c_s.toRotationMatrix() - C_c_dev * A.transpose()).norm() < 1e-12);
  // The covariance turns with the axes: cov_s = A cov_dev A^T.
  const double as2 = std::pow(4.84813681109536e-6, 2);
  Mat3 cdev;
  cdev << 1, 0.5, 0, 0.5, 4, 0, 0, 0, 100;
  QVERIFY((a.cov - A * (cdev * as2) * A.transpose()).norm() < 1e-6 * as2);
  QVERIFY(std::abs(a.cov(0, 0) - 4 * as2) < 1e-9 * as2);  // s_x = dev_y
  // Sigmas per axis instead of a covariance.
  const StarLog s2 = readStarLog(
      write(d, "att2.txt", "t[s] q_w q_x q_y q_z sigma_x[arcsec] sigma_y[arcsec] sigma_z[arcsec]\n1 1 0 0 0 1 2 20\n"));
  QVERIFY(std::abs(s2.attitudes[0].cov(2, 2) - 400 * as2) < 1e-9 * as2);
  QCOMPARE(s2.attitudes[0].frame, std::uint8_t(1));  // GCRS by default
  // Errors name file:line:column and what was expected.
  const std::string hdr = "t[s] q_w q_x q_y q_z sigma_x[arcsec] sigma_y[arcsec] sigma_z[arcsec]\n";
  const std::string e1 = errorOf([&] { readStarLog(write(d, "e1.txt", hdr + "1 1 0 0 0.01 1 1 1\n")); });
  QVERIFY2(e1.find("e1.txt:2:3: expected a unit quaternion") != std::string::npos, e1.c_str());
  const std::string e2 = errorOf([&] {
    readStarLog(write(d, "e2.txt",
                      "t[s] q_w q_x q_y q_z c_xx[rad2] c_xy[rad2] c_xz[rad2] c_yy[rad2] c_yz[rad2] c_zz[rad2]\n1 1 0 0 "
                      "0 1e-10 2e-10 0 1e-10 0 1e-10\n"));
  });
  QVERIFY2(e2.find("e2.txt:2:") != std::string::npos && e2.find("positive-definite") != std::string::npos, e2.c_str());
  const std::string e3 = errorOf([&] { readStarLog(write(d, "e3.txt", "t[s] q_w q_x q_y q_z\n1 1 0 0 0\n")); });
  QVERIFY2(e3.find("e3.txt:1:1: expected the attitude's covariance") != std::string::npos, e3.c_str());
  const std::string e4 = errorOf([&] { readStarLog(write(d, "e4.txt", hdr + "2 1 0 0 0 1 1 1\n1 1 0 0 0 1 1 1\n")); });
  QVERIFY2(e4.find("e4.txt:3:1: expected a time after the previous record's") != std::string::npos, e4.c_str());
  const std::string e5 = errorOf(
      [&] { readStarLog(write(d, "e5.txt", hdr.substr(0, hdr.size() - 1) + " frame\n1 1 0 0 0 1 1 1 itrs\n")); });
  QVERIFY2(e5.find("e5.txt:2:") != std::string::npos && e5.find("expected the frame gcrs") != std::string::npos,
           e5.c_str());
  const std::string e6 = errorOf([&] {
    readStarLog(write(d, "e6.txt", "t[s] q_w q_x q_y q_z sigma_x[arcsec] sigma_y[arcsec] sigma_z[arcsec] u_x\n"));
  });
  QVERIFY2(e6.find("e6.txt:1:") != std::string::npos && e6.find("expected an attitude column") != std::string::npos,
           e6.c_str());
}

void TstLogReader::clockLog() {
  QTemporaryDir d;
  const std::string p = write(d, "sync.txt",
                              "device[s] utc[iso] accuracy[us] clock\n"
                              "100 2017-01-01T00:00:00Z 1 both\n"
                              "101 2017-01-01T00:00:01Z 1 stars\n");
  const ClockLog log = readClockLog(p);
  QCOMPARE(log.pairs.size(), std::size_t(2));
  // 2017-01-01 UTC = 1483228800 s after 1970; TAI - UTC = 37 s from that day on.
  QCOMPARE(log.pairs[0].tai_ns, (1483228800LL + 37) * 1000000000LL);
  QCOMPARE(log.pairs[0].accuracy_ns, 1000u);
  QVERIFY(log.pairs[1].clock == ClockPair::Clock::Stars);
  const std::string g = write(d, "gps.txt", "device[ms] gps[s]\n5 10.5\n");
  QCOMPARE(readClockLog(g).pairs[0].tai_ns, 10500000000LL + kGpsToTaiNs);
}

void TstLogReader::errorsNameFileLineColumn() {
  QTemporaryDir d;
  const std::string p = write(d, "bad.txt",
                              "t[s] dtheta_x[rad] dtheta_y[rad] dtheta_z[rad] dv_x[m/s] dv_y[m/s] dv_z[m/s]\n"
                              "0.01 0 0 0 0 0 0\n"
                              "0.02 0 0 x 0 0 0\n");
  const std::string e = errorOf([&] { readImuLog(p); });
  QVERIFY2(e.find(p + ":3:10: expected a number") != std::string::npos, e.c_str());
  const std::string u =
      write(d, "unit.txt", "t[min] dtheta_x[rad] dtheta_y[rad] dtheta_z[rad] dv_x[m/s] dv_y[m/s] dv_z[m/s]\n");
  QVERIFY(errorOf([&] { readImuLog(u); }).find(u + ":1:1: expected the time unit") != std::string::npos);
  const std::string b = write(d, "back.txt",
                              "t[s] dtheta_x[rad] dtheta_y[rad] dtheta_z[rad] dv_x[m/s] dv_y[m/s] dv_z[m/s]\n"
                              "0.02 0 0 0 0 0 0\n0.01 0 0 0 0 0 0\n");
  QVERIFY(errorOf([&] { readImuLog(b); }).find(b + ":3:1: expected a time after") != std::string::npos);
  const std::string s = write(d, "s.txt", "t[s] code id u_x u_y u_z\n1 7 3 0 0 1\n");
  QVERIFY(errorOf([&] { readStarLog(s); }).find(s + ":2:3: expected the catalogue code") != std::string::npos);
  const std::string n = write(d, "n.txt", "t[s] u_x u_y u_z\n1 0 0 2\n");
  QVERIFY(errorOf([&] { readStarLog(n); }).find(n + ":2:3: expected a unit vector") != std::string::npos);
  const std::string c = write(d, "c.txt", "device[s] tai[s]\n1 x\n");
  QVERIFY(errorOf([&] { readClockLog(c); }).find(c + ":2:3: expected the tai time") != std::string::npos);
  QVERIFY(errorOf([&] { readImuLog(d.filePath("none.txt").toStdString()); }).find("cannot open") != std::string::npos);
}

void TstLogReader::importReplays() {
  // 30 s static, level, heading 0, with stars of code 2 from the sky reference's own catalogue:
  // the session imports, and its recording replays to the same estimate as the records applied
  // directly.
  QTemporaryDir d;
  std::string imu = "t[s] dtheta_x[rad] dtheta_y[rad] dtheta_z[rad] dv_x[m/s] dv_y[m/s] dv_z[m/s]\n";
  const double g = 9.79, wie = 7.292115e-5, lat = 34.2 * 0.017453292519943295;
  char buf[200];
  for (int k = 1; k <= 3000; ++k) {
    std::snprintf(buf, sizeof buf, "%.2f 0 %.12e %.12e 0 0 %.9f\n", k * 0.01, wie * std::cos(lat) * 0.01,
                  wie * std::sin(lat) * 0.01, g * 0.01);
    imu += buf;
  }
  const std::string ip = write(d, "imu.txt", imu);
  const std::string sp = write(
      d, "stars.txt", "t[s] code id u_x u_y u_z sigma[arcsec] mag\n1.0 0 0 0 0 1 1 4\n2.0 0 0 0 0.01 0.99995 1 4\n");
  const std::string cp = write(d, "sync.txt", "device[s] tai[s]\n0 1750000000\n10 1750000010\n20 1750000020\n");
  ImportOptions o;
  o.imuFile = ip;
  o.starFile = sp;
  o.syncFile = cp;
  const Scenario sc = Scenario::preset("sky-wide");
  const ImportedSession s = importLogs(o, sc);
  QCOMPARE(s.summary.imuSamples, 3000u);
  QCOMPARE(s.summary.spots, 2u);
  QCOMPARE(s.summary.clockPairs, 3u);
  QVERIFY(s.header.contains("import"));
  const std::string rec = d.filePath("s.scr").toStdString();
  importLogsToRecording(o, sc, rec);
  QVERIFY(!errorOf([&] { importLogsToRecording(o, sc, rec); }).empty());  // never overwritten
  LivePipeline a(s.header), b(RecordingReader(rec).header());
  for (const Record& r : s.records) a.apply(r);
  RecordingReader rd(rec);
  Record r;
  while (rd.next(r)) b.apply(r);
  a.finish();
  b.finish();
  QCOMPARE(a.session().counters().imu_samples, 3000u);
  QCOMPARE(a.session().counters().stars_unidentified, 2u);
  QCOMPARE(a.session().counters().time_sync_frames, 3u);
  QCOMPARE(a.summaryJson().dump(), b.summaryJson().dump());
  // An attitude log imports to STAR_ATTITUDE frames: every record reaches the receiver.
  o.starFile = write(d, "att.txt",
                     "t[s] q_w q_x q_y q_z sigma_x[arcsec] sigma_y[arcsec] sigma_z[arcsec]\n1 1 0 0 0 1 1 10\n2 1 0 0 "
                     "0 1 1 10\n3 1 0 0 0 1 1 10\n");
  const ImportedSession sa = importLogs(o, sc);
  QCOMPARE(sa.summary.attitudes, 3u);
  QCOMPARE(sa.summary.starFrames, 0u);
  QCOMPARE(sa.header["import"]["attitudes"].get<int>(), 3);
  LivePipeline c(sa.header);
  for (const Record& rr : sa.records) c.apply(rr);
  c.finish();
  QCOMPARE(c.session().counters().attitude_frames, 3u);
}

void TstLogReader::weekRolloverAndEmptyFrames() {
  // Issue 22: a KF-GINS file counts GPS seconds of the week; at Saturday/Sunday midnight GPS it
  // falls back from 604799.99 to 0. The samples go on a week later (before: "expected a time after
  // the previous sample's"), and so do the star and clock logs on that clock.
  QTemporaryDir d;
  std::string imu;
  char buf[200];
  for (int k = -300; k < 300; ++k) {
    const long long c = (604800LL * 100 + k) % (604800LL * 100);  // centiseconds of the week
    std::snprintf(buf, sizeof buf, "%lld.%02lld 0 0 0 0 0 -0.0979\n", c / 100, c % 100);
    imu += buf;
  }
  const ImuLog log = readImuLog(write(d, "kf.txt", imu));
  QCOMPARE(log.format, std::string("kf-gins"));
  QCOMPARE(log.weekRollovers, 1);
  QCOMPARE(log.samples.front().t_ns, 604797LL * 1'000'000'000LL);
  QCOMPARE(log.samples.back().t_ns, 604802990LL * 1'000'000LL);
  for (std::size_t k = 1; k < log.samples.size(); ++k)
    QCOMPARE(log.samples[k].t_ns - log.samples[k - 1].t_ns, 10'000'000LL);
  const StarLog st =
      readStarLog(write(d, "st.txt", "t[s] code id u_x u_y u_z\n604799.0 - - - - -\n0.0 - - - - -\n1.0 0 0 0 0 1\n"));
  QCOMPARE(st.weekRollovers, 1);
  QCOMPARE(st.frames.back().t_ns, 604801LL * 1'000'000'000LL);
  const ClockLog cl = readClockLog(write(d, "sy.txt", "device[s] gps[s]\n604799 1433116799\n0 1433116800\n"));
  QCOMPARE(cl.weekRollovers, 1);
  QCOMPARE(cl.pairs.back().device_ns, 604800LL * 1'000'000'000LL);
  // Frames of '-' lines are counted as empty star frames (summary counters.empty_star_frames; it
  // stayed 0 for a receiver before).
  ImportOptions o;
  o.imuFile = write(d, "imu.txt", imu);
  o.starFile = write(d, "st2.txt",
                     "t[s] code id u_x u_y u_z\n604798.5 - - - - -\n604799.5 - - - - -\n0.5 - - - - -\n1.5 0 0 "
                     "0.01 0 0.99995\n");
  const ImportedSession s = importLogs(o, Scenario::preset("sky-wide"));
  QCOMPARE(s.summary.weekRollovers, 2);
  LivePipeline p(s.header);
  for (const Record& r : s.records) p.apply(r);
  p.finish();
  QCOMPARE(p.feeder().result().emptyStarFrames, std::uint64_t(3));
  QCOMPARE(p.summaryJson()["counters"]["empty_star_frames"].get<int>(), 3);
}

QTEST_GUILESS_MAIN(TstLogReader)
#include "tst_log_reader.moc"
