// ergon check: validate a model and print its structure.

#include <iostream>
#include <set>
#include <sstream>

#include "command_line.h"

namespace ergon::cli {

int checkCommand(const CommandLine& cl) {
  dae::BuiltModel model = buildFromCommandLine(cl);
  const auto& full = model.flat.system;
  const auto& reduced = model.reduced.system;
  const auto& st = model.structure;
  std::ostringstream out;

  out << "Model " << cl.model << ": OK\n";
  out << "  elements: " << model.flat.elementCount << " (" << model.flat.graph.elements.size()
      << " bond-graph nodes, " << model.flat.graph.bonds.size() << " bonds)\n";
  out << "  before reduction: " << full.equations.size() << " equations, " << full.unknowns.size()
      << " unknowns\n";
  out << "  after reduction:  " << reduced.equations.size() << " equations, " << reduced.unknowns.size()
      << " unknowns (" << st.differentialCount << " differential, "
      << reduced.unknowns.size() - static_cast<size_t>(st.differentialCount) << " algebraic)\n";
  out << "  eliminated: " << model.reduced.aliasCount << " aliases and constants, "
      << model.reduced.substitutedCount << " substituted\n";
  out << "  structural index: " << st.index << "\n";
  if (!st.differentiatedEquations.empty()) {
    std::set<std::string> elements;
    for (const auto& [eq, times] : st.differentiatedEquations)
      elements.insert(reduced.equations[static_cast<size_t>(eq)].element);
    out << "  constraints differentiated by index analysis:";
    for (const auto& e : elements) out << " " << e;
    out << "\n";
  }
  out << "Causality (SCAP):\n";
  std::istringstream lines(model.causality.summary());
  for (std::string line; std::getline(lines, line);) out << "  " << line << "\n";
  out << "  outputs: " << model.outputNames.size() << "\n";
  out << "  build time: " << model.buildSeconds * 1e3 << " ms\n";
  std::cout << out.str();
  return 0;
}

}  // namespace ergon::cli
