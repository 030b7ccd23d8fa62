#include "window/plot_columns.h"

#include <algorithm>
#include <set>

namespace ergon::editor {

std::vector<std::string> variableColumns(const model::Component& document,
                                         const std::vector<model::PlotSpec>& plots) {
  std::set<std::string> known{"t"};
  for (const auto& o : document.outputs)
    known.insert(o.name);
  std::vector<std::string> needed;
  auto need = [&](const std::string& column) {
    if (!column.empty() && known.count(column) == 0 &&
        std::find(needed.begin(), needed.end(), column) == needed.end())
      needed.push_back(column);
  };
  for (const auto& plot : plots)
    for (const auto& series : plot.series) {
      need(series.x);
      need(series.y);
    }
  return needed;
}

}  // namespace ergon::editor
