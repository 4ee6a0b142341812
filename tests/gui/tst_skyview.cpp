// SPDX-License-Identifier: GPL-3.0-or-later
// The sky view: projection, drawing, and the Sky tab on a pointing plan (issue 6).
#include <QImage>
#include <QTableWidget>
#include <QtTest>

#include "gui/skypanel.h"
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
    const QPointF n = SkyView::project(0, 0, c, R);      // north on the rim, up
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
    // The drawing agrees with SkyView::project without knowing the widget's margins: stars at
    // the zenith, on the north and east horizon and 45 deg up in the south, each found as the
    // centroid of the pixels it changes, must sit where the projection puts them relative to
    // each other (north straight up at radius R, east to the left at R, south-45 at R/2 down).
    v.setFootprints({});
    auto render = [&](std::vector<SkyMark> stars) {
      v.setStars(std::move(stars));
      QImage im(v.size(), QImage::Format_ARGB32);
      im.fill(Qt::black);
      v.render(&im);
      return im;
    };
    const QImage blank = render({});
    auto where = [&](double az, double el) {
      const QImage im = render({{az, el, 0.0, QString()}});
      double sx = 0, sy = 0, n = 0;
      for (int y = 0; y < im.height(); ++y)
        for (int x = 0; x < im.width(); ++x)
          if (im.pixel(x, y) != blank.pixel(x, y)) {
            sx += x;
            sy += y;
            n += 1;
          }
      return n > 0 ? QPointF(sx / n, sy / n) : QPointF(-1e9, -1e9);
    };
    const QPointF c = where(0.0, M_PI / 2), north = where(0.0, 0.02), east = where(M_PI / 2, 0.02),
                  south45 = where(M_PI, M_PI / 4);
    const double R = c.y() - north.y();
    QVERIFY2(
        R > 100,
        qPrintable(QString("zenith (%1, %2), north (%3, %4)").arg(c.x()).arg(c.y()).arg(north.x()).arg(north.y())));
    // Each projected relative to the zenith with the measured radius (0.02 rad above the horizon).
    auto check = [&](const QPointF& got, double az, double el, const char* what) {
      const QPointF want =
          SkyView::project(az, el, c, R / (SkyView::project(0.0, 0.02, QPointF(0, 0), 1.0).y() * -1.0));
      QVERIFY2(QLineF(got, want).length() < 2.5, qPrintable(QString("%1 at (%2, %3), projection says (%4, %5)")
                                                                .arg(what)
                                                                .arg(got.x())
                                                                .arg(got.y())
                                                                .arg(want.x())
                                                                .arg(want.y())));
    };
    check(north, 0.0, 0.02, "north");
    check(east, M_PI / 2, 0.02, "east");
    QVERIFY(east.x() < c.x() - 100);  // east to the left, looking up
    check(south45, M_PI, M_PI / 4, "south at 45 deg");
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
