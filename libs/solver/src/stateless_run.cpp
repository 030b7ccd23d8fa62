// Runs of systems without states (see stateless_run.h).

#include "stateless_run.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "algebraic_unknowns.h"

namespace ergon::solver {

bool hasNoStates(const DaeSystem& system) {
  const auto& ids = system.differentialIds();
  return std::none_of(ids.begin(), ids.end(), [](double id) { return id != 0.0; });
}

RunResult solveAtSamples(const DaeSystem& system, const std::vector<double>& y0,
                         const std::vector<double>& yp0, const SampleTimes& times,
                         const SampleSink& sink, const ProgressCallback& progress) {
  RunResult result;
  result.statistics.linearSolver = "none: Newton at each sample";
  std::vector<double> y = y0, yp = yp0;
  ConsistentSample newton(system);
  auto workspace = system.makeWorkspace();
  std::vector<double> r(static_cast<size_t>(system.size()));
  for (size_t k = 0; k < times.size(); ++k) {
    const double t = times[k];  // [s]
    if (system.size() > 0 && !newton.correct(t, y, yp)) {
      // The equation with the largest residual left, by its element.
      system.residual(*workspace, t, y.data(), yp.data(), r.data());
      size_t worst = 0;
      for (size_t i = 1; i < r.size(); ++i)
        if (!(std::fabs(r[i]) <= std::fabs(r[worst]))) worst = i;
      char where[256];
      std::snprintf(where, sizeof where,
                    "no solution of the algebraic equations at t = %.10g s (the model has no "
                    "states): Newton's method did not converge; the largest residual is %.6g",
                    t, r[worst]);
      result.status = RunStatus::Failed;
      result.failureTime = t;
      result.message = std::string(where) + ", in an equation of element " +
                       system.equationElement(static_cast<int>(worst));
      return result;
    }
    sink(t, y.data(), yp.data());
    if (progress && !progress(t, times[times.size() - 1])) {
      result.status = RunStatus::Cancelled;
      return result;
    }
  }
  return result;
}

}  // namespace ergon::solver
