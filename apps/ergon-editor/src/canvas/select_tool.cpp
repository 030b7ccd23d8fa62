#include "canvas/select_tool.h"

#include <QApplication>
#include <QPen>

#include "canvas/canvas_style.h"
#include "canvas/diagram_scene.h"
#include "canvas/element_item.h"
#include "ergon/edit/commands.h"

namespace ergon::editor {

SelectTool::~SelectTool() { cancel(); }

void SelectTool::press(QGraphicsSceneMouseEvent& event) {
  if (event.button() != Qt::LeftButton) return;
  DiagramScene& scene = context_.scene();
  const bool toggle = event.modifiers() & (Qt::ControlModifier | Qt::ShiftModifier);
  pressPos_ = event.scenePos();
  pressScreenPos_ = event.screenPos();

  // On a selected link's bend handle: that point may be dragged.
  if (!toggle && bends_.grab(pressPos_)) {
    state_ = State::HandlePressed;
    hitWasSelected_ = true;
    return;
  }
  QGraphicsItem* hit = scene.pickAt(pressPos_);
  hitWasSelected_ = hit && hit->isSelected();

  // On empty space: a rubber band (adding to the selection with Ctrl/Shift).
  if (hit == nullptr) {
    if (!toggle) scene.clearSelection();
    state_ = State::Banding;
    band_ = new QGraphicsRectItem(QRectF(pressPos_, pressPos_));
    band_->setPen(QPen(kSelectionColor, 0.0, Qt::DashLine));
    band_->setBrush(QColor(kSelectionColor.red(), kSelectionColor.green(), kSelectionColor.blue(), 30));
    band_->setZValue(10.0);
    scene.addItem(band_);
    return;
  }

  // On an item: toggle it, or select it (keeping a selection it belongs to).
  if (toggle) {
    hit->setSelected(!hit->isSelected());
    state_ = State::Idle;
    return;
  }
  if (!hit->isSelected()) {
    scene.clearSelection();
    hit->setSelected(true);
  }

  // Pressing an element may start a drag of every selected element.
  state_ = State::Idle;
  if (hit->type() != ElementItem::Type) return;
  state_ = State::Pressed;
  anchorId_ = static_cast<ElementItem*>(hit)->id();
  anchorStart_ = hit->pos();
  dragIds_ = scene.selection().elements;
  moved_ = QPointF();
}

void SelectTool::move(QGraphicsSceneMouseEvent& event) {
  // A drag starts once the mouse has left the press point by the platform's distance.
  const bool far =
      (event.screenPos() - pressScreenPos_).manhattanLength() >= QApplication::startDragDistance();
  if (state_ == State::Pressed && far) {
    state_ = State::Dragging;
    dragId_ = context_.newDragId();
  }
  if (state_ == State::Dragging) dragTo(event.scenePos());

  // A bend handle's drag is previewed until the release.
  if (state_ == State::HandlePressed && far) state_ = State::HandleDragging;
  if (state_ == State::HandleDragging) bends_.dragTo(event.scenePos());

  // The band selects what it touches.
  if (state_ == State::Banding && band_) {
    QRectF r = QRectF(pressPos_, event.scenePos()).normalized();
    band_->setRect(r);
    QPainterPath area;
    area.addRect(r);
    const bool add = event.modifiers() & (Qt::ControlModifier | Qt::ShiftModifier);
    context_.scene().setSelectionArea(area, add ? Qt::AddToSelection : Qt::ReplaceSelection,
                                      Qt::IntersectsItemShape);
  }
}

void SelectTool::dragTo(QPointF scenePos) {
  // The element under the mouse lands on the grid; the others keep their offsets. Each
  // mouse move adds the step since the last one to the same drag command.
  QPointF target = context_.snapped(anchorStart_ + (scenePos - pressPos_));
  QPointF delta = target - anchorStart_;
  QPointF step = delta - moved_;
  if (step.isNull() || dragIds_.empty()) return;
  if (context_.run(edit::moveElements(context_.path(), dragIds_, {step.x(), step.y()}, dragId_)))
    moved_ = delta;
}

void SelectTool::release(QGraphicsSceneMouseEvent& event) {
  if (state_ == State::Dragging) dragTo(event.scenePos());
  if (state_ == State::HandleDragging) bends_.drop(event.scenePos());
  cancel();
}

void SelectTool::doubleClick(QGraphicsSceneMouseEvent& event) {
  // Bend points of the selected links first, then opening an instance's component.
  if (event.button() != Qt::LeftButton) return;
  if (bends_.doubleClick(event.scenePos(), hitWasSelected_)) {
    state_ = State::Idle;
    return;
  }
  ElementItem* hit = context_.scene().elementAt(event.scenePos());
  if (hit && hit->kind() == model::ElementKind::Component) context_.openInstance(hit->id());
  state_ = State::Idle;
}

void SelectTool::cancel() {
  if (band_) {
    if (band_->scene()) band_->scene()->removeItem(band_);
    delete band_;
    band_ = nullptr;
  }
  bends_.cancel();
  state_ = State::Idle;
  dragIds_.clear();
}

}  // namespace ergon::editor
