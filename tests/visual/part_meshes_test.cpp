// The parts' meshes read on a worker (apps/ergon-visual/part_meshes.h), as a window reads
// them while it opens: the same meshes as the project's reader gives when called directly
// (geometry::readStl), a coarse level of detail only for a large part of a window's view, the
// reader's warnings kept for the user, and a file that cannot be read reported by take() as
// the InputError naming the script line. No VTK, no display.

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "ergon/base/error.h"
#include "ergon/geometry/primitives.h"
#include "ergon/geometry/stl_reader.h"
#include "ergon/geometry/stl_writer.h"
#include "ergon/scene/script_parser.h"
#include "part_meshes.h"
#include "temp_dir.h"

namespace ergon::visual {
namespace {

// A scene of a large sphere (ball.stl) and a box written in millimetres (block.stl), in `dir`.
scene::Scene twoParts(const std::string& dir) {
  const std::string script =
      "robot pair\njoint 1 revolute axis 0 0 1 point 0 0 0\n"
      "part ball file ball.stl link 1\n"
      "part block file block.stl link 0\n"
      "tip 0 0 0.1\n";
  return scene::parseScriptText(script, "pair.visual", dir);
}

// Exactly the same vertices and triangles.
void expectSameMesh(const geometry::TriangleMesh& a, const geometry::TriangleMesh& b) {
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  for (std::size_t i = 0; i < a.vertices.size(); ++i)
    ASSERT_EQ(a.vertices[i], b.vertices[i]) << "vertex " << i;
  for (std::size_t t = 0; t < a.triangles.size(); ++t)
    ASSERT_EQ(a.triangles[t], b.triangles[t]) << "triangle " << t;
}

TEST(PartMeshes, TheWorkerReadsWhatTheReaderReads) {
  test::TempDir dir;
  geometry::writeBinaryStl(geometry::makeSphere(0.1, 500, 301), dir.path() + "/ball.stl");
  geometry::writeBinaryStl(geometry::makeBox(93.0, 60.0, 20.0), dir.path() + "/block.stl");
  const scene::Scene scene = twoParts(dir.path());
  const geometry::TriangleMesh ball = geometry::readStl(dir.path() + "/ball.stl");
  const geometry::TriangleMesh block = geometry::readStl(dir.path() + "/block.stl");
  ASSERT_GT(ball.triangles.size(), kProgressiveTriangles);

  // A window's meshes: the large part with a coarse level of detail of about kCoarseTriangles.
  PartMeshReader reader(scene, Detail::CoarseFirst);
  const std::vector<PartMesh> meshes = reader.take();
  ASSERT_EQ(meshes.size(), 2u);
  expectSameMesh(meshes[0].mesh, ball);
  expectSameMesh(meshes[1].mesh, block);
  EXPECT_GT(meshes[0].coarse.triangles.size(), kCoarseTriangles / 3);
  EXPECT_LT(meshes[0].coarse.triangles.size(), 3 * kCoarseTriangles);
  EXPECT_TRUE(meshes[1].coarse.triangles.empty());
  // The millimetre box's warning names its script line and part, with the scale to use.
  EXPECT_TRUE(meshes[0].warnings.empty());
  ASSERT_EQ(meshes[1].warnings.size(), 1u);
  EXPECT_NE(meshes[1].warnings[0].find("pair.visual:4: part block"), std::string::npos)
      << meshes[1].warnings[0];
  EXPECT_NE(meshes[1].warnings[0].find("millimetres"), std::string::npos) << meshes[1].warnings[0];

  // A snapshot's: no coarse meshes.
  for (const PartMesh& part : readPartMeshes(scene, Detail::Full))
    EXPECT_TRUE(part.coarse.triangles.empty());
}

TEST(PartMeshes, AFileTheWorkerCannotReadIsTheInputErrorOfTake) {
  test::TempDir dir;
  geometry::writeBinaryStl(geometry::makeBox(0.1, 0.1, 0.1), dir.path() + "/ball.stl");
  std::ofstream(dir.path() + "/block.stl") << "solid block\n  facet normal 0 0 1\n";
  const scene::Scene scene = twoParts(dir.path());
  PartMeshReader reader(scene, Detail::CoarseFirst);
  try {
    reader.take();
    FAIL() << "a truncated block.stl was read";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("pair.visual:4"), std::string::npos) << what;
    EXPECT_NE(what.find("block"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace ergon::visual
