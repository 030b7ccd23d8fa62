// Systems of trees and flat systems in an arena, one into the other.

#include "ergon/dae/equation_system.h"

#include <algorithm>

namespace ergon::dae {

// The element entry is shared with the previous equation's when it is the same element (an
// element's equations come together); descriptions are few and looked up from the last.
void FlatSystem::addEquation(expr::NodeId residual, const std::string& element,
                             const std::string& what) {
  if (elementPaths.empty() || elementPaths.back() != element) elementPaths.push_back(element);
  auto description = std::find(descriptions.rbegin(), descriptions.rend(), what);
  if (description == descriptions.rend()) {
    descriptions.push_back(what);
    description = descriptions.rbegin();
  }
  const auto descriptionIndex = static_cast<std::uint32_t>(descriptions.rend() - description - 1);
  equations.push_back(
      {residual, static_cast<std::uint32_t>(elementPaths.size() - 1), descriptionIndex});
}

// The unknown's parts entered in the names table.
Unknown& EquationSystem::addUnknown(std::string_view element, std::string_view variable,
                                    UnknownRole role, double start, bool fixedStart,
                                    std::uint32_t component) {
  Unknown u = names->unknown(element, variable, component);
  u.role = role;
  u.start = start;
  u.fixedStart = fixedStart;
  unknowns.push_back(u);
  return unknowns.back();
}

FlatSystem flatSystemOf(const EquationSystem& system) {
  FlatSystem flat;
  flat.unknowns = system.unknowns;
  flat.names = system.names;
  flat.tables = system.tables;
  expr::TreeImporter importer(*flat.graph);
  flat.equations.reserve(system.equations.size());
  for (const auto& eq : system.equations)
    flat.addEquation(importer.node(eq.residual), eq.element, eq.what);
  return flat;
}

EquationSystem treesOf(const FlatSystem& system) {
  EquationSystem trees;
  trees.unknowns = system.unknowns;
  trees.names = system.names;
  trees.tables = system.tables;
  expr::TreeExporter exporter(*system.graph);
  trees.equations.reserve(system.equations.size());
  for (const auto& eq : system.equations)
    trees.equations.push_back(
        {exporter.tree(eq.residual), system.elementOf(eq), system.descriptionOf(eq)});
  return trees;
}

}  // namespace ergon::dae
