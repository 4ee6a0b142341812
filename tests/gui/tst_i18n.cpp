// SPDX-License-Identifier: GPL-3.0-or-later
// Both compiled-in languages load and translate the window; switching back restores English.
#include <QFile>
#include <QMenuBar>
#include <QPointer>
#include <QRegularExpression>
#include <QtTest>
#include <nlohmann/json.hpp>

#include <algorithm>

#include <QListWidget>
#include <QProcess>
#include <QSignalSpy>
#include <QTemporaryDir>

#include "gui/i18n.h"
#include "gui/livepanels.h"
#include "gui/mainwindow.h"
#include "gui/panels.h"
#include "gui_test_util.h"
#include "observability.h"
#include "scenario.h"
#include "verdict.h"

using starcal::Scenario;
using namespace starcal;

namespace {
bool hasChinese(const QString& s) {
  for (QChar c : s)
    if (c.unicode() >= 0x4E00 && c.unicode() <= 0x9FFF) return true;
  return false;
}
QString pdfPage1(const QString& pdf) {
  QProcess p;
  p.start(QStringLiteral("pdftotext"),
          {QStringLiteral("-f"), QStringLiteral("1"), QStringLiteral("-l"), QStringLiteral("1"), QStringLiteral("-enc"),
           QStringLiteral("UTF-8"), pdf, QStringLiteral("-")});
  if (!p.waitForFinished(60000) || p.exitCode() != 0) return QStringLiteral("pdftotext failed");
  return QString::fromUtf8(p.readAllStandardOutput());
}
}  // namespace

using namespace starcal::gui;

class TstI18n : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  // lupdate's heuristics fill a changed string's translation with the old one and marks such as
  // "{1?}"; lrelease ships unfinished translations, so they reached the window ("Tolerance U <= 10"
  // (k = 2): met {1?} {2)?}" after a merge). No translation may carry them, and the English file's
  // unfinished entries stay empty (the source text is shown).
  void noHeuristicLeftoversInTranslations() {
    const QRegularExpression mark(QStringLiteral(R"(<translation[^>]*>[^<]*\{[0-9][^<}]*\?\})"));
    const QRegularExpression enUnfinished(QStringLiteral(R"(<translation type="unfinished">[^<]+</translation>)"));
    for (const char* lang : {"en", "zh_CN"}) {
      QFile f(QStringLiteral(STARCAL_SOURCE_DIR "/resources/i18n/starcal_%1.ts").arg(QLatin1String(lang)));
      QVERIFY2(f.open(QIODevice::ReadOnly), qPrintable(f.fileName()));
      const QString ts = QString::fromUtf8(f.readAll());
      const QRegularExpressionMatch m = mark.match(ts);
      QVERIFY2(!m.hasMatch(), qPrintable(f.fileName() + ": " + m.captured(0)));
      if (QLatin1String(lang) == QLatin1String("en")) {
        const QRegularExpressionMatch u = enUnfinished.match(ts);
        QVERIFY2(!u.hasMatch(), qPrintable(f.fileName() + ": " + u.captured(0)));
      }
    }
  }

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

  void coreSentencesInChinese() {
    // Every check of a hold-only plan and of a one-turn plan, and every reason of a run without a
    // star update, in zh_CN: not the core's English sentences (issue 12).
    Scenario a = Scenario::preset("paper-group1");
    a.plan.segments.resize(1);
    a.plan.segments[0].until = 1000.0;
    std::vector<PlanCheck> checks = analyzeObservability(a).checks;
    const auto more = analyzeObservability(starcal::gui::test::shortScenario()).checks;
    checks.insert(checks.end(), more.begin(), more.end());
    // The 1x1 deg field with the bundled catalogue: the sky module's few_catalog_stars check too.
    const auto narrow = analyzeObservability(Scenario::preset("sky-narrow")).checks;
    QVERIFY(
        std::any_of(narrow.begin(), narrow.end(), [](const PlanCheck& c) { return c.code == "few_catalog_stars"; }));
    checks.insert(checks.end(), narrow.begin(), narrow.end());
    QVERIFY(checks.size() >= 2);
    RunResult r;
    r.scenario = Scenario::preset("paper-group1");
    r.finalSigma = StateVec::Constant(1e-3);
    VerdictOptions vo;
    vo.alphaTolerance = 10 * units::kArcsec;
    vo.target[kEps] = 1e-9;
    vo.stopReason = "operator";
    Verdict v = computeVerdict(r, vo);
    QVERIFY(v.reasons.size() >= 3);
    {
      // Issue 22's reasons: the axis maps (alignment tilt, installation outside its prior) and the
      // time offset's searches (found, beyond the range, not determined).
      RunResult q = r;
      AlignmentResult al;
      al.t = 20;
      al.C_n_m = eulerToDcm(Euler{0.0, 3.1, 0.5});
      q.alignment = al;
      q.finalEst[kAlpha] = 0.1;
      TimeOffsetReport to;
      to.prior = 0.05;
      to.maxOffset = 1.0;
      to.estimate = 0.5;
      to.sigma = 1e-5;
      TimeOffsetFinding f;
      f.best = 0.5;
      f.sigma = 1e-5;
      f.excluded = f.reset = true;
      to.findings = {f};
      q.timeOffset = to;
      VerdictOptions qo;
      qo.sigma0 = StateVec::Constant(1e-3);
      for (int k = 0; k < 4; ++k) {
        if (k == 1) q.timeOffset->estimate = 0.4;             // disagrees
        if (k == 2) q.timeOffset->findings[0].reset = false;  // changed
        if (k == 3) q.timeOffset->findings[0].atEdge = true;  // beyond the range
        for (const VerdictReason& x : computeVerdict(q, qo).reasons) v.reasons.push_back(x);
      }
      q.timeOffset->findings.clear();
      q.timeOffset->sigma = 0.05;  // not determined
      for (const VerdictReason& x : computeVerdict(q, qo).reasons) v.reasons.push_back(x);
      for (const char* code :
           {"alignment_tilt_far", "installation_outside_prior", "time_offset_beyond_prior", "time_offset_not_checked"})
        QVERIFY2(
            std::any_of(v.reasons.begin(), v.reasons.end(), [&](const VerdictReason& x) { return x.code == code; }),
            code);
    }
    QVERIFY(installLanguage("zh_CN"));
    for (const PlanCheck& c : checks) {
      const QString t = checkDisplayText(c);
      QVERIFY2(hasChinese(t), qPrintable(t));
      QVERIFY2(!t.contains(withStateSymbols(QString::fromStdString(c.message))), qPrintable(t));
      QVERIFY2(!t.contains(withStateSymbols(QString::fromStdString(c.fix))), qPrintable(t));
    }
    for (const VerdictReason& x : v.reasons) {
      const QString t = verdictReasonText(x);
      QVERIFY2(hasChinese(verdictMessageText(x)), qPrintable(t));
      QVERIFY2(!t.contains(withStateSymbols(QString::fromStdString(x.message))), qPrintable(t));
    }
    // English: the core's sentences, word for word.
    QVERIFY(installLanguage("en"));
    for (const PlanCheck& c : checks)
      QVERIFY(checkDisplayText(c).contains(withStateSymbols(QString::fromStdString(c.message))));
    for (const VerdictReason& x : v.reasons)
      QCOMPARE(verdictMessageText(x), withStateSymbols(QString::fromStdString(x.message)));
  }

  void chineseWindowAndCertificate() {
    // A zh_CN run: the banner's reason, the Observability tab's checks and page 1 of the
    // certificate are in Chinese.
    QVERIFY(installLanguage("zh_CN"));
    QTemporaryDir dir;
    {
      MainWindow w;
      w.setQuiet(true);
      w.resize(1366, 740);
      w.show();
      QVERIFY(QTest::qWaitForWindowExposed(&w));
      w.setScenario(starcal::gui::test::shortScenario());
      w.setRunSpeed(0.0);
      QSignalSpy finished(&w, &MainWindow::runFinished);
      w.startRun();
      QVERIFY(finished.wait(120000));
      QTRY_VERIFY_WITH_TIMEOUT(w.observability()->last() && !w.observability()->busy(), 30000);
      const RunOutcome& o = w.lastOutcome();
      const VerdictReason* first = firstVerdictReason(o.verdict);
      QVERIFY(first);
      const QString banner = w.resultBanner()->text();
      QVERIFY2(!banner.contains(QString::fromStdString(first->message).left(20)), qPrintable(banner));
      QVERIFY2(hasChinese(banner.section(QLatin1Char('\n'), -1)), qPrintable(banner));
      QListWidget* checks = w.observabilityPanel()->checks();
      QVERIFY(checks->count() >= 1);
      const ObservabilityPtr obs = w.observability()->last();
      QVERIFY(!obs->checks.empty());
      for (int i = 0; i < checks->count(); ++i)
        QVERIFY2(hasChinese(checks->item(i)->text()), qPrintable(checks->item(i)->text()));
      const QString pdf = dir.filePath(QStringLiteral("zh.pdf"));
      QString err;
      QVERIFY2(w.exportReport(pdf, &err), qPrintable(err));
      const QString page1 = pdfPage1(pdf);
      QVERIFY2(hasChinese(page1), qPrintable(page1));
      for (const VerdictReason& x : o.verdict.reasons)
        QVERIFY2(!page1.contains(QString::fromStdString(x.message).left(24)),
                 qPrintable(QString::fromStdString(x.message) + "\n" + page1));
      QVERIFY2(page1.contains(verdictMessageText(*first).left(6)), qPrintable(page1));
    }
    QVERIFY(installLanguage("en"));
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
