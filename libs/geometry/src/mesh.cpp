#include "ergon/geometry/mesh.h"

#include <cmath>

#include "ergon/base/error.h"

namespace ergon::geometry {

BoundingBox TriangleMesh::boundingBox() const {
  // Component-wise minimum and maximum over all vertices.
  BoundingBox box;
  if (vertices.empty()) return box;
  box.min = box.max = vertices.front();
  for (const Eigen::Vector3d& v : vertices) {
    box.min = box.min.cwiseMin(v);
    box.max = box.max.cwiseMax(v);
  }
  return box;
}

void checkIndicesAndFinite(const TriangleMesh& mesh, const std::string& nameForMessages) {
  // Every vertex coordinate must be a finite number.
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (!mesh.vertices[i].allFinite())
      throw InputError(nameForMessages + ": vertex index " + std::to_string(i) +
                       " has a NaN or infinite coordinate");
  }
  // Every triangle must refer to existing vertices.
  const auto n = static_cast<long long>(mesh.vertices.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (int index : mesh.triangles[t]) {
      if (index < 0 || index >= n)
        throw InputError(nameForMessages + ": triangle index " + std::to_string(t) +
                         " refers to vertex index " + std::to_string(index) + " but the mesh has " +
                         std::to_string(n) + " vertices");
    }
  }
}

void append(TriangleMesh& mesh, const TriangleMesh& part) {
  // Copy the vertices, then the triangles with their indices shifted past the existing vertices.
  const int offset = static_cast<int>(mesh.vertices.size());
  mesh.vertices.insert(mesh.vertices.end(), part.vertices.begin(), part.vertices.end());
  mesh.triangles.reserve(mesh.triangles.size() + part.triangles.size());
  for (const auto& t : part.triangles)
    mesh.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
}

}  // namespace ergon::geometry
