#pragma once
// The algebraic unknowns as functions of the states (t and the differential unknowns).
//
// Samples put back onto the constraints. IDA delivers a sample between its steps by
// interpolation, which holds the equations only to the integration's error level; for a
// model with position-level constraints (a rigid rod's length) that shows as a drift of the
// constraint of that size between steps. This corrects such a sample: the states as IDA
// interpolated them, the algebraic unknowns and the states' derivatives solved from
// F(t, y, y') = 0 by Newton's method.

#include <memory>
#include <vector>

#include "ergon/dae/compiled_dae.h"

namespace ergon::dae {

class ConsistentSample {
 public:
  explicit ConsistentSample(const CompiledDae& dae);
  /// Corrects y (algebraic entries) and yp (differential entries) in place so that
  /// F(t, y, yp) = 0 with the differential y unchanged; leaves them as they were when Newton
  /// does not converge (a singular Jacobian, non-finite values).
  void correct(double t, std::vector<double>& y, std::vector<double>& yp);

 private:
  const CompiledDae& dae_;
  std::unique_ptr<solver::DaeWorkspace> workspace_;
  std::vector<double> residual_, dy_, dyp_;  ///< F and the Jacobian's two parts (pattern order)
};

}  // namespace ergon::dae
