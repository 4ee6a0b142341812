// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file starfieldview.h
/// The star sensor's field of view (tangent-plane angles about the boresight s-z, deg) with
/// the tracks of the stars it measured, from the r_s of innovation rows. The newest position of
/// each visible track is a dot; the field outline is drawn from the sensor's field size.
#include <map>
#include <vector>

#include <QWidget>

#include "run_result.h"

class QCustomPlot;
class QCPCurve;
class QCPItemRect;

namespace starcal::gui {

class ReplotCoalescer;

class StarFieldView : public QWidget {
  Q_OBJECT
 public:
  explicit StarFieldView(QWidget* parent = nullptr);
  /// Full field width and height, rad.
  void setField(double fieldX, double fieldY);
  void clear();
  void appendInnovations(const std::vector<InnovationRow>& rows);
  void setInnovations(const std::vector<InnovationRow>& rows);
  /// Number of tracks (stars) drawn and points over all tracks.
  int trackCount() const { return static_cast<int>(tracks_.size()); }
  int pointCount() const;
  QCustomPlot* plot() const { return plot_; }
  /// Tracks kept; older ones are removed (keeps the replot cheap).
  static constexpr int kMaxTracks = 60;

 protected:
  void resizeEvent(QResizeEvent* e) override;

 private:
  void fitAspect();
  QCustomPlot* plot_;
  ReplotCoalescer* replot_;
  QCPItemRect* fieldRect_;
  std::map<std::int64_t, QCPCurve*> tracks_;
  /// Per track: time and place of its last point, to break the line where the star was lost or
  /// jumped (a slew): more than 5 s unseen or a jump of a quarter of the field.
  struct Last {
    double t, x, y;
  };
  std::map<std::int64_t, Last> last_;
  QCPCurve* newest_ = nullptr;
  double halfX_ = 5.0, halfY_ = 5.0;  // deg
  int colorIndex_ = 0;
};

}  // namespace starcal::gui
