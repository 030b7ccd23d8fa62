// Part meshes: primitives (box, cylinder, sphere) tessellated closed and outward with the
// script's sizes and scale, STL files read with their scale, and read errors naming the line.

#include "ergon/scene/part_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "ergon/geometry/mesh_check.h"
#include "ergon/scene/pose.h"
#include "ergon/scene/script_parser.h"
#include "scene_test_util.h"

namespace ergon::scene {
namespace {

using test::contains;
using test::inputErrorOf;
using test::ScratchDir;

constexpr double kPi = 3.14159265358979323846;

// Primitives from a script: sizes (scaled), segment counts, closed outward, exact volumes,
// centred at the part origin, cylinder along the part's z; placed by poseAt.
TEST(PartMesh, Primitives) {
  const Scene s = parseScriptText(
      "robot r\n"
      "part b box 0.1 0.2 0.3 link 0 position 1 2 3\n"
      "part c cylinder 20 50 segments 48 scale 0.001 link 0\n"
      "part s sphere 0.05 segments 24 link 0\n"
      "tip 0 0 0",
      "prim.visual", ".");
  ASSERT_EQ(s.parts.size(), 3u);

  // Box: the sides, 12 triangles; at home its bounding box sits around its position.
  const geometry::TriangleMesh box = partMesh(s.parts[0]);
  EXPECT_EQ(box.triangleCount(), 12u);
  EXPECT_TRUE(box.boundingBox().size().isApprox(Eigen::Vector3d(0.1, 0.2, 0.3), 1e-15));
  EXPECT_NEAR(geometry::checkClosedOriented(box).signedVolume, 0.1 * 0.2 * 0.3, 1e-15);
  const Pose home = poseAt(s, {});
  EXPECT_TRUE((home.partInBase[0] * box.boundingBox().centre()).isApprox(Eigen::Vector3d(1, 2, 3)));

  // Cylinder: millimetres scaled to metres, along z, 4·48 triangles, volume πr²h.
  const geometry::TriangleMesh cyl = partMesh(s.parts[1]);
  EXPECT_EQ(cyl.triangleCount(), 4u * 48);
  const geometry::MeshCheck cc = geometry::checkClosedOriented(cyl);
  EXPECT_TRUE(cc.closedOrientedOutward());
  EXPECT_NEAR(cc.signedVolume, kPi * 0.02 * 0.02 * 0.05, 1e-15);
  EXPECT_NEAR(cyl.boundingBox().size().z(), 0.05, 1e-15);
  EXPECT_NEAR(cyl.boundingBox().centre().norm(), 0.0, 1e-15);

  // Sphere: closed, outward, volume 4/3 πr³, 24 meridians and 12 bands.
  const geometry::TriangleMesh sph = partMesh(s.parts[2]);
  EXPECT_EQ(sph.triangleCount(), 2u * 24 * 11);
  const geometry::MeshCheck sc = geometry::checkClosedOriented(sph);
  EXPECT_TRUE(sc.closedOrientedOutward());
  EXPECT_NEAR(sc.signedVolume, 4.0 / 3.0 * kPi * 0.05 * 0.05 * 0.05, 1e-15);
}

// An STL file in millimetres read with `scale 0.001`; StlInfo filled.
TEST(PartMesh, FileWithScale) {
  ScratchDir dir("mesh-scale");
  test::writeBoxStl(dir.path() / "mm.stl", 10, 20, 30);
  const Scene s = parseScriptText("robot r\npart m file mm.stl scale 0.001 link 0\ntip 0 0 0",
                                  "mm.visual", dir.path());
  geometry::StlInfo info;
  const geometry::TriangleMesh mesh = partMesh(s.parts[0], &info);
  EXPECT_TRUE(info.binary);
  EXPECT_TRUE(mesh.boundingBox().size().isApprox(Eigen::Vector3d(0.01, 0.02, 0.03), 1e-7));
}

// A file that parses as a path but not as STL: the error names the script line and the part.
TEST(PartMesh, BadFileNamesTheLine) {
  ScratchDir dir("mesh-bad");
  test::writeText(dir.path() / "bad.stl", "solid x\nfacet normal 0 0 1\nendsolid x\n");
  const Scene s = parseScriptText("robot r\n\npart junk file bad.stl link 0\ntip 0 0 0",
                                  "bad.visual", dir.path());
  const std::string message = inputErrorOf([&] { partMesh(s.parts[0]); });
  EXPECT_TRUE(contains(message, "bad.visual:3: part junk: "));
  EXPECT_TRUE(contains(message, "bad.stl"));
}

}  // namespace
}  // namespace ergon::scene
