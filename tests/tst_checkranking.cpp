// SPDX-License-Identifier: GPL-3.0-or-later
// Issue 28 item 1, "Right diagnoses first": over every preset and every teaching plan, the first plan
// check names the cause that the what-if confirms. For the state the first check names, each check's
// cause is removed in turn (scenarioWithoutCause), the plan predicted again, and no other cause may
// improve that state's sigma more than the first check's. The advice texts must fit the plan.
#include <QtTest>

#include <nlohmann/json.hpp>

#include "design.h"
#include "observability.h"
#include "plan_test_util.h"
#include "simulator.h"
#include "units.h"

using namespace starcal;
using starcal::test::hold;
using starcal::test::rot;
using starcal::test::withPlan;
using units::kArcsec;

namespace {
ObservabilityOptions quick() {
  ObservabilityOptions o;
  o.runChecks = false;
  o.segmentDetails = false;
  o.historyInterval = 0.0;
  return o;
}
/// The teaching plans of issue 28 item 5 (the lessons), in the paper's group-1 sensor.
std::vector<std::pair<QString, Scenario>> teachingPlans() {
  std::vector<std::pair<QString, Scenario>> v;
  v.emplace_back("lesson hold only", withPlan("paper-group1", {hold(1000)}));
  // At (0, 0, 0) the boresight is the body z axis (up to the installation error): a heading turn.
  v.emplace_back("lesson one turn about the boresight",
                 withPlan("paper-group1", {hold(300), rot("z", 15, 6), hold(694)}));
  v.emplace_back("lesson one turn about another axis",
                 withPlan("paper-group1", {hold(300), rot("y", 15, 3), hold(697)}));
  v.emplace_back("lesson two axes",
                 withPlan("paper-group1", {hold(300), rot("z", 15, 6), hold(194), rot("y", 15, 3), hold(497)}));
  v.emplace_back("lesson the paper plan", Scenario::preset("paper-group1"));
  v.emplace_back("lesson a narrow field", Scenario::preset("paper-group2"));
  Scenario d = Scenario::preset("paper-group1");
  DesignOptions dopt;
  for (int k = kAlpha; k < kAlpha + 3; ++k) dopt.target[k] = 3.0 * kArcsec;
  d.plan = designPlan(d, dopt).plan;
  v.emplace_back("lesson the designed plan", d);
  return v;
}
/// Every preset, then the teaching plans, by row name.
const std::vector<std::pair<QString, Scenario>>& cases() {
  static const std::vector<std::pair<QString, Scenario>> all = [] {
    std::vector<std::pair<QString, Scenario>> v;
    for (const std::string& p : Scenario::presetNames())
      v.emplace_back(QString::fromStdString("preset " + p), Scenario::preset(p));
    for (auto& t : teachingPlans()) v.push_back(std::move(t));
    return v;
  }();
  return all;
}
const PlanCheck* find(const ObservabilityReport& r, const std::string& code) {
  for (const auto& c : r.checks)
    if (c.code == code) return &c;
  return nullptr;
}
}  // namespace

class TstCheckRanking : public QObject {
  Q_OBJECT
 private slots:
  void firstCheckIsTheCauseTheWhatIfConfirms_data() {
    QTest::addColumn<int>("index");
    for (std::size_t i = 0; i < cases().size(); ++i) QTest::newRow(qPrintable(cases()[i].first)) << static_cast<int>(i);
  }
  void firstCheckIsTheCauseTheWhatIfConfirms() {
    QFETCH(int, index);
    const Scenario& scenario = cases()[static_cast<std::size_t>(index)].second;
    const ObservabilityReport r = analyzeObservability(scenario);
    const Scenario resolved = Simulator(scenario, scenario.seed).scenario();  // point_at resolved
    QString order;
    for (const auto& c : r.checks)
      order += QString(" %1/%2(x%3)")
                   .arg(QString::fromStdString(c.code), QString::fromStdString(c.severity))
                   .arg(c.improvement, 0, 'g', 3);
    qInfo("checks:%s", qPrintable(order));
    if (r.checks.empty()) return;
    const PlanCheck& first = r.checks.front();
    // A what-if exists for some check of the first one's severity: the first one has one too.
    bool anyWhatIf = false;
    for (const auto& c : r.checks) anyWhatIf = anyWhatIf || (c.severity == first.severity && c.improvedState >= 0);
    QVERIFY2(!anyWhatIf || first.improvedState >= 0, "the first check has no what-if while another has");
    if (first.improvedState >= 0) {
      const int s = first.improvedState;
      // The stored amount is the what-if's, recomputed here.
      const std::optional<Scenario> fixed = scenarioWithoutCause(resolved, first);
      QVERIFY(fixed.has_value());
      const double mine = r.finalSigma[s] / analyzeObservability(*fixed, quick()).finalSigma[s];
      QVERIFY2(std::abs(mine / first.improvement - 1.0) < 1e-9, qPrintable(QString::number(mine)));
      qInfo("first: %s names %s: sigma %.4g -> %.4g %s if fixed (x%.3g)", first.code.c_str(), kStateNames[s].data(),
            r.finalSigma[s] * stateScale(s), first.sigmaIfFixed * stateScale(s), stateUnit(s).data(),
            first.improvement);
      // No other cause removed improves that state more.
      for (const auto& c : r.checks) {
        const std::optional<Scenario> other = scenarioWithoutCause(resolved, c);
        if (!other) continue;
        const double gain = r.finalSigma[s] / analyzeObservability(*other, quick()).finalSigma[s];
        qInfo("  without %s's cause: %s x%.3g", c.code.c_str(), kStateNames[s].data(), gain);
        QVERIFY2(gain <= first.improvement * (1.0 + 1e-9),
                 qPrintable(QString("%1 explains %2 more than the first check %3")
                                .arg(QString::fromStdString(c.code), QString::fromStdString(kStateNames[s].data()),
                                     QString::fromStdString(first.code))));
      }
    }
    // Sorted by severity, then by the amount explained.
    auto rank = [](const std::string& s) { return s == "error" ? 0 : s == "warning" ? 1 : 2; };
    for (std::size_t i = 1; i < r.checks.size(); ++i) {
      const PlanCheck &a = r.checks[i - 1], &b = r.checks[i];
      QVERIFY(rank(a.severity) < rank(b.severity) ||
              (rank(a.severity) == rank(b.severity) && a.improvement >= b.improvement));
    }
  }
  void headingOnlyNamesTheSingleRotationAxis() {
    // The case: stars about 4 deg off the boresight in a 10 deg field, every turn about
    // one axis. The first reason is the single rotation axis; no boresight advice at all.
    const Scenario sc = withPlan("paper-group1", {hold(300), rot("z", 15, 6), hold(694)});
    const ObservabilityReport r = analyzeObservability(sc);
    QVERIFY(!r.checks.empty());
    QCOMPARE(QString::fromStdString(r.checks.front().code), QString("single_rotation_axis"));
    QVERIFY(!find(r, "star_on_boresight") && !find(r, "stars_near_boresight"));
    // The what-if by hand: the roll of the paper after the heading turn.
    const ObservabilityReport roll = analyzeObservability(
        withPlan("paper-group1", {hold(300), rot("z", 15, 6), hold(194), rot("y", 15, 3), hold(497)}), quick());
    const double byHand = r.finalSigma[kAlpha + 2] / roll.finalSigma[kAlpha + 2];
    qInfo("heading only: alpha_z %.4g\", with a roll %.4g\" (x%.3g); the check's what-if x%.3g",
          r.finalSigma[kAlpha + 2] / kArcsec, roll.finalSigma[kAlpha + 2] / kArcsec, byHand,
          r.checks.front().improvement);
    QVERIFY(byHand > 20.0 && r.checks.front().improvement > 20.0);
    for (const auto& c : r.checks) QVERIFY(!QString::fromStdString(c.fix).contains("off the boresight"));
  }
  void adviceFitsWhatThePlanLacks() {
    // No rotation at all: not told to add a rotation "after the first one".
    const ObservabilityReport hold1 = analyzeObservability(withPlan("paper-group1", {hold(1000)}));
    const PlanCheck* c = find(hold1, "single_rotation_axis");
    QVERIFY(c);
    QVERIFY(!QString::fromStdString(c->fix).contains("after the first one"));
    QVERIFY(QString::fromStdString(c->fix).contains("two different axes"));
    // One turn: told to add the second axis.
    const ObservabilityReport one =
        analyzeObservability(withPlan("paper-group1", {hold(300), rot("y", 15, 3), hold(697)}));
    if (const PlanCheck* c1 = find(one, "single_rotation_axis"))
      QVERIFY(QString::fromStdString(c1->fix).contains("second axis"));
    // Stars really on the boresight (group 3) keep the boresight advice, first, and its what-if (stars
    // spread over the field) confirms it.
    const ObservabilityReport g3 = analyzeObservability(Scenario::preset("paper-group3"));
    QCOMPARE(QString::fromStdString(g3.checks.front().code), QString("star_on_boresight"));
    QVERIFY(g3.checks.front().improvement > 5.0);
    // The JSON lists them in the same order, with the amount explained.
    const auto j = observabilityJson(g3);
    QCOMPARE(QString::fromStdString(j.at("checks")[0].at("code").get<std::string>()), QString("star_on_boresight"));
    QCOMPARE(j.at("checks")[0].at("improved_state").get<std::string>(), std::string("alpha_z"));
    QVERIFY(std::abs(j.at("checks")[0].at("improvement_if_fixed").get<double>() - g3.checks.front().improvement) <
            1e-12);
    QVERIFY(j.at("checks")[0].at("sigma_if_fixed").get<double>() < g3.finalSigma[kAlpha + 2] / kArcsec);
  }
};

QTEST_GUILESS_MAIN(TstCheckRanking)
#include "tst_checkranking.moc"
