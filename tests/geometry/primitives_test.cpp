// Primitive solids: sizes, triangle counts, closed outward topology, the equal-volume and
// inscribed fits, rigid transforms (reflections keep the normals outward) and bad arguments.

#include "ergon/geometry/primitives.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "ergon/geometry/mesh_check.h"
#include "geometry_test_util.h"

namespace ergon::geometry {
namespace {

using test::contains;
using test::inputErrorOf;
using test::relativeError;

constexpr double kPi = 3.14159265358979323846;

// Box: 8 corners, 12 triangles, the given sides, centred, closed and outward.
TEST(Primitives, Box) {
  const TriangleMesh box = makeBox(0.075, 0.03, 0.02);
  EXPECT_EQ(box.vertexCount(), 8u);
  EXPECT_EQ(box.triangleCount(), 12u);
  EXPECT_EQ(box.boundingBox().size(), Eigen::Vector3d(0.075, 0.03, 0.02));
  EXPECT_EQ(box.boundingBox().centre(), Eigen::Vector3d::Zero());
  const MeshCheck c = checkClosedOriented(box);
  EXPECT_TRUE(c.closedOrientedOutward());
  EXPECT_NEAR(c.signedVolume, 0.075 * 0.03 * 0.02, 1e-18);
}

// Cylinder along each axis: 4N triangles, height along the axis, circumradius per the fit,
// volume πr²h for the equal-volume fit.
TEST(Primitives, Cylinder) {
  const double r = 0.02, h = 0.093;
  const int n = 128;
  const double theta = 2 * kPi / n;
  for (int axis = 0; axis < 3; ++axis) {
    const TriangleMesh mesh = makeCylinder(r, h, n, axis);
    EXPECT_EQ(mesh.triangleCount(), 4u * n);
    EXPECT_EQ(mesh.vertexCount(), 2u * n + 2);
    const MeshCheck c = checkClosedOriented(mesh);
    EXPECT_TRUE(c.closedOrientedOutward());
    EXPECT_LT(relativeError(c.signedVolume, kPi * r * r * h), 1e-13);
    EXPECT_NEAR(mesh.boundingBox().size()[axis], h, 1e-15);
    // Vertex 0 is on the ring at distance R from the axis.
    Eigen::Vector3d radial = mesh.vertices[0];
    radial[axis] = 0;
    EXPECT_NEAR(radial.norm(), r * std::sqrt(theta / std::sin(theta)), 1e-15);
  }
  const TriangleMesh inscribed = makeCylinder(r, h, n, 2, RoundFit::kInscribed);
  EXPECT_NEAR(inscribed.vertices[5].head<2>().norm(), r, 1e-15);
  EXPECT_LT(relativeError(checkClosedOriented(inscribed).signedVolume,
                          0.5 * n * r * r * std::sin(theta) * h),
            1e-13);
}

// Sphere: 2·segments·(rings-1) triangles, closed outward, exact volume for the equal-volume
// fit, vertices on the sphere for the inscribed fit.
TEST(Primitives, Sphere) {
  const TriangleMesh mesh = makeSphere(0.1, 24, 12);
  EXPECT_EQ(mesh.triangleCount(), 2u * 24 * 11);
  EXPECT_EQ(mesh.vertexCount(), 24u * 11 + 2);
  const MeshCheck c = checkClosedOriented(mesh);
  EXPECT_TRUE(c.closedOrientedOutward());
  EXPECT_LT(relativeError(c.signedVolume, 4.0 / 3.0 * kPi * 1e-3), 1e-13);
  const TriangleMesh inscribed = makeSphere(0.1, 24, 12, RoundFit::kInscribed);
  for (const Eigen::Vector3d& v : inscribed.vertices)
    EXPECT_NEAR(v.norm(), 0.1, 1e-15);
  EXPECT_TRUE(checkClosedOriented(makeSphere(1, 3, 2)).closedOrientedOutward());
}

// Transform: rotation and translation move the vertices; a reflection reverses the triangles
// so the volume stays positive.
TEST(Primitives, Transform) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()).matrix();
  const TriangleMesh moved = transform(makeBox(2, 1, 1), R, {1, 2, 3});
  EXPECT_LT((moved.boundingBox().size() - Eigen::Vector3d(1, 2, 1)).norm(), 1e-15);
  EXPECT_LT((moved.boundingBox().centre() - Eigen::Vector3d(1, 2, 3)).norm(), 1e-15);
  EXPECT_TRUE(checkClosedOriented(moved).closedOrientedOutward());

  const Eigen::Matrix3d mirror = Eigen::Vector3d(-1, 1, 1).asDiagonal();
  const TriangleMesh mirrored =
      transform(makeCylinder(1, 1, 7, 0), mirror, Eigen::Vector3d::Zero());
  const MeshCheck c = checkClosedOriented(mirrored);
  EXPECT_TRUE(c.closedOrientedOutward());
  EXPECT_GT(c.signedVolume, 0);
}

// Bad arguments are input errors naming the function and the argument.
TEST(Primitives, BadArguments) {
  EXPECT_TRUE(contains(inputErrorOf([] { makeBox(1, 0, 1); }),
                       "makeBox: the side ay must be a positive finite length"));
  EXPECT_TRUE(contains(inputErrorOf([] { makeCylinder(1, 1, 2); }),
                       "makeCylinder: at least 3 segments are needed (got 2)"));
  EXPECT_TRUE(contains(inputErrorOf([] { makeCylinder(1, 1, 8, 3); }),
                       "makeCylinder: the axis must be 0 (x), 1 (y) or 2 (z) (got 3)"));
  EXPECT_TRUE(contains(inputErrorOf([] { makeCylinder(-1, 1, 8); }),
                       "makeCylinder: the radius must be a positive finite length"));
  EXPECT_TRUE(contains(inputErrorOf([] { makeSphere(1, 8, 1); }),
                       "makeSphere: at least 3 segments and 2 rings are needed (got 8 and 1)"));
}

}  // namespace
}  // namespace ergon::geometry
