// `ergon run MODEL --visual` on the spherical pendulum (models/mechanics3d-examples), its ipc
// block fed the ball joint's quaternion (ball.quat[1..4] to the inputs ball_qw .. ball_qz,
// docs/protocol.md): the run writes the model's own visual script (a ball joint) and couples
// ergon-visual to it. Along the whole run the visual tip it returns is the tip turned by the
// rotation of the quaternion the model sent (written here by hand, to 1e-14 m), and the
// model's own tip, the bob's frame b (its centre of mass, the outputs x, y, z), within the
// model's error weight at that size: the model's orientation entries are algebraic unknowns
// that IDA's Newton iteration solves to its tolerance (measured 5.6e-11 m, rtol 1e-8).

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
#include "quaternion_rotation.h"
#include "spherical_pendulum_ipc.h"
#include "visual_test_util.h"

namespace ergon::visual {
namespace {

namespace fs = std::filesystem;

TEST(BallJointRun, TheVisualTipOfTheSphericalPendulumIsTheModelsTip) {
  if (!displayAvailable()) GTEST_SKIP() << "no X display (the suite runs under xvfb-run)";
  test::ScratchDir dir("ball-run");
  const fs::path examples = fs::path(test::repositoryDir()) / "models/mechanics3d-examples";
  model::Component doc = model::loadComponentFile((examples / "spherical-pendulum.bgm").string());
  // The ipc block: the quaternion out, the tip back as outputs pxv, pyv, pzv.
  ergon::test::addQuaternionIpcBlock(doc, {"ball_qw", "ball_qx", "ball_qy", "ball_qz"});
  for (const char* axis : {"x", "y", "z"}) {
    model::Output out;
    out.name = std::string("p") + axis + "v";
    out.expr = std::string("visual.p") + axis;
    doc.outputs.push_back(out);
  }
  for (int k = 0; k < 4; ++k) {
    model::Output out;
    out.name = std::string("q") + "wxyz"[k];
    out.expr = "ball.quat[" + std::to_string(k + 1) + "]";
    doc.outputs.push_back(out);
  }
  const std::string model = dir.file("pendulum.bgm");
  model::saveComponentFile(doc, model);
  ::setenv("ERGON_LIBRARY_PATH", (test::repositoryDir() + "/models/library").c_str(), 1);

  const std::string csv = dir.file("run.csv");
  const auto [status, output] =
      test::runProgram({std::string(ERGON_BIN_DIR) + "/ergon", "run", model, "--visual",
                        "--offscreen", "--t-end", "3", "--out", csv, "--quiet"},
                       dir.file("out.txt"));
  ASSERT_EQ(status, 0) << output;

  auto columns = test::csvColumns(csv);
  const auto &x = columns["x"], &y = columns["y"], &z = columns["z"];
  const auto &pxv = columns["pxv"], &pyv = columns["pyv"], &pzv = columns["pzv"];
  ASSERT_EQ(x.size(), 301u);
  ASSERT_EQ(pzv.size(), 301u);
  const auto &qw = columns["qw"], &qx = columns["qx"], &qy = columns["qy"], &qz = columns["qz"];
  ASSERT_EQ(qz.size(), 301u);
  const double length = 0.4;  // [m] the model's L, pivot to the centre of mass (frame b)
  double exact = 0.0, worst = 0.0, swing = 0.0;
  for (size_t k = 0; k < x.size(); ++k) {
    const Eigen::Vector3d visualTip(pxv[k], pyv[k], pzv[k]), modelTip(x[k], y[k], z[k]);
    ASSERT_TRUE(visualTip.allFinite()) << "sample " << k << "\n" << output;
    // The tip at (0, 0, -L) turned by the normalised quaternion's rotation (its third column).
    const Eigen::Vector3d turned =
        -length * ergon::test::rotationOfQuaternion(qw[k], qx[k], qy[k], qz[k]).col(2);
    exact = std::max(exact, (visualTip - turned).cwiseAbs().maxCoeff());
    worst = std::max(worst, (visualTip - modelTip).cwiseAbs().maxCoeff());
    swing = std::max(swing, (modelTip - Eigen::Vector3d(x[0], y[0], z[0])).norm());
  }
  std::cout << "[ info ] ball joint: visual tip vs the quaternion's rotation " << exact
            << " m, vs the model's tip " << worst << " m (the bob moves " << swing << " m)\n";
  EXPECT_GT(swing, 0.1);  // it swings: the comparison is not of one pose
  EXPECT_LE(exact, 1e-14);
  // The model's error weight for a coordinate of size L: rtol L + atol (its run block).
  EXPECT_LE(worst, 1e-8 * length + 1e-10);
  // Every input of the ipc block is a value of the script's ball joint.
  EXPECT_EQ(output.find("warning"), std::string::npos) << output;
  EXPECT_EQ(output.find("refused"), std::string::npos) << output;
}

}  // namespace
}  // namespace ergon::visual
