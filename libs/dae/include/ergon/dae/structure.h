#pragma once
// Structural analysis of an equation system: matching of equations to unknowns, detection
// of under- and over-determined parts, and the structural (differentiation) index by
// Pantelides' algorithm.

#include <string>
#include <vector>

#include "ergon/dae/equation_system.h"

namespace ergon::dae {

struct StructureReport {
  bool wellDetermined = false;  ///< as many equations as unknowns and a perfect matching
  int equationCount = 0;
  int unknownCount = 0;
  int differentialCount = 0;  ///< unknowns whose derivative appears
  /// Structural index: 0 (ODE in disguise), 1, 2, ...; -1 when not well determined.
  int index = -1;
  /// Equations Pantelides differentiates (indices into the equations), with how often.
  std::vector<std::pair<int, int>> differentiatedEquations;
  /// Unknowns no equation determines and equations with no unknown left (when singular).
  std::vector<int> undeterminedUnknowns;
  std::vector<int> surplusEquations;
  /// One-paragraph explanation naming the elements involved (empty when well determined).
  std::string problem;
};

/// Analyses `system`. Never throws for modelling problems: they are reported.
StructureReport analyseStructure(const EquationSystem& system);
/// The same for the flat model's system (its residuals in the arena).
StructureReport analyseStructure(const FlatSystem& system);

/// Maximum bipartite matching of rows to columns; `adjacency[row]` lists columns.
/// Returns for each row its column or -1. Iterative augmenting paths (no deep recursion).
std::vector<int> maximumMatching(const std::vector<std::vector<int>>& adjacency, int columns);

}  // namespace ergon::dae
