// ergon-visual coupled to an ipc::SimulationEndpoint (the test is the simulation): the tip
// along the paper's trajectory (Eq. 3, 2001 exchanges) against Eq. 2, a killed visualizer,
// a refused handshake, the limit warning, snapshots at requested times, the power view's
// efforts sent beside the joints (docs/protocol.md, "Further values").

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "ergon/ipc/simulation_endpoint.h"
#include "visual_test_util.h"

namespace ergon::visual::test {
namespace {

using namespace std::chrono_literals;
using ipc::SimulationEndpoint;
using ipc::StatusCode;

// The visualizer's arguments for a coupled run with `dir`, plus `more`.
std::vector<std::string> coupledArgs(const std::string& dir, std::vector<std::string> more = {}) {
  std::vector<std::string> args{robotScript(), "--mesh-root", repositoryDir(),
                                "--offscreen", "--pipe",      dir};
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

// Opens the session and shakes hands for the RRP robot.
void startSession(SimulationEndpoint& sim) {
  ipc::Status s = sim.open(10s);
  ASSERT_TRUE(s.ok()) << s.message();
  s = sim.handshake({"theta1", "theta2", "d3"}, {"px", "py", "pz"}, 5s);
  ASSERT_TRUE(s.ok()) << s.message();
}

TEST(Coupling, TipAlongTheTrajectoryMatchesEq2) {
  ScratchDir dir("traj");
  SimulationEndpoint sim;
  Visualizer vis(coupledArgs(sim.directory()), dir.file("out.txt"));
  startSession(sim);

  // 2001 exchanges, t = 0 .. 10 s; every tip against Eq. 2.
  constexpr int kSteps = 2001;
  std::vector<double> tip;
  double worst = 0.0;
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < kSteps; ++k) {
    const double t = 10.0 * k / (kSteps - 1);
    const std::vector<double> q = trajectoryEq3(t);
    const ipc::Status s = sim.exchange(t, q, tip, 2000ms);
    ASSERT_TRUE(s.ok()) << "k = " << k << ": " << s.message() << "\n" << vis.output();
    ASSERT_EQ(tip.size(), 3u);
    const Eigen::Vector3d expected = tipEq2(q[0], q[1], q[2]);
    const double error = (Eigen::Vector3d(tip[0], tip[1], tip[2]) - expected).norm();
    worst = std::max(worst, error);
    ASSERT_LT(error, 1e-9) << "t = " << t;
  }
  const double us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count() /
      kSteps;
  std::cout << "[ info ] " << kSteps << " exchanges, " << us << " us each, worst tip error "
            << worst << " m\n";

  // Goodbye: the visualizer says "disconnected" and exits 0; no limit warning on the way.
  EXPECT_TRUE(sim.goodbye(1s).ok());
  EXPECT_EQ(vis.wait(10000), 0) << vis.output();
  EXPECT_NE(vis.output().find("disconnected"), std::string::npos) << vis.output();
  EXPECT_EQ(vis.output().find("outside its limits"), std::string::npos) << vis.output();
}

TEST(Coupling, InteractiveWindowAnswersBetweenFramesAndStaysAfterGoodbye) {
  if (!displayAvailable()) GTEST_SKIP() << "no X display (run under xvfb-run -a)";
  ScratchDir dir("interactive");
  SimulationEndpoint sim;
  Visualizer vis({robotScript(), "--mesh-root", repositoryDir(), "--pipe", sim.directory()},
                 dir.file("out.txt"));
  startSession(sim);
  constexpr int kSteps = 2001;
  std::vector<double> tip;
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < kSteps; ++k) {
    const double t = 10.0 * k / (kSteps - 1);
    const std::vector<double> q = trajectoryEq3(t);
    ASSERT_TRUE(sim.exchange(t, q, tip, 2000ms).ok()) << "k = " << k << "\n" << vis.output();
    ASSERT_LT((Eigen::Vector3d(tip[0], tip[1], tip[2]) - tipEq2(q[0], q[1], q[2])).norm(), 1e-9);
  }
  const double us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count() /
      kSteps;
  std::cout << "[ info ] interactive: " << kSteps << " exchanges, " << us << " us each\n";
  EXPECT_TRUE(sim.goodbye(1s).ok());
  // The window stays open after the goodbye.
  EXPECT_EQ(vis.wait(500), -1) << vis.output();
  EXPECT_NE(vis.output().find("disconnected"), std::string::npos) << vis.output();
}

TEST(Coupling, KilledVisualizerIsPeerGoneWithoutHanging) {
  ScratchDir dir("kill");
  SimulationEndpoint sim;
  Visualizer vis(coupledArgs(sim.directory()), dir.file("out.txt"));
  startSession(sim);
  std::vector<double> tip;
  for (int k = 0; k < 100; ++k)
    ASSERT_TRUE(sim.exchange(0.005 * k, trajectoryEq3(0.005 * k), tip, 2000ms).ok());

  // Killed mid-run: the next exchange fails at once with PeerGone, later ones NotConnected.
  vis.kill();
  const auto start = std::chrono::steady_clock::now();
  const ipc::Status s = sim.exchange(0.5, trajectoryEq3(0.5), tip, 2000ms);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(s.code(), StatusCode::PeerGone) << ipc::toString(s.code()) << ": " << s.message();
  EXPECT_NE(s.message().find("t = 0.5"), std::string::npos) << s.message();
  EXPECT_LT(ms, 1000.0);
  std::cout << "[ info ] after the kill: '" << s.message() << "' in " << ms << " ms\n";
  EXPECT_EQ(sim.exchange(0.505, trajectoryEq3(0.505), tip, 2000ms).code(),
            StatusCode::NotConnected);
}

TEST(Coupling, SimulationGoneMakesTheVisualizerExit0) {
  ScratchDir dir("simgone");
  auto sim = std::make_unique<SimulationEndpoint>();
  Visualizer vis(coupledArgs(sim->directory()), dir.file("out.txt"));
  startSession(*sim);
  std::vector<double> tip;
  ASSERT_TRUE(sim->exchange(0.0, {0, 0, 0}, tip, 2000ms).ok());
  sim.reset();  // closes the pipes without BYE
  EXPECT_EQ(vis.wait(10000), 0) << vis.output();
  EXPECT_NE(vis.output().find("disconnected"), std::string::npos) << vis.output();
}

TEST(Coupling, AJointTheScriptDoesNotKnowIsUnsupported) {
  ScratchDir dir("refuse");
  SimulationEndpoint sim;
  Visualizer vis(coupledArgs(sim.directory()), dir.file("out.txt"));
  ASSERT_TRUE(sim.open(10s).ok());
  const ipc::Status s = sim.handshake({"theta1", "q2"}, {"px", "py", "pz"}, 5s);
  EXPECT_EQ(s.code(), StatusCode::PeerError) << s.message();
  EXPECT_NE(s.message().find("unsupported"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("no joint 'q2'"), std::string::npos) << s.message();
}

// The joints of HELLO are matched by name, not by position: the values sent as d3, theta1,
// theta2 give the tip of Eq. 2 at (theta1, theta2, d3).
TEST(Coupling, JointsAreMatchedByName) {
  ScratchDir dir("names");
  SimulationEndpoint sim;
  Visualizer vis(coupledArgs(sim.directory()), dir.file("out.txt"));
  ASSERT_TRUE(sim.open(10s).ok());
  ASSERT_TRUE(sim.handshake({"d3", "theta1", "theta2"}, {"pz", "px", "py"}, 5s).ok());
  std::vector<double> tip;
  for (int k = 0; k < 50; ++k) {
    const double t = 0.2 * k;
    const std::vector<double> q = trajectoryEq3(t);  // theta1, theta2, d3
    ASSERT_TRUE(sim.exchange(t, {q[2], q[0], q[1]}, tip, 2000ms).ok()) << vis.output();
    const Eigen::Vector3d expected = tipEq2(q[0], q[1], q[2]);
    ASSERT_NEAR(tip[0], expected.z(), 1e-9) << "t = " << t;
    ASSERT_NEAR(tip[1], expected.x(), 1e-9) << "t = " << t;
    ASSERT_NEAR(tip[2], expected.y(), 1e-9) << "t = " << t;
  }
  EXPECT_TRUE(sim.goodbye(1s).ok());
  EXPECT_EQ(vis.wait(10000), 0) << vis.output();
}

// A script joint the simulation does not send stays at 0 (its home value), with a note.
TEST(Coupling, AJointNotSentStaysAtHome) {
  ScratchDir dir("subset");
  SimulationEndpoint sim;
  Visualizer vis(coupledArgs(sim.directory()), dir.file("out.txt"));
  ASSERT_TRUE(sim.open(10s).ok());
  ASSERT_TRUE(sim.handshake({"theta1", "d3"}, {"px", "py", "pz"}, 5s).ok());
  std::vector<double> tip;
  ASSERT_TRUE(sim.exchange(0.0, {0.7, 0.15}, tip, 2000ms).ok()) << vis.output();
  const Eigen::Vector3d expected = tipEq2(0.7, 0.0, 0.15);
  EXPECT_NEAR((Eigen::Vector3d(tip[0], tip[1], tip[2]) - expected).norm(), 0.0, 1e-9);
  EXPECT_TRUE(sim.goodbye(1s).ok());
  EXPECT_EQ(vis.wait(10000), 0) << vis.output();
  EXPECT_NE(vis.output().find("does not send joint 2 'theta2'; it stays at 0"), std::string::npos)
      << vis.output();
}

TEST(Coupling, UnknownReturnedValueIsRefused) {
  ScratchDir dir("refuse2");
  SimulationEndpoint sim;
  Visualizer vis(coupledArgs(sim.directory()), dir.file("out.txt"));
  ASSERT_TRUE(sim.open(10s).ok());
  const ipc::Status s = sim.handshake({"theta1", "theta2", "d3"}, {"px", "roll"}, 5s);
  EXPECT_EQ(s.code(), StatusCode::PeerError) << s.message();
  EXPECT_NE(s.message().find("roll"), std::string::npos) << s.message();
}

TEST(Coupling, JointOutsideItsLimitsIsNamedOnce) {
  ScratchDir dir("limits");
  SimulationEndpoint sim;
  Visualizer vis(coupledArgs(sim.directory()), dir.file("out.txt"));
  startSession(sim);
  std::vector<double> tip;
  // d3 beyond its 0.2 m limit for 10 steps; the tip is still computed.
  for (int k = 0; k < 10; ++k) {
    ASSERT_TRUE(sim.exchange(0.01 * k, {0, 0, 0.3}, tip, 2000ms).ok());
    EXPECT_NEAR(tip[1], 0.5, 1e-12);
  }
  ASSERT_TRUE(sim.exchange(0.1, {0, 0, 0}, tip, 2000ms).ok());
  EXPECT_TRUE(sim.goodbye(1s).ok());
  ASSERT_EQ(vis.wait(10000), 0) << vis.output();
  const std::string out = vis.output();
  const std::string warning = "joint 3 'd3' = 0.3 m is outside its limits [-0.2, 0.2]";
  const std::size_t first = out.find(warning);
  EXPECT_NE(first, std::string::npos) << out;
  EXPECT_EQ(out.find("outside its limits", first + warning.size()), std::string::npos) << out;
  EXPECT_NE(out.find("'d3' is back within its limits"), std::string::npos) << out;
}

// The returned value "limits": how many joints are outside their limits at each step, so
// that a run can record them as a column; a summary on stderr at the end.
TEST(Coupling, LimitsIsAReturnedValue) {
  ScratchDir dir("limits-returned");
  SimulationEndpoint sim;
  Visualizer vis(coupledArgs(sim.directory()), dir.file("out.txt"));
  ASSERT_TRUE(sim.open(10s).ok());
  ASSERT_TRUE(sim.handshake({"theta1", "theta2", "d3"}, {"px", "py", "pz", "limits"}, 5s).ok());
  std::vector<double> tip;
  // Within, d3 outside, theta2 and d3 outside, on the limits exactly, within again.
  const std::vector<std::pair<std::vector<double>, double>> cases{
      {{0, 0, 0}, 0}, {{0, 0, 0.3}, 1}, {{0, 2, 0.3}, 2}, {{0, kPi / 2, 0.2}, 0}, {{0, 0, 0}, 0}};
  for (std::size_t k = 0; k < cases.size(); ++k) {
    ASSERT_TRUE(sim.exchange(0.1 * k, cases[k].first, tip, 2000ms).ok()) << vis.output();
    ASSERT_EQ(tip.size(), 4u);
    EXPECT_EQ(tip[3], cases[k].second) << "step " << k;
    const std::vector<double>& q = cases[k].first;
    EXPECT_NEAR((Eigen::Vector3d(tip[0], tip[1], tip[2]) - tipEq2(q[0], q[1], q[2])).norm(), 0.0,
                1e-9);
  }
  EXPECT_TRUE(sim.goodbye(1s).ok());
  ASSERT_EQ(vis.wait(10000), 0) << vis.output();
  EXPECT_NE(vis.output().find("2 of 5 steps had a joint out of its limits"), std::string::npos)
      << vis.output();
}

TEST(Coupling, SnapshotsAtRequestedTimes) {
  if (!displayAvailable()) GTEST_SKIP() << "no X display (run under xvfb-run -a)";
  ScratchDir dir("snapat");
  SimulationEndpoint sim;
  const std::string pattern = dir.file("at-{t}.png");
  Visualizer vis(coupledArgs(sim.directory(), {"--snapshot", pattern, "--snapshot-at", "0.5,2"}),
                 dir.file("out.txt"));
  startSession(sim);
  std::vector<double> tip;
  for (int k = 0; k <= 400; ++k) {
    const double t = 0.005 * k;
    ASSERT_TRUE(sim.exchange(t, trajectoryEq3(t), tip, 2000ms).ok()) << vis.output();
  }
  EXPECT_TRUE(sim.goodbye(1s).ok());
  ASSERT_EQ(vis.wait(20000), 0) << vis.output();
  std::cout << "[ info ] " << vis.output();
  EXPECT_TRUE(std::filesystem::exists(dir.file("at-0.5.png"))) << vis.output();
  EXPECT_TRUE(std::filesystem::exists(dir.file("at-2.png"))) << vis.output();
}

// The power view: efforts sent among the joints, in any order, by name. The joints still give
// Eq. 2's tip; the power printed at the snapshot is each effort times the joint's backward
// difference quotient, computed here from the values sent; the colour bar's range is the
// largest |power| up to then.
TEST(Coupling, PowerViewTakesTheEffortsByNameBesideTheJoints) {
  if (!displayAvailable()) GTEST_SKIP() << "no X display (run under xvfb-run -a)";
  ScratchDir dir("power");
  SimulationEndpoint sim;
  Visualizer vis(coupledArgs(sim.directory(), {"--power", "tau1,tau2,F3", "--snapshot",
                                               dir.file("p.png"), "--snapshot-at", "0.5"}),
                 dir.file("out.txt"));
  ASSERT_TRUE(sim.open(10s).ok());
  const ipc::Status hello =
      sim.handshake({"tau2", "theta1", "F3", "theta2", "d3", "tau1"}, {"px", "py", "pz"}, 5s);
  ASSERT_TRUE(hello.ok()) << hello.message() << "\n" << vis.output();
  // Efforts [N m, N m, N] that change with time, so that the products are not the rates'.
  const auto effort = [](int j, double t) { return (j + 1.0) * (1.0 + t) * (j == 1 ? -1 : 1); };
  // The snapshot mid-run (its rendering delays the next reply, not the goodbye).
  std::vector<double> tip, power(3, 0.0), expected, previous = trajectoryEq3(0.0);
  double largest = 0.0, largestThen = 0.0, lastT = 0.0;
  for (int k = 0; k <= 100; ++k) {
    const double t = 0.01 * k;
    const std::vector<double> q = trajectoryEq3(t);
    const std::vector<double> sent = {effort(1, t), q[0], effort(2, t), q[1], q[2], effort(0, t)};
    ASSERT_TRUE(sim.exchange(t, sent, tip, 2000ms).ok()) << "k = " << k << "\n" << vis.output();
    ASSERT_LT((Eigen::Vector3d(tip[0], tip[1], tip[2]) - tipEq2(q[0], q[1], q[2])).norm(), 1e-9);
    for (int j = 0; j < 3 && k > 0; ++j) {
      power[j] = effort(j, t) * (q[j] - previous[j]) / (t - lastT);
      largest = std::max(largest, std::abs(power[j]));
    }
    if (k == 50) {
      expected = power;
      largestThen = largest;
    }
    previous = q;
    lastT = t;
  }
  EXPECT_TRUE(sim.goodbye(1s).ok());
  EXPECT_EQ(vis.wait(20000), 0) << vis.output();
  const std::vector<double> shown = printedPower(vis.output(), "0.5", {"tau1", "tau2", "F3"});
  ASSERT_EQ(shown.size(), 4u) << vis.output();
  for (int j = 0; j < 3; ++j)
    EXPECT_NEAR(shown[j], expected[j], 1e-12 * std::abs(expected[j])) << "joint " << j + 1;
  EXPECT_NEAR(shown[3], largestThen, 1e-5 * largestThen) << vis.output();  // to 6 digits
  EXPECT_TRUE(std::filesystem::exists(dir.file("p.png"))) << vis.output();
}

// A power name HELLO does not have refuses the handshake, naming it and HELLO's names.
TEST(Coupling, APowerNameHelloLacksIsUnsupported) {
  ScratchDir dir("power-refuse");
  SimulationEndpoint sim;
  Visualizer vis(coupledArgs(sim.directory(), {"--power", "tau1,tau2,F3"}), dir.file("out.txt"));
  ASSERT_TRUE(sim.open(10s).ok());
  const ipc::Status s =
      sim.handshake({"theta1", "theta2", "d3", "tau1", "tau2"}, {"px", "py", "pz"}, 5s);
  EXPECT_EQ(s.code(), StatusCode::PeerError) << s.message();
  EXPECT_NE(s.message().find("unsupported: --power: the simulation sends no value 'F3' (its "
                             "HELLO names theta1, theta2, d3, tau1, tau2)"),
            std::string::npos)
      << s.message();
}

// The window shows the power view while it answers (the colours, the power under the
// headline) and stays after the goodbye.
TEST(Coupling, InteractiveWindowShowsThePowerView) {
  if (!displayAvailable()) GTEST_SKIP() << "no X display (run under xvfb-run -a)";
  ScratchDir dir("power-window");
  SimulationEndpoint sim;
  Visualizer vis({robotScript(), "--mesh-root", repositoryDir(), "--pipe", sim.directory(),
                  "--power", "tau1,tau2,F3", "--power-rates", "w1,w2,v3"},
                 dir.file("out.txt"));
  ASSERT_TRUE(sim.open(10s).ok());
  ASSERT_TRUE(sim.handshake({"theta1", "theta2", "d3", "tau1", "tau2", "F3", "w1", "w2", "v3"},
                            {"px", "py", "pz"}, 5s)
                  .ok())
      << vis.output();
  std::vector<double> tip;
  for (int k = 0; k <= 200; ++k) {
    const double t = 0.01 * k;
    std::vector<double> sent = trajectoryEq3(t);
    sent.insert(sent.end(), {0.5, -0.2, 1.0, 0.1 * t, 0.2, -0.3});
    ASSERT_TRUE(sim.exchange(t, sent, tip, 2000ms).ok()) << "k = " << k << "\n" << vis.output();
  }
  EXPECT_TRUE(sim.goodbye(1s).ok());
  EXPECT_EQ(vis.wait(500), -1) << vis.output();
  EXPECT_NE(vis.output().find("disconnected"), std::string::npos) << vis.output();
  EXPECT_EQ(vis.output().find("ergon-visual:"), std::string::npos) << vis.output();
}

}  // namespace
}  // namespace ergon::visual::test
