// ergon-visual's command line (parsed directly) and its input errors (the program run): a bad
// script or mesh gives one line naming the file and line, exit status 2.

#include <gtest/gtest.h>

#include "command_line.h"
#include "ergon/base/error.h"
#include "visual_test_util.h"

namespace ergon::visual::test {
namespace {

TEST(CommandLine, ParsesEveryOption) {
  const Options o =
      parseCommandLine({"r.visual", "--mesh-root", "/x", "--offscreen", "--snapshot", "s.png",
                        "--joints", "0.1,-2,3e-2", "--pipe", "/p", "--snapshot-at", "5,1",
                        "--snapshot-at", "2", "--size", "320x200"});
  EXPECT_EQ(o.script, "r.visual");
  EXPECT_EQ(o.meshRoot, "/x");
  EXPECT_TRUE(o.offscreen);
  EXPECT_EQ(o.snapshot, "s.png");
  EXPECT_EQ(o.joints, (std::vector<double>{0.1, -2, 0.03}));
  EXPECT_EQ(o.pipe, "/p");
  EXPECT_EQ(o.snapshotTimes, (std::vector<double>{1, 2, 5}));
  EXPECT_EQ(o.width, 320);
  EXPECT_EQ(o.height, 200);
  EXPECT_EQ(parseCommandLine({"r.visual"}).meshRoot, ".");
}

TEST(CommandLine, RefusesBadArguments) {
  for (const std::vector<std::string>& args :
       std::vector<std::vector<std::string>>{{},
                                             {"a.visual", "b.visual"},
                                             {"a.visual", "--joints", "1,,2"},
                                             {"a.visual", "--joints", "1,nan"},
                                             {"a.visual", "--joints"},
                                             {"a.visual", "--offscreen"},
                                             {"a.visual", "--snapshot-at", "1"},
                                             {"a.visual", "--size", "10x10"},
                                             {"a.visual", "--frobnicate"}})
    EXPECT_THROW(parseCommandLine(args), InputError) << ::testing::PrintToString(args);
}

TEST(CommandLine, SnapshotFileNames) {
  EXPECT_EQ(snapshotFileName("a.png", 0, 1, 2.5), "a.png");
  EXPECT_EQ(snapshotFileName("d.x/a.png", 1, 3, 2.5), "d.x/a-2.png");
  EXPECT_EQ(snapshotFileName("a-{i}-{t}.png", 1, 3, 2.5), "a-2-2.5.png");
}

TEST(InputErrors, BadScriptGivesItsLineAndStatus2) {
  ScratchDir dir("bad-script");
  const std::string script = dir.file("bad.visual");
  std::ofstream(script) << "robot r\njoint 1 revolute axis 0 0 1\ntip 0 0 0\n";
  const auto [status, output] =
      runVisualizer({script, "--offscreen", "--snapshot", dir.file("x.png")}, dir.file("out.txt"));
  EXPECT_EQ(status, 2) << output;
  EXPECT_NE(output.find(script + ":2:"), std::string::npos) << output;
  EXPECT_EQ(std::count(output.begin(), output.end(), '\n'), 1) << output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("x.png")));
}

TEST(InputErrors, RobotScriptNeedsTheRepositoryAsMeshRoot) {
  ScratchDir dir("mesh-root");
  const auto [status, output] =
      runVisualizer({robotScript(), "--mesh-root", repositoryDir() + "/models", "--offscreen",
                     "--snapshot", dir.file("x.png")},
                    dir.file("out.txt"));
  EXPECT_EQ(status, 2) << output;
  EXPECT_NE(output.find("robot.visual:"), std::string::npos) << output;
  EXPECT_NE(output.find("mesh root"), std::string::npos) << output;
}

TEST(InputErrors, BadMeshGivesThePartsLineAndStatus2) {
  ScratchDir dir("bad-mesh");
  const std::string script = dir.file("m.visual");
  std::ofstream(dir.file("broken.stl")) << "solid x\nfacet normal 0 0 1\nouter loop\n";
  std::ofstream(script) << "robot r\n# a broken mesh\npart p file broken.stl link 0\ntip 0 0 0\n";
  const auto [status, output] =
      runVisualizer({script, "--offscreen", "--pipe", dir.file("none")}, dir.file("out.txt"));
  EXPECT_EQ(status, 2) << output;
  EXPECT_NE(output.find(script + ":3:"), std::string::npos) << output;
}

TEST(InputErrors, WrongJointCountIsStatus2) {
  ScratchDir dir("joints");
  const auto [status, output] =
      runVisualizer({robotScript(), "--mesh-root", repositoryDir(), "--offscreen", "--snapshot",
                     dir.file("x.png"), "--joints", "1,2"},
                    dir.file("out.txt"));
  EXPECT_EQ(status, 2) << output;
  EXPECT_NE(output.find("3 joints, 2 values"), std::string::npos) << output;
}

}  // namespace
}  // namespace ergon::visual::test
