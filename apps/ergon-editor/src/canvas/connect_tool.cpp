#include "canvas/connect_tool.h"

#include <QPen>

#include "canvas/canvas_style.h"
#include "canvas/diagram_scene.h"
#include "canvas/element_item.h"
#include "canvas/endpoint_choice.h"
#include "ergon/edit/commands.h"

namespace ergon::editor {

ConnectTool::~ConnectTool() {
  cancel();
}

void ConnectTool::press(QGraphicsSceneMouseEvent& event) {
  if (event.button() != Qt::LeftButton) return;
  cancel();
  DiagramScene& scene = context_.scene();
  const model::Component* component = scene.component();
  ElementItem* item = scene.elementAt(event.scenePos());
  if (component == nullptr || item == nullptr) return;

  // The start end (a bundle, or what the tool connects), then a preview line from it to the
  // mouse.
  QString why;
  bundle_ = chooseBundleEnd(*item, event.scenePos(), true, &start_);
  if (!bundle_ && !startAt(*component, *item, event.scenePos(), &start_, &why)) {
    if (!why.isEmpty()) context_.showMessage(why);
    return;
  }
  active_ = true;
  QPointF from = item->attachPoint(start_.port, event.scenePos());
  preview_ = new QGraphicsLineItem(QLineF(from, event.scenePos()));
  preview_->setPen(bundle_ ? QPen(kInkColor, 2.0, Qt::DashLine)
                           : QPen(previewColor(), 0.0, Qt::DashLine));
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
  if (bundle_) return finishConnection(*item, event.scenePos(), std::move(from));
  model::Endpoint to;
  QString why;
  if (!finishAt(*component, *item, event.scenePos(), &to, &why)) {
    if (!why.isEmpty()) context_.showMessage(why);
    return;
  }
  context_.run(connect(std::move(from), std::move(to)));
}

void ConnectTool::finishConnection(const ElementItem& item, QPointF pos, model::Endpoint from) {
  // The nearest bundle of the element released on; the command checks that the two fit.
  model::Endpoint to;
  if (!chooseBundleEnd(item, pos, false, &to)) {
    context_.showMessage(QString::fromStdString("a connection joins two bundles; " + item.id() +
                                                " has none (drag from " + from.text() +
                                                " to a bundle port)"));
    return;
  }
  model::Connection connection;
  connection.from = std::move(from);
  connection.to = std::move(to);
  context_.run(edit::addConnection(context_.path(), std::move(connection),
                                   context_.scene().instanceResolver()));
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
