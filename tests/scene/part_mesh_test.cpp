// Part meshes: primitives (box, cylinder, sphere) tessellated closed and outward with the
// script's sizes and scale, STL files read with their scale, and read errors naming the line.

#include "ergon/scene/part_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "ergon/geometry/mesh_check.h"
#include "ergon/geometry/primitives.h"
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

// `scale SX SY SZ`: the file's vertices and the primitives' sizes stretched per axis, the
// placement unchanged; the bounds against the sides times the factors, and a mesh that is
// large only before its scale is not taken for millimetres (nor one large after it missed).
TEST(PartMesh, NonUniformScale) {
  ScratchDir dir("mesh-scale-xyz");
  test::writeBoxStl(dir.path() / "box.stl", 0.5, 0.25, 0.125);
  test::writeBoxStl(dir.path() / "mm.stl", 100, 200, 300);
  const Scene s = parseScriptText(
      "robot r\n"
      "part m file box.stl scale 1 2 3 link 0 position 1 0 0 rotation 90 0 0 1\n"
      "part b box 0.1 0.2 0.3 scale 2 0.5 4 link 0\n"
      "part c cylinder 0.1 0.2 scale 1 2 0.5 link 0 segments 8\n"
      "part u file mm.stl scale 0.001 0.002 0.003 link 0\n"
      "part big file box.stl scale 100 0.001 0.001 link 0\n"
      "tip 0 0 0",
      "xyz.visual", dir.path());
  EXPECT_EQ(s.parts[0].scale, Eigen::Vector3d(1, 2, 3));
  // The file's box: 0.5 x 0.25 x 0.125 becomes 0.5 x 0.5 x 0.375, centred at its origin.
  const geometry::BoundingBox m = partMesh(s.parts[0]).boundingBox();
  EXPECT_EQ(m.min, Eigen::Vector3d(-0.25, -0.25, -0.1875));
  EXPECT_EQ(m.max, Eigen::Vector3d(0.25, 0.25, 0.1875));
  // Placed: turned 90° about z (x onto y) and moved by (1, 0, 0); corners by hand.
  const Pose home = poseAt(s, {});
  const Eigen::Vector3d lo = home.partInBase[0] * m.min, hi = home.partInBase[0] * m.max;
  EXPECT_LT((lo - Eigen::Vector3d(1.25, -0.25, -0.1875)).norm(), 1e-15);
  EXPECT_LT((hi - Eigen::Vector3d(0.75, 0.25, 0.1875)).norm(), 1e-15);
  // The box primitive's sides times the factors; the cylinder an elliptic one, radius 0.1
  // along x and 0.2 along y, height 0.1.
  const geometry::BoundingBox b = partMesh(s.parts[1]).boundingBox();
  EXPECT_LT((b.size() - Eigen::Vector3d(0.2, 0.1, 1.2)).norm(), 1e-15);
  const geometry::TriangleMesh cyl = partMesh(s.parts[2]);
  const geometry::TriangleMesh round = geometry::makeCylinder(0.1, 0.2, 8, 2);
  ASSERT_EQ(cyl.vertexCount(), round.vertexCount());
  for (std::size_t k = 0; k < cyl.vertexCount(); ++k) {
    const Eigen::Vector3d& v = round.vertices[k];
    EXPECT_EQ(cyl.vertices[k], Eigen::Vector3d(v.x(), 2 * v.y(), 0.5 * v.z()));
  }
  // 100 x 200 x 300 "millimetres" scaled to 0.1 x 0.4 x 0.9 m: no units warning; a metre box
  // stretched to 50 m: the warning, after the scale.
  std::vector<std::string> warnings;
  const geometry::BoundingBox u = partMeshWithWarnings(s.parts[3], warnings).boundingBox();
  EXPECT_LT((u.size() - Eigen::Vector3d(0.1, 0.4, 0.9)).norm(), 1e-15);
  EXPECT_TRUE(warnings.empty()) << warnings.front();
  partMeshWithWarnings(s.parts[4], warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_TRUE(contains(warnings[0], "xyz.visual:6: part big: "));
  EXPECT_TRUE(contains(warnings[0], "the bounding-box diagonal after the scale is 50.0"));
  // Two factors, or a non-positive one, are refused.
  EXPECT_TRUE(contains(inputErrorOf([&] {
                         parseScriptText("robot r\npart p box 1 1 1 link 0 scale 1 2\ntip 0 0 0",
                                         "two.visual", ".");
                       }),
                       "two.visual:2: part p: missing the scale along z at the end of the line"));
  EXPECT_TRUE(contains(inputErrorOf([&] {
                         parseScriptText("robot r\npart p box 1 1 1 link 0 scale 1 0 2\ntip 0 0 0",
                                         "zero.visual", ".");
                       }),
                       "zero.visual:2: part p: the scale must be positive"));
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
