#include "ergon/geometry/mass_properties.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ergon/base/error.h"
#include "ergon/geometry/mesh_check.h"

namespace ergon::geometry {

namespace {

// Running sums of the integrals, relative to a reference point.
struct Sums {
  double det = 0.0;                                 // Σ 6 V_t (signed tetrahedra)
  Eigen::Vector3d first{Eigen::Vector3d::Zero()};   // Σ 6 V_t (a + b + c)
  Eigen::Matrix3d second{Eigen::Matrix3d::Zero()};  // Σ 6 V_t (a aᵀ + b bᵀ + c cᵀ + s sᵀ)
  double area2 = 0.0;                               // Σ 2 A_t

  void add(const Sums& o) {
    det += o.det;
    first += o.first;
    second += o.second;
    area2 += o.area2;
  }
};

}  // namespace

MassProperties computeMassProperties(const TriangleMesh& mesh, double density,
                                     const std::string& nameForMessages) {
  // Arguments and topology.
  if (!(density > 0) || !std::isfinite(density)) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", density);
    throw InputError(nameForMessages + ": the density must be a positive finite number (got " +
                     text + " kg/m^3)");
  }
  requireClosedOriented(checkClosedOriented(mesh, nameForMessages), nameForMessages);

  // Sum over the tetrahedra (r, a, b, c) with r the bounding-box centre, in blocks so that
  // rounding errors grow with the block count rather than the triangle count. For the
  // tetrahedron (0, a, b, c) of volume V: ∫dV = V, ∫x dV = V s/4, ∫x xᵀ dV = V/20 (Σ vvᵀ + s sᵀ)
  // with s = a + b + c.
  const Eigen::Vector3d ref = mesh.boundingBox().centre();
  constexpr std::size_t kBlock = 1024;
  Sums total;
  for (std::size_t begin = 0; begin < mesh.triangles.size(); begin += kBlock) {
    Sums block;
    const std::size_t end = std::min(mesh.triangles.size(), begin + kBlock);
    for (std::size_t t = begin; t < end; ++t) {
      const auto& tri = mesh.triangles[t];
      const Eigen::Vector3d a = mesh.vertices[static_cast<std::size_t>(tri[0])] - ref;
      const Eigen::Vector3d b = mesh.vertices[static_cast<std::size_t>(tri[1])] - ref;
      const Eigen::Vector3d c = mesh.vertices[static_cast<std::size_t>(tri[2])] - ref;
      const Eigen::Vector3d s = a + b + c;
      const double det = a.dot(b.cross(c));
      block.det += det;
      block.first += det * s;
      block.second +=
          det * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
      block.area2 += (b - a).cross(c - a).norm();
    }
    total.add(block);
  }

  // Volume, centre of mass, second moments about the centre of mass.
  MassProperties p;
  p.volume = total.det / 6.0;
  p.mass = density * p.volume;
  p.surfaceArea = total.area2 / 2.0;
  const Eigen::Vector3d offset = total.first / (24.0 * p.volume);  // centroid - ref
  p.centreOfMass = ref + offset;
  Eigen::Matrix3d second = total.second / 120.0 - p.volume * offset * offset.transpose();
  second = 0.5 * (second + second.transpose());

  // Inertia tensor: I = ρ (tr(S) 1 - S) with S = ∫ x xᵀ dV about the centre of mass.
  p.inertia = density * (second.trace() * Eigen::Matrix3d::Identity() - second);

  // Principal moments and right-handed principal axes.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(p.inertia);
  p.principalMoments = eigen.eigenvalues();
  p.principalAxes = eigen.eigenvectors();
  if (p.principalAxes.determinant() < 0) p.principalAxes.col(2) *= -1.0;
  return p;
}

Eigen::Matrix3d inertiaAbout(const MassProperties& props, const Eigen::Vector3d& point) {
  // Parallel-axis theorem.
  const Eigen::Vector3d d = props.centreOfMass - point;
  return props.inertia +
         props.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
}

}  // namespace ergon::geometry
