// Small POSIX helpers of the IPC library.

#include "posix_util.h"

#include <signal.h>
#include <unistd.h>

#include <cstring>
#include <thread>

#include "ergon/ipc/message.h"

namespace ergon::ipc::detail {

UniqueFd& UniqueFd::operator=(UniqueFd&& other) noexcept {
  if (this != &other) reset(other.release());
  return *this;
}

void UniqueFd::reset(int fd) {
  // Close the old descriptor (EINTR on close must not be retried on Linux).
  if (fd_ >= 0) ::close(fd_);
  fd_ = fd;
}

Clock::time_point deadlineAfter(std::chrono::milliseconds timeout) {
  return Clock::now() + (timeout.count() < 0 ? std::chrono::milliseconds(0) : timeout);
}

int remainingMs(Clock::time_point deadline) {
  // Round up so that poll() never wakes up before the deadline.
  auto left = deadline - Clock::now();
  if (left <= Clock::duration::zero()) return 0;
  auto ms = std::chrono::ceil<std::chrono::milliseconds>(left).count();
  return ms > 1000000000 ? 1000000000 : static_cast<int>(ms);
}

std::string errnoText(int err) {
  return std::strerror(err);
}

void ignoreSigpipe() {
  // Only replace the default action; a program's own handler stays.
  struct sigaction old {};
  if (sigaction(SIGPIPE, nullptr, &old) != 0) return;
  if (!(old.sa_flags & SA_SIGINFO) && old.sa_handler == SIG_DFL) {
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    sigemptyset(&ignore.sa_mask);
    sigaction(SIGPIPE, &ignore, nullptr);
  }
}

void sleepUntilAtMost(int ms, Clock::time_point deadline) {
  // Sleep the shorter of the two.
  auto until = Clock::now() + std::chrono::milliseconds(ms);
  std::this_thread::sleep_until(until < deadline ? until : deadline);
}

std::string formatTime(double t) {
  std::string out;
  appendNumber(out, t);
  return out;
}

}  // namespace ergon::ipc::detail
