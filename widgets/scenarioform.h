// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file scenarioform.h
/// Form for every scenario field, each with its unit. A change is applied only when the whole
/// scenario passes Scenario::validate(); otherwise the field returns to its last valid value and
/// the form shows the reason (the message names the field). The plan is edited elsewhere and
/// carried through unchanged. Each editor's objectName is its JSON key (e.g. "site.lat_deg",
/// "imu.gyro_bias_deg_h.x").
#include <functional>
#include <optional>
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
  /// The operator chose a preset in the form's preset box (the window loads it).
  void presetRequested(const QString& name);

 private:
  struct Binding {
    std::function<void(Scenario&)> read;         // widget -> scenario
    std::function<void(const Scenario&)> write;  // scenario -> widget
  };
  void commit();
  void load();
  QWidget* number(const QString& key, double min, double max, const QString& unit,
                  std::function<double&(Scenario&)> field, double scale, const QString& tip = {});
  QWidget* vec3(const QString& key, const QString& unit, std::function<Vec3&(Scenario&)> field, double scale,
                const QStringList& names = {QStringLiteral("x"), QStringLiteral("y"), QStringLiteral("z")});
  /// An optional vector: a check box "set" and three boxes. Unchecked, the field is unset and
  /// the boxes show (disabled) the value used instead, fallback(scenario).
  QWidget* optionalVec3(const QString& key, const QString& unit, std::function<std::optional<Vec3>&(Scenario&)> field,
                        std::function<Vec3(const Scenario&)> fallback, double scale, const QString& unsetText,
                        const QStringList& names = {QStringLiteral("x"), QStringLiteral("y"), QStringLiteral("z")});
  /// The row behind both: a check box and one box per name (one box named key without names).
  /// read gets the shown values, or null when unchecked; write fills the values to show and says
  /// whether the field is set.
  QWidget* optionalRow(const QString& key, const QStringList& names, double min, double max, const QString& unit,
                       const QString& unsetText, std::function<void(Scenario&, const std::vector<double>*)> read,
                       std::function<bool(const Scenario&, std::vector<double>&)> write);
  QWidget* optionalNumber(const QString& key, double min, double max, const QString& unit,
                          std::function<std::optional<double>&(Scenario&)> field,
                          std::function<double(const Scenario&)> fallback, double scale, const QString& unsetText);
  std::vector<Binding> bindings_;
  Scenario sc_;
  QLabel* errorLabel_;
  QString error_;
  bool loading_ = false;
};

}  // namespace starcal::gui
