// The scene from a model (libs/urdf model_scene.h, ergon visual-script): the RRP robot's
// generated script, read by libs/scene as ergon-visual reads it, against the paper (the tip
// along Eq. 3 against Eq. 2, the STL parts on their DH frames), a one-joint model's box
// against the frame computed by hand, and bad input named by instance and parameter.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "ergon/model/bgm_file.h"
#include "ergon/scene/pose.h"
#include "ergon/scene/script_parser.h"
#include "ergon/urdf/model_scene.h"
#include "ergon_process.h"
#include "error_checks.h"
#include "quaternion_rotation.h"
#include "reference_robot.h"
#include "spherical_pendulum_ipc.h"
#include "temp_dir.h"

namespace ergon::urdf_test {
namespace {

namespace fs = std::filesystem;

using ergon::test::dhFrames;
using ergon::test::kL1;
using ergon::test::kL2;
using ergon::test::kL3;
using ergon::test::kPi;
using ergon::test::tipEq2;
using ergon::test::trajectoryEq3;

const std::string kRobot = std::string(ERGON_MODELS_DIR) + "/robot-rrp/robot.bgm";

// The robot's script generated into `dir` and read back (mesh root: its directory).
scene::Scene generatedRobotScene(const test::TempDir& dir) {
  const model::Component doc = model::loadComponentFile(kRobot);
  const urdf::VisualScript script = urdf::modelVisualScript(doc, kRobot);
  urdf::writeVisualScript(script, dir.file("robot.visual"));
  return scene::parseScript(dir.file("robot.visual"));
}

// The joints are the model's: axes and points at home, named after the ipc block's inputs,
// with the limits of the model's parameters; the tip rides on the prismatic link.
TEST(ModelScene, RobotJointsComeFromTheModel) {
  test::TempDir dir;
  const scene::Scene s = generatedRobotScene(dir);
  ASSERT_EQ(s.jointCount(), 3);
  EXPECT_EQ(s.joints[0].name, "theta1");
  EXPECT_EQ(s.joints[1].name, "theta2");
  EXPECT_EQ(s.joints[2].name, "d3");
  EXPECT_EQ(s.joints[0].type, scene::JointType::kRevolute);
  EXPECT_EQ(s.joints[2].type, scene::JointType::kPrismatic);
  EXPECT_LT((s.joints[1].axis - Eigen::Vector3d::UnitX()).norm(), 1e-15);
  EXPECT_LT((s.joints[1].point - Eigen::Vector3d(0, 0, kL1)).norm(), 1e-15);
  EXPECT_LT((s.joints[2].axis - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  EXPECT_NEAR(s.joints[0].upper, 170.0 * kPi / 180.0, 1e-14);
  EXPECT_NEAR(s.joints[1].lower, -kPi / 2, 1e-14);
  EXPECT_NEAR(s.joints[2].upper, 0.2, 1e-15);
  EXPECT_LT((s.tip - Eigen::Vector3d(0, kL3, kL1 + kL2)).norm(), 1e-15);
  EXPECT_EQ(s.tipLink, 3);
}

// The tip from poseAt along Eq. 3 (2001 samples, 0..20 s) against Eq. 2, within 1e-12 m.
TEST(ModelScene, RobotTipAlongTrajectoryMatchesEq2) {
  test::TempDir dir;
  const scene::Scene s = generatedRobotScene(dir);
  double worst = 0.0;
  for (int k = 0; k <= 2000; ++k) {
    const std::vector<double> q = trajectoryEq3(0.01 * k);
    const scene::Pose pose = scene::poseAt(s, q);
    worst = std::max(worst, (pose.tipInBase - tipEq2(q[0], q[1], q[2])).cwiseAbs().maxCoeff());
    EXPECT_TRUE(pose.outsideLimits.empty()) << "t = " << 0.01 * k;
  }
  std::cout << "generated script: largest tip error along Eq. 3: " << worst << " m\n";
  EXPECT_LT(worst, 1e-12);
}

// The bodies' STL parts (shape, shape_r, shape_R) sit on their DH frames at random joint
// values: T_i(q) · placement = A1 ··· Ai(q), within 1e-12; the meshes were copied beside the
// script.
TEST(ModelScene, RobotPartsFollowTheirDhFrames) {
  test::TempDir dir;
  const scene::Scene s = generatedRobotScene(dir);
  ASSERT_EQ(s.parts.size(), 3u);
  for (const auto& part : s.parts)
    EXPECT_TRUE(fs::is_regular_file(dir.file(part.file))) << part.file;
  std::mt19937 rng(20261224);
  std::uniform_real_distribution<double> angle(-kPi, kPi), slide(-0.2, 0.2);
  for (int trial = 0; trial < 100; ++trial) {
    const std::vector<double> q = {angle(rng), angle(rng), slide(rng)};
    const scene::Pose pose = scene::poseAt(s, q);
    const std::vector<Eigen::Isometry3d> frames = dhFrames(q);
    for (size_t i = 0; i < s.parts.size(); ++i) {
      const int link = s.parts[i].link;
      ASSERT_EQ(s.parts[i].name, "link" + std::to_string(link));
      EXPECT_LT((pose.partInBase[i].matrix() - frames[static_cast<size_t>(link - 1)].matrix())
                    .cwiseAbs()
                    .maxCoeff(),
                1e-12)
          << s.parts[i].name << " at trial " << trial;
    }
  }
}

// A one-joint model written by the test: a world placed at x0, turned by R0, a revolute joint
// about an oblique axis, a body with a box shape placed by shape_r and shape_R.
std::string oneJointModel(const std::string& shape, const std::string& axis = "[0.6, 0.0, 0.8]") {
  return R"J({"format": "ergon-bgm", "version": 1, "name": "one",
  "parameters": [{"name": "h", "value": 0.5}],
  "elements": [
    {"id": "ground", "kind": "component", "ref": "library:mechanics3d/world.bgm",
     "set": {"x0": [0.1, 0.2, "h"], "R0": [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]},
     "position": [0, 0]},
    {"id": "hinge", "kind": "component", "ref": "library:mechanics3d/revolute.bgm",
     "set": {"axis": )J" +
         axis + R"J(}, "position": [100, 0]},
    {"id": "drive", "kind": "Sf", "f": "cos(t)", "position": [100, 100]},
    {"id": "arm", "kind": "component", "ref": "library:mechanics3d/body.bgm",
     "set": {"ra": [0.0, 0.0, -0.1], "rb": [0.0, 0.0, 0.3], "shape": ")J" +
         shape + R"J(", "shape_r": [0.0, 0.0, 0.2],
             "shape_R": [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]],
             "colour": [0.1, 0.2, 0.3]},
     "position": [200, 0]}],
  "bonds": [{"from": "drive", "to": "hinge.drive"}],
  "connections": [{"from": "ground.frame", "to": "hinge.a"}, {"from": "hinge.b", "to": "arm.a"}],
  "outputs": [{"name": "q", "expr": "hinge.q"}]})J";
}

std::string writeModel(const test::TempDir& dir, const std::string& text) {
  ::setenv("ERGON_LIBRARY_PATH", (std::string(ERGON_MODELS_DIR) + "/library").c_str(), 1);
  std::ofstream(dir.file("one.bgm")) << text;
  return dir.file("one.bgm");
}

// The box's pose at a joint value, computed by hand: world W = (R0, x0), the joint's rotation
// about R0·axis through x0, the shape at shape_r, shape_R in the body's frame a (at the joint).
TEST(ModelScene, ABoxShapeSitsWhereTheFramesPutIt) {
  test::TempDir dir;
  const std::string file = writeModel(dir, oneJointModel("'box 0.1 0.2 0.3'"));
  const urdf::VisualScript script = urdf::modelVisualScript(model::loadComponentFile(file), file);
  const scene::Scene s = scene::parseScriptText(script.text, "one.visual", dir.path());
  ASSERT_EQ(s.jointCount(), 1);
  ASSERT_EQ(s.parts.size(), 1u);
  EXPECT_EQ(s.parts[0].shape, scene::PartShape::kBox);
  EXPECT_EQ(s.parts[0].sides, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_EQ(s.parts[0].colour, Eigen::Vector3d(0.1, 0.2, 0.3));
  Eigen::Matrix3d R0, shapeR;
  R0 << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  shapeR << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  const Eigen::Vector3d x0(0.1, 0.2, 0.5), axis(0.6, 0.0, 0.8);
  for (double q : {0.0, 0.7, -2.5}) {
    const scene::Pose pose = scene::poseAt(s, {q});
    const Eigen::Matrix3d R = R0 * Eigen::AngleAxisd(q, axis).toRotationMatrix();
    const Eigen::Vector3d position = x0 + R * Eigen::Vector3d(0, 0, 0.2);
    EXPECT_LT((pose.partInBase[0].translation() - position).norm(), 1e-15) << q;
    EXPECT_LT((pose.partInBase[0].linear() - R * shapeR).cwiseAbs().maxCoeff(), 1e-15) << q;
    // The tip: the chain's end, the body's frame b, 0.4 m from a along the body's z.
    EXPECT_LT((pose.tipInBase - (x0 + R * Eigen::Vector3d(0, 0, 0.4))).norm(), 1e-15) << q;
  }
}

// A joint held still (a flow source of 0) whose q reaches no ipc block is rigid where the model
// holds it, at its q_init: no joint in the script, the box where the turned frame puts it.
TEST(ModelScene, AJointHeldStillIsRigidAtItsStartValue) {
  test::TempDir dir;
  std::string text = oneJointModel("'box 0.1 0.2 0.3'");
  text.replace(text.find("\"cos(t)\""), 8, "0.0");
  text.replace(text.find("\"axis\": "), 8, "\"q_init\": 0.7, \"axis\": ");
  const std::string file = writeModel(dir, text);
  const urdf::VisualScript script = urdf::modelVisualScript(model::loadComponentFile(file), file);
  const scene::Scene s = scene::parseScriptText(script.text, "one.visual", dir.path());
  ASSERT_EQ(s.jointCount(), 0);
  ASSERT_EQ(s.parts.size(), 1u);
  Eigen::Matrix3d R0;
  R0 << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  const Eigen::Matrix3d R =
      R0 * Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.6, 0.0, 0.8)).toRotationMatrix();
  const scene::Pose pose = scene::poseAt(s, {});
  EXPECT_LT((pose.partInBase[0].translation() -
             (Eigen::Vector3d(0.1, 0.2, 0.5) + R * Eigen::Vector3d(0, 0, 0.2)))
                .norm(),
            1e-15);
}

// A branched mechanism in nested components: the top holds a world and a Torso; the Torso (a
// definition of the file) a waist joint, its body, a branch on the body's frame b and two Arm
// instances on the branch's b1 and b2; each Arm an offset, a shoulder joint and an upper arm.
// The frames pass through the components' own bundles; the left shoulder's q reaches the top's
// ipc block out through two output ports. The script is a tree (the arms hang on the waist),
// with a tip at each hand, and at random joint values every part and tip sits where the frames
// composed in the test put it.
std::string nestedArmsModel() {
  const std::string frameIn =
      R"J([{"name": "v", "bond": 3, "direction": "out"}, {"name": "w", "bond": 3, "direction": "out"},
         {"name": "x", "signal": 3, "direction": "in"}, {"name": "R", "signal": [3, 3], "direction": "in"}])J";
  return R"J({"format": "ergon-bgm", "version": 1, "name": "nested",
  "definitions": {
    "Arm": {
      "parameters": [{"name": "offset", "value": [0.0, 0.2, 0.0]}, {"name": "axis", "value": [1.0, 0.0, 0.0]},
                     {"name": "L", "value": 0.3},
                     {"name": "shoulder_lower", "value": -1.0}, {"name": "shoulder_upper", "value": 1.5}],
      "elements": [
        {"id": "base", "kind": "bundle", "type": "frame", "members": )J" +
         frameIn + R"J(, "position": [0, 0]},
        {"id": "off", "kind": "component", "ref": "library:mechanics3d/fixed.bgm", "set": {"r": "offset"}, "position": [100, 0]},
        {"id": "shoulder", "kind": "component", "ref": "library:mechanics3d/revolute.bgm", "set": {"axis": "axis"}, "position": [200, 0]},
        {"id": "drive", "kind": "Sf", "f": "cos(t)", "position": [200, 100]},
        {"id": "upper", "kind": "component", "ref": "library:mechanics3d/body.bgm",
         "set": {"rb": [0.0, "L", 0.0], "shape": "'box 0.04 0.3 0.04'"}, "position": [300, 0]},
        {"id": "q", "kind": "output", "position": [300, 100]}],
      "bonds": [{"from": "drive", "to": "shoulder.drive"}],
      "signals": [{"from": "shoulder.q", "to": "q"}],
      "connections": [{"from": "base", "to": "off.a"}, {"from": "off.b", "to": "shoulder.a"},
                      {"from": "shoulder.b", "to": "upper.a"}]
    },
    "Torso": {
      "elements": [
        {"id": "base", "kind": "bundle", "type": "frame", "members": )J" +
         frameIn + R"J(, "position": [0, 0]},
        {"id": "waist", "kind": "component", "ref": "library:mechanics3d/revolute.bgm", "set": {"axis": [0.0, 0.0, 1.0]}, "position": [100, 0]},
        {"id": "turn", "kind": "Sf", "f": "sin(t)", "position": [100, 100]},
        {"id": "chest", "kind": "component", "ref": "library:mechanics3d/body.bgm",
         "set": {"ra": [0.0, 0.0, -0.2], "rb": [0.0, 0.0, 0.3], "shape": "'box 0.2 0.4 0.5'"}, "position": [200, 0]},
        {"id": "fork", "kind": "component", "ref": "library:mechanics3d/branch.bgm", "position": [300, 0]},
        {"id": "left", "kind": "component", "ref": "#Arm", "position": [400, 0]},
        {"id": "right", "kind": "component", "ref": "#Arm",
         "set": {"offset": [0.0, -0.2, 0.0], "axis": [0.0, 0.6, 0.8], "L": -0.25}, "position": [400, 100]},
        {"id": "left_q", "kind": "output", "position": [500, 0]}],
      "bonds": [{"from": "turn", "to": "waist.drive"}],
      "signals": [{"from": "left.q", "to": "left_q"}],
      "connections": [{"from": "base", "to": "waist.a"}, {"from": "waist.b", "to": "chest.a"},
                      {"from": "chest.b", "to": "fork.a"}, {"from": "fork.b1", "to": "left.base"},
                      {"from": "fork.b2", "to": "right.base"}]
    }
  },
  "elements": [
    {"id": "ground", "kind": "component", "ref": "library:mechanics3d/world.bgm",
     "set": {"x0": [0.1, 0.0, 0.5], "R0": [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]}, "position": [0, 0]},
    {"id": "torso", "kind": "component", "ref": "#Torso", "position": [100, 0]},
    {"id": "visual", "kind": "ipc", "inputs": ["left_shoulder"], "returns": ["px", "py", "pz"], "position": [200, 0]}],
  "signals": [{"from": "torso.left_q", "to": "visual.left_shoulder"}],
  "connections": [{"from": "ground.frame", "to": "torso.base"}],
  "outputs": [{"name": "q", "expr": "torso.left_q"}]})J";
}

TEST(ModelScene, NestedComponentsAndABranchGiveATree) {
  test::TempDir dir;
  const std::string file = writeModel(dir, nestedArmsModel());
  const urdf::VisualScript script = urdf::modelVisualScript(model::loadComponentFile(file), file);
  EXPECT_TRUE(script.warnings.empty()) << script.warnings.front();
  const scene::Scene s = scene::parseScriptText(script.text, "nested.visual", dir.path());
  ASSERT_EQ(s.jointCount(), 3) << script.text;
  EXPECT_EQ(s.joints[0].name, "torso_waist");    // its path, made an identifier
  EXPECT_EQ(s.joints[1].name, "left_shoulder");  // the ipc input its q reaches
  EXPECT_EQ(s.joints[2].name, "torso_right_shoulder");
  EXPECT_EQ(s.joints[1].parent, 1);
  EXPECT_EQ(s.joints[2].parent, 1);
  EXPECT_NEAR(s.joints[2].lower, -1.0, 1e-15);  // the Arm's shoulder_lower, shoulder_upper
  EXPECT_NEAR(s.joints[2].upper, 1.5, 1e-15);
  EXPECT_EQ(s.tipName, "torso_left_upper_b");
  ASSERT_EQ(s.moreTips.size(), 1u);
  EXPECT_EQ(s.moreTips[0].name, "torso_right_upper_b");
  ASSERT_EQ(s.parts.size(), 3u);

  // The frames composed here: the world (R0, x0), the waist about R0 z, the chest's frame b
  // 0.5 m up its z, each arm's offset, its shoulder about its axis, its upper arm's frame b.
  Eigen::Matrix3d R0;
  R0 << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  const Eigen::Vector3d x0(0.1, 0.0, 0.5);
  std::mt19937 random(35);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  double worst = 0.0;
  for (int trial = 0; trial < 30; ++trial) {
    const std::vector<double> q = {angle(random), angle(random), angle(random)};
    const Eigen::Matrix3d Rw = R0 * Eigen::AngleAxisd(q[0], Eigen::Vector3d::UnitZ()).matrix();
    const Eigen::Vector3d& chestA = x0;  // the chest's frame a, at the waist
    const Eigen::Vector3d chestB = x0 + Rw * Eigen::Vector3d(0, 0, 0.5);
    struct ArmFrames {
      Eigen::Vector3d a, b;
      Eigen::Matrix3d R;
    };
    auto arm = [&](const Eigen::Vector3d& offset, const Eigen::Vector3d& axis, double L,
                   double value) {
      const Eigen::Vector3d shoulder = chestB + Rw * offset;
      const Eigen::Matrix3d R = Rw * Eigen::AngleAxisd(value, axis).matrix();
      return ArmFrames{shoulder, shoulder + R * Eigen::Vector3d(0, L, 0), R};
    };
    const ArmFrames left = arm({0, 0.2, 0}, {1, 0, 0}, 0.3, q[1]);
    const ArmFrames right = arm({0, -0.2, 0}, {0, 0.6, 0.8}, -0.25, q[2]);
    const scene::Pose pose = scene::poseAt(s, q);
    worst = std::max(worst, (pose.tipInBase - left.b).norm());
    worst = std::max(worst, (pose.moreTipsInBase[0] - right.b).norm());
    // The parts: the chest, then each upper arm, at its body's frame a.
    const std::vector<std::pair<Eigen::Vector3d, Eigen::Matrix3d>> frames = {
        {chestA, Rw}, {left.a, left.R}, {right.a, right.R}};
    for (size_t i = 0; i < frames.size(); ++i) {
      worst = std::max(worst, (pose.partInBase[i].translation() - frames[i].first).norm());
      worst =
          std::max(worst, (pose.partInBase[i].linear() - frames[i].second).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_LT(worst, 1e-14);
}

// Bad shapes, a non-unit axis, a model without a world: the message names the instance and
// the parameter.
TEST(ModelScene, BadInputNamesTheInstanceAndParameter) {
  test::TempDir dir;
  auto messageOf = [&](const std::string& text) {
    const std::string file = writeModel(dir, text);
    return test::inputErrorOf(
        [&] { urdf::modelVisualScript(model::loadComponentFile(file), file); });
  };
  EXPECT_TRUE(test::contains(messageOf(oneJointModel("'cube 1'")),
                             "one.bgm: instance arm: parameter shape: 'cube 1': give 'box X Y Z'"));
  EXPECT_TRUE(test::contains(messageOf(oneJointModel("'box 0.1 0.2'")),
                             "instance arm: parameter shape: 'box 0.1 0.2': box takes 3 positive"));
  EXPECT_TRUE(
      test::contains(messageOf(oneJointModel("'sphere -1'")),
                     "instance arm: parameter shape: 'sphere -1': sphere takes 1 positive"));
  EXPECT_TRUE(test::contains(messageOf(oneJointModel("'parts/missing.stl'")),
                             "instance arm: parameter shape: 'parts/missing.stl': no such file"));
  EXPECT_TRUE(test::contains(messageOf(oneJointModel("0.5")),
                             "instance arm: parameter shape: expected text in single quotes"));
  EXPECT_TRUE(test::contains(messageOf(oneJointModel("''", "[1.0, 1.0, 0.0]")),
                             "instance hinge: parameter axis: is not a unit vector"));
  const std::string spring = std::string(ERGON_MODELS_DIR) + "/examples/mass-spring-damper.bgm";
  EXPECT_TRUE(test::contains(test::inputErrorOf([&] {
                               urdf::modelVisualScript(model::loadComponentFile(spring), spring);
                             }),
                             "mass-spring-damper.bgm: no instance of mechanics3d/world.bgm"));
}

// The mechanics3d examples, with the library found as `ergon run` finds it.
std::string example(const std::string& name) {
  ::setenv("ERGON_LIBRARY_PATH", (std::string(ERGON_MODELS_DIR) + "/library").c_str(), 1);
  return std::string(ERGON_MODELS_DIR) + "/mechanics3d-examples/" + name + ".bgm";
}

// Gives the body `id` of `doc` a box shape centred at `r` from its frame a (body axes).
void addBox(model::Component& doc, const std::string& id, const Eigen::Vector3d& sides,
            const Eigen::Vector3d& r) {
  for (auto& e : doc.elements) {
    if (e.id != id) continue;
    e.overrides["shape"] = "'box " + std::to_string(sides.x()) + " " + std::to_string(sides.y()) +
                           " " + std::to_string(sides.z()) + "'";
    e.overrides["shape_r"] = model::Value::array({r.x(), r.y(), r.z()});
    return;
  }
  FAIL() << "no element " << id;
}

// The script of an example (its bodies given boxes by `shape`), read back by libs/scene.
scene::Scene exampleScene(const std::string& name,
                          const std::function<void(model::Component&)>& shape = {}) {
  const std::string file = example(name);
  model::Component doc = model::loadComponentFile(file);
  if (shape) shape(doc);
  const urdf::VisualScript script = urdf::modelVisualScript(doc, file);
  EXPECT_TRUE(script.warnings.empty()) << script.warnings.front();
  return scene::parseScriptText(script.text, name + ".visual", fs::path(file).parent_path());
}

Eigen::Matrix3d rotationAbout(const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
}

// The planar four-bar (models/mechanics3d-examples/four-bar.bgm): the cut joint that closes
// the loop at C poses nothing, so the scene is the tree of its revolute joints, the crank and
// coupler from pivot A and the rocker from pivot D. At random joint values its three rods
// (boxes centred on them) and both tips sit where the forward kinematics written here puts
// them; at the model's start values (its parameters' formulas, written again here) the
// coupler's end meets the rocker's: the loop closes in the scene.
TEST(ModelScene, TheFourBarsSceneIsItsTreeOfRevoluteJoints) {
  const double a = 0.1, b = 0.35, c = 0.3, d = 0.4;  // [m] crank, coupler, rocker, ground
  const scene::Scene s = exampleScene("four-bar", [&](model::Component& doc) {
    addBox(doc, "crank", {0.02, 0.02, a}, {0, 0, -a / 2});
    addBox(doc, "coupler", {0.02, 0.02, b}, {0, 0, -b / 2});
    addBox(doc, "rocker", {0.02, 0.02, c}, {0, 0, -c / 2});
  });
  ASSERT_EQ(s.jointCount(), 3);
  EXPECT_EQ(s.joints[0].name, "jointA");
  EXPECT_EQ(s.joints[1].name, "jointB");
  EXPECT_EQ(s.joints[2].name, "jointD");
  EXPECT_EQ(s.joints[0].parent, 0);
  EXPECT_EQ(s.joints[1].parent, 1);
  EXPECT_EQ(s.joints[2].parent, 0);
  ASSERT_EQ(s.parts.size(), 3u);
  ASSERT_EQ(s.moreTips.size(), 1u);
  EXPECT_EQ(s.tipName, "coupler_b");
  EXPECT_EQ(s.moreTips[0].name, "rocker_b");

  // Forward kinematics: each joint about the world's x through its pivot, each rod's frame b
  // its length down its own -z from its frame a.
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), down(0, 0, -1), D(0, d, 0);
  struct Frames {
    std::vector<Eigen::Vector3d> a, b;
    std::vector<Eigen::Matrix3d> R;
  };
  auto frames = [&](const std::vector<double>& q) {
    Frames f;
    const Eigen::Matrix3d RA = rotationAbout(x, q[0]), RB = RA * rotationAbout(x, q[1]),
                          RD = rotationAbout(x, q[2]);
    const Eigen::Vector3d B = RA * (a * down), C = B + RB * (b * down), Cr = D + RD * (c * down);
    f.a = {Eigen::Vector3d::Zero(), B, D};
    f.b = {B, C, Cr};
    f.R = {RA, RB, RD};
    return f;
  };
  const double lengths[] = {a, b, c};
  std::mt19937 random(13);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  double worst = 0.0;
  for (int trial = 0; trial < 30; ++trial) {
    const std::vector<double> q = {angle(random), angle(random), angle(random)};
    const scene::Pose pose = scene::poseAt(s, q);
    const Frames f = frames(q);
    worst = std::max(worst, (pose.tipInBase - f.b[1]).norm());
    worst = std::max(worst, (pose.moreTipsInBase[0] - f.b[2]).norm());
    for (size_t p = 0; p < 3; ++p) {  // the parts by name: the crank, coupler and rocker
      const char* rods[] = {"crank", "coupler", "rocker"};
      const size_t i = static_cast<size_t>(std::find(rods, rods + 3, s.parts[p].name) - rods);
      ASSERT_LT(i, 3u) << s.parts[p].name;
      const Eigen::Vector3d centre = f.a[i] + f.R[i] * (lengths[i] / 2 * down);
      worst = std::max(worst, (pose.partInBase[p].translation() - centre).norm());
      worst = std::max(worst, (pose.partInBase[p].linear() - f.R[i]).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_LT(worst, 1e-14);

  // The start: the crank at theta0 from +y, the coupler's and rocker's angles of the closed
  // loop (law of cosines), as joint angles from -z (q = angle + pi/2, relative for the
  // coupler).
  const double theta0 = 0.3;
  const Eigen::Vector2d B0(a * std::cos(theta0), a * std::sin(theta0));
  const double rBD = (Eigen::Vector2d(d, 0) - B0).norm();
  const double psi2 =
      std::atan2(-B0.y(), d - B0.x()) + std::acos((b * b + rBD * rBD - c * c) / (2 * b * rBD));
  const Eigen::Vector2d C0 = B0 + b * Eigen::Vector2d(std::cos(psi2), std::sin(psi2));
  const double psi3 = std::atan2(C0.y(), C0.x() - d);
  const scene::Pose start = scene::poseAt(s, {theta0 + kPi / 2, psi2 - theta0, psi3 + kPi / 2});
  EXPECT_LT((start.tipInBase - start.moreTipsInBase[0]).norm(), 1e-14);
  EXPECT_LT((start.tipInBase - Eigen::Vector3d(0, C0.x(), C0.y())).norm(), 1e-14);
}

// The sensed arm (sensed-arm.bgm): its frame sensor and relative sensor pose nothing and are
// passed over; the two links' boxes and the tip (the second link's frame b, which the frame
// sensor reads) against forward kinematics: joint 1 about z, joint 2 about the first link's y
// at its end, both links along their body x.
TEST(ModelScene, TheSensedArmsSensorsArePassedOver) {
  const double L1 = 0.5, L2 = 0.3;  // [m]
  const scene::Scene s = exampleScene("sensed-arm", [&](model::Component& doc) {
    addBox(doc, "link1", {L1, 0.04, 0.04}, {L1 / 2, 0, 0});
    addBox(doc, "link2", {L2, 0.03, 0.03}, {L2 / 2, 0, 0});
  });
  ASSERT_EQ(s.jointCount(), 2);
  EXPECT_EQ(s.joints[0].name, "joint1");
  EXPECT_EQ(s.joints[1].name, "joint2");
  EXPECT_EQ(s.joints[1].parent, 1);
  ASSERT_EQ(s.parts.size(), 2u);
  EXPECT_TRUE(s.moreTips.empty());
  std::mt19937 random(21);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  double worst = 0.0;
  for (int trial = 0; trial < 30; ++trial) {
    const std::vector<double> q = {angle(random), angle(random)};
    const Eigen::Matrix3d R1 = rotationAbout(Eigen::Vector3d::UnitZ(), q[0]);
    const Eigen::Matrix3d R2 = R1 * rotationAbout(Eigen::Vector3d::UnitY(), q[1]);
    const Eigen::Vector3d elbow = R1 * Eigen::Vector3d(L1, 0, 0);
    const Eigen::Vector3d tip = elbow + R2 * Eigen::Vector3d(L2, 0, 0);
    const scene::Pose pose = scene::poseAt(s, q);
    worst = std::max(worst, (pose.tipInBase - tip).norm());
    worst = std::max(
        worst, (pose.partInBase[0].translation() - R1 * Eigen::Vector3d(L1 / 2, 0, 0)).norm());
    worst = std::max(
        worst,
        (pose.partInBase[1].translation() - (elbow + R2 * Eigen::Vector3d(L2 / 2, 0, 0))).norm());
    worst = std::max(worst, (pose.partInBase[0].linear() - R1).cwiseAbs().maxCoeff());
    worst = std::max(worst, (pose.partInBase[1].linear() - R2).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-14);
}

// A universal joint is two revolute joints (q1 about axis1, then q2 about axis2 on the cross:
// R = Rot(axis1, q1) Rot(axis2, q2)), a cylindrical joint a revolute and a prismatic joint on
// one axis (x_b = x_a + axis d, R_b = Rot(axis, q)); each named after its instance and signal.
// The pendulum bob's and the dropped body's frames b against those formulas.
TEST(ModelScene, UniversalAndCylindricalJointsAreTwoScriptJoints) {
  const scene::Scene cardan = exampleScene("universal-pendulum");
  ASSERT_EQ(cardan.jointCount(), 2);
  EXPECT_EQ(cardan.joints[0].name, "cardan_q1");
  EXPECT_EQ(cardan.joints[1].name, "cardan_q2");
  EXPECT_EQ(cardan.joints[1].parent, 1);
  const scene::Scene slide = exampleScene("cylindrical-drop");
  ASSERT_EQ(slide.jointCount(), 2);
  EXPECT_EQ(slide.joints[0].name, "joint_q");
  EXPECT_EQ(slide.joints[1].name, "joint_d");
  EXPECT_EQ(slide.joints[0].type, scene::JointType::kRevolute);
  EXPECT_EQ(slide.joints[1].type, scene::JointType::kPrismatic);
  std::mt19937 random(8);
  std::uniform_real_distribution<double> angle(-kPi, kPi), distance(-1.0, 1.0);
  double worst = 0.0;
  for (int trial = 0; trial < 30; ++trial) {
    const double q1 = angle(random), q2 = angle(random), d = distance(random);
    const Eigen::Matrix3d R =
        rotationAbout(Eigen::Vector3d::UnitX(), q1) * rotationAbout(Eigen::Vector3d::UnitY(), q2);
    const double L = 0.4, r = 0.15;  // [m] the bob's ra, the body's -ra
    worst = std::max(
        worst, (scene::poseAt(cardan, {q1, q2}).tipInBase - R * Eigen::Vector3d(0, 0, -L)).norm());
    const Eigen::Vector3d body =
        Eigen::Vector3d(0, 0, d) +
        rotationAbout(Eigen::Vector3d::UnitZ(), q1) * Eigen::Vector3d(r, 0, 0);
    worst = std::max(worst, (scene::poseAt(slide, {q1, d}).tipInBase - body).norm());
  }
  EXPECT_LT(worst, 1e-14);
}

// The spherical pendulum's script: a ball joint at the pivot (the world's frame), named after
// the instance, with the bob's box and the tip (its frame b, the centre of mass L below the
// pivot) turned about the pivot by the quaternion's rotation.
TEST(ModelScene, TheSphericalPendulumHangsOnABallJoint) {
  const Eigen::Vector3d boxAt(0.0, 0.0, -0.1);  // from the bob's frame a, body axes
  const scene::Scene s = exampleScene("spherical-pendulum", [&](model::Component& doc) {
    addBox(doc, "bob", Eigen::Vector3d(0.05, 0.05, 0.8), boxAt);
  });
  ASSERT_EQ(s.jointCount(), 1);
  EXPECT_EQ(s.joints[0].type, scene::JointType::kBall);
  EXPECT_EQ(s.joints[0].name, "ball");
  EXPECT_EQ(s.joints[0].point, Eigen::Vector3d::Zero());
  EXPECT_EQ(s.tipLink, 1);
  ASSERT_EQ(s.parts.size(), 1u);
  std::mt19937 random(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double worst = 0.0;
  for (int k = 0; k < 100; ++k) {
    const double w = unit(random), x = unit(random), y = unit(random), z = unit(random);
    const Eigen::Matrix3d R = test::rotationOfQuaternion(w, x, y, z);
    const scene::Pose pose = scene::poseAt(s, {w, x, y, z});
    worst = std::max(worst, (pose.tipInBase - R * Eigen::Vector3d(0, 0, -0.4)).norm());
    worst = std::max(worst, (pose.partInBase[0].translation() - R * boxAt).norm());
    worst = std::max(worst, (pose.partInBase[0].linear() - R).norm());
  }
  EXPECT_LT(worst, 1e-14);
}

// The tumbling body's script: a free joint at the ground's frame, the box (its frame a, which
// is also the tip) moved by the position and turned by the quaternion.
TEST(ModelScene, TheTumblingBodyFliesOnAFreeJoint) {
  const scene::Scene s = exampleScene("tumbling-body", [&](model::Component& doc) {
    addBox(doc, "body", Eigen::Vector3d(0.3, 0.2, 0.1), Eigen::Vector3d::Zero());
  });
  ASSERT_EQ(s.jointCount(), 1);
  EXPECT_EQ(s.joints[0].type, scene::JointType::kFree);
  EXPECT_EQ(s.joints[0].name, "flight");
  ASSERT_EQ(s.parts.size(), 1u);
  EXPECT_EQ(s.parts[0].shape, scene::PartShape::kBox);
  std::mt19937 random(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double worst = 0.0;
  for (int k = 0; k < 100; ++k) {
    const Eigen::Vector3d r(unit(random), unit(random), unit(random));
    const double w = unit(random), x = unit(random), y = unit(random), z = unit(random);
    const Eigen::Matrix3d R = test::rotationOfQuaternion(w, x, y, z);
    const scene::Pose pose = scene::poseAt(s, {r.x(), r.y(), r.z(), w, x, y, z});
    worst = std::max(worst, (pose.tipInBase - r).norm());
    worst = std::max(worst, (pose.partInBase[0].translation() - r).norm());
    worst = std::max(worst, (pose.partInBase[0].linear() - R).norm());
  }
  EXPECT_LT(worst, 1e-14);
  // The other examples with ball and free joints (loops closed by cut joints, a thrown box)
  // give scripts too.
  for (const char* name : {"hinge-loop", "spherical-loop", "thrown-box"}) {
    const scene::Scene other = exampleScene(name);
    ASSERT_EQ(other.jointCount(), 1) << name;
    EXPECT_EQ(other.joints[0].type, scene::JointType::kFree) << name;
  }
}

// A ball joint whose quaternion reaches an ipc block's inputs NAME_qw .. NAME_qz is named NAME;
// an entry that reaches an input of another name is refused, naming both.
TEST(ModelScene, ABallJointIsNamedAfterTheIpcInputsOfItsQuaternion) {
  test::TempDir dir;
  const std::string file = example("spherical-pendulum");
  auto withInputs = [&](const std::vector<std::string>& inputs) {
    model::Component doc = model::loadComponentFile(file);
    test::addQuaternionIpcBlock(doc, inputs);
    const std::string copy = dir.file("pendulum.bgm");
    model::saveComponentFile(doc, copy);
    return copy;
  };
  const std::string named = withInputs({"pend_qw", "pend_qx", "pend_qy", "pend_qz"});
  const urdf::VisualScript script = urdf::modelVisualScript(model::loadComponentFile(named), named);
  const scene::Scene s = scene::parseScriptText(script.text, "p.visual", dir.path());
  ASSERT_EQ(s.jointCount(), 1);
  EXPECT_EQ(s.joints[0].name, "pend");
  const std::string wrong = withInputs({"pend_qw", "swing_qx"});
  EXPECT_TRUE(test::contains(
      test::inputErrorOf([&] { urdf::modelVisualScript(model::loadComponentFile(wrong), wrong); }),
      "pendulum.bgm: instance ball: ball.quat[2] reaches the ipc input swing_qx, expected "
      "pend_qx (as ball.quat[1] reaches pend_qw): a ball joint's values go to NAME_qw ... "
      "NAME_qz"));
}

// ergon visual-script as a program: the script and its meshes written, usage errors.
TEST(VisualScriptCommand, WritesTheScriptAndItsMeshes) {
  test::TempDir dir;
  const auto r = test::runErgon(
      {"visual-script", kRobot, "-o", dir.file("out/robot.visual"), "--tip", "link3.b"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(test::contains(r.err, "(3 joint(s), 3 mesh file(s))"));
  EXPECT_TRUE(fs::is_regular_file(dir.file("out/meshes/link1.stl")));
  const scene::Scene s = scene::parseScript(dir.file("out/robot.visual"));
  EXPECT_EQ(s.jointCount(), 3);

  const auto badTip =
      test::runErgon({"visual-script", kRobot, "-o", dir.file("x.visual"), "--tip", "link3.a"});
  EXPECT_EQ(badTip.status, 2);
  EXPECT_TRUE(test::contains(badTip.err, "--tip link3.a: no frame of that name gives a pose"));
  EXPECT_FALSE(fs::exists(dir.file("x.visual")));
  const auto usage = test::runErgon({"visual-script", kRobot});
  EXPECT_EQ(usage.status, 2);
  EXPECT_TRUE(test::contains(usage.err, "visual-script needs MODEL.bgm and -o FILE.visual"));
}

}  // namespace
}  // namespace ergon::urdf_test
