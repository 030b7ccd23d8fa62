#pragma once
// The events of a run: the switching points of the equations a built model integrates,
// handed to the solver (time events, and root functions for state events).

#include <memory>

#include "ergon/dae/model_build.h"
#include "ergon/solver/ida_solver.h"

namespace ergon::sim {

class ModelEvents {
 public:
  /// Finds the switching points of `model`'s integrated equations.
  explicit ModelEvents(const dae::BuiltModel& model);
  /// Adds the events to `options` (its roots evaluate through this object, which must outlive
  /// the run; one run at a time).
  void addTo(solver::SolverOptions& options);

 private:
  std::vector<solver::SolverOptions::TimeEvent> times_;
  std::unique_ptr<dae::OutputEvaluator> roots_;
};

}  // namespace ergon::sim
