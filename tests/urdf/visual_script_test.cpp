// The visual script an import writes, read by libs/scene as ergon-visual reads it: at random
// joint values the scene's tip and every part (box, cylinder, sphere, an STL mesh the test writes)
// sit where KDL's forward kinematics of the same numbers puts the tip frame and the links'
// visual frames.

#include <gtest/gtest.h>

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/tree.hpp>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <map>
#include <random>

#include "ergon/geometry/primitives.h"
#include "ergon/geometry/stl_writer.h"
#include "ergon/model/bgm_file.h"
#include "ergon/scene/part_mesh.h"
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
  EXPECT_EQ(scene.parts[3].scale, Eigen::Vector3d::Constant(0.001));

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

// KDL's frame of `link` in the root's frame at the joint values `q` (by joint name), times the
// origin (xyz, rpy) given in the link's frame.
KDL::Frame kdlFrameByName(const KDL::Tree& tree, const std::string& root, const std::string& link,
                          const std::map<std::string, double>& q, const Vec3& xyz = {},
                          const Vec3& rpy = {}) {
  KDL::Chain chain;
  EXPECT_TRUE(tree.getChain(root, link, chain));
  KDL::JntArray jq(chain.getNrOfJoints());
  unsigned k = 0;
  for (const KDL::Segment& segment : chain.segments)
    if (segment.getJoint().getType() != KDL::Joint::Fixed)
      jq(k++) = q.at(segment.getJoint().getName());
  KDL::Frame f;
  KDL::ChainFkSolverPos_recursive(chain).JntToCart(jq, f);
  return f * KDL::Frame(KDL::Rotation::RPY(rpy.x, rpy.y, rpy.z), KDL::Vector(xyz.x, xyz.y, xyz.z));
}

// Random values of a script's joints (revolute in -3..3 rad, prismatic in -0.3..0.3 m), in
// joint order and by name.
std::pair<std::vector<double>, std::map<std::string, double>> randomJointValues(
    const scene::Scene& scene, std::mt19937& random) {
  std::uniform_real_distribution<double> angle(-3.0, 3.0), slide(-0.3, 0.3);
  std::vector<double> q;
  std::map<std::string, double> byName;
  for (const scene::Joint& j : scene.joints) {
    q.push_back(j.type == scene::JointType::kPrismatic ? slide(random) : angle(random));
    byName[j.name] = q.back();
  }
  return {q, byName};
}

// The largest difference of a point's coordinates from a KDL frame's origin [m].
double originGap(const Eigen::Vector3d& ours, const KDL::Frame& theirs) {
  return std::max({std::abs(ours.x() - theirs.p.x()), std::abs(ours.y() - theirs.p.y()),
                   std::abs(ours.z() - theirs.p.z())});
}

// A branched robot gives a tree script: every moving joint after the one its link hangs on,
// every link's parts, the tip at the tip link and a named tip at every other leaf a joint
// moves. At random joint values every part and every tip sits where KDL's forward kinematics
// of the URDF's numbers puts it: the two arms on one torso (a box, a cylinder and a sphere on
// each branch) and the hub with four joints on a fixed pedestal.
TEST(UrdfVisualScript, ABranchedRobotGivesATreeScript) {
  struct Case {
    RobotSpec spec;
    std::string tip;                   // --tip ("" none)
    std::vector<std::string> parents;  // each script joint's parent joint ("" the base)
    std::vector<std::string> tips;     // the tip first
  };
  RobotSpec arms = twoArms();
  const std::vector<VisualFrame> frames = {
      {"torso", {0.0, 0.0, 0.25}, {0.0, 0.0, 0.3}},
      {"left_upper", {0.0, 0.15, 0.0}, {1.5707963267948966, 0, 0}},
      {"left_lower", {0.0, 0.12, 0.01}, {0.2, 0.0, 0.0}},
      {"right_upper", {0.0, -0.15, 0.0}, {-1.5707963267948966, 0, 0}},
      {"right_lower", {0.01, -0.1, 0.0}, {0.0, 0.4, 0.1}}};
  const std::vector<std::string> shapes = {
      "<box size=\"0.2 0.3 0.5\"/>", "<cylinder radius=\"0.03\" length=\"0.3\"/>",
      "<sphere radius=\"0.04\"/>", "<cylinder radius=\"0.03\" length=\"0.3\"/>",
      "<box size=\"0.04 0.2 0.04\"/>"};
  for (size_t k = 0; k < frames.size(); ++k)
    arms.visuals[frames[k].link] =
        "<visual>" + originText(frames[k]) + "<geometry>" + shapes[k] + "</geometry></visual>";
  const std::vector<Case> cases = {
      {arms,
       "left_hand",
       {"", "waist", "left_shoulder", "waist", "right_shoulder"},
       {"left_hand", "right_hand"}},
      {star(), "", {"", "yaw", "yaw", "yaw"}, {"arm1", "arm2", "arm3", "tool"}}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.spec.name);
    test::TempDir dir;
    const std::string urdfFile = dir.file(c.spec.name + ".urdf");
    std::ofstream(urdfFile) << urdfText(c.spec);
    urdf::ImportSettings settings;
    settings.tipLink = c.tip;
    urdf::writeImport(urdf::importUrdf(urdfFile, {}, settings), dir.file("out"));
    const scene::Scene scene = scene::parseScript(dir.file("out/" + c.spec.name + ".visual"));

    // The tree: each joint's parent, by name.
    ASSERT_EQ(static_cast<size_t>(scene.jointCount()), c.parents.size());
    for (size_t i = 0; i < c.parents.size(); ++i) {
      const int parent = scene.joints[i].parent;
      EXPECT_EQ(parent == 0 ? std::string() : scene.joints[static_cast<size_t>(parent - 1)].name,
                c.parents[i])
          << scene.joints[i].name;
    }
    ASSERT_EQ(scene.moreTips.size() + 1, c.tips.size());
    EXPECT_EQ(scene.tipName, c.tips[0]);
    ASSERT_EQ(scene.parts.size(), c.spec.visuals.size());

    const KDL::Tree tree = kdlTree(c.spec);
    std::mt19937 random(35);
    double worst = 0.0;
    for (int trial = 0; trial < 30; ++trial) {
      const auto values = randomJointValues(scene, random);
      const std::vector<double>& q = values.first;
      const std::map<std::string, double>& byName = values.second;
      const scene::Pose pose = scene::poseAt(scene, q);
      auto tipGap = [&](const Eigen::Vector3d& ours, const std::string& link) {
        return originGap(ours, kdlFrameByName(tree, "base", link, byName));
      };
      worst = std::max(worst, tipGap(pose.tipInBase, c.tips[0]));
      for (size_t k = 0; k < scene.moreTips.size(); ++k) {
        EXPECT_EQ(scene.moreTips[k].name, c.tips[k + 1]);
        worst = std::max(worst, tipGap(pose.moreTipsInBase[k], c.tips[k + 1]));
      }
      // The parts, in the order of the URDF's links.
      size_t part = 0;
      for (const LinkSpec& link : c.spec.links)
        for (const VisualFrame& v : frames)
          if (v.link == link.name && c.spec.visuals.count(v.link) != 0)
            worst = std::max(worst,
                             distance(pose.partInBase[part++],
                                      kdlFrameByName(tree, "base", v.link, byName, v.xyz, v.rpy)));
      EXPECT_EQ(part, scene.parts.size());
    }
    report(c.spec.name + ": tree script's parts and tips vs KDL (max entry)", worst);
    EXPECT_LT(worst, 1e-12);
  }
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

// The scene of an imported branched robot's model (the two arms: the torso's frame split by a
// branch) is a tree: ergon visual-script's walk of the written .bgm gives both arms' joints on
// the waist, the left hand as the tip and the right hand as a named tip, against KDL at random
// joint values.
TEST(UrdfVisualScript, AnImportedBranchedModelsOwnSceneIsATree) {
  test::TempDir dir;
  const RobotSpec spec = twoArms();
  const std::string urdfFile = dir.file("twoarms.urdf");
  std::ofstream(urdfFile) << urdfText(spec);
  urdf::writeImport(urdf::importUrdf(urdfFile, {}, {}), dir.file("out"));
  ::setenv("ERGON_LIBRARY_PATH", (std::string(ERGON_MODELS_DIR) + "/library").c_str(), 1);
  const std::string modelFile = dir.file("out/twoarms.bgm");
  urdf::ModelSceneOptions options;
  options.tip = "left_wrist.b";
  const urdf::VisualScript script =
      urdf::modelVisualScript(model::loadComponentFile(modelFile), modelFile, options);
  const scene::Scene scene = scene::parseScriptText(script.text, "twoarms.visual", dir.path());
  ASSERT_EQ(scene.jointCount(), 5) << script.text;
  std::map<std::string, int> number;
  for (const scene::Joint& j : scene.joints)
    number[j.name] = j.index;
  EXPECT_EQ(scene.joints[static_cast<size_t>(number.at("left_shoulder") - 1)].parent,
            number.at("waist"));
  EXPECT_EQ(scene.joints[static_cast<size_t>(number.at("right_shoulder") - 1)].parent,
            number.at("waist"));
  EXPECT_EQ(scene.joints[static_cast<size_t>(number.at("right_elbow") - 1)].parent,
            number.at("right_shoulder"));
  const scene::Tip* right = nullptr;
  for (const scene::Tip& t : scene.moreTips)
    if (t.name == "right_wrist_b") right = &t;
  ASSERT_NE(right, nullptr) << script.text;
  const size_t rightIndex = static_cast<size_t>(right - scene.moreTips.data());

  const KDL::Tree tree = kdlTree(spec);
  std::mt19937 random(36);
  double worst = 0.0;
  for (int trial = 0; trial < 30; ++trial) {
    const auto values = randomJointValues(scene, random);
    const std::vector<double>& q = values.first;
    const std::map<std::string, double>& byName = values.second;
    const scene::Pose pose = scene::poseAt(scene, q);
    worst = std::max(worst,
                     originGap(pose.tipInBase, kdlFrameByName(tree, "base", "left_hand", byName)));
    worst = std::max(worst, originGap(pose.moreTipsInBase[rightIndex],
                                      kdlFrameByName(tree, "base", "right_hand", byName)));
  }
  report("the imported two arms' own scene: both hands vs KDL (max entry)", worst);
  EXPECT_LT(worst, 1e-12);
}

TEST(UrdfVisualScript, TheImportedModelAsksForEveryTip) {
  // The two arms with --tip left_hand: the model's ipc block must ask ergon-visual for the tip
  // (px, py, pz) and for every further tip the written script names (NAME_x, NAME_y, NAME_z),
  // as read back from the script by libs/scene.
  test::TempDir dir;
  const std::string urdfFile = dir.file("twoarms.urdf");
  std::ofstream(urdfFile) << urdfText(twoArms());
  urdf::ImportSettings settings;
  settings.tipLink = "left_hand";
  urdf::writeImport(urdf::importUrdf(urdfFile, {}, settings), dir.file("out"));
  const scene::Scene scene = scene::parseScript(dir.file("out/twoarms.visual"));
  ASSERT_FALSE(scene.moreTips.empty());
  std::vector<std::string> expected = {"px", "py", "pz"};
  for (const scene::Tip& t : scene.moreTips)
    for (const char* axis : {"_x", "_y", "_z"})
      expected.push_back(t.name + axis);
  const model::Component model = model::loadComponentFile(dir.file("out/twoarms.bgm"));
  std::vector<std::string> returns;
  int blocks = 0;
  for (const model::Element& e : model.elements) {
    if (e.kind != model::ElementKind::Ipc) continue;
    ++blocks;
    for (const auto& name : e.properties.at("returns"))
      returns.push_back(name.get<std::string>());
  }
  EXPECT_EQ(blocks, 1);
  EXPECT_EQ(returns, expected);
  EXPECT_NE(std::find(returns.begin(), returns.end(), "right_hand_x"), returns.end());
  // Each return is an output, named as the RRP robot names its visual tip (px -> pxv), so
  // that a run with --visual writes the visual tips.
  for (const std::string& name : expected) {
    const auto output = std::find_if(model.outputs.begin(), model.outputs.end(),
                                     [&](const model::Output& o) { return o.name == name + "v"; });
    ASSERT_NE(output, model.outputs.end()) << name;
    EXPECT_EQ(output->expr, "visual." + name);
    EXPECT_EQ(output->unit, "m");
  }
}

// A mesh with a non-uniform scale (scale="1 2 3") is written with its three factors, and the
// scene stretches its vertices along the mesh's own axes before the visual origin places it:
// the bounds of the placed vertices at home against those computed by hand.
TEST(UrdfVisualScript, AMeshScaledPerAxisKeepsItsThreeFactors) {
  test::TempDir dir;
  // A box 0.5 x 0.125 x 0.25 (exact in the STL's floats) centred at its origin.
  geometry::writeBinaryStl(geometry::makeBox(0.5, 0.125, 0.25), dir.file("bar.stl"), "bar");
  const std::string urdfFile = dir.file("stretch.urdf");
  std::ofstream(urdfFile)
      << "<robot name=\"stretch\">\n"
         "  <link name=\"base\"><visual><origin xyz=\"0.1 0.2 0.3\" rpy=\"0 0 "
         "1.5707963267948966\"/>"
         "<geometry><mesh filename=\"bar.stl\" scale=\"1 2 3\"/></geometry></visual></link>\n"
         "  <link name=\"arm\"><inertial><mass value=\"1\"/>"
         "<inertia ixx=\"0.1\" iyy=\"0.1\" izz=\"0.1\" ixy=\"0\" ixz=\"0\" "
         "iyz=\"0\"/></inertial></link>\n"
         "  <joint name=\"j1\" type=\"revolute\"><parent link=\"base\"/><child link=\"arm\"/>"
         "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" "
         "velocity=\"1\"/></joint>\n"
         "</robot>\n";
  const urdf::ImportOutput output = urdf::importUrdf(urdfFile, {}, {});
  for (const std::string& w : output.warnings)
    EXPECT_EQ(w.find("scale"), std::string::npos) << w;
  urdf::writeImport(output, dir.file("out"));
  std::ifstream in(dir.file("out/stretch.visual"));
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find(" scale 1 2 3 "), std::string::npos) << text;
  const scene::Scene scene = scene::parseScript(dir.file("out/stretch.visual"));
  ASSERT_EQ(scene.parts.size(), 1u);
  EXPECT_EQ(scene.parts[0].scale, Eigen::Vector3d(1, 2, 3));

  // Scaled: half sides 0.25, 0.125, 0.375 along the mesh's x, y, z; the yaw of 90° turns its x
  // onto the base's y and its y onto -x; the origin moves the centre to (0.1, 0.2, 0.3).
  const geometry::TriangleMesh mesh = scene::partMesh(scene.parts[0]);
  const scene::Pose home = scene::poseAt(scene, {0.0});
  Eigen::Vector3d low = Eigen::Vector3d::Constant(1e9), high = -low;
  for (const Eigen::Vector3d& v : mesh.vertices) {
    const Eigen::Vector3d placed = home.partInBase[0] * v;
    low = low.cwiseMin(placed);
    high = high.cwiseMax(placed);
  }
  const Eigen::Vector3d centre(0.1, 0.2, 0.3), half(0.125, 0.25, 0.375);
  EXPECT_LT((low - (centre - half)).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((high - (centre + half)).cwiseAbs().maxCoeff(), 1e-15);
}

}  // namespace
}  // namespace ergon::urdf_test
