#pragma once
// Topology check of a triangle mesh: closed, manifold, consistently oriented, outward.

#include <cstddef>
#include <string>

#include "ergon/geometry/mesh.h"

namespace ergon::geometry {

/// Result of checkClosedOriented. Edges are undirected vertex pairs of the triangles;
/// triangles with a repeated vertex index are counted as degenerate and otherwise ignored.
struct MeshCheck {
  std::size_t triangles = 0;            ///< triangles in the mesh
  std::size_t edges = 0;                ///< distinct undirected edges
  std::size_t boundaryEdges = 0;        ///< edges used by one triangle only (holes)
  std::size_t nonManifoldEdges = 0;     ///< edges used by more than two triangles
  std::size_t inconsistentEdges = 0;    ///< edges of two triangles traversed in the same
                                        ///< direction (a flipped neighbour)
  std::size_t degenerateTriangles = 0;  ///< zero area: repeated vertex, or |cross| <= 1e-12
                                        ///< times the longest edge squared
  double signedVolume = 0.0;            ///< [m^3] enclosed volume; positive when the triangles
                                        ///< are counter-clockwise seen from outside

  /// Every edge is shared by exactly two triangles.
  bool closed() const { return boundaryEdges == 0 && nonManifoldEdges == 0; }
  /// Every edge shared by two triangles is traversed in opposite directions.
  bool consistentlyOriented() const { return inconsistentEdges == 0; }
  /// Closed, consistently oriented, outward (positive volume): fit for mass properties.
  bool closedOrientedOutward() const {
    return closed() && consistentlyOriented() && signedVolume > 0;
  }
};

/// Checks that every edge is shared by exactly two triangles traversing it in opposite
/// directions, and computes the signed enclosed volume. Throws InputError (naming
/// `nameForMessages`) for out-of-range indices or non-finite vertices.
MeshCheck checkClosedOriented(const TriangleMesh& mesh,
                              const std::string& nameForMessages = "mesh");

/// Throws InputError naming `nameForMessages` and saying what is wrong, with counts, unless
/// `check` describes a closed, consistently oriented mesh with outward normals.
void requireClosedOriented(const MeshCheck& check, const std::string& nameForMessages);

}  // namespace ergon::geometry
