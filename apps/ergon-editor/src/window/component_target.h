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

/// The inside of instance `id` of the component at `from` of `top` (loaded from `file`) as
/// THIS instance has it: its component with the instance's overrides as the parameters'
/// values, and the definitions its "#Name" references may reach. Nullopt, with the reason
/// in `error`, when there is no such element or it does not resolve; `componentFile` gets
/// the file its references resolve from.
std::optional<model::Component> instanceInside(const model::Component& top,
                                               const edit::ComponentPath& from,
                                               const std::string& id, const std::string& file,
                                               std::string* error = nullptr,
                                               std::string* componentFile = nullptr);

/// Gives `component` (seen from the component at `path` of `top`) the definitions its
/// "#Name" references may reach: those of the component at `path` and of each enclosing one
/// (the nearest first; a name `component` defines itself stays its own).
void addReachableDefinitions(model::Component& component, const model::Component& top,
                             const edit::ComponentPath& path);

}  // namespace ergon::editor
