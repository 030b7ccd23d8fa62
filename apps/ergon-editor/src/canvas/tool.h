#pragma once
// Editing tools: small state classes that turn the scene's mouse events into edit commands
// (docs: ../shared/design/architecture.md, "The editor"). The view owns one of each and the
// scene hands the events to the active one.

#include <QCursor>
#include <QGraphicsSceneMouseEvent>
#include <memory>
#include <string>

#include "ergon/edit/session.h"

class QGraphicsView;

namespace ergon::editor {

class DiagramScene;

/// What a tool may use: the scene, the view, the session, and a way to run commands.
class ToolContext {
 public:
  virtual ~ToolContext() = default;
  virtual DiagramScene& scene() = 0;
  virtual QGraphicsView& graphicsView() = 0;
  virtual const edit::ComponentPath& path() const = 0;
  /// Runs one command; on an InputError shows its message and returns false.
  virtual bool run(std::unique_ptr<edit::Command> command) = 0;
  /// `p` snapped to the grid when snapping is on.
  virtual QPointF snapped(QPointF p) const = 0;
  /// A fresh id for the moves of one drag (they merge into one undo step).
  virtual long newDragId() = 0;
  /// Places the element prototype of the PlaceElement tool at `scenePos`.
  virtual void placePrototype(QPointF scenePos) = 0;
  /// A double-click asked to open the instance `elementId`.
  virtual void openInstance(const std::string& elementId) = 0;
  virtual void showMessage(const QString& text) = 0;
  /// Gives the viewport the active tool's cursor again.
  virtual void resetCursor() = 0;
};

class Tool {
 public:
  explicit Tool(ToolContext& context) : context_(context) {}
  virtual ~Tool() = default;
  Tool(const Tool&) = delete;
  Tool& operator=(const Tool&) = delete;

  virtual void press(QGraphicsSceneMouseEvent& event) { (void)event; }
  virtual void move(QGraphicsSceneMouseEvent& event) { (void)event; }
  virtual void release(QGraphicsSceneMouseEvent& event) { (void)event; }
  virtual void doubleClick(QGraphicsSceneMouseEvent& event) { (void)event; }
  /// Abandons what the tool is doing (Escape, switching tools); temporary items go.
  virtual void cancel() {}
  virtual Qt::CursorShape cursor() const { return Qt::ArrowCursor; }

 protected:
  ToolContext& context_;
};

}  // namespace ergon::editor
