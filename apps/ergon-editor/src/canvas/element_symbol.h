#pragma once
// What an element looks like on the canvas: its bond-graph symbol or block, its outline and
// its ports, computed from the document's element. A view cache only: the canvas re-makes
// it whenever the element changes.

#include <QPointF>
#include <QRectF>
#include <QString>
#include <string>
#include <vector>

#include "ergon/model/document.h"

namespace ergon::editor {

/// One port of an element as drawn, in the element's own coordinates (before rotation).
struct PortSlot {
  enum class Role { Power, SignalIn, SignalOut, Bundle };  ///< Bundle: joined by a connection
  std::string name;
  Role role = Role::Power;
  QPointF pos;
};

struct ElementSymbol {
  enum class Shape {
    Text,      ///< a bond-graph element: "Se:force", "C:spring", "TF:tf", "0", "1", ...
    Block,     ///< a signal block: box with its kind and expression (ipc: its ports)
    Instance,  ///< a component instance: rounded box with id and ref, ports on its sides
    Port,      ///< an external port of the component (inside view)
  };
  Shape shape = Shape::Text;
  QString title;                 ///< symbol text, block kind, instance or port id
  QString detail;                ///< block expression ("" when none)
  QString caption;               ///< id, label or ref written under the symbol (or beside it)
  bool captionAtCorner = false;  ///< written small at the lower right (junction ids)
  QRectF body;                   ///< outline, centred on the element's position
  std::vector<PortSlot> ports;   ///< ports drawn at fixed places (two-ports, instances, ipc)
  bool portMarkers = false;      ///< the ports are drawn, with their names (instances, ipc)
};

/// The symbol of `element`. For an instance, `instancePorts` are the ports of the referenced
/// component (names and roles; positions are laid out here), empty when it cannot be resolved.
ElementSymbol makeElementSymbol(const model::Element& element,
                                const std::vector<PortSlot>& instancePorts);

/// A property value as short display text (strings as written, numbers in JSON form).
QString valueText(const model::Value& value);

}  // namespace ergon::editor
