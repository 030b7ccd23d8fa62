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
  std::vector<int> joints;  ///< the moving joints of the script, in its order (joint 1, 2, ...):
                            ///< robot joint indices, depth first from the root
  /// The names of the script's tips, in its order: the tip first, then the other leaves
  /// (ergon-visual returns the first as px, py, pz and each as NAME_x, NAME_y, NAME_z).
  std::vector<std::string> tips;
  std::vector<std::string> warnings;
};

/// The script of the robot's tree: every moving joint at the home pose (every joint 0), depth
/// first from the root (children in the file's order), each naming the link it hangs on, with
/// its limits (a spherical or free joint: a ball or free joint at its frame at home); the parts
/// of every link (boxes, cylinders, spheres and STL meshes with their scale, one factor or one
/// per axis; other meshes are left out with a warning); the tip at the origin of the tip link
/// (--tip, else the first leaf following the first child of each link), and a further tip at
/// the origin of every other leaf link a joint moves, each named after its link. The base frame
/// is the root link's, z up in the scene. `writtenBy` names the command in the script's first
/// comment.
VisualScript makeVisualScript(const Robot& robot, const ImportSettings& settings,
                              const std::string& writtenBy = "ergon import-urdf");

}  // namespace ergon::urdf
