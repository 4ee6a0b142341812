// SPDX-License-Identifier: GPL-3.0-or-later
// The sky view: projection, drawing, and the Sky tab on a pointing plan (issue 6).
#include <QtTest>
#include <QImage>
#include <QTableWidget>

#include "skypanel.h"
#include "skyview.h"
#include "units.h"

using namespace starcal;

class TstSkyView : public QObject {
  Q_OBJECT
 private slots:
  void projection() {
    const QPointF c(100, 100);
    const double R = 90;
    QCOMPARE(SkyView::project(0.3, M_PI / 2, c, R), c);  // zenith at the centre
    const QPointF n = SkyView::project(0, 0, c, R);       // north on the rim, up
    QVERIFY(std::abs(n.x() - 100) < 1e-9 && std::abs(n.y() - 10) < 1e-9);
    const QPointF e = SkyView::project(M_PI / 2, 0, c, R);  // east to the left (looking up)
    QVERIFY(std::abs(e.x() - 10) < 1e-9 && std::abs(e.y() - 100) < 1e-9);
    const QPointF s45 = SkyView::project(M_PI, M_PI / 4, c, R);  // south at 45 deg: half-way down
    QVERIFY(std::abs(s45.y() - 145) < 1e-9);
  }
  void drawsStarsAndFootprints() {
    SkyView v;
    v.resize(400, 400);
    v.setStars({{0.0, 1.2, 0.0, "bright"}});
    v.setFootprints({{{{1.0, 0.5, 0, {}}, {1.1, 0.5, 0, {}}, {1.1, 0.6, 0, {}}, {1.0, 0.6, 0, {}}}, "1"}});
    QImage img(v.size(), QImage::Format_ARGB32);
    v.render(&img);
    // The bright star near the zenith to the north paints a light pixel where it projects.
    const QPointF p = SkyView::project(0.0, 1.2, QRectF(QRectF(v.rect()).adjusted(28, 34, -28, -28)).center(),
                                       0.5 * std::min(400 - 56.0, 400 - 62.0));
    const QColor col = img.pixelColor(p.toPoint());
    QVERIFY2(col.lightness() > 150, qPrintable(QString::number(col.lightness())));
  }
  void skyTabForPointingPlan() {
    gui::SkyPanel panel;
    panel.resize(900, 500);
    panel.showScenario(Scenario::preset("sky-wide"));
    QVERIFY2(panel.view()->stars().size() > 1000, qPrintable(panel.message()));
    QVERIFY(panel.view()->footprints().size() >= 4);  // one per dwell
    QVERIFY(panel.dwellTable()->rowCount() > 4);
    QVERIFY(panel.message().contains("every dwell"));
    // A narrow field with the bundled catalogue: StarCal says so and suggests a deeper one.
    Scenario narrow = Scenario::preset("paper-group2");
    narrow.star.mode = StarMode::Catalog;
    narrow.star.catalog = "bundled";
    panel.showScenario(narrow);
    QVERIFY2(panel.message().contains("deeper catalogue"), qPrintable(panel.message()));
  }
};

QTEST_MAIN(TstSkyView)
#include "tst_skyview.moc"
