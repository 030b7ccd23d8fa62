#pragma once
// How the curves of a plot look: one colour per series of the spec, and for each overlaid
// run a line style (solid, dashed, dotted, dash-dotted), lighter once the styles repeat.

#include <QColor>
#include <QPen>

namespace ergon::editor {

/// Colour of series `series` (0, 1, ...) of a plot spec; distinct for the first ten.
QColor seriesColor(int series);

/// Pen of series `series` in overlaid run `run` (0: the first run added).
QPen seriesPen(int series, int run);

}  // namespace ergon::editor
