// The replay's time slider checked by use: clicks on the slider's tube of ergon-visual's
// replay window (sent as X delivers them; the slider jumps to the click) show the time
// clicked, and the joint values shown are the results file's rows at that time, interpolated
// linearly between the rows around it (the test interpolates the rows it wrote itself).

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "visual_test_util.h"
#include "x_keys.h"

namespace ergon::visual::test {
namespace {

// The file's rows: Eq. 3 every 0.5 s from 0 to 20 s, so that a time between rows is
// interpolated over a visible distance.
constexpr double kRowStep = 0.5;  // [s]
constexpr int kRows = 41;

// One "ergon-visual: slider at t = T s, row R: theta1 = A theta2 = B d3 = C" line.
struct SliderLine {
  double t = 0.0;
  int row = 0;
  std::vector<double> joints;
};

// Every slider line of `output`, in order.
std::vector<SliderLine> sliderLines(const std::string& output) {
  static const std::regex line(
      R"(ergon-visual: slider at t = (\S+) s, row (\d+): theta1 = (\S+) theta2 = (\S+) d3 = (\S+))");
  std::vector<SliderLine> lines;
  for (auto it = std::sregex_iterator(output.begin(), output.end(), line);
       it != std::sregex_iterator(); ++it) {
    const std::smatch& m = *it;
    lines.push_back(
        {std::stod(m[1]), std::stoi(m[2]), {std::stod(m[3]), std::stod(m[4]), std::stod(m[5])}});
  }
  return lines;
}

// Waits up to 10 s until `vis` has written `count` slider lines.
std::vector<SliderLine> waitForSliderLines(Visualizer& vis, std::size_t count) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  std::vector<SliderLine> lines;
  while (std::chrono::steady_clock::now() < end) {
    lines = sliderLines(vis.output());
    if (lines.size() >= count) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return lines;
}

TEST(ReplaySlider, AClickShowsTheRowsOfThatTimeInterpolated) {
  if (!displayAvailable()) GTEST_SKIP() << "no X display (run under xvfb-run -a)";
  ScratchDir dir("replay-slider");

  // The rows, kept as written (17 digits read back exactly).
  std::vector<double> times;
  std::vector<std::vector<double>> rows;
  {
    std::ofstream out(dir.file("eq3.csv"));
    out << "t,theta1,theta2,d3\n" << std::setprecision(17);
    for (int k = 0; k < kRows; ++k) {
      times.push_back(k * kRowStep);
      rows.push_back(trajectoryEq3(times.back()));
      out << times.back() << "," << rows.back()[0] << "," << rows.back()[1] << "," << rows.back()[2]
          << "\n";
    }
  }
  // A script of its own, so that the window's name is this test's alone.
  const std::string name = "slider-" + std::to_string(::getpid());
  Visualizer vis({writePrimitiveScript(dir, name), "--mesh-root", dir.file(""), "--size", "800x600",
                  "--replay", dir.file("eq3.csv")},
                 dir.file("out.txt"));

  XKeys x;
  ASSERT_TRUE(x.valid());
  const Window window = x.find("ergon-visual: " + name, 20000);
  ASSERT_NE(window, 0u) << vis.output();
  const auto [width, height] = x.size(window);
  ASSERT_GT(width, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the slider is drawn

  // The tube runs along y = 0.06 of the height from the bottom, x = 0.45 .. 0.95 of the width
  // (replay_session.cpp); its end caps (0.01 of the width) take a little of each end, so a
  // click at fraction s of the tube shows about s of the file's 20 s, within 1 s.
  const int y = height - 1 - static_cast<int>(std::lround(0.06 * height));
  const double fractions[] = {0.3, 0.7};
  for (double s : fractions) {
    x.click(window, static_cast<int>(std::lround((0.45 + 0.5 * s) * width)), y);
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  const std::vector<SliderLine> lines = waitForSliderLines(vis, 2);
  ASSERT_EQ(lines.size(), 2u) << vis.output();

  for (std::size_t i = 0; i < lines.size(); ++i) {
    const SliderLine& shown = lines[i];
    const double span = times.back() - times.front();
    EXPECT_NEAR(shown.t, fractions[i] * span, 1.0) << "click " << i;
    // The rows around the time and the linear interpolation between them.
    const auto after = static_cast<std::size_t>(std::floor(shown.t / kRowStep)) + 1;
    ASSERT_LT(after, times.size());
    const std::size_t before = after - 1;
    EXPECT_EQ(shown.row, static_cast<int>(before) + 1);  // 1-based
    const double w = (shown.t - times[before]) / (times[after] - times[before]);
    for (std::size_t j = 0; j < 3; ++j) {
      const double expected = rows[before][j] + w * (rows[after][j] - rows[before][j]);
      EXPECT_NEAR(shown.joints[j], expected, 1e-12 * (1.0 + std::abs(expected)))
          << "click " << i << ", joint " << j + 1 << " at t = " << shown.t;
    }
  }
  EXPECT_LT(lines[0].t, lines[1].t);

  x.press(window, "q");
  EXPECT_EQ(vis.wait(10000), 0) << vis.output();
}

}  // namespace
}  // namespace ergon::visual::test
