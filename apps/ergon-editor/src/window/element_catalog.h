#pragma once
// What a document says of the elements and parameters of its build, by hierarchical name
// ("cell1.spring", "cell1.k"): each element's kind and each parameter's unit, through the
// instances that resolve (the variables dock shows them beside the build's variables).

#include <map>
#include <string>

#include "ergon/model/document.h"

namespace ergon::editor {

struct ElementCatalog {
  /// Every element by hierarchical name ("cell1.spring") -> its kind.
  std::map<std::string, model::ElementKind> kinds;
  /// Every parameter that gives a unit, by hierarchical name ("k", "cell1.k") -> the unit as
  /// written ("N/m"); a parameter without one is not listed.
  std::map<std::string, std::string> parameterUnits;
};

/// The catalog of `top` (loaded from `file`, "" for an unsaved document): its elements and
/// parameters, and those of each instance whose component resolves (an instance that does not
/// resolve is listed with its kind, its inside is not).
ElementCatalog catalogOf(const model::Component& top, const std::string& file);

/// "link1.inertia (I)": a hierarchical element name with the kind of `catalog` ("" kind
/// unknown: the name alone).
std::string elementText(const ElementCatalog& catalog, const std::string& path);

}  // namespace ergon::editor
