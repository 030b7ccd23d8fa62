#pragma once
// The plot shown for a model that has none: its declared outputs against t, or, when a run's
// columns hold none of them, the first of its columns.

#include <cstddef>
#include <string>
#include <vector>

#include "ergon/model/document.h"

namespace ergon::editor {

/// At most this many series in the automatic plot of a run without declared outputs (a run
/// that records every variable has hundreds of columns: the rest are in the Variables dock).
constexpr std::size_t kAutomaticSeries = 8;

/// A plot named "outputs" against t of the columns of `columns` (a result table's, "t"
/// first) that are among `outputs` (the model's declared outputs' names), in column order;
/// when none is, of the first kAutomaticSeries columns, its title saying how many there are.
model::PlotSpec outputsPlot(const std::vector<std::string>& columns,
                            const std::vector<std::string>& outputs);

}  // namespace ergon::editor
