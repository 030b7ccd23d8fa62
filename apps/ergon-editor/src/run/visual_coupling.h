#pragma once
// The 3D view of a run: ergon-visual started as the peer of the model's IPC blocks
// (sim::makeVisualExchange), the way `ergon run --visual` couples it.

#include "ergon/dae/model_build.h"
#include "ergon/sim/simulation.h"
#include "ergon/sim/visual_link.h"

namespace ergon::editor {

/// How the editor starts ergon-visual: the program beside the editor (or in the build's
/// bin/ directory), offscreen when the editor itself runs offscreen. Call on the GUI thread.
sim::VisualLaunch editorVisualLaunch();

/// Makes ergon-visual the peer of every IPC block of `model` that names a script; returns
/// how many blocks were coupled.
int coupleVisual(const dae::BuiltModel& model, const sim::VisualLaunch& launch,
                 sim::RunRequest& request);

}  // namespace ergon::editor
