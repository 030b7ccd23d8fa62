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
  out << "  after reduction:  " << reduced.equations.size() << " equations, "
      << reduced.unknowns.size() << " unknowns (" << model.reducedStructure.differentialCount
      << " differential, "
      << reduced.unknowns.size() - static_cast<size_t>(model.reducedStructure.differentialCount)
      << " algebraic)\n";
  out << "  eliminated: " << model.reduced.aliasCount << " aliases and constants, "
      << model.reduced.substitutedCount << " substituted\n";
  out << "  structural index: " << st.index << "\n";
  if (!model.reducedStructure.differentiatedEquations.empty()) {
    std::set<std::string> elements;
    for (const auto& [eq, times] : model.reducedStructure.differentiatedEquations)
      elements.insert(reduced.equations[static_cast<size_t>(eq)].element);
    out << "  constraints differentiated by index analysis:";
    for (const auto& e : elements)
      out << " " << e;
    out << "\n";
  }
  out << "Causality (SCAP):\n";
  std::istringstream lines(model.causality.summary());
  for (std::string line; std::getline(lines, line);)
    out << "  " << line << "\n";
  if (model.indexReduced) {
    out << "  index reduction: " << model.solvedSystem.equations.size()
        << " equations after differentiation; dummy derivatives:";
    for (const auto& d : model.indexReduction.dummyDerivatives)
      out << " " << d;
    out << "\n";
    if (!model.indexReduction.statesMadeAlgebraic.empty()) {
      out << "  start values computed from the constraints for:";
      for (const auto& s : model.indexReduction.statesMadeAlgebraic)
        out << " " << s;
      out << "\n";
    }
  }
  out << "  outputs: " << model.outputNames.size() << "\n";
  out << "  build time: " << model.buildSeconds * 1e3 << " ms\n";
  std::cout << out.str();
  return 0;
}

}  // namespace ergon::cli
