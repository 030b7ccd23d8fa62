// An imported URDF robot run coupled to ergon-visual: the importer's model declares outputs for
// the tips its ipc block asks for (pxv = visual.px, ...), so `ergon run --visual` writes the tip
// ergon-visual computes from its scene. The arm of docs/urdf.md (docs/images/demo_arm.urdf)
// along its motions: the visual tip and the model's own tip_x .. tip_z against the arm's forward
// kinematics written here, at every sample, within 1e-12 m.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "ergon/sweep/csv_compare.h"
#include "visual_test_util.h"

namespace ergon::visual {
namespace {

// The demo arm's tool0 in the world frame [m] for its joint values [rad]: j1 about z at
// (0, 0, 0.1); j2 about -y 0.3 m up l1; j3 about -y 0.4 m along l2; tool0 0.3 m along l3.
Eigen::Vector3d demoArmTip(double j1, double j2, double j3) {
  const Eigen::Vector3d minusY(0, -1, 0);
  const Eigen::Matrix3d R1 = Eigen::AngleAxisd(j1, Eigen::Vector3d::UnitZ()).matrix();
  const Eigen::Matrix3d R2 = R1 * Eigen::AngleAxisd(j2, minusY).matrix();
  const Eigen::Matrix3d R3 = R2 * Eigen::AngleAxisd(j3, minusY).matrix();
  return Eigen::Vector3d(0, 0, 0.1) + R1 * Eigen::Vector3d(0, 0, 0.3) +
         R2 * Eigen::Vector3d(0.4, 0, 0) + R3 * Eigen::Vector3d(0.3, 0, 0);
}

TEST(ImportedVisualTip, TheRunWritesTheTipErgonVisualComputes) {
  if (!displayAvailable()) GTEST_SKIP() << "no X display (the suite runs under xvfb-run)";
  test::ScratchDir dir("imported-tip");
  ::setenv("ERGON_LIBRARY_PATH", (test::repositoryDir() + "/models/library").c_str(), 1);
  const std::string ergon = std::string(ERGON_BIN_DIR) + "/ergon";
  ipc::ChildProcess import(
      {ergon, "import-urdf", test::repositoryDir() + "/docs/images/demo_arm.urdf", "-o",
       dir.file("out"), "--tip", "tool0", "--motion", "j1=0.8*sin(0.5*t)", "--motion",
       "j2=0.4+0.3*sin(t)", "--motion", "j3=0.6*sin(0.7*t)"},
      dir.file("import.txt"));
  ASSERT_EQ(import.wait(std::chrono::milliseconds(60000)), 0);

  const std::string csv = dir.file("run.csv");
  ipc::ChildProcess run({ergon, "run", dir.file("out/demo_arm.bgm"), "--visual", "--offscreen",
                         "--t-end", "2", "--out", csv, "--quiet"},
                        dir.file("out.txt"));
  const int status = run.wait(std::chrono::milliseconds(120000));
  std::ifstream log(dir.file("out.txt"));
  const std::string output((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  ASSERT_EQ(status, 0) << output;

  const sim::ResultTable table = sweep::readCsvTable(csv);
  auto column = [&](const std::string& name) {
    const auto it = std::find(table.columns.begin(), table.columns.end(), name);
    EXPECT_NE(it, table.columns.end()) << name << " is not a column";
    return static_cast<size_t>(it - table.columns.begin());
  };
  const size_t j1 = column("j1"), j2 = column("j2"), j3 = column("j3");
  const size_t visual[] = {column("pxv"), column("pyv"), column("pzv")};
  const size_t own[] = {column("tip_x"), column("tip_y"), column("tip_z")};
  ASSERT_EQ(table.rows.size(), 201u);
  double worstVisual = 0.0, worstModel = 0.0;
  for (const auto& row : table.rows) {
    const Eigen::Vector3d expected = demoArmTip(row[j1], row[j2], row[j3]);
    for (int i = 0; i < 3; ++i) {
      ASSERT_TRUE(std::isfinite(row[visual[i]])) << "t = " << row[0] << "\n" << output;
      worstVisual = std::max(worstVisual, std::abs(row[visual[i]] - expected[i]));
      worstModel = std::max(worstModel, std::abs(row[own[i]] - expected[i]));
    }
  }
  std::cout << "[ info ] imported arm: visual tip vs forward kinematics: " << worstVisual
            << " m, the model's tip: " << worstModel << " m\n";
  EXPECT_LE(worstVisual, 1e-12);
  EXPECT_LE(worstModel, 1e-12);
}

}  // namespace
}  // namespace ergon::visual
