#pragma once
// The visual script of a robot description for ergon-visual (docs/visual-script.md), from the
// URDF's visual geometry.

#include <string>
#include <utility>
#include <vector>

#include "ergon/urdf/import_settings.h"
#include "ergon/urdf/robot.h"

namespace ergon::urdf {

/// A visual script and the mesh files it names.
struct VisualScript {
  std::string text;
  /// (mesh file read, path written relative to the script: meshes/PART.stl)
  std::vector<std::pair<std::string, std::string>> meshes;
  std::vector<int> joints;  ///< the moving joints of the script, in its order (joint 1, 2, ...)
  std::vector<std::string> warnings;
};

/// The script of the chain from the root to the tip link (--tip, else the first leaf following
/// the first child of each link): its moving joints at the home pose (every joint 0) with their
/// limits, the parts of every link that only those joints move (boxes, cylinders, spheres and
/// STL meshes with a uniform scale; other meshes and links of other branches are left out with
/// a warning), and the tip at the origin of the tip link. The base frame is the root link's,
/// z up in the scene.
/// `writtenBy` names the command in the script's first comment.
VisualScript makeVisualScript(const Robot& robot, const ImportSettings& settings,
                              const std::string& writtenBy = "ergon import-urdf");

}  // namespace ergon::urdf
