// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file presentation.h
/// The plots' presentation style (issue 28 item 6, View > Presentation mode): readable on a
/// 1920x1080 projector from the back of a room. Every font of a plot (ticks, axis labels, legend,
/// titles, segment names) at least kPresentationFontPt, every data line at least
/// kPresentationPenPx wide, axes and grid in high contrast (black, darker grid). stylePlot()
/// applies it before each replot, so curves rebuilt while it is on follow it; turned off, each
/// plot gets back the fonts and pens it had.

class QCustomPlot;

namespace starcal::gui {

inline constexpr double kPresentationFontPt = 20.0;
inline constexpr double kPresentationPenPx = 3.0;

/// Turns the style on or off for every plot (each takes it at its next replot).
void setPresentationStyle(bool on);
bool presentationStyle();
/// Applies the current style to plot, or restores what it replaced (stylePlot connects this to
/// QCustomPlot::beforeReplot).
void applyPresentationStyle(QCustomPlot* plot);

}  // namespace starcal::gui
