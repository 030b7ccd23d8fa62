// The options of ergon import-urdf and ergon visual-script, parsed by the command line shared
// with the other commands (apps/ergon/command_line.h): their help, the options each takes and
// refuses, malformed values, and that a refused command line writes nothing.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "ergon_process.h"

namespace {

using ergon::test::TempDir;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// A one-joint URDF robot.
constexpr const char* kUrdf = R"(<?xml version="1.0"?>
<robot name="one">
  <link name="base"/>
  <link name="arm"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="hinge" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>
)";

TEST(ErgonCliImport, HelpTexts) {
  const auto overview = ergon::test::runErgon({"--help"});
  EXPECT_TRUE(contains(overview.out, "import-urdf ROBOT.urdf -o DIR")) << overview.out;
  EXPECT_TRUE(contains(overview.out, "visual-script MODEL.bgm -o FILE.visual")) << overview.out;
  for (const std::vector<std::string>& args :
       std::vector<std::vector<std::string>>{{"import-urdf", "--help"}, {"help", "import-urdf"}}) {
    const auto r = ergon::test::runErgon(args);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "usage: ergon import-urdf ROBOT.urdf -o DIR [--tip LINK]"))
        << r.out;
    for (const char* option : {"--drive", "--motion", "--gravity", "--package"})
      EXPECT_TRUE(contains(r.out, option)) << option;
  }
  const auto vs = ergon::test::runErgon({"visual-script", "-h"});
  EXPECT_EQ(vs.status, 0) << vs.err;
  EXPECT_TRUE(contains(vs.out, "usage: ergon visual-script MODEL.bgm -o FILE.visual [--tip"))
      << vs.out;
}

// Every refused command line exits with status 2, says why in one line naming the option, and
// writes nothing.
TEST(ErgonCliImport, RefusedOptionsWriteNothing) {
  TempDir dir;
  const std::string urdf = dir.file("one.urdf");
  std::ofstream(urdf) << kUrdf;
  const std::string out = dir.file("out");
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{"import-urdf", urdf}, "import-urdf needs ROBOT.urdf and -o DIR"},
      {{"import-urdf", "-o", out}, "import-urdf needs ROBOT.urdf and -o DIR"},
      {{"import-urdf", urdf, "-o", out, "--drive", "torque"},
       "--drive \"torque\": give velocity or effort"},
      {{"import-urdf", urdf, "-o", out, "--motion", "hinge"},
       "--motion \"hinge\": write NAME=VALUE"},
      {{"import-urdf", urdf, "-o", out, "--motion", "hinge=t", "--motion", "hinge=2*t"},
       "--motion hinge: given twice"},
      {{"import-urdf", urdf, "-o", out, "--gravity", "0,-9.81"},
       "--gravity \"0,-9.81\": give X,Y,Z"},
      {{"import-urdf", urdf, "-o", out, "--gravity", "0,0,down"}, "--gravity"},
      {{"import-urdf", urdf, "-o", out, "--package", "=dir"},
       "--package \"=dir\": write NAME=VALUE"},
      {{"import-urdf", urdf, "-o", out, "--t-end", "3"}, "ergon import-urdf takes none of --t-end"},
      {{"import-urdf", urdf, "-o", out, "--set", "k=1"}, "takes none of"},
      {{"import-urdf", urdf, "-o", out, "--tip"}, "--tip needs a value"},
      {{"import-urdf", urdf, urdf, "-o", out}, "unexpected argument"},
      {{"import-urdf", urdf, "-o", out, "--visual"},
       "unknown option \"--visual\" for ergon import-urdf"},
      {{"visual-script", urdf, "-o", dir.file("s.visual"), "--drive", "effort"},
       "unknown option \"--drive\" for ergon visual-script"},
      {{"visual-script", urdf}, "visual-script needs MODEL.bgm and -o FILE.visual"},
      {{"visual-script", urdf, "-o", dir.file("s.visual"), "--all"}, "takes none of"},
  };
  for (const Case& c : cases) {
    const auto r = ergon::test::runErgon(c.args);
    EXPECT_EQ(r.status, 2) << c.message;
    EXPECT_EQ(r.err.rfind("ergon: ", 0), 0u) << r.err;
    EXPECT_TRUE(contains(r.err, c.message)) << "expected \"" << c.message << "\" in: " << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.message;
    EXPECT_FALSE(std::filesystem::exists(dir.file("s.visual"))) << c.message;
  }
}

// The options reach the importer: --tip, --motion, --gravity and --drive as the model and the
// script show them; --quiet leaves out the closing line.
TEST(ErgonCliImport, OptionsReachTheImporter) {
  TempDir dir;
  const std::string urdf = dir.file("one.urdf");
  std::ofstream(urdf) << kUrdf;
  const auto r =
      ergon::test::runErgon({"import-urdf", urdf, "-o", dir.file("out"), "--tip", "arm", "--motion",
                             "hinge=0.5*sin(t)", "--gravity", "0,0,-1.62", "--quiet"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(contains(r.err, "wrote")) << r.err;
  std::ifstream in(dir.file("out/one.bgm"));
  const std::string model((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_TRUE(contains(model, "-1.62")) << "gravity";
  EXPECT_TRUE(contains(model, "cos(t)")) << "the motion's rate drives the joint";
  EXPECT_TRUE(contains(model, "tip_x")) << "tip outputs";
  const auto effort =
      ergon::test::runErgon({"import-urdf", urdf, "-o", dir.file("effort"), "--drive", "effort"});
  ASSERT_EQ(effort.status, 0) << effort.err;
  EXPECT_TRUE(contains(effort.err, "ergon: wrote " + dir.file("effort") + "/one.bgm"))
      << effort.err;
}

}  // namespace
