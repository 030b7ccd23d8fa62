// The readable listing of a built model's equations.

#include "ergon/dae/equation_listing.h"

#include <sstream>

#include "ergon/expr/builders.h"
#include "ergon/expr/resolve.h"

namespace ergon::dae {

namespace {

// Names Variable and Derivative leaves after the unknowns of `system`.
std::string show(const expr::ExprPtr& e, const EquationSystem& system) {
  return expr::toString(e, [&](const expr::Node& leaf) {
    const std::string name = system.nameOf(leaf.index);
    return leaf.op == expr::Op::Derivative ? "der(" + name + ")" : name;
  });
}

}  // namespace

std::string equationListing(const BuiltModel& model, const std::string& title) {
  const EquationSystem& sys = model.solvedSystem;
  const auto& ids = model.dae->differentialIds();
  std::ostringstream out;

  out << "Model " << title << "\n\nParameters (" << model.flat.parameters.size() << "):\n";
  for (const auto& [name, value] : model.flat.parameters)
    out << "  " << name << " = " << value << "\n";

  out << "\nUnknowns (" << sys.unknowns.size() << "):\n";
  for (size_t i = 0; i < sys.unknowns.size(); ++i) {
    const auto& u = sys.unknowns[i];
    out << "  y[" << i << "] " << sys.nameOf(static_cast<int>(i)) << "  "
        << (ids[i] != 0.0 ? "differential" : "algebraic") << ", start " << u.start
        << (u.fixedStart ? "" : " (guess)") << ", element "
        << sys.unknownElement(static_cast<int>(i)) << "\n";
  }

  out << "\nEquations (" << sys.equations.size() << "), F(t, y, y') = 0:\n";
  for (size_t i = 0; i < sys.equations.size(); ++i) {
    const auto& eq = sys.equations[i];
    out << "  [" << i << "] " << eq.element << " (" << eq.what << "):  " << show(eq.residual, sys)
        << " = 0\n";
  }

  if (model.indexReduced) {
    out << "\nIndex reduction (structural index " << model.structure.index
        << " -> 1): dummy derivatives";
    for (const auto& d : model.indexReduction.dummyDerivatives)
      out << " " << d;
    out << "\n";
  }

  out << "\nEliminated by reduction ("
      << (model.flat.system.unknowns.size() - model.reduced.system.unknowns.size()) << "):\n";
  std::vector<size_t> eliminated;
  std::vector<expr::ExprPtr> leaves;
  for (size_t i = 0; i < model.flat.system.unknowns.size(); ++i) {
    if (model.reduced.reducedIndex[i] >= 0) continue;
    eliminated.push_back(i);
    leaves.push_back(expr::variable(static_cast<int>(i)));
  }
  const std::vector<expr::ExprPtr> values = solvedExpressions(model, leaves);
  for (size_t k = 0; k < eliminated.size(); ++k)
    out << "  " << model.flat.system.nameOf(static_cast<int>(eliminated[k])) << " = "
        << show(values[k], sys) << "\n";

  out << "\nOutputs (" << model.outputNames.size() << "):\n";
  for (size_t i = 0; i < model.outputNames.size(); ++i)
    out << "  " << model.outputNames[i] << " = " << show(model.outputExpressions[i], sys) << "\n";
  return out.str();
}

}  // namespace ergon::dae
