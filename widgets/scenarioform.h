// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file scenarioform.h
/// Form for every scenario field, each with its unit. A change is applied only when the whole
/// scenario passes Scenario::validate(); otherwise the field returns to its last valid value and
/// the form shows the reason (the message names the field). The plan is edited elsewhere and
/// carried through unchanged. Each editor's objectName is its JSON key (e.g. "site.lat_deg",
/// "imu.gyro_bias_deg_h.x").
#include <functional>
#include <vector>

#include <QWidget>

#include "scenario.h"

class QLabel;
class QFormLayout;

namespace starcal::gui {

class ScenarioForm : public QWidget {
  Q_OBJECT
 public:
  explicit ScenarioForm(QWidget* parent = nullptr);
  void setScenario(const Scenario& s);
  const Scenario& scenario() const { return sc_; }
  /// Replaces the plan carried by the scenario (no validation of the rest).
  void setPlan(const Plan& p) { sc_.plan = p; }
  /// Reason of the last refused change, empty after an accepted one.
  QString lastError() const { return error_; }

 signals:
  void scenarioChanged();
  void changeRefused(const QString& reason);

 private:
  struct Binding {
    std::function<void(Scenario&)> read;       // widget -> scenario
    std::function<void(const Scenario&)> write;  // scenario -> widget
  };
  void commit();
  void load();
  QWidget* number(const QString& key, double min, double max, const QString& unit,
                  std::function<double&(Scenario&)> field, double scale, const QString& tip = {});
  QWidget* vec3(const QString& key, const QString& unit, std::function<Vec3&(Scenario&)> field, double scale,
                const QStringList& names = {QStringLiteral("x"), QStringLiteral("y"), QStringLiteral("z")});
  std::vector<Binding> bindings_;
  Scenario sc_;
  QLabel* errorLabel_;
  QString error_;
  bool loading_ = false;
};

}  // namespace starcal::gui
