#pragma once
// The rendering half of ergon-visual (VTK: the robot's view, the windows, snapshots) is the
// module libergon-visual-render.so in the lib directory beside the program's bin directory,
// loaded the first time the program renders. The program itself does not link VTK: loading
// VTK's ~80 libraries takes longer than the robot's whole run, and a coupled run off screen
// that writes no snapshot answers the simulation without it.

#include <memory>
#include <string>
#include <vector>

#include "command_line.h"
#include "ergon/scene/pose.h"
#include "ergon/scene/scene.h"
#include "part_meshes.h"
#include "results_file.h"

namespace ergon::visual {

/// An off-screen view of a robot for snapshots (RobotView behind it).
class SnapshotView {
 public:
  virtual ~SnapshotView() = default;
  /// Places the parts by `pose` (parts of joints outside their limits in red) and sets the
  /// text under the robot.
  virtual void show(const scene::Pose& pose, const std::string& text) = 0;
  /// Power view: the links coloured by `watts` on a scale of `scale` [W] for the next show()
  /// (RobotView::showPower).
  virtual void showPower(double scale, const std::vector<double>& watts) = 0;
  /// The tip trail (RobotView::setTrailVisible, addTrailPoint).
  virtual void setTrailVisible(bool visible) = 0;
  virtual void addTrailPoint(const Eigen::Vector3d& tipInScene) = 0;
  /// Renders and writes the image to `file` (PNG); returns the time taken [ms]. Throws Error
  /// when the file cannot be written.
  virtual double write(const std::string& file) = 0;
};

/// What the module provides. The functions throw InputError for a part whose mesh cannot be
/// read (naming the script line), like the rest of the program.
struct RenderModule {
  /// An off-screen view of `scene` (kept by reference) at `width` x `height` pixels.
  std::unique_ptr<SnapshotView> (*makeSnapshotView)(const scene::Scene& scene, int width,
                                                    int height);
  /// The window (interactive_session.h), opened while `meshes` (started by the program
  /// before it loaded this module) are read; returns the exit status.
  int (*runInteractive)(const Options& options, const scene::Scene& scene,
                        std::vector<double> joints, PartMeshReader& meshes);
  /// Replay off screen and in a window (replay_session.h); return the exit status.
  int (*runReplayOffscreen)(const Options& options, const scene::Scene& scene,
                            const std::vector<Results>& results);
  int (*runReplayInteractive)(const Options& options, const scene::Scene& scene,
                              const std::vector<Results>& results, PartMeshReader& meshes);
};

/// The name of the function the module exports: `const RenderModule* NAME()`.
inline constexpr const char* kRenderModuleEntry = "ergonVisualRenderModule";
/// The module's file name.
inline constexpr const char* kRenderModuleFile = "libergon-visual-render.so";

/// Loads the module (once) from ../lib beside the running program (or the program's own
/// directory). Throws Error naming the file and the loader's reason when it cannot.
const RenderModule& renderModule();

}  // namespace ergon::visual
