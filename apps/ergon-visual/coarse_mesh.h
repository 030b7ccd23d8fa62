#pragma once
// A coarse level of detail of a triangle mesh, for the first frame of a window: a part of a
// million triangles is drawn first from a few thousand, and from all of them on the next
// frame (progressive display, RobotView's Detail::CoarseFirst). No VTK.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "ergon/geometry/mesh.h"

namespace ergon::visual {

/// A coarse version of `mesh` with about `triangles` triangles (vertex clustering): the
/// vertices are gathered in the cells of a uniform grid whose side h follows from the mesh's
/// surface area A (a surface cut by cells of side h has about 2 A / h^2 triangles), each
/// cell's vertex is the mean of its vertices, and a triangle is kept when its corners fall in
/// three different cells, once (its orientation kept). A mesh that is not larger than
/// `triangles`, or has no area, is returned as it is. The result looks like the mesh seen from
/// far (details smaller than h are gone); it is for a first frame, never for measuring.
geometry::TriangleMesh coarseMesh(const geometry::TriangleMesh& mesh, std::size_t triangles);

/// Unit normals of `mesh`'s vertices (dim vertices) for smooth shading: at each vertex the mean
/// of its triangles' normals weighted by their areas ((b - a) x (c - a), outward for a mesh
/// oriented as TriangleMesh says); (0, 0, 1) for a vertex of no triangle with area. Made on
/// the reader's worker for a coarse mesh, so that the window's main thread does not compute
/// them (no splitting at sharp edges: a coarse mesh is shown for one frame).
std::vector<Eigen::Vector3f> vertexNormals(const geometry::TriangleMesh& mesh);

}  // namespace ergon::visual
