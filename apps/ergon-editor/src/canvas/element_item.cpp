#include "canvas/element_item.h"

#include <QFontMetricsF>
#include <QPainter>
#include <QStyleOptionGraphicsItem>
#include <algorithm>
#include <cmath>
#include <limits>

#include "canvas/canvas_style.h"
#include "canvas/symbol_fonts.h"

namespace ergon::editor {

ElementItem::ElementItem(std::string id) : id_(std::move(id)) {
  setFlag(ItemIsSelectable);
  setZValue(1.0);
}

void ElementItem::refresh(const model::Element& element,
                          const std::vector<PortSlot>& instancePorts) {
  // Rebuild the cached symbol and the bounds it needs (body, caption, port markers and names);
  // place and turn it as the document says. The texts stay upright: they are laid out in the
  // element's frame turned back (upright()), so the bounds take them back through the turn.
  prepareGeometryChange();
  kind_ = element.kind;
  symbol_ = makeElementSymbol(element, instancePorts);
  setPos(element.position.x, element.position.y);
  setRotation(element.rotation);
  const QTransform back = upright().inverted();
  QRectF r =
      symbol_.body.adjusted(-kPortRadius - 1, -kPortRadius - 1, kPortRadius + 1, kPortRadius + 1);
  r = r.united(back.mapRect(uprightBody()));
  QFontMetricsF m(captionFont());
  if (!symbol_.caption.isEmpty()) r = r.united(back.mapRect(captionRect()));
  if (symbol_.portMarkers)
    for (const auto& p : symbol_.ports)
      r = r.united(back.mapRect(portNameRect(p, m)));
  bounds_ =
      r.adjusted(-kProblemMargin - 1, -kProblemMargin - 1, kProblemMargin + 1, kProblemMargin + 1);
  update();
}

void ElementItem::setProblems(const QStringList& problems) {
  if (problems == problems_) return;
  problems_ = problems;
  update();
}

QTransform ElementItem::upright() const {
  return QTransform().rotate(rotation());
}

QRectF ElementItem::uprightBody() const {
  return upright().mapRect(symbol_.body);
}

QPointF ElementItem::attachPoint(const std::string& port, QPointF toward) const {
  // A port with a fixed place attaches there.
  QPointF slot;
  if (slotPosition(port, &slot)) return slot;

  // Otherwise the line from the centre toward the other end leaves the outline here.
  QPointF d = mapFromScene(toward);
  QRectF body = symbol_.body.adjusted(-1, -1, 1, 1);
  double ax = std::abs(d.x()), ay = std::abs(d.y());
  if (ax < 1e-9 && ay < 1e-9) return scenePos();
  double tx = ax > 1e-9 ? body.width() / 2 / ax : std::numeric_limits<double>::infinity();
  double ty = ay > 1e-9 ? body.height() / 2 / ay : std::numeric_limits<double>::infinity();
  double t = std::min({tx, ty, 1.0});
  return mapToScene(d * t);
}

RouteEnd ElementItem::routeEnd(const std::string& port, QPointF toward) const {
  // The side in the element's own frame, then its normal turned into the scene.
  const QRectF body = symbol_.body.adjusted(-1, -1, 1, 1);
  QPointF local;
  QPointF normal;
  const PortSlot* slot = nullptr;
  for (const auto& p : symbol_.ports)
    if (!port.empty() && p.name == port) slot = &p;
  if (slot != nullptr) {
    // The side the slot is nearest to.
    local = slot->pos;
    const double left = std::abs(local.x() - body.left()),
                 right = std::abs(local.x() - body.right());
    const double top = std::abs(local.y() - body.top()),
                 bottom = std::abs(local.y() - body.bottom());
    const double nearest = std::min({left, right, top, bottom});
    normal = nearest == left    ? QPointF(-1, 0)
             : nearest == right ? QPointF(1, 0)
             : nearest == top   ? QPointF(0, -1)
                                : QPointF(0, 1);
  } else {
    // The middle of the side facing `toward`.
    normal = nearestAxis(mapFromScene(toward) - body.center());
    local = body.center() + QPointF(normal.x() * body.width() / 2, normal.y() * body.height() / 2);
  }
  const QPointF sceneNormal = nearestAxis(mapToScene(normal) - mapToScene(QPointF(0, 0)));
  return {mapToScene(local), sceneNormal};
}

QRectF ElementItem::sceneBody() const {
  return mapRectToScene(symbol_.body);
}

bool ElementItem::slotPosition(const std::string& port, QPointF* scenePos) const {
  if (port.empty()) return false;
  for (const auto& p : symbol_.ports) {
    if (p.name != port) continue;
    *scenePos = mapToScene(p.pos);
    return true;
  }
  return false;
}

std::string ElementItem::portNear(QPointF scenePos, bool power, bool signalIn, bool signalOut,
                                  bool bundle) const {
  // The nearest port among the wanted roles.
  QPointF local = mapFromScene(scenePos);
  std::string best;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (const auto& p : symbol_.ports) {
    bool wanted = (p.role == PortSlot::Role::Power && power) ||
                  (p.role == PortSlot::Role::SignalIn && signalIn) ||
                  (p.role == PortSlot::Role::SignalOut && signalOut) ||
                  (p.role == PortSlot::Role::Bundle && bundle);
    if (!wanted) continue;
    QPointF d = p.pos - local;
    double distance = d.x() * d.x() + d.y() * d.y();
    if (distance < bestDistance) {
      bestDistance = distance;
      best = p.name;
    }
  }
  return best;
}

std::string ElementItem::portAt(QPointF scenePos) const {
  QPointF local = mapFromScene(scenePos);
  for (const auto& p : symbol_.ports) {
    QPointF d = p.pos - local;
    if (d.x() * d.x() + d.y() * d.y() <= 6.0 * 6.0) return p.name;
  }
  return {};
}

QRectF ElementItem::boundingRect() const {
  return bounds_;
}

QPainterPath ElementItem::shape() const {
  QPainterPath path;
  path.addRect(symbol_.body.adjusted(-2, -2, 2, 2));
  return path;
}

void ElementItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*) {
  const bool selected = option->state & QStyle::State_Selected;
  const QColor ink = selected ? kSelectionColor : kInkColor;
  painter->setPen(QPen(ink, selected ? 1.6 : 1.0));
  const QRectF& body = symbol_.body;

  // Outline by shape: none for bond-graph symbols, a box, a rounded box or a tag.
  switch (symbol_.shape) {
    case ElementSymbol::Shape::Text:
      if (selected) {
        painter->setPen(QPen(kSelectionColor, 1.0, Qt::DashLine));
        painter->drawRect(body);
        painter->setPen(QPen(ink));
      }
      break;
    case ElementSymbol::Shape::Block:
      painter->setBrush(kBlockFill);
      painter->drawRect(body);
      break;
    case ElementSymbol::Shape::Instance:
      painter->setBrush(kInstanceFill);
      painter->drawRoundedRect(body, 6, 6);
      break;
    case ElementSymbol::Shape::Port:
      painter->setBrush(Qt::white);
      painter->drawRoundedRect(body, body.height() / 2, body.height() / 2);
      break;
  }
  painter->setBrush(Qt::NoBrush);

  // Ports with a fixed place: a small circle.
  for (const auto& p : symbol_.ports) {
    if (!symbol_.portMarkers) continue;
    painter->setPen(QPen(ink, 1.0));
    // A bundle's port is a dark square (a connection joins it), a bond's a white circle, a
    // signal's a green one.
    if (p.role == PortSlot::Role::Bundle) {
      painter->setBrush(QBrush(ink));
      painter->drawRect(QRectF(p.pos.x() - kPortRadius, p.pos.y() - kPortRadius, 2 * kPortRadius,
                               2 * kPortRadius));
      continue;
    }
    painter->setBrush(p.role == PortSlot::Role::Power ? QBrush(Qt::white) : QBrush(kSignalColor));
    painter->drawEllipse(p.pos, kPortRadius, kPortRadius);
  }
  painter->setBrush(Qt::NoBrush);

  // A problem of the last build or run: a red outline (the tooltip gives the message).
  if (!problems_.isEmpty()) {
    painter->setPen(QPen(kProblemColor, 2.0, Qt::DashLine));
    painter->drawRect(
        symbol_.body.adjusted(-kProblemMargin, -kProblemMargin, kProblemMargin, kProblemMargin));
  }

  // The texts, upright whatever the element's rotation: drawn in the frame turned back. A
  // text too small on screen at this zoom is left out (level of detail); a bond-graph
  // symbol's or a port tag's own text (I:mass, 1, a port's id) is the element's only mark, so
  // a grey bar takes its place.
  const double scale =
      QStyleOptionGraphicsItem::levelOfDetailFromTransform(painter->worldTransform());
  drawnTexts_.clear();
  auto text = [&](const QRectF& rect, int flags, const QString& s, const QFont& font) {
    if (s.isEmpty() || !labelReadable(font, scale)) return;
    painter->setFont(font);
    painter->drawText(rect, flags, s);
    drawnTexts_ << s;
  };
  painter->save();
  painter->setTransform(upright().inverted(), true);
  painter->setPen(QPen(ink));
  const QRectF upBody = uprightBody();

  // Text: the symbol alone, or a title line above a detail line.
  if (symbol_.shape == ElementSymbol::Shape::Text || symbol_.shape == ElementSymbol::Shape::Port) {
    if (labelReadable(symbolFont(), scale))
      text(upBody, Qt::AlignCenter | Qt::TextDontClip, symbol_.title, symbolFont());
    else
      painter->fillRect(
          upBody.adjusted(kSymbolMargin, upBody.height() / 3, -kSymbolMargin, -upBody.height() / 3),
          kGreekedTextColor);
  } else {
    QFontMetricsF big(symbolFont()), small(captionFont());
    bool blockKindSmall = symbol_.shape == ElementSymbol::Shape::Block;
    const QFont& titleFont = blockKindSmall ? captionFont() : symbolFont();
    const QFont& detailFont = blockKindSmall ? symbolFont() : captionFont();
    double titleH = blockKindSmall ? small.height() : big.height();
    QRectF titleRect(upBody.left(), upBody.top() + kSymbolMargin, upBody.width(), titleH);
    QRectF detailRect(upBody.left(), titleRect.bottom(), upBody.width(),
                      upBody.bottom() - titleRect.bottom() - kSymbolMargin);
    if (symbol_.detail.isEmpty()) titleRect = upBody;
    text(titleRect, Qt::AlignCenter | Qt::TextDontClip, symbol_.title, titleFont);
    if (!blockKindSmall) painter->setPen(kCaptionColor);
    text(detailRect, Qt::AlignCenter | Qt::TextDontClip, symbol_.detail, detailFont);
  }

  // The ports' names outside, above their bonds.
  QFontMetricsF m(captionFont());
  for (const auto& p : symbol_.ports) {
    if (!symbol_.portMarkers) continue;
    painter->setPen(kCaptionColor);
    const bool left = upright().map(p.pos).x() < 0;
    text(portNameRect(p, m), Qt::AlignBottom | (left ? Qt::AlignRight : Qt::AlignLeft),
         QString::fromStdString(p.name), captionFont());
  }

  // Caption: under the symbol, or small at its lower right (junction ids).
  painter->setPen(selected ? kSelectionColor : kCaptionColor);
  text(captionRect(), Qt::AlignHCenter | Qt::AlignTop, symbol_.caption, captionFont());
  painter->restore();
}

QRectF ElementItem::captionRect() const {
  QFontMetricsF m(captionFont());
  const QRectF body = uprightBody();
  double w = m.horizontalAdvance(symbol_.caption) + 2;
  if (symbol_.captionAtCorner)
    return QRectF(body.right() - 2, body.bottom() - m.height() / 2, w, m.height());
  return QRectF(body.center().x() - w / 2, body.bottom() + 1, w, m.height() + 1);
}

QRectF ElementItem::portNameRect(const PortSlot& port, const QFontMetricsF& m) const {
  // Outside the box, just above the port's bond.
  const QPointF pos = upright().map(port.pos);
  double w = m.horizontalAdvance(QString::fromStdString(port.name)) + 2;
  double x = pos.x() < 0 ? pos.x() - kPortRadius - w : pos.x() + kPortRadius;
  return QRectF(x, pos.y() - 1 - m.height(), w, m.height());
}

QRectF ElementItem::textRect() const {
  QRectF r = uprightBody();
  if (!symbol_.caption.isEmpty()) r = r.united(captionRect());
  return r;
}

}  // namespace ergon::editor
