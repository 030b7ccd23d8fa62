// Faults: a peer killed (SIGKILL) or stopped (SIGSTOP) mid-run is noticed within the timeout.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include "ergon/ipc/pipe_directory.h"
#include "ergon/ipc/simulation_endpoint.h"
#include "ergon/ipc/visual_endpoint.h"
#include "ipc_test_util.h"
#include "session_test_util.h"

namespace ergon::ipc {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
using test::armTip;
using test::TempDir;

bool exists(const std::string& path) {
  struct stat st {};
  return lstat(path.c_str(), &st) == 0;
}

// Opens and handshakes `sim` with a visualizer that runs elsewhere.
void start(SimulationEndpoint& sim) {
  Status s = sim.open(5s);
  ASSERT_TRUE(s.ok()) << s.message();
  s = sim.handshake({"q1", "q2"}, {"px", "py", "pz"}, 5s);
  ASSERT_TRUE(s.ok()) << s.message();
}

TEST(Fault, VisualizerKilledMidRun) {
  TempDir base;
  SimulationEndpoint sim(base.path());
  std::string dir = sim.directory();
  test::Child visual([&] { _exit(test::runVisualizer(dir, 5s)); });
  start(sim);
  std::vector<double> reply;
  for (int k = 0; k < 50; ++k)
    ASSERT_TRUE(sim.exchange(0.01 * k, {0.1, 0.2}, reply, 2s).ok());

  // kill -9 the visualizer: the next exchange says so, well within its timeout.
  kill(visual.pid(), SIGKILL);
  visual.wait();
  auto startTime = Clock::now();
  Status s = sim.exchange(0.5, {0.1, 0.2}, reply, 2s);
  auto elapsed = Clock::now() - startTime;
  EXPECT_EQ(s.code(), StatusCode::PeerGone) << s.message();
  EXPECT_NE(s.message().find("visualizer gone at t = 0.5 s"), std::string::npos) << s.message();
  EXPECT_LT(elapsed, 1s);
  // The simulation goes on without it: later calls return at once; the directory is removed.
  startTime = Clock::now();
  EXPECT_EQ(sim.exchange(0.51, {0.1, 0.2}, reply, 2s).code(), StatusCode::NotConnected);
  EXPECT_LT(Clock::now() - startTime, 100ms);
  EXPECT_FALSE(exists(dir));
}

TEST(Fault, VisualizerKilledWhileComputing) {
  // The visualizer dies while the simulation waits for a reply.
  TempDir base;
  SimulationEndpoint sim(base.path());
  std::string dir = sim.directory();
  test::Child visual([&] {
    VisualEndpoint vis;
    if (!vis.connect(dir, 5s).ok()) _exit(1);
    vis.receive(5s);
    vis.accept();
    vis.receive(5s);  // the STEP, never answered
    pause();
  });
  start(sim);
  std::thread killer([&] {
    std::this_thread::sleep_for(200ms);
    kill(visual.pid(), SIGKILL);
  });
  std::vector<double> reply;
  auto startTime = Clock::now();
  Status s = sim.exchange(1.25, {0, 0}, reply, 3s);
  auto elapsed = Clock::now() - startTime;
  killer.join();
  EXPECT_EQ(s.code(), StatusCode::PeerGone) << s.message();
  EXPECT_NE(s.message().find("t = 1.25 s"), std::string::npos) << s.message();
  EXPECT_LT(elapsed, 2s);
}

TEST(Fault, VisualizerStoppedIsTimeoutThenRecovers) {
  TempDir base;
  SimulationEndpoint sim(base.path());
  std::string dir = sim.directory();
  test::Child visual([&] { _exit(test::runVisualizer(dir, 10s)); });
  start(sim);
  std::vector<double> reply;
  ASSERT_TRUE(sim.exchange(0, {0.1, 0.2}, reply, 2s).ok());

  // SIGSTOP: alive but not answering. The exchange returns after its timeout, not later.
  kill(visual.pid(), SIGSTOP);
  auto startTime = Clock::now();
  Status s = sim.exchange(0.25, {0.1, 0.2}, reply, 300ms);
  auto elapsed = Clock::now() - startTime;
  EXPECT_EQ(s.code(), StatusCode::Timeout);
  EXPECT_NE(
      s.message().find("visualizer stopped answering at t = 0.25 s (no answer within 300 ms)"),
      std::string::npos)
      << s.message();
  EXPECT_GE(elapsed, 300ms);
  EXPECT_LT(elapsed, 1300ms);

  // SIGCONT: its late reply is skipped and the session goes on.
  kill(visual.pid(), SIGCONT);
  s = sim.exchange(0.5, {0.3, 0.4}, reply, 2s);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(reply, armTip({0.3, 0.4}));
  EXPECT_TRUE(sim.goodbye(2s).ok());
  EXPECT_EQ(visual.wait(), test::kVisualOk);
}

TEST(Fault, SimulationKilledMidRunVisualizerReportsDisconnected) {
  TempDir base;
  int pathPipe[2];
  ASSERT_EQ(pipe(pathPipe), 0);
  // The simulation runs in a child: it sends its directory path, then steps until killed.
  test::Child simulation([&] {
    SimulationEndpoint sim(base.path(), "crashing");
    std::string dir = sim.directory() + "\n";
    (void)!write(pathPipe[1], dir.data(), dir.size());
    if (!sim.open(5s).ok() || !sim.handshake({"q1", "q2"}, {"px", "py", "pz"}, 5s).ok()) _exit(1);
    std::vector<double> reply;
    for (int k = 0;; ++k)
      sim.exchange(0.001 * k, {0.1, 0.2}, reply, 5s);
  });
  char buf[4096];
  ssize_t n = read(pathPipe[0], buf, sizeof buf);
  ASSERT_GT(n, 1);
  std::string dir(buf, static_cast<std::size_t>(n - 1));

  // The visualizer answers 20 steps, then the simulation is killed.
  VisualEndpoint vis;
  ASSERT_TRUE(vis.connect(dir, 5s).ok());
  ASSERT_EQ(vis.receive(5s).kind, VisualEventKind::Handshake);
  vis.accept();
  for (int k = 0; k < 20; ++k) {
    VisualEvent e = vis.receive(5s);
    ASSERT_EQ(e.kind, VisualEventKind::Step) << e.message;
    vis.reply(e.seq, e.t, armTip(e.values));
  }
  kill(simulation.pid(), SIGKILL);
  simulation.wait();

  // Disconnected (after any steps still in the pipe), promptly, and the visualizer can go on.
  auto startTime = Clock::now();
  VisualEvent e;
  do {
    e = vis.receive(3s);
    if (e.kind == VisualEventKind::Step) vis.reply(e.seq, e.t, armTip(e.values));
  } while (e.kind == VisualEventKind::Step);
  EXPECT_EQ(e.kind, VisualEventKind::Disconnected) << toString(e.kind) << ": " << e.message;
  EXPECT_LT(Clock::now() - startTime, 1s);
  EXPECT_FALSE(vis.connected());
  EXPECT_EQ(vis.reply(1, 0, {0, 0, 0}).code(), StatusCode::NotConnected);

  // The crashed simulation left its directory; the next start cleans it up and reuses it.
  EXPECT_TRUE(exists(dir));
  EXPECT_TRUE(PipeDirectory::isStale(dir));
  SimulationEndpoint next(base.path(), "crashing");
  EXPECT_EQ(next.directory(), dir);
  EXPECT_FALSE(PipeDirectory::isStale(dir));

  // The same visualizer object connects to the new session.
  std::thread nextVisual([&] {
    Status s = vis.connect(dir, 5s);
    ASSERT_TRUE(s.ok()) << s.message();
    ASSERT_EQ(vis.receive(5s).kind, VisualEventKind::Handshake);
    vis.accept();
    VisualEvent step = vis.receive(5s);
    ASSERT_EQ(step.kind, VisualEventKind::Step);
    vis.reply(step.seq, step.t, armTip(step.values));
  });
  start(next);
  std::vector<double> reply;
  Status s = next.exchange(0, {0.1, 0.2}, reply, 5s);
  EXPECT_TRUE(s.ok()) << s.message();
  nextVisual.join();
  close(pathPipe[0]);
  close(pathPipe[1]);
}

TEST(Fault, VisualizerKilledBeforeTheHandshake) {
  TempDir base;
  SimulationEndpoint sim(base.path());
  std::string dir = sim.directory();
  test::Child visual([&] {
    VisualEndpoint vis;
    vis.connect(dir, 5s);
    pause();
  });
  ASSERT_TRUE(sim.open(5s).ok());
  kill(visual.pid(), SIGKILL);
  visual.wait();
  auto startTime = Clock::now();
  Status s = sim.handshake({"q"}, {"px"}, 3s);
  EXPECT_EQ(s.code(), StatusCode::PeerGone) << s.message();
  EXPECT_LT(Clock::now() - startTime, 1s);
}

}  // namespace
}  // namespace ergon::ipc
