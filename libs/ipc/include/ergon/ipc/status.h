#pragma once
// The outcome of one endpoint operation (open, handshake, exchange, goodbye, reply).

#include <string>
#include <utility>

namespace ergon::ipc {

/// What happened to an endpoint operation.
enum class StatusCode {
  Ok,             ///< done
  Timeout,        ///< the peer did not answer within the timeout (it may still be alive)
  PeerGone,       ///< the peer closed its pipe or died (EOF or EPIPE)
  PeerClosed,     ///< the peer said goodbye (BYE)
  PeerError,      ///< the peer answered with an ERROR message (refusal or failure)
  ProtocolError,  ///< the peer sent a malformed or out-of-order message (answered with ERROR)
  Unsafe,         ///< the pipe directory or a FIFO failed the ownership/permission checks
  NotConnected,   ///< no session: not opened yet, or already ended
  SystemError,    ///< a system call failed unexpectedly
};

/// The outcome of an endpoint operation: a code and a one-line message for the user, e.g.
/// "visualizer stopped answering at t = 0.25 s (no reply within 200 ms)".
class Status {
 public:
  /// A successful status.
  Status() = default;
  /// A status with `code` and the user message `message`.
  Status(StatusCode code, std::string message) : code_(code), message_(std::move(message)) {}

  /// True when the operation succeeded.
  bool ok() const { return code_ == StatusCode::Ok; }
  /// What happened.
  StatusCode code() const { return code_; }
  /// The one-line message for the user (empty when ok).
  const std::string& message() const { return message_; }

 private:
  StatusCode code_ = StatusCode::Ok;
  std::string message_;
};

/// The name of `code` ("ok", "timeout", "peer-gone", ...), for logs and tests.
const char* toString(StatusCode code);

}  // namespace ergon::ipc
