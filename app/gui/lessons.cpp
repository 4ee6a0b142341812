// SPDX-License-Identifier: GPL-3.0-or-later
#include "lessons.h"

#include <utility>

#include <QCoreApplication>

#include "design.h"
#include "states.h"
#include "units.h"

namespace starcal::gui {

namespace {

/// The lesson texts' translation context, "Lessons".
class LessonTable {
  Q_DECLARE_TR_FUNCTIONS(Lessons)

 public:
  static std::vector<Lesson> build();
};

Segment holdFor(double seconds) {
  Segment s;
  s.type = SegmentType::Hold;
  s.duration = seconds;
  return s;
}

/// A turn about body axis 'x', 'y' or 'z' at rateDeg deg/s for seconds.
Segment turn(char axis, double rateDeg, double seconds, const char* label) {
  Segment s;
  s.type = SegmentType::Rotate;
  s.axisName = std::string(1, axis);
  s.axis = axis == 'x' ? Vec3::UnitX() : axis == 'y' ? Vec3::UnitY() : Vec3::UnitZ();
  s.rate = rateDeg * units::kDeg;
  s.duration = seconds;
  s.label = label;
  return s;
}

/// paper-group1 (the wide 10 deg field) with its plan replaced, from the level attitude (0, 0, 0),
/// where the boresight is the body z axis (up to the installation error).
std::function<Scenario()> group1With(std::vector<Segment> segs) {
  return [segs = std::move(segs)] {
    Scenario sc = Scenario::preset("paper-group1");
    sc.plan.segments = segs;
    sc.plan.initialAttitude = {};
    return sc;
  };
}

std::function<Scenario()> preset(const char* name) {
  return [name] { return Scenario::preset(name); };
}

/// paper-group1 with the plan the optimizer designs for 3 arcsec on every alpha (docs/design.md).
Scenario designedPlan() {
  Scenario sc = Scenario::preset("paper-group1");
  DesignOptions opt;
  for (int k = kAlpha; k < kAlpha + 3; ++k) opt.target[k] = 3.0 * units::kArcsec;
  sc.plan = designPlan(sc, opt).plan;
  return sc;
}

}  // namespace

std::vector<Lesson> LessonTable::build() {
  std::vector<Lesson> v;
  Lesson turns;
  turns.title = tr("Which turn makes which state observable");
  turns.steps.push_back(
      {tr("Hold only"),
       tr("Held still, the star sensor sees only the sum of the installation error α and the attitude error φ: "
          "nothing tells αz from the heading error φU, and αz ends near 140″ after 1000 s."),
       kAlpha, group1With({holdFor(1000)})});
  turns.steps.push_back({tr("One turn about the boresight"),
                         tr("A 90° heading turn about the boresight separates αx and αy from the tilt (below 1″), "
                            "but a turn about the boresight cannot reveal αz: it stays near 130″."),
                         kAlpha, group1With({holdFor(300), turn('z', 15, 6, "heading +90 deg"), holdFor(694)})});
  turns.steps.push_back({tr("One turn about another axis"),
                         tr("A 45° roll (about y, across the boresight) makes αz observable (about 1.3″), "
                            "but with one axis αx stays near 3″ and the accelerometer bias ∇y near 15 µg."),
                         kAlpha, group1With({holdFor(300), turn('y', 15, 3, "roll +45 deg"), holdFor(697)})});
  turns.steps.push_back({tr("Two axes"),
                         tr("A heading turn followed by a roll makes every α observable to about 1″ or "
                            "better, and ∇y falls to about 3 µg: two axes are the minimum."),
                         kAlpha,
                         group1With({holdFor(300), turn('z', 15, 6, "heading +90 deg"), holdFor(194),
                                     turn('y', 15, 3, "roll +45 deg"), holdFor(497)})});
  v.push_back(turns);

  Lesson plans;
  plans.title = tr("From the paper's plan to a designed one");
  plans.steps.push_back(
      {tr("The paper plan"),
       tr("The paper's plan (Table 1, group 1) turns 90° in heading, then rolls +45° and back, in 1000 s: α ends near "
          "0.7″, 0.2″ and 1.3″, the reference for the next steps."),
       kAlpha, preset("paper-group1")});
  plans.steps.push_back({tr("A narrow field"),
                         tr("With the same plan and a 1°×1° field the stars sit close to the boresight, so a turn "
                            "about it moves them little: αz grows from about 1.3″ to about 8.5″."),
                         kAlpha, preset("paper-group2")});
  plans.steps.push_back({tr("The designed plan"),
                         tr("The plan optimizer (Run > Design plan) asked for 3″ on every α finds a plan of about "
                            "100 s that meets it, ten times shorter than the paper's."),
                         kAlpha, designedPlan});
  v.push_back(plans);
  return v;
}

std::vector<Lesson> lessons() { return LessonTable::build(); }

QString lessonListText() {
  QString s;
  const std::vector<Lesson> all = lessons();
  for (std::size_t i = 0; i < all.size(); ++i)
    s += QStringLiteral("%1: %2 (%3 steps)\n").arg(i + 1).arg(all[i].title).arg(all[i].steps.size());
  return s;
}

}  // namespace starcal::gui
