// The simulation side of the protocol: HELLO/READY, lockstep STEP/REPLY, BYE.

#include "ergon/ipc/simulation_endpoint.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <set>

#include "ergon/base/error.h"
#include "line_channel.h"
#include "posix_util.h"

namespace ergon::ipc {

using detail::Clock;
using detail::deadlineAfter;
using detail::errnoText;
using detail::formatTime;
using detail::IoStatus;
using detail::UniqueFd;

namespace {

// " (no reply within 200 ms)"
std::string within(std::chrono::milliseconds timeout) {
  return " (no answer within " + std::to_string(timeout.count()) + " ms)";
}

// Throws InputError unless every name is valid and unique within its list.
void checkNames(const std::vector<std::string>& names, const char* what) {
  std::set<std::string> seen;
  for (const auto& n : names) {
    if (!isValidName(n))
      throw InputError(std::string("ipc handshake: invalid ") + what + " name '" + n +
                       "' (1 to 128 characters out of letters, digits and _ . - : / [ ])");
    if (!seen.insert(n).second)
      throw InputError(std::string("ipc handshake: duplicate ") + what + " name '" + n + "'");
  }
}

}  // namespace

SimulationEndpoint::SimulationEndpoint(const std::string& baseDirectory, const std::string& session)
    : directory_(PipeDirectory::create(baseDirectory, session)),
      channel_(std::make_unique<detail::LineChannel>()) {
  // SIGPIPE would kill us when the visualizer dies; EPIPE is handled instead.
  detail::ignoreSigpipe();
  // The reading end opens at once (O_NONBLOCK) so the visualizer can open its writing end.
  UniqueFd in(openat(directory_.fd(), PipeDirectory::kToSimulation,
                     O_RDONLY | O_NONBLOCK | O_NOFOLLOW | O_CLOEXEC));
  if (!in.valid())
    throw InputError("ipc directory " + directory_.path() + ": cannot open " +
                     PipeDirectory::kToSimulation + ": " + errnoText(errno));
  channel_->setInput(std::move(in));
}

SimulationEndpoint::~SimulationEndpoint() {
  end();
}

Status SimulationEndpoint::fail(StatusCode code, std::string message) {
  // Fatal outcomes end the session; later calls report why.
  if (code == StatusCode::PeerGone || code == StatusCode::PeerClosed ||
      code == StatusCode::SystemError) {
    endReason_ = message;
    end();
  }
  return Status(code, std::move(message));
}

void SimulationEndpoint::sendError(std::uint64_t seq, ErrorCode code, const std::string& text) {
  // Best effort, short deadline: the ERROR is advice for the peer.
  out_.clear();
  Message::error(seq, code, text).appendTo(out_);
  channel_->writeAll(out_, deadlineAfter(std::chrono::milliseconds(100)));
}

void SimulationEndpoint::end() {
  // Close both pipes and remove the directory.
  pending_ = false;
  channel_->close();
  directory_.remove();
  state_ = State::Ended;
}

Status SimulationEndpoint::open(std::chrono::milliseconds timeout,
                                const std::function<std::string()>& peerGone) {
  if (state_ != State::Created)
    return Status(StatusCode::NotConnected, "ipc open: the session is already open or ended");
  // Opening for writing fails with ENXIO until a reader exists; retry until the deadline or
  // until the visualizer is known to be gone.
  auto deadline = deadlineAfter(timeout);
  for (;;) {
    int fd = openat(directory_.fd(), PipeDirectory::kToVisual,
                    O_WRONLY | O_NONBLOCK | O_NOFOLLOW | O_CLOEXEC);
    if (fd >= 0) {
      channel_->setOutput(UniqueFd(fd));
      state_ = State::Open;
      return Status();
    }
    if (errno != ENXIO && errno != EINTR)
      return fail(StatusCode::SystemError, "ipc open: cannot open " + directory_.path() + "/" +
                                               PipeDirectory::kToVisual + ": " + errnoText(errno));
    if (peerGone) {
      std::string gone = peerGone();
      if (!gone.empty()) return fail(StatusCode::PeerGone, std::move(gone));
    }
    if (Clock::now() >= deadline)
      return Status(StatusCode::Timeout, "no visualizer connected to " + directory_.path() +
                                             " within " + std::to_string(timeout.count()) + " ms");
    detail::sleepUntilAtMost(1, deadline);
  }
}

Status SimulationEndpoint::handshake(const std::vector<std::string>& jointNames,
                                     const std::vector<std::string>& returnNames,
                                     std::chrono::milliseconds timeout) {
  if (state_ != State::Open)
    return Status(StatusCode::NotConnected,
                  "ipc handshake: not open" + (endReason_.empty() ? "" : ": " + endReason_));
  checkNames(jointNames, "joint");
  checkNames(returnNames, "returned-value");
  auto deadline = deadlineAfter(timeout);

  // Send HELLO.
  out_.clear();
  Message::hello(jointNames, returnNames).appendTo(out_);
  IoStatus w = channel_->writeAll(out_, deadline);
  if (w == IoStatus::Closed)
    return fail(StatusCode::PeerGone, "visualizer gone during the handshake (pipe closed)");
  if (w == IoStatus::Timeout)
    return Status(StatusCode::Timeout,
                  "visualizer stopped answering during the handshake" + within(timeout));
  if (w != IoStatus::Ok)
    return fail(StatusCode::SystemError,
                "ipc handshake: write failed: " + errnoText(channel_->lastErrno()));

  // Wait for READY; anything else fails the handshake.
  IoStatus r = channel_->readLine(line_, deadline);
  if (r == IoStatus::Timeout)
    return Status(StatusCode::Timeout,
                  "visualizer stopped answering during the handshake" + within(timeout));
  if (r == IoStatus::Closed)
    return fail(StatusCode::PeerGone, "visualizer gone during the handshake (pipe closed)");
  if (r == IoStatus::Error)
    return fail(StatusCode::SystemError,
                "ipc handshake: read failed: " + errnoText(channel_->lastErrno()));
  if (r == IoStatus::TooLong) {
    sendError(0, ErrorCode::TooLong,
              "line longer than " + std::to_string(kMaxLineLength) + " bytes");
    return Status(StatusCode::ProtocolError,
                  "visualizer sent an over-long line during the handshake");
  }
  ProtocolError error;
  if (!Message::parse(line_, received_, error)) {
    if (line_.rfind("ERROR", 0) != 0) sendError(error.seq, error.code, error.text);
    return Status(StatusCode::ProtocolError,
                  "visualizer sent an invalid message during the handshake: " +
                      std::string(toString(error.code)) + ": " + error.text);
  }
  switch (received_.kind) {
    case MessageKind::Ready:
      jointCount_ = jointNames.size();
      returnCount_ = returnNames.size();
      state_ = State::Ready;
      return Status();
    case MessageKind::Error:
      return Status(StatusCode::PeerError,
                    "visualizer refused the handshake: " + std::string(toString(received_.code)) +
                        ": " + received_.text);
    case MessageKind::Bye:
      channel_->writeAll("BYE\n", deadlineAfter(std::chrono::milliseconds(100)));
      return fail(StatusCode::PeerClosed, "visualizer said goodbye during the handshake");
    default:
      sendError(received_.seq, ErrorCode::Unexpected,
                std::string(toString(received_.kind)) + " instead of READY");
      return Status(
          StatusCode::ProtocolError,
          "visualizer sent " + std::string(toString(received_.kind)) + " instead of READY");
  }
}

Status SimulationEndpoint::exchange(double t, const std::vector<double>& values,
                                    std::vector<double>& reply, std::chrono::milliseconds timeout) {
  const auto start = std::chrono::steady_clock::now();
  Status s = send(t, values, timeout);
  if (!s.ok()) return s;
  const auto left = timeout - std::chrono::duration_cast<std::chrono::milliseconds>(
                                  std::chrono::steady_clock::now() - start);
  return receive(reply, std::max(left, std::chrono::milliseconds(0)));
}

Status SimulationEndpoint::send(double t, const std::vector<double>& values,
                                std::chrono::milliseconds timeout) {
  if (state_ != State::Ready)
    return Status(StatusCode::NotConnected,
                  "no visualizer session" + (endReason_.empty() ? "" : ": " + endReason_));
  ERGON_ASSERT(!pending_);
  ERGON_ASSERT(values.size() == jointCount_);
  auto deadline = deadlineAfter(timeout);
  const std::string at = " at t = " + formatTime(t) + " s";

  // Send the STEP; its REPLY is awaited by receive().
  std::uint64_t seq = ++seq_;
  out_.clear();
  Message::appendValues(out_, MessageKind::Step, seq, t, values);
  IoStatus w = channel_->writeAll(out_, deadline);
  if (w == IoStatus::Closed)
    return fail(StatusCode::PeerGone, "visualizer gone" + at + " (pipe closed)");
  if (w == IoStatus::Timeout)
    return Status(StatusCode::Timeout, "visualizer stopped answering" + at + within(timeout));
  if (w != IoStatus::Ok)
    return fail(StatusCode::SystemError,
                "ipc exchange" + at + ": write failed: " + errnoText(channel_->lastErrno()));
  pending_ = true;
  pendingTime_ = t;
  return Status();
}

Status SimulationEndpoint::receive(std::vector<double>& reply, std::chrono::milliseconds timeout) {
  if (state_ != State::Ready)
    return Status(StatusCode::NotConnected,
                  "no visualizer session" + (endReason_.empty() ? "" : ": " + endReason_));
  ERGON_ASSERT(pending_);
  pending_ = false;
  auto deadline = deadlineAfter(timeout);
  const std::uint64_t seq = seq_;
  const double t = pendingTime_;
  const std::string at = " at t = " + formatTime(t) + " s";

  // Wait for the REPLY to the last STEP; stale answers to earlier steps are skipped.
  for (;;) {
    IoStatus r = channel_->readLine(line_, deadline);
    if (r == IoStatus::Timeout)
      return Status(StatusCode::Timeout, "visualizer stopped answering" + at + within(timeout));
    if (r == IoStatus::Closed)
      return fail(StatusCode::PeerGone, "visualizer gone" + at + " (pipe closed)");
    if (r == IoStatus::Error)
      return fail(StatusCode::SystemError,
                  "ipc exchange" + at + ": read failed: " + errnoText(channel_->lastErrno()));
    if (r == IoStatus::TooLong) {
      sendError(0, ErrorCode::TooLong,
                "line longer than " + std::to_string(kMaxLineLength) + " bytes");
      return Status(StatusCode::ProtocolError, "visualizer sent an over-long line" + at);
    }

    // A malformed line is answered (unless it is an ERROR) and fails the exchange.
    ProtocolError error;
    if (!Message::parse(line_, received_, error)) {
      if (line_.rfind("ERROR", 0) != 0) sendError(error.seq, error.code, error.text);
      return Status(StatusCode::ProtocolError, "visualizer sent an invalid message" + at + ": " +
                                                   std::string(toString(error.code)) + ": " +
                                                   error.text);
    }

    switch (received_.kind) {
      case MessageKind::Reply: {
        // A reply to an earlier step (after a timeout) is stale: answered and skipped.
        if (received_.seq < seq) {
          sendError(
              received_.seq, ErrorCode::Sequence,
              "stale REPLY " + std::to_string(received_.seq) + ", expected " + std::to_string(seq));
          continue;
        }
        // The reply must match this step: seq, time and number of values.
        std::string problem;
        ErrorCode code = ErrorCode::Sequence;
        if (received_.seq > seq) {
          problem = "REPLY " + std::to_string(received_.seq) +
                    " to a STEP not sent yet (expected " + std::to_string(seq) + ")";
        } else if (received_.t != t) {
          problem = "REPLY " + std::to_string(seq) + " has time " + formatTime(received_.t) +
                    ", its STEP has " + formatTime(t);
        } else if (received_.values.size() != returnCount_) {
          code = ErrorCode::Count;
          problem = "REPLY " + std::to_string(seq) + " has " +
                    std::to_string(received_.values.size()) + " values, expected " +
                    std::to_string(returnCount_);
        }
        if (!problem.empty()) {
          sendError(received_.seq, code, problem);
          return Status(StatusCode::ProtocolError, "visualizer sent an invalid reply" + at + ": " +
                                                       std::string(toString(code)) + ": " +
                                                       problem);
        }
        reply.assign(received_.values.begin(), received_.values.end());
        return Status();
      }
      case MessageKind::Error:
        // An ERROR about an earlier step is late news; one about this step fails it.
        if (received_.seq != 0 && received_.seq < seq) continue;
        return Status(StatusCode::PeerError, "visualizer reported an error" + at + ": " +
                                                 std::string(toString(received_.code)) + ": " +
                                                 received_.text);
      case MessageKind::Bye:
        channel_->writeAll("BYE\n", deadlineAfter(std::chrono::milliseconds(100)));
        return fail(StatusCode::PeerClosed, "visualizer said goodbye" + at);
      default:
        sendError(received_.seq, ErrorCode::Unexpected,
                  std::string(toString(received_.kind)) +
                      " is not allowed from the visualizer after the handshake");
        return Status(StatusCode::ProtocolError, "visualizer sent an unexpected " +
                                                     std::string(toString(received_.kind)) + at);
    }
  }
}

Status SimulationEndpoint::goodbye(std::chrono::milliseconds timeout) {
  if (state_ == State::Ended || state_ == State::Created) {
    end();
    return Status(StatusCode::NotConnected,
                  "ipc goodbye: no session" + (endReason_.empty() ? "" : ": " + endReason_));
  }
  auto deadline = deadlineAfter(timeout);
  // Send BYE, then drain until the visualizer's BYE or EOF.
  Status result;
  IoStatus w = channel_->writeAll("BYE\n", deadline);
  if (w == IoStatus::Closed) {
    result = Status(StatusCode::PeerGone, "visualizer gone before goodbye (pipe closed)");
  } else if (w != IoStatus::Ok) {
    result =
        Status(StatusCode::Timeout, "visualizer stopped answering at goodbye" + within(timeout));
  } else {
    for (;;) {
      IoStatus r = channel_->readLine(line_, deadline);
      if (r == IoStatus::Ok && line_ == "BYE") break;
      if (r == IoStatus::Ok || r == IoStatus::TooLong) continue;
      if (r == IoStatus::Closed) break;
      result =
          Status(StatusCode::Timeout, "visualizer stopped answering at goodbye" + within(timeout));
      break;
    }
  }
  endReason_ = "the session has ended";
  end();
  return result;
}

}  // namespace ergon::ipc
