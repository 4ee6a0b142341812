// SPDX-License-Identifier: GPL-3.0-or-later
#include "scenarioform.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QScrollArea>
#include <QSpinBox>
#include <QVBoxLayout>

#include <cstdint>
#include <limits>

#include <nlohmann/json.hpp>

#include "simulator.h"
#include "states.h"
#include "units.h"

namespace starcal::gui {

using namespace units;

namespace {

/// A spin box that shows as many digits as the value needs (0.0005, 50, 1e-3).
class NumberBox : public QDoubleSpinBox {
 public:
  explicit NumberBox(QWidget* p) : QDoubleSpinBox(p) {
    setDecimals(9);
    setKeyboardTracking(false);
    setAccelerated(true);
    setButtonSymbols(QAbstractSpinBox::NoButtons);
    setMinimumWidth(40);
  }
  QString textFromValue(double v) const override { return QString::number(v, 'g', 9); }
  double valueFromText(const QString& t) const override {
    QString s = t;
    if (!suffix().isEmpty() && s.endsWith(suffix())) s.chop(suffix().size());
    return s.trimmed().toDouble();
  }
  QValidator::State validate(QString& text, int&) const override {
    QString s = text;
    if (!suffix().isEmpty() && s.endsWith(suffix())) s.chop(suffix().size());
    s = s.trimmed();
    if (s.isEmpty() || s == "-" || s == "+" || s.endsWith('e') || s.endsWith("e-") || s == ".")
      return QValidator::Intermediate;
    bool ok = false;
    s.toDouble(&ok);
    return ok ? QValidator::Acceptable : QValidator::Invalid;
  }
};

QGroupBox* group(const QString& title, QFormLayout*& form, QWidget* parent) {
  auto* g = new QGroupBox(title, parent);
  form = new QFormLayout(g);
  form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  form->setLabelAlignment(Qt::AlignRight);
  return g;
}

}  // namespace

QWidget* ScenarioForm::number(const QString& key, double min, double max, const QString& unit,
                              std::function<double&(Scenario&)> field, double scale, const QString& tip) {
  auto* box = new NumberBox(this);
  box->setObjectName(key);
  box->setRange(min, max);
  if (!unit.isEmpty()) box->setSuffix(QStringLiteral(" ") + unit);
  box->setToolTip(tip.isEmpty() ? key : tip + QStringLiteral(" (") + key + QStringLiteral(")"));
  bindings_.push_back({[=](Scenario& s) { field(s) = box->value() * scale; },
                       [=](const Scenario& s) { box->setValue(field(const_cast<Scenario&>(s)) / scale); }});
  connect(box, &QDoubleSpinBox::valueChanged, this, &ScenarioForm::commit);
  return box;
}

QWidget* ScenarioForm::vec3(const QString& key, const QString& unit, std::function<Vec3&(Scenario&)> field,
                            double scale, const QStringList& names) {
  auto* w = new QWidget(this);
  auto* h = new QHBoxLayout(w);
  h->setContentsMargins(0, 0, 0, 0);
  h->setSpacing(3);
  for (int k = 0; k < 3; ++k) {
    h->addWidget(new QLabel(names[k], w));
    h->addWidget(
        number(
            key + "." + names[k], -1e12, 1e12, unit, [field, k](Scenario& s) -> double& { return field(s)[k]; }, scale),
        1);
  }
  return w;
}

QWidget* ScenarioForm::optionalRow(const QString& key, const QStringList& names, double min, double max,
                                   const QString& unit, const QString& unsetText,
                                   std::function<void(Scenario&, const std::vector<double>*)> read,
                                   std::function<bool(const Scenario&, std::vector<double>&)> write) {
  auto* w = new QWidget(this);
  auto* h = new QHBoxLayout(w);
  h->setContentsMargins(0, 0, 0, 0);
  h->setSpacing(3);
  auto* set = new QCheckBox(w);
  set->setObjectName(key + QStringLiteral(".set"));
  set->setToolTip(tr("Checked: use these values. Unchecked: %1 (shown greyed).").arg(unsetText));
  h->addWidget(set);
  std::vector<NumberBox*> boxes;
  for (int k = 0; k < std::max<int>(1, names.size()); ++k) {
    if (!names.isEmpty()) h->addWidget(new QLabel(names[k], w));
    auto* box = new NumberBox(w);
    box->setObjectName(names.isEmpty() ? key : key + "." + names[k]);
    box->setRange(min, max);
    if (!unit.isEmpty()) box->setSuffix(QStringLiteral(" ") + unit);
    box->setToolTip(box->objectName());
    h->addWidget(box, 1);
    connect(box, &QDoubleSpinBox::valueChanged, this, &ScenarioForm::commit);
    boxes.push_back(box);
  }
  bindings_.push_back({[=](Scenario& s) {
                         if (!set->isChecked()) return read(s, nullptr);
                         std::vector<double> v;
                         for (auto* b : boxes) v.push_back(b->value());
                         read(s, &v);
                       },
                       [=](const Scenario& s) {
                         std::vector<double> v(boxes.size(), 0.0);
                         const bool has = write(s, v);
                         set->setChecked(has);
                         for (std::size_t k = 0; k < boxes.size(); ++k) {
                           boxes[k]->setValue(v[k]);
                           boxes[k]->setEnabled(has);
                         }
                       }});
  connect(set, &QCheckBox::toggled, this, [=, this](bool on) {
    for (auto* b : boxes) b->setEnabled(on);
    commit();
  });
  return w;
}

QWidget* ScenarioForm::optionalVec3(const QString& key, const QString& unit,
                                    std::function<std::optional<Vec3>&(Scenario&)> field,
                                    std::function<Vec3(const Scenario&)> fallback, double scale,
                                    const QString& unsetText, const QStringList& names) {
  return optionalRow(
      key, names, -1e12, 1e12, unit, unsetText,
      [=](Scenario& s, const std::vector<double>* v) {
        if (v)
          field(s) = Vec3((*v)[0], (*v)[1], (*v)[2]) * scale;
        else
          field(s).reset();
      },
      [=](const Scenario& s, std::vector<double>& v) {
        const auto& f = field(const_cast<Scenario&>(s));
        const Vec3 x = f ? *f : fallback(s);
        for (int k = 0; k < 3; ++k) v[k] = x[k] / scale;
        return f.has_value();
      });
}

QWidget* ScenarioForm::optionalNumber(const QString& key, double min, double max, const QString& unit,
                                      std::function<std::optional<double>&(Scenario&)> field,
                                      std::function<double(const Scenario&)> fallback, double scale,
                                      const QString& unsetText) {
  return optionalRow(
      key, {}, min, max, unit, unsetText,
      [=](Scenario& s, const std::vector<double>* v) {
        if (v)
          field(s) = (*v)[0] * scale;
        else
          field(s).reset();
      },
      [=](const Scenario& s, std::vector<double>& v) {
        const auto& f = field(const_cast<Scenario&>(s));
        v[0] = (f ? *f : fallback(s)) / scale;
        return f.has_value();
      });
}

ScenarioForm::ScenarioForm(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("scenario-form"));
  auto* inner = new QWidget;
  auto* v = new QVBoxLayout(inner);
  errorLabel_ = new QLabel(inner);
  errorLabel_->setWordWrap(true);
  errorLabel_->setObjectName(QStringLiteral("scenario-error"));
  errorLabel_->setStyleSheet(QStringLiteral("color:#b00000"));
  errorLabel_->setVisible(false);
  v->addWidget(errorLabel_);
  QFormLayout* f = nullptr;
  const double big = 1e12;

  // General
  v->addWidget(group(tr("General"), f, inner));
  auto* preset = new QComboBox(inner);
  preset->setObjectName("preset");
  preset->addItem(tr("(choose a preset to start from)"));
  for (const std::string& n : Scenario::presetNames()) {
    preset->addItem(QString::fromStdString(n), QString::fromStdString(n));
    preset->setItemData(preset->count() - 1, QString::fromStdString(Scenario::presetDescription(n)), Qt::ToolTipRole);
  }
  preset->setToolTip(tr("Replaces the whole scenario and plan with a built-in preset"));
  f->addRow(tr("Preset"), preset);
  connect(preset, &QComboBox::activated, this, [this, preset](int i) {
    const QString name = preset->itemData(i).toString();
    preset->setCurrentIndex(0);
    if (!name.isEmpty()) emit presetRequested(name);
  });
  auto* name = new QLineEdit(inner);
  name->setObjectName("name");
  f->addRow(tr("Name"), name);
  bindings_.push_back({[=](Scenario& s) { s.name = name->text().toStdString(); },
                       [=](const Scenario& s) { name->setText(QString::fromStdString(s.name)); }});
  connect(name, &QLineEdit::editingFinished, this, &ScenarioForm::commit);
  auto* epoch = new QLineEdit(inner);
  epoch->setObjectName("epoch_utc");
  epoch->setPlaceholderText(QStringLiteral("YYYY-MM-DDTHH:MM:SSZ"));
  f->addRow(tr("Epoch (UTC)"), epoch);
  bindings_.push_back({[=](Scenario& s) { s.epochUtc = epoch->text().trimmed().toStdString(); },
                       [=](const Scenario& s) { epoch->setText(QString::fromStdString(s.epochUtc)); }});
  connect(epoch, &QLineEdit::editingFinished, this, &ScenarioForm::commit);
  auto* seed = new QSpinBox(inner);
  seed->setObjectName("seed");
  seed->setRange(0, std::numeric_limits<int>::max());
  seed->setKeyboardTracking(false);
  f->addRow(tr("Seed"), seed);
  bindings_.push_back(
      {[=](Scenario& s) { s.seed = static_cast<std::uint64_t>(seed->value()); },
       [=](const Scenario& s) { seed->setValue(static_cast<int>(std::min<std::uint64_t>(s.seed, INT32_MAX))); }});
  connect(seed, &QSpinBox::valueChanged, this, &ScenarioForm::commit);
  auto* truth = new QComboBox(inner);
  truth->setObjectName("truth_mode");
  truth->addItem(tr("fixed (the stated errors)"));
  truth->addItem(tr("drawn per run from N(0, stated²)"));
  f->addRow(tr("Truth"), truth);
  bindings_.push_back({[=](Scenario& s) { s.truth = truth->currentIndex() == 0 ? TruthMode::Fixed : TruthMode::Drawn; },
                       [=](const Scenario& s) { truth->setCurrentIndex(s.truth == TruthMode::Fixed ? 0 : 1); }});
  connect(truth, &QComboBox::currentIndexChanged, this, &ScenarioForm::commit);

  // Site
  v->addWidget(group(tr("Site"), f, inner));
  f->addRow(tr("Longitude"), number(
                                 "site.lon_deg", -big, big, "°", [](Scenario& s) -> double& { return s.site.lon; },
                                 kDeg, tr("east positive")));
  f->addRow(tr("Latitude"),
            number(
                "site.lat_deg", -big, big, "°", [](Scenario& s) -> double& { return s.site.lat; }, kDeg));
  f->addRow(tr("Height"), number(
                              "site.height_m", -big, big, "m", [](Scenario& s) -> double& { return s.site.height; },
                              1.0, tr("above the ellipsoid")));

  // IMU
  v->addWidget(group(tr("IMU"), f, inner));
  f->addRow(tr("Rate"), number(
                            "imu.rate_hz", -big, big, "Hz", [](Scenario& s) -> double& { return s.imu.rateHz; }, 1.0));
  f->addRow(tr("Gyro bias ε"),
            vec3(
                "imu.gyro_bias_deg_h", "°/h", [](Scenario& s) -> Vec3& { return s.imu.gyroBias; }, kDegPerHour));
  f->addRow(tr("Gyro ARW"),
            vec3(
                "imu.arw_deg_sqrt_h", "°/√h", [](Scenario& s) -> Vec3& { return s.imu.arw; }, kDegPerSqrtHour));
  f->addRow(tr("Accel bias ∇"),
            vec3(
                "imu.accel_bias_ug", "µg", [](Scenario& s) -> Vec3& { return s.imu.accelBias; }, kMicroG));
  f->addRow(tr("Accel VRW"),
            vec3(
                "imu.vrw_ug_sqrt_hz", "µg/√Hz", [](Scenario& s) -> Vec3& { return s.imu.vrw; }, kMicroGPerSqrtHz));
  // Simulated only (the filter has no state for them): Run > IMU noise... measures them.
  f->addRow(tr("Gyro bias instability"),
            vec3(
                "imu.gyro_bias_instability_deg_h", "°/h",
                [](Scenario& s) -> Vec3& { return s.imu.gyroBiasInstability; }, kDegPerHour));
  f->addRow(tr("Gyro rate random walk"), vec3(
                                             "imu.gyro_rrw_deg_h_sqrt_h", "°/h/√h",
                                             [](Scenario& s) -> Vec3& { return s.imu.gyroRrw; }, kDegPerHour / 60.0));
  f->addRow(tr("Accel bias instability"),
            vec3(
                "imu.accel_bias_instability_ug", "µg", [](Scenario& s) -> Vec3& { return s.imu.accelBiasInstability; },
                kMicroG));
  f->addRow(tr("Accel bias random walk"), vec3(
                                              "imu.accel_rrw_ug_sqrt_h", "µg/√h",
                                              [](Scenario& s) -> Vec3& { return s.imu.accelRrw; }, kMicroG / 60.0));
  f->addRow(tr("Bias instability τ from"), number(
                                               "imu.bias_instability_tau_s.min", -big, big, "s",
                                               [](Scenario& s) -> double& { return s.imu.biasInstabilityTauMin; }, 1.0,
                                               tr("shortest correlation time of the simulated bias instability")));
  f->addRow(tr("Bias instability τ to"), number(
                                             "imu.bias_instability_tau_s.max", -big, big, "s",
                                             [](Scenario& s) -> double& { return s.imu.biasInstabilityTauMax; }, 1.0,
                                             tr("longest correlation time of the simulated bias instability")));

  // Star sensor
  v->addWidget(group(tr("Star sensor"), f, inner));
  f->addRow(tr("Field width"),
            number(
                "star_sensor.field_deg.x", -big, big, "°", [](Scenario& s) -> double& { return s.star.fieldX; }, kDeg));
  f->addRow(tr("Field height"),
            number(
                "star_sensor.field_deg.y", -big, big, "°", [](Scenario& s) -> double& { return s.star.fieldY; }, kDeg));
  f->addRow(tr("Frame rate"),
            number(
                "star_sensor.rate_hz", -big, big, "Hz", [](Scenario& s) -> double& { return s.star.rateHz; }, 1.0));
  f->addRow(tr("New star every"), number(
                                      "star_sensor.change_interval_s", -big, big, "s",
                                      [](Scenario& s) -> double& { return s.star.changeInterval; }, 1.0));
  f->addRow(tr("Installation α"), vec3(
                                      "star_sensor.installation_error_arcmin", "′",
                                      [](Scenario& s) -> Vec3& { return s.star.installation; }, kArcmin));
  // Noise is stated as 3 sigma in files; the core keeps 1 sigma.
  f->addRow(tr("Noise x (3σ)"), number(
                                    "star_sensor.noise_arcsec_3sigma.x", -big, big, "″",
                                    [](Scenario& s) -> double& { return s.star.noiseX; }, kArcsec / 3.0));
  f->addRow(tr("Noise y (3σ)"), number(
                                    "star_sensor.noise_arcsec_3sigma.y", -big, big, "″",
                                    [](Scenario& s) -> double& { return s.star.noiseY; }, kArcsec / 3.0));
  auto* mode = new QComboBox(inner);
  mode->setObjectName("star_sensor.mode");
  mode->addItems({tr("synthetic (random in the field)"), tr("boresight (near the centre)"), tr("catalogue stars")});
  f->addRow(tr("Stars"), mode);
  bindings_.push_back({[=](Scenario& s) { s.star.mode = static_cast<StarMode>(mode->currentIndex()); },
                       [=](const Scenario& s) { mode->setCurrentIndex(static_cast<int>(s.star.mode)); }});
  connect(mode, &QComboBox::currentIndexChanged, this, &ScenarioForm::commit);
  f->addRow(tr("Boresight radius"), number(
                                        "star_sensor.boresight_radius_arcsec", -big, big, "″",
                                        [](Scenario& s) -> double& { return s.star.boresightRadius; }, kArcsec));
  auto* spf = new QSpinBox(inner);
  spf->setObjectName("star_sensor.stars_per_frame");
  spf->setRange(-1000, 1000);
  spf->setKeyboardTracking(false);
  f->addRow(tr("Stars per frame"), spf);
  bindings_.push_back({[=](Scenario& s) { s.star.starsPerFrame = spf->value(); },
                       [=](const Scenario& s) { spf->setValue(s.star.starsPerFrame); }});
  connect(spf, &QSpinBox::valueChanged, this, &ScenarioForm::commit);
  auto* cat = new QLineEdit(inner);
  cat->setObjectName("star_sensor.catalog");
  f->addRow(tr("Catalogue file"), cat);
  bindings_.push_back({[=](Scenario& s) { s.star.catalog = cat->text().toStdString(); },
                       [=](const Scenario& s) { cat->setText(QString::fromStdString(s.star.catalog)); }});
  connect(cat, &QLineEdit::editingFinished, this, &ScenarioForm::commit);
  f->addRow(tr("Magnitude limit"), number(
                                       "star_sensor.magnitude_limit", -big, big, tr("mag"),
                                       [](Scenario& s) -> double& { return s.star.magnitudeLimit; }, 1.0));

  // Initial state and references
  v->addWidget(group(tr("Initial misalignment and references"), f, inner));
  f->addRow(tr("Misalignment φ"),
            vec3("initial_misalignment_deg", "°", [](Scenario& s) -> Vec3& { return s.misalignment; }, kDeg,
                 {QStringLiteral("E"), QStringLiteral("N"), QStringLiteral("U")}));
  f->addRow(tr("Zero-velocity interval"), number(
                                              "zero_velocity.interval_s", -big, big, "s",
                                              [](Scenario& s) -> double& { return s.zeroVelocityInterval; }, 1.0));
  f->addRow(tr("Zero-velocity σ"), number(
                                       "zero_velocity.sigma_m_s", -big, big, "m/s",
                                       [](Scenario& s) -> double& { return s.zeroVelocitySigma; }, 1.0));

  // Filter
  v->addWidget(group(tr("Filter"), f, inner));
  auto* model = new QComboBox(inner);
  model->setObjectName("filter.measurement_model");
  model->addItems({tr("relinearized (exact installation)"), tr("paper linear (eqs. 8-10)")});
  f->addRow(tr("Star model"), model);
  bindings_.push_back(
      {[=](Scenario& s) {
         s.filter.model = model->currentIndex() == 0 ? MeasurementModel::Relinearized : MeasurementModel::PaperLinear;
       },
       [=](const Scenario& s) { model->setCurrentIndex(s.filter.model == MeasurementModel::Relinearized ? 0 : 1); }});
  connect(model, &QComboBox::currentIndexChanged, this, &ScenarioForm::commit);
  auto* m1 = new QCheckBox(tr("printed sign of M1"), inner);
  m1->setObjectName("filter.paper_printed_m1_sign");
  f->addRow(QString(), m1);
  bindings_.push_back({[=](Scenario& s) { s.filter.paperPrintedM1Sign = m1->isChecked(); },
                       [=](const Scenario& s) { m1->setChecked(s.filter.paperPrintedM1Sign); }});
  connect(m1, &QCheckBox::toggled, this, &ScenarioForm::commit);
  f->addRow(tr("Covariance interval"), number(
                                           "filter.covariance_interval_s", -big, big, "s",
                                           [](Scenario& s) -> double& { return s.filter.covarianceInterval; }, 1.0));
  f->addRow(tr("Innovation gate"), number(
                                       "filter.gate_chi2", -big, big, tr("χ² (0 = off)"),
                                       [](Scenario& s) -> double& { return s.filter.gateChi2; }, 1.0));
  // Tuning: P0, Q and R. Unset, each follows the simulated truth (what a matched filter assumes).
  auto p0 = [](int first) {
    return [first](const Scenario& s) -> Vec3 {
      Scenario c = s;
      c.filter.p0Phi.reset();
      c.filter.p0Dv.reset();
      c.filter.p0Eps.reset();
      c.filter.p0Nabla.reset();
      c.filter.p0Alpha.reset();
      return initialSigma(c).segment<3>(first);
    };
  };
  const QString matched = tr("matched to the stated errors");
  f->addRow(
      tr("P0 σ φ"),
      optionalVec3("filter.p0.phi_arcsec", "″", [](Scenario& s) -> std::optional<Vec3>& { return s.filter.p0Phi; },
                   p0(kPhi), kArcsec, matched, {QStringLiteral("E"), QStringLiteral("N"), QStringLiteral("U")}));
  f->addRow(tr("P0 σ δV"),
            optionalVec3("filter.p0.dv_m_s", "m/s", [](Scenario& s) -> std::optional<Vec3>& { return s.filter.p0Dv; },
                         p0(kDv), 1.0, matched, {QStringLiteral("E"), QStringLiteral("N"), QStringLiteral("U")}));
  f->addRow(tr("P0 σ ε"),
            optionalVec3(
                "filter.p0.eps_deg_h", "°/h", [](Scenario& s) -> std::optional<Vec3>& { return s.filter.p0Eps; },
                p0(kEps), kDegPerHour, matched));
  f->addRow(tr("P0 σ ∇"),
            optionalVec3(
                "filter.p0.nabla_ug", "µg", [](Scenario& s) -> std::optional<Vec3>& { return s.filter.p0Nabla; },
                p0(kNabla), kMicroG, matched));
  f->addRow(tr("P0 σ α"),
            optionalVec3(
                "filter.p0.alpha_arcsec", "″", [](Scenario& s) -> std::optional<Vec3>& { return s.filter.p0Alpha; },
                p0(kAlpha), kArcsec, matched));
  const QString simulated = tr("the simulated noise");
  f->addRow(tr("Q: gyro ARW"),
            optionalVec3(
                "filter.q.arw_deg_sqrt_h", "°/√h", [](Scenario& s) -> std::optional<Vec3>& { return s.filter.arw; },
                [](const Scenario& s) { return s.imu.arw; }, kDegPerSqrtHour, simulated));
  f->addRow(tr("Q: accel VRW"),
            optionalVec3(
                "filter.q.vrw_ug_sqrt_hz", "µg/√Hz", [](Scenario& s) -> std::optional<Vec3>& { return s.filter.vrw; },
                [](const Scenario& s) { return s.imu.vrw; }, kMicroGPerSqrtHz, simulated));
  f->addRow(tr("R: star noise (3σ)"), optionalNumber(
                                          "filter.r.star_noise_arcsec_3sigma", -big, big, "″",
                                          [](Scenario& s) -> std::optional<double>& { return s.filter.starNoise; },
                                          [](const Scenario& s) { return std::max(s.star.noiseX, s.star.noiseY); },
                                          kArcsec / 3.0, tr("the sensor noise of each axis")));
  auto* lsq = new QCheckBox(tr("also run the least-squares α baseline"), inner);
  lsq->setObjectName("lsq_baseline");
  f->addRow(QString(), lsq);
  bindings_.push_back({[=](Scenario& s) { s.lsqBaseline = lsq->isChecked(); },
                       [=](const Scenario& s) { lsq->setChecked(s.lsqBaseline); }});
  connect(lsq, &QCheckBox::toggled, this, &ScenarioForm::commit);

  // The verdict: the operator's tolerance on the result (scenario verdict.alpha_tolerance_arcsec).
  v->addWidget(group(tr("Verdict"), f, inner));
  f->addRow(
      tr("α tolerance U (k = 2)"),
      number(
          "verdict.alpha_tolerance_arcsec", -big, big, "″", [](Scenario& s) -> double& { return s.alphaTolerance; },
          kArcsec, tr("α has converged when its expanded uncertainty U = 2σ is at most this on every axis")));

  // The real sky (catalogue stars and point_at segments)
  v->addWidget(group(tr("Sky (catalogue stars, point_at)"), f, inner));
  f->addRow(tr("Elevation mask"),
            number(
                "sky.elevation_mask_deg", -big, big, "°", [](Scenario& s) -> double& { return s.sky.elevationMask; },
                kDeg, tr("stars below are not seen")));
  f->addRow(tr("Sun exclusion"),
            number(
                "sky.sun_exclusion_deg", -big, big, "°", [](Scenario& s) -> double& { return s.sky.sunExclusion; },
                kDeg, tr("minimum star-Sun angle")));
  f->addRow(tr("Moon exclusion"),
            number(
                "sky.moon_exclusion_deg", -big, big, "°", [](Scenario& s) -> double& { return s.sky.moonExclusion; },
                kDeg, tr("minimum star-Moon angle")));
  f->addRow(tr("Sun below"),
            optionalNumber(
                "sky.sun_max_elevation_deg", -big, big, "°",
                [](Scenario& s) -> std::optional<double>& { return s.sky.sunMaxElevation; },
                [](const Scenario&) { return -18.0 * kDeg; }, kDeg, tr("the sensor also sees by day")));
  f->addRow(tr("Pressure"),
            number(
                "sky.pressure_hpa", -big, big, "hPa", [](Scenario& s) -> double& { return s.sky.pressureHpa; }, 1.0,
                tr("0 = no refraction")));
  f->addRow(tr("Temperature"),
            number(
                "sky.temperature_c", -big, big, "°C", [](Scenario& s) -> double& { return s.sky.temperatureC; }, 1.0));
  f->addRow(tr("Relative humidity"),
            number(
                "sky.humidity", -big, big, tr("(0-1)"), [](Scenario& s) -> double& { return s.sky.humidity; }, 1.0));
  f->addRow(tr("Wavelength"),
            number(
                "sky.wavelength_um", -big, big, "µm", [](Scenario& s) -> double& { return s.sky.wavelengthUm; }, 1.0));
  f->addRow(tr("UT1 − UTC"),
            number(
                "sky.ut1_utc_s", -big, big, "s", [](Scenario& s) -> double& { return s.sky.ut1MinusUtc; }, 1.0,
                tr("ignored with an EOP file")));
  f->addRow(tr("Polar motion xp"),
            number(
                "sky.polar_motion_arcsec.x", -big, big, "″", [](Scenario& s) -> double& { return s.sky.polarX; },
                kArcsec, tr("ignored with an EOP file")));
  f->addRow(tr("Polar motion yp"),
            number(
                "sky.polar_motion_arcsec.y", -big, big, "″", [](Scenario& s) -> double& { return s.sky.polarY; },
                kArcsec, tr("ignored with an EOP file")));
  auto* eop = new QLineEdit(inner);
  eop->setObjectName("sky.eop_file");
  eop->setPlaceholderText(tr("IERS finals2000A file (optional)"));
  f->addRow(tr("EOP file"), eop);
  bindings_.push_back({[=](Scenario& s) { s.sky.eopFile = eop->text().trimmed().toStdString(); },
                       [=](const Scenario& s) { eop->setText(QString::fromStdString(s.sky.eopFile)); }});
  connect(eop, &QLineEdit::editingFinished, this, &ScenarioForm::commit);
  f->addRow(tr("ERFA refresh"),
            number(
                "sky.refresh_interval_s", -big, big, "s", [](Scenario& s) -> double& { return s.sky.refreshInterval; },
                1.0, tr("simulated time between full ERFA contexts")));
  v->addStretch(1);

  auto* scroll = new QScrollArea(this);
  scroll->setWidget(inner);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  auto* lay = new QVBoxLayout(this);
  lay->setContentsMargins(0, 0, 0, 0);
  lay->addWidget(scroll);
  sc_ = Scenario::preset("paper-group1");
  load();
}

void ScenarioForm::setScenario(const Scenario& s) {
  sc_ = s;
  error_.clear();
  errorLabel_->setVisible(false);
  load();
}

void ScenarioForm::load() {
  loading_ = true;
  for (const Binding& b : bindings_) b.write(sc_);
  loading_ = false;
}

void ScenarioForm::commit() {
  if (loading_) return;
  Scenario cand = sc_;
  for (const Binding& b : bindings_) b.read(cand);
  try {
    // The plan has its own editor and its own messages: validate the rest against a valid plan.
    Scenario check = cand;
    try {
      check.plan.validate();
    } catch (const InputError&) {
      check.plan = Plan::paperDefault();
    }
    check.validate();
  } catch (const std::exception& e) {
    error_ = QString::fromStdString(e.what());
    errorLabel_->setText(tr("Refused: %1").arg(error_));
    errorLabel_->setVisible(true);
    load();  // back to the last valid values
    emit changeRefused(error_);
    return;
  }
  error_.clear();
  errorLabel_->setVisible(false);
  const bool changed = cand.toJson() != sc_.toJson();
  sc_ = cand;
  if (changed) emit scenarioChanged();
}

}  // namespace starcal::gui
