#pragma once
// TriangleMesh: an indexed triangle mesh (shared vertices), the common currency of libs/geometry.

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace ergon::geometry {

/// Axis-aligned bounding box; empty (min > max) for a mesh without vertices.
struct BoundingBox {
  Eigen::Vector3d min{Eigen::Vector3d::Constant(1.0)};   ///< [m] lower corner
  Eigen::Vector3d max{Eigen::Vector3d::Constant(-1.0)};  ///< [m] upper corner

  /// True when the box holds no point (no vertices).
  bool empty() const { return (min.array() > max.array()).any(); }
  /// Extent along x, y, z [m]; zero for an empty box.
  Eigen::Vector3d size() const {
    return empty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(max - min);
  }
  /// Length of the diagonal [m]; zero for an empty box.
  double diagonal() const { return size().norm(); }
  /// Centre of the box [m]; the origin for an empty box.
  Eigen::Vector3d centre() const {
    return empty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(0.5 * (min + max));
  }
};

/// An indexed triangle mesh. Triangles list three vertex indices (0-based) counter-clockwise
/// seen from outside, so that (v1 - v0) x (v2 - v0) points outward for a closed solid.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;      ///< [m] vertex positions, shared by triangles
  std::vector<std::array<int, 3>> triangles;  ///< indices into `vertices`

  /// Number of triangles.
  std::size_t triangleCount() const { return triangles.size(); }
  /// Number of vertices.
  std::size_t vertexCount() const { return vertices.size(); }
  /// Axis-aligned bounding box of the vertices (also of unreferenced ones).
  BoundingBox boundingBox() const;
};

/// Throws InputError naming `nameForMessages` and the triangle when a triangle refers to a vertex
/// that does not exist or when a vertex coordinate is NaN or infinite.
void checkIndicesAndFinite(const TriangleMesh& mesh, const std::string& nameForMessages);

/// Appends `part` to `mesh` (its indices shifted), e.g. to assemble a multi-part STL.
void append(TriangleMesh& mesh, const TriangleMesh& part);

}  // namespace ergon::geometry
