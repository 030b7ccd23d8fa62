#pragma once
// Start values after index reduction: the states the model initialised may have become
// algebraic (their values follow from the constraints), while new states appeared without a
// given start (for example joint rates when every body momentum is a dummy derivative). This
// carries the model's start values over to the new states.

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

}  // namespace ergon::dae
