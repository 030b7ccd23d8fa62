#include "window/run_values.h"

#include <algorithm>
#include <cmath>

#include "ergon/expr/table.h"

namespace ergon::editor {

std::optional<double> columnValue(const sim::ResultTable& table, const std::string& column,
                                  std::optional<double> t) {
  // The column's samples (each time once: the last sample at an event's time), read at `t`
  // or at the end.
  const auto found = std::find(table.columns.begin(), table.columns.end(), column);
  if (found == table.columns.end()) return std::nullopt;
  const auto index = static_cast<size_t>(found - table.columns.begin());
  expr::Table samples;
  for (const auto& row : table.rows) {
    if (row.size() <= index || !std::isfinite(row[index])) continue;
    if (!samples.x.empty() && row[0] <= samples.x.back()) {
      if (row[0] == samples.x.back()) samples.y.back() = row[index];
      continue;
    }
    samples.x.push_back(row[0]);
    samples.y.push_back(row[index]);
  }
  if (samples.x.empty()) return std::nullopt;
  return t ? samples.value(*t) : samples.y.back();
}

std::string columnOfVariable(const sim::ResultTable& table, const model::Component& document,
                             const std::string& variable) {
  // The variable's own column, else an output that is a plain name of it.
  auto has = [&](const std::string& name) {
    return std::find(table.columns.begin(), table.columns.end(), name) != table.columns.end();
  };
  if (has(variable)) return variable;
  for (const model::Output& output : document.outputs) {
    const QString expression = QString::fromStdString(output.expr).trimmed();
    if (expression.toStdString() == variable && has(output.name)) return output.name;
  }
  return {};
}

}  // namespace ergon::editor
