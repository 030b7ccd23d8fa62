// Switching points of a built model, and its own events, as solver events.

#include "model_events.h"

#include "ergon/base/error.h"
#include "ergon/expr/builders.h"
#include "ergon/expr/discontinuities.h"
#include "ergon/expr/resolve.h"

namespace ergon::sim {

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

ModelEvents::ModelEvents(const dae::BuiltModel& model) {
  // The equations' own switching points.
  std::vector<expr::ExprPtr> residuals;
  residuals.reserve(model.solvedSystem.equations.size());
  for (const auto& equation : model.solvedSystem.equations)
    residuals.push_back(equation.residual);
  expr::Discontinuities found = expr::findDiscontinuities(residuals, model.solvedSystem.tables);
  for (const auto& time : found.times)
    times_.push_back({time.t, time.jump});
  std::vector<expr::ExprPtr> roots = std::move(found.roots);
  conditionRoots_ = static_cast<int>(roots.size());
  directions_.assign(roots.size(), 0);
  // Their names in warnings: the switching function over the solved unknowns' names.
  const auto& unknowns = model.solvedSystem.unknowns;
  auto leafName = [&unknowns](const expr::Node& leaf) {
    const std::string& name = unknowns[static_cast<std::size_t>(leaf.index)].name;
    return leaf.op == expr::Op::Derivative ? "der(" + name + ")" : name;
  };
  for (const auto& root : roots)
    rootNames_.push_back("the switching function " + expr::toString(root, leafName));

  // The model's events: a root each (rising: the condition becomes true), and the new values
  // of the states they reinitialise, all over the solved unknowns.
  if (!model.flat.events.empty()) {
    std::vector<expr::ExprPtr> flat;
    for (const auto& event : model.flat.events) {
      expr::ExprPtr g = switchingOf(event.condition);
      if (!g)
        throw InputError(model.file + ": event \"" + event.when +
                         "\": the condition must be one comparison (<, <=, > or >=)");
      flat.push_back(g);
    }
    const std::vector<double>& differential = model.dae->differentialIds();
    for (const auto& event : model.flat.events) {
      targets_.emplace_back();
      for (const auto& [unknown, value] : event.reinit) {
        const expr::ExprPtr solved = dae::solvedExpression(model, expr::variable(unknown));
        const std::string& name = model.flat.system.unknowns[static_cast<size_t>(unknown)].name;
        if (solved->op != expr::Op::Variable ||
            differential[static_cast<size_t>(solved->index)] != 1.0)
          throw InputError(model.file + ": event \"" + event.when + "\": '" + name +
                           "' is not a state the solver integrates (it follows from other "
                           "unknowns), so it cannot be reinitialised");
        targets_.back().emplace_back(solved->index, static_cast<int>(flat.size()) -
                                                        static_cast<int>(model.flat.events.size()));
        flat.push_back(value);
      }
    }
    std::vector<expr::ExprPtr> solved = dae::solvedExpressions(model, flat);
    const size_t events = model.flat.events.size();
    roots.insert(roots.end(), solved.begin(), solved.begin() + static_cast<long>(events));
    for (const auto& event : model.flat.events)
      rootNames_.push_back("the condition \"" + event.when + "\"");
    directions_.resize(roots.size(), 1);
    values_ = std::make_unique<dae::OutputEvaluator>(
        std::vector<expr::ExprPtr>(solved.begin() + static_cast<long>(events), solved.end()),
        model.solvedSystem.tables);
    newValues_.resize(static_cast<size_t>(values_->size()));
  }
  if (!roots.empty())
    roots_ = std::make_unique<dae::OutputEvaluator>(roots, model.solvedSystem.tables);
}

void ModelEvents::addTo(solver::SolverOptions& options) {
  options.timeEvents.insert(options.timeEvents.end(), times_.begin(), times_.end());
  if (!roots_) return;
  options.rootCount = roots_->size();
  options.rootDirections = directions_;
  options.rootNames = rootNames_;
  dae::OutputEvaluator* roots = roots_.get();
  options.roots = [roots](double t, const double* y, const double* yp, double* g) {
    roots->evaluate(t, y, yp, g);
  };
  if (values_)
    options.onStateEvent = [this](double t, const int* crossed, double* y, double* yp) {
      act(t, crossed, y, yp);
    };
}

void ModelEvents::act(double t, const int* crossed, double* y, const double* yp) {
  // Every new value from the values before the event, then the assignments.
  values_->evaluate(t, y, yp, newValues_.data());
  for (size_t e = 0; e < targets_.size(); ++e) {
    if (crossed[static_cast<size_t>(conditionRoots_) + e] <= 0) continue;
    for (const auto& [unknown, value] : targets_[e])
      y[unknown] = newValues_[static_cast<size_t>(value)];
  }
}

}  // namespace ergon::sim
