// The owner of a session directory seen from the visualizer: pid, liveness, parent death.

#include "ergon/ipc/session_owner.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>
#ifdef __linux__
#include <poll.h>
#include <sys/prctl.h>
#include <sys/syscall.h>
#endif

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>

#include "ergon/ipc/pipe_directory.h"
#include "posix_util.h"

namespace ergon::ipc {

namespace {

using detail::UniqueFd;

// True when process `pid` is certainly not running: no such process, or a zombie (ended,
// not yet reaped by its parent; Linux /proc).
bool processEnded(pid_t pid) {
  if (::kill(pid, 0) != 0) return errno == ESRCH;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text;
  if (!std::getline(stat, text)) return false;
  // "pid (comm) S ...": the state follows the last ')' (comm may hold parentheses).
  const std::size_t close = text.rfind(')');
  return close != std::string::npos && close + 2 < text.size() &&
         (text[close + 2] == 'Z' || text[close + 2] == 'X');
}

// The parent of process `pid` (Linux /proc), 0 when it cannot be told.
pid_t parentOf(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text;
  if (!std::getline(stat, text)) return 0;
  // "pid (comm) S ppid ...": the fields after the last ')'.
  const std::size_t close = text.rfind(')');
  if (close == std::string::npos || close + 4 >= text.size()) return 0;
  return static_cast<pid_t>(std::strtol(text.c_str() + close + 4, nullptr, 10));
}

// True when `pid` is an ancestor of this process beyond its parent (at most 16 levels up).
bool isFurtherAncestor(pid_t pid) {
  pid_t p = ::getppid();
  for (int depth = 0; depth < 16 && p > 1; ++depth) {
    p = parentOf(p);
    if (p == pid) return true;
  }
  return false;
}

// The session directory at `directory`, opened without following a link (-1 when it cannot).
UniqueFd openDirectory(const std::string& directory) {
  return UniqueFd(::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
}

}  // namespace

pid_t sessionOwnerPid(int directoryFd) {
  // A regular file holding "<pid>\n"; anything else is unknown.
  UniqueFd fd(::openat(directoryFd, PipeDirectory::kOwnerFile,
                       O_RDONLY | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK));
  struct stat st {};
  if (!fd.valid() || ::fstat(fd.get(), &st) != 0 || !S_ISREG(st.st_mode)) return 0;
  char buf[32] = {};
  const ssize_t n = ::read(fd.get(), buf, sizeof buf - 1);
  if (n <= 0) return 0;
  char* end = nullptr;
  const long pid = std::strtol(buf, &end, 10);
  return pid > 0 && end != buf ? static_cast<pid_t>(pid) : 0;
}

bool sessionOwnerGone(int directoryFd) {
  // A removed directory: its session has ended (normally, or swept as stale).
  struct stat st {};
  if (::fstat(directoryFd, &st) != 0) return false;
  if (st.st_nlink == 0) return true;

  // Held by a live simulation: its lock is taken. A free lock alone is not enough (a test
  // peer may skip the lock): the owner pid must have ended too.
  UniqueFd probe(::openat(directoryFd, ".", O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (!probe.valid() || ::flock(probe.get(), LOCK_EX | LOCK_NB) != 0) return false;
  ::flock(probe.get(), LOCK_UN);
  const pid_t owner = sessionOwnerPid(directoryFd);
  return owner > 0 && processEnded(owner);
}

bool sessionOwnerGone(const std::string& directory) {
  const UniqueFd fd = openDirectory(directory);
  return fd.valid() && sessionOwnerGone(fd.get());
}

OwnerTie endWithSessionOwner(const std::string& directory, int signal) {
  // The owner, and whether it is our parent.
  const UniqueFd fd = openDirectory(directory);
  if (!fd.valid()) return OwnerTie::NotParent;
  if (sessionOwnerGone(fd.get())) return OwnerTie::OwnerGone;
  const pid_t owner = sessionOwnerPid(fd.get());
  if (owner <= 0) return OwnerTie::NotParent;
#ifdef __linux__
  // A further ancestor: a pidfd keeps naming the owner process even if its pid is reused
  // later; ancestry is checked again once it is open (a pid reused before that would not be
  // our ancestor), and a thread waits for the owner's end and sends the signal.
  if (::getppid() != owner) {
    if (!isFurtherAncestor(owner)) return OwnerTie::NotParent;
    const int pidfd = static_cast<int>(::syscall(SYS_pidfd_open, owner, 0));
    if (pidfd < 0) return OwnerTie::NotParent;
    if (!isFurtherAncestor(owner)) {
      ::close(pidfd);
      return sessionOwnerGone(fd.get()) ? OwnerTie::OwnerGone : OwnerTie::NotParent;
    }
    std::thread([pidfd, signal] {
      pollfd p{pidfd, POLLIN, 0};
      while (::poll(&p, 1, -1) < 0 && errno == EINTR) {
      }
      ::kill(::getpid(), signal);
    }).detach();
    return OwnerTie::Watched;
  }
  // The signal on the parent's end; a parent that ended before that is seen by our new
  // parent (a reaper) having another pid.
  if (::prctl(PR_SET_PDEATHSIG, signal) != 0) return OwnerTie::NotParent;
  return ::getppid() == owner ? OwnerTie::Tied : OwnerTie::OwnerGone;
#else
  (void)signal;
  return OwnerTie::NotParent;
#endif
}

}  // namespace ergon::ipc
