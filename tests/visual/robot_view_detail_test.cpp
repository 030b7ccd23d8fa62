// What RobotView draws by its level of detail (apps/ergon-visual/robot_view.h): with
// Detail::Full (snapshots) every triangle of every part; with Detail::CoarseFirst (windows) a
// part of more than kProgressiveTriangles drawn coarse until showFullDetail(), then whole, and
// the robot's small parts whole from the start. The counts it is checked against are the
// meshes' own, read with geometry::readStl or made by geometry::makeSphere. Makes no window:
// nothing here touches the display.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "ergon/geometry/primitives.h"
#include "ergon/geometry/stl_reader.h"
#include "ergon/geometry/stl_writer.h"
#include "ergon/scene/script_parser.h"
#include "robot_view.h"
#include "temp_dir.h"

namespace ergon::visual {
namespace {

// A one-part scene of `stl` (in `dir`).
scene::Scene onePart(const std::string& dir, const std::string& stl) {
  const std::string script =
      "robot ball\njoint 1 revolute axis 0 0 1 point 0 0 0\npart ball file " + stl +
      " link 1 colour 0.8 0.8 0.85 opacity 1\ntip 0 0 0.1\n";
  return scene::parseScriptText(script, "ball.visual", dir);
}

TEST(RobotViewDetail, ALargePartIsDrawnCoarseFirstThenWhole) {
  test::TempDir dir;
  const geometry::TriangleMesh sphere = geometry::makeSphere(0.1, 500, 301);
  const std::size_t triangles = sphere.triangles.size();
  ASSERT_GT(triangles, kProgressiveTriangles);
  geometry::writeBinaryStl(sphere, dir.path() + "/ball.stl");
  const scene::Scene scene = onePart(dir.path(), "ball.stl");

  // A snapshot's view: the whole mesh at once.
  RobotView full(scene, 800, 600, true);
  EXPECT_EQ(full.drawnTriangles(), triangles);
  EXPECT_FALSE(full.showFullDetail());
  EXPECT_EQ(full.drawnTriangles(), triangles);

  // A window's: about kCoarseTriangles first, the whole mesh after showFullDetail (once).
  RobotView window(scene, 800, 600, true, Detail::CoarseFirst);
  EXPECT_GT(window.drawnTriangles(), kCoarseTriangles / 3);
  EXPECT_LT(window.drawnTriangles(), 3 * kCoarseTriangles);
  EXPECT_TRUE(window.showFullDetail());
  EXPECT_EQ(window.drawnTriangles(), triangles);
  EXPECT_FALSE(window.showFullDetail());
  // The framing comes from the whole mesh either way.
  EXPECT_EQ(window.reach().all.min, full.reach().all.min);
  EXPECT_EQ(window.reach().all.max, full.reach().all.max);
}

TEST(RobotViewDetail, TheRobotsSmallPartsAreDrawnWholeFromTheStart) {
  scene::ScriptOptions options;
  options.meshRoot = ERGON_VISUAL_REPO_DIR;
  const scene::Scene robot = scene::parseScript(
      std::string(ERGON_VISUAL_REPO_DIR) + "/models/robot-rrp/robot.visual", options);
  std::size_t triangles = 0;
  for (const scene::Part& part : robot.parts)
    triangles += geometry::readStl(part.resolvedPath.string()).triangles.size();
  RobotView window(robot, 800, 600, true, Detail::CoarseFirst);
  EXPECT_EQ(window.drawnTriangles(), triangles);
  EXPECT_FALSE(window.showFullDetail());
}

}  // namespace
}  // namespace ergon::visual
