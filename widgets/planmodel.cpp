// SPDX-License-Identifier: GPL-3.0-or-later
#include "planmodel.h"

#include "sky/star_names.h"

#include <cmath>

#include <QBrush>
#include <QComboBox>
#include <QFont>
#include <QRegularExpression>
#include <QUndoStack>

#include "units.h"

namespace starcal::gui {

using units::kDeg;

namespace {

class PlanCommand : public QUndoCommand {
 public:
  PlanCommand(PlanModel* m, Plan before, Plan after, const QString& text)
      : QUndoCommand(text), m_(m), before_(std::move(before)), after_(std::move(after)) {}
  void undo() override { m_->applyPlan(before_); }
  void redo() override { m_->applyPlan(after_); }

 private:
  PlanModel* m_;
  Plan before_, after_;
};

// Types offered in the editor, in the order of SegmentType.
constexpr int kTypeCount = 4;
const SegmentType kTypes[kTypeCount] = {SegmentType::Hold, SegmentType::Rotate, SegmentType::RotateTo,
                                        SegmentType::PointAt};
const char* const kTypeKeys[4] = {"hold", "rotate", "rotate_to", "point_at"};

QString num(double v, int prec = 6) { return QString::number(v, 'g', prec); }

/// A value the plan computes (a slew's duration, a start or end time, a turned angle): to 0.1 s or
/// 0.1 deg, the precision a plan is read at, without a trailing ".0" ("311.4", "300"; a value
/// under 1 with two significant digits). What was typed is shown as typed (num).
QString derivedNum(double v) {
  if (std::abs(v) < 1.0 && v != 0.0) return QString::number(v, 'g', 2);
  QString t = QString::number(v, 'f', 1);
  if (t.endsWith(QStringLiteral(".0"))) t.chop(2);
  if (t == QStringLiteral("-0")) t = QStringLiteral("0");
  return t;
}

bool parseNumber(const QVariant& v, double& out) {
  bool ok = false;
  out = v.toString().trimmed().toDouble(&ok);
  return ok && std::isfinite(out);
}

}  // namespace

QString segmentTypeLabel(SegmentType t) {
  switch (t) {
    case SegmentType::Hold: return PlanModel::tr("hold");
    case SegmentType::Rotate: return PlanModel::tr("rotate");
    case SegmentType::RotateTo: return PlanModel::tr("rotate to");
    case SegmentType::PointAt: return PlanModel::tr("point at");
  }
  return QString();
}

PlanModel::PlanModel(QObject* parent) : QAbstractTableModel(parent), undo_(new QUndoStack(this)) {
  plan_ = Plan::paperDefault();
  revalidate();
}

int PlanModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(plan_.segments.size());
}
int PlanModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColCount; }

QVariant PlanModel::headerData(int section, Qt::Orientation o, int role) const {
  if (role != Qt::DisplayRole) return {};
  if (o == Qt::Vertical) return section + 1;
  switch (section) {
    case ColType: return tr("Type");
    case ColAxis: return tr("Axis");
    case ColRate: return tr("Rate [°/s]");
    case ColDuration: return tr("Duration [s]");
    case ColAngle: return tr("Angle [°]");
    case ColUntil: return tr("Until [s]");
    case ColLabel: return tr("Label");
    case ColStart: return tr("Start [s]");
    case ColEnd: return tr("End [s]");
    case ColAttitude: return tr("End attitude p, r, y [°]");
  }
  return {};
}

Qt::ItemFlags PlanModel::flags(const QModelIndex& index) const {
  if (!index.isValid()) return Qt::NoItemFlags;
  Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
  const Segment& s = plan_.segments[static_cast<std::size_t>(index.row())];
  bool editable = false;
  switch (index.column()) {
    case ColType:
    case ColLabel: editable = true; break;
    case ColAxis:
    case ColAngle: editable = s.type == SegmentType::Rotate; break;
    case ColRate: editable = s.type != SegmentType::Hold; break;
    case ColDuration: editable = s.type == SegmentType::Hold || s.type == SegmentType::Rotate; break;
    case ColUntil: editable = s.type == SegmentType::Hold; break;
    case ColAttitude: editable = s.type == SegmentType::RotateTo || s.type == SegmentType::PointAt; break;
    default: break;
  }
  return editable ? f | Qt::ItemIsEditable : f;
}

QVariant PlanModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid()) return {};
  const std::size_t r = static_cast<std::size_t>(index.row());
  const Segment& s = plan_.segments[r];
  const SegmentSpan* span = r < spans_.size() ? &spans_[r] : nullptr;
  const int c = index.column();
  // Values that are computed rather than given are shown greyed.
  bool derived = false;
  QString text;
  switch (c) {
    case ColType:
      if (role == Qt::EditRole) return QString::fromLatin1(kTypeKeys[static_cast<int>(s.type)]);
      text = segmentTypeLabel(s.type);
      break;
    case ColAxis:
      if (s.type == SegmentType::Rotate) text = QString::fromStdString(s.axisName);
      break;
    case ColRate:
      if (s.type == SegmentType::Rotate)
        text = num(s.rate / kDeg);
      else
        text = s.type == SegmentType::Hold ? QString() : tr("max %1").arg(num(s.maxRate / kDeg));
      if (role == Qt::EditRole) return num((s.type == SegmentType::Rotate ? s.rate : s.maxRate) / kDeg, 10);
      break;
    case ColDuration:
      if (s.duration)
        text = num(*s.duration);
      else if (span) {
        text = derivedNum(span->end - span->start);
        derived = true;
      }
      break;
    case ColAngle:
      if (s.type != SegmentType::Hold) {
        if (s.angle)
          text = num(*s.angle / kDeg);
        else if (span) {
          text = derivedNum(span->angle / kDeg);
          derived = true;
        }
      }
      break;
    case ColUntil:
      if (s.type == SegmentType::Hold) {
        if (s.until)
          text = num(*s.until);
        else if (span) {
          text = derivedNum(span->end);
          derived = true;
        }
      }
      break;
    case ColLabel: text = QString::fromStdString(s.label); break;
    case ColStart:
      if (span) text = derivedNum(span->start);
      derived = true;
      break;
    case ColEnd:
      if (span) text = derivedNum(span->end);
      derived = true;
      break;
    case ColAttitude: {
      if (s.type == SegmentType::PointAt) {
        if (role == Qt::EditRole)
          return s.roll ? QStringLiteral("%1, roll %2").arg(QString::fromStdString(s.star), num(*s.roll / kDeg, 10))
                        : QString::fromStdString(s.star);
        if (role == Qt::ToolTipRole && static_cast<int>(r) != errorRow_)
          return tr(
              "Boresight on a catalogue star: type its id or name (HR7001, Vega), optionally \", roll 30\" for a "
              "turn about the boresight in deg");
        // The name the operator knows it by: "Vega (α Lyr, HR 7001)", not "HR7001".
        const std::string byName = sky::idOfProperName(s.star);
        const QString star = QString::fromStdString(sky::starDisplayName(byName.empty() ? s.star : byName));
        text = s.roll ? tr("→ star %1, roll %2°").arg(star, num(*s.roll / kDeg, 4)) : tr("→ star %1").arg(star);
        if (span) {
          const Euler& a = span->endAttitude;
          text +=
              QStringLiteral(" (%1, %2, %3)").arg(num(a.pitch / kDeg, 4), num(a.roll / kDeg, 4), num(a.yaw / kDeg, 4));
        }
        break;
      }
      const Euler e = s.type == SegmentType::RotateTo ? s.target : (span ? span->endAttitude : Euler{});
      if (s.type == SegmentType::RotateTo || span)
        text = QStringLiteral("%1, %2, %3").arg(num(e.pitch / kDeg, 4), num(e.roll / kDeg, 4), num(e.yaw / kDeg, 4));
      derived = s.type != SegmentType::RotateTo;
      break;
    }
  }
  switch (role) {
    case Qt::DisplayRole:
    case Qt::EditRole: return text;
    case Qt::ForegroundRole:
      if (derived) return QBrush(QColor(110, 110, 110));
      return {};
    case Qt::FontRole:
      if (derived && c != ColStart && c != ColEnd && c != ColAttitude) {
        QFont f;
        f.setItalic(true);
        return f;
      }
      return {};
    case Qt::BackgroundRole:
      if (static_cast<int>(r) == errorRow_) return QBrush(QColor(255, 220, 220));
      return {};
    case Qt::ToolTipRole:
      if (static_cast<int>(r) == errorRow_) return error_;
      if (derived && !text.isEmpty()) return tr("computed from the plan");
      return {};
    case Qt::TextAlignmentRole:
      return (c == ColType || c == ColLabel) ? QVariant(Qt::AlignLeft | Qt::AlignVCenter)
                                             : QVariant(Qt::AlignRight | Qt::AlignVCenter);
  }
  return {};
}

bool PlanModel::setData(const QModelIndex& index, const QVariant& value, int role) {
  if (!index.isValid() || role != Qt::EditRole) return false;
  editError_.clear();
  Plan p = plan_;
  Segment& s = p.segments[static_cast<std::size_t>(index.row())];
  const QString what = editCell(s, index.row(), index.column(), value.toString().trimmed());
  if (what.isEmpty()) return false;
  changePlan(p, what);
  return true;
}

QString PlanModel::refuse(const QString& why) {
  editError_ = why;
  emit editRefused(why);
  return QString();
}

QString PlanModel::editCell(Segment& s, int row, int column, const QString& str) {
  double v = 0;
  switch (column) {
    case ColType: return editType(s, row, str);
    case ColAxis: {
      const QString a = str.toLower();
      if (a != "x" && a != "y" && a != "z") return refuse(tr("axis: expected x, y or z"));
      s.axisName = a.toStdString();
      s.axis = a == "x" ? Vec3::UnitX() : a == "y" ? Vec3::UnitY() : Vec3::UnitZ();
      return tr("Change axis");
    }
    case ColRate: return editRate(s, str);
    case ColDuration:
      if (!parseNumber(str, v) || v <= 0) return refuse(tr("duration: expected a positive number of seconds"));
      s.duration = v;
      s.until.reset();
      s.angle.reset();
      return tr("Change duration");
    case ColAngle:
      if (!parseNumber(str, v) || v == 0) return refuse(tr("angle: expected a non-zero angle in deg"));
      s.angle = v * kDeg;
      s.duration.reset();
      if ((v > 0) != (s.rate > 0)) s.rate = -s.rate;
      return tr("Change angle");
    case ColUntil:
      if (!parseNumber(str, v)) return refuse(tr("until: expected an end time in s"));
      s.until = v;
      s.duration.reset();
      return tr("Change end time");
    case ColLabel: s.label = str.toStdString(); return tr("Change label");
    case ColAttitude: return s.type == SegmentType::PointAt ? editTargetStar(s, str) : editTargetAttitude(s, str);
    default: return QString();
  }
}

QString PlanModel::editType(Segment& s, int row, const QString& str) {
  int t = -1;
  for (int k = 0; k < kTypeCount; ++k)
    if (str == QLatin1String(kTypeKeys[k]) || str == segmentTypeLabel(kTypes[k])) t = k;
  if (t < 0) return refuse(tr("type: expected hold, rotate, rotate_to or point_at"));
  if (kTypes[t] == s.type) return QString();
  const double dur = spans_.size() > static_cast<std::size_t>(row) ? spans_[row].end - spans_[row].start : 10.0;
  // A segment of the new type with the old label and the defaults of its type.
  Segment n;
  n.type = kTypes[t];
  n.label = s.label;
  if (n.type == SegmentType::Hold) n.duration = dur > 0 ? dur : 10.0;
  if (n.type == SegmentType::Rotate) {
    n.rate = 15 * kDeg;
    n.duration = 6.0;
  }
  if (n.type == SegmentType::RotateTo) {
    n.maxRate = 10 * kDeg;
  }
  if (n.type == SegmentType::PointAt) {
    n.maxRate = 10 * kDeg;
    n.maxAccel = 5 * kDeg;
    n.star = "HR7001";
  }
  s = n;
  return tr("Change segment type");
}

QString PlanModel::editRate(Segment& s, const QString& str) {
  double v = 0;
  if (!parseNumber(str.startsWith(tr("max")) ? str.mid(tr("max").size()) : str, v))
    return refuse(tr("rate: expected a number in deg/s"));
  if (s.type == SegmentType::Rotate) {
    if (v == 0) return refuse(tr("rate: expected a non-zero rate in deg/s"));
    s.rate = v * kDeg;
    if (s.angle && (*s.angle > 0) != (v > 0)) s.angle = -*s.angle;
  } else {
    if (v <= 0) return refuse(tr("max rate: expected a positive rate in deg/s"));
    s.maxRate = v * kDeg;
  }
  return tr("Change rate");
}

QString PlanModel::editTargetStar(Segment& s, const QString& str) {
  // "HR7001", "Vega", "HR7001, roll 30", "Vega roll -15"
  static const QRegularExpression re(
      QStringLiteral("^(.*?)(?:\\s*,?\\s*\\broll\\b\\s*([^\\s,]+)|\\s*,\\s*([^\\s,]+))?\\s*$"),
      QRegularExpression::CaseInsensitiveOption);
  const auto m = re.match(str);
  const QString star = m.captured(1).trimmed();
  if (star.isEmpty())
    return refuse(tr("star: expected a catalogue id or name such as HR7001, optionally \", roll 30\""));
  const QString rollText = m.captured(2).isEmpty() ? m.captured(3) : m.captured(2);
  if (!rollText.isEmpty()) {
    double v = 0;
    if (!parseNumber(rollText, v)) return refuse(tr("roll: expected an angle in deg after the star"));
    s.roll = v * kDeg;
  } else {
    s.roll.reset();
  }
  s.star = star.toStdString();
  return tr("Change target star");
}

QString PlanModel::editTargetAttitude(Segment& s, const QString& str) {
  const QStringList parts = str.split(QRegularExpression(QStringLiteral("[,;\\s]+")), Qt::SkipEmptyParts);
  double e[3];
  if (parts.size() != 3 || !parseNumber(parts[0], e[0]) || !parseNumber(parts[1], e[1]) || !parseNumber(parts[2], e[2]))
    return refuse(tr("attitude: expected pitch, roll, yaw in deg"));
  s.target = Euler{e[0] * kDeg, e[1] * kDeg, e[2] * kDeg};
  return tr("Change target attitude");
}

void PlanModel::setPlan(const Plan& p) {
  undo_->clear();
  applyPlan(p);
}

void PlanModel::changePlan(const Plan& p, const QString& text) { undo_->push(new PlanCommand(this, plan_, p, text)); }

void PlanModel::applyPlan(const Plan& p) {
  const bool sameRows = p.segments.size() == plan_.segments.size();
  if (!sameRows) beginResetModel();
  plan_ = p;
  revalidate();
  if (sameRows) {
    if (rowCount() > 0) emit dataChanged(index(0, 0), index(rowCount() - 1, ColCount - 1));
  } else {
    endResetModel();
  }
  emit planChanged();
}

void PlanModel::insertSegment(int row, const Segment& s) {
  Plan p = plan_;
  row = std::clamp(row, 0, static_cast<int>(p.segments.size()));
  p.segments.insert(p.segments.begin() + row, s);
  changePlan(p, tr("Add segment"));
}

void PlanModel::duplicateSegment(int row) {
  if (row < 0 || row >= rowCount()) return;
  Plan p = plan_;
  Segment s = p.segments[static_cast<std::size_t>(row)];
  // A copied "hold until T" would end before it starts: copy it as a duration.
  if (s.type == SegmentType::Hold && s.until && static_cast<std::size_t>(row) < spans_.size()) {
    s.duration = spans_[row].end - spans_[row].start;
    s.until.reset();
  }
  p.segments.insert(p.segments.begin() + row + 1, s);
  changePlan(p, tr("Duplicate segment"));
}

void PlanModel::removeSegment(int row) {
  if (row < 0 || row >= rowCount()) return;
  Plan p = plan_;
  p.segments.erase(p.segments.begin() + row);
  changePlan(p, tr("Remove segment"));
}

void PlanModel::moveSegment(int row, int delta) {
  const int to = row + delta;
  if (row < 0 || row >= rowCount() || to < 0 || to >= rowCount()) return;
  Plan p = plan_;
  std::swap(p.segments[static_cast<std::size_t>(row)], p.segments[static_cast<std::size_t>(to)]);
  changePlan(p, delta < 0 ? tr("Move segment up") : tr("Move segment down"));
}

void PlanModel::setInitialAttitude(const Euler& e) {
  Plan p = plan_;
  p.initialAttitude = e;
  changePlan(p, tr("Change initial attitude"));
}

void PlanModel::revalidate() {
  error_.clear();
  errorRow_ = -1;
  spans_.clear();
  try {
    Trajectory traj(resolver_ ? resolver_(plan_) : plan_);
    spans_ = traj.spans();
  } catch (const std::exception& e) {
    error_ = QString::fromStdString(e.what());
    static const QRegularExpression re(QStringLiteral("(?:plan\\.)?segments\\[(\\d+)\\]( \\([a-z_]+\\))?(\\.?)"));
    const auto m = re.match(error_);
    if (m.hasMatch()) {
      errorRow_ = m.captured(1).toInt();
      // The operator sees rows numbered from 1, not the file's 0-based segments[i].
      error_.replace(m.capturedStart(0), m.capturedLength(0),
                     tr("row %1").arg(errorRow_ + 1) + m.captured(2) +
                         (m.captured(3).isEmpty() ? QString() : QStringLiteral(", ")));
    }
  }
}

QWidget* PlanDelegate::createEditor(QWidget* parent, const QStyleOptionViewItem& option,
                                    const QModelIndex& index) const {
  if (index.column() == PlanModel::ColType) {
    auto* box = new QComboBox(parent);
    for (int k = 0; k < kTypeCount; ++k) box->addItem(segmentTypeLabel(kTypes[k]), QString::fromLatin1(kTypeKeys[k]));
    return box;
  }
  if (index.column() == PlanModel::ColAxis) {
    auto* box = new QComboBox(parent);
    box->addItems({"x", "y", "z"});
    return box;
  }
  return QStyledItemDelegate::createEditor(parent, option, index);
}

void PlanDelegate::setEditorData(QWidget* editor, const QModelIndex& index) const {
  if (auto* box = qobject_cast<QComboBox*>(editor)) {
    const QString v = index.data(Qt::EditRole).toString();
    const int i = index.column() == PlanModel::ColType ? box->findData(v) : box->findText(v);
    box->setCurrentIndex(std::max(0, i));
    return;
  }
  QStyledItemDelegate::setEditorData(editor, index);
}

void PlanDelegate::setModelData(QWidget* editor, QAbstractItemModel* model, const QModelIndex& index) const {
  if (auto* box = qobject_cast<QComboBox*>(editor)) {
    model->setData(index, index.column() == PlanModel::ColType ? box->currentData() : QVariant(box->currentText()));
    return;
  }
  QStyledItemDelegate::setModelData(editor, model, index);
}

}  // namespace starcal::gui
