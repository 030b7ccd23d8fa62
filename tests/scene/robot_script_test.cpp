// The RRP robot's visual script (models/robot-rrp/robot.visual) against the reference robot
// (shared/design/reference-robot.md): the tip along the paper's trajectory (Eq. 3) against
// Eq. 2, the parts on their links (bounding boxes at home, DH frames at any pose), the base
// frame upright in the scene, the camera taking in the whole motion, no limit flags.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "ergon/scene/part_mesh.h"
#include "ergon/scene/pose.h"
#include "ergon/scene/script_parser.h"
#include "reference_robot.h"
#include "scene_test_util.h"

namespace ergon::scene {
namespace {

namespace fs = std::filesystem;
using test::contains;
using test::inputErrorOf;

using ergon::test::dhFrames;
using ergon::test::kL1;
using ergon::test::kL2;
using ergon::test::kL3;
using ergon::test::kPi;
using ergon::test::tipEq2;
using ergon::test::trajectoryEq3;

// The script's path, and the repository root as its mesh root (it names ../../stl/...).
std::string scriptPath() {
  return std::string(ERGON_MODELS_DIR) + "/robot-rrp/robot.visual";
}
ScriptOptions repositoryRoot() {
  ScriptOptions options;
  options.meshRoot = fs::canonical(ERGON_MODELS_DIR).parent_path();
  return options;
}

// The part named `name` (fails the test when missing).
std::size_t partIndex(const Scene& s, const std::string& name) {
  for (std::size_t i = 0; i < s.parts.size(); ++i)
    if (s.parts[i].name == name) return i;
  ADD_FAILURE() << "no part " << name;
  return 0;
}

// Bounding box of `mesh` moved by `t`.
geometry::BoundingBox movedBox(const geometry::TriangleMesh& mesh, const Eigen::Isometry3d& t) {
  geometry::BoundingBox box;
  box.min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  box.max = -box.min;
  for (const Eigen::Vector3d& v : mesh.vertices) {
    const Eigen::Vector3d w = t * v;
    box.min = box.min.cwiseMin(w);
    box.max = box.max.cwiseMax(w);
  }
  return box;
}

// The joints, tip and base frame are those of the reference page.
TEST(RobotScript, JointsTipAndBaseFrame) {
  const Scene s = parseScript(scriptPath(), repositoryRoot());
  ASSERT_EQ(s.jointCount(), 3);
  EXPECT_EQ(s.joints[0].type, JointType::kRevolute);
  EXPECT_EQ(s.joints[0].axis, Eigen::Vector3d::UnitZ());
  EXPECT_EQ(s.joints[0].point, Eigen::Vector3d::Zero());
  EXPECT_EQ(s.joints[1].type, JointType::kRevolute);
  EXPECT_EQ(s.joints[1].axis, Eigen::Vector3d::UnitX());
  EXPECT_EQ(s.joints[1].point, Eigen::Vector3d(0, 0, kL1));
  EXPECT_EQ(s.joints[2].type, JointType::kPrismatic);
  EXPECT_EQ(s.joints[2].axis, Eigen::Vector3d::UnitY());
  EXPECT_EQ(s.tip, Eigen::Vector3d(0, 0.2, 0.138));
  EXPECT_EQ(s.tipLink, 3);

  // Upright on screen: z0 is the scene's y (up), x0 the scene's x (right).
  EXPECT_LT((s.baseInScene.linear() * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitY()).norm(),
            1e-15);
  EXPECT_LT((s.baseInScene.linear() * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitX()).norm(),
            1e-15);
  EXPECT_TRUE(s.camera.has_value());
  EXPECT_FALSE(s.lights.empty());
}

// The tip from poseAt along Eq. 3 (2001 samples, 0..20 s) against Eq. 2, within 1e-9 m; the
// trajectory stays inside the joint limits.
TEST(RobotScript, TipAlongTrajectoryMatchesEq2) {
  const Scene s = parseScript(scriptPath(), repositoryRoot());
  double worst = 0.0, worstScene = 0.0;
  for (int k = 0; k <= 2000; ++k) {
    const double t = 0.01 * k;
    const std::vector<double> q = trajectoryEq3(t);
    const Pose pose = poseAt(s, q);
    const Eigen::Vector3d want = tipEq2(q[0], q[1], q[2]);
    worst = std::max(worst, (pose.tipInBase - want).cwiseAbs().maxCoeff());
    worstScene = std::max(worstScene, (pose.tipInScene - s.baseInScene * want).norm());
    EXPECT_TRUE(pose.outsideLimits.empty()) << "t = " << t;
  }
  std::cout << "largest tip error along Eq. 3 (max over samples and coordinates): " << worst
            << " m\n";
  ::testing::Test::RecordProperty("maxTipErrorMetres", std::to_string(worst));
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(worstScene, 1e-9);
}

// At the home pose every part's mesh, placed in the base frame, fills the reference solid's
// bounding box: within 1e-6 m along the axes, and on round sides within 1e-6 m plus the
// excess of the equal-volume facets (circumradius r·sqrt(θ/sin θ), θ = 2π/128).
TEST(RobotScript, PartsOccupyTheReferenceSolidsAtHome) {
  const Scene s = parseScript(scriptPath(), repositoryRoot());
  const Pose home = poseAt(s, {0, 0, 0});
  const double theta = 2 * kPi / 128;
  const double facet = std::sqrt(theta / std::sin(theta)) - 1;  // relative radial excess

  struct Solid {
    Eigen::Vector3d min, max;  // [m] reference bounding box, base frame
    Eigen::Vector3d tol;       // [m] per axis
  };
  const double tight = 1e-6;
  const std::map<std::string, Solid> solids = {
      {"base", {{-0.06, -0.06, -0.02}, {0.06, 0.06, 0}, Eigen::Vector3d::Constant(tight)}},
      {"link1",
       {{-0.02, -0.02, 0}, {0.02, 0.02, kL1}, {tight + 0.02 * facet, tight + 0.02 * facet, tight}}},
      {"link2",
       {{-0.015, -0.015, kL1 + kL2 - kL2 - 0.015},
        {0.015, 0.015, kL1 + kL2 + 0.015},
        Eigen::Vector3d::Constant(tight)}},
      {"link3",
       {{-0.008, kL3 - 0.3, kL1 + kL2 - 0.008},
        {0.008, kL3, kL1 + kL2 + 0.008},
        {tight + 0.008 * facet, tight, tight + 0.008 * facet}}},
  };
  ASSERT_EQ(s.parts.size(), 5u);
  for (const auto& [name, solid] : solids) {
    SCOPED_TRACE(name);
    const std::size_t i = partIndex(s, name);
    const geometry::BoundingBox box = movedBox(partMesh(s.parts[i]), home.partInBase[i]);
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(box.min[a], solid.min[a], solid.tol[a]) << "axis " << a;
      EXPECT_NEAR(box.max[a], solid.max[a], solid.tol[a]) << "axis " << a;
    }
    // The facet excess is the only difference: the centre is exact.
    EXPECT_LT((box.centre() - 0.5 * (solid.min + solid.max)).norm(), tight);
  }

  // The tip marker is a sphere centred on the tip point.
  const std::size_t tip = partIndex(s, "tip");
  const geometry::BoundingBox box = movedBox(partMesh(s.parts[tip]), home.partInBase[tip]);
  EXPECT_LT((box.centre() - Eigen::Vector3d(0, 0.2, 0.138)).norm(), tight);
  EXPECT_NEAR(box.size().maxCoeff(), 0.012, 0.012 * 0.02);
}

// Each link part's placement is its DH frame at any pose: T_i(q) · placement = A1 ··· Ai(q),
// at seeded random joint values; the tip marker rides on frame 3's origin.
TEST(RobotScript, PartsFollowTheirDhFrames) {
  const Scene s = parseScript(scriptPath(), repositoryRoot());
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> angle(-kPi, kPi), slide(-0.2, 0.2);
  for (int trial = 0; trial < 100; ++trial) {
    const std::vector<double> q = {angle(rng), angle(rng), slide(rng)};
    const Pose pose = poseAt(s, q);
    const std::vector<Eigen::Isometry3d> frames = dhFrames(q);
    for (int link = 1; link <= 3; ++link) {
      const std::size_t i = partIndex(s, "link" + std::to_string(link));
      const Eigen::Matrix4d diff =
          pose.partInBase[i].matrix() - frames[static_cast<std::size_t>(link - 1)].matrix();
      EXPECT_LT(diff.cwiseAbs().maxCoeff(), 1e-12) << "link " << link << " trial " << trial;
    }
    const Eigen::Matrix4d tipDiff =
        pose.partInBase[partIndex(s, "tip")].matrix() - frames[2].matrix();
    EXPECT_LT(tipDiff.cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((pose.tipInBase - frames[2].translation()).norm(), 1e-12);
    // The base part does not move.
    EXPECT_TRUE(pose.partInBase[partIndex(s, "base")].isApprox(Eigen::Isometry3d::Identity()));
  }
}

// The camera sees every vertex of every part along the whole trajectory: each lies in front of
// it, within the vertical half view angle less 2 degrees of the direction of view.
TEST(RobotScript, CameraShowsTheWholeMotion) {
  const Scene s = parseScript(scriptPath(), repositoryRoot());
  ASSERT_TRUE(s.camera.has_value());
  const Camera& c = *s.camera;
  const Eigen::Vector3d view = (c.focalPoint - c.position).normalized();
  const double limit = (c.viewAngle / 2 - 2) * kPi / 180;
  std::vector<geometry::TriangleMesh> meshes;
  for (const Part& p : s.parts)
    meshes.push_back(partMesh(p));
  double widest = 0.0;
  for (int k = 0; k <= 200; ++k) {
    const Pose pose = poseAt(s, trajectoryEq3(0.1 * k));
    for (std::size_t i = 0; i < meshes.size(); ++i)
      for (const Eigen::Vector3d& v : meshes[i].vertices) {
        const Eigen::Vector3d ray = pose.partInScene[i] * v - c.position;
        widest = std::max(widest, std::acos(std::clamp(ray.normalized().dot(view), -1.0, 1.0)));
      }
  }
  std::cout << "widest angle from the direction of view: " << widest * 180 / kPi << " deg\n";
  EXPECT_LT(widest, limit) << "widest angle " << widest * 180 / kPi << " deg";
}

// With the default mesh root (the script's own directory) the script's ../../stl paths are
// refused, naming the line of the first part.
TEST(RobotScript, DefaultRootRefusesItsMeshes) {
  const std::string message = inputErrorOf([] { parseScript(scriptPath()); });
  EXPECT_TRUE(contains(message, "robot.visual:"));
  EXPECT_TRUE(contains(message, "part base: "));
  EXPECT_TRUE(contains(message, "lies outside the mesh root"));
}

// docs/visual-script.md shows the complete robot script as it is.
TEST(RobotScript, DocumentationShowsTheScript) {
  const fs::path root = fs::canonical(ERGON_MODELS_DIR).parent_path();
  const auto read = [](const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  const std::string script = read(root / "models" / "robot-rrp" / "robot.visual");
  ASSERT_FALSE(script.empty());
  EXPECT_TRUE(contains(read(root / "docs" / "visual-script.md"), "```\n" + script + "```\n"));
}

}  // namespace
}  // namespace ergon::scene
