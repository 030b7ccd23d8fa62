#pragma once
// Reading URDF (tinyxml2) into a Robot description.

#include <map>
#include <string>

#include "ergon/urdf/robot.h"

namespace ergon::urdf {

struct ReadOptions {
  /// `package://NAME/...` mesh paths resolve to DIR/... (--package NAME=DIR).
  std::map<std::string, std::string> packages;
};

/// Reads `text`, the URDF of the file `fileName` (mesh paths without a scheme are relative to
/// its directory). Throws InputError "FILE:LINE: <element ...>: problem" for malformed XML, a
/// joint whose parent or child link does not exist, a link with two parents, a cycle, several
/// roots, a non-positive-definite inertia, a mesh file that does not exist, a floating, planar
/// or unknown joint type, and malformed numbers. `<transmission>`, `<gazebo>`, `<collision>`,
/// `<dynamics>` and other elements the description does not hold are skipped (non-zero damping
/// or friction with a warning in Robot::warnings).
Robot parseUrdf(const std::string& text, const std::string& fileName,
                const ReadOptions& options = {});

/// parseUrdf of the file at `path`.
Robot readUrdf(const std::string& path, const ReadOptions& options = {});

}  // namespace ergon::urdf
