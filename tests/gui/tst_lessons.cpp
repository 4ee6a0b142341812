// SPDX-License-Identifier: GPL-3.0-or-later
// The Lessons menu (issue 28 item 5): every step of every lesson loads its plan, runs the
// prediction, shows its sentence in the lesson bar and the degree plot of its state group on the
// Observability tab; the sentences' claims hold for the prediction of their plans; the menu and
// Previous / Next walk the steps; the texts are in zh_CN too; a lesson or step that does not
// exist is refused with a message.
#include <qcustomplot.h>
#include <QAction>
#include <QLabel>
#include <QMenuBar>
#include <QTabWidget>
#include <QtTest>

#include "gui/i18n.h"
#include "gui/lessons.h"
#include "gui/mainwindow.h"
#include "gui/observabilitycontroller.h"
#include "gui/panels.h"
#include "observabilityplot.h"
#include "planeditor.h"
#include "planmodel.h"
#include "states.h"
#include "units.h"

using namespace starcal;
using namespace starcal::gui;

namespace {

/// The prediction the window shows for its scenario, once it has landed (null after 60 s).
ObservabilityPtr waitForPrediction(MainWindow& w) {
  QElapsedTimer t;
  t.start();
  while (t.elapsed() < 60000) {
    if (!w.observability()->busy())
      if (ObservabilityPtr r = w.observability()->lastFor(w.runnableScenario())) return r;
    QTest::qWait(50);
  }
  return nullptr;
}

double alphaArcsec(const ObservabilityReport& r, int axis) { return r.finalSigma[kAlpha + axis] / units::kArcsec; }

}  // namespace

class TstLessons : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QVERIFY(installLanguage("en"));
  }

  void everyStepShowsItsPlanTextAndPlot_data() {
    QTest::addColumn<int>("lesson");
    QTest::addColumn<int>("step");
    const std::vector<Lesson> all = lessons();
    QVERIFY(all.size() >= 2);
    int steps = 0;
    for (std::size_t l = 0; l < all.size(); ++l)
      for (std::size_t s = 0; s < all[l].steps.size(); ++s, ++steps)
        QTest::newRow(qPrintable(QStringLiteral("%1.%2 %3").arg(l + 1).arg(s + 1).arg(all[l].steps[s].title)))
            << int(l + 1) << int(s + 1);
    QCOMPARE(steps, 7);  // the seven plans
  }
  void everyStepShowsItsPlanTextAndPlot() {
    if (!ObservabilityController::available()) QSKIP("core built without the observability analysis");
    QFETCH(int, lesson);
    QFETCH(int, step);
    const LessonStep want = lessons()[std::size_t(lesson - 1)].steps[std::size_t(step - 1)];
    MainWindow w;
    w.setQuiet(true);
    w.resize(1366, 740);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QString err;
    QVERIFY2(w.openLesson(lesson, step, &err), qPrintable(err));
    QCOMPARE(w.lessonNumber(), lesson);
    QCOMPARE(w.lessonStep(), step);
    // The plan loaded: the editor's plan is the step's.
    QVERIFY(w.planEditor()->model()->plan().toJson() == want.scenario().plan.toJson());
    // The sentence shown, in the visible lesson bar.
    QVERIFY(w.lessonBar()->isVisible());
    QCOMPARE(w.lessonText()->text(), want.text);
    QVERIFY(!want.text.isEmpty());
    // The plot shown: the Observability tab, the step's group, its curves from this plan's prediction.
    QCOMPARE(w.tabs()->currentWidget(), static_cast<QWidget*>(w.observabilityPanel()));
    const ObservabilityPtr r = waitForPrediction(w);
    QVERIFY2(r, "no prediction within 60 s");
    ObservabilityPlot* plot = w.observabilityPanel()->plot();
    QVERIFY(plot->isVisible());
    QCOMPARE(plot->group(), want.group);
    QCOMPARE(plot->plot()->graphCount(), 3);
    QCOMPARE(plot->pointCount(), int(r->curve.size()));
    QVERIFY(plot->pointCount() > 10);
    // The curve ends on the prediction's final degree of the group's first state.
    const auto last = plot->plot()->graph(0)->data()->constEnd() - 1;
    QVERIFY(std::abs(last->value / r->curve.back().degree[want.group] - 1.0) < 1e-9);
  }

  void sentencesHoldForThePrediction() {
    // What each sentence says, against the prediction of its plan (final 1-sigma, arcsec).
    if (!ObservabilityController::available()) QSKIP("core built without the observability analysis");
    MainWindow w;
    w.setQuiet(true);
    w.show();
    auto predict = [&](int l, int s) {
      QString err;
      if (!w.openLesson(l, s, &err)) qWarning("%s", qPrintable(err));
      return waitForPrediction(w);
    };
    const ObservabilityPtr hold = predict(1, 1), boresight = predict(1, 2), other = predict(1, 3), two = predict(1, 4),
                           paper = predict(2, 1), narrow = predict(2, 2), designed = predict(2, 3);
    for (const auto& r : {hold, boresight, other, two, paper, narrow, designed}) QVERIFY(r);
    qInfo(
        "alpha_z: hold %.3g, boresight turn %.3g, other axis %.3g, two axes %.3g, paper %.3g, narrow %.3g, "
        "designed %.3g arcsec (designed plan %.0f s)",
        alphaArcsec(*hold, 2), alphaArcsec(*boresight, 2), alphaArcsec(*other, 2), alphaArcsec(*two, 2),
        alphaArcsec(*paper, 2), alphaArcsec(*narrow, 2), alphaArcsec(*designed, 2), designed->duration);
    // Hold: alpha_z is not separated (near 140"); a boresight turn: alpha_x, y below 1", alpha_z still > 100".
    QVERIFY(alphaArcsec(*hold, 2) > 100.0 && alphaArcsec(*hold, 2) < 180.0);
    QVERIFY(alphaArcsec(*boresight, 0) < 1.0 && alphaArcsec(*boresight, 1) < 1.0);
    QVERIFY(alphaArcsec(*boresight, 2) > 100.0 && alphaArcsec(*boresight, 2) < 160.0);
    // Another axis: alpha_z near 1.3", alpha_x near 3", nabla_y near 15 ug.
    QVERIFY(alphaArcsec(*other, 2) < 2.0);
    QVERIFY(alphaArcsec(*other, 0) > 2.0 && alphaArcsec(*other, 0) < 4.0);
    QVERIFY(other->finalSigma[kNabla + 1] / units::kMicroG > 10.0 &&
            other->finalSigma[kNabla + 1] / units::kMicroG < 20.0);
    // Two axes: every alpha to about 1" or better, nabla_y about 3 ug, no error among the checks.
    for (int a = 0; a < 3; ++a) QVERIFY(alphaArcsec(*two, a) < 1.5);
    QVERIFY(two->finalSigma[kNabla + 1] / units::kMicroG < 4.5);
    for (const PlanCheck& c : two->checks) QVERIFY2(c.severity != "error", c.code.c_str());
    // The paper plan, then the narrow field: alpha_z from about 1.3" to about 8.5".
    QVERIFY(alphaArcsec(*paper, 0) < 1.0 && alphaArcsec(*paper, 1) < 0.5 && alphaArcsec(*paper, 2) < 2.0);
    QVERIFY(alphaArcsec(*narrow, 2) > 5.0 && alphaArcsec(*narrow, 2) < 12.0);
    // The designed plan: 3" on every alpha, about 100 s.
    for (int a = 0; a < 3; ++a) QVERIFY(alphaArcsec(*designed, a) < 3.0);
    QVERIFY(designed->duration < 200.0 && designed->duration < paper->duration / 5.0);
  }

  void menuAndStepsWalkTheLesson() {
    MainWindow w;
    w.setQuiet(true);
    w.show();
    QMenu* menu = nullptr;
    for (QAction* a : w.menuBar()->actions())
      if (a->text() == QStringLiteral("&Lessons")) menu = a->menu();
    if (!menu) QFAIL("no Lessons menu");
    QAction *first = nullptr, *next = nullptr, *prev = nullptr, *end = nullptr;
    for (QAction* a : menu->actions()) {
      if (a->text().startsWith(QStringLiteral("&1. "))) first = a;
      if (a->text().contains(QStringLiteral("Next step"))) next = a;
      if (a->text().contains(QStringLiteral("Previous step"))) prev = a;
      if (a->text().contains(QStringLiteral("End lesson"))) end = a;
    }
    if (!first || !next || !prev || !end) QFAIL("the Lessons menu lacks a lesson or a step action");
    QVERIFY(!next->isEnabled() && !prev->isEnabled() && !w.lessonBar()->isVisible());
    first->trigger();  // unmodified: no question
    QCOMPARE(w.lessonNumber(), 1);
    QCOMPARE(w.lessonStep(), 1);
    QVERIFY(!prev->isEnabled() && next->isEnabled());
    next->trigger();
    QCOMPARE(w.lessonStep(), 2);
    QCOMPARE(w.lessonText()->text(), lessons()[0].steps[1].text);
    prev->trigger();
    QCOMPARE(w.lessonStep(), 1);
    for (int k = 1; k < int(lessons()[0].steps.size()); ++k) next->trigger();
    QVERIFY(!next->isEnabled());
    end->trigger();
    QVERIFY(!w.lessonBar()->isVisible());
    QCOMPARE(w.lessonNumber(), 0);
  }

  void refusesWhatDoesNotExist() {
    MainWindow w;
    w.setQuiet(true);
    QString err;
    QVERIFY(!w.openLesson(0, 1, &err));
    QVERIFY2(err.contains(QStringLiteral("No lesson 0")), qPrintable(err));
    QVERIFY(!w.openLesson(int(lessons().size()) + 1, 1, &err));
    QVERIFY(!w.openLesson(1, 99, &err));
    QVERIFY2(err.contains(QStringLiteral("no step 99")), qPrintable(err));
    QCOMPARE(w.lessonNumber(), 0);
  }

  void lessonsInChinese() {
    const std::vector<Lesson> en = lessons();
    QVERIFY(installLanguage("zh_CN"));
    const std::vector<Lesson> zh = lessons();
    const QRegularExpression han(QStringLiteral("[\\x{4e00}-\\x{9fff}]"));
    QCOMPARE(zh.size(), en.size());
    for (std::size_t l = 0; l < zh.size(); ++l) {
      QVERIFY2(zh[l].title != en[l].title && zh[l].title.contains(han), qPrintable(zh[l].title));
      for (std::size_t s = 0; s < zh[l].steps.size(); ++s) {
        QVERIFY2(zh[l].steps[s].title.contains(han), qPrintable(zh[l].steps[s].title));
        QVERIFY2(zh[l].steps[s].text != en[l].steps[s].text && zh[l].steps[s].text.contains(han),
                 qPrintable(zh[l].steps[s].text));
      }
    }
    {
      MainWindow w;
      w.setQuiet(true);
      QVERIFY(w.openLesson(1, 2));
      QCOMPARE(w.lessonText()->text(), zh[0].steps[1].text);
      QVERIFY(w.lessonBar()->findChild<QLabel*>(QStringLiteral("lesson-title"))->text().contains(han));
    }
    QVERIFY(installLanguage("en"));
  }
};

QTEST_MAIN(TstLessons)
#include "tst_lessons.moc"
