// SPDX-License-Identifier: GPL-3.0-or-later
#include "skypanel.h"

#include <cmath>

#include <QHeaderView>
#include <QLabel>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include "plan.h"
#include "sky/catalog_source.h"
#include "sky/observe.h"
#include "sky/pointing.h"
#include "sky/visibility.h"
#include "skyview.h"
#include "units.h"

namespace starcal::gui {

SkyPanel::SkyPanel(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("sky-panel"));
  auto* split = new QSplitter(Qt::Horizontal, this);
  view_ = new SkyView(split);
  auto* right = new QWidget(split);
  auto* rl = new QVBoxLayout(right);
  rl->setContentsMargins(0, 0, 0, 0);
  message_ = new QLabel(right);
  message_->setWordWrap(true);
  table_ = new QTableWidget(0, 5, right);
  table_->setHorizontalHeaderLabels(
      {tr("Dwell"), tr("Star"), tr("V [mag]"), tr("Off boresight [°]"), tr("In view [%]")});
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->hide();
  rl->addWidget(message_);
  rl->addWidget(table_, 1);
  split->addWidget(view_);
  split->addWidget(right);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 2);
  auto* l = new QVBoxLayout(this);
  l->addWidget(split);
}

QString SkyPanel::message() const { return message_->text(); }

void SkyPanel::showScenario(const Scenario& input) {
  try {
    Scenario sc = sky::resolvedPointing(input);
    if (sc.star.catalog.empty()) sc.star.catalog = "bundled";
    const sky::ObservingContext ctx = sky::scenarioContext(sc, 0.0);
    const sky::CatalogSourceConfig cfg = sky::catalogSourceConfig(sc);
    const auto cat = sky::sharedCatalog(sc.star.catalog);
    const sky::SkyQueryResult vis = sky::visibleStars(ctx, *cat, cfg.limits, 1);
    std::vector<SkyMark> stars;
    stars.reserve(vis.stars.size());
    for (const auto& s : vis.stars) stars.push_back({s.azimuth, s.elevation, s.vmag, QString::fromStdString(s.id)});
    view_->setStars(std::move(stars));
    auto mark = [](const Vec3& enu, const QString& name) {
      double az = 0, el = 0;
      sky::azElFromEnu(enu, az, el);
      return SkyMark{az, el, 0.0, name};
    };
    view_->setSun(mark(ctx.sunEnu(), tr("Sun")));
    view_->setMoon(mark(ctx.moonEnu(), tr("Moon")));
    view_->setElevationMask(cfg.limits.elevationMask);
    // Footprint of the nominally installed sensor (boresight m-z) at the start of every dwell.
    const Trajectory traj(sc.plan);
    std::vector<SkyFootprint> fps;
    const double tx = std::tan(0.5 * sc.star.fieldX), ty = std::tan(0.5 * sc.star.fieldY);
    for (std::size_t i = 0; i < traj.spans().size(); ++i) {
      const SegmentSpan& sp = traj.spans()[i];
      if (std::abs(sp.angle) > 1e-12) continue;
      const Mat3 C = eulerToDcm(sp.startAttitude);
      SkyFootprint fp;
      fp.label = QString::number(i + 1);
      const double cx[4] = {-tx, tx, tx, -tx}, cy[4] = {-ty, -ty, ty, ty};
      for (int k = 0; k < 4; ++k) {
        // Densify the edges so that a wide field's outline follows the projection.
        for (int j = 0; j < 8; ++j) {
          const double f = j / 8.0;
          const Vec3 r_s =
              Vec3(cx[k] + f * (cx[(k + 1) % 4] - cx[k]), cy[k] + f * (cy[(k + 1) % 4] - cy[k]), 1.0).normalized();
          double az = 0, el = 0;
          sky::azElFromEnu(C * r_s, az, el);
          fp.corners.push_back({az, el, 0.0, {}});
        }
      }
      fps.push_back(fp);
    }
    view_->setFootprints(std::move(fps));
    view_->setCaption(tr("%1 at %2, %3 stars to V %4 above %5°")
                          .arg(QString::fromStdString(sc.name), QString::fromStdString(sc.epochUtc))
                          .arg(vis.stars.size())
                          .arg(cfg.limits.magnitudeLimit, 0, 'f', 1)
                          .arg(cfg.limits.elevationMask / units::kDeg, 0, 'f', 0));
    // Stars per dwell.
    const auto dwells = sky::starsPerDwell(sc);
    table_->setRowCount(0);
    for (const auto& d : dwells) {
      if (d.stars.empty()) {
        const int r = table_->rowCount();
        table_->insertRow(r);
        table_->setItem(r, 0, new QTableWidgetItem(QString::number(d.segment + 1)));
        table_->setItem(r, 1, new QTableWidgetItem(tr("none")));
        continue;
      }
      for (const auto& s : d.stars) {
        const int r = table_->rowCount();
        table_->insertRow(r);
        table_->setItem(r, 0, new QTableWidgetItem(QString::number(d.segment + 1)));
        table_->setItem(r, 1,
                        new QTableWidgetItem(QString::fromStdString(s.id + (s.name.empty() ? "" : " " + s.name))));
        table_->setItem(r, 2, new QTableWidgetItem(QString::number(s.vmag, 'f', 2)));
        table_->setItem(r, 3, new QTableWidgetItem(QString::number(s.offset / units::kDeg, 'f', 3)));
        table_->setItem(r, 4, new QTableWidgetItem(QString::number(100 * s.visibleFraction, 'f', 0)));
      }
    }
    const sky::StarAvailability av = sky::assessStarAvailability(sc);
    QString msg = QString::fromStdString(av.message);
    if (input.star.mode != StarMode::Catalog)
      msg = tr("This scenario simulates synthetic stars; shown here is the real sky it would see with the bundled "
               "catalogue. ") +
            msg;
    if (!av.suggestion.empty())
      msg += QStringLiteral("\n") + tr("Suggestion: ") + QString::fromStdString(av.suggestion);
    message_->setText(msg);
  } catch (const std::exception& e) {
    message_->setText(tr("Sky not available: %1").arg(QString::fromStdString(e.what())));
    view_->setStars({});
    view_->setFootprints({});
    table_->setRowCount(0);
  }
}

}  // namespace starcal::gui
