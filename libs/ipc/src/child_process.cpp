#include "ergon/ipc/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstring>
#include <thread>

#include "ergon/base/error.h"

extern char** environ;

namespace ergon::ipc {

// posix_spawnp: no shell, no fork of our (possibly large) address space.
ChildProcess::ChildProcess(const std::vector<std::string>& argv, const std::string& outputFile) {
  if (argv.empty()) throw InputError("internal: no program to start");
  std::vector<std::string> args = argv;
  std::vector<char*> pointers;
  for (std::string& a : args)
    pointers.push_back(a.data());
  pointers.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!outputFile.empty()) {
    posix_spawn_file_actions_addopen(&actions, 1, outputFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0600);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
  } else {
    posix_spawn_file_actions_adddup2(&actions, 2, 1);
  }
  const int error = posix_spawnp(&pid_, pointers[0], &actions, nullptr, pointers.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) {
    pid_ = -1;
    throw InputError("cannot start '" + argv[0] + "': " + std::strerror(error));
  }
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }
}

bool ChildProcess::running() {
  return wait(std::chrono::milliseconds(0)) < 0 && pid_ > 0;
}

// Polls waitpid: a child's exit is not an event we can wait on with a timeout portably.
int ChildProcess::wait(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (pid_ > 0) {
    int status = 0;
    const pid_t r = waitpid(pid_, &status, WNOHANG);
    if (r == pid_ || r < 0) {
      pid_ = -1;
      reaped_ = true;
      waitStatus_ = r < 0 ? -1 : status;
      exitStatus_ = r < 0 ? -1 : WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      return exitStatus_;
    }
    if (std::chrono::steady_clock::now() >= deadline) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return exitStatus_;
}

std::string ChildProcess::exitDescription() const {
  // Running, reaped by someone else (status unknown), exited, or killed by a signal.
  if (!reaped_) return "is still running";
  if (waitStatus_ < 0) return "has ended";
  if (WIFEXITED(waitStatus_))
    return "exited with status " + std::to_string(WEXITSTATUS(waitStatus_));
  const int sig = WTERMSIG(waitStatus_);
  const char* name = strsignal(sig);
  return "was killed by signal " + std::to_string(sig) +
         (name ? std::string(" (") + name + ")" : "");
}

void ChildProcess::kill() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGKILL);
  wait(std::chrono::milliseconds(5000));
}

void ChildProcess::stop(std::chrono::milliseconds grace) {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGTERM);
  if (wait(grace) >= 0 || pid_ <= 0) return;
  ::kill(pid_, SIGKILL);
  wait(std::chrono::milliseconds(5000));
}

void ChildProcess::release() {
  const pid_t pid = pid_;
  pid_ = -1;
  if (pid <= 0 || reaped_) return;
  // A detached waiter: it blocks on this child only and ends when the child does.
  std::thread([pid] {
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
  }).detach();
}

}  // namespace ergon::ipc
