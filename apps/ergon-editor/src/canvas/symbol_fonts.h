#pragma once
// The fonts of the diagram, made once (measuring and drawing use the same ones).

#include <QFont>

namespace ergon::editor {

/// Bond-graph symbols and instance ids.
const QFont& symbolFont();
/// Captions, block kinds, refs.
const QFont& captionFont();

}  // namespace ergon::editor
