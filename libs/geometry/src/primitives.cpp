#include "ergon/geometry/primitives.h"

#include <Eigen/Dense>
#include <cmath>
#include <string>
#include <utility>

#include "ergon/base/error.h"

namespace ergon::geometry {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Throws InputError unless `value` is positive and finite.
void requirePositive(const char* function, const char* what, double value) {
  if (!(value > 0) || !std::isfinite(value))
    throw InputError(std::string(function) + ": the " + what +
                     " must be a positive finite length in metres (got " + std::to_string(value) +
                     ")");
}

// Volume enclosed by a closed outward mesh (tetrahedra from the origin).
double enclosedVolume(const TriangleMesh& mesh) {
  double sum = 0.0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d& b = mesh.vertices[static_cast<std::size_t>(t[1])];
    const Eigen::Vector3d& c = mesh.vertices[static_cast<std::size_t>(t[2])];
    sum += a.dot(b.cross(c));
  }
  return sum / 6.0;
}

}  // namespace

TriangleMesh makeBox(double ax, double ay, double az) {
  requirePositive("makeBox", "side ax", ax);
  requirePositive("makeBox", "side ay", ay);
  requirePositive("makeBox", "side az", az);

  // Corner i has +x when bit 0 is set, +y for bit 1, +z for bit 2.
  TriangleMesh mesh;
  for (int i = 0; i < 8; ++i)
    mesh.vertices.emplace_back((i & 1 ? 0.5 : -0.5) * ax, (i & 2 ? 0.5 : -0.5) * ay,
                               (i & 4 ? 0.5 : -0.5) * az);

  // Two triangles per face, counter-clockwise seen from outside.
  mesh.triangles = {{0, 2, 1}, {1, 2, 3},   // -z
                    {4, 5, 6}, {5, 7, 6},   // +z
                    {0, 1, 5}, {0, 5, 4},   // -y
                    {2, 6, 7}, {2, 7, 3},   // +y
                    {0, 4, 6}, {0, 6, 2},   // -x
                    {1, 3, 7}, {1, 7, 5}};  // +x
  return mesh;
}

TriangleMesh makeCylinder(double radius, double height, int segments, int axis, RoundFit fit) {
  requirePositive("makeCylinder", "radius", radius);
  requirePositive("makeCylinder", "height", height);
  if (segments < 3)
    throw InputError("makeCylinder: at least 3 segments are needed (got " +
                     std::to_string(segments) + ")");
  if (axis < 0 || axis > 2)
    throw InputError("makeCylinder: the axis must be 0 (x), 1 (y) or 2 (z) (got " +
                     std::to_string(axis) + ")");

  // Circumradius of the N-gon: the radius itself, or scaled so that the N-gon's area is πr².
  const int n = segments;
  const double theta = 2.0 * kPi / n;
  const double r =
      fit == RoundFit::kEqualVolume ? radius * std::sqrt(theta / std::sin(theta)) : radius;

  // Local coordinates (u, v, w) with w along the axis map onto (x, y, z) by a cyclic
  // permutation (orientation-preserving): w = z, x or y for axis 2, 0, 1.
  auto place = [axis](double u, double v, double w) {
    if (axis == 0) return Eigen::Vector3d(w, u, v);
    if (axis == 1) return Eigen::Vector3d(v, w, u);
    return Eigen::Vector3d(u, v, w);
  };

  // Vertices: bottom ring 0..n-1, top ring n..2n-1, bottom centre 2n, top centre 2n+1.
  TriangleMesh mesh;
  mesh.vertices.reserve(static_cast<std::size_t>(2 * n + 2));
  for (int ring = 0; ring < 2; ++ring) {
    const double w = ring == 0 ? -0.5 * height : 0.5 * height;
    for (int i = 0; i < n; ++i)
      mesh.vertices.push_back(place(r * std::cos(i * theta), r * std::sin(i * theta), w));
  }
  mesh.vertices.push_back(place(0, 0, -0.5 * height));
  mesh.vertices.push_back(place(0, 0, 0.5 * height));

  // Side quads as two triangles each, then the two caps as fans; all counter-clockwise
  // seen from outside.
  mesh.triangles.reserve(static_cast<std::size_t>(4 * n));
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    mesh.triangles.push_back({i, j, n + j});
    mesh.triangles.push_back({i, n + j, n + i});
    mesh.triangles.push_back({2 * n, j, i});
    mesh.triangles.push_back({2 * n + 1, n + i, n + j});
  }
  return mesh;
}

TriangleMesh makeSphere(double radius, int segments, int rings, RoundFit fit) {
  requirePositive("makeSphere", "radius", radius);
  if (segments < 3 || rings < 2)
    throw InputError("makeSphere: at least 3 segments and 2 rings are needed (got " +
                     std::to_string(segments) + " and " + std::to_string(rings) + ")");

  // Vertices: north pole 0, latitude circles k = 1..rings-1 (segments each), south pole last.
  TriangleMesh mesh;
  const int n = segments;
  mesh.vertices.reserve(static_cast<std::size_t>(n * (rings - 1) + 2));
  mesh.vertices.emplace_back(0, 0, radius);
  for (int k = 1; k < rings; ++k) {
    const double polar = kPi * k / rings;
    for (int i = 0; i < n; ++i) {
      const double azimuth = 2.0 * kPi * i / n;
      mesh.vertices.emplace_back(radius * std::sin(polar) * std::cos(azimuth),
                                 radius * std::sin(polar) * std::sin(azimuth),
                                 radius * std::cos(polar));
    }
  }
  const int south = static_cast<int>(mesh.vertices.size());
  mesh.vertices.emplace_back(0, 0, -radius);

  // Polar fans and the bands between neighbouring circles, counter-clockwise from outside.
  auto at = [n](int k, int i) { return 1 + (k - 1) * n + i % n; };
  mesh.triangles.reserve(static_cast<std::size_t>(2 * n * (rings - 1)));
  for (int i = 0; i < n; ++i) {
    mesh.triangles.push_back({0, at(1, i), at(1, i + 1)});
    for (int k = 1; k + 1 < rings; ++k) {
      mesh.triangles.push_back({at(k, i), at(k + 1, i), at(k + 1, i + 1)});
      mesh.triangles.push_back({at(k, i), at(k + 1, i + 1), at(k, i + 1)});
    }
    mesh.triangles.push_back({south, at(rings - 1, i + 1), at(rings - 1, i)});
  }

  // Equal volume: scale about the centre by the cube root of the volume ratio.
  if (fit == RoundFit::kEqualVolume) {
    const double factor =
        std::cbrt(4.0 / 3.0 * kPi * radius * radius * radius / enclosedVolume(mesh));
    for (Eigen::Vector3d& v : mesh.vertices)
      v *= factor;
  }
  return mesh;
}

TriangleMesh transform(const TriangleMesh& mesh, const Eigen::Matrix3d& rotation,
                       const Eigen::Vector3d& translation) {
  // Move the vertices; a reflection reverses the triangles to keep them outward.
  TriangleMesh out;
  out.vertices.reserve(mesh.vertices.size());
  for (const Eigen::Vector3d& v : mesh.vertices)
    out.vertices.push_back(rotation * v + translation);
  out.triangles = mesh.triangles;
  if (rotation.determinant() < 0) {
    for (auto& t : out.triangles)
      std::swap(t[1], t[2]);
  }
  return out;
}

}  // namespace ergon::geometry
