// The switching points and events of a built model over its solved unknowns.

#include "solved_events.h"

#include "ergon/base/error.h"
#include "ergon/expr/builders.h"
#include "ergon/expr/discontinuities.h"
#include "ergon/expr/resolve.h"

namespace ergon::dae::detail {

namespace {

// The switching function of one comparison, positive where it holds (a - b for a > b, b - a
// for a < b); null for anything else.
expr::ExprPtr switchingOf(const expr::ExprPtr& condition) {
  switch (condition->op) {
    case expr::Op::Gt:
    case expr::Op::Ge:
      return expr::sub(condition->args[0], condition->args[1]);
    case expr::Op::Lt:
    case expr::Op::Le:
      return expr::sub(condition->args[1], condition->args[0]);
    default:
      return nullptr;
  }
}

}  // namespace

void solveEvents(BuiltModel& model) {
  // The equations' own switching points; the relations of unknowns are held by the compiled
  // DAE (CompiledDae::relationCount), whose root functions find their switches.
  std::vector<expr::ExprPtr> residuals;
  residuals.reserve(model.solvedSystem.equations.size());
  for (const auto& equation : model.solvedSystem.equations)
    residuals.push_back(equation.residual);
  model.switching = expr::findDiscontinuities(residuals, model.solvedSystem.tables, false);

  // The model's events: the switching function of each condition and the new values of the
  // states it reinitialises, all over the solved unknowns.
  if (model.flat.events.empty()) return;
  std::vector<expr::ExprPtr> flat;
  for (const auto& event : model.flat.events) {
    expr::ExprPtr g = switchingOf(event.condition);
    if (!g)
      throw InputError(model.file + ": event \"" + event.when +
                       "\": the condition must be one comparison (<, <=, > or >=)");
    flat.push_back(g);
    for (const auto& reinit : event.reinit)
      flat.push_back(reinit.second);
  }
  const std::vector<expr::ExprPtr> solved = solvedExpressions(model, flat);
  // The states: the unknowns whose derivative appears in the solved equations.
  std::vector<bool> differential(model.solvedSystem.unknowns.size(), false);
  for (const auto& residual : residuals)
    expr::forEachNode(residual, [&](const expr::Node& node) {
      if (node.op == expr::Op::Derivative) differential[static_cast<size_t>(node.index)] = true;
    });
  size_t next = 0;
  for (const auto& event : model.flat.events) {
    BuiltModel::SolvedEvent out;
    out.when = event.when;
    out.rise = solved[next++];
    for (const auto& [unknown, value] : event.reinit) {
      const expr::ExprPtr target = solvedExpression(model, expr::variable(unknown));
      const std::string name = model.flat.system.nameOf(unknown);
      if (target->op != expr::Op::Variable || !differential[static_cast<size_t>(target->index)])
        throw InputError(model.file + ": event \"" + event.when + "\": '" + name +
                         "' is not a state the solver integrates (it follows from other "
                         "unknowns), so it cannot be reinitialised");
      out.reinit.emplace_back(target->index, solved[next++]);
    }
    model.events.push_back(std::move(out));
  }
}

}  // namespace ergon::dae::detail
