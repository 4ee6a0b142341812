// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file lessons.h
/// The Lessons menu (issue 28 item 5): short sequences of plans for teaching observability. Each
/// step is a plan in the paper's sensor with one sentence of text and the plot that makes its
/// point (a state group of the Observability tab's degree plot). The texts are in the current
/// language (tr context "Lessons"); starcal --lesson N --step K opens one (docs/gui.md).
#include <functional>
#include <vector>

#include <QString>

#include "scenario.h"

namespace starcal::gui {

struct LessonStep {
  QString title;  ///< a few words ("Hold only")
  QString text;   ///< the one sentence the step teaches
  int group = 0;  ///< the first state of the group the degree plot shows (kPhi ... kAlpha)
  /// The step's scenario, built when the step opens (the designed plan is a plan search).
  std::function<Scenario()> scenario;
};

struct Lesson {
  QString title;
  std::vector<LessonStep> steps;
};

/// Every lesson, in the current language; lesson N of the command line is lessons()[N - 1].
std::vector<Lesson> lessons();

/// The list starcal --help prints: "1: title (K steps)", one a line.
QString lessonListText();

}  // namespace starcal::gui
