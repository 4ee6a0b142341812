// SPDX-License-Identifier: GPL-3.0-or-later
// The driver's session (core/table/table_session.h) without a socket: this test plays the
// controller, reading the lines the session writes and answering them. Polling, the limits the
// session never commands beyond, what it does on each fault state and interlock answer, a refusal,
// a malformed reply, a reply that never comes, the emergency stop and waitSettled.
#include <QtTest>

#include <cmath>

#include "table/acutrol_codec.h"
#include "table/table_session.h"
#include "units.h"

using namespace starcal;
using namespace starcal::table;
using units::kDeg;

namespace {
constexpr std::int64_t kMs = 1'000'000;

/// The session with the default two-axis table (20 deg/s, 20 deg/s^2, -360..360 deg, settle 2 s).
struct Rig {
  TableSession s;
  std::int64_t now = 1'000 * kMs;
  explicit Rig(SessionOptions o = {}) : s(std::make_unique<AcutrolCodec>(), TableConfig::defaults(), o) {
    s.linkOpened(now);
  }
  /// The lines written since the last call.
  QStringList lines() {
    const QString out = QString::fromStdString(s.takeOutput());
    QStringList l = out.split('\n');
    if (!l.isEmpty() && l.back().isEmpty()) l.pop_back();
    return l;
  }
  void answer(const std::string& line) {
    const std::string b = line + "\n";
    s.feed(b.data(), b.size(), now);
  }
  /// A reading of both axes as the controller would answer the poll.
  static std::string reading(double p1, double r1, double p2, double r2, const char* i1 = "Closed",
                             const char* i2 = "Closed", int status = 4) {
    return acutrolNumber(p1) + ";" + acutrolNumber(r1) + ";" + acutrolNumber(p2) + ";" + acutrolNumber(r2) + ";" + i1 +
           ";" + i2 + ";" + std::to_string(status);
  }
  /// Ticks and answers the poll it sends.
  void pollWith(const std::string& reply) {
    s.tick(now);
    const QStringList l = lines();
    QVERIFY2(l.size() == 1 && l[0].startsWith(":read:pos? 1"), qPrintable(l.join(" | ")));
    answer(reply);
  }
  int count(SessionEvent::Kind k, std::vector<SessionEvent>& ev, QString* text = nullptr) {
    int n = 0;
    for (const SessionEvent& e : ev)
      if (e.kind == k) {
        ++n;
        if (text) *text = QString::fromStdString(e.text);
      }
    return n;
  }
};

bool isStopPair(const QStringList& l) {
  return l.size() == 2 && l[0] == ":mode 1,rate;:dem:rate 1,0" && l[1] == ":mode 2,rate;:dem:rate 2,0";
}
}  // namespace

class TstTableSession : public QObject {
  Q_OBJECT
 private slots:
  void pollsAndStampsReadings() {
    Rig r;
    r.pollWith(Rig::reading(10, 0, -5, 2));
    auto rd = r.s.takeReadings();
    QCOMPARE(rd.size(), std::size_t(1));
    QCOMPARE(rd[0].host_ns, r.now);
    QVERIFY(std::abs(rd[0].axes[0].position - 10 * kDeg) < 1e-15);
    QVERIFY(rd[0].moving && rd[0].remote && !rd[0].fault);
    QVERIFY(r.s.readState() && r.s.readState()->host_ns == r.now);
    // The next poll waits for its period (50 ms): this also keeps the controller's watchdog fed.
    r.now += 20 * kMs;
    r.s.tick(r.now);
    QVERIFY(r.lines().isEmpty());
    r.now += 31 * kMs;
    r.pollWith(Rig::reading(10, 0, -5, 0));
    QVERIFY(!r.s.takeReadings()[0].moving);
  }

  void requestsGoOutOneLineAtATime() {
    Rig r;
    r.pollWith(Rig::reading(0, 0, 0, 0));
    r.s.identify();
    r.s.setMode(1, AxisMode::Position);
    r.s.demandPosition(1, 90 * kDeg);
    r.s.tick(r.now);
    QCOMPARE(r.lines(), QStringList{"*idn?"});
    r.answer("StarCal,simulated table");
    QCOMPARE(QString::fromStdString(r.s.identity()), QString("StarCal,simulated table"));
    r.s.tick(r.now);
    QCOMPARE(r.lines(), QStringList{":mode 1,pos"});
    r.answer("OK");
    r.s.tick(r.now);
    QCOMPARE(r.lines(), QStringList{":dem:pos 1,90"});
    r.answer("OK");
    QVERIFY(r.s.positionDemand(1) && std::abs(*r.s.positionDemand(1) - 90 * kDeg) < 1e-15);
    r.s.demandRelative(1, -30 * kDeg);
    r.s.tick(r.now);
    QCOMPARE(r.lines(), QStringList{":dem:delta 1,-30"});
    r.answer("OK");
    QVERIFY(std::abs(*r.s.positionDemand(1) - 60 * kDeg) < 1e-12);
    auto ev = r.s.takeEvents();
    QCOMPARE(r.count(SessionEvent::Kind::Reply, ev), 4);
  }

  void neverCommandsBeyondTheLimits_data() {
    QTest::addColumn<int>("kind");
    QTest::addColumn<int>("axis");
    QTest::addColumn<double>("value");
    QTest::addColumn<double>("value2");
    QTest::addColumn<QString>("why");
    using K = TableRequest::Kind;
    QTest::newRow("position") << int(K::DemandPosition) << 1 << 361.0 << 0.0 << "outside the range [-360, 360]";
    QTest::newRow("position nan") << int(K::DemandPosition) << 1 << std::nan("") << 0.0 << "outside the range";
    QTest::newRow("relative") << int(K::DemandDelta) << 2 << 400.0 << 0.0 << "would leave the range";
    QTest::newRow("rate") << int(K::DemandRate) << 1 << -20.5 << 0.0 << "beyond the limit 20 deg/s";
    QTest::newRow("rate limit") << int(K::SetLimits) << 1 << 25.0 << 10.0 << "rate limit 25 deg/s is beyond";
    QTest::newRow("accel limit") << int(K::SetLimits) << 2 << 10.0 << 30.0 << "acceleration limit 30 deg/s^2";
    QTest::newRow("no such axis") << int(K::DemandRate) << 3 << 1.0 << 0.0 << "axis 3 is not an axis";
  }
  void neverCommandsBeyondTheLimits() {
    QFETCH(int, kind);
    QFETCH(int, axis);
    QFETCH(double, value);
    QFETCH(double, value2);
    QFETCH(QString, why);
    Rig r;
    r.pollWith(Rig::reading(0, 0, 0, 0));
    TableRequest q;
    q.kind = TableRequest::Kind(kind);
    q.axis = axis;
    q.value = value * kDeg;
    q.value2 = value2 * kDeg;
    r.s.submit(q);
    r.s.demandPosition(1, 10 * kDeg);  // queued behind it: dropped by the stop
    r.s.tick(r.now);
    // Not sent; the session stops the table instead (one line per axis) and drops the queue.
    QVERIFY2(isStopPair(r.lines()), "expected the stop lines only");
    auto ev = r.s.takeEvents();
    QString text;
    QCOMPARE(r.count(SessionEvent::Kind::Refused, ev, &text), 1);
    QVERIFY2(text.contains("not sent") && text.contains(why), qPrintable(text));
    QCOMPARE(r.count(SessionEvent::Kind::Stopped, ev), 1);
    QCOMPARE(r.s.queued(), std::size_t(0));
    // Within the limits it goes out.
    r.answer("OK");
    r.answer("OK");
    r.s.demandRate(1, 20 * kDeg);
    r.s.tick(r.now);
    QCOMPARE(r.lines(), QStringList{":dem:rate 1,20"});
  }

  void eachFaultStateStopsOnce_data() {
    QTest::addColumn<QString>("reply");
    QTest::addColumn<int>("event");
    QTest::addColumn<QString>("why");
    using K = SessionEvent::Kind;
    QTest::newRow("interlock fault") << QString::fromStdString(Rig::reading(1, 0, 0, 0, "Fault", "Closed", 4))
                                     << int(K::Fault) << "interlock fault";
    QTest::newRow("unknown answer") << QString::fromStdString(Rig::reading(1, 0, 0, 0, "Closed", "Ajar", 4))
                                    << int(K::Fault) << "does not know";
    QTest::newRow("fault bit") << QString::fromStdString(Rig::reading(1, 0, 0, 0, "Closed", "Closed", 5))
                               << int(K::Fault) << "fault bit";
    QTest::newRow("opened by itself") << QString::fromStdString(Rig::reading(1, 0, 0, 0, "Closed", "Open", 4))
                                      << int(K::InterlockOpened) << "not by this session";
  }
  void eachFaultStateStopsOnce() {
    QFETCH(QString, reply);
    QFETCH(int, event);
    QFETCH(QString, why);
    Rig r;
    r.pollWith(Rig::reading(0, 0, 0, 0));  // both closed
    QVERIFY(r.s.takeEvents().empty());
    r.s.waitSettled(r.now, 10'000 * kMs, 1e-5);
    r.now += 50 * kMs;
    r.pollWith(reply.toStdString());
    auto ev = r.s.takeEvents();
    QString text;
    QCOMPARE(r.count(SessionEvent::Kind(event), ev, &text), 1);
    QVERIFY2(text.contains(why), qPrintable(text));
    QCOMPARE(r.count(SessionEvent::Kind::Stopped, ev), 1);
    QVERIFY(isStopPair(r.lines()));
    QVERIFY(r.s.settleStatus() == SettleStatus::Failed);
    // The axis already stopped by its controller refuses the rate demand: no second stop.
    r.answer("ERR -221,\"settings conflict: the interlock of axis 1 is fault\"");
    r.answer("OK");
    ev = r.s.takeEvents();
    QCOMPARE(r.count(SessionEvent::Kind::Stopped, ev), 0);
    // The same state read again: no new stop (a stop per onset).
    r.now += 50 * kMs;
    r.pollWith(reply.toStdString());
    ev = r.s.takeEvents();
    QCOMPARE(r.count(SessionEvent::Kind::Stopped, ev), 0);
    QCOMPARE(r.s.stopsSent(), std::uint64_t(1));
  }

  void anInterlockTheSessionOpensIsNoFault() {
    Rig r;
    r.pollWith(Rig::reading(0, 0, 0, 0));
    r.s.submit([] {
      TableRequest q;
      q.kind = TableRequest::Kind::InterlockOpen;
      q.axis = 2;
      return q;
    }());
    r.s.tick(r.now);
    QCOMPARE(r.lines(), QStringList{":int:open 2"});
    r.answer("OK");
    r.now += 50 * kMs;
    r.pollWith(Rig::reading(0, 0, 0, 0, "Closed", "Open"));
    auto ev = r.s.takeEvents();
    QCOMPARE(r.count(SessionEvent::Kind::InterlockOpened, ev), 0);
    QCOMPARE(r.s.stopsSent(), std::uint64_t(0));
    // Closed again by the operator, then opened by itself: a fault.
    r.now += 50 * kMs;
    r.pollWith(Rig::reading(0, 0, 0, 0));
    r.now += 50 * kMs;
    r.pollWith(Rig::reading(0, 0, 0, 0, "Closed", "Open"));
    ev = r.s.takeEvents();
    QCOMPARE(r.count(SessionEvent::Kind::InterlockOpened, ev), 1);
  }

  void aRefusedDemandStops() {
    Rig r;
    r.pollWith(Rig::reading(0, 0, 0, 0));
    r.s.demandRate(1, 5 * kDeg);
    r.s.tick(r.now);
    QCOMPARE(r.lines(), QStringList{":dem:rate 1,5"});
    r.answer("ERR -200,\"execution error\"");
    auto ev = r.s.takeEvents();
    QString text;
    QCOMPARE(r.count(SessionEvent::Kind::Refused, ev, &text), 1);
    QVERIFY2(text.contains(":dem:rate 1,5") && text.contains("-200"), qPrintable(text));
    QCOMPARE(r.count(SessionEvent::Kind::Stopped, ev), 1);
    QVERIFY(isStopPair(r.lines()));
  }

  void aMalformedReplyIsNamedAndStops() {
    Rig r;
    r.s.tick(r.now);
    QCOMPARE(r.lines().size(), 1);
    r.answer("12;0;0;Closed;7");  // a poll answer with too few fields
    auto ev = r.s.takeEvents();
    QString text;
    QCOMPARE(r.count(SessionEvent::Kind::BadReply, ev, &text), 1);
    QVERIFY2(
        text.contains("readback") && text.contains("expected 7 answers") && text.contains("got \"12;0;0;Closed;7\""),
        qPrintable(text));
    QCOMPARE(r.s.badReplies(), std::uint64_t(1));
    QCOMPARE(r.count(SessionEvent::Kind::Stopped, ev), 1);
    QVERIFY(isStopPair(r.lines()));
    QVERIFY(!r.s.readState());
    // A line nobody asked for, and one too long: counted, named, never a crash.
    r.answer("OK");
    r.answer("OK");
    r.answer("surprise");
    r.answer(std::string(5000, 'x'));
    ev = r.s.takeEvents();
    QVERIFY(r.count(SessionEvent::Kind::BadReply, ev, &text) >= 2);
    QVERIFY(r.s.badReplies() >= 3);
  }

  void withoutAutoStopTheCallerDecides() {
    SessionOptions o;
    o.stopOnFault = false;
    Rig r(o);
    r.pollWith(Rig::reading(0, 0, 0, 0, "Fault", "Closed", 5));
    auto ev = r.s.takeEvents();
    QCOMPARE(r.count(SessionEvent::Kind::Fault, ev), 1);
    QCOMPARE(r.count(SessionEvent::Kind::Stopped, ev), 0);
    QVERIFY(r.lines().isEmpty());
  }

  void aReplyThatNeverComesIsALostLink() {
    Rig r;
    r.s.tick(r.now);
    QCOMPARE(r.lines().size(), 1);
    r.s.waitSettled(r.now, 60'000 * kMs, 1e-5);
    r.now += 999 * kMs;
    r.s.tick(r.now);
    QVERIFY(r.s.linkUp());
    r.now += 2 * kMs;
    r.s.tick(r.now);
    QVERIFY(!r.s.linkUp());
    auto ev = r.s.takeEvents();
    QCOMPARE(r.count(SessionEvent::Kind::Timeout, ev), 1);
    QVERIFY(r.s.settleStatus() == SettleStatus::Failed);
    // Nothing is sent on a lost link (the controller's watchdog stops the table, docs/table.md).
    r.s.emergencyStop(r.now);
    r.s.tick(r.now + 100 * kMs);
    QVERIFY(r.lines().isEmpty());
    r.s.linkClosed(r.now, "closed");
    r.s.linkOpened(r.now);
    r.s.tick(r.now);
    QCOMPARE(r.lines().size(), 1);  // polling again
  }

  void emergencyStopGoesAheadOfEverything() {
    Rig r;
    r.pollWith(Rig::reading(0, 0, 0, 0));
    r.s.demandRate(1, 5 * kDeg);
    r.s.tick(r.now);
    QCOMPARE(r.lines(), QStringList{":dem:rate 1,5"});  // in flight, unanswered
    r.s.demandRate(1, 10 * kDeg);
    r.s.demandRate(2, 10 * kDeg);
    r.s.emergencyStop(r.now);
    QVERIFY(isStopPair(r.lines()));
    QCOMPARE(r.s.queued(), std::size_t(0));
    r.answer("OK");  // the rate demand
    r.answer("OK");
    r.answer("OK");
    r.s.tick(r.now);
    QVERIFY(r.lines().isEmpty());  // the queued demands are gone
    auto ev = r.s.takeEvents();
    QString text;
    QCOMPARE(r.count(SessionEvent::Kind::Stopped, ev, &text), 1);
    QCOMPARE(text, QString("emergency stop"));
  }

  void waitSettledCountsTheSettleTime() {
    Rig r;
    r.pollWith(Rig::reading(0, 0, 0, 0));
    r.s.demandPosition(1, 90 * kDeg);
    r.s.tick(r.now);
    QCOMPARE(r.lines(), QStringList{":dem:pos 1,90"});
    r.s.waitSettled(r.now, 20'000 * kMs, 5 * units::kArcsec);
    r.answer("OK");
    const double tol = 5 * units::kArcsec / kDeg;
    // Moving, then at the demand but one reading 6" off (the count starts again), then held.
    double t = 0;
    auto step = [&](double p1, double w1) {
      r.now += 50 * kMs;
      t += 0.05;
      r.pollWith(Rig::reading(p1, w1, 0, 0));
    };
    for (int i = 0; i < 20; ++i) step(4.5 * i, 20);
    QVERIFY(r.s.settleStatus() == SettleStatus::Waiting);
    for (int i = 0; i < 30; ++i) step(90 + 0.5 * tol, 0);
    step(90 + 1.2 * tol, 0);
    QVERIFY(r.s.settleStatus() == SettleStatus::Waiting);
    const double since = t;
    while (r.s.settleStatus() == SettleStatus::Waiting && t < 30) step(90 - 0.5 * tol, 0);
    QVERIFY(r.s.settleStatus() == SettleStatus::Settled);
    QVERIFY2(std::abs((t - since) - 2.05) < 0.051, qPrintable(QString::number(t - since)));  // settle 2 s
    auto ev = r.s.takeEvents();
    QCOMPARE(r.count(SessionEvent::Kind::Settled, ev), 1);
    // Never settling: timed out at the deadline.
    r.s.waitSettled(r.now, 500 * kMs, 5 * units::kArcsec);
    for (int i = 0; i < 12; ++i) step(80, 0);
    QVERIFY(r.s.settleStatus() == SettleStatus::TimedOut);
    ev = r.s.takeEvents();
    QCOMPARE(r.count(SessionEvent::Kind::SettleTimeout, ev), 1);
  }
};

QTEST_APPLESS_MAIN(TstTableSession)
#include "tst_table_session.moc"
