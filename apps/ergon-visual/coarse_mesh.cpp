#include "coarse_mesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace ergon::visual {
namespace {

// The most cells along one axis (21 bits of a packed 64-bit key per axis).
constexpr double kMaxCellsPerAxis = 1 << 20;

// The triangle's corners in the same cyclic order (same orientation), its smallest first, so
// that repeats compare equal.
std::array<int, 3> canonical(int a, int b, int c) {
  if (b < a && b < c) return {b, c, a};
  if (c < a && c < b) return {c, a, b};
  return {a, b, c};
}

}  // namespace

geometry::TriangleMesh coarseMesh(const geometry::TriangleMesh& mesh, std::size_t triangles) {
  if (triangles == 0 || mesh.triangles.size() <= triangles) return mesh;

  // The cell side h [m] from the surface area: about 2 A / h^2 triangles.
  double area = 0.0;  // [m^2]
  for (const std::array<int, 3>& t : mesh.triangles) {
    const Eigen::Vector3d& p = mesh.vertices[static_cast<std::size_t>(t[0])];
    area += 0.5 * (mesh.vertices[static_cast<std::size_t>(t[1])] - p)
                      .cross(mesh.vertices[static_cast<std::size_t>(t[2])] - p)
                      .norm();
  }
  const geometry::BoundingBox box = mesh.boundingBox();
  double h = std::sqrt(2.0 * area / static_cast<double>(triangles));  // [m]
  h = std::max(h, box.size().maxCoeff() / kMaxCellsPerAxis);
  if (!(h > 0.0) || !std::isfinite(h)) return mesh;

  // Each vertex to its cell's cluster; the clusters' vertex sums and counts.
  std::unordered_map<std::uint64_t, int> clusterOfCell;
  clusterOfCell.reserve(2 * triangles);
  std::vector<int> cluster(mesh.vertices.size());
  std::vector<Eigen::Vector3d> sums;
  std::vector<int> counts;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d cell = ((mesh.vertices[i] - box.min) / h).array().floor();
    const std::uint64_t key = static_cast<std::uint64_t>(cell.x()) |
                              static_cast<std::uint64_t>(cell.y()) << 21 |
                              static_cast<std::uint64_t>(cell.z()) << 42;
    const auto [at, added] = clusterOfCell.try_emplace(key, static_cast<int>(sums.size()));
    if (added) {
      sums.emplace_back(Eigen::Vector3d::Zero());
      counts.push_back(0);
    }
    cluster[i] = at->second;
    sums[static_cast<std::size_t>(at->second)] += mesh.vertices[i];
    ++counts[static_cast<std::size_t>(at->second)];
  }

  // The clusters' means, and the triangles between three clusters, each once.
  geometry::TriangleMesh coarse;
  coarse.vertices.reserve(sums.size());
  for (std::size_t k = 0; k < sums.size(); ++k)
    coarse.vertices.emplace_back(sums[k] / static_cast<double>(counts[k]));
  for (const std::array<int, 3>& t : mesh.triangles) {
    const int a = cluster[static_cast<std::size_t>(t[0])];
    const int b = cluster[static_cast<std::size_t>(t[1])];
    const int c = cluster[static_cast<std::size_t>(t[2])];
    if (a != b && b != c && a != c) coarse.triangles.push_back(canonical(a, b, c));
  }
  std::sort(coarse.triangles.begin(), coarse.triangles.end());
  coarse.triangles.erase(std::unique(coarse.triangles.begin(), coarse.triangles.end()),
                         coarse.triangles.end());
  return coarse;
}

std::vector<Eigen::Vector3f> vertexNormals(const geometry::TriangleMesh& mesh) {
  // Each triangle's area-weighted normal added to its corners, then made unit length.
  std::vector<Eigen::Vector3d> sums(mesh.vertices.size(), Eigen::Vector3d::Zero());
  for (const std::array<int, 3>& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d n = (mesh.vertices[static_cast<std::size_t>(t[1])] - a)
                                  .cross(mesh.vertices[static_cast<std::size_t>(t[2])] - a);
    for (int k : t)
      sums[static_cast<std::size_t>(k)] += n;
  }
  std::vector<Eigen::Vector3f> normals;
  normals.reserve(sums.size());
  for (const Eigen::Vector3d& n : sums) {
    const double length = n.norm();
    normals.emplace_back(length > 0.0 ? Eigen::Vector3f((n / length).cast<float>())
                                      : Eigen::Vector3f::UnitZ());
  }
  return normals;
}

}  // namespace ergon::visual
