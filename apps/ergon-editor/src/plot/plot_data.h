#pragma once
// The numbers behind a plot: a series' (x, y) points from a run's result table, and the
// points a QCustomPlot plottable (graph or curve) holds.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ergon/model/document.h"
#include "ergon/sim/simulation.h"

class QCPAbstractPlottable;

namespace ergon::editor {

using PlotPoints = std::vector<std::pair<double, double>>;

/// Index of column `name` in `table`, or -1.
int columnIndex(const sim::ResultTable& table, const std::string& name);

/// The (x, y) rows of `series` in `table`, in row order; nullopt when a column is missing
/// (its name then goes to `missing`).
std::optional<PlotPoints> seriesPoints(const sim::ResultTable& table,
                                       const model::PlotSeries& series, std::string* missing);

/// The points of a QCPGraph (by key) or QCPCurve (in curve order); empty for other kinds.
PlotPoints plottablePoints(const QCPAbstractPlottable* plottable);

}  // namespace ergon::editor
