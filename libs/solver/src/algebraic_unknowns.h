#pragma once
// The algebraic unknowns as functions of the states (t and the differential unknowns x): in
// an index-1 DAE F(t, y, y') = 0 the algebraic y and the differential y' follow from t and x.
//
// - Samples put back onto F = 0. IDA delivers a sample between its steps by interpolation,
//   which holds the equations only to the integration's error level; for a model with
//   position-level constraints (a rigid rod's length) that shows as a drift of the constraint
//   of that size. ConsistentSample solves the algebraic y and the differential y' from the
//   interpolated x by Newton's method.
// - Systems without states (a resistor network behind a source): nothing to integrate, the
//   algebraic system is solved at each sample time by the same Newton iteration.
// - Error weights. An algebraic unknown z(t, x) cannot be more accurate than the states allow:
//   an error dx moves it by dz = (dz/dx) dx. Its absolute tolerance in IDA's error test is that
//   induced error, sum_j |dz/dx_j| (rtol |x_j| + atol), when larger than atol; otherwise
//   unknowns that stay near zero (entries of a rotation matrix) hold IDA to 1/atol in their
//   Newton noise and at order 1.

#include <memory>
#include <vector>

#include "ergon/solver/dae_system.h"

namespace ergon::solver {

class ConsistentSample {
 public:
  explicit ConsistentSample(const DaeSystem& system);
  ~ConsistentSample();
  ConsistentSample(const ConsistentSample&) = delete;
  ConsistentSample& operator=(const ConsistentSample&) = delete;
  /// Corrects y (algebraic entries) and yp (differential entries) in place so that
  /// F(t, y, yp) = 0 with the differential y unchanged: Newton's method with a line search
  /// on the largest residual. Returns whether it converged (to rounding); when not, keeps the
  /// best point found if it is closer to F = 0 than the one given.
  bool correct(double t, std::vector<double>& y, std::vector<double>& yp);
  /// Its evaluations read the held relations from `modes` (DaeSystem::holdRelations; null:
  /// live, the default).
  void holdRelations(const double* modes);

 private:
  struct Data;
  std::unique_ptr<Data> data_;
};

/// Absolute tolerances per unknown for IDA's error test at (t, y, yp): atol for the
/// differential unknowns, and for each algebraic unknown z the larger of atol and the error
/// the states' tolerances induce in it (dz/dx from F's Jacobian, implicit function theorem).
/// Empty when the system has no algebraic unknowns or the Jacobian there is singular.
std::vector<double> stateInducedTolerances(const DaeSystem& system, double t,
                                           const std::vector<double>& y,
                                           const std::vector<double>& yp, double rtol, double atol);

}  // namespace ergon::solver
