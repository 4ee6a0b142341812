// SPDX-License-Identifier: GPL-3.0-or-later
// Operator guidance follows the gyros, not the clock (docs/live.md section 3): synthesized
// 100 Hz gyro increments for the paper plan (hold to 300 s, heading +90 deg at 15 deg/s, hold to
// 500 s, roll +45 deg, hold to 800 s, roll -45 deg, hold to 1000 s), with the turns on time,
// late or early and a few degrees off, skipped, about the wrong axis, unplanned, and with
// motion during a hold; the countdown runs from the detected end of a turn.
#include <QtTest>

#include <cmath>
#include <functional>
#include <random>

#include "guidance/guidance.h"
#include "plan.h"
#include "units.h"

using namespace starcal;
using namespace starcal::live;
using units::kDeg;

namespace {

/// A constant-rate turn about a body axis (the operator's, not the plan's).
struct Move {
  double start = 0.0;
  Vec3 axis = Vec3::UnitZ();
  double angle = 0.0;       ///< rad, signed
  double rate = 15 * kDeg;  ///< rad/s, > 0
  double duration() const { return std::abs(angle) / rate; }
  double end() const { return start + duration(); }
};

constexpr double kDt = 0.01;
/// ARW of the paper presets (group 1, core/scenario.cpp): 0.005 deg/sqrt(h).
constexpr double kArw = 0.005 * units::kDegPerSqrtHour;

/// Feeds the gyro increments of the moves (exact for constant rates, plus white angle noise of
/// arw) at 100 Hz up to tEnd; probe(t) after every sample.
struct Vibration {
  double amplitude = 0.0;   ///< rad/s
  double frequency = 20.0;  ///< Hz
  Vec3 axis = Vec3(1, -2, 3).normalized();
};

std::vector<StepCheck> drive(Guidance& g, const std::vector<Move>& moves, double tEnd, double arw = kArw,
                             const std::function<void(double)>& probe = {}, Vibration vib = {}) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n01;
  const double sd = arw * std::sqrt(kDt);
  std::vector<StepCheck> all;
  const long n = std::lround(tEnd / kDt);
  for (long i = 1; i <= n; ++i) {
    const double t = i * kDt, a = t - kDt;
    Vec3 d(sd * n01(rng), sd * n01(rng), sd * n01(rng));
    if (vib.amplitude > 0) {
      const double w = 2 * units::kPi * vib.frequency;
      d += vib.axis * (vib.amplitude / w * (std::cos(w * a) - std::cos(w * t)));
    }
    for (const Move& m : moves) {
      const double o = std::min(t, m.end()) - std::max(a, m.start);
      if (o > 0) d += m.axis * (std::copysign(m.rate, m.angle) * o);
    }
    for (const StepCheck& c : g.onImu(t, d, kDt)) all.push_back(c);
    if (probe) probe(t);
  }
  return all;
}

/// The paper plan's turns, each started `late[k]` s after it is due (the end of the turn before
/// plus the planned hold), with angles off by `off[k]` deg.
std::vector<Move> paperMoves(const double late[3], const double off[3]) {
  const Vec3 axes[3] = {Vec3::UnitZ(), Vec3::UnitY(), Vec3::UnitY()};
  const double angles[3] = {90.0, 45.0, -45.0};
  const double holdBefore[3] = {300.0, 194.0, 297.0};  // planned: to 300 s, 306..500 s, 503..800 s
  std::vector<Move> v;
  double end = 0.0;
  for (int k = 0; k < 3; ++k) {
    Move m;
    m.start = end + holdBefore[k] + late[k];
    m.axis = axes[k];
    m.angle = (angles[k] + std::copysign(off[k], angles[k])) * kDeg;
    v.push_back(m);
    end = m.end();
  }
  return v;
}

QString dump(const std::vector<StepCheck>& cs) {
  QString s;
  for (const StepCheck& c : cs) s += QString::fromStdString(c.text) + "\n";
  return s;
}

bool contains(const StepCheck& c, const char* what) { return c.text.find(what) != std::string::npos; }

}  // namespace

class TstGuidance : public QObject {
  Q_OBJECT
 private slots:
  void nominalTimingAllOk() {
    Guidance g(Plan::paperDefault());
    const double late[3] = {0, 0, 0}, off[3] = {0, 0, 0};
    const auto cs = drive(g, paperMoves(late, off), 1001.0);
    QCOMPARE(int(cs.size()), 7);
    for (int i = 0; i < 7; ++i) {
      QVERIFY2(cs[i].ok && cs[i].step == i, qPrintable(dump(cs)));
      if (g.steps()[i].rotation) {
        QVERIFY2(std::abs(cs[i].timingOffset) < 0.05, qPrintable(dump(cs)));
        QVERIFY2(contains(cs[i], "started on time"), cs[i].text.c_str());
        QVERIFY(std::abs(cs[i].angleMeasured - std::abs(g.steps()[i].angle)) < 0.01 * kDeg);
        QVERIFY(cs[i].axisErrorAngle < 0.1 * kDeg);
      } else {
        QVERIFY(cs[i].angleMeasured < 0.02 * kDeg);  // ARW only
      }
    }
    QCOMPARE(QString::fromStdString(cs[1].text),
             QString("step 2 (rotation): 90.00 deg, axis error 0.0 deg, peak 15.0 deg/s, started on time"));
    // the holds are checked between the detected turns, margin 1 s
    QVERIFY2(cs[2].start > 307.0 - 0.02 && cs[2].start < 307.3 && std::abs(cs[2].end - 499.0) < 0.02,
             qPrintable(QString("%1 %2").arg(cs[2].start).arg(cs[2].end)));
    QCOMPARE(g.state(1000.5).step, 6);
    QCOMPARE(g.state(1000.5).remaining, 0.0);
  }

  void lateEarlyAndOffAllOk_data() {
    QTest::addColumn<double>("l1");
    QTest::addColumn<double>("l3");
    QTest::addColumn<double>("l5");
    QTest::addColumn<double>("off");
    QTest::addColumn<double>("vibration");  // deg/s at 20 Hz
    QTest::newRow("late 2..5 s, +3 deg") << 2.0 << 3.5 << 5.0 << 3.0 << 0.0;
    QTest::newRow("late 2..5 s, -3 deg") << 4.3 << 2.0 << 2.7 << -3.0 << 0.0;
    QTest::newRow("early and late, +3 deg") << -4.0 << 2.5 << -2.2 << 3.0 << 0.0;
    QTest::newRow("late, vibration 2 deg/s at 20 Hz") << 2.0 << 3.5 << 5.0 << 3.0 << 2.0;
  }
  void lateEarlyAndOffAllOk() {
    QFETCH(double, l1);
    QFETCH(double, l3);
    QFETCH(double, l5);
    QFETCH(double, off);
    QFETCH(double, vibration);
    const double late[3] = {l1, l3, l5}, offs[3] = {off, off, off};
    const std::vector<Move> mv = paperMoves(late, offs);
    Guidance g(Plan::paperDefault());
    Vibration vib;
    vib.amplitude = vibration * kDeg;
    const auto cs = drive(g, mv, mv.back().end() + 200.0, kArw, {}, vib);
    QCOMPARE(int(cs.size()), 7);
    double planLate = 0.0;
    for (int i = 0; i < 7; ++i) {
      QVERIFY2(cs[i].ok && cs[i].step == i && !cs[i].moved, qPrintable(dump(cs)));
      QVERIFY2(!contains(cs[i], "WARNING"), qPrintable(dump(cs)));
      if (i % 2 == 1) {
        const int k = i / 2;
        QVERIFY2(std::abs(cs[i].timingOffset - late[k]) < 0.1, qPrintable(dump(cs)));
        const Move& m = mv[static_cast<std::size_t>(k)];
        QVERIFY2(std::abs(cs[i].planOffset - (m.start - g.steps()[i].start)) < 0.1, qPrintable(dump(cs)));
        QVERIFY2(std::abs(cs[i].start - m.start) < 0.02 && std::abs(cs[i].end - m.end()) < 0.02,
                 qPrintable(QString("start %1 (%2), end %3 (%4)")
                                .arg(cs[i].start, 0, 'f', 3)
                                .arg(m.start, 0, 'f', 3)
                                .arg(cs[i].end, 0, 'f', 3)
                                .arg(m.end(), 0, 'f', 3)));
        QVERIFY2(std::abs(cs[i].angleMeasured - std::abs(m.angle)) < 0.05 * kDeg, qPrintable(dump(cs)));
        const QString want =
            QString::asprintf(late[k] > 0 ? "started %.1f s late" : "started %.1f s early", std::abs(late[k]));
        QVERIFY2(QString::fromStdString(cs[i].text).contains(want), cs[i].text.c_str());
        planLate = cs[i].planOffset;
      }
    }
    QVERIFY(std::abs(planLate) > 1.0);  // the plan's clock would have been wrong by that much
  }

  void countdownFollowsTheDetectedTurn() {
    // Heading turn 2.5 s late, 3 deg more: it ends at 302.5 + 6.2 = 308.7 s, 2.7 s after the plan.
    const double late[3] = {2.5, 0, 0}, off[3] = {3.0, 0, 0};
    const std::vector<Move> mv = paperMoves(late, off);
    const double end1 = mv[0].end();
    Guidance g(Plan::paperDefault());
    struct Probe {
      double t;
      GuidanceState s;
      double in3;
    };
    std::vector<Probe> at;
    const double probes[] = {290.0, 301.0, 304.0, end1 + 2.0, end1 + 50.0, end1 + 193.0, end1 + 194.1};
    drive(g, mv, 520.0, kArw, [&](double t) {
      for (double p : probes)
        if (std::abs(t - p) < 0.004) at.push_back({p, g.state(t), g.startsIn(3, t)});
    });
    QCOMPARE(int(at.size()), 7);
    // before the turn is due: the hold counts down to the plan's 300 s
    QCOMPARE(at[0].s.step, 0);
    QVERIFY(std::abs(at[0].s.remaining - 10.0) < 1e-6);
    QCOMPARE(QString::fromStdString(at[0].s.next), QString("rotate heading +90 deg at 15 deg/s now"));
    // due, not yet started
    QCOMPARE(at[1].s.step, 1);
    QVERIFY(at[1].s.due && !at[1].s.turning);
    QCOMPARE(at[1].s.remaining, 0.0);
    QVERIFY(std::abs(at[1].s.overdue - 1.0) < 1e-6);
    QCOMPARE(QString::fromStdString(at[1].s.instruction), QString("rotate heading +90 deg at 15 deg/s now"));
    // turning: the planned 6 s count down from the detected start (302.5 s)
    QCOMPARE(at[2].s.step, 1);
    QVERIFY(at[2].s.turning && !at[2].s.due);
    QVERIFY2(std::abs(at[2].s.remaining - 4.5) < 0.05, qPrintable(QString::number(at[2].s.remaining)));
    // the hold after it counts its planned 194 s from the detected end
    for (int i = 3; i <= 5; ++i) {
      QCOMPARE(at[i].s.step, 2);
      const double want = 194.0 - (at[i].t - end1);
      QVERIFY2(std::abs(at[i].s.remaining - want) < 0.05,
               qPrintable(QString("%1: %2 instead of %3").arg(at[i].t).arg(at[i].s.remaining).arg(want)));
      QVERIFY(std::abs(at[i].in3 - want) < 0.05);
      QCOMPARE(QString::fromStdString(at[i].s.instruction), QString("hold still for 194 s"));
      QCOMPARE(QString::fromStdString(at[i].s.next), QString("rotate roll +45 deg at 15 deg/s now"));
    }
    QVERIFY(std::abs(at[4].s.remaining - 144.0) < 0.05);  // the plan's clock would say 141.3
    // over: the roll is due
    QCOMPARE(at[6].s.step, 3);
    QVERIFY(at[6].s.due);
    QVERIFY(std::abs(at[6].s.overdue - 0.1) < 0.005);
    QCOMPARE(at[6].in3, 0.0);
  }

  void skippedTurnNamed() {
    // No heading turn; the roll +45 deg at 500 s, the roll -45 deg at 800 s.
    Guidance g(Plan::paperDefault());
    Move r1, r2;
    r1.start = 500.0;
    r1.axis = Vec3::UnitY();
    r1.angle = 45 * kDeg;
    r2 = r1;
    r2.start = 800.0;
    r2.angle = -45 * kDeg;
    GuidanceState at400;
    const auto cs = drive(g, {r1, r2}, 1001.0, kArw, [&](double t) {
      if (std::abs(t - 400.0) < 0.004) at400 = g.state(t);
    });
    // while it is missing, the heading turn is due
    QCOMPARE(at400.step, 1);
    QVERIFY(at400.due);
    QVERIFY(std::abs(at400.overdue - 100.0) < 0.01);
    QCOMPARE(int(cs.size()), 7);
    QVERIFY2(cs[0].ok && cs[0].step == 0, qPrintable(dump(cs)));
    QVERIFY(!cs[1].ok && cs[1].skipped && cs[1].step == 1 && cs[1].seenStep == 3);
    QCOMPARE(QString::fromStdString(cs[1].text), QString("step 2 (rotation): not seen - WARNING: skipped: expected "
                                                         "heading +90 deg; the turn seen (45.00 deg) matches step 4"));
    QVERIFY(cs[2].ok && cs[2].skipped && cs[2].step == 2);
    for (int i = 3; i < 7; ++i) QVERIFY2(cs[i].ok && cs[i].step == i && !cs[i].skipped, qPrintable(dump(cs)));
    QVERIFY(std::abs(cs[3].timingOffset) < 0.05);  // due at the plan's 500 s: nothing detected before
  }

  void wrongAxisNotOk() {
    // The heading turn made about pitch (x): the right angle, the wrong axis.
    const double late[3] = {1.0, 0, 0}, off[3] = {0, 0, 0};
    std::vector<Move> mv = paperMoves(late, off);
    mv[0].axis = Vec3::UnitX();
    Guidance g(Plan::paperDefault());
    const auto cs = drive(g, mv, mv.back().end() + 200.0);
    QCOMPARE(int(cs.size()), 7);
    QVERIFY2(!cs[1].ok && cs[1].step == 1 && cs[1].axisOff && !cs[1].angleOff && !cs[1].skipped, qPrintable(dump(cs)));
    QVERIFY2(contains(cs[1], "axis off by 90.0 deg"), cs[1].text.c_str());
    for (int i : {0, 2, 3, 4, 5, 6}) QVERIFY2(cs[i].ok, qPrintable(dump(cs)));
  }

  void wrongSenseNotOk() {
    const double late[3] = {0, 0, 0}, off[3] = {0, 0, 0};
    std::vector<Move> mv = paperMoves(late, off);
    mv[0].angle = -mv[0].angle;
    Guidance g(Plan::paperDefault());
    const auto cs = drive(g, mv, 1001.0);
    QCOMPARE(int(cs.size()), 7);
    QVERIFY2(!cs[1].ok && cs[1].axisOff && std::abs(cs[1].axisErrorAngle - 180 * kDeg) < 0.1 * kDeg,
             qPrintable(dump(cs)));
  }

  void unplannedTurnReportedAndStepStaysDue() {
    // A 20 deg pitch turn at 200 s matches no step: reported, and the heading turn is still
    // expected (done on time at 300 s) and checked ok.
    const double late[3] = {0, 0, 0}, off[3] = {0, 0, 0};
    std::vector<Move> mv = paperMoves(late, off);
    Move x;
    x.start = 200.0;
    x.axis = Vec3::UnitX();
    x.angle = 20 * kDeg;
    x.rate = 10 * kDeg;
    mv.insert(mv.begin(), x);
    Guidance g(Plan::paperDefault());
    GuidanceState at250;
    const auto cs = drive(g, mv, 1001.0, kArw, [&](double t) {
      if (std::abs(t - 250.0) < 0.004) at250 = g.state(t);
    });
    QCOMPARE(at250.step, 0);
    QVERIFY(std::abs(at250.remaining - 50.0) < 1e-6);
    QCOMPARE(int(cs.size()), 8);
    QVERIFY2(!cs[0].ok && cs[0].unexpected && cs[0].step == 1, qPrintable(dump(cs)));
    QVERIFY2(contains(cs[0], "unexpected turn of 20.00 deg about body (1.00, 0.00, 0.00)"), cs[0].text.c_str());
    QVERIFY2(contains(cs[0], "expected: heading +90 deg"), cs[0].text.c_str());
    for (int i = 1; i < 8; ++i) QVERIFY2(cs[i].ok && cs[i].step == i - 1, qPrintable(dump(cs)));
  }

  void motionDuringHoldWarns_data() {
    QTest::addColumn<double>("angleDeg");
    QTest::addColumn<double>("rateDeg");
    QTest::addColumn<bool>("warn");
    QTest::newRow("0.6 deg slow creep") << 0.6 << 0.3 << true;
    QTest::newRow("0.6 deg bump (above the start rate)") << 0.6 << 1.2 << true;
    QTest::newRow("3 deg bump (shorter than a turn)") << 3.0 << 3.0 << true;
    QTest::newRow("3 deg creep over 12 s (never a turn)") << 3.0 << 0.25 << true;
    QTest::newRow("0.3 deg creep (below the limit)") << 0.3 << 0.3 << false;
  }
  void motionDuringHoldWarns() {
    QFETCH(double, angleDeg);
    QFETCH(double, rateDeg);
    QFETCH(bool, warn);
    const double late[3] = {3.0, 0, 0}, off[3] = {0, 0, 0};
    std::vector<Move> mv = paperMoves(late, off);
    Move bump;
    bump.start = 400.0;
    bump.axis = Vec3(1, 1, 0).normalized();
    bump.angle = angleDeg * kDeg;
    bump.rate = rateDeg * kDeg;
    mv.push_back(bump);
    Guidance g(Plan::paperDefault());
    const auto cs = drive(g, mv, mv[2].end() + 200.0);
    QCOMPARE(int(cs.size()), 7);
    for (int i = 0; i < 7; ++i) QVERIFY2(cs[i].ok == (i != 2 || !warn) && cs[i].step == i, qPrintable(dump(cs)));
    QCOMPARE(cs[2].moved, warn);
    QVERIFY2(std::abs(cs[2].angleMeasured - angleDeg * kDeg) < 0.01 * kDeg, qPrintable(dump(cs)));
    QCOMPARE(contains(cs[2], "WARNING: the IMU moved during a hold (limit 0.50 deg)"), warn);
  }

  void acceleratedSlewFromTheTrajectory() {
    // The plan's own kinematics (a slew with an angular acceleration limit: ramps, not steps),
    // all of it 3 s late: the first turn 3 s late, the others on time after it.
    Plan plan = Plan::paperDefault();
    Segment slew, hold;
    slew.type = SegmentType::RotateTo;
    slew.target = Euler{10 * kDeg, 20 * kDeg, 30 * kDeg};
    slew.maxRate = 5 * kDeg;
    slew.maxAccel = 2 * kDeg;
    hold.duration = 30.0;
    plan.segments.push_back(slew);
    plan.segments.push_back(hold);
    const Trajectory traj(plan);
    Guidance g(plan);
    QCOMPARE(int(g.steps().size()), 9);
    std::vector<StepCheck> cs;
    for (double t = kDt; t <= traj.duration() + 3.5; t += kDt) {
      const Vec3 w = traj.bodyRate(t - 3.0 - 0.5 * kDt);
      for (const StepCheck& c : g.onImu(t, w * kDt, kDt)) cs.push_back(c);
    }
    QCOMPARE(int(cs.size()), 9);
    for (int i = 0; i < 9; ++i) QVERIFY2(cs[i].ok && cs[i].step == i, qPrintable(dump(cs)));
    QVERIFY2(std::abs(cs[1].timingOffset - 3.0) < 0.05, qPrintable(dump(cs)));
    QVERIFY2(std::abs(cs[7].timingOffset) < 0.02 && std::abs(cs[7].planOffset - 3.0) < 0.02,
             qPrintable(QString("start %1 end %2 (plan %3 %4) %5")
                            .arg(cs[7].start, 0, 'f', 3)
                            .arg(cs[7].end, 0, 'f', 3)
                            .arg(g.steps()[7].start, 0, 'f', 3)
                            .arg(g.steps()[7].end, 0, 'f', 3)
                            .arg(dump(cs))));
    QVERIFY2(std::abs(cs[7].end - (g.steps()[7].end + 3.0)) < 0.02,
             qPrintable(QString::number(cs[7].end - g.steps()[7].end)));
  }

  void slewInstructionFromTheAttitudeNow() {
    // A slew's target is absolute; the table stands 137 deg off the plan's heading. Once the engine
    // gives the attitude, the instruction says where the IMU stands and the heading left to turn
    // (the plan's nominal start would say 30 deg; the truth is 30 - 137 - 5 = -112 deg).
    Plan plan;
    Segment hold, slew;
    hold.duration = 10.0;
    slew.type = SegmentType::RotateTo;
    slew.target = Euler{0.0, 0.0, 30 * kDeg};
    slew.maxRate = 5 * kDeg;
    plan.segments = {hold, slew, hold};
    Guidance g(plan);
    QCOMPARE(g.steps()[1].kind, GuidanceStep::Kind::Slew);
    const std::string before = g.instructionNow(1);
    QCOMPARE(before, g.steps()[1].instruction);  // no attitude yet: the plan's words only
    QVERIFY(!g.state(1.0).hasAttitude);
    g.setAttitude(eulerToDcm(Euler{2 * kDeg, -1 * kDeg, 142 * kDeg}));
    const std::string now = g.instructionNow(1);
    QVERIFY2(now.find("now pitch 2.0, roll -1.0, heading 142.0 deg") != std::string::npos, now.c_str());
    QVERIFY2(now.find("heading -112.0 deg to go") != std::string::npos, now.c_str());
    const GuidanceState st = g.state(10.5);  // the slew is due
    QVERIFY(st.hasAttitude);
    QCOMPARE(st.step, 1);
    QVERIFY2(st.instruction == now, st.instruction.c_str());
    QVERIFY(std::abs(st.attitude.yaw - 142 * kDeg) < 1e-9);
    // Holds and body-axis rotations keep their words: they do not depend on the heading.
    QCOMPARE(g.instructionNow(0), g.steps()[0].instruction);
  }

  void largeTurnsComposedAndBackToBack() {
    // heading +270 deg (past 180: unwrapped), then pitch -30 deg straight after, no hold between.
    Plan p;
    Segment h1, r1, r2, h2;
    h1.duration = 20.0;
    r1.type = SegmentType::Rotate;
    r1.axis = Vec3::UnitZ();
    r1.rate = 30 * kDeg;
    r1.angle = 270 * kDeg;
    r2.type = SegmentType::Rotate;
    r2.axisName = "x";
    r2.axis = Vec3::UnitX();
    r2.rate = -10 * kDeg;
    r2.angle = -30 * kDeg;
    h2.duration = 30.0;
    p.segments = {h1, r1, r2, h2};
    Guidance g(p);
    Move a, b;
    a.start = 21.0;
    a.angle = 270 * kDeg;
    a.rate = 30 * kDeg;
    b.start = a.end();
    b.axis = Vec3::UnitX();
    b.angle = -30 * kDeg;
    b.rate = 10 * kDeg;
    const auto cs = drive(g, {a, b}, b.end() + 31.0);
    QCOMPARE(int(cs.size()), 4);
    for (int i = 0; i < 4; ++i) QVERIFY2(cs[i].ok && cs[i].step == i, qPrintable(dump(cs)));
    QVERIFY(std::abs(cs[1].angleMeasured - 270 * kDeg) < 0.01 * kDeg);
    QVERIFY(std::abs(cs[1].timingOffset - 1.0) < 0.05);
    // due when the first turn ended: on time, though 1 s after the plan's time
    QVERIFY2(std::abs(cs[2].timingOffset) < 0.05 && std::abs(cs[2].planOffset - 1.0) < 0.05, qPrintable(dump(cs)));
    QVERIFY2(cs[1].axisErrorAngle < 0.05 * kDeg && cs[2].axisErrorAngle < 0.05 * kDeg, qPrintable(dump(cs)));
    QVERIFY2(std::abs(cs[2].peakRate - 10 * kDeg) < 0.05 * kDeg, qPrintable(dump(cs)));
    QVERIFY(std::abs(cs[2].angleMeasured - 30 * kDeg) < 0.05 * kDeg);
  }
};

QTEST_GUILESS_MAIN(TstGuidance)
#include "tst_guidance.moc"
