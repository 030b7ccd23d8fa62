#pragma once
// State of one run shared with the IDA callbacks through IDA's user data pointer.

#include <exception>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ergon/solver/dae_system.h"

namespace ergon::solver {

struct RunContext {
  const DaeSystem* system = nullptr;
  /// Scratch of the system, created once per run.
  std::unique_ptr<DaeWorkspace> workspace;
  /// Jacobian values in pattern order (size nnz), reused by the dense Jacobian callback.
  std::vector<double> jacobianValues;

  /// Where the last non-finite residual was seen: row (-1: none), time [s], and the first
  /// unknown that was itself non-finite (-1: all finite).
  int nanRow = -1;
  double nanTime = 0.0;
  int nanVariable = -1;
  /// Non-finite residuals since the last delivered sample. IDA retries a recoverable
  /// failure with a smaller step; past kMaxNanRetries the callback gives up, so that a
  /// residual that is NaN beyond some time does not make IDA creep towards it forever.
  int nanRetries = 0;
  static constexpr int kMaxNanRetries = 100;

  /// The switching functions of state events (SolverOptions::roots), or null.
  const std::function<void(double, const double*, const double*, double*)>* roots = nullptr;

  /// IDACalcIC runs that needed computeConsistentValues' retry (consistent_values.h).
  long consistentValueRetries = 0;

  /// Exception thrown by the system inside a callback, rethrown once IDA has returned.
  std::exception_ptr pendingException;

  /// Messages IDA sent to the error handler: warnings, and errors (kept for the failure
  /// message).
  std::vector<std::string> warnings;
  std::vector<std::string> errors;
};

}  // namespace ergon::solver
