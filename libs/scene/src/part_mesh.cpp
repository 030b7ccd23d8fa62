#include "ergon/scene/part_mesh.h"

#include <Eigen/Core>
#include <string>
#include <utility>

#include "ergon/base/error.h"
#include "ergon/geometry/primitives.h"

namespace ergon::scene {

namespace {

// True when the part's scale is the same along x, y and z.
bool uniform(const Part& part) {
  return part.scale.x() == part.scale.y() && part.scale.x() == part.scale.z();
}

// `mesh` with every vertex multiplied by `scale` along x, y and z.
geometry::TriangleMesh scaled(geometry::TriangleMesh mesh, const Eigen::Vector3d& scale) {
  for (Eigen::Vector3d& v : mesh.vertices)
    v = v.cwiseProduct(scale);
  return mesh;
}

// The STL file of `part` in metres. A uniform scale is the reader's (which checks the units
// after it); a non-uniform one multiplies the vertices read unscaled, and the units check is
// made again on the scaled mesh (the reader's, of the unscaled one, is its last warning).
geometry::TriangleMesh fileMesh(const Part& part, geometry::StlInfo* info) {
  const std::string path = part.resolvedPath.string();
  if (uniform(part)) return geometry::readStl(path, part.scale.x(), info);
  geometry::StlInfo read;
  geometry::TriangleMesh raw = geometry::readStl(path, 1.0, &read);
  if (raw.boundingBox().diagonal() > geometry::kLargeMeshDiagonal) read.warnings.pop_back();
  geometry::TriangleMesh mesh = scaled(std::move(raw), part.scale);
  if (looksLikeMillimetres(part, mesh))
    read.warnings.push_back(path + ": the bounding-box diagonal after the scale is " +
                            std::to_string(mesh.boundingBox().diagonal()) +
                            " m: the mesh is probably in millimetres where metres are expected; "
                            "use a scale 0.001 times the one given");
  if (info) *info = read;
  return mesh;
}

}  // namespace

bool looksLikeMillimetres(const Part& part, const geometry::TriangleMesh& mesh) {
  return part.shape == PartShape::kFile &&
         mesh.boundingBox().diagonal() > geometry::kLargeMeshDiagonal;
}

geometry::TriangleMesh partMesh(const Part& part, geometry::StlInfo* info) {
  const std::string label = part.where + ": part " + part.name + ": ";
  try {
    switch (part.shape) {
      case PartShape::kFile:
        return fileMesh(part, info);
      // Primitives: centred at the part's origin, sizes scaled (round ones made at their own
      // size and stretched when the scale is not uniform); cylinders along z.
      case PartShape::kBox: {
        const Eigen::Vector3d s = part.scale.cwiseProduct(part.sides);
        return geometry::makeBox(s.x(), s.y(), s.z());
      }
      case PartShape::kCylinder:
        if (!uniform(part))
          return scaled(geometry::makeCylinder(part.radius, part.height, part.segments, 2),
                        part.scale);
        return geometry::makeCylinder(part.scale.x() * part.radius, part.scale.x() * part.height,
                                      part.segments, 2);
      case PartShape::kSphere: {
        const int bands = part.segments / 2 < 2 ? 2 : part.segments / 2;
        if (!uniform(part))
          return scaled(geometry::makeSphere(part.radius, part.segments, bands), part.scale);
        return geometry::makeSphere(part.scale.x() * part.radius, part.segments, bands);
      }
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
