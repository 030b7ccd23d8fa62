#pragma once
// Names of a bond's effort and flow as the flattening names them, worked out from the
// component alone: for a definition tab (no single flat instance) or while the graph is
// incomplete. The bond is named after its most telling end: an element, then a port, then
// a junction pair ("j1-j2").

#include <QString>
#include <utility>

#include "ergon/model/document.h"

namespace ergon::editor {

/// {effort, flow} of `component.bonds[index]`, e.g. {"mass.e", "mass.f"}, {"tf.e2", "tf.f2"}.
std::pair<QString, QString> localBondVariables(const model::Component& component, int index);

}  // namespace ergon::editor
