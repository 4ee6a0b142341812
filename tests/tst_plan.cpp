// SPDX-License-Identifier: GPL-3.0-or-later
#include <QTemporaryDir>
#include <QtTest>

#include <nlohmann/json.hpp>

#include "plan.h"
#include "units.h"

using namespace starcal;
using nlohmann::json;
using units::kDeg;

class TstPlan : public QObject {
  Q_OBJECT
 private slots:
  void paperPlanTimesAndAttitudes() {
    Trajectory tr(Plan::paperDefault());
    QCOMPARE(tr.duration(), 1000.0);
    QCOMPARE(int(tr.spans().size()), 7);
    QCOMPARE(tr.spans()[1].start, 300.0);
    QCOMPARE(tr.spans()[1].end, 306.0);
    QCOMPARE(tr.spans()[3].start, 500.0);
    QCOMPARE(tr.spans()[5].start, 800.0);
    // After the heading turn: yaw 90 deg; after the first roll: roll 45 deg.
    QVERIFY(std::abs(tr.spans()[1].endAttitude.yaw - 90 * kDeg) < 1e-12);
    QVERIFY(std::abs(tr.spans()[3].endAttitude.roll - 45 * kDeg) < 1e-12);
    QVERIFY(std::abs(tr.spans()[5].endAttitude.roll) < 1e-12);
    QVERIFY((tr.bodyRate(301.0) - Vec3(0, 0, 15 * kDeg)).norm() < 1e-15);
    QVERIFY((tr.bodyRate(801.0) - Vec3(0, -15 * kDeg, 0)).norm() < 1e-15);
    QVERIFY(tr.bodyRate(400.0).norm() == 0.0);
  }
  void integralsMatchFineQuadrature() {
    Plan p;
    Segment s;
    s.type = SegmentType::RotateTo;
    s.target = Euler{20 * kDeg, -30 * kDeg, 100 * kDeg};
    s.maxRate = 10 * kDeg;
    s.maxAccel = 5 * kDeg;
    p.segments = {s};
    Trajectory tr(p);
    QVERIFY((tr.attitude(tr.duration()) - eulerToDcm(s.target)).norm() < 1e-9);
    // Over a sample that straddles the end of the acceleration phase (t = 2 s).
    const double ta = 1.995, tb = 2.005;
    Mat3 M;
    Vec3 rot;
    tr.integrate(ta, tb, M, rot);
    Mat3 Mref = Mat3::Zero();
    const int n = 20000;
    for (int i = 0; i < n; ++i) Mref += tr.attitude(ta + (i + 0.5) * (tb - ta) / n).transpose() * ((tb - ta) / n);
    QVERIFY2((M - Mref).norm() < 1e-12, qPrintable(QString::number((M - Mref).norm())));
    Vec3 rref = Vec3::Zero();
    for (int i = 0; i < n; ++i) rref += tr.bodyRate(ta + (i + 0.5) * (tb - ta) / n) * ((tb - ta) / n);
    QVERIFY((rot - rref).norm() < 1e-12);
  }
  void withDurationsKeepsTheMotion() {
    Plan p = Plan::paperDefault();
    Segment to;
    to.type = SegmentType::RotateTo;
    to.target = Euler{0, 20 * kDeg, 45 * kDeg};
    to.maxRate = 10 * kDeg;
    to.maxAccel = 5 * kDeg;
    p.segments.insert(p.segments.begin() + 3, to);  // a rotate_to before later until_s holds
    Segment h;
    h.type = SegmentType::Hold;
    h.until = 1200;
    p.segments.push_back(h);
    const Plan d = p.withDurations();
    for (const Segment& s : d.segments) QVERIFY(!s.until);
    const Trajectory a(p), b(d);
    QCOMPARE(a.spans().size(), b.spans().size());
    for (std::size_t i = 0; i < a.spans().size(); ++i) {
      QVERIFY(std::abs(a.spans()[i].end - b.spans()[i].end) < 1e-9);
      QVERIFY((a.attitude(a.spans()[i].end - 0.5) - b.attitude(b.spans()[i].end - 0.5)).norm() < 1e-12);
    }
    // Removing a segment no longer shifts the later absolute ends into an invalid plan.
    Plan cut = d;
    cut.segments.erase(cut.segments.begin() + 1);
    cut.validate();
    QVERIFY(std::abs(Trajectory(cut).duration() - (a.duration() - (a.spans()[1].end - a.spans()[1].start))) < 1e-9);
  }
  void jsonRoundTrip() {
    const Plan p = Plan::paperDefault();
    QTemporaryDir dir;
    const std::string f = dir.filePath("plan.json").toStdString();
    p.save(f);
    const Plan q = Plan::load(f);
    QCOMPARE(q.toJson().dump(), p.toJson().dump());
  }
  void errorsNameSegmentAndField_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("expected");
    QTest::newRow("type") << R"({"segments":[{"type":"spin"}]})"
                          << "plan.segments[0].type: expected \"hold\"";
    QTest::newRow("rate")
        << R"({"segments":[{"type":"hold","duration_s":5},{"type":"rotate","axis":"z","rate_deg_s":"fast","duration_s":3}]})"
        << "plan.segments[1].rate_deg_s: expected a number";
    QTest::newRow("axis") << R"({"segments":[{"type":"rotate","axis":"w","rate_deg_s":1,"duration_s":3}]})"
                          << "plan.segments[0].axis: expected";
    QTest::newRow("neg") << R"({"segments":[{"type":"hold","duration_s":-1}]})"
                         << "plan.segments[0] (hold).duration_s: expected a positive";
    QTest::newRow("until") << R"({"segments":[{"type":"hold","until_s":100},{"type":"hold","until_s":50}]})"
                           << "plan.segments[1] (hold).until_s: expected a time after";
    QTest::newRow("typo") << R"({"segments":[{"type":"hold","duraton_s":5}]})"
                          << "plan.segments[0].duraton_s: unknown field";
    QTest::newRow("sign") << R"({"segments":[{"type":"rotate","axis":"x","rate_deg_s":5,"angle_deg":-90}]})"
                          << "opposite signs";
    QTest::newRow("version") << R"({"schema_version":7,"segments":[]})"
                             << "plan.schema_version: expected 1";
    QTest::newRow("empty") << R"({"segments":[]})"
                           << "at least one segment";
    QTest::newRow("rotto") << R"({"segments":[{"type":"rotate_to","attitude_deg":[0,0,90],"max_rate_deg_s":0}]})"
                           << "max_rate_deg_s: expected a positive";
  }
  void errorsNameSegmentAndField() {
    QFETCH(QString, text);
    QFETCH(QString, expected);
    try {
      Plan::fromJson(json::parse(text.toStdString()));
      QFAIL("no error");
    } catch (const InputError& e) {
      QVERIFY2(QString(e.what()).contains(expected), e.what());
    }
  }
  void fileErrorsNameLine() {
    QTemporaryDir dir;
    const QString f = dir.filePath("bad.json");
    QFile file(f);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("{\n  \"segments\": [\n    {\"type\": \"hold\" \"duration_s\": 3}\n  ]\n}\n");
    file.close();
    try {
      Plan::load(f.toStdString());
      QFAIL("no error");
    } catch (const InputError& e) {
      QVERIFY2(QString(e.what()).contains("bad.json:3:"), e.what());
    }
  }
};

QTEST_GUILESS_MAIN(TstPlan)
#include "tst_plan.moc"
