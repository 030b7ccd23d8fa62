// Framing the view: the reach of a one-joint arm against its analytic sweep, the camera that
// fits a point set (every point projected inside the view angles, the tighter side touched),
// and the ground grid's plane, spacing and extent.

#include "ergon/scene/framing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "ergon/scene/script_parser.h"

namespace ergon::scene {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A unit box [-0.5, 0.5]^3 scaled by `s`.
geometry::BoundingBox box(const Eigen::Vector3d& s) {
  geometry::BoundingBox b;
  b.min = -0.5 * s;
  b.max = 0.5 * s;
  return b;
}

// An arm of length 1 m along x on a vertical revolute joint limited to ±90°, a 0.2 m base box.
Scene arm() {
  return parseScriptText(
      "robot arm\n"
      "joint 1 revolute axis 0 0 1 point 0 0 0 limits -90 90\n"
      "part base box 0.2 0.2 0.2 link 0\n"
      "part rod box 1 0.02 0.02 link 1 position 0.5 0 0\n"
      "tip 1 0 0\n",
      "arm.visual", ".");
}

TEST(Reach, ArmSweepsHalfACircle) {
  const Scene s = arm();
  const Reach r = reachOf(s, {box({0.2, 0.2, 0.2}), box({1.0, 0.02, 0.02})});
  // Home: the base and the rod along x, to x = 1 m.
  EXPECT_NEAR(r.home.max.x(), 1.0, 1e-12);
  EXPECT_NEAR(r.home.min.y(), -0.1, 1e-12);
  // At ±90° the rod's end is at y = ±1 m (its 0.02 m width then lies along x); no corner of
  // the rod ever passes the circle through its end corners, radius sqrt(1 + 0.01²).
  EXPECT_NEAR(r.all.max.y(), 1.0, 1e-9);
  EXPECT_NEAR(r.all.min.y(), -1.0, 1e-9);
  EXPECT_LE(r.all.max.x(), std::sqrt(1.0 + 0.01 * 0.01) + 1e-12);
  EXPECT_NEAR(r.all.min.x(), -0.1, 1e-9);  // the base box; the rod never points back
  for (const Eigen::Vector3d& p : r.points) {
    EXPECT_TRUE((p.array() >= r.all.min.array() - 1e-12).all());
    EXPECT_TRUE((p.array() <= r.all.max.array() + 1e-12).all());
  }
}

TEST(Frame, EveryPointIsInsideTheViewAndTheTighterSideIsTouched) {
  // Seeded points in a flat slab, viewed from an oblique direction.
  std::vector<Eigen::Vector3d> points;
  unsigned seed = 12345;
  auto uniform = [&seed] {
    seed = seed * 1103515245u + 12345u;
    return static_cast<double>((seed >> 8) & 0xffff) / 65535.0 - 0.5;
  };
  for (int i = 0; i < 500; ++i)
    points.emplace_back(2.0 * uniform() + 3.0, uniform(), 0.2 * uniform());
  Camera camera;
  camera.position = {1.0, -2.0, 1.5};
  camera.focalPoint = {0.0, 0.0, 0.0};
  camera.viewUp = {0.0, 0.0, 1.0};
  camera.viewAngle = 30.0;
  const double aspect = 800.0 / 600.0;
  const View v = frame(points, camera, aspect, 0.05);

  // The direction is the script's; up is perpendicular to it.
  const Eigen::Vector3d d = (v.position - v.focalPoint).normalized();
  EXPECT_NEAR(d.dot((camera.position - camera.focalPoint).normalized()), 1.0, 1e-12);
  EXPECT_NEAR(v.viewUp.dot(d), 0.0, 1e-12);
  EXPECT_EQ(v.viewAngle, 30.0);

  // Project every point: inside both half-angles (less the margin), one of them touched.
  const Eigen::Vector3d right = v.viewUp.cross(d);
  const double tanV = std::tan(15.0 * kPi / 180.0), tanH = tanV * aspect;
  double worst = 0.0;
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d q = p - v.position;
    const double depth = -q.dot(d);
    ASSERT_GT(depth, 0.0);
    const double fill =
        std::max(std::abs(q.dot(right)) / depth / tanH, std::abs(q.dot(v.viewUp)) / depth / tanV);
    worst = std::max(worst, fill);
  }
  EXPECT_LE(worst, 1.0 / 1.05 + 1e-9);
  EXPECT_GE(worst, 1.0 / 1.05 - 0.02);
}

TEST(GroundGrid, LiesUnderTheBaseAndCoversTheReach) {
  const Scene s = arm();
  const Reach r = reachOf(s, {box({0.2, 0.2, 0.2}), box({1.0, 0.02, 0.02})});
  const Grid g = groundGrid(s, r);
  // The floor: the base box's bottom, z = -0.1; lines along x and y.
  EXPECT_NEAR(g.centre.z(), -0.1, 1e-12);
  EXPECT_NEAR(g.u.dot(Eigen::Vector3d::UnitX()), 1.0, 1e-12);
  EXPECT_NEAR(g.v.dot(Eigen::Vector3d::UnitY()), 1.0, 1e-12);
  // A nice spacing: 1, 2 or 5 times a power of ten, about a tenth of the reach (2 m across).
  const double mantissa = g.spacing / std::pow(10.0, std::floor(std::log10(g.spacing)));
  EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 ||
              std::abs(mantissa - 5) < 1e-9)
      << g.spacing;
  EXPECT_NEAR(g.spacing, 0.2, 1e-12);
  EXPECT_EQ(g.lines % 2, 1);
  // It covers the footprint of the reach.
  const double half = 0.5 * (g.lines - 1) * g.spacing;
  EXPECT_LE(g.centre.x() - half, r.all.min.x());
  EXPECT_GE(g.centre.x() + half, r.all.max.x());
  EXPECT_LE(g.centre.y() - half, r.all.min.y());
  EXPECT_GE(g.centre.y() + half, r.all.max.y());
}

}  // namespace
}  // namespace ergon::scene
