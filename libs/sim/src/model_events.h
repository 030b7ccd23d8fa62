#pragma once
// The events of a run: the switching points of the equations a built model integrates (time
// events, and root functions for state events) and the model's own events (a condition that
// reinitialises states), handed to the solver.

#include <memory>
#include <string>
#include <vector>

#include "ergon/dae/model_build.h"
#include "ergon/solver/ida_solver.h"

namespace ergon::sim {

class ModelEvents {
 public:
  /// The switching points of `model`'s integrated equations and its events (the build
  /// found both over the solved unknowns, BuiltModel::switching and BuiltModel::events).
  explicit ModelEvents(const dae::BuiltModel& model);
  ModelEvents(const ModelEvents&) = delete;
  ModelEvents& operator=(const ModelEvents&) = delete;
  /// Adds the events to `options` (its callbacks evaluate through this object, which must
  /// outlive the run; one run at a time).
  void addTo(solver::SolverOptions& options);

 private:
  // The model's events whose condition became true at t: their states take their new values.
  void act(double t, const int* crossed, double* y, const double* yp);

  std::vector<solver::SolverOptions::TimeEvent> times_;
  std::unique_ptr<dae::OutputEvaluator> roots_;
  std::vector<int> directions_;         ///< per root
  std::vector<std::string> rootNames_;  ///< per root, for warnings
  int conditionRoots_ = 0;  ///< roots of the equations' own conditions, before the events'
  /// Per model event, its reinitialised states: (solved unknown, index in values_).
  std::vector<std::vector<std::pair<int, int>>> targets_;
  std::unique_ptr<dae::OutputEvaluator> values_;  ///< the new values of every event
  std::vector<double> newValues_;
};

}  // namespace ergon::sim
