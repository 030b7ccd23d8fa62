#include "ergon/scene/part_mesh.h"

#include <Eigen/Core>

#include "ergon/base/error.h"
#include "ergon/geometry/primitives.h"

namespace ergon::scene {

geometry::TriangleMesh partMesh(const Part& part, geometry::StlInfo* info) {
  const std::string label = part.where + ": part " + part.name + ": ";
  try {
    switch (part.shape) {
      // A file: readStl scales the vertices itself.
      case PartShape::kFile:
        return geometry::readStl(part.resolvedPath.string(), part.scale, info);
      // Primitives: centred at the part's origin, sizes scaled; cylinders along z.
      case PartShape::kBox: {
        const Eigen::Vector3d s = part.scale * part.sides;
        return geometry::makeBox(s.x(), s.y(), s.z());
      }
      case PartShape::kCylinder:
        return geometry::makeCylinder(part.scale * part.radius, part.scale * part.height,
                                      part.segments, 2);
      case PartShape::kSphere:
        return geometry::makeSphere(part.scale * part.radius, part.segments,
                                    part.segments / 2 < 2 ? 2 : part.segments / 2);
    }
  } catch (const InputError& e) {
    // Name the script line that declared the part.
    throw InputError(label + e.what());
  }
  throw InternalError(label + "unknown part shape");
}

geometry::TriangleMesh partMeshWithWarnings(const Part& part, std::vector<std::string>& warnings) {
  geometry::StlInfo info;
  geometry::TriangleMesh mesh = partMesh(part, &info);
  for (const std::string& w : info.warnings)
    warnings.push_back(part.where + ": part " + part.name + ": " + w);
  return mesh;
}

}  // namespace ergon::scene
