#pragma once
// Common part of the DrawBond and DrawSignal tools: press on one element, drag (a dashed
// preview line follows the mouse), release on another; the subclass makes the one command.
// A drag that starts on a bundle (an instance's bundle port, or the component's own bundle)
// and ends on another makes one connection between the two bundles instead (either tool).

#include <QGraphicsLineItem>

#include "canvas/tool.h"
#include "ergon/model/document.h"

namespace ergon::editor {

class ElementItem;

class ConnectTool : public Tool {
 public:
  using Tool::Tool;
  ~ConnectTool() override;

  void press(QGraphicsSceneMouseEvent& event) override;
  void move(QGraphicsSceneMouseEvent& event) override;
  void release(QGraphicsSceneMouseEvent& event) override;
  void cancel() override;
  Qt::CursorShape cursor() const override { return Qt::CrossCursor; }

 protected:
  /// The start end at `item` (false with `why` when nothing can start there).
  virtual bool startAt(const model::Component& component, const ElementItem& item, QPointF pos,
                       model::Endpoint* end, QString* why) = 0;
  /// The finish end at `item`.
  virtual bool finishAt(const model::Component& component, const ElementItem& item, QPointF pos,
                        model::Endpoint* end, QString* why) = 0;
  /// The command connecting the two ends.
  virtual std::unique_ptr<edit::Command> connect(model::Endpoint from, model::Endpoint to) = 0;
  virtual QColor previewColor() const = 0;

 private:
  /// Released at `pos` on `item` during a drag from the bundle `from`: the connection command.
  void finishConnection(const ElementItem& item, QPointF pos, model::Endpoint from);

  model::Endpoint start_;
  bool active_ = false;
  bool bundle_ = false;  ///< the drag started on a bundle: it makes a connection
  QGraphicsLineItem* preview_ = nullptr;
};

}  // namespace ergon::editor
