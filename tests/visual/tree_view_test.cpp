// A tree in ergon-visual: a torso turning about z with two arms hung on it (`parent 1`), each
// arm's part in a colour of its own, and a tip 0.12 m beyond each hand (clear of the arm, so that
// its marker hides none of it). Off screen at two poses, every part's pixels cover the box that
// frames composed in the test put there (the chain reading of the same joints would hang the right
// arm on the left one), and a tip marker is drawn at both tips.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "ergon/scene/framing.h"
#include "ergon/scene/part_mesh.h"
#include "ergon/scene/pose.h"
#include "ergon/scene/script_parser.h"
#include "ray_cast_util.h"
#include "visual_image_util.h"
#include "visual_test_util.h"

namespace ergon::visual::test {
namespace {

// The torso (red) turns about z0; the left arm (green) about x0 at (0, 0.1, 0.3), the right arm
// (blue) about x0 at (0, -0.1, 0.3), both on the torso's link.
constexpr const char* kTree = R"(robot tree rotation -90 1 0 0
joint 1 revolute name waist axis 0 0 1 point 0 0 0
joint 2 revolute name left parent 1 axis 1 0 0 point 0 0.1 0.3
joint 3 revolute name right parent 1 axis 1 0 0 point 0 -0.1 0.3
part torso box 0.1 0.15 0.3 link 1 position 0 0 0.15 colour 0.9 0.1 0.1
part left_arm box 0.04 0.3 0.04 link 2 position 0 0.25 0.3 colour 0.1 0.9 0.1
part right_arm box 0.04 0.3 0.04 link 3 position 0 -0.25 0.3 colour 0.1 0.1 0.9
tip 0 0.52 0.3 link 2 name left_hand
tip 0 -0.52 0.3 link 3 name right_hand
camera position 1 0.6 0.8 focal 0 0 0 up 0 1 0
)";

// The parts in the base frame for joint values q (waist, left, right [rad]): the torso turned
// by q1 about z; each arm's frame at its shoulder on the torso, turned by its value about x.
std::vector<Box> treeBoxes(const std::vector<double>& q) {
  const Eigen::Matrix3d Rt = Eigen::AngleAxisd(q[0], Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d Rl =
      Rt * Eigen::AngleAxisd(q[1], Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d Rr =
      Rt * Eigen::AngleAxisd(q[2], Eigen::Vector3d::UnitX()).toRotationMatrix();
  return {
      {Rt * Eigen::Vector3d(0, 0, 0.15), {0.1, 0.15, 0.3}, Rt},
      {Rt * Eigen::Vector3d(0, 0.1, 0.3) + Rl * Eigen::Vector3d(0, 0.15, 0), {0.04, 0.3, 0.04}, Rl},
      {Rt * Eigen::Vector3d(0, -0.1, 0.3) + Rr * Eigen::Vector3d(0, -0.15, 0),
       {0.04, 0.3, 0.04},
       Rr}};
}

TEST(TreeView, EachBranchIsDrawnWhereItsFramesPutIt) {
  if (!displayAvailable()) GTEST_SKIP() << "no X display (run under xvfb-run -a)";
  ScratchDir dir("tree-view");
  const std::string script = dir.file("tree.visual");
  std::ofstream(script) << kTree;
  const scene::Scene s = scene::parseScript(script);
  const scene::View view = viewerCamera(s);
  const std::vector<Eigen::Vector2d> labels = axisLabels(view, s);

  // Two poses at which the faces of the arms that the camera sees are lit (a face the default
  // lights leave dark does not show its colour, and the match counts it missing).
  for (const auto& q : std::vector<std::vector<double>>{{0.5, 0.8, 0.6}, {-1.1, -0.4, -0.5}}) {
    const std::string png = dir.file("tree-" + std::to_string(q[0]) + ".png");
    const auto [status, out] = runVisualizer(
        {script, "--offscreen", "--snapshot", png, "--joints",
         std::to_string(q[0]) + "," + std::to_string(q[1]) + "," + std::to_string(q[2])},
        dir.file("out.txt"));
    ASSERT_EQ(status, 0) << out;
    const Image image = readPng(png);
    ASSERT_EQ(image.width, 800);
    ASSERT_EQ(image.height, 600);
    // Each part against its box, ray-cast from the frames composed above (the joint values
    // the snapshot was asked for, as the command line printed them).
    std::vector<double> shown;
    for (double v : q)
      shown.push_back(std::stod(std::to_string(v)));
    const std::vector<Box> boxes = treeBoxes(shown);
    for (int c = 0; c < 3; ++c) {
      const Match m = match(image, c, view, s.baseInScene, boxes, labels);
      const double overlap = static_cast<double>(m.both) / std::max(m.expected, m.seen);
      std::cout << "[ info ] q = (" << q[0] << ", " << q[1] << ", " << q[2] << "), part "
                << s.parts[static_cast<size_t>(c)].name << ": seen " << m.seen
                << " pixels, expected " << m.expected << ", overlap " << overlap << "\n";
      EXPECT_GT(m.seen, 300) << s.parts[static_cast<size_t>(c)].name;
      EXPECT_GT(overlap, 0.95) << s.parts[static_cast<size_t>(c)].name << " at q1 = " << q[0];
      EXPECT_LT((m.seenCentre - m.expectedCentre).norm(), 2.0)
          << s.parts[static_cast<size_t>(c)].name << " at q1 = " << q[0];
    }
    // A tip marker (cyan) at both tips: its pixels around each tip's projection.
    const scene::Pose pose = scene::poseAt(s, shown);
    for (const Eigen::Vector3d& tip : {pose.tipInScene, pose.moreTipsInScene.at(0)}) {
      const Eigen::Vector2d at = project(view, tip, image.width, image.height);
      int cyan = 0;
      for (int y = static_cast<int>(at.y()) - 6; y <= static_cast<int>(at.y()) + 6; ++y)
        for (int x = static_cast<int>(at.x()) - 6; x <= static_cast<int>(at.x()) + 6; ++x) {
          if (x < 0 || y < 0 || x >= image.width || y >= image.height) continue;
          const unsigned char* p = image.at(x, y);
          cyan += p[1] > 120 && p[2] > 120 && p[0] < 90;
        }
      EXPECT_GT(cyan, 20) << "no tip marker at (" << at.transpose() << ")";
    }
  }
}

}  // namespace
}  // namespace ergon::visual::test
