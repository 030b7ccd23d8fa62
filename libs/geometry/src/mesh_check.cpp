#include "ergon/geometry/mesh_check.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "ergon/base/error.h"

namespace ergon::geometry {

namespace {

// "n thing" or "n things".
std::string count(std::size_t n, const std::string& singular, const std::string& plural) {
  return std::to_string(n) + " " + (n == 1 ? singular : plural);
}

}  // namespace

MeshCheck checkClosedOriented(const TriangleMesh& mesh, const std::string& nameForMessages) {
  checkIndicesAndFinite(mesh, nameForMessages);
  MeshCheck check;
  check.triangles = mesh.triangles.size();
  const std::size_t nv = mesh.vertices.size();
  const Eigen::Vector3d ref = mesh.boundingBox().centre();

  // Degenerate triangles, signed volume (tetrahedra from the bounding-box centre), and the
  // number of edges starting at each lower vertex index.
  std::vector<std::uint32_t> start(nv + 1, 0);
  std::vector<char> usable(mesh.triangles.size(), 0);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const Eigen::Vector3d a = mesh.vertices[static_cast<std::size_t>(tri[0])] - ref;
    const Eigen::Vector3d b = mesh.vertices[static_cast<std::size_t>(tri[1])] - ref;
    const Eigen::Vector3d c = mesh.vertices[static_cast<std::size_t>(tri[2])] - ref;
    check.signedVolume += a.dot(b.cross(c)) / 6.0;
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) {
      ++check.degenerateTriangles;
      continue;
    }
    const double longest2 =
        std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    if ((b - a).cross(c - a).norm() <= 1e-12 * longest2) ++check.degenerateTriangles;
    usable[t] = 1;
    for (int k = 0; k < 3; ++k)
      ++start[static_cast<std::size_t>(std::min(tri[k], tri[(k + 1) % 3])) + 1];
  }

  // Bucket the edges by lower vertex (counting sort); each entry holds the higher vertex
  // and the direction bit (1 when the triangle runs from the higher to the lower vertex).
  for (std::size_t v = 0; v < nv; ++v)
    start[v + 1] += start[v];
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  std::vector<std::uint32_t> entries(start[nv]);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (!usable[t]) continue;
    const auto& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const int from = tri[k], to = tri[(k + 1) % 3];
      const auto lo = static_cast<std::uint32_t>(std::min(from, to));
      const auto hi = static_cast<std::uint32_t>(std::max(from, to));
      entries[fill[lo]++] = (hi << 1) | (from > to ? 1u : 0u);
    }
  }

  // Within each bucket, group by higher vertex and classify each edge by its uses.
  for (std::size_t v = 0; v < nv; ++v) {
    const auto first = entries.begin() + start[v], last = entries.begin() + start[v + 1];
    std::sort(first, last);
    for (auto group = first; group != last;) {
      auto end = group;
      std::size_t forward = 0, backward = 0;
      while (end != last && (*end >> 1) == (*group >> 1)) {
        (*end & 1u) ? ++backward : ++forward;
        ++end;
      }
      ++check.edges;
      const std::size_t uses = forward + backward;
      if (uses == 1)
        ++check.boundaryEdges;
      else if (uses > 2)
        ++check.nonManifoldEdges;
      else if (forward != 1)
        ++check.inconsistentEdges;
      group = end;
    }
  }
  return check;
}

void requireClosedOriented(const MeshCheck& check, const std::string& nameForMessages) {
  // Collect every problem, then report them in one line.
  std::string problems;
  auto add = [&](const std::string& p) { problems += (problems.empty() ? "" : "; ") + p; };
  if (check.boundaryEdges > 0)
    add("the surface is open: " + count(check.boundaryEdges, "boundary edge", "boundary edges") +
        " (used by only one triangle)");
  if (check.nonManifoldEdges > 0)
    add(count(check.nonManifoldEdges, "non-manifold edge", "non-manifold edges") +
        " (shared by more than two triangles)");
  if (check.inconsistentEdges > 0)
    add("the triangles are not consistently oriented: " +
        count(check.inconsistentEdges, "edge is", "edges are") +
        " traversed in the same direction by both of its triangles (flipped triangles)");
  if (problems.empty() && !(check.signedVolume > 0)) {
    char volume[32];
    std::snprintf(volume, sizeof volume, "%.6g", check.signedVolume);
    if (check.signedVolume < 0)
      add(std::string("the normals point inward (enclosed volume ") + volume +
          " m^3): the triangles run clockwise seen from outside; reverse their vertex order");
    else
      add("the surface encloses no volume");
  }
  if (!problems.empty())
    throw InputError(nameForMessages +
                     ": not a closed, consistently oriented surface, so it has no mass "
                     "properties: " +
                     problems + " (" + count(check.triangles, "triangle", "triangles") + ")");
}

}  // namespace ergon::geometry
