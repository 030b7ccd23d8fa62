#include "run/build_summary.h"

#include <sstream>
#include <string>

namespace ergon::editor {

QStringList buildSummary(const dae::BuiltModel& model) {
  const auto& full = model.flat.system;
  const auto& reduced = model.reduced.system;
  const int differential = model.reducedStructure.differentialCount;
  QStringList lines;

  // Counts before and after reduction.
  lines << QStringLiteral("elements: %1 (%2 bond-graph nodes, %3 bonds)")
               .arg(model.flat.elementCount)
               .arg(model.flat.graph.elements.size())
               .arg(model.flat.graph.bonds.size());
  lines << QStringLiteral("unknowns: %1 before reduction, %2 after (%3 differential, %4 algebraic)")
               .arg(full.unknowns.size())
               .arg(reduced.unknowns.size())
               .arg(differential)
               .arg(static_cast<long>(reduced.unknowns.size()) - differential);
  lines << QStringLiteral("equations: %1 before reduction, %2 after")
               .arg(full.equations.size())
               .arg(reduced.equations.size());

  // Index, and what the index reduction did.
  QString index = QStringLiteral("structural index: %1").arg(model.structure.index);
  if (model.indexReduced) {
    index += QStringLiteral(", reduced to 1 with %1 dummy derivatives")
                 .arg(model.indexReduction.dummyDerivatives.size());
  }
  lines << index;

  // Causality findings (diagnostic), one per line.
  std::istringstream causality(model.causality.summary());
  for (std::string line; std::getline(causality, line);)
    if (!line.empty()) lines << QStringLiteral("causality: ") + QString::fromStdString(line);

  lines << QStringLiteral("outputs: %1").arg(model.outputNames.size());
  lines << QStringLiteral("build time: %1 ms").arg(model.buildSeconds * 1e3, 0, 'f', 1);
  return lines;
}

}  // namespace ergon::editor
