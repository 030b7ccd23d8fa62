#include "canvas/connect_tool.h"

#include <QPen>

#include "canvas/diagram_scene.h"
#include "canvas/element_item.h"

namespace ergon::editor {

ConnectTool::~ConnectTool() { cancel(); }

void ConnectTool::press(QGraphicsSceneMouseEvent& event) {
  if (event.button() != Qt::LeftButton) return;
  cancel();
  DiagramScene& scene = context_.scene();
  const model::Component* component = scene.component();
  ElementItem* item = scene.elementAt(event.scenePos());
  if (component == nullptr || item == nullptr) return;

  // The start end, then a preview line from it to the mouse.
  QString why;
  if (!startAt(*component, *item, event.scenePos(), &start_, &why)) {
    if (!why.isEmpty()) context_.showMessage(why);
    return;
  }
  active_ = true;
  QPointF from = item->attachPoint(start_.port, event.scenePos());
  preview_ = new QGraphicsLineItem(QLineF(from, event.scenePos()));
  preview_->setPen(QPen(previewColor(), 0.0, Qt::DashLine));
  preview_->setZValue(10.0);
  scene.addItem(preview_);
}

void ConnectTool::move(QGraphicsSceneMouseEvent& event) {
  if (!active_ || preview_ == nullptr) return;
  ElementItem* item = context_.scene().elementItem(start_.element);
  if (item == nullptr) return cancel();
  preview_->setLine(QLineF(item->attachPoint(start_.port, event.scenePos()), event.scenePos()));
}

void ConnectTool::release(QGraphicsSceneMouseEvent& event) {
  if (!active_) return;
  model::Endpoint from = start_;
  cancel();

  // Released on another element: connect them with one command.
  DiagramScene& scene = context_.scene();
  const model::Component* component = scene.component();
  ElementItem* item = scene.elementAt(event.scenePos());
  if (component == nullptr || item == nullptr || item->id() == from.element) return;
  model::Endpoint to;
  QString why;
  if (!finishAt(*component, *item, event.scenePos(), &to, &why)) {
    if (!why.isEmpty()) context_.showMessage(why);
    return;
  }
  context_.run(connect(std::move(from), std::move(to)));
}

void ConnectTool::cancel() {
  active_ = false;
  if (preview_) {
    if (preview_->scene()) preview_->scene()->removeItem(preview_);
    delete preview_;
    preview_ = nullptr;
  }
}

}  // namespace ergon::editor
