// ergon import-urdf as a program: what it writes, that it writes nothing when it refuses, and
// its messages.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "ergon/model/bgm_file.h"
#include "ergon_process.h"
#include "error_checks.h"
#include "robot_spec.h"
#include "test_robots.h"

namespace ergon::urdf_test {
namespace {

std::string write(const test::TempDir& dir, const std::string& name, const std::string& text) {
  std::ofstream(dir.file(name)) << text;
  return dir.file(name);
}

TEST(ImportUrdfCommand, WritesTheModelAndTheScript) {
  test::TempDir dir;
  const std::string urdf = write(dir, "p.urdf", urdfText(pendulum()));
  const auto r = test::runErgon({"import-urdf", urdf, "-o", dir.file("out"), "--tip", "tool",
                                 "--motion", "shoulder=0.3*sin(t)", "--gravity", "0,0,-9.80665"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(std::filesystem::is_regular_file(dir.file("out/pendulum.bgm")));
  EXPECT_TRUE(std::filesystem::is_regular_file(dir.file("out/pendulum.visual")));
  // The written model is canonical (ergon format --check) and runs.
  EXPECT_EQ(test::runErgon({"format", dir.file("out/pendulum.bgm"), "--check"}).status, 0);
  ::setenv("ERGON_LIBRARY_PATH", (std::string(ERGON_MODELS_DIR) + "/library").c_str(), 1);
  const auto run = test::runErgon({"run", dir.file("out/pendulum.bgm"), "--t-end", "0.1"});
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_TRUE(
      test::contains(run.out, "t,shoulder,shoulder_effort,elbow,elbow_effort,tip_x,tip_y,tip_z\n"));
  // The visual tip the ipc block asks for is declared as outputs (pxv = visual.px, ...), which
  // a run without --visual leaves out with its note.
  const model::Component model = model::loadComponentFile(dir.file("out/pendulum.bgm"));
  std::vector<std::pair<std::string, std::string>> visualOutputs;
  for (const model::Output& o : model.outputs)
    if (o.expr.rfind("visual.", 0) == 0) visualOutputs.emplace_back(o.name, o.expr);
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"pxv", "visual.px"}, {"pyv", "visual.py"}, {"pzv", "visual.pz"}};
  EXPECT_EQ(visualOutputs, expected);
  EXPECT_TRUE(test::contains(run.err,
                             "outputs pxv, pyv, pzv need ipc block 'visual' connected (ergon run "
                             "--visual); they are left out"))
      << run.err;
}

TEST(ImportUrdfCommand, WritesNothingWhenItRefuses) {
  test::TempDir dir;
  // A cycle, a bad motion, a massless moving link, a floating joint, an unknown tip.
  RobotSpec massless = pendulum();
  massless.links[1].mass = 0.0;
  struct Case {
    std::string urdf;
    std::vector<std::string> options;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/>\n"
       "<joint name=\"j1\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/></joint>\n"
       "<joint name=\"j2\" type=\"revolute\"><parent link=\"b\"/><child link=\"a\"/></joint>"
       "</robot>",
       {},
       "bad.urdf:2: <joint name=\"j1\">: the joints make a cycle"},
      {urdfText(pendulum()), {"--motion", "shoulder=sin(w*t)"}, "unknown name 'w'"},
      {urdfText(pendulum()), {"--motion", "nope=t"}, "the robot has no joint 'nope'"},
      {urdfText(massless), {}, "<link name=\"upper\">: no mass, but revolute joint 'shoulder'"},
      {"<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/>\n"
       "<joint name=\"j\" type=\"floating\"><parent link=\"a\"/><child link=\"b\"/></joint>"
       "</robot>",
       {},
       "bad.urdf:2: <joint name=\"j\">: joint type 'floating' is not supported"},
      {urdfText(pendulum()), {"--tip", "hand"}, "--tip hand: the robot has no such link"},
  };
  for (const Case& c : cases) {
    const std::string urdf = write(dir, "bad.urdf", c.urdf);
    std::vector<std::string> args = {"import-urdf", urdf, "-o", dir.file("out")};
    args.insert(args.end(), c.options.begin(), c.options.end());
    const auto r = test::runErgon(args);
    EXPECT_EQ(r.status, 2) << c.message;
    EXPECT_TRUE(test::contains(r.err, c.message)) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.file("out"))) << c.message;
  }
}

}  // namespace
}  // namespace ergon::urdf_test
