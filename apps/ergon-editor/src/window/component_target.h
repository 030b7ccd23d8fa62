#pragma once
// Where a component instance's reference leads: a definition of the same document (a tab
// on the same session) or another file (a document of its own).

#include <memory>
#include <optional>
#include <string>

#include "ergon/edit/session.h"
#include "ergon/model/component_library.h"

namespace ergon::editor {

struct ComponentTarget {
  bool local = false;        ///< "#Name": a definition of the same document
  edit::ComponentPath path;  ///< local: the definition's path
  std::string file;          ///< otherwise: the file holding the component
};

/// Resolves `ref` as written in the component at `from` of `top` (loaded from `file`):
/// "#Name" is looked up in the definitions of `from` and then of each enclosing component;
/// other references through `library`. Returns nullopt with the reason in `error`.
std::optional<ComponentTarget> resolveComponentTarget(
    const model::Component& top, const edit::ComponentPath& from, const std::string& ref,
    const std::string& file, model::ComponentLibrary& library, std::string* error = nullptr);

/// The component instance `element` (in the component at `from` of `top`, loaded from
/// `file`) refers to: a definition of the document (not owned: it lives in `top`) or the
/// component of another file; `componentFile` gets the file it lives in. Null, with the
/// reason in `error`, when it does not resolve.
std::shared_ptr<const model::Component> instanceComponent(
    const model::Component& top, const edit::ComponentPath& from, const model::Element& element,
    const std::string& file, std::string* error = nullptr, std::string* componentFile = nullptr);

/// The component at `path` of `top`, or null when the path names no definition.
const model::Component* componentAtPath(const model::Component& top,
                                        const edit::ComponentPath& path);

}  // namespace ergon::editor
