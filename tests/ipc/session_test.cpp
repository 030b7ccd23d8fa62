// Whole sessions: simulation and visualizer in two threads and in two processes.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include "ergon/ipc/simulation_endpoint.h"
#include "ergon/ipc/visual_endpoint.h"
#include "ipc_test_util.h"
#include "session_test_util.h"

namespace ergon::ipc {
namespace {

using namespace std::chrono_literals;
using test::armTip;
using test::TempDir;

// Runs `steps` exchanges of a simulation whose visualizer is already started; checks each reply.
void runSimulation(SimulationEndpoint& sim, int steps) {
  Status s = sim.open(5s);
  ASSERT_TRUE(s.ok()) << s.message();
  s = sim.handshake({"q1", "q2"}, {"px", "py", "pz"}, 5s);
  ASSERT_TRUE(s.ok()) << s.message();
  std::vector<double> q(2), reply;
  for (int k = 0; k < steps; ++k) {
    double t = 0.001 * k;
    q[0] = std::sin(3 * t) + 1e-17 * k;
    q[1] = 0.3 * std::cos(7 * t);
    s = sim.exchange(t, q, reply, 2s);
    ASSERT_TRUE(s.ok()) << "step " << k << ": " << s.message();
    // Numbers cross the pipe exactly, so both sides compute the same bits.
    ASSERT_EQ(reply, armTip(q)) << "step " << k;
  }
  std::string dir = sim.directory();
  s = sim.goodbye(2s);
  EXPECT_TRUE(s.ok()) << s.message();
  struct stat st {};
  EXPECT_NE(lstat(dir.c_str(), &st), 0) << "directory left behind";
}

TEST(Session, TwoThreads) {
  TempDir base;
  SimulationEndpoint sim(base.path());
  int visualExit = -1;
  std::thread visual([&] { visualExit = test::runVisualizer(sim.directory(), 5s); });
  runSimulation(sim, 2000);
  visual.join();
  EXPECT_EQ(visualExit, test::kVisualOk);
}

TEST(Session, TwoProcesses) {
  TempDir base;
  SimulationEndpoint sim(base.path());
  std::string dir = sim.directory();
  test::Child visual([&] { _exit(test::runVisualizer(dir, 5s)); });
  runSimulation(sim, 2000);
  EXPECT_EQ(visual.wait(), test::kVisualOk);
}

TEST(Session, VisualizerStartedBeforeTheSimulationListensForIt) {
  // The visualizer connects first; the simulation opens later.
  TempDir base;
  SimulationEndpoint sim(base.path());
  int visualExit = -1;
  std::thread visual([&] { visualExit = test::runVisualizer(sim.directory(), 5s); });
  std::this_thread::sleep_for(100ms);
  runSimulation(sim, 10);
  visual.join();
  EXPECT_EQ(visualExit, test::kVisualOk);
}

TEST(Session, VisualizerSaysGoodbye) {
  TempDir base;
  SimulationEndpoint sim(base.path());
  std::thread visual([&] {
    VisualEndpoint vis;
    ASSERT_TRUE(vis.connect(sim.directory(), 5s).ok());
    ASSERT_EQ(vis.receive(5s).kind, VisualEventKind::Handshake);
    vis.accept();
    VisualEvent e = vis.receive(5s);
    ASSERT_EQ(e.kind, VisualEventKind::Step);
    vis.reply(e.seq, e.t, armTip(e.values));
    // The user closes the window.
    EXPECT_TRUE(vis.goodbye(5s).ok());
  });
  ASSERT_TRUE(sim.open(5s).ok());
  ASSERT_TRUE(sim.handshake({"q1", "q2"}, {"px", "py", "pz"}, 5s).ok());
  std::vector<double> reply;
  ASSERT_TRUE(sim.exchange(0, {0, 0}, reply, 5s).ok());
  Status s = sim.exchange(0.1, {0, 0}, reply, 5s);
  EXPECT_EQ(s.code(), StatusCode::PeerClosed) << s.message();
  visual.join();
}

}  // namespace
}  // namespace ergon::ipc
