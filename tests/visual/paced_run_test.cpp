// Pacing of coupled runs (sim::pacedExchange, ergon run --speed): a paced run of the robot
// takes its model time divided by the speed in wall time, within 10 %. A behaviour test (the
// run must be watchable), not a performance assertion: the run alone takes far less.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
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

// A peer that answers at once (the tip at the origin), the first time after `firstDelay`
// [s] (a visualizer reading its meshes) and at the first exchange with t >= stallAt [s] after
// `stall` [s] (a slow frame), and records the model time and the wall time of each answer.
class RecordingPeer : public sim::Exchange {
 public:
  explicit RecordingPeer(double firstDelay = 0.0, double stallAt = -1.0, double stall = 0.0)
      : firstDelay_(firstDelay), stallAt_(stallAt), stall_(stall) {}
  bool begin(const dae::IpcBlock& block, std::string&) override {
    returns_ = block.returnNames.size();
    return true;
  }
  bool exchange(double t, const std::vector<double>&, std::vector<double>& received,
                std::string&) override {
    if (times.empty()) std::this_thread::sleep_for(std::chrono::duration<double>(firstDelay_));
    if (stallAt_ >= 0.0 && t >= stallAt_) {
      std::this_thread::sleep_for(std::chrono::duration<double>(stall_));
      stallAt_ = -1.0;
      stalled = times.size();
    }
    times.push_back(t);
    walls.push_back(Clock::now());
    received.assign(returns_, 0.0);
    return true;
  }
  void end() override {}
  std::vector<double> times;             ///< [s] model time of each exchange
  std::vector<Clock::time_point> walls;  ///< wall time of each exchange
  std::size_t stalled = 0;               ///< the exchange that stalled

 private:
  double firstDelay_;  ///< [s]
  double stallAt_;     ///< [s] model time of the stall (< 0: none, or done)
  double stall_;       ///< [s]
  std::size_t returns_ = 0;
};

// Wall times [s] of a paced run: around the whole of simulate(), from the first exchange to
// the last (what the pacing sets; the first sample needs the model's start-up first), and
// from the stalled exchange (if any) to the last.
struct Walls {
  double run = 0.0;
  double exchanges = 0.0;
  double afterStall = 0.0;
  double modelAfterStall = 0.0;  ///< [s] model time from the stalled exchange to the last
};

// A run of the robot to `tEnd` [s] paced at `speed`, checking that every exchange came no
// earlier than its time was due.
Walls pacedRun(double tEnd, double speed, double firstDelay = 0.0, double stallAt = -1.0,
               double stall = 0.0) {
  dae::BuiltModel model = dae::buildModel(kRobot);
  sim::RunRequest request = sim::defaultRequest(model);
  request.solver.tEnd = tEnd;
  auto peer = std::make_shared<RecordingPeer>(firstDelay, stallAt, stall);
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
  if (peer->stalled > 0) {
    walls.afterStall =
        std::chrono::duration<double>(peer->walls.back() - peer->walls[peer->stalled]).count();
    walls.modelAfterStall = peer->times.back() - peer->times[peer->stalled];
  }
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

// A peer whose first answer takes 0.5 s (the meshes read as the first frame is made): the
// clock starts at that answer, so the rest is paced from there and is not hurried to catch up.
TEST(PacedRun, ASlowFirstFrameDoesNotHurryTheRest) {
  const Walls wall = pacedRun(1.5, 1.0, 0.5);
  std::cout << "[ info ] 1.5 s of model time paced at 1x after a 0.5 s first frame: first to "
               "last exchange "
            << wall.exchanges << " s\n";
  EXPECT_NEAR(wall.exchanges, 1.5, 0.15);
}

// A peer that stalls 0.4 s at t = 0.5 s: the exchanges after the stall are paced from it (the
// run takes the model time and the stall), not hurried to make up for it.
TEST(PacedRun, AStalledPeerIsNotHurriedAfterwards) {
  const Walls wall = pacedRun(1.5, 1.0, 0.0, 0.5, 0.4);
  std::cout << "[ info ] 1.5 s of model time paced at 1x with a 0.4 s stall at 0.5 s: first to "
               "last exchange "
            << wall.exchanges << " s, from the stall on " << wall.afterStall << " s for "
            << wall.modelAfterStall << " s of model time\n";
  ASSERT_GT(wall.modelAfterStall, 0.9);
  EXPECT_NEAR(wall.afterStall, wall.modelAfterStall, 0.1 * wall.modelAfterStall);
  EXPECT_NEAR(wall.exchanges, 1.5 + 0.4, 0.15);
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

// The same end to end, within 10 %: ergon-visual writes snapshots at the first steps with
// t >= 0.2, 0.5 and 4.5 s; paced at 1x the last two are written 4 s of wall time apart (the
// first one makes the renderer's context and shaders, so it comes late and is not compared;
// a snapshot's own rendering, up to a few tenths of a second on a loaded machine, is a stall
// of the peer that the pacing either catches up or is moved on by: PacedExchange::kStall).
TEST(PacedRun, ErgonRunSnapshotsComeTheirModelTimeApart) {
  if (!displayAvailable()) GTEST_SKIP() << "no X display (run under xvfb-run -a)";
  ScratchDir dir("paced-snapshots");
  const std::string command = std::string(ERGON_BIN_DIR) + "/ergon run " + kRobot +
                              " --t-end 4.6 --visual --offscreen --speed 1 --snapshot " +
                              dir.file("s-{i}.png") + " --snapshot-at 0.2,0.5,4.5 -q -o " +
                              dir.file("run.csv") + " 2> " + dir.file("stderr.txt");
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  namespace fs = std::filesystem;
  const fs::path shown = fs::path(dir.file("run.csv")).parent_path();
  std::vector<fs::path> shots;
  for (const auto& entry : fs::directory_iterator(shown))
    if (entry.path().extension() == ".png") shots.push_back(entry.path());
  ASSERT_EQ(shots.size(), 3u) << "snapshots in " << shown;
  std::sort(shots.begin(), shots.end());
  const double apart =
      std::chrono::duration<double>(fs::last_write_time(shots[2]) - fs::last_write_time(shots[1]))
          .count();
  std::cout << "[ info ] snapshots at t = 0.5 s and 4.5 s paced at 1x: " << apart
            << " s of wall time apart\n";
  EXPECT_NEAR(apart, 4.0, 0.4);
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
