#pragma once
// A run of a system without states (every unknown algebraic, or none left after reduction: a
// resistor network behind a source). There is nothing to integrate: the algebraic system is
// solved at each sample time, from the solution at the sample before, by the Newton iteration
// of algebraic_unknowns.h, and the samples go to the sink as any run's do.

#include "ergon/solver/ida_solver.h"
#include "sample_times.h"

namespace ergon::solver {

/// Whether `system` has no differential unknown.
bool hasNoStates(const DaeSystem& system);

/// The run of such a system over `times`; Failed, naming the time and the element of the
/// largest residual, where Newton finds no solution.
RunResult solveAtSamples(const DaeSystem& system, const std::vector<double>& y0,
                         const std::vector<double>& yp0, const SampleTimes& times,
                         const SampleSink& sink, const ProgressCallback& progress);

}  // namespace ergon::solver
