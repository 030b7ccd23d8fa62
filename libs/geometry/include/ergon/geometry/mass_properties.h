#pragma once
// Mass properties of a homogeneous solid bounded by a closed triangle mesh.

#include <Eigen/Core>
#include <string>

#include "ergon/geometry/mesh.h"

namespace ergon::geometry {

/// Mass properties of a homogeneous solid, in the axes of the mesh.
struct MassProperties {
  double volume = 0.0;                                    ///< [m^3]
  double mass = 0.0;                                      ///< [kg]
  double surfaceArea = 0.0;                               ///< [m^2]
  Eigen::Vector3d centreOfMass{Eigen::Vector3d::Zero()};  ///< [m]
  /// Inertia tensor about the centre of mass, mesh axes [kg·m²]: I_xx = ∫ρ(y² + z²)dV on the
  /// diagonal, products of inertia I_xy = -∫ρ x y dV (coordinates from the centre of mass)
  /// off it. Symmetric.
  Eigen::Matrix3d inertia{Eigen::Matrix3d::Zero()};
  Eigen::Vector3d principalMoments{Eigen::Vector3d::Zero()};  ///< [kg·m²] ascending
  /// Principal axes (unit columns, right-handed): inertia = axes · diag(moments) · axesᵀ.
  Eigen::Matrix3d principalAxes{Eigen::Matrix3d::Identity()};
};

/// Mass properties of the solid bounded by `mesh` with uniform density `density` [kg/m^3],
/// by exact integration over signed tetrahedra (divergence theorem), summed relative to the
/// bounding-box centre to avoid cancellation far from the origin.
/// Throws InputError naming `nameForMessages` when the density is not positive and finite or
/// when the mesh is not closed, consistently oriented and outward (see requireClosedOriented).
MassProperties computeMassProperties(const TriangleMesh& mesh, double density,
                                     const std::string& nameForMessages = "mesh");

/// Inertia tensor [kg·m²] of `props` about `point` [m] (mesh axes), by the parallel-axis
/// theorem: I_P = I_C + m (|d|² 1 - d dᵀ) with d = C - P.
Eigen::Matrix3d inertiaAbout(const MassProperties& props, const Eigen::Vector3d& point);

}  // namespace ergon::geometry
