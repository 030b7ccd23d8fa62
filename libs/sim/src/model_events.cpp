// Switching points of a built model, and its own events, as solver events.

#include "model_events.h"

#include "ergon/expr/resolve.h"

namespace ergon::sim {

ModelEvents::ModelEvents(const dae::BuiltModel& model) {
  // The equations' own switching points (found by the build).
  for (const auto& time : model.switching.times)
    times_.push_back({time.t, time.jump});
  std::vector<expr::ExprPtr> roots = model.switching.roots;
  conditionRoots_ = static_cast<int>(roots.size());
  directions_.assign(roots.size(), 0);
  // Their names in warnings: the switching function over the solved unknowns' names.
  const dae::EquationSystem& solved = model.solvedSystem;
  auto leafName = [&solved](const expr::Node& leaf) {
    const std::string name = solved.nameOf(leaf.index);
    return leaf.op == expr::Op::Derivative ? "der(" + name + ")" : name;
  };
  for (const auto& root : roots)
    rootNames_.push_back("the switching function " + expr::toString(root, leafName));

  // The model's events: a rising root each (the condition becomes true), and the new values
  // of the states they reinitialise.
  if (!model.events.empty()) {
    std::vector<expr::ExprPtr> values;
    for (const auto& event : model.events) {
      roots.push_back(event.rise);
      targets_.emplace_back();
      for (const auto& [unknown, value] : event.reinit) {
        targets_.back().emplace_back(unknown, static_cast<int>(values.size()));
        values.push_back(value);
      }
    }
    for (const auto& event : model.events)
      rootNames_.push_back("the condition \"" + event.when + "\"");
    directions_.resize(roots.size(), 1);
    values_ = std::make_unique<dae::OutputEvaluator>(values, model.solvedSystem.tables);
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
  options.reinitialisingRoots.assign(static_cast<size_t>(roots_->size()), false);
  for (int k = conditionRoots_; k < roots_->size(); ++k)
    options.reinitialisingRoots[static_cast<size_t>(k)] = true;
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
