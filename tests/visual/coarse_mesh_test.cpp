// The coarse level of detail of a window's first frame (apps/ergon-visual/coarse_mesh.h),
// checked against the analytic sphere it approximates: its size, where its vertices lie, the
// volume it encloses and its orientation (the signed volume of geometry::checkClosedOriented);
// the vertex normals it is shaded with against the sphere's radial directions.

#include "coarse_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ergon/geometry/mesh_check.h"
#include "ergon/geometry/primitives.h"

namespace ergon::visual {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(CoarseMesh, ASphereKeepsItsShapeWithAboutTheTrianglesAskedFor) {
  const double radius = 0.1;  // [m]
  const geometry::TriangleMesh fine =
      geometry::makeSphere(radius, 400, 201, geometry::RoundFit::kInscribed);
  ASSERT_EQ(fine.triangles.size(), 160000u);
  const std::size_t asked = 5000;
  const geometry::TriangleMesh coarse = coarseMesh(fine, asked);

  // About the triangles asked for (the estimate 2 A / h^2 of a surface cut by cells of side h).
  EXPECT_GT(coarse.triangles.size(), asked / 3);
  EXPECT_LT(coarse.triangles.size(), 3 * asked);

  // Every vertex is a mean of points on the sphere within one cell: inside it, and no deeper
  // than the cell's diagonal, with h from the sphere's area 4 pi r^2.
  const double h = std::sqrt(2.0 * 4.0 * kPi * radius * radius / static_cast<double>(asked));
  for (const Eigen::Vector3d& v : coarse.vertices) {
    EXPECT_LE(v.norm(), radius * (1.0 + 1e-12));
    EXPECT_GE(v.norm(), radius - std::sqrt(3.0) * h);
  }
  for (const auto& t : coarse.triangles)
    for (int k : t) {
      ASSERT_GE(k, 0);
      ASSERT_LT(static_cast<std::size_t>(k), coarse.vertices.size());
    }

  // Outward as the fine mesh, enclosing nearly the ball's volume 4/3 pi r^3.
  const geometry::MeshCheck check = geometry::checkClosedOriented(coarse, "coarse sphere");
  const double ball = 4.0 / 3.0 * kPi * radius * radius * radius;
  EXPECT_GT(check.signedVolume, 0.9 * ball);
  EXPECT_LT(check.signedVolume, 1.0 * ball);
}

TEST(CoarseMesh, ASmallMeshIsLeftAsItIs) {
  const geometry::TriangleMesh box = geometry::makeBox(0.1, 0.2, 0.3);
  const geometry::TriangleMesh same = coarseMesh(box, 20);
  EXPECT_EQ(same.triangles, box.triangles);
  ASSERT_EQ(same.vertices.size(), box.vertices.size());
  for (std::size_t i = 0; i < box.vertices.size(); ++i)
    EXPECT_EQ(same.vertices[i], box.vertices[i]);
}

TEST(CoarseMesh, AMeshWithoutAreaIsLeftAsItIs) {
  // Triangles of one point each: no area, no cell size.
  geometry::TriangleMesh flat;
  flat.vertices = {Eigen::Vector3d::Zero()};
  flat.triangles.assign(100, {0, 0, 0});
  EXPECT_EQ(coarseMesh(flat, 10).triangles.size(), 100u);
}

// The vertex normals a coarse mesh is shaded with: on a sphere about the radial direction
// (within the angle one grid cell subtends, h / r), outward.
TEST(CoarseMesh, ASphereVertexNormalsPointOutward) {
  const double radius = 0.1;  // [m]
  const geometry::TriangleMesh coarse =
      coarseMesh(geometry::makeSphere(radius, 400, 201, geometry::RoundFit::kInscribed), 5000);
  const std::vector<Eigen::Vector3f> normals = vertexNormals(coarse);
  ASSERT_EQ(normals.size(), coarse.vertices.size());
  const double h = std::sqrt(2.0 * 4.0 * kPi * radius * radius / 5000.0);
  for (std::size_t i = 0; i < normals.size(); ++i) {
    EXPECT_NEAR(normals[i].cast<double>().norm(), 1.0, 1e-6);
    EXPECT_GT(normals[i].cast<double>().dot(coarse.vertices[i].normalized()), std::cos(h / radius))
        << "vertex " << i;
  }
}

// One triangle: its unit normal (b - a) x (c - a) at its corners; a vertex of no triangle
// gets +z.
TEST(CoarseMesh, ATrianglesNormalIsAtItsCorners) {
  geometry::TriangleMesh mesh;
  mesh.vertices = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 2, 0), Eigen::Vector3d(0, 0, 3),
                   Eigen::Vector3d(5, 5, 5)};
  mesh.triangles = {{0, 1, 2}};
  const std::vector<Eigen::Vector3f> normals = vertexNormals(mesh);
  ASSERT_EQ(normals.size(), 4u);
  for (int k = 0; k < 3; ++k)
    EXPECT_EQ(normals[static_cast<std::size_t>(k)], Eigen::Vector3f(1, 0, 0)) << "corner " << k;
  EXPECT_EQ(normals[3], Eigen::Vector3f(0, 0, 1));
}

}  // namespace
}  // namespace ergon::visual
