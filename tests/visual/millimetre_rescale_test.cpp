// Key m of ergon-visual's windows, in process (RobotView::rescaleMillimetreParts): a box
// written 100 x 60 x 20 in its STL file (a part in millimetres) is read again at scale 0.001
// and drawn 0.1 x 0.06 x 0.02 m in the scene, the part in metres beside it is not touched, the
// warning goes, and the camera, grid and reach are those of a view made from the script with
// the line the view gives for the part. Pressed with nothing to rescale it says so and changes
// nothing. Off screen, not rendered: no display needed.

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <gtest/gtest.h>

#include <string>

#include "ergon/geometry/primitives.h"
#include "ergon/geometry/stl_writer.h"
#include "ergon/scene/script_parser.h"
#include "robot_view.h"
#include "temp_dir.h"

namespace ergon::visual {
namespace {

// [mm] the block's sides as its file gives them.
constexpr double kSides[3] = {100.0, 60.0, 20.0};

// The script of a millimetre block (`blockLine`) on link 1 and a plate in metres on the base.
std::string script(const std::string& blockLine) {
  return "robot mm\n"
         "joint 1 revolute axis 0 0 1 point 0 0 0\n" +
         blockLine +
         "\n"
         "part plate box 0.3 0.2 0.01 link 0 position 0 0 -0.1\n"
         "tip 0 0 0.05 link 1\n";
}
const char* const kBlockLine = "part block file block.stl link 1 colour 0.6 0.6 0.7";

// The camera of `view`: position and focal point [m].
std::pair<Eigen::Vector3d, Eigen::Vector3d> cameraOf(const RobotView& view) {
  vtkCamera* camera = view.renderer()->GetActiveCamera();
  double p[3], f[3];
  camera->GetPosition(p);
  camera->GetFocalPoint(f);
  return {Eigen::Vector3d(p[0], p[1], p[2]), Eigen::Vector3d(f[0], f[1], f[2])};
}

TEST(MillimetreRescale, TheMillimetrePartIsReloadedAtAThousandthAndTheRestStays) {
  test::TempDir dir;
  geometry::writeBinaryStl(geometry::makeBox(kSides[0], kSides[1], kSides[2]),
                           dir.path() + "/block.stl");
  const scene::Scene scene = scene::parseScriptText(script(kBlockLine), "mm.visual", dir.path());
  RobotView view(scene, 800, 600, true);

  // Before: the block as its file gives it, warned about; the plate 0.3 x 0.2 x 0.01 m.
  const geometry::BoundingBox plate = view.partBounds(1);
  for (int a = 0; a < 3; ++a)
    EXPECT_NEAR(view.partBounds(0).size()[a], kSides[a], 1e-4 * kSides[a]);
  ASSERT_EQ(view.warnings().size(), 1u);
  EXPECT_NE(view.warnings()[0].find("part block"), std::string::npos) << view.warnings()[0];
  const auto before = cameraOf(view);

  // Key m: the block at a thousandth, in metres (float vertices: 1e-7 relative); the plate's
  // bounds exactly as they were; no warning left.
  EXPECT_EQ(view.rescaleMillimetreParts(), 1u);
  for (int a = 0; a < 3; ++a)
    EXPECT_NEAR(view.partBounds(0).size()[a], 0.001 * kSides[a], 1e-7 * kSides[a]) << a;
  EXPECT_EQ(view.partBounds(1).min, plate.min);
  EXPECT_EQ(view.partBounds(1).max, plate.max);
  EXPECT_TRUE(view.warnings().empty());

  // Framed again: as a view of the script with the block's line at scale 0.001 frames it.
  const std::string line =
      scene::partStatementWithScale(scene.parts[0], Eigen::Vector3d::Constant(0.001));
  EXPECT_EQ(line, std::string(kBlockLine) + " scale 0.001");
  const scene::Scene fixed = scene::parseScriptText(script(line), "fixed.visual", dir.path());
  RobotView fresh(fixed, 800, 600, true);
  EXPECT_TRUE(fresh.warnings().empty());
  EXPECT_EQ(view.reach().all.min, fresh.reach().all.min);
  EXPECT_EQ(view.reach().all.max, fresh.reach().all.max);
  EXPECT_EQ(view.grid().spacing, fresh.grid().spacing);
  const auto after = cameraOf(view);
  const auto expected = cameraOf(fresh);
  EXPECT_LT((after.first - expected.first).norm(), 1e-12 * expected.first.norm());
  EXPECT_LT((after.second - expected.second).norm(), 1e-9);
  EXPECT_GT((before.first - before.second).norm(), 100.0 * (after.first - after.second).norm());

  // Again: nothing looks like millimetres now; nothing changes.
  EXPECT_EQ(view.rescaleMillimetreParts(), 0u);
  for (int a = 0; a < 3; ++a)
    EXPECT_NEAR(view.partBounds(0).size()[a], 0.001 * kSides[a], 1e-7 * kSides[a]) << a;
  EXPECT_EQ(cameraOf(view).first, after.first);
}

TEST(MillimetreRescale, AScriptInMetresIsNotTouched) {
  test::TempDir dir;
  geometry::writeBinaryStl(geometry::makeBox(kSides[0], kSides[1], kSides[2]),
                           dir.path() + "/block.stl");
  const scene::Scene scene = scene::parseScriptText(
      script(std::string(kBlockLine) + " scale 0.001"), "m.visual", dir.path());
  RobotView view(scene, 800, 600, true);
  EXPECT_TRUE(view.warnings().empty());
  const geometry::BoundingBox block = view.partBounds(0);
  const auto camera = cameraOf(view);
  EXPECT_EQ(view.rescaleMillimetreParts(), 0u);
  EXPECT_EQ(view.partBounds(0).min, block.min);
  EXPECT_EQ(view.partBounds(0).max, block.max);
  EXPECT_EQ(cameraOf(view), camera);
}

}  // namespace
}  // namespace ergon::visual
