#pragma once
// The interactive mode: a window with a trackball camera, the base frame's axes and a text of
// the joint values; coupled to a simulation (--pipe) or posed by hand with the keys.

#include <vector>

#include "command_line.h"
#include "ergon/scene/scene.h"
#include "part_meshes.h"

namespace ergon::visual {

/// Opens the window showing `scene` at `joints` (dim n), connects to options.pipe when given,
/// and runs until the window is closed. Keys: 1..9 select a joint, arrows change it (when no
/// simulation is connected), 0 home, r resets the view, t shows or hides the tip trail (on
/// from the start with options.trail), c clears it, p replays the steps of a session that has
/// ended (at wall-clock speed), m reloads the parts that look like millimetres at 0.001 times
/// their scale (RobotView::rescaleMillimetreParts), q quits. The window opens while `meshes` (a
/// reader of `scene`'s parts, Detail::CoarseFirst) are read (window_start.h). Returns the exit
/// status.
int runInteractive(const Options& options, const scene::Scene& scene, std::vector<double> joints,
                   PartMeshReader& meshes);

}  // namespace ergon::visual
