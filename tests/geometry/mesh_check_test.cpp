// Topology checks: closed outward solids pass; holes, flipped triangles, inward normals,
// non-manifold and degenerate cases are counted, and mass properties refuse the bad ones
// with a message naming the file and the counts.

#include "ergon/geometry/mesh_check.h"

#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "ergon/geometry/mass_properties.h"
#include "ergon/geometry/primitives.h"
#include "geometry_test_util.h"

namespace ergon::geometry {
namespace {

using test::contains;
using test::inputErrorOf;

// The message computeMassProperties gives for `mesh` named "part.stl".
std::string massError(const TriangleMesh& mesh) {
  return inputErrorOf([&] { computeMassProperties(mesh, 1000.0, "part.stl"); });
}

// The primitives are closed and outward: every edge twice, in opposite directions.
TEST(MeshCheck, PrimitivesAreClosedAndOutward) {
  for (const TriangleMesh& mesh :
       {makeBox(1, 2, 3), makeCylinder(0.1, 0.5, 32, 0), makeSphere(1, 16, 8)}) {
    const MeshCheck c = checkClosedOriented(mesh);
    EXPECT_TRUE(c.closedOrientedOutward());
    EXPECT_EQ(c.boundaryEdges, 0u);
    EXPECT_EQ(c.nonManifoldEdges, 0u);
    EXPECT_EQ(c.inconsistentEdges, 0u);
    EXPECT_EQ(c.degenerateTriangles, 0u);
    EXPECT_EQ(c.triangles, mesh.triangleCount());
    // Euler: a closed triangle mesh of genus 0 has E = 3F/2 and V - E + F = 2.
    EXPECT_EQ(2 * c.edges, 3 * c.triangles);
    EXPECT_EQ(mesh.vertexCount() + c.triangles, c.edges + 2);
  }
  EXPECT_NEAR(checkClosedOriented(makeBox(1, 2, 3)).signedVolume, 6.0, 1e-14);
}

// A cube with one triangle removed has a hole of 3 boundary edges.
TEST(MeshCheck, OpenMeshRejected) {
  TriangleMesh mesh = makeBox(1, 1, 1);
  mesh.triangles.pop_back();
  const MeshCheck c = checkClosedOriented(mesh);
  EXPECT_FALSE(c.closed());
  EXPECT_EQ(c.boundaryEdges, 3u);
  EXPECT_EQ(c.inconsistentEdges, 0u);
  const std::string message = massError(mesh);
  EXPECT_TRUE(contains(message, "part.stl: not a closed, consistently oriented surface"));
  EXPECT_TRUE(contains(message, "the surface is open: 3 boundary edges"));
  EXPECT_TRUE(contains(message, "(11 triangles)"));
}

// One flipped triangle makes its 3 edges run the same way as their neighbours'.
TEST(MeshCheck, FlippedTriangleRejected) {
  TriangleMesh mesh = makeBox(1, 1, 1);
  std::swap(mesh.triangles[4][1], mesh.triangles[4][2]);
  const MeshCheck c = checkClosedOriented(mesh);
  EXPECT_TRUE(c.closed());
  EXPECT_FALSE(c.consistentlyOriented());
  EXPECT_EQ(c.inconsistentEdges, 3u);
  const std::string message = massError(mesh);
  EXPECT_TRUE(contains(message, "part.stl: "));
  EXPECT_TRUE(contains(message,
                       "not consistently oriented: 3 edges are traversed in the same "
                       "direction"));
}

// All triangles reversed: consistent, but the volume is negative (normals inward).
TEST(MeshCheck, InwardNormalsRejected) {
  TriangleMesh mesh = makeBox(1, 1, 2);
  for (auto& t : mesh.triangles)
    std::swap(t[1], t[2]);
  const MeshCheck c = checkClosedOriented(mesh);
  EXPECT_TRUE(c.closed());
  EXPECT_TRUE(c.consistentlyOriented());
  EXPECT_NEAR(c.signedVolume, -2.0, 1e-14);
  EXPECT_FALSE(c.closedOrientedOutward());
  EXPECT_TRUE(contains(massError(mesh), "the normals point inward (enclosed volume -2 m^3)"));
}

// A duplicated triangle makes its 3 edges non-manifold (used 3 times).
TEST(MeshCheck, NonManifoldRejected) {
  TriangleMesh mesh = makeBox(1, 1, 1);
  mesh.triangles.push_back(mesh.triangles[0]);
  const MeshCheck c = checkClosedOriented(mesh);
  EXPECT_EQ(c.nonManifoldEdges, 3u);
  EXPECT_FALSE(c.closed());
  EXPECT_TRUE(contains(massError(mesh), "3 non-manifold edges (shared by more than two"));

  // Two cubes touching along an edge are also refused (4 triangles at that edge): the second
  // cube's vertices are welded onto the first's where they coincide.
  const TriangleMesh a = makeBox(1, 1, 1);
  const TriangleMesh b = transform(makeBox(1, 1, 1), Eigen::Matrix3d::Identity(), {1, 1, 0});
  TriangleMesh pair = a;
  std::vector<int> map;
  for (const Eigen::Vector3d& v : b.vertices) {
    int index = -1;
    for (std::size_t w = 0; w < a.vertices.size(); ++w) {
      if (v == a.vertices[w]) index = static_cast<int>(w);
    }
    if (index < 0) {
      index = static_cast<int>(pair.vertices.size());
      pair.vertices.push_back(v);
    }
    map.push_back(index);
  }
  for (const auto& t : b.triangles)
    pair.triangles.push_back({map[static_cast<std::size_t>(t[0])],
                              map[static_cast<std::size_t>(t[1])],
                              map[static_cast<std::size_t>(t[2])]});
  EXPECT_EQ(pair.vertexCount(), 14u);
  EXPECT_EQ(checkClosedOriented(pair).nonManifoldEdges, 1u);
}

// A triangle with a repeated vertex is degenerate and ignored by the edge count; a zero-area
// triangle with three distinct collinear vertices is counted too.
TEST(MeshCheck, DegenerateTriangles) {
  TriangleMesh mesh = makeBox(1, 1, 1);
  mesh.triangles.push_back({0, 0, 1});
  MeshCheck c = checkClosedOriented(mesh);
  EXPECT_EQ(c.degenerateTriangles, 1u);
  EXPECT_TRUE(c.closedOrientedOutward());
  EXPECT_NEAR(computeMassProperties(mesh, 1.0).volume, 1.0, 1e-15);

  mesh.vertices.push_back(0.5 * (mesh.vertices[0] + mesh.vertices[1]));
  mesh.triangles.push_back({0, 8, 1});
  c = checkClosedOriented(mesh);
  EXPECT_EQ(c.degenerateTriangles, 2u);
}

// A doubly covered triangle is closed and consistent but encloses nothing.
TEST(MeshCheck, FlatSurfaceRejected) {
  TriangleMesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.triangles = {{0, 1, 2}, {0, 2, 1}};
  const MeshCheck c = checkClosedOriented(mesh);
  EXPECT_TRUE(c.closed());
  EXPECT_TRUE(c.consistentlyOriented());
  EXPECT_TRUE(contains(massError(mesh), "the surface encloses no volume"));
}

// Out-of-range indices and NaN vertices are input errors naming the mesh.
TEST(MeshCheck, BadIndicesAndCoordinates) {
  TriangleMesh mesh = makeBox(1, 1, 1);
  mesh.triangles[3][2] = 8;
  EXPECT_TRUE(contains(inputErrorOf([&] { checkClosedOriented(mesh, "m.stl"); }),
                       "m.stl: triangle index 3 refers to vertex index 8 but the mesh has 8 "
                       "vertices"));
  mesh = makeBox(1, 1, 1);
  mesh.vertices[5].y() = std::nan("");
  EXPECT_TRUE(contains(inputErrorOf([&] { checkClosedOriented(mesh, "m.stl"); }),
                       "m.stl: vertex index 5 has a NaN or infinite coordinate"));
}

}  // namespace
}  // namespace ergon::geometry
