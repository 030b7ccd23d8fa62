#pragma once
// The 3D view of a run: how the editor starts ergon-visual; sim::coupleVisualizer makes it
// the peer of the model's IPC blocks, as `ergon run --visual` does.

#include <QStringList>

#include "ergon/model/document.h"
#include "ergon/sim/visual_link.h"
#include "run/run_controller.h"

namespace ergon::editor {

/// How the editor starts ergon-visual: the program beside the editor (or in the build's
/// bin/ directory), offscreen when the editor itself runs offscreen. Call on the GUI thread.
sim::VisualLaunch editorVisualLaunch();

/// The launch of a run's 3D view: `base` (editorVisualLaunch) with the run dialog's program
/// (params.visualizer, else base's) and power view (sim::addPowerViewArguments, as
/// `ergon run --visualizer PROGRAM --visual-power ...` makes it).
sim::VisualLaunch runVisualLaunch(const sim::VisualLaunch& base, const RunParameters& params);

/// The values a run sends to its 3D view, the names the power view may choose from: the
/// inputs of `document`'s ipc blocks that name a script, in order, each once.
QStringList visualInputsOf(const model::Component& document);

}  // namespace ergon::editor
