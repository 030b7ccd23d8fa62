// A URDF robot whose links are STL meshes (written by the test with libs/geometry's stl_writer)
// imported (libs/urdf) and shown by ergon-visual off screen: the snapshot is not blank, and each
// part, in a colour of its own, is drawn where the URDF's frames put it: its pixels cover the
// box, placed by the URDF's numbers and ray-cast by the test through the viewer's camera.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "ergon/geometry/primitives.h"
#include "ergon/geometry/stl_writer.h"
#include "ergon/scene/framing.h"
#include "ergon/scene/part_mesh.h"
#include "ergon/scene/script_parser.h"
#include "ergon/urdf/urdf_import.h"
#include "ray_cast_util.h"
#include "visual_image_util.h"
#include "visual_test_util.h"

namespace ergon::visual::test {
namespace {

// Two revolute joints, three STL parts: a base plate (red), an upper arm (green) along the
// link's x, a forearm (blue) along its x. Joint 1 turns about z at 0.1 m, joint 2 about y at
// the end of the upper arm (0.4 m out).
constexpr const char* kUrdf = R"(<?xml version="1.0"?>
<robot name="mesh_arm">
  <link name="base"><visual><origin xyz="0 0 0.025"/><geometry><mesh filename="parts/plate.stl"/></geometry>
    <material name="red"><color rgba="0.9 0.1 0.1 1"/></material></visual></link>
  <link name="upper">
    <inertial><origin xyz="0.2 0 0"/><mass value="1"/><inertia ixx="0.01" iyy="0.02" izz="0.02" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0.2 0 0"/><geometry><mesh filename="parts/bar.stl"/></geometry>
    <material name="green"><color rgba="0.1 0.9 0.1 1"/></material></visual></link>
  <link name="fore">
    <inertial><origin xyz="0.15 0 0"/><mass value="0.5"/><inertia ixx="0.005" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0.15 0 0" rpy="0 0 0"/><geometry><mesh filename="package://arm/bar.stl" scale="0.75 0.75 0.75"/></geometry>
    <material name="blue"><color rgba="0.1 0.1 0.9 1"/></material></visual></link>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="10" velocity="1"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="fore"/>
    <origin xyz="0.4 0 0"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="10" velocity="1"/></joint>
</robot>
)";

// The parts in the base (root link) frame for joint values q1, q2 [rad], from the URDF's
// numbers: the plate 0.3 x 0.3 x 0.05 at (0, 0, 0.025); the upper arm's frame turned by q1
// about z at (0, 0, 0.1), its bar 0.4 x 0.06 x 0.06 centred 0.2 m along its x; the forearm's
// frame 0.4 m along it, turned by q2 about its y, its bar scaled by 0.75 centred 0.15 m along
// its x.
std::vector<Box> partBoxes(double q1, double q2) {
  const Eigen::Matrix3d R1 = Eigen::AngleAxisd(q1, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d R2 =
      R1 * Eigen::AngleAxisd(q2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Vector3d upper(0, 0, 0.1), fore = upper + R1 * Eigen::Vector3d(0.4, 0, 0);
  return {{{0, 0, 0.025}, {0.3, 0.3, 0.05}, Eigen::Matrix3d::Identity()},
          {upper + R1 * Eigen::Vector3d(0.2, 0, 0), {0.4, 0.06, 0.06}, R1},
          {fore + R2 * Eigen::Vector3d(0.15, 0, 0), {0.3, 0.045, 0.045}, R2}};
}

TEST(UrdfMeshView, AnImportedMeshRobotShowsItsPartsWhereTheirFramesPutThem) {
  if (!displayAvailable()) GTEST_SKIP() << "no X display (run under xvfb-run -a)";
  ScratchDir dir("urdf-mesh");
  // The parts: a plate 0.3 x 0.3 x 0.05 and a bar 0.4 x 0.06 x 0.06 m (the forearm is the bar
  // scaled by 0.75, found through --package arm=DIR).
  std::filesystem::create_directories(dir.file("parts"));
  geometry::writeBinaryStl(geometry::makeBox(0.3, 0.3, 0.05), dir.file("parts/plate.stl"), "plate");
  geometry::writeBinaryStl(geometry::makeBox(0.4, 0.06, 0.06), dir.file("parts/bar.stl"), "bar");
  std::ofstream(dir.file("mesh_arm.urdf")) << kUrdf;
  urdf::ReadOptions read;
  read.packages["arm"] = dir.file("parts");
  const urdf::ImportOutput output =
      urdf::importUrdf(dir.file("mesh_arm.urdf"), read, urdf::ImportSettings{});
  urdf::writeImport(output, dir.file("out"));
  // A known direction of view (the viewer frames the robot along it); the meshes were copied.
  const std::string script = dir.file("out/mesh_arm.visual");
  std::ofstream(script, std::ios::app) << "camera position 1 0.8 1.2 focal 0 0 0 up 0 1 0\n";
  const scene::Scene s = scene::parseScript(script);
  ASSERT_EQ(s.parts.size(), 3u);
  for (const auto& part : s.parts)
    EXPECT_EQ(part.shape, scene::PartShape::kFile) << part.name;

  // The camera the viewer takes, and where it draws the labels of the base frame's axes.
  const scene::View view = viewerCamera(s);
  const std::vector<Eigen::Vector2d> labels = axisLabels(view, s);

  for (const auto& q : std::vector<std::vector<double>>{{0.0, 0.0}, {0.9, -0.7}}) {
    const std::string png = dir.file("arm-" + std::to_string(q[0]) + ".png");
    const auto [status, out] =
        runVisualizer({script, "--mesh-root", dir.file("out"), "--offscreen", "--snapshot", png,
                       "--joints", std::to_string(q[0]) + "," + std::to_string(q[1])},
                      dir.file("out.txt"));
    ASSERT_EQ(status, 0) << out;
    const Image image = readPng(png);
    ASSERT_EQ(image.width, 800);
    ASSERT_EQ(image.height, 600);
    const int total = image.width * (image.height - kTextRows);
    EXPECT_GT(robotPixels(image), total / 100) << "a blank snapshot at q = " << q[0];
    // Each part in its own colour, against the parts ray-cast from the URDF's numbers.
    const std::vector<Box> boxes = partBoxes(q[0], q[1]);
    for (int c = 0; c < 3; ++c) {
      const Match m = match(image, c, view, s.baseInScene, boxes, labels);
      const double overlap = static_cast<double>(m.both) / std::max(m.expected, m.seen);
      std::cout << "[ info ] q = (" << q[0] << ", " << q[1] << "), part " << s.parts[c].name
                << ": seen " << m.seen << " pixels centred at (" << m.seenCentre.transpose()
                << "), expected " << m.expected << " at (" << m.expectedCentre.transpose()
                << "), overlap " << overlap << "\n";
      EXPECT_GT(m.seen, 300) << s.parts[c].name;
      // The pixels of the part's colour are where its frames put it: 95 in 100 of them shared
      // with the ray-cast part (edges are antialiased and shaded), their centre within 2
      // pixels of its.
      EXPECT_GT(overlap, 0.95) << s.parts[c].name << " at q = " << q[0];
      EXPECT_LT((m.seenCentre - m.expectedCentre).norm(), 2.0)
          << s.parts[c].name << " at q = " << q[0];
    }
  }
}

}  // namespace
}  // namespace ergon::visual::test
