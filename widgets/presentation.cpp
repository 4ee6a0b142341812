// SPDX-License-Identifier: GPL-3.0-or-later
#include "presentation.h"

#include <algorithm>
#include <functional>

#include <qcustomplot.h>

namespace starcal::gui {

namespace {

bool gPresentation = false;

/// Keeps the value an object had under key before the style changed it, and gives it back.
template <class T>
void swapValue(QObject* o, const char* key, const T& current, const T& styled, const std::function<void(const T&)>& set,
               bool on) {
  const QVariant saved = o->property(key);
  if (on) {
    if (!saved.isValid()) o->setProperty(key, QVariant::fromValue(current));
    if (!(current == styled)) set(styled);
  } else if (saved.isValid()) {
    set(saved.value<T>());
    o->setProperty(key, QVariant());
  }
}

QFont large(const QFont& f) {
  QFont g = f;
  g.setPointSizeF(std::max(f.pointSizeF(), kPresentationFontPt));
  return g;
}

QPen wide(const QPen& p, const QColor& colour) {
  QPen q = p;
  q.setWidthF(std::max(p.widthF(), kPresentationPenPx));
  q.setColor(colour);
  return q;
}

}  // namespace

void setPresentationStyle(bool on) { gPresentation = on; }
bool presentationStyle() { return gPresentation; }

void applyPresentationStyle(QCustomPlot* plot) {
  const bool on = gPresentation;
  if (!on && !plot->property("presentation-styled").toBool()) return;  // nothing to give back
  plot->setProperty("presentation-styled", on);
  using F = std::function<void(const QFont&)>;
  using P = std::function<void(const QPen&)>;
  for (QCPAxisRect* r : plot->axisRects())
    for (QCPAxis* a : r->axes()) {
      swapValue<QFont>(a, "normal-tick-font", a->tickLabelFont(), large(a->tickLabelFont()),
                       F([a](const QFont& f) { a->setTickLabelFont(f); }), on);
      swapValue<QFont>(a, "normal-label-font", a->labelFont(), large(a->labelFont()),
                       F([a](const QFont& f) { a->setLabelFont(f); }), on);
      swapValue<QPen>(a, "normal-base-pen", a->basePen(), QPen(Qt::black, 2),
                      P([a](const QPen& p) { a->setBasePen(p); }), on);
      swapValue<QPen>(a, "normal-tick-pen", a->tickPen(), QPen(Qt::black, 2),
                      P([a](const QPen& p) { a->setTickPen(p); }), on);
      swapValue<QColor>(a, "normal-tick-colour", a->tickLabelColor(), QColor(Qt::black),
                        std::function<void(const QColor&)>([a](const QColor& c) { a->setTickLabelColor(c); }), on);
      swapValue<QPen>(a->grid(), "normal-grid-pen", a->grid()->pen(), QPen(QColor(120, 120, 120), 1, Qt::DotLine),
                      P([a](const QPen& p) { a->grid()->setPen(p); }), on);
    }
  for (QCPLayoutElement* e : plot->plotLayout()->elements(true)) {
    if (auto* l = qobject_cast<QCPLegend*>(e)) {
      swapValue<QFont>(l, "normal-font", l->font(), large(l->font()), F([l](const QFont& f) {
                         l->setFont(f);
                         for (int i = 0; i < l->itemCount(); ++i) l->item(i)->setFont(f);
                       }),
                       on);
      // Items added since (a rebuilt curve) take the legend's font.
      if (on)
        for (int i = 0; i < l->itemCount(); ++i) l->item(i)->setFont(l->font());
      l->setIconSize(on ? QSize(36, 14) : QSize(18, 8));
    } else if (auto* t = qobject_cast<QCPTextElement*>(e)) {
      swapValue<QFont>(t, "normal-font", t->font(), large(t->font()), F([t](const QFont& f) { t->setFont(f); }), on);
    }
  }
  for (int i = 0; i < plot->itemCount(); ++i)
    if (auto* t = qobject_cast<QCPItemText*>(plot->item(i)))
      swapValue<QFont>(t, "normal-font", t->font(), large(t->font()), F([t](const QFont& f) { t->setFont(f); }), on);
  for (int i = 0; i < plot->plottableCount(); ++i) {
    QCPAbstractPlottable* p = plot->plottable(i);
    swapValue<QPen>(p, "normal-pen", p->pen(), wide(p->pen(), p->pen().color()),
                    P([p](const QPen& q) { p->setPen(q); }), on);
  }
}

}  // namespace starcal::gui
