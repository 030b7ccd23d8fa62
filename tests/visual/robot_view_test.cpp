// Off-screen snapshots of the RRP robot read back as PNG: the robot covers a substantial part
// of the image, a second pose gives a different image, a joint outside its limits turns red.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>

#include "visual_image_util.h"
#include "visual_test_util.h"

namespace ergon::visual::test {
namespace {

// Pure red pixels (a part flagged outside its limits).
int redPixels(const Image& image) {
  int n = 0;
  for (int y = kTextRows; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const unsigned char* p = image.at(x, y);
      if (p[0] > 60 && p[1] < 10 && p[2] < 10) ++n;
    }
  return n;
}

// Renders the robot at `joints` ("" = home) into `file`; the exit status and output.
std::pair<int, std::string> snapshot(const ScratchDir& dir, const std::string& file,
                                     const std::string& joints) {
  std::vector<std::string> args{robotScript(), "--mesh-root", repositoryDir(),
                                "--offscreen", "--snapshot",  file};
  if (!joints.empty()) {
    args.push_back("--joints");
    args.push_back(joints);
  }
  return runVisualizer(args, dir.file("out.txt"));
}

TEST(RobotView, SnapshotsShowTheRobotAndFollowThePose) {
  if (!displayAvailable()) GTEST_SKIP() << "no X display (run under xvfb-run -a)";
  ScratchDir dir("snap");
  const auto start = std::chrono::steady_clock::now();
  const auto [status, output] = snapshot(dir, dir.file("home.png"), "");
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(status, 0) << output;
  std::cout << "[ info ] home snapshot: whole program run " << ms << " ms; " << output;
  const auto [status2, output2] = snapshot(dir, dir.file("pose.png"), "1.2,-0.4,0.12");
  ASSERT_EQ(status2, 0) << output2;

  const Image home = readPng(dir.file("home.png"));
  const Image pose = readPng(dir.file("pose.png"));
  ASSERT_EQ(home.width, 800);
  ASSERT_EQ(home.height, 600);
  ASSERT_EQ(pose.width, 800);
  const int total = home.width * (home.height - kTextRows);
  const int homeRobot = robotPixels(home), poseRobot = robotPixels(pose);
  const int changed = differentPixels(home, pose);
  std::cout << "[ info ] robot pixels: home " << homeRobot << ", pose " << poseRobot << " of "
            << total << "; changed " << changed << "\n";
  EXPECT_GT(homeRobot, total / 100);  // the robot covers more than 1 % of the image
  EXPECT_GT(poseRobot, total / 100);
  EXPECT_GT(changed, total / 400);  // the second pose moved it visibly
}

// Pixels of the grid's spacing text (RGB 0.75, 0.78, 0.85) in the band 0.02 of the height
// above the bottom, 20 rows high, between x0 and x1 (fractions of the width).
int gridTextPixels(const Image& image, double x0, double x1) {
  const int bottom = static_cast<int>(0.02 * image.height);
  int n = 0;
  for (int y = bottom; y < bottom + 20; ++y)
    for (int x = static_cast<int>(x0 * image.width); x < static_cast<int>(x1 * image.width); ++x) {
      const unsigned char* p = image.at(x, y);
      if (std::abs(p[0] - 191) < 25 && std::abs(p[1] - 199) < 25 && std::abs(p[2] - 217) < 25) ++n;
    }
  return n;
}

// The ground grid's spacing is written in the lower right corner ("grid: 0.1 m squares",
// right-aligned at 0.99 of the width): its light grey pixels are there, and not in the
// middle of the band (the pose's text is at the left).
TEST(RobotView, TheGridSpacingIsWrittenInTheLowerRightCorner) {
  if (!displayAvailable()) GTEST_SKIP() << "no X display (run under xvfb-run -a)";
  ScratchDir dir("grid-text");
  const auto [status, output] = snapshot(dir, dir.file("home.png"), "");
  ASSERT_EQ(status, 0) << output;
  const Image home = readPng(dir.file("home.png"));
  const int right = gridTextPixels(home, 0.8, 0.99), middle = gridTextPixels(home, 0.45, 0.8);
  std::cout << "[ info ] grid text pixels: lower right " << right << ", lower middle " << middle
            << "\n";
  EXPECT_GT(right, 60);
  EXPECT_LT(middle, right / 10);
}

TEST(RobotView, JointOutsideItsLimitsIsRedAndNamed) {
  if (!displayAvailable()) GTEST_SKIP() << "no X display (run under xvfb-run -a)";
  ScratchDir dir("limits");
  // θ2 = 2 rad > 90°: the part of link 2 turns red (the x axis is red already: compare with
  // the same pose within the limits, θ2 = 1.5 rad).
  const auto [status, output] = snapshot(dir, dir.file("limit.png"), "0,2,0");
  ASSERT_EQ(status, 0) << output;
  EXPECT_NE(output.find("joint 2 'theta2' = 2 is outside its limits"), std::string::npos) << output;
  const auto [status2, output2] = snapshot(dir, dir.file("within.png"), "0,1.5,0");
  ASSERT_EQ(status2, 0) << output2;
  EXPECT_EQ(output2.find("outside"), std::string::npos) << output2;
  const int red = redPixels(readPng(dir.file("limit.png")));
  const int redWithin = redPixels(readPng(dir.file("within.png")));
  std::cout << "[ info ] pure red pixels: outside the limits " << red << ", within " << redWithin
            << "\n";
  EXPECT_GT(red, redWithin + 300);
}

// Pixels of the tip marker's colour (RobotView's kTipColour: 26, 217, 255, lit: any shade
// whose blue clearly leads red).
int tipPixels(const Image& image) {
  int n = 0;
  for (int y = kTextRows; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const unsigned char* p = image.at(x, y);
      n += p[2] > 120 && p[1] > 90 && p[0] < p[2] / 3;
    }
  return n;
}

// The window's fraction [0..1] of rows (bottom first) and columns in which the robot's parts
// leave the background, i.e. its extent on screen; the grid is left out by its colour.
double robotExtent(const Image& image) {
  int top = -1, bottom = image.height, left = image.width, right = -1;
  for (int y = kTextRows; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const unsigned char* p = image.at(x, y);
      // Lit parts are brighter than the grid lines (102, 110, 128) and the background.
      if (p[0] + p[1] + p[2] < 3 * 140) continue;
      top = std::max(top, y);
      bottom = std::min(bottom, y);
      left = std::min(left, x);
      right = std::max(right, x);
    }
  if (top < 0) return 0.0;
  return std::max(static_cast<double>(top - bottom) / image.height,
                  static_cast<double>(right - left) / image.width);
}

// The default view of the robot at 800x600: framed on its home pose and reach, so that along
// the paper's trajectory the tip marker stays in the picture and the robot is not a speck.
TEST(RobotView, TheDefaultViewFramesTheRobotAndShowsTheTip) {
  if (!displayAvailable()) GTEST_SKIP() << "no X display (run under xvfb-run -a)";
  ScratchDir dir("framing");
  int fewestTip = 1 << 30;
  double smallest = 1.0;
  for (double t : {0.0, 2.5, 5.0, 7.5, 10.0}) {
    const std::vector<double> q = trajectoryEq3(t);
    const std::string joints =
        std::to_string(q[0]) + "," + std::to_string(q[1]) + "," + std::to_string(q[2]);
    const std::string file = dir.file("eq3-" + std::to_string(static_cast<int>(t * 10)) + ".png");
    const auto [status, output] = snapshot(dir, file, joints);
    ASSERT_EQ(status, 0) << output;
    const Image image = readPng(file);
    fewestTip = std::min(fewestTip, tipPixels(image));
    smallest = std::min(smallest, robotExtent(image));
  }
  std::cout << "[ info ] along Eq. 3: tip marker at least " << fewestTip
            << " pixels; robot at least " << smallest << " of the window across\n";
  EXPECT_GT(fewestTip, 100);  // a visible marker, never outside the picture
  EXPECT_GT(smallest, 0.2);   // the robot spans more than a fifth of the window
}

}  // namespace
}  // namespace ergon::visual::test
