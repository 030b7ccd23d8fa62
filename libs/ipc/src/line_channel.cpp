// Line reading and writing on non-blocking FIFOs with poll() and deadlines.

#include "line_channel.h"

#include <poll.h>
#include <unistd.h>

#include <cerrno>

#include "ergon/ipc/message.h"

namespace ergon::ipc::detail {

namespace {
constexpr std::size_t kChunk = 65536;
}  // namespace

LineChannel::LineChannel() : chunk_(new char[kChunk]) {}

void LineChannel::setInput(UniqueFd fd) {
  in_ = std::move(fd);
  buffer_.clear();
  start_ = 0;
  discarding_ = eof_ = false;
}

void LineChannel::setOutput(UniqueFd fd) {
  out_ = std::move(fd);
}

void LineChannel::close() {
  in_.reset();
  out_.reset();
  buffer_.clear();
  start_ = 0;
  discarding_ = eof_ = false;
}

IoStatus LineChannel::readLine(std::string& line, Clock::time_point deadline) {
  if (!in_.valid()) return IoStatus::Closed;
  for (;;) {
    // A complete line in the buffer is returned first (or dropped when over-long).
    std::size_t lf = buffer_.find('\n', start_);
    if (lf != std::string::npos) {
      std::size_t length = lf - start_ + 1;
      bool wasDiscarding = discarding_;
      if (!wasDiscarding) line.assign(buffer_, start_, lf - start_);
      start_ = lf + 1;
      discarding_ = false;
      if (start_ == buffer_.size()) {
        buffer_.clear();
        start_ = 0;
      }
      if (wasDiscarding) continue;
      return length > kMaxLineLength ? IoStatus::TooLong : IoStatus::Ok;
    }

    // No LF yet: a partial line already over the limit is cut off, its rest dropped later.
    if (discarding_) {
      buffer_.clear();
      start_ = 0;
    } else if (buffer_.size() - start_ >= kMaxLineLength) {
      buffer_.clear();
      start_ = 0;
      discarding_ = true;
      return IoStatus::TooLong;
    }
    if (eof_) return IoStatus::Closed;

    // Move the unreturned bytes to the front before reading more.
    if (start_ > 0) {
      buffer_.erase(0, start_);
      start_ = 0;
    }

    // Wait for input until the deadline. The writing end is watched too: POLLERR there means
    // the peer's reading end is closed, i.e. the peer is gone even when our input pipe never
    // had a writer (which would show no end of file).
    pollfd p[2] = {{in_.get(), POLLIN, 0}, {out_.get(), 0, 0}};
    int n = ::poll(p, out_.valid() ? 2 : 1, remainingMs(deadline));
    if (n < 0) {
      if (errno == EINTR) continue;
      errno_ = errno;
      return IoStatus::Error;
    }
    if (n == 0) return IoStatus::Timeout;
    if ((p[0].revents | p[1].revents) & POLLNVAL) {
      errno_ = EBADF;
      return IoStatus::Error;
    }
    // Input still waiting is read first (a last line before the peer closed).
    if (!(p[0].revents & (POLLIN | POLLHUP)) && (p[1].revents & (POLLERR | POLLHUP))) {
      eof_ = true;
      continue;
    }

    // Read what is there; 0 bytes means every writer has closed.
    ssize_t got = ::read(in_.get(), chunk_.get(), kChunk);
    if (got > 0) {
      buffer_.append(chunk_.get(), static_cast<std::size_t>(got));
    } else if (got == 0) {
      eof_ = true;
    } else if (errno != EAGAIN && errno != EINTR) {
      errno_ = errno;
      return IoStatus::Error;
    }
  }
}

IoStatus LineChannel::writeAll(std::string_view data, Clock::time_point deadline) {
  if (!out_.valid()) return IoStatus::Closed;
  std::size_t done = 0;
  while (done < data.size()) {
    // Write as much as the pipe takes.
    ssize_t n = ::write(out_.get(), data.data() + done, data.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EPIPE) return IoStatus::Closed;
    if (n < 0 && errno != EAGAIN && errno != EINTR) {
      errno_ = errno;
      return IoStatus::Error;
    }
    // The pipe is full: wait for room until the deadline.
    pollfd p{out_.get(), POLLOUT, 0};
    int r = ::poll(&p, 1, remainingMs(deadline));
    if (r < 0 && errno != EINTR) {
      errno_ = errno;
      return IoStatus::Error;
    }
    if (r == 0) return IoStatus::Timeout;
    if (r > 0 && (p.revents & (POLLERR | POLLHUP)) && !(p.revents & POLLOUT))
      return IoStatus::Closed;
  }
  return IoStatus::Ok;
}

}  // namespace ergon::ipc::detail
