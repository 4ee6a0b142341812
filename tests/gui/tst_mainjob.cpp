// SPDX-License-Identifier: GPL-3.0-or-later
// The main job (README, `bash scripts/setup.sh run` without a display) prints nothing alarming:
// no QPainter or QCPLayer warnings from plots drawn at zero size, no progress updates run
// together on one line. Runs the same two commands as scripts/setup.sh ("run", no display).
#include <qcustomplot.h>
#include <QProcess>
#include <QSplitter>
#include <QTemporaryDir>
#include <QtTest>

#include "plotstyle.h"

namespace {

const QString kBin = QStringLiteral(STARCAL_BINARY_DIR "/app");

/// Lines of Qt's own warnings that mean something was drawn wrongly.
QStringList alarming(const QString& err) {
  QStringList bad;
  for (const QString& l : err.split('\n'))
    if (l.contains("QPainter") || l.contains("QCPLayer") || l.contains("QObject::") || l.contains("QWidget::"))
      bad << l;
  return bad;
}

QStringList g_messages;
void collect(QtMsgType, const QMessageLogContext&, const QString& m) { g_messages << m; }

}  // namespace

class TstMainJob : public QObject {
  Q_OBJECT
 private slots:
  void workbenchScriptedRunIsQuiet() {
    QTemporaryDir d;
    QProcess p;
    p.setWorkingDirectory(d.path());
    // scripts/setup.sh run, no display: the workbench in its scripted mode on the offscreen platform.
    p.start(kBin + "/starcal", {"-platform", "offscreen", "--preset", "paper-group1", "--run", "--screenshot",
                                "out/paper-group1.png", "--report", "out/paper-group1.pdf", "--quit"});
    QVERIFY(p.waitForFinished(120000));
    const QString err = QString::fromUtf8(p.readAllStandardError());
    QCOMPARE(p.exitCode(), 0);
    QVERIFY2(alarming(err).isEmpty(), qPrintable(alarming(err).join('\n')));
    QVERIFY(QFileInfo(d.filePath("out/paper-group1.png")).size() > 0);
    QVERIFY(QFileInfo(d.filePath("out/paper-group1.pdf")).size() > 0);
  }

  void cliRunIsQuiet() {
    QTemporaryDir d;
    QProcess p;
    p.setWorkingDirectory(d.path());
    p.start(kBin + "/starcal-cli", {"run", "--preset", "paper-group1", "--out", "out/paper-group1"});
    QVERIFY(p.waitForFinished(120000));
    const QString err = QString::fromUtf8(p.readAllStandardError());
    QCOMPARE(p.exitCode(), 0);
    QVERIFY2(alarming(err).isEmpty(), qPrintable(err));
    // Progress into a pipe: whole lines (never "1.0 %100.0 %").
    QVERIFY2(!err.contains('\r'), qPrintable(err));
    for (const QString& l : err.split('\n', Qt::SkipEmptyParts))
      if (l.contains('%')) QVERIFY2(l.count('%') == 1, qPrintable(l));
  }

  void collapsedPlotDrawsNothing() {
    // A splitter pane collapsed to 0 px: QCustomPlot would replot into a null pixmap and print
    // "QPainter::begin: Paint device returned engine == 0" for each layer.
    QSplitter split(Qt::Vertical);
    auto* plot = new QCustomPlot(&split);
    starcal::gui::stylePlot(plot);
    plot->addGraph()->setData(QVector<double>{0, 1, 2}, QVector<double>{1, 3, 2});
    split.addWidget(new QWidget);
    split.resize(400, 300);
    split.show();
    QVERIFY(QTest::qWaitForWindowExposed(&split));
    g_messages.clear();
    const QtMessageHandler old = qInstallMessageHandler(collect);
    split.setSizes({0, 300});
    QCoreApplication::processEvents();
    plot->resize(400, 0);
    QCoreApplication::processEvents();
    QTest::qWait(50);
    qInstallMessageHandler(old);
    QVERIFY2(alarming(g_messages.join('\n')).isEmpty(), qPrintable(g_messages.join('\n')));
    // It grows back and draws at its new size.
    split.setSizes({150, 150});
    QCoreApplication::processEvents();
    QTest::qWait(50);
    QVERIFY(plot->height() > 0);
    QCOMPARE(plot->viewport().size(), plot->size());
  }
};

QTEST_MAIN(TstMainJob)
#include "tst_mainjob.moc"
