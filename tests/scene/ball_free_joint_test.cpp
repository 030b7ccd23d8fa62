// Ball and free joints in the scene (docs/visual-script.md): the script statements read, their
// values counted and named (joint_values.h), and the poses of a ball joint and of a free body
// under it against forward kinematics written here, the quaternion turned into a rotation
// matrix by hand, to 1e-14.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "ergon/scene/joint_values.h"
#include "ergon/scene/pose.h"
#include "ergon/scene/script_parser.h"
#include "quaternion_rotation.h"
#include "scene_test_util.h"

namespace ergon::scene {
namespace {

using test::contains;
using test::inputErrorOf;

// A script: a ball joint at (0.1, 0.2, 0.3) whose frame a is turned 90° about x (a's y is the
// base's z), a revolute joint on it, and a free joint on the revolute's link with frame a turned
// by `axes`; a box on each link; the tip on the free body.
const char* kScript =
    "robot r\n"
    "joint 1 ball name shoulder point 0.1 0.2 0.3 rotation 90 1 0 0\n"
    "joint 2 revolute name elbow axis 0 1 0 point 0.1 0.2 0.0\n"
    "joint 3 free name flyer parent 2 point 0.4 0.2 0.0 axes 0 1 0 -1 0 0\n"
    "part upper box 0.1 0.1 0.3 link 1 position 0.1 0.2 0.15\n"
    "part fore box 0.3 0.05 0.05 link 2 position 0.25 0.2 0\n"
    "part body box 0.1 0.2 0.3 link 3 position 0.5 0.3 -0.1 rotation 30 0 0 1\n"
    "tip 0.5 0.25 0.05 link 3\n";

Scene parsed() {
  return parseScriptText(kScript, "t.visual", ".");
}

TEST(BallFreeJoints, ReadWithTheirFramesAndValues) {
  const Scene s = parsed();
  ASSERT_EQ(s.jointCount(), 3);
  EXPECT_EQ(s.joints[0].type, JointType::kBall);
  EXPECT_EQ(s.joints[2].type, JointType::kFree);
  EXPECT_EQ(s.joints[2].parent, 2);
  EXPECT_EQ(s.joints[0].point, Eigen::Vector3d(0.1, 0.2, 0.3));
  // Frame a's axes as columns: 90° about x takes y onto z; `axes` gives x and y.
  EXPECT_LT((s.joints[0].frame.col(1) - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  EXPECT_EQ(s.joints[2].frame.col(0), Eigen::Vector3d::UnitY());
  EXPECT_EQ(s.joints[2].frame.col(1), -Eigen::Vector3d::UnitX());
  // 4 + 1 + 7 values, named after the joints, the quaternions at identity at home.
  EXPECT_EQ(valueCount(s), 12);
  EXPECT_EQ(firstValue(s, 2), 5);
  EXPECT_EQ(valueNames(s),
            (std::vector<std::string>{"shoulder_qw", "shoulder_qx", "shoulder_qy", "shoulder_qz",
                                      "elbow", "flyer_x", "flyer_y", "flyer_z", "flyer_qw",
                                      "flyer_qx", "flyer_qy", "flyer_qz"}));
  EXPECT_EQ(homeValues(s), (std::vector<double>{1, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0}));
  // Home is the pose the script describes.
  const Pose home = poseAt(s, homeValues(s));
  EXPECT_LT((home.tipInBase - Eigen::Vector3d(0.5, 0.25, 0.05)).norm(), 1e-15);
}

// The pose against frames composed by hand: link 1 turns about the ball's point by
// F1 R(q1) F1ᵀ; link 2 turns about the elbow's axis; link 3 is placed by frame a of the free
// joint (its home origin p3 and axes F3 carried by link 2), moved by F3 r and turned by R(q3).
TEST(BallFreeJoints, PoseMatchesForwardKinematicsByHand) {
  const Scene s = parsed();
  std::mt19937 random(17);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double worst = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    // A quaternion of any length (the scene normalises it), an angle, a position.
    const double a = unit(random) + 1.5, b = unit(random), c = unit(random), d = unit(random);
    const double elbow = 3.0 * unit(random);
    const Eigen::Vector3d r(unit(random), unit(random), unit(random));
    const double e = unit(random), f = unit(random), g = unit(random), h = unit(random) - 1.5;
    const std::vector<double> values = {a, b, c, d, elbow, r.x(), r.y(), r.z(), e, f, g, h};
    const Pose pose = poseAt(s, values);

    // Frame by frame: x_base = R x_home + t.
    const Eigen::Vector3d p1(0.1, 0.2, 0.3);
    Eigen::Matrix3d f1;
    f1.col(0) = Eigen::Vector3d(1, 0, 0);
    f1.col(1) = Eigen::Vector3d(0, 0, 1);
    f1.col(2) = Eigen::Vector3d(0, -1, 0);
    const Eigen::Matrix3d r1 = f1 * ergon::test::rotationOfQuaternion(a, b, c, d) * f1.transpose();
    const Eigen::Vector3d t1 = p1 - r1 * p1;
    const Eigen::Vector3d p2(0.1, 0.2, 0.0);
    const double ce = std::cos(elbow), se = std::sin(elbow);
    Eigen::Matrix3d turn2;  // about +y by the right-hand rule
    turn2 << ce, 0, se, 0, 1, 0, -se, 0, ce;
    const Eigen::Matrix3d r2 = r1 * turn2;
    const Eigen::Vector3d t2 = r1 * (p2 - turn2 * p2) + t1;
    const Eigen::Vector3d p3(0.4, 0.2, 0.0);
    Eigen::Matrix3d f3;
    f3.col(0) = Eigen::Vector3d(0, 1, 0);
    f3.col(1) = Eigen::Vector3d(-1, 0, 0);
    f3.col(2) = Eigen::Vector3d(0, 0, 1);
    // The free body: its frame b at home is frame a (origin p3, axes F3); now b's origin is
    // x_a + R_a r and its axes R_a R(q3), with x_a, R_a frame a carried by link 2.
    const Eigen::Vector3d xa = r2 * p3 + t2;
    const Eigen::Matrix3d ra = r2 * f3;
    const Eigen::Vector3d xb = xa + ra * r;
    const Eigen::Matrix3d rb = ra * ergon::test::rotationOfQuaternion(e, f, g, h);
    // A point at home u = F3ᵀ (x − p3) in b's axes is now at xb + R_b u.
    auto onBody = [&](const Eigen::Vector3d& x) {
      return Eigen::Vector3d(xb + rb * (f3.transpose() * (x - p3)));
    };
    worst = std::max(worst, (pose.tipInBase - onBody(Eigen::Vector3d(0.5, 0.25, 0.05))).norm());
    for (const Eigen::Vector3d& x : {Eigen::Vector3d(0.1, 0.2, 0.15), Eigen::Vector3d(1, 2, 3)}) {
      worst = std::max(worst, (pose.linkInBase[1] * x - (r1 * x + t1)).norm());
      worst = std::max(worst, (pose.linkInBase[2] * x - (r2 * x + t2)).norm());
      worst = std::max(worst, (pose.linkInBase[3] * x - onBody(x)).norm());
    }
    // The body part's placement carried along: its own axes and origin.
    const Eigen::Isometry3d placement = s.parts[2].placement;
    const Eigen::Matrix3d partAxes = rb * f3.transpose() * placement.linear();
    worst = std::max(worst, (pose.partInBase[2].linear() - partAxes).norm());
    worst = std::max(worst,
                     (pose.partInBase[2].translation() - onBody(placement.translation())).norm());
    // No limits to flag.
    EXPECT_TRUE(pose.outsideLimits.empty());
  }
  EXPECT_LT(worst, 1e-14);
}

TEST(BallFreeJoints, BadValuesAndStatementsAreNamed) {
  const Scene s = parsed();
  std::vector<double> values = homeValues(s);
  values[1] = std::nan("");
  EXPECT_TRUE(contains(inputErrorOf([&] { poseAt(s, values); }),
                       "t.visual: the value 2 of joint 1 (shoulder) is not a finite number"));
  values = homeValues(s);
  values[8] = 0.0;  // flyer's quaternion all zero
  EXPECT_TRUE(contains(inputErrorOf([&] { poseAt(s, values); }),
                       "joint 3 (flyer): the quaternion (0.000000, 0.000000, 0.000000, "
                       "0.000000) is no rotation"));
  EXPECT_TRUE(contains(inputErrorOf([&] {
                         poseAt(s, {1, 0, 0, 0, 0});
                       }),
                       "5 joint values given for a robot with 3 joints (12 values)"));
  auto script = [](const std::string& joint) {
    return inputErrorOf(
        [&] { parseScriptText("robot r\n" + joint + "\ntip 0 0 0\n", "b.visual", "."); });
  };
  EXPECT_TRUE(contains(script("joint 1 ball point 0 0 0 axis 0 0 1"),
                       "b.visual:2: joint 1: unknown clause 'axis' (a ball joint takes name, "
                       "parent, point, and rotation or axes; it has no axis and no limits)"));
  EXPECT_TRUE(contains(script("joint 1 free point 0 0 0 limits -1 1"), "unknown clause 'limits'"));
  EXPECT_TRUE(contains(script("joint 1 ball"), "b.visual:2: joint 1: missing 'point X Y Z'"));
  EXPECT_TRUE(contains(script("joint 1 revolute axis 0 0 1 point 0 0 0 axes 1 0 0 0 1 0"),
                       "unknown clause 'axes'"));
  EXPECT_TRUE(
      contains(script("joint 1 spherical point 0 0 0"),
               "unknown joint type 'spherical' (expected revolute, prismatic, ball or free)"));
}

}  // namespace
}  // namespace ergon::scene
