#pragma once
// Which columns the plots of a document need from a run: "t", the declared outputs, and
// variables by hierarchical name ("mass.f"), which a run records only when asked.

#include <map>
#include <string>
#include <vector>

#include "ergon/model/document.h"

namespace ergon::editor {

/// The columns of `plots` (x and y of every series) that are neither "t" nor an output
/// of `document` nor an entry of one ("xC[2]" of a vector output xC): the variables a run
/// must record for them, in first-use order.
std::vector<std::string> variableColumns(const model::Component& document,
                                         const std::vector<model::PlotSpec>& plots);

/// The units the outputs of `document` declare, by column: the output's name, and the
/// variable an output is a plain name of ("x" -> "m" and "spring.q" -> "m"). The plots give
/// an entry of a vector column ("xC[2]") the unit of the whole.
std::map<std::string, std::string> columnUnits(const model::Component& document);

/// The names of `document`'s declared outputs, in their order.
std::vector<std::string> outputNames(const model::Component& document);

}  // namespace ergon::editor
