#pragma once
// The 3D view of a run: how the editor starts ergon-visual; sim::coupleVisualizer makes it
// the peer of the model's IPC blocks, as `ergon run --visual` does.

#include "ergon/sim/visual_link.h"

namespace ergon::editor {

/// How the editor starts ergon-visual: the program beside the editor (or in the build's
/// bin/ directory), offscreen when the editor itself runs offscreen. Call on the GUI thread.
sim::VisualLaunch editorVisualLaunch();

}  // namespace ergon::editor
