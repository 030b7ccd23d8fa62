#pragma once
// Names inside expressions: rewriting the references to an element, collecting the names an
// expression uses. Token-aware: "m.p" refers to element m, "mm.p" and "a.m.p" do not.

#include <functional>
#include <set>
#include <string>
#include <vector>

#include "ergon/model/document.h"

namespace ergon::edit {

/// `expression` with every reference to `name` replaced by `replacement`: a dotted name
/// starting with it ("name.p" -> "replacement.p"), and the bare name (a block's output, a
/// local input) unless `keepBare(name)` says it means something else there (a parameter).
/// Function calls ("name(") and later parts of dotted names are left alone. `name` may be
/// dotted itself ("cell.spring": "cell.spring.q" -> "cell.wall.spring.q").
std::string renameReferences(const std::string& expression, const std::string& name,
                             const std::string& replacement,
                             const std::function<bool(const std::string&)>& keepBare = {});

/// The same over a property value: each expression string of a number, string or array.
model::Value renameValueReferences(const model::Value& value, const std::string& name,
                                   const std::string& replacement,
                                   const std::function<bool(const std::string&)>& keepBare = {});

/// Adds to `names` the first part of every name `value`'s expressions use (not function
/// names): "k" from "1/k", "spring" from "spring.q^2".
void collectNames(const model::Value& value, std::set<std::string>& names);

/// The parameters of `component` that `elements` use (in their properties and instance
/// overrides), with the parameters those use in turn, in the component's order.
std::vector<model::Parameter> parametersUsedBy(const model::Component& component,
                                               const std::vector<model::Element>& elements);

}  // namespace ergon::edit
