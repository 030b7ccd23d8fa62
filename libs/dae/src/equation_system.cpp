// Systems of trees and flat systems in an arena, one into the other.

#include "ergon/dae/equation_system.h"

namespace ergon::dae {

FlatSystem flatSystemOf(const EquationSystem& system) {
  FlatSystem flat;
  flat.unknowns = system.unknowns;
  flat.tables = system.tables;
  expr::TreeImporter importer(*flat.graph);
  flat.equations.reserve(system.equations.size());
  for (const auto& eq : system.equations)
    flat.equations.push_back({importer.node(eq.residual), eq.element, eq.what});
  return flat;
}

EquationSystem treesOf(const FlatSystem& system) {
  EquationSystem trees;
  trees.unknowns = system.unknowns;
  trees.tables = system.tables;
  expr::TreeExporter exporter(*system.graph);
  trees.equations.reserve(system.equations.size());
  for (const auto& eq : system.equations)
    trees.equations.push_back({exporter.tree(eq.residual), eq.element, eq.what});
  return trees;
}

}  // namespace ergon::dae
