// SPDX-License-Identifier: GPL-3.0-or-later
// The ACUTROL-style codec (core/table/acutrol_codec.h, docs/table.md): the command lines the
// driver writes, the meaning of every reply (each interlock answer and status bit), malformed
// replies named with what was expected, and the command-line parser the simulated table runs.
#include <QtTest>

#include <cmath>

#include <nlohmann/json.hpp>

#include "error.h"
#include "table/acutrol_codec.h"
#include "table/table_config.h"
#include "units.h"

using namespace starcal;
using namespace starcal::table;
using units::kDeg;

namespace {
TableRequest rq(TableRequest::Kind k, int axis = 1, double v = 0, AxisMode m = AxisMode::Position, double v2 = 0) {
  TableRequest r;
  r.kind = k;
  r.axis = axis;
  r.value = v;
  r.value2 = v2;
  r.mode = m;
  return r;
}
TableRequest poll2() {
  TableRequest r = rq(TableRequest::Kind::Poll);
  r.axes = {1, 2};
  return r;
}
QString q(const std::string& s) { return QString::fromStdString(s); }
}  // namespace

class TstTableCodec : public QObject {
  Q_OBJECT
 private slots:
  void encodesTheIssuesCommands() {
    const AcutrolCodec c;
    using K = TableRequest::Kind;
    QCOMPARE(q(c.encode(rq(K::SetMode, 1, 0, AxisMode::Position))), QString(":mode 1,pos"));
    QCOMPARE(q(c.encode(rq(K::SetMode, 2, 0, AxisMode::Rate))), QString(":mode 2,rate"));
    QCOMPARE(q(c.encode(rq(K::SetMode, 2, 0, AxisMode::Off))), QString(":mode:off 2"));
    QCOMPARE(q(c.encode(rq(K::DemandPosition, 1, 90 * kDeg))), QString(":dem:pos 1,90"));
    QCOMPARE(q(c.encode(rq(K::DemandDelta, 2, -12.5 * kDeg))), QString(":dem:delta 2,-12.5"));
    QCOMPARE(q(c.encode(rq(K::DemandRate, 1, -5 * kDeg))), QString(":dem:rate 1,-5"));
    QCOMPARE(q(c.encode(rq(K::QueryLimits, 1))), QString(":limit:absolute? 1"));
    QCOMPARE(q(c.encode(rq(K::InterlockClose, 1))), QString(":int:close 1"));
    QCOMPARE(q(c.encode(rq(K::InterlockOpen, 2))), QString(":int:open 2"));
    QCOMPARE(q(c.encode(rq(K::Stop, 2))), QString(":mode 2,rate;:dem:rate 2,0"));
    QCOMPARE(q(c.encode(rq(K::SetLimits, 1, 10 * kDeg, AxisMode::Position, 5 * kDeg))),
             QString(":lim:rate pos,1,10;:lim:acc pos,1,5"));
    QCOMPARE(q(c.encode(poll2())),
             QString(":read:pos? 1;rate? 1;:read:pos? 2;rate? 2;:interlock? 1;:interlock? 2;*stb?"));
    QCOMPARE(q(c.encode(rq(K::Identify))), QString("*idn?"));
    // Never "nan" or "inf" on the wire.
    QCOMPARE(q(c.encode(rq(K::DemandRate, 1, std::nan("")))), QString(":dem:rate 1,0"));
  }

  void readsAReading() {
    const AcutrolCodec c;
    const TableReply r = c.decode(poll2(), "90.5;-1.25;-10;0;Closed;Open;4");
    QVERIFY2(r.ok, r.text.c_str());
    QVERIFY(r.reading);
    QCOMPARE(r.reading->axes.size(), std::size_t(2));
    QVERIFY(std::abs(r.reading->axes[0].position - 90.5 * kDeg) < 1e-15);
    QVERIFY(std::abs(r.reading->axes[0].rate + 1.25 * kDeg) < 1e-15);
    QVERIFY(std::abs(r.reading->axes[1].position + 10 * kDeg) < 1e-15);
    QVERIFY(r.reading->axes[0].interlock == Interlock::Closed);
    QVERIFY(r.reading->axes[1].interlock == Interlock::Open);
    QVERIFY(r.reading->remote && !r.reading->fault);
    QCOMPARE(int(r.reading->status), 4);
  }

  void everyInterlockAnswerAndStatusBit_data() {
    QTest::addColumn<QString>("answer");
    QTest::addColumn<int>("state");
    QTest::newRow("Closed") << "Closed" << int(Interlock::Closed);
    QTest::newRow("closed") << "closed" << int(Interlock::Closed);
    QTest::newRow("Open") << "Open" << int(Interlock::Open);
    QTest::newRow("OPEN") << "OPEN" << int(Interlock::Open);
    QTest::newRow("Fault") << "Fault" << int(Interlock::Fault);
    QTest::newRow("garbage") << "Ajar" << int(Interlock::Unknown);
    QTest::newRow("empty") << "" << int(Interlock::Unknown);
  }
  void everyInterlockAnswerAndStatusBit() {
    QFETCH(QString, answer);
    QFETCH(int, state);
    const AcutrolCodec c;
    TableRequest p = rq(TableRequest::Kind::Poll);
    p.axes = {1};
    const TableReply r = c.decode(p, "0;0;" + answer.toStdString() + ";65");
    QVERIFY2(r.ok, r.text.c_str());
    QCOMPARE(int(r.reading->axes[0].interlock), state);
    QVERIFY(r.reading->fault && !r.reading->remote);  // 65 = fault bit 0 and bit 6
    QCOMPARE(QString(interlockName(Interlock(state))).isEmpty(), false);
  }

  void malformedRepliesNameWhatWasExpected_data() {
    QTest::addColumn<int>("kind");
    QTest::addColumn<QString>("line");
    QTest::addColumn<QString>("expected");
    using K = TableRequest::Kind;
    QTest::newRow("poll short") << int(K::Poll) << "1;2;Closed;Closed;0"
                                << "expected 7 answers";
    QTest::newRow("poll word") << int(K::Poll) << "x;0;0;0;Closed;Closed;0"
                               << "expected position and rate numbers";
    QTest::newRow("poll inf") << int(K::Poll) << "inf;0;0;0;Closed;Closed;0"
                              << "expected position and rate numbers";
    QTest::newRow("status big") << int(K::Poll) << "0;0;0;0;Closed;Closed;300"
                                << "expected a status byte 0..255";
    QTest::newRow("status frac") << int(K::Poll) << "0;0;0;0;Closed;Closed;1.5"
                                 << "expected a status byte 0..255";
    QTest::newRow("limits 5") << int(K::QueryLimits) << "20,20,1000,-360,360"
                              << "expected 6 limits";
    QTest::newRow("limits word") << int(K::QueryLimits) << "20,20,a,-360,360,22"
                                 << "expected 6 numbers";
    QTest::newRow("mode") << int(K::QueryMode) << "Spin"
                          << "expected Position, Rate or Off";
    QTest::newRow("write") << int(K::DemandPosition) << "KO"
                           << "expected OK";
    QTest::newRow("identify") << int(K::Identify) << "   "
                              << "expected an identification string";
  }
  void malformedRepliesNameWhatWasExpected() {
    QFETCH(int, kind);
    QFETCH(QString, line);
    QFETCH(QString, expected);
    const AcutrolCodec c;
    TableRequest r = kind == int(TableRequest::Kind::Poll) ? poll2() : rq(TableRequest::Kind(kind));
    const TableReply rp = c.decode(r, line.toStdString());
    QVERIFY(!rp.ok && !rp.refused);
    QVERIFY2(q(rp.text).contains(expected), rp.text.c_str());
    QVERIFY2(q(rp.text).contains("got \"" + line.trimmed()), rp.text.c_str());
  }

  void refusalsAreRefusals() {
    const AcutrolCodec c;
    const TableReply r = c.decode(rq(TableRequest::Kind::DemandRate), "ERR -222,\"data out of range\"");
    QVERIFY(!r.ok && r.refused);
    QVERIFY(q(r.text).contains("-222"));
    const TableReply p = c.decode(poll2(), "ERR -221,\"settings conflict\"");
    QVERIFY(!p.ok && p.refused);
    QCOMPARE(q(acutrolError(-100, "a \"quoted\"\nline")), QString("ERR -100,\"a 'quoted' line\""));
  }

  void theScenariosTableSection() {
    using nlohmann::json;
    const TableConfig c =
        TableConfig::fromJson(json::parse(R"({"axes": [{"name": "outer", "imu_axis": "z", "max_rate_deg_s": 10},
                                 {"imu_axis": "-x", "channel": 4, "position_range_deg": [-90, 90]}],
                        "max_accel_deg_s2": 5, "settle_s": 1.5, "accuracy_arcsec": 1})"),
                              "table");
    QCOMPARE(c.axes.size(), std::size_t(2));
    QVERIFY(std::abs(c.axes[0].maxRate - 10 * kDeg) < 1e-15 && std::abs(c.axes[1].maxRate - 20 * kDeg) < 1e-15);
    QVERIFY(std::abs(c.axes[1].maxAccel - 5 * kDeg) < 1e-15 && c.axes[1].channel == 4);
    QVERIFY(std::abs(c.axes[1].posMin + 90 * kDeg) < 1e-15 && c.settle == 1.5);
    QCOMPARE(q(c.axisLabel(0)), QString("axis 1 (outer)"));
    QVERIFY(TableConfig::fromJson(c.toJson(), "table") == c);
    const std::pair<const char*, const char*> bad[] = {
        {R"({"axes": [{"imu_axis": "z"}, {"imu_axis": "q"}]})", "table.axes[1].imu_axis: expected \"x\", \"y\", \"z\""},
        {R"({"axes": [{"imu_axis": "z"}, {"imu_axis": "-z"}]})",
         "table.axes[1].imu_axis: parallel to the axis outside it"},
        {R"({"axes": [{"imu_axis": "z"}, {"imu_axis": "y", "channel": 1}]})",
         "table.axes[1].channel: axis number 1 used twice"},
        {R"({"axes": [{"imu_axis": "z", "position_range_deg": [10, 20]}]})", "range that holds the home position 0"},
        {R"({"max_rate_deg_s": 0})", "table.axes[0].max_rate_deg_s: expected a rate limit"},
        {R"({"settle_s": -1})", "table.settle_s"},
        {R"({"turbo": 1})", "turbo"},
        {R"({"axes": []})", "expected 1 to 3 axes"},
    };
    for (const auto& [text, want] : bad) {
      QString got;
      try {
        (void)TableConfig::fromJson(json::parse(text), "table");
      } catch (const InputError& e) {
        got = e.what();
      }
      QVERIFY2(got.contains(want), qPrintable(QString(text) + " -> " + got));
    }
  }

  void parsesCommandLines() {
    AcutrolLine L = parseAcutrolLine(":read:pos? 1;rate? 1;:D:P 2,90;:demand:position 1,-4;*idn?");
    QVERIFY(!L.error);
    QCOMPARE(L.commands.size(), std::size_t(5));
    QCOMPARE(q(L.commands[0].path[0] + ":" + L.commands[0].path[1]), QString("read:position"));
    QVERIFY(L.commands[0].query);
    QCOMPARE(q(L.commands[1].path[0] + ":" + L.commands[1].path[1]), QString("read:rate"));  // path continued
    QCOMPARE(q(L.commands[2].path[1]), QString("position"));
    QCOMPARE(L.commands[2].args.size(), std::size_t(2));
    QCOMPARE(q(L.commands[2].args[1]), QString("90"));
    QCOMPARE(q(L.commands[4].path[0]), QString("*idn"));
    L = parseAcutrolLine(":int:close 1;:interlock? 2;:mode 1,pos;:mode? 1");
    QVERIFY(!L.error);
    QCOMPARE(L.commands.size(), std::size_t(4));
    QVERIFY(L.commands[1].query && L.commands[1].path.size() == 1);
    // A bad command stops the line: the ones before it stand.
    L = parseAcutrolLine(":int:close 1;:frobnicate 2;:dem:pos 1,3");
    QVERIFY(L.error);
    QCOMPARE(L.commands.size(), std::size_t(1));
    QCOMPARE(L.error->code, -113);
    QVERIFY2(q(L.error->text).contains("frobnicate"), L.error->text.c_str());
    L = parseAcutrolLine(":dem 1,3");
    QVERIFY(L.error && q(L.error->text).contains("incomplete header"));
    L = parseAcutrolLine("?");
    QVERIFY(L.error && L.error->code == -102);
  }
};

QTEST_APPLESS_MAIN(TstTableCodec)
#include "tst_table_codec.moc"
