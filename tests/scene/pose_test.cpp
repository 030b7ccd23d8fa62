// Scene kinematics: joint motions (rotation about an offset axis, translation), the product of
// exponentials along a chain against closed-form results, part and tip placements in the base
// and scene frames, joint limit flags and bad joint values.

#include "ergon/scene/pose.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <vector>

#include "ergon/scene/script_parser.h"
#include "scene_test_util.h"

namespace ergon::scene {
namespace {

using test::contains;
using test::inputErrorOf;

constexpr double kPi = 3.14159265358979323846;

// A joint of the given type, axis and point, without limits.
Joint makeJoint(int index, JointType type, const Eigen::Vector3d& axis,
                const Eigen::Vector3d& point) {
  Joint j;
  j.index = index;
  j.name = "j" + std::to_string(index);
  j.type = type;
  j.axis = axis.normalized();
  j.point = point;
  return j;
}

// Revolute: points on the axis stay, others turn by the right-hand rule about it.
TEST(JointMotion, RevoluteAboutOffsetAxis) {
  const Joint j = makeJoint(1, JointType::kRevolute, Eigen::Vector3d::UnitZ(), {1, 0, 0});
  const Eigen::Isometry3d m = jointMotion(j, kPi / 2);
  EXPECT_TRUE((m * Eigen::Vector3d(1, 0, 5)).isApprox(Eigen::Vector3d(1, 0, 5), 1e-15));
  EXPECT_TRUE((m * Eigen::Vector3d(2, 0, 0)).isApprox(Eigen::Vector3d(1, 1, 0), 1e-15));
  EXPECT_TRUE((m * Eigen::Vector3d(0, 0, 0)).isApprox(Eigen::Vector3d(1, -1, 0), 1e-15));
  EXPECT_TRUE(jointMotion(j, 0.0).isApprox(Eigen::Isometry3d::Identity()));
}

// Prismatic: translation by q along the axis, wherever the point is.
TEST(JointMotion, PrismaticTranslates) {
  const Joint j = makeJoint(1, JointType::kPrismatic, {0, 3, 4}, {7, 8, 9});
  const Eigen::Isometry3d m = jointMotion(j, 0.5);
  EXPECT_TRUE(m.linear().isIdentity(0));
  EXPECT_TRUE(m.translation().isApprox(Eigen::Vector3d(0, 0.3, 0.4), 1e-15));
}

// A planar RP arm: joint 1 about z through the origin, joint 2 sliding along x; the tip at
// (1, 0, 0) goes to ((1 + d) cos q, (1 + d) sin q, 0); parts follow their links.
TEST(PoseAt, ChainTipAndParts) {
  Scene s;
  s.joints.push_back(makeJoint(1, JointType::kRevolute, Eigen::Vector3d::UnitZ(), {0, 0, 0}));
  s.joints.push_back(makeJoint(2, JointType::kPrismatic, Eigen::Vector3d::UnitX(), {0, 0, 0}));
  s.tip = {1, 0, 0};
  s.tipLink = 2;
  s.baseInScene =
      Eigen::Translation3d(0, -1, 0) * Eigen::AngleAxisd(-kPi / 2, Eigen::Vector3d::UnitX());
  for (int link = 0; link <= 2; ++link) {
    Part p;
    p.name = "p" + std::to_string(link);
    p.link = link;
    p.placement =
        Eigen::Translation3d(0.5, 0, 0) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY());
    s.parts.push_back(p);
  }
  const double q = 0.7, d = 0.25;
  const Pose pose = poseAt(s, {q, d});

  // Tip: closed form, in the base and the scene frames.
  const Eigen::Vector3d want((1 + d) * std::cos(q), (1 + d) * std::sin(q), 0);
  EXPECT_LT((pose.tipInBase - want).norm(), 1e-15);
  EXPECT_LT((pose.tipInScene - Eigen::Vector3d(want.x(), -1 + want.z(), -want.y())).norm(), 1e-15);

  // Links: T_0 = 1, T_1 = rotation, T_2 = rotation · translation; scene = base pose · T_i.
  ASSERT_EQ(pose.linkInBase.size(), 3u);
  EXPECT_TRUE(pose.linkInBase[0].isApprox(Eigen::Isometry3d::Identity()));
  const Eigen::Isometry3d r(Eigen::AngleAxisd(q, Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(pose.linkInBase[1].isApprox(r, 1e-15));
  EXPECT_TRUE(pose.linkInBase[2].isApprox(r * Eigen::Translation3d(d, 0, 0), 1e-15));
  for (int i = 0; i < 3; ++i)
    EXPECT_TRUE(pose.linkInScene[static_cast<std::size_t>(i)].isApprox(
        s.baseInScene * pose.linkInBase[static_cast<std::size_t>(i)], 1e-15));

  // Parts: their link's transform times their placement.
  ASSERT_EQ(pose.partInBase.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_TRUE(pose.partInBase[i].isApprox(pose.linkInBase[i] * s.parts[i].placement, 1e-15));
    EXPECT_TRUE(pose.partInScene[i].isApprox(s.baseInScene * pose.partInBase[i], 1e-15));
  }
  EXPECT_TRUE(pose.outsideLimits.empty());
}

// Limits: at a limit is inside, beyond it is flagged with the joint's number, name and value;
// joints without limits are never flagged.
TEST(PoseAt, LimitFlags) {
  const Scene s = parseScriptText(
      "robot r\n"
      "joint 1 revolute name theta1 axis 0 0 1 point 0 0 0 limits -90 90\n"
      "joint 2 prismatic name d2 axis 1 0 0 point 0 0 0 limits 0 0.1\n"
      "joint 3 revolute axis 0 1 0 point 0 0 0\n"
      "tip 0 0 0",
      "limits.visual", ".");
  EXPECT_TRUE(poseAt(s, {0, 0.05, 0}).outsideLimits.empty());
  EXPECT_TRUE(poseAt(s, {-kPi / 2, 0, 1e6}).outsideLimits.empty());
  EXPECT_TRUE(poseAt(s, {kPi / 2, 0.1, -1e6}).outsideLimits.empty());

  const Pose one = poseAt(s, {0, 0.1 + 1e-9, 0});
  ASSERT_EQ(one.outsideLimits.size(), 1u);
  EXPECT_EQ(one.outsideLimits[0].joint, 2);
  EXPECT_EQ(one.outsideLimits[0].name, "d2");
  EXPECT_EQ(one.outsideLimits[0].value, 0.1 + 1e-9);
  EXPECT_EQ(one.outsideLimits[0].lower, 0.0);
  EXPECT_EQ(one.outsideLimits[0].upper, 0.1);

  const Pose two = poseAt(s, {-kPi / 2 - 1e-9, -0.01, 0});
  ASSERT_EQ(two.outsideLimits.size(), 2u);
  EXPECT_EQ(two.outsideLimits[0].name, "theta1");
  EXPECT_NEAR(two.outsideLimits[0].lower, -kPi / 2, 1e-15);
  EXPECT_EQ(two.outsideLimits[1].name, "d2");
  EXPECT_EQ(two.outsideLimits[1].value, -0.01);
  // The pose is still computed for values outside the limits.
  EXPECT_TRUE(two.linkInBase[1].linear().isApprox(
      Eigen::AngleAxisd(-kPi / 2 - 1e-9, Eigen::Vector3d::UnitZ()).toRotationMatrix()));
}

// A joint stepped to its limit as the arrow keys do (2° or 5 mm at a time) lands on it up to
// rounding and is not flagged; a step further is.
TEST(PoseAt, AJointSteppedExactlyToItsLimitIsWithinIt) {
  const Scene s = parseScriptText(
      "robot r\n"
      "joint 1 revolute name theta1 axis 0 0 1 point 0 0 0 limits -170 170\n"
      "joint 2 prismatic name d2 axis 1 0 0 point 0 0 0 limits -0.2 0.2\n"
      "tip 0 0 0",
      "steps.visual", ".");
  const double revoluteStep = 2.0 * kPi / 180.0, prismaticStep = 0.005;
  double q1 = 0.0, q2 = 0.0;
  for (int k = 0; k < 85; ++k)
    q1 -= revoluteStep;
  for (int k = 0; k < 40; ++k)
    q2 += prismaticStep;
  // Rounding puts both just past the limits' own doubles (by about 3e-15 and 1e-16).
  ASSERT_LT(q1, -170.0 * kPi / 180.0);
  ASSERT_GT(q2, 0.2);
  EXPECT_TRUE(poseAt(s, {q1, q2}).outsideLimits.empty());
  EXPECT_TRUE(poseAt(s, {-q1, -q2}).outsideLimits.empty());
  const Pose beyond = poseAt(s, {q1 - revoluteStep, q2 + prismaticStep});
  ASSERT_EQ(beyond.outsideLimits.size(), 2u);
  EXPECT_EQ(beyond.outsideLimits[0].name, "theta1");
  EXPECT_EQ(beyond.outsideLimits[1].name, "d2");
}

// A tree: a torso turning about z, a left arm (shoulder and elbow about x) and a right arm
// (sliding along -y) on it, and a post on the base turning about its own axis. Each link's
// frame is composed in the test link by link, from the link it hangs on (a rotation or a
// translation in that link's frame at the joint's offset), and the tips and parts are checked
// against those frames at random joint values.
TEST(PoseAt, TreeMatchesFramesComposedLinkByLink) {
  const Scene s = parseScriptText(
      "robot r\n"
      "joint 1 revolute name torso axis 0 0 1 point 0 0 0\n"
      "joint 2 revolute name left_shoulder parent 1 axis 1 0 0 point 0 0.2 1\n"
      "joint 3 prismatic name right_slide parent 1 axis 0 -1 0 point 0 -0.2 1\n"
      "joint 4 revolute name left_elbow parent 2 axis 1 0 0 point 0 0.5 1\n"
      "joint 5 revolute name post parent 0 axis 0 0 1 point 2 0 0\n"
      "part upper box 0.3 0.05 0.05 link 2 position 0 0.35 1 rotation 90 0 0 1\n"
      "part lower box 0.4 0.05 0.05 link 4 position 0 0.7 1\n"
      "part right box 0.05 0.3 0.05 link 3 position 0 -0.35 1\n"
      "part pole cylinder 0.05 1 link 5 position 2 0 0.5\n"
      "tip 0 0.9 1 link 4 name left_hand\n"
      "tip 0 -0.5 1 link 3 name right_hand\n"
      "tip 2.1 0 1 link 5 name post_top",
      "tree.visual", ".");
  using Iso = Eigen::Isometry3d;
  auto rotation = [](double angle, const Eigen::Vector3d& axis) {
    return Iso(Eigen::AngleAxisd(angle, axis));
  };
  auto shift = [](const Eigen::Vector3d& d) { return Iso(Eigen::Translation3d(d)); };
  std::mt19937 random(35);
  std::uniform_real_distribution<double> angle(-3.0, 3.0), slide(-0.3, 0.3);
  double worst = 0.0;
  for (int trial = 0; trial < 40; ++trial) {
    const std::vector<double> q = {angle(random), angle(random), slide(random), angle(random),
                                   angle(random)};
    // Link frames: origin at the joint, axes as the base's at home.
    const Iso torso = rotation(q[0], Eigen::Vector3d::UnitZ());
    const Iso shoulder = torso * shift({0, 0.2, 1}) * rotation(q[1], Eigen::Vector3d::UnitX());
    const Iso elbow = shoulder * shift({0, 0.3, 0}) * rotation(q[3], Eigen::Vector3d::UnitX());
    const Iso right = torso * shift({0, -0.2, 1}) * shift({0, -q[2], 0});
    const Iso post = shift({2, 0, 0}) * rotation(q[4], Eigen::Vector3d::UnitZ());
    const Pose pose = poseAt(s, q);
    auto gap = [](const Iso& a, const Iso& b) {
      return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff();
    };
    worst = std::max(worst, (pose.tipInBase - elbow * Eigen::Vector3d(0, 0.4, 0)).norm());
    ASSERT_EQ(pose.moreTipsInBase.size(), 2u);
    worst = std::max(worst, (pose.moreTipsInBase[0] - right * Eigen::Vector3d(0, -0.3, 0)).norm());
    worst = std::max(worst, (pose.moreTipsInBase[1] - post * Eigen::Vector3d(0.1, 0, 1)).norm());
    worst =
        std::max(worst, gap(pose.partInBase[0], shoulder * shift({0, 0.15, 0}) *
                                                    rotation(kPi / 2, Eigen::Vector3d::UnitZ())));
    worst = std::max(worst, gap(pose.partInBase[1], elbow * shift({0, 0.2, 0})));
    worst = std::max(worst, gap(pose.partInBase[2], right * shift({0, -0.15, 0})));
    worst = std::max(worst, gap(pose.partInBase[3], post * shift({0, 0, 0.5})));
    // The scene frame is the base frame here.
    EXPECT_EQ(pose.moreTipsInScene[0], pose.moreTipsInBase[0]);
  }
  EXPECT_LT(worst, 1e-14);
}

// The tree example of docs/visual-script.md parses, and its hands are where the frames
// composed link by link put them.
TEST(PoseAt, TheDocumentedTreeExample) {
  const std::filesystem::path root = std::filesystem::canonical(ERGON_MODELS_DIR).parent_path();
  std::ifstream in(root / "docs" / "visual-script.md", std::ios::binary);
  const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t section = doc.find("## Example: a tree");
  ASSERT_NE(section, std::string::npos);
  const size_t start = doc.find("```\n", section) + 4;
  const std::string text = doc.substr(start, doc.find("```\n", start) - start);
  const Scene s = parseScriptText(text, "visual-script.md", ".");
  ASSERT_EQ(s.jointCount(), 5);
  EXPECT_EQ(s.tipName, "left_hand");
  ASSERT_EQ(s.moreTips.size(), 1u);
  for (const std::vector<double>& q : std::vector<std::vector<double>>{
           {0.4, -0.7, 1.1, 0.5, 0.15}, {-2.0, 1.2, -0.3, -1.0, 0.05}}) {
    const Eigen::Matrix3d Rt = Eigen::AngleAxisd(q[0], Eigen::Vector3d::UnitZ()).matrix();
    const Eigen::Matrix3d Rs = Rt * Eigen::AngleAxisd(q[1], Eigen::Vector3d::UnitX()).matrix();
    const Eigen::Matrix3d Re = Rs * Eigen::AngleAxisd(q[2], Eigen::Vector3d::UnitX()).matrix();
    const Eigen::Matrix3d Rr = Rt * Eigen::AngleAxisd(q[3], Eigen::Vector3d::UnitX()).matrix();
    const Eigen::Vector3d left = Rt * Eigen::Vector3d(0, 0.1, 0.5) +
                                 Rs * Eigen::Vector3d(0, 0.3, 0) + Re * Eigen::Vector3d(0, 0.3, 0);
    const Eigen::Vector3d right =
        Rt * Eigen::Vector3d(0, -0.1, 0.5) + Rr * Eigen::Vector3d(0, -0.6 - q[4], 0);
    const Pose pose = poseAt(s, q);
    EXPECT_LT((pose.tipInBase - left).norm(), 1e-14);
    EXPECT_LT((pose.moreTipsInBase[0] - right).norm(), 1e-14);
  }
}

// The wrong number of values, NaN and infinity are refused, naming the joint.
TEST(PoseAt, BadJointValues) {
  const Scene s = parseScriptText(
      "robot r\njoint 1 revolute name a axis 0 0 1 point 0 0 0\n"
      "joint 2 revolute name b axis 0 0 1 point 0 0 0\ntip 0 0 0",
      "bad.visual", ".");
  EXPECT_TRUE(contains(inputErrorOf([&] { poseAt(s, {0.0}); }),
                       "bad.visual: 1 joint values given for a robot with 2 joints"));
  EXPECT_TRUE(contains(inputErrorOf([&] {
                         poseAt(s, {0.0, std::nan("")});
                       }),
                       "joint 2 (b) is not a finite number"));
  EXPECT_TRUE(contains(inputErrorOf([&] {
                         poseAt(s, {std::numeric_limits<double>::infinity(), 0.0});
                       }),
                       "joint 1 (a)"));
}

}  // namespace
}  // namespace ergon::scene
