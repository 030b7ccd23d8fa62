// A part in millimetres (a 93 x 60 x 20 "m" box that is a 93 x 60 x 20 mm part): the STL
// reader's unit warning, with the scale to use, reaches the user on stderr and on the window's
// top line (a snapshot shows it), as `ergon massprops` gives it for the same file; with
// `scale 0.001` the warning is gone. In a window, key m reloads the part at that scale and
// prints the script line that keeps it.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <thread>

#include "ergon/geometry/primitives.h"
#include "ergon/geometry/stl_writer.h"
#include "visual_image_util.h"
#include "visual_test_util.h"
#include "x_keys.h"

namespace ergon::visual::test {
namespace {

// Pixels of the warning colour (RobotView's kWarningColour: 255, 204, 51) in the top quarter.
int warningPixels(const Image& image) {
  int n = 0;
  for (int y = image.height * 3 / 4; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const unsigned char* p = image.at(x, y);
      n += std::abs(p[0] - 255) <= 10 && std::abs(p[1] - 204) <= 10 && std::abs(p[2] - 51) <= 10;
    }
  return n;
}

// A script of one box part read from `stl`, with `scale`.
void writeScript(const std::string& file, const std::string& scale) {
  std::ofstream(file) << "robot mm\n"
                         "joint 1 revolute axis 0 0 1 point 0 0 0\n"
                         "part block file block.stl link 1 colour 0.6 0.6 0.7"
                      << scale
                      << "\n"
                         "tip 0 0 0\n";
}

TEST(MeshWarning, AMillimetrePartIsWarnedOnStderrAndInTheWindow) {
  if (!displayAvailable()) GTEST_SKIP() << "no X display (run under xvfb-run -a)";
  ScratchDir dir("mm");
  geometry::writeBinaryStl(geometry::makeBox(93.0, 60.0, 20.0), dir.file("block.stl"));

  // In millimetres: the warning on stderr, naming the script line and the scale to use.
  writeScript(dir.file("mm.visual"), "");
  const auto [status, output] = runVisualizer({dir.file("mm.visual"), "--mesh-root", dir.file(""),
                                               "--offscreen", "--snapshot", dir.file("mm.png")},
                                              dir.file("out.txt"));
  ASSERT_EQ(status, 0) << output;
  EXPECT_NE(output.find("ergon-visual: warning: " + dir.file("mm.visual") + ":3: part block: "),
            std::string::npos)
      << output;
  EXPECT_NE(output.find("probably in millimetres"), std::string::npos) << output;
  EXPECT_NE(output.find("use a scale of 0.001"), std::string::npos) << output;
  const int shown = warningPixels(readPng(dir.file("mm.png")));

  // Scaled to metres: no warning anywhere.
  writeScript(dir.file("m.visual"), " scale 0.001");
  const auto [status2, output2] = runVisualizer({dir.file("m.visual"), "--mesh-root", dir.file(""),
                                                 "--offscreen", "--snapshot", dir.file("m.png")},
                                                dir.file("out2.txt"));
  ASSERT_EQ(status2, 0) << output2;
  EXPECT_EQ(output2.find("warning"), std::string::npos) << output2;
  const int notShown = warningPixels(readPng(dir.file("m.png")));
  std::cout << "[ info ] warning-coloured pixels at the top: " << shown << " with the warning, "
            << notShown << " without\n";
  EXPECT_GT(shown, 100);  // antialiased text: its core pixels have the exact colour
  EXPECT_EQ(notShown, 0);
}

// A window reads its meshes on a worker while it opens (part_meshes.h): a part's warning still
// reaches stderr, and a mesh that cannot be read still ends the program as an input error
// (exit status 2) naming the script line, the window closed again.
TEST(MeshWarning, AWindowsMeshesReadWhileItOpensWarnAndFailAsBefore) {
  if (!displayAvailable()) GTEST_SKIP() << "no X display (run under xvfb-run -a)";
  ScratchDir dir("window-mesh");
  std::ofstream(dir.file("block.stl")) << "solid block\n  facet normal 0 0 1\n";
  writeScript(dir.file("bad.visual"), "");
  const auto [status, output] =
      runVisualizer({dir.file("bad.visual"), "--mesh-root", dir.file("")}, dir.file("out.txt"));
  EXPECT_EQ(status, 2) << output;
  EXPECT_NE(output.find(dir.file("bad.visual") + ":3: part block: "), std::string::npos) << output;

  // A millimetre part: the window opens with the warning (q is not needed: the run is killed
  // once the warning is out).
  geometry::writeBinaryStl(geometry::makeBox(93.0, 60.0, 20.0), dir.file("block.stl"));
  Visualizer window({dir.file("bad.visual"), "--mesh-root", dir.file("")}, dir.file("out2.txt"));
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (window.output().find("use a scale of 0.001") == std::string::npos &&
         std::chrono::steady_clock::now() < end)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_NE(
      window.output().find("ergon-visual: warning: " + dir.file("bad.visual") + ":3: part block: "),
      std::string::npos)
      << window.output();
  window.kill();
}

// Key m in the window takes the offer of the 0.001 scale: the warning names the key; pressed,
// the millimetre part is reloaded at scale 0.001 and drawn with its bounds in the scene the
// box's sides in metres, the plate in metres beside it is not reloaded, and the line to put in
// the script is printed: the part's line with `scale 0.001`. The script with that line loads
// without the warning. Pressed again, nothing looks like millimetres: it says so.
TEST(MeshWarning, KeyMReloadsTheMillimetrePartAtAThousandthAndPrintsTheScriptLine) {
  if (!displayAvailable()) GTEST_SKIP() << "no X display (run under xvfb-run -a)";
  ScratchDir dir("mm-key");
  const double sides[3] = {100.0, 60.0, 20.0};  // [mm] the box as its file gives it
  geometry::writeBinaryStl(geometry::makeBox(sides[0], sides[1], sides[2]), dir.file("block.stl"));
  const std::string name = "mm-key-" + std::to_string(::getpid());
  const std::string partLine = "part block file block.stl link 1 colour 0.6 0.6 0.7";
  const auto write = [&](const std::string& file, const std::string& blockLine) {
    std::ofstream(file) << "robot " << name
                        << "\n"
                           "joint 1 revolute axis 0 0 1 point 0 0 0\n"
                        << blockLine
                        << "\n"
                           "part plate box 0.3 0.2 0.01 link 0 position 0 0 -0.1\n"
                           "tip 0 0 0\n";
  };
  write(dir.file("mm.visual"), partLine);
  Visualizer window({dir.file("mm.visual"), "--mesh-root", dir.file("")}, dir.file("out.txt"));
  XKeys keys;
  ASSERT_TRUE(keys.valid());
  const Window shown = keys.find("ergon-visual: " + name, 20000);
  ASSERT_NE(shown, 0u) << window.output();

  // The warning offers the key.
  ASSERT_TRUE(waitForOutput(window,
                            "use a scale of 0.001 (key m in the window reloads it at "
                            "that scale)"))
      << window.output();
  keys.press(shown, "m");
  const std::string reloaded = dir.file("mm.visual") + ":3: part block reloaded at scale 0.001";
  ASSERT_TRUE(waitForOutput(window, reloaded)) << window.output();
  ASSERT_TRUE(waitForOutput(window, "of the script:\n")) << window.output();
  const std::string output = window.output();
  EXPECT_EQ(output.find("part plate reloaded"), std::string::npos) << output;

  // Its bounds in the scene: the box's sides in metres (the view's vertices are floats).
  const std::size_t at = output.find("(its bounds in the scene: ", output.find(reloaded));
  ASSERT_NE(at, std::string::npos) << output;
  double size[3] = {0, 0, 0};
  ASSERT_EQ(std::sscanf(output.c_str() + at, "(its bounds in the scene: %lf x %lf x %lf m)",
                        &size[0], &size[1], &size[2]),
            3)
      << output.substr(at);
  for (int a = 0; a < 3; ++a)
    EXPECT_NEAR(size[a], 0.001 * sides[a], 1e-6 * sides[a]) << a;

  // The line for the script, on a line of its own: the part's with the scale.
  const std::string lead = "make line 3 of the script:\n    ";
  const std::size_t from = output.find(lead, at);
  ASSERT_NE(from, std::string::npos) << output;
  const std::string line =
      output.substr(from + lead.size(), output.find('\n', from + lead.size()) - from - lead.size());
  EXPECT_EQ(line, partLine + " scale 0.001");

  // Nothing more to rescale: said so; q quits.
  keys.press(shown, "m");
  EXPECT_TRUE(waitForOutput(window, "key m: no part looks like millimetres; nothing was reloaded"))
      << window.output();
  keys.press(shown, "q");
  EXPECT_EQ(window.wait(10000), 0) << window.output();

  // The script with the printed line: no warning.
  write(dir.file("fixed.visual"), line);
  const auto [status, fixed] = runVisualizer({dir.file("fixed.visual"), "--mesh-root", dir.file(""),
                                              "--offscreen", "--snapshot", dir.file("fixed.png")},
                                             dir.file("out2.txt"));
  ASSERT_EQ(status, 0) << fixed;
  EXPECT_EQ(fixed.find("warning"), std::string::npos) << fixed;
}

// Coupled off screen without snapshots the meshes are read only to check them: the warning
// still reaches stderr.
TEST(MeshWarning, ACoupledRunWithoutRenderingWarnsToo) {
  ScratchDir dir("mm-coupled");
  geometry::writeBinaryStl(geometry::makeBox(93.0, 60.0, 20.0), dir.file("block.stl"));
  writeScript(dir.file("mm.visual"), "");
  // No simulation: the connect times out after the meshes were read.
  const auto [status, output] =
      runVisualizer({dir.file("mm.visual"), "--mesh-root", dir.file(""), "--offscreen", "--pipe",
                     dir.file(""), "--connect-timeout", "0.2"},
                    dir.file("out.txt"));
  EXPECT_NE(output.find("ergon-visual: warning: "), std::string::npos) << output;
  EXPECT_NE(output.find("use a scale of 0.001"), std::string::npos) << output;
  EXPECT_NE(status, 0) << output;
}

}  // namespace
}  // namespace ergon::visual::test
