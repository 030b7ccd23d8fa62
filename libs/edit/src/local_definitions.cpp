#include "local_definitions.h"

namespace ergon::edit {

std::map<std::string, std::shared_ptr<model::Component>> localDefinitionsUsedBy(
    const model::Component& component, const std::vector<model::Element>& elements) {
  std::map<std::string, std::shared_ptr<model::Component>> used;
  for (const auto& element : elements) {
    // Instances whose reference is "#Name", a definition of this component.
    auto ref = element.properties.find("ref");
    if (element.kind != model::ElementKind::Component || ref == element.properties.end() ||
        !ref->second.is_string())
      continue;
    const std::string text = ref->second.get<std::string>();
    if (text.size() < 2 || text[0] != '#') continue;
    auto definition = component.definitions.find(text.substr(1));
    if (definition != component.definitions.end()) used[definition->first] = definition->second;
  }
  return used;
}

std::vector<std::string> instancesOf(const model::Component& component, const std::string& name) {
  std::vector<std::string> ids;
  for (const auto& element : component.elements) {
    auto ref = element.properties.find("ref");
    if (element.kind == model::ElementKind::Component && ref != element.properties.end() &&
        ref->second == "#" + name)
      ids.push_back(element.id);
  }
  return ids;
}

std::vector<std::string> instanceNames(const model::Component& top, const ComponentPath& path) {
  // Down the path: each level's instances of the next definition extend the names.
  std::vector<std::string> names;
  if (path.empty()) return names;
  names.push_back("");
  const model::Component* current = &top;
  for (const auto& definition : path) {
    std::vector<std::string> longer;
    for (const auto& prefix : names)
      for (const auto& id : instancesOf(*current, definition))
        longer.push_back(prefix.empty() ? id : prefix + "." + id);
    names = std::move(longer);
    auto next = current->definitions.find(definition);
    if (next == current->definitions.end() || !next->second) return {};
    current = next->second.get();
  }
  return names;
}

}  // namespace ergon::edit
