#pragma once
// A pair of non-blocking FIFO descriptors carrying LF-terminated lines, with deadlines.

#include <memory>
#include <string>
#include <string_view>

#include "posix_util.h"

namespace ergon::ipc::detail {

/// The outcome of one channel read or write.
enum class IoStatus {
  Ok,       ///< a whole line was read / everything was written
  Timeout,  ///< the deadline passed first
  Closed,   ///< the peer closed its end (EOF on read, EPIPE/POLLERR on write)
  TooLong,  ///< a line exceeded kMaxLineLength; its bytes up to the next LF are dropped
  Error,    ///< a system call failed (see lastErrno())
};

/// Reads lines from one O_NONBLOCK descriptor and writes to another, waiting with poll()
/// until a deadline; never blocks past it.
class LineChannel {
 public:
  LineChannel();

  /// Sets the descriptor read from (the channel owns it).
  void setInput(UniqueFd fd);
  /// Sets the descriptor written to (the channel owns it).
  void setOutput(UniqueFd fd);
  /// True when both descriptors are set.
  bool open() const { return in_.valid() && out_.valid(); }
  /// Closes both descriptors and forgets buffered input.
  void close();

  /// Reads the next line (without its LF) into `line`, waiting until `deadline`.
  IoStatus readLine(std::string& line, Clock::time_point deadline);
  /// Writes all of `data`, waiting until `deadline` for room in the pipe.
  IoStatus writeAll(std::string_view data, Clock::time_point deadline);
  /// The errno of the last IoStatus::Error.
  int lastErrno() const { return errno_; }

 private:
  UniqueFd in_, out_;
  std::string buffer_;             // received bytes not yet returned
  std::size_t start_ = 0;          // start of the unreturned part of buffer_
  bool discarding_ = false;        // dropping the rest of an over-long line
  bool eof_ = false;               // the writer has closed
  std::unique_ptr<char[]> chunk_;  // read() scratch
  int errno_ = 0;
};

}  // namespace ergon::ipc::detail
