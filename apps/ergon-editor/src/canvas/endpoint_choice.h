#pragma once
// Which port a bond or signal link drawn with the mouse attaches to: the free port nearest
// the mouse for two-ports and instances, the element itself for one-ports and junctions,
// a sensed variable for a signal taken from a power element, the first unconnected input
// for a signal ending at a block or a controlled element, the port of an ipc block (a
// return or an input) nearest the mouse.

#include <QPointF>
#include <QString>

#include "ergon/model/document.h"

namespace ergon::editor {

class ElementItem;

/// The end of a new bond at `item`, pressed or released at `scenePos`; false (with the reason
/// in `why`) when no bond can attach there.
bool chooseBondEnd(const model::Component& component, const ElementItem& item, QPointF scenePos,
                   model::Endpoint* end, QString* why);
/// The source of a new signal link at `item`.
bool chooseSignalSource(const model::Component& component, const ElementItem& item,
                        QPointF scenePos, model::Endpoint* end, QString* why);
/// The destination of a new signal link at `item`.
bool chooseSignalTarget(const model::Component& component, const ElementItem& item,
                        QPointF scenePos, model::Endpoint* end, QString* why);

}  // namespace ergon::editor
