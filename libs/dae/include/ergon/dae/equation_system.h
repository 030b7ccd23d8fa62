#pragma once
// The acausal equation system of a flattened model: every port variable and every storage
// state is an unknown; equations are residuals F(t, y, y') = 0 in implicit form.

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "ergon/dae/unknown_names.h"
#include "ergon/expr/graph.h"
#include "ergon/expr/node.h"
#include "ergon/expr/table.h"

namespace ergon::dae {

/// What an unknown stands for.
enum class UnknownRole : std::uint8_t {
  Effort,  ///< e of a bond
  Flow,    ///< f of a bond
  State,   ///< q of a C, p of an I, output of an integrator
  Signal,  ///< output of a signal block
};

/// One unknown (24 bytes, no strings): its name is made on demand from its parts by
/// UnknownNames::name (EquationSystem::nameOf, FlatSystem::nameOf).
struct Unknown {
  std::uint32_t element = 0;    ///< UnknownNames::path: the element (or bond) it belongs to
  std::uint32_t variable = 0;   ///< UnknownNames::variable: "q", "p", "e1", "f", "out", ...
  std::uint32_t component = 0;  ///< entry k of a vector variable (1-based); 0 for a scalar
  UnknownRole role = UnknownRole::Signal;
  std::uint8_t order = 0;   ///< derivative order of an unknown index reduction made (der(x))
  bool fixedStart = false;  ///< start value given by the model (states), not a guess
  /// q of a C or p of an I (as opposed to an integrator's output): index reduction prefers
  /// to let these follow from the constraints rather than positions and orientations.
  bool storage = false;
  /// e or f of a bond between two junctions: the reduction eliminates these first.
  bool betweenJunctions = false;
  /// Under a recipe trace (expr/recipe_trace.h): the recipe of a start value made from
  /// varied parameters (q0, p0, x0), -1 for none; a sweep's run takes its value from it.
  std::int32_t startRecipe = -1;
  double start = 0.0;  ///< start value (a guess for algebraic unknowns)
};
static_assert(sizeof(Unknown) == 32, "an Unknown stays 32 bytes");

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
  /// The paths and variable names the unknowns refer to (shared by every system made from
  /// the same flat model).
  std::shared_ptr<UnknownNames> names = std::make_shared<UnknownNames>();

  /// Unknown i's name ("cell1.spring.q", "der(link.x[2])"), made on demand.
  std::string nameOf(int i) const { return names->name(unknowns[static_cast<size_t>(i)]); }
  /// The path of the element unknown i belongs to.
  std::string_view unknownElement(int i) const {
    return names->element(unknowns[static_cast<size_t>(i)]);
  }
  /// Appends an unknown named "element.variable" ("variable" when element is empty), or
  /// "element.variable[component]" for entry `component` (1-based) of a vector; returns it.
  Unknown& addUnknown(std::string_view element, std::string_view variable, UnknownRole role,
                      double start = 0.0, bool fixedStart = false, std::uint32_t component = 0);
};

/// One equation of the flat model (12 bytes): its residual is a node of the model's
/// expression graph, its element and description indices into the flat system's tables.
struct FlatEquation {
  expr::NodeId residual = expr::kNoNode;  ///< F_i(t, y, y') over the flat unknowns
  std::uint32_t element = 0;              ///< FlatSystem::elementPaths: whose relation this is
  std::uint32_t description = 0;          ///< FlatSystem::descriptions, e.g. "storage: q' = f"
};

/// The flat model's acausal system, its residuals in one expression arena (hash-consed:
/// the leaves, constants and subexpressions the equations share are stored once).
struct FlatSystem {
  /// The arena holding the residuals. The reduction adds its nodes to it (the residuals'
  /// nodes stay as they are): nothing else may read it while reduce() runs.
  std::shared_ptr<expr::Graph> graph = std::make_shared<expr::Graph>();
  std::vector<Unknown> unknowns;
  std::vector<FlatEquation> equations;
  /// The paths of the elements the equations belong to (an element's consecutive equations
  /// share one entry) and the distinct descriptions: the strings of 140 000 equations are a
  /// few thousand.
  std::vector<std::string> elementPaths;
  std::vector<std::string> descriptions;
  expr::Tables tables;  ///< data of Table nodes (indexed by node index)
  /// The paths and variable names the unknowns refer to.
  std::shared_ptr<UnknownNames> names = std::make_shared<UnknownNames>();

  /// Unknown i's name, made on demand (as EquationSystem::nameOf).
  std::string nameOf(int i) const { return names->name(unknowns[static_cast<size_t>(i)]); }
  /// The path of the element unknown i belongs to.
  std::string_view unknownElement(int i) const {
    return names->element(unknowns[static_cast<size_t>(i)]);
  }
  /// Appends an equation, its element and description entered in the tables.
  void addEquation(expr::NodeId residual, const std::string& element, const std::string& what);
  const std::string& elementOf(const FlatEquation& eq) const { return elementPaths[eq.element]; }
  const std::string& descriptionOf(const FlatEquation& eq) const {
    return descriptions[eq.description];
  }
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
