#include "window/component_target.h"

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

}  // namespace ergon::editor
