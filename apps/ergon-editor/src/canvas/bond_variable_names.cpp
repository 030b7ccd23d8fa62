#include "canvas/bond_variable_names.h"

#include <algorithm>

namespace ergon::editor {

using model::ElementKind;

std::pair<QString, QString> localBondVariables(const model::Component& component, int index) {
  if (index < 0 || static_cast<size_t>(index) >= component.bonds.size()) return {};
  const model::Bond& bond = component.bonds[static_cast<size_t>(index)];

  // Rank the ends as the flattening does: element 0, port 1 (an instance's or our own), junction 2.
  auto rank = [&](const model::Endpoint& end) {
    const model::Element* e = component.findElement(end.element);
    if (e == nullptr) return 3;
    if (model::isJunction(e->kind)) return 2;
    if (e->kind == ElementKind::PowerPort || e->kind == ElementKind::Component) return 1;
    return 0;
  };
  int rf = rank(bond.from), rt = rank(bond.to);
  const model::Endpoint& end = rf <= rt ? bond.from : bond.to;
  const model::Element* e = component.findElement(end.element);
  QString base = QString::fromStdString(end.element);
  QString suffix;
  if (e && e->kind == ElementKind::Component) base = QString::fromStdString(end.text());
  if (e && model::powerPortNames(e->kind).size() == 2)
    suffix = end.port == model::powerPortNames(e->kind)[1] ? "2" : "1";

  // Two junctions: "from-to".
  if (std::min(rf, rt) >= 2)
    base = QString::fromStdString(bond.from.element + "-" + bond.to.element);
  return {base + ".e" + suffix, base + ".f" + suffix};
}

}  // namespace ergon::editor
