// The visualizer side of the protocol: connect, receive and check messages, reply.

#include "ergon/ipc/visual_endpoint.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>

#include "ergon/base/error.h"
#include "ergon/ipc/pipe_directory.h"
#include "ergon/ipc/session_owner.h"
#include "line_channel.h"
#include "posix_util.h"

namespace ergon::ipc {

using detail::Clock;
using detail::deadlineAfter;
using detail::errnoText;
using detail::IoStatus;
using detail::UniqueFd;

namespace {

// How often a visualizer waiting for its simulation to listen checks that it still runs.
constexpr std::chrono::milliseconds kOwnerCheckInterval{20};

// Checks that `st` is ours, of the expected type and closed to group and others; "" when fine.
std::string checkEntry(const struct stat& st, bool fifo) {
  if (S_ISLNK(st.st_mode)) return "is a symbolic link; refusing to follow it";
  if (fifo ? !S_ISFIFO(st.st_mode) : !S_ISDIR(st.st_mode))
    return fifo ? "is not a FIFO" : "is not a directory";
  if (st.st_uid != geteuid())
    return "is owned by another user (uid " + std::to_string(st.st_uid) + ")";
  if (st.st_mode & 077) {
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
    return std::string("is accessible to group or others (mode ") + mode + ")";
  }
  return "";
}

// Inspects FIFO `name` of `dirFd` without following a link into `st`. Returns false with
// `errorOut` set (problem text) or errno (ENOENT: not made yet).
bool inspectFifo(int dirFd, const char* name, struct stat& st, std::string& errorOut) {
  if (fstatat(dirFd, name, &st, AT_SYMLINK_NOFOLLOW) != 0) return false;
  errorOut = checkEntry(st, true);
  return errorOut.empty();
}

// Opens FIFO `name` of `dirFd`, inspected before as `inspected`, with `flags` (O_NOFOLLOW
// added) and checks that the opened file is the one inspected. Returns the descriptor, or -1
// with `errorOut` set (problem text) or errno (open failure).
int openFifo(int dirFd, const char* name, const struct stat& inspected, int flags,
             std::string& errorOut) {
  UniqueFd fd(openat(dirFd, name, flags | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK));
  if (!fd.valid()) return -1;
  struct stat opened {};
  if (fstat(fd.get(), &opened) != 0 || opened.st_ino != inspected.st_ino ||
      opened.st_dev != inspected.st_dev) {
    errorOut = "changed while it was being opened";
    return -1;
  }
  return fd.release();
}

// `path` without trailing slashes ("/" stays "/"): "dir/" would make lstat() and
// O_NOFOLLOW follow a symbolic link named dir.
std::string withoutTrailingSlashes(std::string path) {
  while (path.size() > 1 && path.back() == '/')
    path.pop_back();
  return path;
}

}  // namespace

VisualEndpoint::VisualEndpoint() : channel_(std::make_unique<detail::LineChannel>()) {
  // SIGPIPE would kill us when the simulation dies; EPIPE is handled instead.
  detail::ignoreSigpipe();
}

VisualEndpoint::~VisualEndpoint() = default;

bool VisualEndpoint::connected() const {
  return state_ != State::Disconnected;
}

void VisualEndpoint::close() {
  channel_->close();
  state_ = State::Disconnected;
  pendingSeq_ = 0;
}

Status VisualEndpoint::connect(const std::string& directory, std::chrono::milliseconds timeout) {
  close();
  auto deadline = deadlineAfter(timeout);
  auto unsafe = [&](const std::string& what, const std::string& problem) {
    return Status(StatusCode::Unsafe, "ipc directory " + directory + ": " + what + problem);
  };

  // The directory: a real directory (not a link, also when the path ends with a slash),
  // ours, private.
  const std::string path = withoutTrailingSlashes(directory);
  struct stat st {};
  if (lstat(path.c_str(), &st) != 0)
    return Status(StatusCode::SystemError, "ipc directory " + directory + ": " + errnoText(errno));
  std::string problem = checkEntry(st, false);
  if (!problem.empty()) return unsafe("", problem);
  UniqueFd dirFd(open(path.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
  struct stat opened {};
  if (!dirFd.valid() || fstat(dirFd.get(), &opened) != 0 || opened.st_ino != st.st_ino ||
      opened.st_dev != st.st_dev)
    return unsafe("", "cannot be opened safely");

  // Both FIFOs are inspected (section 2.3) before either is opened; then vis-to-sim is opened
  // for writing, which fails with ENXIO until the simulation listens: retry until the
  // deadline. A missing FIFO may still be being made, so it is retried too. Every few
  // milliseconds the owner is looked at: a simulation that has ended will never listen.
  const char* const names[2] = {PipeDirectory::kToSimulation, PipeDirectory::kToVisual};
  struct stat fifos[2]{};
  UniqueFd out;
  auto nextOwnerCheck = Clock::now();
  for (;;) {
    bool inspected = true;
    for (int i = 0; i < 2 && inspected; ++i) {
      problem.clear();
      inspected = inspectFifo(dirFd.get(), names[i], fifos[i], problem);
      if (!problem.empty()) return unsafe(std::string(names[i]) + " ", problem);
      if (!inspected && errno != ENOENT)
        return Status(StatusCode::SystemError, "ipc directory " + directory + ": cannot inspect " +
                                                   names[i] + ": " + errnoText(errno));
    }
    if (inspected) {
      int fd = openFifo(dirFd.get(), names[0], fifos[0], O_WRONLY, problem);
      if (fd >= 0) {
        out.reset(fd);
        break;
      }
      if (!problem.empty()) return unsafe(std::string(names[0]) + " ", problem);
      if (errno != ENXIO && errno != ENOENT && errno != EINTR)
        return Status(StatusCode::SystemError, "ipc directory " + directory + ": cannot open " +
                                                   names[0] + ": " + errnoText(errno));
    }
    if (Clock::now() >= nextOwnerCheck) {
      if (sessionOwnerGone(dirFd.get()))
        return Status(StatusCode::PeerGone,
                      "the simulation of " + directory + " has ended (its session is stale)");
      nextOwnerCheck = Clock::now() + kOwnerCheckInterval;
    }
    if (Clock::now() >= deadline)
      return Status(StatusCode::Timeout, "no simulation listening in " + directory + " within " +
                                             std::to_string(timeout.count()) + " ms");
    detail::sleepUntilAtMost(1, deadline);
  }

  // sim-to-vis for reading: never blocks with O_NONBLOCK; it must still be the FIFO inspected.
  problem.clear();
  int in = openFifo(dirFd.get(), names[1], fifos[1], O_RDONLY, problem);
  if (in < 0) {
    if (!problem.empty()) return unsafe(std::string(names[1]) + " ", problem);
    return Status(StatusCode::SystemError, "ipc directory " + directory + ": cannot open " +
                                               names[1] + ": " + errnoText(errno));
  }
  channel_->setInput(UniqueFd(in));
  channel_->setOutput(std::move(out));
  state_ = State::AwaitHello;
  lastSeq_ = pendingSeq_ = 0;
  return Status();
}

Status VisualEndpoint::write(const std::string& line) {
  // Write with the write deadline; a closed pipe ends the session.
  IoStatus w = channel_->writeAll(line, deadlineAfter(writeTimeout_));
  if (w == IoStatus::Ok) return Status();
  if (w == IoStatus::Timeout)
    return Status(StatusCode::Timeout, "simulation is not reading (pipe full for " +
                                           std::to_string(writeTimeout_.count()) + " ms)");
  int err = channel_->lastErrno();
  close();
  if (w == IoStatus::Closed)
    return Status(StatusCode::PeerGone, "simulation disconnected (pipe closed)");
  return Status(StatusCode::SystemError, "ipc write failed: " + errnoText(err));
}

VisualEvent VisualEndpoint::protocolError(std::uint64_t seq, ErrorCode code,
                                          const std::string& text, bool answer) {
  // Answer with ERROR (never an ERROR with an ERROR) and report; nothing else changes.
  if (answer) {
    out_.clear();
    Message::error(seq, code, text).appendTo(out_);
    write(out_);
  }
  VisualEvent e;
  e.kind = VisualEventKind::ProtocolError;
  e.seq = seq;
  e.code = code;
  e.message = std::string(toString(code)) + ": " + text;
  return e;
}

VisualEvent VisualEndpoint::receive(std::chrono::milliseconds timeout) {
  VisualEvent e;
  if (state_ == State::Disconnected) {
    e.kind = VisualEventKind::Disconnected;
    e.message = "not connected";
    return e;
  }

  // Read one line; faults end the session, a timeout does not.
  IoStatus r = channel_->readLine(line_, deadlineAfter(timeout));
  if (r == IoStatus::Timeout) {
    e.kind = VisualEventKind::Timeout;
    e.message = "no message within " + std::to_string(timeout.count()) + " ms";
    return e;
  }
  if (r == IoStatus::Closed || r == IoStatus::Error) {
    int err = channel_->lastErrno();
    close();
    e.kind = VisualEventKind::Disconnected;
    e.message = r == IoStatus::Closed
                    ? "simulation disconnected (pipe closed)"
                    : "simulation disconnected (read failed: " + errnoText(err) + ")";
    return e;
  }
  if (r == IoStatus::TooLong)
    return protocolError(0, ErrorCode::TooLong,
                         "line longer than " + std::to_string(kMaxLineLength) + " bytes");

  // Parse strictly; a malformed line is answered (unless it is an ERROR) and ignored.
  ProtocolError error;
  if (!Message::parse(line_, received_, error))
    return protocolError(error.seq, error.code, error.text, line_.rfind("ERROR", 0) != 0);

  switch (received_.kind) {
    case MessageKind::Hello:
      // HELLO only once, first.
      if (state_ != State::AwaitHello)
        return protocolError(0, ErrorCode::Unexpected, "HELLO after the handshake");
      jointNames_ = received_.jointNames;
      returnNames_ = received_.returnNames;
      state_ = State::HelloPending;
      e.kind = VisualEventKind::Handshake;
      e.jointNames = jointNames_;
      e.returnNames = returnNames_;
      return e;

    case MessageKind::Step:
      // Only after READY, one at a time, seq increasing, one value per joint.
      if (state_ != State::Ready)
        return protocolError(received_.seq, ErrorCode::Unexpected,
                             "STEP before the handshake is complete");
      if (received_.seq <= lastSeq_)
        return protocolError(received_.seq, ErrorCode::Sequence,
                             "STEP " + std::to_string(received_.seq) + " after STEP " +
                                 std::to_string(lastSeq_) + " (seq must increase)");
      lastSeq_ = received_.seq;
      if (received_.values.size() != jointNames_.size())
        return protocolError(received_.seq, ErrorCode::Count,
                             "STEP " + std::to_string(received_.seq) + " has " +
                                 std::to_string(received_.values.size()) +
                                 " joint values, expected " + std::to_string(jointNames_.size()));
      pendingSeq_ = received_.seq;
      e.kind = VisualEventKind::Step;
      e.seq = received_.seq;
      e.t = received_.t;
      e.values.swap(received_.values);
      return e;

    case MessageKind::Bye:
      // Answer BYE and end.
      write("BYE\n");
      close();
      e.kind = VisualEventKind::Goodbye;
      e.message = "simulation said goodbye";
      return e;

    case MessageKind::Error:
      // Not answered; reported.
      e.kind = VisualEventKind::PeerError;
      e.seq = received_.seq;
      e.code = received_.code;
      e.message = "simulation reported an error: " + std::string(toString(received_.code)) + ": " +
                  received_.text;
      return e;

    default:
      return protocolError(received_.seq, ErrorCode::Unexpected,
                           std::string(toString(received_.kind)) + " is not sent by a simulation");
  }
}

Status VisualEndpoint::accept() {
  // READY for the pending HELLO.
  if (state_ != State::HelloPending) throw InternalError("ipc accept: no HELLO is pending");
  out_.clear();
  Message::ready().appendTo(out_);
  state_ = State::Ready;
  return write(out_);
}

Status VisualEndpoint::reply(std::uint64_t seq, double t, const std::vector<double>& values) {
  // REPLY for the pending STEP.
  if (state_ == State::Disconnected)
    return Status(StatusCode::NotConnected, "simulation disconnected");
  if (pendingSeq_ == 0 || seq != pendingSeq_)
    throw InternalError("ipc reply: STEP " + std::to_string(seq) + " is not pending");
  if (values.size() != returnNames_.size())
    throw InternalError("ipc reply: " + std::to_string(values.size()) +
                        " values, the handshake asked for " + std::to_string(returnNames_.size()));
  out_.clear();
  Message::appendValues(out_, MessageKind::Reply, seq, t, values);
  pendingSeq_ = 0;
  return write(out_);
}

Status VisualEndpoint::replyError(std::uint64_t seq, ErrorCode code, const std::string& text) {
  // ERROR for the pending HELLO (seq 0) or STEP.
  if (state_ == State::Disconnected)
    return Status(StatusCode::NotConnected, "simulation disconnected");
  bool hello = seq == 0 && state_ == State::HelloPending;
  if (!hello && (pendingSeq_ == 0 || seq != pendingSeq_))
    throw InternalError("ipc replyError: message " + std::to_string(seq) + " is not pending");
  if (hello) state_ = State::AwaitHello;
  pendingSeq_ = 0;
  out_.clear();
  Message::error(seq, code, text).appendTo(out_);
  return write(out_);
}

Status VisualEndpoint::goodbye(std::chrono::milliseconds timeout) {
  if (state_ == State::Disconnected)
    return Status(StatusCode::NotConnected, "simulation disconnected");
  // Send BYE, then drain until the simulation's BYE or EOF.
  auto deadline = deadlineAfter(timeout);
  Status result;
  IoStatus w = channel_->writeAll("BYE\n", deadline);
  if (w == IoStatus::Closed) {
    result = Status(StatusCode::PeerGone, "simulation disconnected before goodbye");
  } else if (w != IoStatus::Ok) {
    result = Status(StatusCode::Timeout, "simulation is not reading at goodbye");
  } else {
    for (;;) {
      IoStatus r = channel_->readLine(line_, deadline);
      if ((r == IoStatus::Ok && line_ == "BYE") || r == IoStatus::Closed) break;
      if (r == IoStatus::Ok || r == IoStatus::TooLong) continue;
      result = Status(StatusCode::Timeout, "simulation did not answer BYE within " +
                                               std::to_string(timeout.count()) + " ms");
      break;
    }
  }
  close();
  return result;
}

}  // namespace ergon::ipc
