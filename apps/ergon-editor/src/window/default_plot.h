#pragma once
// The plot shown for a model that declares none: every result column against t.

#include <string>
#include <vector>

#include "ergon/model/document.h"

namespace ergon::editor {

/// A plot named "outputs" of `columns` (a result table's, "t" first) against t.
model::PlotSpec outputsPlot(const std::vector<std::string>& columns);

}  // namespace ergon::editor
