#pragma once
// What a bundle holds and what a connection between two bundles joins, as text for tooltips:
// a bundle's members with their kinds and directions; one line per member a connection joins
// ("v: a 3-bond, joint1.b \u2192 link1.a"), or why it joins nothing (the build's message).

#include <QString>

#include "ergon/edit/commands.h"
#include "ergon/model/document.h"

namespace ergon::editor {

/// A bundle's type and members with their kinds and directions, seen from its component:
/// "frame bundle: v (a 3-bond, out), w (a 3-bond, out), x (a 3-vector signal, in), ..." (its
/// message when the members are malformed).
QString bundleMembersText(const model::Element& bundle);

/// The members `connection` of `component` (inside the document `top`) joins.
QString connectionMembersText(const model::Component& component, const model::Component& top,
                              const model::Connection& connection,
                              const edit::InstanceResolver& resolve);

}  // namespace ergon::editor
