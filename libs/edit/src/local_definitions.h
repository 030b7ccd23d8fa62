#pragma once
// Local definitions ("ref": "#Name") and their instances: the definitions that travel with
// instances copied or moved into a new component, the instances that a change inside a
// definition concerns.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ergon/edit/session.h"
#include "ergon/model/document.h"

namespace ergon::edit {

/// The definitions of `component` that the instances among `elements` refer to by "#Name".
std::map<std::string, std::shared_ptr<model::Component>> localDefinitionsUsedBy(
    const model::Component& component, const std::vector<model::Element>& elements);

/// The ids of the instances of the local definition `name` in `component` ("ref": "#name").
std::vector<std::string> instancesOf(const model::Component& component, const std::string& name);

/// The dotted names, as the top component's outputs write them, of the instances of the
/// definition at `path` ({"a.b"} for path {"A", "B"} with instance a of #A holding instance b
/// of #B); empty for the top component itself.
std::vector<std::string> instanceNames(const model::Component& top, const ComponentPath& path);

}  // namespace ergon::edit
