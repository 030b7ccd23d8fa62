#include "window/default_plot.h"

#include <algorithm>

namespace ergon::editor {

model::PlotSpec outputsPlot(const std::vector<std::string>& columns,
                            const std::vector<std::string>& outputs) {
  model::PlotSpec plot;
  plot.name = "outputs";
  plot.title = "Outputs";
  plot.xLabel = "t [s]";
  // The declared outputs among the columns.
  for (const auto& c : columns)
    if (c != "t" && std::find(outputs.begin(), outputs.end(), c) != outputs.end())
      plot.series.push_back({c, "t", {}});
  if (!plot.series.empty()) return plot;
  // None: the first columns, so that the plot stays readable.
  std::size_t count = 0;
  for (const auto& c : columns)
    if (c != "t") ++count;
  for (const auto& c : columns)
    if (c != "t" && plot.series.size() < kAutomaticSeries) plot.series.push_back({c, "t", {}});
  if (count > plot.series.size())
    plot.title = "Outputs: the first " + std::to_string(plot.series.size()) + " of " +
                 std::to_string(count) + " columns (the others from the Variables dock)";
  return plot;
}

}  // namespace ergon::editor
