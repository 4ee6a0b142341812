// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file skypanel.h
/// The Sky tab: the visible sky at the scenario's epoch and site (catalogue stars, Sun, Moon),
/// the sensor's footprint at every dwell of the plan, and the stars each dwell sees.
#include <QWidget>

#include "scenario.h"

class QLabel;
class QTableWidget;

namespace starcal {
class SkyView;
}

namespace starcal::gui {

class SkyPanel : public QWidget {
  Q_OBJECT
 public:
  explicit SkyPanel(QWidget* parent = nullptr);
  /// Recomputes everything for the scenario (about 50 ms with the bundled catalogue).
  void showScenario(const Scenario& sc);
  SkyView* view() const { return view_; }
  QTableWidget* dwellTable() const { return table_; }
  QString message() const;

 private:
  SkyView* view_ = nullptr;
  QTableWidget* table_ = nullptr;
  QLabel* message_ = nullptr;
};

}  // namespace starcal::gui
