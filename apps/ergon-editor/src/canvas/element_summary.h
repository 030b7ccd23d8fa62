#pragma once
// What an element kind is and the equations it contributes, in one line each, for tooltips
// (the canvas's elements, the library dock's entries); docs/file-format.md has the full
// table with the sign conventions.

#include <QString>

#include "ergon/model/document.h"

namespace ergon::editor {

/// "inertia: p' = e; f = p/I (linear) or f = f(p)" for I, and so on for every kind ("" for
/// none). Flows f are into the element's port (its bond's half-arrow points at it).
QString kindSummary(model::ElementKind kind);

/// The properties that set `element`'s law, one "name = value" per line as the file holds
/// them ("I = m"; an expression's text; "" when it has none).
QString lawProperties(const model::Element& element);

}  // namespace ergon::editor
