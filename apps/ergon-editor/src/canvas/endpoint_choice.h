#pragma once
// Which port a bond, signal link or connection drawn with the mouse attaches to: a bundle for a
// connection (a drag that starts on a bundle port); the free port nearest
// the mouse for two-ports and instances, the element itself for one-ports and junctions,
// a sensed variable for a signal taken from a power element, the first unconnected input
// for a signal ending at a block or a controlled element, the port of an ipc block (a
// return or an input) nearest the mouse.

#include <QPointF>
#include <QString>

#include "ergon/model/document.h"

namespace ergon::editor {

class ElementItem;

/// The end of a new connection between bundles at `item`: the component's own bundle, or an
/// instance's bundle port, the one under the mouse when `pressed` (a drag starts there) or
/// the nearest one (it ends there); false when there is none.
bool chooseBundleEnd(const ElementItem& item, QPointF scenePos, bool pressed, model::Endpoint* end);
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
