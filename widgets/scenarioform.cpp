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
#include <cstring>
#include <limits>

#include <nlohmann/json.hpp>

#include "options.h"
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

/// The schema's field of key (Scenario::schema()): the key itself, or for a component of a vector
/// or a pair ("imu.gyro_bias_deg_h.x", "star_sensor.field_deg.y") the key before its last dot.
/// A key the schema does not have is a mistake in this file: every form stops at once.
const opt::Field<Scenario>& schemaField(const QString& key) {
  const std::string k = key.toStdString();
  const auto& fields = Scenario::schema().fields();
  for (const std::string& want : {k, k.substr(0, k.rfind('.'))})
    for (const auto& f : fields)
      if (f.key == want) return f;
  qFatal("ScenarioForm: \"%s\" is not a key of the scenario schema (core/scenario.cpp)", qPrintable(key));
}

/// The box's suffix for a schema unit: the symbols of the user interface for the ASCII names of
/// the files ("deg/h" is shown as "°/h").
QString unitSymbol(const opt::Unit& u) {
  static const std::pair<const char*, const char*> kSymbols[] = {
      {"deg", "°"},
      {"deg/h", "°/h"},
      {"deg/sqrt(h)", "°/√h"},
      {"deg/h/sqrt(h)", "°/h/√h"},
      {"ug", "µg"},
      {"ug/sqrt(Hz)", "µg/√Hz"},
      {"ug/sqrt(h)", "µg/√h"},
      {"arcmin", "′"},
      {"arcsec", "″"},
      {"arcsec (3 sigma)", "″"},
      {"C", "°C"},
      {"um", "µm"},
  };
  for (const auto& [name, symbol] : kSymbols)
    if (std::strcmp(u.name, name) == 0) return QString::fromUtf8(symbol);
  return QString::fromUtf8(u.name);
}

/// A box holds any number: a value out of range is refused by Scenario::validate() with its reason.
constexpr double kAnyValue = 1e12;

const QStringList kXyz = {QStringLiteral("x"), QStringLiteral("y"), QStringLiteral("z")};
const QStringList kEnu = {QStringLiteral("E"), QStringLiteral("N"), QStringLiteral("U")};

}  // namespace

#define SC_FIELD(T, member) [](Scenario& s) -> T& { return s.member; }

QWidget* ScenarioForm::number(const QString& key, std::function<double&(Scenario&)> field, const QString& tip,
                              const QString& suffix) {
  const opt::Unit u = schemaField(key).unit;
  const QString unit = suffix.isEmpty() ? unitSymbol(u) : suffix;
  const double scale = u.scale / u.div;
  auto* box = new NumberBox(this);
  box->setObjectName(key);
  box->setRange(-kAnyValue, kAnyValue);
  if (!unit.isEmpty()) box->setSuffix(QStringLiteral(" ") + unit);
  box->setToolTip(tip.isEmpty() ? key : tip + QStringLiteral(" (") + key + QStringLiteral(")"));
  bindings_.push_back({[=](Scenario& s) { field(s) = box->value() * scale; },
                       [=](const Scenario& s) { box->setValue(field(const_cast<Scenario&>(s)) / scale); }});
  connect(box, &QDoubleSpinBox::valueChanged, this, &ScenarioForm::commit);
  return box;
}

QWidget* ScenarioForm::vec3(const QString& key, std::function<Vec3&(Scenario&)> field, const QStringList& names) {
  auto* w = new QWidget(this);
  auto* h = new QHBoxLayout(w);
  h->setContentsMargins(0, 0, 0, 0);
  h->setSpacing(3);
  for (int k = 0; k < 3; ++k) {
    h->addWidget(new QLabel(names[k], w));
    h->addWidget(number(key + "." + names[k], [field, k](Scenario& s) -> double& { return field(s)[k]; }), 1);
  }
  return w;
}

QWidget* ScenarioForm::optionalRow(const QString& key, const QStringList& names, const QString& unit,
                                   const QString& unsetText,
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
    box->setRange(-kAnyValue, kAnyValue);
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

QWidget* ScenarioForm::optionalVec3(const QString& key, std::function<std::optional<Vec3>&(Scenario&)> field,
                                    std::function<Vec3(const Scenario&)> fallback, const QString& unsetText,
                                    const QStringList& names) {
  const opt::Unit u = schemaField(key).unit;
  const double scale = u.scale / u.div;
  return optionalRow(
      key, names, unitSymbol(u), unsetText,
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

QWidget* ScenarioForm::optionalNumber(const QString& key, std::function<std::optional<double>&(Scenario&)> field,
                                      std::function<double(const Scenario&)> fallback, const QString& unsetText) {
  const opt::Unit u = schemaField(key).unit;
  const double scale = u.scale / u.div;
  return optionalRow(
      key, {}, unitSymbol(u), unsetText,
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

QLineEdit* ScenarioForm::textField(const QString& key, std::function<std::string&(Scenario&)> field, bool trimmed,
                                   QWidget* parent) {
  auto* e = new QLineEdit(parent);
  e->setObjectName(key);
  bindings_.push_back(
      {[=](Scenario& s) { field(s) = (trimmed ? e->text().trimmed() : e->text()).toStdString(); },
       [=](const Scenario& s) { e->setText(QString::fromStdString(field(const_cast<Scenario&>(s)))); }});
  connect(e, &QLineEdit::editingFinished, this, &ScenarioForm::commit);
  return e;
}

QComboBox* ScenarioForm::choice(const QString& key, const QStringList& items, std::function<void(Scenario&, int)> read,
                                std::function<int(const Scenario&)> write, QWidget* parent) {
  auto* c = new QComboBox(parent);
  c->setObjectName(key);
  c->addItems(items);
  bindings_.push_back(
      {[=](Scenario& s) { read(s, c->currentIndex()); }, [=](const Scenario& s) { c->setCurrentIndex(write(s)); }});
  connect(c, &QComboBox::currentIndexChanged, this, &ScenarioForm::commit);
  return c;
}

QCheckBox* ScenarioForm::check(const QString& key, const QString& text, std::function<bool&(Scenario&)> field,
                               QWidget* parent) {
  auto* c = new QCheckBox(text, parent);
  c->setObjectName(key);
  bindings_.push_back({[=](Scenario& s) { field(s) = c->isChecked(); },
                       [=](const Scenario& s) { c->setChecked(field(const_cast<Scenario&>(s))); }});
  connect(c, &QCheckBox::toggled, this, &ScenarioForm::commit);
  return c;
}

QSpinBox* ScenarioForm::integer(const QString& key, int min, int max, std::function<void(Scenario&, int)> read,
                                std::function<int(const Scenario&)> write, QWidget* parent) {
  auto* box = new QSpinBox(parent);
  box->setObjectName(key);
  box->setRange(min, max);
  box->setKeyboardTracking(false);
  bindings_.push_back(
      {[=](Scenario& s) { read(s, box->value()); }, [=](const Scenario& s) { box->setValue(write(s)); }});
  connect(box, &QSpinBox::valueChanged, this, &ScenarioForm::commit);
  return box;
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
  addGeneralGroup(v, inner);
  addSiteGroup(v, inner);
  addImuGroup(v, inner);
  addStarSensorGroup(v, inner);
  addReferencesGroup(v, inner);
  addFilterGroup(v, inner);
  addVerdictGroup(v, inner);
  addSkyGroup(v, inner);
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

QComboBox* ScenarioForm::presetBox(QWidget* parent) {
  auto* preset = new QComboBox(parent);
  preset->setObjectName("preset");
  preset->addItem(tr("(choose a preset to start from)"));
  for (const std::string& n : Scenario::presetNames()) {
    preset->addItem(QString::fromStdString(n), QString::fromStdString(n));
    preset->setItemData(preset->count() - 1, QString::fromStdString(Scenario::presetDescription(n)), Qt::ToolTipRole);
  }
  preset->setToolTip(tr("Replaces the whole scenario and plan with a built-in preset"));
  connect(preset, &QComboBox::activated, this, [this, preset](int i) {
    const QString name = preset->itemData(i).toString();
    preset->setCurrentIndex(0);
    if (!name.isEmpty()) emit presetRequested(name);
  });
  return preset;
}

void ScenarioForm::addGeneralGroup(QVBoxLayout* v, QWidget* inner) {
  QFormLayout* f = nullptr;
  v->addWidget(group(tr("General"), f, inner));
  f->addRow(tr("Preset"), presetBox(inner));
  f->addRow(tr("Name"), textField("name", SC_FIELD(std::string, name), false, inner));
  QLineEdit* epoch = textField("epoch_utc", SC_FIELD(std::string, epochUtc), true, inner);
  epoch->setPlaceholderText(QStringLiteral("YYYY-MM-DDTHH:MM:SSZ"));
  f->addRow(tr("Epoch (UTC)"), epoch);
  f->addRow(tr("Seed"),
            integer(
                "seed", 0, std::numeric_limits<int>::max(),
                [](Scenario& s, int x) { s.seed = static_cast<std::uint64_t>(x); },
                [](const Scenario& s) { return static_cast<int>(std::min<std::uint64_t>(s.seed, INT32_MAX)); }, inner));
  f->addRow(tr("Truth"), choice(
                             "truth_mode", {tr("fixed (the stated errors)"), tr("drawn per run from N(0, stated²)")},
                             [](Scenario& s, int i) { s.truth = i == 0 ? TruthMode::Fixed : TruthMode::Drawn; },
                             [](const Scenario& s) { return s.truth == TruthMode::Fixed ? 0 : 1; }, inner));
}

void ScenarioForm::addSiteGroup(QVBoxLayout* v, QWidget* inner) {
  QFormLayout* f = nullptr;
  v->addWidget(group(tr("Site"), f, inner));
  f->addRow(tr("Longitude"), number("site.lon_deg", SC_FIELD(double, site.lon), tr("east positive")));
  f->addRow(tr("Latitude"), number("site.lat_deg", SC_FIELD(double, site.lat)));
  f->addRow(tr("Height"), number("site.height_m", SC_FIELD(double, site.height), tr("above the ellipsoid")));
}

void ScenarioForm::addImuGroup(QVBoxLayout* v, QWidget* inner) {
  QFormLayout* f = nullptr;
  v->addWidget(group(tr("IMU"), f, inner));
  f->addRow(tr("Rate"), number("imu.rate_hz", SC_FIELD(double, imu.rateHz)));
  f->addRow(tr("Gyro bias ε"), vec3("imu.gyro_bias_deg_h", SC_FIELD(Vec3, imu.gyroBias)));
  f->addRow(tr("Gyro ARW"), vec3("imu.arw_deg_sqrt_h", SC_FIELD(Vec3, imu.arw)));
  f->addRow(tr("Accel bias ∇"), vec3("imu.accel_bias_ug", SC_FIELD(Vec3, imu.accelBias)));
  f->addRow(tr("Accel VRW"), vec3("imu.vrw_ug_sqrt_hz", SC_FIELD(Vec3, imu.vrw)));
  // Simulated only (the filter has no state for them): Run > IMU noise... measures them.
  f->addRow(tr("Gyro bias instability"),
            vec3("imu.gyro_bias_instability_deg_h", SC_FIELD(Vec3, imu.gyroBiasInstability)));
  f->addRow(tr("Gyro rate random walk"), vec3("imu.gyro_rrw_deg_h_sqrt_h", SC_FIELD(Vec3, imu.gyroRrw)));
  f->addRow(tr("Accel bias instability"),
            vec3("imu.accel_bias_instability_ug", SC_FIELD(Vec3, imu.accelBiasInstability)));
  f->addRow(tr("Accel bias random walk"), vec3("imu.accel_rrw_ug_sqrt_h", SC_FIELD(Vec3, imu.accelRrw)));
  f->addRow(tr("Bias instability τ from"),
            number("imu.bias_instability_tau_s.min", SC_FIELD(double, imu.biasInstabilityTauMin),
                   tr("shortest correlation time of the simulated bias instability")));
  f->addRow(tr("Bias instability τ to"),
            number("imu.bias_instability_tau_s.max", SC_FIELD(double, imu.biasInstabilityTauMax),
                   tr("longest correlation time of the simulated bias instability")));
}

void ScenarioForm::addStarSensorGroup(QVBoxLayout* v, QWidget* inner) {
  QFormLayout* f = nullptr;
  v->addWidget(group(tr("Star sensor"), f, inner));
  f->addRow(tr("Field width"), number("star_sensor.field_deg.x", SC_FIELD(double, star.fieldX)));
  f->addRow(tr("Field height"), number("star_sensor.field_deg.y", SC_FIELD(double, star.fieldY)));
  f->addRow(tr("Frame rate"), number("star_sensor.rate_hz", SC_FIELD(double, star.rateHz)));
  f->addRow(tr("New star every"), number("star_sensor.change_interval_s", SC_FIELD(double, star.changeInterval)));
  f->addRow(tr("Installation α"), vec3("star_sensor.installation_error_arcmin", SC_FIELD(Vec3, star.installation)));
  // Noise is stated as 3 sigma in files; the core keeps 1 sigma (the schema's factor divides by 3).
  f->addRow(tr("Noise x (3σ)"), number("star_sensor.noise_arcsec_3sigma.x", SC_FIELD(double, star.noiseX)));
  f->addRow(tr("Noise y (3σ)"), number("star_sensor.noise_arcsec_3sigma.y", SC_FIELD(double, star.noiseY)));
  f->addRow(tr("Stars"),
            choice(
                "star_sensor.mode",
                {tr("synthetic (random in the field)"), tr("boresight (near the centre)"), tr("catalogue stars")},
                [](Scenario& s, int i) { s.star.mode = static_cast<StarMode>(i); },
                [](const Scenario& s) { return static_cast<int>(s.star.mode); }, inner));
  f->addRow(tr("Boresight radius"),
            number("star_sensor.boresight_radius_arcsec", SC_FIELD(double, star.boresightRadius)));
  f->addRow(tr("Stars per frame"),
            integer(
                "star_sensor.stars_per_frame", -1000, 1000, [](Scenario& s, int x) { s.star.starsPerFrame = x; },
                [](const Scenario& s) { return s.star.starsPerFrame; }, inner));
  f->addRow(tr("Catalogue file"), textField("star_sensor.catalog", SC_FIELD(std::string, star.catalog), false, inner));
  f->addRow(tr("Magnitude limit"),
            number("star_sensor.magnitude_limit", SC_FIELD(double, star.magnitudeLimit), QString(), tr("mag")));
}

void ScenarioForm::addReferencesGroup(QVBoxLayout* v, QWidget* inner) {
  QFormLayout* f = nullptr;
  v->addWidget(group(tr("Initial misalignment and references"), f, inner));
  f->addRow(tr("Misalignment φ"), vec3("initial_misalignment_deg", SC_FIELD(Vec3, misalignment), kEnu));
  f->addRow(tr("Zero-velocity interval"), number("zero_velocity.interval_s", SC_FIELD(double, zeroVelocityInterval)));
  f->addRow(tr("Zero-velocity σ"), number("zero_velocity.sigma_m_s", SC_FIELD(double, zeroVelocitySigma)));
}

void ScenarioForm::addFilterGroup(QVBoxLayout* v, QWidget* inner) {
  QFormLayout* f = nullptr;
  v->addWidget(group(tr("Filter"), f, inner));
  f->addRow(tr("Star model"),
            choice(
                "filter.measurement_model", {tr("relinearized (exact installation)"), tr("paper linear (eqs. 8-10)")},
                [](Scenario& s, int i) {
                  s.filter.model = i == 0 ? MeasurementModel::Relinearized : MeasurementModel::PaperLinear;
                },
                [](const Scenario& s) { return s.filter.model == MeasurementModel::Relinearized ? 0 : 1; }, inner));
  f->addRow(QString(), check("filter.paper_printed_m1_sign", tr("printed sign of M1"),
                             SC_FIELD(bool, filter.paperPrintedM1Sign), inner));
  f->addRow(tr("Covariance interval"),
            number("filter.covariance_interval_s", SC_FIELD(double, filter.covarianceInterval)));
  f->addRow(tr("Innovation gate"),
            number("filter.gate_chi2", SC_FIELD(double, filter.gateChi2), QString(), tr("χ² (0 = off)")));
  addTuningRows(f);
  f->addRow(QString(),
            check("lsq_baseline", tr("also run the least-squares α baseline"), SC_FIELD(bool, lsqBaseline), inner));
}

void ScenarioForm::addTuningRows(QFormLayout* f) {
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
  f->addRow(tr("P0 σ φ"),
            optionalVec3("filter.p0.phi_arcsec", SC_FIELD(std::optional<Vec3>, filter.p0Phi), p0(kPhi), matched, kEnu));
  f->addRow(tr("P0 σ δV"),
            optionalVec3("filter.p0.dv_m_s", SC_FIELD(std::optional<Vec3>, filter.p0Dv), p0(kDv), matched, kEnu));
  f->addRow(tr("P0 σ ε"),
            optionalVec3("filter.p0.eps_deg_h", SC_FIELD(std::optional<Vec3>, filter.p0Eps), p0(kEps), matched));
  f->addRow(tr("P0 σ ∇"),
            optionalVec3("filter.p0.nabla_ug", SC_FIELD(std::optional<Vec3>, filter.p0Nabla), p0(kNabla), matched));
  f->addRow(tr("P0 σ α"),
            optionalVec3("filter.p0.alpha_arcsec", SC_FIELD(std::optional<Vec3>, filter.p0Alpha), p0(kAlpha), matched));
  const QString simulated = tr("the simulated noise");
  f->addRow(tr("Q: gyro ARW"), optionalVec3(
                                   "filter.q.arw_deg_sqrt_h", SC_FIELD(std::optional<Vec3>, filter.arw),
                                   [](const Scenario& s) { return s.imu.arw; }, simulated));
  f->addRow(tr("Q: accel VRW"), optionalVec3(
                                    "filter.q.vrw_ug_sqrt_hz", SC_FIELD(std::optional<Vec3>, filter.vrw),
                                    [](const Scenario& s) { return s.imu.vrw; }, simulated));
  f->addRow(tr("R: star noise (3σ)"),
            optionalNumber(
                "filter.r.star_noise_arcsec_3sigma", SC_FIELD(std::optional<double>, filter.starNoise),
                [](const Scenario& s) { return std::max(s.star.noiseX, s.star.noiseY); },
                tr("the sensor noise of each axis")));
}

void ScenarioForm::addVerdictGroup(QVBoxLayout* v, QWidget* inner) {
  // The verdict: the operator's tolerance on the result (scenario verdict.alpha_tolerance_arcsec).
  QFormLayout* f = nullptr;
  v->addWidget(group(tr("Verdict"), f, inner));
  f->addRow(tr("α tolerance U (k = 2)"),
            number("verdict.alpha_tolerance_arcsec", SC_FIELD(double, alphaTolerance),
                   tr("α has converged when its expanded uncertainty U = 2σ is at most this on every axis")));
}

void ScenarioForm::addSkyGroup(QVBoxLayout* v, QWidget* inner) {
  // The real sky (catalogue stars and point_at segments)
  QFormLayout* f = nullptr;
  v->addWidget(group(tr("Sky (catalogue stars, point_at)"), f, inner));
  f->addRow(tr("Elevation mask"),
            number("sky.elevation_mask_deg", SC_FIELD(double, sky.elevationMask), tr("stars below are not seen")));
  f->addRow(tr("Sun exclusion"),
            number("sky.sun_exclusion_deg", SC_FIELD(double, sky.sunExclusion), tr("minimum star-Sun angle")));
  f->addRow(tr("Moon exclusion"),
            number("sky.moon_exclusion_deg", SC_FIELD(double, sky.moonExclusion), tr("minimum star-Moon angle")));
  f->addRow(tr("Sun below"), optionalNumber(
                                 "sky.sun_max_elevation_deg", SC_FIELD(std::optional<double>, sky.sunMaxElevation),
                                 [](const Scenario&) { return -18.0 * kDeg; }, tr("the sensor also sees by day")));
  f->addRow(tr("Pressure"), number("sky.pressure_hpa", SC_FIELD(double, sky.pressureHpa), tr("0 = no refraction")));
  f->addRow(tr("Temperature"), number("sky.temperature_c", SC_FIELD(double, sky.temperatureC)));
  f->addRow(tr("Relative humidity"), number("sky.humidity", SC_FIELD(double, sky.humidity), QString(), tr("(0-1)")));
  f->addRow(tr("Wavelength"), number("sky.wavelength_um", SC_FIELD(double, sky.wavelengthUm)));
  f->addRow(tr("UT1 − UTC"),
            number("sky.ut1_utc_s", SC_FIELD(double, sky.ut1MinusUtc), tr("ignored with an EOP file")));
  f->addRow(tr("Polar motion xp"),
            number("sky.polar_motion_arcsec.x", SC_FIELD(double, sky.polarX), tr("ignored with an EOP file")));
  f->addRow(tr("Polar motion yp"),
            number("sky.polar_motion_arcsec.y", SC_FIELD(double, sky.polarY), tr("ignored with an EOP file")));
  QLineEdit* eop = textField("sky.eop_file", SC_FIELD(std::string, sky.eopFile), true, inner);
  eop->setPlaceholderText(tr("IERS finals2000A file (optional)"));
  f->addRow(tr("EOP file"), eop);
  f->addRow(tr("ERFA refresh"), number("sky.refresh_interval_s", SC_FIELD(double, sky.refreshInterval),
                                       tr("simulated time between full ERFA contexts")));
}

#undef SC_FIELD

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
