#include "window/component_target.h"

#include "canvas/instance_ports.h"
#include "ergon/base/error.h"

namespace ergon::editor {

const model::Component* componentAtPath(const model::Component& top,
                                        const edit::ComponentPath& path) {
  // Descend through the nested definitions.
  const model::Component* c = &top;
  for (const auto& name : path) {
    auto it = c->definitions.find(name);
    if (it == c->definitions.end() || !it->second) return nullptr;
    c = it->second.get();
  }
  return c;
}

std::optional<ComponentTarget> resolveComponentTarget(
    const model::Component& top, const edit::ComponentPath& from, const std::string& ref,
    const std::string& file, model::ComponentLibrary& library, std::string* error) {
  // "#Name": the innermost enclosing component that defines Name.
  if (!ref.empty() && ref[0] == '#') {
    const std::string name = ref.substr(1);
    for (size_t depth = from.size() + 1; depth-- > 0;) {
      edit::ComponentPath path(from.begin(), from.begin() + static_cast<long>(depth));
      const model::Component* c = componentAtPath(top, path);
      if (c && c->definitions.count(name)) {
        path.push_back(name);
        return ComponentTarget{true, path, {}};
      }
    }
    if (error) *error = "no definition '" + name + "' for reference '" + ref + "'";
    return std::nullopt;
  }

  // A library or relative reference: the file it resolves to.
  try {
    const model::Component* referring = componentAtPath(top, from);
    auto resolved = library.resolve(ref, referring ? *referring : top, file);
    return ComponentTarget{false, {}, resolved.file};
  } catch (const Error& e) {
    if (error) *error = e.what();
    return std::nullopt;
  }
}

std::shared_ptr<const model::Component> instanceComponent(
    const model::Component& top, const edit::ComponentPath& from, const model::Element& element,
    const std::string& file, std::string* error, std::string* componentFile) {
  auto ref = element.properties.find("ref");
  if (element.kind != model::ElementKind::Component || ref == element.properties.end() ||
      !ref->second.is_string()) {
    if (error) *error = "element '" + element.id + "' is not a component instance";
    return nullptr;
  }
  const std::string text = ref->second.get<std::string>();
  model::ComponentLibrary library(canvasLibraryDirs(file));
  auto target = resolveComponentTarget(top, from, text, file, library, error);
  if (!target) return nullptr;
  if (componentFile) *componentFile = target->local ? file : target->file;
  if (target->local) {
    const model::Component* c = componentAtPath(top, target->path);
    return std::shared_ptr<const model::Component>(std::shared_ptr<const model::Component>(), c);
  }
  try {
    const model::Component* referring = componentAtPath(top, from);
    return library.resolve(text, referring ? *referring : top, file).component;
  } catch (const Error& e) {
    if (error) *error = e.what();
    return nullptr;
  }
}

std::optional<model::Component> instanceInside(const model::Component& top,
                                               const edit::ComponentPath& from,
                                               const std::string& id, const std::string& file,
                                               std::string* error, std::string* componentFile) {
  // The instance and its component; then the overrides as the parameters' values.
  const model::Component* here = componentAtPath(top, from);
  const model::Element* instance = here ? here->findElement(id) : nullptr;
  if (instance == nullptr) {
    if (error) *error = "no element '" + id + "'";
    return std::nullopt;
  }
  auto component = instanceComponent(top, from, *instance, file, error, componentFile);
  if (!component) return std::nullopt;
  model::Component inside = *component;
  for (model::Parameter& p : inside.parameters) {
    auto set = instance->overrides.find(p.name);
    if (set != instance->overrides.end()) p.value = set->second;
  }
  addReachableDefinitions(inside, top, from);
  return inside;
}

void addReachableDefinitions(model::Component& component, const model::Component& top,
                             const edit::ComponentPath& path) {
  // From the component at `path` out to the top; emplace keeps a nearer one.
  for (size_t depth = path.size() + 1; depth-- > 0;) {
    const edit::ComponentPath prefix(path.begin(), path.begin() + static_cast<long>(depth));
    if (const model::Component* c = componentAtPath(top, prefix))
      for (const auto& [name, definition] : c->definitions)
        component.definitions.emplace(name, definition);
  }
}

}  // namespace ergon::editor
