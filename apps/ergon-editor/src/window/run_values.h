#pragma once
// Values of a run's columns as the editor shows them (the variables dock's watched values,
// the canvas's tooltips): a column's samples read at a time or at the last sample.

#include <QString>
#include <optional>

#include "ergon/model/document.h"
#include "ergon/sim/simulation.h"

namespace ergon::editor {

/// Column `column` of `table` at time `t` [s], interpolated linearly between the samples
/// around it (at an event's time the sample after the event; held at the ends), or at the
/// last sample when `t` is nullopt. Non-finite samples are skipped; nullopt when the table
/// has no such column or no finite sample of it.
std::optional<double> columnValue(const sim::ResultTable& table, const std::string& column,
                                  std::optional<double> t = std::nullopt);

/// The column of `table` that holds variable `variable` (hierarchical name): the variable
/// itself when the run recorded it, else an output of `document` whose expression is exactly
/// that name ("velocity" for "mass.f"); "" when none.
std::string columnOfVariable(const sim::ResultTable& table, const model::Component& document,
                             const std::string& variable);

}  // namespace ergon::editor
