#pragma once
// Run parameters (what the run dialog asks) turned into the simulation's request.

#include "run/run_controller.h"

namespace ergon::editor {

/// The model's default request with the dialog's end time, step and tolerances.
sim::RunRequest runRequest(const dae::BuiltModel& model, const RunParameters& params);

/// Empty when `params` can be run, else what is wrong with them (one sentence).
QString checkRunParameters(const RunParameters& params);

}  // namespace ergon::editor
