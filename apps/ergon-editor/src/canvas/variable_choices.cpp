#include "canvas/variable_choices.h"

#include "canvas/bond_item.h"
#include "canvas/diagram_scene.h"
#include "canvas/element_item.h"

namespace ergon::editor {

namespace {

// Effort and flow of bond `index`, `where` telling which bond when an element has several.
void addBond(const DiagramScene& scene, int index, const QString& where,
             std::vector<VariableChoice>& out) {
  const auto [effort, flow] = scene.bondVariableNames(index);
  if (effort.isEmpty()) return;
  const QString suffix = where.isEmpty() ? QString() : " " + where;
  out.push_back({"effort" + suffix, effort});
  out.push_back({"flow" + suffix, flow});
}

// The state of a storage element: q of a C, p of an I (q[1].. for a vector one).
void addState(const model::Element& element, std::vector<VariableChoice>& out) {
  const char* state = element.kind == model::ElementKind::C   ? "q"
                      : element.kind == model::ElementKind::I ? "p"
                                                              : nullptr;
  if (state == nullptr) return;
  const QString base = QString::fromStdString(element.id) + "." + state;
  if (element.dim <= 1) {
    out.push_back({"state", base});
    return;
  }
  for (int k = 1; k <= element.dim; ++k)
    out.push_back({QStringLiteral("state %1").arg(k), base + QStringLiteral("[%1]").arg(k)});
}

// The element with a slot port (a two-port's, an instance's, an ipc block's) at `scenePos`,
// and that port: the bond on a port ends on it and is drawn over it, but a click on the port
// means the port. Null when there is none.
ElementItem* portOwnerAt(const DiagramScene& scene, QPointF scenePos, std::string* port) {
  const QRectF near(scenePos - QPointF(6.0, 6.0), QSizeF(12.0, 12.0));
  for (QGraphicsItem* item : scene.items(near, Qt::IntersectsItemBoundingRect)) {
    if (item->type() != ElementItem::Type) continue;
    auto* element = static_cast<ElementItem*>(item);
    *port = element->portAt(scenePos);
    if (!port->empty()) return element;
  }
  return nullptr;
}

}  // namespace

std::vector<VariableChoice> variablesAt(const DiagramScene& scene, QPointF scenePos) {
  std::vector<VariableChoice> out;
  const model::Component* c = scene.component();
  std::string slotPort;
  ElementItem* portOwner = portOwnerAt(scene, scenePos, &slotPort);
  QGraphicsItem* item = portOwner ? portOwner : scene.pickAt(scenePos);
  if (c == nullptr || item == nullptr || !scene.path().empty()) return out;

  // A bond: its two variables.
  if (item->type() == BondItem::Type) {
    addBond(scene, static_cast<BondItem*>(item)->index(), {}, out);
    return out;
  }
  if (item->type() != ElementItem::Type) return out;

  // An element: the port under the mouse, else every bond; then its state.
  auto* elementItem = static_cast<ElementItem*>(item);
  const model::Element* element = c->findElement(elementItem->id());
  if (element == nullptr) return out;
  const std::string port = portOwner ? slotPort : elementItem->portAt(scenePos);
  if (!port.empty()) {
    const int index = scene.bondAtPort(element->id, port);
    if (index >= 0) addBond(scene, index, QString::fromStdString("at " + port), out);
  } else {
    const std::vector<int> bonds = scene.bondsOf(element->id);
    for (int index : bonds) {
      const model::Bond& b = c->bonds[static_cast<size_t>(index)];
      const model::Endpoint& other = b.from.element == element->id ? b.to : b.from;
      addBond(scene, index,
              bonds.size() > 1 ? QString::fromStdString("to " + other.text()) : QString(), out);
    }
  }
  addState(*element, out);
  return out;
}

}  // namespace ergon::editor
