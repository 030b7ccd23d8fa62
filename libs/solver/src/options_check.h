#pragma once
// Validation of the inputs of integrate(): throws ergon::InputError naming the option.

#include <vector>

#include "ergon/solver/ida_solver.h"

namespace ergon::solver {

void validateInputs(const DaeSystem& system, const std::vector<double>& y0,
                    const std::vector<double>& yp0, const SolverOptions& options);

}  // namespace ergon::solver
