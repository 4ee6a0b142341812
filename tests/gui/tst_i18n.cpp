// SPDX-License-Identifier: GPL-3.0-or-later
// Both compiled-in languages load and translate the window; switching back restores English.
#include <QMenuBar>
#include <QPointer>
#include <nlohmann/json.hpp>
#include <QtTest>

#include "i18n.h"
#include "livepanels.h"
#include "mainwindow.h"
#include "scenario.h"

using starcal::Scenario;

using namespace starcal::gui;

class TstI18n : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void bothLanguagesLoad() {
    QCOMPARE(availableLanguages(), QStringList({"en", "zh_CN"}));
    QVERIFY(QFile::exists(":/i18n/starcal_en.qm"));
    QVERIFY(QFile::exists(":/i18n/starcal_zh_CN.qm"));
    QVERIFY(installLanguage("zh_CN"));
    QCOMPARE(QCoreApplication::translate("starcal::gui::MainWindow", "&File"), QString::fromUtf8("文件(&F)"));
    QCOMPARE(QCoreApplication::translate("starcal::gui::TimePlot", "time [s]"), QString::fromUtf8("时间 [s]"));
    {
      MainWindow w;
      w.setQuiet(true);
      QCOMPARE(w.menuBar()->actions().first()->text(), QString::fromUtf8("文件(&F)"));
    }
    QVERIFY(installLanguage("en"));
    QCOMPARE(QCoreApplication::translate("starcal::gui::MainWindow", "&File"), QString("&File"));
    MainWindow w;
    w.setQuiet(true);
    QCOMPARE(w.menuBar()->actions().first()->text(), QString("&File"));
  }

  void switchWithoutRestart() {
    QVERIFY(installLanguage("en"));
    auto* w = new MainWindow;
    w->setAttribute(Qt::WA_DeleteOnClose);
    w->show();
    Scenario sc = Scenario::preset("paper-group5");
    sc.site.lat = 40.5 * 0.017453292519943295;
    w->setScenario(sc);
    // The source and its file come along too (issue 12).
    w->sourceSelector()->setReplayFile(QStringLiteral("/data/session.scr"));
    w->sourceSelector()->setSource(SourceSelector::Source::Replay);
    MainWindow* rebuilt = nullptr;
    followLanguageChanges(w, true, [&](MainWindow* n) { rebuilt = n; });
    QPointer<MainWindow> old(w);
    // Settings > Language > 简体中文
    QAction* zh = nullptr;
    for (QAction* a : w->findChildren<QAction*>())
      if (a->text() == QString::fromUtf8("简体中文")) zh = a;
    QVERIFY(zh);
    zh->trigger();
    QTRY_VERIFY(rebuilt != nullptr);
    QCOMPARE(rebuilt->menuBar()->actions().first()->text(), QString::fromUtf8("文件(&F)"));
    QCOMPARE(preferredLanguage(), QString("zh_CN"));
    // The edited scenario came along, and the old window is gone.
    QVERIFY(std::abs(rebuilt->scenario().site.lat - sc.site.lat) < 1e-12);
    QVERIFY(rebuilt->scenario().plan.toJson() == sc.plan.toJson());
    QVERIFY(rebuilt->sourceSelector()->source() == SourceSelector::Source::Replay);
    QCOMPARE(rebuilt->sourceSelector()->replayFile(), QStringLiteral("/data/session.scr"));
    QTRY_VERIFY(old.isNull());
    QVERIFY(rebuilt->isVisible());
    // And back.
    MainWindow* second = rebuilt;
    rebuilt = nullptr;
    QAction* en = nullptr;
    for (QAction* a : second->findChildren<QAction*>())
      if (a->text() == QStringLiteral("English")) en = a;
    QVERIFY(en);
    en->trigger();
    QTRY_VERIFY(rebuilt != nullptr);
    QCOMPARE(rebuilt->menuBar()->actions().first()->text(), QString("&File"));
    QVERIFY(std::abs(rebuilt->scenario().site.lat - sc.site.lat) < 1e-12);
    delete rebuilt;
  }

  void savedChoice() {
    saveLanguage("zh_CN");
    QCOMPARE(preferredLanguage(), QString("zh_CN"));
    saveLanguage("en");
    QCOMPARE(preferredLanguage(), QString("en"));
  }
};

QTEST_MAIN(TstI18n)
#include "tst_i18n.moc"
