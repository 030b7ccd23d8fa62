#pragma once
// A state event IDA's steps cannot cross. Where a switching function's crossing makes an
// algebraic unknown jump, a step across it fails IDA's error test at any step size (the
// predicted value misses the jump by its whole size), so IDA closes in on the crossing
// without ever completing a step past it, and its root finding, which looks only at
// completed steps, never sees it: IDASolve ends with IDA_ERR_FAIL (or a convergence failure,
// or too much work). findBlockedCrossing recognises that case from where IDA stopped: a
// switching function changes sign within the step IDA last tried, on the tangent of the
// solution there (the states are continuous; over such a step the tangent is exact to
// rounding). The crossing is then located on that tangent by bisection, and the run treats
// it as the state event it is.

#include <functional>
#include <optional>
#include <vector>

namespace ergon::solver {

/// The switching functions g(t, y, y') written into g[0..count).
using SwitchingFunctions =
    std::function<void(double t, const double* y, const double* yp, double* g)>;

/// A crossing found within a failed step.
struct BlockedCrossing {
  double t = 0.0;            ///< [s] the crossing (its switched side, to rounding)
  std::vector<double> y;     ///< the unknowns there, on the tangent from the failed step's start
  std::vector<int> crossed;  ///< per function: +1 rose through zero, -1 fell, 0 did not cross
};

/// From IDA's last point (tn, y, yp) (size n) and the probe lengths `probes` [s] (tried in
/// order, e.g. a few times the step IDA last tried, then its last completed step): the first
/// probe over which some function g_k changes sign along y + (t - tn) y' (in its direction
/// when `directions` asks for one: +1 rising only, -1 falling only) gives the crossing, located
/// by bisection to rounding of t. None when no function changes sign (a failure of another
/// kind, reported as such).
std::optional<BlockedCrossing> findBlockedCrossing(const SwitchingFunctions& g, int count,
                                                   const std::vector<int>& directions, double tn,
                                                   const std::vector<double>& y,
                                                   const std::vector<double>& yp,
                                                   const std::vector<double>& probes);

}  // namespace ergon::solver
