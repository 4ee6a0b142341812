// SPDX-License-Identifier: GPL-3.0-or-later
// Both compiled-in languages load and translate the window; switching back restores English.
#include <QMenuBar>
#include <QtTest>

#include "i18n.h"
#include "mainwindow.h"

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

  void savedChoice() {
    saveLanguage("zh_CN");
    QCOMPARE(preferredLanguage(), QString("zh_CN"));
    saveLanguage("en");
    QCOMPARE(preferredLanguage(), QString("en"));
  }
};

QTEST_MAIN(TstI18n)
#include "tst_i18n.moc"
