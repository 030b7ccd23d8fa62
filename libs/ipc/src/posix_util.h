#pragma once
// Small POSIX helpers of the IPC library: an owning file descriptor, deadlines, errno text.

#include <chrono>
#include <string>

namespace ergon::ipc::detail {

/// The clock of all deadlines.
using Clock = std::chrono::steady_clock;

/// Owns one file descriptor and closes it on destruction.
class UniqueFd {
 public:
  UniqueFd() = default;
  /// Takes ownership of `fd` (-1: none).
  explicit UniqueFd(int fd) : fd_(fd) {}
  UniqueFd(UniqueFd&& other) noexcept : fd_(other.release()) {}
  UniqueFd& operator=(UniqueFd&& other) noexcept;
  UniqueFd(const UniqueFd&) = delete;
  UniqueFd& operator=(const UniqueFd&) = delete;
  ~UniqueFd() { reset(); }

  /// The descriptor, -1 when none.
  int get() const { return fd_; }
  /// True when a descriptor is held.
  bool valid() const { return fd_ >= 0; }
  /// Closes the held descriptor, if any, and holds `fd` instead.
  void reset(int fd = -1);
  /// Gives up ownership and returns the descriptor.
  int release() {
    int fd = fd_;
    fd_ = -1;
    return fd;
  }

 private:
  int fd_ = -1;
};

/// The deadline `timeout` from now.
Clock::time_point deadlineAfter(std::chrono::milliseconds timeout);

/// Milliseconds left until `deadline`, rounded up, at least 0 (for poll()).
int remainingMs(Clock::time_point deadline);

/// "strerror(err)".
std::string errnoText(int err);

/// Sets SIGPIPE to be ignored unless the program has installed its own handler, so that a
/// write to a FIFO whose reader is gone fails with EPIPE instead of killing the process.
void ignoreSigpipe();

/// Sleeps for `ms` milliseconds, or less when `deadline` comes first.
void sleepUntilAtMost(int ms, Clock::time_point deadline);

/// Formats a time [s] for user messages, with the shortest round-trip text.
std::string formatTime(double t);

}  // namespace ergon::ipc::detail
