#pragma once
// Helpers of the IPC tests: a temporary base directory, raw POSIX line I/O on FIFOs standing
// in for a hand-written peer, and a forked child that is always killed and reaped.

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>

namespace ergon::ipc::test {

/// A fresh directory under /tmp, removed with everything in it at the end.
class TempDir {
 public:
  TempDir() {
    char name[] = "/tmp/ergon-ipc-test-XXXXXX";
    path_ = mkdtemp(name) ? name : "";
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// Opens `path` with `flags | O_NONBLOCK | O_CLOEXEC`, retrying ENXIO for up to 2 s; -1 on failure.
inline int openRetry(const std::string& path, int flags) {
  auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  for (;;) {
    int fd = ::open(path.c_str(), flags | O_NONBLOCK | O_CLOEXEC);
    if (fd >= 0 || errno != ENXIO || std::chrono::steady_clock::now() > deadline) return fd;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

/// Writes all of `data` to the non-blocking `fd` (waiting up to 2 s for room); false on failure.
inline bool writeRaw(int fd, const std::string& data) {
  std::size_t done = 0;
  while (done < data.size()) {
    ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
    } else if (n < 0 && errno == EAGAIN) {
      pollfd p{fd, POLLOUT, 0};
      if (::poll(&p, 1, 2000) <= 0) return false;
    } else {
      return false;
    }
  }
  return true;
}

/// Reads lines from a non-blocking descriptor with a timeout.
class RawReader {
 public:
  explicit RawReader(int fd = -1) : fd_(fd) {}
  void setFd(int fd) { fd_ = fd; }
  /// The next line without LF, "<timeout>" or "<eof>".
  std::string line(int timeoutMs = 2000) {
    for (;;) {
      auto lf = buffer_.find('\n');
      if (lf != std::string::npos) {
        std::string out = buffer_.substr(0, lf);
        buffer_.erase(0, lf + 1);
        return out;
      }
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, timeoutMs) <= 0) return "<timeout>";
      char chunk[65536];
      ssize_t n = ::read(fd_, chunk, sizeof chunk);
      if (n == 0) return "<eof>";
      if (n > 0) buffer_.append(chunk, static_cast<std::size_t>(n));
    }
  }

 private:
  int fd_;
  std::string buffer_;
};

/// A forked child running `body` (then _exit(0)), killed with SIGKILL and reaped at the end.
class Child {
 public:
  template <class F>
  explicit Child(F body) {
    pid_ = fork();
    if (pid_ == 0) {
      body();
      _exit(0);
    }
  }
  ~Child() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  pid_t pid() const { return pid_; }
  /// Waits up to `timeoutMs` for the child to exit; its exit status, or -1 (still running).
  int wait(int timeoutMs = 5000) {
    auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeoutMs);
    while (std::chrono::steady_clock::now() < deadline) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return -1;
  }

 private:
  pid_t pid_ = -1;
};

}  // namespace ergon::ipc::test
