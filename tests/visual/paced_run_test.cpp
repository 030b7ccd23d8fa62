// Pacing of coupled runs (sim::pacedExchange, ergon run --speed): a paced run of the robot
// takes its model time divided by the speed in wall time, within 10 %. A behaviour test (the
// run must be watchable), not a performance assertion: the run alone takes far less.

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "ergon/dae/model_build.h"
#include "ergon/sim/paced_exchange.h"
#include "ergon/sim/simulation.h"
#include "visual_test_util.h"
#include "x_keys.h"

namespace ergon::visual::test {
namespace {

using Clock = std::chrono::steady_clock;

const std::string kRobot = repositoryDir() + "/models/robot-rrp/robot.bgm";

// A peer that answers at once (the tip at the origin) and records the model time and the
// wall time of each exchange.
class RecordingPeer : public sim::Exchange {
 public:
  bool begin(const dae::IpcBlock& block, std::string&) override {
    returns_ = block.returnNames.size();
    return true;
  }
  bool exchange(double t, const std::vector<double>&, std::vector<double>& received,
                std::string&) override {
    times.push_back(t);
    walls.push_back(Clock::now());
    received.assign(returns_, 0.0);
    return true;
  }
  void end() override {}
  std::vector<double> times;             ///< [s] model time of each exchange
  std::vector<Clock::time_point> walls;  ///< wall time of each exchange

 private:
  std::size_t returns_ = 0;
};

// Wall times [s] of a paced run: around the whole of simulate(), and from the first exchange
// to the last (what the pacing sets; the first sample needs the model's start-up first).
struct Walls {
  double run = 0.0;
  double exchanges = 0.0;
};

// A run of the robot to `tEnd` [s] paced at `speed`, checking that every exchange came no
// earlier than its time was due.
Walls pacedRun(double tEnd, double speed) {
  dae::BuiltModel model = dae::buildModel(kRobot);
  sim::RunRequest request = sim::defaultRequest(model);
  request.solver.tEnd = tEnd;
  auto peer = std::make_shared<RecordingPeer>();
  request.exchanges["visual"] = sim::pacedExchange(peer, speed);
  const auto start = Clock::now();
  const sim::SimulationResult r = sim::simulate(model, request);
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  EXPECT_EQ(r.run.status, solver::RunStatus::Finished) << r.run.message;
  EXPECT_EQ(peer->times.size(), r.table.rows.size());
  for (std::size_t k = 1; k < peer->times.size(); ++k) {
    const double due = (peer->times[k] - peer->times[0]) / speed;
    const double at = std::chrono::duration<double>(peer->walls[k] - peer->walls[0]).count();
    EXPECT_GE(at, due - 1e-3) << "exchange " << k << " at t = " << peer->times[k];
  }
  Walls walls;
  walls.run = wall;
  if (!peer->walls.empty())
    walls.exchanges =
        std::chrono::duration<double>(peer->walls.back() - peer->walls.front()).count();
  return walls;
}

TEST(PacedRun, RealTimeTakesTheModelTime) {
  const Walls wall = pacedRun(1.5, 1.0);
  std::cout << "[ info ] 1.5 s of model time paced at 1x: " << wall.run
            << " s of wall time (first to last exchange " << wall.exchanges << " s)\n";
  EXPECT_NEAR(wall.run, 1.5, 0.15);
  EXPECT_NEAR(wall.exchanges, 1.5, 0.15);
}

// At 2x the exchanges span half the model time; the run around them also holds the model's
// start-up before the first sample, so it is bounded below only.
TEST(PacedRun, TwiceAsFastTakesHalfTheModelTime) {
  const Walls wall = pacedRun(1.5, 2.0);
  std::cout << "[ info ] 1.5 s of model time paced at 2x: " << wall.run
            << " s of wall time (first to last exchange " << wall.exchanges << " s)\n";
  EXPECT_NEAR(wall.exchanges, 0.75, 0.075);
  EXPECT_GE(wall.run, 0.75 * 0.9);
}

TEST(PacedRun, SpeedZeroIsThePeerItself) {
  auto peer = std::make_shared<RecordingPeer>();
  EXPECT_EQ(sim::pacedExchange(peer, 0.0), peer);
  EXPECT_NE(sim::pacedExchange(peer, 1.0), peer);
}

// ergon run --visual --speed 1 with the real ergon-visual (off screen): at least the paced
// time; the start of the visualizer and the build come on top, so no upper bound here.
TEST(PacedRun, ErgonRunSpeedPacesTheCoupledRun) {
  ScratchDir dir("paced");
  const std::string command = std::string(ERGON_BIN_DIR) + "/ergon run " + kRobot +
                              " --t-end 1.5 --visual --offscreen --speed 1 -q -o " +
                              dir.file("run.csv") + " 2> " + dir.file("stderr.txt");
  const auto start = Clock::now();
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  std::cout << "[ info ] ergon run --visual --offscreen --speed 1 --t-end 1.5: " << wall
            << " s of wall time\n";
  EXPECT_GE(wall, 1.5 * 0.9);
}

// With a window (a display, no --offscreen) ergon run paces in real time by default. The
// window stays open after the run (it is the user's): the test closes it with `q`.
TEST(PacedRun, WithAWindowErgonRunIsRealTimeByDefault) {
  if (!displayAvailable()) GTEST_SKIP() << "no X display (run under xvfb-run -a)";
  ScratchDir dir("paced-window");
  const std::string command = std::string(ERGON_BIN_DIR) + "/ergon run " + kRobot +
                              " --t-end 1.5 --visual -q -o " + dir.file("run.csv") + " 2> " +
                              dir.file("stderr.txt");
  const auto start = Clock::now();
  const int status = std::system(command.c_str());
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  // Close the window the run left open.
  XKeys keys;
  const Window window = keys.valid() ? keys.find("ergon-visual: ", 10000) : 0;
  if (window != 0) keys.press(window, "q");
  ASSERT_EQ(status, 0) << command;
  EXPECT_NE(window, 0u) << "no ergon-visual window";
  std::cout << "[ info ] ergon run --visual (window) --t-end 1.5: " << wall << " s of wall time\n";
  EXPECT_GE(wall, 1.5 * 0.9);
}

}  // namespace
}  // namespace ergon::visual::test
