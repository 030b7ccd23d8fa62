#pragma once
// Problems shown on the canvas: the elements the messages of a build or run name, marked in
// the tab of the component they sit in (outlined, the message in their tooltip).

#include <QStringList>
#include <map>
#include <string>

#include "ergon/edit/session.h"

namespace ergon::editor {

/// The elements of the component at `view` of document `top` (loaded from `file`) that the
/// messages `texts` name, each with the messages naming it. A message names what its first
/// target (messageTargets) that leads to an element from the top down names, as clicking the
/// message selects; its path goes down through instances of the document's definitions. At
/// `view`'s level the element on the path is marked: the instance holding the problem when
/// the path goes on inside it.
std::map<std::string, QStringList> problemMarks(const model::Component& top,
                                                const std::string& file,
                                                const edit::ComponentPath& view,
                                                const QStringList& texts);

}  // namespace ergon::editor
