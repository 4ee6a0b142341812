// SPDX-License-Identifier: GPL-3.0-or-later
// UiThrottle (widgets/uithrottle.h), the one rate limit of widget updates: at most one update per
// interval, the last one asked for is not lost, now() and reset() drop what was kept.
#include <QtTest>

#include "uithrottle.h"

using starcal::gui::UiThrottle;

class TstUiThrottle : public QObject {
  Q_OBJECT
 private slots:
  void firstRunsAtOnceLaterOnesAreKept() {
    QObject owner;
    UiThrottle t(200, &owner);
    QList<int> shown;
    t.call([&] { shown << 1; });
    QCOMPARE(shown, QList<int>{1});  // nothing ran before: at once
    t.call([&] { shown << 2; });
    t.call([&] { shown << 3; });  // replaces 2
    QCOMPARE(shown, QList<int>{1});
    QVERIFY(t.pending());
    QElapsedTimer clock;
    clock.start();
    QTRY_COMPARE_WITH_TIMEOUT(shown, (QList<int>{1, 3}), 2000);
    QVERIFY2(clock.elapsed() >= 150, "the kept update ran before the interval was over");
    QVERIFY(!t.pending());
    // The kept update restarted the interval: the next call is kept again.
    t.call([&] { shown << 4; });
    QCOMPARE(shown, (QList<int>{1, 3}));
    QTRY_COMPARE_WITH_TIMEOUT(shown, (QList<int>{1, 3, 4}), 2000);
  }

  void nowDropsTheKeptUpdate() {
    QObject owner;
    UiThrottle t(100, &owner);
    QList<int> shown;
    t.call([&] { shown << 1; });
    t.call([&] { shown << 2; });  // kept
    t.now([&] { shown << 9; });   // the end of a run: at once, and 2 never shows after it
    QCOMPARE(shown, (QList<int>{1, 9}));
    QTest::qWait(250);
    QCOMPARE(shown, (QList<int>{1, 9}));
  }

  void resetDropsAndOpens() {
    QObject owner;
    UiThrottle t(100, &owner);
    QList<int> shown;
    t.call([&] { shown << 1; });
    t.call([&] { shown << 2; });
    t.reset();  // a cleared panel: nothing stale shows, the next update is at once
    QVERIFY(!t.pending());
    t.call([&] { shown << 3; });
    QCOMPARE(shown, (QList<int>{1, 3}));
    QTest::qWait(250);
    QCOMPARE(shown, (QList<int>{1, 3}));
  }

  void nothingRunsAfterTheOwnerIsGone() {
    QList<int> shown;
    {
      QObject owner;
      UiThrottle t(50, &owner);
      t.call([&] { shown << 1; });
      t.call([&] { shown << 2; });
    }
    QTest::qWait(150);
    QCOMPARE(shown, QList<int>{1});
  }
};

QTEST_GUILESS_MAIN(TstUiThrottle)
#include "tst_uithrottle.moc"
