// Copying a selection to clipboard text (pasting is PasteCommand).

#include <set>

#include "ergon/edit/commands.h"
#include "ergon/model/bgm_file.h"
#include "expression_names.h"
#include "local_definitions.h"

namespace ergon::edit {

std::string copyToText(const model::Component& component, const Selection& selection) {
  // The selected elements, in the component's order.
  std::set<std::string> ids(selection.elements.begin(), selection.elements.end());
  model::Component fragment;
  for (const auto& element : component.elements)
    if (ids.count(element.id)) fragment.elements.push_back(element);

  // The bonds, links and connections between bundles between two of them.
  for (const auto& bond : component.bonds)
    if (ids.count(bond.from.element) && ids.count(bond.to.element)) fragment.bonds.push_back(bond);
  for (const auto& link : component.signals)
    if (ids.count(link.from.element) && ids.count(link.to.element))
      fragment.signals.push_back(link);
  for (const auto& connection : component.connections)
    if (ids.count(connection.from.element) && ids.count(connection.to.element))
      fragment.connections.push_back(connection);

  // The parameters they use, and the local definitions their instances refer to ("#Name").
  fragment.parameters = parametersUsedBy(component, fragment.elements);
  fragment.definitions = localDefinitionsUsedBy(component, fragment.elements);
  return model::serializeComponent(fragment);
}

}  // namespace ergon::edit
