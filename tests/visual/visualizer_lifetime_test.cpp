// The visualizer's life and the run's: a visualizer that exits at once costs the coupled run
// no wait (the run watches the child, not only the pipe), and a visualizer never outlives a
// simulation that is killed (SIGKILL) right after starting it or in the middle of the run.
// Times are bounded generously (several times what is expected) so that these are not
// timing tests but catch the 20 s connect stall and the 5 s connect wait they guard against.

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "ergon/dae/model_build.h"
#include "ergon/ipc/child_process.h"
#include "ergon/sim/simulation.h"
#include "ergon/sim/visual_link.h"
#include "visual_test_util.h"

namespace ergon::visual {
namespace {

using Clock = std::chrono::steady_clock;

const std::string kRobot = std::string(ERGON_VISUAL_REPO_DIR) + "/models/robot-rrp/robot.bgm";

// Seconds since `start`.
double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// An executable shell script `name` in `dir` with the body `body`; its path.
std::string writeScript(const test::ScratchDir& dir, const std::string& name,
                        const std::string& body) {
  const std::string path = dir.file(name);
  std::ofstream(path) << "#!/bin/sh\n" << body << "\n";
  std::filesystem::permissions(path, std::filesystem::perms::owner_all);
  return path;
}

// The text of a file (empty when missing).
std::string textOf(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The children of process `pid` named `name` (Linux /proc: every thread's children).
std::vector<pid_t> childrenNamed(pid_t pid, const std::string& name) {
  std::vector<pid_t> found;
  std::error_code ec;
  for (const auto& task :
       std::filesystem::directory_iterator("/proc/" + std::to_string(pid) + "/task", ec)) {
    std::ifstream in(task.path() / "children");
    pid_t child = 0;
    while (in >> child) {
      std::string comm;
      std::getline(std::ifstream("/proc/" + std::to_string(child) + "/comm"), comm);
      if (comm == name) found.push_back(child);
    }
  }
  return found;
}

// Makes this process the reaper of orphans for its lifetime, so that a visualizer whose
// simulation was killed becomes our child and its end can be waited for by pid.
class SubreaperScope {
 public:
  SubreaperScope() { ok_ = ::prctl(PR_SET_CHILD_SUBREAPER, 1) == 0; }
  ~SubreaperScope() { ::prctl(PR_SET_CHILD_SUBREAPER, 0); }
  bool ok() const { return ok_; }

 private:
  bool ok_ = false;
};

// Waits up to `seconds` for the orphaned process `pid` (our child now, or already reaped by
// its parent) to end; how long it took, or a negative number when it still runs (then it is
// killed).
double waitForEnd(pid_t pid, double seconds) {
  const auto start = Clock::now();
  for (;;) {
    int status = 0;
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid || (r < 0 && errno == ECHILD)) return secondsSince(start);
    if (secondsSince(start) > seconds) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      return -1.0;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

// Starts `ergon run` coupled to the real ergon-visual off screen, waits until ergon has
// started the visualizer, waits `delayMs` more, SIGKILLs ergon and returns how long the
// visualizer lived on (negative: more than 1.5 s; it was then killed). Fails the test when no
// visualizer appeared.
double visualizerLifeAfterKill(const std::vector<std::string>& runArguments, int delayMs,
                               const std::string& log) {
  std::vector<std::string> argv{
      std::string(ERGON_BIN_DIR) + "/ergon", "run", kRobot, "--visual", "--offscreen", "-q"};
  argv.insert(argv.end(), runArguments.begin(), runArguments.end());
  ipc::ChildProcess ergon(argv, log);
  const pid_t pid = ergon.pid();

  // The visualizer, as soon as ergon has started it.
  std::vector<pid_t> visual;
  const auto start = Clock::now();
  while (visual.empty() && secondsSince(start) < 30 && ergon.running())
    visual = childrenNamed(pid, "ergon-visual");
  EXPECT_EQ(visual.size(), 1u) << "ergon started no visualizer: " << textOf(log);
  if (visual.empty()) return 0.0;

  // The kill, then the visualizer's end.
  if (delayMs > 0) std::this_thread::sleep_for(std::chrono::milliseconds(delayMs));
  ergon.kill();
  return waitForEnd(visual.front(), 1.5);
}

// A program named ergon-visual that exits 1 at once (the reproduction): the run goes on
// without it at once instead of waiting out the 20 s connect timeout, with a note saying why.
TEST(VisualizerLifetime, AVisualizerThatExitsAtOnceCostsTheRunNoWait) {
  test::ScratchDir dir("exits-at-once");
  sim::VisualLaunch launch;
  launch.program = writeScript(dir, "ergon-visual", "exit 1");
  launch.offscreen = true;
  ASSERT_EQ(launch.connectTimeout, std::chrono::milliseconds(20000));
  dae::BuiltModel model = dae::buildModel(kRobot);
  sim::RunRequest request = sim::defaultRequest(model);
  request.exchanges["visual"] = sim::makeVisualExchange(launch);

  const auto start = Clock::now();
  const sim::SimulationResult r = sim::simulate(model, request);
  const double seconds = secondsSince(start);
  std::cout << "[ info ] coupled run with a visualizer that exits at once: " << seconds << " s\n";
  EXPECT_LT(seconds, 5.0);
  ASSERT_EQ(r.run.status, solver::RunStatus::Finished) << r.run.message;
  EXPECT_EQ(r.table.rows.size(), 2001u);
  std::string notes;
  for (const auto& n : r.notes)
    notes += n + "\n";
  EXPECT_NE(notes.find("ergon-visual did not connect: it exited with status 1 before connecting"),
            std::string::npos)
      << notes;
  EXPECT_NE(notes.find("the run goes on without it"), std::string::npos) << notes;
}

// The same through `ergon run --visual`, which starts the ergon-visual beside it: a copy of
// ergon beside the failing script.
TEST(VisualizerLifetime, ErgonRunVisualWithAVisualizerThatExitsAtOnceDoesNotStall) {
  test::ScratchDir dir("cli-exits-at-once");
  std::filesystem::copy_file(std::string(ERGON_BIN_DIR) + "/ergon", dir.file("ergon"));
  std::filesystem::permissions(dir.file("ergon"), std::filesystem::perms::owner_all);
  writeScript(dir, "ergon-visual", "exit 1");
  const std::string command = dir.file("ergon") + " run " + kRobot + " --visual --offscreen -o " +
                              dir.file("robot.csv") + " 2> " + dir.file("stderr.txt");
  const auto start = Clock::now();
  ASSERT_EQ(std::system(command.c_str()), 0) << command << "\n" << textOf(dir.file("stderr.txt"));
  const double seconds = secondsSince(start);
  std::cout << "[ info ] ergon run --visual with a visualizer that exits at once: " << seconds
            << " s\n";
  EXPECT_LT(seconds, 5.0);
  EXPECT_NE(textOf(dir.file("stderr.txt")).find("exited with status 1 before connecting"),
            std::string::npos)
      << textOf(dir.file("stderr.txt"));
}

// ergon killed (SIGKILL) right after it started ergon-visual, at a few moments of the
// visualizer's start (before it has read its command line, while it reads the script and
// meshes, while it connects): the visualizer ends within 1.5 s every time.
TEST(VisualizerLifetime, KillingTheSimulationRightAfterItStartedTheVisualizerEndsTheVisualizer) {
  SubreaperScope reaper;
  ASSERT_TRUE(reaper.ok());
  test::ScratchDir dir("kill-at-start");
  for (int delayMs : {0, 0, 1, 2, 5, 10}) {
    const double lived =
        visualizerLifeAfterKill({"-o", dir.file("robot.csv")}, delayMs, dir.file("ergon.log"));
    std::cout << "[ info ] killed " << delayMs
              << " ms after it started the visualizer: the visualizer ended after " << lived
              << " s\n";
    EXPECT_GE(lived, 0.0) << "the visualizer outlived ergon (killed " << delayMs
                          << " ms after starting it) by 1.5 s";
  }
}

// ergon killed in the middle of a long coupled run (the visualizer connected and answering):
// the visualizer ends within 1.5 s.
TEST(VisualizerLifetime, KillingTheSimulationMidRunEndsTheVisualizer) {
  SubreaperScope reaper;
  ASSERT_TRUE(reaper.ok());
  test::ScratchDir dir("kill-mid-run");
  const double lived = visualizerLifeAfterKill({"--t-end", "2000", "-o", dir.file("robot.csv")},
                                               300, dir.file("ergon.log"));
  std::cout << "[ info ] killed mid-run: the visualizer ended after " << lived << " s\n";
  EXPECT_GE(lived, 0.0) << "the visualizer outlived ergon by 1.5 s";
}

}  // namespace
}  // namespace ergon::visual
