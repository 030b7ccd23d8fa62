#include "window/plot_columns.h"

#include <algorithm>
#include <set>

namespace ergon::editor {

namespace {

// The name a column is an entry of ("xC" for "xC[2]", a vector output's column), or "".
std::string wholeOf(const std::string& column) {
  const size_t open = column.rfind('[');
  if (open == std::string::npos || open == 0 || column.back() != ']') return {};
  return column.substr(0, open);
}

}  // namespace

std::vector<std::string> variableColumns(const model::Component& document,
                                         const std::vector<model::PlotSpec>& plots) {
  std::set<std::string> known{"t"};
  for (const auto& o : document.outputs)
    known.insert(o.name);
  std::vector<std::string> needed;
  // Outputs and their entries (a vector output xC is the columns xC[1], xC[2], ...) are
  // columns of every run.
  auto need = [&](const std::string& column) {
    if (!column.empty() && known.count(column) == 0 && known.count(wholeOf(column)) == 0 &&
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

std::map<std::string, std::string> columnUnits(const model::Component& document) {
  std::map<std::string, std::string> units;
  for (const model::Output& output : document.outputs) {
    if (output.unit.empty()) continue;
    units[output.name] = output.unit;
    // An output that is a variable's name: that column has the unit too.
    const std::string& e = output.expr;
    const bool plainName = !e.empty() && e.find_first_not_of(
                                             "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                             "0123456789_.[]") == std::string::npos;
    if (plainName) units.emplace(e, output.unit);
  }
  return units;
}

std::vector<std::string> outputNames(const model::Component& document) {
  std::vector<std::string> names;
  for (const model::Output& output : document.outputs)
    names.push_back(output.name);
  return names;
}

}  // namespace ergon::editor
