#pragma once
// One build for many runs (docs/sweeps.md, "One build for many runs"): the model is built
// once under a recipe trace (expr/recipe_trace.h) at base values of the varied parameters;
// a run's model is that build with its constants re-evaluated from their recipes for the
// run's values: its compiled tapes copied with their constant slots rewritten, its start
// guesses and switching points made again from the rewritten equations. A run whose values would
// make the build decide otherwise (a guard) is not served: it is built on its own, as ergon run
// builds.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ergon/dae/model_build.h"
#include "ergon/expr/recipe_trace.h"

namespace ergon::sweep {

class SharedBuild {
 public:
  /// Builds `file` with `overrides` (and the vector and matrix `arrayOverrides`) and the
  /// parameters `names` at `base` under a trace, the model kept for listings (its reduced and
  /// solved systems are what runs are made from). Throws what dae::buildModel throws.
  SharedBuild(const std::string& file, const std::map<std::string, double>& overrides,
              const std::vector<std::string>& names, const std::vector<double>& base,
              const std::map<std::string, dae::ArrayParameter>& arrayOverrides = {});

  /// Why this build can serve no other values ("" when it can): a place of the build that
  /// keeps no recipe met a varied parameter.
  const std::string& refused() const { return refused_; }
  /// Why it cannot serve `values` ("" when it can): the guard that breaks, or refused().
  std::string check(const std::vector<double>& values) const;
  /// The model for `values` (check() must be ""), as dae::buildModel without
  /// keepForListings would build it for them (with `keepEquations`, its solved equations
  /// are kept, to compare it with another build: modelDifference).
  std::shared_ptr<const dae::BuiltModel> modelFor(const std::vector<double>& values,
                                                  bool keepEquations = false) const;

  const dae::BuiltModel& base() const { return base_; }
  const expr::RecipeTrace& trace() const { return *trace_; }

 private:
  std::unique_ptr<expr::RecipeTrace> trace_;
  dae::BuiltModel base_;
  std::string refused_;
};

/// What differs between two built models in what a run reads from them (the solved
/// equations and unknowns with their start values, outputs, ipc inputs, constrained starts,
/// position constraints, switching points, events), every constant compared bit for bit;
/// "" when nothing does. `a` must be listable (its solved equations kept); `b` too.
std::string modelDifference(const dae::BuiltModel& a, const dae::BuiltModel& b);

/// What differs between two compiled systems: the residual, Jacobian and held relations'
/// tapes' instruction counts and constant tables, slot for slot and bit for bit, and the start
/// values; "" when nothing does (part of modelDifference).
std::string tapeDifference(const dae::CompiledDae& a, const dae::CompiledDae& b);

/// Base values for a grid or sample of values `runs` (runs[i][k] of parameter k): for each
/// parameter the run value nearest the middle of its range that is not 0 or +-1 (those make
/// the build drop factors and terms that other values keep), or its middle value when every
/// value is one of them.
std::vector<double> baseValues(const std::vector<std::vector<double>>& runs);

}  // namespace ergon::sweep
