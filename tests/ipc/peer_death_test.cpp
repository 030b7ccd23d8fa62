// Tests of a peer's death noticed at once instead of after a timeout: a visualizer process
// that exits before connecting (ChildProcess, SimulationEndpoint::open watching it), a
// simulation that dies before the visualizer connected or before it opened its writing end
// (session_owner.h, VisualEndpoint), and a visualizer tied to its simulation's life
// (endWithSessionOwner, PR_SET_PDEATHSIG). Each bound is several times what is expected and
// far below the timeout the test would otherwise wait out.

#include <gtest/gtest.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>

#include "ergon/ipc/child_process.h"
#include "ergon/ipc/pipe_directory.h"
#include "ergon/ipc/session_owner.h"
#include "ergon/ipc/simulation_endpoint.h"
#include "ergon/ipc/visual_endpoint.h"
#include "ipc_test_util.h"

namespace ergon::ipc {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
using test::TempDir;

// Reads one "<text>\n" a child sent through `fd` (the text without the LF).
std::string readLineFrom(int fd) {
  std::string text;
  char c = 0;
  while (::read(fd, &c, 1) == 1 && c != '\n')
    text += c;
  return text;
}

// Writes "<text>\n" to `fd` (from a child).
void writeLineTo(int fd, const std::string& text) {
  const std::string line = text + "\n";
  (void)!::write(fd, line.data(), line.size());
}

// A pipe closed at the end of the test.
struct Pipe {
  int fd[2] = {-1, -1};
  Pipe() { EXPECT_EQ(::pipe(fd), 0); }
  ~Pipe() {
    ::close(fd[0]);
    ::close(fd[1]);
  }
};

// ---------------------------------------------------------------------------------------
// ChildProcess
// ---------------------------------------------------------------------------------------

// How a child ended, in words: its exit status or the signal that killed it.
TEST(ChildProcess, DescribesHowTheProgramEnded) {
  ChildProcess exits({"sh", "-c", "exit 3"});
  EXPECT_EQ(exits.wait(5s), 3);
  EXPECT_FALSE(exits.running());
  EXPECT_EQ(exits.exitDescription(), "exited with status 3");

  ChildProcess killed({"sleep", "30"});
  EXPECT_TRUE(killed.running());
  EXPECT_EQ(killed.exitDescription(), "is still running");
  killed.kill();
  EXPECT_EQ(killed.exitDescription().rfind("was killed by signal 9", 0), 0u)
      << killed.exitDescription();
}

// The state letter of process `pid` in /proc ('Z': a zombie), or 0 when it is gone.
char processState(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text;
  if (!std::getline(stat, text)) return 0;
  const auto paren = text.rfind(')');  // "pid (name) S ...": the name may hold spaces
  return paren == std::string::npos || paren + 2 >= text.size() ? 0 : text[paren + 2];
}

// A released child (a 3D window left to the user) is reaped as soon as it ends: no zombie
// stays while this process goes on (before, it stayed one until the editor exited).
TEST(ChildProcess, AReleasedProgramIsReapedWhenItEnds) {
  pid_t pid = -1;
  {
    ChildProcess window({"sleep", "0.2"});
    pid = window.pid();
    ASSERT_GT(pid, 0);
    window.release();
    EXPECT_EQ(window.pid(), -1);
  }
  EXPECT_NE(processState(pid), 0) << "the released program was stopped";
  const auto start = Clock::now();
  while (processState(pid) != 0 && Clock::now() - start < 5s)
    std::this_thread::sleep_for(10ms);
  const char state = processState(pid);
  EXPECT_EQ(state, 0) << "process " << pid << " is still there in state " << state;
  EXPECT_LT(Clock::now() - start, 2s);
}

// ---------------------------------------------------------------------------------------
// The simulation side: a visualizer that dies before connecting
// ---------------------------------------------------------------------------------------

// open() watching the visualizer's process returns PeerGone, with the watcher's words, as soon
// as the process has exited, instead of waiting out its 20 s; the session directory goes.
TEST(PeerDeath, OpenEndsAtOnceWhenTheVisualizerProcessHasExited) {
  TempDir base;
  SimulationEndpoint sim(base.path());
  const std::string dir = sim.directory();
  ChildProcess visual({"sh", "-c", "exit 1"});
  const auto start = Clock::now();
  const Status s = sim.open(20s, [&visual] {
    return visual.running() ? std::string() : "the visualizer " + visual.exitDescription();
  });
  EXPECT_EQ(s.code(), StatusCode::PeerGone) << s.message();
  EXPECT_EQ(s.message(), "the visualizer exited with status 1");
  EXPECT_LT(Clock::now() - start, 2s);
  EXPECT_FALSE(std::filesystem::exists(dir));
  EXPECT_EQ(sim.handshake({"q"}, {"px"}, 1s).code(), StatusCode::NotConnected);
}

// A watcher that says nothing changes nothing: a visualizer that connects is opened.
TEST(PeerDeath, OpenWithAWatcherStillConnectsALiveVisualizer) {
  TempDir base;
  SimulationEndpoint sim(base.path());
  const std::string dir = sim.directory();
  test::Child visual([&] {
    VisualEndpoint vis;
    if (!vis.connect(dir, 5s).ok()) _exit(1);
    pause();
  });
  const Status s = sim.open(5s, [] { return std::string(); });
  EXPECT_TRUE(s.ok()) << s.message();
}

// ---------------------------------------------------------------------------------------
// The visualizer side: a simulation that has died
// ---------------------------------------------------------------------------------------

// A simulation in a child that makes its session (and opens its reading end), sends the
// directory, then waits to be killed without ever opening its writing end.
struct DoomedSimulation {
  explicit DoomedSimulation(const std::string& base)
      : child([this, base] {
          SimulationEndpoint sim(base);
          writeLineTo(path.fd[1], sim.directory());
          pause();
        }),
        directory(readLineFrom(path.fd[0])) {}

  // SIGKILL, then reaped (a zombie still counts as ended, but the test is plainer this way).
  void kill() {
    ::kill(child.pid(), SIGKILL);
    child.wait();
  }

  Pipe path;
  test::Child child;
  std::string directory;
};

// The owner of a live session has not ended; once it is killed, it has (lock free, pid
// gone); a session whose lock is free but whose owner runs (a test peer without a lock) has
// not; nor has one without an owner file.
TEST(PeerDeath, SessionOwnerGoneOnlyWhenTheOwnerHasCertainlyEnded) {
  TempDir base;
  DoomedSimulation sim(base.path());
  ASSERT_FALSE(sim.directory.empty());
  const int dirFd = ::open(sim.directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  EXPECT_EQ(sessionOwnerPid(dirFd), sim.child.pid());
  ::close(dirFd);
  EXPECT_FALSE(sessionOwnerGone(sim.directory));
  sim.kill();
  EXPECT_TRUE(sessionOwnerGone(sim.directory));

  // Unlocked, owner alive (this process), or no owner file: not known to have ended.
  const std::string unlocked = base.path() + "/unlocked";
  std::filesystem::create_directory(unlocked);
  EXPECT_FALSE(sessionOwnerGone(unlocked));
  std::ofstream(unlocked + "/owner.pid") << ::getpid() << "\n";
  EXPECT_FALSE(sessionOwnerGone(unlocked));
}

// A visualizer connecting to the session of a simulation that died before it listened gives
// up at once with PeerGone, instead of waiting out its connect timeout.
TEST(PeerDeath, ConnectEndsAtOnceWhenTheSimulationHasDied) {
  TempDir base;
  DoomedSimulation sim(base.path());
  sim.kill();
  VisualEndpoint vis;
  const auto start = Clock::now();
  const Status s = vis.connect(sim.directory, 10s);
  EXPECT_EQ(s.code(), StatusCode::PeerGone) << s.message();
  EXPECT_NE(s.message().find("has ended"), std::string::npos) << s.message();
  EXPECT_LT(Clock::now() - start, 1s);
}

// A simulation that dies after the visualizer connected but before it opened its own
// writing end (so that the visualizer's input never had a writer and shows no end of file):
// the visualizer's receive() reports Disconnected at once.
TEST(PeerDeath, ReceiveEndsAtOnceWhenTheSimulationDiesBeforeItsWritingEndIsOpen) {
  TempDir base;
  DoomedSimulation sim(base.path());
  VisualEndpoint vis;
  ASSERT_TRUE(vis.connect(sim.directory, 5s).ok());
  sim.kill();
  const auto start = Clock::now();
  const VisualEvent e = vis.receive(10s);
  EXPECT_EQ(e.kind, VisualEventKind::Disconnected) << toString(e.kind) << ": " << e.message;
  EXPECT_LT(Clock::now() - start, 1s);
  EXPECT_FALSE(vis.connected());
}

// ---------------------------------------------------------------------------------------
// endWithSessionOwner
// ---------------------------------------------------------------------------------------

// The owner is this process, our parent is not: nothing is tied.
TEST(PeerDeath, EndWithSessionOwnerIsNotParentWhenTheParentIsAnotherProgram) {
  TempDir base;
  SimulationEndpoint sim(base.path());
  EXPECT_EQ(endWithSessionOwner(sim.directory(), SIGTERM), OwnerTie::NotParent);
  EXPECT_EQ(endWithSessionOwner(base.path() + "/absent", SIGTERM), OwnerTie::NotParent);
}

// A simulation (child A) starts a visualizer (its child B) that ties itself to it; when A is
// killed, B gets the signal at once. This test process reaps B (child subreaper).
TEST(PeerDeath, AVisualizerTiedToItsSimulationEndsWithIt) {
  ASSERT_EQ(::prctl(PR_SET_CHILD_SUBREAPER, 1), 0);
  TempDir base;
  Pipe report;
  test::Child simulation([&] {
    SimulationEndpoint sim(base.path());
    const pid_t visual = ::fork();
    if (visual == 0) {
      const OwnerTie tie = endWithSessionOwner(sim.directory(), SIGTERM);
      writeLineTo(report.fd[1],
                  std::to_string(::getpid()) + " " + std::to_string(static_cast<int>(tie)));
      pause();
      _exit(0);
    }
    pause();
  });
  const std::string line = readLineFrom(report.fd[0]);
  const pid_t visual = static_cast<pid_t>(std::stol(line));
  EXPECT_EQ(line.substr(line.find(' ') + 1), std::to_string(static_cast<int>(OwnerTie::Tied)));

  ::kill(simulation.pid(), SIGKILL);
  simulation.wait();
  int status = 0;
  pid_t ended = 0;
  const auto start = Clock::now();
  while ((ended = ::waitpid(visual, &status, WNOHANG)) == 0 && Clock::now() - start < 2s)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  if (ended != visual) {
    ::kill(visual, SIGKILL);
    ::waitpid(visual, &status, 0);
  }
  ::prctl(PR_SET_CHILD_SUBREAPER, 0);
  ASSERT_EQ(ended, visual) << "the visualizer outlived its simulation by 2 s";
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM);
}

// Under xvfb-run the visualizer is the simulation's grandchild: a simulation (child A) starts
// a go-between (its child B, as xvfb-run) that starts the visualizer (C) and waits for it. C
// is watched, not tied; when A is killed, C gets the signal at once although B lives on (B
// reports how C ended). This test process reaps B (child subreaper).
TEST(PeerDeath, AVisualizerUnderAGoBetweenEndsWithItsSimulation) {
  ASSERT_EQ(::prctl(PR_SET_CHILD_SUBREAPER, 1), 0);
  TempDir base;
  Pipe report;
  test::Child simulation([&] {
    SimulationEndpoint sim(base.path());
    const pid_t between = ::fork();
    if (between == 0) {
      const pid_t visual = ::fork();
      if (visual == 0) {
        const OwnerTie tie = endWithSessionOwner(sim.directory(), SIGTERM);
        writeLineTo(report.fd[1],
                    std::to_string(::getppid()) + " " + std::to_string(static_cast<int>(tie)));
        for (;;)
          pause();
      }
      int status = 0;
      ::waitpid(visual, &status, 0);
      writeLineTo(report.fd[1], std::to_string(status));
      for (;;)
        pause();
    }
    pause();
  });
  std::istringstream first(readLineFrom(report.fd[0]));
  pid_t between = 0;
  int tie = -1;
  first >> between >> tie;
  ASSERT_GT(between, 0);
  EXPECT_EQ(tie, static_cast<int>(OwnerTie::Watched));

  // Kill the simulation; the go-between reports the visualizer's end within 2 s.
  ::kill(simulation.pid(), SIGKILL);
  simulation.wait();
  const auto start = Clock::now();
  pollfd p{report.fd[0], POLLIN, 0};
  const int ready = ::poll(&p, 1, 2000);
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  const std::string ended = ready == 1 ? readLineFrom(report.fd[0]) : "";
  ::kill(between, SIGKILL);  // and with it, if it is still there, the visualizer's parent
  ::waitpid(between, nullptr, 0);
  ::prctl(PR_SET_CHILD_SUBREAPER, 0);
  ASSERT_FALSE(ended.empty()) << "the visualizer outlived its simulation by 2 s";
  const int status = std::stoi(ended);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << status;
  std::cout << "[ info ] the grandchild visualizer ended " << seconds
            << " s after its simulation was killed\n";
}

// A visualizer whose simulation has ended before it could tie itself is told so.
TEST(PeerDeath, EndWithSessionOwnerSaysWhenTheOwnerHasEndedAlready) {
  TempDir base;
  DoomedSimulation sim(base.path());
  sim.kill();
  EXPECT_EQ(endWithSessionOwner(sim.directory, SIGTERM), OwnerTie::OwnerGone);
}

}  // namespace
}  // namespace ergon::ipc
