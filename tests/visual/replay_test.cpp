// The replay mode: a results CSV of the paper's Eq. 3 trajectory replayed off screen
// (snapshots at two times that differ, the robot substantial in both, clamping, file names),
// the reader's interpolation and column choice, bad CSV files as exit status 2 with the line,
// and the window staying up while it plays.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>

#include "command_line.h"
#include "ergon/base/error.h"
#include "results_file.h"
#include "robot_view.h"
#include "visual_image_util.h"
#include "visual_test_util.h"

namespace ergon::visual::test {
namespace {

// Writes the Eq. 3 trajectory, t = 0 .. 20 s step 0.01 s, as `ergon run` would (header
// t,theta1,theta2,d3 and a column that is not a joint), theta1 turned by `theta1Offset` [rad].
void writeEq3(const std::string& file, double theta1Offset = 0.0) {
  std::ofstream out(file);
  out << "t,theta1,theta2,d3,tau1\n" << std::setprecision(17);
  for (int k = 0; k <= 2000; ++k) {
    const double t = k / 100.0;
    const std::vector<double> q = trajectoryEq3(t);
    out << t << "," << q[0] + theta1Offset << "," << q[1] << "," << q[2] << ",0.5\n";
  }
}

// Pixels within 8 of `rgb` (8-bit), above the text rows.
int pixelsOfColour(const Image& image, const double rgb[3]) {
  int n = 0;
  for (int y = kTextRows; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const unsigned char* p = image.at(x, y);
      bool near = true;
      for (int c = 0; c < 3; ++c)
        near = near && std::abs(p[c] - 255.0 * rgb[c]) <= 8.0;
      n += near;
    }
  return n;
}

void writeText(const std::string& file, const std::string& text) {
  std::ofstream(file) << text;
}

std::vector<std::string> replayArgs(const std::string& csv) {
  return {robotScript(), "--mesh-root", repositoryDir(), "--replay", csv};
}

TEST(ResultsFile, InterpolatesClampsAndFindsTheJointColumns) {
  ScratchDir dir("results");
  writeEq3(dir.file("eq3.csv"));
  const Results r = readResults(dir.file("eq3.csv"), {"theta1", "theta2", "d3"});
  ASSERT_EQ(r.rows(), 2001u);
  EXPECT_FALSE(r.byPosition);
  EXPECT_DOUBLE_EQ(r.start(), 0.0);
  EXPECT_DOUBLE_EQ(r.end(), 20.0);
  // Between rows: linear, so within the chord error of the sine (< 1e-5 rad here).
  for (double t : {0.005, 3.333, 7.5, 12.345, 19.995}) {
    const std::vector<double> q = r.jointsAt(t), e = trajectoryEq3(t);
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(q[j], e[j], 2e-5) << "t = " << t << ", joint " << j + 1;
  }
  // On a row: that row exactly; outside the file: the ends.
  EXPECT_EQ(r.jointsAt(5.0), r.joints[500]);
  EXPECT_EQ(r.jointsAt(-4.0), r.joints.front());
  EXPECT_EQ(r.jointsAt(99.0), r.joints.back());
  EXPECT_EQ(r.rowAt(5.005), 500u);
  EXPECT_EQ(r.rowAt(-1.0), 0u);

  // Columns in another order are found by name; unknown names fall back to positions.
  writeText(dir.file("order.csv"), "t,d3,x,theta2,theta1\n0,0.1,9,0.2,0.3\n1,0.2,9,0.4,0.6\n");
  const Results o = readResults(dir.file("order.csv"), {"theta1", "theta2", "d3"});
  const std::vector<double> half = o.jointsAt(0.5);
  ASSERT_EQ(half.size(), 3u);
  EXPECT_NEAR(half[0], 0.45, 1e-15);
  EXPECT_NEAR(half[1], 0.3, 1e-15);
  EXPECT_NEAR(half[2], 0.15, 1e-15);
  const Results p = readResults(dir.file("order.csv"), {"q1", "q2", "q3"});
  EXPECT_TRUE(p.byPosition);
  EXPECT_EQ(p.jointColumns, (std::vector<std::string>{"d3", "x", "theta2"}));
}

TEST(Replay, SnapshotsAtTwoTimesDifferAndShowTheRobot) {
  if (!displayAvailable()) GTEST_SKIP() << "no X display (run under xvfb-run -a)";
  ScratchDir dir("replay");
  writeEq3(dir.file("eq3.csv"));
  std::vector<std::string> args = replayArgs(dir.file("eq3.csv"));
  for (const char* a : {"--offscreen", "--snapshot", "", "--snapshot-at", "5,15"})
    args.emplace_back(a);
  args[7] = dir.file("replay.png");
  const auto [status, output] = runVisualizer(args, dir.file("out.txt"));
  ASSERT_EQ(status, 0) << output;
  std::cout << "[ info ] " << output;
  // Two snapshots, named like the coupled mode's: "-<i>" before the extension.
  ASSERT_TRUE(std::filesystem::exists(dir.file("replay-1.png"))) << output;
  ASSERT_TRUE(std::filesystem::exists(dir.file("replay-2.png"))) << output;
  EXPECT_NE(output.find("at t = 5 s"), std::string::npos) << output;
  EXPECT_NE(output.find("at t = 15 s"), std::string::npos) << output;

  // t = 5 s: theta1 = -160°, t = 15 s: theta1 = +160° (and theta2, d3 mirrored): the arm
  // points elsewhere.
  const Image a = readPng(dir.file("replay-1.png")), b = readPng(dir.file("replay-2.png"));
  ASSERT_EQ(a.width, 800);
  ASSERT_EQ(b.width, 800);
  const int total = a.width * (a.height - kTextRows);
  const int robotA = robotPixels(a), robotB = robotPixels(b), changed = differentPixels(a, b);
  std::cout << "[ info ] replay robot pixels: t = 5 s " << robotA << ", t = 15 s " << robotB
            << " of " << total << "; changed " << changed << "\n";
  EXPECT_GT(robotA, total / 100);
  EXPECT_GT(robotB, total / 100);
  EXPECT_GT(changed, total / 400);
}

TEST(Replay, TheTipTrailShowsThePathUpToTheTimeShown) {
  if (!displayAvailable()) GTEST_SKIP() << "no X display (run under xvfb-run -a)";
  ScratchDir dir("replay-trail");
  writeEq3(dir.file("eq3.csv"));
  // The same times with and without --trail: at t = 0 the trail is one point (nothing drawn),
  // at 5 s the arc the tip swept over the first quarter of the motion.
  auto snapshots = [&](const std::string& pattern, bool trail) {
    std::vector<std::string> args = replayArgs(dir.file("eq3.csv"));
    for (const char* a : {"--offscreen", "--snapshot", "", "--snapshot-at", "0,5"})
      args.emplace_back(a);
    args[7] = dir.file(pattern);
    if (trail) args.emplace_back("--trail");
    const auto [status, output] = runVisualizer(args, dir.file("out.txt"));
    EXPECT_EQ(status, 0) << output;
  };
  snapshots("plain{i}.png", false);
  snapshots("trail{i}.png", true);
  const int plainStart = trailPixels(readPng(dir.file("plain1.png")));
  const int plainAt5 = trailPixels(readPng(dir.file("plain2.png")));
  const int trailStart = trailPixels(readPng(dir.file("trail1.png")));
  const int trailAt5 = trailPixels(readPng(dir.file("trail2.png")));
  std::cout << "[ info ] trail-coloured pixels: without --trail " << plainStart << ", " << plainAt5
            << "; with --trail at t = 0 s " << trailStart << ", at t = 5 s " << trailAt5 << "\n";
  EXPECT_EQ(plainStart, 0);
  EXPECT_EQ(plainAt5, 0);
  EXPECT_EQ(trailStart, 0);
  // The tip moves about 0.2 m · 160° ≈ 0.56 m in the first 5 s: a line of a few hundred pixels.
  EXPECT_GT(trailAt5, 200);
}

TEST(Replay, SeveralRunsShowAsGhostsWithTheirTipPaths) {
  if (!displayAvailable()) GTEST_SKIP() << "no X display (run under xvfb-run -a)";
  ScratchDir dir("replay-ghosts");
  // The same motion, the second run turned by 1.2 rad about the first joint: a second robot
  // beside the first.
  writeEq3(dir.file("a.csv"));
  writeEq3(dir.file("b.csv"), 1.2);
  auto snapshot = [&](const std::vector<std::string>& files, const std::string& png) {
    std::vector<std::string> args = {robotScript(), "--mesh-root", repositoryDir(), "--replay"};
    args.insert(args.end(), files.begin(), files.end());
    for (const std::string& a : {std::string("--offscreen"), std::string("--snapshot"),
                                 dir.file(png), std::string("--snapshot-at"), std::string("5")})
      args.push_back(a);
    const auto [status, output] = runVisualizer(args, dir.file("out.txt"));
    EXPECT_EQ(status, 0) << output;
    return readPng(dir.file(png));
  };
  const Image one = snapshot({dir.file("a.csv")}, "one.png");
  const Image two = snapshot({dir.file("a.csv"), dir.file("b.csv")}, "two.png");
  const int total = one.width * (one.height - kTextRows);
  const double* blue = kGhostColours[0].rgb;
  const int robotOne = robotPixels(one), robotTwo = robotPixels(two);
  const int changed = differentPixels(one, two);
  const int ghostTrail = pixelsOfColour(two, blue), ghostTrailAlone = pixelsOfColour(one, blue);
  std::cout << "[ info ] robot pixels: one run " << robotOne << ", two runs " << robotTwo
            << ", changed " << changed << "; ghost-trail pixels " << ghostTrail
            << ", first-run trail pixels " << trailPixels(two) << "\n";
  // The ghost adds a robot's worth of pixels (the first robot is the same in both), and its
  // tip path in its colour; the first run keeps its own trail (trails are on with several
  // runs).
  EXPECT_GT(robotTwo, robotOne + total / 200);
  EXPECT_GT(changed, total / 100);
  EXPECT_EQ(ghostTrailAlone, 0);
  EXPECT_GT(ghostTrail, 100);
  EXPECT_GT(trailPixels(two), 200);
  EXPECT_EQ(trailPixels(one), 0);  // one run: no trail unless --trail
}

TEST(ResultsFile, PowerIsEffortTimesTheJointRate) {
  ScratchDir dir("results-power");
  // theta1 = 2 t, theta2 = -t (rates 2 and -1 rad/s), d3 = t^2 (rate 2 t inside the file);
  // efforts 3 N m, 4 N m and 1 N.
  std::ofstream out(dir.file("p.csv"));
  out << "t,theta1,theta2,d3,tau1,tau2,F3\n";
  for (int k = 0; k <= 10; ++k) {
    const double t = 0.5 * k;
    out << t << "," << 2 * t << "," << -t << "," << t * t << ",3,4,1\n";
  }
  out.close();
  const Results r =
      readResults(dir.file("p.csv"), {"theta1", "theta2", "d3"}, {"tau1", "tau2", "F3"});
  ASSERT_EQ(r.power.size(), 11u);
  for (std::size_t i = 0; i < r.rows(); ++i) {
    EXPECT_NEAR(r.power[i][0], 6.0, 1e-12) << i;
    EXPECT_NEAR(r.power[i][1], -4.0, 1e-12) << i;
    if (i > 0 && i + 1 < r.rows()) {
      EXPECT_NEAR(r.power[i][2], 2.0 * r.times[i], 1e-12) << i;
    }
  }
  // Between rows: linear, like the joints.
  EXPECT_NEAR(r.powerAt(2.25)[2], 4.5, 1e-12);
  EXPECT_NEAR(r.largestPower(), 9.5, 1e-12);  // d3 at the end: one-sided (25 - 20.25) / 0.5
  // A column the file lacks is named.
  try {
    readResults(dir.file("p.csv"), {"theta1", "theta2", "d3"}, {"tau1", "tau9", "F3"});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("p.csv:1: no column 'tau9' (--power)"), std::string::npos)
        << e.what();
  }
}

// Writes Eq. 3 with drive efforts tau_j = sign * rate_j / (largest rate_j)^2: every joint's
// power is sign * (rate_j / largest rate_j)^2, full scale at t = 10 s (home, fastest).
void writeEq3WithPower(const std::string& file, double sign) {
  const double amplitude[3] = {-160.0 * kPi / 180.0, -30.0 * kPi / 180.0, -0.150};
  std::ofstream out(file);
  out << "t,theta1,theta2,d3,tau1,tau2,F3\n" << std::setprecision(17);
  for (int k = 0; k <= 2000; ++k) {
    const double t = k / 100.0;
    const std::vector<double> q = trajectoryEq3(t);
    out << t << "," << q[0] << "," << q[1] << "," << q[2];
    for (double a : amplitude) {
      const double largest = std::abs(a) * kPi / 10.0;
      out << "," << sign * a * kPi / 10.0 * std::cos(kPi * t / 10.0) / (largest * largest);
    }
    out << "\n";
  }
}

TEST(Replay, PowerViewColoursTheLinksByTheirDrivesPower) {
  if (!displayAvailable()) GTEST_SKIP() << "no X display (run under xvfb-run -a)";
  ScratchDir dir("replay-power");
  writeEq3WithPower(dir.file("delivered.csv"), 1.0);
  writeEq3WithPower(dir.file("absorbed.csv"), -1.0);
  auto snapshot = [&](const std::string& csv, const std::string& png) {
    std::vector<std::string> args = replayArgs(csv);
    for (const std::string& a : {std::string("--power"), std::string("tau1,tau2,F3"),
                                 std::string("--offscreen"), std::string("--snapshot"),
                                 dir.file(png), std::string("--snapshot-at"), std::string("10")})
      args.push_back(a);
    const auto [status, output] = runVisualizer(args, dir.file("out.txt"));
    EXPECT_EQ(status, 0) << output;
    return readPng(dir.file(png));
  };
  // Reddish (delivered) and bluish (absorbed) pixels: the same pose, only the colours differ.
  auto count = [](const Image& image, bool red) {
    int n = 0;
    for (int y = kTextRows; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x) {
        const unsigned char* p = image.at(x, y);
        n += red ? p[0] > p[2] + 80 && p[0] > p[1] + 60 : p[2] > p[0] + 100;
      }
    return n;
  };
  const Image delivered = snapshot(dir.file("delivered.csv"), "delivered.png");
  const Image absorbed = snapshot(dir.file("absorbed.csv"), "absorbed.png");
  const int total = delivered.width * (delivered.height - kTextRows);
  std::cout << "[ info ] power view: delivered " << count(delivered, true) << " red, "
            << count(delivered, false) << " blue; absorbed " << count(absorbed, true) << " red, "
            << count(absorbed, false) << " blue pixels\n";
  EXPECT_GT(count(delivered, true), count(absorbed, true) + total / 200);
  EXPECT_GT(count(absorbed, false), count(delivered, false) + total / 200);
  // A count of effort columns other than the joints' is an input error.
  std::vector<std::string> args = replayArgs(dir.file("delivered.csv"));
  for (const char* a : {"--power", "tau1,tau2", "--offscreen", "--snapshot", "x.png"})
    args.emplace_back(a);
  const auto [status, output] = runVisualizer(args, dir.file("out.txt"));
  EXPECT_EQ(status, 2) << output;
  EXPECT_NE(output.find("--power: the script"), std::string::npos) << output;
}

TEST(Replay, TimesOutsideTheFileClampToItsEnds) {
  if (!displayAvailable()) GTEST_SKIP() << "no X display (run under xvfb-run -a)";
  ScratchDir dir("replay-clamp");
  writeEq3(dir.file("eq3.csv"));
  std::vector<std::string> args = replayArgs(dir.file("eq3.csv"));
  for (const char* a : {"--offscreen", "--snapshot", "", "--snapshot-at", "-3,0,25"})
    args.emplace_back(a);
  args[7] = dir.file("c{i}.png");
  const auto [status, output] = runVisualizer(args, dir.file("out.txt"));
  ASSERT_EQ(status, 0) << output;
  // -3 s shows the first row (t = 0), 25 s the last (t = 20 s, home again: sin(2π) ≈ 0).
  EXPECT_NE(output.find("c1.png at t = 0 s"), std::string::npos) << output;
  EXPECT_NE(output.find("c3.png at t = 20 s"), std::string::npos) << output;
  const Image before = readPng(dir.file("c1.png")), start = readPng(dir.file("c2.png"));
  EXPECT_EQ(differentPixels(before, start), 0);
}

TEST(Replay, BadResultsFilesAreStatus2WithTheLine) {
  ScratchDir dir("replay-bad");
  struct Case {
    const char* name;
    const char* text;  // nullptr: no file
    const char* expected;
  };
  const Case cases[] = {
      {"missing.csv", nullptr, "missing.csv: cannot open"},
      {"empty.csv", "", "empty.csv:1: expected the header"},
      {"not-t.csv", "time,theta1,theta2,d3\n0,0,0,0\n", "not-t.csv:1: the first column"},
      {"fields.csv", "t,theta1,theta2,d3\n0,0,0,0\n0.1,0,0\n", "fields.csv:3: 3 fields"},
      {"number.csv", "t,theta1,theta2,d3\n0,0,0,0\n0.1,0,0,0\n0.2,0,abc,0\n",
       "number.csv:4: column 'theta2': 'abc' is not a number"},
      {"order.csv", "t,theta1,theta2,d3\n0,0,0,0\n0.1,0,0,0\n0.1,0,0,0\n",
       "order.csv:4: t = 0.1 does not increase"},
      {"back.csv", "t,theta1,theta2,d3\n0,0,0,0\n0.2,0,0,0\n0.1,0,0,0\n",
       "back.csv:4: t = 0.1 does not increase"},
      {"column.csv", "t,theta1,d3,tau1\n0,0,0,0\n", "column.csv:1: no column 'theta2'"},
      {"few.csv", "t,a,b\n0,0,0\n", "few.csv:1: no column is named after a joint"},
      {"rows.csv", "t,theta1,theta2,d3\n", "rows.csv:2: no rows"},
      {"nan.csv", "t,theta1,theta2,d3\n0,0,nan,0\n", "nan.csv:2: joint column 'theta2'"},
  };
  for (const Case& c : cases) {
    if (c.text != nullptr) writeText(dir.file(c.name), c.text);
    std::vector<std::string> args = replayArgs(dir.file(c.name));
    for (const char* a : {"--offscreen", "--snapshot", "x.png"})
      args.emplace_back(a);
    const auto [status, output] = runVisualizer(args, dir.file("out.txt"));
    EXPECT_EQ(status, 2) << c.name << ": " << output;
    EXPECT_NE(output.find(c.expected), std::string::npos) << c.name << ": " << output;
    // One line.
    EXPECT_EQ(std::count(output.begin(), output.end(), '\n'), 1) << c.name << ": " << output;
  }
  // A column that is not a joint may hold anything numeric, also nan.
  writeText(dir.file("other.csv"), "t,theta1,theta2,d3,tau1\n0,0,0,0,nan\n");
  EXPECT_NO_THROW(readResults(dir.file("other.csv"), {"theta1", "theta2", "d3"}));
}

TEST(Replay, CommandLineCombinations) {
  EXPECT_EQ(parseCommandLine({"a.visual", "--replay", "r.csv"}).replay,
            std::vector<std::string>{"r.csv"});
  // Several files: those up to the next option.
  EXPECT_EQ(parseCommandLine({"a.visual", "--replay", "r.csv", "s.csv", "u.csv", "--offscreen",
                              "--snapshot", "x.png"})
                .replay,
            (std::vector<std::string>{"r.csv", "s.csv", "u.csv"}));
  EXPECT_NO_THROW(parseCommandLine({"a.visual", "--replay", "r.csv", "--offscreen", "--snapshot",
                                    "x.png", "--snapshot-at", "1"}));
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"a.visual", "--replay"},
           {"a.visual", "--replay", "r.csv", "--pipe", "d"},
           {"a.visual", "--replay", "r.csv", "--joints", "0,0,0"},
           {"a.visual", "--replay", "r.csv", "--offscreen"},
           {"a.visual", "--power", "tau1,tau2,F3"},
           {"a.visual", "--replay", "r.csv", "--power", "tau1,,F3"},
           {"a.visual", "--replay", "r.csv", "--snapshot-at", "1"},
           {"a.visual", "--replay", "r.csv", "--snapshot", "x.png", "--snapshot-at", "1"}})
    EXPECT_THROW(parseCommandLine(args), InputError) << ::testing::PrintToString(args);
}

TEST(Replay, WindowPlaysAndStaysOpen) {
  if (!displayAvailable()) GTEST_SKIP() << "no X display (run under xvfb-run -a)";
  ScratchDir dir("replay-window");
  writeEq3(dir.file("eq3.csv"));
  Visualizer vis(replayArgs(dir.file("eq3.csv")), dir.file("out.txt"));
  // Plays for a while (slider, timer, text) without exiting or failing.
  EXPECT_EQ(vis.wait(2500), -1) << vis.output();
  EXPECT_EQ(vis.output().find("ergon-visual:"), std::string::npos) << vis.output();
}

TEST(Replay, WindowPlaysSeveralRunsAndStaysOpen) {
  if (!displayAvailable()) GTEST_SKIP() << "no X display (run under xvfb-run -a)";
  ScratchDir dir("replay-window-ghosts");
  writeEq3(dir.file("a.csv"));
  writeEq3(dir.file("b.csv"), 0.8);
  writeEq3WithPower(dir.file("c.csv"), 1.0);
  std::vector<std::string> args = replayArgs(dir.file("c.csv"));
  args.insert(args.end(), {dir.file("a.csv"), dir.file("b.csv"), "--power", "tau1,tau2,F3"});
  Visualizer vis(args, dir.file("out.txt"));
  // Three robots (two ghosts) and the power view play without exiting or failing.
  EXPECT_EQ(vis.wait(2500), -1) << vis.output();
  EXPECT_EQ(vis.output().find("ergon-visual:"), std::string::npos) << vis.output();
}

}  // namespace
}  // namespace ergon::visual::test
