// The text under the robot: a value that rounds to zero reads 0.00, never -0.00.

#include "pose_text.h"

#include <gtest/gtest.h>

namespace {

using namespace ergon;

TEST(PoseText, ValuesRoundingToZeroHaveNoSign) {
  scene::Scene s;
  scene::Joint revolute;
  revolute.index = 1;
  revolute.name = "theta1";
  scene::Joint prismatic;
  prismatic.index = 2;
  prismatic.name = "d2";
  prismatic.type = scene::JointType::kPrismatic;
  s.joints = {revolute, prismatic};
  scene::Pose pose;
  pose.tipInBase = Eigen::Vector3d(-1e-9, -0.25, 0.0);
  const std::string text = visual::poseText(s, {-1e-6, -1e-7}, pose, "t = 0 s");
  EXPECT_NE(text.find("1 theta1 = 0.00 deg"), std::string::npos) << text;
  EXPECT_NE(text.find("2 d2 = 0.0000 m"), std::string::npos) << text;
  EXPECT_NE(text.find("tip (base frame) = (0.0000, -0.2500, 0.0000) m"), std::string::npos) << text;
  EXPECT_EQ(text.find("-0.0"), std::string::npos) << text;
}

TEST(PoseText, NegativeValuesKeepTheirSign) {
  scene::Scene s;
  scene::Joint revolute;
  revolute.index = 1;
  revolute.name = "theta1";
  s.joints = {revolute};
  const std::string text = visual::poseText(s, {-0.5}, scene::Pose{}, "");
  EXPECT_NE(text.find("1 theta1 = -28.65 deg"), std::string::npos) << text;
}

}  // namespace
