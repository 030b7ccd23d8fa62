#include "canvas/connection_item.h"

#include <QPainter>
#include <QStyleOptionGraphicsItem>

#include "canvas/bend_handles.h"
#include "canvas/canvas_style.h"

namespace ergon::editor {

namespace {
constexpr double kCableWidth = 4.0;  ///< [scene units] the dark band
constexpr double kCoreWidth = 1.4;   ///< the light core inside it
}  // namespace

// Under the elements, like bonds and links.
ConnectionItem::ConnectionItem(int index) : LineItem(index, kCableWidth, 0.4) {}

void ConnectionItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*) {
  const bool selected = option->state & QStyle::State_Selected;
  painter->setBrush(Qt::NoBrush);
  painter->setPen(QPen(selected ? kSelectionColor : kInkColor, kCableWidth, Qt::SolidLine,
                       Qt::RoundCap, Qt::RoundJoin));
  painter->drawPath(path());
  painter->setPen(QPen(Qt::white, kCoreWidth));
  painter->drawPath(path());
  if (selected) paintBendHandles(*painter, line());
}

}  // namespace ergon::editor
