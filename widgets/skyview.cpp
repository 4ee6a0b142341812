// SPDX-License-Identifier: GPL-3.0-or-later
#include "skyview.h"

#include <cmath>

#include <QPainter>
#include <QPainterPath>

namespace starcal {

SkyView::SkyView(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("sky-view"));
  setMinimumSize(280, 280);
  setAutoFillBackground(true);
}

void SkyView::setStars(std::vector<SkyMark> stars) {
  stars_ = std::move(stars);
  update();
}
void SkyView::setFootprints(std::vector<SkyFootprint> f) {
  footprints_ = std::move(f);
  update();
}
void SkyView::setSun(std::optional<SkyMark> s) {
  sun_ = std::move(s);
  update();
}
void SkyView::setMoon(std::optional<SkyMark> m) {
  moon_ = std::move(m);
  update();
}
void SkyView::setElevationMask(double rad) {
  mask_ = rad;
  update();
}
void SkyView::setCaption(const QString& t) {
  caption_ = t;
  update();
}

QPointF SkyView::project(double az, double el, QPointF c, double R) {
  const double r = R * (M_PI / 2 - el) / (M_PI / 2);
  // Looking up with north at the top, east is on the left.
  return {c.x() - r * std::sin(az), c.y() - r * std::cos(az)};
}

void SkyView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  const QRectF area = rect().adjusted(28, 34, -28, -28);
  const double R = 0.5 * std::min(area.width(), area.height());
  const QPointF c = area.center();
  p.fillRect(rect(), palette().window());
  // Sky disc, elevation rings every 30 deg, the mask, cardinal points.
  p.setPen(QPen(QColor(60, 60, 80), 1.2));
  p.setBrush(QColor(18, 24, 48));
  p.drawEllipse(c, R, R);
  p.setBrush(Qt::NoBrush);
  p.setPen(QPen(QColor(90, 100, 140), 0.8, Qt::DotLine));
  for (int e : {30, 60}) {
    const double r = R * (90 - e) / 90.0;
    p.drawEllipse(c, r, r);
    p.drawText(QPointF(c.x() + 3, c.y() - r - 2), QStringLiteral("%1°").arg(e));
  }
  for (int a = 0; a < 360; a += 45) {
    const QPointF q = project(a * M_PI / 180, 0, c, R);
    p.drawLine(c, q);
  }
  if (mask_ > 0) {
    const double r = R * (M_PI / 2 - mask_) / (M_PI / 2);
    p.setPen(QPen(QColor(200, 120, 60), 1.0, Qt::DashLine));
    p.drawEllipse(c, r, r);
  }
  p.setPen(palette().windowText().color());
  QFont f = font();
  f.setBold(true);
  p.setFont(f);
  const struct {
    const char* n;
    double az;
  } card[] = {{"N", 0}, {"E", 90}, {"S", 180}, {"W", 270}};
  for (const auto& k : card) {
    const QPointF q = project(k.az * M_PI / 180, -0.09, c, R);
    p.drawText(QRectF(q.x() - 10, q.y() - 9, 20, 18), Qt::AlignCenter, QString::fromLatin1(k.n));
  }
  p.setFont(font());
  // Stars: radius from magnitude.
  p.setPen(Qt::NoPen);
  for (const SkyMark& s : stars_) {
    if (s.elevation < 0) continue;
    const double rad = std::clamp(3.6 - 0.5 * s.vmag, 0.8, 4.5);
    p.setBrush(QColor(235, 235, 255));
    p.drawEllipse(project(s.azimuth, s.elevation, c, R), rad, rad);
  }
  // Footprints of the sensor field at each dwell.
  int k = 0;
  for (const SkyFootprint& fp : footprints_) {
    const QColor col = QColor::fromHsv((k++ * 67) % 360, 200, 255);
    QPainterPath path;
    for (std::size_t i = 0; i < fp.corners.size(); ++i) {
      const QPointF q = project(fp.corners[i].azimuth, fp.corners[i].elevation, c, R);
      if (i == 0)
        path.moveTo(q);
      else
        path.lineTo(q);
    }
    path.closeSubpath();
    p.setPen(QPen(col, 1.6));
    p.setBrush(QColor(col.red(), col.green(), col.blue(), 40));
    p.drawPath(path);
    if (!fp.corners.empty()) {
      p.setPen(col);
      p.drawText(path.boundingRect().topRight() + QPointF(2, 0), fp.label);
    }
  }
  // Sun and Moon (drawn on the rim when below the horizon, hollow).
  auto body = [&](const std::optional<SkyMark>& b, QColor col, const QString& name) {
    if (!b) return;
    const bool up = b->elevation >= 0;
    const QPointF q = project(b->azimuth, std::max(b->elevation, 0.0), c, R);
    p.setPen(QPen(col, 2));
    p.setBrush(up ? col : Qt::NoBrush);
    p.drawEllipse(q, 7, 7);
    p.drawText(q + QPointF(9, 4), up ? name : name + tr(" (below horizon)"));
  };
  body(sun_, QColor(255, 200, 40), tr("Sun"));
  body(moon_, QColor(200, 200, 200), tr("Moon"));
  p.setPen(palette().windowText().color());
  p.drawText(QRectF(4, 4, width() - 8, 24), Qt::AlignLeft | Qt::AlignVCenter, caption_);
}

}  // namespace starcal
