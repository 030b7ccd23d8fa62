// The viewer's keys checked by use: key presses sent to ergon-visual's window as X delivers
// them (KeyPress, then the character) in the interactive window and in a replay. Each key
// acts once: `t` shows the tip trail and `t` again hides it (it used to toggle twice per
// press, doing nothing), `c` clears it, also in a replay; `q` quits.

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <iomanip>
#include <string>
#include <thread>
#include <vector>

#include "visual_test_util.h"
#include "x_keys.h"

namespace ergon::visual::test {
namespace {

// Presses t, t, c and q in the window `name` of `vis`; each must act once.
void pressTrailKeys(Visualizer& vis, const std::string& name) {
  XKeys keys;
  ASSERT_TRUE(keys.valid());
  const Window window = keys.find("ergon-visual: " + name, 20000);
  ASSERT_NE(window, 0u) << vis.output();
  keys.press(window, "t");
  ASSERT_TRUE(waitForOutput(vis, "tip trail shown", 1)) << vis.output();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // a second toggle would be in
  EXPECT_EQ(occurrences(vis.output(), "tip trail hidden"), 0) << vis.output();
  keys.press(window, "t");
  ASSERT_TRUE(waitForOutput(vis, "tip trail hidden", 1)) << vis.output();
  keys.press(window, "c");
  ASSERT_TRUE(waitForOutput(vis, "tip trail cleared", 1)) << vis.output();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(occurrences(vis.output(), "tip trail shown"), 1) << vis.output();
  EXPECT_EQ(occurrences(vis.output(), "tip trail hidden"), 1) << vis.output();
  EXPECT_EQ(occurrences(vis.output(), "tip trail cleared"), 1) << vis.output();
  keys.press(window, "q");
  EXPECT_EQ(vis.wait(10000), 0) << vis.output();
}

TEST(WindowKeys, TrailKeysActOnceInTheWindow) {
  if (!displayAvailable()) GTEST_SKIP() << "no X display (run under xvfb-run -a)";
  ScratchDir dir("keys");
  const std::string name = "keys-window-" + std::to_string(::getpid());
  Visualizer vis({writePrimitiveScript(dir, name), "--mesh-root", dir.file("")},
                 dir.file("out.txt"));
  pressTrailKeys(vis, name);
}

TEST(WindowKeys, TrailKeysActOnceInAReplay) {
  if (!displayAvailable()) GTEST_SKIP() << "no X display (run under xvfb-run -a)";
  ScratchDir dir("keys-replay");
  {
    std::ofstream out(dir.file("eq3.csv"));
    out << "t,theta1,theta2,d3\n" << std::setprecision(17);
    for (int k = 0; k <= 2000; ++k) {
      const std::vector<double> q = trajectoryEq3(k / 100.0);
      out << k / 100.0 << "," << q[0] << "," << q[1] << "," << q[2] << "\n";
    }
  }
  const std::string name = "keys-replay-" + std::to_string(::getpid());
  Visualizer vis({writePrimitiveScript(dir, name), "--mesh-root", dir.file(""), "--replay",
                  dir.file("eq3.csv")},
                 dir.file("out.txt"));
  pressTrailKeys(vis, name);
}

}  // namespace
}  // namespace ergon::visual::test
