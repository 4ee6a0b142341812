// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file skyview.h
/// The visible sky in azimuth and elevation (zenithal equidistant: zenith at the centre,
/// horizon on the rim, north up and east to the left as seen looking up), with the candidate
/// stars sized by magnitude, the sensor's footprint at each dwell of the plan, and the Sun and
/// Moon. Pure drawing: it knows no catalogue or ERFA; the app computes the points.
#include <optional>
#include <vector>

#include <QString>
#include <QWidget>

namespace starcal {

struct SkyMark {
  double azimuth = 0.0;    ///< rad, north = 0, east = pi/2
  double elevation = 0.0;  ///< rad
  double vmag = 0.0;
  QString label;
};

struct SkyFootprint {
  std::vector<SkyMark> corners;  ///< the field's outline (azimuth, elevation), in order
  QString label;                 ///< e.g. the segment number
};

class SkyView : public QWidget {
  Q_OBJECT
 public:
  explicit SkyView(QWidget* parent = nullptr);
  void setStars(std::vector<SkyMark> stars);
  void setFootprints(std::vector<SkyFootprint> footprints);
  void setSun(std::optional<SkyMark> sun);
  void setMoon(std::optional<SkyMark> moon);
  void setElevationMask(double rad);
  void setCaption(const QString& text);
  const std::vector<SkyMark>& stars() const { return stars_; }
  const std::vector<SkyFootprint>& footprints() const { return footprints_; }
  /// Widget coordinates of (azimuth, elevation) inside a square plot area of the given centre and
  /// radius. Points below the horizon fall outside the rim.
  static QPointF project(double azimuth, double elevation, QPointF centre, double radius);
  QSize sizeHint() const override { return {520, 520}; }

 protected:
  void paintEvent(QPaintEvent*) override;

 private:
  std::vector<SkyMark> stars_;
  std::vector<SkyFootprint> footprints_;
  std::optional<SkyMark> sun_, moon_;
  double mask_ = 0.0;
  QString caption_;
};

}  // namespace starcal
