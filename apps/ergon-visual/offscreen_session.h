#pragma once
// The off-screen modes: one snapshot at given joints, or a coupled run answering a simulation
// with snapshots at requested times. The renderer (render_module.h) is loaded only for
// snapshots.

#include <vector>

#include "command_line.h"
#include "ergon/scene/scene.h"

namespace ergon::visual {

/// Renders `scene` at `joints` (dim n) off screen and writes options.snapshot. Returns the exit
/// status (0 done, 1 rendering failed).
int runSnapshot(const Options& options, const scene::Scene& scene,
                const std::vector<double>& joints);

/// Couples to the simulation at options.pipe and answers every STEP; writes a snapshot at the
/// first step with t >= each options.snapshotTimes (or, with --snapshot alone, of the last
/// state at the end), with --power the links coloured by their drives' power and the power on
/// stdout at each snapshot. Returns the exit status: 0 when the session ended (goodbye or
/// disconnection), 1 when it could not start.
int runCoupledOffscreen(const Options& options, const scene::Scene& scene);

}  // namespace ergon::visual
