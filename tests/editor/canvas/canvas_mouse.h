#pragma once
// Shared by the canvas tests: simulated mouse input, events sent straight to the view's
// viewport at scene positions (QTest::mouseMove moves the cursor instead, which the offscreen
// platform does not turn into events with buttons held); elements to place; a view prepared
// so that one pixel is one scene unit.

#include <QApplication>
#include <QGraphicsView>
#include <QMouseEvent>
#include <QtTest>
#include <cmath>
#include <string>

#include "ergon/model/document.h"

namespace ergon::editor::testing {

inline void sendMouse(QGraphicsView& view, QEvent::Type type, QPointF scenePos,
                      Qt::MouseButton button, Qt::MouseButtons buttons,
                      Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
  QPoint local = view.mapFromScene(scenePos);
  QMouseEvent event(type, QPointF(local), QPointF(view.viewport()->mapToGlobal(local)), button,
                    buttons, modifiers);
  QApplication::sendEvent(view.viewport(), &event);
}

inline void press(QGraphicsView& view, QPointF p, Qt::MouseButton b = Qt::LeftButton,
                  Qt::KeyboardModifiers m = Qt::NoModifier) {
  sendMouse(view, QEvent::MouseButtonPress, p, b, b, m);
}

inline void moveTo(QGraphicsView& view, QPointF p, Qt::MouseButtons held = Qt::LeftButton,
                   Qt::KeyboardModifiers m = Qt::NoModifier) {
  sendMouse(view, QEvent::MouseMove, p, Qt::NoButton, held, m);
}

inline void release(QGraphicsView& view, QPointF p, Qt::MouseButton b = Qt::LeftButton,
                    Qt::KeyboardModifiers m = Qt::NoModifier) {
  sendMouse(view, QEvent::MouseButtonRelease, p, b, Qt::NoButton, m);
}

inline void click(QGraphicsView& view, QPointF p, Qt::KeyboardModifiers m = Qt::NoModifier) {
  press(view, p, Qt::LeftButton, m);
  release(view, p, Qt::LeftButton, m);
}

inline void doubleClick(QGraphicsView& view, QPointF p) {
  click(view, p);
  sendMouse(view, QEvent::MouseButtonDblClick, p, Qt::LeftButton, Qt::LeftButton);
  release(view, p);
}

/// Press at `from`, move in `steps` equal steps to `to`, release there.
inline void drag(QGraphicsView& view, QPointF from, QPointF to, int steps = 10,
                 Qt::MouseButton b = Qt::LeftButton) {
  press(view, from, b);
  for (int i = 1; i <= steps; ++i) moveTo(view, from + (to - from) * (static_cast<double>(i) / steps), b);
  release(view, to, b);
}

/// Distance between two scene points.
inline double distance(QPointF a, QPointF b) { return std::hypot(a.x() - b.x(), a.y() - b.y()); }

/// An element of `kind` at (x, y) [scene units].
inline model::Element element(const std::string& id, model::ElementKind kind, double x, double y) {
  model::Element e;
  e.id = id;
  e.kind = kind;
  e.position = {x, y};
  return e;
}

/// A view of a fixed size over a fixed scene area: one pixel is one scene unit.
inline void prepare(QGraphicsView& view) {
  view.resize(800, 600);
  view.setSceneRect(-400, -300, 800, 600);
  view.show();
  QVERIFY(QTest::qWaitForWindowExposed(&view));
}

}  // namespace ergon::editor::testing
