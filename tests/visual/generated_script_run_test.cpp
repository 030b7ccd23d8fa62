// `ergon run MODEL --visual` on a model whose ipc block names no script: the run writes the
// model's own visual script (ergon visual-script) and couples ergon-visual to it. The RRP robot
// (models/robot-rrp/robot.bgm without its hand-written script): the visual tip against the
// paper's Eq. 2 along the whole run, within 1e-12 m.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "ergon/model/bgm_file.h"
#include "visual_test_util.h"

namespace ergon::visual {
namespace {

namespace fs = std::filesystem;

TEST(GeneratedScriptRun, TheVisualTipOfTheModelsOwnScriptFollowsEq2) {
  if (!displayAvailable()) GTEST_SKIP() << "no X display (the suite runs under xvfb-run)";
  test::ScratchDir dir("generated");
  // The robot without a script: its STL shapes made absolute, the library found through
  // ERGON_LIBRARY_PATH, so that the copy runs from the scratch directory.
  const fs::path robotDir = fs::path(test::repositoryDir()) / "models/robot-rrp";
  model::Component doc = model::loadComponentFile((robotDir / "robot.bgm").string());
  for (auto& e : doc.elements) {
    if (e.kind == model::ElementKind::Ipc) e.properties.erase("script");
    auto shape = e.overrides.find("shape");
    if (shape == e.overrides.end()) continue;
    const std::string text = shape->second.get<std::string>();
    shape->second =
        "'" + (robotDir / text.substr(1, text.size() - 2)).lexically_normal().string() + "'";
  }
  const std::string model = dir.file("robot.bgm");
  model::saveComponentFile(doc, model);
  ::setenv("ERGON_LIBRARY_PATH", (test::repositoryDir() + "/models/library").c_str(), 1);

  const std::string csv = dir.file("run.csv");
  const auto [status, output] =
      test::runProgram({std::string(ERGON_BIN_DIR) + "/ergon", "run", model, "--visual",
                        "--offscreen", "--out", csv, "--quiet"},
                       dir.file("out.txt"));
  ASSERT_EQ(status, 0) << output;

  auto columns = test::csvColumns(csv);
  const auto &t1 = columns["theta1"], &t2 = columns["theta2"], &d3 = columns["d3"];
  const auto &pxv = columns["pxv"], &pyv = columns["pyv"], &pzv = columns["pzv"];
  ASSERT_EQ(t1.size(), 2001u);
  ASSERT_EQ(pzv.size(), 2001u);
  double worst = 0.0;
  for (size_t k = 0; k < t1.size(); ++k) {
    const Eigen::Vector3d visual(pxv[k], pyv[k], pzv[k]);
    ASSERT_TRUE(visual.allFinite()) << "sample " << k << "\n" << output;
    worst = std::max(worst, (visual - test::tipEq2(t1[k], t2[k], d3[k])).cwiseAbs().maxCoeff());
  }
  std::cout << "[ info ] generated script: visual tip vs Eq. 2 along the run: " << worst << " m\n";
  EXPECT_LE(worst, 1e-12);
  // Every body's shape was found and every input of the ipc block is a joint of the script.
  EXPECT_EQ(output.find("warning"), std::string::npos) << output;
}

}  // namespace
}  // namespace ergon::visual
