#pragma once
// A program started by the simulation side (the visualizer): spawned without a shell, its
// output sent to a file or to our stderr, waited for with a timeout, killed if need be.

#include <chrono>
#include <string>
#include <vector>

#include <sys/types.h>

namespace ergon::ipc {

class ChildProcess {
 public:
  /// Starts `argv[0]` (a path, or a name looked up in PATH) with `argv`. Its stdout and
  /// stderr go to `outputFile` (created 0600) or, when empty, to this process's stderr.
  /// Throws InputError naming the program when it cannot be started.
  ChildProcess(const std::vector<std::string>& argv, const std::string& outputFile = "");
  /// Kills (SIGKILL) and reaps the program unless it exited or was released.
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  /// The program's process id while it runs (-1 once it has been reaped or released).
  pid_t pid() const { return pid_; }
  /// True while the program runs (reaps it when it has exited).
  bool running();
  /// Waits up to `timeout` for the program to exit: its exit status, 128 + signal, or -1
  /// when it is still running.
  int wait(std::chrono::milliseconds timeout);
  /// How the program ended, for messages: "exited with status 1", "was killed by signal 9
  /// (Killed)"; "is still running" before it was seen to end (see running()).
  std::string exitDescription() const;
  /// SIGKILL at once (a crash, for tests of faults); reaps it.
  void kill();
  /// SIGTERM, then SIGKILL after `grace`; reaps it.
  void stop(std::chrono::milliseconds grace = std::chrono::milliseconds(500));
  /// Lets the program run on after this object is gone (a window the user keeps). It is
  /// reaped as soon as it ends (a thread of its own waits for it), so a window the user
  /// quits leaves no zombie behind while this process goes on.
  void release();

 private:
  pid_t pid_ = -1;
  int exitStatus_ = -1;  // exit status or 128 + signal, -1 while running or when unknown
  int waitStatus_ = -1;  // waitpid's status once reaped, -1 before or when unknown
  bool reaped_ = false;  // the program was seen to end
};

}  // namespace ergon::ipc
