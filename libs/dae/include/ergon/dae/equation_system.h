#pragma once
// The acausal equation system of a flattened model: every port variable and every storage
// state is an unknown; equations are residuals F(t, y, y') = 0 in implicit form.

#include <memory>
#include <string>
#include <vector>

#include "ergon/expr/graph.h"
#include "ergon/expr/node.h"
#include "ergon/expr/table.h"

namespace ergon::dae {

/// What an unknown stands for.
enum class UnknownRole {
  Effort,  ///< e of a bond
  Flow,    ///< f of a bond
  State,   ///< q of a C, p of an I, output of an integrator
  Signal,  ///< output of a signal block
};

struct Unknown {
  std::string name;     ///< hierarchical, e.g. "cell1.spring.q" or "link2.body.Irot.p[1]"
  std::string element;  ///< hierarchical path of the element it belongs to
  UnknownRole role = UnknownRole::Signal;
  double start = 0.0;       ///< start value (a guess for algebraic unknowns)
  bool fixedStart = false;  ///< start value given by the model (states), not a guess
  /// q of a C or p of an I (as opposed to an integrator's output): index reduction prefers
  /// to let these follow from the constraints rather than positions and orientations.
  bool storage = false;
  /// e or f of a bond between two junctions: the reduction eliminates these first.
  bool betweenJunctions = false;
};

struct Equation {
  expr::ExprPtr residual;  ///< F_i(t, y, y'): Variable/Derivative leaves index `unknowns`
  std::string element;     ///< element whose relation this is
  std::string what;        ///< short description, e.g. "storage: q' = f"
};

/// Unknowns with the equations that define them.
struct EquationSystem {
  std::vector<Unknown> unknowns;
  std::vector<Equation> equations;
  expr::Tables tables;  ///< data of Table nodes (indexed by node index)
};

/// One equation of the flat model: its residual is a node of the model's expression graph.
struct FlatEquation {
  expr::NodeId residual = expr::kNoNode;  ///< F_i(t, y, y') over the flat unknowns
  std::string element;                    ///< element whose relation this is
  std::string what;                       ///< short description, e.g. "storage: q' = f"
};

/// The flat model's acausal system, its residuals in one expression arena (hash-consed:
/// the leaves, constants and subexpressions the equations share are stored once).
struct FlatSystem {
  /// The arena holding the residuals. The reduction adds its nodes to it (the residuals'
  /// nodes stay as they are): nothing else may read it while reduce() runs.
  std::shared_ptr<expr::Graph> graph = std::make_shared<expr::Graph>();
  std::vector<Unknown> unknowns;
  std::vector<FlatEquation> equations;
  expr::Tables tables;  ///< data of Table nodes (indexed by node index)
};

/// A system of trees as a flat system, in an arena of its own.
FlatSystem flatSystemOf(const EquationSystem& system);
/// The flat system's residuals as trees (for listings and checks; sharing what the arena
/// shares).
EquationSystem treesOf(const FlatSystem& system);

/// An unknown eliminated by reduction, computed from the remaining ones after each step:
/// unknowns[index] = definition (which refers to remaining unknowns only, by their index in
/// the reduced system's numbering).
struct EliminatedUnknown {
  Unknown unknown;
  expr::ExprPtr definition;
};

}  // namespace ergon::dae
