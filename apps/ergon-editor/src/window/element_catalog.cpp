#include "window/element_catalog.h"

#include <memory>

#include "window/component_target.h"

namespace ergon::editor {

namespace {

// Adds the elements and parameters of `component` (loaded from `file`) under `prefix`
// ("" for the top, else "cell1."), then those inside its instances; `depth` stops a
// component that instantiates itself (the build refuses it; the catalog just ends).
void addComponent(const model::Component& component, const std::string& file,
                  const std::string& prefix, int depth, ElementCatalog& catalog) {
  constexpr int kMaxDepth = 32;
  for (const model::Parameter& p : component.parameters)
    if (!p.unit.empty()) catalog.parameterUnits[prefix + p.name] = p.unit;
  for (const model::Element& e : component.elements) {
    catalog.kinds[prefix + e.id] = e.kind;
    if (e.kind != model::ElementKind::Component || depth >= kMaxDepth) continue;
    std::string componentFile;
    const std::shared_ptr<const model::Component> inside =
        instanceComponent(component, {}, e, file, nullptr, &componentFile);
    if (!inside) continue;
    // The inside sees the definitions of the component it is in (a "#Name" of the file).
    model::Component reaching = *inside;
    addReachableDefinitions(reaching, component, {});
    addComponent(reaching, componentFile, prefix + e.id + ".", depth + 1, catalog);
  }
}

}  // namespace

ElementCatalog catalogOf(const model::Component& top, const std::string& file) {
  ElementCatalog catalog;
  addComponent(top, file, "", 0, catalog);
  return catalog;
}

std::string elementText(const ElementCatalog& catalog, const std::string& path) {
  const auto found = catalog.kinds.find(path);
  if (found == catalog.kinds.end()) return path;
  return path + " (" + model::kindName(found->second) + ")";
}

}  // namespace ergon::editor
