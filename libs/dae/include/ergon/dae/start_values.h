#pragma once
// Start values after index reduction: the states the model initialised may have become
// algebraic (their values follow from the constraints), while new states appeared without a
// given start (for example joint rates when every body momentum is a dummy derivative). This
// carries the model's start values over to the new states, assembles the start positions
// onto the position constraints (or says how far they are off), and chooses the states anew
// where the build's choice is singular at the assembled start.

#include <memory>
#include <string>
#include <vector>

#include "ergon/dae/model_build.h"

namespace ergon::dae {

/// Adjusts y0 and yp0 (size of model.solvedSystem) so that F(t0, y0, yp0) = 0 holds and the
/// states made algebraic take their given start values as closely as the constraints allow
/// (least squares, the equations weighted far above the start values): Gauss-Newton on the
/// dense system. Changes nothing when the model has no new states or no states made
/// algebraic, and no position constraints (rigid C elements: with them, the start positions
/// are assembled onto the constraints here). Returns a note for the user when it could not
/// meet the given values.
std::string transferStartValues(const BuiltModel& model, double t0, std::vector<double>& y0,
                                std::vector<double>& yp0);

/// After transferStartValues: "" when every position constraint of the model is met at
/// (t0, y0, yp0), else a message naming the worst one's element and its residual.
std::string positionConstraintGap(const BuiltModel& model, double t0, const std::vector<double>& y0,
                                  const std::vector<double>& yp0);

/// The quality (selectionQuality) at or below which a choice of states is singular: the
/// least a pivot of the selection must leave to be taken (pivotedSelection, index_reduction.cpp).
constexpr double kSingularChoice = 1e-10;

/// After positionConstraintGap found the assembled start consistent: the choice of states
/// made there. The build chooses the dummy derivatives at the model's start values with the
/// algebraic unknowns not yet guessed (0), or at a seeded random point where that point is
/// degenerate, and such a choice can be singular at the start itself (the free joint's
/// quaternion components that are exactly 0 there kept as states: hinge-loop.bgm with its
/// anchor moved along x, docs/mechanics3d.md). When the model's choice is singular at
/// (t0, y0, yp0) (its selectionQuality at most kSingularChoice) and the one the selection
/// makes there is not, that one (withStateChoice) with y0 and yp0 carried over to its unknowns,
/// and `note` says so; otherwise nullptr, with nothing changed. Needs a model with a choice of
/// states (model.beforeIndexReduction) and y0, yp0 that solve F = 0 (the assembly's).
std::unique_ptr<BuiltModel> chooseStatesAtStart(const BuiltModel& model, double t0,
                                                std::vector<double>& y0, std::vector<double>& yp0,
                                                std::string& note);

}  // namespace ergon::dae
