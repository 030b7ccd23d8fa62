#pragma once
// The warning about an `output` block in a model's top component: there it is the signal
// output port of a component that nothing instantiates, so it declares no model output and
// has no effect (a model's outputs are declared in the Outputs dock or by right-click).

#include <QString>
#include <set>
#include <string>

#include "ergon/model/document.h"

namespace ergon::editor {

/// The warning for output block `id` of a top component ("element 'id': ..." so that the
/// messages dock and the canvas mark it).
QString outputBlockWarning(const std::string& id);

/// The ids of the `output` blocks of `top` (its own elements, not its definitions'); none
/// when `top` has other ports (power ports, signal inputs, bundles): it is then a component
/// to instantiate, whose output blocks are its ports.
std::set<std::string> topLevelOutputBlocks(const model::Component& top);

}  // namespace ergon::editor
