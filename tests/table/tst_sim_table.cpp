// SPDX-License-Identifier: GPL-3.0-or-later
// The simulated table (core/simdevice/sim_table.h) driven by the real driver session in process:
// the rate and acceleration limits of a move, the settle time, position noise, the interlock, the
// host watchdog (500 ms), and each injected fault (interlock opens, command refused, link drops,
// overshoot) with the table at rate zero within 1 s. Simulated time runs as fast as the CPU: the
// loop's clock is the test's, 5 ms a step.
#include <QtTest>

#include <cmath>

#include "scenario.h"
#include "simdevice/sim_device.h"
#include "simdevice/sim_table.h"
#include "table/acutrol_codec.h"
#include "table/table_session.h"
#include "units.h"

using namespace starcal;
using namespace starcal::table;
using starcal::live::SimTable;
using starcal::live::SimTableFault;
using starcal::live::SimTableOptions;
using units::kArcsec;
using units::kDeg;

namespace {
constexpr std::int64_t kMs = 1'000'000;
constexpr double kStep = 0.005;  // s per loop step (sim time = wall time here)

/// The session and the simulated table on one loop: lines go from one to the other each step.
struct Loop {
  SimTable table;
  TableSession s;
  double t = 0.0;
  bool linkUp = true, talking = true;  // talking: the host still sends (false: a crashed host)
  std::vector<SessionEvent> events;
  std::vector<TableReading> readings;
  std::vector<MotionPiece> pieces;
  explicit Loop(SimTableOptions o) : table(std::move(o)), s(std::make_unique<AcutrolCodec>(), TableConfig::defaults()) {
    table.begin(Mat3::Identity(), 0.0);
    table.clientConnected(ns());
    s.linkOpened(ns());
  }
  std::int64_t ns() const { return 1'000'000'000 + static_cast<std::int64_t>(std::llround(t * 1e9)); }
  void step() {
    if (linkUp && talking) {
      s.tick(ns());
      const std::string out = s.takeOutput();
      std::size_t at = 0;
      for (std::size_t nl; (nl = out.find('\n', at)) != std::string::npos; at = nl + 1) {
        const std::string reply = table.command(out.substr(at, nl - at), ns()) + "\n";
        s.feed(reply.data(), reply.size(), ns());
      }
    }
    t += kStep;
    table.setWall(ns());
    pieces.clear();
    table.advanceTo(t, pieces);
    table.poll(ns());
    if (linkUp && table.dropLink()) {
      linkUp = false;
      table.clientGone(ns());
      s.linkClosed(ns(), "the table closed the link");
    }
    for (auto& e : s.takeEvents()) events.push_back(e);
    for (auto& r : s.takeReadings()) readings.push_back(r);
  }
  void run(double seconds) {
    const double end = t + seconds;
    while (t < end - 1e-9) step();
  }
  /// Runs until the session's wait ends (or the time is up); the status.
  SettleStatus settle(double timeout) {
    s.waitSettled(ns(), static_cast<std::int64_t>(timeout * 1e9), 3 * TableConfig::defaults().accuracy);
    const double end = t + timeout + 0.1;
    while (t < end && s.settleStatus() == SettleStatus::Waiting) step();
    return s.settleStatus();
  }
  /// Events of a kind (Refused: not counting the stop lines an axis with an open interlock refuses).
  int count(SessionEvent::Kind k) const {
    int n = 0;
    for (const auto& e : events)
      n += e.kind == k && !(k == SessionEvent::Kind::Refused && e.request.kind == TableRequest::Kind::Stop);
    return n;
  }
  /// The first time the table is at rest (every axis at rate zero) at or after t0, or -1.
  double restAfter(double t0, double limit) {
    while (t < t0 + limit) {
      if (table.atRest()) return t;
      step();
    }
    return table.atRest() ? t : -1.0;
  }
  /// Interlocks closed, axis 1 in position mode.
  void ready() {
    for (int ch : {1, 2}) {
      TableRequest r;
      r.kind = TableRequest::Kind::InterlockClose;
      r.axis = ch;
      s.submit(r);
    }
    s.setMode(1, AxisMode::Position);
    s.setMode(2, AxisMode::Position);
    run(0.2);
  }
};

SimTableOptions options(std::vector<SimTableFault> faults = {}) {
  SimTableOptions o;
  o.faults = std::move(faults);
  return o;
}
}  // namespace

class TstSimTable : public QObject {
  Q_OBJECT
 private slots:
  void aMoveWithinTheLimitsSettlesAtItsDemand() {
    Loop L(options());
    L.ready();
    QCOMPARE(L.count(SessionEvent::Kind::Refused), 0);
    const double t0 = L.t;
    L.s.demandPosition(1, 90 * kDeg);
    QVERIFY(L.settle(30) == SettleStatus::Settled);
    // 90 deg at 20 deg/s and 20 deg/s^2: 1 s up, 3.5 s at the rate, 1 s down, then the settle
    // onto the demand (2 s); the readings' rate never beyond 20 deg/s (plus their noise).
    const double took = L.t - t0;
    QVERIFY2(took > 5.5 + 2.0 && took < 5.5 + 2.0 + 0.5, qPrintable(QString::number(took)));
    qInfo("90 deg move: settled after %.3f s", took);
    double maxRate = 0;
    for (const auto& r : L.readings) maxRate = std::max(maxRate, std::abs(r.axes[0].rate));
    QVERIFY2(maxRate < 20 * kDeg + 20 * kArcsec && maxRate > 19.9 * kDeg, qPrintable(QString::number(maxRate / kDeg)));
    // Position noise on the readings (0.2"), the servo within its accuracy of the demand.
    const double p = L.s.readState()->axes[0].position;
    QVERIFY2(std::abs(p - 90 * kDeg) < 3 * 2 * kArcsec, qPrintable(QString::number((p / kDeg - 90) * 3600)));
    double m = 0, m2 = 0;
    const int n = 40;
    for (int i = 0; i < n; ++i) {
      L.run(0.05);
      const double d = (L.s.readState()->axes[0].position - L.table.positions()[0]) / kArcsec;
      m += d;
      m2 += d * d;
    }
    const double sd = std::sqrt(m2 / n - (m / n) * (m / n));
    QVERIFY2(sd > 0.1 && sd < 0.35, qPrintable(QString::number(sd)));
    qInfo("held at %.3f\" from the demand; reading noise %.3f\" (40 readings)", (p / kDeg - 90) * 3600, sd);
    // Held (the servo's last exponential tail is far below a reading's noise).
    QVERIFY(std::abs(L.table.report()["final"][0]["rate_deg_s"].get<double>()) < 1e-3);
    QCOMPARE(L.table.report()["watchdog_trips"].get<int>(), 0);  // the session's polls fed it
  }

  void theInterlockMustBeClosed() {
    Loop L(options());
    L.s.setMode(1, AxisMode::Position);  // interlocks open at power-on
    L.run(0.1);
    QCOMPARE(L.count(SessionEvent::Kind::Refused), 1);
    QCOMPARE(L.count(SessionEvent::Kind::Stopped), 1);  // the session stops on a refusal
    QVERIFY(L.table.atRest());
  }

  void theDeviceFollowsTheTable() {
    // The simulated device with the table as its motion: its true attitude is the table's
    // kinematics at the positions the table reached (both axes turning at once), not the plan's.
    SimTableOptions o = options();
    o.interlockClosed = true;
    SimTable table(o);
    live::SimDeviceOptions dopt;
    dopt.motion = &table;
    live::SimDevice dev(Scenario::preset("paper-group1"), 5, dopt);
    QVERIFY(std::isinf(dev.duration()));
    const Mat3 home = dev.simulator().trueAttitude();
    QCOMPARE(QString::fromStdString(table.command(":mode 1,pos;:mode 2,pos;:dem:pos 1,90;:dem:pos 2,-30", 1)),
             QString("OK"));
    std::vector<live::OutFrame> frames;
    while (table.time() < 12.0 && dev.next(frames)) frames.clear();
    QVERIFY(std::abs(table.positions()[0] - 90 * kDeg) < 5 * kArcsec);
    QVERIFY(std::abs(table.positions()[1] + 30 * kDeg) < 5 * kArcsec);
    const Mat3 want = TableConfig::defaults().attitude(home, table.positions());
    const Mat3 got = dev.simulator().trueAttitude();
    const double err = (want.transpose() * got - Mat3::Identity()).cwiseAbs().maxCoeff();
    QVERIFY2(err < 1e-6, qPrintable(QString::number(err / kArcsec) + " arcsec"));
    qInfo("device attitude against the table's kinematics after 90 and -30 deg: %.2e\"", err / kArcsec);
    // And it did turn: 90 deg about z then -30 about y is far from home.
    QVERIFY((home.transpose() * got - Mat3::Identity()).cwiseAbs().maxCoeff() > 0.5);
  }

  void oneReplyLinePerCommandLine() {
    Loop L(options());
    const std::int64_t t = L.ns();
    // A '?' on a command that is no query is refused before it does anything (fuzz_table's finding).
    const std::string r = L.table.command(":int:close? 1", t);
    QVERIFY2(r.rfind("ERR -113", 0) == 0, r.c_str());
    QCOMPARE(QString::fromStdString(L.table.command(":interlock? 1", t)), QString("Open"));
    QCOMPARE(QString::fromStdString(L.table.command(":int:close 1;:int:close 2", t)), QString("OK"));
    QCOMPARE(QString::fromStdString(L.table.command(":interlock? 1;:interlock? 2;*stb?", t)),
             QString("Closed;Closed;0"));
    // A bad command mid-line: the ones before it stand, the reply is its error.
    const std::string e = L.table.command(":mode 1,pos;:bogus 1;:mode 2,pos", t);
    QVERIFY2(e.rfind("ERR -113", 0) == 0 && e.find("bogus") != std::string::npos, e.c_str());
    QCOMPARE(QString::fromStdString(L.table.command(":mode? 1;:mode? 2", t)), QString("Position;Off"));
  }

  void theWatchdogStopsATableItsHostLeft() {
    Loop L(options());
    L.ready();
    L.s.setMode(1, AxisMode::Rate);
    L.s.demandRate(1, 20 * kDeg);
    L.run(2.0);
    QVERIFY(!L.table.atRest());
    // The host crashes: no command, no query. 500 ms later the table stops by itself.
    L.talking = false;
    const double gone = L.t;
    L.run(0.45);
    QCOMPARE(L.table.report()["watchdog_trips"].get<int>(), 0);
    QVERIFY(!L.table.atRest());
    const double rest = L.restAfter(gone, 2.0);
    QVERIFY2(rest > 0 && rest - gone < 1.0, qPrintable(QString::number(rest - gone)));
    qInfo("watchdog: at rest %.3f s after the host's last line", rest - gone);
    QCOMPARE(L.table.report()["watchdog_trips"].get<int>(), 1);
    QCOMPARE(QString::fromStdString(L.table.report()["final"][0]["interlock"].get<std::string>()), QString("Fault"));
  }

  void anInterlockOpeningMidTurnStopsTheTable() {
    Loop L(options({live::parseSimTableFault("interlock@move1")}));
    L.ready();
    L.s.demandPosition(1, 90 * kDeg);
    double at = -1;
    while (L.t < 10 && at < 0) {
      L.step();
      if (!L.table.report()["faults"].empty()) at = L.t;
    }
    QVERIFY(at > 0);
    const double rest = L.restAfter(at, 2.0);
    QVERIFY2(rest > 0 && rest - at < 1.0, qPrintable(QString::number(rest - at)));
    qInfo("interlock mid-turn: at rest %.3f s after it opened", rest - at);
    L.run(0.2);
    QCOMPARE(L.count(SessionEvent::Kind::Fault), 1);
    QVERIFY(L.count(SessionEvent::Kind::Stopped) >= 1);
    QVERIFY(std::abs(L.table.positions()[0]) < 90 * kDeg - 1 * kDeg);  // stopped mid-turn
  }

  void aRefusedCommandStopsTheTable() {
    Loop L(options({live::parseSimTableFault("refuse@move1")}));
    L.ready();
    L.s.setMode(2, AxisMode::Rate);
    L.s.demandRate(2, 10 * kDeg);
    L.s.demandPosition(1, 90 * kDeg);
    L.run(3.0);  // halfway through move 1 the next demand is refused
    L.s.demandPosition(1, 45 * kDeg);
    const double t0 = L.t;
    L.run(0.1);
    QCOMPARE(L.count(SessionEvent::Kind::Refused), 1);
    QCOMPARE(L.count(SessionEvent::Kind::Stopped), 1);
    // A commanded stop decelerates at the table's acceleration limit: from 20 deg/s at 20 deg/s^2
    // that alone is 1 s (docs/table.md, "The emergency stop and the 1 s").
    const double rest = L.restAfter(t0, 2.0);
    QVERIFY2(rest > 0 && rest - t0 < 20.0 / 20.0 + 0.05, qPrintable(QString::number(rest - t0)));
    qInfo("refused command: at rest %.3f s after the demand", rest - t0);
  }

  void aDroppedLinkEndsAtRest() {
    Loop L(options({live::parseSimTableFault("drop@move1")}));
    L.ready();
    L.s.demandPosition(1, 90 * kDeg);
    double at = -1;
    while (L.t < 10 && at < 0) {
      L.step();
      if (!L.linkUp) at = L.t;
    }
    QVERIFY(at > 0);
    QCOMPARE(L.count(SessionEvent::Kind::LinkLost), 1);
    // The session can command nothing: the table's watchdog stops it (500 ms) and it comes to
    // rest within 1 s of the drop.
    const double rest = L.restAfter(at, 2.0);
    QVERIFY2(rest > 0 && rest - at < 1.0, qPrintable(QString::number(rest - at)));
    qInfo("link drop: at rest %.3f s after it", rest - at);
    QCOMPARE(L.table.report()["watchdog_trips"].get<int>(), 1);
  }

  void anOvershootIsSeenAndSettlesBack() {
    Loop L(options({live::parseSimTableFault("overshoot@move1")}));
    L.ready();
    L.s.demandPosition(1, 30 * kDeg);
    QVERIFY(L.settle(30) == SettleStatus::Settled);
    double most = 0;
    for (const auto& r : L.readings) most = std::max(most, r.axes[0].position);
    QVERIFY2(most > 31.9 * kDeg && most < 32.1 * kDeg, qPrintable(QString::number(most / kDeg)));  // 2 deg past
    QVERIFY(std::abs(L.s.readState()->axes[0].position - 30 * kDeg) < 6 * kArcsec);
  }
};

QTEST_APPLESS_MAIN(TstSimTable)
#include "tst_sim_table.moc"
