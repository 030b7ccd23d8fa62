#include "window/default_plot.h"

namespace ergon::editor {

model::PlotSpec outputsPlot(const std::vector<std::string>& columns) {
  model::PlotSpec plot;
  plot.name = "outputs";
  plot.title = "Outputs";
  plot.xLabel = "t [s]";
  for (const auto& c : columns)
    if (c != "t") plot.series.push_back({c, "t", {}});
  return plot;
}

}  // namespace ergon::editor
