// Switching points of a built model as solver events.

#include "model_events.h"

#include "ergon/expr/discontinuities.h"

namespace ergon::sim {

ModelEvents::ModelEvents(const dae::BuiltModel& model) {
  std::vector<expr::ExprPtr> residuals;
  residuals.reserve(model.solvedSystem.equations.size());
  for (const auto& equation : model.solvedSystem.equations)
    residuals.push_back(equation.residual);
  const expr::Discontinuities found =
      expr::findDiscontinuities(residuals, model.solvedSystem.tables);
  for (const auto& time : found.times)
    times_.push_back({time.t, time.jump});
  if (!found.roots.empty())
    roots_ = std::make_unique<dae::OutputEvaluator>(found.roots, model.solvedSystem.tables);
}

void ModelEvents::addTo(solver::SolverOptions& options) {
  options.timeEvents.insert(options.timeEvents.end(), times_.begin(), times_.end());
  if (!roots_) return;
  options.rootCount = roots_->size();
  dae::OutputEvaluator* roots = roots_.get();
  options.roots = [roots](double t, const double* y, const double* yp, double* g) {
    roots->evaluate(t, y, yp, g);
  };
}

}  // namespace ergon::sim
