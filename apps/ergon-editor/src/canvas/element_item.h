#pragma once
// The graphics item of one element: refers to it by id and draws the symbol the scene last
// made from the document (no model state of its own).

#include <QFontMetricsF>
#include <QGraphicsItem>
#include <QStringList>
#include <QTransform>
#include <string>

#include "canvas/element_symbol.h"
#include "canvas/orthogonal_route.h"

namespace ergon::editor {

class ElementItem : public QGraphicsItem {
 public:
  enum { Type = UserType + 1 };
  explicit ElementItem(std::string id);

  const std::string& id() const { return id_; }
  model::ElementKind kind() const { return kind_; }
  const ElementSymbol& symbol() const { return symbol_; }
  /// Takes the element's appearance, position and rotation from the document.
  void refresh(const model::Element& element, const std::vector<PortSlot>& instancePorts);

  /// Problems the last build or run found here (outlined in red; the tooltip lists them).
  void setProblems(const QStringList& problems);
  const QStringList& problems() const { return problems_; }
  /// The element's turn (its rotation): the texts are drawn in the frame it turns back, so
  /// they stay upright whatever the rotation.
  QTransform upright() const;
  /// Where the symbol's text and caption go, in that upright frame (tests).
  QRectF textRect() const;
  /// The texts the last paint drew (labels too small on screen at its zoom left out; tests).
  const QStringList& drawnTexts() const { return drawnTexts_; }

  /// Scene point where a line toward `toward` (scene) leaves the symbol; a named port with a
  /// fixed slot (two-ports, instances) attaches at its slot.
  QPointF attachPoint(const std::string& port, QPointF toward) const;
  /// Where an orthogonal route attaches: a slot port at its slot, on the side of the body
  /// nearest to it; another port at the middle of the body's side that faces `toward`
  /// (scene). The normal is that side's, in the scene.
  RouteEnd routeEnd(const std::string& port, QPointF toward) const;
  /// The body's box in the scene (what routes keep out of).
  QRectF sceneBody() const;
  /// True when `port` has a fixed slot; `scenePos` receives its place.
  bool slotPosition(const std::string& port, QPointF* scenePos) const;
  /// The slot port nearest to `scenePos` among those with one of the wanted roles; "" when
  /// the element has no slot ports.
  std::string portNear(QPointF scenePos, bool power, bool signalIn, bool signalOut,
                       bool bundle = false) const;
  /// The slot port within a few units of `scenePos` ("" when none).
  std::string portAt(QPointF scenePos) const;

  int type() const override { return Type; }
  QRectF boundingRect() const override;
  QPainterPath shape() const override;
  void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

 private:
  /// The body, caption and port names in the upright frame.
  QRectF uprightBody() const;
  QRectF captionRect() const;
  QRectF portNameRect(const PortSlot& port, const QFontMetricsF& metrics) const;

  std::string id_;
  model::ElementKind kind_ = model::ElementKind::OneJunction;
  ElementSymbol symbol_;
  QRectF bounds_;
  QStringList problems_;
  QStringList drawnTexts_;  ///< by the last paint
};

}  // namespace ergon::editor
