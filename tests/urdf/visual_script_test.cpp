// The visual script an import writes, read by libs/scene as ergon-visual reads it: at random
// joint values the scene's tip and every part (box, cylinder, sphere, an STL mesh the test writes)
// sit where KDL's forward kinematics of the same numbers puts the tip frame and the links'
// visual frames.

#include <gtest/gtest.h>

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/tree.hpp>

#include <random>

#include "ergon/geometry/primitives.h"
#include "ergon/geometry/stl_writer.h"
#include "ergon/model/bgm_file.h"
#include "ergon/scene/pose.h"
#include "ergon/scene/script_parser.h"
#include "ergon/urdf/model_scene.h"
#include "robot_spec.h"
#include "test_robots.h"

namespace ergon::urdf_test {
namespace {

// A visual frame of the spec: (link, xyz, rpy).
struct VisualFrame {
  std::string link;
  Vec3 xyz, rpy;
};

std::string originText(const VisualFrame& v) {
  return "<origin xyz=\"" + vec(v.xyz) + "\" rpy=\"" + vec(v.rpy) + "\"/>";
}

// The part's frame from KDL: the link's frame at q (the chain up to it) times the visual origin.
KDL::Frame kdlPartFrame(const KDL::Tree& tree, const std::string& root, const VisualFrame& v,
                        const std::vector<double>& q) {
  KDL::Chain chain;
  EXPECT_TRUE(tree.getChain(root, v.link, chain));
  KDL::JntArray jq(chain.getNrOfJoints());
  for (unsigned i = 0; i < chain.getNrOfJoints(); ++i)
    jq(i) = q[i];
  KDL::Frame f;
  KDL::ChainFkSolverPos_recursive(chain).JntToCart(jq, f);
  return f * KDL::Frame(KDL::Rotation::RPY(v.rpy.x, v.rpy.y, v.rpy.z),
                        KDL::Vector(v.xyz.x, v.xyz.y, v.xyz.z));
}

double distance(const Eigen::Isometry3d& ours, const KDL::Frame& theirs) {
  double d = 0.0;
  for (int i = 0; i < 3; ++i) {
    d = std::max(d, std::abs(ours.translation()[i] - theirs.p[i]));
    for (int j = 0; j < 3; ++j)
      d = std::max(d, std::abs(ours.linear()(i, j) - theirs.M(i, j)));
  }
  return d;
}

TEST(UrdfVisualScript, PartsAndTipFollowTheChain) {
  test::TempDir dir;
  // A mesh in millimetres, scaled by 0.001.
  geometry::writeBinaryStl(geometry::makeBox(40.0, 20.0, 10.0), dir.file("hand.stl"), "hand");
  RobotSpec spec = arm6();
  const std::vector<VisualFrame> frames = {{"l2", {0.2, 0.0, 0.0}, {0.0, 0.3, 0.0}},
                                           {"l3", {0.1, 0.01, 0.0}, {0.0, 1.5707963267948966, 0.2}},
                                           {"l5", {0.0, 0.02, 0.0}, {}},
                                           {"l6", {0.03, 0.0, 0.01}, {0.4, -0.3, 0.2}}};
  spec.visuals["l2"] =
      "<visual>" + originText(frames[0]) +
      "<geometry><box size=\"0.4 0.06 0.06\"/></geometry>"
      "<material name=\"blue\"><color rgba=\"0.2 0.3 0.9 1\"/></material></visual>";
  spec.visuals["l3"] = "<visual>" + originText(frames[1]) +
                       "<geometry><cylinder radius=\"0.03\" length=\"0.35\"/></geometry></visual>";
  spec.visuals["l5"] = "<visual>" + originText(frames[2]) +
                       "<geometry><sphere radius=\"0.04\"/></geometry></visual>";
  spec.visuals["l6"] = "<visual>" + originText(frames[3]) +
                       "<geometry><mesh filename=\"hand.stl\" scale=\"0.001 0.001 "
                       "0.001\"/></geometry></visual>";
  const std::string urdfFile = dir.file("arm6.urdf");
  {
    FILE* f = std::fopen(urdfFile.c_str(), "w");
    const std::string text = urdfText(spec);
    std::fwrite(text.data(), 1, text.size(), f);
    std::fclose(f);
  }
  urdf::ImportSettings settings;
  settings.tipLink = "tool0";
  const urdf::ImportOutput output = urdf::importUrdf(urdfFile, {}, settings);
  urdf::writeImport(output, dir.file("out"));
  const scene::Scene scene = scene::parseScript(dir.file("out/arm6.visual"));
  ASSERT_EQ(scene.jointCount(), 6);
  ASSERT_EQ(scene.parts.size(), 4u);
  EXPECT_EQ(scene.parts[3].scale, 0.001);

  // KDL's tree of the same numbers (the oracle tests' construction).
  KDL::Tree tree("base");
  for (const JointSpec& j : spec.joints) {
    const LinkSpec* child = nullptr;
    for (const auto& l : spec.links)
      if (l.name == j.child) child = &l;
    const KDL::Frame origin(KDL::Rotation::RPY(j.rpy.x, j.rpy.y, j.rpy.z),
                            KDL::Vector(j.xyz.x, j.xyz.y, j.xyz.z));
    KDL::Vector axis(j.axis.x, j.axis.y, j.axis.z);
    axis.Normalize();
    const KDL::Joint joint =
        j.moving() ? KDL::Joint(j.name, origin.p, origin.M * axis, KDL::Joint::RotAxis)
                   : KDL::Joint(j.name, KDL::Joint::Fixed);
    ASSERT_TRUE(tree.addSegment(KDL::Segment(child->name, joint, origin), j.parent));
  }

  // Random joint values: the scene against KDL.
  std::mt19937 random(13);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  double worst = 0.0;
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> q(6);
    for (double& v : q)
      v = angle(random);
    const scene::Pose pose = scene::poseAt(scene, q);
    const KDL::Frame tip = kdlPartFrame(tree, "base", {"tool0", {}, {}}, q);
    for (int i = 0; i < 3; ++i)
      worst = std::max(worst, std::abs(pose.tipInBase[i] - tip.p[i]));
    for (size_t p = 0; p < frames.size(); ++p)
      worst =
          std::max(worst, distance(pose.partInBase[p], kdlPartFrame(tree, "base", frames[p], q)));
  }
  report("visual script parts and tip vs KDL (max entry)", worst);
  EXPECT_LT(worst, 1e-12);
}

// KDL's tree of a spec (the oracle tests' construction).
KDL::Tree kdlTree(const RobotSpec& spec) {
  KDL::Tree tree(spec.links.front().name);
  for (const JointSpec& j : spec.joints) {
    const KDL::Frame origin(KDL::Rotation::RPY(j.rpy.x, j.rpy.y, j.rpy.z),
                            KDL::Vector(j.xyz.x, j.xyz.y, j.xyz.z));
    KDL::Vector axis(j.axis.x, j.axis.y, j.axis.z);
    axis.Normalize();
    const KDL::Joint joint =
        j.moving() ? KDL::Joint(j.name, origin.p, origin.M * axis,
                                j.type == "prismatic" ? KDL::Joint::TransAxis : KDL::Joint::RotAxis)
                   : KDL::Joint(j.name, KDL::Joint::Fixed);
    EXPECT_TRUE(tree.addSegment(KDL::Segment(j.child, joint, origin), j.parent));
  }
  return tree;
}

// The scene an imported model gives of itself (ergon visual-script on the written .bgm: the
// frames of its fixed offsets, joints, bodies and the weld before the flange with mass), at
// random joint values against KDL's forward kinematics of the URDF's numbers: the tip frame's
// origin, within 1e-12 m.
TEST(UrdfVisualScript, AnImportedModelsOwnSceneMatchesKdl) {
  test::TempDir dir;
  const RobotSpec spec = prismaticContinuousFlange();
  const std::string urdfFile = dir.file("slider.urdf");
  {
    FILE* f = std::fopen(urdfFile.c_str(), "w");
    const std::string text = urdfText(spec);
    std::fwrite(text.data(), 1, text.size(), f);
    std::fclose(f);
  }
  urdf::ImportSettings settings;
  settings.tipLink = "tool0";
  urdf::writeImport(urdf::importUrdf(urdfFile, {}, settings), dir.file("out"));
  ::setenv("ERGON_LIBRARY_PATH", (std::string(ERGON_MODELS_DIR) + "/library").c_str(), 1);
  const std::string modelFile = dir.file("out/slider.bgm");
  urdf::ModelSceneOptions options;
  options.tip = "tool.b";  // the fixed joint to the massless tool frame
  const urdf::VisualScript script =
      urdf::modelVisualScript(model::loadComponentFile(modelFile), modelFile, options);
  const scene::Scene scene = scene::parseScriptText(script.text, "slider.visual", dir.path());
  // The three moving joints, named as the URDF names them; the weld is rigid.
  ASSERT_EQ(scene.jointCount(), 3);
  EXPECT_EQ(scene.joints[0].name, "turn");
  EXPECT_EQ(scene.joints[1].name, "slide");
  EXPECT_EQ(scene.joints[2].name, "spin");
  EXPECT_EQ(scene.joints[1].type, scene::JointType::kPrismatic);

  const KDL::Tree tree = kdlTree(spec);
  std::mt19937 random(29);
  std::uniform_real_distribution<double> angle(-3.0, 3.0), slide(-0.3, 0.3);
  double worst = 0.0;
  for (int trial = 0; trial < 50; ++trial) {
    const std::vector<double> q = {angle(random), slide(random), 4.0 * angle(random)};
    const scene::Pose pose = scene::poseAt(scene, q);
    const KDL::Frame tip = kdlPartFrame(tree, "base", {"tool0", {}, {}}, q);
    for (int i = 0; i < 3; ++i)
      worst = std::max(worst, std::abs(pose.tipInBase[i] - tip.p[i]));
  }
  report("the imported model's own scene: tip vs KDL (max entry)", worst);
  EXPECT_LT(worst, 1e-12);
}

}  // namespace
}  // namespace ergon::urdf_test
