// ergon-visual coupled to a simulation (the test, an ipc::SimulationEndpoint) for a tree: the
// simulation asks for the tip (px, py, pz) and a named tip (NAME_x, NAME_y, NAME_z) and gets both,
// against frames composed in the test; a name no tip has is refused.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <chrono>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "ergon/ipc/simulation_endpoint.h"
#include "visual_test_util.h"

namespace ergon::visual::test {
namespace {

using namespace std::chrono_literals;

// Two arms on a turning torso; a tip at each hand (docs/visual-script.md, trees).
constexpr const char* kTree = R"(robot tree
joint 1 revolute name waist axis 0 0 1 point 0 0 0
joint 2 revolute name left parent 1 axis 1 0 0 point 0 0.1 0.3
joint 3 prismatic name right parent 1 axis 0 -1 0 point 0 -0.1 0.3
part torso box 0.1 0.15 0.3 link 1 position 0 0 0.15
tip 0 0.4 0.3 link 2 name left_hand
tip 0 -0.4 0.3 link 3 name right_hand
)";

// The tree's script in a scratch directory, ergon-visual coupled to it off screen, the session
// open (the handshake is the test's).
class TreeCoupling : public ::testing::Test {
 protected:
  TreeCoupling() : dir_("tree-coupling"), script_(dir_.file("tree.visual")) {
    std::ofstream(script_) << kTree;
    vis_ = std::make_unique<Visualizer>(
        std::vector<std::string>{script_, "--offscreen", "--pipe", sim_.directory()},
        dir_.file("out.txt"));
  }
  void SetUp() override { ASSERT_TRUE(sim_.open(10s).ok()); }

  ScratchDir dir_;
  std::string script_;
  ipc::SimulationEndpoint sim_;
  std::unique_ptr<Visualizer> vis_;
};

TEST_F(TreeCoupling, EveryNamedTipIsAReturnedValue) {
  Visualizer& vis = *vis_;
  ASSERT_TRUE(
      sim_.handshake(
              {"waist", "left", "right"},
              {"right_hand_z", "px", "py", "pz", "right_hand_x", "right_hand_y", "left_hand_y"}, 5s)
          .ok())
      << vis.output();
  std::vector<double> back;
  for (int k = 0; k < 20; ++k) {
    const std::vector<double> q = {0.3 * k - 2.0, 0.2 * k - 1.5, 0.01 * k - 0.1};
    ASSERT_TRUE(sim_.exchange(0.1 * k, q, back, 2000ms).ok()) << vis.output();
    ASSERT_EQ(back.size(), 7u);
    // The hands, composed link by link: the torso turned about z, the left arm turned about x
    // at its shoulder on the torso, the right one slid along -y from its shoulder.
    const Eigen::Matrix3d Rt = Eigen::AngleAxisd(q[0], Eigen::Vector3d::UnitZ()).matrix();
    const Eigen::Vector3d left =
        Rt * (Eigen::Vector3d(0, 0.1, 0.3) +
              Eigen::AngleAxisd(q[1], Eigen::Vector3d::UnitX()) * Eigen::Vector3d(0, 0.3, 0));
    const Eigen::Vector3d right = Rt * Eigen::Vector3d(0, -0.4 - q[2], 0.3);
    EXPECT_NEAR(back[1], left.x(), 1e-14);
    EXPECT_NEAR(back[2], left.y(), 1e-14);
    EXPECT_NEAR(back[3], left.z(), 1e-14);
    EXPECT_NEAR(back[6], left.y(), 1e-14);
    EXPECT_NEAR(back[4], right.x(), 1e-14);
    EXPECT_NEAR(back[5], right.y(), 1e-14);
    EXPECT_NEAR(back[0], right.z(), 1e-14);
  }
  EXPECT_TRUE(sim_.goodbye(1s).ok());
  EXPECT_EQ(vis.wait(10000), 0) << vis.output();
}

TEST_F(TreeCoupling, ATipNameTheScriptDoesNotHaveIsRefused) {
  const ipc::Status s = sim_.handshake({"waist"}, {"px", "foot_x"}, 5s);
  EXPECT_EQ(s.code(), ipc::StatusCode::PeerError) << s.message();
  EXPECT_NE(s.message().find("cannot compute returned value 'foot_x'"), std::string::npos)
      << s.message();
  EXPECT_NE(s.message().find("left_hand_x, left_hand_y, left_hand_z, right_hand_x"),
            std::string::npos)
      << s.message();
}

}  // namespace
}  // namespace ergon::visual::test
