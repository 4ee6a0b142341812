// SPDX-License-Identifier: GPL-3.0-or-later
// Plan table edits through the model with undo/redo, inline validation, and the scenario form
// refusing invalid values with Scenario::validate()'s reason.
#include <QAbstractSpinBox>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QSignalSpy>
#include <QUndoStack>
#include <QtTest>

#include <nlohmann/json.hpp>
#include "planeditor.h"
#include "planmodel.h"
#include "plantimeline.h"
#include "scenarioform.h"
#include "sky/pointing.h"
#include "units.h"

using namespace starcal;
using namespace starcal::gui;

class TstPlanEditor : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void addRemoveUndoRedo() {
    PlanModel m;
    QCOMPARE(m.rowCount(), 7);  // Plan::paperDefault()
    QVERIFY(m.isValid());
    QCOMPARE(m.duration(), 1000.0);
    Segment s;
    s.type = SegmentType::Hold;
    s.duration = 100.0;
    m.insertSegment(7, s);
    QCOMPARE(m.rowCount(), 8);
    QCOMPARE(m.duration(), 1100.0);
    m.undoStack()->undo();
    QCOMPARE(m.rowCount(), 7);
    QCOMPARE(m.duration(), 1000.0);
    m.undoStack()->redo();
    QCOMPARE(m.rowCount(), 8);
    m.duplicateSegment(7);
    QCOMPARE(m.rowCount(), 9);
    QCOMPARE(m.duration(), 1200.0);
    m.removeSegment(8);
    m.removeSegment(7);
    QCOMPARE(m.rowCount(), 7);
    QCOMPARE(m.undoStack()->count(), 4);
    m.undoStack()->undo();
    m.undoStack()->undo();
    QCOMPARE(m.rowCount(), 9);
  }

  void editCellsUndoRedo() {
    PlanModel m;
    QSignalSpy changed(&m, &PlanModel::planChanged);
    // Row 2 (index 1): rotate z +15 deg/s for 6 s. Make it 30 deg/s: 180 deg in 6 s.
    QVERIFY(m.setData(m.index(1, PlanModel::ColRate), QStringLiteral("30")));
    QCOMPARE(changed.count(), 1);
    QVERIFY(std::abs(m.plan().segments[1].rate - 30 * units::kDeg) < 1e-12);
    QCOMPARE(m.data(m.index(1, PlanModel::ColAngle)).toString(), QStringLiteral("180"));
    // Angle instead of duration: 45 deg at 30 deg/s = 1.5 s, end 301.5 s.
    QVERIFY(m.setData(m.index(1, PlanModel::ColAngle), QStringLiteral("45")));
    QCOMPARE(m.data(m.index(1, PlanModel::ColEnd)).toString(), QStringLiteral("301.5"));
    QVERIFY(!m.plan().segments[1].duration.has_value());
    m.undoStack()->undo();
    QCOMPARE(m.data(m.index(1, PlanModel::ColEnd)).toString(), QStringLiteral("306"));
    m.undoStack()->undo();
    QVERIFY(std::abs(m.plan().segments[1].rate - 15 * units::kDeg) < 1e-12);
    m.undoStack()->redo();
    QVERIFY(std::abs(m.plan().segments[1].rate - 30 * units::kDeg) < 1e-12);
    // Axis and type through the same path.
    QVERIFY(m.setData(m.index(1, PlanModel::ColAxis), QStringLiteral("x")));
    QCOMPARE(m.plan().segments[1].axisName, std::string("x"));
    QVERIFY(m.setData(m.index(1, PlanModel::ColType), QStringLiteral("hold")));
    QCOMPARE(m.plan().segments[1].type, SegmentType::Hold);
    m.undoStack()->undo();
    QCOMPARE(m.plan().segments[1].type, SegmentType::Rotate);
  }

  void refusedAndInvalid() {
    PlanModel m;
    QSignalSpy refused(&m, &PlanModel::editRefused);
    // A value the cell cannot hold is refused and nothing changes.
    QVERIFY(!m.setData(m.index(0, PlanModel::ColUntil), QStringLiteral("abc")));
    QVERIFY(!m.setData(m.index(1, PlanModel::ColDuration), QStringLiteral("-5")));
    QCOMPARE(refused.count(), 2);
    QVERIFY(!m.lastEditError().isEmpty());
    QCOMPARE(m.undoStack()->count(), 0);
    // A well-formed value that makes the plan invalid is kept (so it can be fixed) and shown:
    // segment 3 holds until 500 s; 200 s is before its start (306 s).
    QVERIFY(m.setData(m.index(2, PlanModel::ColUntil), QStringLiteral("200")));
    QVERIFY(!m.isValid());
    QCOMPARE(m.errorRow(), 2);
    QVERIFY2(m.validationError().contains(QStringLiteral("until_s")), qPrintable(m.validationError()));
    // Rows as the operator counts them (issue 12), not the file's segments[2].
    QVERIFY2(m.validationError().startsWith(QStringLiteral("row 3 (hold), until_s")), qPrintable(m.validationError()));
    QVERIFY(!m.validationError().contains(QStringLiteral("segments[")));
    QCOMPARE(m.data(m.index(2, 0), Qt::ToolTipRole).toString(), m.validationError());
    QVERIFY(m.spans().empty());
    m.undoStack()->undo();
    QVERIFY(m.isValid());
    QCOMPARE(m.errorRow(), -1);
  }

  void statusNeverValidWithAnError() {
    // Issue 28: the plan's status line never says "Valid" and "Error" together.
    PlanEditor ed;
    auto* status = ed.findChild<QLabel*>(QStringLiteral("plan-status"));
    QVERIFY(status);
    ed.setWorstCheck(QStringLiteral("error"), QStringLiteral("Every rotation turns about one axis"));
    QVERIFY2(status->text().contains(QStringLiteral("Error:")), qPrintable(status->text()));
    QVERIFY2(!status->text().contains(QStringLiteral("Valid")), qPrintable(status->text()));
    ed.setWorstCheck(QStringLiteral("warning"), QStringLiteral("a weak direction"));
    QVERIFY2(
        status->text().contains(QStringLiteral("Valid plan")) && status->text().contains(QStringLiteral("Warning:")),
        qPrintable(status->text()));
    ed.setWorstCheck(QString(), QString());
    QVERIFY(status->text().contains(QStringLiteral("Valid plan")) && !status->text().contains(QStringLiteral("Error")));
  }

  void moveAndEditorWidget() {
    PlanEditor ed;
    ed.resize(900, 500);
    ed.show();
    QVERIFY(QTest::qWaitForWindowExposed(&ed));
    QVERIFY(ed.timeline()->pointCount() > 10);
    QSignalSpy edited(&ed, &PlanEditor::planEdited);
    ed.model()->moveSegment(1, +1);  // hold first, then the rotation
    QCOMPARE(edited.count(), 1);
    QCOMPARE(ed.plan().segments[2].type, SegmentType::Rotate);
    ed.undoAction()->trigger();
    QCOMPARE(ed.plan().segments[1].type, SegmentType::Rotate);
    ed.redoAction()->trigger();
    QCOMPARE(ed.plan().segments[2].type, SegmentType::Rotate);
    Plan p;
    Segment h;
    h.duration = 10.0;
    p.segments = {h};
    ed.setPlan(p);
    QCOMPARE(ed.model()->rowCount(), 1);
    QVERIFY(!ed.undoAction()->isEnabled());  // loading clears the history
  }

  void scenarioFormRefuses() {
    ScenarioForm f;
    f.setScenario(Scenario::preset("paper-group1"));
    QSignalSpy refused(&f, &ScenarioForm::changeRefused);
    QSignalSpy changed(&f, &ScenarioForm::scenarioChanged);
    auto* lat = f.findChild<QDoubleSpinBox*>(QStringLiteral("site.lat_deg"));
    QVERIFY(lat);
    lat->setValue(89.5);  // validate(): |latitude| <= 89 deg
    QCOMPARE(refused.count(), 1);
    QVERIFY2(f.lastError().contains(QStringLiteral("site.lat_deg")), qPrintable(f.lastError()));
    QVERIFY(std::abs(f.scenario().site.lat - 34.2 * units::kDeg) < 1e-12);
    QVERIFY(std::abs(lat->value() - 34.2) < 1e-9);  // back to the last valid value
    lat->setValue(40.0);
    QCOMPARE(changed.count(), 1);
    QVERIFY(f.lastError().isEmpty());
    QVERIFY(std::abs(f.scenario().site.lat - 40.0 * units::kDeg) < 1e-12);
    auto* noise = f.findChild<QDoubleSpinBox*>(QStringLiteral("star_sensor.noise_arcsec_3sigma.x"));
    QVERIFY(noise);
    QVERIFY(std::abs(noise->value() - 3.0) < 1e-9);  // shown as 3 sigma
    noise->setValue(0.0);
    QVERIFY(f.lastError().contains(QStringLiteral("noise")));
    auto* gyro = f.findChild<QDoubleSpinBox*>(QStringLiteral("imu.gyro_bias_deg_h.z"));
    QVERIFY(gyro);
    QCOMPARE(gyro->suffix(), QStringLiteral(" °/h"));
  }

  void pointAtRows() {
    PlanModel m;
    // Without the sky a point_at cannot be compiled: the plan says so.
    m.setData(m.index(2, PlanModel::ColType), QStringLiteral("point_at"));
    QCOMPARE(m.plan().segments[2].type, SegmentType::PointAt);
    QCOMPARE(m.plan().segments[2].star, std::string("HR7001"));
    QVERIFY(!m.isValid());
    QVERIFY(m.flags(m.index(2, PlanModel::ColAttitude)) & Qt::ItemIsEditable);
    QVERIFY(!(m.flags(m.index(2, PlanModel::ColDuration)) & Qt::ItemIsEditable));
    QVERIFY(m.setData(m.index(2, PlanModel::ColAttitude), QStringLiteral("Vega, roll 30")));
    QCOMPARE(m.plan().segments[2].star, std::string("Vega"));
    QVERIFY(m.plan().segments[2].roll && std::abs(*m.plan().segments[2].roll - 30 * units::kDeg) < 1e-15);
    QCOMPARE(m.data(m.index(2, PlanModel::ColAttitude), Qt::EditRole).toString(), QStringLiteral("Vega, roll 30"));
    QVERIFY(m.setData(m.index(2, PlanModel::ColAttitude), QStringLiteral("HR7557 roll -15")));
    QCOMPARE(m.plan().segments[2].star, std::string("HR7557"));
    QVERIFY(std::abs(*m.plan().segments[2].roll + 15 * units::kDeg) < 1e-15);
    QVERIFY(m.setData(m.index(2, PlanModel::ColAttitude), QStringLiteral("HR7001")));
    QVERIFY(!m.plan().segments[2].roll);
    QVERIFY(!m.setData(m.index(2, PlanModel::ColAttitude), QStringLiteral(", roll 5")));
    QVERIFY(m.lastEditError().contains(QStringLiteral("star")));
    QVERIFY(!m.setData(m.index(2, PlanModel::ColAttitude), QStringLiteral("Vega, roll abc")));
    QVERIFY(m.lastEditError().contains(QStringLiteral("roll")));
    QVERIFY(m.setData(m.index(2, PlanModel::ColRate), QStringLiteral("5")));
    QVERIFY(std::abs(m.plan().segments[2].maxRate - 5 * units::kDeg) < 1e-15);
    // Saved as point_at, and read back.
    const Plan back = Plan::fromJson(m.plan().toJson());
    QCOMPARE(back.segments[2].type, SegmentType::PointAt);
    QCOMPARE(back.segments[2].star, std::string("HR7001"));
    // With the sky the row resolves to a slew that ends on the star.
    m.setResolver([](const Plan& p) {
      Scenario sc = Scenario::preset("paper-group1");
      sc.plan = p;
      sky::resolvePointing(sc);
      return sc.plan;
    });
    QVERIFY2(m.isValid(), qPrintable(m.validationError()));
    QVERIFY(m.spans()[2].end > m.spans()[2].start);
    // The slew's computed times to 0.1 s (issue 28: "11.4074", "311.407"), the typed ones as typed.
    for (int c : {int(PlanModel::ColDuration), int(PlanModel::ColStart), int(PlanModel::ColEnd)}) {
      const QString t = m.data(m.index(2, c)).toString();
      QVERIFY2(!t.contains(QLatin1Char('.')) || t.size() - t.indexOf(QLatin1Char('.')) <= 2, qPrintable(t));
    }
    const double end = m.spans()[2].end;
    QCOMPARE(m.data(m.index(2, PlanModel::ColEnd)).toString().toDouble(), std::round(end * 10) / 10);
    QCOMPARE(m.data(m.index(0, PlanModel::ColDuration)).toString(), QStringLiteral("300"));
    // Named as the operator knows the star (issue 12).
    QVERIFY2(m.data(m.index(2, PlanModel::ColAttitude))
                 .toString()
                 .startsWith(QString::fromUtf8("→ star Vega (α Lyr, HR 7001) (")),
             qPrintable(m.data(m.index(2, PlanModel::ColAttitude)).toString()));
    // An unknown star is named by the plan status.
    QVERIFY(m.setData(m.index(2, PlanModel::ColAttitude), QStringLiteral("HR99999")));
    QVERIFY(!m.isValid());
    QVERIFY2(m.validationError().contains(QStringLiteral("HR99999")), qPrintable(m.validationError()));
    QCOMPARE(m.errorRow(), 2);
    // Undo walks back through the edits.
    m.undoStack()->undo();
    QVERIFY(m.isValid());
    while (m.undoStack()->canUndo()) m.undoStack()->undo();
    QCOMPARE(m.plan().toJson(), Plan::paperDefault().toJson());
  }

  void scenarioFormTuningAndSky() {
    ScenarioForm f;
    f.setScenario(Scenario::preset("paper-group1"));
    QSignalSpy refused(&f, &ScenarioForm::changeRefused);
    // P0 of alpha: unset, the boxes show the matched value (the stated 10', 10', 20') greyed.
    auto* set = f.findChild<QCheckBox*>(QStringLiteral("filter.p0.alpha_arcsec.set"));
    auto* az = f.findChild<QDoubleSpinBox*>(QStringLiteral("filter.p0.alpha_arcsec.z"));
    QVERIFY(set && az);
    QVERIFY(!set->isChecked());
    QVERIFY(!az->isEnabled());
    QVERIFY2(std::abs(az->value() - f.scenario().star.installation.z() / units::kArcsec) < 1e-6,
             qPrintable(az->text()));
    QVERIFY(!f.scenario().filter.p0Alpha);
    set->setChecked(true);  // now set, to the value shown
    QVERIFY(az->isEnabled());
    QVERIFY(f.scenario().filter.p0Alpha.has_value());
    az->setValue(3600.0);
    QVERIFY(std::abs(f.scenario().filter.p0Alpha->z() - 3600.0 * units::kArcsec) < 1e-15);
    QCOMPARE(f.scenario().toJson()["filter"]["p0"]["alpha_arcsec"][2].get<double>(), 3600.0);
    az->setValue(0.0);  // a zero sigma is refused, naming the field
    QCOMPARE(refused.count(), 1);
    QVERIFY2(f.lastError().contains(QStringLiteral("filter.p0.alpha_arcsec")), qPrintable(f.lastError()));
    QVERIFY(std::abs(f.scenario().filter.p0Alpha->z() - 3600.0 * units::kArcsec) < 1e-15);
    set->setChecked(false);
    QVERIFY(!f.scenario().filter.p0Alpha);
    // R: unset follows the sensor noise; set overrides.
    auto* rset = f.findChild<QCheckBox*>(QStringLiteral("filter.r.star_noise_arcsec_3sigma.set"));
    auto* r = f.findChild<QDoubleSpinBox*>(QStringLiteral("filter.r.star_noise_arcsec_3sigma"));
    QVERIFY(rset && r);
    QVERIFY(std::abs(r->value() - 3.0) < 1e-9);
    rset->setChecked(true);
    r->setValue(6.0);
    QVERIFY(std::abs(*f.scenario().filter.starNoise - 2.0 * units::kArcsec) < 1e-15);
    // Q
    auto* qset = f.findChild<QCheckBox*>(QStringLiteral("filter.q.arw_deg_sqrt_h.set"));
    QVERIFY(qset);
    qset->setChecked(true);
    QVERIFY(f.scenario().filter.arw.has_value());
    // Sky
    auto* mask = f.findChild<QDoubleSpinBox*>(QStringLiteral("sky.elevation_mask_deg"));
    QVERIFY(mask);
    mask->setValue(95.0);
    QVERIFY2(f.lastError().contains(QStringLiteral("sky.elevation_mask_deg")), qPrintable(f.lastError()));
    mask->setValue(20.0);
    QVERIFY(std::abs(f.scenario().sky.elevationMask - 20.0 * units::kDeg) < 1e-12);
    auto* sunSet = f.findChild<QCheckBox*>(QStringLiteral("sky.sun_max_elevation_deg.set"));
    QVERIFY(sunSet);
    sunSet->setChecked(true);
    QVERIFY(f.scenario().sky.sunMaxElevation.has_value());
    // Presets: the box asks the window to load one.
    QSignalSpy preset(&f, &ScenarioForm::presetRequested);
    auto* box = f.findChild<QComboBox*>(QStringLiteral("preset"));
    QVERIFY(box);
    const int i = box->findData(QStringLiteral("paper-group3"));
    QVERIFY(i > 0);
    QMetaObject::invokeMethod(box, "activated", Q_ARG(int, i));
    QCOMPARE(preset.count(), 1);
    QCOMPARE(preset.first().first().toString(), QStringLiteral("paper-group3"));
  }
};

QTEST_MAIN(TstPlanEditor)
#include "tst_planeditor.moc"
