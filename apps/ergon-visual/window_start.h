#pragma once
// The start of a window (ergon-visual's interactive and replay windows): the X window and its
// OpenGL context are made, and a first frame saying the parts are being read is drawn, while
// a PartMeshReader reads the meshes on its worker; then the robot's view is made from them on
// this thread (docs/performance.md, session 14).

#include <vtkSmartPointer.h>

#include <chrono>
#include <memory>

#include "ergon/scene/scene.h"
#include "part_meshes.h"
#include "robot_view.h"

class vtkRenderWindow;
class vtkRenderWindowInteractor;

namespace ergon::visual {

/// A window opened for a robot's view, and the view in it. Members are destroyed in reverse
/// order: the view (its renderer and actors, their OpenGL resources released while the
/// context still exists), then the interactor, then the window (finalized last).
struct OpenedWindow {
  vtkSmartPointer<vtkRenderWindow> window;
  vtkSmartPointer<vtkRenderWindowInteractor> interactor;
  std::unique_ptr<RobotView> view;
};

/// When the stages of openWindow ended (for frame_benchmark --first-frame).
struct WindowStartTimes {
  std::chrono::steady_clock::time_point opened;   ///< the X window and its context made
  std::chrono::steady_clock::time_point waiting;  ///< the frame "reading the meshes" drawn
  std::chrono::steady_clock::time_point read;     ///< the meshes taken (the worker joined)
};

/// Opens a `width` x `height` window for `scene` through its interactor (Initialize: the X
/// window, the OpenGL context), draws a frame of the script's background with the line
/// "reading the meshes of N parts", then waits for `meshes` (PartMeshReader::take; its
/// InputError passes through, the window then closes) and makes the view from them. Nothing
/// of VTK touches the meshes before the reader's worker is joined. Before that frame, one
/// not shown draws stand-ins of what the robot's first frame draws (a lit mesh with normals
/// under the script's lights, unlit lines, the axes, text), so that their
/// shaders are compiled while the meshes are read. The stages' ends go to `times` when given.
OpenedWindow openWindow(const scene::Scene& scene, int width, int height, PartMeshReader& meshes,
                        WindowStartTimes* times = nullptr);

}  // namespace ergon::visual
