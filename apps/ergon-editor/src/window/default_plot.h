#pragma once
// The plot shown for a model that declares none: every result column against t.

#include <string>
#include <vector>

// Ergon headers with Qt's `signals` macro set aside (Component has a member of that name).
#pragma push_macro("signals")
#undef signals
#include "ergon/model/document.h"
#pragma pop_macro("signals")

namespace ergon::editor {

/// A plot named "outputs" of `columns` (a result table's, "t" first) against t.
model::PlotSpec outputsPlot(const std::vector<std::string>& columns);

}  // namespace ergon::editor
