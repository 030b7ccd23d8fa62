#pragma once
// Closed, outward-oriented meshes of simple solids (the robot's parts), and rigid transforms.

#include <Eigen/Core>

#include "ergon/geometry/mesh.h"

namespace ergon::geometry {

/// How a faceted round solid is fitted to the ideal one.
enum class RoundFit {
  kEqualVolume,  ///< vertices pushed out so that the mesh has the ideal solid's volume
                 ///< (cylinder: the N-gon has the circle's area)
  kInscribed,    ///< vertices on the ideal surface (the mesh is slightly smaller)
};

/// Box with sides `ax`, `ay`, `az` [m] along x, y, z, centred at the origin (12 triangles).
/// Throws InputError unless the sides are positive and finite.
TriangleMesh makeBox(double ax, double ay, double az);

/// Cylinder of `radius` and `height` [m], centred at the origin, its axis along x, y or z
/// (`axis` 0, 1, 2), with flat caps: a prism over a regular `segments`-gon (segments >= 3),
/// 4·segments triangles. With RoundFit::kEqualVolume the circumradius is
/// radius·sqrt(2π / (N sin(2π/N))), so that the N-gon's area (and the volume) is exact; its
/// polar second moment of area is then πr⁴/2 · (2π/(N sin θ))(2 + cos θ)/3 with θ = 2π/N,
/// relatively 1 + O(θ⁴) (N = 128: +3.2e-8; N = 64: +5.2e-7).
TriangleMesh makeCylinder(double radius, double height, int segments, int axis = 2,
                          RoundFit fit = RoundFit::kEqualVolume);

/// Sphere of `radius` [m] centred at the origin: a UV sphere with `segments` meridians
/// (>= 3) and `rings` latitude bands (>= 2), poles on the z axis, 2·segments·(rings - 1)
/// triangles. With RoundFit::kEqualVolume the vertices are scaled so the volume is exact.
TriangleMesh makeSphere(double radius, int segments, int rings,
                        RoundFit fit = RoundFit::kEqualVolume);

/// `mesh` moved rigidly: x' = rotation · x + translation [m]. A `rotation` with negative
/// determinant (a reflection) also reverses each triangle, so outward stays outward.
TriangleMesh transform(const TriangleMesh& mesh, const Eigen::Matrix3d& rotation,
                       const Eigen::Vector3d& translation);

}  // namespace ergon::geometry
