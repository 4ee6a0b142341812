// SPDX-License-Identifier: GPL-3.0-or-later
// The "Design plan..." dialog: the search runs on a worker thread (the GUI thread keeps
// delivering events, progress arrives), and the loaded plan is one undoable step of the plan
// model (what the main window's hook does).
#include <QComboBox>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QTimer>
#include <QUndoStack>
#include <QtTest>

#include "gui/designdialog.h"
#include "planmodel.h"

using namespace starcal;

class TstDesignDialog : public QObject {
  Q_OBJECT
 private slots:
  void designAndLoad() {
    const Scenario sc = Scenario::preset("paper-group1");
    gui::PlanModel model;
    model.setPlan(sc.plan);
    int loads = 0;
    gui::DesignDialog d(sc, [&](const Plan& p) {
      ++loads;
      model.changePlan(p, QStringLiteral("Design plan"));
    });
    d.show();
    const auto edits = d.findChildren<QLineEdit*>();
    QVERIFY(!edits.isEmpty());
    edits[0]->setText(QStringLiteral("alpha=3,3,6"));
    d.findChildren<QComboBox*>()[0]->setCurrentIndex(2);  // manual
    int ticks = 0;
    QTimer probe;
    connect(&probe, &QTimer::timeout, [&] { ++ticks; });
    probe.start(5);
    QSignalSpy spy(&d, &gui::DesignDialog::finished);
    d.startDesign();
    QVERIFY(d.running());
    QVERIFY(spy.wait(120000));
    QCOMPARE(spy.at(0).at(0).toBool(), true);
    QVERIFY2(ticks > 0, "the GUI thread was blocked during the search");
    QVERIFY(d.findChildren<QProgressBar*>()[0]->value() == 1000);
    QVERIFY(d.result() && d.result()->reached);
    const Plan designed = d.result()->plan;
    QPushButton* load = nullptr;
    for (QPushButton* b : d.findChildren<QPushButton*>())
      if (b->text().contains(QStringLiteral("Load"))) load = b;
    QVERIFY(load && load->isEnabled());
    load->click();
    QCOMPARE(loads, 1);
    QCOMPARE(model.plan().segments.size(), designed.segments.size());
    QVERIFY(model.undoStack()->canUndo());
    model.undoStack()->undo();
    QCOMPARE(model.plan().segments.size(), sc.plan.segments.size());
  }
};

QTEST_MAIN(TstDesignDialog)
#include "tst_designdialog.moc"
