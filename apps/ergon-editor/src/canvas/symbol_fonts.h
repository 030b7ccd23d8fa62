#pragma once
// The fonts of the diagram, made once (measuring and drawing use the same ones).

#include <QFont>

namespace ergon::editor {

/// Bond-graph symbols and instance ids.
const QFont& symbolFont();
/// Captions, block kinds, refs.
const QFont& captionFont();

/// The pixel size [screen pixels] of `font` drawn at `scale` screen pixels per scene unit.
double screenPixelSize(const QFont& font, double scale);
/// Whether a label in `font` is drawn at `scale`: its screen pixel size is at least
/// kMinLabelPixels (level of detail).
bool labelReadable(const QFont& font, double scale);

}  // namespace ergon::editor
