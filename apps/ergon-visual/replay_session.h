#pragma once
// The replay mode: the robot posed along a results file of `ergon run` (results_file.h), off
// screen as snapshots at given times, or in a window played at real time with a time slider.
// Several files play together: the first as the script's robot, the others as translucent
// ghosts in colours of their own (kGhostColours), each with its tip trail, under one slider
// over the span of all of them (each run held at its ends outside its own span).

#include <vector>

#include "command_line.h"
#include "ergon/scene/scene.h"
#include "part_meshes.h"
#include "results_file.h"

namespace ergon::visual {

/// Writes options.snapshot at each options.snapshotTimes (pose interpolated, times clamped to
/// the file; file names by snapshotFileName), or at the last row without times; with
/// options.trail the tip's path up to each time is drawn. Returns the
/// exit status (0 done, 1 a snapshot could not be written).
int runReplayOffscreen(const Options& options, const scene::Scene& scene,
                       const std::vector<Results>& results);

/// Opens a window playing `results` at real time: space play/pause, a time slider along the
/// bottom, left/right arrows one row back/forward while paused, r reset view, t show or hide
/// the tip trail (the tip's path up to the time shown; on from the start with options.trail),
/// c clear it, m reload the parts that look like millimetres at 0.001 times their scale
/// (RobotView::rescaleMillimetreParts), q quit. With several runs the trails are on from the start.
/// The window opens while `meshes` (a reader of `scene`'s parts, Detail::CoarseFirst) are read
/// (window_start.h). Returns the exit status (0) when the window is closed.
int runReplayInteractive(const Options& options, const scene::Scene& scene,
                         const std::vector<Results>& results, PartMeshReader& meshes);

}  // namespace ergon::visual
