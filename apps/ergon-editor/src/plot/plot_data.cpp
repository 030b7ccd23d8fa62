#include "plot/plot_data.h"

#include <algorithm>

#include "plot/qcustomplot_header.h"

namespace ergon::editor {

int columnIndex(const sim::ResultTable& table, const std::string& name) {
  auto it = std::find(table.columns.begin(), table.columns.end(), name);
  return it == table.columns.end() ? -1 : static_cast<int>(it - table.columns.begin());
}

std::optional<PlotPoints> seriesPoints(const sim::ResultTable& table,
                                       const model::PlotSeries& series, std::string* missing) {
  // Both columns must exist.
  const int xi = columnIndex(table, series.x);
  const int yi = columnIndex(table, series.y);
  if (xi < 0 || yi < 0) {
    if (missing) *missing = xi < 0 ? series.x : series.y;
    return std::nullopt;
  }

  // One point per row (rows shorter than the header are skipped).
  PlotPoints points;
  points.reserve(table.rows.size());
  const auto xs = static_cast<size_t>(xi), ys = static_cast<size_t>(yi);
  for (const auto& row : table.rows)
    if (row.size() > std::max(xs, ys)) points.emplace_back(row[xs], row[ys]);
  return points;
}

PlotPoints plottablePoints(const QCPAbstractPlottable* plottable) {
  PlotPoints points;
  // A graph: its data sorted by key.
  if (auto graph = qobject_cast<const QCPGraph*>(plottable)) {
    const auto data = graph->data();
    points.reserve(static_cast<size_t>(data->size()));
    for (auto it = data->constBegin(); it != data->constEnd(); ++it)
      points.emplace_back(it->key, it->value);
  }
  // A curve: its data in curve-parameter order, which is the run's row order.
  if (auto curve = qobject_cast<const QCPCurve*>(plottable)) {
    const auto data = curve->data();
    points.reserve(static_cast<size_t>(data->size()));
    for (auto it = data->constBegin(); it != data->constEnd(); ++it)
      points.emplace_back(it->key, it->value);
  }
  return points;
}

}  // namespace ergon::editor
