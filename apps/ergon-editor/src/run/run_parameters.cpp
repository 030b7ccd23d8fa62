#include "run/run_parameters.h"

#include <cmath>

#include "ergon/sim/paced_exchange.h"
#include "run/visual_coupling.h"

namespace ergon::editor {

RunParameters defaultRunParameters(const model::Component& document) {
  RunParameters p;
  p.tEnd = document.run.tEnd;
  p.step = document.run.step;
  p.rtol = document.run.rtol;
  p.atol = document.run.atol;
  p.speed = editorVisualLaunch().offscreen ? 0.0 : 1.0;
  return p;
}

sim::RunRequest runRequest(const dae::BuiltModel& model, const RunParameters& params) {
  // The model's settings (max step, ...), then the dialog's values over them.
  sim::RunRequest request = sim::defaultRequest(model);
  request.solver.tEnd = params.tEnd;
  request.solver.outputStep = params.step;
  request.solver.rtol = params.rtol;
  request.solver.atol = params.atol;
  request.outputsAndVariables = params.variables;
  return request;
}

QString checkRunParameters(const RunParameters& params) {
  // Every value finite, then each one's own range.
  if (!std::isfinite(params.tEnd) || !std::isfinite(params.step) || !std::isfinite(params.rtol) ||
      !std::isfinite(params.atol))
    return QStringLiteral("Every value must be a finite number.");
  if (params.tEnd <= 0.0) return QStringLiteral("The end time must be greater than 0.");
  if (params.step <= 0.0) return QStringLiteral("The output step must be positive.");
  if (params.rtol <= 0.0) return QStringLiteral("The relative tolerance must be positive.");
  if (params.atol <= 0.0) return QStringLiteral("The absolute tolerance must be positive.");
  if (!std::isfinite(params.speed) ||
      (params.speed != 0.0 && (params.speed < sim::kMinSpeed || params.speed > sim::kMaxSpeed)))
    return QStringLiteral("The speed must be a factor from %1 to %2, or max.")
        .arg(sim::kMinSpeed)
        .arg(sim::kMaxSpeed);
  return {};
}

}  // namespace ergon::editor
