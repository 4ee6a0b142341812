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

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QFormLayout;
class QSpinBox;
class QVBoxLayout;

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
  // The groups of the form, top to bottom.
  QComboBox* presetBox(QWidget* parent);
  void addGeneralGroup(QVBoxLayout* v, QWidget* inner);
  void addSiteGroup(QVBoxLayout* v, QWidget* inner);
  void addImuGroup(QVBoxLayout* v, QWidget* inner);
  void addStarSensorGroup(QVBoxLayout* v, QWidget* inner);
  void addReferencesGroup(QVBoxLayout* v, QWidget* inner);
  void addFilterGroup(QVBoxLayout* v, QWidget* inner);
  /// The filter's P0, Q and R, each unset (following the simulated truth) or set.
  void addTuningRows(QFormLayout* f);
  void addVerdictGroup(QVBoxLayout* v, QWidget* inner);
  void addSkyGroup(QVBoxLayout* v, QWidget* inner);
  // The editors. The unit and the factor of a number come from the scenario's schema
  // (Scenario::schema(), core/scenario.cpp) by its key; a component of a vector or a pair is the
  // schema's key with ".x", ".E", ".min", ... The boxes take any number: Scenario::validate()
  // refuses one out of range with the schema's reason.
  /// suffix: a unit text of the form's own instead of the schema's unit (a unitless field).
  QWidget* number(const QString& key, std::function<double&(Scenario&)> field, const QString& tip = {},
                  const QString& suffix = {});
  QWidget* vec3(const QString& key, std::function<Vec3&(Scenario&)> field,
                const QStringList& names = {QStringLiteral("x"), QStringLiteral("y"), QStringLiteral("z")});
  /// An optional vector: a check box "set" and three boxes. Unchecked, the field is unset and
  /// the boxes show (disabled) the value used instead, fallback(scenario).
  QWidget* optionalVec3(const QString& key, std::function<std::optional<Vec3>&(Scenario&)> field,
                        std::function<Vec3(const Scenario&)> fallback, const QString& unsetText,
                        const QStringList& names = {QStringLiteral("x"), QStringLiteral("y"), QStringLiteral("z")});
  /// The row behind both: a check box and one box per name (one box named key without names).
  /// read gets the shown values, or null when unchecked; write fills the values to show and says
  /// whether the field is set.
  QWidget* optionalRow(const QString& key, const QStringList& names, const QString& unit, const QString& unsetText,
                       std::function<void(Scenario&, const std::vector<double>*)> read,
                       std::function<bool(const Scenario&, std::vector<double>&)> write);
  QWidget* optionalNumber(const QString& key, std::function<std::optional<double>&(Scenario&)> field,
                          std::function<double(const Scenario&)> fallback, const QString& unsetText);
  /// A text; trimmed: without the spaces around it.
  QLineEdit* textField(const QString& key, std::function<std::string&(Scenario&)> field, bool trimmed, QWidget* parent);
  /// One of items; read sets the field from the index, write gives the index of the field.
  QComboBox* choice(const QString& key, const QStringList& items, std::function<void(Scenario&, int)> read,
                    std::function<int(const Scenario&)> write, QWidget* parent);
  QCheckBox* check(const QString& key, const QString& text, std::function<bool&(Scenario&)> field, QWidget* parent);
  QSpinBox* integer(const QString& key, int min, int max, std::function<void(Scenario&, int)> read,
                    std::function<int(const Scenario&)> write, QWidget* parent);
  std::vector<Binding> bindings_;
  Scenario sc_;
  QLabel* errorLabel_;
  QString error_;
  bool loading_ = false;
};

}  // namespace starcal::gui
