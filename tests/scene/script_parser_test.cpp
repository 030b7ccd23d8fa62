// Visual scripts: every statement and clause read into the Scene, every error naming the line
// and the problem, and the mesh path policy (relative, .stl, inside the mesh root).

#include "ergon/scene/script_parser.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "scene_test_util.h"

namespace ergon::scene {
namespace {

namespace fs = std::filesystem;
using test::contains;
using test::inputErrorOf;
using test::ScratchDir;

constexpr double kPi = 3.14159265358979323846;

// A script directory holding a mesh m.stl, for scripts that name a file.
class ScriptParser : public ::testing::Test {
 protected:
  ScriptParser() : dir_("parser") { test::writeBoxStl(dir_.path() / "m.stl"); }

  // Parses `text` as the script t.visual in the scratch directory.
  Scene parse(const std::string& text, const ScriptOptions& options = {}) {
    return parseScriptText(text, "t.visual", dir_.path(), options);
  }

  ScratchDir dir_;
};

// Every statement and clause lands in the Scene, in SI units, directions made unit length.
TEST_F(ScriptParser, ReadsEverything) {
  const Scene s = parse(
      "# a comment line\r\n"
      "\n"
      "robot arm position 1 2 3 rotation 90 0 0 2   # trailing comment\r\n"
      "joint 1 revolute name q1 axis 0 0 5 point 0.1 0 0 limits -90 45\n"
      "joint 2 prismatic axis 3 4 0 point 0 0 1\n"
      "part p1 file m.stl link 2 position 0.5 0 0 axes 0 1 0 -1 0 0 colour 0.1 0.2 0.3 "
      "opacity 0.5 scale 0.001\n"
      "part p2 box 0.1 0.2 0.3 link 0 color 1 0 0\n"
      "part p3 cylinder 0.02 0.1 segments 32 link 1\n"
      "part p4 sphere 0.01 link 1 rotation 45 1 0 0\n"
      "tip 0 0.2 0.1\n"
      "camera position 0 0 2 focal 0 0.1 0 up 0 1 0 angle 40\n"
      "light type scene position 1 1 1 focal 0 0 0 colour 1 0.9 0.8 intensity 0.7\n"
      "light type head intensity 0.2\n"
      "background 0.1 0.1 0.2");
  EXPECT_EQ(s.source, "t.visual");
  EXPECT_EQ(s.robotName, "arm");

  // The base frame: rotated 90 degrees about z (axis normalised), then moved.
  EXPECT_TRUE(s.baseInScene.translation().isApprox(Eigen::Vector3d(1, 2, 3)));
  EXPECT_TRUE((s.baseInScene.linear() * Eigen::Vector3d::UnitX())
                  .isApprox(Eigen::Vector3d::UnitY(), 1e-15));

  // Joints: unit axes, limits in rad and m, default names and no limits.
  ASSERT_EQ(s.jointCount(), 2);
  EXPECT_EQ(s.joints[0].index, 1);
  EXPECT_EQ(s.joints[0].name, "q1");
  EXPECT_EQ(s.joints[0].type, JointType::kRevolute);
  EXPECT_EQ(s.joints[0].axis, Eigen::Vector3d::UnitZ());
  EXPECT_EQ(s.joints[0].point, Eigen::Vector3d(0.1, 0, 0));
  EXPECT_NEAR(s.joints[0].lower, -kPi / 2, 1e-15);
  EXPECT_NEAR(s.joints[0].upper, kPi / 4, 1e-15);
  EXPECT_EQ(s.joints[0].line, 4);
  EXPECT_EQ(s.joints[1].name, "joint2");
  EXPECT_EQ(s.joints[1].type, JointType::kPrismatic);
  EXPECT_TRUE(s.joints[1].axis.isApprox(Eigen::Vector3d(0.6, 0.8, 0), 1e-15));
  EXPECT_TRUE(std::isinf(s.joints[1].lower) && s.joints[1].lower < 0);
  EXPECT_TRUE(std::isinf(s.joints[1].upper) && s.joints[1].upper > 0);

  // Parts: shapes, links, placements, colours, scale.
  ASSERT_EQ(s.parts.size(), 4u);
  const Part& p1 = s.parts[0];
  EXPECT_EQ(p1.shape, PartShape::kFile);
  EXPECT_EQ(p1.file, "m.stl");
  EXPECT_EQ(p1.resolvedPath, dir_.path() / "m.stl");
  EXPECT_EQ(p1.link, 2);
  EXPECT_EQ(p1.placement.translation(), Eigen::Vector3d(0.5, 0, 0));
  EXPECT_TRUE(
      (p1.placement.linear() * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(
      (p1.placement.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_EQ(p1.colour, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_EQ(p1.opacity, 0.5);
  EXPECT_EQ(p1.scale, Eigen::Vector3d::Constant(0.001));
  EXPECT_EQ(p1.line, 6);
  EXPECT_EQ(p1.where, "t.visual:6");
  EXPECT_EQ(s.parts[1].shape, PartShape::kBox);
  EXPECT_EQ(s.parts[1].sides, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_EQ(s.parts[1].colour, Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(s.parts[1].opacity, 1.0);
  EXPECT_EQ(s.parts[1].placement.matrix(), Eigen::Isometry3d::Identity().matrix());
  EXPECT_EQ(s.parts[2].shape, PartShape::kCylinder);
  EXPECT_EQ(s.parts[2].radius, 0.02);
  EXPECT_EQ(s.parts[2].height, 0.1);
  EXPECT_EQ(s.parts[2].segments, 32);
  EXPECT_EQ(s.parts[3].shape, PartShape::kSphere);
  EXPECT_TRUE((s.parts[3].placement.linear() * Eigen::Vector3d::UnitY())
                  .isApprox(Eigen::Vector3d(0, std::sqrt(0.5), std::sqrt(0.5))));

  // Tip on the last link by default; camera, lights, background.
  EXPECT_EQ(s.tip, Eigen::Vector3d(0, 0.2, 0.1));
  EXPECT_EQ(s.tipLink, 2);
  ASSERT_TRUE(s.camera.has_value());
  EXPECT_EQ(s.camera->position, Eigen::Vector3d(0, 0, 2));
  EXPECT_EQ(s.camera->focalPoint, Eigen::Vector3d(0, 0.1, 0));
  EXPECT_EQ(s.camera->viewUp, Eigen::Vector3d::UnitY());
  EXPECT_EQ(s.camera->viewAngle, 40.0);
  ASSERT_EQ(s.lights.size(), 2u);
  EXPECT_EQ(s.lights[0].type, LightType::kScene);
  EXPECT_EQ(s.lights[0].colour, Eigen::Vector3d(1, 0.9, 0.8));
  EXPECT_EQ(s.lights[0].intensity, 0.7);
  EXPECT_EQ(s.lights[1].type, LightType::kHead);
  ASSERT_TRUE(s.background.has_value());
  EXPECT_EQ(*s.background, Eigen::Vector3d(0.1, 0.1, 0.2));
}

// The smallest script: a robot and its tip; no camera, lights or background; tip on link 0.
TEST_F(ScriptParser, MinimalScript) {
  const Scene s = parse("robot r\ntip 1 2 3");
  EXPECT_EQ(s.jointCount(), 0);
  EXPECT_TRUE(s.parts.empty());
  EXPECT_EQ(s.tipLink, 0);
  EXPECT_FALSE(s.camera.has_value());
  EXPECT_TRUE(s.lights.empty());
  EXPECT_FALSE(s.background.has_value());
  EXPECT_EQ(s.baseInScene.matrix(), Eigen::Isometry3d::Identity().matrix());
}

// Tip on a given link; numbers with '+' and exponents.
TEST_F(ScriptParser, TipLinkAndNumberForms) {
  const Scene s = parse(
      "robot r\njoint 1 prismatic axis 1 0 0 point 0 0 0\n"
      "joint 2 prismatic axis 0 1 0 point 0 0 0\ntip +1e-1 -2.5E-2 .5 link 1");
  EXPECT_EQ(s.tipLink, 1);
  EXPECT_EQ(s.tip, Eigen::Vector3d(0.1, -0.025, 0.5));
}

// A tree: each joint names the link it hangs on (default the one before: a chain), and
// further tips are named; the first tip is the tip.
TEST_F(ScriptParser, TreeJointsAndNamedTips) {
  const Scene s = parse(
      "robot r\n"
      "joint 1 revolute axis 0 0 1 point 0 0 0\n"
      "joint 2 revolute parent 1 axis 1 0 0 point 0 0 1\n"
      "joint 3 prismatic axis 0 1 0 point 0 0 1\n"
      "joint 4 revolute parent 1 name right axis 1 0 0 point 0 0 1\n"
      "joint 5 revolute parent 0 axis 0 0 1 point 2 0 0\n"
      "tip 0 1 1 link 3 name left_hand\n"
      "tip 0 -1 1 link 4 name right_hand\n"
      "tip 2 0 1 name post");
  ASSERT_EQ(s.jointCount(), 5);
  const std::vector<int> parents = {0, 1, 2, 1, 0};
  for (int i = 0; i < 5; ++i)
    EXPECT_EQ(s.joints[static_cast<std::size_t>(i)].parent, parents[static_cast<std::size_t>(i)])
        << i;
  EXPECT_EQ(s.tip, Eigen::Vector3d(0, 1, 1));
  EXPECT_EQ(s.tipLink, 3);
  EXPECT_EQ(s.tipName, "left_hand");
  ASSERT_EQ(s.moreTips.size(), 2u);
  EXPECT_EQ(s.moreTips[0].name, "right_hand");
  EXPECT_EQ(s.moreTips[0].link, 4);
  EXPECT_EQ(s.moreTips[0].point, Eigen::Vector3d(0, -1, 1));
  EXPECT_EQ(s.moreTips[0].line, 8);
  EXPECT_EQ(s.moreTips[1].name, "post");
  EXPECT_EQ(s.moreTips[1].link, 5);  // default: the last link, as for the tip

  // A script without 'parent' is a chain, its tip unnamed.
  const Scene chain = parse(
      "robot r\njoint 1 revolute axis 0 0 1 point 0 0 0\n"
      "joint 2 revolute axis 1 0 0 point 0 0 1\ntip 0 0 1");
  EXPECT_EQ(chain.joints[0].parent, 0);
  EXPECT_EQ(chain.joints[1].parent, 1);
  EXPECT_TRUE(chain.tipName.empty());
  EXPECT_TRUE(chain.moreTips.empty());
}

// A quoted path holds blanks; a path into a subdirectory is fine.
TEST_F(ScriptParser, QuotedAndNestedPaths) {
  test::writeBoxStl(dir_.path() / "my parts" / "a b.stl");
  test::writeBoxStl(dir_.path() / "sub" / "c.STL");
  const Scene s = parse(
      "robot r\npart a file \"my parts/a b.stl\" link 0\n"
      "part c file sub/../sub/c.STL link 0\ntip 0 0 0");
  ASSERT_EQ(s.parts.size(), 2u);
  EXPECT_EQ(s.parts[0].resolvedPath, dir_.path() / "my parts" / "a b.stl");
  EXPECT_EQ(s.parts[1].resolvedPath, dir_.path() / "sub" / "c.STL");
}

// One bad script per error: the message names the script, the line and the problem.
struct BadScript {
  const char* text;
  int line;
  const char* problem;
};

TEST_F(ScriptParser, ErrorsNameLineAndProblem) {
  const std::vector<BadScript> cases = {
      // Statements and their order.
      {"robot r\nfrobnicate 1 2\ntip 0 0 0", 2, "unknown statement 'frobnicate'"},
      {"# c\njoint 1 revolute axis 0 0 1 point 0 0 0\nrobot r\ntip 0 0 0", 2,
       "the first statement must be 'robot'"},
      {"robot r\nrobot s\ntip 0 0 0", 2, "has a robot already (t.visual:1)"},
      {"\"robot\" r\ntip 0 0 0", 1, "starts with a keyword"},
      {"", 1, "no 'robot' statement"},
      {"# only a comment\n\n", 2, "no 'robot' statement"},
      {"robot r\njoint 1 revolute axis 0 0 1 point 0 0 0\n", 2, "no 'tip X Y Z' statement"},
      {"robot r\njoint 1 revolute axis 0 0 1 point 0 0 0", 2, "no 'tip X Y Z' statement"},
      // Robot.
      {"robot r/x\ntip 0 0 0", 1, "may hold only letters"},
      {"robot\ntip 0 0 0", 1, "missing the robot's name"},
      {"robot r size 3\ntip 0 0 0", 1, "unknown clause 'size'"},
      {"robot r rotation 90 0 0\ntip 0 0 0", 1, "missing number 3 of 3 after 'rotation axis'"},
      {"robot r rotation 90 0 0 0\ntip 0 0 0", 1, "'rotation axis' must not be zero"},
      {"robot r axes 1 0 0 1 1 0\ntip 0 0 0", 1, "not perpendicular"},
      {"robot r position 0 0 0 position 1 1 1\ntip 0 0 0", 1, "'position' given twice"},
      {"robot r rotation 90 0 0 1 axes 1 0 0 0 1 0\ntip 0 0 0", 1, "orientation"},
      {"robot r position 0 0 x\ntip 0 0 0", 1, "got 'x'"},
      {"robot r position 0 0 nan\ntip 0 0 0", 1, "finite number), got 'nan'"},
      {"robot r position 0 0 inf\ntip 0 0 0", 1, "got 'inf'"},
      {"robot r position 0 0 1e999\ntip 0 0 0", 1, "got '1e999'"},
      {"robot r position 0 0 0.1.2\ntip 0 0 0", 1, "got '0.1.2'"},
      // Joints.
      {"robot r\njoint 2 revolute axis 0 0 1 point 0 0 0\ntip 0 0 0", 2, "expected joint 1"},
      {"robot r\njoint one revolute axis 0 0 1 point 0 0 0\ntip 0 0 0", 2, "an integer"},
      {"robot r\njoint 1 spherical axis 0 0 1 point 0 0 0\ntip 0 0 0", 2,
       "unknown joint type 'spherical'"},
      {"robot r\njoint 1 revolute point 0 0 0\ntip 0 0 0", 2, "missing 'axis X Y Z'"},
      {"robot r\njoint 1 revolute axis 0 0 1\ntip 0 0 0", 2, "missing 'point X Y Z'"},
      {"robot r\njoint 1 revolute axis 0 0 0 point 0 0 0\ntip 0 0 0", 2, "must not be zero"},
      {"robot r\njoint 1 revolute axis 0 0 1 point 0 0 0 limits 10 -10\ntip 0 0 0", 2,
       "lower limit 10 exceeds the upper limit -10"},
      {"robot r\njoint 1 revolute axis 0 0 1 point 0 0 0 limits 10\ntip 0 0 0", 2,
       "missing the upper limit [deg]"},
      {"robot r\njoint 1 revolute axis 0 0 1 axis 0 0 1 point 0 0 0\ntip 0 0 0", 2,
       "joint 1: 'axis' given twice"},
      {"robot r\njoint 1 revolute axis 0 0 1 point 0 0 0 speed 3\ntip 0 0 0", 2,
       "unknown clause 'speed'"},
      {"robot r\njoint 1 revolute name a+b axis 0 0 1 point 0 0 0\ntip 0 0 0", 2,
       "may hold only letters"},
      // Parts.
      {"robot r\npart a box 1 1 1 link 0\npart a box 1 1 1 link 0\ntip 0 0 0", 3,
       "part a: a part of this name exists already"},
      {"robot r\npart a link 0\ntip 0 0 0", 2, "missing the shape"},
      {"robot r\npart a box 1 1 1 sphere 1 link 0\ntip 0 0 0", 2, "shape"},
      {"robot r\npart a box 1 1 1\ntip 0 0 0", 2, "missing 'link N'"},
      {"robot r\npart a box 1 1 1 link -1\ntip 0 0 0", 2, "link number must be 0"},
      {"robot r\n\npart a box 1 1 1 link 1\ntip 0 0 0", 3, "link 1 does not exist"},
      {"robot r\npart a box 1 1 1 link 0 colour 1 2 0\ntip 0 0 0", 2, "must lie in [0, 1]"},
      {"robot r\npart a box 1 1 1 link 0 colour 1 1 1 color 1 1 1\ntip 0 0 0", 2,
       "colour given twice"},
      {"robot r\npart a box 1 1 1 link 0 opacity 1.5\ntip 0 0 0", 2, "opacity must lie"},
      {"robot r\npart a box 1 1 1 link 0 scale 0\ntip 0 0 0", 2, "scale must be positive"},
      {"robot r\npart a box 1 0 1 link 0\ntip 0 0 0", 2, "sides must be positive"},
      {"robot r\npart a cylinder 0 1 link 0\ntip 0 0 0", 2, "radius and height must be positive"},
      {"robot r\npart a sphere -1 link 0\ntip 0 0 0", 2, "radius must be positive"},
      {"robot r\npart a sphere 1 segments 2 link 0\ntip 0 0 0", 2, "segments must lie in 3..1024"},
      {"robot r\npart a box 1 1 1 segments 8 link 0\ntip 0 0 0", 2,
       "'segments' applies to cylinders and spheres only"},
      {"robot r\npart a box 1 1 1 link 0 material steel\ntip 0 0 0", 2,
       "unknown clause 'material'"},
      {"robot r\npart a file link 0\ntip 0 0 0", 2, "only .stl mesh files"},
      {"robot r\npart a file\ntip 0 0 0", 2, "missing the STL file's path"},
      {"robot r\npart a file \"\" link 0\ntip 0 0 0", 2, "the file's path is empty"},
      {"robot r\njoint 1 revolute parent 1 axis 0 0 1 point 0 0 0\ntip 0 0 0", 2,
       "joint 1: the parent must be 0 (the base) or a joint numbered before this one (1..0), "
       "not 1"},
      {"robot r\njoint 1 revolute axis 0 0 1 point 0 0 0\n"
       "joint 2 revolute parent 3 axis 0 0 1 point 0 0 0\ntip 0 0 0",
       3, "joint 2: the parent must be 0 (the base) or a joint numbered before this one (1..1)"},
      {"robot r\njoint 1 revolute parent -1 axis 0 0 1 point 0 0 0\ntip 0 0 0", 2,
       "the parent must be 0"},
      {"robot r\njoint 1 revolute parent 0 parent 0 axis 0 0 1 point 0 0 0\ntip 0 0 0", 2,
       "'parent' given twice"},
      {"robot r\njoint 1 revolute parent base axis 0 0 1 point 0 0 0\ntip 0 0 0", 2,
       "(an integer), got 'base'"},
      // Tip.
      {"robot r\ntip 0 0\n", 2, "missing number 3 of 3 after 'tip'"},
      {"robot r\ntip 0 0 0\ntip 0 0 0", 3, "tip is given twice (first on line 2)"},
      {"robot r\ntip 0 0 0\ntip 0 0 0", 3, "a further tip needs 'name NAME'"},
      {"robot r\ntip 0 0 0 name a\ntip 1 0 0 name a", 3, "tip a: a tip of this name exists"},
      {"robot r\ntip 0 0 0\ntip 0 0 0 name b\ntip 1 0 0 name b", 4,
       "tip b: a tip of this name exists already (line 3)"},
      {"robot r\ntip 0 0 0 name 2nd", 2, "the tip's name '2nd' must be an identifier"},
      {"robot r\ntip 0 0 0 name a.b", 2, "returned as a.b_x"},
      {"robot r\ntip 0 0 0\n\ntip 0 0 0 name b link 1", 4,
       "tip b: link 1 does not exist (the robot has 0 joints)"},
      {"robot r\ntip 0 0 0 link 2", 1 + 1, "tip: link 2 does not exist (the robot has 0 joints)"},
      {"robot r\ntip 0 0 0 on 2", 2, "unknown clause 'on'"},
      // Camera.
      {"robot r\ntip 0 0 0\ncamera position 0 0 1 focal 0 0 0\ncamera position 0 0 1 focal 0 0 0",
       4, "camera is given twice"},
      {"robot r\ntip 0 0 0\ncamera position 0 0 1", 3, "missing 'focal X Y Z'"},
      {"robot r\ntip 0 0 0\ncamera focal 0 0 1", 3, "missing 'position X Y Z'"},
      {"robot r\ntip 0 0 0\ncamera position 0 0 1 focal 0 0 1", 3, "coincide"},
      {"robot r\ntip 0 0 0\ncamera position 0 0 1 focal 0 0 0 up 0 0 -3", 3, "parallel"},
      {"robot r\ntip 0 0 0\ncamera position 0 0 1 focal 0 0 0 angle 180", 3,
       "view angle must lie between 0 and 180"},
      {"robot r\ntip 0 0 0\ncamera position 0 0 1 focal 0 0 0 zoom 2", 3, "unknown clause 'zoom'"},
      // Lights and background.
      {"robot r\ntip 0 0 0\nlight type spot", 3, "unknown light type 'spot'"},
      {"robot r\ntip 0 0 0\nlight position 1 1 1 focal 1 1 1", 3, "coincide"},
      {"robot r\ntip 0 0 0\nlight intensity -1", 3, "intensity must not be negative"},
      {"robot r\ntip 0 0 0\nlight position 1 1 1 position 1 1 1", 3, "'position' given twice"},
      {"robot r\ntip 0 0 0\nbackground 0 0 2", 3, "must lie in [0, 1]"},
      {"robot r\ntip 0 0 0\nbackground 0 0 0 0", 3, "unexpected '0' after the colour"},
      {"robot r\ntip 0 0 0\nbackground 0 0 0\nbackground 0 0 0", 4, "background is given twice"},
      // Lexical errors.
      {"robot r\npart a file \"m.stl link 0\ntip 0 0 0", 2, "unterminated \"quoted\" word"},
      {"robot r\npart a file \"m.stl\"x link 0\ntip 0 0 0", 2, "a blank must follow"},
      {"robot r\npart a file m\"x.stl\" link 0\ntip 0 0 0", 2, "a quote must start a word"},
      {"robot r\ntip 0 0 0\x01\n", 2, "control character (byte 1)"},
      {"robot r\ntip 0 0 \"0\"", 2, "got '0'"},
  };
  for (const BadScript& c : cases) {
    SCOPED_TRACE(c.text);
    const std::string message = inputErrorOf([&] { parse(c.text); });
    EXPECT_TRUE(contains(message, "t.visual:" + std::to_string(c.line) + ": "));
    EXPECT_TRUE(contains(message, c.problem));
  }
}

// A NUL byte in the text is a control character, reported on its line.
TEST_F(ScriptParser, NulByte) {
  const std::string text = std::string("robot r\n\ntip 0 0 0") + '\0';
  EXPECT_TRUE(contains(inputErrorOf([&] { parse(text); }), "t.visual:3: control character"));
}

// A script larger than kMaxScriptBytes is refused before it is parsed.
TEST_F(ScriptParser, TooLarge) {
  const std::string text = "robot r\ntip 0 0 0\n" + std::string(kMaxScriptBytes, '#');
  EXPECT_TRUE(contains(inputErrorOf([&] { parse(text); }), "t.visual: the script is larger"));
}

// parseScript reads a file, resolves meshes beside it and names the path in errors.
TEST(ParseScriptFile, ReadsFileAndNamesIt) {
  ScratchDir dir("file");
  test::writeBoxStl(dir.path() / "m.stl");
  test::writeText(dir.path() / "a.visual", "robot r\npart m file m.stl link 0\ntip 0 0 0\n");
  const Scene s = parseScript((dir.path() / "a.visual").string());
  EXPECT_EQ(s.source, (dir.path() / "a.visual").string());
  ASSERT_EQ(s.parts.size(), 1u);
  EXPECT_EQ(s.parts[0].resolvedPath, dir.path() / "m.stl");

  test::writeText(dir.path() / "b.visual", "robot r\npart m file n.stl link 0\ntip 0 0 0\n");
  EXPECT_TRUE(contains(inputErrorOf([&] { parseScript((dir.path() / "b.visual").string()); }),
                       (dir.path() / "b.visual").string() + ":2: part m: cannot find"));
  EXPECT_TRUE(contains(inputErrorOf([&] { parseScript((dir.path() / "none.visual").string()); }),
                       "none.visual"));
}

// Mesh paths: relative only, .stl only, never out of the mesh root (by '..' or by a symbolic
// link), an existing regular file.
TEST(MeshPathPolicy, RefusesWhatLeavesTheRoot) {
  ScratchDir dir("policy");
  const fs::path scripts = dir.path() / "models" / "robot";
  test::writeBoxStl(dir.path() / "stl" / "outside.stl");
  test::writeBoxStl(scripts / "inside.stl");
  test::writeText(scripts / "notes.txt", "not a mesh");
  fs::create_directories(scripts / "dir.stl");
  fs::create_symlink(dir.path() / "stl" / "outside.stl", scripts / "link.stl");
  fs::create_symlink(scripts / "inside.stl", scripts / "good-link.stl");

  // Parses one part statement naming `file` (line 2) with the given root.
  auto parsePart = [&](const std::string& file, const ScriptOptions& options = {}) {
    return parseScriptText("robot r\npart p file " + file + " link 0\ntip 0 0 0", "t.visual",
                           scripts, options);
  };
  const std::vector<std::pair<std::string, std::string>> refused = {
      {(dir.path() / "stl" / "outside.stl").string(), "absolute mesh paths are refused"},
      {"../../stl/outside.stl", "lies outside the mesh root"},
      {"../robot/../../stl/outside.stl", "lies outside the mesh root"},
      {"link.stl", "leads outside the mesh root"},
      {"notes.txt", "only .stl mesh files"},
      {"../../../../../../../../etc/passwd", "only .stl mesh files"},
      {"missing.stl", "cannot find the mesh file 'missing.stl'"},
      {"dir.stl", "is not a regular file"},
  };
  for (const auto& refusal : refused) {
    const std::string& file = refusal.first;
    SCOPED_TRACE(file);
    const std::string message = inputErrorOf([&] { parsePart(file); });
    EXPECT_TRUE(contains(message, "t.visual:2: part p: "));
    EXPECT_TRUE(contains(message, refusal.second));
  }

  // Inside the script's directory, also through a link that stays inside.
  EXPECT_EQ(parsePart("inside.stl").parts[0].resolvedPath, scripts / "inside.stl");
  EXPECT_EQ(parsePart("./../robot/inside.stl").parts[0].resolvedPath, scripts / "inside.stl");
  EXPECT_EQ(parsePart("good-link.stl").parts[0].resolvedPath, scripts / "inside.stl");

  // A wider root admits '..' up to it, and only up to it.
  ScriptOptions wide;
  wide.meshRoot = dir.path();
  EXPECT_EQ(parsePart("../../stl/outside.stl", wide).parts[0].resolvedPath,
            dir.path() / "stl" / "outside.stl");
  EXPECT_EQ(parsePart("link.stl", wide).parts[0].resolvedPath, dir.path() / "stl" / "outside.stl");
  EXPECT_TRUE(contains(inputErrorOf([&] { parsePart("../../../x.stl", wide); }),
                       "lies outside the mesh root"));
  EXPECT_TRUE(contains(
      inputErrorOf([&] { parsePart((dir.path() / "stl" / "outside.stl").string(), wide); }),
      "absolute mesh paths are refused"));
}

// The line that draws a part at another scale (ergon-visual's key m prints it): the part's
// words as written, its comment dropped, its scale clause (one factor or three) replaced or
// added at the end. Each line read back in the script gives the part it came from, clause by
// clause, at the new scale.
TEST_F(ScriptParser, ThePartLineAtAnotherScale) {
  const std::string script =
      "robot r\n"
      "joint 1 revolute axis 0 0 1 point 0 0 0\n"
      "part a file m.stl link 1 colour 0.2 0.4 0.6   # in millimetres\n"
      "part b   file \"m.stl\" scale 2 link 1 opacity 0.5\n"
      "part c file m.stl scale 1 2 3 link 0 rotation 90 0 0 1\n"
      "part d box 1 2 3 link 0 position 0.1 0.2 0.3 scale 4\n"
      "tip 0 0 0\n";
  const Scene s = parse(script);
  ASSERT_EQ(s.parts.size(), 4u);
  EXPECT_EQ(s.parts[0].statement, "part a file m.stl link 1 colour 0.2 0.4 0.6   # in millimetres");

  // The lines, as a user writes them.
  EXPECT_EQ(partStatementWithScale(s.parts[0], Eigen::Vector3d::Constant(0.001)),
            "part a file m.stl link 1 colour 0.2 0.4 0.6 scale 0.001");
  EXPECT_EQ(partStatementWithScale(s.parts[1], Eigen::Vector3d::Constant(0.002)),
            "part b file \"m.stl\" link 1 opacity 0.5 scale 0.002");
  EXPECT_EQ(partStatementWithScale(s.parts[2], Eigen::Vector3d(0.001, 0.002, 0.003)),
            "part c file m.stl link 0 rotation 90 0 0 1 scale 0.001 0.002 0.003");
  EXPECT_EQ(partStatementWithScale(s.parts[3], Eigen::Vector3d::Constant(0.004)),
            "part d box 1 2 3 link 0 position 0.1 0.2 0.3 scale 0.004");

  // Read back: the same part but for its scale.
  const std::vector<Eigen::Vector3d> scales = {
      Eigen::Vector3d::Constant(0.001), Eigen::Vector3d::Constant(0.002),
      Eigen::Vector3d(0.001, 0.002, 0.003), Eigen::Vector3d::Constant(0.004)};
  std::string lines = "robot r\njoint 1 revolute axis 0 0 1 point 0 0 0\n";
  for (std::size_t i = 0; i < s.parts.size(); ++i)
    lines += partStatementWithScale(s.parts[i], scales[i]) + "\n";
  const Scene back = parse(lines + "tip 0 0 0\n");
  ASSERT_EQ(back.parts.size(), s.parts.size());
  for (std::size_t i = 0; i < s.parts.size(); ++i) {
    const Part& was = s.parts[i];
    const Part& is = back.parts[i];
    EXPECT_EQ(is.name, was.name);
    EXPECT_EQ(is.shape, was.shape);
    EXPECT_EQ(is.file, was.file);
    EXPECT_EQ(is.resolvedPath, was.resolvedPath);
    EXPECT_EQ(is.sides, was.sides);
    EXPECT_EQ(is.link, was.link);
    EXPECT_EQ(is.placement.matrix(), was.placement.matrix()) << was.name;
    EXPECT_EQ(is.colour, was.colour);
    EXPECT_EQ(is.opacity, was.opacity);
    EXPECT_EQ(is.scale, scales[i]) << was.name;
  }
}

}  // namespace
}  // namespace ergon::scene
